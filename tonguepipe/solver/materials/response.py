"""Material response dispatch of the reference (numpy) path: spec + F -> Cauchy stress and spatial tangent.

``spec`` is any object with the fields of ``mechanics.MaterialSpec`` (kind, c1, c2, k, pressure_model, c3, c4,
c5, lam_max, E, v, active). Shapes: F (N, 3, 3), a0 (N, 3) unit reference fibres (or None), ascl (N,).
"""

from __future__ import annotations

import numpy as np

from . import active, layout, mooney_rivlin, neo_hookean, trans_iso, uncoupled

UNCOUPLED_KINDS = layout.UNCOUPLED_KINDS    # the registry's fast-path laws (registry.Kernel)
KINDS = tuple(layout.KIND_CODES)


def is_uncoupled(spec) -> bool:
    """True for FEBio's uncoupled materials (W = W̃(C̃) + U(J))."""
    return spec.kind in UNCOUPLED_KINDS


def deviatoric(spec, F, a0=None, ascl=0.0, *, tangent: bool = True):
    """σ̃ and 𝕔̃ of an uncoupled material: MR + passive fibre + active (coupled or uncoupled class)."""
    sigma = mooney_rivlin.dev_stress(F, spec.c1, spec.c2)
    c = mooney_rivlin.dev_tangent(F, spec.c1, spec.c2) if tangent else None
    if spec.kind == "trans-iso-mooney-rivlin":
        if a0 is None:
            raise ValueError("trans-iso-mooney-rivlin needs fibres")
        a0 = np.broadcast_to(a0, F.shape[:-1])
        c3 = trans_iso.effective_c3(spec.c3, spec.c4, spec.c5, spec.lam_max)
        sf, cf = trans_iso.fibre_dev(F, a0, c3, spec.c4, spec.c5, spec.lam_max)
        sigma = sigma + sf
        if tangent:
            c = c + cf
        act = spec.active
        if act is not None:
            ascl = np.broadcast_to(np.asarray(ascl, dtype=float), F.shape[:-2])
            args = (act.Tmax, act.ca0, act.camax, act.beta, act.l0, act.refl)
            if act.uncoupled:
                sa, ca = active.uncoupled(F, a0, ascl, *args)
            else:
                sa, ca = active.coupled(F, a0, ascl, *args, consistent=act.consistent_tangent)
            sigma = sigma + sa
            if tangent:
                c = c + ca
    return sigma, c


def total(spec, F, a0=None, ascl=0.0, *, tangent: bool = True):
    """σ and 𝕔 of the displacement formulation (pointwise pressure for uncoupled materials)."""
    if spec.kind == "neo-hookean":
        sigma, c = neo_hookean.stress_tangent(F, spec.E, spec.v)
        return sigma, (c if tangent else None)
    if spec.kind not in UNCOUPLED_KINDS:
        raise ValueError(f"unknown material kind {spec.kind!r}")
    sd, cd = deviatoric(spec, F, a0, ascl, tangent=tangent)
    J = np.linalg.det(F)
    model = uncoupled.pressure_model_code(spec.pressure_model)
    if not tangent:
        return sd + uncoupled.dU(J, spec.k, model)[..., None, None] * np.eye(3), None
    return uncoupled.add_pressure(sd, cd, J, spec.k, model)
