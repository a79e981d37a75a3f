"""Pure analysis functions on synthetic data of known structure."""

from __future__ import annotations

import numpy as np
import pytest
from _fixtures import box_mesh, gmsh_mesh

from tonguepipe.analysis import extremes as ext
from tonguepipe.analysis.hull import hull_facets, in_box, in_hull, in_hull_lp
from tonguepipe.analysis.pca import fit_pca, parameter_ranges, project, stack_postures
from tonguepipe.analysis.regression import (
    adjusted_r2,
    fit_linear,
    new_patterns,
    regress_both,
    scale_to_unit,
)
from tonguepipe.analysis.subset import decimate_surface, surface_subset
from tonguepipe.errors import AnalysisError


# --------------------------------------------------------------------------------------------- PCA
def planted(n_runs=60, dim=300, rank=5, noise=0.0, seed=0):
    """X = mean + Z diag(s) B with orthonormal B (rank, dim) and decreasing spreads s."""
    rng = np.random.default_rng(seed)
    B = np.linalg.qr(rng.normal(size=(dim, rank)))[0].T
    s = np.geomspace(10.0, 1.0, rank)
    Z = rng.normal(size=(n_runs, rank))
    X = 5.0 + (Z * s) @ B + noise * rng.normal(size=(n_runs, dim))
    return X, B


def test_pca_recovers_planted_low_rank_basis():
    X, B = planted()
    basis = fit_pca(X)
    assert basis.components.shape[0] == 5  # null directions dropped
    assert basis.cumulative[4] == pytest.approx(1.0, abs=1e-12)
    # The recovered span equals the planted one: projector difference is round-off.
    P_true = B.T @ B
    P_found = basis.components.T @ basis.components
    assert np.abs(P_true - P_found).max() < 1e-10
    assert np.all(np.diff(basis.variances) <= 0)
    assert basis.n_for(0.99) <= 5
    # Explained fractions follow eq. 5.3: component variance over total coordinate variance.
    assert basis.explained.sum() == pytest.approx(1.0)
    S = basis.scores(X)
    assert np.allclose(S.var(axis=0, ddof=1), basis.variances)
    assert np.allclose(basis.posture(S), X)


def test_pca_n_for_counts_components_to_threshold():
    X, _ = planted(rank=8, noise=0.0)
    basis = fit_pca(X)
    cum = basis.cumulative
    k = basis.n_for(0.99)
    assert cum[k - 1] >= 0.99 and (k == 1 or cum[k - 2] < 0.99)


def test_projection_of_a_superset_onto_the_subset_basis_keeps_its_variance():
    X, B = planted(n_runs=200, rank=4)
    small = fit_pca(X[:40])
    pr = project(small, X)
    assert pr.variance_ratio == pytest.approx(1.0, abs=1e-9)
    # A data set with a direction outside the basis loses that direction's variance.
    rng = np.random.default_rng(3)
    extra = np.linalg.qr(np.column_stack([B.T, rng.normal(size=B.shape[1])]))[0][:, -1]
    Y = X + 4.0 * rng.normal(size=(X.shape[0], 1)) * extra
    pr2 = project(small, Y)
    expected = X.var(axis=0, ddof=1).sum() / Y.var(axis=0, ddof=1).sum()
    assert pr2.variance_ratio == pytest.approx(expected, rel=1e-9)
    assert pr2.variance_ratio < 0.99


def test_stack_postures_adds_points_and_flattens_xyz_per_node():
    pts = np.arange(6.0).reshape(2, 3)
    d = np.ones((3, 2, 3))
    X = stack_postures(pts, d)
    assert X.shape == (3, 6)
    assert np.array_equal(X[0], [1, 2, 3, 4, 5, 6])
    with pytest.raises(AnalysisError):
        stack_postures(pts, np.ones((3, 4, 3)))


def test_pca_too_few_runs_is_an_analysis_error():
    with pytest.raises(AnalysisError, match="usable runs"):
        fit_pca(np.ones((1, 6)))
    with pytest.raises(AnalysisError, match="need at least 8"):
        fit_pca(np.random.default_rng(0).normal(size=(5, 6)), min_runs=8)
    with pytest.raises(AnalysisError, match="do not vary"):
        fit_pca(np.ones((5, 6)))


def test_align_signs_undoes_flipped_components():
    from tonguepipe.analysis.pca import align_signs

    X, _ = planted(rank=4)
    ref = fit_pca(X).components
    flipped = ref * np.array([1, -1, -1, 1])[:, None] + 1e-3  # flipped and slightly perturbed
    assert align_signs(flipped, ref).tolist() == [1, -1, -1, 1]


def test_parameter_ranges_layout_minima_then_maxima():
    S = np.array([[1.0, -2.0], [3.0, 4.0], [-1.0, 0.0]])
    assert np.array_equal(parameter_ranges(S), [[-1.0, -2.0], [3.0, 4.0]])


