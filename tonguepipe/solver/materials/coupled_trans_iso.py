"""FEBio's ``coupled trans-iso Mooney-Rivlin`` (FECoupledTransIsoMooneyRivlin, coupled).

Fibre a0 = unit(fiber) in global coordinates (FEBio does not rotate it by the local axes), λ = |F a0|,
a = F a0/λ, A = a⊗a. σ = (2/J)[(c1 + c2 I1) B − c2 B² − (c1 + 2c2) I] + (W_λ/J) A (λ > 1) + (k ln J/J) I with
W_λ = c3 (exp(c4(λ − 1)) − 1) below lam_max, c5 λ + c6 above (c6 = c3(exp(c4(lam_max − 1)) − 1) − c5 lam_max);
𝕔 = (4c2/J)(B⊗B − B⊙B) + (4(c1 + 2c2)/J) 𝕀 + (4 W44 λ⁴/J) A⊗A + (U′ + J U″) I⊗I − 2U′ 𝕀, U′ = k ln J/J,
U″ = k(1 − ln J)/J², W44 = (F_λλ − F_λ/λ)/(4λ²), F_λ = W_λ/λ and F_λλ its derivative in λ.
"""

from __future__ import annotations

import numpy as np

from .base import Law
from .tensors import I3, I4, IxI, dyad, odot, scal, scal4, trace


class CoupledTransIsoMooneyRivlin(Law):
    def __init__(self, node, build):
        super().__init__(node, build)
        self.fiber = build.valuator(node.props["fiber"][0], "fiber")

    def _p(self, mp):
        return [self.value(k, mp, d) for k, d in (("c1", 0.0), ("c2", 0.0), ("c3", 0.0), ("c4", 0.0),
                                                   ("c5", 0.0), ("lam_max", 1.0), ("k", 0.0))]

    def _fibre(self, mp):
        a0 = self.fiber(mp)
        a0 = a0 / np.linalg.norm(a0, axis=1, keepdims=True)
        a = np.einsum("nij,nj->ni", mp.F, a0)
        lam = np.linalg.norm(a, axis=1)
        return a / lam[:, None], lam

    @staticmethod
    def _matrix_kinematics(mp):
        """J, B = F Fᵀ, B² and I1 = tr B: what both matrices read."""
        B = mp.F @ np.swapaxes(mp.F, -1, -2)
        return mp.J, B, B @ B, trace(B)

    def _fibre_stress(self, mp, J, c3, c4, c5, flam):
        """The fibre's (W_λ/J) A for λ > 1, and what its tangent needs; shared by both matrices."""
        a, l = self._fibre(mp)
        A = np.einsum("ni,nj->nij", a, a)
        c6 = c3 * (np.exp(c4 * (flam - 1.0)) - 1.0) - c5 * flam
        toe = l < flam
        on = l > 1.0
        Wl = np.where(toe, c3 * (np.exp(c4 * (l - 1.0)) - 1.0), c5 * l + c6)
        return A * scal(np.where(on, Wl / J, 0.0)), (A, l, c6, toe, on)

    @staticmethod
    def _fibre_tangent(fib, J, c3, c4, c5):
        """The fibre's (4 W44 λ⁴/J) A⊗A for λ > 1, from the data ``_fibre_stress`` returned."""
        A, l, c6, toe, on = fib
        e = np.exp(c4 * (l - 1.0))
        Fl = np.where(toe, c3 * (e - 1.0) / l, c5 + c6 / l)
        Fll = np.where(toe, -c3 * (e - 1.0) / (l * l) + c3 * c4 * e / l, -c6 / (l * l))
        W44 = (Fll - Fl / l) / (4 * l * l)
        I4f = l * l
        return scal4(np.where(on, 4.0 * W44 * I4f * I4f / J, 0.0)) * dyad(A, A)

    def stress_tangent(self, mp, want_c=True):
        c1, c2, c3, c4, c5, flam, K = self._p(mp)
        J, B, B2, I1 = self._matrix_kinematics(mp)
        s = (B * scal(c1 + I1 * c2) - c2 * B2 - (c1 + 2.0 * c2) * I3) * scal(2.0 / J)
        sf, fib = self._fibre_stress(mp, J, c3, c4, c5, flam)
        s = s + sf
        s = s + scal(K * np.log(J) / J) * I3
        if not want_c:
            return s, None
        c = scal4(4.0 * c2 / J) * (dyad(B, B) - odot(B, B)) + scal4(4.0 * (c1 + 2.0 * c2) / J) * I4
        c = c + self._fibre_tangent(fib, J, c3, c4, c5)
        UJ = K * np.log(J) / J
        UJJ = K * (1 - np.log(J)) / (J * J)
        return s, c + scal4(UJ + J * UJJ) * IxI - scal4(2.0 * UJ) * I4


