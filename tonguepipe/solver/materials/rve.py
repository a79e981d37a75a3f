"""FEBio's ``reactive viscoelastic`` (FEReactiveViscoelasticMaterial) and ``uncoupled reactive viscoelastic``
(FEUncoupledReactiveViscoelasticMaterial): strong bonds (the ``elastic`` law) plus weak bonds (the ``bond`` law)
that break and reform in generations, with a ``relaxation`` function g (relaxation.py).

Per material point FEBio keeps a list of generations (time v, right stretch U_v, J_v, mass fraction f, weight
w_v = 1). At every stress update (FEBio's UpdateSpecializedMaterialPoints) at time t:
* a new generation is born when the last one is older than t, the reforming fraction is at least ``wmin``
  and the strain relative to the last generation exceeds max(``emin``, 10 eps): trigger 0 |E| of F U_last⁻¹,
  1 |dev h| (left Hencky), 2 |ln det|; it records U_v = √(FᵀF), J_v = J and f = 1 − Σ_(earlier) breaking fractions;
  during the step it follows the current F;
* breaking fraction of generation i: kinetics 1 f_i g(t − v_i), kinetics 2 g(t − v_i) − g(t − v_(i−1)) (i > 0);
* weak-bond stress Σ_i w_i σ_bond(F_i)/J_(v,i−1) with F_0 = F and F_i = F U_(v,i−1)⁻¹ (the bond stress of the
  generation's relative deformation); with no generation the bond stress at F; 0 at t = 0 (FEBio returns a
  zero weak-bond stress then). Tangents the same sums of the bond tangents. σ = σ_strong + (1 − D) σ_weak, D the
damage of an ``elastic damage`` strong bond (FEBio's Damage(mp)), else 0.
The state is the generation list at the end of the last converged step; an evaluation adds the current step's
generation to it (our laws are functions of the committed state and F; FEBio creates it at the first update
of the step that crosses the trigger and then updates it, which is the same state). With wmin > 0 a
generation is born only while the reforming fraction is at least wmin, and FEBio's culling merges the oldest
generation into the next (``_cull``). Elastic fibre laws as the strong and weak bonds: FEBio 4.11 sets a
pre-stretch U_(v,i−1) on the bond's fibre material point, which only the fibre distributions read (an elastic
fibre keeps a0 = Q fiber), so the generations' bond stresses are those above; and with fibres as both bonds
FEBio makes no generation update (neither a new one nor the current one) at a point whose base fibre stress is
zero (a fibre in compression). Fibre distributions as bonds, damage/plastic strong bonds with generations and
history bonds are not implemented: input errors.
"""

from __future__ import annotations

import numpy as np

from .base import FibreLaw, HistoryLaw
from .damage import ElasticDamage
from .relaxation import Relaxation, distortion

_EPS = np.finfo(float).eps


def right_stretch(F: np.ndarray) -> np.ndarray:
    """U = √(FᵀF) (N, 3, 3)."""
    C = np.swapaxes(F, -1, -2) @ F
    l2, v = np.linalg.eigh(C)
    return np.einsum("nik,nk,njk->nij", v, np.sqrt(l2), v)


