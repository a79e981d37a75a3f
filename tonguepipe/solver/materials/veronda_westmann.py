"""FEBio's ``Veronda-Westmann`` (FEVerondaWestmann, uncoupled): W̃ = c1 (exp(c2 (Ĩ1 − 3)) − 1) − c1 c2 (Ĩ2 − 3)/2;
W1 = c1 c2 exp(c2 (Ĩ1 − 3)), W2 = −c1 c2 / 2, W11 = c2 W1 (invariants.response)."""

from __future__ import annotations

import numpy as np

from . import invariants
from .base import Law


class VerondaWestmann(Law):
    uncoupled = True

    def stress_tangent(self, mp, want_c=True):
        c1, c2 = self.value("c1", mp), self.value("c2", mp)
        B, B2, I1, I2 = invariants.dev_cauchy_green(mp.F, mp.J)
        W1 = c1 * c2 * np.exp(c2 * (I1 - 3.0))
        return invariants.response(B, B2, I1, I2, mp.J, W1, -0.5 * c1 * c2, c2 * W1, want_c)

    def energy(self, mp):
        c1, c2 = self.value("c1", mp), self.value("c2", mp)
        _, _, I1, I2 = invariants.dev_cauchy_green(mp.F, mp.J)
        return c1 * (np.exp(c2 * (I1 - 3.0)) - 1.0) - c1 * c2 * (I2 - 3.0) / 2.0