# --------------------------------------------------------------------------------------------- regression
def test_adjusted_r2_matches_hand_computation():
    y = np.array([1.0, 2.0, 4.0, 4.0, 6.0, 7.0])
    yhat = np.array([1.5, 2.0, 3.0, 4.5, 6.0, 6.5])
    # SS_res = .25+0+1+.25+0+.25 = 1.75; mean 4, SS_tot = 9+4+0+0+4+9 = 26
    r2 = 1 - 1.75 / 26
    adj = 1 - (1 - r2) * (6 - 1) / (6 - 2 - 1)
    assert adjusted_r2(y, yhat, 2)[0] == pytest.approx(adj, rel=1e-12)
    assert adjusted_r2(y, yhat, 2)[0] == pytest.approx(0.8878205128205128, rel=1e-12)


def test_adjusted_r2_can_be_negative_and_guards_small_sets():
    y = np.array([1.0, 2.0, 3.0, 4.0])
    assert adjusted_r2(y, y[::-1], 1)[0] < 0
    with pytest.raises(AnalysisError, match="need at least 4"):
        adjusted_r2(y[:3], y[:3], 2)
    assert np.isnan(adjusted_r2(np.ones(5), np.ones(5), 1)[0])


def test_linear_fit_recovers_coefficients_and_intercept_both_ways():
    rng = np.random.default_rng(1)
    A = rng.uniform(0, 0.35, size=(50, 4))
    C = rng.normal(size=(4, 3))
    P = 2.0 + A @ C
    m = fit_linear(A, P)
    assert np.allclose(m.coef, C) and np.allclose(m.intercept, 2.0)
    rep = regress_both(A, P, {"again": (A, P)})
    assert np.allclose(rep.r2_forward["fit"], 1.0)
    # P has rank 3 < 4 controls: the backward map cannot recover all four activations.
    assert np.all(rep.r2_backward["again"] < 1.0 - 1e-6)
    with pytest.raises(AnalysisError, match="need at least 6"):
        fit_linear(A[:5], P[:5])


def test_new_patterns_is_larger_minus_fitting():
    D1 = np.array([[0, 0.35], [0.35, 0.35]])
    D2 = np.array([[0, 0.35], [0.175, 0], [0.35, 0.35], [0.35, 0.175]])
    assert new_patterns(D2, D1).tolist() == [False, True, False, True]


def test_scale_to_unit_maps_each_column_to_minus_one_one():
    P = np.array([[1.0, 10.0], [3.0, 20.0], [2.0, 30.0]])
    S = scale_to_unit(P)
    assert np.allclose(S.min(axis=0), -1) and np.allclose(S.max(axis=0), 1)
    assert np.allclose(S[:, 0], [-1, 1, 0])


# --------------------------------------------------------------------------------------------- hull
def test_hull_agrees_with_lp_and_known_points():
    rng = np.random.default_rng(2)
    P = rng.normal(size=(150, 4))
    Q = rng.normal(size=(60, 4)) * 1.3
    lp = in_hull_lp(P, Q)
    fac = hull_facets(P).contains(Q, tol=1e-9)
    assert np.array_equal(lp, fac)
    assert 0 < lp.sum() < len(Q)
    # Known cases: the centroid is inside, a point far away is outside, sample points are inside.
    known = np.vstack([P.mean(axis=0), 100 * np.ones(4), P[:5]])
    assert in_hull(P, known, method="lp").tolist() == [True, False] + [True] * 5
    assert in_hull(P, known, method="facets").tolist() == [True, False] + [True] * 5


def test_hull_inside_box_but_outside_hull_for_a_diamond():
    P = np.array([[1.0, 0], [-1, 0], [0, 1], [0, -1]])
    corner = np.array([[0.9, 0.9]])
    assert in_box(P, corner)[0]
    assert not in_hull(P, corner, method="lp")[0]
    assert not in_hull(P, corner, method="facets")[0]


def test_hull_of_a_flat_sample_needs_the_lp():
    P = np.column_stack([np.random.default_rng(0).normal(size=(30, 2)), np.zeros(30)])
    with pytest.raises(AnalysisError, match="qhull failed|cannot span"):
        hull_facets(P)
    q = np.array([[0.01, 0.01, 0.0], [0.01, 0.01, 0.1], [0.01, 0.01, 1e-12]])
    with pytest.raises(AnalysisError):
        in_hull(P, q, method="facets")
    assert in_hull(P, q).tolist() == [True, False, True]
    assert in_hull(P, P[:3]).tolist() == [True] * 3  # sample points: inside without an LP


