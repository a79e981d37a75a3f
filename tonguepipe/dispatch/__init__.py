"""Dispatch a study's runs: local (joblib processes), dask (a distributed scheduler) or slurm (job array).

All targets call the same per-run function, :func:`tonguepipe.dispatch.runner.execute_run`. Only runs that
are missing or failed are dispatched (``force`` reruns all); ``slice_`` = (i, n) takes every n-th run
from the i-th (how a Slurm array task picks its share).
"""

from .plan import RunSummary, run_study, select_tasks

__all__ = ["RunSummary", "run_study", "select_tasks"]
