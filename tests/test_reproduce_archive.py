"""The reproduction archive (issue 25 item 3) on a tiny reproduction: the block volume of block_model.py, the
hydrostat part (4 runs) solved once; the archive written as the part finishes, a run that lost runs/
continuing from it without solving again, the report rebuilt from the archive alone, mixing refused."""

from __future__ import annotations

import json
import shutil
import time

import numpy as np
import pytest
from block_model import block_anatomy, box_mesh

from tonguepipe import cli


@pytest.fixture(scope="module")
def done(tmp_path_factory):
    """A block anatomy and mesh, and one reproduction of the hydrostat part with --strategy fast into an archive."""
    from tonguepipe.anatomy.formats import write_anatomy
    from tonguepipe.mesh.io import write_ascii

    root = tmp_path_factory.mktemp("archive")
    write_anatomy(block_anatomy(), root / "anatomy")
    (root / "mesh").mkdir()
    write_ascii(box_mesh(n=(4, 8, 3)), root / "mesh" / "mesh")
    assert cli.main(_args(root, "--strategy", "fast")) == 0
    return root


def _args(root, *extra, out="out", archive="reproduction"):
    return ["reproduce", "run", "--anatomy", str(root / "anatomy"), "--mesh", str(root / "mesh"), "--out",
            str(root / out), "--parts", "hydrostat", "--archive", str(root / archive), *extra]


def test_a_finished_part_is_archived_with_its_provenance(done):
    a = done / "reproduction"
    rec = json.loads((a / "parts" / "hydrostat" / "part.json").read_text())
    assert set(rec["key"]) == {"anatomy", "mesh", "model", "design"} and all(rec["key"].values())
    assert rec["state"]["ok"] == 4 and rec["strategy"] == "fast" and rec["solve_paths"] == {"fast": 4}
    assert rec["verification"]["passed"] is True and rec["verification"]["n_verified"] == 2
    runs = (a / "parts" / "hydrostat" / "runs.csv").read_text().splitlines()
    assert runs[0].startswith("run_id,label,status,message,solve_path,wall_s,") and len(runs) == 5
    prov = json.loads((a / "provenance.json").read_text())
    assert prov["machine"]["cores"] >= 1 and prov["machine"]["memory_bytes"] > 0 and prov["git_commit"]
    assert prov["parts"]["hydrostat"]["wall_s"] > 0 and prov["command"]  # sys.argv: here pytest's
    for name in ("report.md", "report.html", "verdicts.json", "analyses.json", "job.json"):
        assert (a / name).is_file(), name
    assert (a / "models" / "symmetric" / "model.json").is_file()
    size = sum(p.stat().st_size for p in a.rglob("*") if p.is_file())
    assert size < 30e6
    md = (a / "report.md").read_text()
    assert "## Provenance" in md and "## Chapter 6 against the dissertation's verdicts" in md


def test_a_run_that_lost_runs_continues_from_the_archive_without_solving(done, capsys):
    shutil.copytree(done / "reproduction", done / "again")
    capsys.readouterr()
    assert cli.main(_args(done, out="lost", archive="again")) == 0
    out = capsys.readouterr().out
    assert "hydrostat: archived in" in out and "not solved again" in out
    assert not (done / "lost" / "studies" / "hydrostat").exists()  # nothing solved, no study made
    an = json.loads((done / "lost" / "analyses.json").read_text())
    assert an["measures"]["hydrostat"]["labels"] == ["TV+VR", "SL+IL", "SL+TV", "IL+TV"]  # kept from the archive
    assert "TV + VR" in (done / "lost" / "report.md").read_text()
    job = json.loads((done / "lost" / "job.json").read_text())
    assert job["parts"]["hydrostat"]["state"] == "done (archived)"
    (done / "lost" / "report.md").unlink()  # `reproduce report` keeps the archived numbers too
    assert cli.main(["reproduce", "report", "--anatomy", str(done / "anatomy"), "--mesh", str(done / "mesh"),
                     "--out", str(done / "lost"), "--archive", str(done / "again")]) == 0
    assert "TV + VR" in (done / "lost" / "report.md").read_text()


