"""A contact study at 3k nodes (issue 31's "Done when"; slow, in `make test-all`): the phantom with its palate,
a 3,000-node mesh, `assign --palate`, D1-style runs (each muscle alone at full activation, and three pairs)
on the bundled solver (FEBio's path; its logs carry the contact records FEBio's do), harvested with their
contact, then `analyse contact` and the report's palatograms, all through the CLI. The same decks on FEBio
4.11: tests/test_palate.py and benchmarks/bench_palate.py."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tonguepipe.cli import main
from tonguepipe.store import open_results

MUSCLES = ("GG", "HG", "SG", "TV", "VR", "SL", "IL")
PAIRS = (("TV", "VR"), ("TV", "IL"), ("SL", "IL"))


@pytest.mark.slow
def test_a_3k_contact_study_touches_the_palate_and_draws_palatograms(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(["anatomy", "phantom", "--out", "phantom"]) == 0
    assert main(["mesh", "build", "--anatomy", "phantom", "--nodes", "3000", "--out", "mesh"]) == 0
    assert main(["assign", "--mesh", "mesh", "--anatomy", "phantom", "--palate", "--out", "model"]) == 0
    rows = [[0.35 if m == one else 0.0 for m in MUSCLES] for one in MUSCLES]
    rows += [[0.35 if m in pair else 0.0 for m in MUSCLES] for pair in PAIRS]
    (tmp_path / "d.csv").write_text(",".join(MUSCLES) + "\n" + "".join(",".join(map(str, r)) + "\n" for r in rows))
    assert main(["study", "create", "./d1p", "--design", "csv", "--csv", "d.csv", "--model", "model",
                 "--strategy", "exact"]) == 0
    assert main(["study", "run", "./d1p", "--jobs", "2", "-q"]) == 0
    capsys.readouterr()
    with open_results(tmp_path / "d1p") as r:
        assert r.ok.all() and r.has_contact
        area = dict(zip((" ".join(m for m, a in zip(r.controls, row, strict=True) if a > 0) for row in r.activations),
                        r.contact_area, strict=True))
        assert area["TV"] > 0 and area["VR"] > 0 and area["TV VR"] > area["TV"]  # they raise the dorsum to it
        # the tip curls up short of it; hyoglossus pulls the tongue down and back (D1 on this model: GG, TV and VR
        # alone touch; SL, IL, SG and HG alone do not)
        assert area["SL"] == 0 and area["HG"] == 0 and area["GG"] > 0
        pc = r.contact_pressure()
        assert np.all((pc > 0).any(axis=1) == (r.contact_area > 0))
        assert np.all(r.contact_surface[(pc > 0).any(axis=0)])  # pressure only on the dorsum
    assert main(["analyse", "contact", "./d1p", "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["touching"] >= 4 and summary["figure"] == "palatograms.png"
    assert main(["analyse", "pca", "./d1p", "-k", "3"]) == 0
    assert main(["analyse", "report", "./d1p"]) == 0
    folder = tmp_path / "d1p" / "analysis"
    md = (folder / "report.md").read_text()
    assert "## Contact with the palate: palatograms" in md and "![palatograms](palatograms.png)" in md
    assert "data:image/png;base64," in (folder / "report.html").read_text()
