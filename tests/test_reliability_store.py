"""Trust nothing on disk (issue 26, studies, runs, harvest and the store): one test per row of the issue, a
kill loop over the whole chain and a corruption sweep.

Each test names its row. Studies are the DEV model (1,886 nodes) solved by the FEBio test double of
_fixtures (real processes replaying FEBio's own logs); the worker-death test uses the bundled
solver, as the issue did. Slow ones carry the marker.
"""

from __future__ import annotations

import contextlib
import json
import os
import random
import shutil
import signal
import subprocess
import time
from pathlib import Path

import h5py
import numpy as np
import pytest
from _fixtures import (
    TONGUEPIPE,
    _alive,
    _cli,
    _cmdline,
    _fill,
    _hold_in_subprocess,
    _one_line_error,
    _pids,
    _ppid,
    _ref_u,
    _small_disk,
    _study,
    dev_model,
    fake_febio,
    levels_csv,
)

from tonguepipe import locks
from tonguepipe.cli import main
from tonguepipe.dispatch import RunSelection, RunSettings, run_study, solve_settings
from tonguepipe.errors import BusyError, StudyError, UsageError
from tonguepipe.harvest import harvest_study
from tonguepipe.store import StoreDamaged, open_results
from tonguepipe.studies import load_study, read_done


def _solved(tmp_path, monkeypatch, rows=None, archive=True):
    st, exe = _study(tmp_path, **({"rows": rows} if rows else {}))
    monkeypatch.setenv("TONGUEPIPE_FEBIO", str(exe))
    run_study(st, RunSettings(solve=solve_settings(backend="febio"), jobs=1, archive=archive))
    harvest_study(st.folder, compress=archive)
    return st, exe


def _env(exe) -> dict:
    return {**os.environ, "TONGUEPIPE_FEBIO": str(exe)}


# ------------------------------------------------------------------ row 1: a changed model is refused


def test_row01_a_model_edited_mid_study_is_refused_and_redone_only_when_asked(tmp_path, monkeypatch, capsys):
    st, exe = _study(tmp_path)
    monkeypatch.setenv("TONGUEPIPE_FEBIO", str(exe))
    run_study(st, RunSettings(solve=solve_settings(backend="febio"), runs=RunSelection(run_ids=tuple(st.run_ids[:1])), jobs=1))
    feb = st.files.model.model_feb
    text = feb.read_text()
    i = text.index("<node id=\"5\">") + len("<node id=\"5\">")
    x = text[i:].split(",", 1)[0]
    feb.write_text(text[:i] + repr(float(x) + 0.5) + text[i + len(x):])  # node 5 moved by 0.5 mm
    before = {rid: read_done(st.run_dir(rid)) for rid in st.run_ids}
    for args in (["study", "run", st.folder, "--backend", "febio", "-q"], ["harvest", st.folder]):
        assert main([str(a) for a in args]) == StudyError.exit_code
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and "model/model.feb" in err and "--new-model" in err, err
    assert {rid: read_done(st.run_dir(rid)) for rid in st.run_ids} == before  # nothing solved on the new model
    assert main(["study", "status", str(st.folder)]) == 0
    assert "shared model changed" in capsys.readouterr().out
    # asked for: every run is redone on the new model, under new ids
    assert main(["study", "run", str(st.folder), "--backend", "febio", "-q", "--new-model"]) == 0
    new = load_study(st.folder)
    assert not set(new.run_ids) & set(st.run_ids) and new.model_changes() == []
    with open_results(new.folder) as r:
        assert list(r.status) == ["ok"] * 3 and r.run_id == new.run_ids


# ------------------------------------------------------------------ row 2: damage in results.h5 is seen


