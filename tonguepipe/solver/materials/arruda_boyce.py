"""FEBio's ``Arruda-Boyce`` (FEArrudaBoyce, uncoupled): the five-term series in f = Ĩ1/N,
W̃ = μ Σ_i a_i (Ĩ1^i − 3^i)/N^(i−1), a = (1/2, 1/10, 11/350, 19/1750, 519/134750);
W1 = μ (a1 + (2a2 + (3a3 + (4a4 + 5a5 f) f) f) f), W11 = 2μ (a2 + (3a3 + (6a4 + 10a5 f) f) f)/N."""

from __future__ import annotations

from . import invariants
from .base import Law

A = (0.5, 0.1, 11.0 / 350.0, 19.0 / 1750.0, 519.0 / 134750.0)


class ArrudaBoyce(Law):
    uncoupled = True

    def stress_tangent(self, mp, want_c=True):
        mu, N = self.value("mu", mp), self.value("N", mp, 1.0)
        B, B2, I1, I2 = invariants.dev_cauchy_green(mp.F, mp.J)
        a = A
        f = I1 / N
        W1 = mu * (a[0] + (2 * a[1] + (3 * a[2] + (4 * a[3] + 5 * a[4] * f) * f) * f) * f)
        W11 = 2.0 * mu * (a[1] + (3 * a[2] + (6 * a[3] + 10 * a[4] * f) * f) * f) / N
        return invariants.response(B, B2, I1, I2, mp.J, W1, 0.0, W11, want_c)

    def energy(self, mp):
        mu, N = self.value("mu", mp), self.value("N", mp, 1.0)
        _, _, I1, _ = invariants.dev_cauchy_green(mp.F, mp.J)
        sed = A[0] * (I1 - 3.0)
        I1i, ti, Ni = I1, 3.0, 1.0
        for i in range(1, 5):
            Ni *= N
            ti *= 3.0
            I1i = I1i * I1
            sed = sed + A[i] * (I1i - ti) / Ni
        return mu * sed
