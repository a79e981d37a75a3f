"""FEBio's ``sliding-elastic`` contact (FEBioMech/FESlidingElasticInterface.cpp, FEBio 4.11), frictionless.

Per integration point of the primary surface (FEBio's rule of its facet type, current configuration):
* **projection** (ProjectSurface): the point r and its unit normal ν = (g_r × g_s)/|g_r × g_s|; the secondary
  facet hit by the ray r + λν is the previous one if the ray still hits it (within ``search_tol``), else the
  hit with the smallest λ > −``search_radius`` over all secondary facets (FENormalProjection::Project, ties to
  the lower facet index); gap g = ν·(r − q) (> 0: penetration); with ε = ``penalty`` × (the facet's auto
  penalty, or 1) the point is out of contact (and its multiplier λ_d is reset to 0) when g > search_radius
  or λ_d + εg < 0 (unless ``tension``);
* **traction** (ContactTraction, slip): p = ⟨λ_d + εg⟩, t = −p ν, assembled as f_a = +N_a t |J| w on the
  primary nodes and −N_b(ρ) t |J| w on the secondary facet's (into FEBio's residual, i.e. minus the internal
  force here);
* **stiffness** (StiffnessMatrix, slip branch with μ = 0): FEBio's N×N, A, M_b and G_bc terms, with its
  ``knmult`` (the curvature terms of a non-zero gap, 0 by default);
* **augmentation** (Augment, ``laugon`` AUGLAG): λ_d ← ⟨λ_d + εg⟩ at every point; converged when
  |(‖λ‖² − ‖λ_old‖²)/‖λ‖²| ≤ ``tolerance`` (and the largest gap of a pressed point ≤ ``gaptol``), at least
  ``minaug`` and at most ``maxaug`` augmentations; the surfaces are projected again;
* ``two_pass``: the same with the surfaces swapped, both contributions assembled;
* ``auto_penalty`` (FEContactInterface::AutoPenalty, at activation): per facet ε_f = E_n·A/V with A the
  facet's reference area, V the reference volume of the element it bounds and E_n = 1/(n·S:(n⊗n)·n), S the
  inverse of the element material's Voigt tangent at F = I (a rigid body's: E/(1 − v²)).

FEBio's ``symmetric_stiffness`` of the contact is read and has no effect in 4.11 (only the solver's matrix
symmetry counts: a symmetric matrix keeps the upper triangle, as FEBio's). Friction (``fric_coeff`` ≠ 0)
is not supported (the deck reader refuses it).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from . import geometry


class Surface:
    """A contact surface: facets of one type (conn (nf, nen) 0-based nodes) and FEBio's point rule."""

    def __init__(self, name: str, ftype: str, conn: np.ndarray):
        self.name = name
        self.ftype = ftype
        self.conn = np.ascontiguousarray(conn, dtype=np.int64)
        self.H, self.Hr, self.Hs, self.w = geometry.rule(ftype)
        self.auto_eps = np.ones(len(self.conn))     # per facet: FEBio's AutoPenalty (1 without auto_penalty)

    @property
    def ngp(self) -> int:
        return len(self.w)

    def points(self, x: np.ndarray):
        """(r, g_r, g_s) each (nf, ngp, 3) at the integration points."""
        xe = x[self.conn]
        return (np.einsum("qa,fai->fqi", self.H, xe), np.einsum("qa,fai->fqi", self.Hr, xe),
                np.einsum("qa,fai->fqi", self.Hs, xe))


class _PassState:
    """The projection data of one pass's primary points (FESlidingElasticSurface::Data)."""

    def __init__(self, nf: int, ngp: int):
        self.pme = np.full((nf, ngp), -1, dtype=np.int64)    # secondary facet, −1 none
        self.rs = np.zeros((nf, ngp, 2))
        self.nu = np.zeros((nf, ngp, 3))
        self.gap = np.zeros((nf, ngp))
        self.Lmd = np.zeros((nf, ngp))                       # the normal multiplier (augmented Lagrangian)
        self.Ln = np.zeros((nf, ngp))                        # m_Ln, m_tr as of the last update (output)
        self.tr = np.zeros((nf, ngp, 3))
        self.r = np.zeros((nf, ngp, 3))
        self.gr = np.zeros((nf, ngp, 3))
        self.gs = np.zeros((nf, ngp, 3))


