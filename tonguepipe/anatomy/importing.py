"""`tonguepipe anatomy import`: a label map (+ mapping, fibre image, bone surfaces) -> an :class:`Anatomy`.

The stated rule (docs/anatomy.md#importing-your-own-tongue), from the image's world to the mesh frame:

* the image's affine takes voxels to RAS mm (NIfTI's world; an NRRD in LPS is converted on reading);
* the mesh frame's axes are the subject's (docs/design/frame-and-units.md §2): x = left (App. B: i runs
  right to left, so x = −R), y = anterior (A), z = superior (S);
* the anatomy grid is isotropic, axis-aligned with those axes and covers the image's extent (its voxel
  edges), centred on it; its first voxel centre (i = 0, j = 0, k = K − 1) is the mesh frame's origin.
  So ``mesh = diag(−1, 1, 1) · ras + t``, written as ``[import] mesh_from_ras`` (4 × 4) in anatomy.toml.

When the image's voxels are already that grid up to axis order and flips (a plain, permuted or flipped
image with equal edges), the labels are moved, not resampled. Otherwise (an oblique affine, anisotropic
voxels, or ``voxel_mm`` asked for) every grid voxel takes the label of the image voxel nearest to its
centre (labels kept, never blended), and anatomy.toml says ``resampled = true``. The voxel edge is
``voxel_mm``, else the image's smallest edge.

Everything is checked before anything is written: the header (2-D image, singular or shearing affine, a
volume beyond memory), the labels against the mapping (both ways), the mapping's sides against the affine,
the fibre image's grid and values over the tongue, every region and attachment site present.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy import ndimage

from tonguepipe.errors import AnatomyError, InputFileError
from tonguepipe.model import Anatomy, FibreField, FibreImage

from . import image as img
from .formats import (
    BIT_BONE,
    BIT_GG,
    BIT_HG,
    BIT_IL,
    BIT_MUCOSA,
    BIT_SG,
    BIT_SL,
    BIT_TV,
    MUSCLE_BITS,
    check_anatomy,
)
from .mapping import Mapping, read_control_vectors, read_mapping
from .phantom import dilate26, lattice_points

RAS_TO_MESH = np.diag([-1.0, 1.0, 1.0])
RULE_TEXT = ("mesh = diag(-1, 1, 1) * RAS + t: x = left, y = anterior, z = superior; t puts the first voxel centre "
             "(i=0, j=0, k=K-1) of the isotropic grid, centred on the image's extent, at the origin")
FIELD_REGION = {"gg": BIT_GG, "hg": BIT_HG, "sg": BIT_SG, "tr": BIT_TV, "ve": BIT_TV, "sl": BIT_SL, "il": BIT_IL}
#: control vectors where neither the mapping nor a fibre image gives them (App. B's axes of the mesh frame):
#: transversus left-right, verticalis vertical, the longitudinal muscles antero-posterior
DEFAULT_DIRECTIONS = {"tr": (1.0, 0.0, 0.0), "ve": (0.0, 0.0, 1.0), "sl": (0.0, 1.0, 0.0), "il": (0.0, 1.0, 0.0)}
MUCOSA_MM = 1.0


@dataclass(frozen=True)
class Grid:
    """The anatomy grid in the mesh frame: shape, voxel edge h, and the image voxel -> mesh map."""

    shape: tuple[int, int, int]
    spacing: float
    mesh_from_ras: np.ndarray  # (4, 4)
    exact: bool  # True when the labels are moved, not resampled
    mesh_from_voxel: np.ndarray = field(default_factory=lambda: np.eye(4))  # image voxel -> mesh mm

    def source_indices(self, k: int, src_shape) -> tuple[np.ndarray, np.ndarray]:
        """(I, J, 3) int image voxel nearest to each grid voxel centre of slice k, and the inside mask."""
        h, (ni, nj, nk) = self.spacing, self.shape
        i, j = np.meshgrid(np.arange(ni), np.arange(nj), indexing="ij")
        pts = np.stack([h * i, h * j, np.full(i.shape, h * (nk - 1 - k)), np.ones(i.shape)], axis=-1)
        src = pts @ np.linalg.inv(self.mesh_from_voxel).T
        idx = np.rint(src[..., :3]).astype(np.int64)
        inside = ((idx >= 0) & (idx < np.asarray(src_shape))).all(axis=-1)
        return np.where(inside[..., None], idx, 0), inside


def plan_grid(affine: np.ndarray, shape3, voxel_mm: float | None) -> Grid:
    """The anatomy grid of an image (see the module docstring)."""
    m0 = np.eye(4)
    m0[:3, :3] = RAS_TO_MESH
    mesh0 = m0 @ affine  # image voxel -> mesh axes (not yet translated)
    spacing = np.linalg.norm(affine[:3, :3], axis=0)
    # NIfTI keeps the affine in float32: an edge of 0.75 mm reads back as 0.7499999829 (rounded to 1 nm)
    h = float(voxel_mm) if voxel_mm else round(float(spacing.min()), 6)
    corners = np.array([[a, b, c, 1.0] for a in (-0.5, shape3[0] - 0.5) for b in (-0.5, shape3[1] - 0.5)
                        for c in (-0.5, shape3[2] - 0.5)]) @ mesh0.T
    lo, hi = corners[:, :3].min(axis=0), corners[:, :3].max(axis=0)
    extent = hi - lo
    n = np.maximum(np.floor(extent / h + 1e-6).astype(int), 1)
    first = lo + (extent - n * h) / 2 + h / 2  # grid voxel centres, centred on the image's extent
    # mesh = mesh0 - t0 with (x, y, z) of grid voxel (i, j, k) = h (i, j, K-1-k): the lowest centre at 0
    t = np.eye(4)
    t[:3, 3] = -first
    mesh_from_ras = t @ m0
    lin = mesh0[:3, :3] / spacing
    permutation = np.allclose(np.abs(lin), np.round(np.abs(lin)), atol=1e-6)
    exact = bool(permutation and np.allclose(spacing, h, rtol=1e-6))
    return Grid(shape=tuple(int(v) for v in n), spacing=h, mesh_from_ras=mesh_from_ras, exact=exact,
                mesh_from_voxel=mesh_from_ras @ affine)


def resample(data: np.ndarray, grid: Grid, fill=0) -> np.ndarray:
    """Nearest-voxel resampling of (I', J', K'[, C]) image data onto the grid (exact for a moved grid)."""
    out = np.full(grid.shape + data.shape[3:], fill, dtype=data.dtype, order="F")
    for k in range(grid.shape[2]):
        idx, inside = grid.source_indices(k, data.shape[:3])
        sl = data[idx[..., 0], idx[..., 1], idx[..., 2]]
        if data.ndim > 3:
            sl = np.where(inside[..., None], sl, fill)
        else:
            sl = np.where(inside, sl, fill)
        out[:, :, k] = sl
    return out


# ------------------------------------------------------------------------------------------- labels
def read_label_image(path: Path) -> img.Image:
    """The label map, after the header checks (2-D, affine, memory); integer values only."""
    header = img.read_header(path)
    spatial = header.shape[:3]
    if len(header.shape) < 3 or min(spatial) < 2 or any(n != 1 for n in header.shape[3:]):
        raise InputFileError(f"{path}: a {'x'.join(map(str, header.shape))} image is not a 3-D label map "
                             "(a 2-D image, a single slice or a multi-component image)")
    image = img.read_image(path)
    data = image.data.reshape(image.shape3)
    if not np.issubdtype(data.dtype, np.integer):
        if not np.isfinite(data).all() or not np.array_equal(data, np.round(data)):
            raise InputFileError(f"{path}: label values must be integers (found {data.dtype} values with fractions)")
        data = data.astype(np.int64)
    return img.Image(data=data, affine=image.affine, path=image.path)


def check_labels(values: np.ndarray, counts: np.ndarray, mapping: Mapping, path: Path) -> None:
    """Every image label is mapped (0 may stay unmapped: background) and every mapped label is present."""
    present = {int(v): int(c) for v, c in zip(values, counts, strict=True)}
    unmapped = [v for v in present if v not in mapping.labels and v != 0]
    if unmapped:
        shown = ", ".join(f"{v} ({present[v]:,} voxels)" for v in unmapped[:8]) + (" ..." if len(unmapped) > 8 else "")
        raise InputFileError(f"{path}: label(s) {shown} not in the mapping {mapping.path} (map them, or to \"ignore\")")
    absent = [v for v in mapping.labels if v not in present]
    if absent:
        names = ", ".join(f"{v} ({'+'.join(map(str, mapping.labels[v]))})" for v in absent[:8])
        raise InputFileError(f"{path}: mapped label(s) {names} of {mapping.path} not in the image")


def bit_grid(src: np.ndarray, mapping: Mapping, grid: Grid):
    """Bit-coded labels, side codes (0 none, 1 left, 2 right) and bone names per grid voxel."""
    values = sorted(mapping.labels)
    lut_index = {v: n + 1 for n, v in enumerate(values)}  # 0: unmapped (background)
    index = np.zeros(src.shape, np.int32)
    for v, n in lut_index.items():
        index[src == v] = n
    index = resample(index, grid)
    byte = np.zeros(len(values) + 1, np.uint8)
    side = np.zeros(len(values) + 1, np.uint8)
    bone = np.zeros(len(values) + 1, np.uint8)  # 0 none, 1 mandible, 2 hyoid, 3 styloid, 4 bone
    for v, n in lut_index.items():
        byte[n] = mapping.byte(v)
        side[n] = {"left": 1, "right": 2}.get(mapping.side(v) or "", 0)
        bone[n] = ("mandible", "hyoid", "styloid", "bone").index(mapping.bone(v)) + 1 if mapping.bone(v) else 0
    return byte[index], side[index], bone[index], index, values


def check_sides(labels, side, index, values, mapping: Mapping, grid: Grid, path: Path) -> None:
    """AnatomyError when a label named left lies on the subject's right by the affine (or the reverse)."""
    tongue = (labels & np.uint8(0xFF ^ BIT_BONE)) != 0
    i_all = np.nonzero(tongue)[0]
    if i_all.size == 0:
        raise InputFileError(f"{path}: no tongue tissue after mapping with {mapping.path}")
    mid = float(i_all.mean())
    for n, v in enumerate(values, start=1):
        s = mapping.side(v)
        if not s:
            continue
        i = np.nonzero(index == n)[0]
        if i.size == 0:
            continue
        lies = "left" if i.mean() > mid else "right"
        if lies != s:
            x = grid.spacing * i.mean() - grid.spacing * mid
            raise InputFileError(
                f"{mapping.path}: label {v} ({'+'.join(map(str, mapping.labels[v]))}) lies on the subject's {lies} "
                f"by the affine of {path} ({abs(x):.1f} mm {'left' if x > 0 else 'right'} of the tongue's midline): "
                "left and right disagree between the mapping and the image's orientation")


def derive_mucosa(labels: np.ndarray, spacing: float, thickness: float = MUCOSA_MM) -> np.ndarray:
    """Without a mucosa label: tongue voxels within ``thickness`` mm of its outside become mucosa, except
    where the tongue touches bone (there the muscles attach: the attachment sites are muscle voxels)."""
    tissue = (labels & np.uint8(0xFF ^ BIT_BONE)) != 0
    depth = ndimage.distance_transform_edt(tissue, sampling=spacing)
    # depth is centre to the nearest outside voxel's centre; less half a voxel, centre to the surface
    outer = tissue & (depth - spacing / 2 < thickness) & ~dilate26((labels & np.uint8(BIT_BONE)) != 0)
    out = labels.copy()
    out[outer] = BIT_MUCOSA
    return out


# ------------------------------------------------------------------------------------- attachments
def attachment_sites(labels: np.ndarray, side: np.ndarray, bone: np.ndarray) -> dict[str, np.ndarray]:
    """The eight sites of docs/design/frame-and-units.md §4 from the bone labels (as the phantom builds them:
    muscle voxels 26-adjacent to their bone; the bone sets: bone voxels 26-adjacent to tongue tissue)."""
    tongue = (labels & np.uint8(0xFF ^ BIT_BONE)) != 0
    i_mid = int(round(float(np.nonzero(labels & np.uint8(BIT_TV))[0].mean())))
    x_left = (np.arange(labels.shape[0]) > i_mid)[:, None, None]
    left = np.where(side == 1, True, np.where(side == 2, False, x_left))
    near = {name: dilate26(bone == code) for code, name in ((1, "mandible"), (2, "hyoid"), (3, "styloid"))}
    muscle = {bit: (labels & np.uint8(bit)) != 0 for bit in (BIT_GG, BIT_HG, BIT_SG)}
    sets = {
        "gg_mandible": muscle[BIT_GG] & near["mandible"],
        "gg_hyoid": muscle[BIT_GG] & near["hyoid"],
        "hg_hyoid_left": muscle[BIT_HG] & near["hyoid"] & left,
        "hg_hyoid_right": muscle[BIT_HG] & near["hyoid"] & ~left,
        "sg_styloid_left": muscle[BIT_SG] & near["styloid"] & left,
        "sg_styloid_right": muscle[BIT_SG] & near["styloid"] & ~left,
    }
    tongue_near = dilate26(tongue)
    sets["hyoid"] = (bone == 2) & tongue_near
    sets["mandible"] = (bone == 1) & tongue_near
    return {site: np.argwhere(mask) for site, mask in sets.items()}


# -------------------------------------------------------------------------------------- fibre image
def fractional_anisotropy(ev: np.ndarray) -> np.ndarray:
    """FA of (…, 3) eigenvalues."""
    mean = ev.mean(axis=-1, keepdims=True)
    num = np.sqrt(((ev - mean) ** 2).sum(axis=-1))
    den = np.sqrt((ev**2).sum(axis=-1))
    return np.sqrt(1.5) * np.divide(num, den, out=np.zeros_like(num), where=den > 0)


def principal_directions(tensor6: np.ndarray, order: str) -> tuple[np.ndarray, np.ndarray]:
    """(…, 6) RAS tensors -> (…, 3) principal eigenvectors and (…,) FA."""
    from .nifti_io import TENSOR_ORDERS

    flat = tensor6.reshape(-1, 6)
    vec_out = np.zeros((len(flat), 3))
    fa_out = np.zeros(len(flat))
    for start in range(0, len(flat), 1_000_000):  # 3x3 float64 per voxel: in chunks, not the whole volume
        chunk = flat[start : start + 1_000_000]
        t = np.zeros((len(chunk), 3, 3))
        for c, (r, s) in enumerate(TENSOR_ORDERS[order]):
            t[:, r, s] = t[:, s, r] = chunk[:, c]
        ev, vec = np.linalg.eigh(t)
        vec_out[start : start + len(chunk)] = vec[:, :, 2]
        fa_out[start : start + len(chunk)] = fractional_anisotropy(ev)
    return vec_out.reshape(tensor6.shape[:-1] + (3,)), fa_out.reshape(tensor6.shape[:-1])


def read_fibre_image(path: Path, labels_image: img.Image, fa_path: Path | None, resample_fibres: bool):
    """(dir (I', J', K', 3) RAS, fa (I', J', K')) on the label image's grid; kind "vector" or "tensor"."""
    header = img.read_header(path)
    if len(header.shape) < 4 or header.shape[-1] not in (3, 6, 7):
        raise InputFileError(f"{path}: a {'x'.join(map(str, header.shape))} image is not a fibre image "
                             "(a 3-component vector or a 6-component tensor per voxel)")
    image = img.read_image(path)
    data = np.asarray(image.data, float)
    kind = "vector" if data.shape[-1] == 3 else "tensor"
    if kind == "tensor":
        order = "fsl"
        if path.name.lower().endswith((".nii", ".nii.gz")):
            from .nifti_io import tensor_order

            order = tensor_order(path)
        elif data.shape[-1] == 7:
            data = data[..., 1:]
        bad = ~np.isfinite(data).all(axis=-1)
        direction, fa = principal_directions(np.where(bad[..., None], 0.0, data), order)
        direction[bad] = np.nan
        zero = ~bad & (np.abs(data).sum(axis=-1) == 0)
        direction[zero] = 0.0
    else:
        direction, fa = data, np.ones(data.shape[:3])
    if fa_path is not None:
        fa_img = img.read_image(fa_path)
        if fa_img.shape3 != image.shape3 or not np.allclose(fa_img.affine, image.affine, atol=1e-4):
            raise InputFileError(f"{fa_path}: FA image on a different grid from {path}")
        fa = np.asarray(fa_img.data, float).reshape(image.shape3)
    same = image.shape3 == labels_image.shape3 and np.allclose(image.affine, labels_image.affine, atol=1e-4)
    if not same:
        if not resample_fibres:
            raise InputFileError(
                f"{path}: fibre image on a different grid from the label map {labels_image.path} "
                f"({'x'.join(map(str, image.shape3))} vs {'x'.join(map(str, labels_image.shape3))} voxels or another "
                "affine): resample it, or pass --resample-fibres")
        to_fibre = np.linalg.inv(image.affine) @ labels_image.affine
        grid = _label_voxel_grid(labels_image.shape3, to_fibre)
        direction = resample(direction, grid, fill=0.0)
        fa = resample(np.asarray(fa, float), grid, fill=-1.0)
    return direction, fa, kind


def _label_voxel_grid(shape3, label_to_fibre: np.ndarray) -> Grid:
    """A Grid whose voxels are the label image's own (identity frame), sampling the fibre image."""
    # Grid.source_indices computes grid voxel (i, j, k) at (h i, h j, h (K-1-k)); undo the k flip here.
    flip = np.eye(4)
    flip[2, 2], flip[2, 3] = -1.0, shape3[2] - 1
    return Grid(shape=tuple(shape3), spacing=1.0, mesh_from_ras=np.eye(4), exact=False,
                mesh_from_voxel=flip @ np.linalg.inv(label_to_fibre))


def check_fibres_over_tongue(direction, fa, muscle_src: np.ndarray, path: Path) -> None:
    """InputFileError on NaN or zero-length fibre vectors in the tongue's muscle voxels (outside the fibre
    image, fa = −1, is allowed: the control vectors fill in there)."""
    covered = muscle_src & (fa >= 0)
    bad = covered & (~np.isfinite(direction).all(axis=-1) | (np.linalg.norm(np.nan_to_num(direction), axis=-1) == 0))
    if bad.any():
        first = tuple(int(v) for v in np.argwhere(bad)[0])
        raise InputFileError(f"{path}: {int(bad.sum()):,} NaN or zero-length fibre vector(s) over the tongue "
                             f"(first at voxel {first})")


# ------------------------------------------------------------------------------------ control vectors
def control_fields(mapping: Mapping, labels: np.ndarray, grid: Grid, fimage: FibreImage | None):
    """prefix -> (FibreField in mm, where it came from)."""
    fields, sources = {}, {}
    lin = grid.mesh_from_ras[:3, :3]
    h = grid.spacing
    step = max(int(round(6.0 / h)), 1)
    for prefix, bit in FIELD_REGION.items():
        if prefix in mapping.control_vectors:
            p, d = read_control_vectors(mapping.control_vectors[prefix])
            loc = p @ lin.T + grid.mesh_from_ras[:3, 3]
            fields[prefix] = FibreField(loc=loc, dir=d @ lin.T)
            sources[prefix] = f"mapping: {mapping.control_vectors[prefix].name}"
            continue
        region = (labels & np.uint8(bit)) != 0
        if prefix in ("tr", "ve"):
            region &= ~((labels & np.uint8(BIT_GG)) != 0)  # the TV body, not the GG/TV overlap
        if fimage is not None and prefix not in ("tr", "ve"):
            good = region & (fimage.fa >= fimage.fa_threshold) & (np.linalg.norm(fimage.dir, axis=-1) > 0)
            ijk = lattice_points(good, step) if good.any() else np.zeros((0, 3), int)
            if len(ijk):
                fields[prefix] = FibreField(loc=_mm(ijk, grid), dir=fimage.dir[tuple(ijk.T)].astype(float))
                sources[prefix] = "fibre image, sampled on a 6 mm lattice of the muscle"
                continue
        if prefix in DEFAULT_DIRECTIONS and region.any():
            ijk = lattice_points(region, step)
            fields[prefix] = FibreField(loc=_mm(ijk, grid), dir=np.tile(DEFAULT_DIRECTIONS[prefix], (len(ijk), 1)))
            sources[prefix] = f"default direction {DEFAULT_DIRECTIONS[prefix]} (mesh frame)"
            continue
        raise InputFileError(f"{mapping.path}: no fibre directions for {prefix}: give [control_vectors] {prefix} = FILE "
                             "or a fibre image (--fibres) that covers that muscle above the FA threshold")
    return fields, sources


def _mm(ijk: np.ndarray, grid: Grid) -> np.ndarray:
    from tonguepipe.frame import voxel_to_mm

    return voxel_to_mm(ijk, shape=grid.shape, spacing=grid.spacing)


# --------------------------------------------------------------------------------------- the import
def import_anatomy(
    labels_path: str | Path,
    mapping_path: str | Path,
    *,
    fibres_path: str | Path | None = None,
    fa_path: str | Path | None = None,
    bones: dict[str, str | Path] | None = None,
    voxel_mm: float | None = None,
    resample_fibres: bool = False,
    fa_threshold: float = 0.2,
) -> Anatomy:
    """Build the anatomy of a label map (see the module docstring); raises InputFileError/AnatomyError."""
    labels_path, mapping_path = Path(labels_path), Path(mapping_path)
    if not 0 <= fa_threshold <= 1:
        raise AnatomyError(f"FA threshold {fa_threshold} outside 0..1")
    if voxel_mm is not None and not 0.05 <= voxel_mm <= 5:
        raise AnatomyError(f"voxel size {voxel_mm} mm outside 0.05-5")
    mapping = read_mapping(mapping_path)
    src = read_label_image(labels_path)
    values, counts = np.unique(src.data, return_counts=True)
    check_labels(values, counts, mapping, labels_path)
    grid = plan_grid(src.affine, src.shape3, voxel_mm)
    labels, side, bone, index, order = bit_grid(src.data, mapping, grid)
    check_sides(labels, side, index, order, mapping, grid, labels_path)

    if bones:
        from .surfaces import voxelise_bone

        codes = {"mandible": 1, "hyoid": 2, "styloid": 3, "bone": 4}
        for name, path in bones.items():
            if name not in codes:
                raise InputFileError(f"{path}: bone surface name {name!r} (mandible, hyoid, styloid or bone)")
            mask = voxelise_bone(Path(path), grid) & ((labels & np.uint8(0xFF ^ BIT_BONE)) == 0)
            labels[mask] = BIT_BONE
            bone[mask] = codes[name]
    mucosa_note = "from the mapping"
    if not mapping.values_named("mucosa"):
        labels = derive_mucosa(labels, grid.spacing)
        mucosa_note = f"derived: the tongue voxels within {MUCOSA_MM} mm of its outside (no mucosa label)"

    fimage, fibre_note = None, None
    if fibres_path is not None:
        muscle_byte = np.uint8(sum(MUSCLE_BITS))
        muscle_src = (np.vectorize(lambda v: mapping.byte(int(v)) if int(v) in mapping.labels else 0,
                                   otypes=[np.uint8])(values)[np.searchsorted(values, src.data)] & muscle_byte) != 0
        direction, fa, kind = read_fibre_image(Path(fibres_path), src, Path(fa_path) if fa_path else None,
                                               resample_fibres)
        check_fibres_over_tongue(direction, fa, muscle_src, Path(fibres_path))
        direction = np.nan_to_num(direction) @ (grid.mesh_from_ras[:3, :3]).T  # RAS components -> mesh
        norm = np.linalg.norm(direction, axis=-1, keepdims=True)
        direction = np.divide(direction, norm, out=np.zeros_like(direction), where=norm > 0)
        fimage = FibreImage(dir=resample(direction.astype(np.float32), grid, fill=np.float32(0)),
                            fa=resample(np.asarray(fa, np.float32), grid, fill=np.float32(-1)),
                            fa_threshold=float(fa_threshold))
        fibre_note = f"{kind} image {Path(fibres_path).name}" + (f", FA from {Path(fa_path).name}" if fa_path else "")

    fields, sources = control_fields(mapping, labels, grid, fimage)
    attachments = attachment_sites(labels, side, bone)
    meta = {
        "volume": {"shape": list(grid.shape), "voxel_mm": grid.spacing, "source": f"import: {labels_path.name}"},
        "import": {
            "labels": str(labels_path), "mapping": str(mapping_path), "rule": RULE_TEXT,
            "image_affine": _rows(src.affine), "mesh_from_ras": _rows(grid.mesh_from_ras),
            "image_shape": list(src.shape3), "image_voxel_mm": [round(float(s), 9) for s in src.spacing],
            "resampled": not grid.exact,
            "resampling": "none: the voxels are the grid up to axis order and flips" if grid.exact else
            f"nearest image voxel to each {grid.spacing} mm grid voxel centre (labels kept)",
            "mucosa": mucosa_note, "bone_surfaces": [f"{k}={v}" for k, v in (bones or {}).items()],
        },
        "fibre_sources": dict(sources),
    }
    if fimage is not None:
        meta["fibre_image"] = {"source": fibre_note, "fa_threshold": float(fa_threshold)}
    anatomy = Anatomy(labels=labels, spacing=grid.spacing, fibres=fields, attachments=attachments, meta=meta,
                      fibre_image=fimage)
    try:
        check_anatomy(anatomy, str(labels_path))
    except AnatomyError as exc:
        raise AnatomyError(f"{exc} (after mapping with {mapping_path})") from None
    return anatomy


def _rows(m: np.ndarray) -> list[list[float]]:
    return [[round(float(v), 9) for v in row] for row in np.asarray(m)]
