"""The parameter vector the numba point laws read: one float64 array per material, slots named here.

The slots, their order and which law fills which come from the registry (``registry.Kernel`` of each fast
law, in law-code order, then the active contraction's), so a law's parameters have one table. The kernels
index the vector with the module constants below (numba freezes module-level ints at compile time, so a
named slot costs nothing). ``pack(spec, c3eff)`` fills it from a ``mechanics.MaterialSpec``; every slot a
law does not fill stays 0.
"""

from __future__ import annotations

import numpy as np

from . import registry

#: the fast path's laws, kind -> registry class (law-code order), and its active contraction
LAWS = registry.kernel_laws()
ACTIVE = registry.CLASSES["active_contraction"].kernel

#: slots whose value is not a parameter of the same name: name -> (spec, c3eff) -> value
#: (c3 after FEBio's c3 = 0 rule, the neo-Hookean Lamé constants, FEBio's pressure model by number, and the
#: active contraction's switches)
DERIVED = {
    "pressure_model": lambda spec, c3eff: _pressure_model_code(spec.pressure_model),
    "c3": lambda spec, c3eff: c3eff,
    "mu": lambda spec, c3eff: _lame(spec.E, spec.v)[0],
    "lambda": lambda spec, c3eff: _lame(spec.E, spec.v)[1],
    "has_active": lambda act, c3eff: 1.0,
    "uncoupled": lambda act, c3eff: float(bool(act.uncoupled)),           # "uncoupled active_contraction"
    "consistent_tangent": lambda act, c3eff: float(bool(act.consistent_tangent)),   # exact, non-symmetric
}


def _slot_table() -> dict[str, int]:
    """name -> index: the fast laws' slots in law-code order, then the active contraction's, each once."""
    slots: dict[str, int] = {}
    for info in [*LAWS.values(), registry.CLASSES["active_contraction"]]:
        for name in info.kernel.slots:
            if name not in info.params and name not in DERIVED:
                raise ValueError(f"registry: fast-path slot {name!r} of {info.name!r} is neither a parameter "
                                 "of the class nor a derived value (layout.DERIVED)")
            slots.setdefault(name, len(slots))
    return slots


SLOTS = _slot_table()
SIZE = len(SLOTS)


def _at(*names: str) -> tuple[int, ...]:
    return tuple(SLOTS[n] for n in names)


# uncoupled laws (Mooney-Rivlin, trans iso Mooney-Rivlin): docs/design/febio-reference.md §1; the pressure
# model is uncoupled.pressure_model_code
C1, C2, K, PRESSURE_MODEL = _at("c1", "c2", "k", "pressure_model")
# passive exp-linear fibre of trans iso Mooney-Rivlin (c3 after FEBio's c3 = 0 rule)
C3, C4, C5, LAM_MAX = _at("c3", "c4", "c5", "lam_max")
# neo-Hookean Lamé constants
MU, LAMBDA = _at("mu", "lambda")
# Guccione active contraction (docs/design/febio-reference.md §2); ACTIVE_UNCOUPLED 1: "uncoupled
# active_contraction", (1/J) dev(T a⊗a); ACTIVE_CONSISTENT 1: the exact (non-symmetric) tangent of the coupled class
HAS_ACTIVE, TMAX, CA0, CAMAX, BETA, L0, REFL = _at("has_active", "Tmax", "ca0", "camax", "beta", "l0", "refl")
ACTIVE_UNCOUPLED, ACTIVE_CONSISTENT = _at("uncoupled", "consistent_tangent")

#: law codes of the point dispatcher (materials.point.material)
KIND_CODES = {kind: info.kernel.code for kind, info in LAWS.items()}
MOONEY_RIVLIN = KIND_CODES["mooney-rivlin"]
TRANS_ISO_MOONEY_RIVLIN = KIND_CODES["trans-iso-mooney-rivlin"]
NEO_HOOKEAN = KIND_CODES["neo-hookean"]
#: kinds of FEBio's uncoupled materials (W = W̃(C̃) + U(J)), and those with a fibre (and active contraction)
UNCOUPLED_KINDS = tuple(kind for kind, info in LAWS.items() if info.category == "uncoupled")
FIBRE_KINDS = tuple(kind for kind, info in LAWS.items() if "fiber" in info.props)
ACTIVE_KINDS = tuple(kind for kind, info in LAWS.items() if "active_contraction" in info.props)


def _pressure_model_code(name) -> int:
    from .uncoupled import pressure_model_code

    return pressure_model_code(name)


def _lame(E: float, v: float) -> tuple[float, float]:
    from .neo_hookean import lame

    return lame(E, v)


def _fill(prm: np.ndarray, slots: tuple[str, ...], source, c3eff: float) -> None:
    for name in slots:
        prm[SLOTS[name]] = DERIVED[name](source, c3eff) if name in DERIVED else getattr(source, name)


def pack(spec, c3eff: float) -> tuple[int, np.ndarray]:
    """(law code, parameter vector) of a MaterialSpec; c3eff is FEBio's effective c3."""
    law = LAWS[spec.kind].kernel
    prm = np.zeros(SIZE)
    _fill(prm, law.slots, spec, c3eff)
    if spec.active is not None and spec.kind in ACTIVE_KINDS:
        _fill(prm, ACTIVE.slots, spec.active, c3eff)
    return law.code, prm
