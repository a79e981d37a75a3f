"""Choosing the runs to do and handing them to a target."""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field

from tonguepipe.errors import DispatchError
from tonguepipe.studies import Study, load_study, read_done

from .runner import RunTask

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
        done = read_done(st.run_dir(rid))
        if not force:
            if done is not None and done.get("status") == "ok":
                continue
            if only_failed and done is None:
                continue
        tasks.append(RunTask(run_dir=str(st.run_dir(rid).resolve()), run_id=rid, backend=backend,
                             backend_options=tuple(sorted((backend_options or {}).items())), timeout=timeout,
                             threads=threads, archive=archive))
    return tasks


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
    st = study if isinstance(study, Study) else load_study(study)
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
    sl = parse_slice(slice_) if isinstance(slice_, str) or slice_ is None else slice_
    tasks = select_tasks(st, force=force, slice_=sl, backend=backend, backend_options=backend_options,
                         timeout=timeout, threads=threads, archive=archive)
    summary = RunSummary(total=len(set(st.run_ids)), selected=len(tasks))
    summary.skipped = summary.total - len(tasks) if sl is None else 0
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

    if tasks:
        if target == "local":
            from .local import run_local

            run_local(tasks, jobs=jobs, threads=threads, on_result=collect)
        else:
            from .dask_cluster import run_dask

            run_dask(tasks, scheduler=scheduler, jobs=jobs, threads=threads, on_result=collect)
    summary.wall_time = time.perf_counter() - t0
    return summary
