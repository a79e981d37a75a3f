"""Validity and quality of a tetrahedral mesh; a mesh that fails is a :class:`MeshError`.

:func:`report` measures, :func:`check` measures and raises. Checked on every mesh built and shown by
``tonguepipe mesh info``:

- every tet positively oriented in FEBio's order and not degenerate (minimum dihedral angle and radius
  ratio above small floors: a sliver with a 0.1° dihedral is as useless to the solver as an inverted tet);
- dihedral angles: minimum, 1st percentile of each tet's minimum, maximum; radius ratio 3·r_in/R_circ
  (1 = regular, 0 = flat): minimum, 1st percentile, median;
- a closed 2-manifold boundary: no face shared by more than two tets, every boundary edge shared by
  exactly two boundary faces and traversed once in each direction (consistent orientation), oriented
  outward (enclosed volume equal to the tet volume), one connected piece of tissue;
- the mesh volume within ``volume_tolerance`` (2 %) of the tissue voxel volume, when that is known;
- surface smoothness from the angles between the normals of boundary faces sharing an edge: voxel
  stair-steps put 90° on a large share of the edges (22 % on a 3x3x3 voxel cube, more on a voxelised
  blob), so the check fails when more than ``max_sharp_fraction`` (2 %) of the edges exceed
  ``sharp_angle_deg`` (60°), or when any exceeds ``fold_angle_deg`` (150°: a surface folding back on
  itself). The largest angle and the 99th percentile are reported: coarse meshes (h of 3-4 mm) facet
  thin bundles such as the styloglossi, which a few edges of 90-130° show.

Every figure is a plain float/int so the report goes straight into ``mesh.json``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tonguepipe.errors import MeshError
from tonguepipe.mesh import surface
from tonguepipe.model import Mesh

# Pairs of faces (by opposite vertex) of a tet; the dihedral angle at their shared edge is
# π − angle(n_a, n_b) for outward normals n_a, n_b.
_FACE_PAIRS = np.array([[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]])


@dataclass(frozen=True)
class Thresholds:
    """Failure thresholds of :func:`check` (angles in degrees, volume as a fraction)."""

    min_dihedral_deg: float = 1.0       # smallest dihedral angle of any tet, degrees
    min_radius_ratio: float = 0.01      # smallest radius ratio (3 r_in / r_circ, 1 for a regular tet)
    volume_tolerance: float = 0.02      # largest |mesh volume / tissue voxel volume − 1| (if known)
    sharp_angle_deg: float = 60.0       # a surface edge whose normals part by more than this is sharp, degrees
    max_sharp_fraction: float = 0.02    # largest fraction of sharp surface edges
    fold_angle_deg: float = 150.0       # a surface edge whose normals part by more than this is a fold, degrees
    max_pieces: int = 1                 # most connected pieces of the mesh


def dihedral_angles(points: np.ndarray, tets: np.ndarray) -> np.ndarray:
    """(n_el, 6) dihedral angles in degrees of each tet (any orientation)."""
    p = np.asarray(points, dtype=float)[tets]
    faces = p[:, surface.TET_FACES]  # (n_el, 4, 3 vertices, 3)
    n = np.cross(faces[:, :, 1] - faces[:, :, 0], faces[:, :, 2] - faces[:, :, 0])
    norm = np.linalg.norm(n, axis=2, keepdims=True)
    n = n / np.where(norm > 0, norm, 1.0)
    cos = -np.einsum("ekj,ekj->ek", n[:, _FACE_PAIRS[:, 0]], n[:, _FACE_PAIRS[:, 1]])
    return np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))


def radius_ratios(points: np.ndarray, tets: np.ndarray) -> np.ndarray:
    """(n_el,) radius ratio 3·r_in/R_circ: 1 for a regular tet, 0 for a flat one (sign dropped)."""
    p = np.asarray(points, dtype=float)[tets]
    a, b, c = p[:, 1] - p[:, 0], p[:, 2] - p[:, 0], p[:, 3] - p[:, 0]
    six_v = np.abs(np.einsum("ij,ij->i", a, np.cross(b, c)))
    faces = p[:, surface.TET_FACES]
    area = 0.5 * np.linalg.norm(
        np.cross(faces[:, :, 1] - faces[:, :, 0], faces[:, :, 2] - faces[:, :, 0]), axis=2
    ).sum(axis=1)
    circ = (
        (a * a).sum(1)[:, None] * np.cross(b, c)
        + (b * b).sum(1)[:, None] * np.cross(c, a)
        + (c * c).sum(1)[:, None] * np.cross(a, b)
    )
    with np.errstate(divide="ignore", invalid="ignore"):
        r_in = 0.5 * six_v / area  # 3V / A
        r_circ = np.linalg.norm(circ, axis=1) / (2.0 * six_v)
        rr = np.where(six_v > 0, 3.0 * r_in / r_circ, 0.0)
    return np.nan_to_num(rr, nan=0.0)


def _edge_runs(keys: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Sort keys; return (order, run starts, run lengths)."""
    order = np.argsort(keys, kind="stable")
    sk = keys[order]
    starts = np.flatnonzero(np.r_[True, sk[1:] != sk[:-1]]) if sk.size else np.zeros(0, dtype=np.int64)
    lengths = np.diff(np.r_[starts, sk.size])
    return order, starts, lengths


