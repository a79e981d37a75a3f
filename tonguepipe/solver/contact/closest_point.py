"""FEBio 4.11's closest-point projection onto a contact surface (FECore/FEClosestPointProjection.cpp,
FESurface::ProjectToSurface, IsInsideElement, SurfaceNormal): the one copy every contact type that searches
a surface uses (``sliding-node-on-facet``, ``sliding-facet-on-facet``, ``sticky``, ``tied-node-on-facet``).

A point x is projected by: the closest node of the surface (FEBio's linear search over the surface's nodes
in their local order, or its nearest-node query, which finds the same node; for a node of the model,
``Project(nodeIndex)`` skips the node itself and every surface node whose facets hold it), then the facets around that
node (the node's "patch", in facet order): each facet's closest point (``project_to_facet`` from (r, s) =
(0, 0)), kept when inside the facet within ``tol``, the nearest winning (ties to the first). When no facet
of the patch takes it, FEBio's special cases (``HandleSpecialCases(true)``): the facets of the patch's
nodes' patches, nearer than the closest node; then the patch's edges that have a neighbour facet and end
at the closest node; then the closest node itself, unless it lies on the surface's boundary.

``project_to_facet`` is FESurface::ProjectToSurface: for tri3 the orthogonal projection onto the facet's
plane; for quad4 Newton's method on the bilinear facet from the given (r, s) (``project2quad``: stops when
|Δ|² < 1e-10 without applying that last Δ, at most 51 steps) and, when that fails, FEBio's incremental
approach from the facet's centre.

The arithmetic is FEBio's, in its order (vec3d's a·b = ax·bx + ay·by + az·bz, unit() dividing by
sqrt(x² + y² + z²), sums over a facet's nodes from node 0): the sign of a zero gap's round-off decides
FEBio's contact stiffness at first touch, and its counters with it.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from . import geometry

_GR = np.array([-1.0, 1.0, 1.0, -1.0])
_GS = np.array([-1.0, -1.0, 1.0, 1.0])


# ---------------------------------------------------------------------------- one facet
def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """FEBio's vec3d product a*b = ax·bx + ay·by + az·bz, in that order."""
    return a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1] + a[..., 2] * b[..., 2]


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """vec3d::operator^ for (k, 3) arrays."""
    return np.stack([a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1], a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
                     a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]], axis=1)


def _unit_vec(v: np.ndarray) -> np.ndarray:
    """vec3d::unit(): v / sqrt(x² + y² + z²) (unchanged where the length is 0)."""
    d = np.sqrt(_dot(v, v))
    return np.where((d != 0)[:, None], v / np.where(d != 0, d, 1.0)[:, None], v)


