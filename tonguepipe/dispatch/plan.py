"""Choosing the runs to do and handing them to a target.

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
from collections.abc import Callable
from dataclasses import dataclass, field

from tonguepipe import locks
from tonguepipe.errors import DispatchError
from tonguepipe.studies import Study, load_study

from .runner import NOT_RUN, RunTask

TARGETS = ("local", "dask", "slurm")


@dataclass
class RunSummary:
    """The outcome of one `study run` call: counts, failures (run_id -> reason) and wall time (s)."""

    total: int
    selected: int
    ok: int = 0
    failed: int = 0
    skipped: int = 0
    wall_time: float = 0.0
    failures: dict[str, str] = field(default_factory=dict)
    busy: int = 0  # of the skipped: held by another process when their turn came
    script: str | None = None
    job_id: str | None = None
    records: list[dict] = field(default_factory=list)


def parse_slice(text: str | None) -> tuple[int, int] | None:
    """'3/8' -> (3, 8); None stays None. :class:`DispatchError` on a malformed slice."""
    if text is None:
        return None
    try:
        i, n = (int(x) for x in str(text).split("/"))
    except ValueError:
        raise DispatchError(f"slice {text!r}: write it as i/n, e.g. 0/4") from None
    if n < 1 or not 0 <= i < n:
        raise DispatchError(f"slice {text!r}: need 0 <= i < n")
    return i, n


def select_tasks(st: Study, *, force: bool = False, slice_: tuple[int, int] | None = None,
                 backend: str = "bundled", backend_options: dict | None = None, timeout: float | None = None,
                 threads: int = 1, only_failed: bool = False, archive: bool = True) -> list[RunTask]:
    """The runs to dispatch: each unique run id once, unfinished or failed ones (all with ``force``)."""
    seen, tasks = set(), []
    for k, rid in enumerate(st.run_ids):
        if rid in seen:
            continue
        seen.add(rid)
        if slice_ is not None and k % slice_[1] != slice_[0]:
            continue
        run = st.run(rid)
        stamp = run.done_stamp()
        done = run.read_done() if stamp else None
        if not force:
            if done is not None and done.get("status") == "ok":
                continue
            if only_failed and done is None:
                continue
        tasks.append(RunTask(run_dir=str(run.folder.resolve()), run_id=rid, backend=backend,
                             backend_options=tuple(sorted((backend_options or {}).items())), timeout=timeout,
                             threads=threads, archive=archive, seen=stamp))
    return tasks


def check_options(*, timeout: float | None, jobs: int, threads: int) -> None:
    """DispatchError unless the timeout is a positive number of seconds and jobs/threads are >= 1."""
    if timeout is not None and not (isinstance(timeout, int | float) and math.isfinite(timeout) and timeout > 0):
        raise DispatchError(f"--timeout {timeout!r}: give a positive number of seconds per solver attempt")
    if int(jobs) < 1:
        raise DispatchError(f"--jobs {jobs}: need at least 1 worker")
    if int(threads) < 1:
        raise DispatchError(f"--threads {threads}: need at least 1 thread per worker")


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
    scheduler: str | None = None,
    submit: bool = True,
    array_size: int | None = None,
    archive: bool = True,
    on_result: Callable[[dict], None] | None = None,
) -> RunSummary:
    """Run the study's missing and failed runs on ``target``; returns a :class:`RunSummary`.

    ``on_result(done_record)`` is called as each run finishes (progress bars live in the CLI).
    ``archive``: each worker moves its run's final arrays to final.npz and gzips the logs as the run
    ends (harvest does it otherwise).
    """
    if target not in TARGETS:
        raise DispatchError(f"unknown target {target!r}; known: {', '.join(TARGETS)}")
    check_options(timeout=timeout, jobs=array_size or jobs, threads=threads)
    st = study if isinstance(study, Study) else load_study(study)
    sl = parse_slice(slice_) if isinstance(slice_, str) or slice_ is None else slice_
    hold = locks.hold(st.files.lock, f"study {st.name}") if sl is None else contextlib.nullcontext()
    with hold:
        return _dispatch(st, target=target, jobs=jobs, backend=backend, backend_options=backend_options,
                         timeout=timeout, threads=threads, force=force, sl=sl, scheduler=scheduler, submit=submit,
                         array_size=array_size, archive=archive, on_result=on_result)


def _dispatch(st: Study, *, target, jobs, backend, backend_options, timeout, threads, force, sl, scheduler, submit,
              array_size, archive, on_result) -> RunSummary:
    if target == "slurm":
        from .slurm import submit_array

        return submit_array(st, jobs=array_size or jobs, backend=backend, timeout=timeout, threads=threads,
                            force=force, submit=submit)
    if backend == "febio":  # fail before any worker starts if the binary is missing
        from tonguepipe.backends.febio import find_febio

        exe = find_febio((backend_options or {}).get("executable"))
        if target == "local":
            # Local workers get the binary found here: loky reuses worker processes, whose environment
            # (PATH, TONGUEPIPE_FEBIO) may predate this call. Remote (Dask) workers look it up themselves.
            backend_options = {**(backend_options or {}), "executable": exe}
    tasks = select_tasks(st, force=force, slice_=sl, backend=backend, backend_options=backend_options,
                         timeout=timeout, threads=threads, archive=archive)
    summary = RunSummary(total=len(set(st.run_ids)), selected=len(tasks))
    summary.skipped = summary.total - len(tasks) if sl is None else 0
    t0 = time.perf_counter()

    def collect(rec: dict) -> None:
        summary.records.append(rec)
        if rec["status"] == "ok":
            summary.ok += 1
        elif rec["status"] in NOT_RUN:
            summary.skipped += 1
            summary.busy += rec["status"] == "busy"
        else:
            summary.failed += 1
            summary.failures[rec["run_id"]] = rec["reason"]
        if on_result is not None:
            on_result(rec)

    if tasks:
        if target == "local":
            from .local import run_local

            run_local(tasks, jobs=jobs, threads=threads, on_result=collect)
        else:
            from .dask_cluster import run_dask

            run_dask(tasks, scheduler=scheduler, jobs=jobs, threads=threads, on_result=collect)
    summary.wall_time = time.perf_counter() - t0
    return summary
