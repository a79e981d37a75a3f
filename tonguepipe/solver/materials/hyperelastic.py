"""FEBio's further isotropic hyperelastic laws, each as FEBio 4.11 writes its stress and tangent (B = F Fᵀ,
I1 = tr B, J = det F; ⊙ is FEBio's dyad4s, (A⊙A)_ijkl = ½(A_ik A_jl + A_il A_jk)):

* ``coupled Mooney-Rivlin`` (FECoupledMooneyRivlin): W = c1 (I1 − 3) + c2 (I2 − 3) − 2(c1 + 2c2) ln J + k/2 ln²J;
  σ = 2/J [(c1 + c2 I1) B − c2 B² − (c1 + 2c2) I] + k ln J/J I;
  𝕔 = 4c2/J (B⊗B − B⊙B) + 4(c1 + 2c2)/J 𝕀 + k/J I⊗I − 2k ln J/J 𝕀.
* ``coupled Veronda-Westmann`` (FECoupledVerondaWestmann): W = c1 (exp(c2 (I1 − 3)) − 1) − c1 c2 (I2 − 3)/2
  + k/2 ln²J; σ = c1 c2/J [(2 exp(c2 (I1 − 3)) − I1) B + B²] + k ln J/J I;
  𝕔 = 2 c1 c2 (2 c2 exp(c2 (I1 − 3)) − 1)/J B⊗B + 2 c1 c2/J B⊙B + k/J I⊗I − 2k ln J/J 𝕀.
* ``St.Venant-Kirchhoff`` (FEStVenantKirchhoff): λ, μ from E, v; W = λ/2 (tr E)² + μ tr E²;
  σ = λ tr E/J B + μ/J (B² − B); 𝕔 = λ/J B⊗B + 2μ/J B⊙B.
* ``incomp neo-Hookean`` (FEIncompNeoHookean, uncoupled): W̃ = G/2 (Ĩ1 − 3); σ̃ = G/J^(5/3) dev B;
  𝕔̃ = 2G/(3 J^(5/3)) (tr B 𝕀 − (B⊗I + I⊗B) + tr B/3 I⊗I).
"""

from __future__ import annotations

import numpy as np

from .base import Law
from .tensors import I3, I4, dev, dyad, dyad1s, odot, scal, scal4, trace

IxI = dyad(I3, I3)


def _B(mp):
    return mp.F @ np.swapaxes(mp.F, -1, -2)


def _I2(B, B2):
    I1 = trace(B)
    return 0.5 * (I1 * I1 - trace(B2))


def _c1_c2_k(law: Law, mp):
    return law.value("c1", mp), law.value("c2", mp), law.value("k", mp)


def _plus_lnJ_stress(s, k, J, lnJ):
    """s + the stress of FEBio's volumetric term of the coupled laws, U = k (ln J)²/2."""
    return s + I3 * scal(k * lnJ / J)


def _plus_lnJ_tangent(c, k, J, lnJ):
    """c + the tangent of U = k (ln J)²/2 (added in the order the laws wrote it, so the sums are the same)."""
    return c + IxI * scal4(k / J) - I4 * scal4(2.0 * k * lnJ / J)


class CoupledMooneyRivlin(Law):
    def stress_tangent(self, mp, want_c=True):
        c1, c2, k = _c1_c2_k(self, mp)
        J = mp.J
        B = _B(mp)
        B2 = B @ B
        I1 = trace(B)
        lnJ = np.log(J)
        s = _plus_lnJ_stress((B * scal(c1 + I1 * c2) - B2 * c2 - I3 * (c1 + 2.0 * c2)) * scal(2.0 / J), k, J, lnJ)
        if not want_c:
            return s, None
        return s, _plus_lnJ_tangent(scal4(4.0 * c2 / J) * (dyad(B, B) - odot(B, B))
                                    + I4 * scal4(4.0 * (c1 + 2.0 * c2) / J), k, J, lnJ)

    def energy(self, mp):
        c1, c2, k = _c1_c2_k(self, mp)
        B = _B(mp)
        lnJ = np.log(mp.J)
        return c1 * (trace(B) - 3) + c2 * (_I2(B, B @ B) - 3) - 2 * (c1 + 2 * c2) * lnJ + k * lnJ * lnJ / 2