def test_row02_damaged_rows_are_found_and_rebuilt_from_their_run_folders(tmp_path, monkeypatch, capsys):
    st, _ = _solved(tmp_path, monkeypatch)
    with h5py.File(st.files.store, "r+") as f:
        u = f["displacements"][1]
        u[:200] = 7.5  # 600 float32 values
        f["displacements"][1] = u
        f["status"][2] = b"failed"
    with pytest.raises(StoreDamaged, match=f"run {st.run_ids[2]}"):
        open_results(st.folder)  # the changed status: refused at open
    assert main(["study", "status", str(st.folder)]) == 0
    assert "warning: " in capsys.readouterr().out  # and said by status
    assert main(["study", "status", str(st.folder), "--verify-store"]) == StoreDamaged.exit_code
    err = capsys.readouterr().err
    assert "2 of 3 harvested rows are damaged" in err and err.count("\n") == 1, err
    counts = harvest_study(st.folder)
    assert (counts["damaged"], counts["repaired"], counts["ok"]) == (2, 2, 3)
    assert main(["study", "status", str(st.folder), "--verify-store"]) == 0
    assert "none damaged" in capsys.readouterr().out
    with open_results(st.folder) as r:
        np.testing.assert_array_equal(r.displacements(), np.broadcast_to(_ref_u(), (3, *_ref_u().shape)))
    # arrays damaged alone are refused when read (analyse reads them so)
    with h5py.File(st.files.store, "r+") as f:
        f["displacements"][0, 7, 1] = 0.25
    with open_results(st.folder) as r, pytest.raises(StoreDamaged, match="displacements do not match"):
        r.displacements(nodes=[1, 2])
    assert main(["analyse", "pca", str(st.folder)]) == StoreDamaged.exit_code


# ------------------------------------------------------------------ row 4: harvest checks what it reads


def test_row04_a_final_npz_of_another_run_is_refused(tmp_path, monkeypatch):
    st, _ = _solved(tmp_path, monkeypatch)
    a, b = st.run(st.run_ids[0]), st.run(st.run_ids[1])
    shutil.copy(a.final, b.final)
    counts = harvest_study(st.folder, rebuild=True)
    assert (counts["ok"], counts["failed"]) == (2, 1)
    with open_results(st.folder) as r:
        assert r.status[1] == "failed" and f"holds run {a.run_id}'s answer" in r.message[1]


def test_row04_impossible_values_fail_their_run(tmp_path, monkeypatch):
    st, _ = _solved(tmp_path, monkeypatch, archive=False)
    for k, value in ((0, "1e+30"), (1, "nan")):
        log = st.run(st.run_ids[k]).log
        lines = log.read_text().splitlines(keepends=True)
        row = max(i for i, ln in enumerate(lines) if ln.startswith("Data = ux;uy;uz")) + 1  # node 1, final time
        cols = lines[row].split()
        lines[row] = " ".join([cols[0], value, *cols[2:]]) + "\n"
        log.write_text("".join(lines))
    counts = harvest_study(st.folder, rebuild=True, compress=False)
    assert (counts["ok"], counts["failed"]) == (1, 2)
    with open_results(st.folder) as r:
        assert "more than the mesh's size" in r.message[0] and "not a finite number" in r.message[1]
        assert np.isnan(r.diagnostics["j_min"][:2]).all()
    assert read_done(st.run_dir(st.run_ids[0]))["status"] == "failed"  # so `study run` redoes it


def test_row04_a_path_in_done_json_stays_in_the_run_folder(tmp_path, monkeypatch):
    st, _ = _solved(tmp_path, monkeypatch)
    outside = tmp_path / "outside.log"
    outside.write_text("secret")
    for k, log in ((0, "../../../../outside.log"), (1, str(outside)), (2, "evil.log")):
        run = st.run(st.run_ids[k])
        if k == 2:
            (run.folder / "evil.log").symlink_to(outside)
        done = json.loads(run.done.read_text())
        run.done.write_text(json.dumps({**done, "log": log}))
    counts = harvest_study(st.folder)
    assert counts["failed"] == 3 and counts["unreadable"] == 3
    with open_results(st.folder) as r:
        assert all(m.startswith("failed to harvest: ") for m in r.message), list(r.message)
    assert all("refused" in read_done(st.run_dir(rid))["reason"] for rid in st.run_ids)
    assert outside.read_text() == "secret"


# ------------------------------------------------------------------ row 5: --timeout beyond a sane bound


def test_row05_a_huge_timeout_is_refused_and_nothing_is_touched(tmp_path, monkeypatch, capsys):
    st, exe = _solved(tmp_path, monkeypatch)
    before = {rid: st.run(rid).done.read_bytes() for rid in st.run_ids}
    for bad in ("1e10", "1e300"):
        code = main(["study", "run", str(st.folder), "--backend", "febio", "--force", "--timeout", bad])
        err = capsys.readouterr().err
        assert code == UsageError.exit_code and "--timeout" in err and "at most" in err and err.count("\n") == 1
    assert {rid: st.run(rid).done.read_bytes() for rid in st.run_ids} == before


