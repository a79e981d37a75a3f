"""FEBio 4.11's closest-point projection onto a contact surface (FECore/FEClosestPointProjection.cpp,
FESurface::ProjectToSurface, IsInsideElement, SurfaceNormal), as ``sliding-facet-on-facet`` and ``sticky``
use it.

A point x is projected by: the closest node of the surface (FEBio's linear search over the surface's nodes
in their local order, or its nearest-node query, which finds the same node), then the facets around that
node (the node's "patch", in facet order): each facet's closest point (``project_to_facet`` from (r, s) =
(0, 0)), kept when inside the facet within ``tol``, the nearest winning (ties to the first). When no facet
of the patch takes it, FEBio's special cases (``HandleSpecialCases(true)``): the facets of the patch's
nodes' patches, nearer than the closest node; then the patch's edges that have a neighbour facet and end
at the closest node; then the closest node itself, unless it lies on the surface's boundary.

``project_to_facet`` is FESurface::ProjectToSurface: for tri3 the orthogonal projection onto the facet's
plane; for quad4 Newton's method on the bilinear facet from the given (r, s) (``project2quad``: stops when
|Δ|² < 1e-10 without applying that last Δ, at most 51 steps) and, when that fails, FEBio's incremental
approach from the facet's centre.
"""

from __future__ import annotations

import numpy as np

from . import geometry

_GR = np.array([-1.0, 1.0, 1.0, -1.0])
_GS = np.array([-1.0, -1.0, 1.0, 1.0])


# ---------------------------------------------------------------------------- one facet
def _project_tri(y: np.ndarray, x: np.ndarray):
    """project2tri for pairs: y (k, 3, 3), x (k, 3) -> (rs (k, 2), q (k, 3))."""
    e1 = y[:, 1] - y[:, 0]
    e2 = y[:, 2] - y[:, 0]
    n = geometry._unit(np.cross(e1, e2))
    q = x - n * np.einsum("ki,ki->k", x - y[:, 0], n)[:, None]
    G00 = np.einsum("ki,ki->k", e1, e1)
    G01 = np.einsum("ki,ki->k", e1, e2)
    G11 = np.einsum("ki,ki->k", e2, e2)
    D = G00 * G11 - G01 * G01
    E1 = e1 * (G11 / D)[:, None] + e2 * (-G01 / D)[:, None]
    E2 = e1 * (-G01 / D)[:, None] + e2 * (G00 / D)[:, None]
    t = q - y[:, 0]
    return np.stack([np.einsum("ki,ki->k", t, E1), np.einsum("ki,ki->k", t, E2)], axis=1), q


def _project2quad(y: np.ndarray, x: np.ndarray, rs: np.ndarray):
    """FEBio's project2quad for pairs from the start rs (k, 2): (converged (k,), rs (k, 2), q (k, 3))."""
    k = len(x)
    r, s = rs[:, 0].copy(), rs[:, 1].copy()
    xy = np.einsum("ki,kai->ka", x, y)
    yy = np.einsum("kai,kbi->kab", y, y)
    conv = np.zeros(k, dtype=bool)
    live = np.ones(k, dtype=bool)
    n = np.zeros(k, dtype=np.int64)
    Hrs = 0.25 * _GR * _GS
    while live.any():
        i = np.flatnonzero(live)
        H = 0.25 * (1 + _GR * r[i, None]) * (1 + _GS * s[i, None])
        Hr = 0.25 * _GR * (1 + _GS * s[i, None])
        Hs = 0.25 * _GS * (1 + _GR * r[i, None])
        X, Y = xy[i], yy[i]
        R0 = -(X * Hr).sum(1) + np.einsum("ka,kb,kab->k", Hr, H, Y)
        R1 = -(X * Hs).sum(1) + np.einsum("ka,kb,kab->k", Hs, H, Y)
        A00 = -np.einsum("kab,ka,kb->k", Y, Hr, Hr)
        A11 = -np.einsum("kab,ka,kb->k", Y, Hs, Hs)
        A01 = (X * Hrs).sum(1) - np.einsum("kab,ka,kb->k", Y, Hr, Hs) - np.einsum("kab,a,kb->k", Y, Hrs, H)
        A10 = (X * Hrs).sum(1) - np.einsum("kab,ka,kb->k", Y, Hs, Hr) - np.einsum("kab,a,kb->k", Y, Hrs, H)
        D = A00 * A11 - A01 * A10
        with np.errstate(divide="ignore", invalid="ignore"):
            u0 = (A11 * R0 - A01 * R1) / D
            u1 = (A00 * R1 - A10 * R0) / D
        c = u0 * u0 + u1 * u1 < 1e-10
        conv[i] = c
        step = ~c & (n[i] <= 50)
        j = i[step]
        r[j] += u0[step]
        s[j] += u1[step]
        n[j] += 1
        live[i[~step]] = False
    H = 0.25 * (1 + _GR * r[:, None]) * (1 + _GS * s[:, None])
    return conv, np.stack([r, s], axis=1), np.einsum("ka,kai->ki", H, y)


