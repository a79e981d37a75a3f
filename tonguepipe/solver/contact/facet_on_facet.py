"""FEBio's ``sliding-facet-on-facet`` contact (FEBioMech/FEFacet2FacetSliding.cpp, FEBio 4.11), frictionless.

Per integration point x of the primary surface (FEBio's rule of its facet type, current configuration):
* **projection** (ProjectSurface, a segment update at every evaluation): the point keeps its secondary facet
  while its closest point on that facet (Newton from the last (r, s)) is inside it within ``search_tol``;
  otherwise FEBio's closest-point projection onto the secondary surface (closest_point.py, with its special
  cases and ``search_radius``); with a facet, ν = the secondary facet's unit normal at the projection q and
  the gap g = −ν·(x − q) (> 0: penetration); without, g = 0. A point keeps its facet at any gap; its
  multiplier λ is never reset;
* **traction** (LoadVector): t_n = ⟨λ + εg⟩ with ε = ``penalty`` × (the facet's auto penalty, or 1),
  f = t_n N |J₀| w with N = (H_a ν on the primary nodes, −H_b(q) ν on the secondary facet's) and |J₀| the
  primary facet's reference Jacobian, added to FEBio's residual;
* **stiffness** (StiffnessMatrix): ε H(λ + εg) N ⊗ N |J₀| w (H the Heaviside step with H(0) = 1; |g| <
  1e-20 counts as 0) plus ``knmult`` × t_n × FEBio's curvature terms (metric M and curvature K of the
  secondary facet at q, A = M + gK, the D_i and N̄_i vectors);
* **augmentation** (Augment, ``laugon`` AUGLAG): converged when |‖λ⁺‖ − ‖λ‖|/‖λ⁺‖ ≤ ``tolerance`` (λ⁺ =
  ⟨λ + εg⟩) and the RMS of the positive gaps ≤ ``gaptol``, within ``minaug``..``maxaug``; otherwise λ ← λ⁺;
  no re-projection;
* ``two_pass``: the same with the surfaces swapped; the pressure m_Ln adds the other side's, interpolated;
* ``auto_penalty``: FEContactInterface::AutoPenalty (``contact.auto_penalty``).

Refused by the reader: ``smooth_aug``, ``node_reloc``, ``seg_up`` ≠ 0, ``dxtol`` ≠ 0, ``knmult`` < 0 (FEBio's
"higher order terms after n reformations"). FEBio ignores friction here (with a warning); so does this.
"""

from __future__ import annotations

import numpy as np

from . import geometry
from .closest_point import ClosestPoint, facet_normal, inside, project_to_facet
from .sliding_elastic import Surface, augmentation_converged, paired_points, read_augmentation

# FEBio's FEQuad4::shape_deriv2: H_rr = H_ss = 0, H_rs = ¼ gr gs; a triangle's are 0
_QUAD_HRS = 0.25 * np.array([1.0, -1.0, 1.0, -1.0])


class _PointState:
    """FEFacetSlidingSurface::Data of one pass's primary points."""

    def __init__(self, nf: int, ngp: int):
        self.pme = np.full((nf, ngp), -1, dtype=np.int64)
        self.rs = np.zeros((nf, ngp, 2))
        self.nu = np.zeros((nf, ngp, 3))
        self.gap = np.zeros((nf, ngp))
        self.Lm = np.zeros((nf, ngp))
        self.Ln = np.zeros((nf, ngp))


