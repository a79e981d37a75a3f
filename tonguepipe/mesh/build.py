"""Labelled volume -> smooth closed surface -> linear tetrahedra (after docs/design/numerics.md §3).

1. Tissue mask: every voxel whose consolidated value (docs/design/frame-and-units.md §4) is > 0; the largest connected piece is
   kept and internal cavities are filled, so the mesh is one solid (the change in voxels is reported).
2. Smooth surface: skimage marching cubes at level 0.5 on a Gaussian-smoothed float mask (σ = 1 voxel,
   or 0.33·h when larger, so coarse meshes do not try to follow features thinner than their elements),
   then Taubin smoothing (trimesh, 10 passes, volume-neutral): no voxel stair-steps. Vertices are mapped
   to the mesh frame of :mod:`tonguepipe.frame` (the z flip mirrors the surface; faces are turned outward).
3. Boundary triangles of size h: pymeshlab quadric decimation (to a few times the final face count: it
   only speeds up the next step) and isotropic explicit remeshing at target edge h, which keeps the
   vertices within h/10 of the smooth surface.
4. Tets: gmsh HXT (``Mesh.Algorithm3D = 10``) fills the closed triangulation, interior size h
   (``Mesh.MeshSizeMin = Max = h``), keeping the boundary triangles as they are.
   docs/design/numerics.md §3 measured gmsh's own route (classifySurfaces + createGeometry, then gmsh remeshes the
   surface); on the phantom's 330k-triangle surface that took > 60 s to classify and hung in the 2-D
   mesher at coarse sizes, so the surface is remeshed by pymeshlab instead.
5. Size targeting: gmsh gives tets ≈ 4.0·V/h³ and nodes ≈ tets/5.5 (the selection measurement of docs/design/numerics.md §3 says 5.3), so
   ``h0 = (4.0·V/(5.5·N))^(1/3)``; steps 3-4 are repeated with ``h ← h·(n/N)^(1/3)`` until the node
   count lies within ``node_tolerance`` (±5 %, inside the ±10 % promised) or ``max_iterations`` runs.
6. Volume: a polyhedron with its vertices on a curved surface lies inside it (chord error ~ h²·κ), so
   coarse meshes lose volume. If the mesh volume is off the tissue voxel volume by more than
   ``volume_correct_above`` (0.5 %), the smooth surface is offset along its normals by the missing
   volume over its area and the mesh rebuilt (at most ``volume_corrections`` times).
7. Orientation after the frame transform: any tet with (p1-p0)x(p2-p0)·(p3-p0) < 0 gets nodes 2 and 3
   swapped; then :func:`tonguepipe.mesh.quality.check` (volume against the tissue voxel volume) must pass.

Deterministic for the same inputs: gmsh runs with ``Mesh.RandomSeed`` = seed and one thread by default
(HXT with several threads numbers nodes differently from run to run).
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field

import numpy as np

from tonguepipe.errors import MeshError
from tonguepipe.mesh import quality, surface
from tonguepipe.model import Anatomy, Mesh

log = logging.getLogger(__name__)

#: gmsh HXT on a smooth tongue-like surface (docs/design/numerics.md §3): tets ≈ TETS_PER_H3·V/h³, nodes ≈ tets/5.5.
TETS_PER_H3 = 4.0
TETS_PER_NODE = 5.5
#: Gaussian σ of the mask, per mm of element size (σ = 1 voxel at h ≈ 1 mm, the 46k-node mesh).
SIGMA_PER_H = 0.33
#: Decimate the marching-cubes surface to this many times the faces of the remeshed one (speed only).
DECIMATE_FACTOR = 8
#: Area of an equilateral triangle of edge h is 0.433·h²: remeshed faces ≈ A/(0.433·h²).
EQUILATERAL_AREA = math.sqrt(3) / 4


@dataclass(frozen=True)
class BuildOptions:
    """How a mesh is built (recorded in mesh.json). Lengths in mm."""

    target_nodes: int | None = None
    edge_length: float | None = None
    seed: int = 1
    threads: int = 1
    sigma_voxels: float | None = None  # Gaussian smoothing of the mask, voxels; None: max(1, SIGMA_PER_H·h/spacing)
    taubin_iterations: int = 10        # Taubin smoothing passes of the marching-cubes surface
    remesh_iterations: int = 10        # pymeshlab's isotropic remeshing passes
    node_tolerance: float = 0.05       # accepted |nodes / target_nodes − 1| of the size targeting
    max_iterations: int = 4            # size-targeting rounds at most
    volume_correct_above: float = 0.005  # |mesh / tissue volume − 1| above which the surface is offset
    volume_corrections: int = 2        # volume corrections at most


@dataclass
class BuildResult:
    """A built and checked mesh with its quality report and how it was made."""

    mesh: Mesh
    report: dict
    options: BuildOptions
    info: dict = field(default_factory=dict)


# --------------------------------------------------------------------------------------------- mask
def _consolidate(labels: np.ndarray) -> np.ndarray:
    """The consolidated 0–8 grid of docs/design/frame-and-units.md §4 (the anatomy stage's function)."""
    from tonguepipe.anatomy.formats import consolidate

    return consolidate(labels)


def tissue_mask(anatomy: Anatomy) -> np.ndarray:
    """(I, J, K) bool: voxels whose consolidated value is > 0 (bone and empty excluded)."""
    return _consolidate(anatomy.labels) > 0


def clean_mask(mask: np.ndarray) -> tuple[np.ndarray, int]:
    """Keep the largest 6-connected piece and fill its cavities; returns (mask, voxels added − removed).

    Works on the tissue's bounding box (+1 voxel) only: the full ROI is 40 M voxels, the tongue a few %.
    """
    from scipy import ndimage

    if not mask.any():
        raise MeshError("anatomy: no tissue voxels (consolidated grid is all 0)")
    idx = np.argwhere(mask)
    lo = np.maximum(idx.min(axis=0) - 1, 0)
    hi = np.minimum(idx.max(axis=0) + 2, mask.shape)
    box = tuple(slice(a, b) for a, b in zip(lo, hi, strict=True))
    sub = mask[box]
    labels, n = ndimage.label(sub)
    if n > 1:
        sizes = np.bincount(labels.ravel())
        sizes[0] = 0
        sub = labels == int(np.argmax(sizes))
    filled = ndimage.binary_fill_holes(sub)
    out = np.zeros(mask.shape, dtype=bool)
    out[box] = filled
    return out, int(np.count_nonzero(filled)) - int(np.count_nonzero(mask))


# --------------------------------------------------------------------------------------------- surface
def extract_surface(
    mask: np.ndarray, spacing: float, *, sigma_voxels: float = 1.0, taubin_iterations: int = 10
) -> tuple[np.ndarray, np.ndarray]:
    """Smooth closed surface of a voxel mask: (vertices (n, 3) mm in the mesh frame, outward faces (m, 3)).

    ``mask`` is indexed [i, j, k] with k growing downwards (docs/design/frame-and-units.md §2); the frame is that of
    :func:`tonguepipe.frame.voxel_to_mm` for ``mask.shape``.
    """
    import trimesh
    from scipy import ndimage
    from skimage import measure

    from tonguepipe.frame import voxel_to_mm

    idx = np.argwhere(mask)
    pad = int(math.ceil(3 * sigma_voxels)) + 2
    lo = idx.min(axis=0) - pad
    hi = idx.max(axis=0) + pad + 1
    # Crop (with zero padding) so the filter and marching cubes run on the tissue's box only.
    box = np.zeros(tuple(hi - lo), dtype=np.float32)
    src_lo = np.maximum(lo, 0)
    src_hi = np.minimum(hi, mask.shape)
    box[tuple(slice(a - l0, b - l0) for a, b, l0 in zip(src_lo, src_hi, lo, strict=True))] = mask[
        tuple(slice(a, b) for a, b in zip(src_lo, src_hi, strict=True))
    ]
    if sigma_voxels > 0:
        box = ndimage.gaussian_filter(box, sigma_voxels)
    verts, faces, _, _ = measure.marching_cubes(box, level=0.5, allow_degenerate=False)
    ijk = verts + lo  # back to voxel indices of the full grid
    tm = trimesh.Trimesh(vertices=ijk, faces=faces, process=True)
    if taubin_iterations > 0:
        trimesh.smoothing.filter_taubin(tm, iterations=taubin_iterations)
    points = voxel_to_mm(np.asarray(tm.vertices), shape=mask.shape, spacing=spacing)
    faces = np.asarray(tm.faces, dtype=np.int64)
    if surface.enclosed_volume(points, faces) < 0:  # the z flip mirrored it: turn the faces outward
        faces = faces[:, [0, 2, 1]]
    return points, faces


# --------------------------------------------------------------------------------------------- remesh
def remesh_surface(
    points: np.ndarray, faces: np.ndarray, h: float, *, iterations: int = 10
) -> tuple[np.ndarray, np.ndarray]:
    """Isotropic triangles of edge ≈ h (mm) on a closed surface (pymeshlab); outward faces kept outward."""
    import pymeshlab

    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(vertex_matrix=points, face_matrix=faces.astype(np.int32)))
    ms.meshing_isotropic_explicit_remeshing(
        iterations=iterations,
        targetlen=pymeshlab.PureValue(h),
        featuredeg=180.0,  # a smooth surface: no feature edges to keep
        maxsurfdist=pymeshlab.PureValue(h / 10),
    )
    return _outward_surface(ms)


