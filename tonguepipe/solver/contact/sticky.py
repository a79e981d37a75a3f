"""FEBio's ``sticky`` contact (FEBioMech/FEStickyInterface.cpp, FEBio 4.11): primary nodes that reach the
secondary surface stick where they touched it, until the normal pull exceeds ``max_traction``.

Per node of the primary surface (nodal integration: each facet's nodes are its integration points, FEBio's
FE_QUAD4NI / FE_TRI3NI with weights 1 and 1/6):
* **activation** (ProjectSurface): the node's closest point q on the secondary surface (closest_point.py,
  tolerance ``search_tolerance``); with ν the secondary facet's normal there, the node sticks (keeps the
  facet and its (r, s)) when d = ν·(q − x) > 0, i.e. it penetrates;
* **update** (Update): a stuck node's gap vector is g = x − q(r, s) on its facet; with ``max_traction`` > 0
  it lets go (facet, g, λ and the traction reset) when ν·(λ + εg) > ``max_traction``; a free node is
  projected again and sticks when d > −``snap_tol`` (then its scalar gap is d);
* **traction** (LoadVector): t = λ + εg (0 when its normal part exceeds ``max_traction``), −t |J₀| w on the
  node and +t N_b |J₀| w on the facet's nodes, per facet the node belongs to (|J₀| that facet's reference
  Jacobian at the node);
* **stiffness**: ε |J₀| w (I, −N_b I; −N_b I, N_a N_b I);
* **augmentation** (AUGLAG): λ ← λ + εg unless |‖λ + εg‖ − ‖λ‖|/‖λ + εg‖ < ``tolerance``.

Outputs as FEBio's plot: ``contact gap`` the facet's mean scalar gap, ``contact traction`` its mean t, and
``contact pressure`` 0 (FEBio's sticky surface keeps no pressure at its material points); the log's
face_data ``contact pressure``, ``contact gap`` and surface_data ``contact area`` are 0, as FEBio's (it
reads them from the facets' material points).
Refused by the reader: ``gap_offset`` ≠ 0, ``flip_secondary``.
"""

from __future__ import annotations

import numpy as np

from .closest_point import ClosestPoint, facet_normal
from .geometry import shape
from .sliding_elastic import Surface, read_augmentation

_NODAL = {"quad4": (np.array([-1.0, 1.0, 1.0, -1.0]), np.array([-1.0, -1.0, 1.0, 1.0]), 1.0),
          "tri3": (np.array([0.0, 1.0, 0.0]), np.array([0.0, 0.0, 1.0]), 1.0 / 6.0)}


def nodal_rule(s: Surface) -> None:
    """Give the surface FEBio's nodal integration rule (FEModelBuilder::BuildSurface with bnodal)."""
    r, t, w = _NODAL[s.ftype]
    s.H, s.Hr, s.Hs = shape(s.ftype, r, t)
    s.w = np.full(len(r), w)


class _NodeState:
    """FEStickySurface::Data of the primary surface's nodes (FEBio's local node order)."""

    def __init__(self, nn: int):
        self.pme = np.full(nn, -1, dtype=np.int64)
        self.rs = np.zeros((nn, 2))
        self.gap = np.zeros((nn, 3))
        self.scalar_gap = np.zeros(nn)
        self.Lm = np.zeros((nn, 3))
        self.tn = np.zeros((nn, 3))


