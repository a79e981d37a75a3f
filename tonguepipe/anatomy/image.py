"""A 3-D medical image as tonguepipe holds it: voxel array plus the affine to RAS mm; checks common to formats.

The formats are read and written by their owners, ``nifti_io`` (NIfTI-1, ``.nii``/``.nii.gz``, through
nibabel) and ``nrrd_io`` (``.nrrd``/``.seg.nrrd``/``.nhdr``, through pynrrd), into the in-memory
:class:`~tonguepipe.anatomy.volume.Image` of ``volume``; this module picks the owner by the file name and
holds the checks both share:

* :func:`check_affine`: a singular or shearing affine is refused (a label map has orthogonal axes).
* :func:`check_memory`: a volume whose import would not fit the memory is refused from its header,
  before any voxel is read, with the estimate.
"""

from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np

from tonguepipe.errors import InputFileError

from .volume import LPS_TO_RAS, Header, Image

__all__ = ["LPS_TO_RAS", "Header", "Image", "check_affine", "check_memory", "read_header", "read_image", "write_image"]

#: Bytes the import needs per voxel of the label map: the labels as read (up to 8), the reoriented or
#: resampled copy and its index arrays (about 3 x 8 when resampling), the bit-coded grid and masks.
IMPORT_BYTES_PER_VOXEL = 48
def _owner(path: Path):
    name = path.name.lower()
    if name.endswith((".nii", ".nii.gz")):
        from . import nifti_io

        return nifti_io
    if name.endswith((".nrrd", ".nhdr")):
        from . import nrrd_io

        return nrrd_io
    raise InputFileError(f"{path}: unknown image format (NIfTI .nii/.nii.gz or NRRD .nrrd/.seg.nrrd/.nhdr)")


def read_header(path: str | os.PathLike) -> Header:
    path = Path(path)
    if not path.is_file():
        raise InputFileError(f"{path}: image not found")
    return _owner(path).read_header(path)


def read_image(path: str | os.PathLike) -> Image:
    """The whole image (header checks first: affine, and the memory estimate for its voxels)."""
    header = read_header(path)
    check_affine(header.affine, header.path)
    check_memory(header)
    return _owner(header.path).read(header.path)


def write_image(path: str | os.PathLike, data: np.ndarray, affine: np.ndarray, *, vector: bool = False) -> Path:
    """Write ``data`` (voxel axes first; ``vector``: the last axis holds 3 components in RAS) atomically."""
    path = Path(path)
    _owner(path).write(path, np.asarray(data), np.asarray(affine, float), vector=vector)
    return path


def check_affine(affine: np.ndarray, path: Path) -> None:
    """InputFileError if the voxel -> world matrix is singular or shears (its axes are not orthogonal)."""
    m = np.asarray(affine, float)[:3, :3]
    if not np.isfinite(m).all():
        raise InputFileError(f"{path}: the affine has NaN or infinite entries")
    lengths = np.linalg.norm(m, axis=0)
    if (lengths < 1e-9).any() or abs(np.linalg.det(m)) < 1e-12 * max(lengths.prod(), 1e-300):
        raise InputFileError(f"{path}: singular affine (voxel edges {np.round(lengths, 6).tolist()} mm): "
                             "the image has no orientation")
    unit = m / lengths
    cos = np.abs(unit.T @ unit - np.eye(3)).max()
    if cos > 1e-4:
        raise InputFileError(f"{path}: shearing affine (voxel axes {np.degrees(np.arcsin(min(cos, 1.0))):.2f} deg "
                             "off orthogonal): resample it to an orthogonal grid first")


def available_memory() -> int:
    """Bytes of memory available now (MemAvailable of /proc/meminfo; physical pages elsewhere)."""
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_AVPHYS_PAGES")


def check_memory(header: Header, bytes_per_voxel: int = IMPORT_BYTES_PER_VOXEL) -> None:
    """InputFileError, before reading a voxel, when the import's estimate exceeds the available memory."""
    voxels = math.prod(header.shape)
    need = voxels * max(bytes_per_voxel, header.dtype.itemsize)
    have = available_memory()
    if need > have:
        raise InputFileError(
            f"{header.path}: {voxels:,} voxels ({' x '.join(map(str, header.shape))}) would need about "
            f"{need / 2**30:.1f} GiB to import, {have / 2**30:.1f} GiB is available: crop or downsample it first")
