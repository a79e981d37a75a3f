"""Discrete springs (solver/discrete.py, the Discrete section): FEBio's spring tangent against finite
differences, FEBio's zero-length convention, the reader's errors and a deck solved end to end (the TestSuite
decks di01, di02 and di04 check the counters against FEBio)."""

from __future__ import annotations

import numpy as np
import pytest

from tonguepipe.solver.discrete import LAWS, SpringSet
from tonguepipe.solver.fe_model import FebInputError, MatNode

RNG = np.random.default_rng(11)


def _law(kind, **params):
    props = {}
    if kind == "nonlinear spring":
        fn = MatNode(type="point", tag="force", params={
            "interpolate": ("smooth", None), "extend": ("constant", None),
            "points": (((-1.0, -1.0), (0.0, 0.0), (1.0, 2.0)), None)})
        props = {"force": [fn]}
    node = MatNode(type=kind, tag="discrete_material", params={k: (v, None) for k, v in params.items()},
                   props=props)
    return LAWS[kind](node, lambda lc, t: 1.0)


CASES = [("linear spring", {"E": 0.7}), ("tension-only linear spring", {"E": 1.3}),
         ("nonlinear spring", {"scale": 2.0, "measure": "elongation"}),
         ("nonlinear spring", {"scale": 1.0, "measure": "strain"}),
         ("nonlinear spring", {"scale": 0.5, "measure": "stretch"})]


@pytest.mark.parametrize("kind, params", CASES)
@pytest.mark.parametrize("stretch", [0.6, 1.4])
def test_spring_tangent_is_the_derivative_of_its_force(kind, params, stretch):
    X = np.array([[0.0, 0, 0], [1.0, 0.5, -0.3], [2.0, 0, 0], [2.5, 1.0, 0.4]])
    pairs = np.array([[0, 1], [2, 3]])
    d = X[pairs[:, 1]] - X[pairs[:, 0]]
    x = X.copy()
    x[pairs[:, 1]] = X[pairs[:, 0]] + stretch * d + 0.02 * RNG.standard_normal(d.shape)
    sp = SpringSet(pairs, _law(kind, **params))
    fe, Ke = sp.forces(X, x, 0.0, True)
    np.testing.assert_allclose(fe[:, 0], -fe[:, 1])            # equal and opposite
    h = 1e-6
    for b in range(2):
        for j in range(3):
            dx = np.zeros_like(x)
            dx[pairs[:, b], j] = h
            num = (sp.forces(X, x + dx, 0.0, False)[0] - sp.forces(X, x - dx, 0.0, False)[0]) / (2 * h)
            np.testing.assert_allclose(Ke[:, :, b, :, j], num, rtol=1e-5, atol=1e-7)


def test_tension_only_spring_is_slack_in_compression():
    X = np.array([[0.0, 0, 0], [1.0, 0, 0]])
    sp = SpringSet(np.array([[0, 1]]), _law("tension-only linear spring", E=2.0))
    fe, Ke = sp.forces(X, np.array([[0.0, 0, 0], [0.5, 0, 0]]), 0.0, True)
    assert not fe.any() and not Ke.any()
    fe, _ = sp.forces(X, np.array([[0.0, 0, 0], [1.5, 0, 0]]), 0.0, False)
    # internal forces: node 1 is pulled towards node 2 (its residual is +F = −f_int), node 2 back
    np.testing.assert_allclose(fe[0], [[-1.0, 0, 0], [1.0, 0, 0]])


def test_zero_length_spring_follows_febio():
    """FEBio at ℓ = 0: no force, and the tangent block E·(all ones) (f = 0, ℓ = 1, e = (1, 1, 1))."""
    X = np.zeros((2, 3))
    fe, Ke = SpringSet(np.array([[0, 1]]), _law("linear spring", E=0.1)).forces(X, X, 0.0, True)
    assert not fe.any()
    np.testing.assert_array_equal(Ke[0, 0, 0], np.full((3, 3), 0.1))
    np.testing.assert_array_equal(Ke[0, 0, 1], np.full((3, 3), -0.1))


