"""Pictures of a mesh's surface: views from the right, the front and the top (matplotlib, Agg).

The mesh frame (docs/design/frame-and-units.md §2) has x left-right, y anterior (+), z superior (+). Each view is an orthographic
projection drawn on plain 2-D axes in mm: "right" looks along −x (anterior to the right of the picture,
as the dissertation's sagittal figures), "front" along −y (from the tip; x grows to the left), "top" along
−z. Only boundary triangles facing the camera are drawn (the outward orientation makes back-face culling
exact), painted far to near (depth sort per triangle) and shaded by a Lambert term with a light over the
viewer's shoulder. Projecting ourselves instead of using mplot3d gives exact axes in mm and a depth order
that does not depend on matplotlib's 3-D sorting.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from tonguepipe.mesh import surface
from tonguepipe.model import Mesh

#: name -> (camera direction (from the object to the camera), screen-x axis, screen-y axis, invert screen-x)
VIEWS = {
    "right": (np.array([1.0, 0.0, 0.0]), 1, 2, False),
    "front": (np.array([0.0, 1.0, 0.0]), 0, 2, True),
    "top": (np.array([0.0, 0.0, 1.0]), 0, 1, False),
}
AXIS_NAMES = ("x", "y", "z")


FLESH = (0.86, 0.45, 0.45)


def _shade(normals: np.ndarray, camera: np.ndarray, base: np.ndarray | None = None) -> np.ndarray:
    """(n, 4) RGBA face colours: ``base`` (n, 3) RGB (default a flesh tone) scaled by a Lambert term (light
    from the camera, above)."""
    light = camera + np.array([0.0, 0.0, 0.6]) + 0.3 * np.roll(camera, 1)
    light /= np.linalg.norm(light)
    lambert = np.clip(normals @ light, 0.0, 1.0)
    base = np.broadcast_to(np.asarray(FLESH if base is None else base, float), (len(normals), 3))
    rgb = base * (0.25 + 0.75 * lambert[:, None])
    return np.column_stack([rgb, np.ones(len(rgb))])


def draw_surface(ax, points: np.ndarray, faces: np.ndarray, view: str = "right",
                 rgb: np.ndarray | None = None) -> None:
    """Draw the outward triangles ``faces`` of ``points`` on 2-D axes ``ax`` as seen in ``view``: back faces
    culled, far to near, Lambert-shaded ``rgb`` (n_faces, 3) colours (default flesh). Sets the screen
    orientation (mm, equal aspect); the caller sets the limits."""
    from matplotlib.collections import PolyCollection

    camera, sx, sy, invert = VIEWS[view]
    points = np.asarray(points, dtype=float)
    normals, _ = surface.face_normals(points, faces)
    tri = points[faces]
    front = normals @ camera > 0  # back-face culling
    order = np.argsort(tri[front].mean(axis=1) @ camera, kind="stable")  # far first: the painter's algorithm
    base = None if rgb is None else np.asarray(rgb, float)[front][order]
    colours = _shade(normals[front][order], camera, base)
    # Edges in the face colour hide the hairline gaps antialiasing leaves between triangles.
    ax.add_collection(PolyCollection(tri[front][order][:, :, [sx, sy]], facecolors=colours, edgecolors=colours,
                                     linewidths=0.2))
    if invert:
        ax.invert_xaxis()
    ax.set_aspect("equal")


def render(
    mesh: Mesh,
    out: str | os.PathLike,
    *,
    views: tuple[str, ...] = ("right", "front", "top"),
    title: str | None = None,
    dpi: int = 110,
) -> Path:
    """Write a PNG with one panel per view of the mesh's boundary; returns the path (written atomically)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from tonguepipe.atomic import atomic_path

    faces = surface.boundary_faces(mesh.tets)
    points = np.asarray(mesh.points, dtype=float)
    fig, axes = plt.subplots(1, len(views), figsize=(4.4 * len(views), 4.4), squeeze=False)
    for ax, name in zip(axes[0], views, strict=True):
        _, sx, sy, _ = VIEWS[name]
        ax.set_xlim(points[:, sx].min() - 2, points[:, sx].max() + 2)
        ax.set_ylim(points[:, sy].min() - 2, points[:, sy].max() + 2)
        draw_surface(ax, points, faces, name)
        ax.set_xlabel(f"{AXIS_NAMES[sx]} (mm)")
        ax.set_ylabel(f"{AXIS_NAMES[sy]} (mm)")
        ax.tick_params(labelsize=7)
        ax.grid(True, lw=0.3, alpha=0.5)
        ax.set_axisbelow(True)
        ax.set_title(f"from the {name}")
    fig.suptitle(title or f"{mesh.n_nodes:,} nodes, {mesh.n_el:,} tetrahedra")
    fig.tight_layout()
    out = Path(out)
    with atomic_path(out) as tmp:
        fig.savefig(tmp, dpi=dpi, format="png")
    plt.close(fig)
    return out
