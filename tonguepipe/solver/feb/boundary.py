"""``<Boundary>``: zero and prescribed displacements (``FEBioBoundarySection3``; spec 2.5's ``<fix>`` and
``<prescribe>``), and the BCs that prescribe a vector per node (``prescribed deformation``, ``normal
displacement``, ``rigid deformation``: solver/prescribed.py), and FEBio's ``linear constraint``
(solver/linear_constraints.py)."""

from __future__ import annotations

import numpy as np

from ..fe_model import FixedBC, PrescribedBC, StepDef
from .xml import Prescription, check_attrs, children, fail, nearest, text, to_bool, to_float, to_vector

DOF = {"x": 0, "y": 1, "z": 2}
#: the boundary conditions read (spec 4.0 <bc type>; spec 2.5's <fix> and <prescribe> tags); features.py
#: checks febiomech.json against these, as against CONSTRAINT_TYPES and INITIAL_TYPES
BC_TYPES = ("zero displacement", "prescribed displacement", "rigid", "prescribed deformation",
            "normal displacement", "rigid deformation", "linear constraint", "fix", "prescribe")
#: the spec-4.0 <bc type> names (the last two are spec 2.5's tags)
BC4_TYPES = BC_TYPES[:-2]
#: the settings of the BCs that prescribe a vector per node (solver/prescribed.py)
MOTION_SETTINGS = {"prescribed deformation": {"scale", "F", "relative"},
                   "normal displacement": {"scale", "surface_hint", "relative"},
                   "rigid deformation": {"pos", "rot", "relative"}}
#: the <Constraints> read (solver/constraints.py) and their settings
CONSTRAINT_SETTINGS = {"symmetry plane": {"laugon", "tol", "penalty", "rhs", "minaug", "maxaug"},
                       "fixed normal displacement": {"laugon", "tol", "penalty", "rhs", "minaug", "maxaug",
                                                     "shell_bottom"}}
CONSTRAINT_TYPES = tuple(CONSTRAINT_SETTINGS)
LAUGON = {"0": 0, "PENALTY": 0, "1": 1, "AUGLAG": 1, "2": 2, "LAGMULT": 2}
INITIAL_TYPES: tuple = ()           # no <Initial> section is read


def nodeset_attr(r, ctx, el) -> np.ndarray:
    """The nodes an entry applies to: ``node_set="NAME"``, ``"@surface:NAME"`` or ``<node id>`` children."""
    from .mesh import set_ids, surface_nodes

    ns = el.get("node_set")
    if ns is None:
        ids = set_ids(ctx, el, ("node", "n"))
        if not ids:
            raise fail(ctx, el, "missing node_set")
        return r.node_indices(ctx, el, ids)
    if ns.startswith("@surface:"):
        return surface_nodes(r, ctx, el, ns.split(":", 1)[1])
    if ns.startswith("@"):
        raise fail(ctx, el, f"unsupported node_set reference {ns!r}")
    if ns not in r.nodesets:
        raise fail(ctx, el, f"unknown node_set {ns!r}")
    return r.nodesets[ns]


def read_section(r, ctx, el, step: StepDef | None = None) -> None:
    fixed = step.fixed if step else r.fixed
    presc = step.prescribed if step else r.prescribed
    for bc in children(el):
        if r.spec == "2.5" and bc.tag == "rigid_body":      # spec 2.5's rigid constraints (feb/rigid.py)
            from .rigid import read_rigid_body25

            read_rigid_body25(r, ctx, bc, step)
        elif r.spec == "2.5":
            _bc25(r, ctx, bc, fixed, presc)
        elif bc.tag == "bc" and bc.get("type") == "linear constraint":
            (step.linear_constraints if step else r.linear_constraints).append(_linear_constraint(r, ctx, bc))
        else:
            _bc4(r, ctx, bc, fixed, presc)


def _bc4(r, ctx, bc, fixed, presc) -> None:
    if bc.tag != "bc":
        raise fail(ctx, bc, "unsupported Boundary entry")
    check_attrs(ctx, bc, {"name", "node_set", "type", "surface"})
    btype = bc.get("type")
    name = bc.get("name", btype or "bc")
    if btype not in BC4_TYPES:
        raise fail(ctx, bc, f"unsupported boundary condition type {btype!r}" + nearest(btype, BC4_TYPES))
    if btype in MOTION_SETTINGS:
        presc.extend(_motion(r, ctx, bc, btype, name))
        return
    nodes = nodeset_attr(r, ctx, bc)
    if btype == "rigid":      # deformable nodes that move with a rigid body (feb/rigid.py)
        from .rigid import read_rigid_nodeset

        read_rigid_nodeset(r, ctx, bc, nodes)
        return
    if btype == "zero displacement":
        dofs = []
        for ch in children(bc):
            if ch.tag not in ("x_dof", "y_dof", "z_dof"):
                raise fail(ctx, ch, "unsupported zero displacement setting")
            if to_bool(ctx, ch):
                dofs.append("xyz".index(ch.tag[0]))
        fixed.append(FixedBC(name, nodes, tuple(sorted(dofs))))
    elif btype == "prescribed displacement":
        p = Prescription()
        for ch in children(bc):
            if not p.read(r, ctx, ch, DOF):
                raise fail(ctx, ch, "unsupported prescribed displacement setting")
        if p.dof is None:
            raise fail(ctx, bc, "missing <dof>")
        if np.ndim(p.scale) and len(p.scale) != len(nodes):     # a mapped value: one per node, by local index
            raise fail(ctx, bc, f"the mapped <value> has {len(p.scale)} values for {len(nodes)} nodes")
        presc.append(PrescribedBC(name, nodes, p.dof, p.scale, p.lc, p.relative))
    else:
        raise fail(ctx, bc, f"unsupported boundary condition type {btype!r}")


