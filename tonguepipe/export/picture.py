"""A picture of a VTU file: its (deformed) surface coloured by a field, as ParaView would show it.

``tonguepipe export picture run.vtu --field von_mises --out run.png`` reads the VTU with meshio, warps
the mesh by its ``displacement`` point data (unless ``--no-warp``), draws the boundary triangles of its
tetrahedra from the chosen views (:func:`tonguepipe.mesh.render.draw_surface`: orthographic, mm) on
ParaView's grey-blue background and colours them by a cell field (each face takes its tetrahedron's
value), by a point field (the mean of its corners), or by a vector field's magnitude, with ParaView's
cool-to-warm map and a colour bar. Integer cell fields (``muscle``, ``control``, ``tissue``) get one
colour per value and a legend. Works on the files of ``export vtu``, ``assign`` (model.vtu) and
``tonguepipe-solve -p run.vtu``.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from tonguepipe.errors import InputFileError

BACKGROUND = (0.32, 0.34, 0.43)   # ParaView's default background


def _field(m, name: str) -> tuple[np.ndarray, str, str]:
    """(values, "cell"|"point", label) of a VTU field over the tetra cells or the points; vectors -> |magnitude|."""
    if name in m.cell_data:
        blocks = [b for b, c in zip(m.cell_data[name], m.cells, strict=True) if c.type == "tetra"]
        v, where = np.concatenate(blocks), "cell"
    elif name in m.point_data:
        v, where = np.asarray(m.point_data[name]), "point"
    else:
        known = sorted(set(m.cell_data) | set(m.point_data))
        raise InputFileError(f"no field {name!r} in the VTU (fields: {', '.join(known)})")
    v, label = np.asarray(v), name
    if v.ndim == 2 and v.shape[1] == 3:
        v, label = np.linalg.norm(v, axis=1), f"|{name}|"
    elif v.ndim == 2:
        v, label = v[:, 0], f"{name}[0]"
    return v, where, label


def render_vtu(path: str | os.PathLike, out: str | os.PathLike, *, field: str = "von_mises",
               views: tuple[str, ...] = ("right", "front"), warp: bool = True, title: str | None = None,
               value_range: tuple[float, float] | None = None) -> Path:
    """Write a PNG of the VTU's surface coloured by ``field`` (over ``value_range``, default the field's
    range); returns its path (written atomically)."""
    import meshio

    from tonguepipe.analysis.plots import _plt, _save
    from tonguepipe.layout.output_dir import check_output_file
    from tonguepipe.mesh.render import VIEWS, draw_surface
    from tonguepipe.mesh.surface import boundary_elements, boundary_faces

    path = Path(path)
    check_output_file(out, path)
    try:
        m = meshio.read(path)
    except Exception as exc:   # meshio raises many kinds for a bad file
        raise InputFileError(f"{path}: not a readable VTU file ({exc})") from None
    blocks = [c.data for c in m.cells if c.type == "tetra"]
    if not blocks:
        raise InputFileError(f"{path}: no tetrahedra to draw")
    tets = np.concatenate(blocks)
    for v in views:
        if v not in VIEWS:
            raise InputFileError(f"unknown view {v!r} (views: {', '.join(VIEWS)})")
    values, where, label = _field(m, field)
    points = np.asarray(m.points, float)
    if warp and "displacement" in m.point_data:
        points = points + np.asarray(m.point_data["displacement"], float)
    faces = boundary_faces(tets)
    face_value = values[boundary_elements(tets)] if where == "cell" else values[faces].mean(axis=1)
    plt = _plt()
    categorical = np.issubdtype(values.dtype, np.integer)
    if categorical:
        levels = np.unique(values)
        cmap = plt.get_cmap("tab20" if len(levels) > 10 else "tab10")
        lut = {int(k): cmap(i % cmap.N)[:3] for i, k in enumerate(levels)}
        rgb = np.array([lut[int(k)] for k in face_value])
    else:
        cmap = plt.get_cmap("coolwarm")
        lo, hi = value_range or (float(np.min(values)), float(np.max(values)))
        norm = plt.Normalize(lo, max(hi, lo + 1e-12))
        rgb = cmap(norm(face_value))[:, :3]
    fig, axes = plt.subplots(1, len(views), figsize=(4.6 * len(views) + 1.2, 4.4), squeeze=False,
                             facecolor=BACKGROUND)
    for ax, view in zip(axes[0], views, strict=True):
        _, sx, sy, _ = VIEWS[view]
        ax.set_facecolor(BACKGROUND)
        ax.set_xlim(points[:, sx].min() - 2, points[:, sx].max() + 2)
        ax.set_ylim(points[:, sy].min() - 2, points[:, sy].max() + 2)
        draw_surface(ax, points, faces, view, rgb)
        ax.set_axis_off()
        ax.set_title(f"from the {view}", color="white", fontsize=10)
    fig.suptitle(title or f"{path.name}: {label}", color="white", x=0.02, ha="left")
    if categorical:
        from matplotlib.patches import Patch

        leg = fig.legend(handles=[Patch(color=lut[int(k)], label=str(int(k))) for k in levels], loc="center right",
                         fontsize=8, title=field, frameon=False, labelcolor="white")
        leg.get_title().set_color("white")
        fig.tight_layout(rect=(0, 0, 0.88, 0.95))
    else:
        fig.tight_layout(rect=(0, 0, 0.9, 0.95))
        cax = fig.add_axes((0.915, 0.15, 0.018, 0.7))
        cb = fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=cmap), cax=cax)
        cb.set_label(label, color="white")
        cb.ax.tick_params(colors="white")
    return _save(fig, out)
