"""One run of a study by the fast or family strategy, in this process: plan, solve, fall back, grow the basis.

What a backend hands over is a deck (``<study>/runs/<run_id>/run.feb``); the backend keeps what is its own
(the working folder, the timeout, the threads, the record it returns). The answer is always a converged FE
solution of the run's own deck: a continuation that fails is followed by the per-run fast strategy from
zero, which itself falls back to FEBio's path; :func:`solve_path` names the path that produced it.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from tonguepipe.solver.api import SolveResult, solve

from .plan import FamilyOptions, fallback_options, plan
from .worker import Worker


@dataclass
class FamilyRun:
    """A run solved by :func:`solve_run`: the solver's result, the strategy's details (done.json's ``solve``)
    and the worker state it used (None outside a study)."""

    result: SolveResult
    detail: dict = field(default_factory=dict)
    worker: Worker | None = None


def solve_run(deck: Path, options: FamilyOptions, *, strategy: str, log: str, plot: str | None,
              threads: int = 1) -> FamilyRun:
    """Solve the run deck ``deck`` (its resolved path; the current folder is the deck's, ``log`` and ``plot``
    named relative to it) by ``strategy`` (fast or family) with ``threads`` solver threads."""
    opts, detail, worker = plan(deck, options, strategy=strategy)
    opts = replace(opts, threads=threads)
    res = solve(deck.name, log=log, plot=plot, silent=True, options=opts)
    if not res.ok and opts.start is not None and not opts.fallback:
        # the continuation failed: the per-run fast strategy from zero (then FEBio's path)
        detail["correction_failed"] = res.message
        detail["correction_counters"] = [res.time_steps, res.iterations, res.rhs_evaluations, res.reformations]
        res = solve(deck.name, log=log, plot=plot, silent=True, options=replace(fallback_options(worker), threads=threads))
        res.strategy = "fast-fallback" if res.strategy == "fast" else res.strategy
    return FamilyRun(res, detail, worker)


def after_solve(run: FamilyRun, deck: Path) -> None:
    """Grow the worker's basis with a converged answer; finish the detail record."""
    res, detail, w = run.result, run.detail, run.worker
    if res is not None:     # where the time went (phase -> seconds): the benchmark's per-ingredient figures
        detail["timings"] = {k: round(v["s"], 3) for k, v in (res.timings or {}).items()}
    if res is None or not res.ok or res.displacements is None:
        return
    if w is not None:
        w.runs.add(deck.resolve().parent.name, np.asarray(res.displacements), res.node_ids)
        detail["cache"] = w.cache.stats.as_dict()


def solve_path(run: FamilyRun, strategy: str) -> str:
    """The path that produced the run's answer (done.json's ``path``): the strategy, ``fast`` where the
    family strategy had nothing to continue from, or the fallback that ran (its reason in the detail)."""
    res, detail = run.result, run.detail
    if res.strategy == "fast-fallback":
        return "fast-fallback"
    if res.strategy != "fast":
        detail["fallback_reason"] = res.fallback_reason or detail.get("correction_failed", "")
        return "exact-fallback"
    if strategy == "family" and "start" in detail:
        return "fast"      # nothing to continue from (or a bone shift): the per-run fast strategy ran
    return strategy
