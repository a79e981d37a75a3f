"""The bundled solver's ``family`` strategy: a study's runs solved as one family, not one by one (issue 11).

A worker process keeps, per study (one at a time, so memory stays bounded):

* a :class:`tonguepipe.solver.reuse.SolverCache`: the Mechanics (geometry, CSR pattern), the Pardiso
  analysis and, with ``reuse_factor``, the last run's factor (shared factorisations);
* a :class:`tonguepipe.studies.family.SolvedRuns`: the displacement fields of the study's ok runs, read from
  their ``final.npz`` (so a killed and restarted worker, a second worker or a Slurm array task rebuilds it
  from disk) and grown with every run this worker solves.

Each run then starts from the predictor's guess (``SolveOptions.u0``) and is solved on the full model in
one load step (the fast strategy, BFGS) to the deck's own convergence tests plus ``final_dtol``; if that
fails the solver reruns it on FEBio's path (``exact-fallback``) and the dispatcher then tries the
fixed-step deck. A guess that is not finite or inverts an element never starts a solve (FEBio's path
runs instead, and the record says why). Before any run is solved the fast strategy runs from zero.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

#: The strategies a study can choose (``study run --strategy``): FEBio's path, issue 10's per-run fast
#: strategy, the family strategy (this module).
STRATEGIES = ("exact", "fast", "family")


@dataclass
class FamilyOptions:
    predictor: str = "auto"          # tonguepipe.studies.family.PREDICTORS
    reuse_factor: bool = True        # start BFGS from the last run's factor (a converged state's tangent)
    max_ups: int = 30                # BFGS updates before a refactorisation
    steps: int = 1                   # load steps from the predictor to the final load
    reform_near: float = 1e-3        # refactor once when an update moves u by less than this × |u|
    refs_cap: int = 3                # a correction needing more factorisations gives up (fast from zero runs)
    backtrack: int = 30              # line-search halvings on inverted elements (an inherited factor's first
    #                                  step can be huge: 8 halvings, the fast strategy's, were not enough)


@dataclass
class _Worker:
    folder: Path
    runs: object
    cache: object
    solved: int = 0
    log: list = field(default_factory=list)


_WORKER: dict[str, _Worker] = {}     # at most one study per process


def worker_for(deck: Path, options: FamilyOptions) -> _Worker | None:
    """This process's family state for the study that ``deck`` (runs/<id>/run.feb) belongs to, or None if
    the deck is not in a study."""
    from tonguepipe.layout.study import StudyDir
    from tonguepipe.solver.reuse import SolverCache
    from tonguepipe.studies.family import SolvedRuns

    folder = deck.resolve().parent.parent.parent
    if not StudyDir(folder).is_study():
        return None
    key = str(folder)
    w = _WORKER.get(key)
    if w is None or w.cache.reuse_factor != options.reuse_factor:
        for old in _WORKER.values():
            old.cache.forget()
        _WORKER.clear()
        w = _Worker(folder=folder, runs=SolvedRuns(folder),
                    cache=SolverCache(single=True, reuse_factor=options.reuse_factor))
        _WORKER[key] = w
    return w


def forget_all() -> None:
    """Drop every study's state of this process (tests; memory)."""
    for w in _WORKER.values():
        w.cache.forget()
    _WORKER.clear()


def plan(deck: Path, options: FamilyOptions, *, strategy: str = "family"):
    """(SolveOptions, detail dict, worker) for one run of the family (or per-run fast) strategy.

    The family correction needs a factor of a converged state to start from (the last run's, kept in the
    cache): a worker's first run, or one after a failed correction, runs the per-run fast strategy (its
    last factor then serves the next runs). The correction itself has no fallback of its own
    (``fallback=False``, no load-step cuts): :func:`fallback_options` says what runs when it fails.
    """
    from tonguepipe.solver.api import SolveOptions
    from tonguepipe.solver.fast import FastOptions

    w = worker_for(deck, options)
    detail: dict = {"predictor": "none"}
    if w is None:     # a deck outside a study: the per-run fast strategy
        detail["start"] = "not in a study"
        return SolveOptions(strategy="fast"), detail, None
    if strategy == "fast":
        return SolveOptions(strategy="fast", cache=w.cache), detail, w
    run_id = deck.resolve().parent.name
    t0 = time.perf_counter()
    added = w.runs.refresh()
    u0, used = (None, "none")
    try:
        u0, used = w.runs.predict(w.runs.coords(run_id), options.predictor, exclude=run_id)
    except KeyError:   # not a run of this study's design
        pass
    detail.update(predictor=used, basis=len(w.runs) - (run_id in w.runs), loaded=added,
                  predict_s=round(time.perf_counter() - t0, 4))
    if options.reuse_factor and not w.cache.has_factor():
        detail["start"] = "no factor to start from"
        return SolveOptions(strategy="fast", cache=w.cache), detail, w
    if u0 is None and not options.reuse_factor:
        detail["start"] = "no basis yet"
        return SolveOptions(strategy="fast", cache=w.cache), detail, w
    if u0 is None:        # nothing to predict from: the correction starts at zero on the inherited factor
        u0 = np.zeros((w.runs.U.shape[1] // 3, 3)) if w.runs.U is not None else None
        if u0 is None:
            detail["start"] = "no basis yet"
            return SolveOptions(strategy="fast", cache=w.cache), detail, w
    detail["shared_factor"] = bool(options.reuse_factor)
    fast = FastOptions(steps=options.steps, max_ups=options.max_ups, reform_each_step=not options.reuse_factor,
                       max_cuts=0, reform_near=options.reform_near if options.reuse_factor else 0.0,
                       refs_cap=options.refs_cap, backtrack=options.backtrack)
    detail["u0"] = u0
    return SolveOptions(strategy="fast", u0=u0, cache=w.cache, fast=fast, fallback=False), detail, w


def fallback_options(w: _Worker | None):
    """What runs after a failed family correction: the per-run fast strategy from zero (which falls back
    to FEBio's path itself)."""
    from tonguepipe.solver.api import SolveOptions

    return SolveOptions(strategy="fast", cache=None if w is None else w.cache)


def after_solve(w: _Worker | None, deck: Path, res, detail: dict) -> None:
    """Grow the worker's basis with a converged answer; finish the detail record."""
    u0 = detail.pop("u0", None)
    if res is not None:     # where the time went (phase -> seconds): the benchmark's per-ingredient figures
        detail["timings"] = {k: round(v["s"], 3) for k, v in (res.timings or {}).items()}
    if res is None or not res.ok or res.displacements is None:
        return
    u = np.asarray(res.displacements)
    if u0 is not None:
        scale = float(np.abs(u).max()) or 1.0
        detail["prediction_error"] = float(np.abs(u0 - u).max() / scale)
    if w is not None:
        w.runs.add(deck.resolve().parent.name, u, res.node_ids)
        w.solved += 1
        detail["cache"] = w.cache.stats.as_dict()