# ------------------------------------------------------------------ row 6: a rebuild loses no row


def test_row06_rebuild_keeps_rows_whose_run_folders_are_gone(tmp_path, monkeypatch, capsys):
    st, _ = _solved(tmp_path, monkeypatch)
    shutil.rmtree(st.run_dir(st.run_ids[1]))
    assert main(["harvest", str(st.folder), "--rebuild"]) == 0
    err = capsys.readouterr().err
    assert "kept 1 row(s) of the old store" in err, err
    with open_results(st.folder) as r:
        assert list(r.status) == ["ok"] * 3
        np.testing.assert_array_equal(r.displacements(runs=[1])[0], _ref_u())


# ------------------------------------------------------------------ row 7: a rebuild never replaces an open store


def test_row07_rebuild_refuses_a_store_a_reader_has_open(tmp_path, monkeypatch):
    st, _ = _solved(tmp_path, monkeypatch)
    store, ready = st.files.store, tmp_path / "ready"
    inode = store.stat().st_ino
    reader = _hold_in_subprocess(f"""
        import time, pathlib
        from tonguepipe.store import open_results
        r = open_results({str(store)!r}); pathlib.Path({str(ready)!r}).touch(); time.sleep(60)""", ready)
    try:
        with pytest.raises(BusyError, match="open in another process"):
            harvest_study(st.folder, rebuild=True)
        assert store.stat().st_ino == inode
    finally:
        reader.kill()
        reader.wait()
    assert harvest_study(st.folder, rebuild=True)["ok"] == 3


# ------------------------------------------------------------------ row 10: no symlink is followed


def test_row10_symlinks_inside_a_study_are_refused_not_followed(tmp_path, monkeypatch, capsys):
    st, exe = _study(tmp_path, rows=[{"SL": 0.35 * (i + 1) / 4} for i in range(4)])
    monkeypatch.setenv("TONGUEPIPE_FEBIO", str(exe))
    victims = {}
    for name in ("study-lock", "run-lock", "history", "folder"):
        victims[name] = tmp_path / f"victim-{name}"
        victims[name].write_text("precious") if name != "folder" else victims[name].mkdir()
    st.files.lock.unlink()
    st.files.lock.symlink_to(victims["study-lock"])
    assert main(["study", "run", str(st.folder), "--backend", "febio", "-q"]) == 1
    err = capsys.readouterr().err
    assert "symbolic link; refused" in err and err.count("\n") == 1
    st.files.lock.unlink()
    runs = [st.run(r) for r in st.run_ids]
    runs[0].lock.symlink_to(victims["run-lock"])
    runs[1].history.symlink_to(victims["history"])
    shutil.copytree(runs[2].folder, victims["folder"], dirs_exist_ok=True)
    shutil.rmtree(runs[2].folder)
    runs[2].folder.symlink_to(victims["folder"])
    assert main(["study", "run", str(st.folder), "--backend", "febio", "-q"]) == 3  # some runs failed
    capsys.readouterr()
    for name in ("study-lock", "run-lock", "history"):
        assert victims[name].read_text() == "precious", name
    assert sorted(p.name for p in victims["folder"].iterdir()) == ["fallback", "run.feb"]  # nothing written there
    assert read_done(runs[3].folder)["status"] == "ok"  # the study went on


# ------------------------------------------------------------------ row 13: a full disk in harvest


@pytest.mark.slow
def test_row13_a_full_disk_while_harvest_creates_the_store_is_one_line(tmp_path):
    st, exe = _study(tmp_path)
    env = _env(exe)
    assert _cli(["study", "run", st.folder, "--backend", "febio", "-j", "1", "-q", "--no-harvest"], env).returncode == 0
    with _small_disk(tmp_path / "disk", "16m") as disk:
        shutil.copytree(st.folder.parent, disk / "runs", symlinks=True)
        study = disk / "runs" / st.folder.name
        _fill(disk, 60_000)
        for args in (["harvest", study], ["harvest", study, "--rebuild"]):
            proc = _cli(args, env)
            assert proc.returncode == 74 and "no space left" in _one_line_error(proc), proc
        (disk / "filler").unlink()
        assert _cli(["harvest", study], env).returncode == 0
        assert not [p.name for p in study.iterdir() if p.name.startswith(".results")]


