"""The tongue-palate contact pair of a model (``assign --palate``, issue 31 item 3): the palate surface of
the anatomy as a thin fixed layer of tetrahedra behind it, and the tongue's dorsum surface that may touch
it. Pure computation on arrays; ``tonguepipe.deck`` writes them into model.feb and the run decks.

* **The palate layer.** Each palate triangle is extruded :data:`LAYER_MM` away from the tongue (along the
  vertex normals) into a prism of three tets; every node of the layer is fixed. A fixed solid rather than a
  rigid body: the palate does not move, so a zero-displacement boundary condition says all there is to
  say, and both solvers need nothing beyond solid elements and the contact interface for it. The contact
  surface is the layer's tongue-facing side, the palate triangles themselves.
* **The dorsum.** The tongue's boundary faces (outward) whose centroid lies within :data:`REACH_MM` of
  the palate and whose normal points towards it: the faces a posture can press on the palate. Faces out
  of that reach cannot touch it within the postures' range of motion (the D1 tips move < 10 mm).
* **Checks.** The palate must lie above the tongue and face it (flipped normals are refused), and no
  tongue boundary node may lie beyond it at rest (a palate penetrating the tongue): one line naming
  the surface.
"""

from __future__ import annotations

import numpy as np

from tonguepipe.errors import AnatomyError, AssignError
from tonguepipe.layout.model import PalateMesh
from tonguepipe.model import Mesh, Surface

from . import upstream

#: mm: thickness of the fixed layer behind the palate surface (it carries no load; it gives the contact
#: surface elements, as a contact interface needs).
LAYER_MM = 2.0
#: mm: the tongue's faces within this distance of the palate (and facing it) form the dorsum surface.
REACH_MM = 15.0


def palate_contact(mesh: Mesh, surface: Surface, name: str) -> tuple[PalateMesh, dict]:
    """(the palate layer and the dorsum surface, a summary for model.json) of ``surface`` over ``mesh``.
    AssignError naming ``name`` when the palate is flipped, below the tongue, penetrates it at rest, or
    no tongue face is within reach of it."""
    faces = upstream.boundary_faces(mesh.tets)
    nodes = np.unique(faces)
    pts = np.asarray(mesh.points, float)
    try:
        upstream.check_palate(surface, pts[nodes], name)
    except AnatomyError as exc:  # the anatomy's fault, found here: the assign stage's error
        raise AssignError(str(exc)) from None
    normals = surface.normals
    # Penetration at rest: a boundary node whose nearest palate point is inside a triangle (not on its
    # edge) and that lies behind it (against its normal).
    cp, dist, fid = upstream.closest_points(surface, pts[nodes])
    off = pts[nodes] - cp
    along = np.einsum("ij,ij->i", off, normals[fid])
    square = np.linalg.norm(off - along[:, None] * normals[fid], axis=1) <= 1e-6 * (1.0 + dist)
    behind = square & (along < 0)
    if behind.any():
        k = int(np.argmin(np.where(behind, along, np.inf)))
        p = pts[nodes[k]]
        raise AssignError(f"{name}: the palate penetrates the tongue at rest: {int(behind.sum())} tongue surface "
                          f"node(s) lie beyond it, the deepest {-along[k]:.2f} mm at ({p[0]:.1f}, {p[1]:.1f}, "
                          f"{p[2]:.1f}) mm")
    gap = float(dist[along >= 0].min()) if (along >= 0).any() else float("nan")
    # The dorsum: boundary faces within reach of the palate and facing it.
    v = pts[faces]
    c = v.mean(axis=1)
    n = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
    fcp, fdist, _ = upstream.closest_points(surface, c)
    dorsum = faces[(fdist <= REACH_MM) & (np.einsum("ij,ij->i", fcp - c, n) > 0)]
    if len(dorsum) == 0:
        raise AssignError(f"{name}: no tongue surface within {REACH_MM:g} mm of the palate facing it: "
                          "the palate is too far from the tongue for contact")
    layer = _layer(surface)
    info = {
        "contact": "sliding-elastic",
        "gap_mm": round(gap, 4),
        "palate_faces": int(len(surface.faces)),
        "palate_nodes": int(len(layer[0])),
        "palate_elements": int(len(layer[1])),
        "dorsum_faces": int(len(dorsum)),
        "dorsum_nodes": int(len(np.unique(dorsum))),
        "layer_mm": LAYER_MM,
        "reach_mm": REACH_MM,
        "surface": name,
    }
    return PalateMesh(points=layer[0], tets=layer[1], faces=np.asarray(surface.faces, np.int64),
                      dorsum=np.asarray(dorsum, np.int64)), info


def _layer(surface: Surface) -> tuple[np.ndarray, np.ndarray]:
    """(points (2n, 3), tets (3m, 4) positively oriented) of the layer behind the surface: rows 0..n-1 the
    surface's vertices, n..2n-1 the same moved LAYER_MM against the vertex normals."""
    v, f = np.asarray(surface.vertices, float), np.asarray(surface.faces, np.int64)
    vn = np.zeros_like(v)
    fn = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])  # area-weighted
    for k in range(3):
        np.add.at(vn, f[:, k], fn)
    vn /= np.maximum(np.linalg.norm(vn, axis=1, keepdims=True), 1e-300)
    n = len(v)
    points = np.concatenate([v, v - LAYER_MM * vn])
    # A prism (a b c | a' b' c') in three tets, cut along the diagonals from each face's lowest vertex id,
    # so that neighbouring prisms share their cuts (a conforming mesh).
    s = np.sort(f, axis=1)
    a, b, c = s[:, 0], s[:, 1], s[:, 2]
    A, B, C = a + n, b + n, c + n
    tets = np.concatenate([np.stack([a, b, c, A], 1), np.stack([b, c, A, B], 1), np.stack([c, A, B, C], 1)])
    p = points[tets]
    vol = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0])
    flip = vol < 0
    tets[flip] = tets[flip][:, [1, 0, 2, 3]]
    return points, tets
