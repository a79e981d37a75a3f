"""sliding-facet-on-facet, sticky and tied-node-on-facet contact (solver/contact/facet_on_facet.py, sticky.py,
tied_node_on_facet.py, closest_point.py):
our own decks (tests/contact_decks_facet.py) against FEBio 4.11's answers carried in tests/data/contact/
(counters, displacements, the plot file's contact variables, the log's face and surface data), the
closest-point projection's special cases, and the one-line errors."""

from __future__ import annotations

import json
from pathlib import Path

import contact_decks_facet
import numpy as np
import pytest
from _fixtures import reference_displacements

from tonguepipe.solver import contact
from tonguepipe.solver.api import build_domains, solve
from tonguepipe.solver.contact.closest_point import ClosestPoint, project_to_facet
from tonguepipe.solver.feb import read_feb
from tonguepipe.solver.mechanics import Mechanics
from tonguepipe.solver.xplt import read_xplt

DATA = Path(__file__).parent / "data" / "contact"
COUNTERS = ("time_steps", "equilibrium_iterations", "rhs_evaluations", "stiffness_reformations")


@pytest.mark.parametrize("case", list(contact_decks_facet.CASES))
def test_facet_contact_deck_matches_febio(tmp_path, case):
    """FEBio's counters, displacements to round-off, its plot file's contact variables (float32) and,
    where the deck logs them, its face_data and contact area."""
    ref = json.loads((DATA / f"{case}.json").read_text())
    deck = tmp_path / "deck.feb"
    deck.write_text(contact_decks_facet.CASES[case]())
    res = solve(deck, plot=tmp_path / "deck.xplt")
    assert res.ok, res.message
    assert (res.time_steps, res.iterations, res.rhs_evaluations, res.reformations) == \
        tuple(ref["counters"][k] for k in COUNTERS)
    got, want = reference_displacements(res, ref)
    assert np.abs(got - want).max() <= 1e-10 * np.abs(want).max()
    plot = read_xplt(tmp_path / "deck.xplt")
    for var in ("contact pressure", "contact gap", "contact traction"):
        if var in ref:
            mine = plot.state_data(len(plot.states) - 1, var)[0].ravel()
            np.testing.assert_allclose(mine, ref[var], rtol=0, atol=1e-6 * max(np.abs(ref[var]).max(), 1e-9))
    if "face_data" in ref:
        log = {r["values"].shape[1]: r for r in res.records}      # face_data (2 columns), surface_data (1)
        faces = np.array([ref["face_data"][str(i)] for i in log[2]["ids"]])
        np.testing.assert_allclose(log[2]["values"], faces, rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(log[1]["values"][0, 0], ref["contact area"], rtol=1e-9, atol=1e-12)


def test_the_decks_exercise_what_they_are_for():
    """The references are not trivial: pressure where the block is pressed, sticky tractions at the end of
    the stuck case, released nodes (no traction, an opening gap) in the released one."""
    press = json.loads((DATA / "f2f_hex.json").read_text())
    assert min(press["contact pressure"]) > 0.05
    stuck = np.array(json.loads((DATA / "sticky_hex.json").read_text())["contact traction"]).reshape(-1, 3)
    assert (stuck[:, 2] > 0.01).all()
    released = json.loads((DATA / "sticky_hex_release.json").read_text())
    assert not np.any(released["contact traction"]) and max(released["contact gap"]) < 0
    tied = np.array(json.loads((DATA / "tied_nf_hex.json").read_text())["contact traction"]).reshape(-1, 3)
    assert (tied[:, 2] > 0.01).all()        # the plate pulls the block's bottom down: tension on the tie


def _square(n=2):
    """A flat n × n quad4 surface on [0, n]² at z = 0, normal +z."""
    ids = np.arange((n + 1) ** 2).reshape(n + 1, n + 1)
    conn = np.array([[ids[i, j], ids[i + 1, j], ids[i + 1, j + 1], ids[i, j + 1]] for j in range(n) for i in range(n)])
    X = np.array([(i, j, 0.0) for i in range(n + 1) for j in range(n + 1)], dtype=float)
    return X, conn


def test_closest_point_inside_on_an_edge_and_at_the_boundary():
    X, conn = _square()
    cpp = ClosestPoint("quad4", conn, tol=0.01)
    pts = np.array([[0.5, 0.5, 0.3],        # inside facet 0
                    [1.5, 1.5, -0.2],       # inside facet 3, below
                    [2.5, 1.0, 0.1],        # beyond the boundary: the boundary node is not taken
                    [0.5, 0.5, 0.0]])
    f, rs, q = cpp.project(X, pts)
    assert f[0] == 0 and np.allclose(q[0], [0.5, 0.5, 0.0]) and np.allclose(rs[0], [0.0, 0.0])
    assert f[1] == 3 and np.allclose(q[1], [1.5, 1.5, 0.0])
    assert f[2] == -1
    assert f[3] == 0
    # folded along y = 1 (the facets beyond slope down): a point above the ridge projects onto neither
    # facet; FEBio's special case 2 takes the ridge edge, on the first facet of the closest node's patch
    Xb = X.copy()
    Xb[[2, 5, 8], 2] = -1.0
    f, rs, q = ClosestPoint("quad4", conn, tol=0.01).project(Xb, np.array([[0.5, 1.3, 0.5]]))
    assert f[0] == 0 and np.allclose(q[0], [0.5, 1.0, 0.0]) and np.allclose(rs[0], [0.0, 1.0])


def test_project_to_facet_is_the_orthogonal_projection():
    y = np.array([[[0, 0, 0], [2, 0, 0.2], [2, 1.5, 0], [0, 1, 0.1]]], dtype=float)
    x = np.array([[1.2, 0.7, 0.9]])
    rs, q = project_to_facet("quad4", y, x)
    from tonguepipe.solver.contact.geometry import shape

    _, Hr, Hs = shape("quad4", rs[:, 0], rs[:, 1])
    for G in (Hr, Hs):                           # x − q is normal to both tangents
        assert abs(np.einsum("ka,kai->ki", G, y)[0] @ (x[0] - q[0])) < 1e-5
    rs_t, q_t = project_to_facet("tri3", y[:, :3], x)
    assert abs((q_t[0] - x[0]) @ (y[0, 1] - y[0, 0])) < 1e-12


@pytest.mark.parametrize("old, new, message", [
    ("<knmult>1.0</knmult>", "<knmult>-2</knmult>", "knmult = -2.0 < 0"),
    ("<knmult>1.0</knmult>", "<knmult>1.0</knmult>\n\t\t\t<node_reloc>1</node_reloc>",
     "node_reloc = True is not supported by the bundled solver's sliding-facet-on-facet"),
    ("<knmult>1.0</knmult>", "<knmult>1.0</knmult>\n\t\t\t<symmetric_stiffness>1</symmetric_stiffness>",
     "unrecognized tag for contact type 'sliding-facet-on-facet'"),
    ("<secondary>plate_top</secondary>", "<secondary>block_bottom</secondary>",
     "self-contact (surface 'block_bottom' on itself) is not supported"),
])
def test_bad_facet_input_is_one_line(tmp_path, old, new, message):
    text = contact_decks_facet.facet_deck("hex8")
    assert old in text
    deck = tmp_path / "deck.feb"
    deck.write_text(text.replace(old, new, 1))
    res = solve(deck)
    assert not res.ok and res.status == "input error"
    assert message in res.message and str(deck) in res.message and "\n" not in res.message


def test_lagrange_multipliers_are_refused_in_one_line(tmp_path):
    deck = tmp_path / "deck.feb"
    deck.write_text(contact_decks_facet.tied_deck("hex8").replace("<laugon>PENALTY</laugon>", "<laugon>LAGMULT</laugon>"))
    res = solve(deck)
    assert res.status == "input error" and "laugon LAGMULT" in res.message and str(deck) in res.message
    assert "\n" not in res.message


def test_bad_sticky_input_is_one_line(tmp_path):
    text = contact_decks_facet.sticky_deck("hex8").replace("<snap_tol>", "<gap_offset>0.1</gap_offset>\n\t\t\t<snap_tol>")
    deck = tmp_path / "deck.feb"
    deck.write_text(text)
    res = solve(deck)
    assert res.status == "input error" and "gap_offset = 0.1 is not supported" in res.message
    assert str(deck) in res.message and "\n" not in res.message


@pytest.mark.parametrize("elem", ["hex8", "tet4"])
def test_facet_tangent_is_febios(tmp_path, elem):
    """FEBio's facet-on-facet tangent (knmult = 1) is symmetric; on the primary–primary block (the plate's
    normal does not turn with the primary nodes) it is the exact derivative of the contact forces (central
    differences, projections re-evaluated). Elsewhere FEBio's symmetric form differs from the exact,
    non-symmetric derivative (measured 7 % of max|K| here, at the plate's tilt terms)."""
    deck = tmp_path / "deck.feb"
    deck.write_text(contact_decks_facet.facet_deck(elem, symmetric=False))
    model = read_feb(deck)
    mech = Mechanics(model.X, build_domains(model), np.ones((model.n_nodes, 3), bool))
    cs = contact.build(model)
    cs.attach(mech)
    cs.set_step(0, model.X)
    u = np.zeros((model.n_nodes, 3))
    bottom = np.unique(np.concatenate(model.surfaces["block_bottom"]))
    u[bottom, 2] = -0.08                                    # 0.03 into the plate
    u[bottom] += 0.004 * np.random.default_rng(3).standard_normal((len(bottom), 3))
    x0 = model.X + u
    _, C = cs.evaluate(x0, True)
    K = C.toarray()
    assert np.abs(K - K.T).max() <= 1e-12 * np.abs(K).max()
    snap = cs.snapshot()
    dofs = (3 * bottom[:, None] + np.arange(3)).ravel()
    fd = np.zeros((len(dofs), len(dofs)))
    for j, d in enumerate(dofs):
        cols = []
        for sgn in (1, -1):
            cs.restore(snap)
            x = x0.copy()
            x.ravel()[d] += sgn * 1e-7
            cols.append(cs.evaluate(x, False)[0].ravel()[dofs])
        fd[:, j] = (cols[0] - cols[1]) / 2e-7
    block = K[np.ix_(dofs, dofs)]
    assert np.abs(fd - block).max() <= 1e-6 * np.abs(block).max()
