"""FEBio's ``HGO-coronary`` (FEHGOCoronary, uncoupled): W̃ = k1/k2 (e^w − 1), w = k2 ((1 − ρ)(Ĩ1 − 3)² + ρ (Ĩ4 − 1)²)
with the fibre a0 = unit(Q fiber), Ĩ4 = λ̃² (in tension and compression). σ̃ = (2/J) dev(W1 B̃ + W4 Ĩ4 a⊗a);
FEBio's tangent from W11, W14, W44 in the uncoupled form (its B̃⊗m + m⊗B̃ term once, with W14 Ĩ4: reproduced).
"""

from __future__ import annotations

import numpy as np

from .base import Law
from .tensors import I3, I4, IxI, dev, dyad, dyad1s, scal, scal4, trace


class HGOCoronary(Law):
    def __init__(self, node, build):
        super().__init__(node, build)
        self.fiber = build.valuator(node.props["fiber"][0], "fiber")

    def _terms(self, mp):
        rho, k1, k2 = self.param("rho"), self.param("k1"), self.param("k2")
        F, J = mp.F, mp.J
        f = self.fiber(mp)
        f = f / np.linalg.norm(f, axis=1, keepdims=True)
        a0 = np.einsum("nij,nj->ni", self.local_axes(mp), f)
        a0 = a0 / np.linalg.norm(a0, axis=1, keepdims=True)
        a = np.einsum("nij,nj->ni", F, a0)
        la = np.linalg.norm(a, axis=1)
        a = a / la[:, None]
        lam = J ** (-1.0 / 3.0) * la
        B = F @ np.swapaxes(F, -1, -2) * scal(J ** (-2.0 / 3.0))
        m = np.einsum("ni,nj->nij", a, a)
        I1, I4_ = trace(B), lam * lam
        w = k2 * ((1.0 - rho) * (I1 - 3.0) * (I1 - 3.0) + rho * (I4_ - 1.0) * (I4_ - 1.0))
        return rho, k1, k2, B, m, I1, I4_, w

    def stress_tangent(self, mp, want_c=True):
        rho, k1, k2, B, m, I1, I4_, w = self._terms(mp)
        J = mp.J
        w1 = 2.0 * k2 * (1.0 - rho) * (I1 - 3.0)
        w4 = 2.0 * k2 * rho * (I4_ - 1.0)
        kew = k1 * np.exp(w) / k2
        W1, W4 = kew * w1, kew * w4
        T = B * scal(W1) + m * scal(W4 * I4_)
        devs = dev(T) * scal(2.0 / J)
        if not want_c:
            return devs, None
        Ji = 1.0 / J
        W11 = kew * (w1 * w1 + 2.0 * k2 * (1.0 - rho))
        W44 = kew * (w4 * w4 + 2.0 * k2 * rho)
        W14 = kew * (w1 * w4)
        WC = W1 * I1 + W4 * I4_
        CWWC = W11 * I1 * I1 + 2.0 * W14 * I1 * I4_ + W44 * I4_ * I4_
        Ib = np.broadcast_to(I3, B.shape)
        WCCxC = B * scal(W11 * I1) + B * scal(W14 * I4_) + m * scal(W14 * I4_ * I1) + m * scal(W44 * I4_ * I4_)
        Cw = dyad(B, B) * scal4(W11) + dyad1s(B, m) * scal4(W14 * I4_) + dyad(m, m) * scal4(W44 * I4_ * I4_)
        cw = Cw * scal4(4.0 * Ji) - dyad1s(WCCxC, Ib) * scal4(4.0 / 3.0 * Ji) + IxI * scal4(4.0 / 9.0 * Ji * CWWC)
        return devs, dyad1s(devs, Ib) * (-2.0 / 3.0) + (I4 - IxI / 3.0) * scal4(4.0 / 3.0 * Ji * WC) + cw

    def energy(self, mp):
        _, k1, k2, _, _, _, _, w = self._terms(mp)
        return (k1 / k2) * (np.exp(w) - 1.0)
