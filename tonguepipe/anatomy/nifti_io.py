"""NIfTI-1 images (``.nii``, ``.nii.gz``): reader beside writer, through nibabel (see pyproject.toml).

Reading takes nibabel's best affine (the sform when its code is set, else the qform), which is voxel ->
RAS mm by the NIfTI standard. A vector image is stored as (I, J, K, 1, C) with intent VECTOR (1007) or
(I, J, K, C); a tensor image as (I, J, K, 1, 6) with intent SYMMATRIX (1005, lower triangle: xx, yx, yy,
zx, zy, zz, the NIfTI order) or as (I, J, K, 6) in FSL/dipy's order (xx, xy, xz, yy, yz, zz). The reader
returns (I, J, K[, C]) and :data:`TENSOR_ORDER` names the order it found.
"""

from __future__ import annotations

import gzip
from pathlib import Path

import numpy as np

from tonguepipe.atomic import atomic_write_bytes
from tonguepipe.errors import InputFileError

from .volume import Header, Image

INTENT_SYMMATRIX, INTENT_VECTOR = 1005, 1007
#: component order of a 6-component image -> index pairs (row, column) of the symmetric matrix
TENSOR_ORDERS = {
    "nifti": ((0, 0), (1, 0), (1, 1), (2, 0), (2, 1), (2, 2)),
    "fsl": ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)),
}


def _load(path: Path):
    import nibabel as nib

    try:
        return nib.load(str(path))
    except Exception as exc:  # nibabel raises several types for a damaged file
        raise InputFileError(f"{path}: not a readable NIfTI image ({exc})") from None


def read_header(path: Path) -> Header:
    img = _load(path)
    return Header(shape=tuple(int(n) for n in img.shape), dtype=np.dtype(img.get_data_dtype()),
                  affine=np.asarray(img.affine, float), path=path)


def tensor_order(path: Path) -> str:
    """"nifti" for intent SYMMATRIX, else "fsl" (the 4-D layout of FSL's dtifit and dipy)."""
    img = _load(path)
    return "nifti" if int(img.header.get("intent_code", 0)) == INTENT_SYMMATRIX else "fsl"


def read(path: Path) -> Image:
    img = _load(path)
    try:
        data = np.asanyarray(img.dataobj)
    except Exception as exc:
        raise InputFileError(f"{path}: cannot read the voxels ({exc})") from None
    if data.ndim == 5 and data.shape[3] == 1:  # the NIfTI layout of vectors and matrices
        data = data[:, :, :, 0, :]
    return Image(data=np.asarray(data), affine=np.asarray(img.affine, float), path=path)


def write(path: Path, data: np.ndarray, affine: np.ndarray, *, vector: bool = False) -> None:
    import nibabel as nib

    if vector:
        data = data[:, :, :, None, :]
    img = nib.Nifti1Image(data, None)  # (the constructor would decompose the affine into a quaternion)
    img.set_sform(affine, code=1)  # scanner-based world (RAS)
    try:
        with np.errstate(invalid="ignore", divide="ignore"):
            img.set_qform(affine, code=1)
    except Exception:  # a singular or shearing affine has no quaternion form: the sform alone says it
        img.set_qform(None, code=0)
    if vector:
        img.header.set_intent(INTENT_VECTOR)
    raw = img.to_bytes()
    atomic_write_bytes(path, gzip.compress(raw, compresslevel=6, mtime=0) if path.name.endswith(".gz") else raw)