class FacetOnFacet:
    """One sliding-facet-on-facet interface (see the module docstring)."""

    kind = "sliding-facet-on-facet"

    def __init__(self, name: str, primary: Surface, secondary: Surface, params: dict):
        p = params
        self.name = name
        self.primary, self.secondary = primary, secondary
        read_augmentation(self, p, 0.01)
        self.gtol = float(p.get("gaptol", 0.0))
        self.stol = float(p.get("search_tol", 0.01))
        self.srad = float(p.get("search_radius", 0.0))
        self.knmult = float(p.get("knmult", 1.0))
        self.two_pass = bool(p.get("two_pass", False))
        self.passes = [(primary, secondary)] + ([(secondary, primary)] if self.two_pass else [])
        self.state = [_PointState(len(s.conn), s.ngp) for s, _ in self.passes]
        self._cpp = [ClosestPoint(ms.ftype, ms.conn, self.stol, self.srad) for _, ms in self.passes]
        self._detJ0 = None

    def bind(self, model) -> None:
        """The reference positions: FEBio integrates the traction over the reference surface."""
        self._detJ0 = []
        for ss, _ in self.passes:
            _, gr, gs = ss.points(model.X)
            self._detJ0.append(np.linalg.norm(np.cross(gr, gs), axis=-1))

    def _eps(self, ss: Surface) -> np.ndarray:
        return self.epsn * np.repeat(ss.auto_eps[:, None], ss.ngp, axis=1)

    # ------------------------------------------------------------------ projection
    def update(self, x: np.ndarray) -> None:
        """FEBio's Update: project every pass's points, then UpdateContactPressures."""
        for (ss, ms), st, cpp in zip(self.passes, self.state, self._cpp, strict=True):
            self._project(ss, ms, st, cpp, x)
        for which, ((ss, ms), st) in enumerate(zip(self.passes, self.state, strict=True)):
            Ln = np.maximum(st.Lm + self._eps(ss) * st.gap, 0.0)
            if self.two_pass:
                ost = self.state[1 - which]
                other = np.maximum(ost.Lm + self._eps(ms) * ost.gap, 0.0)     # on the other surface's points
                on = st.pme >= 0
                if on.any():
                    nodal = np.einsum("aq,fq->fa", np.linalg.inv(ms.H), other)
                    H, _, _ = geometry.shape(ms.ftype, st.rs[on][:, 0], st.rs[on][:, 1])
                    Ln[on] += np.maximum(np.einsum("ka,ka->k", H, nodal[st.pme[on]]), 0.0)
            st.Ln = Ln

    def _project(self, ss: Surface, ms: Surface, st: _PointState, cpp: ClosestPoint, x: np.ndarray) -> None:
        r, _, _ = ss.points(x)
        shape = st.pme.shape
        pme = st.pme.ravel().copy()
        rs = st.rs.reshape(-1, 2).copy()
        xf = r.reshape(-1, 3)
        q = np.zeros_like(xf)
        keep = np.flatnonzero(pme >= 0)                  # does it still project onto the same facet
        if len(keep):
            rs_k, q_k = project_to_facet(ms.ftype, x[ms.conn[pme[keep]]], xf[keep], rs[keep])
            rs[keep], q[keep] = rs_k, q_k
            pme[keep[~inside(ms.ftype, rs_k, self.stol)]] = -1
        search = np.flatnonzero(pme < 0)
        if len(search):
            f, rs_s, q_s = cpp.project(x, xf[search])
            pme[search], rs[search], q[search] = f, rs_s, q_s
        on = pme >= 0
        nu = st.nu.reshape(-1, 3).copy()                 # a point without a facet keeps its last normal
        gap = np.zeros(len(pme))
        if on.any():
            nu[on] = facet_normal(ms.ftype, x[ms.conn[pme[on]]], rs[on])
            gap[on] = -np.einsum("ki,ki->k", nu[on], xf[on] - q[on])
        st.pme, st.rs = pme.reshape(shape), rs.reshape(shape + (2,))
        st.nu, st.gap = nu.reshape(shape + (3,)), gap.reshape(shape)

    # ------------------------------------------------------------------ forces and stiffness
    def assemble(self, x: np.ndarray, want_K: bool):
        """(nodes (k, ns + nm), fe (k, ns + nm, 3), ke (k, ns + nm, 3, ns + nm, 3) or None) per point with a
        secondary facet: FEBio's residual contribution and stiffness block."""
        out = []
        for which, ((ss, ms), st) in enumerate(zip(self.passes, self.state, strict=True)):
            got = paired_points(st)
            if got is None:
                continue
            f, j, me, rs = got
            Hm, Hmr, Hms = geometry.shape(ms.ftype, rs[:, 0], rs[:, 1])
            Hs = ss.H[j]
            nu = st.nu[f, j]
            g = st.gap[f, j]
            Lm = st.Lm[f, j]
            eps = self.epsn * ss.auto_eps[f]
            wJ = ss.w[j] * self._detJ0[which][f, j]
            tn = np.maximum(Lm + eps * g, 0.0)
            ns, nm = ss.conn.shape[1], ms.conn.shape[1]
            Nn = np.concatenate([Hs, -Hm], axis=1)                       # (k, ns + nm)
            N = (Nn[:, :, None] * nu[:, None, :]).reshape(len(f), -1)    # FEBio's N vector (k, ndof)
            fe = (N * (tn * wJ)[:, None]).reshape(len(f), ns + nm, 3)
            nodes = np.concatenate([ss.conn[f], ms.conn[me]], axis=1)
            ke = None
            if want_K:
                ke = self._stiffness(x, ms, me, Hs, Hm, Hmr, Hms, nu, g, Lm, eps, wJ, N)
                ke = ke.reshape(len(f), ns + nm, 3, ns + nm, 3)
            out.append((nodes, fe, ke))
        return out

    def _stiffness(self, x, ms, me, Hs, Hm, Hmr, Hms, nu, g, Lm, eps, wJ, N):
        """FEFacet2FacetSliding::StiffnessMatrix for k points: (k, ndof, ndof)."""
        k = len(g)
        g = np.where(np.abs(g) < 1e-20, 0.0, g)
        tn = np.maximum(Lm + eps * g, 0.0)
        dtn = eps * (Lm + eps * g >= 0)
        ke = (dtn * wJ)[:, None, None] * N[:, :, None] * N[:, None, :]
        if self.knmult <= 0:
            return ke
        rt = x[ms.conn[me]]                                             # (k, nm, 3)
        tau1 = np.einsum("ka,kai->ki", Hmr, rt)
        tau2 = np.einsum("ka,kai->ki", Hms, rt)
        ns = Hs.shape[1]
        T1 = np.concatenate([Hs[:, :, None] * tau1[:, None], -Hm[:, :, None] * tau1[:, None]], 1).reshape(k, -1)
        T2 = np.concatenate([Hs[:, :, None] * tau2[:, None], -Hm[:, :, None] * tau2[:, None]], 1).reshape(k, -1)
        zero = np.zeros((k, ns, 3))
        N1 = np.concatenate([zero, -Hmr[:, :, None] * nu[:, None]], 1).reshape(k, -1)
        N2 = np.concatenate([zero, -Hms[:, :, None] * nu[:, None]], 1).reshape(k, -1)
        M00 = np.einsum("ki,ki->k", tau1, tau1)
        M01 = np.einsum("ki,ki->k", tau1, tau2)
        M11 = np.einsum("ki,ki->k", tau2, tau2)
        detM = M00 * M11 - M01 * M01                                    # mat2d::inverse
        Mi00, Mi01, Mi11 = M11 / detM, -M01 / detM, M00 / detM
        if ms.ftype == "quad4":
            K01 = np.einsum("ki,kai,a->k", nu, rt, _QUAD_HRS)
        else:
            K01 = np.zeros(k)
        A00, A01, A11 = M00, M01 + g * K01, M11                        # K00 = K11 = 0 on linear facets
        detA = A00 * A11 - A01 * A01
        D1 = (1 / detA)[:, None] * (A11[:, None] * (T1 + g[:, None] * N1) - A01[:, None] * (T2 + g[:, None] * N2))
        D2 = (1 / detA)[:, None] * (A00[:, None] * (T2 + g[:, None] * N2) - A01[:, None] * (T1 + g[:, None] * N1))
        Nb1 = N1 - K01[:, None] * D2
        Nb2 = N2 - K01[:, None] * D1

        def outer(a, b):
            return a[:, :, None] * b[:, None, :]

        s = (Mi00[:, None, None] * outer(Nb1, Nb1) + Mi01[:, None, None] * (outer(Nb1, Nb2) + outer(Nb2, Nb1))
             + Mi11[:, None, None] * outer(Nb2, Nb2)) * g[:, None, None]
        s -= outer(D1, N1) + outer(D2, N2) + outer(N1, D1) + outer(N2, D2)
        s += K01[:, None, None] * (outer(D1, D2) + outer(D2, D1))
        return ke + s * (tn * self.knmult * wJ)[:, None, None]

    # ------------------------------------------------------------------ augmented Lagrangian
    def augment(self, naug: int, x: np.ndarray) -> tuple[bool, str]:
        """FEFacet2FacetSliding::Augment: (converged, the log lines). Without AUGLAG: (True, "")."""
        if not self.augmented:
            return True, ""
        normL0 = np.sqrt(sum(float((st.Lm ** 2).sum()) for st in self.state))
        normL1, normg1, n = 0.0, 0.0, 0
        new = []
        for (ss, _), st in zip(self.passes, self.state, strict=True):
            Lm = np.maximum(st.Lm + self._eps(ss) * st.gap, 0.0)
            new.append(Lm)
            normL1 += float((Lm ** 2).sum())
            pos = st.gap > 0
            normg1 += float((st.gap[pos] ** 2).sum())
            n += int(pos.sum())
        normL1 = np.sqrt(normL1)
        gnorm = np.sqrt(normg1 / max(n, 1))
        lnorm = abs(normL1 - normL0) / normL1 if normL1 != 0 else abs(normL1 - normL0)
        conv = augmentation_converged(self, naug, lnorm, gnorm)
        if not conv:
            for st, Lm in zip(self.state, new, strict=True):
                st.Lm = Lm
        lines = (f" sliding interface # {self.name}\n"
                 "                        CURRENT        REQUIRED\n"
                 f"    normal force : {lnorm:15e}" + (f"{self.atol:15e}\n" if self.atol > 0 else "       ***\n")
                 + f"    gap function : {gnorm:15e}" + (f"{self.gtol:15e}\n" if self.gtol > 0 else "       ***\n"))
        return conv, lines

    # ------------------------------------------------------------------ output
    def point_pressure(self, which: int = 0) -> np.ndarray:
        """(nf, ngp) FEBio's m_Ln as of the last update."""
        return self.state[which].Ln

    def point_gap(self, which: int = 0) -> np.ndarray:
        return self.state[which].gap

    def point_traction(self, which: int = 0) -> np.ndarray:
        """(nf, ngp, 3) −ν m_Ln (FEFacetSlidingSurface::GetContactTraction's terms)."""
        st = self.state[which]
        return -st.nu * st.Ln[..., None]
