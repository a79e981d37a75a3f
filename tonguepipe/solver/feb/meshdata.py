"""``<MeshData>``: per-element ``fiber`` and ``mat_axis`` data, the generated "surface-to-surface
vector" fibres and scalar ``NodeData`` (given, or FEBio's math generator) (``FEBioMeshDataSection4``). Read after all domains exist (the section may come first
through ``from=``)."""

from __future__ import annotations

import numpy as np

from ..elements import NegativeJacobian
from ..fibre_generators import surface_to_surface_vectors
from .meshdomains import axes_from_a_d
from .xml import check_attrs, children, fail, text, to_bool, to_float, to_id, to_vector

GENERATORS = ("surface-to-surface vector", "math")    # the data generators read (features.py)


def read_section(r, ctx, el) -> None:
    for ch in children(el):
        if ch.tag == "NodeData":
            _node_data(r, ctx, ch)
        elif ch.tag == "ElementData":
            r.elementdata.append((ctx, ch))
        else:
            raise fail(ctx, ch, "unsupported MeshData entry")


def _node_data(r, ctx, el) -> None:
    """``<NodeData name node_set>``: scalar values per node of the set, in its order (``<node lid>``), or made
    by FEBio's ``type="math"`` generator (FEDataMathGenerator: ``<math>`` of the node's X, Y, Z). Kept as
    ``r.nodedata[name]`` for ``type="map"`` nodal values (a prescribed displacement's ``<value>``)."""
    from ..mathexpr import Expression, MathError

    check_attrs(ctx, el, {"name", "node_set", "type", "data_type"})
    name, setname = el.get("name"), el.get("node_set")
    if not name:
        raise fail(ctx, el, "NodeData needs a name")
    if setname not in r.nodesets:
        raise fail(ctx, el, f"unknown node_set {setname!r}")
    nodes = r.nodesets[setname]
    if el.get("type") is not None:
        if el.get("type") != "math":
            raise fail(ctx, el, f"unsupported NodeData generator {el.get('type')!r} (math)")
        src = [c for c in children(el) if c.tag == "math"]
        if len(src) != 1 or len(children(el)) != 1:
            raise fail(ctx, el, "the math generator takes one <math>")
        X = np.concatenate(r.coords)[nodes]
        try:
            e = Expression(text(src[0]))
            e.check_symbols(("X", "Y", "Z"))
            vals = np.broadcast_to(np.asarray(e(X=X[:, 0], Y=X[:, 1], Z=X[:, 2]), dtype=float), (len(nodes),))
        except MathError as exc:
            raise fail(ctx, src[0], str(exc)) from None
    else:
        if el.get("data_type", "scalar") != "scalar":
            raise fail(ctx, el, f"unsupported NodeData data_type {el.get('data_type')!r} (scalar)")
        vals = np.full(len(nodes), np.nan)
        for row in children(el):
            if row.tag != "node" or row.get("lid") is None:
                raise fail(ctx, row, "NodeData entries are <node lid=\"..\">")
            k = to_id(ctx, row, row.get("lid"), "lid") - 1
            if k >= len(nodes):
                raise fail(ctx, row, f"lid out of range 1..{len(nodes)}")
            vals[k] = to_float(ctx, row)
        if np.isnan(vals).any():
            raise fail(ctx, el, f"NodeData {name!r} does not give every node of {setname!r}")
    r.nodedata[name] = np.array(vals, dtype=float)


def element_data(r, ctx, el) -> None:
    kind = el.get("type") if r.spec == "4.0" else el.get("var")
    if kind in GENERATORS and r.spec == "4.0":
        _surface_to_surface_data(r, ctx, el)
        return
    if kind is None and r.spec == "4.0" and el.get("name"):
        _named_data(r, ctx, el)
        return
    if kind not in ("fiber", "mat_axis"):
        raise fail(ctx, el, f"unsupported ElementData {kind or el.get('name')!r} "
                            f"(supported: fiber, mat_axis)")
    if el.get("generator") is not None:
        raise fail(ctx, el, "generated ElementData is not supported")
    setname = el.get("elem_set")
    dom = next((d for d in r.domains if d.name == setname), None)
    if dom is None:
        raise fail(ctx, el, f"elem_set {setname!r} is not a domain")
    m = len(dom.conn)
    rows = children(el)
    lids = np.empty(len(rows), dtype=np.int64)
    for i, row in enumerate(rows):
        if row.tag not in ("e", "elem"):
            raise fail(ctx, row, "unsupported ElementData entry")
        lid = row.get("lid")
        if lid is None:
            raise fail(ctx, row, "missing lid attribute")
        lids[i] = to_id(ctx, row, lid, "lid") - 1
    if np.any(lids < 0) or np.any(lids >= m):
        bad = rows[int(np.flatnonzero((lids < 0) | (lids >= m))[0])]
        raise fail(ctx, bad, f"lid out of range 1..{m}")
    if kind == "fiber":
        try:
            vals = np.array(",".join(row.text or "" for row in rows).split(","), dtype=float)
            vals = vals.reshape(len(rows), 3)
        except ValueError:
            for row in rows:
                to_vector(ctx, row)
            raise fail(ctx, el, "bad fibre vectors") from None
        if not np.isfinite(vals).all():
            raise fail(ctx, el, "fibre vectors must be finite numbers")
        fib = dom.fibres if dom.fibres is not None else np.full((m, 3), np.nan)
        fib[lids] = vals
        dom.fibres = fib
    else:
        a = np.empty((len(rows), 3))
        d = np.empty((len(rows), 3))
        for i, row in enumerate(rows):
            got = {c.tag: to_vector(ctx, c) for c in children(row)}
            if set(got) != {"a", "d"}:
                raise fail(ctx, row, "mat_axis entry needs <a> and <d>")
            a[i], d[i] = got["a"], got["d"]
        q = dom.mat_axis if dom.mat_axis is not None else np.tile(np.eye(3), (m, 1, 1))
        q[lids] = axes_from_a_d(a, d)
        dom.mat_axis = q