# ------------------------------------------------------------------ row 14: workers die with their dispatcher


@pytest.mark.slow
def test_row14_bundled_workers_die_with_study_run_and_the_rerun_solves_everything(tmp_path):
    """kill -9 of `study run -j 2` (bundled solver, in-process), as soon as its pool starts (runs already
    queued) and at a random moment while both workers solve: no worker outlives it by more than a second,
    no run is finished after the kill, and the immediate rerun solves every unfinished run itself."""
    model = dev_model(tmp_path / "model")
    csv = levels_csv(tmp_path / "d.csv", [{"SL": 0.35 * (i + 1) / 8} for i in range(8)])
    env = {**os.environ, "TONGUEPIPE_RUNS": str(tmp_path / "runs")}
    assert _cli(["study", "create", "s", "--design", "csv", "--csv", csv, "--model", model, "--strategy", "exact"],
                env).returncode == 0
    study = tmp_path / "runs" / "s"
    rng = random.Random(26)
    for attempt in ("as the pool starts", "while solving"):
        parent = subprocess.Popen([TONGUEPIPE, "study", "run", str(study), "-j", "2", "-q", "--no-harvest"], env=env)
        deadline = time.time() + 120
        pool: set[int] = set()
        while time.time() < deadline:
            pool = {p for p in _pids() if _ppid_safe(p) == parent.pid and "LokyProcess" in _cmdline(p)}
            solving = {p for p in pool if any(f"pid {p} " in locks.holder(lk) for lk in study.glob("runs/*/.lock"))}
            if pool and (attempt == "as the pool starts" or len(solving) == 2):
                break
            time.sleep(0.02)
        assert pool, attempt
        if attempt == "while solving":
            time.sleep(rng.uniform(0.2, 3.0))
        os.kill(parent.pid, signal.SIGKILL)
        parent.wait()
        killed = time.time()
        finished = {p for p in study.glob("runs/*/done.json")}
        # a worker solving dies with it (the kernel's death signal); one still starting Python dies when it
        # reaches our code, before it takes a run
        grace = 1.0 if attempt == "while solving" else 15.0
        while time.time() - killed < grace and any(_alive(p) for p in pool):
            time.sleep(0.05)
        assert not [p for p in pool if _alive(p)], f"{attempt}: workers outlived study run by {grace} s"
        assert {p for p in study.glob("runs/*/done.json")} == finished, f"{attempt}: runs finished after the kill"
    st = load_study(study)
    todo = [r for r in st.run_ids if (read_done(st.run_dir(r)) or {}).get("status") != "ok"]
    proc = _cli(["study", "run", study, "-j", "2", "--json", "--no-harvest"], env)
    assert proc.returncode == 0, proc.stderr
    summary = json.loads(proc.stdout)
    assert summary["ok"] == len(todo) and summary["busy"] == 0 and summary["selected"] == len(todo)


def _ppid_safe(pid: int) -> int:
    with contextlib.suppress(OSError, IndexError, ValueError):
        return _ppid(pid)
    return -1


# ------------------------------------------------------------------ row 15: a wrong-typed done.json


def test_row15_a_done_json_with_a_wrong_typed_field_is_a_failed_run_that_is_redone(tmp_path, monkeypatch, capsys):
    st, exe = _solved(tmp_path, monkeypatch)
    run = st.run(st.run_ids[1])
    done = json.loads(run.done.read_text())
    run.done.write_text(json.dumps({**done, "wall_time": "fast"}))
    assert main(["study", "status", str(st.folder)]) == 0
    out = capsys.readouterr().out
    assert "2 ok, 1 failed" in out and "malformed done.json (wall_time 'fast'" in out, out
    assert main(["harvest", str(st.folder)]) == 0
    with open_results(st.folder) as r:
        assert r.status[1] == "failed" and "malformed" in r.message[1]
    assert main(["study", "run", str(st.folder), "--backend", "febio", "-q"]) == 0  # redone
    assert read_done(run.folder)["status"] == "ok"
    with open_results(st.folder) as r:
        assert list(r.status) == ["ok"] * 3


