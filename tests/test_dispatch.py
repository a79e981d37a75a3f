"""Dispatch: local (joblib), dask (LocalCluster on 127.0.0.1), slurm (array tasks run by hand), retries,
failure reasons, resume after kill -9, and the febio backend against a test double replaying FEBio logs."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from _fixtures import dev_model, fake_febio, levels_csv

from tonguepipe.cli import main
from tonguepipe.dispatch import RunSelection, RunSettings, TargetSettings, run_study, solve_settings
from tonguepipe.errors import DispatchError
from tonguepipe.store import open_results
from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study, load_study, read_done

ROWS = [{"SL": 0.35}, {"GG": 0.35}, {"TV": 0.35, "VR": 0.35}, {"SL": 0.175}]


@pytest.fixture
def study4(tmp_path, monkeypatch):
    """A 4-run study on the DEV model: ok, ok only after the fixed-stepping retry, crash, ok."""
    exe = fake_febio(tmp_path / "bin")
    monkeypatch.setenv("TONGUEPIPE_FEBIO", str(exe))
    model = dev_model(tmp_path / "model")
    create_study("s", CreateSettings(DesignChoice("csv", csv_path=levels_csv(tmp_path / "d.csv", ROWS)),
                                     ModelSource(model_dir=model)), root=tmp_path / "runs")
    return load_study(tmp_path / "runs" / "s")


def _by_levels(st, rows=ROWS):
    return [read_done(st.run_dir(rid)) for rid in st.run_ids]


def test_local_runs_retry_with_fixed_stepping_and_keep_every_failure_reason(study4):
    summary = run_study(study4, RunSettings(solve=solve_settings(backend="febio"), target=TargetSettings("local"), jobs=2))
    assert (summary.ok, summary.failed) == (3, 1)
    ok, retried, crashed, ok2 = _by_levels(study4)
    assert ok["status"] == "ok" and len(ok["attempts"]) == 1 and ok["counters"] == [11, 82, 98, 13]
    assert retried["status"] == "ok" and [a["stepping"] for a in retried["attempts"]] == ["auto", "fixed"]
    assert retried["attempts"][0]["reason"] == "negative Jacobian"
    assert crashed["status"] == "failed" and "crash (killed by signal 11)" in crashed["reason"]
    assert len(crashed["attempts"]) == 2 and crashed["reason"].startswith("auto:")


def test_rerun_does_only_missing_or_failed_runs_and_force_reruns_all(study4, tmp_path, monkeypatch):
    rec = tmp_path / "calls.txt"
    monkeypatch.setenv("FAKE_FEBIO_RECORD", str(rec))
    run_study(study4, RunSettings(solve=solve_settings(backend="febio"), target=TargetSettings("local"), jobs=1))
    first = rec.read_text().splitlines()
    assert len(first) == 1 + 2 + 2 + 1  # the retried and the crashed run ran twice
    rec.unlink()
    s2 = run_study(study4, RunSettings(solve=solve_settings(backend="febio"), target=TargetSettings("local"), jobs=1))
    assert s2.selected == 1 and s2.skipped == 3  # only the failed one
    assert len(rec.read_text().splitlines()) == 2
    rec.unlink()
    s3 = run_study(study4, RunSettings(solve=solve_settings(backend="febio"), target=TargetSettings("local"), runs=RunSelection(force=True), jobs=2))
    assert s3.selected == 4
    hist = (study4.run_dir(study4.run_ids[0]) / "history.jsonl").read_text().splitlines()
    assert len(hist) == 2  # the forced rerun is recorded, the earlier verdict kept


def test_timeout_is_a_recorded_failure(study4, monkeypatch):
    monkeypatch.setenv("FAKE_FEBIO_SLEEP", "20")
    st = study4
    s = run_study(st, RunSettings(solve=solve_settings(backend="febio", timeout=0.5), target=TargetSettings("local"), runs=RunSelection(slice_=(0, 4)), jobs=1))
    assert s.failed == 1
    done = read_done(st.run_dir(st.run_ids[0]))
    assert done["reason"] == "auto: timeout; fixed: timeout"


def test_missing_febio_binary_is_one_clear_error(study4, monkeypatch, capsys):
    monkeypatch.delenv("TONGUEPIPE_FEBIO")
    monkeypatch.setenv("PATH", "/nonexistent")
    code = main(["study", "run", str(study4.folder), "--backend", "febio", "-q"])
    err = capsys.readouterr().err.strip()
    assert code != 0 and err.startswith("error: FEBio not found") and "\n" not in err
    assert all(read_done(study4.run_dir(r)) is None for r in study4.run_ids)
    monkeypatch.setenv("TONGUEPIPE_FEBIO", "/nonexistent/febio4")
    with pytest.raises(DispatchError, match="not found"):
        run_study(study4, RunSettings(solve=solve_settings(backend="febio")))


def test_febio_backend_sets_thread_count_explicitly(study4, tmp_path):
    from tonguepipe.backends.base import thread_env

    env = thread_env(1, {"OMP_NUM_THREADS": "8"})
    assert env["OMP_NUM_THREADS"] == "1" and env["MKL_NUM_THREADS"] == "1"


def test_dask_localcluster_runs_the_same_function(study4):
    s = run_study(study4, RunSettings(solve=solve_settings(backend="febio"), target=TargetSettings("dask"), jobs=2))
    assert (s.ok, s.failed) == (3, 1)
    assert all(read_done(study4.run_dir(r)) is not None for r in study4.run_ids)


def test_unreachable_dask_scheduler_is_one_clear_error(study4, monkeypatch, capsys):
    monkeypatch.setenv("TONGUEPIPE_DASK_TIMEOUT", "2")
    code = main(["study", "run", str(study4.folder), "--target", "dask", "--scheduler", "tcp://127.0.0.1:9",
                 "--backend", "febio", "-q"])
    err = capsys.readouterr().err.strip()
    assert code != 0 and "Dask scheduler tcp://127.0.0.1:9 is unreachable" in err and "\n" not in err


def test_slurm_array_script_tasks_run_by_hand_complete_the_study(study4, tmp_path):
    """No Slurm cluster in the test: the generated job-array script is run once per array task id."""
    s = run_study(study4, RunSettings(solve=solve_settings(backend="febio"), target=TargetSettings("slurm", submit=False), jobs=3))
    script = Path(s.script)
    text = script.read_text()
    assert "#SBATCH --array=0-2" in text and "--slice" in text and "OMP_NUM_THREADS=1" in text
    codes = []
    for i in range(3):
        env = {**os.environ, "SLURM_ARRAY_TASK_ID": str(i)}
        proc = subprocess.run(["bash", str(script)], env=env, capture_output=True, text=True)
        assert proc.returncode in (0, 3), proc.stderr
        codes.append(proc.returncode)
    assert sorted(codes) == [0, 0, 3]  # the task holding the crashing run says so (3: finished, runs failed)
    assert all(read_done(study4.run_dir(r)) is not None for r in study4.run_ids)
    assert main(["harvest", str(study4.folder), "-q"]) == 0
    with open_results(study4.folder) as r:
        assert list(r.status) == ["ok", "ok", "failed", "ok"]


def test_slurm_submit_without_sbatch_names_the_script(study4, monkeypatch):
    monkeypatch.setenv("PATH", "/nonexistent")
    with pytest.raises(DispatchError, match="sbatch not found.*job.sh"):
        run_study(study4, RunSettings(solve=solve_settings(backend="febio"), target=TargetSettings("slurm"), jobs=2))


@pytest.mark.slow
def test_kill_9_of_the_dispatcher_then_rerun_completes_every_run_once(tmp_path):
    """A real `tonguepipe study run` subprocess is killed with SIGKILL mid-study; the rerun finishes it."""
    exe = fake_febio(tmp_path / "bin")
    model = dev_model(tmp_path / "model")
    rows = [{"SL": a, "TV": b, "GG": c} for a in (0, 0.175, 0.35) for b in (0, 0.35) for c in (0, 0.175)][1:]
    create_study("k", CreateSettings(DesignChoice("csv", csv_path=levels_csv(tmp_path / "d.csv", rows)),
                                     ModelSource(model_dir=model)), root=tmp_path / "runs")
    st = load_study(tmp_path / "runs" / "k")
    rec = tmp_path / "calls.txt"
    env = {**os.environ, "TONGUEPIPE_FEBIO": str(exe), "FAKE_FEBIO_SLEEP": "0.3", "FAKE_FEBIO_RECORD": str(rec)}
    cmd = [str(Path(sys.executable).with_name("tonguepipe")), "study", "run", str(st.folder), "--backend", "febio",
           "--jobs", "2", "-q", "--no-harvest"]
    proc = subprocess.Popen(cmd, env=env)
    deadline = time.time() + 60
    while time.time() < deadline and sum(read_done(st.run_dir(r)) is not None for r in st.run_ids) < 3:
        time.sleep(0.05)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    time.sleep(1.0)  # let orphaned workers finish the run they were in
    finished = {r for r in st.run_ids if read_done(st.run_dir(r)) is not None}
    assert 3 <= len(finished) < len(st.run_ids)
    rec.write_text("")
    proc2 = subprocess.run(cmd[:-1], env=env)  # with harvest this time
    assert proc2.returncode == 0
    rerun = {Path(p).name for p in rec.read_text().splitlines()}
    assert not (rerun & finished)  # finished runs were not run again
    with open_results(st.folder) as r:
        assert r.completed == r.n_runs == len(rows)
        assert sorted(r.run_id) == sorted(st.run_ids) and len(set(r.run_id)) == len(rows)
        assert "pending" not in set(r.status)
        assert np.isfinite(r.displacements(runs=r.ok)).all()
    assert json.loads((st.folder / "study.json").read_text())["n_runs"] == len(rows)


def test_status_counts_runs_and_lists_failures_with_reasons(study4, capsys):
    assert main(["study", "status", str(study4.folder)]) == 0
    assert "4 runs: 0 ok, 0 failed, 4 pending" in capsys.readouterr().out
    run_study(study4, RunSettings(solve=solve_settings(backend="febio"), target=TargetSettings("local"), jobs=1))
    assert main(["study", "status", str(study4.folder)]) == 0
    out = capsys.readouterr().out
    assert "4 runs: 3 ok, 1 failed, 0 pending" in out and "1 ok only after the fixed-stepping retry" in out
    assert "wall time per run: mean" in out
    assert f"failed {study4.run_ids[2]}" in out and "killed by signal 11" in out
