"""benchmarks/testsuite.py, FEBio's TestSuite runner for tonguepipe-solve: it runs a deck in a fresh process as
FEBio's runner does, compares status and the four counters with the gold standard, and reads both folder
layouts of the shared references (testsuite-verify's decks/ + gold.json, testsuite's <deck>/deck.feb +
summary.json)."""

from __future__ import annotations

import importlib.util
import json

import pytest
from _paths import REPO, SHARED, TESTSUITE, needs_testsuite

_spec = importlib.util.spec_from_file_location("testsuite_runner", REPO / "benchmarks" / "testsuite.py")
runner = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(runner)


@needs_testsuite
def test_runner_passes_te01_and_writes_its_table(tmp_path):
    out = tmp_path / "table.txt"
    assert runner.main([str(TESTSUITE), "--only", "te01", "--timeout", "300", "--out", str(out),
                        "--work", str(tmp_path / "work")]) == 0
    text = out.read_text()
    assert "# passed 1 of 1" in text
    assert any(line.startswith("te01   yes  Normal") and "4/29/37/4" in line for line in text.splitlines())


def test_runner_reports_counter_mismatch_and_input_errors(tmp_path):
    """A deck whose gold counters differ fails as 'counters differ'; an unsupported material is the solver's
    one-line input error naming line and tag."""
    src = (SHARED / "reference" / "febio" / "testsuite" / "te01" / "deck.feb")
    if not src.is_file():
        pytest.skip(f"FEBio TestSuite decks not found at {src.parent}")
    folder = tmp_path / "suite"
    (folder / "decks").mkdir(parents=True)
    text = src.read_text()
    (folder / "decks" / "good.feb").write_text(text)
    (folder / "decks" / "bad.feb").write_text(text.replace('type="Mooney-Rivlin"', 'type="no such law"', 1))
    gold = {"good": {"status": "Normal", "time_steps": 4, "equilibrium_iterations": 28, "rhs_evaluations": 37,
                     "stiffness_reformations": 4},
            "bad": {"status": "Normal", "time_steps": 4, "equilibrium_iterations": 29, "rhs_evaluations": 37,
                    "stiffness_reformations": 4}}
    (folder / "gold.json").write_text(json.dumps(gold))
    out = tmp_path / "table.txt"
    runner.main([str(folder), "--out", str(out), "--work", str(tmp_path / "work"), "--timeout", "300"])
    rows = {line.split()[0]: line for line in out.read_text().splitlines() if not line.startswith("#")}
    assert "# passed 0 of 2" in out.read_text()
    assert "counters differ" in rows["good"]
    assert "input error" in rows["bad"] and "no such law" in rows["bad"] and "line " in rows["bad"]


VERIFY = SHARED / "reference" / "febio" / "testsuite-verify"
# one deck per feature family the solver gained for FEBio's verification suite (each a few seconds)
FAMILIES = {"ma01": "Ogden", "ma05": "viscoelastic", "ma06": "pressure load", "te02": "traction load, UT4",
            "ma51": "Broyden, solid mixture", "dm01": "elastic damage", "ma64": "fibre law in a solid mixture",
            "ma66": "viscoelastic damage", "ma67": "reactive viscoelastic", "mi45": "kinematic growth",
            "di01": "discrete springs", "ps01": "prestrain", "pl01": "reactive plasticity",
            "pd01": "reactive plastic damage"}


@pytest.mark.slow
@pytest.mark.skipif(not VERIFY.is_dir(), reason=f"FEBio TestSuite verification decks not found at {VERIFY}")
def test_feature_families_pass_febios_gold(tmp_path):
    out = tmp_path / "table.txt"
    runner.main([str(VERIFY), "--only", ",".join(FAMILIES), "--timeout", "600", "--out", str(out),
                 "--work", str(tmp_path / "work")])
    text = out.read_text()
    failed = [line for line in text.splitlines() if line[:6].strip() in FAMILIES and " yes " not in line[:12]]
    assert not failed, "\n".join(failed)
    assert f"# passed {len(FAMILIES)} of {len(FAMILIES)}" in text
