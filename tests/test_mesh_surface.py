"""Boundary faces and nodes of tet meshes (tonguepipe.mesh.surface)."""

import numpy as np
from _fixtures import cube_mesh

from tonguepipe.mesh import surface
from tonguepipe.model import Mesh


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
