"""Guccione active contraction as FEBio 4.11 implements it (docs/design/febio-reference.md §2), reference numpy path.

Tension T(λ̃) = Tmax·ascl·E/(E + r²), E = exp(β(refl·λ̃ − l0)) − 1, r = camax/ca0; T = 0 when ascl ≤ 0 or
refl·λ̃ < l0. λ̃ = J^(-1/3)|F a0| is the deviatoric fibre stretch, a the current unit fibre.
* coupled ``active_contraction`` (FEBio's default class): σ = T a⊗a; FEBio's tangent (λ̃T′ − 2T) a⊗a⊗a⊗a,
  or with ``consistent=True`` the exact linearisation + (T − λ̃T′/3) (a⊗a)⊗I (not major-symmetric).
* ``uncoupled active_contraction``: σ = (1/J) dev(T a⊗a) with its consistent tangent.

``point_active`` is the same law at one point for the numba element kernels (Voigt D); the numpy functions
are the reference the tests check it against.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from . import layout as L
from ._jit import JIT, VI, VJ, kd
from .base import Law
from .tensors import I3, dyad, scal, scal4, sym_outer
from .trans_iso import fibre_kinematics, fibre_like_dev, point_fibre_like


def tension(lt, ascl, Tmax, ca0, camax, beta, l0, refl):
    """T and dT/dλ̃ at deviatoric stretch λ̃ (...), MPa; camax ≤ 0 means camax = ca0 (FEBio's Init)."""
    lt = np.asarray(lt, dtype=float)
    ascl = np.broadcast_to(np.asarray(ascl, dtype=float), lt.shape)
    camax = ca0 if camax <= 0.0 else camax
    r2 = (camax / ca0) ** 2
    dl = refl * lt - l0
    on = (ascl > 0.0) & (dl >= 0.0)
    E = np.where(on, np.expm1(beta * np.where(on, dl, 0.0)), 0.0)
    T = np.where(on, Tmax * ascl * E / (E + r2), 0.0)
    dT = np.where(on, Tmax * ascl * beta * refl * (E + 1.0) * r2 / (E + r2) ** 2, 0.0)
    return T, dT


def coupled(F, a0, ascl, Tmax, ca0, camax, beta, l0, refl, consistent=False):
    """σ_a = T a⊗a (..., 3, 3) and its tangent (..., 3,3,3,3)."""
    _, lt, a = fibre_kinematics(F, a0)
    T, dT = tension(lt, ascl, Tmax, ca0, camax, beta, l0, refl)
    A = sym_outer(a)
    sigma = scal(T) * A
    c = scal4(lt * dT - 2.0 * T) * dyad(A, A)
    if consistent:
        c = c + scal4(T - lt * dT / 3.0) * dyad(A, np.broadcast_to(I3, A.shape))
    return sigma, c


def uncoupled(F, a0, ascl, Tmax, ca0, camax, beta, l0, refl):
    """σ_a = (1/J) dev(T a⊗a) and its consistent tangent."""
    J, lt, a = fibre_kinematics(F, a0)
    T, dT = tension(lt, ascl, Tmax, ca0, camax, beta, l0, refl)
    return fibre_like_dev(T, lt * dT - 2.0 * T, a, J)


@njit(**JIT)
def point_active(lt, a, J, ascl, prm, want_D, s, D):
    """Add the active stress and tangent at one point, given λ̃ and the current unit fibre a."""
    dl = prm[L.REFL] * lt - prm[L.L0]
    if ascl > 0.0 and dl >= 0.0:
        T, dT = point_tension(dl, ascl, prm, point_r2(prm), True)
        if prm[L.ACTIVE_UNCOUPLED] != 0.0:
            point_fibre_like(T, lt * dT - 2.0 * T, a, J, want_D, s, D)
        else:
            for i in range(3):
                for j in range(3):
                    s[i, j] += T * a[i] * a[j]
            if want_D:
                cA = lt * dT - 2.0 * T
                cI = (T - lt * dT / 3.0) if prm[L.ACTIVE_CONSISTENT] != 0.0 else 0.0
                for I in range(6):
                    Aij = a[VI[I]] * a[VJ[I]]
                    for M in range(6):
                        D[I, M] += cA * Aij * a[VI[M]] * a[VJ[M]] + cI * Aij * kd(VI[M], VJ[M])


@njit(**JIT)
def point_r2(prm):
    """(camax / ca0)² of the material parameters ``prm``; camax ≤ 0 means camax = ca0 (FEBio's Init)."""
    camax = prm[L.CAMAX]
    if camax <= 0.0:
        camax = prm[L.CA0]
    return (camax / prm[L.CA0]) ** 2


@njit(**JIT)
def point_tension(dl, ascl, prm, r2, want_dT):
    """T and (if want_dT, else 0) dT/dλ̃ of an active fibre (``tension`` at one point), given
    dl = refl λ̃ − l0 ≥ 0, ascl > 0 and r2 = point_r2(prm)."""
    E = math.expm1(prm[L.BETA] * dl)
    T = prm[L.TMAX] * ascl * E / (E + r2)
    dT = 0.0
    if want_dT:
        dT = prm[L.TMAX] * ascl * prm[L.BETA] * prm[L.REFL] * (E + 1.0) * r2 / ((E + r2) * (E + r2))
    return T, dT


@njit(**JIT)
def point_active_tangent(cA, cI, a, D):
    """``point_active``'s coupled tangent loop with its Kronecker factor resolved (the specialised tet4 law,
    ``point.tet4_law``): D += cA (a⊗a)⊗(a⊗a) + cI (a⊗a)⊗I, the same sums, so the same values."""
    for I in range(6):
        Aij = a[VI[I]] * a[VJ[I]]
        for M in range(6):
            v = cA * Aij * a[VI[M]] * a[VJ[M]]
            if cI != 0.0 and M < 3:
                v = v + cI * Aij
            D[I, M] += v


class ActiveContraction(Law):
    """FEBio's ``active_contraction`` (coupled, the default) and ``uncoupled active_contraction`` as a
    property of trans iso Mooney-Rivlin (the laws above)."""

    def stress_tangent(self, mp, a0):
        args = [self.value(k, mp, d) for k, d in (("Tmax", 1.0), ("ca0", 1.0), ("camax", 0.0), ("beta", 0.0),
                                                   ("l0", 0.0), ("refl", 0.0))]
        ascl = np.full(mp.n, self.value("ascl", mp))
        if self.name == "uncoupled active_contraction":
            return uncoupled(mp.F, a0, ascl, *args)
        return coupled(mp.F, a0, ascl, *args)
