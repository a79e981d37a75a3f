"""A part that outlasts a session (issue 25: D2 and D5 take about seven hours each at 46k nodes): its finished
runs archived at run granularity (tonguepipe/reproduce/progress.py), a later run on a fresh folder solving
only the runs the archive does not hold. On the block volume of block_model.py with the hydrostat part (4
runs): interrupted after 2 runs, checkpointed, runs/ deleted, resumed; the result compared with the same part
solved in one go."""

from __future__ import annotations

import json
import re
import shutil

import numpy as np
import pytest
from block_model import block_anatomy, box_mesh

from tonguepipe import cli


@pytest.fixture(scope="module")
def root(tmp_path_factory):
    """A block anatomy, its mesh and a second mesh; the hydrostat part solved in one go (the reference),
    checkpointing after every run."""
    from tonguepipe.anatomy.formats import write_anatomy
    from tonguepipe.mesh.io import write_ascii

    root = tmp_path_factory.mktemp("progress")
    write_anatomy(block_anatomy(), root / "anatomy")
    for name, n in (("mesh", (4, 8, 3)), ("mesh2", (4, 8, 4))):
        (root / name).mkdir()
        write_ascii(box_mesh(n=n), root / name / "mesh")
    assert cli.main(_args(root, "whole", "whole-archive", "--checkpoint-runs", "1")) == 0
    return root


def _args(root, out, archive, *extra, mesh="mesh"):
    return ["reproduce", "run", "--anatomy", str(root / "anatomy"), "--mesh", str(root / mesh), "--out",
            str(root / out), "--parts", "hydrostat", "--archive", str(root / archive), "--strategy", "fast",
            "--no-verify", *extra]


def _interrupted(root, out, archive, n_solved=2, verify=0):
    """The hydrostat part's study made in ``out`` and only its first ``n_solved`` runs solved (a job killed
    there; ``verify`` of them re-solved along FEBio's path), then `reproduce checkpoint` as a user runs it
    before the session ends."""
    from tonguepipe.dispatch import RunSelection, RunSettings, run_study, solve_settings
    from tonguepipe.dispatch.verify import verify_study
    from tonguepipe.reproduce.archive import Archive
    from tonguepipe.reproduce.job import Context, create_part, ensure_models
    from tonguepipe.reproduce.parts import BY_NAME
    from tonguepipe.studies import load_study

    ctx = Context(root / out, root / "anatomy", root / "mesh", archive=Archive(root / archive))
    ensure_models(ctx, [BY_NAME["hydrostat"]], lambda _m: None)
    assert create_part(ctx, BY_NAME["hydrostat"])
    st = load_study(ctx.study_dir("hydrostat"))
    first = tuple(st.run_ids[:n_solved])
    summary = run_study(st, RunSettings(solve=solve_settings(strategy="fast"), runs=RunSelection(run_ids=first)))
    assert summary.ok == n_solved
    if verify:
        assert verify_study(st, verify)["passed"]
    (root / out / "job.json").write_text("{}")  # not needed by checkpoint: the places say where
    assert cli.main(["reproduce", "checkpoint", "--anatomy", str(root / "anatomy"), "--mesh", str(root / "mesh"),
                     "--out", str(root / out), "--archive", str(root / archive)]) == 0
    return first


def _solved_here(study):
    """The run folders of a study with a done.json: the runs solved in this folder."""
    return sorted(p.parent.name for p in (study / "runs").glob("*/done.json"))


