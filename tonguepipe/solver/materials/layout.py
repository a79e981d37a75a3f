"""The parameter vector the numba point laws read: one float64 array per material, slots named here.

The kernels index it with these module constants (numba freezes module-level ints at compile time, so a
named slot costs nothing). ``pack(spec, c3eff)`` fills it from a ``mechanics.MaterialSpec``; every slot a
law does not use stays 0.
"""

from __future__ import annotations

import numpy as np

# uncoupled laws (Mooney-Rivlin, trans iso Mooney-Rivlin): docs/design/febio-reference.md §1
C1 = 0
C2 = 1
K = 2
PRESSURE_MODEL = 3          # uncoupled.pressure_model_code
# passive exp-linear fibre of trans iso Mooney-Rivlin (c3 after FEBio's c3 = 0 rule)
C3 = 4
C4 = 5
C5 = 6
LAM_MAX = 7
# neo-Hookean Lamé constants
MU = 8
LAMBDA = 9
# Guccione active contraction (docs/design/febio-reference.md §2)
HAS_ACTIVE = 10
TMAX = 11
CA0 = 12
CAMAX = 13
BETA = 14
L0 = 15
REFL = 16
ACTIVE_UNCOUPLED = 17       # 1: "uncoupled active_contraction", (1/J) dev(T a⊗a)
ACTIVE_CONSISTENT = 18      # 1: the exact (non-symmetric) tangent of the coupled class
SIZE = 19

#: law codes of the point dispatcher (materials.point.material)
KIND_CODES = {"mooney-rivlin": 0, "trans-iso-mooney-rivlin": 1, "neo-hookean": 2}


def pack(spec, c3eff: float) -> tuple[int, np.ndarray]:
    """(law code, parameter vector) of a MaterialSpec; c3eff is FEBio's effective c3."""
    from . import neo_hookean, uncoupled

    prm = np.zeros(SIZE)
    prm[C1], prm[C2], prm[K] = spec.c1, spec.c2, spec.k
    if spec.kind != "neo-hookean":
        prm[PRESSURE_MODEL] = uncoupled.pressure_model_code(spec.pressure_model)
    prm[C3], prm[C4], prm[C5], prm[LAM_MAX] = c3eff, spec.c4, spec.c5, spec.lam_max
    if spec.kind == "neo-hookean":
        prm[MU], prm[LAMBDA] = neo_hookean.lame(spec.E, spec.v)
    act = spec.active
    if act is not None and spec.kind == "trans-iso-mooney-rivlin":
        prm[HAS_ACTIVE] = 1.0
        prm[TMAX], prm[CA0], prm[CAMAX] = act.Tmax, act.ca0, act.camax
        prm[BETA], prm[L0], prm[REFL] = act.beta, act.l0, act.refl
        prm[ACTIVE_UNCOUPLED] = float(bool(act.uncoupled))
        prm[ACTIVE_CONSISTENT] = float(bool(act.consistent_tangent))
    return KIND_CODES[spec.kind], prm