def read_augmentation(iface, p: dict, tolerance: float) -> None:
    """The penalty and augmentation settings every interface reads from its deck parameters ``p`` (FEBio's
    ``laugon``, ``penalty``, ``tolerance``, ``minaug``, ``maxaug``); ``tolerance``: the interface class's
    default, the one of these that differs between FEBio's classes."""
    iface.augmented = p.get("laugon", "PENALTY") == "AUGLAG"
    iface.atol = float(p.get("tolerance", tolerance))
    iface.epsn = float(p.get("penalty", 1.0))
    iface.naugmin = int(p.get("minaug", 0))
    iface.naugmax = int(p.get("maxaug", 10))


def augmentation_converged(iface, naug: int, lnorm: float, gnorm: float) -> bool:
    """FEBio's verdict on an augmentation (every interface class the same): the multipliers' change
    ``lnorm`` and the gap measure ``gnorm`` within their tolerances (0: not tested), with at least
    ``minaug`` and at most ``maxaug`` augmentations."""
    conv = not ((iface.atol > 0 and lnorm > iface.atol) or (iface.gtol > 0 and gnorm > iface.gtol))
    if naug < iface.naugmin:
        conv = False
    if naug >= iface.naugmax:
        conv = True
    return conv


def paired_points(st):
    """(f, q, facet, rs) of the integration points with a secondary facet (``st.pme`` ≥ 0): their facet and
    point indices, the secondary facet and the (r, s) on it; None where no point has one."""
    act = np.argwhere(st.pme >= 0)
    if not len(act):
        return None
    f, q = act[:, 0], act[:, 1]
    return f, q, st.pme[f, q], st.rs[f, q]


class Interface:
    """The settings a sliding-elastic and a tied-elastic interface share (FEBio's contact interface with its
    penalty or augmented Lagrangian and its projection search), and its passes: (primary, secondary), and
    the reverse with ``two_pass``. ``gaptol``: FEBio's default of the interface's class."""

    def __init__(self, name: str, primary: Surface, secondary: Surface, params: dict, *, gaptol: float):
        self.name = name
        self.primary, self.secondary = primary, secondary
        p = params
        read_augmentation(self, p, 0.1)
        self.gtol = float(p.get("gaptol", gaptol))
        self.two_pass = bool(p.get("two_pass", False))
        self.stol = float(p.get("search_tol", 0.01))
        self.srad = float(p.get("search_radius", 1.0))
        self.passes = [(primary, secondary)] + ([(secondary, primary)] if self.two_pass else [])

    def augmentation_test(self, naug: int, normL0: float, normL1: float, maxgap: float) -> tuple[bool, str]:
        """FEBio's verdict on an augmentation and its log lines: the relative change of the multipliers'
        norm (normL0 before, normL1 after) and the largest gap against their tolerances, with at least
        minaug and at most maxaug augmentations (a tied interface has no fluid: FEBio's pressure norm is 0)."""
        lnorm = abs((normL1 - normL0) / normL1) if normL1 != 0 else abs(normL1 - normL0)
        conv = augmentation_converged(self, naug, lnorm, maxgap)
        lines = (f" sliding interface # {self.name}\n"
                 "                        CURRENT        REQUIRED\n"
                 f"    D multiplier : {lnorm:15e}" + (f"{self.atol:15e}\n" if self.atol > 0 else "       ***\n")
                 + f"    maximum gap  : {maxgap:15e}" + (f"{self.gtol:15e}\n" if self.gtol > 0 else "       ***\n"))
        return conv, lines