def boundary_topology(points: np.ndarray, tets: np.ndarray, sharp_angle_deg: float = 60.0) -> dict:
    """Manifoldness, orientation and smoothness of the boundary of ``tets`` (see module docstring)."""
    tets = np.asarray(tets, dtype=np.int64)
    n_nodes = int(points.shape[0])
    faces_all = surface.all_faces(tets)
    _, _, face_runs = _edge_runs(surface._face_keys(faces_all))
    faces = surface.boundary_faces(tets)
    n_f = faces.shape[0]
    # Directed edges of the boundary: (a, b) from each triangle, three per face.
    a = faces.reshape(-1)
    b = faces[:, [1, 2, 0]].reshape(-1)
    directed = a * n_nodes + b
    undirected = np.minimum(a, b) * n_nodes + np.maximum(a, b)
    _, _, dir_runs = _edge_runs(directed)
    order, starts, und_runs = _edge_runs(undirected)
    # Neighbouring face normals over edges with exactly two faces.
    normals, _ = surface.face_normals(points, faces)
    two = starts[und_runs == 2]
    f1, f2 = order[two] // 3, order[two + 1] // 3
    cos = np.clip(np.einsum("ij,ij->i", normals[f1], normals[f2]), -1.0, 1.0)
    normal_angles = np.degrees(np.arccos(cos))
    n_edges = int(und_runs.size)
    n_surface_nodes = int(np.unique(faces).size)
    enclosed = surface.enclosed_volume(points, faces) if n_f else 0.0
    return {
        "boundary_faces": n_f,
        "surface_nodes": n_surface_nodes,
        "faces_in_more_than_two_tets": int((face_runs > 2).sum()),
        "boundary_edges_not_in_two_faces": int((und_runs != 2).sum()),
        "inconsistently_oriented_edges": int((dir_runs > 1).sum()),
        "euler_characteristic": n_surface_nodes - n_edges + n_f,
        "enclosed_volume_mm3": float(enclosed),
        "max_normal_angle_deg": float(normal_angles.max()) if normal_angles.size else 0.0,
        "p99_normal_angle_deg": float(np.percentile(normal_angles, 99)) if normal_angles.size else 0.0,
        "sharp_edge_fraction": float((normal_angles > sharp_angle_deg).mean()) if normal_angles.size else 0.0,
    }


