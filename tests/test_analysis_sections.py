"""Plane sections of a surface (the report's posture outlines)."""

import numpy as np
from _fixtures import box_mesh

from tonguepipe.analysis.sections import plane_section
from tonguepipe.mesh.surface import boundary_faces


def test_a_box_cut_mid_height_is_its_rectangle_with_interpolated_values():
    points, tets = box_mesh(2, 3, 2)              # 20 x 30 x 15 mm
    faces = boundary_faces(tets)
    seg, val = plane_section(points, faces, 2, 7.3, scalars=points[:, 2])
    assert seg.shape[1:] == (2, 3) and np.allclose(seg[:, :, 2], 7.3)
    length = np.linalg.norm(seg[:, 1] - seg[:, 0], axis=1).sum()
    assert np.isclose(length, 2 * (20 + 30))      # the perimeter of the 20 x 30 rectangle
    assert np.allclose(val, 7.3)                   # z interpolated along the cut edges


def test_a_plane_through_nodes_and_one_missing_the_surface():
    points, tets = box_mesh(2, 3, 2)
    faces = boundary_faces(tets)
    seg, _ = plane_section(points, faces, 0, 10.0)    # through a layer of nodes: still one closed loop
    assert np.isclose(np.linalg.norm(seg[:, 1] - seg[:, 0], axis=1).sum(), 2 * (30 + 15))
    seg, val = plane_section(points, faces, 0, 99.0)
    assert seg.shape == (0, 2, 3) and val.shape == (0, 2)
