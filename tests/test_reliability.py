"""Nothing lost, nothing wrong stored: one test per case of issue 14 that this module owns.

Concurrency (study and run locks), kills (loky workers, harvest), the store following its run folders,
damaged and locked stores, names and paths, and one-line errors for hostile input (full disks,
unwritable outputs, bad CSVs, broken pipes, anatomy and mesh files). Studies run on the DEV model with
the FEBio test double of _fixtures (real processes, real files); slow ones carry the marker.
"""

from __future__ import annotations

import gzip
import json
import os
import random
import shutil
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest
from _fixtures import (
    STUDY_ROWS,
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
    levels_csv,
)

from tonguepipe import locks
from tonguepipe.cli import main
from tonguepipe.dispatch import RunSelection, RunSettings, run_study, solve_settings
from tonguepipe.errors import BusyError, StudyError, TonguepipeError, UsageError
from tonguepipe.harvest import harvest_study
from tonguepipe.layout.study import StudyDir
from tonguepipe.store import StoreDamaged, open_results
from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study, load_study, read_done

ROWS = STUDY_ROWS   # _study's default runs


# ------------------------------------------------------------------------------- the store follows runs


def test_a_failed_run_redone_ok_reaches_the_store(tmp_path, monkeypatch):
    """`study run --timeout 0.2` (every run times out), then `study run`: the store says ok, not failed."""
    st, exe = _study(tmp_path)
    monkeypatch.setenv("TONGUEPIPE_FEBIO", str(exe))
    monkeypatch.setenv("FAKE_FEBIO_SLEEP", "1")
    run_study(st, RunSettings(solve=solve_settings(backend="febio", timeout=0.2), jobs=1))
    assert harvest_study(st.folder)["failed"] == 3
    monkeypatch.setenv("FAKE_FEBIO_SLEEP", "0")
    summary = run_study(st, RunSettings(solve=solve_settings(backend="febio"), jobs=1))
    assert summary.ok == 3
    counts = harvest_study(st.folder)
    assert (counts["ok"], counts["failed"], counts["harvested"]) == (3, 0, 3)
    with open_results(st.folder) as r:
        assert list(r.status) == ["ok"] * 3 and all(m == "" for m in r.message)
        np.testing.assert_array_equal(r.displacements(runs=[0])[0], _ref_u())
    # --force redoes every run; each new done.json is harvested again (and only those)
    run_study(st, RunSettings(solve=solve_settings(backend="febio"), runs=RunSelection(force=True), jobs=1))
    assert harvest_study(st.folder)["harvested"] == 3
    assert harvest_study(st.folder)["harvested"] == 0


def test_rebuild_with_a_truncated_final_npz_keeps_the_store_and_fails_that_run_only(tmp_path, monkeypatch):
    st, exe = _study(tmp_path)
    monkeypatch.setenv("TONGUEPIPE_FEBIO", str(exe))
    run_study(st, RunSettings(solve=solve_settings(backend="febio"), jobs=1))  # workers archive: final.npz + stripped logs
    harvest_study(st.folder)
    bad = st.run(st.run_ids[1])
    bad.final.write_bytes(bad.final.read_bytes()[:300])
    counts = harvest_study(st.folder, rebuild=True)
    assert (counts["ok"], counts["failed"], counts["unreadable"]) == (2, 1, 1)
    with open_results(st.folder) as r:
        assert list(r.status) == ["ok", "failed", "ok"]
        assert r.message[1].startswith("failed to harvest:") and "final.npz" in r.message[1]
    done = read_done(bad.folder)
    assert done["status"] == "failed" and done["reason"].startswith("failed to harvest")
    assert harvest_study(st.folder)["harvested"] == 0  # later harvests neither crash nor redo it
    assert run_study(st, RunSettings(solve=solve_settings(backend="febio"), jobs=1)).ok == 1  # study run redoes the unreadable run...
    harvest_study(st.folder)
    with open_results(st.folder) as r:  # ... and the store has it back
        assert list(r.status) == ["ok"] * 3
        np.testing.assert_array_equal(r.displacements(runs=[1])[0], _ref_u())


