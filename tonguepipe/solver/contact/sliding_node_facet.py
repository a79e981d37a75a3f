"""FEBio's ``sliding-node-on-facet`` contact (FEBioMech/FESlidingInterface.cpp, FEBio 4.11).

The contact points are the nodes of the primary surface (FEBio integrates these surfaces at their nodes,
FE_QUAD4NI/FE_TRI3NI: weights 1 for quad4, 1/6 for tri3). Per primary node, at every update:
* **projection** (ProjectSurface): a node with a secondary facet is projected onto it again (Newton from
  its last (r, s)); when the projection falls outside the facet (``search_tol``), or the node had none, the
  closest-point search of :mod:`.closest_point` finds one. There is no out-of-contact test: a projected
  node keeps its facet whatever its gap. The normal ν is the secondary facet's at (r, s), the gap
  g = −ν·(x − q) (> 0: penetration); a node without a facet has g = 0 and its multiplier reset to 0;
* **force** (ContactNodalForce): t_n = ⟨λ + εg⟩ with ε = ``penalty`` × the node's auto penalty (the mean
  over its facets of FEContactInterface::AutoPenalty, facet areas by the nodal rule; 1 without
  ``auto_penalty``), f = t_n N A₀, N = [ν, −H_b(r, s) ν], A₀ the node's reference-area weight (the sum over
  its facets of |x₀,r × x₀,s| w at the node: FEBio integrates over the reference surface);
* **stiffness** (ContactNodalStiffness): FEBio's normal stiffness, t_n·``knmult`` × (the curvature terms
  with the metric M, the curvature K of the secondary facet and the vectors D, N̄) + ε H(λ + εg) N ⊗ N,
  where H(x) = 1 for x ≥ 0 (FEBio's HEAVYSIDE: a node at exactly zero pressure still gets ε N ⊗ N);
* **friction** (``fric_coeff`` μ and ``fric_penalty`` ε_f, both > 0): FEBio's trial tangential traction
  T = Λ + ε_f M₀(Δr, Δs) (M₀ the metric of the reference secondary facet, Δ from the (r, s) of the last
  converged augmentation), returned to the Coulomb cone |T|_M⁻¹ ≤ μ t_n, force −(T₁D₁ + T₂D₂); its
  stiffness: FEBio's terms (with ``ktmult``, the direct stick term ε_f M₀:D ⊗ D); multipliers Λ updated
  by the augmentations and carried to a new facet by MapFrictionData;
* **augmentation** (Augment, ``laugon`` AUGLAG): converged when the relative change of the multipliers'
  norm ≤ ``tolerance`` and the change of the RMS penetration ≤ ``gaptol`` (with ``minaug``/``maxaug``);
  only when not converged are the multipliers updated, λ ← ⟨λ + εg⟩; no new projection;
* ``two_pass``: the same with the surfaces swapped; the plotted pressure adds the other pass's, read at
  the node's projection.

Not implemented (the deck reader refuses them): ``node_reloc``, ``seg_up`` ≠ 0.
"""

from __future__ import annotations

import numpy as np

from . import geometry
from .closest_point import ClosestPoint, facet_normal, inside, project_to_facet
from .sliding_elastic import Interface, Surface, augmentation_converged

_NI = {"quad4": (np.array([-1.0, 1.0, 1.0, -1.0]), np.array([-1.0, -1.0, 1.0, 1.0]), np.ones(4)),
       "tri3": (np.array([0.0, 1.0, 0.0]), np.array([0.0, 0.0, 1.0]), np.full(3, 1.0 / 6.0))}
_GRS = {"quad4": 0.25 * np.array([1.0, -1.0, 1.0, -1.0]), "tri3": np.zeros(3)}    # ∂²N/∂r∂s


