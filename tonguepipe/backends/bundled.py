"""The bundled Python solver (tonguepipe.solver, docs/INTERFACES.md §4), in-process or as tonguepipe-solve.

In-process is the default: a worker imports the solver (and compiles its kernels) once and reuses them
for every run, which keeps the per-run dispatch overhead small. A timeout is enforced with SIGALRM when
the call runs in a process's main thread (joblib/loky workers and Slurm tasks); elsewhere (a thread of a
Dask worker) the run goes to a ``tonguepipe-solve`` subprocess so that it can be killed.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import sys
import threading
import time
from pathlib import Path

from tonguepipe.errors import DispatchError

from .base import SolverRun, pin_threads, thread_env
from .subproc import run_process


class _Timeout(BaseException):
    """Raised by the alarm handler; a BaseException so the solver's own `except Exception` lets it pass."""


@contextlib.contextmanager
def _alarm(seconds: float | None):
    """Raise _Timeout in the main thread after ``seconds``; yields a dict whose "fired" says if it rang.

    Code that catches everything (numba's compiler, for one, during a worker's first, cold-cache call)
    can swallow the exception; the flag lets the caller still report the run as timed out.
    """
    state = {"fired": False}
    if not seconds:
        yield state
        return

    def handler(signum, frame):
        state["fired"] = True
        raise _Timeout()

    old = signal.signal(signal.SIGALRM, handler)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield state
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


@contextlib.contextmanager
def _cwd(path: Path):
    old = os.getcwd()
    os.chdir(path)
    try:
        yield
    finally:
        os.chdir(old)


def solver_command() -> list[str]:
    """How to start the bundled solver as a program (the console script, else ``python -m``)."""
    exe = shutil.which("tonguepipe-solve") or str(Path(sys.executable).with_name("tonguepipe-solve"))
    if Path(exe).exists():
        return [exe]
    return [sys.executable, "-m", "tonguepipe.solver.cli"]


class BundledBackend:
    name = "bundled"

    def __init__(self, mode: str = "auto", plot: bool = False, strategy: str = "exact",
                 predictor: str = "none", steps: int = 2, max_ups: int = 30,
                 steps_kept: int | None = None):
        if mode not in ("auto", "inprocess", "subprocess"):
            raise DispatchError(f"bundled backend: unknown mode {mode!r} (auto, inprocess, subprocess)")
        self.mode = mode
        self.plot = plot   # write the deck's plot file beside it (run.xplt), as FEBio does
        self.strategy = strategy   # exact | fast | family, checked by backends.settings.StrategySettings
        self.predictor = predictor  # the family strategy's start guesses along its path ("none": none)
        self.steps = steps          # the family strategy's load steps from the nearest solved run
        self.max_ups = max_ups      # the family strategy's BFGS updates before a refactorisation
        self.steps_kept = steps_kept  # ... its load steps where no control switches (None: steps)

    def run(self, deck: Path, *, log: Path, timeout: float | None = None, threads: int = 1,
            strategy: str | None = None) -> SolverRun:
        """``strategy`` overrides the backend's for this run (the fixed-step retry runs FEBio's path)."""
        strategy = strategy or self.strategy
        in_main = threading.current_thread() is threading.main_thread()
        mode = self.mode
        if mode == "auto":
            mode = "inprocess" if (in_main or not timeout) else "subprocess"
        if mode == "subprocess":
            # a subprocess keeps nothing between runs: the family strategy becomes the per-run fast one
            cmd = [*solver_command(), "-i", deck.name, "-o", log.name, "-silent"]
            if strategy != "exact":
                cmd[-1:-1] = ["-strategy", "fast"]
            # tonguepipe-solve writes <deck>.xplt by default, as febio4: a study run writes one only with --plot
            cmd[-1:-1] = ["-p", deck.with_suffix(".xplt").name] if self.plot else ["-noplot"]
            sr = run_process(cmd, cwd=deck.parent, log=log, timeout=timeout, env=thread_env(threads))
            sr.path = "fast" if strategy != "exact" else "exact"
            return sr
        return self._run_inprocess(deck, log, timeout if in_main else None, threads, strategy)

    def _run_inprocess(self, deck: Path, log: Path, timeout: float | None, threads: int,
                       strategy: str = "exact") -> SolverRun:
        pin_threads(threads)
        try:
            from tonguepipe.solver.api import SolveOptions, solve
        except ImportError as exc:
            raise DispatchError(f"the bundled solver is not available ({exc})") from exc
        t0 = time.perf_counter()
        timed_out = SolverRun(log=log, returncode=-signal.SIGALRM, wall_time=0.0, timed_out=True,
                              message=f"timeout after {timeout:g} s" if timeout else "timeout", path=strategy)
        detail: dict = {}
        deck_path = deck.resolve()   # before the chdir: the family state is found from the study folder
        try:
            with _cwd(deck.parent), _alarm(timeout) as alarm:
                plot = deck.with_suffix(".xplt").name if self.plot else None
                if strategy == "exact":
                    res = solve(deck.name, log=log.name, plot=plot, silent=True, options=SolveOptions(threads=threads))
                else:
                    from tonguepipe.family.plan import FamilyOptions
                    from tonguepipe.family.solve import solve_run

                    fam = FamilyOptions(predictor=self.predictor, steps=self.steps, max_ups=self.max_ups,
                                        steps_kept=self.steps_kept)
                    run = solve_run(deck_path, fam, strategy=strategy, log=log.name, plot=plot, threads=threads)
                    res, detail = run.result, run.detail
        except _Timeout:
            timed_out.wall_time = time.perf_counter() - t0
            return timed_out
        except Exception as exc:  # a solver bug or unreadable deck: a failed run, never a dead worker
            return SolverRun(log=log, returncode=1, wall_time=time.perf_counter() - t0,
                             message=f"{type(exc).__name__}: {exc}"[:300], path=strategy)
        if alarm["fired"]:  # the alarm rang but something swallowed it: the run still overran its time
            timed_out.wall_time = time.perf_counter() - t0
            return timed_out
        path = strategy
        if strategy != "exact":
            from tonguepipe.family.solve import after_solve, solve_path

            after_solve(run, deck_path)
            path = solve_path(run, strategy)
        # the worker's peak memory so far (it only grows over a worker's runs): what a mesh density costs
        from tonguepipe.mesh.series import peak_rss_mb

        detail["peak_rss_mb"] = round(peak_rss_mb(), 1)
        counters = tuple(int(getattr(res, k, 0) or 0) for k in
                         ("time_steps", "iterations", "rhs_evaluations", "reformations"))
        return SolverRun(log=log, returncode=0 if res.ok else 1, wall_time=time.perf_counter() - t0,
                         message=str(getattr(res, "message", "") or ""), counters=counters,  # type: ignore[arg-type]
                         path=path, detail=detail or None)
