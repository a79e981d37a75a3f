"""What `study create` is told, as one object: :class:`CreateSettings`, frozen, grouped by concern.

Grouped as :mod:`tonguepipe.dispatch.settings` groups a study run's settings:

* ``design`` (:class:`DesignChoice`): the named design (or csv) and its own options (a csv file, levels,
  samples and seed, D3's patterns and the D2 study they come from);
* ``model`` (:class:`ModelSource`): where the shared model comes from (an assigned model folder as is, or one
  assigned now from a mesh);
* ``stresses``, ``strategy``, ``dry_run``, ``force``: whether the runs record element stresses, how `study
  run` solves them by default (kept in study.json outside the inputs: it does not change the decks), only
  plan, and whether a design over the size cap or a study's changed inputs are allowed.

Each value is checked in ``__post_init__`` where it can be on its own (a :class:`StudyError`); what needs the
model (does the design fit its controls?) is checked by ``create_study`` once the model is read.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass, field

from tonguepipe.errors import StudyError

from .designs import Design, make_design


@dataclass(frozen=True, eq=False)
class DesignChoice:
    """A named design (tonguepipe.studies.DESIGNS) or ``csv`` with ``csv_path``, and its options: ``levels``
    per control (design levels), ``samples`` and ``seed`` (test, sobol, lhs), ``patterns`` = (patterns (14, 7)
    MPa, tags) for D3 (e.g. from tonguepipe.analysis.extremes on the D2 store ``from_study``)."""

    name: str
    csv_path: str | os.PathLike | None = None
    levels: Sequence[float] | None = None
    samples: int | None = None
    seed: int = 0
    from_study: str | None = None
    patterns: tuple | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name:
            raise StudyError(f"design {self.name!r}: give a design name (or csv with a file)")

    def make(self, controls: Sequence[str]) -> Design:
        """The design over the model's ``controls``, built and validated."""
        return make_design(self.name, controls, csv_path=self.csv_path, levels=self.levels, samples=self.samples,
                           seed=self.seed, from_study=self.from_study, patterns=self.patterns)


@dataclass(frozen=True)
class ModelSource:
    """The study's shared model: ``model_dir``, an assigned model folder, as is; else one assigned now from
    ``mesh`` (a mesh folder or base) with ``anatomy`` (default: the mesh's own), the control ``scheme`` and,
    with ``hyoid``, the prescribed hyoid/mandible node sets (for the designs that shift them)."""

    model_dir: str | os.PathLike | None = None
    mesh: str | os.PathLike | None = None
    anatomy: str | os.PathLike | None = None
    scheme: str = "symmetric"
    hyoid: bool = False


@dataclass(frozen=True)
class CreateSettings:
    """Everything `study create` is told (see the module docstring)."""

    design: DesignChoice
    model: ModelSource = field(default_factory=ModelSource)
    stresses: bool = False
    strategy: str = "family"
    dry_run: bool = False
    force: bool = False

    def __post_init__(self) -> None:
        if not isinstance(self.design, DesignChoice):
            raise StudyError(f"design {self.design!r}: give a DesignChoice (the design and its options)")
        if not isinstance(self.strategy, str) or not self.strategy:
            raise StudyError(f"strategy {self.strategy!r}: give a strategy name (exact, fast, family)")

    def recorded_options(self, notes) -> dict:
        """The options study.json records and its inputs hash covers (``notes``: the design's own)."""
        d = self.design
        return {"stresses": bool(self.stresses), "hyoid": bool(self.model.hyoid), "seed": d.seed,
                "samples": d.samples, "levels": d.levels, "from_study": d.from_study, "notes": notes}