class NodalSurface(Surface):
    """A contact surface with FEBio's nodal integration and its nodes in FEBio's local order (first
    appearance in the facets): ``nodes`` (nn,) global, ``lconn`` (nf, nen) local, ``valence`` (nn,)."""

    def __init__(self, s: Surface):
        super().__init__(s.name, s.ftype, s.conn)
        r, t, w = _NI[s.ftype]
        self.H, self.Hr, self.Hs = geometry.shape(s.ftype, r, t)
        self.w = w
        nodes, first = np.unique(self.conn.ravel(), return_index=True)
        self.nodes = nodes[np.argsort(first)]
        local = np.full(int(self.conn.max()) + 1, -1, dtype=np.int64)
        local[self.nodes] = np.arange(len(self.nodes))
        self.lconn = local[self.conn]
        self.valence = np.bincount(self.lconn.ravel(), minlength=len(self.nodes)).astype(float)
        self.cp: ClosestPoint | None = None

    def node_eps(self) -> np.ndarray:
        """FEBio's CalcAutoPenalty: per node the sum of its facets' auto penalties over its valence."""
        acc = np.zeros(len(self.nodes))
        np.add.at(acc, self.lconn.ravel(), np.repeat(self.auto_eps, self.lconn.shape[1]))
        return acc / self.valence

    def node_area0(self, X: np.ndarray) -> np.ndarray:
        """Per node Σ over its facets of |x₀,r × x₀,s| w at the node (LoadVector's detJ[n]·w[n])."""
        xe = X[self.conn]
        n = np.cross(np.einsum("qa,fai->fqi", self.Hr, xe), np.einsum("qa,fai->fqi", self.Hs, xe))
        a = np.sqrt(n[..., 0] ** 2 + n[..., 1] ** 2 + n[..., 2] ** 2) * self.w
        acc = np.zeros(len(self.nodes))
        np.add.at(acc, self.lconn.ravel(), a.ravel())
        return acc


class _NodeState:
    """FESlidingSurface::m_data of one pass's primary nodes."""

    def __init__(self, nn: int):
        self.pme = np.full(nn, -1, dtype=np.int64)    # secondary facet, −1 none
        self.rs = np.zeros((nn, 2))
        self.rsp = np.zeros((nn, 2))                   # (r, s) at the last converged augmentation (friction)
        self.gap = np.zeros(nn)
        self.nu = np.zeros((nn, 3))
        self.Lm = np.zeros(nn)
        self.Lt = np.zeros((nn, 2))
        self.M = np.tile(np.eye(2), (nn, 1, 1)) * 0.0  # the reference metric at (r, s) (friction)
        self.Ln = np.zeros(nn)                          # m_Ln: the pressure the log and plot show


