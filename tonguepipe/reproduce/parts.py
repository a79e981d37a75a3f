"""What the reproduction runs: the models it needs and one part (one study) per dissertation study.

A part names its design (a named design of ``tonguepipe.studies.designs``, or a builder that writes a
design CSV from other parts' results), the model it runs on, the parts it needs first, and where the
dissertation reports it. Parts run in the order of :data:`PARTS`: the cheap ones first, so that a short
session still gives D1, the test set and Chapter 6's single-muscle and hemiplegia parts.
"""

from __future__ import annotations

from dataclasses import dataclass, field

#: model key -> (scheme, with hyoid/mandible sets for the bone shifts)
MODELS = {
    "symmetric": ("symmetric", False),
    "antisymmetric": ("antisymmetric", False),
    "symmetric-hyoid": ("symmetric", True),
    "halle": ("halle", True),
}


@dataclass(frozen=True)
class Part:
    """One study of the reproduction."""

    name: str
    model: str  # a key of MODELS
    section: str  # where the dissertation reports it
    design: str = "csv"  # a named design, or "csv" (built by ``builder``)
    options: dict = field(default_factory=dict)  # options of the named design (samples, seed)
    builder: str | None = None  # a function of tonguepipe.reproduce.derived that returns CSV text
    needs: tuple[str, ...] = ()  # parts whose results the design (or its analysis) needs
    large: bool = False  # thousands of runs: waits for the fast solver / whole-study speed-ups


PARTS = (
    Part("d1", "symmetric", "§5.1-5.3: D1, {0, 0.35}^7", "D1"),
    Part("test", "symmetric", "§5.3: the random test set, uniform [0, 0.35]^7", "test", {"samples": 100, "seed": 0}),
    Part("single", "antisymmetric", "§6.1, Figs. 6.1-6.21: each muscle alone, both sides, right, left", "single"),
    Part("hydrostat", "symmetric", "§6.2.2: Kier and Smith's hydrostat predictions", "hydrostat"),
    Part("abd-el-malek", "antisymmetric", "§6.2.1: Abd-El-Malek's feeding postures", "abd-el-malek"),
    Part("halle", "halle", "§6.2.3, Table 6.3: Halle's vowels", "halle"),
    Part("styloglossus", "symmetric-hyoid", "§6.1.1, Fig. 6.22: SG after a jaw/hyoid shift",
         builder="styloglossus_csv"),
    Part("d4", "antisymmetric", "§6.3: hemiplegic D4 (left half only, {0, 0.35}^7)", "D4"),
    Part("d2", "symmetric", "§5.1-5.3: D2, {0, 0.175, 0.35}^7", "D2", large=True),
    Part("d3", "antisymmetric", "§5.5: D3, D2's 14 extreme patterns in P1, left x right + one side",
         builder="d3_csv", needs=("d1", "d2"), large=True),
    Part("inverse", "symmetric", "§6.2.2, Tables 6.1-6.2, Figs. 6.39-6.40: posture -> network -> activations "
         "-> re-simulated", builder="inverse_csv", needs=("d1", "d2")),
    Part("d5", "antisymmetric", "§6.3: hemiplegic D5 (left half only, {0, 0.175, 0.35}^7)", "D5", large=True),
)
BY_NAME = {p.name: p for p in PARTS}


def select(only: list[str] | None = None, skip: list[str] | None = None, *, large: bool = True) -> list[Part]:
    """The parts to run, in :data:`PARTS` order; ``large=False`` leaves out the thousand-run parts."""
    from tonguepipe.errors import ValidationError

    for name in (only or []) + (skip or []):
        if name not in BY_NAME:
            raise ValidationError(f"reproduce: unknown part {name!r}; the parts are {', '.join(BY_NAME)}")
    chosen = [p for p in PARTS if (not only or p.name in only) and p.name not in (skip or [])]
    if not large and not only:
        chosen = [p for p in chosen if not p.large]
    return chosen
