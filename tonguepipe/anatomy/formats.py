"""The anatomy folder of docs/design/frame-and-units.md §4 (App. B): read, write, validate, consolidate.

Layout of an anatomy folder::

    DIR/segmentation.raw          App. B.1.3 bytes: one byte per voxel, offset k*I*J + j*I + i
                                  (I*J = 434*339 = 147,126 for the ROI), slices superior -> inferior.
                                  Bit r (1 = least significant) is region r: 1 GG, 2 HG, 3 SG, 4 TV,
                                  5 SL, 6 IL, 7 bone, 8 mucosa; region r of byte b is (b >> (r-1)) & 1.
    DIR/anatomy.toml              [volume] shape = [I, J, K], voxel_mm, frame, source; [phantom] options.
                                  Optional: without it the App. B ROI (434 x 339 x 277, 0.33 mm) is assumed.
    DIR/fibres/XX_loc.txt         control points p_i, one "x y z" row each, and
    DIR/fibres/XX_dir.txt         directions v_i (same number of rows), for XX in gg hg sg tr ve sl il.
                                  Both in *voxel units of the mesh frame* (mesh-frame mm / voxel_mm, App.
                                  B.2); the library holds them in mm (``FibreField``) and converts here.
    DIR/fibres/image_dir.raw      optional (``anatomy import --fibres``): fibre directions from imaging on the
    DIR/fibres/image_fa.raw       label grid, float32 little-endian; image_dir.raw holds 3 components (x, y, z
                                  of the mesh frame, unit, sign meaningless) per voxel at offset
                                  3*(k*I*J + j*I + i) + c, image_fa.raw the fractional anisotropy at
                                  k*I*J + j*I + i (-1 = no data there). Present when anatomy.toml has a
                                  [fibre_image] table (fa_threshold, source).
    DIR/palate.stl                optional: the hard palate and upper incisors, a triangle surface in
                                  mesh-frame mm, normals towards the tongue (tonguepipe.anatomy.palate);
                                  present when anatomy.toml has a [palate] table (file, frame = "mesh").
    DIR/attachments/<site>.txt    one voxel per line, "i j k" (0-based integer voxel indices of the label
                                  volume, the same i, j, k as the byte offset above); "#" starts a comment.
                                  Sites: gg_mandible gg_hyoid hg_hyoid_left hg_hyoid_right sg_styloid_left
                                  sg_styloid_right (muscle voxels at the bone interface, fixed in the model)
                                  and the bone sets hyoid, mandible (bone voxels touching the tongue, moved
                                  by prescribed displacements).

Missing fibre or attachment files are allowed when reading (real data may lack some); malformed ones raise
:class:`~tonguepipe.errors.InputFileError` naming the file.
"""

from __future__ import annotations

import contextlib
import math
import os
import tomllib
from pathlib import Path
from typing import Any

import numpy as np

from tonguepipe.atomic import atomic_path
from tonguepipe.errors import AnatomyError, InputFileError
from tonguepipe.frame import ROI_SHAPE, VOXEL_MM
from tonguepipe.model import (
    ATTACHMENT_SITES,
    BONE_SITES,
    FIBRE_FILES,
    Anatomy,
    FibreField,
    FibreImage,
    Surface,
)

from .palate import PALATE_FILE, check_palate, check_palate_frame, read_palate, tongue_voxels_mm, write_palate

SEGMENTATION_FILE = "segmentation.raw"
FIBRE_IMAGE_DIR_FILE = "image_dir.raw"
FIBRE_IMAGE_FA_FILE = "image_fa.raw"
META_FILE = "anatomy.toml"
FIBRES_DIR = "fibres"
ATTACHMENTS_DIR = "attachments"
FRAME_TEXT = "x = s*i, y = s*j (anterior +), z = s*(K-1-k) (superior +), mm; tonguepipe.frame"
BYTE_ORDER_TEXT = "offset = k*I*J + j*I + i; bit r (1 = LSB): 1 GG 2 HG 3 SG 4 TV 5 SL 6 IL 7 bone 8 mucosa"

