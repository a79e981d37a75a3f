"""Choosing the runs to do and handing them to a target (local, dask, slurm).

One dispatcher per study: `run_study` holds the study's lock (``<study>/.lock``) while it dispatches, so a
second `study run` (or a `harvest`) of the same study stops with "busy: held by pid N". A sliced call
(``--slice i/n``, how Slurm array tasks share a study) takes no study lock: its tasks run side by side and
each run is guarded by its own lock in the worker.
"""

from __future__ import annotations

import contextlib
import os
import time
from collections.abc import Callable
from dataclasses import replace

from tonguepipe import locks
from tonguepipe.family.schedule import family_order
from tonguepipe.studies import Study, load_study

from .resources import ClusterResources
from .runner import NOT_RUN
from .selection import RunSummary, select_tasks
from .settings import RunSettings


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


def run_study(study: str | os.PathLike | Study, settings: RunSettings | None = None, *,
              on_start: Callable[[int], None] | None = None,
              on_result: Callable[[dict], None] | None = None) -> RunSummary:
    """Run the study's missing and failed runs as ``settings`` say (:class:`RunSettings`, checked when it
    was made; default: local, 2 workers, the bundled solver along FEBio's path); returns a :class:`RunSummary`.

    ``on_start(n)`` is called once the ``n`` runs to do are chosen, before the first one starts;
    ``on_result(done_record)`` as each run finishes (progress bars live in the CLI). A study whose shared
    model changed after its runs were made is refused (StudyError), or with ``settings.runs.new_model`` has
    its runs redone on the new model (:func:`study_on_its_model`). Holds the study's lock unless the
    selection is a slice.
    """
    settings = settings or RunSettings()
    st = study if isinstance(study, Study) else load_study(study)
    hold = locks.hold(st.files.lock, f"study {st.name}") if settings.runs.slice_ is None else contextlib.nullcontext()
    with hold:
        st = study_on_its_model(st, new_model=settings.runs.new_model)
        return dispatch_runs(st, settings, on_start=on_start, on_result=on_result)


def dispatch_runs(st: Study, settings: RunSettings, *, on_start: Callable[[int], None] | None = None,
                  on_result: Callable[[dict], None] | None = None) -> RunSummary:
    """:func:`run_study` on a study already held (its lock taken, unless a slice) and checked against its model."""
    target, solve, sel = settings.target, settings.solve, settings.runs
    if target.name == "slurm":
        from .slurm import submit_array

        return submit_array(st, settings)
    if solve.backend == "febio":  # fail before any worker starts if the binary is missing
        from tonguepipe.backends.febio import find_febio

        exe = find_febio(solve.executable)
        if target.name == "local":
            # Local workers get the binary found here: loky reuses worker processes, whose environment
            # (PATH, TONGUEPIPE_FEBIO) may predate this call. Remote (Dask) workers look it up themselves.
            solve = replace(solve, executable=exe)
    tasks = select_tasks(st, solve, force=sel.force, slice_=sel.slice_, archive=settings.archive,
                         run_ids=sel.run_ids)
    if solve.strategy.name == "family":
        tasks = family_order(st, tasks)
    summary = RunSummary(total=len(set(st.run_ids)), selected=len(tasks))
    summary.skipped = summary.total - len(tasks) if sel.whole else 0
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

    if target.name == "dask":
        from .dask_cluster import _distributed

        _distributed()  # a missing extra is one line, before anything starts
    if on_start is not None:
        on_start(len(tasks))
    jobs, threads = settings.jobs, solve.threads
    if tasks:
        if target.name == "local":
            from .local import run_local

            run_local(tasks, jobs=jobs, threads=threads, on_result=collect)
        else:
            from .dask_cluster import run_dask

            slurm = None
            if target.cluster == "slurm":
                from .slurm import job_name

                per_worker = -(-len(tasks) // max(1, jobs))
                res = (target.resources or ClusterResources()).resolve(st, per_worker, timeout=solve.timeout,
                                                                       threads=threads)
                slurm = {"name": job_name(st, "-dask"), "resources": res,
                         "log_dir": st.files.slurm.resolve() / "dask"}
                summary.resources = res
            run_dask(tasks, scheduler=target.scheduler, jobs=jobs, threads=threads, on_result=collect,
                     cluster=target.cluster or "local", slurm=slurm)
    summary.wall_time = time.perf_counter() - t0
    return summary
