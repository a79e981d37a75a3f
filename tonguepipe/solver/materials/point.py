"""The numba point law of a material: σ (3×3) and the spatial tangent D (Voigt 6×6) at one integration
point, dispatched on the law code of ``layout.KIND_CODES``; each law lives beside its numpy reference.

Uncoupled laws: σ̃ + pointwise pressure U′(J) (displacement formulation) or the element pressure p̄
(three-field: the dilatational stiffness is added by the element).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from . import layout as L
from ._jit import JIT, sym3
from .active import point_active, point_active_tangent, point_r2, point_tension
from .mooney_rivlin import point_dev, point_dev_tangent
from .neo_hookean import point_stress_tangent
from .trans_iso import point_c6, point_fibre, point_fibre_like_tangent, point_s_cn
from .uncoupled import point_add_pressure, point_ddU, point_dU, point_pressure_tangent


@njit(**JIT)
def material(F, J, a0, ascl, kind, prm, three_field, pbar, want_D, s, D, w, av):
    """σ into s and D at one point; pbar is the element pressure of the three-field formulation."""
    s[:, :] = 0.0
    if want_D:
        D[:, :] = 0.0
    if kind == L.NEO_HOOKEAN:
        point_stress_tangent(F, J, prm[L.MU], prm[L.LAMBDA], want_D, s, D)
        return
    point_dev(F, J, prm[L.C1], prm[L.C2], want_D, s, D, w)
    if kind == L.TRANS_ISO_MOONEY_RIVLIN:
        lt = point_fibre(F, J, a0, prm, want_D, s, D, av)
        if prm[L.HAS_ACTIVE] != 0.0:
            point_active(lt, av, J, ascl, prm, want_D, s, D)
    pm = int(prm[L.PRESSURE_MODEL])
    if three_field:
        point_add_pressure(pbar, 0.0, want_D, s, D)
    else:
        point_add_pressure(point_dU(J, prm[L.K], pm), J * point_ddU(J, prm[L.K], pm), want_D, s, D)


@njit(inline="always", **JIT)
def tet4_scratch():
    """The work arrays of ``tet4_law``'s callers: s, D and its scratch Bm, Mm, Sd, av (overwritten before use)."""
    return (np.empty((3, 3)), np.empty((6, 6)), np.empty((3, 3)), np.empty((3, 3)), np.empty((3, 3)),
            np.empty(3))


@njit(inline="always", **JIT)
def _add_fibre_dev(s00, s11, s22, s01, s02, s12, s10, s20, s21, t, vx, vy, vz):
    """σ + t dev(a⊗a) by components (a = (vx, vy, vz)): ``trans_iso.point_fibre_like``'s stress, written out."""
    return (s00 + t * (vx * vx - 1.0 / 3.0), s11 + t * (vy * vy - 1.0 / 3.0), s22 + t * (vz * vz - 1.0 / 3.0),
            s01 + t * (vx * vy), s02 + t * (vx * vz), s12 + t * (vy * vz),
            s10 + t * (vy * vx), s20 + t * (vz * vx), s21 + t * (vz * vy))


@njit(**JIT)
def tet4_constants(prm):
    """(c6, r²) of a material for ``tet4_law``, computed once per domain (``trans_iso.point_c6``,
    ``active.point_r2``)."""
    return point_c6(prm), point_r2(prm)


