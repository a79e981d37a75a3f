"""The registry entries of issue 30d (load controllers, functions, valuators, loads, ...) against FEBio 4.11
itself: each entry's block deck (tests/data/febio/features/make_decks.py: a clamped 2×2×2 hex8 block loaded
through the entry in 10 steps) solved by the bundled solver with FEBio's four counters (its Newton path
checks the entry's stiffness) and FEBio's displacements and stresses at every step. FEBio's logs are
carried, gzip-compressed, beside the decks."""

from __future__ import annotations

import numpy as np
import pytest
from _fixtures import FEBIO_DECKS, deck_generator, paired_records, solve_beside_febio

DECKS = FEBIO_DECKS / "features"
CASES = sorted(p.name for p in DECKS.iterdir() if (p / "febio.log.gz").is_file())
#: case -> the tolerance (of the run's largest value) where FEBio's own answer is round-off's: FEBio's normal
#: traction and its pressure of the same load (FEMixtureNormalTraction, FEPressureLoad) give the same counters and
#: displacements 1.1e-8 of the largest apart (their load vectors differ in the last bits, the tolerance of the
#: iteration lets that through); ours, a pressure, is 2.5e-8 from FEBio's normal traction
ROUND_OFF_DECIDED = {"normal_traction": 5e-8}


def test_every_case_of_the_generator_is_carried():
    decks = deck_generator("features").decks()
    assert sorted(decks) == CASES
    for case, text in decks.items():       # the carried deck is the generator's
        assert (DECKS / case / "deck.feb").read_text() == text


@pytest.mark.parametrize("case", CASES)
def test_feature_deck_matches_febio(case, tmp_path):
    res, theirs, ours = solve_beside_febio(DECKS, case, tmp_path)
    assert theirs["normal"]
    assert res.ok, res.message
    c = theirs["counters"]
    assert (res.time_steps, res.iterations, res.rhs_evaluations, res.reformations) == (
        c["time_steps"], c["iterations"], c["rhs"], c["reforms"])
    for data in ("ux;uy;uz", "sx;sy;sz;sxy;syz;sxz"):
        mine, ref, scale = paired_records(ours, theirs, data)      # scale: the largest value of the whole run
        assert [r["time"] for r in mine] == [r["time"] for r in ref]
        for a, b in zip(mine, ref, strict=True):
            assert np.abs(a["values"] - b["values"]).max() <= ROUND_OFF_DECIDED.get(case, 1e-8) * scale, (
                data, a["time"])


@pytest.mark.parametrize("case", CASES)
def test_check_lists_every_entry_of_the_deck_as_supported(case):
    """``tonguepipe-solve --check`` on each deck: every feature it names is exact (the vector math force as a
    vec3 valuator), and the verdict is 0."""
    import io

    from tonguepipe.solver.features import deck_features, verdict

    out = io.StringIO()
    assert verdict(DECKS / case / "deck.feb", out=out) == 0, out.getvalue()
    uses = deck_features(DECKS / case / "deck.feb")
    assert all(u.state == "exact" or (u.kind, u.name) in CLOSE_HERE for u in uses), \
        [(u.kind, u.name, u.state) for u in uses if u.state != "exact"]


#: rows used by these decks that stay close for other uses (their why says which)
CLOSE_HERE = {("scalar valuator", "math"), ("body load", "body force"), ("body load", "radial force"),
              ("surface load", "normal_traction")}