def decimate_surface(points: np.ndarray, faces: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray]:
    """Quadric decimation (pymeshlab) to ~8x the faces a remesh at edge h makes; no-op if already fewer.

    Only a speed-up: the remesher's cost grows with its input, and marching cubes gives ~10 faces per
    voxel face area; 8x the final count keeps the shape to well under h/10.
    """
    import pymeshlab

    area = float(surface.face_normals(points, faces)[1].sum())
    wanted = int(max(DECIMATE_FACTOR * area / (EQUILATERAL_AREA * h * h), 5000))
    if faces.shape[0] <= wanted:
        return points, faces
    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(vertex_matrix=points, face_matrix=faces.astype(np.int32)))
    ms.meshing_decimation_quadric_edge_collapse(
        targetfacenum=wanted, preservenormal=True, preservetopology=True
    )
    return _outward_surface(ms)


def _outward_surface(ms) -> tuple[np.ndarray, np.ndarray]:
    """(points, faces) of a pymeshlab MeshSet's current mesh, the faces turned outward (positive enclosed
    volume) where pymeshlab left them inward."""
    m = ms.current_mesh()
    v = np.asarray(m.vertex_matrix(), dtype=float)
    f = np.asarray(m.face_matrix(), dtype=np.int64)
    if surface.enclosed_volume(v, f) < 0:
        f = f[:, [0, 2, 1]]
    return v, f


