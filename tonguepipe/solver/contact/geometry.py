"""Facets of a contact surface as FEBio 4.11 has them (FECore/FESurface.cpp, FEElementTraits.cpp).

A surface is facets of one type, ``tri3`` (shape functions 1 − r − s, r, s; FE_TRI3G3's 3 points) or ``quad4``
(¼(1 ± r)(1 ± s), FE_QUAD4G4's 2×2 points); FEBio's rules are :func:`tonguepipe.solver.surface.facet_rule`.
Here: the shape functions at any (r, s), the covariant base vectors g_r = Σ ∂N_a/∂r x_a, g_s, the contravariant
ones (g^α = M^{αβ} g_β with the metric M_αβ = g_α·g_β), and FEBio's ray-facet intersection
(``IntersectTri``, ``IntersectQuad``), vectorised over (point, facet) pairs.
"""

from __future__ import annotations

import numpy as np

from ..surface import facet_rule

_QR = np.array([-1.0, 1.0, 1.0, -1.0])
_QS = np.array([-1.0, -1.0, 1.0, 1.0])


def nodes_of(ftype: str) -> int:
    return {"tri3": 3, "quad4": 4}[ftype]


def shape(ftype: str, r: np.ndarray, s: np.ndarray):
    """(H, Hr, Hs) each (k, nen) at the points (r, s) (k,)."""
    r = np.asarray(r, dtype=float)
    s = np.asarray(s, dtype=float)
    if ftype == "tri3":
        H = np.stack([1.0 - r - s, r, s], axis=-1)
        Hr = np.broadcast_to([-1.0, 1.0, 0.0], H.shape).copy()
        Hs = np.broadcast_to([-1.0, 0.0, 1.0], H.shape).copy()
        return H, Hr, Hs
    H = 0.25 * (1 + _QR * r[..., None]) * (1 + _QS * s[..., None])
    Hr = 0.25 * _QR * (1 + _QS * s[..., None])
    Hs = 0.25 * _QS * (1 + _QR * r[..., None])
    return H, Hr, Hs


def rule(ftype: str):
    """FEBio's integration rule of the facet type: (H, Hr, Hs (ngp, nen), weights (ngp,))."""
    return facet_rule(ftype)


def contravariant(g0: np.ndarray, g1: np.ndarray):
    """(g^0, g^1) from the covariant base vectors (..., 3) (FESurface::ContraBaseVectors)."""
    m00 = np.einsum("...i,...i->...", g0, g0)
    m01 = np.einsum("...i,...i->...", g0, g1)
    m11 = np.einsum("...i,...i->...", g1, g1)
    det = m00 * m11 - m01 * m01
    i00, i01, i11 = m11 / det, -m01 / det, m00 / det
    return (g0 * i00[..., None] + g1 * i01[..., None], g0 * i01[..., None] + g1 * i11[..., None])


def _unit(v: np.ndarray) -> np.ndarray:
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.divide(v, n, out=np.zeros_like(v), where=n > 0)


def _intersect_tri(y0, y1, y2, r, n, eps):
    """FEBio's IntersectTri for pairs: (hit, rs (k, 2), g (k,)); g is the ray parameter (q = r + g n)."""
    e0 = y1 - y0
    e1 = y2 - y0
    m = _unit(np.cross(e0, e1))
    d = np.einsum("ki,ki->k", n, m)
    ok = d < 0          # the normals must point against each other
    with np.errstate(divide="ignore", invalid="ignore"):
        g = np.einsum("ki,ki->k", m, y0 - r) / d
        q = r + n * g[:, None]
        G00 = np.einsum("ki,ki->k", e0, e0)
        G01 = np.einsum("ki,ki->k", e0, e1)
        G11 = np.einsum("ki,ki->k", e1, e1)
        det = G00 * G11 - G01 * G01
        i00, i01, i11 = G11 / det, -G01 / det, G00 / det
        E0 = e0 * i00[:, None] + e1 * i01[:, None]
        E1 = e0 * i01[:, None] + e1 * i11[:, None]
        dq = q - y0
        rs = np.stack([np.einsum("ki,ki->k", E0, dq), np.einsum("ki,ki->k", E1, dq)], axis=1)
    hit = ok & (rs[:, 0] >= -eps) & (rs[:, 1] >= -eps) & (rs[:, 0] + rs[:, 1] <= 1 + eps)
    return hit, rs, g


def intersect(ftype: str, y: np.ndarray, r: np.ndarray, n: np.ndarray, eps: float):
    """Ray r + g·n against facets y (k, nen, 3), pairwise: (hit (k,), rs (k, 2), g (k,)), as FEBio's
    FESurface::Intersect (for quad4: the two sub-triangles, then at most 5 Newton steps on the bilinear
    facet, a facet facing the ray's way rejected, and the point inside [−1 − eps, 1 + eps]²)."""
    if ftype == "tri3":
        return _intersect_tri(y[:, 0], y[:, 1], y[:, 2], r, n, eps)
    h1, rs1, g1 = _intersect_tri(y[:, 0], y[:, 1], y[:, 3], r, n, eps)
    h2, rs2, g2 = _intersect_tri(y[:, 2], y[:, 3], y[:, 1], r, n, eps)
    b = h1 | h2
    l1 = np.where(h1, -1.0 + 2.0 * rs1[:, 0], 1.0 - 2.0 * rs2[:, 0])
    l2 = np.where(h1, -1.0 + 2.0 * rs1[:, 1], 1.0 - 2.0 * rs2[:, 1])
    l3 = np.where(h1, g1, g2)
    active = b.copy()
    steps = np.zeros(len(b), dtype=np.int64)      # FEBio's nn: Newton steps taken
    F1 = np.zeros_like(r)
    F2 = np.zeros_like(r)
    for _ in range(5):
        idx = np.flatnonzero(active)
        if not len(idx):
            break
        H, Hr, Hs = shape("quad4", l1[idx], l2[idx])
        yy = y[idx]
        F = r[idx] + n[idx] * l3[idx, None] - np.einsum("ka,kai->ki", H, yy)
        f1 = -np.einsum("ka,kai->ki", Hr, yy)
        f2 = -np.einsum("ka,kai->ki", Hs, yy)
        A = np.stack([f1, f2, n[idx]], axis=-1)          # columns F1, F2, F3 = n
        with np.errstate(divide="ignore", invalid="ignore"):
            dx = -np.einsum("kij,kj->ki", np.linalg.inv(A), F)
        l1[idx] += dx[:, 0]
        l2[idx] += dx[:, 1]
        l3[idx] += dx[:, 2]
        F1[idx], F2[idx] = f1, f2
        steps[idx] += 1
        active[idx[~(np.linalg.norm(dx, axis=1) > 1e-7)]] = False   # do ... while (|dx| > 1e-7 && nn < 5)
    # FEBio rejects the point when the loop ran its 5 steps (nn == maxn), converged on the 5th or not
    nu2 = _unit(np.cross(F1, F2))
    facing = np.einsum("ki,ki->k", n, nu2) > 0
    inside = (l1 >= -1 - eps) & (l1 <= 1 + eps) & (l2 >= -1 - eps) & (l2 <= 1 + eps)
    hit = b & (steps < 5) & ~facing & inside
    return hit, np.stack([l1, l2], axis=1), l3