class CoupledVerondaWestmann(Law):
    def stress_tangent(self, mp, want_c=True):
        c1, c2, k = _c1_c2_k(self, mp)
        J = mp.J
        B = _B(mp)
        I1 = trace(B)
        e = np.exp(c2 * (I1 - 3.0))
        lnJ = np.log(J)
        s = _plus_lnJ_stress(B * scal(c1 * c2 * (2.0 * e - I1) / J) + (B @ B) * scal(c1 * c2 / J), k, J, lnJ)
        if not want_c:
            return s, None
        return s, _plus_lnJ_tangent(dyad(B, B) * scal4(2.0 * c1 * c2 * (2.0 * c2 * e - 1.0) / J)
                                    + odot(B, B) * scal4(2.0 * c1 * c2 / J), k, J, lnJ)

    def energy(self, mp):
        c1, c2, k = _c1_c2_k(self, mp)
        B = _B(mp)
        lnJ = np.log(mp.J)
        return (c1 * (np.exp(c2 * (trace(B) - 3)) - 1) - c1 * c2 * (_I2(B, B @ B) - 3) / 2
                + k * lnJ * lnJ / 2)


class StVenantKirchhoff(Law):
    def _lame(self, mp):
        E, v = self.value("E", mp), self.value("v", mp)
        return v * E / ((1 + v) * (1 - 2 * v)), 0.5 * E / (1 + v)

    def stress_tangent(self, mp, want_c=True):
        lam, mu = self._lame(mp)
        J = mp.J
        B = _B(mp)
        trE = 0.5 * (trace(B) - 3.0)
        s = B * scal(lam * trE / J) + (B @ B - B) * scal(mu / J)
        if not want_c:
            return s, None
        return s, dyad(B, B) * scal4(lam / J) + odot(B, B) * scal4(2.0 * mu / J)

    def energy(self, mp):
        lam, mu = self._lame(mp)
        C = np.swapaxes(mp.F, -1, -2) @ mp.F
        E = 0.5 * (C - I3)
        return lam * trace(E) ** 2 / 2 + mu * trace(E @ E)


class IncompNeoHookean(Law):
    uncoupled = True

    def stress_tangent(self, mp, want_c=True):
        G = self.value("G", mp)
        J = mp.J
        B = _B(mp)
        muJ = G / J ** (5.0 / 3.0)
        s = dev(B) * scal(muJ)
        if not want_c:
            return s, None
        Ib = trace(B)
        Ib_ = np.broadcast_to(I3, B.shape)
        c = (I4 * scal4(Ib) - dyad1s(B, Ib_) + IxI * scal4(Ib / 3.0)) * scal4(2.0 * muJ / 3.0)
        return s, c

    def energy(self, mp):
        C = np.swapaxes(mp.F, -1, -2) @ mp.F
        return self.value("G", mp) / 2 * (trace(C) * mp.J ** (-2.0 / 3.0) - 3.0)