def test_the_report_is_rebuilt_from_the_archive_alone(done, tmp_path):
    a = tmp_path / "copy"  # a copy far from runs/, the anatomy and the mesh
    shutil.copytree(done / "reproduction", a)
    (a / "report.html").unlink()
    t0 = time.perf_counter()
    assert cli.main(["reproduce", "report", "--from", str(a)]) == 0
    assert time.perf_counter() - t0 < 60
    html = (a / "report.html").read_text()
    assert html.startswith("<!doctype html>") and "Hydrostat predictions" in html and "Provenance" in html
    assert json.loads((a / "verdicts.json").read_text())[0]["id"] == "GG alone"


def test_status_estimates_from_the_current_strategys_measured_times(done):
    from tonguepipe.dispatch import RunSettings, solve_settings
    from tonguepipe.reproduce.job import reproduce
    from tonguepipe.reproduce.settings import ReproducePlaces, ReproduceSteps

    places = ReproducePlaces(done / "anatomy", done / "elsewhere", mesh=done / "mesh", archive=done / "reproduction")
    kw = {"steps": ReproduceSteps(dry_run=True)}
    fast = reproduce(places, run=RunSettings(solve=solve_settings(strategy="fast")), **kw)
    rec = json.loads((done / "reproduction" / "parts" / "hydrostat" / "part.json").read_text())
    assert fast["parts"]["hydrostat"]["median_solver_s"] == pytest.approx(rec["median_solver_s"]["fast"])
    exact = reproduce(places, run=RunSettings(solve=solve_settings(strategy="exact")), **kw)
    assert exact["parts"]["hydrostat"]["median_solver_s"] is None  # no run of FEBio's path measured


@pytest.mark.parametrize("edit, message", [
    (lambda r: r["key"].update(model="0" * 64), "archived from other inputs (model"),
    (lambda r: r["key"].update(design="f" * 16), "archived from other inputs (design"),
    (lambda r: r.update(verification={"passed": False, "text": "max |Δu| 3e-4"}), "beyond the verification tolerance"),
])
def test_mixing_is_refused_with_one_line(done, capsys, edit, message):
    a = done / ("mix-" + "".join(ch for ch in message[-9:] if ch.isalnum()))
    shutil.copytree(done / "reproduction", a)
    p = a / "parts" / "hydrostat" / "part.json"
    rec = json.loads(p.read_text())
    edit(rec)
    p.write_text(json.dumps(rec))
    capsys.readouterr()
    assert cli.main(_args(done, out=f"o-{a.name}", archive=a.name)) == 1
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1
    assert not (done / f"o-{a.name}" / "studies").exists()


def test_rerunning_with_the_runs_still_there_keeps_the_archived_record(done):
    a = done / "kept"
    shutil.copytree(done / "reproduction", a)
    before = json.loads((a / "parts" / "hydrostat" / "part.json").read_text())
    assert cli.main(_args(done, archive="kept")) == 0  # the same out/: every run already done
    after = json.loads((a / "parts" / "hydrostat" / "part.json").read_text())
    assert after["wall_s"] == before["wall_s"] and after["archived"] == before["archived"]


def test_a_change_of_code_that_keeps_the_answers_keeps_the_archive(done, capsys):
    a = done / "newcode"
    shutil.copytree(done / "reproduction", a)
    prov = json.loads((a / "provenance.json").read_text())
    prov.update(git_commit="0123abc (another commit)", tonguepipe="9.9")
    (a / "provenance.json").write_text(json.dumps(prov))
    capsys.readouterr()
    assert cli.main(_args(done, out="o-newcode", archive="newcode")) == 0
    assert "not solved again" in capsys.readouterr().out