# Bits of the App. B byte (bit r -> mask 1 << (r-1)).
BIT_GG, BIT_HG, BIT_SG, BIT_TV, BIT_SL, BIT_IL, BIT_BONE, BIT_MUCOSA = (1 << r for r in range(8))
MUSCLE_BITS = (BIT_GG, BIT_HG, BIT_SG, BIT_TV, BIT_SL, BIT_IL)


# ----------------------------------------------------------------------------------------------- labels
def region_mask(labels: np.ndarray, r: int) -> np.ndarray:
    """(I, J, K) bool: voxels of region ``r`` (1..8, App. B bit number)."""
    if not 1 <= r <= 8:
        raise AnatomyError(f"region bit {r} out of range 1..8")
    return (labels & np.uint8(1 << (r - 1))) != 0


def bit_counts(labels: np.ndarray) -> dict[int, int]:
    """Voxel count per region bit 1..8 (one pass: histogram of byte values, then sum per bit)."""
    hist = np.bincount(np.asarray(labels).ravel(order="K"), minlength=256)
    values = np.arange(256)
    return {r: int(hist[(values >> (r - 1)) & 1 == 1].sum()) for r in range(1, 9)}


def consolidation_table(counts: dict[int, int]) -> np.ndarray:
    """(256,) uint8 look-up table byte -> consolidated value (docs/design/frame-and-units.md §4 precedence).

    Bone -> 0 (not tongue tissue); no muscle bit -> 1 if mucosa else 0; one muscle bit -> its code
    (bit r -> r + 1); GG with TV -> 8; any other overlap -> the muscle with the fewest voxels in the whole
    volume (``counts``, bit -> voxels; ties go to the lower bit).
    """
    lut = np.zeros(256, dtype=np.uint8)
    for b in range(256):
        if b & BIT_BONE:
            continue
        present = [r for r in range(1, 7) if b & (1 << (r - 1))]
        if not present:
            lut[b] = 1 if b & BIT_MUCOSA else 0
        elif b & BIT_GG and b & BIT_TV:
            lut[b] = 8
        else:
            lut[b] = min(present, key=lambda r: (counts.get(r, 0), r)) + 1
    return lut


def consolidate(labels: np.ndarray) -> np.ndarray:
    """The 0-8 grid of docs/design/frame-and-units.md §4 from App. B bytes.

    labels: (I, J, K) uint8 bit-coded. Returns (I, J, K) uint8 with 0 empty, 1 mucosa, 2 GG, 3 HG, 4 SG,
    5 TV, 6 SL, 7 IL, 8 GG∩TV (see :func:`consolidation_table` for the precedence).
    """
    labels = np.asarray(labels)
    if labels.dtype != np.uint8 or labels.ndim != 3:
        raise AnatomyError(f"labels must be a 3-D uint8 array, got {labels.dtype} with shape {labels.shape}")
    lut = consolidation_table(bit_counts(labels))
    return lut[labels]


def read_labels(path: str | os.PathLike, shape=ROI_SHAPE) -> np.ndarray:
    """Read App. B bytes into an (I, J, K) uint8 array (a Fortran-ordered view: no copy).

    Raises InputFileError when the file is missing or its size is not I*J*K bytes.
    """
    path = Path(path)
    shape = tuple(int(n) for n in shape)
    expected = math.prod(shape)
    if not path.is_file():
        raise InputFileError(f"{path}: label file not found")
    size = path.stat().st_size
    if size != expected:
        kind = "truncated" if size < expected else "oversized"
        raise InputFileError(
            f"{path}: {kind} label file: {size} bytes, expected {expected} for shape {shape[0]}x{shape[1]}x{shape[2]}"
        )
    raw = np.fromfile(path, dtype=np.uint8)
    return raw.reshape(shape[2], shape[1], shape[0]).T


