"""Dispatch a study's runs: local (joblib processes), dask (a distributed scheduler, a LocalCluster or
Slurm workers) or slurm (a job array and a dependent harvest job).

All targets call the same per-run function, :func:`tonguepipe.dispatch.runner.execute_run`. Only runs that
are missing or failed are dispatched (``force`` reruns all); ``slice_`` = (i, n) takes every n-th run
from the i-th (how a Slurm array task picks its share).
"""

from .plan import run_study
from .resources import ClusterResources
from .selection import RunSummary, parse_slice, read_run_list, select_tasks
from .settings import TARGETS, RunSelection, RunSettings, TargetSettings, solve_settings

__all__ = ["TARGETS", "ClusterResources", "RunSelection", "RunSettings", "RunSummary", "TargetSettings",
           "parse_slice", "read_run_list", "run_study", "select_tasks", "solve_settings"]
