"""FEBio's ``Holmes-Mow`` (FEHolmesMow, coupled) and ``uncoupled Holmes-Mow`` (FEHolmesMowUC).

Holmes-Mow: λ, μ from E, v; Ha = λ + 2μ; with I1, I2, I3 of B,
e^Q = exp(β((2μ − λ)(I1 − 3) + λ(I2 − 3))/Ha) / I3^β, W = Ha/(4β) (e^Q − 1);
σ = e^Q/(2J) [(2μ + λ(I1 − 1)) B − λ B² − Ha I];
𝕔 = (4β J/(Ha e^Q)) σ⊗σ + (e^Q/J) [λ (B⊗B − B⊙B) + Ha 𝕀].
Uncoupled Holmes-Mow: W̃ = μ/(2β) (exp(β(Ĩ1 − 3)) − 1); σ̃ = dev(μ e^Q B̃ / J) and
𝕔̃ = FEBio's deviatoric projection of 2βμ e^Q/J B̃⊗B̃ with the fictitious stress μ e^Q B̃/J.
"""

from __future__ import annotations

import numpy as np

from . import invariants
from .base import Law
from .tensors import I3, I4, dev, deviatoric_tangent, dyad, odot, scal, scal4, trace


class HolmesMow(Law):
    def _lame(self, mp):
        E, v = self.value("E", mp), self.value("v", mp)
        lam = v * E / ((1 + v) * (1 - 2 * v))
        mu = 0.5 * E / (1 + v)
        return lam, mu, lam + 2 * mu, self.value("beta", mp)

    def _eq(self, mp):
        lam, mu, Ha, b = self._lame(mp)
        B = mp.F @ np.swapaxes(mp.F, -1, -2)
        B2 = B @ B
        I1 = trace(B)
        I2 = 0.5 * (I1 * I1 - trace(B2))
        I3_ = np.linalg.det(B)
        eQ = np.exp(b * ((2 * mu - lam) * (I1 - 3) + lam * (I2 - 3)) / Ha) / I3_ ** b
        return B, B2, I1, eQ

    def stress_tangent(self, mp, want_c=True):
        lam, mu, Ha, b = self._lame(mp)
        B, B2, I1, eQ = self._eq(mp)
        J = mp.J
        s = scal(0.5 / J * eQ) * (scal(2 * mu + lam * (I1 - 1)) * B - lam * B2 - Ha * I3)
        if not want_c:
            return s, None
        c = scal4(4.0 * b / Ha * J / eQ) * dyad(s, s) + scal4(eQ / J) * (lam * (dyad(B, B) - odot(B, B)) + Ha * I4)
        return s, c

    def energy(self, mp):
        lam, mu, Ha, b = self._lame(mp)
        return Ha / (4 * b) * (self._eq(mp)[3] - 1.0)


class HolmesMowUncoupled(Law):
    uncoupled = True

    def stress_tangent(self, mp, want_c=True):
        mu, b = self.value("mu", mp), self.value("beta", mp)
        Bt, _, I1, _ = invariants.dev_cauchy_green(mp.F, mp.J)
        eQ = np.exp(b * (I1 - 3.0))
        st = Bt * scal(mu * eQ / mp.J)
        if not want_c:
            return dev(st), None
        ct = scal4(2 * b * mu * eQ / mp.J) * dyad(Bt, Bt)
        return dev(st), deviatoric_tangent(ct, st)

    def energy(self, mp):
        mu, b = self.value("mu", mp), self.value("beta", mp)
        _, _, I1, _ = invariants.dev_cauchy_green(mp.F, mp.J)
        return mu / (2 * b) * (np.exp(b * (I1 - 3.0)) - 1.0)
