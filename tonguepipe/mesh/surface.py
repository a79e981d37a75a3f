"""The boundary of a tetrahedral mesh: outward triangles and surface node ids.

Contract (docs/INTERFACES.md §2): ``boundary_faces(tets) -> (n_faces, 3)`` outward-oriented triangles in
0-based node ids, ``boundary_nodes(tets) -> sorted (n_surf,)`` ids. "Outward" assumes the tets are
positively oriented in FEBio's node order, ``(p1-p0)x(p2-p0)·(p3-p0) > 0`` (what every tonguepipe mesh is);
then each triangle's right-hand normal points out of the tissue.

Everything is vectorised over the faces: a 250k-tet mesh takes a fraction of a second.
"""

from __future__ import annotations

import numpy as np

# The four faces of a positively oriented tet, each ordered so its right-hand normal points away from
# the opposite vertex: (p1-p0)x(p2-p0) points *towards* p3, hence (0, 2, 1) and its three companions.
TET_FACES = np.array([[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]], dtype=np.int64)


def _face_keys(faces: np.ndarray) -> np.ndarray:
    """(n, 3) node-id triangles -> (n,) keys equal for the same three ids in any order."""
    s = np.sort(faces, axis=1)
    n = int(s.max()) + 1 if s.size else 1
    if n <= 2_000_000:  # n³ < 2⁶³: one int64 per face, fast to sort
        return (s[:, 0] * n + s[:, 1]) * n + s[:, 2]
    # Very large meshes: a structured view compares the three ids at once.
    s = np.ascontiguousarray(s)
    return s.view(np.dtype((np.void, s.dtype.itemsize * 3))).ravel()


def all_faces(tets: np.ndarray) -> np.ndarray:
    """(n_el, 4) tets -> (4·n_el, 3) outward faces, element e's faces at rows 4e … 4e+3."""
    tets = np.asarray(tets, dtype=np.int64)
    return tets[:, TET_FACES].reshape(-1, 3)


def boundary_face_index(tets: np.ndarray) -> np.ndarray:
    """Indices into :func:`all_faces` of the faces that belong to exactly one tet (the boundary).

    A face shared by more than two tets (a non-manifold mesh) is interior by this count; the quality
    check catches such meshes separately.
    """
    faces = all_faces(tets)
    if faces.shape[0] == 0:
        return np.zeros(0, dtype=np.int64)
    keys = _face_keys(faces)
    order = np.argsort(keys, kind="stable")
    sk = keys[order]
    # A run of equal keys of length 1 is a boundary face.
    starts = np.flatnonzero(np.r_[True, sk[1:] != sk[:-1]])
    lengths = np.diff(np.r_[starts, sk.shape[0]])
    return np.sort(order[starts[lengths == 1]])


def boundary_faces(tets: np.ndarray) -> np.ndarray:
    """(n_el, 4) positively oriented tets -> (n_faces, 3) outward boundary triangles, 0-based int64.

    The rows come in element order (element e's boundary faces before element e+1's), so the output is
    deterministic for a given mesh.
    """
    return all_faces(tets)[boundary_face_index(tets)]


def boundary_elements(tets: np.ndarray) -> np.ndarray:
    """(n_faces,) index of the tet each :func:`boundary_faces` row belongs to."""
    return boundary_face_index(tets) // 4


def boundary_nodes(tets: np.ndarray) -> np.ndarray:
    """(n_el, 4) tets -> sorted (n_surf,) int64 ids of the nodes on the boundary."""
    return np.unique(boundary_faces(tets)).astype(np.int64)


def face_normals(points: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit normals (n_faces, 3) and areas (n_faces,) mm² of triangles ``faces`` over ``points`` (mm)."""
    p = np.asarray(points, dtype=float)[faces]
    cr = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    norm = np.linalg.norm(cr, axis=1)
    unit = cr / np.where(norm > 0, norm, 1.0)[:, None]
    return unit, 0.5 * norm


def enclosed_volume(points: np.ndarray, faces: np.ndarray) -> float:
    """Signed volume (mm³) enclosed by a closed triangle surface; positive when it is oriented outward."""
    p = np.asarray(points, dtype=float)[faces]
    return float(np.einsum("ij,ij->i", p[:, 0], np.cross(p[:, 1], p[:, 2])).sum() / 6.0)
