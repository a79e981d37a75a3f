"""sliding-elastic contact (solver/contact/): our own decks against FEBio 4.11's answers carried in
tests/data/contact/ (counters, displacements, the plot file's contact pressure and gap), a finite-difference
check of the contact tangent, FEBio's behaviour on bad input, and the one-line errors."""

from __future__ import annotations

import json
from pathlib import Path

import contact_decks
import numpy as np
import pytest
from _fixtures import contact_fd_columns, reference_displacements

from tonguepipe.solver import contact
from tonguepipe.solver.api import build_domains, solve
from tonguepipe.solver.feb import FebInputError, read_feb
from tonguepipe.solver.mechanics import Mechanics
from tonguepipe.solver.xplt import read_xplt

DATA = Path(__file__).parent / "data" / "contact"
COUNTERS = ("time_steps", "equilibrium_iterations", "rhs_evaluations", "stiffness_reformations")
CONTACT_CASES = [n for n in contact_decks.CASES if n.startswith("press")]


def _deck(tmp_path, text: str, name: str = "deck.feb") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


@pytest.mark.parametrize("case", CONTACT_CASES)
def test_contact_deck_matches_febio(tmp_path, case):
    """FEBio's counters, displacements to round-off and its plot file's contact pressure and gap."""
    ref = json.loads((DATA / f"{case}.json").read_text())
    deck = _deck(tmp_path, contact_decks.CASES[case]())
    res = solve(deck, plot=tmp_path / "deck.xplt")
    assert res.ok, res.message
    ours = (res.time_steps, res.iterations, res.rhs_evaluations, res.reformations)
    assert ours == tuple(ref["counters"][k] for k in COUNTERS)
    got, want = reference_displacements(res, ref)
    assert np.abs(got - want).max() <= 1e-10 * np.abs(want).max()
    plot = read_xplt(tmp_path / "deck.xplt")
    for var in ("contact pressure", "contact gap"):
        mine = plot.state_data(len(plot.states) - 1, var)[0].ravel()
        np.testing.assert_allclose(mine, ref[var], rtol=0, atol=1e-6 * max(np.abs(ref[var]).max(), 1e-12))
    log = {r["values"].shape[1]: r for r in res.records}      # face_data (2 columns), surface_data (1)
    faces = np.array([ref["face_data"][str(i)] for i in log[2]["ids"]])
    np.testing.assert_allclose(log[2]["values"], faces, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(log[1]["values"][0, 0], ref["contact area"], rtol=1e-10)
    c = res.contact[0]        # the in-process outputs agree with the plot file's facet values
    np.testing.assert_allclose(c["pressure_faces"], ref["contact pressure"], rtol=0,
                               atol=1e-6 * np.abs(ref["contact pressure"]).max())
    assert c["area"] > 0 and c["force"][2] > 0      # the plate pushes the block up


def test_contact_outputs_are_on_the_primary_nodes(tmp_path):
    res = solve(_deck(tmp_path, contact_decks.contact_deck("hex8", symmetric=False)))
    c = res.contact[0]
    model = read_feb(tmp_path / "deck.feb")
    on = np.unique(np.concatenate(model.surfaces["block_bottom"]))
    assert np.isfinite(c["pressure"][on]).all() and np.isnan(np.delete(c["pressure"], on)).all()
    assert (c["pressure"][on] > 0).all() and c["traction"].shape == (model.n_nodes, 3)
    # the resultant pushes the block up; it balances the plate's share of the load (z)
    np.testing.assert_allclose(c["force"][:2], 0.0, atol=1e-8)


def _contact_state(tmp_path, elem: str, knmult: float):
    """A block pressed into the plate at a perturbed state, with its ContactSet projected there."""
    text = contact_decks.contact_deck(elem, symmetric=False, extra=f"\t\t\t<knmult>{knmult}</knmult>\n")
    model = read_feb(_deck(tmp_path, text))
    free = np.ones((model.n_nodes, 3), bool)
    mech = Mechanics(model.X, build_domains(model), free)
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
@pytest.mark.parametrize("knmult", [0.0, 1.0])
def test_contact_tangent_against_finite_differences(tmp_path, elem, knmult):
    """K_c (FEBio's blocks) against central differences of the contact forces, projections frozen.

    With ``knmult`` = 1 FEBio's sliding-elastic tangent is the exact derivative (measured 2e-10 of the
    tangent's size: the differences' truncation); with knmult = 0 (FEBio's default) it drops the terms of
    order gap × (the change of the normal), measured 1.3 % (hex8) and 1.5 % (tet4) on these states, 0.03 mm
    into the plate. A wrong sign or a missing block would be O(1)."""
    model, cs, u = _contact_state(tmp_path, elem, knmult)
    x0 = model.X + u
    f0, C = cs.evaluate(x0, True)
    K = C.toarray()
    dofs = np.flatnonzero(np.abs(K).sum(axis=0) > 0)
    assert len(dofs) > 20
    fd = contact_fd_columns(cs, x0, dofs, 1e-7)
    err = np.abs(fd - K[:, dofs]).max() / np.abs(K[:, dofs]).max()
    if knmult == 1.0:
        assert err < 1e-7, err
    else:
        assert 1e-3 < err < 0.03, err
    assert np.isfinite(f0).all()


def test_flipped_normals_and_initial_penetration_run_as_febio(tmp_path):
    """FEBio runs both anyway: flipped primary normals find no contact (the plate passes through),
    an initially penetrating block is pushed out; the counters are FEBio 4.11's (10/10/20/10, 10/30/40/10)."""
    res = solve(_deck(tmp_path, contact_decks.contact_deck("hex8", symmetric=False, flip_primary=True)))
    assert res.ok and (res.time_steps, res.iterations, res.rhs_evaluations, res.reformations) == (10, 10, 20, 10)
    assert res.contact[0]["area"] == 0
    res = solve(_deck(tmp_path, contact_decks.contact_deck("hex8", symmetric=False, gap=-0.02)))
    assert res.ok and (res.time_steps, res.iterations, res.rhs_evaluations, res.reformations) == (10, 30, 40, 10)


def test_a_diverging_penalty_names_the_deck_and_surfaces(tmp_path):
    """penalty 1e7: FEBio 4.11 ends in error termination at t = 0.4 as well."""
    deck = _deck(tmp_path, contact_decks.contact_deck("hex8", symmetric=False, auto_penalty=False, penalty=1e7))
    res = solve(deck)
    assert not res.ok and res.status == "error termination"
    assert "failed to converge at time 0.4" in res.message
    assert f"{deck}: contact 'press' (surface 'block_bottom' on 'plate_top', penalty up to 1e+07)" in res.message
    assert "\n" not in res.message


def _edit(text, old, new):
    assert old in text
    return text.replace(old, new, 1)


@pytest.mark.parametrize("old, new, message", [
    ("<secondary>plate_top</secondary>", "<secondary>palate</secondary>", "unknown surface 'palate'"),
    ('<contact name="press" surface_pair="press"', '<contact name="press" surface_pair="lips"',
     "unknown surface_pair 'lips'"),
    ("<search_tol>", "<fric_coeff>0.2</fric_coeff>\n\t\t\t<search_tol>",
     "fric_coeff = 0.2 is not supported by the bundled solver's sliding-elastic"),
    ('type="sliding-elastic"', 'type="sliding-biphasic"', "unsupported contact type 'sliding-biphasic'"),
    ("<search_tol>", "<stickiness>1</stickiness>\n\t\t\t<search_tol>", "unrecognized tag for contact type"),
])
def test_bad_contact_input_is_one_line(tmp_path, old, new, message):
    deck = _deck(tmp_path, _edit(contact_decks.contact_deck("hex8"), old, new))
    res = solve(deck)
    assert not res.ok and res.status == "input error"
    assert message in res.message and str(deck) in res.message and "\n" not in res.message


def test_an_empty_contact_surface_is_named(tmp_path):
    text = contact_decks.contact_deck("hex8")
    start = text.index('<Surface name="plate_top">')
    end = text.index("</Surface>", start)
    text = text[:start] + '<Surface name="plate_top">\n\t\t' + text[end:]
    deck = _deck(tmp_path, text)
    res = solve(deck)
    assert res.status == "input error"
    assert f"{deck}: contact 'press': surface 'plate_top' has no facets" in res.message
    with pytest.raises(FebInputError):
        read_feb(deck)


def test_the_fast_strategy_hands_a_contact_deck_to_febios_path(tmp_path):
    ref = json.loads((DATA / "press_hex.json").read_text())
    res = solve(_deck(tmp_path, contact_decks.CASES["press_hex"]()), strategy="fast")
    assert res.ok and res.strategy == "exact (fast strategy fell back)"
    assert "the deck has contact" in res.fallback_reason
    assert (res.time_steps, res.iterations, res.rhs_evaluations, res.reformations) == tuple(
        ref["counters"][k] for k in COUNTERS)
