"""``<Output>``: the logfile's node_data / element_data requests and the ``<plotfile>``'s variables and
compression (``FEBioOutputSection``; the plot file is written on ``-p``)."""

from __future__ import annotations

import numpy as np

from ..fe_model import OutputRequest
from .xml import check_attrs, children, fail, parse_id_list, text, to_int

NODE_VARIABLES = {"x", "y", "z", "ux", "uy", "uz", "vx", "vy", "vz", "ax", "ay", "az",
                  "Rx", "Ry", "Rz"}
RIGID_VARIABLES = {"x", "y", "z", "Fx", "Fy", "Fz", "Mx", "My", "Mz"}   # FEBio's rigid_body_data (centre of
# mass, reaction force and moment)
ELEMENT_VARIABLES = {"sx", "sy", "sz", "sxy", "syz", "sxz", "s1", "s2", "s3", "effective stress",
                     "J", "x", "y", "z"}


def read_section(r, ctx, el) -> None:
    for ch in children(el):
        if ch.tag == "plotfile":
            _plotfile(r, ctx, ch)
            continue
        if ch.tag != "logfile":
            raise fail(ctx, ch, "unsupported Output entry")
        check_attrs(ctx, ch, {"file"})
        r.log_file = ch.get("file")
        for rec in children(ch):
            r.outputs.append(_output_request(r, ctx, rec))


def _plotfile(r, ctx, el) -> None:
    """``<plotfile>``: the variables and compression of the plot file (checked by the writer on ``-p``)."""
    check_attrs(ctx, el, {"type", "file"})
    if el.get("type", "febio") not in ("febio", "vtk"):
        raise fail(ctx, el, f"unsupported plotfile type {el.get('type')!r}")
    r.plot.file = el.get("file")
    r.plot.type = el.get("type", "febio")
    for ch in children(el):
        if ch.tag == "var":
            check_attrs(ctx, ch, {"type"})
            r.plot.variables.append((ch.get("type") or "", ch.sourceline))
        elif ch.tag == "compression":
            r.plot.compression = to_int(ctx, ch)
        else:
            raise fail(ctx, ch, "unsupported plotfile entry")


# FEBio's FELogFaceData of contact surfaces (its contact_traction.x/y/z is the traction of the attached
# elements' stress, FEContactSurface::GetSurfaceTraction, not the contact's: not supported)
FACE_VARIABLES = {"contact gap", "contact pressure"}
SURFACE_VARIABLES = {"contact area", "max contact gap"}   # FELogSurfaceData


def _output_request(r, ctx, rec) -> OutputRequest:
    if rec.tag == "rigid_body_data":
        return _rigid_request(r, ctx, rec)
    if rec.tag in ("face_data", "surface_data"):
        return _surface_request(r, ctx, rec)
    if rec.tag not in ("node_data", "element_data"):
        raise fail(ctx, rec, "unsupported logfile record (node_data, element_data, rigid_body_data, face_data, "
                             "surface_data)")
    kind = "node" if rec.tag == "node_data" else "element"
    setattr_name = "node_set" if kind == "node" else "elem_set"
    check_attrs(ctx, rec, {"data", "file", "delim", "name", "comments", "format", setattr_name,
                           "set", "elset"})
    data, variables = _variables(ctx, rec, NODE_VARIABLES if kind == "node" else ELEMENT_VARIABLES)
    items = None
    setname = rec.get(setattr_name) or rec.get("set") or rec.get("elset")
    if setname is not None:
        if kind == "node":
            if setname not in r.nodesets:
                raise fail(ctx, rec, f"unknown node_set {setname!r}")
            items = r.nodesets[setname]
        else:
            if setname not in r.elemsets_ids:
                raise fail(ctx, rec, f"unknown elem_set {setname!r}")
            items = ("ids", r.elemsets_ids[setname])
    elif text(rec):
        ids = parse_id_list(text(rec))
        items = r.node_indices(ctx, rec, ids) if kind == "node" else ("ids", np.array(ids))
    return _request(ctx, rec, kind, data, variables, items)  # element ids resolved in Reader._finish


def _variables(ctx, rec, known, hint: str = "") -> tuple[str, list[str]]:
    """A record's data attribute and its ';'-separated variables, each one of ``known``."""
    data = rec.get("data", "")
    variables = [v.strip() for v in data.split(";") if v.strip()]
    for v in variables:
        if v not in known:
            raise fail(ctx, rec, f"unsupported {rec.tag} variable {v!r}{hint}")
    if not variables:
        raise fail(ctx, rec, "empty data attribute")
    return data, variables


def _request(ctx, rec, kind: str, data: str, variables: list[str], items) -> OutputRequest:
    """The OutputRequest of a record: the attributes every record has, and its items as ``kind`` has them."""
    req = OutputRequest(kind=kind, variables=variables, data=data, file=rec.get("file"),
                        delim=rec.get("delim", " "), name=rec.get("name"),
                        comments=rec.get("comments", "on") not in ("off", "0", "false"),
                        fmt=rec.get("format"))
    req.items = items
    req._ctx_el = (ctx, rec)  # type: ignore[attr-defined]
    return req


def _rigid_request(r, ctx, rec) -> OutputRequest:
    """``<rigid_body_data data="Fx;..">ids</rigid_body_data>``: rows by rigid material id (all when none)."""
    check_attrs(ctx, rec, {"data", "file", "delim", "name", "comments", "format"})
    data, variables = _variables(ctx, rec, RIGID_VARIABLES)
    rigid = [name for name, m in r.materials.items() if m.kind == "rigid"]
    if text(rec):
        ids = parse_id_list(text(rec))
        bad = [i for i in ids if r.mat_by_id.get(i) not in rigid]
        if bad:
            raise fail(ctx, rec, f"material {bad[0]} is not a rigid body")
        rigid = [r.mat_by_id[i] for i in ids]
    return _request(ctx, rec, "rigid", data, variables, rigid)   # bodies without nodes: dropped in Reader._finish


def _surface_request(r, ctx, rec) -> OutputRequest:
    """``<face_data data="contact pressure;.." surface="S">ids</face_data>`` (one row per facet, by its
    1-based position in the surface) and ``<surface_data data="contact area" surface="S"/>`` (one row)."""
    check_attrs(ctx, rec, {"data", "file", "delim", "name", "comments", "format", "surface"})
    known = FACE_VARIABLES if rec.tag == "face_data" else SURFACE_VARIABLES
    data, variables = _variables(ctx, rec, known, f" (supported: {', '.join(sorted(known))})")
    surf = rec.get("surface")
    if surf not in r.surfaces:
        raise fail(ctx, rec, f"unknown surface {surf!r}")
    ids = parse_id_list(text(rec)) if text(rec) else None
    # the surface and the facets asked for (None: all)
    return _request(ctx, rec, "face" if rec.tag == "face_data" else "surface", data, variables, (surf, ids))