def tetrahedralise(
    points: np.ndarray, faces: np.ndarray, h: float, *, seed: int = 1, threads: int = 1
) -> tuple[np.ndarray, np.ndarray]:
    """Fill a closed triangulation with gmsh HXT tets of size h: (points (n, 3), tets (m, 4), unoriented).

    The boundary triangles are kept as given (a discrete surface without parametrisation is not remeshed).
    """
    import gmsh

    gmsh.initialize(readConfigFiles=False, interruptible=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.option.setNumber("General.Verbosity", 1)
        gmsh.option.setNumber("General.NumThreads", threads)
        gmsh.option.setNumber("Mesh.MaxNumThreads3D", threads)
        gmsh.option.setNumber("Mesh.RandomSeed", seed)
        gmsh.option.setNumber("Mesh.Algorithm3D", 10)
        gmsh.option.setNumber("Mesh.MeshSizeMin", h)
        gmsh.option.setNumber("Mesh.MeshSizeMax", h)
        gmsh.option.setNumber("Mesh.MeshSizeFromPoints", 0)
        gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 0)
        gmsh.option.setNumber("Mesh.MeshSizeExtendFromBoundary", 0)
        gmsh.option.setNumber("Mesh.Optimize", 1)
        gmsh.model.add("tongue")
        tag = gmsh.model.addDiscreteEntity(2)
        gmsh.model.mesh.addNodes(2, tag, np.arange(1, points.shape[0] + 1, dtype=np.uint64), points.ravel())
        gmsh.model.mesh.addElementsByType(tag, 2, [], (faces + 1).astype(np.uint64).ravel())
        loop = gmsh.model.geo.addSurfaceLoop([tag])
        gmsh.model.geo.addVolume([loop])
        gmsh.model.geo.synchronize()
        gmsh.model.mesh.generate(3)
        tags, coords, _ = gmsh.model.mesh.getNodes()
        _, tet_nodes = gmsh.model.mesh.getElementsByType(4)
    except Exception as exc:
        raise MeshError(f"gmsh failed to tetrahedralise the surface at size {h:.3f} mm ({exc})") from None
    finally:
        gmsh.finalize()
    if len(tet_nodes) == 0:
        raise MeshError(f"gmsh produced no tetrahedra at size {h:.3f} mm (surface not closed?)")
    tags = np.asarray(tags, dtype=np.int64)
    lookup = np.full(int(tags.max()) + 1, -1, dtype=np.int64)
    lookup[tags] = np.arange(tags.size)
    tets = lookup[np.asarray(tet_nodes, dtype=np.int64).reshape(-1, 4)]
    coords = np.asarray(coords, dtype=float).reshape(-1, 3)
    # Keep only nodes used by tets, renumbered in gmsh's order (surface nodes first).
    used, inverse = np.unique(tets, return_inverse=True)
    return coords[used], inverse.reshape(tets.shape).astype(np.int64)


