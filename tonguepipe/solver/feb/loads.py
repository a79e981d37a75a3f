"""``<Loads>``: nodal, surface and body loads (``FEBioLoadsSection3``; spec 2.5's ``<nodal_load bc=..>``).

Surface loads (solver/surface.py): ``pressure`` (``<pressure lc>``, ``symmetric_stiffness``, ``linear``),
``traction`` (``<scale lc>``, ``<traction>``, ``linear``) and ``force`` (``<scale lc>``, ``<force>``) on the
tri3/quad4 facets of a ``<Surface>``; ``shell_bottom`` must be 0 (no shells). Body loads (solver/bodyload.py):
``body force``, ``const``, ``non-const``, ``centrifugal``, ``radial force`` and ``axial force`` on the domains of
``elem_set``.
"""

from __future__ import annotations

import numpy as np

from ..fe_model import NodalLoad, StepDef
from .boundary import DOF, nodeset_attr
from .xml import check_attrs, children, fail, nearest, text, to_bool, to_float, to_vector, where

#: the loads read (features.py checks febiomech.json against these and SURFACE_LOAD_SETTINGS)
NODAL_LOAD_TYPES = ("nodal_force", "nodal_load", "nodal_target_force")
#: the body loads read (solver/bodyload.py) and their settings
BODY_LOAD_SETTINGS = {"body force": {"force"}, "const": {"x", "y", "z"}, "non-const": {"x", "y", "z"},
                      "centrifugal": {"angular_speed", "rotation_axis", "rotation_center"},
                      "radial force": {"p", "c", "sx", "sy", "sz"}, "axial force": {"scale", "p", "c", "axis"}}
#: the scale components of the radial and axial forces, in order, with FEBio's defaults (1)
BODY_SCALES = {"radial force": ("sx", "sy", "sz"), "axial force": ("scale",)}
BODY_LOAD_TYPES = tuple(BODY_LOAD_SETTINGS)
PRESSURE_VALUATORS = ("const", "math")       # a surface load's pressure: a number or FEBio's math expression
#: a vector load parameter's valuators beside a constant vector (a body force's <force type="math">: FEBio's
#: FEMathValueVec3, which FEBio 4.11 cannot initialise as a material's fiber property)
VECTOR_VALUATORS = ("math",)


def read_section(r, ctx, el, step: StepDef | None = None) -> None:
    loads = step.loads if step else r.loads
    for ld in children(el):
        if ld.tag == "surface_load" and r.spec == "4.0":
            loads.extend(_surface_load(r, ctx, ld))
            continue
        if ld.tag == "body_load" and r.spec == "4.0":
            loads.extend(_body_load(r, ctx, ld))
            continue
        if ld.tag != "nodal_load":
            raise fail(ctx, ld, "unsupported load (nodal_load, surface_load)")
        nodes = nodeset_attr(r, ctx, ld)
        value = np.zeros(3)
        lc = None
        ltype = ld.get("type", "nodal_force" if r.spec == "4.0" else None)
        if r.spec == "2.5" or ltype == "nodal_load":
            dof_txt = ld.get("bc") or ""
            dof = None
            for ch in children(ld):
                if ch.tag == "scale":
                    value = np.zeros(3)
                    scale = to_float(ctx, ch)
                    lc = r.lc_attr(ctx, ch)
                elif ch.tag == "dof":
                    dof_txt = text(ch)
                elif ch.tag in ("relative", "node"):
                    pass
                else:
                    raise fail(ctx, ch, "unsupported nodal_load setting")
            dof = DOF.get(dof_txt)
            if dof is None:
                raise fail(ctx, ld, f"bad nodal load dof {dof_txt!r}")
            value[dof] = scale
        elif ltype == "nodal_target_force":
            loads.append(_target_force(r, ctx, ld, nodes))
            continue
        elif ltype == "nodal_force":
            for ch in children(ld):
                if ch.tag == "value":
                    value = to_vector(ctx, ch)
                    lc = r.lc_attr(ctx, ch)
                elif ch.tag == "relative":
                    if to_bool(ctx, ch):
                        raise fail(ctx, ch, "relative nodal loads are not supported")
                elif ch.tag == "shell_bottom":
                    pass
                else:
                    raise fail(ctx, ch, "unsupported nodal_force setting")
        else:
            raise fail(ctx, ld, f"unsupported nodal_load type {ltype!r}" + nearest(ltype, NODAL_LOAD_TYPES))
        loads.append(NodalLoad(ld.get("name", "nodal_load"), nodes, value, lc))


