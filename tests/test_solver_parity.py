"""Parity of the bundled solver with FEBio 4.11 on the reference decks.

The DEV tongue cases are carried in tests/data/febio/dev (stripped to the records compared here, see
tests/data/README.md); FEBio's TestSuite decks come from the shared folder and their tests skip without it.
For every case: the node displacements of every record whose time coincides with one of FEBio's match
within the reference README's tolerance max|u - u_FEBio| <= 1e-6·max|u_FEBio| + 1e-9 mm (element stress and J
likewise, for the elements the reference log holds), and the end-of-run
counters (steps, equilibrium iterations, RHS evaluations, reformations) equal FEBio's. c08c and c10 fail
as FEBio does (error termination, exit 1); c09 (spec 2.5) is bit-identical to c02. c07c runs UT4 domains
(ut4-solid, fibres as mat_axis) as FEBio 4.11 does, mat_axis ignored at the UT4 nodes included. mi53 uses
FEBio's "surface-to-surface vector" fibre generator (a Laplace solve between two surfaces, PartList,
@surface node sets, quad4 Surfaces); variants of it with an unknown generator or surface are clear input errors.

The fast set runs te01, c02 and mi53 (about 3 s); the full sweep is marked slow.
"""

from __future__ import annotations

import gzip
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from _paths import DEV, TESTSUITE, dev_deck, logged_febio_run, needs_testsuite

from tonguepipe.solver import cli
from tonguepipe.solver.api import solve
from tonguepipe.solver.logfile import read_log

DEV_OK = ["c01_passive_pull", "c02_sl", "c03_tv_vr", "c04_gg", "c05_all_half", "c06_hyoid_then_sl",
          "c07a_sl_full_newton", "c07b_sl_fixed_steps", "c07c_sl_ut4", "c08_sl_overdriven", "c08b_sl_ascl30",
          "c09_sl_spec25", "c11_passive_pull_plain_mr", "c12_sl_tight"]
DEV_FAIL = ["c08c_sl_ascl100", "c10_sl_c3zero"]
SUITE_OK = ["te01", "fi01", "fi02", "fi10"]
# mi53 variants that must stay clear input errors: (text replaced, replacement, message part)
UNSUPPORTED = {
    "unknown generator": ('type="surface-to-surface vector"', 'type="surface-to-volume vector"',
                          "unsupported ElementData"),
    "unknown surface": ("<surface2>top</surface2>", "<surface2>nosuch</surface2>", "unknown surface 'nosuch'"),
    "unknown part list": ("@part_list:MeshData1", "@part_list:Nope", "unknown part list 'Nope'"),
    "wrong map name": ("<map>test</map>", "<map>other</map>", "maps fibres from 'other'"),
}


@dataclass(frozen=True)
class Reference:
    """A reference case: the deck to solve, FEBio's log of it and FEBio's end-of-run counters."""

    deck: Path
    log_gz: Path
    counts: tuple[int, int, int, int]
    elements: bool          # the log holds element records (stress, J): the DEV logs do, the TestSuite's not


def dev_case(case: str) -> Reference:
    run = logged_febio_run(json.loads((DEV / case / "summary.json").read_text()))
    counts = (run["steps"], run["equilibrium_iterations"], run["rhs_evaluations"], run["stiffness_reformations"])
    return Reference(dev_deck(case), DEV / case / "febio.log.gz", counts, elements=True)


def suite_case(case: str) -> Reference:
    gold = json.loads((TESTSUITE / "summary.json").read_text())[case]["gold"]
    counts = (gold["time_steps"], gold["equilibrium_iterations"], gold["rhs_evaluations"],
              gold["stiffness_reformations"])
    return Reference(TESTSUITE / case / "deck.feb", TESTSUITE / case / "febio.log.gz", counts, elements=False)


def _disp_records(parsed: dict) -> dict:
    return {r["time"]: r for r in parsed["records"] if r["data"] == "ux;uy;uz"}


def coinciding_records(ref: dict, ours: dict, kind: str):
    """(time, reference record, our record) for each reference record of ``kind`` ('ux' node displacements,
    'sx' element stress and J) that one of ours matches in time (to 1e-9 relative)."""
    R = {r["time"]: r for r in ref["records"] if r["data"].startswith(kind)}
    O = {r["time"]: r for r in ours["records"] if r["data"].startswith(kind)}
    for t, r in R.items():
        match = [o for o in O if abs(o - t) <= 1e-9 * max(1.0, abs(t))]
        if match:
            yield t, r, O[match[0]]


def assert_displacements_match(ref: dict, ours: dict) -> int:
    """Compare every coinciding record; returns how many were compared."""
    umax = max(np.linalg.norm(r["values"], axis=1).max() for r in _disp_records(ref).values())
    tol = 1e-6 * umax + 1e-9
    n = 0
    for t, r, o in coinciding_records(ref, ours, "ux"):
        np.testing.assert_array_equal(o["ids"], r["ids"])
        diff = np.abs(o["values"] - r["values"]).max()
        assert diff <= tol, f"t={t}: max|du| = {diff:.3e} > {tol:.3e}"
        n += 1
    return n


