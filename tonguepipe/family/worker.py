"""A worker process's family state, per study (one at a time, so memory stays bounded):

* a :class:`tonguepipe.solver.reuse.SolverCache`: the Mechanics (geometry, CSR pattern) and the Pardiso
  analysis, built once for all its runs;
* a :class:`tonguepipe.family.basis.SolvedRuns`: the displacement fields of the study's ok runs, read from
  their ``final.npz`` (so a killed and restarted worker, a second worker or a Slurm array task rebuilds it
  from disk) and grown with every run this worker solves;
* the study's shared model (:class:`tonguepipe.layout.model.ModelDir`: its activation curve numbering).

A worker is handed only a deck; it finds the deck's study through the layout (:func:`run_of_deck`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from tonguepipe.layout.model import ModelDir
from tonguepipe.layout.study import run_of_deck
from tonguepipe.solver.reuse import SolverCache

from .basis import SolvedRuns


@dataclass
class Worker:
    folder: Path
    runs: SolvedRuns
    cache: SolverCache
    model: ModelDir           # the study's ModelDir (activation curve numbering)


_WORKER: dict[str, Worker] = {}     # at most one study per process


def worker_for(deck: Path) -> Worker | None:
    """This process's family state for the study that ``deck`` (runs/<id>/run.feb) belongs to, or None if
    the deck is not in a study."""
    found = run_of_deck(deck)
    if found is None:
        return None
    folder = found[0].folder
    key = str(folder)
    w = _WORKER.get(key)
    if w is None:
        forget_all()
        runs = SolvedRuns(folder)
        w = Worker(folder=folder, runs=runs, cache=SolverCache(single=True),
                   model=ModelDir.read(runs.study.model_dir))
        _WORKER[key] = w
    return w


def forget_all() -> None:
    """Drop every study's state of this process (tests; memory)."""
    for w in _WORKER.values():
        w.cache.forget()
    _WORKER.clear()
