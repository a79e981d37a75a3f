"""Planning one run of the family strategy: its start (the nearest solved run, or none) and its solve options.

Each run is solved from the *nearest solved run* in control space (:meth:`SolvedRuns.nearest`,
tonguepipe.family.basis) by a :class:`tonguepipe.solver.fast.Continuation`: one load step of the fast
strategy's BFGS (halved when it fails), its first tangent the one at that neighbour's equilibrium, to the
deck's own convergence tests plus ‖sΔu‖ ≤ 1e-6‖u‖. A run with no solved run nearer than zero (the study's
first), one of a model with bone shifts (the continuation ramps activations only) or one that is not a run
of the study's design runs the per-run fast strategy from zero; so does one whose continuation fails
(:func:`fallback_options`), which itself falls back to FEBio's path.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tonguepipe.deck.run import activation_curve_values
from tonguepipe.solver.api import SolveOptions
from tonguepipe.solver.fast import Continuation, FastOptions

from .worker import Worker, worker_for


@dataclass
class FamilyOptions:
    steps: int = 2          # load steps from the neighbour's activations to the run's
    steps_kept: int | None = None   # ... where the continuation switches no control on or off (None: steps);
    #                                 1 saves a factorisation there (docs/performance.md, issue 24)
    max_cuts: int = 3       # halvings of a failing load step before the per-run fast strategy runs instead
    max_ups: int = 30       # BFGS updates before a refactorisation
    predictor: str = "none"  # start guesses along the path (tonguepipe.family.basis.PREDICTORS); "none":
    #                          each load step starts at the last converged state (measured best, see docs)


def plan(deck: Path, options: FamilyOptions, *, strategy: str = "family"
         ) -> tuple[SolveOptions, dict, Worker | None]:
    """(SolveOptions, detail dict, worker) for one run of the family (or per-run fast) strategy.

    The continuation has no fallback of its own (``fallback=False``): :func:`fallback_options` says what
    runs when it fails.
    """
    w = worker_for(deck)
    detail: dict = {}
    if w is None:     # a deck outside a study: the per-run fast strategy
        detail["start"] = "not in a study"
        return SolveOptions(strategy="fast"), detail, None
    if strategy == "fast":
        return SolveOptions(strategy="fast", cache=w.cache), detail, w
    run_id = Path(deck).resolve().parent.name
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
    steps = load_steps(c, c_from, options)
    if steps != options.steps:
        detail["steps"] = steps
    fast = FastOptions(steps=steps, max_cuts=options.max_cuts, max_ups=options.max_ups)
    return SolveOptions(strategy="fast", start=start, cache=w.cache, fast=fast, fallback=False), detail, w


def load_steps(c: np.ndarray, c_from: np.ndarray, options: FamilyOptions) -> int:
    """The continuation's load steps from the controls ``c_from`` to ``c``: ``options.steps_kept`` when no
    control switches on or off on the way (then one load step on a fresh factor at the start state took
    about the iterations of two: docs/performance.md), else ``options.steps``."""
    kept = not np.any((np.asarray(c) > 0) != (np.asarray(c_from) > 0))
    return options.steps_kept if kept and options.steps_kept is not None else options.steps


def fallback_options(w: Worker | None) -> SolveOptions:
    """What runs after a failed continuation: the per-run fast strategy from zero (which falls back to
    FEBio's path itself)."""
    return SolveOptions(strategy="fast", cache=None if w is None else w.cache)
