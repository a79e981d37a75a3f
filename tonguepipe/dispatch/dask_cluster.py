"""Dask target: a dask.distributed scheduler at an address, a LocalCluster over loopback, or workers
started as Slurm jobs by dask-jobqueue's SLURMCluster (``--cluster slurm``).

Dask is an optional extra (``pip install 'tonguepipe[dask]'``); without it the target says so in one line.
dask-jobqueue reads its usual configuration (``~/.config/dask/jobqueue.yaml``: interface, local directory,
job directives); the options given here (time, memory, partition, account, sbatch options) override it.
"""

from __future__ import annotations

import contextlib
import os
import re
import shlex
import sys
from collections.abc import Callable
from pathlib import Path

from tonguepipe.backends.base import THREAD_VARIABLES, pin_threads
from tonguepipe.errors import DispatchError, UsageError

from .resources import directive_value
from .runner import RunTask, execute_run

CLUSTERS = ("local", "slurm")
_ADDRESS = re.compile(r"^(?:(?:tcp|tls|ws|wss|ucx|inproc)://)?(?:\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9_.-]+)(?::\d{1,5})?/?$")
INSTALL_HINT = "install the dask extra: pip install 'tonguepipe[dask]'"


def check_scheduler(address: str) -> str:
    """A scheduler address as Dask takes it (tcp://host:8786, tls://..., host:8786); UsageError otherwise."""
    if not _ADDRESS.match(address.strip()):
        raise UsageError(f"--scheduler {address!r}: not a Dask scheduler address; write it as tcp://host:8786")
    return address.strip()


def _distributed():
    try:
        import distributed
    except ImportError:
        raise DispatchError(f"the dask target needs dask.distributed, which is not installed; {INSTALL_HINT}") from None
    return distributed


def slurm_cluster(*, name: str, jobs: int, threads: int, resources: dict, log_dir: Path):
    """A dask-jobqueue SLURMCluster of ``jobs`` Slurm jobs, one worker each running one run at a time
    with ``threads`` solver threads, asking Slurm for ``resources`` (see :mod:`.resources`)."""
    try:
        from dask_jobqueue import SLURMCluster
    except ImportError:
        raise DispatchError(f"--cluster slurm needs dask-jobqueue, which is not installed; {INSTALL_HINT}") from None
    worker_args = []
    if resources["time_s"] >= 1200:
        # retire a worker before Slurm's time limit kills it mid-run; adapt() below starts its successor
        worker_args = ["--lifetime", f"{resources['time_s'] - 240}s", "--lifetime-stagger", "60s"]
    log_dir.mkdir(parents=True, exist_ok=True)
    logs = [f"--output={directive_value(str(log_dir / 'worker-%j.out'), 'log folder')}",
            f"--error={directive_value(str(log_dir / 'worker-%j.err'), 'log folder')}"]
    cluster = SLURMCluster(
        cores=1, processes=1, job_cpu=int(threads), memory=f"{int(resources['mem_mb'])}MiB",
        walltime=resources["time"], queue=resources.get("partition"), account=resources.get("account"),
        job_extra_directives=[*logs, *resources.get("sbatch_opts", ())],
        job_script_prologue=[f"export {v}={int(threads)}" for v in THREAD_VARIABLES],
        worker_extra_args=worker_args, log_directory=None, python=shlex.quote(sys.executable), job_name=name,
    )
    try:
        _check_worker_job(cluster.job_script(), log_dir / "worker.sh")
    except BaseException:
        cluster.close()
        raise
    cluster.adapt(minimum_jobs=int(jobs), maximum_jobs=int(jobs))
    return cluster


def _check_worker_job(text: str, path: Path) -> None:
    """Ask sbatch whether it would take the worker job (``--test-only`` submits nothing): a directive it
    rejects or resources no node has fail here, in one line, instead of Dask waiting for workers forever."""
    from .slurm import sbatch_test

    path.write_text(text)
    sbatch_test(path, "the Dask worker job")


@contextlib.contextmanager
def dask_client(scheduler: str | None, *, jobs: int, threads: int, connect_timeout: float | None = None,
                cluster: str = "local", slurm: dict | None = None):
    """A Client on ``scheduler`` (e.g. tcp://host:8786), on Slurm workers (``cluster="slurm"``, with
    ``slurm`` = dict(name, resources, log_dir)), or on a fresh LocalCluster of ``jobs`` worker processes with
    one thread each, listening on 127.0.0.1 only. The connect timeout (s) defaults to
    $TONGUEPIPE_DASK_TIMEOUT or 10."""
    _distributed()
    from distributed import Client, LocalCluster

    if connect_timeout is None:
        connect_timeout = float(os.environ.get("TONGUEPIPE_DASK_TIMEOUT", "10"))

    if scheduler:
        try:
            client = Client(check_scheduler(scheduler), timeout=f"{connect_timeout}s")
        except (OSError, TimeoutError, ValueError) as exc:
            raise DispatchError(f"Dask scheduler {scheduler} is unreachable ({type(exc).__name__}: {exc})") from None
        try:
            yield client
        finally:
            client.close()
        return
    pin_threads(threads)
    if cluster == "slurm":
        cl = slurm_cluster(jobs=jobs, threads=threads, **(slurm or {}))
    else:
        env = {v: str(threads) for v in THREAD_VARIABLES}
        cl = LocalCluster(n_workers=jobs, threads_per_worker=1, processes=True, host="127.0.0.1",
                          dashboard_address=None, env=env)
    try:
        client = Client(cl)
        try:
            yield client
        finally:
            client.close()
    finally:
        cl.close()


def run_dask(tasks: list[RunTask], *, scheduler: str | None, jobs: int, threads: int,
             on_result: Callable[[dict], None], cluster: str = "local", slurm: dict | None = None) -> None:
    """Run ``tasks`` on Dask workers, reporting each as it ends. A task whose worker died (a segfault in
    the solver, a node lost) is reported failed and keeps no verdict, so the next `study run` redoes it."""
    with dask_client(scheduler, jobs=jobs, threads=threads, cluster=cluster, slurm=slurm) as client:
        from distributed import as_completed

        # pure=False: a forced rerun of the same task must run again, not come from Dask's cache
        futures = {client.submit(execute_run, t, key=f"run-{t.run_id}-{id(t)}", pure=False): t for t in tasks}
        for fut in as_completed(futures):
            try:
                rec = fut.result()
            except Exception as exc:  # KilledWorker, CommClosedError: the run has no verdict
                rec = {"run_id": futures[fut].run_id, "status": "failed",
                       "reason": f"dask worker lost ({type(exc).__name__}: {exc})"[:300]}
            on_result(rec)
