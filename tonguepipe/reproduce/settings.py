"""What a reproduction is told (`tonguepipe reproduce run`), grouped by concern, each frozen and checked once
when it is made (a :class:`ValidationError` naming the option), as :mod:`tonguepipe.dispatch.settings` groups
a study run's:

* :class:`ReproducePlaces`: the anatomy, the reproduction folder, the mesh (the mesh validation's selection, or
  one given), existing models by key, the reproduction archive;
* :class:`PartChoice`: which parts (only, skip, the large ones or not);
* :class:`ReproduceSteps`: plan only, or run; the analyses, the report, the verification sample afterwards;
* how each part's runs are solved is a :class:`~tonguepipe.dispatch.settings.RunSettings` (jobs, backend,
  strategy, timeout, threads), as for `study run`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from tonguepipe.errors import ValidationError

from .parts import MODELS, Part, select
from .progress import CheckpointEvery


@dataclass(frozen=True)
class ReproducePlaces:
    """Where a reproduction reads and writes: ``anatomy`` (the models are assigned from it), ``out`` (the
    reproduction folder), the mesh: ``mesh`` if given (``meshval`` is then only read for the time estimates),
    else the selection of the `validate mesh` folder ``meshval``; ``models``: existing model folders by key
    (tonguepipe.reproduce.parts.MODELS) used instead of assigning them; ``archive``: the reproduction archive
    (tonguepipe.reproduce.archive), or None."""

    anatomy: Path
    out: Path
    meshval: Path | None = None
    mesh: Path | None = None
    models: Mapping[str, Path] | None = None
    archive: Path | None = None

    def __post_init__(self) -> None:
        if self.mesh is None and self.meshval is None:
            raise ValidationError("reproduce: give the mesh validation folder (--meshval) or a mesh (--mesh)")
        unknown = set(self.models or {}) - set(MODELS)
        if unknown:
            raise ValidationError(f"reproduce: unknown model key(s) {', '.join(sorted(unknown))}; "
                                  f"known: {', '.join(MODELS)}")


@dataclass(frozen=True)
class PartChoice:
    """Which parts: ``only`` these (default all), less ``skip``; ``large=False`` leaves out the thousand-run
    parts (D2, D3, D5) unless ``only`` names them."""

    only: Sequence[str] | None = None
    skip: Sequence[str] | None = None
    large: bool = True

    def __post_init__(self) -> None:
        self.parts()  # an unknown part name is a ValidationError now

    def parts(self) -> list[Part]:
        """The chosen parts, in tonguepipe.reproduce.parts.PARTS order."""
        return select(list(self.only) if self.only else None, list(self.skip) if self.skip else None,
                      large=self.large)


@dataclass(frozen=True)
class ReproduceSteps:
    """What a reproduction does: ``dry_run`` only checks every design and returns the plan; else it runs the
    parts and, with ``verify``, re-solves the default sample of each part's accelerated runs along FEBio's
    path (verify.json), then the ``analyse`` and the ``report`` steps; with an archive, each part's finished
    runs are checkpointed into it as ``checkpoint`` says (tonguepipe.reproduce.progress)."""

    dry_run: bool = False
    analyse: bool = True
    report: bool = True
    verify: bool = True
    checkpoint: CheckpointEvery = CheckpointEvery()
