"""Checks of the synthetic studies of tests/_fixtures.py (a hand-made tet box, displacements of known structure)."""

from __future__ import annotations

import numpy as np
from _fixtures import box_mesh


def test_box_mesh_is_positively_oriented_and_closed():
    from tonguepipe.mesh.surface import boundary_faces, enclosed_volume

    points, tets = box_mesh(2, 3, 2)
    p = points[tets]
    vol = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0]) / 6
    assert np.all(vol > 0)
    assert np.isclose(vol.sum(), 20 * 30 * 15)
    assert np.isclose(enclosed_volume(points, boundary_faces(tets)), 20 * 30 * 15)
