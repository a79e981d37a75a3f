"""A study run's settings as one object: :class:`RunSettings`, frozen, checked once when it is made.

Grouped by concern, as Snakemake groups its settings types:

* ``solve`` (:class:`~tonguepipe.backends.settings.SolveSettings`): backend, strategy, timeout and
  threads per solver attempt, plot files: what travels to each worker in its RunTask;
* ``target`` (:class:`TargetSettings`): where the runs go (local, dask, slurm) and the target's own
  options (scheduler, cluster, resources per task, submission);
* ``runs`` (:class:`RunSelection`): which runs (force, slice, a list of ids, a changed model);
* ``jobs``, ``archive``, ``verify`` and ``harvest``: how many workers, whether each run is archived as it
  ends, how many runs solved by another strategy are re-solved along FEBio's path afterwards (None: the
  default sample, tonguepipe.dispatch.verify.default_sample; tonguepipe.workflow.run), whether the study is
  harvested afterwards (slurm: by a harvest job after the array).

Every value is checked in ``__post_init__`` (a :class:`UsageError` naming the command-line option), so a
bad option fails before any work starts, and nothing downstream checks it again.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from tonguepipe.backends.settings import SolveSettings, StrategySettings
from tonguepipe.errors import UsageError

from .resources import ClusterResources

TARGETS = ("local", "dask", "slurm")


@dataclass(frozen=True)
class TargetSettings:
    """Where the runs go: ``name`` local (joblib), dask or slurm (a job array), and that target's options."""

    name: str = "local"
    scheduler: str | None = None     # dask: an existing scheduler's address
    cluster: str | None = None       # dask: where the workers come from (local, slurm)
    resources: ClusterResources | None = None   # slurm, dask on slurm: per task (None: the estimates)
    submit: bool = True              # slurm: submit the scripts with sbatch
    array_size: int | None = None    # slurm: array tasks (None: jobs)

    def __post_init__(self) -> None:
        from .dask_cluster import CLUSTERS, check_scheduler

        if self.name not in TARGETS:
            raise UsageError(f"unknown target {self.name!r}; known: {', '.join(TARGETS)}")
        if self.cluster is not None and self.cluster not in CLUSTERS:
            raise UsageError(f"unknown cluster {self.cluster!r}; known: {', '.join(CLUSTERS)}")
        if self.cluster == "slurm" and self.name != "dask":
            raise UsageError("--cluster slurm goes with --target dask (for a job array use --target slurm)")
        if self.scheduler is not None:
            if self.name != "dask":
                raise UsageError("--scheduler goes with --target dask")
            if self.cluster == "slurm":
                raise UsageError("give either --scheduler (an existing Dask scheduler) or --cluster slurm, not both")
            check_scheduler(self.scheduler)
        if self.array_size is not None and int(self.array_size) < 1:
            raise UsageError(f"--jobs {self.array_size}: need at least 1 worker")


@dataclass(frozen=True)
class RunSelection:
    """Which of the study's runs: the unfinished and failed ones (every one with ``force``), of ``run_ids``
    only (default: all, in design order), every n-th from the i-th with ``slice_`` = (i, n) or "i/n"."""

    force: bool = False
    slice_: tuple[int, int] | None = None
    run_ids: tuple[str, ...] | None = None
    new_model: bool = False          # the shared model changed on purpose: redo every run on it

    def __post_init__(self) -> None:
        from .selection import parse_slice

        if isinstance(self.slice_, str):
            object.__setattr__(self, "slice_", parse_slice(self.slice_))
        elif self.slice_ is not None:
            i, n = (int(x) for x in self.slice_)
            if n < 1 or not 0 <= i < n:
                raise UsageError(f"--slice {i}/{n}: need 0 <= i < n")
            object.__setattr__(self, "slice_", (i, n))
        if self.run_ids is not None and not isinstance(self.run_ids, tuple):
            object.__setattr__(self, "run_ids", tuple(self.run_ids))
        if self.new_model and self.slice_ is not None:
            raise UsageError("--new-model redoes the whole study: not with --slice")

    @property
    def whole(self) -> bool:
        """Whether the selection is the whole study (no slice, no list): what a verification sample and a
        harvest afterwards need."""
        return self.slice_ is None and self.run_ids is None


@dataclass(frozen=True)
class RunSettings:
    """Everything `study run` is told (see the module docstring)."""

    solve: SolveSettings = field(default_factory=SolveSettings)
    target: TargetSettings = field(default_factory=TargetSettings)
    runs: RunSelection = field(default_factory=RunSelection)
    jobs: int = 2
    archive: bool = True
    verify: int | None = None
    harvest: bool = True             # afterwards, into results.h5 (slurm: a harvest job after the array)

    def __post_init__(self) -> None:
        if int(self.jobs) < 1:
            raise UsageError(f"--jobs {self.jobs}: need at least 1 worker")
        if self.verify is not None and int(self.verify) < 0:
            raise UsageError(f"--verify {self.verify}: must be 0 or more")

    @property
    def strategy(self) -> str:
        return self.solve.strategy.name

    def with_strategy(self, name: str) -> RunSettings:
        """These settings with the strategy ``name`` (e.g. the study's own default, known once it is read)."""
        return replace(self, solve=replace(self.solve, strategy=replace(self.solve.strategy, name=name)))


def solve_settings(*, backend: str = "bundled", strategy: str = "exact", timeout: float | None = None,
                   threads: int = 1, plot: bool = False, executable: str | None = None) -> SolveSettings:
    """A SolveSettings from plain values (the strategy by name, its knobs at their defaults)."""
    return SolveSettings(backend=backend, strategy=StrategySettings(strategy), timeout=timeout, threads=threads,
                         plot=plot, executable=executable)

