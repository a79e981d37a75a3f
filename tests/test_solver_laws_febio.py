"""The laws of issue 30a against FEBio 4.11 itself: each law's block deck (tests/data/febio/laws/make_decks.py:
a clamped 2×2×2 hex8 block pulled and sheared in 10 steps) solved by the bundled solver with FEBio's four
counters (its Newton path checks the law's tangent) and FEBio's displacements and stresses at every step
(they check the stress). FEBio's logs are carried, gzip-compressed, beside the decks."""

from __future__ import annotations

import gzip
from pathlib import Path

import numpy as np
import pytest

import tonguepipe.solver.api as api
from tonguepipe.solver.logfile import read_log

LAWS = Path(__file__).parent / "data" / "febio" / "laws"
CASES = sorted(p.name for p in LAWS.iterdir() if (p / "febio.log.gz").is_file())
#: Decks whose logged stresses are re-evaluated after the step's commit (the time stepper commits history laws
#: before it writes the records; tests/test_solver_muscle_visco.py's STRESS_AFTER_COMMIT says more): a fibre-CDF
#: distribution shares one history over its directions, so the re-evaluated stress differs from FEBio's
#: (up to 1.5e-4 of the run's largest); counters and displacements are FEBio's, and are compared.
STRESS_AFTER_COMMIT = {"cfd_geodesic_cdf", "cfd_uc_trapezoidal_cdf"}


def test_every_case_of_the_generator_is_carried():
    import importlib.util

    spec = importlib.util.spec_from_file_location("make_decks", LAWS / "make_decks.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    assert sorted(mod.decks()) == CASES
    for case, text in mod.decks().items():       # the carried deck is the generator's
        assert (LAWS / case / "deck.feb").read_text() == text


@pytest.mark.parametrize("case", CASES)
def test_law_deck_matches_febio(case, tmp_path):
    theirs = read_log(gzip.open(LAWS / case / "febio.log.gz", "rt").read())
    assert theirs["normal"]
    log = tmp_path / "run.log"
    res = api.solve(LAWS / case / "deck.feb", log=log)
    assert res.ok, res.message
    c = theirs["counters"]
    assert (res.time_steps, res.iterations, res.rhs_evaluations, res.reformations) == (
        c["time_steps"], c["iterations"], c["rhs"], c["reforms"])
    ours = read_log(log.read_text())
    for data in ("ux;uy;uz",) if case in STRESS_AFTER_COMMIT else ("ux;uy;uz", "sx;sy;sz;sxy;syz;sxz"):
        mine = [r for r in ours["records"] if r["data"] == data]
        ref = [r for r in theirs["records"] if r["data"] == data]
        assert [r["time"] for r in mine] == [r["time"] for r in ref]
        scale = max(np.abs(r["values"]).max() for r in ref)      # the largest value of the whole run
        for a, b in zip(mine, ref, strict=True):
            assert np.abs(a["values"] - b["values"]).max() <= 1e-8 * scale, (data, a["time"])
