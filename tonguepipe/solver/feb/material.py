"""``<Material>``: any registered FEBio material, read generically from the class registry
(``materials/registry.py``) as FEBio's ``FEBioMaterialSection3`` reads any class through its parameter
list: parameters (with ``lc`` load curves, checked against FEBio's admissible ranges) and properties (nested
materials, ``fiber`` and ``mat_axis`` valuators, active contraction, ...), recursively.

The three laws of the tongue model (Mooney-Rivlin, trans iso Mooney-Rivlin with a constant or mapped fibre,
neo-Hookean) with constant parameters also fill the fields of the numba fast path (``MaterialDef.kind``,
``params``, ``fibre``, ``active``); every other material is ``kind="law"`` and is built from its tree.
"""

from __future__ import annotations

import numpy as np

from ..fe_model import MappedValue, MaterialDef, MatNode
from ..materials import registry
from ..materials.layout import FIBRE_KINDS
from .xml import (
    check_attrs,
    children,
    fail,
    nearest,
    text,
    to_bool,
    to_float,
    to_id,
    to_int,
    to_vector,
    where,
)

#: FECore's scalar valuators a parameter may be given as: a constant, or type="map" (named ElementData)
#: where FEBio allows it (features.py checks febiomech.json against this)
SCALAR_VALUATORS = ("const", "map")

# Admissibility beyond FEBio's declared ranges (FEBio would start such a run and fail or give nonsense):
# the Mooney-Rivlin matrix needs a positive initial shear modulus 2(c1 + c2).
ADMISSIBLE = {
    "Mooney-Rivlin": (lambda p: p.get("c1", 0.0) + p.get("c2", 0.0) > 0, "c1 + c2 must be > 0 (the initial "
                      "shear modulus is 2(c1 + c2))"),
    "trans iso Mooney-Rivlin": (lambda p: p.get("c1", 0.0) + p.get("c2", 0.0) > 0, "c1 + c2 must be > 0 (the "
                                "initial shear modulus is 2(c1 + c2))"),
    # FEDamageMooneyRivlin::Validate
    "damage Mooney-Rivlin": (lambda p: p.get("c1", 0.0) + p.get("c2", 0.0) > 0, "c1 + c2 must be a positive number"),
}
TONGUE_KINDS = {info.name: kind for kind, info in registry.kernel_laws().items()}   # FEBio type -> fast kind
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
    ci = _lookup(ftype, ("elastic", "uncoupled", "rigid"))
    if ci is None:
        raise fail(ctx, el, f"unknown material type {ftype!r}"
                   + nearest(ftype, registry.known("elastic") + registry.known("uncoupled")))
    mat_id = to_id(ctx, el, el.get("id", str(len(r.materials) + 1)), "material id")
    name = el.get("name") or f"Material{mat_id}"
    node = read_node(r, ctx, el, ci)
    if ci.category == "uncoupled" and not registry.bulk_modulus(node) > 0:
        raise fail(ctx, el, "the bulk modulus k must be > 0")
    md = MaterialDef(mat_id=mat_id, name=name, kind="rigid" if ci.category == "rigid" else "law", params={},
                     sourceline=el.sourceline, tree=node)
    _tongue_fields(r, md, node)
    if name in r.materials:
        raise fail(ctx, el, f"duplicate material name {name!r}")
    r.materials[name] = md
    r.mat_by_id[mat_id] = name


def _lookup(type_name: str, categories) -> registry.ClassInfo | None:
    if "mat3" in categories:
        params = registry.MAT3.get(type_name)
        return None if params is None else registry.ClassInfo(type_name, "mat3", "valuators:Mat3", params)
    return registry.info(type_name, tuple(categories))


