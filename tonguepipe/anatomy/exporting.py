"""`tonguepipe anatomy export`: any anatomy folder -> a label map, its mapping, a fibre vector image and the
control vectors, in NIfTI or NRRD, so that 3D Slicer or ITK-SNAP open (and edit) it and ``anatomy import``
takes it back unchanged (docs/anatomy.md#exporting).

* **Labels.** One label value per distinct combination of App. B bits in the volume, with the side
  (``_left``/``_right``) on the paired muscles HG, SG, IL (the subject's left is x above the midline, the
  centre sagittal slice of TV, as in ``assign``), and the bone split into its connected pieces: the piece
  that holds the ``mandible`` set is the mandible, the ``hyoid`` set's the hyoid, a piece beside a styloid
  site a styloid (with its side), any other piece ``bone``. So an import rebuilds every attachment site.
* **Orientation.** The inverse of the stated rule of ``importing``: an imported folder goes back to its
  image's scanner frame (``[import] mesh_from_ras``); any other folder gets RAS = (−x, y, z), so its first
  voxel (i = 0, j = 0, k = K − 1) sits at the world origin.
* **Fibres.** The folder's fibre image when it has one (with its FA as a second image), else each muscle
  voxel's direction interpolated from its own muscle's control vectors (codes 5 and 8: ``tr``), in RAS.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from scipy import ndimage

from tonguepipe.errors import AnatomyError
from tonguepipe.frame import voxel_to_mm
from tonguepipe.model import Anatomy

from . import image as img
from .fibres import interpolate
from .formats import BIT_BONE, BIT_GG, BIT_HG, BIT_IL, BIT_MUCOSA, BIT_SG, BIT_SL, BIT_TV, consolidate
from .mapping import Mapping, Region, write_control_vectors, write_mapping
from .phantom import dilate26

FORMATS = {"nifti": ".nii.gz", "nrrd": ".nrrd"}
BIT_NAMES = ((BIT_GG, "GG"), (BIT_HG, "HG"), (BIT_SG, "SG"), (BIT_TV, "TV"), (BIT_SL, "SL"), (BIT_IL, "IL"),
             (BIT_MUCOSA, "mucosa"))
PAIRED_BITS = BIT_HG | BIT_SG | BIT_IL
BONE_NAMES = ("mandible", "hyoid", "styloid", "bone")
CODE_FIELD = {2: "gg", 3: "hg", 4: "sg", 5: "tr", 6: "sl", 7: "il", 8: "tr"}
RAS_FROM_MESH_DEFAULT = np.diag([-1.0, 1.0, 1.0, 1.0])


def ras_from_mesh(anatomy: Anatomy) -> np.ndarray:
    m = anatomy.meta.get("import", {}).get("mesh_from_ras")
    return np.linalg.inv(np.asarray(m, float)) if m is not None else RAS_FROM_MESH_DEFAULT.copy()


def voxel_affine(anatomy: Anatomy) -> np.ndarray:
    """(4, 4) voxel (i, j, k) -> RAS mm of the folder's grid (the frame of docs/design/frame-and-units.md §2)."""
    h, k_last = anatomy.spacing, anatomy.shape[2] - 1
    v = np.array([[h, 0, 0, 0], [0, h, 0, 0], [0, 0, -h, h * k_last], [0, 0, 0, 1.0]])
    return ras_from_mesh(anatomy) @ v


def bone_pieces(anatomy: Anatomy, midline_i: int) -> tuple[np.ndarray, np.ndarray]:
    """(bone code 0-4 per voxel: 0 none, 1 mandible, 2 hyoid, 3 styloid, 4 bone; side 0/1 left/2 right)."""
    bone = (anatomy.labels & np.uint8(BIT_BONE)) != 0
    pieces, n = ndimage.label(bone, structure=np.ones((3, 3, 3), bool))
    code = np.zeros(n + 1, np.uint8)
    side = np.zeros(n + 1, np.uint8)
    att = anatomy.attachments
    styloid_sites = np.zeros(anatomy.shape, bool)
    for s in ("sg_styloid_left", "sg_styloid_right"):
        if s in att and len(att[s]):
            styloid_sites[tuple(np.asarray(att[s]).T)] = True
    near_styloid = dilate26(styloid_sites)
    for c, name in ((1, "mandible"), (2, "hyoid")):
        if name in att and len(att[name]):
            ids = np.unique(pieces[tuple(np.asarray(att[name]).T)])
            code[ids[ids > 0]] = c
    for p in np.unique(pieces[near_styloid & bone]):
        if p > 0 and code[p] == 0:
            code[p] = 3
    code[1:][code[1:] == 0] = 4
    for p in np.flatnonzero(code == 3):
        side[p] = 1 if np.nonzero(pieces == p)[0].mean() > midline_i else 2
    return code[pieces], side[pieces]


