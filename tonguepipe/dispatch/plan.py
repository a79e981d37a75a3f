"""Choosing the runs to do and handing them to a target (local, dask, slurm)."""

from __future__ import annotations

import os
import time
from collections.abc import Callable, Sequence

from tonguepipe.errors import UsageError
from tonguepipe.studies import Study, load_study

from .resources import ClusterResources
from .selection import RunSummary, parse_slice, select_tasks

TARGETS = ("local", "dask", "slurm")


def check_options(*, target: str, backend: str, timeout: float | None, threads: int, jobs: int,
                  scheduler: str | None, cluster: str | None) -> None:
    """Every option checked before any work (or progress bar) starts; :class:`UsageError` on the first bad one."""
    from tonguepipe.backends import BACKENDS

    from .dask_cluster import CLUSTERS, check_scheduler

    if target not in TARGETS:
        raise UsageError(f"unknown target {target!r}; known: {', '.join(TARGETS)}")
    if backend not in BACKENDS:
        raise UsageError(f"unknown backend {backend!r}; known: {', '.join(BACKENDS)}")
    if timeout is not None and not timeout > 0:
        raise UsageError(f"--timeout {timeout:g}: must be a positive number of seconds")
    if threads < 1 or jobs < 1:
        raise UsageError("--threads and --jobs must be at least 1")
    if cluster is not None and cluster not in CLUSTERS:
        raise UsageError(f"unknown cluster {cluster!r}; known: {', '.join(CLUSTERS)}")
    if cluster == "slurm" and target != "dask":
        raise UsageError("--cluster slurm goes with --target dask (for a job array use --target slurm)")
    if scheduler is not None:
        if target != "dask":
            raise UsageError("--scheduler goes with --target dask")
        if cluster == "slurm":
            raise UsageError("give either --scheduler (an existing Dask scheduler) or --cluster slurm, not both")
        check_scheduler(scheduler)


def run_study(
    study: str | os.PathLike | Study,
    *,
    target: str = "local",
    jobs: int = 2,
    backend: str = "bundled",
    backend_options: dict | None = None,
    timeout: float | None = None,
    threads: int = 1,
    force: bool = False,
    slice_: str | tuple[int, int] | None = None,
    run_ids: Sequence[str] | None = None,
    scheduler: str | None = None,
    cluster: str | None = None,
    resources: ClusterResources | None = None,
    submit: bool = True,
    harvest_job: bool = True,
    array_size: int | None = None,
    archive: bool = True,
    on_start: Callable[[int], None] | None = None,
    on_result: Callable[[dict], None] | None = None,
) -> RunSummary:
    """Run the study's missing and failed runs on ``target``; returns a :class:`RunSummary`.

    ``on_start(n)`` is called once the options are checked and the ``n`` runs to do are chosen, before the
    first one starts; ``on_result(done_record)`` as each run finishes (progress bars live in the CLI).
    ``archive``: each worker moves its run's final arrays to final.npz and gzips the logs as the run
    ends (harvest does it otherwise). Slurm: ``resources`` (time, memory, partition, ...) per array task,
    ``harvest_job`` submits the dependent harvest job; Dask: ``cluster="slurm"`` gets workers from Slurm.
    """
    check_options(target=target, backend=backend, timeout=timeout, threads=threads, jobs=array_size or jobs,
                  scheduler=scheduler, cluster=cluster)
    st = study if isinstance(study, Study) else load_study(study)
    if target == "slurm":
        from .slurm import submit_array

        return submit_array(st, jobs=array_size or jobs, backend=backend, timeout=timeout, threads=threads,
                            force=force, submit=submit, resources=resources, harvest=harvest_job,
                            plot=bool((backend_options or {}).get("plot")))
    if backend == "febio":  # fail before any worker starts if the binary is missing
        from tonguepipe.backends.febio import find_febio

        exe = find_febio((backend_options or {}).get("executable"))
        if target == "local":
            # Local workers get the binary found here: loky reuses worker processes, whose environment
            # (PATH, TONGUEPIPE_FEBIO) may predate this call. Remote (Dask) workers look it up themselves.
            backend_options = {**(backend_options or {}), "executable": exe}
    sl = parse_slice(slice_) if isinstance(slice_, str) or slice_ is None else slice_
    tasks = select_tasks(st, force=force, slice_=sl, backend=backend, backend_options=backend_options,
                         timeout=timeout, threads=threads, archive=archive, run_ids=run_ids)
    summary = RunSummary(total=len(set(st.run_ids)), selected=len(tasks))
    summary.skipped = summary.total - len(tasks) if sl is None and run_ids is None else 0
    t0 = time.perf_counter()

    def collect(rec: dict) -> None:
        summary.records.append(rec)
        if rec["status"] == "ok":
            summary.ok += 1
        else:
            summary.failed += 1
            summary.failures[rec["run_id"]] = rec["reason"]
        if on_result is not None:
            on_result(rec)

    if target == "dask":
        from .dask_cluster import _distributed

        _distributed()  # a missing extra is one line, before anything starts
    if on_start is not None:
        on_start(len(tasks))
    if tasks:
        if target == "local":
            from .local import run_local

            run_local(tasks, jobs=jobs, threads=threads, on_result=collect)
        else:
            from .dask_cluster import run_dask

            slurm = None
            if cluster == "slurm":
                from .slurm import SLURM_DIR, job_name

                per_worker = -(-len(tasks) // max(1, jobs))
                res = (resources or ClusterResources()).resolve(st, per_worker, timeout=timeout, threads=threads)
                slurm = {"name": job_name(st, "-dask"), "resources": res,
                         "log_dir": st.folder.resolve() / SLURM_DIR / "dask"}
                summary.resources = res
            run_dask(tasks, scheduler=scheduler, jobs=jobs, threads=threads, on_result=collect,
                     cluster=cluster or "local", slurm=slurm)
    summary.wall_time = time.perf_counter() - t0
    return summary