class ReactiveViscoelastic(HistoryLaw):
    lagging_update = False     # set by a solid mixture holding the law (see _update_points)

    def __init__(self, node, build):
        super().__init__(node, build)
        self.bond = build.law(node.props["bond"][0])
        self.relax = Relaxation(node.props["relaxation"][0])
        self.wmin = self.param("wmin", 0.0)
        self.kinetics = int(self.param("kinetics", 1))
        self.trigger = int(self.param("trigger", 0))
        self.emin = self.param("emin", 0.0)
        if "recruitment" in node.props:
            raise ValueError("reactive viscoelastic recruitment is not supported")
        if any(c.has_state for c in self.bond.walk()):
            raise ValueError(f"reactive viscoelastic with a history bond material ({self.bond.name}) is not "
                             f"supported")
        for law in (self.base, self.bond):
            if "fiber" in law.name and not isinstance(law, FibreLaw):
                raise ValueError("reactive viscoelastic with a fibre distribution (its pre-stretch) is not "
                                 "supported")
        # FEBio skips the generation update where an elastic fibre base and bond have a fibre in compression
        self.fibre_pair = isinstance(self.base, FibreLaw) and isinstance(self.bond, FibreLaw)
        if self.uncoupled != self.base.uncoupled or self.uncoupled != self.bond.uncoupled:
            raise ValueError("the elastic and bond materials of a reactive viscoelastic material must be "
                             + ("uncoupled" if self.uncoupled else "coupled (not uncoupled)"))

    def children(self):
        return [self.base, self.bond]

    # -- state -----------------------------------------------------------------------------------
    def init_state(self, mp):
        N = mp.n
        mp.state[self] = {"n": np.zeros(N, dtype=np.int64), "v": np.zeros((N, 0)), "U": np.zeros((N, 0, 3, 3)),
                          "J": np.zeros((N, 0)), "f": np.zeros((N, 0)), "w": np.zeros((N, 0)),
                          "nmax": 0}

    def commit(self, mp):
        work = mp.state.get((self, "trial"))
        if self.lagging_update and work is not None and work[0] == mp.attempt:
            mp.state[self] = work[1]       # FEBio's last update of the step ran on the F before the last one
            mp.state[(self, "F_step")] = np.array(mp.F)   # and the point holds the converged F from then on
        else:
            mp.state[self] = self._trial(mp)
        mp.state.pop((self, "trial"), None)

    # -- generations -----------------------------------------------------------------------------
    def _breaking_all(self, st, t) -> np.ndarray:
        """Breaking bond mass fraction (N, G) of every generation (0 where there is none)."""
        n = st["n"]
        N, G = st["v"].shape
        if G == 0:
            return np.zeros((N, 0))
        valid = np.arange(G)[None, :] < n[:, None]
        U = np.where(valid[..., None, None], st["U"], np.eye(3)).reshape(-1, 3, 3)
        dtv = np.where(valid, t - st["v"], 0.0)
        g = self.relax(np.maximum(dtv, 0.0).ravel(), U).reshape(N, G)
        if self.kinetics == 1:
            w = np.where(dtv >= 0, st["f"] * g, 0.0)
        else:
            dtu = np.where(valid[:, 1:], t - st["v"][:, :-1], 0.0)
            gu = self.relax(np.maximum(dtu, 0.0).ravel(), U.reshape(N, G, 3, 3)[:, 1:].reshape(-1, 3, 3))
            w = g.copy()
            w[:, 1:] = g[:, 1:] - gu.reshape(N, G - 1)
        return np.where(valid, w, 0.0)

    def _reforming(self, st, t) -> np.ndarray:
        """1 − Σ_(i < n−1) breaking_i (FEBio's ReformingBondMassFraction), (N,)."""
        n = st["n"]
        w = self._breaking_all(st, t)
        older = np.arange(w.shape[1])[None, :] < (n - 1)[:, None]
        return 1.0 - np.where(older, w, 0.0).sum(axis=1)

    def _trial(self, mp):
        """The generation list at F this evaluation (FEBio's UpdateSpecializedMaterialPoints).

        Within a step attempt (``mp.attempt``, set by Mechanics.set_time) the list is kept from one
        evaluation to the next, as FEBio's material points are: a generation born in one iteration stays
        for the rest of the step (following F) even where a later iterate would not trigger it. Points
        without an attempt (tests) start from the committed list every time."""
        if mp.attempt is None:
            return self._advance(mp.state[self], mp)
        key = (self, "trial")
        work = mp.state.get(key)
        st = work[1] if work is not None and work[0] == mp.attempt else mp.state[self]
        st = self._advance(st, self._update_points(mp))
        mp.state[key] = (mp.attempt, st)
        return st

    def _update_points(self, mp):
        """The points the generation update sees. In a solid mixture FEBio calls the update with the mixture's
        component point before the mixture's Stress copies the current F into it, so the update sees the F
        of the previous evaluation: the attempt's last one, at an attempt's start the F the last step
        converged at (a retry restores the point), at the first step the identity."""
        if not self.lagging_update:
            return mp
        seen = mp.state.get((self, "F_seen"))
        if seen is not None and seen[0] == mp.attempt:
            F = seen[1]
        else:
            F = mp.state.get((self, "F_step"))
            F = np.broadcast_to(np.eye(3), mp.F.shape) if F is None else F
        mp.state[(self, "F_seen")] = (mp.attempt, np.array(mp.F))
        return mp.derive(F=F)

    def _advance(self, st, mp):
        """One update at F: the generation born at this time follows F (U, J, f); where the last generation
        is older, a new one is born when triggered."""
        t = mp.t
        n = st["n"]
        N = mp.n
        rows = np.arange(N)
        update = np.ones(N, dtype=bool)
        if self.fibre_pair:      # FEBio: no update where the base fibre's (deviatoric) stress is zero
            sb, _ = self.base.stress_tangent(mp, False)
            update = np.einsum("nij,nij->n", sb, sb) != 0.0
        G = st["v"].shape[1]
        has = n > 0
        last = np.maximum(n - 1, 0)
        if G:
            vlast = st["v"][rows, np.minimum(last, G - 1)]
            Ulast = np.where(has[:, None, None], st["U"][rows, np.minimum(last, G - 1)], np.eye(3))
            older = ~has | (vlast < t)
            now = has & (vlast == t) & update
        else:
            Ulast = np.broadcast_to(np.eye(3), (N, 3, 3))
            older = np.ones(N, dtype=bool)
            now = np.zeros(N, dtype=bool)
        if now.any():
            st = {k: (v.copy() if isinstance(v, np.ndarray) else v) for k, v in st.items()}
            r, s_ = rows[now], last[now]
            st["U"][r, s_] = right_stretch(mp.F[now])
            st["J"][r, s_] = mp.J[now]
            st["f"][r, s_] = self._reforming(st, t)[now]
        Fu = mp.F @ np.linalg.inv(Ulast)
        if self.trigger == 0:
            E = 0.5 * (np.swapaxes(Fu, -1, -2) @ Fu - np.eye(3))
            d = np.sqrt(np.einsum("nij,nij->n", E, E))
        elif self.trigger == 1:
            d = distortion(Fu)
        else:
            d = np.abs(np.log(np.linalg.det(Fu)))
        eps = max(self.emin, 10 * _EPS)
        new = older & ~(self._reforming(st, t) < self.wmin) & (d > eps) & update
        if not new.any():
            return st
        width = max(G, int(n.max()) + 1)
        out = {k: _pad(v, width) for k, v in st.items() if k not in ("n", "nmax")}
        slot = n
        r = rows[new]
        s = slot[new]
        out["v"][r, s] = t
        out["U"][r, s] = right_stretch(mp.F[new])
        out["J"][r, s] = mp.J[new]
        out["w"][r, s] = 1.0
        out["n"] = np.where(new, n + 1, n)
        out["f"][r, s] = self._reforming(out, t)[new]
        out["nmax"] = st["nmax"]
        if self.wmin > 0:
            self._cull(out, new, t)
        return out

    def _cull(self, st, new, t) -> None:
        """FEBio's CullGenerations at each point that just made a generation (in point order): with three
        or more generations and no fewer than the most any point has had (FEBio's material-wide m_nmax),
        the oldest merges into the next when its weight w0 = breaking₀ w_v0 is below wmin (weighted means
        of v, U, f and w_v; J = det U)."""
        n = st["n"]
        running = np.maximum.accumulate(np.where(new, n, 0))
        nmax = np.maximum(st["nmax"], running)
        st["nmax"] = int(nmax[-1]) if len(nmax) else st["nmax"]
        cand = np.flatnonzero(new & (n >= 3) & (n >= nmax))
        if not len(cand):
            return
        w = self._breaking_all({k: (v[cand] if k != "nmax" else v) for k, v in st.items()}, t)
        w0 = w[:, 0] * st["w"][cand, 0]
        cull = w0 < self.wmin
        if not cull.any():
            return
        r, w0 = cand[cull], w0[cull]
        w1 = w[cull, 1] * st["w"][r, 1]
        tot = w0 + w1
        st["v"][r, 1] = (w0 * st["v"][r, 0] + w1 * st["v"][r, 1]) / tot
        U = (st["U"][r, 0] * w0[:, None, None] + st["U"][r, 1] * w1[:, None, None]) / tot[:, None, None]
        st["U"][r, 1] = U
        st["J"][r, 1] = np.linalg.det(U)
        st["f"][r, 1] = (w0 * st["f"][r, 0] + w1 * st["f"][r, 1]) / tot
        st["w"][r, 1] = (w0 * st["w"][r, 0] + w1 * st["w"][r, 1]) / tot
        for k in ("v", "U", "J", "f", "w"):       # pop the front: shift the point's generations left
            a = st[k]
            a[r, :-1] = a[r, 1:].copy()
            a[r, -1] = 0.0
        st["n"] = n.copy()
        st["n"][r] -= 1

    # -- the law ---------------------------------------------------------------------------------
    def stress_tangent(self, mp, want_c=True):
        sb_s, sb_c = self.base.stress_tangent(mp, want_c)
        weak_s, weak_c = self._weak(mp, want_c)
        if isinstance(self.base, ElasticDamage):   # FEBio: the weak bonds carry (1 − D) of a damage base
            keep = 1.0 - self.base.damage(mp)
            weak_s = weak_s * keep[:, None, None]
            weak_c = None if weak_c is None else weak_c * keep[:, None, None, None, None]
        s = sb_s + weak_s
        c = None if not want_c else sb_c + weak_c
        return s, c

    def _weak(self, mp, want_c):
        zero_s = np.zeros((mp.n, 3, 3))
        zero_c = np.zeros((mp.n, 3, 3, 3, 3)) if want_c else None
        if (mp.dt if self.uncoupled else mp.t) == 0:
            return zero_s, zero_c
        st = self._trial(mp)
        n = st["n"]
        s, c = zero_s, zero_c
        none = n == 0
        if none.any():
            bs, bc = self.bond.stress_tangent(mp, want_c)
            s = s + np.where(none[:, None, None], bs, 0.0)
            if want_c:
                c = c + np.where(none[:, None, None, None, None], bc, 0.0)
        N, G = st["v"].shape
        if G == 0 or not (n > 0).any():
            return s, c
        valid = np.arange(G)[None, :] < n[:, None]
        w = self._breaking_all(st, mp.t) * np.where(valid, st["w"], 0.0)
        # relative deformation of each generation: F for the first, F U_(v,i−1)⁻¹ (and J/J_(v,i−1)) after it
        Uprev = np.concatenate([np.broadcast_to(np.eye(3), (N, 1, 3, 3)), st["U"][:, :-1]], axis=1)
        Jprev = np.concatenate([np.ones((N, 1)), st["J"][:, :-1]], axis=1)
        Uprev = np.where(valid[..., None, None], Uprev, np.eye(3))
        Jprev = np.where(valid, Jprev, 1.0)
        rows, gens = np.nonzero(valid)
        Frel = mp.F[rows] @ np.linalg.inv(Uprev[rows, gens])
        sub = mp.take(rows, F=Frel, J=mp.J[rows] / Jprev[rows, gens])
        bs, bc = self.bond.stress_tangent(sub, want_c)
        scale = w[rows, gens] / Jprev[rows, gens]
        acc = np.zeros((N, 3, 3))
        np.add.at(acc, rows, bs * scale[:, None, None])     # generation by generation, as FEBio sums
        s = s + acc
        if want_c:
            accc = np.zeros((N, 3, 3, 3, 3))
            np.add.at(accc, rows, bc * scale[:, None, None, None, None])
            c = c + accc
        return s, c


class UncoupledReactiveViscoelastic(ReactiveViscoelastic):
    uncoupled = True


def _pad(a: np.ndarray, width: int) -> np.ndarray:
    if a.ndim == 1 or a.shape[1] >= width:
        return a.copy()
    pad = [(0, 0), (0, width - a.shape[1])] + [(0, 0)] * (a.ndim - 2)
    return np.pad(a, pad)

