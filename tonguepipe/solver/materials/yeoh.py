"""FEBio's ``Yeoh`` (FEYeoh, uncoupled): W̃ = Σ_{i=1..6} c_i (Ĩ1 − 3)^i; the fictitious stress
(2/J) W1 B̃ with W1 = Σ c_i i (Ĩ1 − 3)^(i−1)... as FEBio writes it: sum = Σ_{i=0..5} c_{i+1} (Ĩ1 − 3)^i,
σ̃ = dev(2 sum B̃ / J), tangent the deviatoric projection of (4/J) csum B̃⊗B̃, csum = Σ_{i=1..5} c_{i+1} (Ĩ1 − 3)^(i−1).

FEBio's stress uses sum = Σ c_{i+1}(Ĩ1−3)^i without the factor i+1 of ∂W̃/∂Ĩ1 (and csum without i(i+1)):
FEYeoh's stress is the derivative of its energy only for c2 = … = c6 = 0. We reproduce FEBio.
"""

from __future__ import annotations

from . import invariants
from .base import Law
from .tensors import dev, deviatoric_tangent, dyad, scal, scal4

MAX_TERMS = 6


class Yeoh(Law):
    uncoupled = True

    def stress_tangent(self, mp, want_c=True):
        c = [self.value(f"c{i + 1}", mp) for i in range(MAX_TERMS)]
        B, _, I1, _ = invariants.dev_cauchy_green(mp.F, mp.J)
        x = I1 - 3.0
        s_sum = sum(c[i] * x ** i for i in range(MAX_TERMS))
        sd = B * scal(s_sum * 2.0 / mp.J)
        if not want_c:
            return dev(sd), None
        csum = sum(c[i] * x ** (i - 1) for i in range(1, MAX_TERMS))
        C = scal4(csum * 4.0 / mp.J) * dyad(B, B)
        return dev(sd), deviatoric_tangent(C, sd)

    def energy(self, mp):
        c = [self.value(f"c{i + 1}", mp) for i in range(MAX_TERMS)]
        _, _, I1, _ = invariants.dev_cauchy_green(mp.F, mp.J)
        return sum(c[i] * (I1 - 3.0) ** (i + 1) for i in range(MAX_TERMS))
