"""FEBio 4.11's closest-point projection of a node onto a surface (FECore/FEClosestPointProjection.cpp,
FESurface::ProjectToSurface and IsInsideElement), as the node-on-facet contact uses it.

* :func:`project_to_facets`: the normal projection of points onto facets, pairwise (project2tri; for quad4
  project2quad, Newton on (x − y)·y,α = 0 from a given start, at most 51 steps, converged when |Δrs|² <
  1e-10, and FEBio's incremental fallback when it does not converge);
* :class:`ClosestPoint`: ``FEClosestPointProjection::Project(nodeIndex, q, r)`` with ``HandleSpecialCases``:
  the closest surface node (not the node itself, not a node whose facets contain it, within the search
  radius when one is set), the facets around it (the one whose projection is inside and nearest, FEBio's
  order breaking ties), else FEBio's special cases: the facets around the neighbours, the edges with a
  neighbour through the closest node, and finally the closest node itself when it is not on the boundary.

Everything runs on all points at once, the special cases too (points off the surface's edge, for which
FEBio retries every update).

Kept beside :mod:`.closest_point` (the same FEBio class as numba kernels, for the facet-based types) since both
were written at the same time (issues 31c and 31d); which one survives is left to the next change of either
(each passes its decks with FEBio's counters, and FEBio's order of operations decides some of them).
"""

from __future__ import annotations

import numpy as np
from scipy import sparse

from .geometry import shape

_GR = np.array([-1.0, 1.0, 1.0, -1.0])
_GS = np.array([-1.0, -1.0, 1.0, 1.0])


def is_inside(ftype: str, rs: np.ndarray, tol: float) -> np.ndarray:
    """FESurface::IsInsideElement for points rs (k, 2)."""
    r, s = rs[..., 0], rs[..., 1]
    if ftype == "quad4":
        return (r >= -1 - tol) & (r <= 1 + tol) & (s >= -1 - tol) & (s <= 1 + tol)
    return (r >= -tol) & (s >= -tol) & (r + s <= 1 + tol)


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """FEBio's vec3d product a*b = ax·bx + ay·by + az·bz, in that order."""
    return a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1] + a[..., 2] * b[..., 2]


def _project_tri(y: np.ndarray, x: np.ndarray):
    """project2tri: (rs (k, 2), q (k, 3)), in FEBio's order of operations."""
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


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """vec3d::operator^."""
    return np.stack([a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1], a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
                     a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]], axis=1)


def _unit_vec(v: np.ndarray) -> np.ndarray:
    """vec3d::unit(): v / sqrt(x² + y² + z²) (unchanged where the length is 0)."""
    d = np.sqrt(v[:, 0] * v[:, 0] + v[:, 1] * v[:, 1] + v[:, 2] * v[:, 2])
    return np.where((d != 0)[:, None], v / np.where(d != 0, d, 1.0)[:, None], v)


