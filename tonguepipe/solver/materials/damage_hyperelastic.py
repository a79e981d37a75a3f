"""FEBio's hyperelastic laws with their own damage (FEDamageNeoHookean, FEDamageMooneyRivlin): the law's
stress and tangent times g = 1 − D, with Ξ = max(Ξ_trial, Ξ_max), Ξ_trial = √(2 |Ψ|) of the undamaged
strain energy Ψ and Ξ_max the largest Ξ_trial of the converged steps (FEDamageMaterialPoint: updated at the
start of each step, so a failed attempt changes nothing). FEBio's tangent is g 𝕔 (D's dependence on the
deformation left out, as the ``elastic damage`` framework does: damage.py).

* ``damage neo-Hookean`` (coupled): neo-Hookean's σ and 𝕔 (E, v); Ψ = μ/2 (I1 − 3) − μ ln J + λ/2 ln²J;
  g = β + (1 − β)(1 − exp(−Ξ/α))/(Ξ/α) (Ξ > 1e-12, else 1 − (1 − β) Ξ/(2α)), parameters a = α and b = β;
* ``damage Mooney-Rivlin`` (uncoupled): Mooney-Rivlin's σ̃ and 𝕔̃ (c1, c2); Ψ = c1 (Ĩ1 − 3) + c2 (Ĩ2 − 3);
  g = 1 below smin, 0 above smax, else 1 − (1 − β + β f²) f², f = (Ξ − smin)/(smin − smax).
"""

from __future__ import annotations

import numpy as np

from . import mooney_rivlin, neo_hookean
from .base import Law
from .tensors import scal, scal4


class _SelfDamage(Law):
    has_state = True
    consistent_tangent = False

    def psi(self, mp) -> np.ndarray:
        raise NotImplementedError

    def g(self, Es: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def undamaged(self, mp, want_c):
        raise NotImplementedError

    def init_state(self, mp):
        mp.state[self] = {"Emax": np.zeros(mp.n)}

    def trial(self, mp) -> np.ndarray:
        return np.sqrt(2.0 * np.abs(self.psi(mp)))

    def damage(self, mp) -> np.ndarray:
        """D = 1 − g at the points (FEBio's m_D)."""
        return 1.0 - self.g(np.maximum(self.trial(mp), mp.state[self]["Emax"]))

    def stress_tangent(self, mp, want_c=True):
        g = self.g(np.maximum(self.trial(mp), mp.state[self]["Emax"]))
        s, c = self.undamaged(mp, want_c)
        return s * scal(g), (None if c is None else c * scal4(g))

    def energy(self, mp):
        return self.psi(mp) * (1.0 - self.damage(mp))

    def commit(self, mp):
        mp.state[self] = {"Emax": np.maximum(mp.state[self]["Emax"], self.trial(mp))}


class DamageNeoHookean(_SelfDamage):
    def _lame(self, mp):
        E, v = self.value("E", mp), self.value("v", mp)
        return 0.5 * E / (1 + v), v * E / ((1 + v) * (1 - 2 * v))

    def psi(self, mp):
        mu, lam = self._lame(mp)
        I1 = np.einsum("nij,nij->n", mp.F, mp.F)
        lnJ = np.log(mp.J)
        return 0.5 * mu * (I1 - 3) - mu * lnJ + 0.5 * lam * (lnJ * lnJ)

    def g(self, Es):
        alpha, beta = self.param("a"), self.param("b")
        big = np.abs(Es) > 1e-12
        x = np.where(big, Es, 1.0) / alpha
        return np.where(big, beta + (1.0 - beta) * (1.0 - np.exp(-x)) / x, 1.0 - 0.5 * (1.0 - beta) / alpha * Es)

    def undamaged(self, mp, want_c):
        s, c = neo_hookean.stress_tangent(mp.F, self.value("E", mp), self.value("v", mp))
        return s, (c if want_c else None)


class DamageMooneyRivlin(_SelfDamage):
    def psi(self, mp):
        _, _, I1, I2, _ = mooney_rivlin.invariants(mp.F)
        return self.value("c1", mp) * (I1 - 3) + self.value("c2", mp) * (I2 - 3)

    def g(self, Es):
        smin, smax, beta = self.param("smin"), self.param("smax"), self.param("beta")
        f = (Es - smin) / (smin - smax)
        return np.where(Es < smin, 1.0, np.where(Es > smax, 0.0, 1.0 - (1.0 - beta + beta * f * f) * (f * f)))

    def undamaged(self, mp, want_c):
        c1, c2 = self.value("c1", mp), self.value("c2", mp)
        return (mooney_rivlin.dev_stress(mp.F, c1, c2),
                mooney_rivlin.dev_tangent(mp.F, c1, c2) if want_c else None)