DATA_TYPES = {"scalar": (), "vec3": (3,), "mat3": (3, 3)}


def _named_data(r, ctx, el) -> None:
    """Named ElementData (``data_type`` scalar, vec3 or mat3 — row by row): the values of ``type="map"``
    material parameters, kept on each domain of the elem_set by element."""
    check_attrs(ctx, el, {"name", "elem_set", "data_type"})
    dtype = el.get("data_type", "scalar")
    if dtype not in DATA_TYPES:
        raise fail(ctx, el, f"unsupported data_type {dtype!r} (scalar, vec3, mat3)")
    shape = DATA_TYPES[dtype]
    n = int(np.prod(shape)) if shape else 1
    doms = _elem_set_domains(r, ctx, el)
    sizes = [len(d.conn) for d in doms]
    out = [np.full((m,) + shape, np.nan) for m in sizes]
    for row in children(el):
        if row.tag not in ("e", "elem"):
            raise fail(ctx, row, "unsupported ElementData entry")
        lid = row.get("lid")
        if lid is None:
            raise fail(ctx, row, "missing lid attribute")
        k = to_id(ctx, row, lid, "lid") - 1
        if k >= sum(sizes):
            raise fail(ctx, row, f"lid out of range 1..{sum(sizes)}")
        v = to_float(ctx, row) if n == 1 else to_vector(ctx, row, n).reshape(shape)
        if not np.isfinite(v).all():
            raise fail(ctx, row, "ElementData values must be finite numbers")
        for di, m in enumerate(sizes):    # lids run over the set's domains in order
            if k < m:
                out[di][k] = v
                break
            k -= m
    for d, v in zip(doms, out, strict=True):
        d.maps[el.get("name")] = v


def _elem_set_domains(r, ctx, el) -> list:
    """The domains of an ElementData's elem_set: a domain name or ``@part_list:NAME``."""
    setname = el.get("elem_set") or ""
    if setname.startswith("@part_list:"):
        plist = setname.split(":", 1)[1]
        if plist not in r.partlists:
            raise fail(ctx, el, f"unknown part list {plist!r}")
        names = r.partlists[plist]
    elif setname.startswith("@"):
        raise fail(ctx, el, f"unsupported elem_set reference {setname!r}")
    else:
        names = [setname]
    doms = []
    for nm in names:
        dom = next((d for d in r.domains if d.name == nm), None)
        if dom is None:
            raise fail(ctx, el, f"elem_set {setname!r}: {nm!r} is not a domain")
        doms.append(dom)
    return doms


def _surface_to_surface_data(r, ctx, el) -> None:
    """FEBio's "surface-to-surface vector" generator (fibre_generators): per-element fibres."""
    from .mesh import surface_nodes

    check_attrs(ctx, el, {"name", "elem_set", "type"})
    doms = _elem_set_domains(r, ctx, el)
    opts = {"normal": np.array([0.0, 0.0, 1.0]), "cross": False, "in_angle": 0.0, "out_angle": 0.0}
    surf = {}
    for ch in children(el):
        if ch.tag in ("surface1", "surface2"):
            surf[ch.tag] = surface_nodes(r, ctx, ch, text(ch))
        elif ch.tag == "normal":
            opts["normal"] = to_vector(ctx, ch)
        elif ch.tag == "cross":
            opts["cross"] = to_bool(ctx, ch)
        elif ch.tag in ("in_angle", "out_angle"):
            opts[ch.tag] = to_float(ctx, ch)
        else:
            raise fail(ctx, ch, "unsupported surface-to-surface vector setting")
    if set(surf) != {"surface1", "surface2"}:
        raise fail(ctx, el, "surface-to-surface vector needs <surface1> and <surface2>")
    name = el.get("name")
    for d in doms:
        want = r.fibre_maps.get(d.material)
        if want is not None and name != want:
            raise fail(ctx, el, f"domain {d.name!r}: material {d.material!r} maps fibres from "
                                f"{want!r}, not {name!r}")
    X = np.concatenate(r.coords)
    try:
        vecs = surface_to_surface_vectors(X, [(d.conn, d.elem_type) for d in doms], surf["surface1"],
                                          surf["surface2"], **opts)
    except NegativeJacobian as exc:
        raise fail(ctx, el, f"surface-to-surface vector: {exc}") from None
    for d, v in zip(doms, vecs, strict=True):
        if np.any(np.linalg.norm(v, axis=1) == 0):
            raise fail(ctx, el, f"domain {d.name!r}: generated fibre vector is zero")
        d.fibres = v
