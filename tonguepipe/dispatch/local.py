"""Local target: joblib worker processes (loky), one solver thread per worker unless told otherwise.

Workers die with their dispatcher: each worker watches its parent and, once it is gone (kill -9 of
`study run`), kills the solver it is running and exits, so an orphaned pool never keeps solving (and an
immediate rerun is not a second, concurrent run).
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

    par = Parallel(n_jobs=min(jobs, len(tasks)), backend="loky", return_as="generator_unordered",
                   batch_size=1, pre_dispatch="2*n_jobs")
    me = os.getpid()
    for rec in par(delayed(run_in_worker)(t, me) for t in tasks):
        on_result(rec)


def run_in_worker(task: RunTask, dispatcher: int) -> dict:
    """:func:`execute_run` in a pool worker, which first starts watching the dispatcher (once per worker)."""
    if not _watching and os.getppid() == dispatcher:  # watch only a parent we can see
        _watching.append(dispatcher)
        threading.Thread(target=_watch, args=(dispatcher,), name="tonguepipe-parent-watch", daemon=True).start()
    return execute_run(task)


def _watch(dispatcher: int) -> None:
    """Exit this worker (and kill its solver subprocess) as soon as ``dispatcher`` is no longer its parent."""
    from tonguepipe.backends.subproc import kill_running

    while os.getppid() == dispatcher:
        time.sleep(WATCH_INTERVAL)
    kill_running()
    os._exit(70)
