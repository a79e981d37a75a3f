"""The voxel <-> mm frame of docs/design/frame-and-units.md §2, in one place.

Voxel indices (i, j, k) are left-right, antero-posterior and superior-inferior (slices stored superior
to inferior, so k grows downwards). Mesh coordinates, in mm, are

    x = s·i,   y = s·j (anterior +),   z = s·(K − 1 − k) (superior +)

with s = 0.33 mm and K = 277 for the App. B region of interest. Every reader and writer converts at the
edge; everything inside tonguepipe works in mm in this frame. Fibre control files (App. B.2) hold
points and directions in *voxel units of the mesh frame*, i.e. mesh-frame mm divided by s.
"""

from __future__ import annotations

import numpy as np

VOXEL_MM = 0.33
ROI_SHAPE = (434, 339, 277)


def voxel_to_mm(ijk, shape=ROI_SHAPE, spacing: float = VOXEL_MM) -> np.ndarray:
    """Voxel indices (…, 3) -> mesh-frame mm (…, 3). Works for fractional indices too."""
    ijk = np.asarray(ijk, dtype=float)
    out = np.empty(ijk.shape, dtype=float)
    out[..., 0] = spacing * ijk[..., 0]
    out[..., 1] = spacing * ijk[..., 1]
    out[..., 2] = spacing * (shape[2] - 1 - ijk[..., 2])
    return out


def mm_to_voxel(xyz, shape=ROI_SHAPE, spacing: float = VOXEL_MM) -> np.ndarray:
    """Mesh-frame mm (…, 3) -> fractional voxel indices (…, 3)."""
    xyz = np.asarray(xyz, dtype=float)
    out = np.empty(xyz.shape, dtype=float)
    out[..., 0] = xyz[..., 0] / spacing
    out[..., 1] = xyz[..., 1] / spacing
    out[..., 2] = (shape[2] - 1) - xyz[..., 2] / spacing
    return out


def nearest_voxel(xyz, shape=ROI_SHAPE, spacing: float = VOXEL_MM) -> np.ndarray:
    """Mesh-frame mm (…, 3) -> the integer voxel (…, 3) whose centre is nearest (docs/design/pipeline.md §2 step 1)."""
    return np.rint(mm_to_voxel(xyz, shape, spacing)).astype(np.int64)


def voxel_units_to_mm(p, shape=ROI_SHAPE, spacing: float = VOXEL_MM) -> np.ndarray:
    """Fibre-file coordinates (mesh frame in voxel units) -> mesh-frame mm."""
    return np.asarray(p, dtype=float) * spacing


def mm_to_voxel_units(xyz, spacing: float = VOXEL_MM) -> np.ndarray:
    """Mesh-frame mm -> fibre-file coordinates (mesh frame in voxel units)."""
    return np.asarray(xyz, dtype=float) / spacing
