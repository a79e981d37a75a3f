"""FEBio's ``tied-elastic`` contact (FEBioMech/FETiedElasticInterface.cpp, FEBio 4.11).

At activation every primary integration point r0 is projected along its normal onto the secondary
surface (FENormalProjection::Project2: the hit with the smallest |λ| < ``search_radius``) and remembers
the facet, its (r, s) and the initial gap vector G = q0 − r0. Afterwards (ProjectSurface) the point's gap
vector is dg = (q − r) − G with q the same material point of the secondary facet, and

* traction t = λ + ε dg (λ the vector multiplier, ε = ``penalty`` × the facet's auto penalty), assembled
  as +N_a t |J| w on the primary nodes and −N_b(ρ) t |J| w on the secondary's;
* stiffness: ε |J| w (N_s ⊗ N_s, −N_s ⊗ N_m, −N_m ⊗ N_s, N_m ⊗ N_m) I, plus the area term
  A_l = t ⊗ (ν × (g_s ∂_r N_l − g_r ∂_s N_l)) times w (FEBio leaves |J| out of it), non-symmetric or, with
  the contact's ``symmetric_stiffness``, FEBio's symmetrised form;
* augmentation (AUGLAG): λ ← λ + ε dg; converged when |(‖λ‖² − ‖λ_old‖²)/‖λ‖²| ≤ ``tolerance`` and the
  largest |dg| ≤ ``gaptol``, within ``minaug``..``maxaug``; no re-projection (the next update does it).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from . import geometry
from .sliding_elastic import Interface, Surface, paired_points


class _TiedState:
    def __init__(self, nf: int, ngp: int):
        self.pme = np.full((nf, ngp), -1, dtype=np.int64)
        self.rs = np.zeros((nf, ngp, 2))
        self.G = np.zeros((nf, ngp, 3))       # the initial gap vector
        self.dg = np.zeros((nf, ngp, 3))
        self.nu = np.zeros((nf, ngp, 3))
        self.gr = np.zeros((nf, ngp, 3))
        self.gs = np.zeros((nf, ngp, 3))
        self.Lmd = np.zeros((nf, ngp, 3))
        self.Ln = np.zeros((nf, ngp))         # output: |t|·(−ν·t̂) is not defined for tied contact: m_Ln = 0
        self.tr = np.zeros((nf, ngp, 3))


class TiedElastic(Interface):
    kind = "tied-elastic"

    def __init__(self, name: str, primary: Surface, secondary: Surface, params: dict):
        super().__init__(name, primary, secondary, params, gaptol=-1.0)
        self.symmetric = bool(params.get("symmetric_stiffness", True))      # FEBio's default here
        self.state = [_TiedState(len(s.conn), s.ngp) for s, _ in self.passes]
        self._initialised = False

    # ------------------------------------------------------------------ projection
    def update(self, x: np.ndarray) -> None:
        if not self._initialised:       # FEBio's Activate: the initial projection, at the reference state
            for (ss, ms), st in zip(self.passes, self.state, strict=True):
                self._initial(ss, ms, st, x)
            self._initialised = True
        for (ss, ms), st in zip(self.passes, self.state, strict=True):
            r, gr, gs = ss.points(x)
            st.gr, st.gs = gr, gs
            st.nu = geometry._unit(np.cross(gr, gs))
            on = st.pme >= 0
            st.dg = np.zeros_like(st.dg)
            if on.any():
                H, _, _ = geometry.shape(ms.ftype, st.rs[on][:, 0], st.rs[on][:, 1])
                q = np.einsum("ka,kai->ki", H, x[ms.conn][st.pme[on]])
                st.dg[on] = (q - r[on]) - st.G[on]
            st.tr = np.where(on[..., None], st.Lmd + self._eps(ss)[..., None] * st.dg, 0.0)

    def _initial(self, ss: Surface, ms: Surface, st: _TiedState, x: np.ndarray) -> None:
        r, gr, gs = ss.points(x)
        nu = geometry._unit(np.cross(gr, gs))
        rf, nf = r.reshape(-1, 3), nu.reshape(-1, 3)
        y = x[ms.conn]
        cent = y.mean(axis=1)
        size = float(np.linalg.norm(y - cent[:, None], axis=2).max())
        lists = cKDTree(cent).query_ball_point(rf, size + self.srad + 1e-12)
        pi = np.repeat(np.arange(len(rf)), [len(v) for v in lists])
        fj = np.fromiter((j for v in lists for j in sorted(v)), dtype=np.int64, count=len(pi))
        best = np.full(len(rf), -1, dtype=np.int64)
        rs_best = np.zeros((len(rf), 2))
        if len(pi):
            hit, rs, lam = geometry.intersect(ms.ftype, y[fj], rf[pi], nf[pi], self.stol)
            ok = hit & (np.abs(lam) < self.srad)            # Project2: |λ| < radius, the smallest |λ|
            pi, fj, rs, lam = pi[ok], fj[ok], rs[ok], lam[ok]
            order = np.lexsort((fj, np.abs(lam), pi))
            pi, fj, rs = pi[order], fj[order], rs[order]
            first = np.ones(len(pi), dtype=bool)
            first[1:] = pi[1:] != pi[:-1]
            best[pi[first]] = fj[first]
            rs_best[pi[first]] = rs[first]
        st.pme = best.reshape(st.pme.shape)
        st.rs = rs_best.reshape(st.rs.shape)
        on = st.pme >= 0
        if on.any():
            H, _, _ = geometry.shape(ms.ftype, st.rs[on][:, 0], st.rs[on][:, 1])
            st.G[on] = np.einsum("ka,kai->ki", H, y[st.pme[on]]) - r[on]

    def _eps(self, ss: Surface) -> np.ndarray:
        return self.epsn * np.repeat(ss.auto_eps[:, None], ss.ngp, axis=1)

    # ------------------------------------------------------------------ forces and stiffness
    def assemble(self, x: np.ndarray, want_K: bool):
        out = []
        for (ss, ms), st in zip(self.passes, self.state, strict=True):
            got = paired_points(st)
            if got is None:
                continue
            f, q, me, rs = got
            Hs = ss.H[q]
            Hm, _, _ = geometry.shape(ms.ftype, rs[:, 0], rs[:, 1])
            gr, gs = st.gr[f, q], st.gs[f, q]
            detJ = np.linalg.norm(np.cross(gr, gs), axis=1)
            w = ss.w[q]
            eps = self.epsn * ss.auto_eps[f]
            t = st.Lmd[f, q] + eps[:, None] * st.dg[f, q]
            N = np.concatenate([Hs, -Hm], axis=1)
            fe = N[:, :, None] * t[:, None, :] * (w * detJ)[:, None, None]
            nodes = np.concatenate([ss.conn[f], ms.conn[me]], axis=1)
            ke = None
            if want_K:
                ns = Hs.shape[1]
                ke = np.einsum("k,ka,kb,ij->kaibj", eps * detJ * w, N, N, np.eye(3))
                nu = st.nu[f, q]
                Gr, Gs = ss.Hr[q], ss.Hs[q]
                v = gs[:, None, :] * Gr[:, :, None] - gr[:, None, :] * Gs[:, :, None]    # (k, ns, 3)
                a = np.cross(nu[:, None, :], v)
                As = t[:, None, :, None] * a[:, :, None, :]                               # t ⊗ a_l
                Nm = Hm
                if not self.symmetric:
                    ke[:, :ns, :, :ns, :] += np.einsum("k,ka,kbij->kaibj", w, Hs, As)
                    ke[:, ns:, :, :ns, :] -= np.einsum("k,ka,kbij->kaibj", w, Nm, As)
                else:
                    AsT = np.swapaxes(As, -1, -2)
                    ke[:, :ns, :, :ns, :] += 0.5 * (np.einsum("k,ka,kbij->kaibj", w, Hs, As)
                                                    + np.einsum("k,kb,kaij->kaibj", w, Hs, AsT))
                    ke[:, ns:, :, :ns, :] -= 0.5 * np.einsum("k,ka,kbij->kaibj", w, Nm, As)
                    ke[:, :ns, :, ns:, :] -= 0.5 * np.einsum("k,kb,kaij->kaibj", w, Nm, AsT)
            out.append((nodes, fe, ke))
        return out

    # ------------------------------------------------------------------ augmented Lagrangian
    def augment(self, naug: int, x: np.ndarray) -> tuple[bool, str]:
        if not self.augmented:
            return True, ""
        normL0 = sum(float((st.Lmd ** 2).sum()) for st in self.state)
        normL1, maxgap = 0.0, 0.0
        for (ss, _), st in zip(self.passes, self.state, strict=True):
            st.Lmd = st.Lmd + self._eps(ss)[..., None] * st.dg
            normL1 += float((st.Lmd ** 2).sum())
            if st.dg.size:
                maxgap = max(maxgap, float(np.linalg.norm(st.dg, axis=-1).max()))
        return self.augmentation_test(naug, normL0, normL1, maxgap)   # (no fluid: FEBio's pressure norm is 0)

    # ------------------------------------------------------------------ output
    def point_pressure(self, which: int = 0) -> np.ndarray:
        return self.state[which].Ln

    def point_traction(self, which: int = 0) -> np.ndarray:
        return self.state[which].tr

    def point_gap(self, which: int = 0) -> np.ndarray:
        return np.linalg.norm(self.state[which].dg, axis=-1)
