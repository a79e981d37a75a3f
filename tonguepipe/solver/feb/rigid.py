"""``<Rigid>``: rigid constraints (FEBio 4's ``rigid_bc`` entries ``rigid_fixed``, ``rigid_displacement``,
``rigid_rotation``, ``rigid_rotation_vector`` and ``rigid_euler_angles``, as ``FEBioRigidSection`` reads them), and the ``<bc type="rigid">`` node sets of
``<Boundary>`` that attach deformable nodes to a rigid body (FEBio's ``FERigidNodeSet``).

The rigid bodies themselves (nodes, centre of mass) are assembled by :func:`rigid_bodies` once the mesh
is read; what they do in a solve is ``solver/rigid.py``'s.
"""

from __future__ import annotations

import numpy as np

from ..fe_model import RigidBCDef, RigidBodyDef, StepDef
from .xml import Prescription, check_attrs, children, fail, text, to_bool, to_float, where

FIXED_DOFS = ("Rx_dof", "Ry_dof", "Rz_dof", "Ru_dof", "Rv_dof", "Rw_dof")
DISPLACEMENT_DOFS = {"x": 0, "y": 1, "z": 2, "Rx": 0, "Ry": 1, "Rz": 2}
ROTATION_DOFS = {"Ru": 3, "Rv": 4, "Rw": 5, "u": 3, "v": 4, "w": 5}


#: the rigid constraints read; features.py checks febiomech.json's "rigid boundary condition" rows against it
RIGID_BC_TYPES = ("rigid_fixed", "rigid_displacement", "rigid_rotation", "rigid_rotation_vector",
                  "rigid_euler_angles", "rigid_fixed_old", "rigid_prescribed_old")   # the last two: spec 2.5's
#: the names a spec-4.0 <rigid_bc type> may give (FEBio 4.11 crashes on the two obsolete ones there)
RIGID_BC4_TYPES = RIGID_BC_TYPES[:-2]
#: the settings of the constraints that prescribe the three rotations at once (FERigidRotationVector,
#: FERigidEulerAngles: degrees, convention ZXY)
ROTATION_SETS = {"rigid_rotation_vector": ("vx", "vy", "vz"), "rigid_euler_angles": ("Ex", "Ey", "Ez")}


def read_section(r, ctx, el, step: StepDef | None = None) -> None:
    out = step.rigid_bcs if step is not None else r.rigid_bcs
    for bc in children(el):
        if bc.tag != "rigid_bc":
            raise fail(ctx, bc, "unsupported Rigid entry (rigid_bc)")
        check_attrs(ctx, bc, {"name", "type"})
        btype = bc.get("type", "")
        name = bc.get("name", btype)
        if btype == "rigid_fixed":
            out.append(_fixed(r, ctx, bc, name))
        elif btype in ("rigid_displacement", "rigid_rotation"):
            out.append(_prescribed(r, ctx, bc, name, btype))
        elif btype in ROTATION_SETS:
            out.extend(_rotations(r, ctx, bc, name, btype))
        else:
            raise fail(ctx, bc, f"unsupported rigid constraint type {btype!r} ({', '.join(RIGID_BC4_TYPES)})")


def body_name(r, ctx, el) -> str:
    """The rigid material an ``<rb>`` names (by name, or by id as older decks do)."""
    v = text(el)
    name = v if v in r.materials else r.mat_by_id.get(int(v)) if v.isdigit() else None
    if name is None:
        raise fail(ctx, el, f"unknown rigid body {v!r} (no such material)")
    if r.materials[name].kind != "rigid":
        raise fail(ctx, el, f"material {name!r} is not a rigid body")
    return name


def _fixed(r, ctx, bc, name) -> RigidBCDef:
    body, dofs = None, []
    for ch in children(bc):
        if ch.tag == "rb":
            body = body_name(r, ctx, ch)
        elif ch.tag in FIXED_DOFS:
            if to_bool(ctx, ch):
                dofs.append(FIXED_DOFS.index(ch.tag))
        else:
            raise fail(ctx, ch, "unsupported rigid_fixed setting")
    if body is None:
        raise fail(ctx, bc, "missing <rb>")
    return RigidBCDef(name, body, "fixed", tuple(dofs), where=where(ctx, bc))


def _prescribed(r, ctx, bc, name, btype) -> RigidBCDef:
    body, p = None, Prescription()
    names = DISPLACEMENT_DOFS if btype == "rigid_displacement" else ROTATION_DOFS
    for ch in children(bc):
        if ch.tag == "rb":
            body = body_name(r, ctx, ch)
        elif not p.read(r, ctx, ch, names, of=f" of {btype}"):
            raise fail(ctx, ch, f"unsupported {btype} setting")
    if body is None:
        raise fail(ctx, bc, "missing <rb>")
    if p.dof is None:
        raise fail(ctx, bc, "missing <dof>")
    if np.ndim(p.scale):
        raise fail(ctx, bc, f"a mapped <value> is a nodal value, not one of {btype}")
    return RigidBCDef(name, body, "prescribed", (p.dof,), p.scale, p.lc, p.relative, where=where(ctx, bc))