def _linear_constraint(r, ctx, bc):
    """``<bc type="linear constraint">``: the parent's <dof> and <node>, an <offset>, and its <child_dof>s,
    each a <dof>, <node> and <value> (FEBio's default 1), the values and the offset possibly with a load curve
    (solver/linear_constraints.py)."""
    from ..linear_constraints import LinearConstraint
    from .xml import to_id, where

    check_attrs(ctx, bc, {"name", "type"})

    def dof_node(el, got):
        if el.tag == "dof":
            if text(el) not in DOF:
                raise fail(ctx, el, f"unsupported dof {text(el)!r} of a linear constraint (x, y, z)")
            got["dof"] = DOF[text(el)]
        elif el.tag == "node":
            got["node"] = int(r.node_indices(ctx, el, [to_id(ctx, el, text(el), "node")])[0])
        else:
            return False
        return True

    parent: dict = {}
    children_: list = []
    offset, offset_lc = 0.0, None
    for ch in children(bc):
        if dof_node(ch, parent):
            continue
        if ch.tag == "offset":
            offset, offset_lc = to_float(ctx, ch), r.lc_attr(ctx, ch)
        elif ch.tag == "child_dof":
            check_attrs(ctx, ch, set())
            got = {"value": 1.0, "lc": None}
            for g in children(ch):
                if dof_node(g, got):
                    continue
                if g.tag != "value":
                    raise fail(ctx, g, "unsupported child_dof setting (dof, node, value)")
                got["value"], got["lc"] = to_float(ctx, g), r.lc_attr(ctx, g)
            if "dof" not in got or "node" not in got:
                raise fail(ctx, ch, "a child_dof needs a <dof> and a <node>")
            children_.append(got)
        else:
            raise fail(ctx, ch, "unsupported linear constraint setting (dof, node, offset, child_dof)")
    if "dof" not in parent or "node" not in parent:
        raise fail(ctx, bc, "a linear constraint needs a <dof> and a <node>")
    if not children_:
        raise fail(ctx, bc, "a linear constraint needs at least one <child_dof>")
    pdof = 3 * parent["node"] + parent["dof"]
    cdofs = np.array([3 * c["node"] + c["dof"] for c in children_], np.int64)
    if pdof in cdofs:
        raise fail(ctx, bc, "the parent dof of a linear constraint cannot be one of its children")
    return LinearConstraint(bc.get("name", "linear constraint"), pdof, cdofs,
                            np.array([c["value"] for c in children_]), tuple(c["lc"] for c in children_),
                            offset, offset_lc, where(ctx, bc))


def _motion(r, ctx, bc, btype: str, name: str) -> list:
    """A BC prescribing all three displacements by a vector per node: three PrescribedBC sharing its motion."""
    from .. import prescribed
    from .mesh import surface_nodes

    got = {}
    for ch in children(bc):
        if ch.tag not in MOTION_SETTINGS[btype]:
            raise fail(ctx, ch, f"unsupported {btype} setting")
        got[ch.tag] = ch

    def number(tag, default):
        if tag not in got:
            return default, None
        check_attrs(ctx, got[tag], {"lc"})
        return to_float(ctx, got[tag]), r.lc_attr(ctx, got[tag])

    def vector(tag, n=3):
        if tag not in got:
            return np.zeros(n), None
        check_attrs(ctx, got[tag], {"lc"} if n == 3 else set())
        return to_vector(ctx, got[tag], n), (r.lc_attr(ctx, got[tag]) if n == 3 else None)

    X = np.concatenate(r.coords)
    if btype == "normal displacement":
        sname = bc.get("surface")
        if sname is None or sname not in r.surface_facets:
            raise fail(ctx, bc, f"normal displacement needs surface=\"NAME\" of a <Surface> (got {sname!r})")
        nodes = surface_nodes(r, ctx, bc, sname)
        hint = int(number("surface_hint", 0)[0])
        if hint == 0:
            ftypes = r.surface_facets[sname]
            if set(ftypes) - {"tri3", "quad4"}:
                raise fail(ctx, bc, f"surface {sname!r}: normal displacement takes tri3 and quad4 facets")
            facets = [r.node_indices(ctx, bc, f.tolist()) for ids in ftypes.values() for f in ids]
            normals = prescribed.node_normals(X, facets, nodes)
        else:
            normals = prescribed.unit_rows(-X[nodes])
        motion = prescribed.NormalDisplacement(normals, *number("scale", 0.0))
    else:
        nodes = nodeset_attr(r, ctx, bc)
        if btype == "prescribed deformation":
            F = to_vector(ctx, got["F"], 9).reshape(3, 3) if "F" in got else np.eye(3)
            motion = prescribed.Deformation(X[nodes], F, *number("scale", 1.0))
        else:
            (pos, pos_lc), (rot, rot_lc) = vector("pos"), vector("rot")
            motion = prescribed.RigidDeformation(X[nodes], pos, rot, pos_lc, rot_lc)
    relative = to_bool(ctx, got["relative"]) if "relative" in got else False
    return [PrescribedBC(name, nodes, dof, 0.0, None, relative, motion) for dof in range(3)]