def _target_force(r, ctx, ld, nodes):
    """``<nodal_load type="nodal_target_force">``: ``<scale lc>`` (1), ``<force>`` (0,0,0), ``shell_bottom`` 0."""
    from ..fe_model import TargetForce

    scale, lc, force = 1.0, None, np.zeros(3)
    for ch in children(ld):
        if ch.tag == "scale":
            check_attrs(ctx, ch, {"lc"})
            scale, lc = to_float(ctx, ch), r.lc_attr(ctx, ch)
        elif ch.tag == "force":
            check_attrs(ctx, ch, set())
            force = to_vector(ctx, ch)
        elif ch.tag == "shell_bottom":
            if to_bool(ctx, ch):
                raise fail(ctx, ch, "shell_bottom loads are not supported (no shells)")
        else:
            raise fail(ctx, ch, "unsupported nodal_target_force setting")
    return TargetForce(ld.get("name", "nodal_load"), nodes, force, scale, lc)


SURFACE_LOAD_SETTINGS = {
    "pressure": {"pressure", "symmetric_stiffness", "linear", "shell_bottom"},
    "traction": {"scale", "traction", "linear", "shell_bottom"},
    "force": {"scale", "force", "shell_bottom"},
    # FEBioMix's FEMixtureNormalTraction, which FEBio also reads in a solid deck: with effective 0 (no fluid
    # pressure) its load and stiffness are FEPressureLoad's with pressure = −traction
    "normal_traction": {"traction", "linear", "shell_bottom", "effective"},
}


def _surface_load(r, ctx, ld) -> list:
    """One <surface_load>: a SurfaceLoad per facet type of its surface."""
    from ..surface import SurfaceLoad

    check_attrs(ctx, ld, {"name", "surface", "type"})
    kind = ld.get("type")
    if kind not in SURFACE_LOAD_SETTINGS:
        raise fail(ctx, ld, f"unsupported surface_load type {kind!r}" + nearest(kind, SURFACE_LOAD_SETTINGS))
    sname = ld.get("surface")
    if sname not in r.surface_facets:
        raise fail(ctx, ld, f"unknown surface {sname!r}")
    value = np.zeros(3) if kind not in ("pressure", "normal_traction") else np.zeros(1)
    scale, lc, linear, symmetric, expr = 1.0, None, False, True, None
    for ch in children(ld):
        if ch.tag not in SURFACE_LOAD_SETTINGS[kind]:
            raise fail(ctx, ch, f"unsupported {kind} load setting")
        if kind == "normal_traction" and ch.tag == "traction":
            check_attrs(ctx, ch, {"lc"})
            value = np.array([-to_float(ctx, ch)])
            lc = r.lc_attr(ctx, ch)
        elif ch.tag == "effective" and to_bool(ctx, ch):
            raise fail(ctx, ch, "an effective normal traction needs a fluid pressure (biphasic analysis)")
        elif ch.tag == "pressure" and ch.get("type") is not None:
            value, expr = np.ones(1), _math_pressure(ctx, ch)
            lc = r.lc_attr(ctx, ch)
        elif ch.tag == "pressure":
            value = np.array([to_float(ctx, ch)])
            lc = r.lc_attr(ctx, ch)
        elif ch.tag == "scale":
            scale = to_float(ctx, ch)
            lc = r.lc_attr(ctx, ch)
        elif ch.tag in ("traction", "force"):
            if ch.get("lc") is not None or ch.get("type") is not None:
                raise fail(ctx, ch, f"a mapped or load-curved {ch.tag} vector is not supported (use <scale lc>)")
            value = to_vector(ctx, ch)
        elif ch.tag == "linear":
            linear = to_bool(ctx, ch)
        elif ch.tag == "symmetric_stiffness":
            symmetric = to_bool(ctx, ch)
        elif ch.tag == "shell_bottom" and to_bool(ctx, ch):
            raise fail(ctx, ch, "shell_bottom loads are not supported (no shells)")
    out = []
    for ftype, ids in r.surface_facets[sname].items():
        if ftype not in ("tri3", "quad4"):
            sctx, sel = r.surface_where[sname]
            raise fail(sctx, sel, f"surface {sname!r}: {ftype} facets cannot carry a surface load (tri3, quad4)")
        conn = r.node_indices(ctx, ld, ids.ravel().tolist()).reshape(ids.shape)
        out.append(SurfaceLoad(ld.get("name", kind), "pressure" if kind == "normal_traction" else kind, ftype,
                               conn, value, scale, lc, linear, symmetric, expr, where(ctx, ld)))
    return out


