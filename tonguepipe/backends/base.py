"""One interface for every solver: (deck, work folder, timeout) -> a :class:`SolverRun`.

A backend runs a deck in its folder (the working directory, so a deck's relative ``from=`` paths resolve
the way FEBio resolves them) and writes the FEBio-format log next to it. It reports what it saw: exit
code, whether it timed out, wall time and, when the solver tells it in-process, counters and a message.
Judging the run (ok / failed and why) from the log is the dispatcher's job, the same for all backends.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

THREAD_VARIABLES = ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS", "NUMBA_NUM_THREADS")


@dataclass
class SolverRun:
    """What a backend saw. returncode: the process's (or 0/1 in-process; negative = killed by a signal).
    counters: (time steps, iterations, RHS evaluations, reformations) if the solver reported them."""

    log: Path
    returncode: int
    wall_time: float
    timed_out: bool = False
    message: str = ""
    counters: tuple[int, int, int, int] | None = None
    #: which solution path produced the answer (bundled: exact | fast | family | fast-fallback | exact-fallback; febio: exact)
    path: str = "exact"
    #: what the path did (the family strategy: predictor, basis size, prediction error, cache use)
    detail: dict | None = None


class Backend(Protocol):
    name: str

    def run(self, deck: Path, *, log: Path, timeout: float | None = None, threads: int = 1,
            strategy: str | None = None) -> SolverRun: ...


def thread_env(threads: int, base: dict | None = None) -> dict[str, str]:
    """An environment with every solver thread pool pinned to ``threads`` (set explicitly, never inherited)."""
    env = dict(os.environ if base is None else base)
    for var in THREAD_VARIABLES:
        env[var] = str(int(threads))
    return env


def pin_threads(threads: int) -> None:
    """Pin this process's thread pools: the variables for libraries loaded afterwards, and numba's live
    setting if numba is already loaded (changing NUMBA_NUM_THREADS after its threads started is an error)."""
    import sys

    numba = sys.modules.get("numba")
    for var in THREAD_VARIABLES:
        if var == "NUMBA_NUM_THREADS" and numba is not None:
            continue
        os.environ[var] = str(int(threads))
    if numba is not None:
        try:
            numba.set_num_threads(max(1, min(int(threads), numba.config.NUMBA_NUM_THREADS)))
        except (AttributeError, ValueError, RuntimeError):
            pass
