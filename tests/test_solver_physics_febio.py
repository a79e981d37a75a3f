"""The physics against FEBio 4.11 itself: reference decks solved end to end (with the solver's own reader and stepper).

The Newton path (iteration counts) depends on the stiffness FEBio assembles, so equal counts check the
tangents; equal displacements check the stresses. fi01 also checks that the reference gradients follow
FEBio's rounding (at F ≈ I the fibre branch λ̃ ≥ 1 is decided by 1 ulp; otherwise 37 iterations, not 38).
"""

from __future__ import annotations

import gzip
import json
import re
from pathlib import Path

import numpy as np
import pytest
from _paths import DEV, TESTSUITE, dev_deck, logged_febio_run, needs_testsuite

import tonguepipe.solver.api as api
from tonguepipe.solver.logfile import read_log


def last_node_record(text: str) -> np.ndarray:
    """Rows (id, ux, uy, uz) of the last 'ux;uy;uz' data record of a FEBio-format log."""
    rec = [r for r in read_log(text)["records"] if r["data"] == "ux;uy;uz"][-1]
    return np.column_stack([rec["ids"], rec["values"]])


def reference(case: str) -> tuple[Path, Path, tuple[int, int, int, int]]:
    """(deck, FEBio's log, FEBio's counters) of ``testsuite/<name>`` (shared folder) or ``dev/<name>`` (carried)."""
    kind, name = case.split("/")
    if kind == "testsuite":
        s = json.loads((TESTSUITE / "summary.json").read_text())[name]["febio_4_11_skyline"]
        keys = ("time_steps", "equilibrium_iterations", "rhs_evaluations", "stiffness_reformations")
        deck, log = TESTSUITE / name / "deck.feb", TESTSUITE / name / "febio.log.gz"
    else:
        s = logged_febio_run(json.loads((DEV / name / "summary.json").read_text()))
        keys = ("steps", "equilibrium_iterations", "rhs_evaluations", "stiffness_reformations")
        deck, log = dev_deck(name), DEV / name / "febio.log.gz"
    return deck, log, tuple(int(s[k]) for k in keys)


def check(case, tmp_path):
    deck, ref_log, counts = reference(case)
    log = tmp_path / "run.log"
    res = api.solve(deck, log=log)
    assert res.ok, res.message
    assert (res.time_steps, res.iterations, res.rhs_evaluations, res.reformations) == counts
    ours = last_node_record(log.read_text())
    theirs = last_node_record(gzip.open(ref_log, "rt").read())
    assert ours.shape == theirs.shape
    umax = np.linalg.norm(theirs[:, 1:], axis=1).max()
    assert np.abs(ours[:, 1:] - theirs[:, 1:]).max() <= 1e-6 * umax + 1e-9


@needs_testsuite
@pytest.mark.parametrize("case", ["testsuite/te01", "testsuite/fi01", "testsuite/fi02"])
def test_small_testsuite_decks_match_febio(case, tmp_path):
    check(case, tmp_path)


@pytest.mark.slow
@needs_testsuite
def test_larger_testsuite_deck_fi10_matches_febio(tmp_path):
    check("testsuite/fi10", tmp_path)


@pytest.mark.slow
@pytest.mark.parametrize("case", ["dev/c02_sl", "dev/c04_gg", "dev/c06_hyoid_then_sl"])
def test_larger_decks_match_febio(case, tmp_path):
    check(case, tmp_path)


@pytest.mark.slow
def test_ut4_dev_case_c07c_matches_febio(tmp_path, monkeypatch):
    """c07c (UT4 domains, fibres as mat_axis): FEBio 4.11 ignores mat_axis at the UT4 nodes, so the nodal
    fibre is the unrotated local fibre (1, 0, 0); the deck is fed with plain domains and the UT4 options set
    on the Mechanics domains (whatever the reader supports)."""
    text = dev_deck("c07c_sl_ut4").read_text()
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
    _, ref_log, counts = reference("dev/c07c_sl_ut4")
    assert (res.time_steps, res.iterations, res.rhs_evaluations, res.reformations) == counts
    ours = last_node_record(log.read_text())
    theirs = last_node_record(gzip.open(ref_log, "rt").read())
    umax = np.linalg.norm(theirs[:, 1:], axis=1).max()
    assert np.abs(ours[:, 1:] - theirs[:, 1:]).max() <= 1e-6 * umax + 1e-9
