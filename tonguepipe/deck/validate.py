"""Structural checks of a deck against what FEBio 4 expects (FEBIO.md §3c), run on our own output.

``check_deck(path)`` returns a list of problems (empty = valid); ``validate_deck(path)`` raises DeckError
with the first. Checked: spec version; required sections present and in FEBio's section order; node and
element ids 1-based and contiguous; tet4 connectivity in range and positively oriented; every Elements
part has a SolidDomain of the same name whose material exists; every fibre ElementData names a domain
and has one lid 1..m per element of it; every trans-iso material has ``<fiber type="user"/>`` with
fibre data; every ascl / bc load curve exists; every bc node set exists; material ids 1..n contiguous.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from tonguepipe.errors import DeckError

from .reader import SECTION_ORDER, read_deck

REQUIRED_SECTIONS = ("Module", "Control", "Material", "Mesh", "MeshDomains", "LoadData", "Output")


def _contiguous(ids: np.ndarray) -> bool:
    return bool(len(ids) == 0 or np.array_equal(ids, np.arange(1, len(ids) + 1)))


def check_deck(path: str | Path) -> list[str]:
    """Problems found in the deck at ``path`` (after following its from= includes)."""
    from lxml import etree

    path = Path(path)
    problems: list[str] = []
    root = etree.parse(str(path)).getroot()
    if root.get("version") != "4.0":
        problems.append(f"febio_spec version is {root.get('version')!r}, not '4.0'")
    d = read_deck(path)
    for s in REQUIRED_SECTIONS:
        if s not in d.sections:
            problems.append(f"missing section <{s}>")
    known = [s for s in d.sections if s in SECTION_ORDER]
    if [SECTION_ORDER.index(s) for s in known] != sorted(SECTION_ORDER.index(s) for s in known):
        problems.append(f"sections out of FEBio's order: {known}")
    unknown = [s for s in d.sections if s not in SECTION_ORDER]
    if unknown:
        problems.append(f"unknown sections {unknown}")
    if not _contiguous(d.node_ids):
        problems.append("node ids are not 1..n_nodes in order")
    if not _contiguous(d.elem_ids):
        problems.append("element ids are not 1..n_el in order")
    if d.tets.size:
        if d.tets.min() < 0 or d.tets.max() >= len(d.points):
            problems.append("element connectivity refers to undefined nodes")
        else:
            p = d.points[d.tets]
            vol = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0])
            if (vol <= 0).any():
                problems.append(f"{int((vol <= 0).sum())} elements are not positively oriented")
    if any(t != "tet4" for t in d.control.get("_elem_types", [])):
        problems.append("an Elements part is not tet4")
    for part in d.parts:
        if part not in d.domains:
            problems.append(f"Elements part {part!r} has no SolidDomain")
    for dom, mat in d.domains.items():
        if dom not in d.parts:
            problems.append(f"SolidDomain {dom!r} names no Elements part")
        if mat not in d.materials:
            problems.append(f"SolidDomain {dom!r}: material {mat!r} is not defined")
    mat_ids = sorted(m["id"] for m in d.materials.values())
    if mat_ids != list(range(1, len(mat_ids) + 1)):
        problems.append(f"material ids {mat_ids} are not 1..n")
    for name, m in d.materials.items():
        if m["ascl_lc"] is not None and m["ascl_lc"] not in d.curves:
            problems.append(f"material {name!r}: ascl load curve {m['ascl_lc']} is not defined")
        if m["type"] == "trans iso Mooney-Rivlin":
            doms = [dn for dn, mn in d.domains.items() if mn == name]
            if m["fiber"] is None:
                problems.append(f"material {name!r}: trans iso Mooney-Rivlin needs a <fiber> property")
            for dn in doms:
                if dn in d.fibres and m["fiber"] != "user":
                    problems.append(f"material {name!r}: fibre ElementData for {dn!r} needs <fiber type=\"user\"/>")
                if m["fiber"] == "user" and dn not in d.fibres:
                    problems.append(f"material {name!r}: domain {dn!r} has no fibre ElementData")
            if m["params"].get("c3") in ("0", "0.0"):
                problems.append(f"material {name!r}: c3 = 0 is NaN in FEBio >= 4.6 (write 1e-12)")
    for es, f in d.fibres.items():
        if es not in d.domains:
            problems.append(f"ElementData elem_set {es!r} is not a domain name")
            continue
        a, b = d.parts.get(es, (0, 0))
        if len(f) != b - a or not _contiguous(d.fibre_lids[es]):
            problems.append(f"ElementData {es!r}: {len(f)} fibres with lids not 1..{b - a}")
        if len(f) and not np.all(np.linalg.norm(f, axis=1) > 0):
            problems.append(f"ElementData {es!r}: zero fibre vectors")
    for bc in d.bcs:
        if bc["node_set"] not in d.node_sets:
            problems.append(f"bc {bc['name']!r}: node set {bc['node_set']!r} is not defined")
        if bc["lc"] is not None and bc["lc"] not in d.curves:
            problems.append(f"bc {bc['name']!r}: load curve {bc['lc']} is not defined")
    if not any(r["kind"] == "node_data" and "ux" in r.get("data", "") for r in d.logfile):
        problems.append("logfile does not record ux;uy;uz")
    return problems


def validate_deck(path: str | Path) -> None:
    """Raise DeckError naming the deck and its first problem, if any."""
    problems = check_deck(path)
    if problems:
        more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
        raise DeckError(f"{path}: {problems[0]}{more}")