def _combine(w: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Σ_a y_a w_a summed in node order from 0, as FEBio's loops (w (k, n), y (k, n, 3))."""
    out = np.zeros((len(w), 3))
    for a in range(w.shape[1]):
        out = out + y[:, a] * w[:, a, None]
    return out


def _project_tri(y: np.ndarray, x: np.ndarray):
    """project2tri for pairs: y (k, 3, 3), x (k, 3) -> (rs (k, 2), q (k, 3))."""
    e1 = y[:, 1] - y[:, 0]
    e2 = y[:, 2] - y[:, 0]
    n = _unit_vec(_cross(e1, e2))
    q = x - n * _dot(x - y[:, 0], n)[:, None]
    G00, G01, G11 = _dot(e1, e1), _dot(e1, e2), _dot(e2, e2)
    D = G00 * G11 - G01 * G01
    i00, i11, i01 = G11 / D, G00 / D, -G01 / D
    E1 = e1 * i00[:, None] + e2 * i01[:, None]
    E2 = e1 * i01[:, None] + e2 * i11[:, None]
    t = q - y[:, 0]
    return np.stack([_dot(t, E1), _dot(t, E2)], axis=1), q


@njit(cache=True, error_model="numpy")
def _project2quad(y, x, r, s):
    """FEBio's project2quad, its arithmetic in its order, for one facet y (4, 3) and point x (3,) from the
    start (r, s): (converged, r, s, q (3,))."""
    xy = np.empty(4)
    yy = np.empty((4, 4))
    for i in range(4):
        xy[i] = x[0] * y[i, 0] + x[1] * y[i, 1] + x[2] * y[i, 2]
        for j in range(4):
            yy[i, j] = y[i, 0] * y[j, 0] + y[i, 1] * y[j, 1] + y[i, 2] * y[j, 2]
    H = np.empty(4)
    Hr = np.empty(4)
    Hs = np.empty(4)
    Hrs = np.empty(4)
    n = 0
    conv = False
    while True:
        for i in range(4):
            H[i] = 0.25 * (1 + _GR[i] * r) * (1 + _GS[i] * s)
            Hr[i] = 0.25 * _GR[i] * (1 + _GS[i] * s)
            Hs[i] = 0.25 * _GS[i] * (1 + _GR[i] * r)
            Hrs[i] = 0.25 * _GR[i] * _GS[i]
        R0 = 0.0
        R1 = 0.0
        A00 = 0.0
        A01 = 0.0
        A10 = 0.0
        A11 = 0.0
        for i in range(4):
            R0 -= xy[i] * Hr[i]
            R1 -= xy[i] * Hs[i]
            A01 += xy[i] * Hrs[i]
            A10 += xy[i] * Hrs[i]
            for j in range(4):
                yij = yy[i, j]
                R0 -= -H[j] * Hr[i] * yij
                R1 -= -H[j] * Hs[i] * yij
                A00 -= yij * (Hr[i] * Hr[j])
                A11 -= yij * (Hs[i] * Hs[j])
                A01 -= yij * (Hr[i] * Hs[j] + Hrs[i] * H[j])
                A10 -= yij * (Hs[i] * Hr[j] + Hrs[i] * H[j])
        D = A00 * A11 - A01 * A10
        u0 = (A11 * R0 - A01 * R1) / D
        u1 = (A00 * R1 - A10 * R0) / D
        conv = u0 * u0 + u1 * u1 < 1e-10
        if not conv and n <= 50:       # the last (converged) step is not applied
            r += u0
            s += u1
            n += 1
        else:
            break
    q = np.zeros(3)
    for i in range(4):
        q += y[i] * H[i]
    return conv, r, s, q


@njit(cache=True, error_model="numpy")
def _project_quads(y, x, rs0):
    """FESurface::ProjectToSurface for quad4 pairs: project2quad from the start, and FEBio's incremental
    walk from the facet's centre where that fails."""
    k = x.shape[0]
    rs = np.empty((k, 2))
    q = np.empty((k, 3))
    for p in range(k):
        ok, r, s, qp = _project2quad(y[p], x[p], rs0[p, 0], rs0[p, 1])
        if not ok:
            x0 = (y[p, 0] + y[p, 1] + y[p, 2] + y[p, 3]) * 0.25
            ok, r, s, qp = _project2quad(y[p], x0, 0.0, 0.0)
            w = 0.5
            level = 1
            count = 0
            while True:
                xi = x0 * (1.0 - w) + x[p] * w
                ok, r, s, qp = _project2quad(y[p], xi, r, s)
                if ok:
                    level -= 1
                    if level == 0:
                        x0 = xi
                        w = 1.0
                    else:
                        w *= 2.0
                else:
                    level += 1
                    w *= 0.5
                count += 1
                if not (level >= 0 and count <= 20 and w > 0.1):
                    break
        rs[p, 0] = r
        rs[p, 1] = s
        q[p] = qp
    return rs, q


def project_to_facet(ftype: str, y: np.ndarray, x: np.ndarray, rs0: np.ndarray | None = None):
    """FESurface::ProjectToSurface for pairs: facets y (k, nen, 3), points x (k, 3), start (r, s) (k, 2)
    (quad4 only; zeros by default) -> (rs (k, 2), q (k, 3))."""
    if ftype == "tri3":
        return _project_tri(y, x)
    rs0 = np.zeros((len(x), 2)) if rs0 is None else rs0
    return _project_quads(np.ascontiguousarray(y, dtype=float), np.ascontiguousarray(x, dtype=float),
                          np.ascontiguousarray(rs0, dtype=float))


def inside(ftype: str, rs: np.ndarray, tol: float) -> np.ndarray:
    """FESurface::IsInsideElement for (k, 2) natural coordinates."""
    r, s = rs[..., 0], rs[..., 1]
    if ftype == "quad4":
        return (r >= -1 - tol) & (r <= 1 + tol) & (s >= -1 - tol) & (s <= 1 + tol)
    return (r >= -tol) & (s >= -tol) & (r + s <= 1 + tol)


def facet_normal(ftype: str, y: np.ndarray, rs: np.ndarray) -> np.ndarray:
    """FESurface::SurfaceNormal(el, r, s): unit(x,r × x,s) of facets y (k, nen, 3) at rs (k, 2)."""
    _, Hr, Hs = geometry.shape(ftype, rs[:, 0], rs[:, 1])
    return _unit_vec(_cross(_combine(Hr, y), _combine(Hs, y)))


# ---------------------------------------------------------------------------- a surface
class ClosestPoint:
    """FEClosestPointProjection of one surface (facets ``conn`` (nf, nen) of type ``ftype``), with FEBio's
    special cases (unless ``special`` is false), tolerance ``tol`` and search radius ``radius`` (0: none)."""

    def __init__(self, ftype: str, conn: np.ndarray, tol: float, radius: float = 0.0, special: bool = True):
        self.ftype, self.tol, self.radius, self.special = ftype, tol, radius, special
        self.conn = np.ascontiguousarray(conn, dtype=np.int64)
        # local node numbers in FEBio's order (FESurface::InitSurface: first appearance in the facets)
        nodes, first = np.unique(self.conn.ravel(), return_index=True)
        self.nodes = nodes[np.argsort(first)]
        local = np.full(int(self.conn.max(initial=-1)) + 1, -1, dtype=np.int64)
        local[self.nodes] = np.arange(len(self.nodes))
        self.lconn = local[self.conn]
        # FENodeElemList: the facets of each local node, in facet order (CSR: ptr, idx)
        nen = self.conn.shape[1]
        owner = np.repeat(np.arange(len(self.conn)), nen)
        order = np.argsort(self.lconn.ravel(), kind="stable")
        self.patch_idx = owner[order]
        self.patch_ptr = np.concatenate([[0], np.cumsum(np.bincount(self.lconn.ravel(), minlength=len(self.nodes)))])
        # FEElemElemList: does edge k (nodes k, k+1) of facet f have a neighbour facet
        a, b = self.lconn, np.roll(self.lconn, -1, axis=1)
        key = np.minimum(a, b) * len(self.nodes) + np.maximum(a, b)
        _, inv, cnt = np.unique(key.ravel(), return_inverse=True, return_counts=True)
        self.neighbour = (cnt[inv] > 1).reshape(key.shape)

    def project(self, x: np.ndarray, pts: np.ndarray, exclude: np.ndarray | None = None):
        """Project points pts (k, 3) onto the surface at positions x (n_nodes, 3), indexed by global node
        number: (facet (k,) or −1, rs (k, 2), q (k, 3)); rs stays (0, 0) where nothing is found.
        ``exclude`` (k,): the points are these nodes of the model (FEBio's ``Project(nodeIndex)``, as the
        node-on-facet contact calls it), whose closest node is never the node itself nor a surface node
        whose facets hold it (self contact)."""
        pts = np.ascontiguousarray(pts, dtype=float).reshape(-1, 3)
        if not len(pts) or not len(self.conn):
            return np.full(len(pts), -1, dtype=np.int64), np.zeros((len(pts), 2)), np.zeros((len(pts), 3))
        skip = np.full(len(pts), -1, dtype=np.int64) if exclude is None else np.asarray(exclude, dtype=np.int64)
        return _project_points(np.ascontiguousarray(x, dtype=float), self.nodes, self.conn, self.lconn,
                               self.neighbour, self.patch_ptr, self.patch_idx, pts, skip, float(self.tol),
                               float(self.radius), self.ftype == "quad4", self.special)


@njit(cache=True)
def _d2(a, b):
    """|a − b|² in FEBio's order."""
    d0 = a[0] - b[0]
    d1 = a[1] - b[1]
    d2 = a[2] - b[2]
    return d0 * d0 + d1 * d1 + d2 * d2


@njit(cache=True)
def _dot3(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@njit(cache=True, error_model="numpy")
def _one(y, x, r, s, quad):
    """ProjectToSurface of one point onto one facet: (r, s, q)."""
    if quad:
        rs, q = _project_quads(y.reshape(1, 4, 3), x.reshape(1, 3), np.array([[r, s]]))
        return rs[0, 0], rs[0, 1], q[0]
    e1 = y[1] - y[0]
    e2 = y[2] - y[0]
    n = np.empty(3)
    n[0] = e1[1] * e2[2] - e1[2] * e2[1]
    n[1] = e1[2] * e2[0] - e1[0] * e2[2]
    n[2] = e1[0] * e2[1] - e1[1] * e2[0]
    d = np.sqrt(_dot3(n, n))
    if d != 0.0:
        n = n / d
    q = x - n * _dot3(x - y[0], n)
    G00, G01, G11 = _dot3(e1, e1), _dot3(e1, e2), _dot3(e2, e2)
    D = G00 * G11 - G01 * G01
    i00, i11, i01 = G11 / D, G00 / D, -G01 / D
    E1 = e1 * i00 + e2 * i01
    E2 = e1 * i01 + e2 * i11
    t = q - y[0]
    return _dot3(t, E1), _dot3(t, E2), q


@njit(cache=True)
def _holds(conn, pptr, pidx, i, g):
    """Is global node g a node of a facet around local node i (its patch)?"""
    for t in range(pptr[i], pptr[i + 1]):
        for a in range(conn.shape[1]):
            if conn[pidx[t], a] == g:
                return True
    return False


@njit(cache=True)
def _inside(r, s, tol, quad):
    if quad:
        return r >= -1 - tol and r <= 1 + tol and s >= -1 - tol and s <= 1 + tol
    return r >= -tol and s >= -tol and r + s <= 1 + tol


@njit(cache=True, error_model="numpy")
def _project_points(x, nodes, conn, lconn, neighbour, pptr, pidx, pts, skip, tol, rad, quad, special):
    """FEClosestPointProjection::Project(pse, n, q, r) for each point (see the module docstring)."""
    k = pts.shape[0]
    nen = conn.shape[1]
    facet = np.full(k, -1, dtype=np.int64)
    rs_out = np.zeros((k, 2))
    q_out = np.zeros((k, 3))
    for p in range(k):
        pt = pts[p]
        mn = -1                                   # the closest node (within the radius), ties to the first
        d2min = 0.0
        g = skip[p]
        for i in range(len(nodes)):
            d2 = _d2(x[nodes[i]], pt)
            if (rad == 0 or d2 <= rad * rad) and (mn == -1 or d2 < d2min):
                if g >= 0 and _holds(conn, pptr, pidx, i, g):
                    continue
                mn = i
                d2min = d2
        if mn < 0:
            continue
        rm = x[nodes[mn]]
        if rad > 0 and np.sqrt(_d2(pt, rm)) > rad:
            continue
        best = -1                                 # the patch: the nearest inside projection, ties to the first
        bd2 = 0.0
        br, bs = 0.0, 0.0
        bq = np.zeros(3)
        for t in range(pptr[mn], pptr[mn + 1]):
            f = pidx[t]
            r, s, q = _one(x[conn[f]], pt, 0.0, 0.0, quad)
            d2 = _d2(q, pt)
            if _inside(r, s, tol, quad) and (best == -1 or d2 < bd2):
                best, bd2, br, bs, bq = f, d2, r, s, q
        if best < 0 and not special:
            continue
        if best < 0:                              # FEBio's special cases
            D2min = _d2(pt, rm)
            for t in range(pptr[mn], pptr[mn + 1]):          # 1. the patches of the patch's nodes
                f = pidx[t]
                for j in range(nen):
                    mj = lconn[f, j]
                    for u in range(pptr[mj], pptr[mj + 1]):
                        ek = pidx[u]
                        r, s, q = _one(x[conn[ek]], pt, 0.0, 0.0, quad)
                        if _inside(r, s, tol, quad):
                            d2 = _d2(pt, q)
                            if d2 < D2min:
                                best, D2min, br, bs, bq = ek, d2, r, s, q
            if best < 0:                                     # 2. an edge at the node with a neighbour
                for t in range(pptr[mn], pptr[mn + 1]):
                    f = pidx[t]
                    for e in range(nen):
                        if not neighbour[f, e]:
                            continue
                        a, b = lconn[f, e], lconn[f, (e + 1) % nen]
                        if a != mn and b != mn:
                            continue
                        p0, p1 = x[nodes[a]], x[nodes[b]]
                        ed = p1 - p0
                        D = _dot3(ed, ed)
                        if D == 0.0:
                            continue
                        lam = _dot3(ed, pt - p0) / D
                        if lam < 0.0 or lam > 1.0:
                            continue
                        r, s, q = _one(x[conn[f]], p0 + ed * lam, 0.0, 0.0, quad)
                        if _inside(r, s, tol, quad):
                            d2 = _d2(pt, q)
                            if d2 < D2min:
                                best, D2min, br, bs, bq = f, d2, r, s, q
            if best < 0:                                     # 3. the node itself, unless on the boundary
                boundary = False
                for t in range(pptr[mn], pptr[mn + 1]):
                    f = pidx[t]
                    for e in range(nen):
                        if not neighbour[f, e] and (lconn[f, e] == mn or lconn[f, (e + 1) % nen] == mn):
                            boundary = True
                if boundary:
                    continue
                # FEBio returns the first facet of the patch and q = the node, leaving (r, s) as the
                # caller set them: (0, 0) for every caller here
                best, br, bs, bq = pidx[pptr[mn]], 0.0, 0.0, rm.copy()
        facet[p] = best
        rs_out[p, 0] = br
        rs_out[p, 1] = bs
        q_out[p] = bq
    return facet, rs_out, q_out
