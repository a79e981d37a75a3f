"""FEBio's augmented Lagrangian on the three-field pressure (solver/pressure_lagrange.py): the element
stiffness with nonzero multipliers against finite differences of the forces, the augmentations of the
feature block deck (tests/data/febio/features/three_field_laugon) line for line against FEBio 4.11's log
(its counters, displacements and stresses are checked with the other feature decks,
tests/test_solver_features_febio.py)."""

from __future__ import annotations

import gzip
import re
from pathlib import Path

import numpy as np

import tonguepipe.solver.api as api
from tonguepipe.solver.mechanics import Domain, MaterialSpec, Mechanics
from tonguepipe.solver.pressure_lagrange import PressureLagrange

DECK = Path(__file__).parent / "data" / "febio" / "features" / "three_field_laugon"


def _block():
    """Two hex8 elements side by side, every node free, a multiplier per element (one of each sign)."""
    g = np.array([[i, j, k] for k in (0, 1) for j in (0, 1) for i in (0, 1, 2)], float)
    nid = {tuple(p.astype(int)): n for n, p in enumerate(g)}
    conn = np.array([[nid[a + i, j, k] for (i, j, k) in
                      [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]]
                     for a in (0, 1)])
    pl = PressureLagrange(lam=np.array([0.7, -0.4]))
    d = Domain("d", "hex8", conn, MaterialSpec(kind="mooney-rivlin", c1=0.3, c2=0.1, k=2.0),
               formulation="three-field", pressure_lagrange=pl)
    return Mechanics(g, [d], np.ones((len(g), 3), bool), backend="numpy"), pl


def test_stiffness_with_multipliers_is_the_derivative_of_the_forces():
    mech, _ = _block()
    rng = np.random.default_rng(3)
    u = 0.08 * rng.standard_normal(mech.X.shape)
    K = mech.stiffness(u)[0].toarray()
    h = 1e-6
    fd = np.empty_like(K)
    for c in range(K.shape[1]):
        du = np.zeros(K.shape[1])
        du[c] = h
        fd[:, c] = (mech.internal_force(u + du.reshape(u.shape)) - mech.internal_force(u - du.reshape(u.shape))
                    ).ravel() / (2 * h)
    assert np.abs(K - fd).max() <= 1e-6 * np.abs(K).max()


def test_multipliers_change_the_pressure_as_febio_writes_it():
    """p̄ = L/J̄ + U′(J̄): the element stress's mean at u = 0 (J̄ = 1, U′ = 0) is the multiplier."""
    mech, pl = _block()
    stress = mech.element_output(np.zeros_like(mech.X))[0]["stress"]     # [xx, yy, zz, xy, yz, xz]
    assert np.allclose(stress[:, :3], pl.lam[:, None], atol=1e-12) and np.allclose(stress[:, 3:], 0, atol=1e-12)


def test_augmentation_rule_and_log_line():
    pl = PressureLagrange(atol=0.01, minaug=0, maxaug=0, mat_id=3)
    Jbar = np.array([0.98, 1.01])
    conv, text = pl.augment(0, Jbar, 2.0)
    assert not conv and np.allclose(pl.lam, 2.0 * np.log(Jbar))       # from 0: the change is 1
    assert text.splitlines()[0] == " material 3"
    conv, _ = pl.augment(1, Jbar, 2.0)
    assert not conv                                                   # |L| doubled: change 0.5
    assert PressureLagrange(maxaug=2).augment(2, Jbar, 2.0)[0]          # maxaug reached
    assert not PressureLagrange(minaug=3, atol=10).augment(1, Jbar, 2.0)[0]   # fewer than minaug
    assert PressureLagrange().augment(0, np.ones(2), 2.0)[0]            # J̄ = 1: |L| stays 0, nothing to do


def _norm_lines(text: str) -> list[tuple[float, float]]:
    return [(float(a), float(b)) for a, b in re.findall(r"pressure norm :\s+(\S+)\s+(\S+)", text)]


def test_feature_deck_augments_as_febio(tmp_path):
    """Every augmentation of FEBio's run (|L| and its change, to the log's 7 digits), in order."""
    theirs = _norm_lines(gzip.open(DECK / "febio.log.gz", "rt").read())
    log = tmp_path / "run.log"
    res = api.solve(DECK / "deck.feb", log=log)
    assert res.ok, res.message
    ours = _norm_lines(log.read_text())
    assert len(ours) == len(theirs) > 10
    assert np.allclose(ours, theirs, rtol=2e-6, atol=1e-12)