class SlidingNodeOnFacet(Interface):
    """One sliding-node-on-facet interface (see the module docstring); ``params``: the deck's settings."""

    kind = "sliding-node-on-facet"

    def __init__(self, name: str, primary: Surface, secondary: Surface, params: dict):
        super().__init__(name, NodalSurface(primary), NodalSurface(secondary), params, gaptol=0.0)
        self.srad = float(params.get("search_radius", 0.0))
        self.knmult = float(params.get("knmult", 1.0))
        self.ktmult = float(params.get("ktmult", 0.0))
        self.mu = float(params.get("fric_coeff", 0.0))
        self.epsf = float(params.get("fric_penalty", 0.0))
        self.state = [_NodeState(len(s.nodes)) for s, _ in self.passes]
        self._normg0 = 0.0
        self.id = 1                               # FEBio's "sliding interface # n" (bind: its place)

    @property
    def friction(self) -> bool:
        return self.mu * self.epsf > 0

    def bind(self, model) -> None:
        """The reference configuration: the nodes' area weights and the closest-point searches."""
        self.X = model.X
        mine = [cd.name for cd in model.contacts if cd.type == self.kind]
        self.id = mine.index(self.name) + 1 if self.name in mine else 1   # FEBio counts this class's objects
        for s in (self.primary, self.secondary):
            s.area0 = s.node_area0(model.X)
            s.cp = ClosestPoint(s.ftype, s.conn, self.stol, self.srad)

    # ------------------------------------------------------------------ projection
    def update(self, x: np.ndarray) -> None:
        """FEBio's Update: project each pass's primary nodes (segment updates always: seg_up = 0), then
        UpdateContactPressures."""
        for which in range(len(self.passes)):
            self._project(which, x)
        for which in range(len(self.passes)):
            self.state[which].Ln = self._node_pressure(which)

    def _project(self, which: int, x: np.ndarray) -> None:
        ss, ms = self.passes[which]
        st = self.state[which]
        xs = x[ss.nodes]
        y = x[ms.conn]
        pme, rs = st.pme.copy(), st.rs.copy()
        q = np.zeros((len(pme), 3))
        keep = np.flatnonzero(pme >= 0)
        left = keep[:0]
        if len(keep):                                  # the node's facet again, from its last (r, s)
            rs[keep], q[keep] = project_to_facet(ms.ftype, y[pme[keep]], xs[keep], rs[keep])
            left = keep[~inside(ms.ftype, rs[keep], self.stol)]
        new = np.flatnonzero(pme < 0)
        search = np.concatenate([left, new])
        if len(search):
            old = pme[left].copy()
            f, rs_s, q_s = ms.cp.project(x, xs[search], exclude=ss.nodes[search])
            pme[search], rs[search], q[search] = f, rs_s, q_s
            came = new[f[len(left):] >= 0]
            st.rsp[came] = rs[came]                     # a new contact: friction starts from here
        st.pme, st.rs = pme, rs
        if len(search) and self.friction:
            moved = f[:len(left)] >= 0
            if moved.any():
                self._map_friction(st, ms, left[moved], old[moved], x)
        on = pme >= 0
        if on.any():
            ym = y[pme[on]]
            nu = facet_normal(ms.ftype, ym, rs[on])
            d = xs[on] - q[on]
            st.nu[on] = nu
            st.gap[on] = -(nu[:, 0] * d[:, 0] + nu[:, 1] * d[:, 1] + nu[:, 2] * d[:, 2])
            st.M[on] = _metric(ms.ftype, self.X[ms.conn[pme[on]]], rs[on])
        off = ~on
        st.gap[off] = 0.0
        st.Lm[off] = 0.0
        st.Lt[off] = 0.0

    def _map_friction(self, st: _NodeState, ms: NodalSurface, i: np.ndarray, eo: np.ndarray, x: np.ndarray):
        """FEBio's MapFrictionData for the nodes i that moved from facets eo to st.pme[i]: the previous
        point projected onto the new facet, the friction multipliers turned into its base (reference)."""
        en = st.pme[i]
        r, s = st.rs[i, 0], st.rs[i, 1]
        ro, so = st.rsp[i, 0].copy(), st.rsp[i, 1].copy()
        H, _, _ = geometry.shape(ms.ftype, ro, so)
        xn = np.einsum("ka,kai->ki", H, x[ms.conn[eo]])
        st.rsp[i], _ = project_to_facet(ms.ftype, x[ms.conn[en]], xn, st.rsp[i])
        X = self.X
        to0, to1 = geometry.contravariant(*_base(ms.ftype, X[ms.conn[eo]], np.stack([ro, so], axis=1)))
        tn0, tn1 = _base(ms.ftype, X[ms.conn[en]], np.stack([r, s], axis=1))
        t = to0 * st.Lt[i, 0, None] + to1 * st.Lt[i, 1, None]
        st.Lt[i] = np.stack([_d(t, tn0), _d(t, tn1)], axis=1)

    def _node_pressure(self, which: int) -> np.ndarray:
        """FEBio's m_Ln: ⟨λ + εg⟩, plus with two passes the other pass's pressure at the projection."""
        ss, ms = self.passes[which]
        st = self.state[which]
        p = _bracket(st.Lm + self.epsn * ss.node_eps() * st.gap)
        if self.two_pass:
            on = np.flatnonzero(st.pme >= 0)
            if len(on):
                ost = self.state[1 - which]
                ti = _bracket(ost.Lm + self.epsn * ms.node_eps() * ost.gap)[ms.lconn[st.pme[on]]]
                H, _, _ = geometry.shape(ms.ftype, st.rs[on, 0], st.rs[on, 1])
                p = p.copy()
                p[on] += _bracket(np.einsum("ka,ka->k", H, ti))
        return p

    # ------------------------------------------------------------------ forces and stiffness
    def assemble(self, x: np.ndarray, want_K: bool):
        """(nodes (k, 1 + nen), fe (k, 1 + nen, 3), ke (k, 1 + nen, 3, 1 + nen, 3) or None) per node whose
        force or stiffness is not zero: what FEBio's LoadVector and StiffnessMatrix assemble."""
        out = []
        for (ss, ms), st in zip(self.passes, self.state, strict=True):
            eps_all = self.epsn * ss.node_eps()
            val = st.Lm + eps_all * st.gap
            # a node at a negative pressure has no force and, without friction, no stiffness
            act = np.flatnonzero((st.pme >= 0) & ((val >= 0) | self.friction))
            if not len(act):
                continue
            me = st.pme[act]
            r, s = st.rs[act, 0], st.rs[act, 1]
            H, Hr, Hs = geometry.shape(ms.ftype, r, s)
            ym = x[ms.conn[me]]
            nu = st.nu[act]
            gap = st.gap[act]
            eps = eps_all[act]
            Lm = st.Lm[act]
            tn = _bracket(Lm + eps * gap)
            k, nm = H.shape
            N = np.concatenate([nu[:, None, :], -H[:, :, None] * nu[:, None, :]], axis=1).reshape(k, -1)
            tau0 = np.einsum("ka,kai->ki", Hr, ym)
            tau1 = np.einsum("ka,kai->ki", Hs, ym)
            geo = _Vectors(ms.ftype, H, Hr, Hs, ym, nu, tau0, tau1, gap)
            fe = tn[:, None] * N
            if self.friction:
                Tt = self._friction_traction(st, act, geo, tn, gap)
                fe = fe - (Tt[:, 0, None] * geo.D1 + Tt[:, 1, None] * geo.D2)
            A0 = ss.area0[act]
            fe = (fe * A0[:, None]).reshape(k, nm + 1, 3)
            nodes = np.concatenate([ss.nodes[act][:, None], ms.conn[me]], axis=1)
            ke = None
            if want_K:
                ke = self._normal_stiffness(geo, N, tn, eps, Lm + eps * gap, gap)
                if self.friction:
                    ke = ke + self._tangent_stiffness(st, act, geo, N, tn, gap, ym)
                ke = (ke * A0[:, None, None]).reshape(k, nm + 1, 3, nm + 1, 3)
            out.append((nodes, fe, ke))
        return out

    def _normal_stiffness(self, g, N, tn, eps, val, gap):
        o = _outer
        Mi = g.Mi
        s = (Mi[:, 0, 0, None, None] * o(g.Nb1, g.Nb1) + Mi[:, 0, 1, None, None] * (o(g.Nb1, g.Nb2) + o(g.Nb2, g.Nb1))
             + Mi[:, 1, 1, None, None] * o(g.Nb2, g.Nb2))
        s = s * gap[:, None, None]
        s = s - (o(g.D1, g.N1) + o(g.D2, g.N2) + o(g.N1, g.D1) + o(g.N2, g.D2))
        s = s + g.K01[:, None, None] * (o(g.D1, g.D2) + o(g.D2, g.D1))
        s = s * (tn * self.knmult)[:, None, None]
        return s + (eps * (val >= 0))[:, None, None] * o(N, N)

    # ------------------------------------------------------------------ friction
    def _friction_traction(self, st, act, g, tn, gap):
        """ContactNodalForce's tangential traction: the trial state returned to the Coulomb cone (k, 2)."""
        Mk = st.M[act]
        Mki = _inv2(Mk)
        dr = st.rs[act] - st.rsp[act]
        Tt = st.Lt[act] + self.epsf * np.einsum("kab,kb->ka", Mk, dr)
        TMT = np.einsum("ka,kab,kb->k", Tt, Mki, Tt)
        phi = np.sqrt(TMT) - self.mu * tn
        slip = phi > 0
        with np.errstate(divide="ignore", invalid="ignore"):
            Tt = np.where(slip[:, None], (self.mu * tn / np.sqrt(TMT))[:, None] * Tt, Tt)
        return Tt

    def _tangent_stiffness(self, st, act, g, N, tn, gap, ym):
        """ContactNodalStiffness's tangential part (only where gap ≥ 0), FEBio's terms as written."""
        k, ndof = N.shape
        ke = np.zeros((k, ndof, ndof))
        sel = np.flatnonzero(gap >= 0)
        if not len(sel):
            return ke
        o = _outer
        Mk = st.M[act][sel]
        Mki = _inv2(Mk)
        dr = st.rs[act][sel] - st.rsp[act][sel]
        Tt = st.Lt[act][sel] + np.einsum("kab,kb->ka", Mk, dr)          # FEBio's trial state here: no ε_f
        TMT = np.einsum("ka,kab,kb->k", Tt, Mki, Tt)
        D1, D2 = g.D1[sel], g.D2[sel]
        phi = np.sqrt(TMT) - self.mu * tn[sel]
        stick = ~(phi > 0)
        kd = (Mk[:, 0, 0, None, None] * o(D1, D1) + Mk[:, 0, 1, None, None] * o(D1, D2)
              + Mk[:, 1, 0, None, None] * o(D2, D1) + Mk[:, 1, 1, None, None] * o(D2, D2))
        part = np.zeros((len(sel), ndof, ndof))
        part[stick] = self.epsf * kd[stick]
        # the other terms (KT1, KT2 and the slip's direct term) carry ktmult, which the reader keeps at 0
        ke[sel] = part
        return ke

    # ------------------------------------------------------------------ augmented Lagrangian
    def augment(self, naug: int, x: np.ndarray) -> tuple[bool, str]:
        """FEBio's Augment: (converged, the log lines). Without AUGLAG: (True, "")."""
        if not self.augmented:
            return True, ""
        eps = [self.epsn * ss.node_eps() for ss, _ in self.passes]
        normL0 = sum(float((st.Lm * st.Lm).sum()) for st in self.state)
        if self.friction:
            normL0 += sum(self._lt_norm(st, st.Lt) for st in self.state)
        normL0 = np.sqrt(normL0)
        normL1, normg1, n = 0.0, 0.0, 0
        for st, e in zip(self.state, eps, strict=True):
            Ln = _bracket(st.Lm + e * st.gap)
            normL1 += float((Ln * Ln).sum())
            pen = st.gap > 0
            normg1 += float((st.gap[pen] ** 2).sum())
            n += int(pen.sum())
        n = max(n, 1)
        if self.friction:
            normL1 += sum(self._lt_norm(st, self._lt_trial(st, st.Lm)) for st in self.state)
        normL1 = np.sqrt(normL1)
        normg1 = np.sqrt(normg1 / n)
        if naug == 0:
            self._normg0 = 0.0
        lnorm = abs(normL1 - normL0) / normL1 if normL1 != 0 else abs(normL1 - normL0)
        gnorm = abs(normg1 - self._normg0)
        lines = (f" sliding interface # {self.id}\n"
                 "                        CURRENT        REQUIRED\n"
                 f"    normal force : {lnorm:15e}" + (f"{self.atol:15e}\n" if self.atol > 0 else "       ***\n")
                 + f"    gap function : {gnorm:15e}" + (f"{self.gtol:15e}\n" if self.gtol > 0 else "       ***\n"))
        conv = augmentation_converged(self, naug, lnorm, gnorm)
        if not conv:
            for (_ss, ms), st, e in zip(self.passes, self.state, eps, strict=True):
                st.Lm = _bracket(st.Lm + e * st.gap)
                if self.friction:
                    on = st.pme >= 0
                    Lt = self._lt_trial(st, st.Lm)
                    st.Lt = np.where(on[:, None], Lt, st.Lt)
                    if on.any():
                        st.M[on] = _metric(ms.ftype, self.X[ms.conn[st.pme[on]]], st.rs[on])
        else:
            for st in self.state:
                st.rsp = st.rs.copy()
        self._normg0 = normg1
        return conv, lines

    def _lt_trial(self, st: _NodeState, Ln: np.ndarray) -> np.ndarray:
        """The friction multipliers' update of Augment (the trial state returned with μ·Ln), (nn, 2)."""
        Mk = st.M
        Mi = _inv2(np.where((st.pme >= 0)[:, None, None], Mk, np.eye(2)))
        Lt = st.Lt + self.epsf * np.einsum("kab,kb->ka", Mk, st.rs - st.rsp)
        TMT = np.einsum("ka,kab,kb->k", Lt, Mi, Lt)
        phi = np.sqrt(TMT) - self.mu * Ln
        with np.errstate(divide="ignore", invalid="ignore"):
            ret = (self.mu * Ln / np.sqrt(TMT))[:, None] * Lt
        return np.where((phi > 0)[:, None], ret, Lt)

    def _lt_norm(self, st: _NodeState, Lt: np.ndarray) -> float:
        on = st.pme >= 0
        if not on.any():
            return 0.0
        Mi = _inv2(st.M[on])
        return float(np.einsum("ka,kab,kb->", Lt[on], Mi, Lt[on]))

    # ------------------------------------------------------------------ output
    def point_pressure(self, which: int = 0) -> np.ndarray:
        """(nf, nen) FEBio's m_Ln at the nodes of pass ``which``'s primary facets, as of the last update."""
        return self.state[which].Ln[self.passes[which][0].lconn]

    def point_gap(self, which: int = 0) -> np.ndarray:
        """(nf, nen) the nodes' gap (FEBio plots it whatever its sign)."""
        return self.state[which].gap[self.passes[which][0].lconn]

    def point_traction(self, which: int = 0) -> np.ndarray:
        """(nf, nen, 3) FEBio's GetContactTraction terms: ν·Ln where the gap is positive, else 0."""
        st = self.state[which]
        t = np.where((st.gap > 0)[:, None], st.nu * st.Ln[:, None], 0.0)
        return t[self.passes[which][0].lconn]


