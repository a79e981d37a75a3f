"""The reproduction job (tonguepipe reproduce): its plan, its bad-input rule, and a small end-to-end run on
the block volume of block_model.py (two cheap parts, the bundled solver, the report)."""

from __future__ import annotations

import json

import pytest
from block_model import block_anatomy, box_mesh

from tonguepipe import cli
from tonguepipe.reproduce.parts import BY_NAME, PARTS, select


@pytest.fixture(scope="module")
def block(tmp_path_factory):
    from tonguepipe.anatomy.formats import write_anatomy
    from tonguepipe.mesh.io import write_ascii

    root = tmp_path_factory.mktemp("reproduce")
    write_anatomy(block_anatomy(), root / "anatomy")
    (root / "mesh").mkdir()
    write_ascii(box_mesh(n=(4, 8, 3)), root / "mesh" / "mesh")
    return root


def _args(root, *extra):
    return ["reproduce", "run", "--anatomy", str(root / "anatomy"), "--mesh", str(root / "mesh"),
            "--out", str(root / "out"), *extra]


def test_parts_cover_the_dissertation_studies_in_a_cheap_first_order():
    names = [p.name for p in PARTS]
    assert {"d1", "test", "d2", "d3", "single", "hydrostat", "abd-el-malek", "halle", "styloglossus", "d4", "d5",
            "inverse"} == set(names)
    assert names.index("d1") < names.index("single") < names.index("d4") < names.index("d2")
    assert BY_NAME["d3"].needs == ("d1", "d2") and BY_NAME["halle"].model == "halle"
    assert [p.name for p in select(large=False)] == [n for n in names if not BY_NAME[n].large]


def test_dry_run_plans_every_part_and_writes_nothing(block, capsys):
    assert cli.main(_args(block, "--dry-run")) == 0
    out = capsys.readouterr().out
    assert "d1" in out and " 127 " in out and "waiting for d1, d2" in out and "2186" in out
    assert not (block / "out").exists()


def test_a_design_the_model_cannot_express_stops_before_anything_runs(block, tmp_path, capsys):
    from tonguepipe.deck.model_dir import build_model_dir

    build_model_dir(block / "mesh", block / "anatomy", "symmetric", tmp_path / "plain")  # no --hyoid sets
    code = cli.main(_args(block, "--parts", "styloglossus", "--model", f"symmetric-hyoid={tmp_path / 'plain'}"))
    err = capsys.readouterr().err
    assert code != 0 and "nothing was run" in err and "assign it with --hyoid" in err and err.count("\n") == 1
    assert not (block / "out").exists()


def test_strategy_reaches_the_solver_and_job_json(block):
    out = block / "out-fast"
    args = ["reproduce", "run", "--anatomy", str(block / "anatomy"), "--mesh", str(block / "mesh"), "--out", str(out),
            "--parts", "hydrostat", "--strategy", "fast"]
    assert cli.main(args) == 0
    done = sorted((out / "studies" / "hydrostat").glob("runs/*/done.json"))
    assert len(done) == 4 and {json.loads(p.read_text())["path"] for p in done} == {"fast"}
    assert json.loads((out / "job.json").read_text())["strategy"] == "fast"


def test_strategy_other_than_exact_with_febio_is_a_usage_error(block, capsys):
    code = cli.main(_args(block, "--parts", "hydrostat", "--backend", "febio", "--strategy", "family"))
    err = capsys.readouterr().err
    assert code == 2 and "--strategy family needs the bundled solver" in err and err.count("\n") == 1
    assert not (block / "out").exists()  # checked before anything is written


@pytest.mark.parametrize("extra, message", [(["--parts", "d9"], "unknown part 'd9'"),
                                            (["--model", "nokey"], "--model 'nokey'"),
                                            (["--model", "other=x"], "unknown model key")])
def test_bad_options_are_one_line(block, capsys, extra, message):
    assert cli.main(_args(block, *extra)) != 0
    assert message in capsys.readouterr().err