class CoupledTransIsoVerondaWestmann(CoupledTransIsoMooneyRivlin):
    """``coupled trans-iso Veronda-Westmann`` (FECoupledTransIsoVerondaWestmann, coupled): the fibre of the
    Mooney-Rivlin class above (its lam_max is called ``lambda`` here) on Veronda-Westmann's matrix,
    W1 = c1 c2 exp(c2 (I1 − 3)), W2 = −c1 c2/2: σ = (2/J)[(W1 + I1 W2) B − W2 B²] + fibre + k ln J/J I;
    𝕔 = 4 (W11 + W2)/J B⊗B − 4 W2/J B⊙B + fibre + (U′ + J U″) I⊗I − 2U′ 𝕀, W11 = c2 W1.
    W = c1 (exp(c2 (I1 − 3)) − 1) − c1 c2 (I2 − 3)/2 + the fibre's (FEBio's, with Ei) + k/2 ln²J."""

    def _p(self, mp):
        return [self.value(k, mp, d) for k, d in (("c1", 0.0), ("c2", 0.0), ("c3", 0.0), ("c4", 0.0),
                                                   ("c5", 0.0), ("lambda", 1.0), ("k", 0.0))]

    def stress_tangent(self, mp, want_c=True):
        c1, c2, c3, c4, c5, flam, K = self._p(mp)
        J, B, B2, I1 = self._matrix_kinematics(mp)
        W1 = c1 * c2 * np.exp(c2 * (I1 - 3))
        W2 = -0.5 * c1 * c2
        s = (B * scal(W1 + I1 * W2) - B2 * W2) * scal(2.0 / J)
        sf, fib = self._fibre_stress(mp, J, c3, c4, c5, flam)
        s = s + sf
        s = s + I3 * scal(K * np.log(J) / J)
        if not want_c:
            return s, None
        c = dyad(B, B) * scal4(4.0 * (c2 * W1 + W2) / J) - odot(B, B) * scal4(4.0 * W2 / J)
        c = c + self._fibre_tangent(fib, J, c3, c4, c5)
        UJ = K * np.log(J) / J
        UJJ = K * (1 - np.log(J)) / (J * J)
        return s, c + IxI * scal4(UJ + J * UJJ) - I4 * scal4(2.0 * UJ)

    def energy(self, mp):
        from scipy.special import expi

        c1, c2, c3, c4, c5, flam, K = self._p(mp)
        B = mp.F @ np.swapaxes(mp.F, -1, -2)
        I1 = trace(B)
        I2 = 0.5 * (I1 * I1 - trace(B @ B))
        _, l = self._fibre(mp)
        lnJ = np.log(mp.J)
        w = c1 * (np.exp(c2 * (I1 - 3)) - 1) - c1 * c2 * (I2 - 3) / 2 + K * lnJ * lnJ / 2
        c6 = c3 * (np.exp(c4 * (flam - 1.0)) - 1.0) - c5 * flam
        toe = c3 * (np.exp(-c4) * (expi(c4 * l) - expi(c4)) - np.log(l))
        lin = c5 * (l - 1) + c6 * np.log(l)
        return w + np.where(l > 1.0, np.where(l < flam, toe, lin), 0.0)