def label_map(anatomy: Anatomy) -> tuple[np.ndarray, dict[int, tuple[Region, ...]]]:
    """(label volume, value -> regions): one value per (bits, side, bone piece) combination."""
    labels = anatomy.labels
    tv_i = np.nonzero(labels & np.uint8(BIT_TV))[0]
    if tv_i.size == 0:
        raise AnatomyError("export: the TV region is empty (the midline for the sides comes from it)")
    mid = int(round(float(tv_i.mean())))
    left = (np.arange(anatomy.shape[0]) > mid)[:, None, None]
    bone_code, bone_side = bone_pieces(anatomy, mid)
    paired = (labels & np.uint8(PAIRED_BITS)) != 0
    side = np.where(bone_code > 0, bone_side, np.where(paired, np.where(left, 1, 2), 0)).astype(np.int32)
    key = labels.astype(np.int32) + 256 * side + 1024 * bone_code.astype(np.int32)
    keys, inverse = np.unique(key, return_inverse=True)
    keys = list(keys)
    regions: dict[int, tuple[Region, ...]] = {}
    value = 0
    values = np.zeros(len(keys), np.int32)
    for n, k in enumerate(keys):
        if k == 0:
            values[n] = 0
            regions[0] = (Region("background"),)
            continue
        value += 1
        values[n] = value
        byte, s, b = k % 256, (k // 256) % 4, k // 1024
        side_name = {1: "left", 2: "right"}.get(s)
        if b:
            names = (Region(BONE_NAMES[b - 1], side_name if BONE_NAMES[b - 1] == "styloid" else None),)
        else:
            names = tuple(Region(n_, side_name if bit & PAIRED_BITS else None) for bit, n_ in BIT_NAMES if byte & bit)
        regions[value] = names
    dtype = np.uint8 if value < 256 else np.uint16
    out = values[inverse.reshape(labels.shape)].astype(dtype)
    return np.asfortranarray(out), regions


def fibre_vectors(anatomy: Anatomy) -> tuple[np.ndarray, np.ndarray | None]:
    """(I, J, K, 3) unit fibre directions, mesh frame, per muscle voxel; the FA (or None)."""
    if anatomy.fibre_image is not None:
        return np.asarray(anatomy.fibre_image.dir, np.float32), np.asarray(anatomy.fibre_image.fa, np.float32)
    grid = consolidate(anatomy.labels)
    out = np.zeros(anatomy.shape + (3,), np.float32)
    for code, prefix in CODE_FIELD.items():
        ijk = np.argwhere(grid == code)
        if not len(ijk):
            continue
        if prefix not in anatomy.fibres:
            raise AnatomyError(f"export: no control vectors fibres/{prefix}_loc.txt for consolidated code {code}")
        pts = voxel_to_mm(ijk, shape=anatomy.shape, spacing=anatomy.spacing)
        out[tuple(ijk.T)] = interpolate(anatomy.fibres[prefix], pts)
    return out, None


def export_anatomy(anatomy: Anatomy, out: str | Path, fmt: str, *, source: str = "") -> list[Path]:
    """Write the label map, mapping.toml, the fibre image (+ FA) and control_vectors/ into ``out``."""
    if fmt not in FORMATS:
        raise AnatomyError(f"export: unknown format {fmt!r} (nifti or nrrd)")
    out = Path(out)
    ext = FORMATS[fmt]
    labels, regions = label_map(anatomy)
    vectors, fa = fibre_vectors(anatomy)
    affine = voxel_affine(anatomy)
    lin = ras_from_mesh(anatomy)[:3, :3]
    written = [img.write_image(out / f"labels{ext}", labels, affine)]
    written.append(img.write_image(out / f"fibres{ext}", (vectors @ lin.T).astype(np.float32), affine, vector=True))
    if fa is not None:
        written.append(img.write_image(out / f"fa{ext}", fa, affine))
    controls = {}
    for prefix, field in anatomy.fibres.items():
        pts = np.c_[np.asarray(field.loc, float), np.ones(len(field.loc))] @ ras_from_mesh(anatomy).T
        controls[prefix] = write_control_vectors(out / "control_vectors" / f"{prefix}.txt", pts[:, :3],
                                                 np.asarray(field.dir, float) @ lin.T)
    written += list(controls.values())
    fa_opt = f" --fa {out / ('fa' + ext)}" if fa is not None else ""
    comment = (f"tonguepipe anatomy export of {source or 'an anatomy folder'}: label value = App. B region(s).\n"
               f"Import again: tonguepipe anatomy import {out / ('labels' + ext)} --mapping {out / 'mapping.toml'} "
               f"--fibres {out / ('fibres' + ext)}{fa_opt} --out DIR")
    written.append(write_mapping(Mapping(labels=regions, path=out / "mapping.toml", control_vectors=controls),
                                 out / "mapping.toml", comment))
    return written
