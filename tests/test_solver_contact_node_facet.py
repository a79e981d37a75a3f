"""sliding-node-on-facet (solver/contact/sliding_node_facet.py, closest_point.py): the closest-point search
and its special cases on small surfaces, the exact tangent, FEBio's behaviour on an initially penetrating
block, the one-line errors, and one of FEBio's own decks (co04) with its gold counters. Our decks against
FEBio 4.11's answers (press_nof_*: penalty, tet4 AUGLAG, two-pass, friction) are cases of
tests/test_solver_contact.py's ``test_contact_deck_matches_febio``."""

from __future__ import annotations

import importlib.util
import json
import re
from pathlib import Path

import contact_decks
import numpy as np
import pytest
from _fixtures import contact_fd_columns
from _paths import TESTSUITE_CONTACT

from tonguepipe.solver import contact
from tonguepipe.solver.api import build_domains, solve
from tonguepipe.solver.contact.closest_point import ClosestPoint
from tonguepipe.solver.feb import read_feb
from tonguepipe.solver.mechanics import Mechanics

NOF = "sliding-node-on-facet"


def _deck(tmp_path, text: str, name: str = "deck.feb"):
    p = tmp_path / name
    p.write_text(text)
    return p


def _grid_surface():
    """A 2 × 2 grid of quads in z = 0 (nodes 0..8 row by row, x fastest), normals +z."""
    X = np.array([(i, j, 0.0) for j in range(3) for i in range(3)], dtype=float)
    conn = np.array([[j * 3 + i, j * 3 + i + 1, (j + 1) * 3 + i + 1, (j + 1) * 3 + i]
                     for j in range(2) for i in range(2)])
    return X, conn


def _project(conn, X, points, ftype="quad4"):
    cp = ClosestPoint(ftype, conn, 0.01, 0.0)
    xall = np.vstack([X, points])
    g = np.arange(len(X), len(X) + len(points))
    return cp.project(xall, points, exclude=g)


def test_a_point_above_the_surface_finds_its_facet_and_foot():
    X, conn = _grid_surface()
    f, rs, q = _project(conn, X, np.array([[1.5, 0.25, 0.7]]))
    assert f[0] == 1                                           # the facet x ∈ [1, 2], y ∈ [0, 1]
    np.testing.assert_allclose(q[0], [1.5, 0.25, 0.0], atol=1e-12)
    np.testing.assert_allclose(rs[0], [0.0, -0.5], atol=1e-12)


def test_a_point_beyond_the_boundary_finds_nothing():
    """FEBio's special cases end at a closest node on a boundary edge: no projection (no contact)."""
    X, conn = _grid_surface()
    f, rs, _ = _project(conn, X, np.array([[2.5, 0.5, 0.3], [-0.4, 1.0, 0.1]]))
    assert (f == -1).all() and (rs == 0).all()


def test_a_point_over_a_convex_ridge_projects_onto_the_edge():
    """Two facets folded down from a ridge at x = 0: the point above the ridge projects inside neither
    facet; FEBio's edge case puts it on the ridge (on the first facet around the closest node)."""
    X = np.array([[-1, 0, -1], [0, 0, 0], [0, 1, 0], [-1, 1, -1], [1, 0, -1], [1, 1, -1]], dtype=float)
    conn = np.array([[0, 1, 2, 3], [1, 4, 5, 2]])
    f, rs, q = _project(conn, X, np.array([[0.0, 0.5, 1.0]]))
    assert f[0] == 0
    np.testing.assert_allclose(q[0], [0.0, 0.5, 0.0], atol=1e-9)
    np.testing.assert_allclose(rs[0], [1.0, 0.0], atol=1e-6)


def test_a_surface_node_is_not_its_own_closest_point():
    """A node of the surface itself (self contact) skips itself and the nodes whose facets hold it."""
    X, conn = _grid_surface()
    cp = ClosestPoint("quad4", conn, 0.01, 0.0)
    f, _, _ = cp.project(X, X[[4]] + [0, 0, 0.5], exclude=np.array([4]))
    assert f[0] == -1      # every node of the grid is in node 4's star: nothing to project onto


def _pressed_state(tmp_path, elem: str):
    text = contact_decks.contact_deck(elem, symmetric=False, ctype=NOF)
    model = read_feb(_deck(tmp_path, text))
    mech = Mechanics(model.X, build_domains(model), np.ones((model.n_nodes, 3), bool))
    cs = contact.build(model)
    cs.attach(mech)
    cs.set_step(0, model.X)
    rng = np.random.default_rng(3)
    u = np.zeros((model.n_nodes, 3))
    bottom = np.unique(np.concatenate(model.surfaces["block_bottom"]))
    u[bottom, 2] = -0.08                                    # 0.03 into the plate
    u[bottom] += 0.004 * rng.standard_normal((len(bottom), 3))
    return model, cs, u


