"""Write a model folder (docs/INTERFACES.md §3) from an Assignment: model.feb, the App. A.2 fragments and
model.vtu (the assignment for ParaView) here, then model.json, mesh.npz, surface_nodes.txt,
element_order.txt and assignment.npz (per-element arrays for `assign info` and `assign render`) through
:class:`tonguepipe.layout.model.ModelDir`."""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np

from tonguepipe.assign.core import Assignment
from tonguepipe.assign.properties import MUCOSA, TISSUES
from tonguepipe.layout.model import ModelDir, ModelFiles, ModelMesh, PalateMesh
from tonguepipe.model import Mesh

from .shared import Domain, SharedModel, write_shared_model

#: How many element ids the aux fragment lists per diagnostic.
AUX_LIST_LIMIT = 2000


def mesh_hash(node_file: Path | None, element_file: Path | None, mesh: Mesh) -> str:
    """sha256 of the node file's bytes then the element file's; of the arrays when the files are absent."""
    h = hashlib.sha256()
    if node_file is not None and element_file is not None and node_file.is_file() and element_file.is_file():
        h.update(node_file.read_bytes())
        h.update(element_file.read_bytes())
    else:
        h.update(np.ascontiguousarray(mesh.points, dtype="<f8").tobytes())
        h.update(np.ascontiguousarray(mesh.tets, dtype="<i8").tobytes())
    return h.hexdigest()


def shared_model_of(a: Assignment, mesh: Mesh, comment: str = "", palate: PalateMesh | None = None) -> SharedModel:
    """The domains (one per non-empty control, then mucosa) and node sets of an assignment."""
    domains = []
    for k, name in enumerate(a.control_names):
        idx = np.flatnonzero(a.control == k)
        if idx.size:
            domains.append(Domain(name, idx, a.fibre[idx]))
    muc = np.flatnonzero(a.tissue == MUCOSA)
    if muc.size:
        domains.append(Domain("mucosa", muc, None))
    return SharedModel(
        points=mesh.points,
        tets=mesh.tets,
        domains=domains,
        fixed=a.nodes.fixed,
        hyoid=a.nodes.hyoid if a.hyoid else None,
        mandible=a.nodes.mandible if a.hyoid else None,
        comment=comment,
        aux=aux_lines(a),
        palate=palate,
    )


def aux_lines(a: Assignment) -> list[str]:
    """Diagnostics of the aux fragment (App. A.2: 'for debugging purposes')."""
    lines = [
        f"scheme {a.scheme.name}: {len(a.control_names)} controls; laminae N = {a.n_laminae}, M = {a.m_laminae}",
        f"midsagittal plane x = {a.geometry.x_mid:.4f} mm; left is {'x < x_mid' if a.geometry.left_is_low_x else 'x > x_mid'}",
        f"TV centre line: slice x = {a.centre_line.x_mm:.4f} mm, length over TV {a.centre_line.s1 - a.centre_line.s0:.3f} mm",
        f"GG bounds: left x = {a.gg_bounds.left[0]:.4f} + {a.gg_bounds.left[1]:.6f} y, right x = {a.gg_bounds.right[0]:.4f} + {a.gg_bounds.right[1]:.6f} y",
    ]
    for how, what in ((1, "26-neighbour mode"), (2, "wider neighbour search (up to 2 mm)")):
        ids = np.flatnonzero(a.how == how)
        lines.append(f"elements assigned by the {what}: {ids.size}")
        if ids.size:
            shown = ",".join(map(str, (ids[:AUX_LIST_LIMIT] + 1).tolist()))
            first = f" (first {AUX_LIST_LIMIT})" if ids.size > AUX_LIST_LIMIT else ""
            lines.append(f"  mesh element numbers (1-based){first}: {shown}")
    for site, ids in a.nodes.per_site.items():
        lines.append(f"attachment {site}: {ids.size} nodes within 2 mm")
        if ids.size == 0:
            lines.append(f"  WARNING: no mesh node near attachment site {site}")
    return lines


