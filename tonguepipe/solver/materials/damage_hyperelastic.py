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
from .tensors import I3, IxI, dev, dyad, dyad1s, scal, scal4
from .tensors import I4 as I4_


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


def _quartic_g(Es, beta, smin, smax):
    """FEBio's damage function of FEDamageMooneyRivlin (and of FEDamageTransIsoMooneyRivlin's two parts)."""
    f = (Es - smin) / (smin - smax)
    return np.where(Es < smin, 1.0, np.where(Es > smax, 0.0, 1.0 - (1.0 - beta + beta * f * f) * (f * f)))


class DamageTransIsoMooneyRivlin(Law):
    """``damage trans iso Mooney-Rivlin`` (FEDamageTransIsoMooneyRivlin, uncoupled): Mooney-Rivlin (c1, c2) times
    g_m plus the fibre along the local e1, W̃_f = c3/(2 c4) (e^(c4 (Ĩ4 − 1)²) − 1) (in tension and compression),
    times g_f; each g is the quartic damage function of Ξ = max(√(2 Ψ), Ξ_max) of its own part (Mbeta, Msmin,
    Msmax; Fbeta, Fsmin, Fsmax). FEBio's tangent is g_m 𝕔̃_m + g_f 𝕔̃_f, plus, where the fibre's Ξ grows beyond
    Ξ_max, J g_f′/Ξ dev σ̃ ⊗ dev σ̃ with σ̃ the point's whole deviatoric stress; its fibre tangent lacks
    −⅔(σ̃_f⊗I + I⊗σ̃_f) (both reproduced)."""

    has_state = True
    consistent_tangent = False

    def init_state(self, mp):
        mp.state[self] = {"Mmax": np.zeros(mp.n), "Fmax": np.zeros(mp.n)}

    def _fibre(self, mp):
        c3, c4 = self.param("c3"), self.param("c4")
        F, J = mp.F, mp.J
        a0 = self.local_axes(mp)[:, :, 0]
        a = np.einsum("nij,nj->ni", F, a0)
        lam = np.linalg.norm(a, axis=1)
        a = a / lam[:, None]
        lamd = lam * J ** (-1.0 / 3.0)
        I4 = lamd * lamd
        e = np.exp(c4 * (I4 - 1) * (I4 - 1))
        return a, I4, e, 0.5 * c3 / c4 * (e - 1)

    def _trials(self, mp):
        _, _, I1, I2, _ = mooney_rivlin.invariants(mp.F)
        psi_m = self.param("c1") * (I1 - 3) + self.param("c2") * (I2 - 3)
        fib = self._fibre(mp)
        return np.sqrt(2.0 * np.abs(psi_m)), np.sqrt(2.0 * np.abs(fib[3])), fib

    def stress_tangent(self, mp, want_c=True):
        c1, c2, c3, c4 = (self.param(k) for k in ("c1", "c2", "c3", "c4"))
        st = mp.state[self]
        Mtrial, Ftrial, (a, I4, e, _) = self._trials(mp)
        gm = _quartic_g(np.maximum(Mtrial, st["Mmax"]), self.param("Mbeta"), self.param("Msmin"), self.param("Msmax"))
        Fs = np.maximum(Ftrial, st["Fmax"])
        fsmin, fsmax, fbeta = self.param("Fsmin"), self.param("Fsmax"), self.param("Fbeta")
        gf = _quartic_g(Fs, fbeta, fsmin, fsmax)
        J = mp.J
        W4 = (I4 - 1) * c3 * e
        AxA = np.einsum("ni,nj->nij", a, a)
        sf = dev(AxA * scal(W4 * I4)) * scal(2.0 / J)
        sm = mooney_rivlin.dev_stress(mp.F, c1, c2)
        s = sm * scal(gm) + sf * scal(gf)
        if not want_c:
            return s, None
        Ji = 1.0 / J
        W44 = c3 * e + 2 * c3 * c4 * (I4 - 1) * (I4 - 1) * e
        WC, CWWC = W4 * I4, W44 * I4 * I4
        Ib = np.broadcast_to(I3, AxA.shape)
        cw = dyad(AxA, AxA) * scal4(4.0 * Ji * W44 * I4 * I4) - dyad1s(Ib, AxA) * scal4(4.0 / 3.0 * Ji * W44 * I4 * I4)
        cf = (I4_ - IxI / 3.0) * scal4(4.0 / 3.0 * Ji * WC) + IxI * scal4(4.0 / 9.0 * Ji * CWWC) + cw
        h = fsmin - fsmax
        f = (Fs - fsmin) / h
        dg = np.where((Fs < fsmin) | (Fs > fsmax), 0.0, -2.0 * f / h * (1 - fbeta + fbeta * f * f)
                      - (f * f) * (2.0 * fbeta * f / h))
        grows = Ftrial > st["Fmax"]
        ds = dev(s)
        cf = cf + dyad(ds, ds) * scal4(np.where(grows, J * dg / np.where(grows, Ftrial, 1.0), 0.0))
        c = mooney_rivlin.dev_tangent(mp.F, c1, c2) * scal4(gm) + cf * scal4(gf)
        return s, c

    def commit(self, mp):
        Mtrial, Ftrial, _ = self._trials(mp)
        st = mp.state[self]
        mp.state[self] = {"Mmax": np.maximum(st["Mmax"], Mtrial), "Fmax": np.maximum(st["Fmax"], Ftrial)}
