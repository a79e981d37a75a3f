"""The surface subset of docs/design/pipeline.md §5 (dissertation §5.2.2): real mesh nodes that represent the tongue's shape.

The boundary of the tet mesh is decimated by quadric edge collapse (Garland & Heckbert 1997) to about
2,000 triangles with vertex placement restricted to an endpoint of each collapsed edge, so every kept vertex
is an original mesh node (docs/design/numerics.md §4: pymeshlab with ``optimalplacement=False``; the original node id
travels through the decimation as a per-vertex scalar). On the dissertation's mesh this gives ~960 nodes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tonguepipe.errors import AnalysisError

#: Triangles kept by the decimation (the dissertation's choice, §5.2.2).
TARGET_FACES = 2000


@dataclass(frozen=True)
class SurfaceSubset:
    """Kept surface nodes and the decimated triangles over them.

    node_ids: sorted (n_sub,) int64 0-based ids into the mesh's nodes.
    faces: (n_faces, 3) int64 triangles in *local* indices into ``node_ids`` (outward as the input surface).
    """

    node_ids: np.ndarray
    faces: np.ndarray

    @property
    def n_nodes(self) -> int:
        return int(self.node_ids.shape[0])

    @property
    def mesh_faces(self) -> np.ndarray:
        """(n_faces, 3) the triangles in the mesh's own 0-based node ids."""
        return self.node_ids[self.faces]


def decimate_surface(points: np.ndarray, faces: np.ndarray, target_faces: int = TARGET_FACES) -> SurfaceSubset:
    """Quadric-collapse a triangle surface to ``target_faces`` triangles, keeping original vertices.

    points: (n_nodes, 3) mm. faces: (n_faces, 3) 0-based ids into ``points`` (only the referenced nodes
    matter). A surface already at or below the target is returned whole.
    """
    import pymeshlab  # heavy: import on use

    faces = np.asarray(faces, dtype=np.int64)
    if faces.ndim != 2 or faces.shape[1] != 3 or faces.shape[0] == 0:
        raise AnalysisError(f"surface subset: need (n, 3) triangles, got shape {faces.shape}")
    ids = np.unique(faces)
    if ids[-1] >= len(points) or ids[0] < 0:
        raise AnalysisError(f"surface subset: triangle node id {ids[-1]} outside the {len(points)} points")
    local = np.searchsorted(ids, faces)
    if faces.shape[0] <= target_faces:
        return SurfaceSubset(node_ids=ids, faces=local)
    ms = pymeshlab.MeshSet()
    # The original id rides along as a vertex scalar: it survives collapses unchanged (docs/design/numerics.md §4).
    ms.add_mesh(pymeshlab.Mesh(np.asarray(points, float)[ids], local, v_scalar_array=ids.astype(np.float64)))
    ms.meshing_decimation_quadric_edge_collapse(
        targetfacenum=int(target_faces), optimalplacement=False, preservetopology=True, autoclean=True
    )
    ms.meshing_remove_unreferenced_vertices()
    m = ms.current_mesh()
    kept = np.rint(m.vertex_scalar_array()).astype(np.int64)
    out_faces = np.asarray(m.face_matrix(), dtype=np.int64)
    # Re-express the triangles over the sorted kept ids.
    order = np.argsort(kept)
    rank = np.empty_like(order)
    rank[order] = np.arange(order.size)
    return SurfaceSubset(node_ids=kept[order], faces=rank[out_faces])


def surface_subset(points: np.ndarray, tets: np.ndarray, target_faces: int = TARGET_FACES) -> SurfaceSubset:
    """The surface subset of a tet mesh: its boundary (mesh.surface.boundary_faces) decimated.

    points: (n_nodes, 3) mm; tets: (n_el, 4) 0-based, positively oriented.
    """
    from tonguepipe.mesh.surface import boundary_faces

    tets = np.asarray(tets, dtype=np.int64)
    if tets.ndim != 2 or tets.shape[1] != 4 or tets.shape[0] == 0:
        raise AnalysisError(f"surface subset: need (n_el, 4) tets, got shape {tets.shape}")
    return decimate_surface(points, boundary_faces(tets), target_faces)