def write_model_vtu(a: Assignment, mesh: Mesh, path: Path) -> Path:
    """The assignment for ParaView, in mesh order: cell data ``control`` (index into model.json's
    ``controls``, −1 = none), ``tissue`` (index into ``tissues``), ``fibre`` (unit vectors), ``tv_lamina``
    and ``gg_lamina`` (−1 outside TV/GG); point data ``fixed`` (1 at bone attachments) and, for a model
    with bone shifts, ``hyoid`` and ``mandible``."""
    from tonguepipe.solver.vtu import write_vtu

    def mark(idx) -> np.ndarray:
        m = np.zeros(mesh.n_nodes, dtype=np.uint8)
        m[np.asarray(idx, dtype=np.int64)] = 1
        return m

    points = {"fixed": mark(a.nodes.fixed)}
    if a.hyoid:
        points |= {"hyoid": mark(a.nodes.hyoid), "mandible": mark(a.nodes.mandible)}
    cells = {"control": a.control, "tissue": a.tissue, "fibre": a.fibre, "tv_lamina": a.tv_lamina,
             "gg_lamina": a.gg_lamina}
    return write_vtu(path, mesh.points, [("tetra", mesh.tets)], point_data=points,
                     cell_data={k: [np.asarray(v)] for k, v in cells.items()})


def write_model_dir(
    a: Assignment,
    mesh: Mesh,
    out_dir: str | Path,
    *,
    base: str = "mesh",
    mesh_hash_hex: str = "",
    mesh_source: str = "",
    anatomy_source: str = "",
    palate: tuple[PalateMesh, dict] | None = None,
) -> dict:
    """Write the model folder and return its model.json dict; ``palate``: the contact pair of
    :func:`tonguepipe.assign.palate.palate_contact` and its summary (model.json's ``palate``)."""
    from tonguepipe.mesh.surface import boundary_nodes

    files = ModelFiles(Path(out_dir))
    files.folder.mkdir(parents=True, exist_ok=True)
    comment = f"tonguepipe shared model: scheme {a.scheme.name}, mesh sha256 {mesh_hash_hex[:16]}; run decks read these sections with from="
    shared = shared_model_of(a, mesh, comment, palate[0] if palate else None)
    paths = write_shared_model(shared, files, base)
    write_model_vtu(a, mesh, files.vtu)
    y = mesh.points[:, 1]
    tip = int(np.flatnonzero(y == y.max())[0])
    counts = a.control_counts()
    info = {
        "scheme": a.scheme.name,
        "controls": a.control_names,
        "control_elements": counts,
        "n_nodes": mesh.n_nodes,
        "n_el": mesh.n_el,
        "mesh_hash": mesh_hash_hex,
        "tip_node": tip,
        "surface_nodes_file": files.surface_nodes.name,
        "fixed_nodes": {s: int(v.size) for s, v in a.nodes.per_site.items()},
        "hyoid": bool(a.hyoid),
        "node_ids_1based": True,
        "vtu_file": files.vtu.name,
        "domains": [d.name for d in shared.domains],
        "empty_controls": [n for n in a.control_names if counts[n] == 0],
        "fixed_total": int(a.nodes.fixed.size),
        "hyoid_nodes": int(a.nodes.hyoid.size) if a.hyoid else 0,
        "mandible_nodes": int(a.nodes.mandible.size) if a.hyoid else 0,
        "shift_per_mm": a.shift_per_mm,
        "shift": a.scheme.shift,
        "muscle_law": a.scheme.muscle_law,
        "midsagittal_x_mm": a.geometry.x_mid,
        "muscle_elements": a.tissue_counts(),
        "muscle_volumes_mm3": {k: round(v, 6) for k, v in a.tissue_volumes().items()},
        "fallback_elements": {"neighbours26": int((a.how == 1).sum()), "wider": int((a.how == 2).sum())},
        "fibre_sources": a.fibre_source_counts(),
        "n_laminae": a.n_laminae,
        "m_laminae": a.m_laminae,
        "fragments": {k: p.name for k, p in paths.items() if k != "model"},
        "mesh": mesh_source,
        "anatomy": anatomy_source,
        "tissues": list(TISSUES),
    }
    if palate is not None:
        info["palate"] = palate[1]
    assignment = {"tissue": a.tissue, "code": a.code, "how": a.how, "tv_lamina": a.tv_lamina,
                  "gg_lamina": a.gg_lamina, "control": a.control, "fibre": a.fibre, "centres": mesh.centroids}
    if a.fibre_source is not None:
        assignment["fibre_source"] = a.fibre_source  # index into tonguepipe.assign.core.FIBRE_SOURCES
    return ModelDir.write(files.folder, info, model_mesh(shared, boundary_nodes(mesh.tets)), assignment,
                          palate[0] if palate else None).info