def _combine(w: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Σ_a y_a w_a summed in node order from 0, as FEBio's loops (w (k, n), y (k, n, 3))."""
    out = np.zeros((len(w), 3))
    for a in range(w.shape[1]):
        out = out + y[:, a] * w[:, a, None]
    return out


def _project_quad(y: np.ndarray, x: np.ndarray, rs0: np.ndarray):
    """project2quad from rs0: (rs (k, 2), q (k, 3), converged (k,)), FEBio's arithmetic in its order (the
    sign of a zero gap's round-off decides FEBio's contact stiffness at first touch)."""
    k = len(x)
    r = rs0[:, 0].copy()
    s = rs0[:, 1].copy()
    xy = [_dot(x, y[:, i]) for i in range(4)]
    yy = [[_dot(y[:, i], y[:, j]) for j in range(4)] for i in range(4)]
    conv = np.zeros(k, dtype=bool)
    active = np.ones(k, dtype=bool)
    H = np.zeros((k, 4))
    Hrs = 0.25 * _GR * _GS
    n = 0
    while active.any():
        idx = np.flatnonzero(active)
        ri, si = r[idx], s[idx]
        Hi = [0.25 * (1 + _GR[i] * ri) * (1 + _GS[i] * si) for i in range(4)]
        Hr = [0.25 * _GR[i] * (1 + _GS[i] * si) for i in range(4)]
        Hs = [0.25 * _GS[i] * (1 + _GR[i] * ri) for i in range(4)]
        H[idx] = np.stack(Hi, axis=1)
        R0 = np.zeros(len(idx))
        R1 = np.zeros(len(idx))
        A00, A01, A10, A11 = (np.zeros(len(idx)) for _ in range(4))
        for i in range(4):
            xi = xy[i][idx]
            R0 = R0 - xi * Hr[i]
            R1 = R1 - xi * Hs[i]
            A01 = A01 + xi * Hrs[i]
            A10 = A10 + xi * Hrs[i]
            for j in range(4):
                yij = yy[i][j][idx]
                R0 = R0 - (-Hi[j]) * Hr[i] * yij
                R1 = R1 - (-Hi[j]) * Hs[i] * yij
                A00 = A00 - yij * (Hr[i] * Hr[j])
                A11 = A11 - yij * (Hs[i] * Hs[j])
                A01 = A01 - yij * (Hr[i] * Hs[j] + Hrs[i] * Hi[j])
                A10 = A10 - yij * (Hs[i] * Hr[j] + Hrs[i] * Hi[j])
        D = A00 * A11 - A01 * A10
        u0 = (A11 * R0 - A01 * R1) / D
        u1 = (A00 * R1 - A10 * R0) / D
        c = (u0 * u0 + u1 * u1) < 1e-10
        conv[idx] = c
        step = ~c & (n <= 50)
        r[idx[step]] += u0[step]
        s[idx[step]] += u1[step]
        active[idx[~step]] = False
        n += 1
    q = _combine(H, y)
    return np.stack([r, s], axis=1), q, conv


def project_to_facets(ftype: str, y: np.ndarray, x: np.ndarray, rs0: np.ndarray | None = None):
    """FESurface::ProjectToSurface of points x (k, 3) onto facets y (k, nen, 3), pairwise, from rs0 (k, 2)
    (quad4 only; default (0, 0)): (rs (k, 2), q (k, 3))."""
    if ftype == "tri3":
        return _project_tri(y, x)
    rs0 = np.zeros((len(x), 2)) if rs0 is None else rs0
    rs, q, conv = _project_quad(y, x, rs0)
    for i in np.flatnonzero(~conv):          # the direct projection failed: FEBio goes there in steps
        rs[i], q[i] = _project_quad_incremental(y[i], x[i])
    return rs, q


def _project_quad_incremental(y: np.ndarray, x: np.ndarray):
    x0 = (y[0] + y[1] + y[2] + y[3]) * 0.25
    rs = np.zeros((1, 2))
    rs, q, _ = _project_quad(y[None], x0[None], rs)
    w, level, count = 0.5, 1, 0
    while True:
        xi = x0 * (1.0 - w) + x * w
        rs_i, q_i, ok = _project_quad(y[None], xi[None], rs)
        rs, q = rs_i, q_i               # FEBio's r, s and q are updated by every attempt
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


class ClosestPoint:
    """FEClosestPointProjection of one surface (facets ``conn`` (nf, nen), global nodes) with its search
    tolerance and radius (0: none) and FEBio's special cases."""

    def __init__(self, ftype: str, conn: np.ndarray, n_nodes: int, tol: float, radius: float):
        self.ftype = ftype
        self.conn = conn
        self.tol = tol
        self.radius = radius
        nodes, inv = np.unique(conn.ravel(), return_index=True)
        self.nodes = nodes[np.argsort(inv)]                 # FEBio's local order: first appearance
        local = np.full(n_nodes, -1, dtype=np.int64)
        local[self.nodes] = np.arange(len(self.nodes))
        self.lconn = local[conn]
        nn, nf, nen = len(self.nodes), len(conn), conn.shape[1]
        self.nel = [[] for _ in range(nn)]                  # FENodeElemList: facets of a node, facet order
        for f in range(nf):
            for a in self.lconn[f]:
                self.nel[a].append(f)
        width = max(len(v) for v in self.nel)
        self.nel_pad = np.full((nn, width), -1, dtype=np.int64)
        for a, v in enumerate(self.nel):
            self.nel_pad[a, :len(v)] = v
        # FEElemElemList: facet f has a neighbour across its edge (a_e, a_e+1)
        self.neighbor = np.zeros((nf, nen), dtype=bool)
        for f in range(nf):
            for e in range(nen):
                a, b = self.lconn[f, e], self.lconn[f, (e + 1) % nen]
                self.neighbor[f, e] = any(g != f and a in self.lconn[g] and b in self.lconn[g]
                                          for g in self.nel[a])
        # the star of a surface node: the global nodes of its facets (a node in it is never its own target)
        rows = np.repeat(np.arange(nn), [len(v) * nen for v in self.nel])
        cols = np.concatenate([conn[v].ravel() for v in self.nel])
        self.star = sparse.csc_matrix((np.ones(len(rows), dtype=bool), (rows, cols)), shape=(nn, n_nodes))
        # ProjectSpecial's candidates per local node, in FEBio's loop order: the facets around the nodes of
        # its facets, the edges through it that have a neighbour (facet, end a, end b), and
        # whether it lies on a boundary edge
        # (a repeated facet gives the same projection, never strictly nearer: the first of each is kept)
        self.ring = [np.array(list(dict.fromkeys(ek for f in self.nel[a] for b in self.lconn[f]
                                                 for ek in self.nel[b])), dtype=np.int64) for a in range(nn)]
        self.edges = []
        self.on_boundary = np.zeros(nn, dtype=bool)
        for a in range(nn):
            cand = []
            for f in self.nel[a]:
                for e in range(nen):
                    ea, eb = self.lconn[f, e], self.lconn[f, (e + 1) % nen]
                    if self.neighbor[f, e] and a in (ea, eb):
                        cand.append((f, ea, eb))
                    if not self.neighbor[f, e] and a in (ea, eb):
                        self.on_boundary[a] = True
            self.edges.append(np.array(cand, dtype=np.int64).reshape(-1, 3))

    def project(self, g: np.ndarray, x: np.ndarray, xall: np.ndarray):
        """Project the nodes g (k,) at x (k, 3) with the surface at positions xall: (facet (k,) or −1,
        rs (k, 2), q (k, 3)); rs stays (0, 0) where nothing is found."""
        k = len(g)
        pme = np.full(k, -1, dtype=np.int64)
        rs = np.zeros((k, 2))
        q = np.zeros((k, 3))
        if not k:
            return pme, rs, q
        ym = xall[self.nodes]
        d = ym[None, :, :] - x[:, None, :]
        d2 = d[..., 0] * d[..., 0] + d[..., 1] * d[..., 1] + d[..., 2] * d[..., 2]       # (k, nn)
        bad = (self.nodes[None, :] == g[:, None]) | self.star[:, g].T.toarray()
        if self.radius > 0:
            bad |= d2 > self.radius * self.radius
        d2 = np.where(bad, np.inf, d2)
        mn = np.argmin(d2, axis=1)                      # the first of equals, as FEBio's strict <
        ok = np.isfinite(d2[np.arange(k), mn])
        y = xall[self.conn]
        best = np.full(k, np.inf)
        for j in range(self.nel_pad.shape[1]):          # projectToPatch, in the node's facet order
            f = self.nel_pad[mn, j]
            cand = np.flatnonzero(ok & (f >= 0))
            if not len(cand):
                continue
            rs_c, q_c = project_to_facets(self.ftype, y[f[cand]], x[cand])
            dq = q_c - x[cand]
            dd = _dot(dq, dq)
            better = is_inside(self.ftype, rs_c, self.tol) & ((pme[cand] < 0) | (dd < best[cand]))
            c = cand[better]
            pme[c], rs[c], q[c], best[c] = f[cand][better], rs_c[better], q_c[better], dd[better]
        left = np.flatnonzero(ok & (pme < 0))
        if len(left):
            pme[left], rs[left], q[left] = self._special(mn[left], x[left], xall, y)
        return pme, rs, q

    def _special(self, cp: np.ndarray, x: np.ndarray, xall: np.ndarray, y: np.ndarray):
        """FEClosestPointProjection::ProjectSpecial for points x (n, 3) around their closest nodes cp (n,)
        (local): (facet (n,) or −1, rs (n, 2), q (n, 3)). Each stage keeps, as FEBio's scans with a strict
        <, the nearest candidate and of equals the first, and only one nearer than the closest node."""
        n = len(cp)
        pme = np.full(n, -1, dtype=np.int64)
        rs = np.zeros((n, 2))
        q = np.zeros((n, 3))
        rm = xall[self.nodes[cp]]
        d0 = x - rm
        D2min = _dot(d0, d0)
        # 1. the facets around the nodes of the facets around cp
        pi = np.repeat(np.arange(n), [len(self.ring[a]) for a in cp])
        fj = np.concatenate([self.ring[a] for a in cp])
        rs_c, q_c = project_to_facets(self.ftype, y[fj], x[pi])
        dq = x[pi] - q_c
        D2 = _dot(dq, dq)
        best = _first_nearest(pi, D2, is_inside(self.ftype, rs_c, self.tol) & (D2 < D2min[pi]), n)
        hit = best >= 0
        pme[hit], rs[hit], q[hit] = fj[best[hit]], rs_c[best[hit]], q_c[best[hit]]
        # 2. the edges through cp that have a neighbour facet: x's foot on the edge, projected on the facet
        rest = np.flatnonzero(~hit)
        if len(rest):
            ei = np.repeat(rest, [len(self.edges[a]) for a in cp[rest]])
            cand = np.concatenate([self.edges[a] for a in cp[rest]]) if len(ei) else np.zeros((0, 3), np.int64)
            if len(ei):
                p0 = xall[self.nodes[cand[:, 1]]]
                ed = xall[self.nodes[cand[:, 2]]] - p0
                D = _dot(ed, ed)
                with np.errstate(divide="ignore", invalid="ignore"):
                    lam = _dot(ed, x[ei] - p0) / D
                qk = p0 + ed * lam[:, None]
                valid = (D != 0.0) & (lam >= 0.0) & (lam <= 1.0)
                rs_e, q_e = project_to_facets(self.ftype, y[cand[:, 0]], np.where(valid[:, None], qk, x[ei]))
                dq = x[ei] - q_e
                D2e = _dot(dq, dq)
                okk = valid & is_inside(self.ftype, rs_e, self.tol) & (D2e < D2min[ei])
                local = np.searchsorted(rest, ei)
                best = _first_nearest(local, D2e, okk, len(rest))
                got = best >= 0
                tgt = rest[got]
                pme[tgt], rs[tgt], q[tgt] = cand[best[got], 0], rs_e[best[got]], q_e[best[got]]
                rest = rest[~got]
        # 3. cp itself (its first facet, (r, s) left at (0, 0)), unless it lies on a boundary edge
        last = rest[~self.on_boundary[cp[rest]]]
        pme[last] = self.nel_pad[cp[last], 0]
        q[last] = rm[last]
        return pme, rs, q


def _first_nearest(group: np.ndarray, d2: np.ndarray, ok: np.ndarray, n: int) -> np.ndarray:
    """Per group 0..n−1 the index of its candidate with the smallest d2 among those ok, the first of
    equals (candidates are in scan order within a group); −1 where none is ok."""
    out = np.full(n, -1, dtype=np.int64)
    idx = np.flatnonzero(ok)
    if not len(idx):
        return out
    order = np.lexsort((idx, d2[idx], group[idx]))
    idx = idx[order]
    g = group[idx]
    first = np.ones(len(idx), dtype=bool)
    first[1:] = g[1:] != g[:-1]
    out[g[first]] = idx[first]
    return out


def facet_normal(ftype: str, y: np.ndarray, rs: np.ndarray) -> np.ndarray:
    """FESurface::SurfaceNormal(el, r, s): unit(x,r × x,s) of facets y (k, nen, 3) at rs (k, 2)."""
    _, Hr, Hs = shape(ftype, rs[:, 0], rs[:, 1])
    return _unit_vec(_cross(_combine(Hr, y), _combine(Hs, y)))