def write_labels(labels: np.ndarray, path: str | os.PathLike) -> None:
    """Write (I, J, K) uint8 labels as App. B bytes (offset k*I*J + j*I + i), atomically."""
    labels = np.asarray(labels)
    if labels.dtype != np.uint8 or labels.ndim != 3:
        raise AnatomyError(f"labels must be a 3-D uint8 array, got {labels.dtype} with shape {labels.shape}")
    kji = np.ascontiguousarray(labels.transpose(2, 1, 0))  # no copy when labels is Fortran-ordered
    with _atomic(path, "wb") as fh:
        kji.tofile(fh)


# ----------------------------------------------------------------------------------------------- fibres
def read_rows(path: Path, what: str) -> np.ndarray:
    """(n, 3) float64 rows of a whitespace/comma separated text file; InputFileError if malformed."""
    try:
        text = path.read_text()
    except OSError as exc:
        raise InputFileError(f"{path}: cannot read {what} ({exc.strerror})") from None
    rows = []
    for lineno, line in enumerate(text.splitlines(), start=1):
        line = line.split("#", 1)[0].replace(",", " ").strip()
        if not line:
            continue
        parts = line.split()
        if len(parts) != 3:
            raise InputFileError(f"{path}:{lineno}: expected 3 numbers, got {len(parts)}")
        try:
            rows.append([float(p) for p in parts])
        except ValueError:
            raise InputFileError(f"{path}:{lineno}: not a number in {line!r}") from None
    return np.asarray(rows, dtype=float).reshape(-1, 3)


def validate_fibre_field(loc: np.ndarray, dirs: np.ndarray, name: str) -> None:
    """Raise AnatomyError unless loc/dir are matching, finite, non-empty and every direction is non-zero."""
    if loc.shape != dirs.shape:
        raise AnatomyError(f"{name}: {loc.shape[0]} control points but {dirs.shape[0]} directions")
    if loc.shape[0] == 0:
        raise AnatomyError(f"{name}: no control vectors")
    bad = ~np.isfinite(loc).all(axis=1) | ~np.isfinite(dirs).all(axis=1)
    if bad.any():
        raise AnatomyError(f"{name}: NaN or infinite value in row {int(np.argmax(bad)) + 1}")
    zero = np.linalg.norm(dirs, axis=1) == 0
    if zero.any():
        raise AnatomyError(f"{name}: zero-length direction in row {int(np.argmax(zero)) + 1}")


def read_fibre_field(folder: str | os.PathLike, prefix: str, spacing: float = VOXEL_MM) -> FibreField:
    """Read ``XX_loc.txt`` / ``XX_dir.txt`` (voxel units) into a FibreField in mesh-frame mm."""
    folder = Path(folder)
    loc_path, dir_path = folder / f"{prefix}_loc.txt", folder / f"{prefix}_dir.txt"
    for p in (loc_path, dir_path):
        if not p.is_file():
            raise InputFileError(f"{p}: fibre file not found")
    loc = read_rows(loc_path, "fibre control points")
    dirs = read_rows(dir_path, "fibre directions")
    if loc.shape[0] != dirs.shape[0]:
        raise InputFileError(f"{loc_path}: {loc.shape[0]} rows but {dir_path.name} has {dirs.shape[0]}")
    for path, rows in ((loc_path, loc), (dir_path, dirs)):  # name the file that holds the bad value
        bad = ~np.isfinite(rows).all(axis=1)
        if bad.any():
            raise InputFileError(f"{path}: NaN or infinite value in row {int(np.argmax(bad)) + 1}")
    try:
        validate_fibre_field(loc, dirs, str(dir_path))
    except AnatomyError as exc:
        raise InputFileError(str(exc)) from None
    return FibreField(loc=loc * spacing, dir=dirs * spacing)


