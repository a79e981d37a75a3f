"""``<MeshDomains>``: each ``<SolidDomain>`` binds an element part to a material and a formulation
(``FEBioMeshDomainsSection4``); spec 2.5 makes the domains from ``<Elements mat=..>`` directly."""

from __future__ import annotations

import numpy as np

from ..fe_model import DomainDef
from .xml import check_attrs, children, fail, set_name, to_bool, to_float, to_int, to_vector

FORMULATIONS = {None: "auto", "elastic-solid": "displacement", "three-field-solid": "three-field",
                "ut4-solid": "ut4"}


def read_section(r, ctx, el) -> None:
    for d in children(el):
        if d.tag != "SolidDomain":
            raise fail(ctx, d, "unsupported domain (only SolidDomain)")
        check_attrs(ctx, d, {"name", "mat", "type", "elem_type"})
        name = set_name(ctx, d)
        mat = d.get("mat")
        if mat not in r.materials:
            raise fail(ctx, d, f"unknown material {mat!r}")
        dtype = d.get("type")
        formulation = FORMULATIONS.get(dtype)
        if formulation is None:
            raise fail(ctx, d, f"unsupported domain type {dtype!r}")
        if d.get("elem_type") is not None:
            raise fail(ctx, d, f"unsupported elem_type {d.get('elem_type')!r}")
        axis = None
        options = {}           # DomainDef fields: ut4_alpha, ut4_iso_stab, pressure_lagrange
        augmentation = {}
        for ch in children(d):
            if ch.tag == "mat_axis":
                axis = mat_axis(ctx, ch)
            elif formulation == "ut4" and ch.tag == "alpha":
                options["ut4_alpha"] = ut4_alpha(ctx, ch)
            elif formulation == "ut4" and ch.tag == "iso_stab":
                options["ut4_iso_stab"] = to_bool(ctx, ch)
            elif formulation == "three-field" and ch.tag in AUGMENTATION:
                augmentation[ch.tag] = AUGMENTATION[ch.tag](ctx, ch)
            else:
                raise fail(ctx, ch, "unsupported SolidDomain setting")
        if augmentation.pop("laugon", False):
            options["pressure_lagrange"] = augmentation
        add_domain(r, ctx, d, name, mat, formulation, axis, **options)


def _count(ctx, el) -> int:
    n = to_int(ctx, el)
    if n < 0:
        raise fail(ctx, el, f"expected a count >= 0, got {n}")
    return n


#: FE3FieldElasticSolidDomain's augmented Lagrangian settings (pressure_lagrange.py): their readers
AUGMENTATION = {"laugon": to_bool, "atol": to_float, "minaug": _count, "maxaug": _count}


def ut4_alpha(ctx, el) -> float:
    """ut4-solid ``<alpha>``: the element part's weight, in [0, 1]."""
    a = to_float(ctx, el)
    if not 0.0 <= a <= 1.0:
        raise fail(ctx, el, f"UT4 alpha must be in [0, 1], got {a}")
    return a


def axes_from_a_d(a: np.ndarray, d: np.ndarray) -> np.ndarray:
    """FEBio's local axes from mat_axis vectors: e1 = a/|a|, e3 = (a×d)/|a×d|, e2 = e3×e1.

    a, d (m, 3) -> Q (m, 3, 3) with columns e1, e2, e3 (so a0 = Q @ f_local).
    """
    e1 = a / np.linalg.norm(a, axis=1, keepdims=True)
    e3 = np.cross(a, d)
    e3 /= np.linalg.norm(e3, axis=1, keepdims=True)
    e2 = np.cross(e3, e1)
    return np.stack([e1, e2, e3], axis=2)


def mat_axis(ctx, el) -> np.ndarray:
    """``<mat_axis type="vector"><a>..</a><d>..</d></mat_axis>`` -> Q (3, 3)."""
    if el.get("type", "vector") != "vector":
        raise fail(ctx, el, f"unsupported mat_axis type {el.get('type')!r}")
    a = d = None
    for ch in children(el):
        if ch.tag == "a":
            a = to_vector(ctx, ch)
        elif ch.tag == "d":
            d = to_vector(ctx, ch)
        else:
            raise fail(ctx, ch, "unsupported mat_axis entry")
    if a is None or d is None:
        raise fail(ctx, el, "mat_axis needs <a> and <d>")
    return axes_from_a_d(a[None, :], d[None, :])[0]


def material_by_id(r, ctx, el, mat) -> str:
    if mat is None:
        raise fail(ctx, el, "missing mat attribute")
    try:
        return r.mat_by_id[int(mat)]
    except (KeyError, ValueError):
        raise fail(ctx, el, f"unknown material {mat!r}") from None


def add_domain(r, ctx, el, name, mat, formulation, axis, **options) -> None:
    part = r.parts.get(name)
    if part is None:
        raise fail(ctx, el, f"no Elements part named {name!r}")
    if formulation == "ut4" and part["type"] != "tet4":
        raise fail(ctx, el, f"UT4 needs tet4 elements, part {name!r} is {part['type']}")
    if any(dd.name == name for dd in r.domains):
        raise fail(ctx, el, f"duplicate domain {name!r}")
    conn = np.empty_like(part["conn_ids"])
    flat = part["conn_ids"].ravel()
    try:
        conn.ravel()[:] = [r.node_index[i] for i in flat.tolist()]
    except KeyError as exc:
        raise fail(part["ctx"], part["el"], f"element refers to missing node {exc.args[0]}") from None
    r.domains.append(DomainDef(name=name, elem_type=part["type"], conn=conn, elem_ids=part["ids"],
                               material=mat, formulation=formulation, uniform_axis=axis, **options))
