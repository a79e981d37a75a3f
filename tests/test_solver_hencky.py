"""``isotropic Hencky``'s left Hencky strain h = ½ ln B formed as FEBio's LeftHencky forms it
(materials/isotropic_elastic.left_hencky: FEBio's eigen2, not LAPACK): the same tensor as LAPACK's to
round-off on any F, exact on a stretch with a repeated eigenvalue, and FEBio's TestSuite deck ma73 (where
LAPACK's last bits sent the run off FEBio's path at t = 0.92) against its gold counters where the deck is
present."""

from __future__ import annotations

import numpy as np
from _paths import needs_verify_deck, solve_verify_deck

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


@needs_verify_deck("ma73")
def test_febios_hencky_deck_ma73_keeps_febios_path(tmp_path):
    res, counts, gold = solve_verify_deck("ma73", tmp_path)
    assert res.ok, res.message
    # FEBio's gold: 100/300/440/100; one line search more here (the path is round-off sensitive: FEBio 4.11
    # built here gives 101/339/645/105 on it); LAPACK's Hencky gave 101/379/844/111
    assert (counts[0], counts[1], counts[3]) == (gold[0], gold[1], gold[3])
    assert abs(counts[2] - gold[2]) <= 1
