"""FEBio's isotropic Lee-Sacks laws (FEIsotropicLeeSacks, FEIsotropicLeeSacksUncoupled), with Q = c2 (I1 − 3)²:

* ``isotropic Lee-Sacks`` (coupled, on B and I1 = tr B): W = c0 ((I1 − 3)/2 − ln J) + c1/2 (exp Q − 1) + k/2 ln²J;
  σ = k ln J/J I + c0/J (B − I) + 2 c1 c2 (I1 − 3) e^Q/J B;
  𝕔 = (p + J p′) I⊗I + (2 c0 s/J − 2p) 𝕀 + 4 c1 c2 e^Q (1 + 2 c2 (I1 − 3)²)/J B⊗B, p = k ln J/J;
* ``uncoupled isotropic Lee-Sacks`` (on B̃, Ĩ1): W̃ = c0/2 (Ĩ1 − 3) + c1/2 (exp Q − 1); σ̃ = dev T/J,
  T = (c0 + 2 c1 c2 (Ĩ1 − 3) e^Q) B̃; J 𝕔̃ = ⅔ tr T (𝕀 − I⊗I/3) − ⅔ (dev T⊗I + I⊗dev T)
  + g (B̃⊗B̃ − Ĩ1/3 (B̃⊗I + I⊗B̃) + Ĩ1²/9 I⊗I), g = 4 c1 c2 e^Q (1 + 2 c2 (Ĩ1 − 3)²), c0 in T scaled by s.

s is FEBio's ``tangent_scale`` (default 1): it scales c0 in the tangent only, so the tangent is the
linearisation of the stress only for s = 1.
"""

from __future__ import annotations

import numpy as np

from .base import Law
from .tensors import I3, I4, IxI, dev, dyad, dyad1s, scal, scal4, trace


class IsotropicLeeSacks(Law):
    def _p(self, mp):
        return (self.value("c0", mp), self.value("c1", mp), self.value("c2", mp),
                self.value("tangent_scale", mp))

    def stress_tangent(self, mp, want_c=True):
        c0, c1, c2, ts = self._p(mp)
        J = mp.J
        if self.uncoupled:
            F = mp.F * scal(J ** (-1.0 / 3.0))
            B = F @ np.swapaxes(F, -1, -2)
            I1 = trace(B)
            eQ = np.exp(c2 * (I1 - 3.0) * (I1 - 3.0))
            s = dev(B * scal(c0 + 2.0 * c1 * c2 * (I1 - 3) * eQ)) / J[:, None, None]
            if not want_c:
                return s, None
            g = 4.0 * c1 * c2 * eQ * (1.0 + 2.0 * c2 * (I1 - 3.0) * (I1 - 3.0))
            T = B * scal(c0 * ts + 2.0 * c1 * c2 * (I1 - 3) * eQ)
            Ib = np.broadcast_to(I3, B.shape)
            cT = (I4 - IxI / 3.0) * scal4(2.0 * trace(T) / 3.0) - dyad1s(dev(T), Ib) * (2.0 / 3.0)
            c = (cT + dyad(B, B) * scal4(g) - dyad1s(B * scal(g * I1), Ib) / 3.0 + IxI * scal4(g * I1 * I1 / 9.0))
            return s, c / J[:, None, None, None, None]
        k = self.value("k", mp)
        B = mp.F @ np.swapaxes(mp.F, -1, -2)
        I1 = trace(B)
        lnJ = np.log(J)
        p = k * lnJ / J
        eQ = np.exp(c2 * (I1 - 3.0) * (I1 - 3.0))
        s = I3 * scal(p) + (B - I3) * scal(c0 / J) + B * scal(2.0 * c1 * c2 * (I1 - 3) * eQ / J)
        if not want_c:
            return s, None
        pJ = k * (1.0 - lnJ) / (J * J)
        c = (IxI * scal4(p + J * pJ) + I4 * scal4(2.0 * c0 * ts / J - 2.0 * p)
             + dyad(B, B) * scal4(4.0 * c1 * c2 * eQ * (1.0 + 2.0 * c2 * (I1 - 3.0) * (I1 - 3.0)) / J))
        return s, c

    def energy(self, mp):
        c0, c1, c2, _ = self._p(mp)
        J = mp.J
        C = np.swapaxes(mp.F, -1, -2) @ mp.F
        if self.uncoupled:
            I1 = trace(C) * J ** (-2.0 / 3.0)
            return 0.5 * c0 * (I1 - 3.0) + 0.5 * c1 * (np.exp(c2 * (I1 - 3.0) ** 2) - 1.0)
        I1 = trace(C)
        lnJ = np.log(J)
        return (c0 * (0.5 * (I1 - 3) - lnJ) + 0.5 * c1 * (np.exp(c2 * (I1 - 3.0) ** 2) - 1.0)
                + 0.5 * self.value("k", mp) * lnJ * lnJ)