# ------------------------------------------------------------------ row 16: --verify on FEBio's path


def test_row16_verify_on_a_study_solved_along_febios_path_is_no_error(tmp_path, monkeypatch, capsys):
    st, exe = _study(tmp_path)
    monkeypatch.setenv("TONGUEPIPE_FEBIO", str(exe))
    assert main(["study", "run", str(st.folder), "--backend", "febio", "-q", "--verify", "2"]) == 0
    captured = capsys.readouterr()
    assert "no run to verify" in captured.out + captured.err and "Traceback" not in captured.err


# ------------------------------------------------------------------ row 19: one bad run folder


def test_row19_a_run_folder_replaced_by_a_file_fails_that_run_not_the_study(tmp_path, monkeypatch, capsys):
    st, exe = _solved(tmp_path, monkeypatch)
    bad = st.run_dir(st.run_ids[1])
    shutil.rmtree(bad)
    bad.write_text("not a folder")
    assert main(["study", "run", str(st.folder), "--backend", "febio", "--force", "-q"]) == 3
    out = capsys.readouterr().out
    assert "2 ok, 1 failed" in out and "not a folder" in out, out
    assert main(["harvest", str(st.folder), "--rebuild"]) == 0
    assert "are not folders" in capsys.readouterr().err
    with open_results(st.folder) as r:
        assert list(r.status) == ["ok"] * 3  # the row was kept from the old store
    # `study create` with the same arguments writes the run folder again
    from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study

    create_study("s", CreateSettings(DesignChoice("csv", csv_path=tmp_path / "s.csv"),
                                     ModelSource(model_dir=tmp_path / "model")), root=tmp_path / "runs")
    assert bad.is_dir() and main(["study", "run", str(st.folder), "--backend", "febio", "-q"]) == 0


# ------------------------------------------------------------------ row 20: temporary files are cleaned


def test_row20_temporary_files_are_removed_at_the_next_start(tmp_path, monkeypatch):
    st, exe = _solved(tmp_path, monkeypatch)
    run = st.run(st.run_ids[0])
    planted = [run.folder / ".run.log.gz.999999.tmp", run.folder / ".final.npz.999999.tmp.npz",
               run.folder / "fallback" / ".run.log.abc.tmp"]
    for p in planted:
        p.write_bytes(b"left by a kill")
    harvest_study(st.folder)
    assert not [p for p in planted if p.exists()]
    # a killed create: staging folders, a half-copied model, temporaries of atomic writes
    leftovers = [st.files.runs / ".staging-999999", st.folder / ".model.999999.tmp",
                 st.folder.parent / ".s.model.999999"]
    for d in leftovers:
        d.mkdir()
        (d / "x").write_text("x")
    (st.folder / ".study.json.abcd.json").write_text("{")
    from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study

    create_study("s", CreateSettings(DesignChoice("csv", csv_path=tmp_path / "s.csv"),
                                     ModelSource(model_dir=tmp_path / "model")), root=tmp_path / "runs")
    assert not [d for d in leftovers if d.exists()] and not (st.folder / ".study.json.abcd.json").exists()
    # a run redone after a kill starts clean
    (run.folder / ".done.json.zz.json").write_text("{")
    run_study(st, RunSettings(solve=solve_settings(backend="febio"), runs=RunSelection(force=True, run_ids=tuple([run.run_id])), jobs=1))
    assert run.temporaries() == []


# ------------------------------------------------------------------ the kill loop over the whole chain


def _chain(study: Path, csv: Path, model: Path) -> list[list[str]]:
    """The whole chain as commands: create, run, harvest, analyse."""
    return [["study", "create", str(study), "--design", "csv", "--csv", str(csv), "--model", str(model)],
            ["study", "run", str(study), "--backend", "febio", "-j", "2", "-q", "--no-harvest"],
            ["harvest", str(study), "-q"],
            ["analyse", "pca", str(study), "--no-figures", "--json"]]


