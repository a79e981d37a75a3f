"""``<Mesh>`` (spec 2.5: ``<Geometry>``): nodes, element parts, node/element sets, surfaces, part lists
(``FEBioMeshSection4``)."""

from __future__ import annotations

import numpy as np

from .xml import MAX_ID, children, fail, parse_id_list, set_name, text, to_id, to_ids, to_vector

NODES_PER_ELEMENT = {"tet4": 4, "hex8": 8}
SURFACE_FACE_NODES = {"tri3": 3, "quad4": 4, "tri6": 6, "quad8": 8, "quad9": 9}


def read_section(r, ctx, el) -> None:
    for ch in children(el):
        t = ch.tag
        if t == "Nodes":
            _nodes(r, ctx, ch)
        elif t == "Elements":
            _elements(r, ctx, ch)
        elif t == "NodeSet":
            r.nodesets[set_name(ctx, ch)] = r.node_indices(ctx, ch, set_ids(ctx, ch, ("n", "node")))
        elif t == "ElementSet":
            r.elemsets_ids[set_name(ctx, ch)] = np.array(set_ids(ctx, ch, ("e", "elem")), dtype=np.int64)
            r.elemset_order.append(set_name(ctx, ch))
        elif t == "Surface":
            _surface(r, ctx, ch)
        elif t == "DiscreteSet":
            _discrete_set(r, ctx, ch)
        elif t == "SurfacePair":     # the contact pairs (feb/contact.py)
            from .contact import read_surface_pair

            read_surface_pair(r, ctx, ch)
        elif t == "PartList":
            r.partlists[set_name(ctx, ch)] = [p.strip() for p in text(ch).split(",") if p.strip()]
            r.elemset_order.append("@part_list:" + set_name(ctx, ch))
        else:
            raise fail(ctx, ch, "unsupported Mesh entry")


def _surface(r, ctx, el) -> None:
    """A <Surface>: its name and the FEBio ids of the nodes of its faces (for @surface: node sets and
    the surface-to-surface fibre generator)."""
    name = el.get("name", "")
    r.surfaces.add(name)
    ids = []
    facets: dict[str, list] = {}
    ordered = r.surface_facet_list.setdefault(name, [])
    for f in children(el):
        if f.tag not in SURFACE_FACE_NODES:
            raise fail(ctx, f, f"unsupported surface facet {f.tag!r} "
                               f"(supported: {', '.join(SURFACE_FACE_NODES)})")
        nid = to_ids(ctx, f, f.text or "", "facet node id")
        if len(nid) != SURFACE_FACE_NODES[f.tag]:
            raise fail(ctx, f, f"expected {SURFACE_FACE_NODES[f.tag]} node ids")
        ids.extend(nid)
        facets.setdefault(f.tag, []).append(nid)
        ordered.append(nid)
    r.surface_node_ids[name] = np.unique(np.array(ids, dtype=np.int64))
    r.surface_facets[name] = {k: np.array(v, dtype=np.int64) for k, v in facets.items()}
    r.surface_where[name] = (ctx, el)


def _discrete_set(r, ctx, el) -> None:
    """A <DiscreteSet>: node pairs ``<delem>n1,n2</delem>`` (FEBio ids; the springs of a <discrete>)."""
    name = set_name(ctx, el)
    pairs = []
    for d in children(el):
        if d.tag != "delem":
            raise fail(ctx, d, "unsupported DiscreteSet entry (delem)")
        nid = to_ids(ctx, d, d.text or "", "node id")
        if len(nid) != 2:
            raise fail(ctx, d, "expected 2 node ids")
        pairs.append(r.node_indices(ctx, d, nid))
    if name in r.discrete_sets:
        raise fail(ctx, el, f"duplicate DiscreteSet name {name!r}")
    r.discrete_sets[name] = np.array(pairs, dtype=np.int64).reshape(-1, 2)


def surface_nodes(r, ctx, el, name: str) -> np.ndarray:
    """0-based node indices of a named <Surface>, sorted."""
    if name not in r.surface_node_ids:
        raise fail(ctx, el, f"unknown surface {name!r}")
    return np.sort(r.node_indices(ctx, el, r.surface_node_ids[name].tolist()))


