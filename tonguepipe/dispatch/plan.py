"""Choosing the runs to do and handing them to a target (local, dask, slurm).

One dispatcher per study: `run_study` holds the study's lock (``<study>/.lock``) while it dispatches, so a
second `study run` (or a `harvest`) of the same study stops with "busy: held by pid N". A sliced call
(``--slice i/n``, how Slurm array tasks share a study) takes no study lock: its tasks run side by side and
each run is guarded by its own lock in the worker.
"""

from __future__ import annotations

import contextlib
import math
import os
import time
from collections.abc import Callable, Sequence

from tonguepipe import locks
from tonguepipe.errors import UsageError
from tonguepipe.family.schedule import family_order
from tonguepipe.studies import Study, load_study

from .resources import ClusterResources
from .runner import NOT_RUN
from .selection import RunSummary, parse_slice, select_tasks

TARGETS = ("local", "dask", "slurm")
#: The longest --timeout accepted (seconds, 30 days): beyond it the solver's clocks overflow, and no run of
#: a study is meant to take longer (issue 26).
MAX_TIMEOUT = 30 * 86400.0


def study_on_its_model(st: Study, *, new_model: bool = False) -> Study:
    """The study, checked against its shared model: StudyError if the model changed after the runs were made
    (:meth:`Study.check_model`), or, with ``new_model``, the study with its runs redone on the new model
    (new run ids, old answers removed: :func:`tonguepipe.studies.create.adopt_new_model`). Hold the study's
    lock for ``new_model``."""
    if not new_model:
        st.check_model()
        return st
    if not st.model_changes():
        return st
    from tonguepipe.studies.create import adopt_new_model

    adopt_new_model(st)
    return load_study(st.folder)


def check_options(*, timeout: float | None, jobs: int, threads: int, target: str = "local",
                  backend: str = "bundled", scheduler: str | None = None, cluster: str | None = None,
                  strategy: str = "exact") -> None:
    """Every option checked before any work (or progress bar) starts; :class:`UsageError` on the first bad one."""
    from tonguepipe.backends import BACKENDS
    from tonguepipe.family import STRATEGIES

    if strategy not in STRATEGIES:
        raise UsageError(f"unknown strategy {strategy!r}; known: {', '.join(STRATEGIES)}")
    if strategy != "exact" and backend != "bundled":
        raise UsageError(f"--strategy {strategy} needs the bundled solver (FEBio runs its own path): "
                         "use --backend bundled or --strategy exact")

    from .dask_cluster import CLUSTERS, check_scheduler

    if target not in TARGETS:
        raise UsageError(f"unknown target {target!r}; known: {', '.join(TARGETS)}")
    if backend not in BACKENDS:
        raise UsageError(f"unknown backend {backend!r}; known: {', '.join(BACKENDS)}")
    if timeout is not None and not (isinstance(timeout, int | float) and math.isfinite(timeout) and timeout > 0):
        shown = f"{timeout:g}" if isinstance(timeout, int | float) else repr(timeout)
        raise UsageError(f"--timeout {shown}: must be a positive number of seconds per solver attempt")
    if timeout is not None and timeout > MAX_TIMEOUT:
        raise UsageError(f"--timeout {timeout:g}: at most {MAX_TIMEOUT:g} s (30 days) per solver attempt")
    if int(jobs) < 1:
        raise UsageError(f"--jobs {jobs}: need at least 1 worker")
    if int(threads) < 1:
        raise UsageError(f"--threads {threads}: need at least 1 thread per worker")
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
    new_model: bool = False,
) -> RunSummary:
    """Run the study's missing and failed runs on ``target``; returns a :class:`RunSummary`.

    ``on_start(n)`` is called once the options are checked and the ``n`` runs to do are chosen, before the
    first one starts; ``on_result(done_record)`` as each run finishes (progress bars live in the CLI).
    ``archive``: each worker moves its run's final arrays to final.npz and gzips the logs as the run
    ends (harvest does it otherwise). Slurm: ``resources`` (time, memory, partition, ...) per array task,
    ``harvest_job`` submits the dependent harvest job; Dask: ``cluster="slurm"`` gets workers from Slurm.
    A study whose shared model changed after its runs were made is refused (StudyError), or with
    ``new_model`` has its runs redone on the new model (:func:`study_on_its_model`).
    """
    check_options(target=target, backend=backend, timeout=timeout, threads=threads, jobs=array_size or jobs,
                  scheduler=scheduler, cluster=cluster, strategy=strategy_of(backend_options))
    st = study if isinstance(study, Study) else load_study(study)
    sl = parse_slice(slice_) if isinstance(slice_, str) or slice_ is None else slice_
    if new_model and sl is not None:
        raise UsageError("--new-model redoes the whole study: not with --slice")
    hold = locks.hold(st.files.lock, f"study {st.name}") if sl is None else contextlib.nullcontext()
    with hold:
        st = study_on_its_model(st, new_model=new_model)
        return _dispatch(st, target=target, jobs=jobs, backend=backend, backend_options=backend_options,
                         timeout=timeout, threads=threads, force=force, sl=sl, run_ids=run_ids, scheduler=scheduler,
                         cluster=cluster, resources=resources, submit=submit, harvest_job=harvest_job,
                         array_size=array_size, archive=archive, on_start=on_start, on_result=on_result)