def assert_element_records_match(ref: dict, ours: dict) -> int:
    """Cauchy stress and J of every coinciding element record: 1e-6 of the largest value + 1e-9, for the
    elements the reference record holds (a stripped reference log keeps a subset). Returns how many records
    were compared; at least one must be."""
    n = 0
    for t, r, o in coinciding_records(ref, ours, "sx"):
        assert len(r["ids"]) > 0, f"t={t}: the reference element record is empty"
        rows = np.searchsorted(o["ids"], r["ids"]).clip(max=len(o["ids"]) - 1)
        assert (o["ids"][rows] == r["ids"]).all(), f"t={t}: our element record lacks elements of the reference"
        scale = np.abs(r["values"]).max(axis=0)
        assert (np.abs(o["values"][rows] - r["values"]) <= 1e-6 * scale + 1e-9).all(), f"t={t}: element data differ"
        n += 1
    assert n >= 1, "no element record of ours coincides in time with one of the reference"
    return n


def run_and_compare(ref_case: Reference, tmp_path: Path) -> dict:
    log = tmp_path / "run.log"
    res = solve(ref_case.deck, log=log)
    ref = read_log(gzip.open(ref_case.log_gz, "rt").read())
    ours = read_log(log.read_text())
    counts = (res.time_steps, res.iterations, res.rhs_evaluations, res.reformations)
    assert counts == ref_case.counts
    assert ours["counters"] == ref["counters"]
    return {"res": res, "ref": ref, "ours": ours}


def _check_ok(ref_case: Reference, tmp_path: Path) -> None:
    out = run_and_compare(ref_case, tmp_path)
    assert out["res"].ok and out["ours"]["normal"]
    n = assert_displacements_match(out["ref"], out["ours"])
    if ref_case.elements:
        assert_element_records_match(out["ref"], out["ours"])
    assert n >= 2          # at least t = 0 and the final time
    # the same record times as FEBio (FEBio's own path)
    assert sorted(_disp_records(out["ours"])) == pytest.approx(sorted(_disp_records(out["ref"])),
                                                                rel=1e-9)


# ------------------------------------------------------------------------------------------------ fast

@needs_testsuite
def test_parity_te01(tmp_path):
    _check_ok(suite_case("te01"), tmp_path)


def test_parity_c02(tmp_path):
    _check_ok(dev_case("c02_sl"), tmp_path)


@needs_testsuite
def test_parity_mi53_surface_to_surface_fibres(tmp_path):
    _check_ok(suite_case("mi53"), tmp_path)


def test_element_comparison_needs_a_coinciding_record_with_the_same_elements():
    rec = {"time": 0.1, "data": "sx;sy;sz;sxy;syz;sxz;J", "ids": np.array([1, 2]), "values": np.ones((2, 7))}
    ref = {"records": [rec]}
    assert assert_element_records_match(ref, {"records": [rec]}) == 1
    with pytest.raises(AssertionError, match="no element record"):
        assert_element_records_match(ref, {"records": [{**rec, "time": 0.05}]})
    with pytest.raises(AssertionError, match="lacks elements"):
        assert_element_records_match(ref, {"records": [{**rec, "ids": np.array([1, 3])}]})
    with pytest.raises(AssertionError, match="element data differ"):
        assert_element_records_match(ref, {"records": [{**rec, "values": np.full((2, 7), 1.1)}]})


# ------------------------------------------------------------------------------------------------ slow

@pytest.mark.slow
@pytest.mark.parametrize("case", DEV_OK)
def test_parity_dev(case, tmp_path):
    _check_ok(dev_case(case), tmp_path)


@pytest.mark.slow
@needs_testsuite
@pytest.mark.parametrize("case", SUITE_OK)
def test_parity_testsuite(case, tmp_path):
    _check_ok(suite_case(case), tmp_path)


@pytest.mark.slow
@pytest.mark.parametrize("case, reason", [("c08c_sl_ascl100", "negative jacobian"),
                                          ("c10_sl_c3zero", "NAN detected")])
def test_dev_failures_end_like_febio(case, reason, tmp_path):
    log = tmp_path / "x.log"
    rc = cli.main(["-i", str(dev_deck(case)), "-o", str(log), "-silent"])
    assert rc == 1
    text = log.read_text()
    assert "E R R O R   T E R M I N A T I O N" in text and "Max. nr of retries reached." in text
    assert reason.lower() in text.lower()
    ours = read_log(text)
    ref = read_log(gzip.open(DEV / case / "febio.log.gz", "rt").read())
    assert ours["counters"] == ref["counters"]


@pytest.mark.slow
def test_c09_spec25_is_identical_to_c02(tmp_path):
    a = solve(dev_deck("c02_sl"), log=tmp_path / "a.log")
    b = solve(dev_deck("c09_sl_spec25"), log=tmp_path / "b.log")
    assert a.ok and b.ok
    ra = read_log((tmp_path / "a.log").read_text())["records"]
    rb = read_log((tmp_path / "b.log").read_text())["records"]
    assert len(ra) == len(rb)
    for x, y in zip(ra, rb, strict=False):
        assert x["time"] == y["time"]
        np.testing.assert_array_equal(x["values"], y["values"])


@needs_testsuite
@pytest.mark.parametrize("case", sorted(UNSUPPORTED))
def test_unsupported_decks_are_clear_input_errors(case, tmp_path):
    old, new, needle = UNSUPPORTED[case]
    text = (TESTSUITE / "mi53" / "deck.feb").read_text(encoding="iso-8859-1")
    assert text.count(old) == 1
    deck = tmp_path / "deck.feb"
    deck.write_text(text.replace(old, new), encoding="iso-8859-1")
    r = solve(deck, log=tmp_path / "u.log")
    assert not r.ok and r.status == "input error" and needle in r.message, r.message
    assert not (tmp_path / "u.log").exists()