def _rotations(r, ctx, bc, name, btype) -> list[RigidBCDef]:
    """``rigid_rotation_vector`` <vx lc>, <vy lc>, <vz lc> (radians) or ``rigid_euler_angles`` <Ex lc>, <Ey lc>,
    <Ez lc> (degrees) and <convention>ZXY: the three rotation dofs prescribed (default values 0)."""
    from ..rigid import EulerAngles

    keys = ROTATION_SETS[btype]
    body, vals, lcs = None, [0.0, 0.0, 0.0], [None, None, None]
    for ch in children(bc):
        if ch.tag == "rb":
            body = body_name(r, ctx, ch)
        elif ch.tag in keys:
            check_attrs(ctx, ch, {"lc"})
            i = keys.index(ch.tag)
            vals[i], lcs[i] = to_float(ctx, ch), r.lc_attr(ctx, ch)
        elif ch.tag == "convention" and btype == "rigid_euler_angles":
            if text(ch) != "ZXY":
                raise fail(ctx, ch, f"unsupported Euler angle convention {text(ch)!r} (ZXY)")
        else:
            raise fail(ctx, ch, f"unsupported {btype} setting")
    if body is None:
        raise fail(ctx, bc, "missing <rb>")
    w = where(ctx, bc)
    if btype == "rigid_rotation_vector":
        return [RigidBCDef(name, body, "prescribed", (3 + i,), vals[i], lcs[i], where=w) for i in range(3)]
    return [RigidBCDef(name, body, "prescribed", (3 + i,), where=w, value=EulerAngles(tuple(vals), tuple(lcs), i))
            for i in range(3)]


#: spec 2.5's rigid dof names (FEBioBoundarySection25::ParseRigidBody; Rx, Ry, Rz are the rotations there)
DOFS25 = {"x": 0, "y": 1, "z": 2, "Rx": 3, "Ry": 4, "Rz": 5}


def read_rigid_body25(r, ctx, el, step: StepDef | None = None) -> None:
    """Spec 2.5's ``<Boundary><rigid_body mat="ID">`` with ``<fixed bc="x"/>`` and ``<prescribed bc="Rz"
    lc="1" type="relative|absolute">v</prescribed>``: FEBio makes each a ``rigid_fixed_old`` /
    ``rigid_prescribed_old`` (FERigidFixedBCOld, FERigidPrescribedOld); here RigidBCDefs as the 4.0 ones."""
    out = step.rigid_bcs if step is not None else r.rigid_bcs
    check_attrs(ctx, el, {"mat"})
    mat = el.get("mat", "")
    body = r.mat_by_id.get(int(mat)) if mat.isdigit() else None
    if body is None or r.materials[body].kind != "rigid":
        raise fail(ctx, el, f"mat {mat!r} is not a rigid body material")
    for ch in children(el):
        dof = DOFS25.get(ch.get("bc", ""))
        if ch.tag not in ("fixed", "prescribed") or dof is None:
            raise fail(ctx, ch, "unsupported rigid_body entry (fixed or prescribed with bc x|y|z|Rx|Ry|Rz; a rigid "
                                "force needs free rigid dofs, not built)")
        if ch.tag == "fixed":
            check_attrs(ctx, ch, {"bc"})
            out.append(RigidBCDef(f"fix {ch.get('bc')}", body, "fixed", (dof,), where=where(ctx, ch)))
            continue
        check_attrs(ctx, ch, {"bc", "lc", "type"})
        kind = ch.get("type", "absolute")
        if kind not in ("absolute", "relative"):
            raise fail(ctx, ch, f"invalid type {kind!r} (absolute, relative)")
        out.append(RigidBCDef(f"prescribe {ch.get('bc')}", body, "prescribed", (dof,), to_float(ctx, ch),
                              r.lc_attr(ctx, ch), kind == "relative", where=where(ctx, ch)))


def read_rigid_nodeset(r, ctx, bc, nodes: np.ndarray) -> None:
    """``<bc type="rigid" node_set="..."><rb>NAME</rb></bc>``: the nodes move with the body."""
    body = None
    for ch in children(bc):
        if ch.tag == "rb":
            body = body_name(r, ctx, ch)
        else:
            raise fail(ctx, ch, "unsupported rigid node set setting")
    if body is None:
        raise fail(ctx, bc, "missing <rb>")
    r.rigid_nodesets.append((body, nodes))


def rigid_bodies(r, X: np.ndarray) -> dict[str, RigidBodyDef]:
    """The rigid bodies of the deck: one per rigid material that has elements or attached nodes."""
    from ..rigid import center_of_mass

    out = {}
    for name, md in r.materials.items():
        if md.kind != "rigid":
            continue
        doms = [d for d in r.domains if d.material == name]
        parts = [d.conn.ravel() for d in doms] + [n for b, n in r.rigid_nodesets if b == name]
        if not parts:
            continue
        nodes = np.unique(np.concatenate(parts)).astype(np.int64)
        com = md.tree.params.get("center_of_mass")
        if com is not None:
            c = np.asarray(com[0], dtype=float)
        else:
            rho = float(md.tree.params.get("density", (1.0, None))[0])
            c = center_of_mass(X, [(d.conn, d.elem_type) for d in doms], rho, nodes)
        out[name] = RigidBodyDef(name, md.mat_id, nodes, c)
    return out


def check_constraints(model) -> None:
    """Every step's rigid constraints can be driven (solver/rigid.py): FebInputError naming the body if not."""
    from ..rigid import RigidMotion

    for st in model.steps:
        RigidMotion(model, st, {})