def write_fibre_field(field: FibreField, folder: str | os.PathLike, prefix: str, spacing: float = VOXEL_MM):
    """Write a FibreField (mm) as ``XX_loc.txt`` / ``XX_dir.txt`` in voxel units."""
    loc, dirs = np.asarray(field.loc, float), np.asarray(field.dir, float)
    validate_fibre_field(loc, dirs, f"fibre field {prefix}")
    folder = Path(folder)
    _write_rows(folder / f"{prefix}_loc.txt", loc / spacing, "%.6f")
    _write_rows(folder / f"{prefix}_dir.txt", dirs / spacing, "%.8f")


# ----------------------------------------------------------------------------------- fibre image
def read_fibre_image(folder: Path, shape, table: dict[str, Any], meta_path: Path) -> FibreImage:
    """The fibres/image_*.raw pair (see the module docstring); InputFileError naming the bad file."""
    n = math.prod(shape)
    arrays = []
    for name, comps in ((FIBRE_IMAGE_DIR_FILE, 3), (FIBRE_IMAGE_FA_FILE, 1)):
        path = folder / FIBRES_DIR / name
        if not path.is_file():
            raise InputFileError(f"{path}: fibre image file not found ({meta_path.name} has a [fibre_image] table)")
        size = path.stat().st_size
        if size != 4 * comps * n:
            raise InputFileError(f"{path}: {size} bytes, expected {4 * comps * n} for {comps} float32 per voxel "
                                 f"of {shape[0]}x{shape[1]}x{shape[2]}")
        raw = np.fromfile(path, dtype="<f4")
        if not np.isfinite(raw).all():
            raise InputFileError(f"{path}: NaN or infinite value")
        arrays.append(raw.reshape(shape[2], shape[1], shape[0], comps).transpose(2, 1, 0, 3))
    threshold = table.get("fa_threshold", 0.2)
    if not isinstance(threshold, int | float) or not 0 <= threshold <= 1:
        raise InputFileError(f"{meta_path}: fibre_image.fa_threshold must be a number in 0..1, got {threshold!r}")
    return FibreImage(dir=arrays[0], fa=arrays[1][..., 0], fa_threshold=float(threshold))


def write_fibre_image(image: FibreImage, folder: Path) -> None:
    """Write fibres/image_dir.raw and image_fa.raw (float32, the label volume's voxel order), atomically."""
    vec = np.asarray(image.dir, dtype="<f4")
    fa = np.asarray(image.fa, dtype="<f4")
    if vec.ndim != 4 or vec.shape[3] != 3 or fa.shape != vec.shape[:3]:
        raise AnatomyError(f"fibre image: directions {vec.shape} and FA {fa.shape} do not match")
    with _atomic(folder / FIBRES_DIR / FIBRE_IMAGE_DIR_FILE, "wb") as fh:
        np.ascontiguousarray(vec.transpose(2, 1, 0, 3)).tofile(fh)
    with _atomic(folder / FIBRES_DIR / FIBRE_IMAGE_FA_FILE, "wb") as fh:
        np.ascontiguousarray(fa.transpose(2, 1, 0)).tofile(fh)


# ------------------------------------------------------------------------------------------ attachments
def read_attachment(path: str | os.PathLike, shape=ROI_SHAPE) -> np.ndarray:
    """(n, 3) int64 voxel indices (i, j, k) of an attachment file; InputFileError if malformed/outside."""
    path = Path(path)
    rows = read_rows(path, "attachment voxels")
    if rows.size and not np.all(rows == np.round(rows)):
        raise InputFileError(f"{path}: voxel indices must be integers")
    ijk = rows.astype(np.int64)
    outside = (ijk < 0).any(axis=1) | (ijk >= np.asarray(shape)).any(axis=1)
    if outside.any():
        row = int(np.argmax(outside))
        raise InputFileError(
            f"{path}: voxel {tuple(int(v) for v in ijk[row])} (row {row + 1}) outside the volume {tuple(shape)}"
        )
    return ijk


def write_attachment(ijk: np.ndarray, path: str | os.PathLike) -> None:
    """Write (n, 3) integer voxel indices, one "i j k" per line."""
    _write_rows(Path(path), np.asarray(ijk, dtype=np.int64).reshape(-1, 3), "%d")


