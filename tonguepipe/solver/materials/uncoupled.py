"""Volumetric energies U(J) of FEBio's uncoupled framework (docs/design/febio-reference.md §1) and the pressure terms.

W = W̃(C̃) + U(J); σ = p I + σ̃ with p = U′(J); 𝕔 = 𝕔̃ + p (I⊗I − 2𝕀) + J U″(J) I⊗I.
``pressure_model`` is FEBio's enum, by name or number: 0 "default" K/2 (ln J)², 1 "NIKE3D",
2 "Abaqus", 3 "Abaqus (GOH)". All functions take J (...) and K (MPa) and are vectorised.

``point_dU``, ``point_ddU`` and ``point_add_pressure`` are the same at one point for the numba kernels.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ._jit import JIT
from .tensors import I3, I4, IxI, scal, scal4

PRESSURE_MODELS = {"default": 0, "nike3d": 1, "abaqus": 2, "abaqus (goh)": 3, "abaqus(goh)": 3}


def pressure_model_code(name: str | int) -> int:
    """FEBio's pressure_model by name (case-insensitive) or number -> 0..3; ValueError if unknown."""
    if isinstance(name, int | np.integer):
        code = int(name)
    else:
        text = str(name).strip().lower()
        code = int(text) if text.isdigit() else PRESSURE_MODELS.get(text, -1)
    if code not in (0, 1, 2, 3):
        raise ValueError(f"unknown pressure_model {name!r} (default, NIKE3D, Abaqus, Abaqus (GOH))")
    return code


def U(J, K, model: int = 0):
    """Volumetric energy U(J), MPa."""
    J = np.asarray(J, dtype=float)
    if model == 0:
        return 0.5 * K * np.log(J) ** 2
    if model in (1,):
        return 0.25 * K * (J * J - 2.0 * np.log(J) - 1.0)
    if model == 2:
        return 0.5 * K * (J - 1.0) ** 2
    return 0.5 * K * ((J * J - 1.0) / 2.0 - np.log(J))


def dU(J, K, model: int = 0):
    """p = U′(J), MPa."""
    J = np.asarray(J, dtype=float)
    if model == 0:
        return K * np.log(J) / J
    if model in (1, 3):
        return 0.5 * K * (J - 1.0 / J)
    return K * (J - 1.0)


def ddU(J, K, model: int = 0):
    """U″(J), MPa."""
    J = np.asarray(J, dtype=float)
    if model == 0:
        return K * (1.0 - np.log(J)) / (J * J)
    if model in (1, 3):
        return 0.5 * K * (1.0 + 1.0 / (J * J))
    return K * np.ones_like(J)


def add_pressure(sigma_dev, c_dev, J, K, model: int = 0):
    """Total σ (..., 3, 3) and 𝕔 (..., 3,3,3,3) of the displacement formulation from the deviatoric parts."""
    p = dU(J, K, model)
    sigma = sigma_dev + scal(p) * I3
    c = c_dev + scal4(p) * (IxI - 2.0 * I4) + scal4(J * ddU(J, K, model)) * IxI
    return sigma, c


@njit(**JIT)
def point_dU(J, K, pm):
    """p = U′(J) at one point (pm = pressure model code)."""
    if pm == 0:
        return K * math.log(J) / J
    if pm == 1 or pm == 3:
        return 0.5 * K * (J - 1.0 / J)
    return K * (J - 1.0)


@njit(**JIT)
def point_ddU(J, K, pm):
    """U″(J) at one point."""
    if pm == 0:
        return K * (1.0 - math.log(J)) / (J * J)
    if pm == 1 or pm == 3:
        return 0.5 * K * (1.0 + 1.0 / (J * J))
    return K


@njit(**JIT)
def point_add_pressure(p, Jupp, want_D, s, D):
    """σ += p I; 𝕔 += p (I⊗I − 2𝕀) + Jupp I⊗I (Voigt D)."""
    for i in range(3):
        s[i, i] += p
    if want_D:
        point_pressure_tangent(p, Jupp, D)


@njit(**JIT)
def point_pressure_tangent(p, Jupp, D):
    """𝕔 += p (I⊗I − 2𝕀) + Jupp I⊗I (Voigt D)."""
    for I in range(3):
        for M in range(3):
            D[I, M] += p + Jupp
        D[I, I] -= 2.0 * p
    for I in range(3, 6):
        D[I, I] -= p