class _Vectors:
    """ContactNodalStiffness's vectors at k projections (each (k, ndof), ndof = 3(1 + nen)): N1, N2, T1,
    T2, D1, D2, N̄1, N̄2, the metric inverse Mi (k, 2, 2) and the curvature K₀₁ of the secondary facet."""

    def __init__(self, ftype, H, Hr, Hs, ym, nu, tau0, tau1, gap):
        k = len(nu)
        z = np.zeros((k, 1, 3))

        def vec(first, coef, v):
            return np.concatenate([first, -coef[:, :, None] * v[:, None, :]], axis=1).reshape(k, -1)

        self.T1 = vec(tau0[:, None, :], H, tau0)
        self.T2 = vec(tau1[:, None, :], H, tau1)
        self.N1 = vec(z, Hr, nu)
        self.N2 = vec(z, Hs, nu)
        M = np.stack([np.stack([_d(tau0, tau0), _d(tau0, tau1)], -1), np.stack([_d(tau1, tau0), _d(tau1, tau1)], -1)], -2)
        self.Mi = _inv2(M)
        nr = np.einsum("ki,kai->ka", nu, ym)                    # ν·x_b per node of the facet
        self.K01 = nr @ _GRS[ftype]
        A00, A01, A11 = M[:, 0, 0], M[:, 0, 1] + gap * self.K01, M[:, 1, 1]
        detA = A00 * A11 - A01 * A01
        inv = (1 / detA)[:, None]
        a = self.T1 + gap[:, None] * self.N1
        b = self.T2 + gap[:, None] * self.N2
        self.D1 = inv * (A11[:, None] * a - A01[:, None] * b)
        self.D2 = inv * (A00[:, None] * b - A01[:, None] * a)
        self.Nb1 = self.N1 - self.K01[:, None] * self.D2
        self.Nb2 = self.N2 - self.K01[:, None] * self.D1


