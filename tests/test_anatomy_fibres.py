"""Fibre interpolation (docs/design/frame-and-units.md §5, dissertation §3.2.3): weights, sign alignment, radius, fallback, unit output."""

from __future__ import annotations

import numpy as np
import pytest

from tonguepipe.anatomy.fibres import RADIUS_MM, interpolate
from tonguepipe.errors import AnatomyError
from tonguepipe.model import FibreField


def field(loc, dirs):
    return FibreField(loc=np.asarray(loc, float), dir=np.asarray(dirs, float))


def test_radius_is_100_voxels():
    assert RADIUS_MM == pytest.approx(33.0)


def test_isolated_control_vector_is_reproduced():
    # The second control point is 80 mm away (outside the radius): only the first one counts.
    f = field([[0, 0, 0], [80, 0, 0]], [[0, 0.6, 0.8], [1, 0, 0]])
    out = interpolate(f, [[1.0, 2.0, -3.0], [0, 0, 0], [79, 1, 0]])
    np.testing.assert_allclose(out[0], [0, 0.6, 0.8], atol=1e-12)
    np.testing.assert_allclose(out[1], [0, 0.6, 0.8], atol=1e-12)
    np.testing.assert_allclose(out[2], [1, 0, 0], atol=1e-12)


@pytest.mark.parametrize("method", ["numba", "numpy"])
def test_weights_follow_the_hand_computed_case(method):
    loc = np.array([[3.0, 0, 0], [0, 6.0, 0], [0, 0, 9.0]])
    dirs = np.array([[1.0, 0, 0], [0, 2.0, 0], [0, 0, 1.0]])
    # d² = 9, 36, 81; mean 42; α = exp(-9/42), exp(-36/42), exp(-81/42); v = Σ α v (β's sum cancels).
    alpha = np.exp(-np.array([9, 36, 81]) / 42.0)
    expected = alpha[0] * dirs[0] + alpha[1] * dirs[1] + alpha[2] * dirs[2]
    expected /= np.linalg.norm(expected)
    out = interpolate(field(loc, dirs), [[0.0, 0, 0]], method=method)
    np.testing.assert_allclose(out[0], expected, rtol=1e-12)


def test_signs_align_to_the_nearest_control_vector():
    # Opposite vectors describe the same fibre: no cancellation, and the nearest one sets the sign.
    f = field([[0, 0, 0], [2, 0, 0]], [[0, 0, 1.0], [0, 0.1, -1.0]])
    out = interpolate(f, [[0.2, 0, 0], [1.9, 0, 0]])
    assert out[0, 2] > 0.99 and out[1, 2] < -0.99
    # Without alignment the plain sum would nearly cancel in z.
    assert abs(out[0, 1]) < 0.1


def test_control_points_beyond_the_radius_are_ignored():
    near = field([[0, 0, 0], [10, 0, 0]], [[1.0, 0, 0], [0, 1.0, 0]])
    with_far = field([[0, 0, 0], [10, 0, 0], [0, 40.0, 0]], [[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]])
    q = [[3.0, 1.0, 0.5]]
    np.testing.assert_allclose(interpolate(with_far, q), interpolate(near, q), atol=1e-12)
    # ...but a larger radius lets it in.
    assert abs(interpolate(with_far, q, radius_mm=60)[0, 2]) > 1e-3


def test_no_neighbour_within_radius_uses_the_nearest():
    f = field([[0, 0, 0], [100, 0, 0]], [[0, 3.0, 0], [0, 0, 2.0]])
    out = interpolate(f, [[45, 0, 0], [56, 0, 0]])
    np.testing.assert_allclose(out, [[0, 1, 0], [0, 0, 1]], atol=1e-12)


def test_output_is_unit_and_vectorised():
    rng = np.random.default_rng(3)
    f = field(rng.uniform(0, 60, (50, 3)), rng.normal(size=(50, 3)))
    q = rng.uniform(-10, 70, (5000, 3))
    out = interpolate(f, q)
    assert out.shape == (5000, 3)
    np.testing.assert_allclose(np.linalg.norm(out, axis=1), 1.0, atol=1e-12)
    # Chunking does not change the answer: compare with a one-point-at-a-time evaluation.
    some = [interpolate(f, q[i : i + 1])[0] for i in range(0, 5000, 499)]
    np.testing.assert_allclose(out[::499], some, atol=1e-12)


def test_numba_kernel_agrees_with_numpy_reference():
    rng = np.random.default_rng(5)
    f = field(rng.uniform(0, 80, (120, 3)), rng.normal(size=(120, 3)))
    q = rng.uniform(-30, 110, (3000, 3))  # some queries with no control within the radius
    a, b = interpolate(f, q, method="numba"), interpolate(f, q, method="numpy")
    np.testing.assert_allclose(a, b, atol=1e-9)
    with pytest.raises(AnatomyError, match="unknown method"):
        interpolate(f, q, method="fast")


@pytest.mark.parametrize("method", ["numba", "numpy"])
def test_exact_hit_on_a_control_point(method):
    f = field([[0, 0, 0], [1, 0, 0]], [[1.0, 0, 0], [0, 1.0, 0]])
    out = interpolate(f, [[0, 0, 0]], method=method)
    assert np.isfinite(out).all()
    # d² = 0, 1; mean 0.5: α = 1, exp(-2).
    expected = np.array([1.0, np.exp(-2), 0])
    np.testing.assert_allclose(out[0], expected / np.linalg.norm(expected), rtol=1e-12)


@pytest.mark.parametrize(
    "loc, dirs, message",
    [
        ([[0, 0, 0]], [[0, 0, 0]], "finite and non-zero"),
        ([[0, 0, 0]], [[np.nan, 0, 1]], "finite and non-zero"),
        ([[0, 0, 0], [1, 1, 1]], [[0, 0, 1]], "2 control points and 1 directions"),
        (np.zeros((0, 3)), np.zeros((0, 3)), "0 control points"),
    ],
)
def test_bad_fields(loc, dirs, message):
    with pytest.raises(AnatomyError, match=message):
        interpolate(field(loc, dirs), [[0, 0, 0]])


def test_bad_query_shape():
    with pytest.raises(AnatomyError, match=r"must be \(m, 3\)"):
        interpolate(field([[0, 0, 0]], [[1, 0, 0]]), [1, 2, 3])