# --------------------------------------------------------------------------------------------- metadata
def read_meta(path: str | os.PathLike) -> dict[str, Any]:
    """Parse anatomy.toml; InputFileError if it is not valid TOML."""
    path = Path(path)
    try:
        with open(path, "rb") as fh:
            return tomllib.load(fh)
    except tomllib.TOMLDecodeError as exc:
        raise InputFileError(f"{path}: invalid TOML ({exc})") from None
    except OSError as exc:
        raise InputFileError(f"{path}: cannot read ({exc.strerror})") from None


def volume_geometry(meta: dict[str, Any], path: Path) -> tuple[tuple[int, int, int], float]:
    """(shape, voxel_mm) from the [volume] table of anatomy.toml (ROI defaults when absent)."""
    vol = meta.get("volume", {})
    shape = vol.get("shape", list(ROI_SHAPE))
    spacing = vol.get("voxel_mm", VOXEL_MM)
    if not isinstance(shape, list) or len(shape) != 3 or not all(isinstance(n, int) and n > 0 for n in shape):
        raise InputFileError(f"{path}: volume.shape must be three positive integers, got {shape!r}")
    if not isinstance(spacing, int | float) or not spacing > 0:
        raise InputFileError(f"{path}: volume.voxel_mm must be a positive number, got {spacing!r}")
    return tuple(shape), float(spacing)  # type: ignore[return-value]


def dumps_toml(data: dict[str, Any]) -> str:
    """A small TOML writer for anatomy.toml: top-level scalars, then one level of tables."""

    def value(v: Any) -> str:
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, int | float):
            return repr(v)
        if isinstance(v, str):
            return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
        if isinstance(v, list | tuple):
            return "[" + ", ".join(value(x) for x in v) + "]"
        raise AnatomyError(f"anatomy.toml: cannot write a value of type {type(v).__name__}")

    lines = [f"{k} = {value(v)}" for k, v in data.items() if not isinstance(v, dict)]
    for k, table in data.items():
        if isinstance(table, dict):
            lines += ["", f"[{k}]"] + [f"{kk} = {value(vv)}" for kk, vv in table.items()]
    return "\n".join(lines).lstrip("\n") + "\n"


# ------------------------------------------------------------------------------------------ the folder
def read_anatomy(folder: str | os.PathLike) -> Anatomy:
    """Read an anatomy folder (see the module docstring) into an :class:`Anatomy` (fibres in mm)."""
    folder = Path(folder)
    if not folder.is_dir():
        raise InputFileError(f"{folder}: anatomy folder not found")
    meta_path = folder / META_FILE
    meta = read_meta(meta_path) if meta_path.is_file() else {}
    shape, spacing = volume_geometry(meta, meta_path)
    labels = read_labels(folder / SEGMENTATION_FILE, shape)
    if not (labels & np.uint8(0xFF ^ BIT_BONE)).any():
        raise AnatomyError(
            f"{folder / SEGMENTATION_FILE}: no tongue tissue (every muscle and mucosa region is empty)"
        )

    fibres = {}
    fibre_dir = folder / FIBRES_DIR
    for prefix in FIBRE_FILES:
        if (fibre_dir / f"{prefix}_loc.txt").exists() or (fibre_dir / f"{prefix}_dir.txt").exists():
            fibres[prefix] = read_fibre_field(fibre_dir, prefix, spacing)

    attachments = {}
    att_dir = folder / ATTACHMENTS_DIR
    if att_dir.is_dir():
        known = list(ATTACHMENT_SITES) + list(BONE_SITES)
        others = sorted(p.stem for p in att_dir.glob("*.txt") if p.stem not in known)
        for site in known + others:
            p = att_dir / f"{site}.txt"
            if p.is_file():
                attachments[site] = read_attachment(p, shape)
    fibre_image = None
    if isinstance(meta.get("fibre_image"), dict):
        fibre_image = read_fibre_image(folder, shape, meta["fibre_image"], meta_path)
    return Anatomy(labels=labels, spacing=spacing, fibres=fibres, attachments=attachments, meta=meta,
                   fibre_image=fibre_image, palate=read_palate_entry(folder, meta, meta_path, shape, spacing))


