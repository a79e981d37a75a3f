"""FEBio's ``polynomial`` (FEPolynomialHyperElastic, a coupled class since FEBio 4.x: the three-field element
does not take it): W = Σ_ij c_ij (Ĩ1 − 3)^i (Ĩ2 − 3)^j (i, j ≤ 2, c00 = 0) + D1 (J − 1)² + D2 (J − 1)⁴ on the
invariants of B̃ = J^(−2/3) B.

σ = U′(J) I + (2/J) dev T, T = (W1 + W2 Ĩ1) B̃ − W2 B̃²; the tangent is FEBio's general uncoupled form with
W11, W12, W22 (ĉ = g1 B̃⊗B̃ − g2 (B̃⊗B̃² + B̃²⊗B̃) + W22 B̃²⊗B̃² − W2 B̃⊙B̃, g1 = W11 + 2 W12 Ĩ1 + W22 Ĩ1² + W2,
g2 = W12 + Ĩ1 W22; 𝕔 = −⅔(σ̃⊗I + I⊗σ̃) + (4/(3J)) W_C (𝕀 − I⊗I/3) + (4/J)(ĉ − ⅓(1:ĉ⊗I + I⊗1:ĉ) + I:ĉ:I/9 I⊗I)
+ U′ (I⊗I − 2𝕀) + J U″ I⊗I), written term by term as FEPolynomalHyperElastic.cpp does.
"""

from __future__ import annotations

import numpy as np

from .base import Law
from .tensors import I3, I4, IxI, dev, dyad, dyad1s, odot, scal, scal4, trace

NAMES = ("c01", "c02", "c10", "c11", "c12", "c20", "c21", "c22")


class Polynomial(Law):
    def _c(self, mp):
        c = np.zeros((3, 3))
        for name in NAMES:
            c[int(name[1]), int(name[2])] = self.value(name, mp)
        return c

    def _invariants(self, mp):
        B = mp.F @ np.swapaxes(mp.F, -1, -2) * scal(mp.J ** (-2.0 / 3.0))
        B2 = B @ B
        I1 = trace(B)
        return B, B2, I1, 0.5 * (I1 * I1 - trace(B2))

    def stress_tangent(self, mp, want_c=True):
        c = self._c(mp)
        D1, D2 = self.value("D1", mp), self.value("D2", mp)
        J = mp.J
        B, B2, I1, I2 = self._invariants(mp)
        I1p1, I2p1 = I1 - 3.0, I2 - 3.0
        I1p2, I2p2 = I1p1 * I1p1, I2p1 * I2p1
        W1 = c[1, 0] + c[1, 1] * I2p1 + c[1, 2] * I2p2 + 2.0 * I1p1 * (c[2, 0] + c[2, 1] * I2p1 + c[2, 2] * I2p2)
        W2 = c[0, 1] + c[1, 1] * I1p1 + c[2, 1] * I1p2 + 2.0 * I2p1 * (c[0, 2] + c[1, 2] * I1p1 + c[2, 2] * I1p2)
        T = B * scal(W1 + W2 * I1) - B2 * scal(W2)
        devs = dev(T) * scal(2.0 / J)
        p = 2.0 * D1 * (J - 1.0) + 4.0 * D2 * (J - 1.0) ** 3
        s = I3 * scal(p) + devs
        if not want_c:
            return s, None
        Ji = 1.0 / J
        W11 = 2.0 * (c[2, 0] + c[2, 1] * I2p1 + c[2, 2] * I2p2)
        W22 = 2.0 * (c[0, 2] + c[1, 2] * I1p1 + c[2, 2] * I1p2)
        W12 = c[1, 1] + 2.0 * c[1, 2] * I2p1 + 2.0 * c[2, 1] * I1p1 + 4.0 * c[2, 2] * I1p1 * I2p1
        g1 = W11 + 2.0 * W12 * I1 + W22 * I1 * I1 + W2
        g2 = W12 + I1 * W22
        I2b = trace(B2)
        WC = W1 * I1 + 2 * W2 * I2
        Ib = np.broadcast_to(I3, B.shape)
        ch = (dyad(B, B) * scal4(g1) - dyad1s(B, B2) * scal4(g2) + dyad(B2, B2) * scal4(W22)
              - odot(B, B) * scal4(W2))
        IchI = W11 * I1 * I1 + 2.0 * W12 * I1 * I2 + 2.0 * W12 * I1 * I2 + 4.0 * W22 * I2 * I2 + 2.0 * W2 * I2
        Ich = B * scal(g1 * I1 - g2 * I2b) + B2 * scal(W22 * I2b - g2 * I1 - W2)
        cw = ch - dyad1s(Ich, Ib) * (1.0 / 3.0) + IxI * scal4(1.0 / 9.0 * IchI)
        cs = dyad1s(devs, Ib) * (-2.0 / 3.0) + (I4 - IxI / 3.0) * scal4(4.0 / 3.0 * Ji * WC)
        ce = cs + cw * scal4(4.0 * Ji)
        UJJ = 2.0 * D1 + 12.0 * D2 * (J - 1.0) ** 2
        return s, ce + (IxI - I4 * 2) * scal4(p) + IxI * scal4(UJJ * J)

    def energy(self, mp):
        c = self._c(mp)
        D1, D2 = self.value("D1", mp), self.value("D2", mp)
        _, _, I1, I2 = self._invariants(mp)
        W = sum(c[i, j] * (I1 - 3) ** i * (I2 - 3) ** j for i in range(3) for j in range(3))
        J = mp.J
        return W + D1 * (J - 1.0) ** 2 + D2 * (J - 1.0) ** 4