class Sticky:
    """One sticky interface (see the module docstring)."""

    kind = "sticky"
    two_pass = False
    nodal_data = True           # its data are per node: FEBio's log face data read 0 (ContactSet.surface_values)

    def __init__(self, name: str, primary: Surface, secondary: Surface, params: dict, *, special: bool = True):
        p = params
        self.name = name
        nodal_rule(primary)
        self.primary, self.secondary = primary, secondary
        self.passes = [(primary, secondary)]
        read_augmentation(self, p, 0.01)
        self.tmax = float(p.get("max_traction", 0.0))
        self.snap = float(p.get("snap_tol", 0.0))
        self._cpp = ClosestPoint(secondary.ftype, secondary.conn, float(p.get("search_tolerance", 0.0001)),
                                 special=special)
        nodes, first = np.unique(primary.conn.ravel(), return_index=True)
        self.nodes = nodes[np.argsort(first)]                 # FEBio's local node order
        local = {int(g): i for i, g in enumerate(self.nodes)}
        self.lconn = np.vectorize(local.__getitem__, otypes=[np.int64])(primary.conn)
        self.state = [_NodeState(len(self.nodes))]
        self._active = False
        self._detJ0 = None

    def bind(self, model) -> None:
        """FESurface::jac0 at each facet's nodes (the integration points), from the reference positions."""
        _, gr, gs = self.primary.points(model.X)
        self._detJ0 = np.linalg.norm(np.cross(gr, gs), axis=-1)

    # ------------------------------------------------------------------ projection
    def update(self, x: np.ndarray) -> None:
        """The first call is FEBio's Activate (ProjectSurface); every later one its Update."""
        st = self.state[0]
        if not self._active:
            self._active = True
            if self.epsn == 0:
                return
            f, rs, q, d = self._project(x, np.arange(len(self.nodes)))
            st.pme = np.where(d > 0, f, -1)
            stick = st.pme >= 0
            st.rs[stick] = rs[stick]
            st.gap[stick] = (x[self.nodes] - q)[stick]
            return
        on = np.flatnonzero(st.pme >= 0)
        if len(on):
            y = x[self.secondary.conn[st.pme[on]]]
            H, _, _ = shape(self.secondary.ftype, st.rs[on, 0], st.rs[on, 1])
            st.gap[on] = x[self.nodes[on]] - np.einsum("ka,kai->ki", H, y)
            if self.tmax > 0:
                nu = facet_normal(self.secondary.ftype, y, st.rs[on])
                t = np.einsum("ki,ki->k", nu, st.Lm[on] + st.gap[on] * self.epsn)
                off = on[t > self.tmax]
                st.gap[off] = 0.0
                st.pme[off] = -1
                st.Lm[off] = 0.0
                st.tn[off] = 0.0
        free = np.setdiff1d(np.arange(len(self.nodes)), on)
        if len(free) and self.epsn != 0:
            f, rs, q, d = self._project(x, free)
            stick = d > -self.snap
            i = free[stick]
            st.gap[i] = x[self.nodes[i]] - q[stick]
            st.scalar_gap[i] = d[stick]
            st.pme[i] = f[stick]
            st.rs[i] = rs[stick]

    def _project(self, x: np.ndarray, which: np.ndarray):
        """Closest points of the nodes ``which`` (local): (facet, rs, q, d = ν·(q − x)), d = −inf without."""
        pts = x[self.nodes[which]]
        f, rs, q = self._cpp.project(x, pts)
        d = np.full(len(which), -np.inf)
        ok = f >= 0
        if ok.any():
            nu = facet_normal(self.secondary.ftype, x[self.secondary.conn[f[ok]]], rs[ok])
            d[ok] = np.einsum("ki,ki->k", nu, q[ok] - pts[ok])
        return f, rs, q, d

    # ------------------------------------------------------------------ forces and stiffness
    def assemble(self, x: np.ndarray, want_K: bool):
        """Per (facet, node) whose node is stuck: FEBio's residual contribution and stiffness block, on the
        nodes (the primary node, the secondary facet's nodes)."""
        st = self.state[0]
        ms = self.secondary
        act = np.argwhere(st.pme[self.lconn] >= 0)
        if not len(act):
            return []
        f, a = act[:, 0], act[:, 1]
        m = self.lconn[f, a]
        me = st.pme[m]
        wJ = self.primary.w[a] * self._detJ0[f, a]
        tc = st.Lm[m] + st.gap[m] * self.epsn
        if self.tmax > 0:
            nu = facet_normal(ms.ftype, x[ms.conn[me]], st.rs[m])
            tc = np.where((np.einsum("ki,ki->k", nu, tc) > self.tmax)[:, None], 0.0, tc)
        st.tn[m] = tc                                  # FEBio stores the traction while assembling
        H, _, _ = shape(ms.ftype, st.rs[m, 0], st.rs[m, 1])
        Nn = np.concatenate([-np.ones((len(m), 1)), H], axis=1)          # (k, 1 + nm)
        fe = Nn[:, :, None] * (wJ[:, None] * tc)[:, None, :]
        nodes = np.concatenate([self.nodes[m][:, None], ms.conn[me]], axis=1)
        ke = None
        if want_K:
            ke = np.einsum("k,ka,kb,ij->kaibj", wJ * self.epsn, Nn, Nn, np.eye(3))
        return [(nodes, fe, ke)]

    # ------------------------------------------------------------------ augmented Lagrangian
    def augment(self, naug: int, x: np.ndarray) -> tuple[bool, str]:
        if not self.augmented:
            return True, ""
        st = self.state[0]
        normL0 = np.sqrt(float((st.Lm ** 2).sum()))
        lm = st.Lm + st.gap * self.epsn
        normL1 = np.sqrt(float((lm ** 2).sum()))
        on = st.pme >= 0
        normgc = np.sqrt(float((st.gap[on] ** 2).sum()) / max(int(on.sum()), 1))
        pctn = abs((normL1 - normL0) / normL1) if abs(normL1) > 1e-10 else 0.0
        conv = not (pctn >= self.atol) and not (naug < self.naugmin)
        if naug >= self.naugmax:
            conv = True
        if not conv:
            st.Lm = lm
        lines = (f" tied interface # {self.name}\n"
                 "                        CURRENT        REQUIRED\n"
                 f"    normal force : {pctn:15e} {self.atol:15e}\n"
                 f"    gap function : {normgc:15e}       ***\n")
        return conv, lines

    # ------------------------------------------------------------------ output (per facet node)
    def point_pressure(self, which: int = 0) -> np.ndarray:
        return np.zeros(self.lconn.shape)

    def point_gap(self, which: int = 0) -> np.ndarray:
        return self.state[0].scalar_gap[self.lconn]

    def point_traction(self, which: int = 0) -> np.ndarray:
        return self.state[0].tn[self.lconn]
