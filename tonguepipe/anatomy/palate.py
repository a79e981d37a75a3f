"""The hard palate (and the lingual faces of the upper incisors) as a triangulated surface: the phantom's,
built from its labels, and the anatomy folder's ``palate.stl`` (issue 31, item 3).

The surface is open, in mesh-frame mm (:mod:`tonguepipe.frame`), its triangles wound so that their normals
point down into the oral cavity, towards the tongue (the outward normal of the bone it covers: the side
a contact pair presses on). The anatomy folder records it in ``anatomy.toml``'s ``[palate]`` table
(``file``, ``frame = "mesh"``, ``gap_mm``) and keeps it as ``palate.stl``; this module owns that file.

**The phantom's palate.** The dissertation's model has no palate and gives no tongue-palate distance
(§2 only describes postures made against it), so the clearance at rest is a stated choice,
:data:`PALATE_GAP_MM` = 3 mm at the narrowest point (under the highest point of the dorsum), growing to
``gap + 4 mm`` behind the incisors, where the tip rests low behind the lower incisors. The surface is a
sheet over the midline profile of the dorsum: a hard palate 48 mm long (a typical adult incisor to
posterior-nasal-spine length) ending at the lingual faces of the upper incisors, which stand ``gap`` mm
in front of the tip and reach 3 mm below its front-most point (the overbite); 34 mm wide (the arch
between the molars), its sides falling 9 mm from the vault to the alveolar processes, the incisors'
row curving back with the dental arch. Wherever that leaves less than ``gap`` mm to the tongue, the
palate is raised (the incisors moved forward) until it does not, so the gap is the least distance at
rest to the centres of the tongue's voxels, and over a flat dorsum the palate follows it at that gap.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from scipy import ndimage
from scipy.spatial import cKDTree

from tonguepipe.errors import AnatomyError, InputFileError
from tonguepipe.frame import voxel_to_mm
from tonguepipe.model import Surface

from .surfaces import load_triangles

PALATE_FILE = "palate.stl"
#: mm: the least tongue-palate distance of the phantom at rest (a choice: see the module docstring).
PALATE_GAP_MM = 3.0
PALATE_LENGTH_MM = 48.0
PALATE_HALF_WIDTH_MM = 17.0
VAULT_DROP_MM = 9.0
FRONT_EXTRA_MM = 4.0
OVERBITE_MM = 3.0
ARCH_BACK_MM = 8.0
STEP_MM = 1.5


# ------------------------------------------------------------------------------------------ the phantom's
def tongue_voxels_mm(tissue: np.ndarray, spacing: float) -> np.ndarray:
    """(n, 3) mm centres of the tongue's outermost voxels (``tissue``: (I, J, K) bool, the tongue's voxels;
    kept: those with a 6-neighbour outside it)."""
    shell = tissue & ~ndimage.binary_erosion(tissue)
    return voxel_to_mm(np.argwhere(shell), shape=tissue.shape, spacing=spacing)


def phantom_palate(tissue: np.ndarray, spacing: float, midline_x: float, gap_mm: float = PALATE_GAP_MM) -> Surface:
    """The phantom's palate over its tongue at rest (``tissue``: (I, J, K) bool, the tongue's voxels; see the
    module docstring); AnatomyError when there is no tongue to put it over."""
    if not gap_mm > 0:
        raise AnatomyError(f"phantom: palate gap {gap_mm} mm must be positive")
    pts = tongue_voxels_mm(tissue, spacing)
    if len(pts) == 0:
        raise AnatomyError("phantom: no tongue tissue to put a palate over")
    mid = pts[np.abs(pts[:, 0] - midline_x) <= max(1.0, spacing)]
    front = mid[np.argmax(mid[:, 1])]  # the tip's front-most point on the midline
    y_inc = front[1] + gap_mm
    y_post = y_inc - PALATE_LENGTH_MM
    # The midline top of the dorsum, z_top(y), smoothed over ~3 mm.
    ys = np.arange(y_post, front[1] + 1e-9, STEP_MM)
    top = np.full(len(ys), -np.inf)
    idx = np.clip(np.rint((mid[:, 1] - y_post) / STEP_MM).astype(int), 0, len(ys) - 1)
    np.maximum.at(top, idx, mid[:, 2])
    have = np.isfinite(top)
    top = np.interp(ys, ys[have], top[have])
    top = ndimage.gaussian_filter1d(top, 3.0 / STEP_MM, mode="nearest")
    y_high = ys[np.argmax(top)]
    extra = FRONT_EXTRA_MM * np.clip((ys - y_high) / max(y_inc - y_high, 1e-9), 0.0, 1.0)
    zc = top + gap_mm + extra
    # The profile: the palate from back to front, then down the incisors to their edges.
    z_edge = front[2] - OVERBITE_MM
    n_inc = max(int(np.ceil((zc[-1] - z_edge) / STEP_MM)), 2)
    prof_y = np.concatenate([ys, np.full(n_inc, y_inc)])
    prof_z = np.concatenate([zc, np.linspace(zc[-1], z_edge, n_inc + 1)[1:]])
    incisor = np.concatenate([np.zeros(len(ys)), np.linspace(0.0, 1.0, n_inc + 1)[1:]])
    front_w = np.clip((prof_y - (y_inc - 12.0)) / 12.0, 0.0, 1.0)  # the arch curves back in front
    u = np.linspace(-1.0, 1.0, int(np.ceil(2 * PALATE_HALF_WIDTH_MM / STEP_MM)) + 1)
    uu, tt = np.meshgrid(u, np.arange(len(prof_y)))
    x = midline_x + PALATE_HALF_WIDTH_MM * uu
    y = prof_y[tt] - ARCH_BACK_MM * front_w[tt] * uu**2
    z = prof_z[tt] - VAULT_DROP_MM * (1.0 - incisor[tt]) * uu**4
    is_inc = np.broadcast_to(incisor[tt] > 0, x.shape).ravel()
    verts = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
    verts[~is_inc] = _lift_clear(verts[~is_inc], pts, gap_mm, axis=2)  # the palate: up
    verts[is_inc] = _lift_clear(verts[is_inc], pts, gap_mm, axis=1)  # the incisors: forward
    faces = _grid_faces(len(prof_y), len(u))
    surface = Surface(verts, faces)
    return orient_towards(surface, pts)


def _lift_clear(verts: np.ndarray, tongue: np.ndarray, gap: float, axis: int) -> np.ndarray:
    """Move each vertex along +``axis`` just as far as it takes to stand ``gap`` mm clear of every tongue
    voxel centre (those within ``gap`` of it across that axis set the least coordinate it may take): the
    surface stays a graph over the other two axes, so it cannot fold."""
    other = [k for k in range(3) if k != axis]
    tree = cKDTree(tongue[:, other])
    v = verts.copy()
    for i, near in enumerate(tree.query_ball_point(v[:, other], gap)):
        if near:
            near = np.asarray(near)
            r2 = np.sum((tongue[near][:, other] - v[i, other]) ** 2, axis=1)
            v[i, axis] = max(v[i, axis], float(np.max(tongue[near, axis] + np.sqrt(np.maximum(gap * gap - r2, 0.0)))))
    return v


def _grid_faces(n_rows: int, n_cols: int) -> np.ndarray:
    """Two triangles per cell of an (n_rows, n_cols) vertex grid (row-major ids)."""
    r, c = np.meshgrid(np.arange(n_rows - 1), np.arange(n_cols - 1), indexing="ij")
    a = (r * n_cols + c).ravel()
    b, d, e = a + 1, a + n_cols, a + n_cols + 1
    return np.concatenate([np.stack([a, b, e], 1), np.stack([a, e, d], 1)]).astype(np.int64)


def orient_towards(surface: Surface, points: np.ndarray) -> Surface:
    """The surface (consistently wound) with its winding turned, if need be, so that most faces' normals
    point to the nearest of ``points``."""
    c = surface.centroids
    _, near = cKDTree(points).query(c)
    if np.median(np.einsum("ij,ij->i", points[near] - c, surface.normals)) >= 0:
        return surface
    return Surface(surface.vertices, surface.faces[:, [0, 2, 1]])


# --------------------------------------------------------------------------------------------- the file
def write_palate(surface: Surface, path: Path) -> None:
    """Write the surface as a binary STL (mesh-frame mm), atomically."""
    import trimesh

    from tonguepipe.atomic import atomic_path

    mesh = trimesh.Trimesh(surface.vertices, surface.faces, process=False)
    with atomic_path(path) as tmp:
        mesh.export(str(tmp), file_type="stl")


def read_palate(path: Path) -> Surface:
    """The palate surface of an STL or OBJ file in mesh-frame mm; InputFileError naming the file when it
    is missing, unreadable or empty (the frame and the orientation are checked by :func:`check_palate`)."""
    v, f = load_triangles(path, "palate surface")
    if len(f) == 0:
        raise InputFileError(f"{path}: palate surface has no triangles")
    if not np.isfinite(v).all():
        raise InputFileError(f"{path}: palate surface has NaN or infinite coordinates")
    return Surface(v, f)


def check_palate_frame(surface: Surface, shape, spacing: float, name: str) -> None:
    """AnatomyError naming ``name`` unless most of the surface lies inside the volume's extent in the mesh
    frame (:func:`tonguepipe.frame.voxel_to_mm` of its corners): a surface in another frame (RAS, LPS,
    voxel indices) does not."""
    corners = voxel_to_mm(np.array([[0, 0, 0], np.asarray(shape) - 1]), shape=shape, spacing=spacing)
    lo, hi = corners.min(axis=0) - 2 * spacing, corners.max(axis=0) + 2 * spacing
    outside = ((surface.vertices < lo) | (surface.vertices > hi)).any(axis=1)
    if outside.mean() > 0.5:
        raise AnatomyError(f"{name}: the palate surface lies outside the volume (mesh-frame mm x {lo[0]:.0f}..{hi[0]:.0f}, "
                           f"y {lo[1]:.0f}..{hi[1]:.0f}, z {lo[2]:.0f}..{hi[2]:.0f}): is it in another frame (RAS, LPS)?")


def check_palate(surface: Surface, tongue_mm: np.ndarray, name: str) -> None:
    """AnatomyError naming ``name`` unless the surface lies above the tongue (points ``tongue_mm`` (n, 3) of
    its surface: most faces above their middle height) and faces it (most normals towards their centre: not
    flipped). Whether it cuts into the tongue is the assign stage's check, on the mesh."""
    c, n = surface.centroids, surface.normals
    if np.median(c[:, 2]) < float(np.mean(tongue_mm[:, 2])):  # under the tongue's middle height: not a palate
        raise AnatomyError(f"{name}: the palate surface lies below the tongue, not above it")
    # towards the tongue's middle, not its nearest point: a palate cutting into the tongue still faces it
    facing = np.einsum("ij,ij->i", tongue_mm.mean(axis=0) - c, n)
    if np.median(facing) < 0:
        raise AnatomyError(f"{name}: the palate surface's normals point away from the tongue (flipped; they "
                           "must point down into the mouth)")