def test_the_archived_postures_are_within_the_stated_error():
    from tonguepipe.reproduce.progress import Q, decode, encode, spatial_order

    rng = np.random.default_rng(0)
    P = rng.uniform(0, 60, size=(300, 3))
    smooth = np.stack([np.sin(P[:, 0] / 9), P[:, 1] ** 2 / 900, np.cos(P[:, 2] / 7)], axis=1)
    U = np.stack([smooth * a for a in (0.01, 1.0, 30.0, 0.0)] + [rng.normal(size=(300, 3))])  # and a rough one
    U = U[:, spatial_order(P)]
    c = encode(U)
    assert c["hi"].dtype == c["lo"].dtype == np.uint8
    err = np.abs(decode(**c) - U).reshape(len(U), -1).max(axis=1)
    top = np.abs(U).reshape(len(U), -1).max(axis=1)
    assert np.all(err <= top / (2 * Q) * (1 + 1e-9)) and np.all(err <= 1e-4 * top)
    assert err[3] == 0.0  # a run at rest stays at rest
    order = spatial_order(P)
    assert sorted(order) == list(range(300))
    assert np.linalg.norm(np.diff(P[order], axis=0), axis=1).mean() < 0.5 * np.linalg.norm(np.diff(P, axis=0), axis=1).mean()


def test_the_job_checkpoints_every_n_runs(root):
    from tonguepipe.reproduce.archive import Archive
    from tonguepipe.reproduce.progress import chunks

    files = chunks(Archive(root / "whole-archive"), "hydrostat")
    held = [len(np.load(f)["run_id"]) for f in files]
    assert sum(held) == 4 and len(files) >= 2  # every run once; more than one chunk with --checkpoint-runs 1


def test_a_resumed_part_solves_only_what_the_archive_lacks_and_equals_the_whole(root, capsys):
    from tonguepipe.analysis.postures import load_postures

    first = _interrupted(root, "cut", "archive", verify=1)
    shutil.rmtree(root / "cut")  # the session ends, runs/ is lost
    capsys.readouterr()
    assert cli.main(["reproduce", "status", "--anatomy", str(root / "anatomy"), "--mesh", str(root / "mesh"),
                     "--out", str(root / "cut"), "--archive", str(root / "archive")]) == 0
    row = next(line for line in capsys.readouterr().out.splitlines() if line.startswith("hydrostat"))
    assert re.search(r"\(2 archived\)\s+4\s+2\s+0\s+2\b", row), row  # runs 4, ok 2, failed 0, pending 2
    assert cli.main([a for a in _args(root, "cut", "archive") if a != "--no-verify"]) == 0
    out = capsys.readouterr().out
    assert "hydrostat: 2 runs archived in" in out and "2 to solve" in out
    study = root / "cut" / "studies" / "hydrostat"
    solved = _solved_here(study)
    assert len(solved) == 2 and not set(solved) & set(first)  # the archived runs are not solved again

    job = json.loads((root / "cut" / "job.json").read_text())
    assert job["parts"]["hydrostat"]["state"] == "done" and job["parts"]["hydrostat"]["ok"] == 4
    rec = json.loads((root / "archive" / "parts" / "hydrostat" / "part.json").read_text())
    assert rec["state"]["ok"] == 4  # the part counts as finished: archived whole
    ver = rec["verification"]  # each session verified a sample of its own runs; both are reported
    assert ver["sessions"] == 2 and ver["passed"] is True and ver["n_verified"] >= 2 and " | " in ver["text"]
    assert set(first) & set(ver["runs"]) and set(ver["runs"]) - set(first)
    runs = (root / "archive" / "parts" / "hydrostat" / "runs.csv").read_text().splitlines()[1:]
    assert [r.split(",")[2] for r in runs] == ["ok"] * 4 and all(r.split(",")[4] == "fast" for r in runs)

    whole = load_postures(str(root / "whole" / "studies" / "hydrostat"))
    resumed = load_postures(str(study))
    assert list(resumed.run_ids) == list(whole.run_ids) and resumed.n_ok == 4
    U = (whole.X - whole.rest).reshape(4, -1)
    err = np.abs(resumed.X - whole.X).reshape(4, -1).max(axis=1)
    assert np.all(err <= 1e-4 * np.abs(U).max(axis=1) + 1e-6)  # float32 store + int16 archive
    archived = np.isin(whole.run_ids, first)
    assert np.abs(U[archived]).max() > 0.1  # real postures, not rest

    an = json.loads((root / "cut" / "analyses.json").read_text())
    m = an["measures"]["hydrostat"]
    assert m["status"] == ["ok"] * 4 and all(r is not None for r in m["measures"])
    ref = json.loads((root / "whole" / "analyses.json").read_text())["measures"]["hydrostat"]
    for a, b in zip(m["measures"], ref["measures"], strict=True):
        assert a["tip_u"] == pytest.approx(b["tip_u"], abs=1e-5)