def read_node(r, ctx, el, ci: registry.ClassInfo) -> MatNode:
    """One registered class at ``el``: its parameters and (recursively) its properties."""
    node = MatNode(type=ci.name, tag=el.tag, where=where(ctx, el), category=ci.category)
    for ch in children(el):
        t = ch.tag
        if t in ci.params:
            if t in node.params:
                raise fail(ctx, ch, f"parameter {t!r} given twice")
            node.params[t] = _param(r, ctx, ch, ci.params[t])
        elif t == "add_param" and ci.name in registry.USER_PARAMS:
            name = _user_param(ctx, ch, ci, node)
            node.params[name] = (to_float(ctx, ch), r.lc_attr(ctx, ch))
        elif t in ci.props:
            prop = ci.props[t]
            sub_type = ch.get("type") or prop.default_type or t
            sub = _lookup(sub_type, prop.categories)
            if sub is None:
                raise fail(ctx, ch, f"unsupported {t} type {sub_type!r} of material type {ci.name!r}"
                           + nearest(sub_type, [n for c in prop.categories
                                             for n in (registry.MAT3 if c == "mat3" else registry.known(c))]))
            check_attrs(ctx, ch, {"type", "name", "id"})
            if t in node.props and not prop.many:
                raise fail(ctx, ch, f"property {t!r} given twice")
            sub_node = read_node(r, ctx, ch, sub)
            if sub.category in ("vec3", "mat3") and not children(ch) and text(ch) and sub.name == "vector":
                # spec 2.5 and older decks: <fiber type="vector">1,0,0</fiber>
                sub_node.params["vector"] = (tuple(to_vector(ctx, ch)), None)
            node.props.setdefault(t, []).append(sub_node)
        else:
            raise fail(ctx, ch, f"unrecognized tag for material type {ci.name!r}")
    for t, prm in ci.params.items():      # FEBio validates every parameter, given or default
        if t not in node.params and prm.kind in ("float", "int"):
            bad = prm.check(prm.default)
            if bad is not None:
                raise fail(ctx, el, f"{ci.name} needs parameter {t} ({t} must be {bad}; FEBio's default is "
                                    f"{prm.default:g})")
    for name in registry.GLOBAL_CONSTANTS.get(ci.name, ()):     # FEBio's GetGlobalConstant, checked in Init
        value = r.constants.get(name, 0.0)
        if not value > 0:
            raise fail(ctx, el, f"{ci.name} needs a positive global constant {name} in the Globals section "
                                f"(<Constants><{name}>)")
        node.params[name] = (value, None)
    rule = ADMISSIBLE.get(ci.name)
    if rule is not None:
        values = {k: v for k, (v, _) in node.params.items() if isinstance(v, (int, float))}
        if not rule[0](values):
            raise fail(ctx, el, f"{ci.name}: {rule[1]}")
    for t, prop in ci.props.items():
        if prop.required and t not in node.props:
            if t == "fiber" and r.spec == "2.5":        # spec 2.5: the fibre defaults to the x axis
                node.props[t] = [MatNode(type="vector", tag="fiber", where=node.where,
                                         params={"vector": ((1.0, 0.0, 0.0), None)})]
                continue
            raise fail(ctx, el, f"{ci.name} needs to have property {t}")
    return node


def _user_param(ctx, el, ci: registry.ClassInfo, node: MatNode) -> str:
    """The name of a user parameter ``<add_param name="...">`` (FEBio's FE_PARAM_USER: a new name)."""
    check_attrs(ctx, el, {"name", "lc"})
    name = (el.get("name") or "").strip()
    if not name.isidentifier():
        raise fail(ctx, el, f"add_param needs a name that can be used in W, got {name!r}")
    if name in ci.params or name in node.params:
        raise fail(ctx, el, f"add_param: parameter {name!r} exists already")
    return name