def set_ids(ctx, el, child_tags) -> list[int]:
    """Ids of a set given as ``<n id=".."/>`` children and/or an id-list text."""
    ids = []
    for c in children(el):
        if c.tag not in child_tags:
            raise fail(ctx, c, "unsupported set entry")
        if c.get("id") is None:
            raise fail(ctx, c, "missing id attribute")
        ids.append(to_id(ctx, c, c.get("id")))
    try:
        ids.extend(parse_id_list(el.text or ""))
    except ValueError:
        raise fail(ctx, el, f"bad id list {text(el)[:40]!r}") from None
    return ids


def _rows(ctx, kids, tag: str, section: str, what: str, *, name_missing_id: bool = False):
    """The ids (int64) and texts of a section's rows, ``<node id="..">x,y,z</node>`` or ``<elem id="..">n1,..
    </elem>``; ``name_missing_id``: a row without an id says so (FEBio's message for nodes)."""
    ids = np.empty(len(kids), dtype=np.int64)
    texts = []
    for i, row in enumerate(kids):
        if row.tag != tag:
            raise fail(ctx, row, f"unsupported {section} entry")
        if name_missing_id and row.get("id") is None:
            raise fail(ctx, row, "missing id attribute")
        ids[i] = to_id(ctx, row, row.get("id"), what)
        texts.append(row.text or "")
    return ids, texts


def _nodes(r, ctx, el) -> None:
    kids = children(el)
    ids, texts = _rows(ctx, kids, "node", "Nodes", "node id", name_missing_id=True)
    try:
        xyz = np.array(",".join(texts).split(","), dtype=float).reshape(len(kids), 3)
    except ValueError:
        for n in kids:   # find the offending node for the message
            to_vector(ctx, n)
        raise fail(ctx, el, "bad node coordinates") from None
    bad = ~np.isfinite(xyz).all(axis=1)
    if bad.any():
        raise fail(ctx, kids[int(np.flatnonzero(bad)[0])], "node coordinates must be finite numbers")
    base = sum(len(c) for c in r.coords)
    for i, nid in enumerate(ids.tolist()):
        if nid in r.node_index:
            raise fail(ctx, kids[i], f"duplicate node id {nid}")
        r.node_index[nid] = base + i
    r.coords.append(xyz)
    r.node_id_list.append(ids)
    if el.get("name"):   # FEBio makes a node set of a named <Nodes> section
        r.nodesets[el.get("name")] = np.arange(base, base + len(ids), dtype=np.int64)


def _elements(r, ctx, el) -> None:
    from .meshdomains import add_domain, material_by_id

    etype = (el.get("type") or "").lower()
    ut4 = None
    if r.spec == "2.5" and etype == "ut4":     # spec 2.5: UT4 tets as an element type
        etype, ut4 = "tet4", dict(r.tet4_ut4 or {})
    elif r.spec == "2.5" and etype == "tet4" and r.tet4_ut4 is not None:
        ut4 = dict(r.tet4_ut4)
    if etype not in NODES_PER_ELEMENT:
        raise fail(ctx, el, f"unsupported element type {el.get('type')!r} (tet4, hex8)")
    name = el.get("name") or f"Part{len(r.parts) + 1}"
    nen = NODES_PER_ELEMENT[etype]
    kids = children(el)
    ids, texts = _rows(ctx, kids, "elem", "Elements", "element id")
    try:
        conn = np.array(",".join(texts).split(","), dtype=np.int64).reshape(len(kids), nen)
        if len(kids) and (conn.min() < 1 or conn.max() > MAX_ID):
            raise ValueError("node id out of range")
    except (ValueError, OverflowError):
        for e in kids:
            if len(to_ids(ctx, e, e.text or "", "node id")) != nen:
                raise fail(ctx, e, f"expected {nen} node ids") from None
        raise fail(ctx, el, "bad element connectivity") from None
    if name in r.parts:
        raise fail(ctx, el, f"duplicate Elements name {name!r}")
    mat = el.get("mat")
    r.parts[name] = {"type": etype, "conn_ids": conn, "ids": ids, "mat": mat, "el": el, "ctx": ctx}
    r.part_order.append(name)
    r.elemsets_ids[name] = ids
    r.elemset_order.append(name)
    if r.spec == "2.5":
        formulation = "auto" if ut4 is None else "ut4"
        add_domain(r, ctx, el, name, material_by_id(r, ctx, el, mat), formulation, None, **(ut4 or {}))