def test_d3_and_the_inverse_loop_are_made_from_an_archived_d2(tmp_path):
    """D3's design and the inverse loop's targets from the archive (D2's P1 scores, activations, target
    measures; D1's basis) equal those made from the stores."""
    from _fixtures import box_mesh as synth_mesh
    from _fixtures import factorial, make_study, mode_fields

    from tonguepipe.analysis.postures import basis_of, load_postures
    from tonguepipe.reproduce import derived
    from tonguepipe.reproduce.archive import Archive, _write_rows, _write_scores
    from tonguepipe.studies.designs import SYMMETRIC

    sym = list(SYMMETRIC)
    anti = [f"{m}_{s}" for m in sym for s in ("L", "R")]
    points, tets = synth_mesh()
    modes = mode_fields(points, 14, seed=3)
    d2 = make_study(tmp_path / "d2", factorial([0, 0.175, 0.35], 7), points, tets, modes, controls=sym, quad=4.0)
    d1 = make_study(tmp_path / "d1", factorial([0, 0.35], 7), points, tets, modes, controls=sym, quad=4.0)
    # the archive's files for D1 and D2, as Archive._archive_scores writes them
    arch = Archive(tmp_path / "arch")
    data = load_postures(d2)
    ref = load_postures(d1, subset=data.subset, mesh_hash=data.mesh_hash)
    basis = basis_of(ref, 7)
    _write_scores(arch.part_dir("d2") / "scores_P1.csv", data.run_ids, basis.scores(data.X, 7))
    meas = derived.target_measures(data.X, data.rest)
    _write_rows(arch.part_dir("d2") / "target_measures.csv", ["run_id", *meas],
                [[r, *(repr(float(meas[n][i])) for n in meas)] for i, r in enumerate(data.run_ids)])
    _write_rows(arch.part_dir("d2") / "runs.csv", ["run_id", "label", "status", "message", "solve_path", "wall_s", *sym],
                [[r, "", "ok", "", "fast", "1", *(repr(float(v)) for v in a)] for r, a in zip(data.run_ids, data.activations,
                                                                                           strict=True)])
    (arch.part_dir("d2") / "part.json").write_text(json.dumps({"part": "d2"}))
    arch.part_dir("d1").mkdir(parents=True)
    np.savez(arch.part_dir("d1") / "basis_P1.npz", mean=basis.mean, components=basis.components[:7], rest=data.rest)
    text, _ = derived.d3_csv(anti, {"d1": d1, "d2": d2})
    text_a, notes = derived.d3_csv_from_archive(anti, arch)
    assert text_a == text and notes["basis"] == "d1 (archived)"
    # the inverse loop: the same targets and network activations from the archive as from the stores (its
    # networks train on D2 five times over, so here on a 3⁴ x {0} sub-design of D2 to keep the test short)
    small = np.isin(np.arange(len(data.run_ids)), np.flatnonzero((data.activations[:, 4:] == 0).all(axis=1)))
    d2s = make_study(tmp_path / "d2s", data.activations[small], points, tets, modes, controls=sym, quad=4.0)
    _write_scores(arch.part_dir("d2") / "scores_P1.csv", [f"r{i:04d}" for i in range(small.sum())],
                  basis.scores(data.X[small], 7))
    ms = {n: v[small] for n, v in meas.items()}
    _write_rows(arch.part_dir("d2") / "target_measures.csv", ["run_id", *ms],
                [[f"r{i:04d}", *(repr(float(ms[n][i])) for n in ms)] for i in range(small.sum())])
    _write_rows(arch.part_dir("d2") / "runs.csv", ["run_id", "label", "status", "message", "solve_path", "wall_s", *sym],
                [[f"r{i:04d}", "", "ok", "", "fast", "1", *(repr(float(v)) for v in a)]
                 for i, a in enumerate(data.activations[small])])
    live = derived.inverse_targets(d2s, d1)
    again = derived.inverse_targets_from_archive(arch)
    for k, t in live["targets"].items():
        np.testing.assert_allclose(again["targets"][k]["activations"], t["activations"], atol=1e-9)
        assert again["targets"][k]["nearest_run"] == t["nearest_run"]


def test_a_parts_measures_are_archived_with_it_and_need_no_analyses_file(done, capsys):
    """The measures the verdicts judge travel with the part: a job that lost runs/ and whose archive has no
    analyses.json (a job stopped before its analyses) still judges the part."""
    a = done / "reproduction"
    kept = json.loads((a / "parts" / "hydrostat" / "measures.json").read_text())
    an = json.loads((a / "analyses.json").read_text())
    assert kept == json.loads(json.dumps(an["measures"]["hydrostat"]))
    assert kept["labels"] == ["TV+VR", "SL+IL", "SL+TV", "IL+TV"] and all(kept["measures"])
    shutil.copytree(a, done / "bare")
    (done / "bare" / "analyses.json").unlink()
    capsys.readouterr()
    assert cli.main(_args(done, out="bare-out", archive="bare")) == 0
    assert "not solved again" in capsys.readouterr().out
    again = json.loads((done / "bare-out" / "analyses.json").read_text())["measures"]["hydrostat"]
    assert again == kept
    verdicts = json.loads((done / "bare-out" / "verdicts.json").read_text())
    assert any(v["status"] == "checked" for v in verdicts)
