"""Surface loads (solver/surface.py): resultants, FEBio's pressure stiffness against finite differences, and a
deck with a pressure load solved end to end."""

from __future__ import annotations

import numpy as np
import pytest

from tonguepipe.solver.surface import SurfaceLoad

RNG = np.random.default_rng(7)
QUAD = np.array([[0, 1, 2, 3]])
TRI = np.array([[0, 1, 2], [0, 2, 3]])
SQUARE = np.array([[0.0, 0, 0], [2, 0, 0], [2, 1.5, 0], [0, 1.5, 0]])   # area 3, normal +z


def one(lc, t):
    return 1.0


@pytest.mark.parametrize("ftype, conn", [("quad4", QUAD), ("tri3", TRI)])
def test_resultants_of_pressure_traction_and_force(ftype, conn):
    X = SQUARE
    p = SurfaceLoad("p", "pressure", ftype, conn, np.array([2.0]))
    f, _ = p.forces(X, X, one, 0.0, False)
    np.testing.assert_allclose(f.sum(axis=(0, 1)), [0, 0, -2.0 * 3.0])      # t = −p n
    t = SurfaceLoad("t", "traction", ftype, conn, np.array([1.0, 2.0, 3.0]), scale=0.5)
    f, K = t.forces(X, X, one, 0.0, True)
    np.testing.assert_allclose(f.sum(axis=(0, 1)), 0.5 * 3.0 * np.array([1.0, 2.0, 3.0]))
    assert K is None                                                      # FEBio: no traction stiffness
    F = SurfaceLoad("F", "force", ftype, conn, np.array([0.0, 6.0, 0.0]), scale=-1.0)
    x = X + 0.3 * RNG.standard_normal(X.shape)                            # the force acts on the reference
    np.testing.assert_allclose(F.forces(X, x, one, 0.0, False)[0].sum(axis=(0, 1)), [0, -6.0, 0])


@pytest.mark.parametrize("ftype, conn", [("quad4", QUAD), ("tri3", TRI)])
def test_pressure_stiffness_is_minus_the_derivative_of_the_force(ftype, conn):
    X = SQUARE
    x = X + 0.2 * RNG.standard_normal(X.shape)
    ld = SurfaceLoad("p", "pressure", ftype, conn, np.array([1.7]), symmetric=False)
    _, K = ld.forces(X, x, one, 0.0, True)
    n = len(X)
    Kg = np.zeros((n, 3, n, 3))
    for e, c in enumerate(conn):
        Kg[np.ix_(c, range(3), c, range(3))] += K[e]
    h = 1e-6
    for b in range(n):
        for j in range(3):
            dx = np.zeros_like(x)
            dx[b, j] = h
            fp = np.zeros((n, 3))
            fm = np.zeros((n, 3))
            np.add.at(fp, conn, ld.forces(X, x + dx, one, 0.0, False)[0])
            np.add.at(fm, conn, ld.forces(X, x - dx, one, 0.0, False)[0])
            np.testing.assert_allclose(Kg[:, :, b, j], -(fp - fm) / (2 * h), atol=1e-8)
    # FEBio's symmetric_stiffness form is the symmetric part of each facet's exact stiffness
    _, Ks = SurfaceLoad("p", "pressure", ftype, conn, np.array([1.7]), symmetric=True).forces(X, x, one, 0.0, True)
    m = 3 * conn.shape[1]
    for e in range(len(conn)):
        A = K[e].reshape(m, m)
        np.testing.assert_allclose(Ks[e].reshape(m, m), 0.5 * (A + A.T), atol=1e-12)


def test_linear_pressure_acts_on_the_reference_facet_and_has_no_stiffness():
    X = SQUARE
    x = X + np.array([0.0, 0.0, 0.5]) + 0.1 * RNG.standard_normal(X.shape)
    ld = SurfaceLoad("p", "pressure", "quad4", QUAD, np.array([1.0]), linear=True)
    f, K = ld.forces(X, x, one, 0.0, True)
    assert K is None
    np.testing.assert_allclose(f.sum(axis=(0, 1)), [0, 0, -3.0])


def test_pressure_deck_end_to_end(tmp_path):
    """A hex8 neo-Hookean cube under a follower pressure on its top face: normal termination, the top moves
    down (the TestSuite decks te02, te05, mi39 check the counters against FEBio)."""
    from tonguepipe.solver.api import solve

    nodes = "".join(f'<node id="{i + 1}">{x},{y},{z}</node>' for i, (x, y, z) in enumerate(
        [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]))
    deck = f"""<?xml version="1.0"?>
<febio_spec version="4.0"><Module type="solid"/>
<Control><analysis>STATIC</analysis><time_steps>4</time_steps><step_size>0.25</step_size></Control>
<Material><material id="1" name="m" type="neo-Hookean"><E>1</E><v>0.3</v></material></Material>
<Mesh><Nodes name="all">{nodes}</Nodes><Elements type="hex8" name="p"><elem id="1">1,2,3,4,5,6,7,8</elem></Elements>
<NodeSet name="base">1,2,3,4</NodeSet><Surface name="top"><quad4 id="1">5,6,7,8</quad4></Surface></Mesh>
<MeshDomains><SolidDomain name="p" mat="m"/></MeshDomains>
<Boundary><bc name="f" node_set="base" type="zero displacement"><x_dof>1</x_dof><y_dof>1</y_dof><z_dof>1</z_dof></bc></Boundary>
<Loads><surface_load name="p" surface="top" type="pressure"><pressure lc="1">0.1</pressure></surface_load></Loads>
<LoadData><load_controller id="1" type="loadcurve"><points><pt>0,0</pt><pt>1,1</pt></points></load_controller></LoadData>
<Output><logfile><node_data data="uz" node_set="base"/></logfile></Output></febio_spec>"""
    (tmp_path / "p.feb").write_text(deck)
    r = solve(tmp_path / "p.feb", log=None)
    assert r.ok, r.message
    assert (r.displacements[4:, 2] < -0.05).all()