def _dispatch(st: Study, *, target, jobs, backend, backend_options, timeout, threads, force, sl, run_ids, scheduler,
              cluster, resources, submit, harvest_job, array_size, archive, on_start, on_result) -> RunSummary:
    if target == "slurm":
        from .slurm import submit_array

        return submit_array(st, jobs=array_size or jobs, backend=backend, timeout=timeout, threads=threads,
                            force=force, submit=submit, resources=resources, harvest=harvest_job,
                            plot=bool((backend_options or {}).get("plot")), strategy=strategy_of(backend_options))
    if backend == "febio":  # fail before any worker starts if the binary is missing
        from tonguepipe.backends.febio import find_febio

        exe = find_febio((backend_options or {}).get("executable"))
        if target == "local":
            # Local workers get the binary found here: loky reuses worker processes, whose environment
            # (PATH, TONGUEPIPE_FEBIO) may predate this call. Remote (Dask) workers look it up themselves.
            backend_options = {**(backend_options or {}), "executable": exe}
    tasks = select_tasks(st, force=force, slice_=sl, backend=backend, backend_options=backend_options,
                         timeout=timeout, threads=threads, archive=archive, run_ids=run_ids)
    if strategy_of(backend_options) == "family":
        tasks = family_order(st, tasks)
    summary = RunSummary(total=len(set(st.run_ids)), selected=len(tasks))
    summary.skipped = summary.total - len(tasks) if sl is None and run_ids is None else 0
    t0 = time.perf_counter()

    def collect(rec: dict) -> None:
        summary.records.append(rec)
        if rec["status"] == "ok":
            summary.ok += 1
        elif rec["status"] in NOT_RUN:  # another process held the run, or finished it meanwhile
            summary.skipped += 1
            summary.busy += rec["status"] == "busy"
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
                from .slurm import job_name

                per_worker = -(-len(tasks) // max(1, jobs))
                res = (resources or ClusterResources()).resolve(st, per_worker, timeout=timeout, threads=threads)
                slurm = {"name": job_name(st, "-dask"), "resources": res,
                         "log_dir": st.files.slurm.resolve() / "dask"}
                summary.resources = res
            run_dask(tasks, scheduler=scheduler, jobs=jobs, threads=threads, on_result=collect,
                     cluster=cluster or "local", slurm=slurm)
    summary.wall_time = time.perf_counter() - t0
    return summary


def strategy_of(backend_options: dict | None) -> str:
    """The solve strategy a dispatch's backend options ask for (default: FEBio's path)."""
    return str((backend_options or {}).get("strategy", "exact"))

