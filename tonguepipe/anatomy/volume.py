"""The in-memory image that the NIfTI and NRRD owners (``nifti_io``, ``nrrd_io``) read into and write from.

* :class:`Image`: ``data`` with the voxel axes first (i, j, k as stored; a 4th axis holds vector or
  tensor components), ``affine`` (4, 4) voxel (i, j, k, 1) -> RAS mm (right, anterior, superior +, the
  NIfTI world; an NRRD in LPS is converted on reading), ``path``.
* :class:`Header`: what a file says before its voxels are read.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

LPS_TO_RAS = np.diag([-1.0, -1.0, 1.0])


@dataclass(frozen=True)
class Image:
    """data: (I, J, K) or (I, J, K, C) as stored; affine: (4, 4) voxel -> RAS mm; path: the file read."""

    data: np.ndarray
    affine: np.ndarray
    path: Path

    @property
    def shape3(self) -> tuple[int, int, int]:
        return tuple(int(n) for n in self.data.shape[:3])  # type: ignore[return-value]

    @property
    def spacing(self) -> np.ndarray:
        """(3,) voxel edge lengths, mm (the lengths of the affine's columns)."""
        return np.linalg.norm(self.affine[:3, :3], axis=0)


@dataclass(frozen=True)
class Header:
    """What a file says before its voxels are read: shape (all axes), dtype, affine (voxel -> RAS)."""

    shape: tuple[int, ...]
    dtype: np.dtype
    affine: np.ndarray
    path: Path


