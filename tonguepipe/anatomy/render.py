"""A picture of an anatomy: mid-sagittal, axial and coronal slices of the consolidated grid, regions
coloured, bone grey, attachment voxels black, and the interpolated fibre directions drawn as short lines
(projected on the slice plane) on a coarse lattice of each muscle region. matplotlib with the Agg backend.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from tonguepipe.atomic import atomic_path
from tonguepipe.errors import AnatomyError
from tonguepipe.model import Anatomy

from .fibres import interpolate
from .formats import BIT_BONE, consolidate

# Consolidated value -> (name, colour); 9 = bone (drawn from the bone bit).
REGION_COLOURS = {
    1: ("mucosa", "#f4a6a6"),
    2: ("GG", "#3b6fd8"),
    3: ("HG", "#2ca02c"),
    4: ("SG", "#ff7f0e"),
    5: ("TV", "#e9d36a"),
    6: ("SL", "#9467bd"),
    7: ("IL", "#17becf"),
    8: ("GG+TV", "#8fb3ff"),
    9: ("bone", "#9a9a9a"),
}
# Consolidated value -> fibre file used for the drawn directions (TV shows transversus, 8 the GG fan).
REGION_FIBRES = {2: "gg", 3: "hg", 4: "sg", 5: "tr", 6: "sl", 7: "il", 8: "gg"}


def slice_indices(anatomy: Anatomy, grid: np.ndarray) -> tuple[int, int, int]:
    """(i, j, k) of the slices: the tissue's mid-sagittal plane (meta midline or tissue centre in x), and
    the axial and coronal planes through the tissue's centre of mass."""
    ijk = np.argwhere(grid[::2, ::2, ::2] > 0) * 2
    if len(ijk) == 0:
        raise AnatomyError("anatomy has no tongue tissue to render")
    centre = ijk.mean(axis=0)
    mid_x = anatomy.meta.get("phantom", {}).get("midline_x_mm")
    i = int(round(mid_x / anatomy.spacing)) if mid_x is not None else int(round(centre[0]))
    return i, int(round(centre[1])), int(round(centre[2]))


def colour_image(grid2d: np.ndarray, bone2d: np.ndarray) -> np.ndarray:
    """(a, b) consolidated values + bone mask -> (a, b, 4) RGBA float image."""
    from matplotlib.colors import to_rgba

    lut = np.ones((10, 4))
    for v, (_, c) in REGION_COLOURS.items():
        lut[v] = to_rgba(c)
    values = np.where(bone2d, 9, grid2d)
    return lut[values]