def _store_values(study: Path) -> dict:
    """What a store says about its runs (wall times, stamps and their checksums aside: they differ per run)."""
    with open_results(study) as r:
        return {"run_id": list(r.run_id), "status": list(r.status), "message": list(r.message),
                "activations": r.activations, "counters": r.counters, "displacements": r.displacements(),
                "points": r.points, "tets": r.tets, **{k: v for k, v in r.diagnostics.items()}}


@pytest.mark.slow
def test_kill_loop_over_create_run_harvest_analyse_ends_in_the_clean_store(tmp_path):
    """30 kill -9 at random moments, each of a command of the chain (create, run, harvest, analyse) in turn;
    then the chain once more without kills: the store equals that of a study made without any kill, and
    every command along the way either ran or stopped with one line (never a traceback)."""
    exe = fake_febio(tmp_path / "bin")
    model = dev_model(tmp_path / "model")
    rows = [{"SL": 0.35 * (i + 1) / 10} for i in range(9)] + [{"GG": 0.35}, {"TV": 0.35, "VR": 0.35}]
    csv = levels_csv(tmp_path / "d.csv", rows)
    env = {**_env(exe), "FAKE_FEBIO_SLEEP": "0.1"}
    clean, killed = tmp_path / "clean" / "s", tmp_path / "killed" / "s"
    windows, outcomes = [], []
    for cmd in _chain(clean, csv, model):  # the clean chain, timed: each kill lands within its command's time
        t0 = time.perf_counter()
        proc = _cli(cmd, env)
        windows.append(time.perf_counter() - t0)
        # (the test double's runs all replay one log, so PCA finds no variance: its one-line error is the outcome)
        assert proc.returncode in (0, 1, 3) and "Traceback" not in proc.stderr, (cmd, proc.stderr)
        outcomes.append((proc.returncode, proc.stderr.splitlines()[-1:]))
    rng = random.Random(2026)
    chain, kills, stage = _chain(killed, csv, model), 0, 0
    deadline = time.time() + 400
    while kills < 30 and time.time() < deadline:
        cmd = chain[stage % 4]
        proc = subprocess.Popen([TONGUEPIPE, *cmd], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                text=True)
        time.sleep(rng.uniform(0.0, windows[stage % 4]))
        if proc.poll() is None:
            os.kill(proc.pid, signal.SIGKILL)
            kills += 1
        err = proc.communicate()[1]
        assert "Traceback" not in err, (cmd, err)
        stage += 1
    assert kills == 30
    for cmd, outcome in zip(chain, outcomes, strict=True):  # once more, no kills: as the clean chain ended
        proc = _cli(cmd, env)
        assert proc.returncode == outcome[0] and "Traceback" not in proc.stderr, (cmd, proc.stderr)
        if cmd[0] == "analyse":
            assert proc.stderr.splitlines()[-1:] == [ln.replace(str(clean), str(killed)) for ln in outcome[1]]
    want, got = _store_values(clean), _store_values(killed)
    for key in want:
        np.testing.assert_array_equal(np.asarray(got[key]), np.asarray(want[key]), err_msg=key)
    assert main(["study", "status", str(killed), "--verify-store"]) == 0
    leftovers = [p for p in killed.rglob(".*") if p.name not in (".lock", ".tonguepipe-study")]
    assert not leftovers, leftovers


# ------------------------------------------------------------------ the corruption sweep


#: One file of each kind in a finished study (relative to the study; "RUN" is the first run's folder).
FILE_KINDS = ("study.json", "design.csv", "model/model.feb", "model/model.json", "model/mesh.npz", "results.h5",
              "RUN/run.feb", "RUN/fallback/run.feb", "RUN/done.json", "RUN/final.npz", "RUN/run.log.gz",
              "RUN/history.jsonl")