class HolzapfelGasserOgden(Law):
    """``Holzapfel-Gasser-Ogden`` (FEHolzapfelGasserOgden, uncoupled) and, as the coupled class,
    ``HGO unconstrained`` (FEHolzapfelUnconstrained). Two fibre families in the plane of the local axes
    n0 = Q e1, n1 = Q e2 at ±γ (degrees): ar = n0 cos γ ± n1 sin γ; with C (C̃ for the uncoupled law), I1 = tr C,
    I4 = ar·C ar, E = κ (I1 − 3) + (1 − 3κ)(I4 − 1) and, where E ≥ 0, h = κ B + (1 − 3κ) a⊗a (a = F ar, F̃ ar):

    * uncoupled: J σ̃ = dev(c B̃ + Σ 2 k1 E exp(k2 E²) h); J 𝕔̃ = ⅔((𝕀 − I⊗I/3) tr s − (dev s⊗I + I⊗dev s))
      + Σ 4 k1 (1 + 2 k2 E²) exp(k2 E²) dev h ⊗ dev h, s = c B̃ + Σ 2 k1 E exp(k2 E²) h;
      W̃ = c/2 (Ĩ1 − 3) + Σ k1/(2 k2) (exp(k2 E²) − 1);
    * unconstrained: J σ = c (B − I) + k/2 (J² − 1) I + Σ 2 k1 E exp(k2 E²) h;
      J 𝕔 = (2c − k (J² − 1)) 𝕀 + k J² I⊗I + Σ 4 k1 (1 + 2 k2 E²) exp(k2 E²) h⊗h;
      W = c/2 (I1 − 3) − c ln J + k/2 ((J² − 1)/2 − ln J) + Σ k1/(2 k2) (exp(k2 E²) − 1).

    I1 and I4 are formed in FEBio's floating-point order (fibres.febio_In): E ≥ 0 at F = I is decided by 1 ulp.
    """

    def _fibres(self, mp):
        from .fibres import febio_In

        c, k1, k2, kappa = (self.value(n, mp) for n in ("c", "k1", "k2", "kappa"))
        g = self.value("gamma", mp, 0.0) * np.pi / 180
        unc = self.uncoupled
        Jm23 = mp.J ** (-2.0 / 3.0) if unc else None
        F = mp.F * scal(mp.J ** (-1.0 / 3.0)) if unc else mp.F
        B = F @ np.swapaxes(F, -1, -2)
        Q = self.local_axes(mp)
        n0, n1 = Q[:, :, 0], Q[:, :, 1]
        f = [[mp.F[:, i, j] for j in range(3)] for i in range(3)]
        I1 = sum(f[0][a] * f[0][a] + f[1][a] * f[1][a] + f[2][a] * f[2][a] for a in range(3)) if not unc else \
            sum(Jm23 * (f[0][a] * f[0][a] + f[1][a] * f[1][a] + f[2][a] * f[2][a]) for a in range(3))
        fam = []
        for sgn in (1.0, -1.0):
            ar = n0 * np.cos(g) + n1 * np.sin(g) if sgn > 0 else n0 * np.cos(g) - n1 * np.sin(g)
            a = np.einsum("nij,nj->ni", F, ar)
            E = kappa * (I1 - 3) + (1 - 3 * kappa) * (febio_In(mp.F, ar, Jm23) - 1)
            h = kappa * B + (1 - 3 * kappa) * np.einsum("ni,nj->nij", a, a)
            fam.append((E, h))
        return c, k1, k2, kappa, B, I1, fam

    def stress_tangent(self, mp, want_c=True):
        from .tensors import dyad1s as d1

        c, k1, k2, kappa, B, I1, fam = self._fibres(mp)
        J = mp.J
        k = self.value("k", mp) if not self.uncoupled else 0.0
        s = c * B if self.uncoupled else c * (B - I3) + I3 * scal(0.5 * k * (J * J - 1.0))
        for E, h in fam:
            on = E >= 0
            s = s + h * scal(np.where(on, 2.0 * k1 * E * np.exp(k2 * E * E), 0.0))
        if not want_c:
            return (dev(s) if self.uncoupled else s) / J[:, None, None], None
        if self.uncoupled:
            sbar = dev(s)
            ce = (scal4(trace(s)) * (I4 - IxI / 3.0) - d1(sbar, np.broadcast_to(I3, s.shape))) * (2.0 / 3.0)
            for E, h in fam:
                hd = dev(h)
                ce = ce + d1(hd) * scal4(np.where(E >= 0, 4.0 * k1 * (1 + 2 * k2 * E * E) * np.exp(k2 * E * E), 0.0))
            return sbar / J[:, None, None], ce / J[:, None, None, None, None]
        ce = I4 * scal4(2 * c - (J * J - 1.0) * k) + IxI * scal4(J * J * k)
        for E, h in fam:
            ce = ce + d1(h) * scal4(np.where(E >= 0, 4.0 * k1 * (1 + 2 * k2 * E * E) * np.exp(k2 * E * E), 0.0))
        return s / J[:, None, None], ce / J[:, None, None, None, None]

    def energy(self, mp):
        c, k1, k2, kappa, B, I1, fam = self._fibres(mp)
        w = 0.5 * c * (I1 - 3)
        if not self.uncoupled:
            J, k = mp.J, self.value("k", mp)
            w = w - c * np.log(J) + k / 2 * ((J * J - 1) / 2 - np.log(J))
        for E, _ in fam:
            w = w + np.where(E >= 0, 0.5 * k1 / k2 * (np.exp(k2 * E * E) - 1), 0.0)
        return w


