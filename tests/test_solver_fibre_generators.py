"""FEBio's "surface-to-surface vector" fibre generator (tonguepipe.solver.fibre_generators).

On a unit cube with surface1 = {z = 0} and surface2 = {z = 1} the harmonic field is φ = z exactly, so every
element's vector is e_z; ``cross``, ``out_angle`` and ``in_angle`` then act on it as FEBio does.
"""

from __future__ import annotations

import numpy as np
import pytest

from tonguepipe.solver.fibre_generators import laplace_between_surfaces, surface_to_surface_vectors


def cube_hex(n):
    """(X, hex8 conn) of an n³ grid on the unit cube, FEBio node order."""
    g = np.linspace(0.0, 1.0, n + 1)
    X = np.array([[x, y, z] for z in g for y in g for x in g])

    def idx(i, j, k):
        return (k * (n + 1) + j) * (n + 1) + i

    H = [[idx(i, j, k), idx(i + 1, j, k), idx(i + 1, j + 1, k), idx(i, j + 1, k),
          idx(i, j, k + 1), idx(i + 1, j, k + 1), idx(i + 1, j + 1, k + 1), idx(i, j + 1, k + 1)]
         for k in range(n) for j in range(n) for i in range(n)]
    return X, np.array(H)


def hex_to_tet(X, H):
    """Six Kuhn tets per hex, reordered to positive volume."""
    paths = [(1, 2), (1, 5), (3, 2), (3, 7), (4, 5), (4, 7)]
    T = np.array([[h[0], h[a], h[b], h[6]] for h in H for a, b in paths])
    e = X[T[:, 1:]] - X[T[:, :1]]
    neg = np.einsum("mi,mi->m", np.cross(e[:, 0], e[:, 1]), e[:, 2]) < 0
    T[neg, 1], T[neg, 2] = T[neg, 2].copy(), T[neg, 1].copy()
    return T


def _slab(n=3):
    X, H = cube_hex(n)
    bottom = np.flatnonzero(np.isclose(X[:, 2], 0.0))
    top = np.flatnonzero(np.isclose(X[:, 2], 1.0))
    return X, H, bottom, top


@pytest.mark.parametrize("elem_type", ["hex8", "tet4"])
def test_laplace_field_is_linear_between_the_planes(elem_type):
    X, H, bottom, top = _slab()
    conn = H if elem_type == "hex8" else hex_to_tet(X, H)
    phi, _ = laplace_between_surfaces(X, [(conn, elem_type)], bottom, top)
    np.testing.assert_allclose(phi, X[:, 2], atol=1e-12)


def test_vectors_point_from_surface1_to_surface2():
    X, H, bottom, top = _slab()
    half = len(H) // 2   # two blocks (domains) share the one Laplace solve
    v = surface_to_surface_vectors(X, [(H[:half], "hex8"), (H[half:], "hex8")], bottom, top)
    assert [len(b) for b in v] == [half, len(H) - half]
    np.testing.assert_allclose(np.vstack(v), np.tile([0.0, 0.0, 1.0], (len(H), 1)), atol=1e-12)
    flipped = surface_to_surface_vectors(X, [(H, "hex8")], top, bottom)[0]
    np.testing.assert_allclose(flipped, np.tile([0.0, 0.0, -1.0], (len(H), 1)), atol=1e-12)


@pytest.mark.parametrize("opts, expected", [
    ({"normal": (2.0, 0.0, 0.0), "cross": True}, (0.0, 1.0, 0.0)),                     # e_z × e_x
    ({"normal": (1.0, 0.0, 0.0), "cross": True, "out_angle": 90.0}, (1.0, 0.0, 0.0)),  # about e_y × e_x
    ({"normal": (1.0, 0.0, 0.0), "cross": True, "in_angle": 90.0}, (0.0, 0.0, 1.0)),   # about e_x
    ({"normal": (0.0, 1.0, 0.0), "out_angle": 45.0}, (0.0, np.sqrt(0.5), np.sqrt(0.5))),  # about -e_x
])
def test_cross_and_rotations(opts, expected):
    X, H, bottom, top = _slab(2)
    v = surface_to_surface_vectors(X, [(H, "hex8")], bottom, top, **opts)[0]
    np.testing.assert_allclose(v, np.tile(expected, (len(H), 1)), atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(v, axis=1), 1.0, atol=1e-14)