def _param(r, ctx, el, p: registry.Param):
    """(value, lc) of one parameter element, checked against FEBio's range."""
    if el.get("type") == "map" and p.mapped:     # named ElementData, checked when the domains are known
        check_attrs(ctx, el, {"type"})
        if not text(el):
            raise fail(ctx, el, "type=\"map\" needs the name of an ElementData")
        r.param_maps.append((ctx, el, text(el)))
        return MappedValue(text(el)), None
    if el.get("type") is not None:
        raise fail(ctx, el, f"parameter of type {el.get('type')!r} (mapped or math values) is not supported"
                            + ("" if el.get("type") != "map" else f" for {el.tag}"))
    check_attrs(ctx, el, {"lc"} if p.curve else set())
    lc = r.lc_attr(ctx, el)
    if p.kind == "float":
        v = to_float(ctx, el)
    elif p.kind == "int":
        v = to_int(ctx, el)
    elif p.kind == "bool":
        v = to_bool(ctx, el)
    elif p.kind == "enum":
        v = PRESSURE_MODELS.get(text(el).lower()) if p.enums == registry.PRESSURE_MODELS else next(
            (e for e in p.enums if e.lower() == text(el).lower()), None)
        if v is None:
            raise fail(ctx, el, f"unknown {el.tag} {text(el)!r} (one of: {', '.join(p.enums)})")
    elif p.kind == "vec3":
        v = tuple(to_vector(ctx, el))
    elif p.kind == "vec2":          # FEBio's double[2] parameters (ADD_PARAMETER(m_w, 2, "w"))
        v = tuple(to_vector(ctx, el, 2))
    elif p.kind == "mat3":          # FEBio's mat3d: 9 numbers, row by row
        v = tuple(to_vector(ctx, el, 9))
    elif p.kind == "mat3ds":        # FEBio's mat3ds: 6 numbers xx, yy, zz, xy, yz, xz (FEFileSection::value)
        v = tuple(to_vector(ctx, el, 6))
    elif p.kind == "points":      # <points><pt>x,y</pt>...</points>, sorted by x
        pts = []
        for pt in children(el):
            if pt.tag != "pt":
                raise fail(ctx, pt, "unsupported points entry (pt)")
            pts.append(tuple(to_vector(ctx, pt, 2)))
        if not pts:
            raise fail(ctx, el, "no points")
        if any(b[0] < a[0] for a, b in zip(pts, pts[1:], strict=False)):
            raise fail(ctx, el, "points are not sorted by x")
        v = tuple(pts)
    elif p.kind == "ints":
        try:
            v = tuple(int(x) for x in text(el).replace(" ", "").split(","))
        except ValueError:
            raise fail(ctx, el, f"expected comma-separated integers, got {text(el)!r}") from None
        if len(v) != len(p.default):
            raise fail(ctx, el, f"expected {len(p.default)} integers, got {text(el)!r}")
    else:
        v = text(el)
    bad = p.check(v)
    if bad is not None:
        raise fail(ctx, el, f"{el.tag} must be {bad}, got {text(el)!r}")
    return v, lc


def _tongue_fields(r, md: MaterialDef, node: MatNode) -> None:
    """The fast-path fields of a tongue law with constant parameters and a constant or mapped fibre."""
    kind = TONGUE_KINDS.get(node.type)
    if kind is None or any(lc is not None for _, lc in node.params.values()):
        return
    fibre = fibre_user = None
    if kind in FIBRE_KINDS:
        (fib,) = node.props["fiber"]
        if fib.type == "vector":
            fibre = np.asarray(fib.params.get("vector", ((1.0, 0.0, 0.0), None))[0], dtype=float)
        elif fib.type in ("user", "map"):
            fibre_user = True
            if "map" in fib.params:
                r.fibre_maps[md.name] = fib.params["map"][0]
        else:
            return
        act = node.props.get("active_contraction")
        if act:
            (a,) = act
            if any(lc is not None for k, (_, lc) in a.params.items() if k != "ascl"):
                return
            md.active = {k: float(v) for k, (v, _) in a.params.items() if k != "ascl"}
            md.active_uncoupled = a.type == "uncoupled active_contraction"
            if "ascl" in a.params:
                md.ascl, md.ascl_lc = float(a.params["ascl"][0]), a.params["ascl"][1]
    md.kind = kind
    md.params = {k: (v if k == "pressure_model" else float(v)) for k, (v, _) in node.params.items()}
    md.fibre = fibre
    md.fibre_user = bool(fibre_user)