def _quad_incremental(y: np.ndarray, x: np.ndarray):
    """FEBio's fallback when project2quad fails from the given start: walk from the centre towards x."""
    x0 = y.mean(axis=0)
    rs = np.zeros((1, 2))
    _, rs, q = _project2quad(y[None], x0[None], rs)
    w, level, count = 0.5, 1, 0
    while True:
        xi = x0 * (1.0 - w) + x * w
        ok, rs_i, q_i = _project2quad(y[None], xi[None], rs)
        rs, q = rs_i, q_i
        if ok[0]:
            level -= 1
            if level == 0:
                x0, w = xi, 1.0
            else:
                w *= 2.0
        else:
            level += 1
            w *= 0.5
        count += 1
        if not (level >= 0 and count <= 20 and w > 0.1):
            break
    return rs[0], q[0]


def project_to_facet(ftype: str, y: np.ndarray, x: np.ndarray, rs0: np.ndarray | None = None):
    """FESurface::ProjectToSurface for pairs: facets y (k, nen, 3), points x (k, 3), start (r, s) (k, 2)
    (quad4 only; zeros by default) -> (rs (k, 2), q (k, 3))."""
    if ftype == "tri3":
        return _project_tri(y, x)
    rs0 = np.zeros((len(x), 2)) if rs0 is None else rs0
    ok, rs, q = _project2quad(y, x, rs0)
    for i in np.flatnonzero(~ok):
        rs[i], q[i] = _quad_incremental(y[i], x[i])
    return rs, q


def inside(ftype: str, rs: np.ndarray, tol: float) -> np.ndarray:
    """FESurface::IsInsideElement for (k, 2) natural coordinates."""
    r, s = rs[..., 0], rs[..., 1]
    if ftype == "quad4":
        return (r >= -1 - tol) & (r <= 1 + tol) & (s >= -1 - tol) & (s <= 1 + tol)
    return (r >= -tol) & (s >= -tol) & (r + s <= 1 + tol)


def facet_normal(ftype: str, y: np.ndarray, rs: np.ndarray) -> np.ndarray:
    """FESurface::SurfaceNormal at (r, s): the unit g_r × g_s of facets y (k, nen, 3)."""
    _, Hr, Hs = geometry.shape(ftype, rs[:, 0], rs[:, 1])
    return geometry._unit(np.cross(np.einsum("ka,kai->ki", Hr, y), np.einsum("ka,kai->ki", Hs, y)))


