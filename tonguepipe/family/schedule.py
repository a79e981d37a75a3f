"""The family schedule: the order in which a study's runs are solved so that each finds solved neighbours
(single-control runs first, then by total activation). Every target dispatches in it (local, dask, slurm)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol, TypeVar

import numpy as np

from tonguepipe.studies import Study


class _HasRunId(Protocol):
    run_id: str


T = TypeVar("T", bound=_HasRunId)


def schedule(run_ids: list[str], coords: np.ndarray) -> list[int]:
    """An order of the runs that feeds the predictor: the single-control runs first (each muscle's own
    response, lowest level first), then the rest by their total activation (sum of |c|), so that each
    run's neighbours in control space, on the side of smaller loads, are mostly solved before it (a
    continuation through the design). Returns indices into ``run_ids``."""
    coords = np.asarray(coords, dtype=float)
    if not len(run_ids):
        return []
    nz = np.count_nonzero(coords, axis=1)
    total = np.abs(coords).sum(axis=1) if coords.size else np.zeros(len(run_ids))

    def key(i: int):
        return (0 if nz[i] == 1 else 1, float(total[i]), int(nz[i]), i)

    return sorted(range(len(run_ids)), key=key)


def family_order(st: Study, tasks: Sequence[T]) -> list[T]:
    """The tasks (anything with a ``run_id`` of ``st``, e.g. dispatch's RunTask) in the order of
    :func:`schedule`."""
    row = {rid: i for i, rid in enumerate(st.run_ids)}
    ids = [t.run_id for t in tasks]
    order = schedule(ids, st.activations[[row[r] for r in ids]])
    return [tasks[i] for i in order]