def _d(a, b):
    return a[:, 0] * b[:, 0] + a[:, 1] * b[:, 1] + a[:, 2] * b[:, 2]


def _outer(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a[:, :, None] * b[:, None, :]


def _bracket(v: np.ndarray) -> np.ndarray:
    """FEBio's MBRACKET: x where x ≥ 0, else 0."""
    return np.where(v >= 0, v, 0.0)


def _inv2(M: np.ndarray) -> np.ndarray:
    """mat2d::inverse of (k, 2, 2)."""
    Di = 1.0 / (M[:, 0, 0] * M[:, 1, 1] - M[:, 0, 1] * M[:, 1, 0])
    return np.stack([np.stack([M[:, 1, 1] * Di, -M[:, 0, 1] * Di], -1),
                     np.stack([-M[:, 1, 0] * Di, M[:, 0, 0] * Di], -1)], -2)


def _base(ftype: str, y: np.ndarray, rs: np.ndarray):
    """The covariant base vectors (g_r, g_s) each (k, 3) of facets y (k, nen, 3) at rs (k, 2)."""
    _, Hr, Hs = geometry.shape(ftype, rs[:, 0], rs[:, 1])
    return np.einsum("ka,kai->ki", Hr, y), np.einsum("ka,kai->ki", Hs, y)


def _metric(ftype: str, y0: np.ndarray, rs: np.ndarray) -> np.ndarray:
    """FESurface::Metric0: the reference metric (k, 2, 2) at rs of facets y0 (reference positions)."""
    t1, t2 = _base(ftype, y0, rs)
    return np.stack([np.stack([_d(t1, t1), _d(t1, t2)], -1), np.stack([_d(t2, t1), _d(t2, t2)], -1)], -2)