def count_pieces(n_nodes: int, tets: np.ndarray) -> int:
    """Number of connected pieces of tissue (tets joined through shared nodes)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    tets = np.asarray(tets, dtype=np.int64)
    if tets.size == 0:
        return 0
    rows = np.repeat(tets[:, 0], 3)
    cols = tets[:, 1:].reshape(-1)
    graph = coo_matrix((np.ones(rows.size, dtype=np.int8), (rows, cols)), shape=(n_nodes, n_nodes))
    used = np.zeros(n_nodes, dtype=bool)
    used[tets] = True
    _, labels = connected_components(graph, directed=False)
    return int(np.unique(labels[used]).size)


def report(
    mesh: Mesh, *, reference_volume: float | None = None, thresholds: Thresholds | None = None
) -> dict:
    """Measure ``mesh``: a JSON-able dict of figures plus ``failures`` (list of one-line reasons).

    reference_volume: the tissue voxel volume (mm³) the mesh should match, or None if unknown.
    """
    th = thresholds or Thresholds()
    points, tets = np.asarray(mesh.points, dtype=float), np.asarray(mesh.tets, dtype=np.int64)
    failures: list[str] = []
    if tets.ndim != 2 or tets.shape[1] != 4 or tets.shape[0] == 0:
        raise MeshError(f"mesh: need (n_el, 4) tets, got shape {tets.shape}")
    if tets.min() < 0 or tets.max() >= points.shape[0]:
        raise MeshError(f"mesh: element node ids outside 0..{points.shape[0] - 1}")
    vol = mesh.signed_volumes
    dih = dihedral_angles(points, tets)
    tet_min_dih = dih.min(axis=1)
    rr = radius_ratios(points, tets)
    unused = int(points.shape[0] - np.unique(tets).size)
    out: dict = {
        "nodes": mesh.n_nodes,
        "elements": mesh.n_el,
        "unused_nodes": unused,
        "volume_mm3": float(vol.sum()),
        "inverted_elements": int((vol <= 0).sum()),
        "degenerate_elements": int(((tet_min_dih < th.min_dihedral_deg) | (rr < th.min_radius_ratio)).sum()),
        "min_dihedral_deg": float(dih.min()),
        "p1_min_dihedral_deg": float(np.percentile(tet_min_dih, 1)),
        "max_dihedral_deg": float(dih.max()),
        "min_radius_ratio": float(rr.min()),
        "p1_radius_ratio": float(np.percentile(rr, 1)),
        "median_radius_ratio": float(np.median(rr)),
        "mean_edge_mm": float(_mean_edge(points, tets)),
        "pieces": count_pieces(points.shape[0], tets),
    }
    out.update(boundary_topology(points, tets, th.sharp_angle_deg))
    if out["inverted_elements"]:
        failures.append(f"{out['inverted_elements']} inverted element(s) (non-positive volume)")
    if out["degenerate_elements"]:
        failures.append(
            f"{out['degenerate_elements']} degenerate element(s) (dihedral < {th.min_dihedral_deg}° "
            f"or radius ratio < {th.min_radius_ratio})"
        )
    if unused:
        failures.append(f"{unused} node(s) used by no element")
    if out["faces_in_more_than_two_tets"]:
        failures.append(f"{out['faces_in_more_than_two_tets']} face(s) shared by more than two tets")
    if out["boundary_edges_not_in_two_faces"]:
        failures.append(
            f"boundary not a closed manifold: {out['boundary_edges_not_in_two_faces']} edge(s) "
            "not shared by exactly 2 boundary faces"
        )
    if out["inconsistently_oriented_edges"]:
        failures.append(f"boundary inconsistently oriented at {out['inconsistently_oriented_edges']} edge(s)")
    if abs(out["enclosed_volume_mm3"] - out["volume_mm3"]) > 1e-6 * max(abs(out["volume_mm3"]), 1e-12):
        failures.append("boundary not oriented outward (enclosed volume differs from the tet volume)")
    if out["pieces"] > th.max_pieces:
        failures.append(f"{out['pieces']} disconnected pieces of tissue (at most {th.max_pieces})")
    if out["sharp_edge_fraction"] > th.max_sharp_fraction:
        failures.append(
            f"surface not smooth (voxel steps?): {100 * out['sharp_edge_fraction']:.1f} % of boundary edges "
            f"have neighbouring normals more than {th.sharp_angle_deg:.0f}° apart "
            f"(> {100 * th.max_sharp_fraction:.0f} %)"
        )
    if out["max_normal_angle_deg"] > th.fold_angle_deg:
        failures.append(
            f"surface folds: neighbouring boundary normals {out['max_normal_angle_deg']:.1f}° apart "
            f"(> {th.fold_angle_deg:.0f}°)"
        )
    if reference_volume is not None:
        rel = out["volume_mm3"] / reference_volume - 1.0
        out["reference_volume_mm3"] = float(reference_volume)
        out["volume_error"] = float(rel)
        if abs(rel) > th.volume_tolerance:
            failures.append(
                f"mesh volume {out['volume_mm3']:.1f} mm³ differs from the tissue voxel volume "
                f"{reference_volume:.1f} mm³ by {100 * rel:+.2f} % (> {100 * th.volume_tolerance:.0f} %)"
            )
    out["thresholds"] = {k: getattr(th, k) for k in th.__dataclass_fields__}
    out["failures"] = failures
    out["valid"] = not failures
    return out


def _mean_edge(points: np.ndarray, tets: np.ndarray) -> float:
    p = points[tets]
    pairs = np.array([[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]])
    return float(np.linalg.norm(p[:, pairs[:, 0]] - p[:, pairs[:, 1]], axis=2).mean())


def check(
    mesh: Mesh,
    *,
    reference_volume: float | None = None,
    thresholds: Thresholds | None = None,
    name: str = "mesh",
) -> dict:
    """:func:`report`, raising MeshError (one line, every failure listed) if the mesh is invalid."""
    rep = report(mesh, reference_volume=reference_volume, thresholds=thresholds)
    if rep["failures"]:
        raise MeshError(f"{name}: invalid mesh: " + "; ".join(rep["failures"]))
    return rep