def test_a_part_runs_and_reports_and_resumes(block, capsys):
    assert cli.main(_args(block, "--parts", "hydrostat")) == 0
    out = block / "out"
    job = json.loads((out / "job.json").read_text())
    assert job["parts"]["hydrostat"]["state"] == "done" and job["parts"]["hydrostat"]["ok"] == 4
    assert job["parts"]["d1"]["state"] == "not created" and job["parts"]["d1"]["pending"] == 127
    md = (out / "report.md").read_text()
    assert "## Hydrostat predictions" in md and "muscles that shrink the cross-section (TV + VR)" in md
    assert "## Chapter 6 against the dissertation's verdicts" in md and "calibration" in md
    verdicts = json.loads((out / "verdicts.json").read_text())
    bending = next(v for v in verdicts if v["id"] == "bending")
    assert bending["held"] is False and bending["agrees"] is None  # needs the single-muscle runs too
    assert "Not run yet (abd-el-malek: not created, 3 runs to go)" in md  # the parts not run say so
    html = (out / "report.html").read_text()
    assert html.startswith("<!doctype html>") and "src='http" not in html
    measures = json.loads((out / "analyses.json").read_text())["measures"]["hydrostat"]
    assert measures["labels"] == ["TV+VR", "SL+IL", "SL+TV", "IL+TV"] and all(measures["measures"])
    capsys.readouterr()
    assert cli.main(_args(block, "--parts", "hydrostat")) == 0  # resumes: nothing to run again
    assert "hydrostat: 0 ok, 0 failed, 4 already done" in capsys.readouterr().out


def test_posture_measures_on_a_known_deformation():
    import numpy as np

    from tonguepipe.reproduce.measures import Geometry, measure

    g = np.stack(np.meshgrid(np.linspace(0, 20, 9), np.linspace(0, 60, 13), np.linspace(0, 10, 3),
                             indexing="ij"), -1).reshape(-1, 3)
    geom = Geometry(g, np.arange(len(g)))
    u = np.zeros_like(g)
    u[:, 1] = 0.1 * g[:, 1]  # stretch 10 % antero-posteriorly
    m = measure(geom, u)
    assert m["length"] == pytest.approx(6.0) and m["tip_u"][1] == pytest.approx(6.0)
    assert m["height"] == pytest.approx(0.0) and m["width"] == pytest.approx(0.0)
    u = np.zeros_like(g)
    u[:, 2] = np.where(np.abs(g[:, 0] - 10) > 5, 1.0, 0.0)  # raise the sides: a groove
    assert measure(geom, u)["groove"] == pytest.approx(1.0)


def test_styloglossus_design_includes_the_shifted_rests():
    import csv
    import io

    from tonguepipe.reproduce.derived import styloglossus_csv

    text, notes = styloglossus_csv(["GG", "HG", "SG", "TV", "VR", "SL", "IL"], {})
    rows = list(csv.DictReader(io.StringIO(text)))
    assert len(rows) == 8 and notes["shifts_mm"] == (0.0, 5.0, 10.0)
    rests = [r for r in rows if float(r["SG"]) == 0]
    assert [r["shift_mm"] for r in rests] == ["5.0", "10.0"]
    assert all(float(r[m]) == 0 for r in rows for m in ("GG", "TV", "SL"))


def test_status_estimates_unstarted_parts_from_the_parts_that_ran():
    from tonguepipe.reproduce.job import format_state

    state = {"mesh": "m", "parts": {
        "d1": {"state": "running", "runs": 127, "ok": 27, "pending": 100, "median_solver_s": 36.0},
        "test": {"state": "not created", "runs": 100, "pending": 100},
    }}
    rows = {line.split()[0]: line.split() for line in format_state(state, per_run_s=1000.0, jobs=2).splitlines()[2:]}
    assert rows["d1"][-2:] == rows["test"][-2:] == ["30", "min"]  # 100 runs x 36 s / 2 workers, not the 1000 s given
    alone = format_state({"mesh": "m", "parts": {"test": state["parts"]["test"]}}, per_run_s=1000.0, jobs=2)
    assert alone.splitlines()[-1].split()[-2:] == ["13.9", "h"]  # nothing measured yet: the given per-run time