def test_a_failed_run_stays_failed_with_its_reason(root, capsys):
    from tonguepipe.analysis.postures import load_postures
    from tonguepipe.dispatch import RunSelection, RunSettings, run_study, solve_settings
    from tonguepipe.studies import load_study

    first = _interrupted(root, "fail", "fail-archive", n_solved=1)
    st = load_study(root / "fail" / "studies" / "hydrostat")
    late = st.run_ids[1]  # solved with no time to do it: it fails, with the reason
    summary = run_study(st, RunSettings(solve=solve_settings(strategy="fast", timeout=0.001),
                                        runs=RunSelection(run_ids=(late,))))
    assert summary.failed == 1
    reason = summary.failures[late]
    assert cli.main(["reproduce", "checkpoint", "--anatomy", str(root / "anatomy"), "--mesh", str(root / "mesh"),
                     "--out", str(root / "fail"), "--archive", str(root / "fail-archive")]) == 0
    shutil.rmtree(root / "fail")
    capsys.readouterr()
    assert cli.main(_args(root, "fail", "fail-archive")) == 0
    assert "2 runs archived in" in capsys.readouterr().out
    assert not set(_solved_here(root / "fail" / "studies" / "hydrostat")) & {first[0], late}
    runs = {r.split(",")[0]: r.split(",") for r in
            (root / "fail-archive" / "parts" / "hydrostat" / "runs.csv").read_text().splitlines()[1:]}
    assert runs[late][2] == "failed" and runs[late][3] and runs[late][3][:20] in reason
    data = load_postures(str(root / "fail" / "studies" / "hydrostat"))
    assert data.n_ok == 3 and data.excluded == {"failed": 1} and late not in data.run_ids
    job = json.loads((root / "fail" / "job.json").read_text())["parts"]["hydrostat"]
    assert (job["ok"], job["failed"], job["pending"]) == (3, 1, 0)


def test_a_chunk_from_another_mesh_is_refused(root, capsys):
    shutil.copytree(root / "whole-archive", root / "other-archive")
    shutil.rmtree(root / "other-archive" / "parts" / "hydrostat" / "tables", ignore_errors=True)
    for name in ("part.json", "runs.csv", "measures.json"):  # the part unfinished: only its chunks
        (root / "other-archive" / "parts" / "hydrostat" / name).unlink(missing_ok=True)
    capsys.readouterr()
    assert cli.main(_args(root, "other", "other-archive", mesh="mesh2")) != 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "from other inputs (mesh" in err[0] and "progress" in err[0]
    assert not (root / "other" / "studies" / "hydrostat" / "runs").exists() or not _solved_here(
        root / "other" / "studies" / "hydrostat")


def test_each_sessions_verification_counts_once():
    from tonguepipe.reproduce.progress import combined_verification

    def rec(runs, passed=True, worst=1e-6):
        return {"passed": passed, "text": f"{len(runs)} run(s)", "max_rel_du": worst, "tolerance": 1e-4,
                "n_verified": len(runs), "runs": runs}

    first, grown, second = rec(["a"]), rec(["a", "b"], worst=2e-6), rec(["c"], worst=5e-7)
    both = combined_verification([second, first, grown])  # the first session's verify.json grew from a to a, b
    assert both["sessions"] == 2 and both["n_verified"] == 3 and both["runs"] == ["a", "b", "c"]
    assert both["max_rel_du"] == 2e-6 and both["passed"] is True
    assert combined_verification([grown, rec(["c"], passed=False)])["passed"] is False
    assert combined_verification([first]) == first and combined_verification([]) is None
