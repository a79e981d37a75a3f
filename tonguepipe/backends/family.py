"""The bundled solver's ``family`` strategy: a study's runs solved as one family, not one by one (issue 11).

The runs of a study are quasi-static hyperelastic equilibria of one model that differ only in their
activation levels, and such an equilibrium has no load-path memory: run B can be reached from run A's
solved state by ramping the activations from A's levels to B's, a far shorter path than FEBio's ramp
from zero. The family strategy solves each run that way from the *nearest solved run* in control space
(:class:`tonguepipe.solver.fast.Continuation`): one load step of the fast strategy's BFGS (halved when it
fails), its first tangent the one at that neighbour's equilibrium, to the deck's own convergence tests
plus ‖sΔu‖ ≤ 1e-6‖u‖. The answer is therefore a converged FE solution of the run's own deck, not a
surrogate. Measured on the 15k and 46k phantoms: 2–3× fewer factorisations and iterations than the
per-run fast strategy from zero (docs/performance.md).

A worker process keeps, per study (one at a time, so memory stays bounded):

* a :class:`tonguepipe.solver.reuse.SolverCache`: the Mechanics (geometry, CSR pattern) and the Pardiso
  analysis, built once for all its runs;
* a :class:`tonguepipe.studies.family.SolvedRuns`: the displacement fields of the study's ok runs, read from
  their ``final.npz`` (so a killed and restarted worker, a second worker or a Slurm array task rebuilds it
  from disk) and grown with every run this worker solves.

A run with no solved run yet (the study's first), one of a model with bone shifts (prescribed
displacements: the continuation ramps activations only) or one whose continuation fails runs the per-run
fast strategy from zero, which itself falls back to FEBio's path; each run records which path produced it.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

#: The strategies a study can choose (``study run --strategy``): FEBio's path, issue 10's per-run fast
#: strategy, the family strategy (this module).
STRATEGIES = ("exact", "fast", "family")
#: What a study runs with when nobody says (issue 24): the fastest strategy whose answers are converged
#: solutions of each run's own deck, checked by a verification sample (tonguepipe.dispatch.verify).
DEFAULT_STRATEGY = "family"


def default_strategy(backend: str = "bundled") -> str:
    """The strategy of a study whose user named none: the family strategy on the bundled solver; FEBio
    itself has only its own path."""
    return DEFAULT_STRATEGY if backend == "bundled" else "exact"


@dataclass
class FamilyOptions:
    steps: int = 2          # load steps from the neighbour's activations to the run's
    max_cuts: int = 3       # halvings of a failing load step before the per-run fast strategy runs instead
    max_ups: int = 30       # BFGS updates before a refactorisation
    predictor: str = "none"  # start guesses along the path (tonguepipe.studies.family.PREDICTORS); "none":
    #                          each load step starts at the last converged state (measured best, see docs)


@dataclass
class _Worker:
    folder: Path
    runs: object
    cache: object
    model: object = None      # the study's ModelDir (activation curve numbering)


_WORKER: dict[str, _Worker] = {}     # at most one study per process


def worker_for(deck: Path) -> _Worker | None:
    """This process's family state for the study that ``deck`` (runs/<id>/run.feb) belongs to, or None if
    the deck is not in a study."""
    from tonguepipe.layout.model import ModelDir
    from tonguepipe.layout.study import StudyDir
    from tonguepipe.solver.reuse import SolverCache
    from tonguepipe.studies.family import SolvedRuns

    folder = deck.resolve().parent.parent.parent
    if not StudyDir(folder).is_study():
        return None
    key = str(folder)
    w = _WORKER.get(key)
    if w is None:
        forget_all()
        runs = SolvedRuns(folder)
        w = _Worker(folder=folder, runs=runs, cache=SolverCache(single=True),
                    model=ModelDir.read(runs.study.model_dir))
        _WORKER[key] = w
    return w


def forget_all() -> None:
    """Drop every study's state of this process (tests; memory)."""
    for w in _WORKER.values():
        w.cache.forget()
    _WORKER.clear()


def plan(deck: Path, options: FamilyOptions, *, strategy: str = "family"):
    """(SolveOptions, detail dict, worker) for one run of the family (or per-run fast) strategy.

    The continuation has no fallback of its own (``fallback=False``): :func:`fallback_options` says what
    runs when it fails.
    """
    from tonguepipe.deck.run import activation_curve_values
    from tonguepipe.solver.api import SolveOptions
    from tonguepipe.solver.fast import Continuation, FastOptions

    w = worker_for(deck)
    detail: dict = {}
    if w is None:     # a deck outside a study: the per-run fast strategy
        detail["start"] = "not in a study"
        return SolveOptions(strategy="fast"), detail, None
    if strategy == "fast":
        return SolveOptions(strategy="fast", cache=w.cache), detail, w
    run_id = deck.resolve().parent.name
    t0 = time.perf_counter()
    added = w.runs.refresh()
    detail.update(basis=len(w.runs) - (run_id in w.runs), loaded=added)
    if w.model.hyoid or w.runs.has_shifts:
        detail["start"] = "bone shifts: no continuation"
        return SolveOptions(strategy="fast", cache=w.cache), detail, w
    try:
        c = w.runs.coords(run_id)
    except KeyError:   # not a run of this study's design
        detail["start"] = "not a run of the design"
        return SolveOptions(strategy="fast", cache=w.cache), detail, w
    near = w.runs.nearest(c, exclude=run_id)
    if near is None:
        detail["start"] = "no solved run nearer than zero"
        return SolveOptions(strategy="fast", cache=w.cache), detail, w
    from_id, u_from, c_from = near
    levels = dict(zip(w.runs.study.controls, (float(x) for x in c_from), strict=True))
    guess = None
    if options.predictor != "none":
        def guess(lam, c=c, c_from=c_from):
            return w.runs.predict(c_from + lam * (c - c_from), options.predictor, exclude=run_id)[0]
    start = Continuation(u=u_from, curves=activation_curve_values(w.model, levels), guess=guess)
    detail.update(start_from=from_id, distance=round(float(np.linalg.norm(c - c_from)), 6),
                  predictor=options.predictor, plan_s=round(time.perf_counter() - t0, 4))
    fast = FastOptions(steps=options.steps, max_cuts=options.max_cuts, max_ups=options.max_ups)
    return SolveOptions(strategy="fast", start=start, cache=w.cache, fast=fast, fallback=False), detail, w


def fallback_options(w: _Worker | None):
    """What runs after a failed continuation: the per-run fast strategy from zero (which falls back to
    FEBio's path itself)."""
    from tonguepipe.solver.api import SolveOptions

    return SolveOptions(strategy="fast", cache=None if w is None else w.cache)


def after_solve(w: _Worker | None, deck: Path, res, detail: dict) -> None:
    """Grow the worker's basis with a converged answer; finish the detail record."""
    if res is not None:     # where the time went (phase -> seconds): the benchmark's per-ingredient figures
        detail["timings"] = {k: round(v["s"], 3) for k, v in (res.timings or {}).items()}
    if res is None or not res.ok or res.displacements is None:
        return
    if w is not None:
        w.runs.add(deck.resolve().parent.name, np.asarray(res.displacements), res.node_ids)
        detail["cache"] = w.cache.stats.as_dict()
