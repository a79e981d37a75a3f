"""FEBio's ``viscoelastic`` (FEViscoElasticMaterial): quasi-linear viscoelasticity on the 2nd Piola-Kirchhoff
stress of an ``elastic`` base law with up to six exponential terms (g_i, t_i) and g0.

With S_e = J F⁻¹ σ_e F⁻ᵀ the base stress pulled back, and per term g = exp(−Δt/t_i), h = (1 − g)/(Δt/t_i):
H_i = H_i,p g + (S_e − S_e,p) h, S = g0 S_e + Σ g_i H_i, σ = (1/J) F S Fᵀ; the tangent is FEBio's
f 𝕔_e with f = g0 + Σ g_i h (not the exact linearisation in general: a stress-rate factor). The history
(H_i,p and S_e,p, zero at the start) is the state at the end of the last converged step; Δt = 0 gives σ = 0
(FEBio returns a zero stress then).
"""

from __future__ import annotations

import numpy as np

from .base import HistoryLaw

MAX_TERMS = 6


def pull_back(F, J, s):
    Fi = np.linalg.inv(F)
    return J[:, None, None] * Fi @ s @ np.swapaxes(Fi, -1, -2)


def push_forward(F, J, S):
    return F @ S @ np.swapaxes(F, -1, -2) / J[:, None, None]


class ViscoElastic(HistoryLaw):
    def __init__(self, node, build):
        super().__init__(node, build)
        self.g0 = self.param("g0", 1.0)
        self.g = [self.param(f"g{i + 1}", 0.0) for i in range(MAX_TERMS)]
        self.t = [self.param(f"t{i + 1}", 1.0) for i in range(MAX_TERMS)]

    def children(self):
        return [self.base]

    def init_state(self, mp):
        z = np.zeros((mp.n, 3, 3))
        mp.state[self] = {"Sep": z.copy(), "Hp": [z.copy() for _ in range(MAX_TERMS)]}

    def _history(self, mp, Se):
        st = mp.state[self]
        dt = mp.dt
        H = []
        for i in range(MAX_TERMS):
            g = np.exp(-dt / self.t[i])
            h = (1.0 - g) / (dt / self.t[i])
            H.append(st["Hp"][i] * g + (Se - st["Sep"]) * h)
        return H

    def stress_tangent(self, mp, want_c=True):
        dt = mp.dt
        se, ce = self.base.stress_tangent(mp, want_c)
        if dt == 0:
            return np.zeros_like(se), ce
        s = push_forward(mp.F, mp.J, self._series(mp, pull_back(mp.F, mp.J, se)))
        if not want_c:
            return s, None
        return s, ce * self._tangent_factor(dt)

    def _series(self, mp, Se):
        """S = g0 Se + Σ gi Hi: the Prony series on the elastic PK2 stress Se."""
        S = Se * self.g0
        for gi, Hi in zip(self.g, self._history(mp, Se), strict=True):
            S = S + Hi * gi
        return S

    def _tangent_factor(self, dt):
        """g0 + Σ gi (1 − exp(−dt/τi))/(dt/τi): the factor on the elastic tangent."""
        f = self.g0
        for i in range(MAX_TERMS):
            g = np.exp(-dt / self.t[i])
            f += self.g[i] * (1.0 - g) / (dt / self.t[i])
        return f

    def commit(self, mp):
        if mp.dt == 0:
            return
        se, _ = self.base.stress_tangent(mp, False)
        Se = pull_back(mp.F, mp.J, se)
        mp.state[self] = {"Sep": Se, "Hp": self._history(mp, Se)}


class ViscoElasticDamage(ViscoElastic):
    """``viscoelastic damage`` (FEViscoElasticDamage): the Prony series on the undamaged stress of an ``elastic
    damage`` law, the result and the scaled tangent multiplied by (1 − D) of that damage law."""

    def __init__(self, node, build):
        super().__init__(node, build)
        from .damage import ElasticDamage

        if not isinstance(self.base, ElasticDamage):
            raise ValueError("the elastic material of viscoelastic damage must be an elastic damage material")
        self.damaged = self.base

    def _elastic(self, mp, want_c):
        return self.damaged.base.stress_tangent(mp, want_c)

    def stress_tangent(self, mp, want_c=True):
        dt = mp.dt
        se, ce = self._elastic(mp, want_c)
        if dt == 0:
            return np.zeros_like(se), ce
        D = self.damaged.damage(mp)
        s = push_forward(mp.F, mp.J, self._series(mp, pull_back(mp.F, mp.J, se))) * (1 - D)[:, None, None]
        if not want_c:
            return s, None
        return s, ce * (self._tangent_factor(dt) * (1 - D))[:, None, None, None, None]

    def commit(self, mp):
        if mp.dt == 0:
            return
        se, _ = self._elastic(mp, False)
        Se = pull_back(mp.F, mp.J, se)
        mp.state[self] = {"Sep": Se, "Hp": self._history(mp, Se)}