def model_mesh(shared: SharedModel, surface_nodes: np.ndarray) -> ModelMesh:
    """The shared model's mesh as the arrays of mesh.npz (FEBio element order, see ModelMesh)."""
    order = shared.element_order
    domain = np.concatenate([np.full(len(d.elements), k, np.int16) for k, d in enumerate(shared.domains)])
    fibres = np.concatenate([np.zeros((len(d.elements), 3)) if d.fibres is None else np.asarray(d.fibres, float)
                             for d in shared.domains])
    return ModelMesh(
        points=np.asarray(shared.points, np.float64),
        node_ids=np.arange(1, len(shared.points) + 1, dtype=np.int64),
        tets=np.asarray(shared.tets, np.int64)[order],
        element_order=order,
        domain=domain,
        fibres=fibres,
        surface_nodes=np.asarray(surface_nodes, np.int64),
        fixed_nodes=np.asarray(shared.fixed, np.int64),
    )


def build_model_dir(
    mesh_base: str | Path,
    anatomy_dir: str | Path,
    scheme: str | Path,
    out_dir: str | Path,
    *,
    hyoid: bool = False,
    n_laminae: int = 100,
    m_laminae: int = 20,
    muscle_law: str | None = None,
    palate: bool = False,
) -> tuple[dict, Assignment]:
    """`tonguepipe assign`: read the mesh and anatomy, run AssignProperties, write the model folder.
    ``muscle_law``: the muscle controls' law (tonguepipe.assign.schemes.MUSCLE_LAWS), None for the scheme's;
    with ``palate``, the anatomy's palate surface and the tongue-palate contact pair too (AssignError when the
    anatomy has none)."""
    from dataclasses import replace

    from tonguepipe.assign import assign_properties, load_scheme, upstream
    from tonguepipe.assign.palate import palate_contact
    from tonguepipe.assign.schemes import check_muscle_law
    from tonguepipe.errors import AssignError

    sch = load_scheme(scheme)
    if muscle_law is not None:
        sch = replace(sch, muscle_law=check_muscle_law(muscle_law))
    anatomy = upstream.read_anatomy(anatomy_dir)
    mesh = upstream.read_mesh(mesh_base)
    node_file, elem_file = upstream.mesh_files(mesh_base)
    contact = None
    if palate:
        if anatomy.palate is None:
            raise AssignError(f"{anatomy_dir}: --palate, but the anatomy has no palate surface (anatomy.toml's [palate] "
                              "table and its palate.stl; `tonguepipe anatomy phantom` writes one)")
        name = str(Path(anatomy_dir) / str(anatomy.meta.get("palate", {}).get("file", "palate.stl")))
        contact = palate_contact(mesh, anatomy.palate, name)
    a = assign_properties(anatomy, mesh, sch, hyoid=hyoid, n_laminae=n_laminae, m_laminae=m_laminae)
    resolved = upstream.mesh_base(mesh_base)
    base = (resolved or Path(mesh_base).with_suffix("")).name
    info = write_model_dir(
        a, mesh, out_dir, base=base, mesh_hash_hex=mesh_hash(node_file, elem_file, mesh),
        mesh_source=str(mesh_base), anatomy_source=str(anatomy_dir), palate=contact,
    )
    return info, a