@pytest.mark.parametrize("elem", ["hex8", "tet4"])
def test_the_tangent_is_the_derivative_of_the_forces(tmp_path, elem):
    """Frictionless node-on-facet with knmult = 1 (FEBio's default here): the tangent is exact (measured
    1.8e-8 of its size, the truncation of h = 1e-4). h must be well above 1e-5: FEBio's projection stops
    when its Newton step is below √1e-10 = 1e-5 and keeps the old (r, s), so a smaller perturbation moves
    no projection and the differences miss the secondary terms."""
    model, cs, u = _pressed_state(tmp_path, elem)
    x0 = model.X + u
    _, C = cs.evaluate(x0, True)
    K = C.toarray()
    dofs = np.flatnonzero(np.abs(K).sum(axis=0) > 0)
    assert len(dofs) > 20
    fd = contact_fd_columns(cs, x0, dofs, 1e-4)
    err = np.abs(fd - K[:, dofs]).max() / np.abs(K[:, dofs]).max()
    assert err < 1e-6, err


def test_an_initially_penetrating_block_runs_as_febio(tmp_path):
    """FEBio 4.11 pushes it out and ends normally: 10/30/40/10 (run here on the same deck)."""
    res = solve(_deck(tmp_path, contact_decks.contact_deck("hex8", symmetric=False, ctype=NOF, gap=-0.02)))
    assert res.ok and (res.time_steps, res.iterations, res.rhs_evaluations, res.reformations) == (10, 30, 40, 10)


@pytest.mark.parametrize("tag, message", [
    ("<ktmult>1</ktmult>", "ktmult = 1.0 is not supported by the bundled solver's sliding-node-on-facet"),
    ("<node_reloc>1</node_reloc>", "node_reloc = True is not supported"),
    ("<seg_up>2</seg_up>", "seg_up = 2 is not supported"),
    ("<symmetric_stiffness>1</symmetric_stiffness>", "unrecognized tag for contact type 'sliding-node-on-facet'"),
])
def test_bad_node_on_facet_input_is_one_line(tmp_path, tag, message):
    deck = _deck(tmp_path, contact_decks.contact_deck("hex8", ctype=NOF, extra=f"\t\t\t{tag}\n"))
    res = solve(deck)
    assert not res.ok and res.status == "input error"
    assert message in res.message and str(deck) in res.message and "\n" not in res.message


def test_an_empty_secondary_surface_is_named(tmp_path):
    text = contact_decks.contact_deck("hex8", ctype=NOF)
    start = text.index('<Surface name="plate_top">')
    end = text.index("</Surface>", start)
    deck = _deck(tmp_path, text[:start] + '<Surface name="plate_top">\n\t\t' + text[end:])
    res = solve(deck)
    assert res.status == "input error"
    assert f"{deck}: contact 'press': surface 'plate_top' has no facets" in res.message


@pytest.mark.slow
@pytest.mark.skipif(not (TESTSUITE_CONTACT / "decks" / "co04.feb").exists(),
                    reason="FEBio's contact decks (the shared reference folder) are not here")
def test_febios_co04_reaches_its_gold_counters():
    """co04: two Mooney-Rivlin blocks, AUGLAG node-on-facet, 942 nodes (about 40 s here)."""
    gold = json.loads((TESTSUITE_CONTACT / "gold.json").read_text())["co04"]
    res = solve(TESTSUITE_CONTACT / "decks" / "co04.feb")
    assert res.ok
    assert (res.time_steps, res.iterations, res.rhs_evaluations, res.reformations) == (
        gold["time_steps"], gold["equilibrium_iterations"], gold["rhs_evaluations"], gold["stiffness_reformations"])


NOF_DECKS = ("co04", "co11", "co12", "co15", "co16", "co18", "co19", "co21", "co22", "co28", "mi32")


def test_the_contact_counts_in_the_docs_are_the_results_file():
    """docs/solver.md quotes how many of FEBio's 28 contact decks pass in the whole run, and how many of its
    11 node-on-facet decks: the rows of the run's results file (a deck run twice: its last row), whose
    ``# stopped:`` line names the decks stopped without a row."""
    root = Path(__file__).resolve().parents[1]
    text = (root / "benchmarks" / "results" / "testsuite_contact.txt").read_text()
    rows = {m.group(1): m.group(2) for m in re.finditer(r"^([a-z]{2}\d{2})\s+(yes|no)\s", text, re.M)}
    stopped = set(re.search(r"^# stopped: (.*)$", text, re.M).group(1).replace(",", " ").split())
    assert not stopped & set(rows) and len(rows) + len(stopped) == 28
    doc = " ".join((root / "docs" / "solver.md").read_text().split())
    assert f"**{sum(v == 'yes' for v in rows.values())} of the 28 decks pass**" in doc
    passed = sum(rows.get(d) == "yes" for d in NOF_DECKS)
    assert f"**{passed} of the 11 `sliding-node-on-facet` decks pass**" in doc


def test_compare_contact_adds_the_pressure_plot_only_where_missing():
    spec = importlib.util.spec_from_file_location(
        "compare_contact", Path(__file__).resolve().parents[1] / "benchmarks" / "compare_contact.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    deck = '<plotfile type="febio">\n\t\t\t<var type="displacement"/>\n\t\t</plotfile>'
    out = mod.with_pressure_plot(deck)
    assert out.count('type="contact pressure"') == 1 and out.index("contact pressure") < out.index("</plotfile>")
    assert mod.with_pressure_plot(out) == out