def test_a_store_damaged_mid_file_is_rebuilt_by_the_next_harvest(tmp_path, monkeypatch):
    st, exe = _study(tmp_path)
    monkeypatch.setenv("TONGUEPIPE_FEBIO", str(exe))
    run_study(st, RunSettings(solve=solve_settings(backend="febio"), jobs=1))
    harvest_study(st.folder)
    store = st.files.store
    good = store.read_bytes()
    store.write_bytes(good[: len(good) // 3])  # a copy cut short
    with pytest.raises(StoreDamaged, match="harvest"):
        open_results(st.folder)
    counts = harvest_study(st.folder)
    assert counts["rebuilt"] and counts["ok"] == 3
    with open_results(st.folder) as r:
        np.testing.assert_array_equal(r.displacements(runs=[2])[0], _ref_u())
    assert not [p.name for p in st.folder.iterdir() if "results.h5." in p.name]  # no temporary left


@pytest.mark.slow
def test_a_locked_store_is_busy_not_damaged_and_is_never_replaced(tmp_path, monkeypatch):
    st, exe = _study(tmp_path)
    monkeypatch.setenv("TONGUEPIPE_FEBIO", str(exe))
    run_study(st, RunSettings(solve=solve_settings(backend="febio"), jobs=1))
    harvest_study(st.folder)
    store, ready = st.files.store, tmp_path / "ready"
    inode = store.stat().st_ino
    # a reader holds the store open: harvest says so and leaves the store alone
    reader = _hold_in_subprocess(f"""
        import time, pathlib
        from tonguepipe.store import open_results
        r = open_results({str(store)!r}); pathlib.Path({str(ready)!r}).touch(); time.sleep(60)""", ready)
    try:
        run_study(st, RunSettings(solve=solve_settings(backend="febio"), runs=RunSelection(force=True), jobs=1))  # new verdicts for harvest to write
        with pytest.raises(BusyError, match="open in another process"):
            harvest_study(st.folder)
        assert store.stat().st_ino == inode
    finally:
        reader.kill()
        reader.wait()
    # a harvest holds the study and writes the store: a reader is told who, not to rebuild
    ready.unlink()
    writer = _hold_in_subprocess(f"""
        import time, pathlib
        from tonguepipe import locks
        from tonguepipe.store import StoreWriter
        with locks.hold({str(st.files.lock)!r}, "study s"):
            w = StoreWriter.open({str(store)!r}); pathlib.Path({str(ready)!r}).touch(); time.sleep(60)""", ready)
    try:
        with pytest.raises(BusyError, match=rf"being written: held by pid {writer.pid} .*harvest|being written: held by pid {writer.pid}"):
            open_results(st.folder)
        code = main(["analyse", "pca", str(st.folder)])
        assert code == BusyError.exit_code
    finally:
        writer.kill()
        writer.wait()
    assert harvest_study(st.folder)["harvested"] == 3


# ------------------------------------------------------------------------------------------ one writer


@pytest.mark.slow
def test_a_second_study_run_or_harvest_is_refused_busy_with_the_holder(tmp_path, monkeypatch):
    st, exe = _study(tmp_path)
    env = {**os.environ, "TONGUEPIPE_FEBIO": str(exe), "FAKE_FEBIO_SLEEP": "3"}
    first = subprocess.Popen([TONGUEPIPE, "study", "run", str(st.folder), "--backend", "febio", "-j", "1", "-q"],
                             env=env)
    try:
        deadline = time.time() + 30
        while f"pid {first.pid} " not in locks.holder(st.files.lock) and time.time() < deadline:
            time.sleep(0.05)
        for args in (["study", "run", st.folder, "--backend", "febio"], ["harvest", st.folder]):
            proc = _cli(args, env)
            err = _one_line_error(proc)
            assert proc.returncode == 75 and f"busy: held by pid {first.pid} " in err and "study run" in err
    finally:
        first.kill()
        first.wait()


@pytest.mark.slow
def test_concurrent_dispatchers_solve_each_run_once(tmp_path, monkeypatch):
    """Two processes given the same runs at once (as sliced Slurm array tasks or stray workers are): every
    run is solved once, none is judged 'no log' and retried, and each reports the other's runs as busy."""
    st, exe = _study(tmp_path, rows=[{"SL": 0.35 * (i + 1) / 6} for i in range(6)])
    calls = tmp_path / "calls.txt"
    env = {**os.environ, "TONGUEPIPE_FEBIO": str(exe), "FAKE_FEBIO_SLEEP": "0.4", "FAKE_FEBIO_RECORD": str(calls)}
    cmd = [TONGUEPIPE, "study", "run", str(st.folder), "--backend", "febio", "-j", "1", "--slice", "0/1"]
    procs = [subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, text=True) for _ in range(2)]
    outs = [p.communicate(timeout=120)[0] for p in procs]
    assert all(p.returncode == 0 for p in procs)
    ok = [int(o.split(" ok,")[0].split()[-1]) for o in outs]
    assert sum(ok) == 6 and all("busy in another process" in o for o, n in zip(outs, ok, strict=True) if n < 6)
    solved = [Path(line).name for line in calls.read_text().splitlines()]
    assert sorted(solved) == sorted(st.run_ids)  # each once, and no fallback deck ran
    for rid in st.run_ids:
        done = read_done(st.run_dir(rid))
        assert done["status"] == "ok" and len(done["attempts"]) == 1


@pytest.mark.slow
def test_killing_study_run_takes_its_loky_workers_and_solvers_with_it(tmp_path):
    st, exe = _study(tmp_path, rows=[{"SL": 0.35 * (i + 1) / 4} for i in range(4)])
    calls = tmp_path / "calls.txt"
    env = {**os.environ, "TONGUEPIPE_FEBIO": str(exe), "FAKE_FEBIO_SLEEP": "60"}
    parent = subprocess.Popen([TONGUEPIPE, "study", "run", str(st.folder), "--backend", "febio", "-j", "2", "-q"],
                              env=env)
    deadline = time.time() + 60
    solvers: list[int] = []
    while time.time() < deadline and len(solvers) < 2:
        solvers = [p for p in _pids() if str(exe) in _cmdline(p)]
        time.sleep(0.1)
    assert len(solvers) == 2, "both workers should be solving"
    workers = {_ppid(p) for p in solvers}
    os.kill(parent.pid, signal.SIGKILL)
    parent.wait()
    deadline = time.time() + 10
    while time.time() < deadline and any(_alive(p) for p in [*solvers, *workers]):
        time.sleep(0.1)
    assert not [p for p in [*solvers, *workers] if _alive(p)]
    assert not calls.exists()
    assert all(read_done(st.run_dir(r)) is None for r in st.run_ids)
    # the study is free at once: an immediate rerun is the only run
    proc = _cli(["study", "run", st.folder, "--backend", "febio", "-j", "2", "-q"], {**env, "FAKE_FEBIO_SLEEP": "0"})
    assert proc.returncode == 0, proc.stderr


# ---------------------------------------------------------------------------------- names and paths


def test_unsafe_study_names_are_refused_before_anything_is_written(tmp_path, monkeypatch):
    model = dev_model(tmp_path / "model")
    monkeypatch.chdir(tmp_path)
    before = sorted(p.name for p in tmp_path.iterdir())
    for name in (".", "..", "", "a\nb", "two words", "x;rm -rf ~", "-dash", "a/..", "q'uote"):
        with pytest.raises(StudyError, match="study name"):
            create_study(name, CreateSettings(DesignChoice("single"), ModelSource(model_dir=model)),
                         root=tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == before


def test_a_folder_that_is_not_a_study_is_never_overwritten(tmp_path, capsys):
    model = dev_model(tmp_path / "model")
    mine = tmp_path / "mine"
    shutil.copytree(model, mine / "model")
    before = {p: p.read_bytes() for p in (mine / "model").rglob("*") if p.is_file()}
    code = main(["study", "create", str(mine), "--design", "csv", "--csv",
                 str(levels_csv(tmp_path / "d.csv", ROWS)), "--model", str(model)])
    err = capsys.readouterr().err
    assert code == StudyError.exit_code and "is not a study" in err and err.count("\n") == 1
    assert {p: p.read_bytes() for p in (mine / "model").rglob("*") if p.is_file()} == before
    # a study (or one whose creation was killed) is completed as before
    create_study("s", CreateSettings(DesignChoice("csv", csv_path=tmp_path / "d.csv"),
                                     ModelSource(model_dir=model)), root=tmp_path / "runs")
    StudyDir(tmp_path / "runs" / "s").study_json.unlink()  # as if killed before its last write
    create_study("s", CreateSettings(DesignChoice("csv", csv_path=tmp_path / "d.csv"),
                                     ModelSource(model_dir=model)), root=tmp_path / "runs")
    assert load_study(tmp_path / "runs" / "s").n_runs == 3


def test_a_run_id_that_is_a_path_is_refused(tmp_path, monkeypatch):
    st, exe = _study(tmp_path)
    victim = tmp_path / "victim"
    victim.mkdir()
    (victim / "keep.log").write_text("precious")
    text = st.files.design_csv.read_text().replace(st.run_ids[0], "../../../victim")
    st.files.design_csv.write_text(text)
    with pytest.raises(StudyError, match=r"design.csv:2: run id '../../../victim' is not 16 hex digits"):
        load_study(st.folder)
    monkeypatch.setenv("TONGUEPIPE_FEBIO", str(exe))
    assert main(["study", "run", str(st.folder), "--backend", "febio"]) == StudyError.exit_code
    assert (victim / "keep.log").read_text() == "precious" and not (victim / "done.json").exists()


def test_timeout_must_be_positive_and_nothing_is_touched(tmp_path, monkeypatch, capsys):
    st, exe = _study(tmp_path)
    monkeypatch.setenv("TONGUEPIPE_FEBIO", str(exe))
    run_study(st, RunSettings(solve=solve_settings(backend="febio"), jobs=1))
    before = {rid: st.run(rid).done.read_bytes() for rid in st.run_ids}
    for bad in ("-1", "0", "nan"):
        code = main(["study", "run", str(st.folder), "--backend", "febio", "--force", "--timeout", bad])
        err = capsys.readouterr().err
        # a malformed option value is a usage error (docs/cli.md: exit 2)
        assert code == UsageError.exit_code == 2 and "--timeout" in err and "positive" in err and err.count("\n") == 1
    with pytest.raises(UsageError, match="positive"):
        run_study(st, RunSettings(solve=solve_settings(backend="febio", timeout=-1), runs=RunSelection(force=True)))
    assert {rid: st.run(rid).done.read_bytes() for rid in st.run_ids} == before


def test_design_csv_that_is_binary_or_repeats_a_column_is_one_error(tmp_path, capsys):
    model = dev_model(tmp_path / "model")
    cases = {
        "binary": bytes(range(256)) * 4,
        "nul": b"SL,TV\n0.1,\x000.2\n",
        "dup": b"SL,TV,SL\n0.1,0.2,0.3\n",
        "dup-case": b"SL,sl\n0.1,0.2\n",
    }
    for what, data in cases.items():
        p = tmp_path / f"{what}.csv"
        p.write_bytes(data)
        code = main(["study", "create", str(tmp_path / what), "--design", "csv", "--csv", str(p),
                     "--model", str(model)])
        err = capsys.readouterr().err
        assert code == StudyError.exit_code and err.startswith(f"error: {p}") and err.count("\n") == 1, (what, err)
        assert ("more than once" in err) == what.startswith("dup"), err
        assert not (tmp_path / what).exists()
    (tmp_path / "bom.csv").write_bytes(b"\xef\xbb\xbfSL,TV\n0.1,0.2\n")  # a spreadsheet's UTF-8 is fine
    assert main(["study", "create", str(tmp_path / "bom"), "--design", "csv", "--csv", str(tmp_path / "bom.csv"),
                 "--model", str(model)]) == 0


# ------------------------------------------------------------------------------ one-line OS failures


def test_a_closed_pipe_ends_quietly():
    """`tonguepipe ... | head`: no traceback, a non-zero exit (click's 1 inside a command, 141 outside)."""
    proc = subprocess.Popen([TONGUEPIPE, "assign", "schemes"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stdout.close()
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=60) in (1, 141) and err == ""


def test_an_unwritable_output_is_one_line(tmp_path, capsys):
    model = dev_model(tmp_path / "model")
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    code = main(["deck", "write", "--model", str(model), "--set", "SL=0.35", "--out", str(blocker / "run")])
    err = capsys.readouterr().err
    assert code == 74 and err.startswith("error: ") and str(blocker) in err and err.count("\n") == 1


@pytest.mark.slow
def test_a_full_disk_is_one_line_and_loses_nothing(tmp_path):
    st, exe = _study(tmp_path)
    env = {**os.environ, "TONGUEPIPE_FEBIO": str(exe)}
    assert _cli(["study", "run", st.folder, "--backend", "febio", "-j", "1", "-q"], env).returncode == 0
    with _small_disk(tmp_path / "disk", "16m") as disk:
        shutil.copytree(st.folder.parent, disk / "runs", symlinks=True)
        study = disk / "runs" / st.folder.name
        with open_results(study) as r:
            u = r.displacements()
        _fill(disk, 20_000)
        proc = _cli(["harvest", study, "--rebuild"], env)
        err = _one_line_error(proc)
        assert "no space left" in err
        with open_results(study) as r:  # the old store is whole and unchanged
            np.testing.assert_array_equal(r.displacements(), u)
        proc = _cli(["study", "run", study, "--backend", "febio", "--force", "-j", "1", "-q"], env)
        assert "no space left" in _one_line_error(proc)
        (disk / "filler").unlink()
        assert _cli(["study", "run", study, "--backend", "febio", "-j", "1", "-q"], env).returncode == 0
        with open_results(study) as r:
            assert list(r.status) == ["ok"] * 3


def test_deck_check_on_broken_input_is_one_line(tmp_path, capsys):
    model = dev_model(tmp_path / "model")
    assert main(["deck", "write", "--model", str(model), "--set", "SL=0.35", "--out", str(tmp_path / "r")]) == 0
    good = (tmp_path / "r" / "run.feb").read_text()
    cases = {
        "malformed.feb": good[: len(good) // 2],
        "abc.feb": good.replace("<c1>0.03</c1>", "<c1>abc</c1>", 1),
    }
    for name, text in cases.items():
        (tmp_path / "r" / name).write_text(text)
    for target in [*(tmp_path / "r" / n for n in cases), tmp_path / "missing.feb", tmp_path]:
        capsys.readouterr()
        code = main(["deck", "check", str(target)])
        err = capsys.readouterr().err
        assert code == TonguepipeError.exit_code and err.startswith("error: ") and err.count("\n") == 1, (target, err)
        assert "Traceback" not in err and str(target) in err
    assert main(["deck", "check", str(tmp_path / "r" / "run.feb")]) == 0


# ---------------------------------------------------------------------------- anatomy and mesh files


@pytest.fixture(scope="module")
def small_anatomy(tmp_path_factory):
    from tonguepipe.anatomy.formats import write_anatomy
    from tonguepipe.anatomy.phantom import make_phantom

    folder = tmp_path_factory.mktemp("anat") / "a"
    write_anatomy(make_phantom(spacing=1.0), folder)
    return folder


def _anatomy_copy(src: Path, dst: Path) -> Path:
    shutil.copytree(src, dst)
    return dst


def test_nan_in_a_fibre_file_names_that_file(small_anatomy, tmp_path, capsys):
    a = _anatomy_copy(small_anatomy, tmp_path / "a")
    loc = a / "fibres" / "gg_loc.txt"
    lines = loc.read_text().splitlines()
    lines[2] = "nan 1 2"
    loc.write_text("\n".join(lines) + "\n")
    assert main(["anatomy", "check", str(a)]) == TonguepipeError.exit_code
    err = capsys.readouterr().err
    assert "gg_loc.txt: NaN or infinite value in row 3" in err and "gg_dir" not in err


def test_anatomy_check_rejects_random_bytes_and_a_missing_attachment(small_anatomy, tmp_path, capsys):
    assert main(["anatomy", "check", str(small_anatomy)]) == 0
    capsys.readouterr()
    a = _anatomy_copy(small_anatomy, tmp_path / "noise")
    seg = a / "segmentation.raw"
    seg.write_bytes(np.random.default_rng(0).integers(0, 256, seg.stat().st_size, dtype=np.uint8).tobytes())
    assert main(["anatomy", "check", str(a)]) == TonguepipeError.exit_code
    assert "not a segmentation" in capsys.readouterr().err
    b = _anatomy_copy(small_anatomy, tmp_path / "noatt")
    (b / "attachments" / "gg_mandible.txt").unlink()
    assert main(["anatomy", "check", str(b)]) == TonguepipeError.exit_code
    assert "attachments/gg_mandible.txt" in capsys.readouterr().err


def test_anatomy_files_honour_the_umask(tmp_path):
    from tonguepipe.anatomy.formats import write_anatomy
    from tonguepipe.anatomy.phantom import make_phantom

    anatomy = make_phantom(spacing=1.5)
    old = os.umask(0o027)
    try:
        write_anatomy(anatomy, tmp_path / "a")
    finally:
        os.umask(old)
    modes = {p.relative_to(tmp_path).as_posix(): p.stat().st_mode & 0o777 for p in (tmp_path / "a").rglob("*")
             if p.is_file()}
    assert modes and set(modes.values()) == {0o640}, modes


def test_assign_rejects_a_mesh_with_an_inverted_tet():
    from block_model import block_anatomy, box_mesh

    from tonguepipe.assign import assign_properties, load_scheme
    from tonguepipe.errors import AssignError
    from tonguepipe.model import Mesh

    mesh = box_mesh()
    tets = mesh.tets.copy()
    tets[5, [0, 1]] = tets[5, [1, 0]]
    with pytest.raises(AssignError, match=r"1 inverted or flat element\(s\).*element 6 "):
        assign_properties(block_anatomy(), Mesh(points=mesh.points, tets=tets), load_scheme("symmetric"))


# ---------------------------------------------------------------------------------- kill -9 harvest


@pytest.mark.slow
def test_kill_9_of_harvest_at_random_moments_never_loses_a_completed_run(tmp_path, monkeypatch):
    """A bounded loop: harvest (from scratch or re-harvesting after --force) is killed at a random moment;
    after every kill the store either opens or the next harvest rebuilds it, and in the end it holds every
    completed run with FEBio's values."""
    rows = [{"SL": 0.35 * (i + 1) / 16} for i in range(15)] + [{"TV": 0.35, "VR": 0.35}]  # the last one crashes
    st, exe = _study(tmp_path, rows=rows)
    env = {**os.environ, "TONGUEPIPE_FEBIO": str(exe)}
    monkeypatch.setenv("TONGUEPIPE_FEBIO", str(exe))
    run_study(st, RunSettings(solve=solve_settings(backend="febio"), jobs=2, archive=False))  # harvest then parses and gzips the text logs
    rng = random.Random(14)
    cmd = [TONGUEPIPE, "harvest", str(st.folder), "-q"]
    # kill within the time a whole harvest takes here (a faster machine or solver must not make kills rare)
    t0 = time.perf_counter()
    subprocess.run([*cmd, "--rebuild"], env=env, check=True, capture_output=True)
    window = time.perf_counter() - t0
    kills, damaged = 0, []
    deadline = time.time() + 150
    for it in range(24):  # up to 24 tries: a harvest with nothing to do can end before its kill comes
        if time.time() > deadline or kills >= 12:
            break
        if it % 3 == 2:  # redo the runs: every row must be harvested again
            run_study(st, RunSettings(solve=solve_settings(backend="febio"), runs=RunSelection(force=True), jobs=2, archive=it % 2 == 0))
        proc = subprocess.Popen(cmd, env=env, stderr=subprocess.PIPE)
        time.sleep(rng.uniform(0.0, 0.9 * window))
        if proc.poll() is None:
            os.kill(proc.pid, signal.SIGKILL)
            kills += 1
        proc.wait()
        if not st.files.store.exists():  # killed before it made one
            continue
        try:
            with open_results(st.folder) as r:  # opens whole, or says it is damaged (never a crash)
                assert r.n_runs == 16 and set(r.status) <= {"ok", "failed", "pending"}
                ok = np.flatnonzero(r.ok)
                if ok.size:
                    u = r.displacements(runs=ok)
                    np.testing.assert_array_equal(u, np.broadcast_to(_ref_u(), u.shape))
        except StoreDamaged:
            damaged.append(it)
    assert kills >= 3 and not damaged  # every chunk preallocated, fixed-length strings: a kill damages nothing
    final = subprocess.run(cmd, env=env, capture_output=True, text=True)
    assert final.returncode == 0 and "Traceback" not in final.stderr, final.stderr
    with open_results(st.folder) as r:
        assert r.completed == r.n_runs == 16 and int(r.ok.sum()) == 15 and r.status[15] == "failed"
        np.testing.assert_array_equal(r.displacements(runs=r.ok), np.broadcast_to(_ref_u(), (15, *_ref_u().shape)))
    logs = [gzip.open(p, "rt").read(100) for p in st.folder.glob("runs/*/run.log.gz")]
    assert len(logs) == 16
    assert json.loads(st.files.study_json.read_text())["n_runs"] == 16
