"""FEBio's ``lung`` (FELungMaterial, coupled): with B, I1 = tr B, I3 = det B, J, c = E/(4(1 + v)), b = v/(1 − 2v):

W = c (I1 − 3) + c/b (I3^(−b) − 1) + c1 (I3^(−1/3) I1 − 3)^d1 + c3 (I3^(1/3) − 1)^d3;
σ and FEBio's tangent written as FELungMaterial writes them (with C's pow: a negative base to a non-integer
power is NaN, as in FEBio: keep d3 an integer where J < 1).
"""

from __future__ import annotations

import numpy as np

from .base import Law
from .tensors import I3 as Id
from .tensors import I4, IxI, dyad, dyad1s, scal, scal4, trace


class Lung(Law):
    def _p(self):
        E, v = self.param("E"), self.param("v")
        return E / (4 * (1 + v)), v / (1 - 2 * v), self.param("c1"), self.param("c3"), self.param("d1"), self.param("d3")

    def _inv(self, mp):
        B = mp.F @ np.swapaxes(mp.F, -1, -2)
        return B, trace(B), np.linalg.det(B)

    def stress_tangent(self, mp, want_c=True):
        c, b, c1, c3, d1, d3 = self._p()
        J = mp.J
        B, I1, I3 = self._inv(mp)
        Ib = np.broadcast_to(Id, B.shape)
        with np.errstate(invalid="ignore", divide="ignore"):
            x1 = I3 ** (-1.0 / 3.0) * I1 - 3
            x3 = I3 ** (1.0 / 3.0) - 1
            s = (2 * c * B - Id * scal(2 * c * I3 ** -b)
                 + (B - Id * scal(I1 / 3.0)) * scal(2 * c1 * d1 * I3 ** (-1.0 / 3.0) * x1 ** (d1 - 1))
                 + Id * scal(2.0 / 3.0 * c3 * d3 * x3 ** (d3 - 1) * I3 ** (1.0 / 3.0))) * scal(1.0 / J)
            if not want_c:
                return s, None
            bxI = dyad1s(B, Ib)
            term = c1 * d1 * I3 ** (-1.0 / 3.0) * x1 ** (d1 - 1)
            cc = ((b * IxI + I4) * scal4(4 * c * I3 ** -b)
                  - (bxI - IxI * scal4(I1 / 3.0)) * scal4(4.0 / 3.0 * term)
                  + (dyad(B, B) - bxI * scal4(I1 / 3.0) + IxI * scal4(1.0 / 9.0 * I1 * I1))
                  * scal4(4 * c1 * d1 * I3 ** (-2.0 / 3.0) * (d1 - 1) * x1 ** (d1 - 2))
                  + I4 * scal4(4.0 / 3.0 * term * I1)
                  + IxI * scal4(4.0 / 9.0 * c3 * d3 * ((d3 - 1) * I3 ** (2.0 / 3.0) * x3 ** (d3 - 2)
                                                       + x3 ** (d3 - 1) * I3 ** (1.0 / 3.0)))
                  - I4 * scal4(4.0 / 3.0 * c3 * d3 * x3 ** (d3 - 1) * I3 ** (1.0 / 3.0)))
        return s, cc * scal4(1.0 / J)

    def energy(self, mp):
        c, b, c1, c3, d1, d3 = self._p()
        _, I1, I3 = self._inv(mp)
        return (c * (I1 - 3) + c / b * (I3 ** -b - 1) + c1 * (I3 ** (-1.0 / 3.0) * I1 - 3) ** d1
                + c3 * (I3 ** (1.0 / 3.0) - 1) ** d3)
