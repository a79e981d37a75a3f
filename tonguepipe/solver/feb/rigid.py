"""``<Rigid>``: rigid constraints (FEBio 4's ``rigid_bc`` entries ``rigid_fixed``, ``rigid_displacement``,
``rigid_rotation``, as ``FEBioRigidSection`` reads them), and the ``<bc type="rigid">`` node sets of
``<Boundary>`` that attach deformable nodes to a rigid body (FEBio's ``FERigidNodeSet``).

The rigid bodies themselves (nodes, centre of mass) are assembled by :func:`rigid_bodies` once the mesh
is read; what they do in a solve is ``solver/rigid.py``'s.
"""

from __future__ import annotations

import numpy as np

from ..fe_model import RigidBCDef, RigidBodyDef, StepDef
from .xml import Prescription, check_attrs, children, fail, text, to_bool, where

FIXED_DOFS = ("Rx_dof", "Ry_dof", "Rz_dof", "Ru_dof", "Rv_dof", "Rw_dof")
DISPLACEMENT_DOFS = {"x": 0, "y": 1, "z": 2, "Rx": 0, "Ry": 1, "Rz": 2}
ROTATION_DOFS = {"Ru": 3, "Rv": 4, "Rw": 5, "u": 3, "v": 4, "w": 5}


#: the rigid constraints read; features.py checks febiomech.json's "rigid boundary condition" rows against it
RIGID_BC_TYPES = ("rigid_fixed", "rigid_displacement", "rigid_rotation")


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
        else:
            raise fail(ctx, bc, f"unsupported rigid constraint type {btype!r} ({', '.join(RIGID_BC_TYPES)})")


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
    return RigidBCDef(name, body, "prescribed", (p.dof,), p.scale, p.lc, p.relative, where=where(ctx, bc))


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
