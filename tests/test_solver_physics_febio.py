"""The physics against FEBio 4.11 itself: reference decks solved end to end (with the solver's own reader and stepper).

The Newton path (iteration counts) depends on the stiffness FEBio assembles, so equal counts check the
tangents; equal displacements check the stresses. fi01 also checks that the reference gradients follow
FEBio's rounding (at F ≈ I the fibre branch λ̃ ≥ 1 is decided by 1 ulp; otherwise 37 iterations, not 38).
"""

from __future__ import annotations

import gzip
import json
from pathlib import Path

import numpy as np
import pytest
from _paths import REFERENCE_FEBIO, logged_febio_run

REF = REFERENCE_FEBIO
pytestmark = pytest.mark.skipif(not REF.is_dir(), reason="FEBio reference decks not available")



def last_node_record(text: str) -> np.ndarray:
    """Rows (id, ux, uy, uz) of the last 'ux;uy;uz' data record of a FEBio-format log."""
    rows = None
    for block in text.split("Data Record #")[1:]:
        lines = block.splitlines()
        if len(lines) < 5 or not lines[4].startswith("Data = ux;uy;uz"):
            continue
        cur = []
        for ln in lines[5:]:
            parts = ln.split()
            if len(parts) != 4:
                break
            try:
                cur.append([float(p) for p in parts])
            except ValueError:
                break
        rows = np.array(cur)
    return rows


def counts_of(case: str) -> tuple[int, int, int, int]:
    if case.startswith("testsuite/"):
        s = json.loads((REF / "testsuite" / "summary.json").read_text())[case.split("/")[1]]["febio_4_11_skyline"]
        keys = ("time_steps", "equilibrium_iterations", "rhs_evaluations", "stiffness_reformations")
    else:
        s = logged_febio_run(json.loads((REF / case / "summary.json").read_text()))
        keys = ("steps", "equilibrium_iterations", "rhs_evaluations", "stiffness_reformations")
    return tuple(int(s[k]) for k in keys)


def run_case(case: str, tmp_path: Path):
    from tonguepipe.solver.api import solve

    log = tmp_path / "run.log"
    res = solve(REF / case / "deck.feb", log=log)
    assert res.ok, res.message
    ours = last_node_record(log.read_text())
    theirs = last_node_record(gzip.open(REF / case / "febio.log.gz", "rt").read())
    got = (res.time_steps, res.iterations, res.rhs_evaluations, res.reformations)
    return got, ours, theirs


def check(case, tmp_path):
    got, ours, theirs = run_case(case, tmp_path)
    assert got == counts_of(case)
    assert ours.shape == theirs.shape
    umax = np.linalg.norm(theirs[:, 1:], axis=1).max()
    assert np.abs(ours[:, 1:] - theirs[:, 1:]).max() <= 1e-6 * umax + 1e-9


@pytest.mark.parametrize("case", ["testsuite/te01", "testsuite/fi01", "testsuite/fi02"])
def test_small_testsuite_decks_match_febio(case, tmp_path):
    check(case, tmp_path)


@pytest.mark.slow
@pytest.mark.parametrize("case", ["testsuite/fi10", "dev/c02_sl", "dev/c04_gg", "dev/c06_hyoid_then_sl"])
def test_larger_decks_match_febio(case, tmp_path):
    check(case, tmp_path)


@pytest.mark.slow
def test_ut4_dev_case_c07c_matches_febio(tmp_path, monkeypatch):
    """c07c (UT4 domains, fibres as mat_axis): FEBio 4.11 ignores mat_axis at the UT4 nodes, so the nodal
    fibre is the unrotated local fibre (1, 0, 0); the deck is fed with plain domains and the UT4 options set
    on the Mechanics domains (whatever the reader supports)."""
    import re

    import tonguepipe.solver.api as api

    text = (REF / "dev/c07c_sl_ut4/deck.feb").read_text()
    text = re.sub(r'<SolidDomain name="(\w+)" mat="(\w+)" type="ut4-solid">\s*<alpha>0.05</alpha>\s*'
                  r'<iso_stab>0</iso_stab>\s*</SolidDomain>', r'<SolidDomain name="\1" mat="\2"/>', text)
    deck = tmp_path / "c07c.feb"
    deck.write_text(text)
    build = api.build_domains

    def ut4_domains(model):
        doms = build(model)
        for d in doms:
            d.formulation, d.ut4_alpha, d.ut4_iso_stab = "ut4", 0.05, False
            d.ut4_node_fibre = None if d.fibres is None else np.array([1.0, 0.0, 0.0])
        return doms

    monkeypatch.setattr(api, "build_domains", ut4_domains)
    log = tmp_path / "run.log"
    res = api.solve(deck, log=log)
    assert res.ok, res.message
    assert (res.time_steps, res.iterations, res.rhs_evaluations, res.reformations) == counts_of("dev/c07c_sl_ut4")
    ours = last_node_record(log.read_text())
    theirs = last_node_record(gzip.open(REF / "dev/c07c_sl_ut4/febio.log.gz", "rt").read())
    umax = np.linalg.norm(theirs[:, 1:], axis=1).max()
    assert np.abs(ours[:, 1:] - theirs[:, 1:]).max() <= 1e-6 * umax + 1e-9
