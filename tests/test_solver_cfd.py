"""The parts of FEBio's continuous fibre distributions (materials/cfd.py) beside the laws' own checks in
test_solver_laws.py (stress, tangent, objectivity) and the block decks against FEBio in test_solver_laws_febio.py:
the integration rules, FEBio's eigen solvers, the reading of the schemes' parameters and the registry's two
classes of one name."""

from __future__ import annotations

import math

import numpy as np
import pytest
from _fixtures import node

from tonguepipe.solver.materials import cfd, registry
from tonguepipe.solver.materials.febio_eigen import jacobi, tred2_tql2

RNG = np.random.default_rng(30)


def scheme(type_, **params):
    n = node(type_, **params)
    n.category = "fiber integration"
    return cfd.SCHEMES[type_](n)


@pytest.mark.parametrize("type_, params, total", [
    ("fibers-3d-gauss", {}, 4 * math.pi), ("fibers-3d-gkt", {"nph": 11}, 4 * math.pi),
    ("fibers-3d-fei", {"resolution": "1796"}, 4 * math.pi), ("fibers-2d-trapezoidal", {"nth": 9}, 2 * math.pi)])
def test_the_undeformed_rules_integrate_the_sphere_or_circle(type_, params, total):
    N, w = scheme(type_, **params).fixed()
    np.testing.assert_allclose(np.linalg.norm(N, axis=1), 1.0, atol=1e-12)
    assert abs(w.sum() - total) < 1e-9 * total


def test_the_fei_resolution_is_read_as_febio_reads_it():
    """FEBio's enum entries carry leading spaces, so a number is a number: above 21 the point count, else the
    index into the list (20 is the 1796-point rule; FEBio 4.11's log of cfd_fei_exp_pow_linear agrees)."""
    assert len(scheme("fibers-3d-fei", resolution="60").fixed()[1]) == 60
    assert len(scheme("fibers-3d-fei", resolution="20").fixed()[1]) == 1796
    assert len(scheme("fibers-3d-fei", resolution="2").fixed()[1]) == 60
    for bad in ("61", "21", "fine"):
        with pytest.raises(ValueError, match="fibers-3d-fei resolution must be one of 20, 34"):
            scheme("fibers-3d-fei", resolution=bad)


@pytest.mark.parametrize("type_, params, message", [
    ("fibers-3d-gkt", {"nph": 8}, "nph must be 7, 11, 15, 19, 23, or 27"),
    ("fibers-3d-gauss", {"nph": 11}, "nph must be 1 to 10"),
    ("fibers-3d-geodesic", {"resolution": "medium"}, "resolution must be low or high")])
def test_bad_scheme_parameters_are_one_line_errors(type_, params, message):
    with pytest.raises(ValueError, match=message):
        scheme(type_, **params)


def test_the_gauss_rules_see_no_fibre_without_tension_and_follow_the_eigenvectors():
    for type_ in ("fibers-3d-gauss", "fibers-3d-gkt"):
        rule = scheme(type_)
        C = np.stack([np.diag([0.9, 0.95, 0.99]), np.diag([1.2, 0.9, 0.8])])
        N, w, valid = rule.at(C, 2)
        assert valid.tolist() == [False, True]
        # one eigenvalue in tension: every direction lies inside the cone where n·C n ≥ 1
        In = np.einsum("mi,ij,mj->m", N[1], C[1], N[1])
        assert (In >= 1 - 1e-12).all() and w[1].sum() > 0


@pytest.mark.parametrize("solver", [jacobi, tred2_tql2])
def test_febios_eigen_solvers_decompose(solver):
    for _ in range(20):
        A = RNG.standard_normal((3, 3))
        A = A + A.T
        lam, vecs = solver(A[0, 0], A[1, 1], A[2, 2], A[0, 1], A[1, 2], A[0, 2])
        V = np.array(vecs).T
        np.testing.assert_allclose(V.T @ V, np.eye(3), atol=1e-12)
        np.testing.assert_allclose(A @ V, V * np.array(lam), atol=1e-12)
    lam, _ = tred2_tql2(3.0, 1.0, 2.0, 0.0, 0.0, 0.0)
    assert lam == [1.0, 2.0, 3.0]                   # eigen2 sorts ascending


def test_one_name_in_two_categories():
    """FEBio registers fiber-NH as an elastic material and as a distribution's fibre, spherical as a vec3
    valuator and as a fibre density: the registry keeps both, the first by the bare name."""
    assert registry.info("fiber-NH").category == "elastic"
    assert registry.info("fiber-NH", "fiber").category == "fiber"
    assert "density" not in registry.info("fiber-NH", "fiber").params
    assert registry.info("spherical").category == "vec3"
    assert registry.info("spherical", ("fiber", "distribution")).category == "distribution"
    assert registry.info("spherical", "fiber") is None


def _block(tmp_path, cfd_body: str):
    """The laws' block deck (tests/data/febio/laws/make_decks.py) with a distribution of the given body."""
    from _fixtures import deck_generator

    mod = deck_generator("laws")
    body = ('<solid type="neo-Hookean"><E>1</E><v>0.3</v></solid>'
            f'<solid type="continuous fiber distribution">{cfd_body}</solid>')
    deck = tmp_path / "deck.feb"
    deck.write_text(mod.deck('type="solid mixture"', body))
    return deck


@pytest.mark.parametrize("body, message", [
    ('<fibers type="fiber-NH"><mu>1</mu></fibers><distribution type="spherical"/>'
     '<scheme type="fibers-3d-gaus"/>', "unsupported scheme type 'fibers-3d-gaus'"),
    ('<fibers type="fiber-NH"><mu>1</mu></fibers><distribution type="structure-tensor"><spd>1,2,3</spd>'
     '</distribution><scheme type="fibers-3d-gauss"/>', "<spd>"),
    ('<fibers type="fiber-Kiousis"/><distribution type="spherical"/><scheme type="fibers-3d-gauss"/>',
     "unsupported fibers type 'fiber-Kiousis'"),
    ('<fibers type="fiber-NH"><mu>1</mu></fibers><distribution type="spherical"/>', "needs to have property scheme"),
    ('<fibers type="fiber-NH"><mu>1</mu></fibers><distribution type="spherical"/>'
     '<scheme type="fibers-3d-gkt"><nph>8</nph></scheme>', "fibers-3d-gkt nph must be 7, 11, 15, 19, 23, or 27"),
])
def test_a_bad_distribution_is_a_one_line_input_error(tmp_path, body, message):
    import tonguepipe.solver.api as api

    res = api.solve(_block(tmp_path, body))
    assert res.status == "input error" and message in res.message and "\n" not in res.message, res.message
