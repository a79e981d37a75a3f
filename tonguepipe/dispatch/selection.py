"""Which runs a dispatch does, and what it reports: shared by every target (plan, slurm, dask)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from tonguepipe.backends.settings import SolveSettings
from tonguepipe.errors import DispatchError, UsageError
from tonguepipe.studies import Study

from .runner import RunTask


@dataclass
class RunSummary:
    """The outcome of one `study run` call: counts, failures (run_id -> reason) and wall time (s).

    A Slurm submission fills ``script``, ``job_id`` (the array), ``harvest_job_id`` and ``resources``
    instead of the counts of finished runs."""

    total: int                        # runs of the study
    selected: int                     # runs this call was to solve
    ok: int = 0                       # of the selected: solved
    failed: int = 0                   # of the selected: failed (their reasons in ``failures``)
    skipped: int = 0                  # not solved: outside the selection, finished meanwhile, or held by another process
    wall_time: float = 0.0            # seconds of the whole call
    failures: dict[str, str] = field(default_factory=dict)
    busy: int = 0  # of the skipped: held by another process when their turn came (per-run locks)
    script: str | None = None
    job_id: str | None = None
    harvest_job_id: str | None = None
    resources: dict = field(default_factory=dict)
    records: list[dict] = field(default_factory=list)

    def as_dict(self) -> dict:
        """The summary as plain JSON types (the records left out: they live in each run's done.json)."""
        return {k: v for k, v in self.__dict__.items() if k != "records"}


def parse_slice(text: str | None) -> tuple[int, int] | None:
    """'3/8' -> (3, 8); None stays None. :class:`UsageError` on a malformed slice."""
    if text is None:
        return None
    try:
        i, n = (int(x) for x in str(text).split("/"))
    except ValueError:
        raise UsageError(f"--slice {text!r}: write it as i/n, e.g. 0/4") from None
    if n < 1 or not 0 <= i < n:
        raise UsageError(f"--slice {text!r}: need 0 <= i < n")
    return i, n


def read_run_list(path: str | Path, st: Study) -> list[str]:
    """The run ids listed in ``path`` (one per line, as `study run --target slurm` writes them); each must
    be one of the study's runs."""
    try:
        ids = [ln.strip() for ln in Path(path).read_text().splitlines() if ln.strip()]
    except OSError as exc:
        raise DispatchError(f"{path}: cannot read the run list ({exc.strerror or exc})") from None
    known = set(st.run_ids)
    unknown = [r for r in ids if r not in known]
    if unknown:
        raise DispatchError(f"{path}: {len(unknown)} run id(s) not in study {st.name}, first {unknown[0]!r}")
    return ids


def select_tasks(st: Study, solve: SolveSettings | None = None, *, force: bool = False,
                 slice_: tuple[int, int] | None = None, only_failed: bool = False, archive: bool = True,
                 run_ids: Sequence[str] | None = None) -> list[RunTask]:
    """The runs to dispatch, each solved as ``solve`` says: each unique run id once, unfinished or failed
    ones (all with ``force``).

    ``run_ids`` restricts the choice to those runs (default: the study's, in design order); ``slice_``
    = (i, n) then keeps every n-th of them from the i-th (how a Slurm array task picks its share)."""
    solve = solve or SolveSettings()
    seen, tasks = set(), []
    candidates = st.run_ids if run_ids is None else run_ids
    for k, rid in enumerate(candidates):
        if rid in seen:
            continue
        seen.add(rid)
        if slice_ is not None and k % slice_[1] != slice_[0]:
            continue
        run = st.run(rid)
        stamp = run.done_stamp()
        if not run.folder.is_dir() or run.folder.is_symlink():
            # not a run folder (a file, a link, gone): the worker fails this run alone (runner.execute_run)
            stamp = "not a folder"
        done = run.read_done() if stamp else None
        if not force:
            if done is not None and done.get("status") == "ok":
                continue
            if only_failed and done is None:
                continue
        # the study folder is resolved (workers may start elsewhere), the run folder itself never: a link
        # there is refused by the worker, not followed
        tasks.append(RunTask(run_dir=str(st.files.runs.resolve() / rid), run_id=rid, solve=solve,
                             archive=archive, seen=stamp, model_hash=st.model_hash))
    return tasks