@pytest.fixture(scope="module")
def finished_study(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("sweep")
    exe = fake_febio(tmp / "bin")
    from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study

    rows = [{"SL": 0.35}, {"SL": 0.175}, {"TV": 0.35, "VR": 0.35}]  # two ok, one crash
    create_study("s", CreateSettings(DesignChoice("csv", csv_path=levels_csv(tmp / "d.csv", rows)),
                                     ModelSource(model_dir=dev_model(tmp / "model"))), root=tmp / "runs")
    st = load_study(tmp / "runs" / "s")
    run_study(st, RunSettings(solve=solve_settings(backend="febio", executable=str(exe)), jobs=1))
    harvest_study(st.folder)
    return st, exe, _store_values(st.folder)


def _sweep(finished_study, tmp_path, capsys, flips_per_kind: int, seed: int) -> None:
    st, exe, clean = finished_study
    rng = random.Random(seed)
    first = st.run_ids[0]
    verdicts = []
    for kind in FILE_KINDS:
        for k in range(flips_per_kind):
            study = tmp_path / f"{kind.replace('/', '_')}-{k}" / "s"
            shutil.copytree(st.folder, study, symlinks=True)
            target = study / kind.replace("RUN", f"runs/{first}")
            data = bytearray(target.read_bytes())
            at = rng.randrange(len(data))
            data[at] ^= 1 << rng.randrange(8)  # one bit flipped
            target.write_bytes(bytes(data))
            codes = []
            for args in (["study", "status", study, "--verify-store"], ["harvest", study],
                         ["study", "run", study, "--backend", "febio", "--febio", exe, "-q"],
                         ["harvest", study, "--rebuild"], ["study", "status", study, "--verify-store"]):
                try:
                    codes.append(main([str(a) for a in args]))
                except SystemExit as exc:  # pragma: no cover - main never exits
                    codes.append(exc.code)
                out = capsys.readouterr()
                assert "Traceback" not in out.err, (kind, at, args, out.err)
                assert out.err.count("\n") <= 3, (kind, at, args, out.err)
            # nothing wrong is ever reported as ok: every row the store calls ok holds the clean answer
            try:
                got = _store_values(study)
            except (StoreDamaged, StudyError, Exception) as exc:  # a refused store or study is not an ok answer
                verdicts.append((kind, at, codes, type(exc).__name__))
                continue
            for i in np.flatnonzero(np.asarray(got["status"]) == "ok"):
                assert got["run_id"][i] == clean["run_id"][i], (kind, at)
                np.testing.assert_array_equal(got["displacements"][i], clean["displacements"][i], err_msg=f"{kind} {at}")
                np.testing.assert_array_equal(got["activations"][i], clean["activations"][i], err_msg=f"{kind} {at}")
            np.testing.assert_array_equal(got["points"], clean["points"], err_msg=f"{kind} {at}")
            verdicts.append((kind, at, codes, "store"))
    assert len(verdicts) == len(FILE_KINDS) * flips_per_kind


def test_corruption_sweep_one_bit_in_each_file_kind_is_never_an_ok_answer(finished_study, tmp_path, capsys):
    _sweep(finished_study, tmp_path, capsys, flips_per_kind=1, seed=26)


@pytest.mark.slow
def test_corruption_sweep_many_bits_in_each_file_kind_is_never_an_ok_answer(finished_study, tmp_path, capsys):
    _sweep(finished_study, tmp_path, capsys, flips_per_kind=6, seed=2612)


# ------------------------------------------------------------------ row 21: a deleted run folder is named as such


def test_row21_a_deleted_run_folder_is_reported_as_missing_not_as_a_missing_lock(tmp_path, monkeypatch, capsys):
    st, exe = _solved(tmp_path, monkeypatch)
    gone = st.run_dir(st.run_ids[1])
    shutil.rmtree(gone)
    assert main(["study", "run", str(st.folder), "--backend", "febio", "-q", "--json"]) == 3
    out = json.loads(capsys.readouterr().out)
    reason = out["failures"][st.run_ids[1]]
    assert ".lock" not in reason and "study create" in reason, reason


def test_row10_verification_does_not_follow_a_linked_run_folder(tmp_path, monkeypatch):
    from tonguepipe.dispatch import verify

    st, exe = _solved(tmp_path, monkeypatch)
    rid = st.run_ids[0]
    outside = tmp_path / "outside"
    shutil.move(st.run_dir(rid), outside)
    st.run_dir(rid).symlink_to(outside, target_is_directory=True)
    called = []
    monkeypatch.setattr(verify, "verify_run", lambda d, threads=1: called.append(d) or {})
    (rec,) = verify._solve_all(st, [rid], jobs=1, threads=1, timeout=None)
    assert called == [] and rec["max_rel_du"] is None and "symbolic link" in rec["reason"]
    assert not verify.run_passes(rec)
