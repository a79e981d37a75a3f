"""Local target: joblib worker processes (loky), one solver thread per worker unless told otherwise.

Workers die with their dispatcher: the kernel kills each worker the moment its dispatcher dies
(``PR_SET_PDEATHSIG``, set as the worker takes its first run: a worker busy in compiled code that holds the
GIL cannot delay it), a worker checks its dispatcher is alive before it starts each run, and a watcher
thread kills a solver subprocess still running. So an orphaned pool never starts or finishes a run after
kill -9 of `study run`, and an immediate rerun solves everything itself (issue 26).
"""

from __future__ import annotations

import os
import threading
import time
from collections.abc import Callable

from tonguepipe.backends.base import pin_threads

from .runner import RunTask, execute_run

#: Seconds between a worker's looks at its parent.
WATCH_INTERVAL = 0.5
_watching: list[int] = []  # the dispatcher pid this worker process watches (at most one)


def run_local(tasks: list[RunTask], *, jobs: int, threads: int, on_result: Callable[[dict], None]) -> None:
    """Run ``tasks`` on ``jobs`` processes (in this process when jobs == 1), reporting each as it ends."""
    # Pin before the pool starts: loky workers inherit the environment, and BLAS/MKL/numba read it
    # when they load.
    pin_threads(threads)
    if jobs <= 1 or len(tasks) == 1:
        for t in tasks:
            on_result(execute_run(t))
        return
    from joblib import Parallel, delayed

    me = os.getpid()
    # loky starts its workers from the thread that submits (this one); the death signal follows that thread,
    # so it is asked for only when that thread lives as long as the process (the main thread)
    tie = threading.current_thread() is threading.main_thread()
    par = Parallel(n_jobs=min(jobs, len(tasks)), backend="loky", return_as="generator_unordered",
                   batch_size=1, pre_dispatch="2*n_jobs", initializer=start_worker, initargs=(me, tie))
    for rec in par(delayed(run_in_worker)(t, me, tie) for t in tasks):
        on_result(rec)


def run_in_worker(task: RunTask, dispatcher: int, tie: bool = False) -> dict:
    """:func:`execute_run` in a pool worker, which first ties its life to the dispatcher's (once per worker)
    and, before every run, checks the dispatcher is still there (else it exits without starting the run)."""
    if os.getppid() != dispatcher:
        # the dispatcher is gone: this task was still queued in the pipe when it died (kill -9 before the
        # workers started), so nothing may be solved from it
        os._exit(70)
    start_worker(dispatcher, tie)
    return execute_run(task)


def start_worker(dispatcher: int, tie: bool) -> None:
    """A pool worker's start (loky's initializer, before it takes any task; again, harmlessly, per run): tie
    its life to the dispatcher's, once, or exit at once if the dispatcher is already gone."""
    if os.getppid() != dispatcher:
        os._exit(70)
    if not _watching:
        _watching.append(dispatcher)
        if tie:
            die_with_parent()
        threading.Thread(target=_watch, args=(dispatcher,), name="tonguepipe-parent-watch", daemon=True).start()
        if os.getppid() != dispatcher:  # it died between the first look and the death signal
            os._exit(70)


def die_with_parent() -> None:
    """Ask Linux to SIGKILL this process when its parent dies (no-op elsewhere)."""
    from tonguepipe.backends.subproc import set_parent_death_signal

    set_parent_death_signal()


def _watch(dispatcher: int) -> None:
    """Exit this worker (and kill its solver subprocess) as soon as ``dispatcher`` is no longer its parent."""
    from tonguepipe.backends.subproc import kill_running

    while os.getppid() == dispatcher:
        time.sleep(WATCH_INTERVAL)
    kill_running()
    os._exit(70)
