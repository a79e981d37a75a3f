"""The laws of issue 30a against FEBio 4.11 itself: each law's block deck (tests/data/febio/laws/make_decks.py:
a clamped 2×2×2 hex8 block pulled and sheared in 10 steps) solved by the bundled solver with FEBio's four
counters (its Newton path checks the law's tangent) and FEBio's displacements and stresses at every step
(they check the stress). FEBio's logs are carried, gzip-compressed, beside the decks."""

from __future__ import annotations

import numpy as np
import pytest
from _fixtures import FEBIO_DECKS, deck_generator, paired_records, solve_beside_febio

LAWS = FEBIO_DECKS / "laws"
CASES = sorted(p.name for p in LAWS.iterdir() if (p / "febio.log.gz").is_file())
#: case -> the tolerance (of the run's largest value) where FEBio's own answer is decided by round-off:
#: FEVonMisesPlasticity re-evaluates each point at its committed strain at the start of a step, where
#: |dev s| = √(2/3) Y holds to the last bit, so the yield flag its tangent uses there is round-off's
#: (the counters are still FEBio's; the state "close" in febiomech.json says so)
#: FE2DTransIsoVerondaWestmann, FETransIsoMREstrada and FEMRVonMisesFibers (FEFiberExpLinearUC): at F ≈ I each
#: fibre has λ̃ = 1 to the last bit, and the first tangent takes the fibre's stiffness c3 c4 for λ̃ ≥ 1: step 1 is
#: ~1e-6 of max|u| off, the later steps 1e-10
ROUND_OFF_DECIDED = {"von_mises_plasticity": 1e-5, "trans_iso_2d_veronda_westmann": 1e-5, "trans_iso_mr_estrada": 1e-5,
                     "mr_von_mises_fibers": 1e-5}
#: Decks whose logged stresses are re-evaluated after the step's commit (the time stepper commits history laws
#: before it writes the records; tests/test_solver_muscle_visco.py's STRESS_AFTER_COMMIT says more): a fibre-CDF
#: distribution shares one history over its directions, so the re-evaluated stress differs from FEBio's
#: (up to 1.5e-4 of the run's largest); counters and displacements are FEBio's, and are compared.
#: carreau_yasuda_viscous_solid: a rate law, whose recorded stress has ΔF = 0 for the same reason.
STRESS_AFTER_COMMIT = {"cfd_geodesic_cdf", "cfd_uc_trapezoidal_cdf", "carreau_yasuda_viscous_solid"}


def test_every_case_of_the_generator_is_carried():
    decks = deck_generator("laws").decks()
    assert sorted(decks) == CASES
    for case, text in decks.items():       # the carried deck is the generator's
        assert (LAWS / case / "deck.feb").read_text() == text


@pytest.mark.parametrize("case", CASES)
def test_law_deck_matches_febio(case, tmp_path):
    res, theirs, ours = solve_beside_febio(LAWS, case, tmp_path)
    assert theirs["normal"]
    assert res.ok, res.message
    c = theirs["counters"]
    assert (res.time_steps, res.iterations, res.rhs_evaluations, res.reformations) == (
        c["time_steps"], c["iterations"], c["rhs"], c["reforms"])
    for data in ("ux;uy;uz",) if case in STRESS_AFTER_COMMIT else ("ux;uy;uz", "sx;sy;sz;sxy;syz;sxz"):
        mine, ref, scale = paired_records(ours, theirs, data)      # scale: the largest value of the whole run
        assert [r["time"] for r in mine] == [r["time"] for r in ref]
        for a, b in zip(mine, ref, strict=True):
            assert np.abs(a["values"] - b["values"]).max() <= ROUND_OFF_DECIDED.get(case, 1e-8) * scale, (
                data, a["time"])


@pytest.mark.parametrize("drop", ["<R>8.314e-06</R>", "<T>298</T>"])
def test_osmotic_laws_need_febios_global_constants(tmp_path, drop):
    """FEBio's Init of perfect osmometer / Donnan equilibrium: a positive R and T in <Globals><Constants>; without
    one the deck is a one-line input error naming the material's line (as FEBio refuses it)."""
    from tonguepipe.solver.check import check_deck
    from tonguepipe.solver.fe_model import FebInputError

    text = (LAWS / "donnan_equilibrium" / "deck.feb").read_text()
    assert drop in text
    p = tmp_path / "d.feb"
    p.write_text(text.replace(drop, ""))
    with pytest.raises(FebInputError) as e:
        check_deck(p)
    name = drop[1]
    assert f"Donnan equilibrium needs a positive global constant {name} in the Globals section" in str(e.value)
    assert "\n" not in str(e.value)
