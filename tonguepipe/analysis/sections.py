"""Plane sections of a triangulated surface: the outline a cutting plane draws on a tongue posture.

A triangle whose corners lie on both sides of the plane gives one segment between its two crossing
edges; a node-wise scalar (|u|, say) is interpolated linearly along those edges. Corners exactly on the
plane are nudged to its positive side (by 1e-9 of the surface's size), so every crossing is a clean one.
"""

from __future__ import annotations

import numpy as np

_EDGES = np.array([[0, 1], [1, 2], [2, 0]])


def plane_section(points: np.ndarray, faces: np.ndarray, axis: int, value: float,
                  scalars: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Segments where the plane ``x[axis] = value`` cuts the surface.

    points (n, 3), faces (m, 3) indices, scalars (n,) or None. Returns segments (s, 2, 3) and their end
    values (s, 2) (zeros without ``scalars``).
    """
    P = np.asarray(points, float)
    F = np.asarray(faces, np.int64)
    v = np.zeros(len(P)) if scalars is None else np.asarray(scalars, float)
    size = float(np.ptp(P, axis=0).max()) if len(P) else 1.0
    d = P[:, axis] - value
    d = np.where(np.abs(d) < 1e-9 * size, 1e-9 * size, d)
    a, b = F[:, _EDGES[:, 0]], F[:, _EDGES[:, 1]]          # (m, 3) edge end nodes
    da, db = d[a], d[b]
    cross = (da * db) < 0
    keep = cross.sum(axis=1) == 2
    a, b, da, db, cross = a[keep], b[keep], da[keep], db[keep], cross[keep]
    t = np.where(cross, da / np.where(cross, da - db, 1.0), 0.0)
    pts = P[a] + t[..., None] * (P[b] - P[a])               # (s, 3 edges, 3)
    vals = v[a] + t * (v[b] - v[a])
    order = np.argsort(~cross, axis=1, kind="stable")[:, :2]  # the two crossing edges
    rows = np.arange(len(pts))[:, None]
    return pts[rows, order], vals[rows, order]
