"""Validity and quality checks (tonguepipe.mesh.quality): good meshes pass, broken ones raise MeshError."""

import numpy as np
import pytest
from _fixtures import cube_mesh

from tonguepipe.errors import MeshError
from tonguepipe.mesh import quality
from tonguepipe.model import Mesh

REGULAR = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1.0]])


def test_regular_tet_has_ideal_figures():
    tets = np.array([[0, 1, 2, 3]])
    if Mesh(REGULAR, tets).signed_volumes[0] < 0:
        tets = tets[:, [0, 1, 3, 2]]
    dih = quality.dihedral_angles(REGULAR, tets)
    assert np.allclose(dih, np.degrees(np.arccos(1 / 3)))
    assert np.isclose(quality.radius_ratios(REGULAR, tets)[0], 1.0)


def test_cube_mesh_is_valid_and_matches_its_volume():
    points, tets = cube_mesh(n=3, size=3.0)
    th = quality.Thresholds(max_sharp_fraction=1)  # a cube has 90° creases
    rep = quality.check(Mesh(points, tets), reference_volume=27.0, thresholds=th)
    assert rep["valid"] and rep["failures"] == []
    assert rep["inverted_elements"] == 0 and rep["pieces"] == 1
    assert rep["boundary_edges_not_in_two_faces"] == 0 and rep["inconsistently_oriented_edges"] == 0
    assert rep["euler_characteristic"] == 2
    assert np.isclose(rep["volume_mm3"], 27.0) and abs(rep["volume_error"]) < 1e-12
    # Kuhn tets of a cube: dihedral angles 45°, 60° and 90°.
    assert np.isclose(rep["min_dihedral_deg"], 45.0) and np.isclose(rep["max_dihedral_deg"], 90.0)
    # Flat cube faces meet at 90° along the cube's edges.
    assert np.isclose(rep["max_normal_angle_deg"], 90.0)


def test_inverted_element_is_an_error():
    points, tets = cube_mesh(n=2)
    tets = tets.copy()
    tets[5] = tets[5][[0, 1, 3, 2]]
    with pytest.raises(MeshError, match="1 inverted element"):
        quality.check(Mesh(points, tets), thresholds=quality.Thresholds(max_sharp_fraction=1))


def test_volume_mismatch_is_an_error():
    points, tets = cube_mesh(n=2)
    th = quality.Thresholds(max_sharp_fraction=1)
    quality.check(Mesh(points, tets), reference_volume=1.015, thresholds=th)
    with pytest.raises(MeshError, match="tissue voxel volume"):
        quality.check(Mesh(points, tets), reference_volume=1.03, thresholds=th)


def test_stair_steps_fail_the_smoothness_check():
    points, tets = cube_mesh(n=3)
    rep = quality.report(Mesh(points, tets))
    assert rep["sharp_edge_fraction"] > 0.2  # 36 of the 3x3x3 cube's 162 boundary edges lie on its creases
    with pytest.raises(MeshError, match="not smooth"):
        quality.check(Mesh(points, tets))


def test_open_or_non_manifold_boundaries_are_errors():
    # Two tets touching along one edge only: that edge has four boundary faces.
    points = np.array([[0, 0, 0], [0, 0, 1], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0.0]])
    tets = np.array([[0, 1, 2, 3], [0, 1, 4, 5]])
    vol = Mesh(points, tets).signed_volumes
    tets[vol < 0] = tets[vol < 0][:, [0, 1, 3, 2]]
    rep = quality.report(
        Mesh(points, tets), thresholds=quality.Thresholds(max_sharp_fraction=1, fold_angle_deg=180)
    )
    assert rep["boundary_edges_not_in_two_faces"] == 1
    assert not rep["valid"] and any("closed manifold" in f for f in rep["failures"])


def test_disconnected_pieces_and_degenerate_tets_are_errors():
    points, tets = cube_mesh(n=1)
    far = np.vstack([points, points + 5.0])
    two = np.vstack([tets, tets + points.shape[0]])
    th = quality.Thresholds(max_sharp_fraction=1)
    with pytest.raises(MeshError, match="2 disconnected pieces"):
        quality.check(Mesh(far, two), thresholds=th)
    flat = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0.5, 0.5, 1e-4]])
    rep = quality.report(Mesh(flat, np.array([[0, 1, 2, 3]])), thresholds=th)
    assert rep["degenerate_elements"] == 1 and not rep["valid"]


def test_unused_node_is_an_error():
    points, tets = cube_mesh(n=1)
    points = np.vstack([points, [[9.0, 9.0, 9.0]]])
    rep = quality.report(Mesh(points, tets), thresholds=quality.Thresholds(max_sharp_fraction=1))
    assert rep["unused_nodes"] == 1 and not rep["valid"]
