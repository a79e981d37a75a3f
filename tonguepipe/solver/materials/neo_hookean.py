"""Coupled neo-Hookean, FEBio's ``neo-Hookean`` (E, v), reference numpy path.

W = μ/2 (I1 − 3) − μ ln J + λ/2 (ln J)²; σ = (μ/J)(B − I) + (λ ln J / J) I;
𝕔 = (λ/J) I⊗I + (2(μ − λ ln J)/J) 𝕀. μ = E/(2(1+v)), λ = vE/((1+v)(1−2v)).

``point_stress_tangent`` is the same law at one point for the numba kernels (Voigt D).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ._jit import JIT, kd
from .base import Law
from .tensors import I3, I4, IxI, scal, scal4, trace


def lame(E: float, v: float) -> tuple[float, float]:
    """(μ, λ) from Young's modulus and Poisson's ratio."""
    return E / (2.0 * (1.0 + v)), v * E / ((1.0 + v) * (1.0 - 2.0 * v))


def energy(F, E, v):
    """W per reference volume, MPa."""
    mu, lam = lame(E, v)
    J = np.linalg.det(F)
    I1 = trace(F @ np.swapaxes(F, -1, -2))
    lnJ = np.log(J)
    return 0.5 * mu * (I1 - 3.0) - mu * lnJ + 0.5 * lam * lnJ**2


def stress_tangent(F, E, v):
    """σ (..., 3, 3) and 𝕔 (..., 3,3,3,3)."""
    mu, lam = lame(E, v)
    J = np.linalg.det(F)
    lnJ = np.log(J)
    B = F @ np.swapaxes(F, -1, -2)
    sigma = scal(mu / J) * (B - I3) + scal(lam * lnJ / J) * I3
    c = scal4(lam / J) * IxI + scal4(2.0 * (mu - lam * lnJ) / J) * I4
    return sigma, c


@njit(**JIT)
def point_stress_tangent(F, J, mu, lmb, want_D, s, D):
    """σ into s and D (Voigt 6×6) at one point (both overwritten)."""
    lnJ = math.log(J)
    for i in range(3):
        for j in range(3):
            Bij = F[i, 0] * F[j, 0] + F[i, 1] * F[j, 1] + F[i, 2] * F[j, 2]
            s[i, j] = mu / J * (Bij - kd(i, j)) + lmb * lnJ / J * kd(i, j)
    if want_D:
        m2 = 2.0 * (mu - lmb * lnJ) / J
        for I in range(3):
            for M in range(3):
                D[I, M] = lmb / J
            D[I, I] += m2
        for I in range(3, 6):
            D[I, I] = 0.5 * m2


class NeoHookean(Law):
    """``neo-Hookean`` as a law of the numpy framework."""

    def stress_tangent(self, mp, want_c=True):
        s, c = stress_tangent(mp.F, self.value("E", mp), self.value("v", mp))
        return s, (c if want_c else None)

    def energy(self, mp):
        return energy(mp.F, self.value("E", mp), self.value("v", mp))