# ---------------------------------------------------------------------------- a surface
class ClosestPoint:
    """FEClosestPointProjection of one surface (facets ``conn`` (nf, nen) of type ``ftype``), with FEBio's
    special cases, tolerance ``tol`` and search radius ``radius`` (0: none)."""

    def __init__(self, ftype: str, conn: np.ndarray, tol: float, radius: float = 0.0):
        self.ftype, self.conn, self.tol, self.radius = ftype, conn, tol, radius
        # local node numbers in FEBio's order (FESurface::InitSurface: first appearance in the facets)
        nodes, first = np.unique(conn.ravel(), return_index=True)
        self.nodes = nodes[np.argsort(first)]
        local = {int(g): i for i, g in enumerate(self.nodes)}
        self.lconn = np.vectorize(local.__getitem__, otypes=[np.int64])(conn) if conn.size else conn
        # FENodeElemList: the facets of each local node, in facet order
        self.patch: list[list[int]] = [[] for _ in self.nodes]
        for f, row in enumerate(self.lconn.tolist()):
            for a in row:
                self.patch[a].append(f)
        # FEElemElemList: does edge k (nodes k, k+1) of facet f have a neighbour facet
        nen = conn.shape[1]
        count: dict[frozenset, int] = {}
        for row in self.lconn.tolist():
            for k in range(nen):
                e = frozenset((row[k], row[(k + 1) % nen]))
                count[e] = count.get(e, 0) + 1
        self.neighbour = np.array([[count[frozenset((row[k], row[(k + 1) % nen]))] > 1 for k in range(nen)]
                                   for row in self.lconn.tolist()], dtype=bool).reshape(len(conn), nen)

    def closest_nodes(self, x: np.ndarray, pts: np.ndarray, *, radius_on_node: bool) -> np.ndarray:
        """The local index of each point's closest surface node (ties to the lowest index), −1 where it
        is beyond the search radius (``radius_on_node``: FEBio compares the squared distance with the
        squared radius while searching; otherwise the distance with the radius after it)."""
        y = x[self.nodes]
        out = np.empty(len(pts), dtype=np.int64)
        for a in range(0, len(pts), 2048):
            d2 = ((pts[a:a + 2048, None, :] - y[None]) ** 2).sum(-1)
            if radius_on_node and self.radius > 0:
                d2 = np.where(d2 <= self.radius ** 2, d2, np.inf)
            i = np.argmin(d2, axis=1)
            dmin = d2[np.arange(len(i)), i]
            i[~np.isfinite(dmin)] = -1
            out[a:a + 2048] = i
        if not radius_on_node and self.radius > 0:
            far = np.linalg.norm(pts - y[np.maximum(out, 0)], axis=1) > self.radius
            out[far] = -1
        return out

    def project(self, x: np.ndarray, pts: np.ndarray):
        """Project points pts (k, 3) onto the surface at positions x (n_nodes, 3): (facet (k,) or −1,
        rs (k, 2), q (k, 3)). ``x`` is indexed by global node number."""
        k = len(pts)
        facet = np.full(k, -1, dtype=np.int64)
        rs_out = np.zeros((k, 2))
        q_out = np.zeros((k, 3))
        if not k or not len(self.conn):
            return facet, rs_out, q_out
        mn = self.closest_nodes(x, pts, radius_on_node=True)
        ok = np.flatnonzero(mn >= 0)
        pi = np.repeat(ok, [len(self.patch[m]) for m in mn[ok]])
        fj = np.fromiter((f for m in mn[ok] for f in self.patch[m]), dtype=np.int64, count=len(pi))
        if len(pi):
            order = np.arange(len(pi))
            rs, q = project_to_facet(self.ftype, x[self.conn[fj]], pts[pi])
            d2 = ((q - pts[pi]) ** 2).sum(-1)
            good = inside(self.ftype, rs, self.tol)
            pi, fj, rs, q, d2, order = pi[good], fj[good], rs[good], q[good], d2[good], order[good]
            sel = np.lexsort((order, d2, pi))
            first = np.ones(len(sel), dtype=bool)
            first[1:] = pi[sel][1:] != pi[sel][:-1]
            win = sel[first]
            facet[pi[win]], rs_out[pi[win]], q_out[pi[win]] = fj[win], rs[win], q[win]
        for i in ok[facet[ok] < 0]:
            facet[i], rs_out[i], q_out[i] = self._special(x, int(mn[i]), pts[i])
        return facet, rs_out, q_out

    def _special(self, x: np.ndarray, m: int, p: np.ndarray):
        """FEClosestPointProjection::ProjectSpecial for one point p whose closest node is m (local)."""
        none = (-1, np.zeros(2), np.zeros(3))
        rm = x[self.nodes[m]]
        d2min = float(((p - rm) ** 2).sum())
        best = None
        for f in self.patch[m]:                  # 1. the facets of the patch's nodes' patches
            for a in self.lconn[f]:
                cand = self.patch[a]
                rs, q = project_to_facet(self.ftype, x[self.conn[cand]], np.repeat(p[None], len(cand), 0))
                for c, rs_c, q_c in zip(cand, rs, q, strict=True):
                    if inside(self.ftype, rs_c, self.tol):
                        d2 = float(((p - q_c) ** 2).sum())
                        if d2 < d2min:
                            best, d2min = (c, rs_c, q_c), d2
        if best is not None:
            return best
        nen = self.conn.shape[1]
        for f in self.patch[m]:                  # 2. an edge at m that has a neighbour facet
            for k in range(nen):
                if not self.neighbour[f, k]:
                    continue
                a, b = self.lconn[f, k], self.lconn[f, (k + 1) % nen]
                if m not in (a, b):
                    continue
                p0, p1 = x[self.nodes[a]], x[self.nodes[b]]
                e = p1 - p0
                D = float(e @ e)
                if D == 0.0:
                    continue
                lam = float(e @ (p - p0)) / D
                if not 0.0 <= lam <= 1.0:
                    continue
                rs, q = project_to_facet(self.ftype, x[self.conn[f]][None], (p0 + e * lam)[None])
                if inside(self.ftype, rs[0], self.tol):
                    d2 = float(((p - q[0]) ** 2).sum())
                    if d2 < d2min:
                        best, d2min = (f, rs[0], q[0]), d2
        if best is not None:
            return best
        for f in self.patch[m]:                  # 3. the node itself, unless on the boundary
            if any(not self.neighbour[f, k] and m in (self.lconn[f, k], self.lconn[f, (k + 1) % nen])
                   for k in range(nen)):
                return none
        # FEBio returns the first facet of the patch and q = the node, leaving (r, s) as the caller set
        # them: (0, 0) for every caller here (so the contact then evaluates the facet at (0, 0))
        return self.patch[m][0], np.zeros(2), rm.copy()
