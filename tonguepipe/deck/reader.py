"""Read our own decks back (lxml) into arrays: the check that what the writer streamed is what it meant.

``read_deck(path)`` follows ``<Section from="…"/>`` includes the way FEBio does when started in the deck's
folder (the path is relative to the working directory, which is the run folder), so a run deck reads
back to the full model. Ids become 0-based here; element order is the deck's (domain order).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from lxml import etree

from tonguepipe.errors import DeckError

SECTION_ORDER = ("Module", "Control", "Globals", "Material", "Mesh", "MeshDomains", "MeshData", "Boundary",
                 "Loads", "LoadData", "Output", "Step")


@dataclass
class DeckData:
    """A deck's contents. points (n_nodes, 3); node_ids (n_nodes,) as written; tets (n_el, 4) 0-based
    node indices; elem_ids (n_el,); parts: name -> (start, stop) rows of tets; fibres: domain -> (m, 3);
    fibre_lids: domain -> (m,); mat_axes: domain -> (m, 3) ``a`` axes; node_sets: name -> 0-based ids; domains: name -> material; materials:
    name -> {id, type, ascl_lc, params}; curves: id -> {name, points (k, 2)}; bcs: list of dicts;
    control: tag -> text; sections: section names in file order (after includes);
    includes: section -> path as written."""

    points: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    node_ids: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    tets: np.ndarray = field(default_factory=lambda: np.zeros((0, 4), np.int64))
    elem_ids: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    parts: dict = field(default_factory=dict)
    fibres: dict = field(default_factory=dict)
    fibre_lids: dict = field(default_factory=dict)
    mat_axes: dict = field(default_factory=dict)
    node_sets: dict = field(default_factory=dict)
    domains: dict = field(default_factory=dict)
    materials: dict = field(default_factory=dict)
    curves: dict = field(default_factory=dict)
    bcs: list = field(default_factory=list)
    control: dict = field(default_factory=dict)
    sections: list = field(default_factory=list)
    includes: dict = field(default_factory=dict)
    logfile: list = field(default_factory=list)


def _parse(path: Path) -> etree._Element:
    if not path.is_file():
        raise DeckError(f"{path}: no such deck")
    try:
        root = etree.parse(str(path), etree.XMLParser(remove_comments=True, huge_tree=True)).getroot()
    except etree.XMLSyntaxError as exc:
        raise DeckError(f"{path}: not well-formed XML ({exc})") from exc
    if root.tag != "febio_spec":
        raise DeckError(f"{path}: root element is <{root.tag}>, not <febio_spec>")
    return root


def _numbers(text: str | None, where: str) -> list[float]:
    try:
        return [float(v) for v in (text or "").split(",")]
    except ValueError as exc:
        raise DeckError(f"{where}: bad number list {text!r}") from exc


def _rows(parent: etree._Element, tag: str, idattr: str, ncols: int, where: str) -> tuple[np.ndarray, np.ndarray]:
    """Ids and values of ``<tag idattr="k">a,b,c</tag>`` children, with a fast path through one split."""
    items = parent.findall(tag)
    ids = np.array([int(e.get(idattr)) for e in items], dtype=np.int64)
    text = ",".join((e.text or "") for e in items)
    try:
        vals = np.array(text.split(","), dtype=float) if items else np.zeros(0)
    except ValueError as exc:
        raise DeckError(f"{where}: non-numeric <{tag}> value") from exc
    if vals.size != ncols * len(items):
        raise DeckError(f"{where}: every <{tag}> needs {ncols} comma-separated values")
    return ids, vals.reshape(len(items), ncols)


def resolve_sections(path: str | Path) -> tuple[list[etree._Element], dict[str, str]]:
    """The deck's top-level sections, each ``from=`` include replaced by the included deck's section."""
    path = Path(path)
    root = _parse(path)
    out, includes, cache = [], {}, {}
    for sec in root:
        if not isinstance(sec.tag, str):
            continue
        src = sec.get("from")
        if src is None:
            out.append(sec)
            continue
        inc = (path.parent / src) if not Path(src).is_absolute() else Path(src)
        key = str(inc.resolve())
        if key not in cache:
            if not inc.is_file():
                raise DeckError(f"{path}: <{sec.tag} from={src!r}>: {inc} not found (run FEBio in {path.parent})")
            cache[key] = _parse(inc)
        found = cache[key].find(sec.tag)
        if found is None:
            raise DeckError(f"{path}: <{sec.tag} from={src!r}>: {inc} has no <{sec.tag}> section")
        includes[sec.tag] = src
        out.append(found)
    return out, includes


def read_deck(path: str | Path) -> DeckData:
    """Parse a (tonguepipe-written) spec 4.0 deck and its includes into arrays."""
    path = Path(path)
    sections, includes = resolve_sections(path)
    d = DeckData(includes=includes, sections=[s.tag for s in sections])
    for sec in sections:
        reader = _READERS.get(sec.tag)
        if reader is not None:
            reader(d, sec, str(path))
    return d


def _read_control(d: DeckData, sec, where) -> None:
    for child in sec.iter():
        if child is not sec and isinstance(child.tag, str) and len(child) == 0:
            d.control[child.tag] = (child.text or "").strip()
    d.control["has_time_stepper"] = sec.find("time_stepper") is not None


def _read_material(d: DeckData, sec, where) -> None:
    for m in sec.findall("material"):
        ascl = m.find("active_contraction/ascl")
        params = {c.tag: (c.text or "").strip() for c in m if isinstance(c.tag, str) and len(c) == 0}
        d.materials[m.get("name")] = {
            "id": int(m.get("id")),
            "type": m.get("type"),
            "ascl_lc": int(ascl.get("lc")) if ascl is not None and ascl.get("lc") else None,
            "ascl": float(ascl.text) if ascl is not None else None,
            "fiber": m.find("fiber").get("type") if m.find("fiber") is not None else None,
            "params": params,
        }


def _read_mesh(d: DeckData, sec, where) -> None:
    nodes = sec.find("Nodes")
    if nodes is None:
        raise DeckError(f"{where}: <Mesh> has no <Nodes>")
    d.node_ids, d.points = _rows(nodes, "node", "id", 3, f"{where}: Nodes")
    order = np.argsort(d.node_ids, kind="stable")
    sorted_ids = d.node_ids[order]

    def to_index(ids_1: np.ndarray, what: str) -> np.ndarray:
        """Node ids as written -> 0-based rows of ``points``; DeckError for an undefined id."""
        ids_1 = np.asarray(ids_1, dtype=np.int64)
        pos = np.clip(np.searchsorted(sorted_ids, ids_1), 0, max(len(sorted_ids) - 1, 0))
        ok = sorted_ids[pos] == ids_1 if len(sorted_ids) else np.zeros(ids_1.shape, bool)
        if not np.all(ok):
            raise DeckError(f"{where}: {what}: node {int(ids_1[~ok].ravel()[0])} is not defined")
        return order[pos]

    tets, ids, start = [], [], 0
    for part in sec.findall("Elements"):
        eid, conn = _rows(part, "elem", "id", 4, f"{where}: Elements {part.get('name')}")
        t = to_index(conn.astype(np.int64), f"Elements {part.get('name')}")
        d.parts[part.get("name")] = (start, start + len(eid))
        d.control.setdefault("_elem_types", []).append(part.get("type"))
        start += len(eid)
        tets.append(t.reshape(-1, 4))
        ids.append(eid)
    d.tets = np.concatenate(tets) if tets else np.zeros((0, 4), np.int64)
    d.elem_ids = np.concatenate(ids) if ids else np.zeros(0, np.int64)
    for ns in sec.findall("NodeSet"):
        vals = np.array([int(v) for v in (ns.text or "").split(",") if v.strip()], dtype=np.int64)
        d.node_sets[ns.get("name")] = to_index(vals, f"NodeSet {ns.get('name')}")


def _read_domains(d: DeckData, sec, where) -> None:
    for dom in sec:
        if isinstance(dom.tag, str):
            d.domains[dom.get("name")] = dom.get("mat")


def _read_meshdata(d: DeckData, sec, where) -> None:
    for ed in sec.findall("ElementData"):
        kind = ed.get("type") or ed.get("var")
        d.control.setdefault("_elementdata_types", []).append(kind)
        if kind == "mat_axis":  # FEBio's alternative to fibres: the local a axis carries the fibre
            items = ed.findall("e") or ed.findall("elem")
            d.mat_axes[ed.get("elem_set")] = np.array(
                [_numbers(e.findtext("a"), f"{where}: mat_axis {ed.get('elem_set')}") for e in items], dtype=float
            ).reshape(-1, 3)
            continue
        if kind != "fiber":
            continue
        lid, vals = _rows(ed, "e", "lid", 3, f"{where}: ElementData {ed.get('elem_set')}")
        d.fibres[ed.get("elem_set")] = vals
        d.fibre_lids[ed.get("elem_set")] = lid


def _read_boundary(d: DeckData, sec, where) -> None:
    for bc in sec.findall("bc"):
        value = bc.find("value")
        d.bcs.append({
            "name": bc.get("name"),
            "type": bc.get("type"),
            "node_set": bc.get("node_set"),
            "dof": (bc.findtext("dof") or "").strip(),
            "lc": int(value.get("lc")) if value is not None and value.get("lc") else None,
            "value": float(value.text) if value is not None else None,
            "dofs": [t for t in ("x_dof", "y_dof", "z_dof") if (bc.findtext(t) or "0").strip() == "1"],
        })


def _read_loaddata(d: DeckData, sec, where) -> None:
    for lc in sec.findall("load_controller"):
        pts = [_numbers(p.text, f"{where}: load_controller {lc.get('id')}") for p in lc.findall("points/pt")]
        d.curves[int(lc.get("id"))] = {"name": lc.get("name"), "points": np.array(pts, dtype=float).reshape(-1, 2)}


def _read_output(d: DeckData, sec, where) -> None:
    for rec in sec.findall("logfile/*"):
        d.logfile.append({"kind": rec.tag, **dict(rec.attrib)})


_READERS = {
    "Control": _read_control,
    "Material": _read_material,
    "Mesh": _read_mesh,
    "MeshDomains": _read_domains,
    "MeshData": _read_meshdata,
    "Boundary": _read_boundary,
    "LoadData": _read_loaddata,
    "Output": _read_output,
}
