"""FEBio's ``Newtonian viscous solid`` (FENewtonianViscousSolid, coupled) and ``Newtonian viscous solid
uncoupled`` (FENewtonianViscousSolidUC).

D = sym(L), L = (F − F_p) F⁻¹ / Δt with F_p the deformation gradient of the last converged step (FEBio's
FEElasticSolidDomain::UpdateElementStress). Coupled: σ = (κ − 2μ/3) tr D I + 2μ D and, as FEBio (static:
α_f = 1), 𝕔 = [(κ − 2μ/3) I⊗I + 2μ 𝕀] γ/(β Δt) with the solver's Newmark β, γ (defaults 0.25, 0.5).
Uncoupled: σ̃ = (2/J) dev[(κ − 2μ/3) tr D I + 2μ D], 𝕔̃ = [(κ − 2μ/3) 2 I⊗I + 2μ 2𝕀]/(2Δt) (FEBio's forms).
Zero tangent at Δt = 0.
"""

from __future__ import annotations

import numpy as np

from .base import Law
from .tensors import I3, I4, IxI, dev


def rate_of_deformation(mp) -> np.ndarray:
    L = (mp.F - mp.F_prev) @ np.linalg.inv(mp.F) / mp.dt
    return 0.5 * (L + np.swapaxes(L, -1, -2))


class NewtonianViscousSolid(Law):
    consistent_tangent = False

    def __init__(self, node, build):
        super().__init__(node, build)
        if self.param("secant_tangent", 0.0):
            raise ValueError("secant_tangent is not supported")

    def stress_tangent(self, mp, want_c=True):
        kappa, mu = self.value("kappa", mp), self.value("mu", mp)
        if mp.dt > 0:
            D = rate_of_deformation(mp)
            s = np.trace(D, axis1=1, axis2=2)[:, None, None] * (kappa - 2 * mu / 3) * I3 + D * (2 * mu)
        else:
            s = np.zeros((mp.n, 3, 3))
        if self.uncoupled:
            s = dev(s) * (2.0 / mp.J)[:, None, None]
        if not want_c:
            return s, None
        if mp.dt <= 0:
            return s, np.zeros(s.shape + (3, 3))
        C0 = IxI * (kappa - 2 * mu / 3) + I4 * (2 * mu)
        if self.uncoupled:
            C = (2 * IxI * (kappa - 2 * mu / 3) + 2 * I4 * (2 * mu)) / (2 * mp.dt)
        else:
            C = C0 * (mp.newmark_gamma / (mp.newmark_beta * mp.dt))
        return s, np.broadcast_to(C, s.shape + (3, 3)).copy()
