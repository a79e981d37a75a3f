"""Boundary faces and nodes of tet meshes (tonguepipe.mesh.surface)."""

import numpy as np

from tonguepipe.mesh import surface
from tonguepipe.model import Mesh


def cube_mesh(n=3, size=1.0):
    """A structured cube of n³ cells, 6 positively oriented tets per cell (Kuhn split): (points, tets)."""
    g = np.arange(n + 1) * size / n
    points = np.stack(np.meshgrid(g, g, g, indexing="ij"), axis=-1).reshape(-1, 3)
    idx = np.arange((n + 1) ** 3).reshape(n + 1, n + 1, n + 1)
    paths = [(0, 1, 2), (0, 2, 1), (1, 0, 2), (1, 2, 0), (2, 0, 1), (2, 1, 0)]
    tets = []
    for i in range(n):
        for j in range(n):
            for k in range(n):
                for path in paths:
                    v = np.zeros(3, dtype=int)
                    chain = [idx[i, j, k]]
                    for axis in path:
                        v[axis] = 1
                        chain.append(idx[i + v[0], j + v[1], k + v[2]])
                    tets.append(chain)
    tets = np.array(tets, dtype=np.int64)
    # Make every tet positive in FEBio's order.
    p = points[tets]
    vol = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0])
    tets[vol < 0] = tets[vol < 0][:, [0, 1, 3, 2]]
    return points, tets


def test_single_tet_faces_point_outward():
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
    tets = np.array([[0, 1, 2, 3]])
    faces = surface.boundary_faces(tets)
    assert faces.shape == (4, 3)
    normals, _ = surface.face_normals(points, faces)
    centroid = points.mean(axis=0)
    face_centres = points[faces].mean(axis=1)
    assert np.all(np.einsum("ij,ij->i", normals, face_centres - centroid) > 0)


def test_two_tets_share_an_interior_face():
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1.0]])
    tets = np.array([[0, 1, 2, 3], [1, 2, 3, 4]])
    assert Mesh(points, tets).signed_volumes.min() > 0
    faces = surface.boundary_faces(tets)
    assert faces.shape == (6, 3)
    assert not any(set(f) == {1, 2, 3} for f in faces.tolist())
    assert np.isclose(surface.enclosed_volume(points, faces), Mesh(points, tets).signed_volumes.sum())
    assert surface.boundary_nodes(tets).tolist() == [0, 1, 2, 3, 4]


def test_cube_boundary_is_closed_outward_and_excludes_the_interior_node():
    points, tets = cube_mesh(n=2)
    faces = surface.boundary_faces(tets)
    assert faces.shape[0] == 6 * 2 * 2 * 2  # 6 sides, 2x2 squares, 2 triangles each
    assert np.isclose(surface.enclosed_volume(points, faces), 1.0)
    nodes = surface.boundary_nodes(tets)
    centre = 13  # the (1, 1, 1) node of the 3x3x3 grid
    assert centre not in nodes and nodes.size == 26
    assert np.all(np.diff(nodes) > 0)
    # Each boundary face belongs to the tet boundary_elements names.
    owners = surface.boundary_elements(tets)
    for f, e in zip(faces, owners, strict=True):
        assert set(f) <= set(tets[e])
