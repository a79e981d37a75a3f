"""``isotropic Hencky``'s left Hencky strain h = ½ ln B formed as FEBio's LeftHencky forms it
(materials/isotropic_elastic.left_hencky: FEBio's eigen2, not LAPACK): the same tensor as LAPACK's to
round-off on any F, exact on a stretch with a repeated eigenvalue, and FEBio's TestSuite deck ma73 (where
LAPACK's last bits sent the run off FEBio's path at t = 0.92) against its gold counters where the deck is
present."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest
from _paths import TESTSUITE_VERIFY

import tonguepipe.solver.api as api
from tonguepipe.solver.materials.isotropic_elastic import left_hencky


def _lapack(F):
    l2, v = np.linalg.eigh(F @ np.swapaxes(F, -1, -2))
    return np.einsum("nik,nk,njk->nij", v, 0.5 * np.log(l2), v)


def test_left_hencky_is_half_log_b():
    F = np.eye(3) + 0.3 * np.random.default_rng(4).standard_normal((20, 3, 3))
    F[np.linalg.det(F) < 0] *= -1
    assert np.abs(left_hencky(F) - _lapack(F)).max() < 1e-14


def test_left_hencky_of_a_uniaxial_stretch_is_exact():
    F = np.diag([1.7, 0.8, 0.8])[None] @ np.array([[[0.6, -0.8, 0], [0.8, 0.6, 0], [0, 0, 1.0]]]).transpose(0, 2, 1)
    h = left_hencky(F)           # B = diag(1.7², 0.8², 0.8²): the rotation on the right drops out
    assert np.abs(h[0] - np.diag(np.log([1.7, 0.8, 0.8]))).max() < 4e-16


@pytest.mark.skipif(not (TESTSUITE_VERIFY / "decks" / "ma73.feb").is_file(),
                    reason=f"FEBio's TestSuite deck ma73 not found under {TESTSUITE_VERIFY} (not carried)")
def test_febios_hencky_deck_ma73_keeps_febios_path(tmp_path):
    gold = json.loads((TESTSUITE_VERIFY / "gold.json").read_text())["ma73"]
    shutil.copy(TESTSUITE_VERIFY / "decks" / "ma73.feb", tmp_path / "ma73.feb")
    res = api.solve(tmp_path / "ma73.feb", log=tmp_path / "ma73.log")
    assert res.ok, res.message
    # FEBio's gold: 100/300/440/100; one line search more here (the path is round-off sensitive: FEBio 4.11
    # built here gives 101/339/645/105 on it); LAPACK's Hencky gave 101/379/844/111
    assert (res.time_steps, res.iterations, res.reformations) == (gold["time_steps"],
                                                                  gold["equilibrium_iterations"],
                                                                  gold["stiffness_reformations"])
    assert abs(res.rhs_evaluations - gold["rhs_evaluations"]) <= 1
