"""A picture of an anatomy: mid-sagittal, axial and coronal slices of the consolidated grid, regions
coloured, bone grey, attachment voxels black, and the interpolated fibre directions drawn as short lines
(projected on the slice plane) on a coarse lattice of each muscle region; and a fourth panel, the right
half projected from the side, for the courses that no slice shows (IL, HG, SG, the geniohyoid line).
matplotlib with the Agg backend.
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
    """Draw the three slices and the side projection into ``out`` (PNG), atomically; returns the path."""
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
    fig, axes = plt.subplots(1, 4, figsize=(21, 5.6))
    for ax, (title, sl, (h_axis, v_axis)) in zip(axes[:3], views, strict=True):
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
    _side_projection(axes[3], anatomy, grid, bone, att, i0)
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


#: Drawn in the side projection, bottom to top: the muscles whose course the mid-sagittal slice misses.
PROJECTED = (7, 3, 4)  # IL, HG, SG


def _side_projection(ax, anatomy: Anatomy, grid, bone, att, i_mid: int) -> None:
    """The right half (x below the midline) seen from the right: the tongue's outline, IL, HG and SG
    projected along x (SG drawn over HG over IL), bone, attachment voxels, and the geniohyoid line from
    GG's insertion on the hyoid to its origin on the symphysis (the direction of the §6.2.3 hyoid shift)."""
    from matplotlib.colors import to_rgba

    s, K = anatomy.spacing, anatomy.shape[2]
    half = np.s_[:i_mid]
    tissue = (grid[half] > 0).any(axis=0)
    rgba = np.ones(tissue.shape + (4,))
    rgba[tissue] = to_rgba(REGION_COLOURS[1][1], 0.45)
    for value in PROJECTED:
        rgba[(grid[half] == value).any(axis=0)] = to_rgba(REGION_COLOURS[value][1])
    b2 = bone[half].any(axis=0)
    rgba[b2] = to_rgba(REGION_COLOURS[9][1])
    rgba[att[half].any(axis=0)] = (0, 0, 0, 1)
    ax.imshow(np.transpose(rgba, (1, 0, 2)), origin="upper", extent=(-0.5 * s, (tissue.shape[0] - 0.5) * s,
              -0.5 * s, (K - 0.5) * s), interpolation="nearest")
    from tonguepipe.frame import voxel_to_mm

    ends = [anatomy.attachments.get(site) for site in ("hyoid", "gg_mandible")]
    if all(e is not None and len(e) for e in ends):
        hy, md = (voxel_to_mm(np.asarray(e), anatomy.shape, s).mean(axis=0) for e in ends)
        ax.plot([hy[1], md[1]], [hy[2], md[2]], "k--", lw=1.2)
        ax.plot([hy[1], md[1]], [hy[2], md[2]], "ko", ms=4)
        ax.annotate("geniohyoid line", ((hy[1] + md[1]) / 2, (hy[2] + md[2]) / 2), xytext=(0, -14),
                    textcoords="offset points", ha="center", fontsize=8)
    ax.set_title("right half, projected: IL, HG, SG, bone")
    ax.set_xlabel("y (mm)")
    ax.set_ylabel("z (mm)")
    ax.set_aspect("equal")
    _zoom(ax, tissue | b2, s, True, K)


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
