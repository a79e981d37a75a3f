"""FEBio's ``Carreau-Yasuda viscous solid`` (FECarreauYasudaViscousSolid, coupled): σ = 2 μ(γ̇) D with the rate
of deformation D of ``viscous.rate_of_deformation``, γ̇ = √(2 tr D²) and μ = μ∞ + (μ0 − μ∞)(1 + (λγ̇)^a)^((n−1)/a);
FEBio's tangent (static: α_f = 1) [2 μ′ D⊗D + 2μ 𝕀] γ/(β Δt), μ′ = 2(μ0 − μ∞)(n − 1) λ^a γ̇^(a−2)
(1 + (λγ̇)^a)^((n−a−1)/a); zero at Δt = 0. No strain energy (FEBio's is 0).
"""

from __future__ import annotations

import numpy as np

from .base import Law
from .tensors import I4, dyad, scal, scal4, trace
from .viscous import rate_of_deformation


class CarreauYasudaViscousSolid(Law):
    consistent_tangent = False

    def _mu(self, mp, D):
        mu0, mui, lam, n, a = (self.value(k, mp) for k in ("mu0", "mui", "lambda", "n", "a"))
        gdot = np.sqrt(2 * trace(D @ D))
        lamga = (lam * gdot) ** a
        mu = mui + (mu0 - mui) * (1 + lamga) ** ((n - 1) / a)
        with np.errstate(divide="ignore"):
            dmu = 2 * (mu0 - mui) * (n - 1) * lam ** a * gdot ** (a - 2) * (1 + lamga) ** ((n - a - 1) / a)
        return mu, dmu

    def stress_tangent(self, mp, want_c=True):
        if mp.dt <= 0:
            s = np.zeros((mp.n, 3, 3))
            return s, (np.zeros((mp.n, 3, 3, 3, 3)) if want_c else None)
        D = rate_of_deformation(mp)
        mu, dmu = self._mu(mp, D)
        s = D * scal(2 * mu)
        if not want_c:
            return s, None
        tmp = mp.newmark_gamma / (mp.newmark_beta * mp.dt)
        return s, (dyad(D, D) * scal4(2 * dmu) + I4 * scal4(2 * mu)) * tmp