def _deck(discrete: str, sets: str = '<DiscreteSet name="s"><delem>7,9</delem></DiscreteSet>') -> str:
    """A unit hex8 cube clamped at its base; node 9 (no element) above corner 7 moves up 1 in z."""
    nodes = "".join(f'<node id="{i + 1}">{x},{y},{z}</node>' for i, (x, y, z) in enumerate(
        [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1), (1, 1, 3)]))
    return f"""<?xml version="1.0"?>
<febio_spec version="4.0"><Module type="solid"/>
<Control><analysis>STATIC</analysis><time_steps>4</time_steps><step_size>0.25</step_size></Control>
<Material><material id="1" name="m" type="neo-Hookean"><E>1</E><v>0.3</v></material></Material>
<Mesh><Nodes name="all">{nodes}</Nodes><Elements type="hex8" name="p"><elem id="1">1,2,3,4,5,6,7,8</elem></Elements>
<NodeSet name="base">1,2,3,4</NodeSet><NodeSet name="anchor">9</NodeSet>{sets}</Mesh>
<MeshDomains><SolidDomain name="p" mat="m"/></MeshDomains>
<Boundary><bc name="f" node_set="base" type="zero displacement"><x_dof>1</x_dof><y_dof>1</y_dof><z_dof>1</z_dof></bc>
<bc name="a" node_set="anchor" type="zero displacement"><x_dof>1</x_dof><y_dof>1</y_dof><z_dof>0</z_dof></bc>
<bc name="up" node_set="anchor" type="prescribed displacement"><dof>z</dof><value lc="1">1</value></bc></Boundary>
{discrete}
<LoadData><load_controller id="1" type="loadcurve"><points><pt>0,0</pt><pt>1,1</pt></points></load_controller></LoadData>
<Output><logfile><node_data data="uz" node_set="base"/></logfile></Output></febio_spec>"""


SPRING = """<Discrete><discrete_material id="1" name="k" type="linear spring"><E>0.2</E></discrete_material>
<discrete dmat="1" discrete_set="s"/></Discrete>"""


def test_spring_deck_end_to_end(tmp_path):
    """A cube on a clamped base, its top corner 7 tied by a spring to node 9, which moves up by 1: the
    corner follows it part of the way."""
    from tonguepipe.solver.api import solve

    (tmp_path / "s.feb").write_text(_deck(SPRING))
    r = solve(tmp_path / "s.feb", log=None)
    assert r.ok, r.message
    np.testing.assert_allclose(r.displacements[8], [0, 0, 1])
    assert 0.05 < r.displacements[6, 2] < 1.0


@pytest.mark.parametrize("discrete, sets, message", [
    (SPRING.replace('discrete_set="s"', 'discrete_set="t"'), None, "unknown discrete_set 't'"),
    (SPRING.replace('dmat="1"', 'dmat="2"'), None, "dmat 2 is not a discrete_material above"),
    (SPRING.replace('discrete dmat', 'discrete type="wire" dmat'), None, "unsupported discrete type 'wire'"),
    (SPRING.replace("linear spring", "rigid spring"), None, "unsupported discrete material type"),
    (SPRING.replace("<E>0.2</E>", "<E>-1</E>"), None, "E must be > 0"),
    (SPRING, '<DiscreteSet name="s"><delem>7,9,1</delem></DiscreteSet>', "expected 2 node ids"),
    (SPRING, '<DiscreteSet name="s"><delem>7,99</delem></DiscreteSet>', "missing node 99"),
])
def test_discrete_input_errors_name_the_line(tmp_path, discrete, sets, message):
    from tonguepipe.solver.feb import read_feb

    p = tmp_path / "bad.feb"
    p.write_text(_deck(discrete, sets) if sets else _deck(discrete))
    with pytest.raises(FebInputError, match=message) as exc:
        read_feb(p)
    assert "bad.feb:" in str(exc.value)
