"""Single laws against FEBio 4.11 on small decks made by the project (tests/data/febio/laws: a 2×2×2 hex8 block,
``make_decks.py`` writes the decks and, with ``--febio``, FEBio's logs and counters beside them).

Equal counters (time steps, equilibrium iterations, right-hand-side evaluations, reformations) check the
tangent the Newton path sees; equal node displacements and element stresses check the stress.
"""

from __future__ import annotations

import gzip
import json
import shutil

import numpy as np
import pytest
from _paths import LAW_CASES, LAWS

import tonguepipe.solver.api as api
from tonguepipe.solver.logfile import read_log

KEYS = ("time_steps", "equilibrium_iterations", "rhs_evaluations", "stiffness_reformations")


def last_record(text: str, data: str) -> np.ndarray:
    rec = [r for r in read_log(text)["records"] if r["data"] == data][-1]
    return np.column_stack([rec["ids"], rec["values"]])


@pytest.mark.parametrize("case", LAW_CASES)
def test_law_deck_matches_febio(case, tmp_path):
    folder = LAWS / case
    ref = json.loads((folder / "summary.json").read_text())
    assert ref["normal_termination"], f"{case}: FEBio did not finish (regenerate with make_decks.py --febio)"
    deck = tmp_path / "deck.feb"
    shutil.copy(folder / "deck.feb", deck)
    res = api.solve(deck, log=tmp_path / "run.log")
    assert res.ok, res.message
    assert (res.time_steps, res.iterations, res.rhs_evaluations, res.reformations) == tuple(ref[k] for k in KEYS)
    ours, theirs = (tmp_path / "run.log").read_text(), gzip.open(folder / "febio.log.gz", "rt").read()
    for data in ("ux;uy;uz", "sx;sy;sz;sxy;syz;sxz"):
        a, b = last_record(ours, data), last_record(theirs, data)
        assert a.shape == b.shape and (a[:, 0] == b[:, 0]).all()
        scale = np.abs(b[:, 1:]).max()
        assert scale > 0
        assert np.abs(a[:, 1:] - b[:, 1:]).max() <= 1e-9 * scale, data