class SlidingElastic(Interface):
    """One sliding-elastic interface (see the module docstring). ``params``: the deck's settings."""

    kind = "sliding-elastic"

    def __init__(self, name: str, primary: Surface, secondary: Surface, params: dict):
        super().__init__(name, primary, secondary, params, gaptol=0.0)
        self.knmult = float(params.get("knmult", 0.0))
        self.tension = bool(params.get("tension", False))
        self.offset = float(params.get("offset", 0.0))
        self.state = [_PassState(len(s.conn), s.ngp) for s, _ in self.passes]

    # ------------------------------------------------------------------ projection
    def update(self, x: np.ndarray) -> None:
        """FEBio's Update: project each pass's primary points onto its secondary surface at x."""
        for (ss, ms), st in zip(self.passes, self.state, strict=True):
            self._project(ss, ms, st, x)
        for which, st in enumerate(self.state):     # UpdateContactPressures: what the log and plot show
            st.Ln = self._point_pressure(which)
            st.tr = self._point_traction(which)

    def _project(self, ss: Surface, ms: Surface, st: _PassState, x: np.ndarray) -> None:
        r, gr, gs = ss.points(x)
        nu = geometry._unit(np.cross(gr, gs))
        st.r, st.gr, st.gs, st.nu = r, gr, gs, nu
        y = x[ms.conn]                                   # (nm, nen, 3)
        pme = st.pme.ravel().copy()
        rs = np.zeros((len(pme), 2))
        rf, nf = r.reshape(-1, 3), nu.reshape(-1, 3)
        keep = np.flatnonzero(pme >= 0)                  # the old facet, if the ray still hits it
        if len(keep):
            hit, rs_k, _ = geometry.intersect(ms.ftype, y[pme[keep]], rf[keep], nf[keep], self.stol)
            rs[keep[hit]] = rs_k[hit]
            pme[keep[~hit]] = -1
        search = np.flatnonzero(pme < 0)
        if len(search):
            found, rs_s = self._search(ms, y, rf[search], nf[search])
            pme[search] = found
            rs[search] = np.where((found >= 0)[:, None], rs_s, 0.0)
        st.pme = pme.reshape(st.pme.shape)
        st.rs = rs.reshape(st.rs.shape)
        eps = self.epsn * np.repeat(ss.auto_eps[:, None], ss.ngp, axis=1)
        g = np.zeros(st.gap.shape)
        on = st.pme >= 0
        if on.any():
            H, _, _ = geometry.shape(ms.ftype, st.rs[on][:, 0], st.rs[on][:, 1])
            q = np.einsum("ka,kai->ki", H, y[st.pme[on]])
            g[on] = np.einsum("ki,ki->k", st.nu[on], st.r[on] - q) + self.offset
        Ln = st.Lmd + eps * g
        st.gap = np.where(on & (g <= self.srad), g, 0.0)
        out = on & ((g > self.srad) | ((not self.tension) & (Ln < 0)))
        off = ~on | out
        st.Lmd = np.where(off, 0.0, st.Lmd)
        st.gap = np.where(off, 0.0, st.gap)
        st.pme = np.where(out, -1, st.pme)

    def _search(self, ms: Surface, y: np.ndarray, r: np.ndarray, n: np.ndarray):
        """FENormalProjection::Project for points r (k, 3), normals n: (facet (k,) or −1, rs (k, 2)).

        Only facets that can be hit within reach are tested: a hit λ is accepted when λ > −search_radius,
        and of the hits the smallest λ wins, so a facet farther than the reach of every relevant hit (its
        circumscribed sphere beyond max(search radius, the largest λ that can still press) + its size)
        changes nothing."""
        k = len(r)
        cent = y.mean(axis=1)
        size = float(np.linalg.norm(y - cent[:, None], axis=2).max()) if len(y) else 0.0
        reach = size + max(self.srad, self._max_reach()) + 1e-12
        tree = cKDTree(cent)
        lists = tree.query_ball_point(r, reach)
        pi = np.repeat(np.arange(k), [len(v) for v in lists])
        fj = np.fromiter((j for v in lists for j in sorted(v)), dtype=np.int64, count=len(pi))
        best = np.full(k, -1, dtype=np.int64)
        rs_best = np.zeros((k, 2))
        if not len(pi):
            return best, rs_best
        hit, rs, lam = geometry.intersect(ms.ftype, y[fj], r[pi], n[pi], self.stol)
        ok = hit & (lam > -self.srad)
        pi, fj, rs, lam = pi[ok], fj[ok], rs[ok], lam[ok]
        order = np.lexsort((fj, lam, pi))                 # per point: smallest λ, then lowest facet index
        pi, fj, rs = pi[order], fj[order], rs[order]
        first = np.ones(len(pi), dtype=bool)
        first[1:] = pi[1:] != pi[:-1]
        best[pi[first]] = fj[first]
        rs_best[pi[first]] = rs[first]
        return best, rs_best

    def _max_reach(self) -> float:
        """The largest positive ray length at which a point can still press (λ_d > 0 lets it press at a
        small opening, λ < λ_d/ε)."""
        out = 0.0
        for (ss, _), st in zip(self.passes, self.state, strict=True):
            if st.Lmd.any():
                eps = self.epsn * np.repeat(ss.auto_eps[:, None], ss.ngp, axis=1)
                out = max(out, float((st.Lmd / eps).max()))
        return out

    # ------------------------------------------------------------------ forces and stiffness
    def pressure(self, st: _PassState, ss: Surface) -> np.ndarray:
        """p = ⟨λ_d + εg⟩ (no bracket with ``tension``) at the points in contact, 0 elsewhere."""
        eps = self.epsn * np.repeat(ss.auto_eps[:, None], ss.ngp, axis=1)
        Ln = st.Lmd + eps * st.gap
        p = Ln if self.tension else np.maximum(Ln, 0.0)
        return np.where(st.pme >= 0, p, 0.0)

    def assemble(self, x: np.ndarray, want_K: bool):
        """(nodes (k, nen_s + nen_m), fe (k, nen, 3), ke (k, nen, 3, nen, 3) or None) per active point: the
        forces FEBio adds to its residual and its stiffness blocks (rows = the nodes' dofs)."""
        out = []
        for (ss, ms), st in zip(self.passes, self.state, strict=True):
            p = self.pressure(st, ss)
            act = np.argwhere((st.pme >= 0) & (p != 0))
            if not len(act):
                continue
            f, q = act[:, 0], act[:, 1]
            me = st.pme[f, q]
            rs = st.rs[f, q]
            Hs = ss.H[q]                                            # (k, ns)
            Hm, Gmr, Gms = geometry.shape(ms.ftype, rs[:, 0], rs[:, 1])
            gsr, gss = st.gr[f, q], st.gs[f, q]
            detJ = np.linalg.norm(np.cross(gsr, gss), axis=1)
            wJ = ss.w[q] * detJ
            nu = st.nu[f, q]
            pn = p[f, q]
            t = -pn[:, None] * nu
            N = np.concatenate([Hs, -Hm], axis=1)                   # (k, ns + nm)
            fe = N[:, :, None] * t[:, None, :] * wJ[:, None, None]
            nodes = np.concatenate([ss.conn[f], ms.conn[me]], axis=1)
            ke = None
            if want_K:
                ym = x[ms.conn[me]]
                gmr = np.einsum("ka,kai->ki", Gmr, ym)
                gms = np.einsum("ka,kai->ki", Gms, ym)
                ke = self._stiffness(ss, q, N, Gmr, Gms, gsr, gss, gmr, gms, detJ, wJ, nu, pn, st.gap[f, q],
                                     self.epsn * ss.auto_eps[f])
            out.append((nodes, fe, ke))
        return out

    def _stiffness(self, ss, q, N, Gmr, Gms, gsr, gss, gmr, gms, detJ, wJ, nu, pn, g, eps):
        """FEBio's slip stiffness with μ = 0 (FESlidingElasticInterface::StiffnessMatrix)."""
        k, ntot = N.shape
        ns = ss.conn.shape[1]
        kn = self.knmult
        tn = -pn
        A = np.stack([np.stack([np.einsum("ki,ki->k", gsr, gmr), np.einsum("ki,ki->k", gsr, gms)], -1),
                      np.stack([np.einsum("ki,ki->k", gss, gmr), np.einsum("ki,ki->k", gss, gms)], -1)], -2)
        a = np.linalg.inv(A)
        if kn == 0:
            gscnt0, gscnt1 = geometry.contravariant(gsr, gss)
            gmcnt0, gmcnt1 = geometry.contravariant(gmr, gms)
        else:
            gmcnt0 = gsr * a[:, 0, 0, None] + gss * a[:, 0, 1, None]
            gmcnt1 = gsr * a[:, 1, 0, None] + gss * a[:, 1, 1, None]
            gscnt0 = gmr * a[:, 0, 0, None] + gms * a[:, 1, 0, None]
            gscnt1 = gmr * a[:, 0, 1, None] + gms * a[:, 1, 1, None]
        I3 = np.eye(3)
        N1 = nu[:, :, None] * nu[:, None, :]
        Nb1 = I3 - kn * (gsr[:, :, None] * gscnt0[:, None, :] + gss[:, :, None] * gscnt1[:, None, :])
        Ttb = nu[:, :, None] * np.einsum("kij,kj->ki", Nb1, nu)[:, None, :]     # Nt1 = ν ⊗ (N̄ ν)
        Gsr, Gss = ss.Hr[q], ss.Hs[q]                                           # (k, ns)
        sk0, sk1 = _skew(gsr), _skew(gss)
        Ac = (sk1[:, None] * Gsr[:, :, None, None] - sk0[:, None] * Gss[:, :, None, None]) / detJ[:, None, None, None]
        mc = gscnt0[:, None, :] * Gsr[:, :, None] + gscnt1[:, None, :] * Gss[:, :, None]   # (k, ns, 3)
        Mc = nu[:, None, :, None] * mc[:, :, None, :]
        As = Ac + kn * np.einsum("kaij,kjl->kail", Mc, N1)
        if kn == 0:
            nvec = geometry._unit(np.cross(gmcnt0, gmcnt1))
        else:
            nvec = -nu
        mb = gmcnt0[:, None, :] * Gmr[:, :, None] + gmcnt1[:, None, :] * Gms[:, :, None]   # (k, nm, 3)
        Pb = nvec[:, None, :, None] * mb[:, :, None, :]
        Gbc = (a[:, 0, 0, None, None] * Gmr[:, :, None] * Gsr[:, None, :]
               + a[:, 0, 1, None, None] * Gmr[:, :, None] * Gss[:, None, :]
               + a[:, 1, 0, None, None] * Gms[:, :, None] * Gsr[:, None, :]
               + a[:, 1, 1, None, None] * Gms[:, :, None] * Gss[:, None, :]) * (-g * kn)[:, None, None]
        ke = np.zeros((k, ntot, 3, ntot, 3))
        # a. N×N: + |J|w N_k N_l ε T̃
        ke += np.einsum("k,ka,kb,kij->kaibj", wJ * eps, N, N, Ttb)
        # b. N_a, N_b (columns of the primary nodes): + t_n |J|w N_k A_l
        ke[:, :, :, :ns, :] += np.einsum("k,ka,kbij->kaibj", wJ * tn, N, As)
        # c. rows of the secondary nodes: − t_n |J|w N_l P_b
        ke[:, ns:, :, :, :] -= np.einsum("k,kb,kaij->kaibj", wJ * tn, N, Pb)
        # d. G_bc: − t_n |J|w G_bc N1 (rows secondary, columns primary)
        ke[:, ns:, :, :ns, :] -= np.einsum("k,kab,kij->kaibj", wJ * tn, Gbc, N1)
        return ke

    # ------------------------------------------------------------------ augmented Lagrangian
    def augment(self, naug: int, x: np.ndarray) -> tuple[bool, str]:
        """FEBio's Augment: (converged, the log lines). Without AUGLAG: (True, "")."""
        if not self.augmented:
            return True, ""
        if self.atol <= 0 and self.gtol <= 0:
            return True, "Augmentation skipped since tolerance is zero.\n"
        normL0 = sum(float((st.Lmd ** 2).sum()) for st in self._surface_states())
        normL1, maxgap = 0.0, 0.0
        for ss, st in self._surface_states_with_surface():
            eps = self.epsn * np.repeat(ss.auto_eps[:, None], ss.ngp, axis=1)
            Ln = st.Lmd + eps * st.gap
            st.Lmd = Ln if self.tension else np.maximum(Ln, 0.0)
            normL1 += float((st.Lmd ** 2).sum())
            pressed = np.ones_like(Ln, dtype=bool) if self.tension else Ln > 0
            if pressed.any():
                maxgap = max(maxgap, float(np.abs(st.gap[pressed]).max()))
        conv, lines = self.augmentation_test(naug, normL0, normL1, maxgap)
        for (ss, ms), st in zip(self.passes, self.state, strict=True):   # ProjectSurface, not Update
            self._project(ss, ms, st, x)
        return conv, lines

    def _surface_states(self):
        return [st for _, st in self._surface_states_with_surface()]

    def _surface_states_with_surface(self):
        """(surface, its points' state) of the primary surface and, with two passes, the secondary: FEBio's
        Augment loops over both surfaces' points (the secondary's points carry data only in two-pass mode)."""
        return [(ss, st) for (ss, _), st in zip(self.passes, self.state, strict=True)]

    # ------------------------------------------------------------------ output
    def point_pressure(self, which: int = 0) -> np.ndarray:
        """(nf, ngp) FEBio's m_Ln at the points of pass ``which``'s primary surface as of the last update
        (an augmentation changes λ_d but not m_Ln until the next update, as in FEBio)."""
        return self.state[which].Ln

    def point_traction(self, which: int = 0) -> np.ndarray:
        """(nf, ngp, 3) FEBio's m_tr as of the last update."""
        return self.state[which].tr

    def _point_pressure(self, which: int = 0) -> np.ndarray:
        """(nf, ngp) contact pressure at the points of pass ``which``'s primary surface, FEBio's m_Ln
        (UpdateContactPressures): ⟨λ_d + εg⟩, plus in two-pass mode the other pass's pressure interpolated
        at the point's projection (the other surface's point values projected to its facet's nodes)."""
        ss, ms = self.passes[which]
        st = self.state[which]
        p = self.pressure(st, ss)
        if not self.two_pass:
            return p
        other = self.pressure(self.state[1 - which], ms)          # (nm, ngp_m) on the secondary facets
        on = st.pme >= 0
        if on.any():
            nodal = np.einsum("aq,fq->fa", np.linalg.inv(ms.H), other)     # project_to_nodes per facet
            H, _, _ = geometry.shape(ms.ftype, st.rs[on][:, 0], st.rs[on][:, 1])
            add = np.einsum("ka,ka->k", H, nodal[st.pme[on]])
            p = p.copy()
            p[on] += add if self.tension else np.maximum(add, 0.0)
        return p

    def _point_traction(self, which: int = 0) -> np.ndarray:
        """(nf, ngp, 3) FEBio's m_tr: −p ν with this pass's own p (two-pass: minus the other side's
        interpolated traction)."""
        ss, ms = self.passes[which]
        st = self.state[which]
        tr = -self.pressure(st, ss)[..., None] * st.nu
        if not self.two_pass:
            return tr
        ost = self.state[1 - which]
        otr = -self.pressure(ost, ms)[..., None] * ost.nu
        on = st.pme >= 0
        if on.any():
            nodal = np.einsum("aq,fqi->fai", np.linalg.inv(ms.H), otr)
            H, _, _ = geometry.shape(ms.ftype, st.rs[on][:, 0], st.rs[on][:, 1])
            tr = tr.copy()
            tr[on] -= np.einsum("ka,kai->ki", H, nodal[st.pme[on]])
        return tr

    def point_gap(self, which: int = 0) -> np.ndarray:
        return np.where(self.state[which].pme >= 0, self.state[which].gap, 0.0)


def _skew(v: np.ndarray) -> np.ndarray:
    """FEBio's mat3d::skew: [v]× with [v]× b = v × b, (..., 3, 3)."""
    z = np.zeros(v.shape[:-1])
    x, y, w = v[..., 0], v[..., 1], v[..., 2]
    return np.stack([np.stack([z, -w, y], -1), np.stack([w, z, -x], -1), np.stack([-y, x, z], -1)], -2)