def _body_load(r, ctx, ld) -> list:
    """``<body_load>`` (solver/bodyload.py): one BodyLoad per domain of ``elem_set`` (default: every domain),
    each with its material's ``density``."""
    from ..bodyload import BodyLoad, Component

    check_attrs(ctx, ld, {"name", "type", "elem_set"})
    kind = ld.get("type")
    if kind not in BODY_LOAD_SETTINGS:
        raise fail(ctx, ld, f"unsupported body_load type {kind!r}" + nearest(kind, BODY_LOAD_TYPES))
    comps = [Component(), Component(), Component()] if kind in ("body force", "const", "non-const") else []
    extra = {"omega": Component(), "axis": np.array([0.0, 0.0, 1.0]), "center": np.zeros(3), "power": 0.0,
             "scales": [Component(1.0) for _ in BODY_SCALES.get(kind, ())]}
    for ch in children(ld):
        if ch.tag not in BODY_LOAD_SETTINGS[kind]:
            raise fail(ctx, ch, f"unsupported {kind} body load setting")
        if ch.tag == "force":
            comps = _force_vector(r, ctx, ch)
        elif ch.tag in ("x", "y", "z"):
            comps["xyz".index(ch.tag)] = _component(r, ctx, ch, math=kind == "non-const")
        elif ch.tag == "angular_speed":
            check_attrs(ctx, ch, {"lc"})
            extra["omega"] = Component(to_float(ctx, ch), r.lc_attr(ctx, ch))
        elif ch.tag in ("rotation_axis", "rotation_center", "axis", "c"):
            check_attrs(ctx, ch, set())
            extra["axis" if ch.tag in ("rotation_axis", "axis") else "center"] = to_vector(ctx, ch)
        elif ch.tag == "p":
            check_attrs(ctx, ch, set())
            extra["power"] = to_float(ctx, ch)
        elif ch.tag in BODY_SCALES.get(kind, ()):
            check_attrs(ctx, ch, {"lc"})
            extra["scales"][BODY_SCALES[kind].index(ch.tag)] = Component(to_float(ctx, ch), r.lc_attr(ctx, ch))
    if not r.domains:
        raise fail(ctx, ld, "a body load needs the mesh domains first (<MeshDomains> before <Loads>)")
    where_set = ld.get("elem_set")
    doms = [d for d in r.domains if where_set is None or d.name == where_set]
    if not doms:
        raise fail(ctx, ld, f"elem_set {where_set!r} is not a domain")
    out = []
    for d in doms:
        md = r.materials.get(d.material)
        rho = float(md.tree.params.get("density", (1.0, None))[0]) if md is not None and md.tree else 1.0
        out.append(BodyLoad(ld.get("name", kind), kind, d.elem_type, d.conn, np.full(len(d.conn), rho), comps,
                            where=where(ctx, ld), **extra))
    return out


def _force_vector(r, ctx, ch) -> list:
    """``<force lc>`` of a body force: a constant vector, or (``type="math"``) three expressions of X, Y, Z, t
    (FEBio's vec3 math valuator), each × the lc."""
    from ..bodyload import Component
    from ..mathexpr import MathError, vector_expression

    check_attrs(ctx, ch, {"lc", "type"})
    lc = r.lc_attr(ctx, ch)
    if ch.get("type") is None:
        return [Component(float(v), lc) for v in to_vector(ctx, ch)]
    if ch.get("type") != "math":
        raise fail(ctx, ch, f"a force of type {ch.get('type')!r} is not supported" + nearest(ch.get("type"),
                                                                                         ("math",)))
    try:
        return [Component(1.0, lc, e) for e in vector_expression(text(ch), MATH_SYMBOLS)]
    except MathError as exc:
        raise fail(ctx, ch, str(exc)) from None


def _component(r, ctx, ch, *, math: bool):
    """``<x lc>`` of a const / non-const body force: a number, or (non-const) FEBio's math expression."""
    from ..bodyload import Component

    check_attrs(ctx, ch, {"lc", "type"} if math else {"lc"})
    lc = r.lc_attr(ctx, ch)
    if ch.get("type") is None:
        return Component(to_float(ctx, ch), lc)
    if ch.get("type") != "math":
        raise fail(ctx, ch, f"a component of type {ch.get('type')!r} is not supported" + nearest(ch.get("type"),
                                                                                             ("math",)))
    return Component(1.0, lc, _expression(ctx, ch))


#: the symbols of FEBio's math valuator (FEMathExpression::Init): the reference position and the time
MATH_SYMBOLS = ("X", "Y", "Z", "t")


def _math_pressure(ctx, ch):
    """``<pressure type="math">expr</pressure>``: the expression, checked (syntax, symbols) at the deck line."""
    check_attrs(ctx, ch, {"type", "lc"})
    if ch.get("type") not in PRESSURE_VALUATORS[1:]:
        raise fail(ctx, ch, f"pressure of type {ch.get('type')!r} is not supported"
                   + nearest(ch.get("type"), ("math",)))
    return _expression(ctx, ch)


def _expression(ctx, ch):
    """FEBio's math valuator at ``ch``: the expression of X, Y, Z, t, checked (syntax, symbols) at the deck
    line; a constant one is evaluated now (1/0), the others where they are evaluated."""
    from ..mathexpr import Expression, MathError

    try:
        e = Expression(text(ch))
        e.check_symbols(MATH_SYMBOLS)
        if not e.variables:
            e()
    except MathError as exc:
        raise fail(ctx, ch, str(exc)) from None
    return e
