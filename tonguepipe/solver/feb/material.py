"""``<Material>``: FEBio's material types, their parameters, fibre and active-contraction properties
(``FEBioMaterialSection3``)."""

from __future__ import annotations

import numpy as np

from ..fe_model import MaterialDef
from .xml import check_attrs, children, fail, text, to_float, to_vector

MATERIAL_KINDS = {
    "mooney-rivlin": "mooney-rivlin",
    "trans iso mooney-rivlin": "trans-iso-mooney-rivlin",
    "neo-hookean": "neo-hookean",
}
MATERIAL_PARAMS = {
    "mooney-rivlin": {"c1", "c2", "k", "pressure_model", "density"},
    "trans-iso-mooney-rivlin": {"c1", "c2", "c3", "c4", "c5", "lam_max", "k", "pressure_model",
                                "density"},
    "neo-hookean": {"E", "v", "density"},
}
ACTIVE_PARAMS = {"ascl", "Tmax", "ca0", "camax", "beta", "l0", "refl"}
PRESSURE_MODELS = {"default": "default", "0": "default", "nike3d": "NIKE3D", "1": "NIKE3D",
                   "abaqus": "Abaqus", "2": "Abaqus", "abaqus (goh)": "Abaqus (GOH)",
                   "3": "Abaqus (GOH)"}


def read_section(r, ctx, el) -> None:
    for m in children(el):
        if m.tag != "material":
            raise fail(ctx, m, "unsupported Material entry")
        _material(r, ctx, m)


def _material(r, ctx, el) -> None:
    check_attrs(ctx, el, {"id", "name", "type"})
    ftype = (el.get("type") or "").strip()
    kind = MATERIAL_KINDS.get(ftype.lower())
    if kind is None:
        raise fail(ctx, el, f"unknown material type {ftype!r} "
                            f"(supported: Mooney-Rivlin, trans iso Mooney-Rivlin, neo-Hookean)")
    mat_id = int(el.get("id", len(r.materials) + 1))
    name = el.get("name") or f"Material{mat_id}"
    md = MaterialDef(mat_id=mat_id, name=name, kind=kind, params={}, sourceline=el.sourceline)
    allowed = MATERIAL_PARAMS[kind]
    for ch in children(el):
        t = ch.tag
        if t in allowed:
            if ch.get("lc") is not None:
                raise fail(ctx, ch, "a load curve on this material parameter is not supported")
            if t == "pressure_model":
                pm = PRESSURE_MODELS.get(text(ch).lower())
                if pm is None:
                    raise fail(ctx, ch, f"unknown pressure_model {text(ch)!r}")
                md.params[t] = pm  # type: ignore[assignment]
            else:
                md.params[t] = to_float(ctx, ch)
        elif t == "fiber" and kind == "trans-iso-mooney-rivlin":
            _fiber(r, ctx, ch, md)
        elif t == "active_contraction" and kind == "trans-iso-mooney-rivlin":
            _active(r, ctx, ch, md)
        else:
            raise fail(ctx, ch, f"unrecognized tag for material type {ftype!r}")
    if kind == "trans-iso-mooney-rivlin" and md.fibre is None and not md.fibre_user:
        if r.spec == "4.0":
            raise fail(ctx, el, "trans iso Mooney-Rivlin needs to have property fiber")
        md.fibre = np.array([1.0, 0.0, 0.0])
    if kind != "neo-hookean" and md.params.get("k", 0.0) <= 0:
        raise fail(ctx, el, "the bulk modulus k must be > 0")
    if name in r.materials:
        raise fail(ctx, el, f"duplicate material name {name!r}")
    r.materials[name] = md
    r.mat_by_id[mat_id] = name


def _fiber(r, ctx, el, md: MaterialDef) -> None:
    ftype = el.get("type", "vector")
    if ftype == "vector":
        vec = [c for c in children(el) if c.tag == "vector"]
        for c in children(el):
            if c.tag != "vector":
                raise fail(ctx, c, "unsupported fiber setting")
        md.fibre = to_vector(ctx, vec[0]) if vec else to_vector(ctx, el)
    elif ftype in ("user", "map"):
        for c in children(el):
            if c.tag != "map":
                raise fail(ctx, c, "unsupported fiber setting")
            r.fibre_maps[md.name or ""] = text(c)
        md.fibre_user = True
    else:
        raise fail(ctx, el, f"unsupported fiber type {ftype!r} (vector, user)")


def _active(r, ctx, el, md: MaterialDef) -> None:
    atype = el.get("type", "active_contraction")
    if atype == "active_contraction":
        md.active_uncoupled = False
    elif atype == "uncoupled active_contraction":
        md.active_uncoupled = True
    else:
        raise fail(ctx, el, f"unsupported active contraction class {atype!r}")
    md.active = {}
    for ch in children(el):
        if ch.tag not in ACTIVE_PARAMS:
            raise fail(ctx, ch, "unrecognized active_contraction parameter")
        if ch.tag == "ascl":
            md.ascl = to_float(ctx, ch)
            if ch.get("lc") is not None:
                md.ascl_lc = int(ch.get("lc"))
                r.curve_refs.append((ctx, ch, md.ascl_lc))
        else:
            if ch.get("lc") is not None:
                raise fail(ctx, ch, "only ascl may carry a load curve")
            md.active[ch.tag] = to_float(ctx, ch)