def _bc25(r, ctx, bc, fixed, presc) -> None:
    dofs_txt = bc.get("bc", "")
    try:
        dofs = tuple(sorted(DOF[d.strip()] for d in dofs_txt.split(",")))
    except KeyError:
        raise fail(ctx, bc, f"invalid value for attribute bc: {dofs_txt!r}") from None
    nodes = nodeset_attr(r, ctx, bc)
    if bc.tag == "fix":
        fixed.append(FixedBC(f"fix {dofs_txt}", nodes, dofs))
    elif bc.tag == "prescribe":
        if len(dofs) != 1:
            raise fail(ctx, bc, "prescribe takes one dof")
        scale, lc, rel = 1.0, None, False
        for ch in children(bc):
            if ch.tag == "scale":
                scale = to_float(ctx, ch)
                lc = r.lc_attr(ctx, ch)
            elif ch.tag == "relative":
                rel = to_bool(ctx, ch)
            elif ch.tag == "node":
                pass
            else:
                raise fail(ctx, ch, "unsupported prescribe setting")
        presc.append(PrescribedBC(f"prescribe {dofs_txt}", nodes, dofs[0], scale, lc, rel))
    else:
        raise fail(ctx, bc, "unsupported Boundary entry")


def read_constraints(r, ctx, el, step: StepDef | None = None) -> None:
    """``<Constraints>``: ``<constraint type="symmetry plane" surface="NAME">`` and ``"fixed normal
    displacement"`` (solver/constraints.py), with FEBio's defaults (laugon 1, tol 0.1, penalty 1, rhs 0,
    minaug 0, maxaug 50)."""
    from ..constraints import LinearConstraintSet

    out = step.constraints if step is not None else r.constraints
    for c in children(el):
        if c.tag != "constraint":
            raise fail(ctx, c, "unsupported Constraints entry (constraint)")
        check_attrs(ctx, c, {"name", "type", "surface"})
        kind = c.get("type")
        if kind not in CONSTRAINT_SETTINGS:
            raise fail(ctx, c, f"unsupported constraint type {kind!r}" + nearest(kind, CONSTRAINT_TYPES))
        sname = c.get("surface")
        if sname is None or sname not in r.surface_facets:
            raise fail(ctx, c, f"{kind} needs surface=\"NAME\" of a <Surface> (got {sname!r})")
        opts = {"laugon": 1, "tol": 0.1, "eps": 1.0, "rhs": 0.0, "minaug": 0, "maxaug": 50}
        for ch in children(c):
            if ch.tag not in CONSTRAINT_SETTINGS[kind]:
                raise fail(ctx, ch, f"unsupported {kind} setting")
            if ch.tag == "laugon":
                v = LAUGON.get(text(ch).upper())
                if v is None or v == 2:
                    raise fail(ctx, ch, f"laugon {text(ch)!r}: 0 (PENALTY) or 1 (AUGLAG); FEBio's Lagrange "
                                        "multipliers are not built")
                opts["laugon"] = v
            elif ch.tag in ("minaug", "maxaug"):
                opts[ch.tag] = int(to_float(ctx, ch))
            elif ch.tag == "shell_bottom":
                if to_bool(ctx, ch):
                    raise fail(ctx, ch, "shell_bottom constraints are not supported (no shells)")
            else:
                opts["eps" if ch.tag == "penalty" else ch.tag] = to_float(ctx, ch)
        from .mesh import surface_nodes

        ftypes = r.surface_facets[sname]
        facets = [r.node_indices(ctx, c, f.tolist()) for ids in ftypes.values() for f in ids]
        out.append(LinearConstraintSet(c.get("name", kind), surface_nodes(r, ctx, c, sname), facets,
                                       set_id=len(r.constraints) + sum(len(s.constraints) for s in r.steps)
                                       + (len(step.constraints) if step is not None else 0) + 1, **opts))