def read_palate_entry(folder: Path, meta: dict[str, Any], meta_path: Path, shape, spacing: float) -> Surface | None:
    """The palate surface named by anatomy.toml's [palate] table (None without one), its frame checked."""
    table = meta.get("palate")
    if table is None:
        return None
    if not isinstance(table, dict):
        raise InputFileError(f"{meta_path}: palate must be a table ([palate] file = ..., frame = \"mesh\")")
    frame = table.get("frame", "mesh")
    if frame != "mesh":
        raise InputFileError(f"{meta_path}: palate.frame {frame!r}: the palate surface must be in the mesh frame "
                             "(\"mesh\"; anatomy import converts RAS and LPS surfaces)")
    name = table.get("file", PALATE_FILE)
    path = folder / str(name)
    if not isinstance(name, str) or Path(name).is_absolute() or path.resolve().parent != folder.resolve():
        raise InputFileError(f"{meta_path}: palate.file {name!r} must name a file in the anatomy folder")
    surface = read_palate(path)
    try:
        check_palate_frame(surface, shape, spacing, str(path))
    except AnatomyError as exc:
        raise InputFileError(str(exc)) from None
    return surface


#: ``anatomy check``'s tests that a label volume is a segmentation, not noise: at most this share of the
#: tongue's voxels may also carry the bone bit (bone and tongue tissue do not overlap; random bytes: ~50 %),
#: and at least this share of labelled voxels must have the same byte as their +i neighbour (segmented
#: regions are solid; random bytes: ~0.4 %; the phantom: > 90 %).
MAX_BONE_OVERLAP = 0.01
MIN_COHERENCE = 0.5


def check_anatomy(anatomy: Anatomy, name: str = "anatomy") -> None:
    """Stricter checks than reading (``tonguepipe anatomy check``): every muscle region (bits 1-6) and the
    mucosa hold voxels; the volume looks segmented (solid regions, bone apart from the tongue); the six
    muscle attachment sites are all there, non-empty and inside the volume; a palate lies above the tongue and
    faces it. Raises AnatomyError."""
    from tonguepipe.model import BIT_REGIONS

    counts = bit_counts(anatomy.labels)
    for r in (1, 2, 3, 4, 5, 6, 8):
        if counts[r] == 0:
            raise AnatomyError(f"{name}: region {BIT_REGIONS[r]} (bit {r}) is empty")
    _check_segmented(anatomy.labels, name)
    missing = [s for s in ATTACHMENT_SITES if s not in anatomy.attachments]
    if missing:
        raise AnatomyError(f"{name}: attachment file(s) missing: "
                           + ", ".join(f"{ATTACHMENTS_DIR}/{s}.txt" for s in missing))
    for prefix, field in anatomy.fibres.items():
        validate_fibre_field(np.asarray(field.loc), np.asarray(field.dir), f"{name}: fibre field {prefix}")
    shape = np.asarray(anatomy.shape)
    for site, ijk in anatomy.attachments.items():
        ijk = np.asarray(ijk).reshape(-1, 3)
        if len(ijk) == 0:
            raise AnatomyError(f"{name}: attachment site {site} is empty")
        if ((ijk < 0) | (ijk >= shape)).any():
            raise AnatomyError(f"{name}: attachment site {site} has voxels outside the volume")
    if anatomy.palate is not None:  # above the tongue and facing it (penetration: `assign --palate`, on the mesh)
        tissue = (anatomy.labels & np.uint8(0xFF ^ BIT_BONE)) != 0
        check_palate(anatomy.palate, tongue_voxels_mm(tissue, anatomy.spacing), f"{name}: {PALATE_FILE}")