class Scaled(Law):
    """``scaled elastic`` (FEScaledElasticMaterial) and ``scaled uncoupled`` (FEScaledUncoupledMaterial): the
    ``solid`` inside, its stress, tangent and energy times ``scale`` (in [0, 1], may follow a load curve); the
    uncoupled one scales the deviatoric part, its own k gives U(J)."""

    def __init__(self, node, build):
        super().__init__(node, build)
        self.base = build.law(node.props["solid"][0])
        self.has_state = False

    def children(self):
        return [self.base]

    def stress_tangent(self, mp, want_c=True):
        f = self.value("scale", mp)
        s, c = self.base.stress_tangent(mp, want_c)
        return s * f, (c * f if want_c else None)

    def energy(self, mp):
        return self.value("scale", mp) * self.base.energy(mp)


class TraceFreeNeoHookean(Law):
    """``trace-free neo-Hookean`` (FETraceFreeNeoHookean): W = μ ln((I1/3)^(3/2)/J), σ = μ/J (3 B/I1 − I);
    FEBio's tangent is 2μ/J 𝕀 (it leaves out −6μ/(J I1²) B⊗B: not the linearisation; reproduced)."""

    def stress_tangent(self, mp, want_c=True):
        mu, J = self.value("mu", mp), mp.J
        B = _B(mp)
        s = (B * scal(3.0 / trace(B)) - I3) * scal(mu / J)
        return s, (I4 * scal4(2.0 * mu / J) if want_c else None)

    def energy(self, mp):
        return self.value("mu", mp) * np.log((trace(_B(mp)) / 3.0) ** 1.5 / mp.J)


class Gent(Law):
    """``Gent`` (FEGentMaterial, uncoupled): W1 = G Jm/(2 (Jm − Ĩ1 + 3)), σ̃ = 2/J dev(W1 B̃); FEBio's tangent
    −⅔ (σ̃⊗I + I⊗σ̃) + 4/(3J) W1 Ĩ1 (𝕀 − I⊗I/3) has no W11 term (not the linearisation; reproduced).
    ``compressible Gent`` (FECompressibleGentMaterial): σ = 2 W1/J B + W_J I with W1 on I1, h = (J² − 1)/2 − ln J,
    W_J = 2K h³ (J − 1/J); 𝕔 = 4 W11/J B⊗B + (W_J + J W_JJ) I⊗I − 2 W_J 𝕀 (consistent; its σ(I) = G I, as in
    FEBio). FEBio gives neither an energy."""

    def stress_tangent(self, mp, want_c=True):
        G, Jm, J = self.value("G", mp), self.value("Jm", mp), mp.J
        if self.uncoupled:
            F = mp.F * scal(J ** (-1.0 / 3.0))
            B = F @ np.swapaxes(F, -1, -2)
            I1 = trace(B)
            W1 = 0.5 * G * Jm / (Jm - I1 + 3.0)
            s = dev(B * scal(W1)) * scal(2.0 / J)
            if not want_c:
                return s, None
            c = (dyad1s(s, np.broadcast_to(I3, s.shape)) * (-2.0 / 3.0)
                 + (I4 - IxI / 3.0) * scal4(4.0 / 3.0 / J * W1 * I1))
            return s, c
        K = self.value("K", mp)
        B = _B(mp)
        I1 = trace(B)
        W1 = 0.5 * G * Jm / (Jm - I1 + 3.0)
        h = 0.5 * (J * J - 1.0) - np.log(J)
        WJ = 2.0 * K * h ** 3 * (J - 1.0 / J)
        s = B * scal(2.0 * W1 / J) + I3 * scal(WJ)
        if not want_c:
            return s, None
        W11 = 0.5 * G * Jm / ((Jm - I1 + 3) * (Jm - I1 + 3))
        WJJ = 6 * K * h * h * (J - 1.0 / J) ** 2 + 2 * K * h ** 3 * (1.0 + 1.0 / (J * J))
        c = dyad(B, B) * scal4(4.0 * W11 / J) + IxI * scal4(WJ + J * WJJ) - I4 * scal4(2 * WJ)
        return s, c