def test_viewer_rows_put_inside_points_below_one():
    P = np.array([[1.0, 0], [-1, 0], [0, 1], [0, -1]])
    rows = hull_facets(P).viewer_rows()
    assert np.all(rows @ np.array([0.2, 0.2]) <= 1.0001)
    assert np.any(rows @ np.array([0.9, 0.9]) > 1.0001)


# --------------------------------------------------------------------------------------------- extremes
def test_extreme_rows_minima_then_maxima():
    S = np.array([[0.0, 5.0], [2.0, -1.0], [-3.0, 1.0]])
    assert ext.extreme_rows(S) == [("p1", "min", 2), ("p2", "min", 1), ("p1", "max", 1), ("p2", "max", 0)]


def test_subsets_by_muscle_group():
    controls = ["GG", "HG", "SG", "TV", "VR", "SL", "IL"]
    A = np.array([[0, 0, 0, .35, .35, 0, 0], [.35, 0, .35, 0, 0, 0, 0], [.35, 0, 0, .35, 0, 0, 0],
                  [0, 0, 0, 0, 0, 0.175, 0]])
    assert ext.only_active(A, controls, ext.INTRINSIC).tolist() == [True, False, False, True]
    assert ext.only_active(A, controls, ext.EXTRINSIC).tolist() == [False, True, False, False]
    assert ext.single_muscle(A, controls).tolist() == [False, False, False, True]
    sided = ["GG_L", "GG_R", "SL_L", "SL_R"]
    assert ext.single_muscle(np.array([[.35, .35, 0, 0], [.35, 0, .35, 0]]), sided).tolist() == [True, False]


def test_range_fraction():
    full = np.array([[0.0, -2.0], [4.0, 2.0]])
    sub = np.array([[1.0, 0.0], [2.0, 1.0]])
    assert np.allclose(ext.range_fraction(sub, full), [0.25, 0.25])


# --------------------------------------------------------------------------------------------- subset
def test_decimated_surface_is_a_subset_of_mesh_nodes():
    from tonguepipe.mesh.surface import boundary_faces, boundary_nodes

    points, tets = box_mesh(8, 8, 8)
    faces = boundary_faces(tets)
    sub = decimate_surface(points, faces, target_faces=200)
    assert 150 <= sub.faces.shape[0] <= 200
    assert np.all(np.isin(sub.node_ids, boundary_nodes(tets)))
    assert np.array_equal(sub.node_ids, np.unique(sub.node_ids))
    assert sub.faces.max() < sub.n_nodes and sub.faces.min() >= 0
    # The decimated box is still the box: every kept triangle is outward (positive enclosed volume).
    from tonguepipe.mesh.surface import enclosed_volume

    assert enclosed_volume(points, sub.mesh_faces) == pytest.approx(20 * 30 * 15, rel=1e-6)


def test_surface_subset_of_a_gmsh_sphere_keeps_real_vertices():
    points, tets = gmsh_mesh("sphere", lambda occ: occ.addSphere(0, 0, 0, 10), 2.0, 3)
    sub = surface_subset(points, tets, target_faces=300)
    assert sub.faces.shape[0] <= 300
    radius = np.linalg.norm(points[sub.node_ids], axis=1)
    assert np.allclose(radius, 10.0, atol=0.05)  # real surface nodes of the sphere, not moved
    assert sub.n_nodes == pytest.approx(sub.faces.shape[0] / 2 + 2, abs=2)


def test_subset_bad_input():
    with pytest.raises(AnalysisError, match="tets"):
        surface_subset(np.zeros((4, 3)), np.zeros((0, 4)))
    with pytest.raises(AnalysisError, match="outside"):
        decimate_surface(np.zeros((3, 3)), np.array([[0, 1, 5]]))


def test_adjusted_r2_counts_only_the_controls_that_vary():
    """D4/D5 (§6.3): 14 sided controls with the right side always silent: p is the 7 that vary, not 14."""
    from tonguepipe.analysis.regression import n_varying

    rng = np.random.default_rng(2)
    A7 = rng.uniform(0, 0.35, size=(40, 7))
    P = A7 @ rng.normal(size=(7, 3)) + rng.normal(scale=0.05, size=(40, 3))
    A14 = np.zeros((40, 14))
    A14[:, 0::2] = A7  # left side active, right side silent
    half, sided = regress_both(A7, P), regress_both(A14, P)
    assert n_varying(A14) == 7 and fit_linear(A14, P).n_predictors == 7
    np.testing.assert_allclose(sided.r2_forward["fit"], half.r2_forward["fit"], rtol=1e-12)
    r2 = 1 - ((P - half.forward.predict(A7)) ** 2).sum(0) / ((P - P.mean(0)) ** 2).sum(0)
    np.testing.assert_allclose(sided.r2_forward["fit"], 1 - (1 - r2) * 39 / (40 - 7 - 1), rtol=1e-12)
