"""Dask target: a dask.distributed scheduler at an address, or a LocalCluster over loopback."""

from __future__ import annotations

import contextlib
import os
from collections.abc import Callable

from tonguepipe.backends.base import THREAD_VARIABLES, pin_threads
from tonguepipe.errors import DispatchError

from .runner import RunTask, execute_run


@contextlib.contextmanager
def dask_client(scheduler: str | None, *, jobs: int, threads: int, connect_timeout: float | None = None):
    """A Client on ``scheduler`` (e.g. tcp://host:8786), or on a fresh LocalCluster of ``jobs`` worker
    processes with one thread each, listening on 127.0.0.1 only. The connect timeout (s) defaults to
    $TONGUEPIPE_DASK_TIMEOUT or 10."""
    from distributed import Client, LocalCluster

    if connect_timeout is None:
        connect_timeout = float(os.environ.get("TONGUEPIPE_DASK_TIMEOUT", "10"))

    if scheduler:
        try:
            client = Client(scheduler, timeout=f"{connect_timeout}s")
        except (OSError, TimeoutError) as exc:
            raise DispatchError(f"Dask scheduler {scheduler} is unreachable ({type(exc).__name__}: {exc})") from None
        try:
            yield client
        finally:
            client.close()
        return
    pin_threads(threads)
    env = {v: str(threads) for v in THREAD_VARIABLES}
    cluster = LocalCluster(n_workers=jobs, threads_per_worker=1, processes=True, host="127.0.0.1",
                           dashboard_address=None, env=env)
    try:
        client = Client(cluster)
        try:
            yield client
        finally:
            client.close()
    finally:
        cluster.close()


def run_dask(tasks: list[RunTask], *, scheduler: str | None, jobs: int, threads: int,
             on_result: Callable[[dict], None]) -> None:
    from distributed import as_completed

    with dask_client(scheduler, jobs=jobs, threads=threads) as client:
        # pure=False: a forced rerun of the same task must run again, not come from Dask's cache
        futures = [client.submit(execute_run, t, key=f"run-{t.run_id}-{id(t)}", pure=False) for t in tasks]
        for fut in as_completed(futures):
            on_result(fut.result())
