"""The numba point law of a material: σ (3×3) and the spatial tangent D (Voigt 6×6) at one integration
point, dispatched on the law code of ``layout.KIND_CODES``; each law lives beside its numpy reference.

Uncoupled laws: σ̃ + pointwise pressure U′(J) (displacement formulation) or the element pressure p̄
(three-field: the dilatational stiffness is added by the element).
"""

from __future__ import annotations

from numba import njit

from . import layout as L
from ._jit import JIT
from .active import point_active
from .mooney_rivlin import point_dev
from .neo_hookean import point_stress_tangent
from .trans_iso import point_fibre
from .uncoupled import point_add_pressure, point_ddU, point_dU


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