def signed_volumes(points: np.ndarray, tets: np.ndarray) -> np.ndarray:
    """(n_el,) signed tet volumes, mm³ (positive in FEBio's node order)."""
    p = points[tets]
    return np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0]) / 6.0


def _vertex_normals(points: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(n, 3) unit area-weighted vertex normals of an outward triangle surface."""
    cr = np.cross(points[faces[:, 1]] - points[faces[:, 0]], points[faces[:, 2]] - points[faces[:, 0]])
    acc = np.zeros_like(points)
    for c in range(3):
        np.add.at(acc, faces[:, c], cr)
    norm = np.linalg.norm(acc, axis=1, keepdims=True)
    return acc / np.where(norm > 0, norm, 1.0)


def _mesh_at_size(points_s, faces_s, h: float, options: BuildOptions, tries: list[dict]):
    """Remesh the surface at h, fill it with tets; append a record to ``tries``; (points, tets)."""
    t0 = time.perf_counter()
    v, f = remesh_surface(points_s, faces_s, h, iterations=options.remesh_iterations)
    t1 = time.perf_counter()
    points, tets = tetrahedralise(v, f, h, seed=options.seed, threads=options.threads)
    tries.append(
        {
            "h_mm": round(h, 5),
            "nodes": int(points.shape[0]),
            "elements": int(tets.shape[0]),
            "remesh_s": round(t1 - t0, 2),
            "tets_s": round(time.perf_counter() - t1, 2),
        }
    )
    log.info("h = %.4f mm -> %d nodes", h, points.shape[0])
    return points, tets


def _mesh_at_target(
    points_s: np.ndarray, faces_s: np.ndarray, h: float, options: BuildOptions, tries: list[dict]
) -> tuple[np.ndarray, np.ndarray, float]:
    """Mesh a surface at size ``h`` (edge-length mode) or iterate ``h`` onto the node target.

    Appends one dict per try to ``tries`` (the one kept gets ``kept``); returns (points, tets, h).
    """
    if options.target_nodes is None:
        points, tets = _mesh_at_size(points_s, faces_s, h, options, tries)
        tries[-1]["kept"] = True
        return points, tets, h
    target = int(options.target_nodes)
    best = None
    for _ in range(max(1, options.max_iterations)):
        points, tets = _mesh_at_size(points_s, faces_s, h, options, tries)
        n = points.shape[0]
        if best is None or abs(n / target - 1) < abs(best[0].shape[0] / target - 1):
            best = (points, tets, h, tries[-1])
        if abs(n / target - 1) <= options.node_tolerance:
            break
        h *= (n / target) ** (1.0 / 3.0)
    best[3]["kept"] = True
    return best[:3]


def orient_positive(points: np.ndarray, tets: np.ndarray) -> np.ndarray:
    """A copy of ``tets`` with nodes 2 and 3 swapped wherever the signed volume is negative."""
    p = points[tets]
    vol = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0])
    out = tets.copy()
    neg = vol < 0
    out[neg, 2], out[neg, 3] = tets[neg, 3], tets[neg, 2]
    return out


def initial_size(volume_mm3: float, target_nodes: int) -> float:
    """Edge length h (mm) expected to give ``target_nodes`` nodes in a volume of ``volume_mm3``."""
    return (TETS_PER_H3 * volume_mm3 / (TETS_PER_NODE * target_nodes)) ** (1.0 / 3.0)


# --------------------------------------------------------------------------------------------- driver
def build(anatomy: Anatomy, options: BuildOptions) -> BuildResult:
    """Build, orient and check a mesh of ``anatomy``'s tissue; raises MeshError if it fails."""
    if (options.target_nodes is None) == (options.edge_length is None):
        raise MeshError("mesh build: give exactly one of target nodes or edge length")
    if options.target_nodes is not None and options.target_nodes < 50:
        raise MeshError(f"mesh build: target of {options.target_nodes} nodes is too small (need >= 50)")
    if options.edge_length is not None and not options.edge_length > 0:
        raise MeshError(f"mesh build: edge length must be > 0 mm, got {options.edge_length}")
    t0 = time.perf_counter()
    log.info("tissue mask")
    raw = tissue_mask(anatomy)
    mask, voxel_change = clean_mask(raw)
    voxel_volume = float(np.count_nonzero(mask)) * anatomy.spacing**3
    h = options.edge_length or initial_size(voxel_volume, int(options.target_nodes))
    sigma = options.sigma_voxels
    if sigma is None:
        # Smooth at the element scale: features much thinner than h cannot be meshed smoothly anyway.
        sigma = max(1.0, SIGMA_PER_H * h / anatomy.spacing)
    log.info("surface: marching cubes and Taubin smoothing")
    points_s, faces_s = extract_surface(
        mask, anatomy.spacing, sigma_voxels=sigma, taubin_iterations=options.taubin_iterations
    )
    n_mc_faces = int(faces_s.shape[0])
    log.info("surface: decimation")
    points_s, faces_s = decimate_surface(points_s, faces_s, 0.8 * h)
    log.info("tetrahedra at h = %.4f mm", h)
    normals_s = _vertex_normals(points_s, faces_s)
    surface_area = float(surface.face_normals(points_s, faces_s)[1].sum())
    t_surface = time.perf_counter() - t0
    tries: list[dict] = []
    offset = 0.0
    for correction in range(options.volume_corrections + 1):
        shifted = points_s + offset * normals_s if offset else points_s
        points, tets, h = _mesh_at_target(shifted, faces_s, h, options, tries)
        tets = orient_positive(points, tets)
        kept = next(t for t in reversed(tries) if t.get("kept"))
        # A polyhedron with its vertices on a curved surface cuts inside it (chord error ~ h²·κ): at coarse
        # sizes the mesh loses volume. Offset the input surface along its normals by the missing volume
        # over the area, so the mesh straddles the smooth surface instead of lying inside it.
        mesh_volume = float(signed_volumes(points, tets).sum())
        error = mesh_volume / voxel_volume - 1.0
        kept["volume_error"] = round(error, 5)
        if abs(error) <= options.volume_correct_above or correction == options.volume_corrections:
            break
        offset += (voxel_volume - mesh_volume) / surface_area
        kept["next_offset_mm"] = round(offset, 5)
        log.info("volume error %+.2f %%: offsetting the surface by %.4f mm", 100 * error, offset)
    t_tets = time.perf_counter() - t0 - t_surface
    mesh = Mesh(points=points, tets=tets)
    log.info("quality checks")
    rep = quality.check(mesh, reference_volume=voxel_volume, name="built mesh")
    if options.target_nodes is not None and abs(mesh.n_nodes / options.target_nodes - 1) > 0.10:
        raise MeshError(
            f"mesh build: {mesh.n_nodes} nodes after {len(tries)} tries, more than 10 % from the "
            f"target {options.target_nodes}"
        )
    info = {
        "tissue_voxels": int(np.count_nonzero(raw)),
        "voxels_added_by_cleaning": voxel_change,
        "tissue_voxel_volume_mm3": voxel_volume,
        "sigma_voxels": round(sigma, 3),
        "marching_cubes_triangles": n_mc_faces,
        "smooth_surface_triangles": int(faces_s.shape[0]),
        "surface_volume_mm3": surface.enclosed_volume(points_s, faces_s),
        "surface_offset_mm": offset,
        "tries": tries,
        "edge_length_mm": h,
        "time_surface_s": round(t_surface, 3),
        "time_tets_s": round(t_tets, 3),
        "time_total_s": round(time.perf_counter() - t0, 3),
    }
    return BuildResult(mesh=mesh, report=rep, options=options, info=info)


def build_mesh(
    anatomy: Anatomy,
    *,
    target_nodes: int | None = None,
    edge_length: float | None = None,
    seed: int = 1,
    **options,
) -> Mesh:
    """Contract entry point (docs/INTERFACES.md §2): the checked, positively oriented mesh of the tissue.

    Give ``target_nodes`` (hit within ±10 %) or ``edge_length`` (mm). Extra keywords go to
    :class:`BuildOptions`. Raises MeshError if the mesh fails :func:`tonguepipe.mesh.quality.check`.
    """
    opts = BuildOptions(target_nodes=target_nodes, edge_length=edge_length, seed=seed, **options)
    return build(anatomy, opts).mesh