@njit(**JIT)
def tet4_law(F, J, a0, e, asc, kind, prm, c6, r2, want_D, s, D, Bm, Mm, Sd, av):
    """σ into s (and D) of Mooney-Rivlin or trans iso Mooney-Rivlin with its active contraction (ascl asc),
    displacement formulation, at the point of tet4 element e (the specialised kernel ``kernels._tet4_serial``):
    ``material`` written out for this case, with the same operations in the same order, so the same values (only the terms that the
    generic loops multiply by a Kronecker zero, or by one, are left out: x·0 + y = y, x·1 = x). c6 (the
    fibre's) and r² (the active contraction's) are constants of the material (``tet4_constants``). Bm, Mm, Sd (3×3), av (3):
    scratch for the tangent (B̃, M, σ̃ and the current unit fibre)."""
    c1 = prm[L.C1]
    c2 = prm[L.C2]
    f = J ** (-2.0 / 3.0)
    F00, F01, F02 = F[0, 0], F[0, 1], F[0, 2]
    F10, F11, F12 = F[1, 0], F[1, 1], F[1, 2]
    F20, F21, F22 = F[2, 0], F[2, 1], F[2, 2]
    # Mooney-Rivlin (mooney_rivlin.point_dev): B̃ = J^(-2/3) F Fᵀ and B̃², symmetric bit for bit
    B00 = f * (F00 * F00 + F01 * F01 + F02 * F02)
    B01 = f * (F00 * F10 + F01 * F11 + F02 * F12)
    B02 = f * (F00 * F20 + F01 * F21 + F02 * F22)
    B11 = f * (F10 * F10 + F11 * F11 + F12 * F12)
    B12 = f * (F10 * F20 + F11 * F21 + F12 * F22)
    B22 = f * (F20 * F20 + F21 * F21 + F22 * F22)
    Q00 = B00 * B00 + B01 * B01 + B02 * B02
    Q01 = B00 * B01 + B01 * B11 + B02 * B12
    Q02 = B00 * B02 + B01 * B12 + B02 * B22
    Q11 = B01 * B01 + B11 * B11 + B12 * B12
    Q12 = B01 * B02 + B11 * B12 + B12 * B22
    Q22 = B02 * B02 + B12 * B12 + B22 * B22
    I1 = B00 + B11 + B22
    trQ = Q00 + Q11 + Q22
    a = c1 + c2 * I1
    trT = (a * I1 - c2 * trQ) / 3.0
    r = 2.0 / J
    d00 = r * (a * B00 - c2 * Q00 - trT)
    d11 = r * (a * B11 - c2 * Q11 - trT)
    d22 = r * (a * B22 - c2 * Q22 - trT)
    d01 = r * (a * B01 - c2 * Q01)
    d02 = r * (a * B02 - c2 * Q02)
    d12 = r * (a * B12 - c2 * Q12)
    s00, s11, s22, s01, s02, s12 = d00, d11, d22, d01, d02, d12
    s10, s20, s21 = d01, d02, d12
    if want_D:
        sym3(Bm, B00, B11, B22, B01, B02, B12)
        sym3(Sd, d00, d11, d22, d01, d02, d12)
        sym3(Mm, c2 * (I1 * B00 - Q00), c2 * (I1 * B11 - Q11), c2 * (I1 * B22 - Q22), c2 * (I1 * B01 - Q01),
              c2 * (I1 * B02 - Q02), c2 * (I1 * B12 - Q12))
        I2 = 0.5 * (I1 * I1 - trQ)
        WC = c1 * I1 + 2.0 * c2 * I2
        point_dev_tangent(4.0 / (3.0 * J) * WC, 4.0 * c2 / J, 4.0 / (3.0 * J), 4.0 / (9.0 * J) * 2.0 * c2 * I2,
                    Bm, Mm, Sd, D)
    if kind == L.TRANS_ISO_MOONEY_RIVLIN:
        b0 = a0[e, 0]
        b1 = a0[e, 1]
        b2 = a0[e, 2]
        vx = F00 * b0 + F01 * b1 + F02 * b2
        vy = F10 * b0 + F11 * b1 + F12 * b2
        vz = F20 * b0 + F21 * b1 + F22 * b2
        lam = math.sqrt(vx * vx + vy * vy + vz * vz)
        vx = vx / lam
        vy = vy / lam
        vz = vz / lam
        av[0] = vx
        av[1] = vy
        av[2] = vz
        lt = J ** (-1.0 / 3.0) * lam
        if lt >= 1.0:       # passive fibre (trans_iso.point_fibre)
            sf, cn = point_s_cn(lt, prm, c6)
            s00, s11, s22, s01, s02, s12, s10, s20, s21 = _add_fibre_dev(
                s00, s11, s22, s01, s02, s12, s10, s20, s21, sf / J, vx, vy, vz)
            if want_D:
                point_fibre_like_tangent(sf, cn, av, J, D)
        dl = prm[L.REFL] * lt - prm[L.L0]
        if prm[L.HAS_ACTIVE] != 0.0 and asc > 0.0 and dl >= 0.0:   # active.point_active
            T, dT = point_tension(dl, asc, prm, r2, want_D)
            if prm[L.ACTIVE_UNCOUPLED] != 0.0:
                s00, s11, s22, s01, s02, s12, s10, s20, s21 = _add_fibre_dev(
                    s00, s11, s22, s01, s02, s12, s10, s20, s21, T / J, vx, vy, vz)
                if want_D:
                    point_fibre_like_tangent(T, lt * dT - 2.0 * T, av, J, D)
            else:
                s00 += T * vx * vx
                s01 += T * vx * vy
                s02 += T * vx * vz
                s10 += T * vy * vx
                s11 += T * vy * vy
                s12 += T * vy * vz
                s20 += T * vz * vx
                s21 += T * vz * vy
                s22 += T * vz * vz
                if want_D:
                    cI = (T - lt * dT / 3.0) if prm[L.ACTIVE_CONSISTENT] != 0.0 else 0.0
                    point_active_tangent(lt * dT - 2.0 * T, cI, av, D)
    pm = int(prm[L.PRESSURE_MODEL])
    p = point_dU(J, prm[L.K], pm)
    s[0, 0] = s00 + p
    s[0, 1] = s01
    s[0, 2] = s02
    s[1, 0] = s10
    s[1, 1] = s11 + p
    s[1, 2] = s12
    s[2, 0] = s20
    s[2, 1] = s21
    s[2, 2] = s22 + p
    if want_D:      # uncoupled.point_add_pressure
        point_pressure_tangent(p, J * point_ddU(J, prm[L.K], pm), D)
