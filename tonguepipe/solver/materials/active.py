"""Guccione active contraction as FEBio 4.11 implements it (FEBIO.md §3b), reference numpy path.

Tension T(λ̃) = Tmax·ascl·E/(E + r²), E = exp(β(refl·λ̃ − l0)) − 1, r = camax/ca0; T = 0 when ascl ≤ 0 or
refl·λ̃ < l0. λ̃ = J^(-1/3)|F a0| is the deviatoric fibre stretch, a the current unit fibre.
* coupled ``active_contraction`` (FEBio's default class): σ = T a⊗a; FEBio's tangent (λ̃T′ − 2T) a⊗a⊗a⊗a,
  or with ``consistent=True`` the exact linearisation + (T − λ̃T′/3) (a⊗a)⊗I (not major-symmetric).
* ``uncoupled active_contraction``: σ = (1/J) dev(T a⊗a) with its consistent tangent.
"""

from __future__ import annotations

import numpy as np

from .tensors import I3, dyad, scal, scal4, sym_outer
from .trans_iso import fibre_kinematics, fibre_like_dev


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