def _check_segmented(labels: np.ndarray, name: str) -> None:
    """AnatomyError if the label bytes look like noise rather than a segmentation (see MIN_COHERENCE)."""
    tissue = (labels & np.uint8(0xFF ^ BIT_BONE)) != 0
    n_tissue = int(np.count_nonzero(tissue))
    both = int(np.count_nonzero(tissue & ((labels & np.uint8(BIT_BONE)) != 0)))
    if both > MAX_BONE_OVERLAP * n_tissue:
        raise AnatomyError(f"{name}: {both} voxels ({100 * both / n_tissue:.0f} % of the tongue) are both bone and "
                           "tongue tissue: not a segmentation (wrong file, byte order or shape?)")
    labelled = labels[:-1] != 0
    same = int(np.count_nonzero(labelled & (labels[:-1] == labels[1:])))
    share = same / max(int(np.count_nonzero(labelled)), 1)
    if share < MIN_COHERENCE:
        raise AnatomyError(f"{name}: only {100 * share:.1f} % of labelled voxels share their neighbour's label: "
                           "not a segmentation (wrong file, byte order or shape?)")


def write_anatomy(anatomy: Anatomy, folder: str | os.PathLike) -> Path:
    """Write ``anatomy`` as an anatomy folder (each file atomically); returns the folder."""
    folder = Path(folder)
    labels = np.asarray(anatomy.labels)
    if labels.dtype != np.uint8 or labels.ndim != 3:
        raise AnatomyError(f"labels must be a 3-D uint8 array, got {labels.dtype} with shape {labels.shape}")
    (folder / FIBRES_DIR).mkdir(parents=True, exist_ok=True)
    (folder / ATTACHMENTS_DIR).mkdir(parents=True, exist_ok=True)

    meta = {k: (dict(v) if isinstance(v, dict) else v) for k, v in anatomy.meta.items()}
    volume = meta.setdefault("volume", {})
    volume["shape"] = [int(n) for n in labels.shape]
    volume["voxel_mm"] = float(anatomy.spacing)
    volume.setdefault("frame", FRAME_TEXT)
    volume.setdefault("byte_order", BYTE_ORDER_TEXT)
    volume.setdefault("source", "unknown")

    write_labels(labels, folder / SEGMENTATION_FILE)
    for prefix, field in anatomy.fibres.items():
        write_fibre_field(field, folder / FIBRES_DIR, prefix, anatomy.spacing)
    for site, ijk in anatomy.attachments.items():
        write_attachment(ijk, folder / ATTACHMENTS_DIR / f"{site}.txt")
    if anatomy.fibre_image is not None:
        write_fibre_image(anatomy.fibre_image, folder)
        table = meta.setdefault("fibre_image", {})
        table["fa_threshold"] = float(anatomy.fibre_image.fa_threshold)
        table.setdefault("files", f"{FIBRES_DIR}/{FIBRE_IMAGE_DIR_FILE} (3 x float32), "
                                  f"{FIBRES_DIR}/{FIBRE_IMAGE_FA_FILE} (float32)")
    else:
        meta.pop("fibre_image", None)
    if anatomy.palate is not None:
        write_palate(anatomy.palate, folder / PALATE_FILE)
        table = meta.setdefault("palate", {})
        table.update({"file": PALATE_FILE, "frame": "mesh"})
    else:
        meta.pop("palate", None)
    with _atomic(folder / META_FILE, "w") as fh:
        fh.write(dumps_toml(meta))
    return folder


# -------------------------------------------------------------------------------------------- helpers
@contextlib.contextmanager
def _atomic(path: str | os.PathLike, mode: str):
    """Write to a temp file beside ``path`` (mode rw minus the umask), then os.replace it onto ``path``."""
    with atomic_path(path) as tmp, open(tmp, mode) as fh:
        yield fh


def _write_rows(path: Path, rows: np.ndarray, fmt: str) -> None:
    with _atomic(path, "w") as fh:
        np.savetxt(fh, rows, fmt=fmt, delimiter=" ")
