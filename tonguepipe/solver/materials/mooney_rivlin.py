"""Uncoupled Mooney-Rivlin, FEBio's ``Mooney-Rivlin`` (docs/design/febio-reference.md §1), reference numpy path.

W̃ = c1 (Ĩ1 − 3) + c2 (Ĩ2 − 3); σ̃ = (2/J) dev[(c1 + c2 Ĩ1) B̃ − c2 B̃²];
𝕔̃ = −(2/3)(σ̃⊗I + I⊗σ̃) + (4/(3J)) W_C (𝕀 − I⊗I/3) + 𝕔_w (exact tangent of W̃).
F is (..., 3, 3); c1, c2 in MPa (scalars or (...) arrays).

``point_dev`` is the same law at one point for the numba element kernels (Voigt D, FEBio's order); the
numpy functions are the reference the tests check it against.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ._jit import JIT, VI, VJ, kd
from .base import Law
from .tensors import I3, I4, IxI, dev, dyad, odot, scal, scal4, trace


def invariants(F: np.ndarray):
    """J (...), B̃ (..., 3, 3), Ĩ1, Ĩ2, B̃² of F."""
    J = np.linalg.det(F)
    B = F @ np.swapaxes(F, -1, -2)
    Bt = B * scal(J ** (-2.0 / 3.0))
    Bt2 = Bt @ Bt
    I1 = trace(Bt)
    I2 = 0.5 * (I1 * I1 - trace(Bt2))
    return J, Bt, I1, I2, Bt2


def energy(F: np.ndarray, c1, c2) -> np.ndarray:
    """Deviatoric strain energy W̃ per reference volume, MPa."""
    _, _, I1, I2, _ = invariants(F)
    return c1 * (I1 - 3.0) + c2 * (I2 - 3.0)


def dev_stress(F: np.ndarray, c1, c2) -> np.ndarray:
    """σ̃ (..., 3, 3), MPa."""
    J, Bt, I1, _, Bt2 = invariants(F)
    T = scal(c1 + c2 * I1) * Bt - scal(c2) * Bt2
    return scal(2.0 / J) * dev(T)


def dev_tangent(F: np.ndarray, c1, c2) -> np.ndarray:
    """𝕔̃ (..., 3,3,3,3) as FEBio 4.11 computes it."""
    J, Bt, I1, I2, Bt2 = invariants(F)
    s = dev_stress(F, c1, c2)
    c1 = np.broadcast_to(c1, J.shape)
    c2 = np.broadcast_to(c2, J.shape)
    WC = c1 * I1 + 2.0 * c2 * I2
    CWWC = 2.0 * c2 * I2
    M = scal(c2) * (scal(I1) * Bt - Bt2)
    Ib = np.broadcast_to(I3, s.shape)
    cw = (
        scal4(4.0 * c2 / J) * (dyad(Bt, Bt) - odot(Bt, Bt))
        - scal4(4.0 / (3.0 * J)) * (dyad(M, Ib) + dyad(Ib, M))
        + scal4(4.0 / (9.0 * J) * CWWC) * IxI
    )
    return -2.0 / 3.0 * (dyad(s, Ib) + dyad(Ib, s)) + scal4(4.0 / (3.0 * J) * WC) * (I4 - IxI / 3.0) + cw


@njit(**JIT)
def point_dev(F, J, c1, c2, want_D, s, D, w):
    """Add σ̃ (3×3) into s and 𝕔̃ (Voigt 6×6) into D at one point; w is (≥5, 3, 3) scratch."""
    Bt = w[0]
    Bt2 = w[1]
    sd = w[2]
    M = w[3]
    f = J ** (-2.0 / 3.0)
    for i in range(3):
        for j in range(3):
            Bt[i, j] = f * (F[i, 0] * F[j, 0] + F[i, 1] * F[j, 1] + F[i, 2] * F[j, 2])
    for i in range(3):
        for j in range(3):
            Bt2[i, j] = Bt[i, 0] * Bt[0, j] + Bt[i, 1] * Bt[1, j] + Bt[i, 2] * Bt[2, j]
    I1 = Bt[0, 0] + Bt[1, 1] + Bt[2, 2]
    I2 = 0.5 * (I1 * I1 - (Bt2[0, 0] + Bt2[1, 1] + Bt2[2, 2]))
    a = c1 + c2 * I1
    trT = (a * I1 - c2 * (Bt2[0, 0] + Bt2[1, 1] + Bt2[2, 2])) / 3.0
    for i in range(3):
        for j in range(3):
            sd[i, j] = 2.0 / J * (a * Bt[i, j] - c2 * Bt2[i, j] - trT * kd(i, j))
            s[i, j] += sd[i, j]
    if not want_D:
        return
    for i in range(3):
        for j in range(3):
            M[i, j] = c2 * (I1 * Bt[i, j] - Bt2[i, j])
    WC = c1 * I1 + 2.0 * c2 * I2
    a1 = 4.0 / (3.0 * J) * WC
    a2 = 4.0 * c2 / J
    a3 = 4.0 / (3.0 * J)
    a4 = 4.0 / (9.0 * J) * 2.0 * c2 * I2
    for I in range(6):
        i = VI[I]
        j = VJ[I]
        dij = kd(i, j)
        for L in range(I, 6):
            k = VI[L]
            l = VJ[L]
            dkl = kd(k, l)
            i4 = 0.5 * (kd(i, k) * kd(j, l) + kd(i, l) * kd(j, k))
            v = (
                -2.0 / 3.0 * (sd[i, j] * dkl + dij * sd[k, l])
                + a1 * (i4 - dij * dkl / 3.0)
                + a2 * (Bt[i, j] * Bt[k, l] - 0.5 * (Bt[i, k] * Bt[j, l] + Bt[i, l] * Bt[j, k]))
                - a3 * (M[i, j] * dkl + dij * M[k, l])
                + a4 * dij * dkl
            )
            D[I, L] += v
            if L != I:
                D[L, I] += v


@njit(**JIT)
def point_dev_tangent(a1, a2, a3, a4, Bt, M, sd, D):
    """D = 𝕔̃ (set, not added): ``point_dev``'s tangent loop with its Kronecker factors resolved, for the
    specialised tet4 law (``point.tet4_law``): the same sums wherever a factor is not an exact 0 or 1, so the
    same values. a1..a4 and the 3×3 B̃, M, σ̃ as in ``point_dev``; Voigt pairs I ≤ M: both normal,
    normal-shear, shear-shear."""
    for I in range(6):
        i = VI[I]
        j = VJ[I]
        for L in range(I, 6):
            k = VI[L]
            l = VJ[L]
            t3 = a2 * (Bt[i, j] * Bt[k, l] - 0.5 * (Bt[i, k] * Bt[j, l] + Bt[i, l] * Bt[j, k]))
            if L < 3:
                v = (-2.0 / 3.0 * (sd[i, i] + sd[k, k]) + a1 * ((1.0 if i == k else 0.0) - 1.0 / 3.0) + t3
                     - a3 * (M[i, i] + M[k, k]) + a4)
            elif I < 3:
                v = -2.0 / 3.0 * sd[k, l] + t3 - a3 * M[k, l]
            elif I == L:
                v = a1 * 0.5 + t3
            else:
                v = t3
            D[I, L] = v
            D[L, I] = v


class MooneyRivlin(Law):
    """``Mooney-Rivlin`` as a law of the numpy framework (sub-materials, parameters on load curves)."""

    uncoupled = True

    def stress_tangent(self, mp, want_c=True):
        c1, c2 = self.value("c1", mp), self.value("c2", mp)
        s = dev_stress(mp.F, c1, c2)
        return s, (dev_tangent(mp.F, c1, c2) if want_c else None)

    def energy(self, mp):
        return energy(mp.F, self.value("c1", mp), self.value("c2", mp))
