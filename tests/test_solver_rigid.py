"""Rigid bodies (solver/rigid.py, feb/rigid.py): a block on a moving rigid plate against FEBio 4.11's answer
(tests/data/contact/rigid_plate.json), the rigid reaction forces in the log, and the input errors."""

from __future__ import annotations

import json
from pathlib import Path

import contact_decks
import numpy as np
import pytest

from tonguepipe.solver.api import solve
from tonguepipe.solver.feb import FebInputError, read_feb

DATA = Path(__file__).parent / "data" / "contact"
COUNTERS = ("time_steps", "equilibrium_iterations", "rhs_evaluations", "stiffness_reformations")


def _ours(res) -> dict:
    return dict(zip(COUNTERS, (res.time_steps, res.iterations, res.rhs_evaluations, res.reformations),
                    strict=True))


def _write(tmp_path, text: str, name: str = "deck.feb") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


def test_rigid_plate_matches_febio(tmp_path):
    ref = json.loads((DATA / "rigid_plate.json").read_text())
    deck = _write(tmp_path, contact_decks.rigid_deck())
    res = solve(deck, log=tmp_path / "deck.log")
    assert res.ok, res.message
    assert _ours(res) == {k: ref["counters"][k] for k in COUNTERS}
    u = res.displacements
    index = {int(i): k for k, i in enumerate(res.node_ids)}
    ids = sorted(int(i) for i in ref["displacement"])
    want = np.array([ref["displacement"][str(i)] for i in ids])
    got = u[[index[i] for i in ids]]
    assert np.abs(got - want).max() <= 1e-10 * np.abs(want).max()
    # the rigid body's reaction force and moment (rigid_body_data, by material id)
    row = next(r for r in res.records if len(r["ids"]) and r["values"].shape[1] == 6)
    np.testing.assert_allclose(row["values"][0], ref["rigid_body_data"]["2"], rtol=0, atol=1e-10)
    log = (tmp_path / "deck.log").read_text()
    assert "Data = Fx;Fy;Fz;Mx;My;Mz" in log


def test_the_rigid_nodes_follow_the_plate_exactly(tmp_path):
    """u = r + (R − I)(X − c) on every node of the plate (a rotation of 0.2 rad about z, r = (0.15, 0, −0.1))."""
    deck = _write(tmp_path, contact_decks.rigid_deck())
    model = read_feb(deck)
    body = model.rigid_bodies["plate"]
    np.testing.assert_allclose(body.center, [0.5, 0.5, -0.125], atol=1e-14)   # the plate's mass centre
    res = solve(deck)
    c, a = body.center, 0.2
    R = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
    X = model.X[body.nodes]
    want = np.array([0.15, 0, -0.1]) + (X - c) @ (R - np.eye(3)).T
    np.testing.assert_allclose(res.displacements[body.nodes], want, atol=1e-14)


def _edit(text: str, old: str, new: str) -> str:
    assert old in text
    return text.replace(old, new, 1)


@pytest.mark.parametrize("old, new, message", [
    ("<Ry_dof>1</Ry_dof>", "<Ry_dof>0</Ry_dof>", "rigid body 'plate': dof(s) Ry are free"),
    ("<rb>plate</rb>\n\t\t\t<dof>x</dof>", "<rb>block</rb>\n\t\t\t<dof>x</dof>", "material 'block' is not a rigid body"),
    ("<rb>plate</rb>\n\t\t\t<dof>x</dof>", "<rb>lid</rb>\n\t\t\t<dof>x</dof>", "unknown rigid body 'lid'"),
    ('type="rigid_rotation">', 'type="rigid_spin">', "unsupported rigid constraint type 'rigid_spin'"),
])
def test_bad_rigid_input_is_one_line_naming_the_deck_and_body(tmp_path, old, new, message):
    text = _edit(contact_decks.rigid_deck(), old, new)
    deck = _write(tmp_path, text)
    res = solve(deck)
    assert not res.ok and res.status == "input error"
    assert message in res.message and str(deck) in res.message
    assert "\n" not in res.message
    with pytest.raises(FebInputError):
        read_feb(deck)