# ------------------------------------------------------------------------------------------- geometry
def closest_points(surface: Surface, points: np.ndarray, k: int = 16) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(closest point (n, 3), distance (n,), face (n,)) on ``surface`` of each of ``points`` (n, 3), among
    the ``k`` faces with the nearest centroids (exact for surfaces of even, small triangles like these)."""
    pts = np.asarray(points, float).reshape(-1, 3)
    tri = surface.vertices[surface.faces]
    k = min(k, len(tri))
    _, cand = cKDTree(tri.mean(axis=1)).query(pts, k=k)
    cand = cand.reshape(len(pts), k)
    a, b, c = (tri[cand, i] for i in range(3))
    p = pts[:, None, :]
    n = np.cross(b - a, c - a)
    nn = np.maximum(np.einsum("...i,...i", n, n), 1e-300)
    q = p - (np.einsum("...i,...i", p - a, n) / nn)[..., None] * n  # onto the plane
    # barycentric signs of q: inside when all three sub-triangles turn with n
    inside = np.ones(q.shape[:2], bool)
    for u, v in ((a, b), (b, c), (c, a)):
        inside &= np.einsum("...i,...i", np.cross(v - u, q - u), n) >= 0
    best = np.where(inside[..., None], q, np.nan)
    for u, v in ((a, b), (b, c), (c, a)):
        e = v - u
        t = np.clip(np.einsum("...i,...i", p - u, e) / np.maximum(np.einsum("...i,...i", e, e), 1e-300), 0, 1)
        s = u + t[..., None] * e
        take = ~inside & (~np.isfinite(best[..., 0]) | (np.linalg.norm(s - p, axis=-1) < np.linalg.norm(best - p, axis=-1)))
        best[take] = s[take]
    d = np.linalg.norm(best - p, axis=-1)
    j = np.argmin(d, axis=1)
    r = np.arange(len(pts))
    return best[r, j], d[r, j], cand[r, j]
