"""`tonguepipe demo`: the whole chain (slow: phantom, mesh and 127 solver runs), its resume, and the numbers
README.md and docs/ quote from it (tests/_demo_numbers.py) against this fresh demo."""

from __future__ import annotations

import re

import pytest
from _demo_numbers import QUOTES, Demo

from tonguepipe.cli import main
from tonguepipe.demo import run_demo
from tonguepipe.store import open_results


@pytest.mark.slow
def test_demo_runs_the_chain_and_resumes(tmp_path, capsys):
    out = tmp_path / "demo"
    code = main(["demo", "--out", str(out), "-q"])
    text = capsys.readouterr().out
    assert "127 runs" in text and "tongue-tip displacement" in text and "report:" in text
    html = (out / "d1" / "analysis" / "report.html").read_text()
    assert "One muscle at a time" in html and "Neural networks" in html
    # self-contained: nothing fetched from elsewhere (a bare "http" can occur inside the base64 of a picture)
    assert re.search(r"""(?:src|href)\s*=\s*["']?\s*(?:https?:)?//""", html) is None
    assert len(list((out / "d1" / "runs").glob("*/run.xplt"))) >= 120          # FEBio Studio
    assert len(list((out / "d1" / "export" / "vtu").glob("*.vtu"))) == 7      # ParaView: the singles
    with open_results(out / "d1") as r:
        assert r.n_runs == 127 and r.completed == 127
        n_ok = int(r.ok.sum())
    assert n_ok >= 120
    assert code == (0 if n_ok == 127 else 3)  # 3: the demo finished but some runs failed
    again = run_demo(out)
    assert all(again.steps[s] == 0.0 for s in ("phantom", "mesh", "assign", "study"))
    assert again.ok >= n_ok and again.n_runs == 127
    assert len(again.tip) == 7  # one tip displacement per single-muscle run
    # every number the documents quote from the demo, against this one (tests/_demo_numbers.py)
    demo = Demo(out)
    assert [m for q in QUOTES for m in q.compare(demo)] == []
