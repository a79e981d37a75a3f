"""Local target: joblib worker processes (loky), one solver thread per worker unless told otherwise."""

from __future__ import annotations

from collections.abc import Callable

from tonguepipe.backends.base import pin_threads

from .runner import RunTask, execute_run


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
    for rec in par(delayed(execute_run)(t) for t in tasks):
        on_result(rec)