def render_anatomy(
    anatomy: Anatomy, out: str | os.PathLike, *, lattice_mm: float = 4.0, dpi: int = 130
) -> Path:
    """Draw the three slices into ``out`` (PNG), atomically; returns the path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection
    from matplotlib.patches import Patch

    grid = consolidate(anatomy.labels)
    bone = (anatomy.labels & np.uint8(BIT_BONE)) != 0
    i0, j0, k0 = slice_indices(anatomy, grid)
    s = anatomy.spacing
    K = anatomy.shape[2]
    step = max(int(round(lattice_mm / s)), 1)
    att = np.zeros(anatomy.shape, bool)
    for ijk in anatomy.attachments.values():
        att[tuple(np.asarray(ijk).T)] = True

    # (title, 2-D slice of grid, of bone, of attachments, which mm axes go horizontal/vertical, fixed index)
    views = [
        ("mid-sagittal  x = %.1f mm" % (i0 * s), np.s_[i0, :, :], (1, 2)),
        ("axial  z = %.1f mm" % ((K - 1 - k0) * s), np.s_[:, :, k0], (0, 1)),
        ("coronal  y = %.1f mm" % (j0 * s), np.s_[:, j0, :], (0, 2)),
    ]
    fig, axes = plt.subplots(1, 3, figsize=(16, 5.6))
    for ax, (title, sl, (h_axis, v_axis)) in zip(axes, views, strict=True):
        g2, b2, a2 = grid[sl], bone[sl], att[sl]
        rgba = colour_image(g2, b2)
        rgba[a2] = (0, 0, 0, 1)
        # Voxel-index axes of the 2-D slice -> mm extents (z flips: k grows downwards).
        ext_h = (-0.5 * s, (g2.shape[0] - 0.5) * s)
        if v_axis == 2:
            img = np.transpose(rgba, (1, 0, 2))  # rows = k (top = superior)
            ax.imshow(
                img,
                origin="upper",
                extent=(ext_h[0], ext_h[1], -0.5 * s, (K - 0.5) * s),
                interpolation="nearest",
            )
        else:
            img = np.transpose(rgba, (1, 0, 2))
            ax.imshow(
                img,
                origin="lower",
                extent=(ext_h[0], ext_h[1], -0.5 * s, (g2.shape[1] - 0.5) * s),
                interpolation="nearest",
            )
        segs, cols = fibre_segments(anatomy, grid, sl, step, h_axis, v_axis)
        if len(segs):
            ax.add_collection(LineCollection(segs, colors=cols, linewidths=0.9))
        ax.set_title(title)
        ax.set_xlabel("xyz"[h_axis] + " (mm)")
        ax.set_ylabel("xyz"[v_axis] + " (mm)")
        ax.set_aspect("equal")
        _zoom(ax, g2 | b2, s, v_axis == 2, K)
    handles = [Patch(color=c, label=n) for _, (n, c) in sorted(REGION_COLOURS.items())]
    handles.append(Patch(color="k", label="attachments"))
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), frameon=False)
    src = anatomy.meta.get("volume", {}).get("source", "anatomy")
    fig.suptitle(
        f"{src}: {anatomy.shape[0]}x{anatomy.shape[1]}x{anatomy.shape[2]} voxels, {s} mm; lines = fibre directions"
    )
    fig.tight_layout(rect=(0, 0.06, 1, 0.95))
    out = Path(out)
    with atomic_path(out) as tmp:
        fig.savefig(tmp, dpi=dpi, format="png")
    plt.close(fig)
    return out


def fibre_segments(anatomy: Anatomy, grid, sl, step, h_axis, v_axis):
    """Short line segments (n, 2, 2) in mm on the slice plane, and their colours."""
    from matplotlib.colors import to_rgba

    s = anatomy.spacing
    shape = anatomy.shape
    full = np.zeros(shape, bool)
    full[sl] = True
    # A lattice in the slice plane (every index along the fixed axis, so the slice itself is on it).
    idx_fixed = [ax for ax in range(3) if ax not in (h_axis, v_axis)][0]
    lattice = np.zeros(shape, bool)
    sel = [slice(None, None, step)] * 3
    sel[idx_fixed] = slice(None)
    lattice[tuple(sel)] = True
    segs, cols = [], []
    half = 0.45 * step * s
    for value, prefix in REGION_FIBRES.items():
        field = anatomy.fibres.get(prefix)
        if field is None:
            continue
        ijk = np.argwhere(full & lattice & (grid == value))
        if len(ijk) == 0:
            continue
        from tonguepipe.frame import voxel_to_mm

        p = voxel_to_mm(ijk, shape, s)
        d = interpolate(field, p)
        dh, dv = d[:, h_axis], d[:, v_axis]
        norm = np.hypot(dh, dv)
        keep = norm > 0.2  # lines mostly out of the plane are not drawn
        ph, pv = p[keep, h_axis], p[keep, v_axis]
        dh, dv = dh[keep] / norm[keep] * half, dv[keep] / norm[keep] * half
        segs.append(np.stack([np.stack([ph - dh, pv - dv], 1), np.stack([ph + dh, pv + dv], 1)], 1))
        dark = np.array(to_rgba(REGION_COLOURS[value][1])) * 0.45
        dark[3] = 1.0
        cols += [dark] * int(keep.sum())
    if not segs:
        return np.zeros((0, 2, 2)), []
    return np.concatenate(segs), cols


def _zoom(ax, mask2d, s, vertical_is_z, K, margin_mm=6.0):
    """Limit the axes to the tissue and bone of the slice (plus a margin)."""
    ij = np.argwhere(mask2d)
    if len(ij) == 0:
        return
    h0, h1 = ij[:, 0].min() * s - margin_mm, ij[:, 0].max() * s + margin_mm
    if vertical_is_z:
        v = (K - 1 - ij[:, 1]) * s
    else:
        v = ij[:, 1] * s
    ax.set_xlim(h0, h1)
    ax.set_ylim(v.min() - margin_mm, v.max() + margin_mm)
