"""NRRD images (``.nrrd``, ``.seg.nrrd``, ``.nhdr``): reader beside writer, through pynrrd (see pyproject.toml).

The orientation comes from ``space`` (left-posterior-superior, as 3D Slicer writes, or
right-anterior-superior, or left-anterior-superior), ``space directions`` and ``space origin``; it is
converted to voxel -> RAS mm. An image without them has no orientation and is refused. A non-spatial axis
(kind vector, 3D-symmetric-matrix, 3D-masked-symmetric-matrix, ...) is moved last; vector and tensor
components are in the ``space`` frame (or the ``measurement frame`` when one is given) and are converted
to RAS on reading, so callers see RAS throughout. Tensors: 6 components xx, xy, xz, yy, yz, zz (7 with a
leading mask for the masked kind). A Slicer segmentation (``.seg.nrrd``) of one layer is a label map.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from tonguepipe.atomic import atomic_path
from tonguepipe.errors import InputFileError

from .volume import LPS_TO_RAS, Header, Image

SPACES = {
    "left-posterior-superior": LPS_TO_RAS, "lps": LPS_TO_RAS,
    "right-anterior-superior": np.eye(3), "ras": np.eye(3),
    "left-anterior-superior": np.diag([-1.0, 1.0, 1.0]), "las": np.diag([-1.0, 1.0, 1.0]),
}
TENSOR_PAIRS = ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))


def _header(path: Path) -> dict:
    import nrrd

    try:
        return nrrd.read_header(str(path))
    except Exception as exc:  # pynrrd raises NRRDError and ValueError on bad headers
        raise InputFileError(f"{path}: not a readable NRRD header ({exc})") from None


def _spatial_axes(header: dict) -> list[int]:
    kinds = [str(k).lower() for k in header.get("kinds", ["domain"] * int(header["dimension"]))]
    return [a for a, k in enumerate(kinds) if k in ("domain", "space")]


def _to_ras(header: dict, path: Path) -> np.ndarray:
    space = str(header.get("space", "")).lower()
    if space not in SPACES or "space directions" not in header:
        raise InputFileError(f"{path}: no orientation (needs 'space' of {', '.join(sorted(k for k in SPACES if '-' in k))} "
                             "and 'space directions')")
    return SPACES[space]


def _affine(header: dict, path: Path) -> np.ndarray:
    to_ras = _to_ras(header, path)
    rows = [np.asarray(d, float) for d in header["space directions"]]
    dirs = [r for r in rows if r is not None and np.isfinite(r).all()]
    if len(dirs) != 3:
        raise InputFileError(f"{path}: {len(dirs)} spatial axes, need 3 (a 2-D image is not a label volume)")
    origin = np.asarray(header.get("space origin", np.zeros(3)), float)
    affine = np.eye(4)
    affine[:3, :3] = to_ras @ np.stack(dirs, axis=1)
    affine[:3, 3] = to_ras @ origin
    return affine


def read_header(path: Path) -> Header:
    h = _header(path)
    sizes = tuple(int(n) for n in h["sizes"])
    spatial = _spatial_axes(h)
    if len(spatial) < 3:
        raise InputFileError(f"{path}: a {len(spatial)}-D image: a label map needs 3 spatial axes")
    shape = tuple(sizes[a] for a in spatial) + tuple(sizes[a] for a in range(len(sizes)) if a not in spatial)
    import nrrd.reader as reader

    dtype = np.dtype(reader._determine_datatype(h)) if hasattr(reader, "_determine_datatype") else np.dtype("u1")
    return Header(shape=shape, dtype=dtype, affine=_affine(h, path), path=path)


def read(path: Path) -> Image:
    import nrrd

    try:
        data, h = nrrd.read(str(path), index_order="F")
    except Exception as exc:
        raise InputFileError(f"{path}: cannot read the NRRD data ({exc})") from None
    spatial = _spatial_axes(h)
    others = [a for a in range(data.ndim) if a not in spatial]
    data = np.transpose(data, spatial + others)
    if others and data.shape[3] in (3, 6, 7):
        data = _components_to_ras(data, h, path)
    return Image(data=np.asarray(data), affine=_affine(h, path), path=path)


def _components_to_ras(data: np.ndarray, h: dict, path: Path) -> np.ndarray:
    """Vector (3) or tensor (6, 7 masked) components from the space / measurement frame to RAS."""
    frame = _to_ras(h, path)
    if "measurement frame" in h:
        frame = frame @ np.asarray(h["measurement frame"], float)
    data = data.astype(np.float64)
    if data.shape[3] == 3:
        return data @ frame.T
    if data.shape[3] == 7:  # the masked kind: a leading confidence/mask channel
        data = np.where(data[..., :1] > 0, data[..., 1:], 0.0)
    t = np.zeros(data.shape[:3] + (3, 3))
    for c, (r, s) in enumerate(TENSOR_PAIRS):
        t[..., r, s] = t[..., s, r] = data[..., c]
    t = frame @ t @ frame.T
    return np.stack([t[..., r, s] for r, s in TENSOR_PAIRS], axis=-1)


def write(path: Path, data: np.ndarray, affine: np.ndarray, *, vector: bool = False) -> None:
    """Write in Slicer's space (left-posterior-superior), gzip-encoded; vectors with a leading vector axis."""
    import nrrd

    to_lps = LPS_TO_RAS  # its own inverse
    dirs = (to_lps @ affine[:3, :3]).T  # one row per voxel axis
    header = {"space": "left-posterior-superior", "space origin": to_lps @ affine[:3, 3], "encoding": "gzip"}
    if vector:
        data = np.moveaxis(data @ to_lps.T, -1, 0)  # components RAS -> LPS, first axis
        header["space directions"] = np.vstack([np.full((1, 3), np.nan), dirs])
        header["kinds"] = ["vector", "domain", "domain", "domain"]
    else:
        header["space directions"] = dirs
        header["kinds"] = ["domain"] * 3
    with atomic_path(path) as tmp:
        nrrd.write(str(tmp), np.asarray(data), header, index_order="F")
