"""parse_log on FEBio's own reference logs; harvest into the store; rebuild; kill -9 during harvest."""

from __future__ import annotations

import gzip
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
from _paths import DEV, DEV_CASES, logged_febio_run

from tonguepipe.deformation import diagnose
from tonguepipe.dispatch import RunSelection, RunSettings, run_study, solve_settings
from tonguepipe.errors import InputFileError
from tonguepipe.harvest import displacements_from, harvest_study, parse_log
from tonguepipe.store import open_results
from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study, load_study


@pytest.mark.parametrize("case", DEV_CASES)
def test_parse_log_matches_febio_reference_summaries(case):
    summary = json.loads((DEV / case / "summary.json").read_text())
    run = logged_febio_run(summary)
    lg = parse_log(DEV / case / "febio.log.gz")
    assert lg.ok == run["normal_termination"]
    assert lg.counters == (run["steps"], run["equilibrium_iterations"], run["rhs_evaluations"],
                           run["stiffness_reformations"])
    assert lg.negative_jacobians == run["negative_jacobian_messages"]
    times = [r.time for r in lg.records if r.data == "ux;uy;uz"]
    assert times == pytest.approx(summary["result"]["record_times"])
    rec = lg.final()
    tip = summary["mesh"]["tip_node"]
    np.testing.assert_allclose(rec.values[rec.ids == tip][0], summary["result"]["tip_u_mm"], rtol=1e-9)


def test_the_final_record_after_the_statistics_is_read():
    # c02: the last step (11) is off the output stride, so FEBio writes its records after the summary.
    lg = parse_log(DEV / "c02_sl" / "febio.log.gz")
    last = lg.final()
    assert last.step == 11 and last.time == 0.1 and last.values.shape == (1886, 3)
    stress = [r for r in lg.records if r.data.startswith("sx")][-1]
    assert stress.values.shape == (8441, 7)


def test_failure_reasons_from_logs(tmp_path):
    assert parse_log(DEV / "c08c_sl_ascl100" / "febio.log.gz").reason == "negative Jacobian"
    assert parse_log(DEV / "c10_sl_c3zero" / "febio.log.gz").reason == "error termination"
    cut = tmp_path / "cut.log"
    text = gzip.open(DEV / "c02_sl" / "febio.log.gz", "rt").read()
    cut.write_text(text[: text.index("Number of time steps completed") // 2])   # killed mid-run, mid-record
    lg = parse_log(cut)
    assert lg.termination == "none" and lg.reason.startswith("crash") and lg.counters is None
    with pytest.raises(InputFileError, match="cannot read"):
        parse_log(tmp_path / "missing.log")


def test_displacements_follow_the_model_node_order():
    lg = parse_log(DEV / "c02_sl" / "febio.log.gz")
    u = displacements_from(lg, np.array([131, 1]))
    assert u.dtype == np.float32
    np.testing.assert_allclose(u[0], [0.0698939904731, -5.49573106099, 9.1800422046], rtol=1e-6)
    with pytest.raises(InputFileError, match="misses"):
        displacements_from(lg, np.array([99999]))


def _study(tmp_path, n_rows):
    exe = fake_febio(tmp_path / "bin")
    model = dev_model(tmp_path / "model")
    rows = [{"SL": 0.35 * (i + 1) / n_rows} for i in range(n_rows - 1)] + [{"TV": 0.35, "VR": 0.35}]
    create_study("h", CreateSettings(DesignChoice("csv", csv_path=levels_csv(tmp_path / "d.csv", rows)),
                                     ModelSource(model_dir=model)), root=tmp_path / "runs")
    st = load_study(tmp_path / "runs" / "h")
    return st, exe


def test_harvest_fills_the_store_gzips_logs_and_rebuilds_identically(tmp_path, monkeypatch):
    st, exe = _study(tmp_path, 4)
    monkeypatch.setenv("TONGUEPIPE_FEBIO", str(exe))
    run_study(st, RunSettings(solve=solve_settings(backend="febio"), jobs=1, archive=False))
    counts = harvest_study(st.folder)
    assert (counts["ok"], counts["failed"], counts["pending"]) == (3, 1, 0)
    ref = parse_log(DEV / "c02_sl" / "febio.log.gz").final()
    with open_results(st.folder) as r:
        assert r.completed == 4 and list(r.status) == ["ok", "ok", "ok", "failed"]
        assert "crash" in r.message[3]
        u = r.displacements()
        np.testing.assert_allclose(u[0][ref.ids - 1], ref.values.astype(np.float32))
        assert np.isnan(u[3]).all()
        np.testing.assert_array_equal(r.counters[0], [11, 82, 98, 13])
        points = r.points.copy()
        # the model's fixed set and each ok run's diagnostics are in the store, measured at harvest
        np.testing.assert_array_equal(r.fixed_nodes, st.mesh().fixed_nodes)
        assert r.fixed_nodes.size > 0
        d = r.diagnostics
        again = diagnose(r.points, r.tets, u[0].astype(np.float64), r.fixed_nodes)
        assert d["j_min"][0] == again.j_min and d["volume_change"][0] == again.volume_change
        assert (0.5 < d["j_min_free"][:3]).all() and (d["j_max_free"][:3] < 1.5).all()
        assert np.isnan(d["vm_peak"][:3]).all() and (d["vm_peak_element"] == -1).all()  # no stresses recorded
        assert np.isnan(d["j_min"][3])  # the failed run has none
        diagnostics = {k: v.copy() for k, v in d.items()}
    for rid in st.run_ids:
        d = st.run_dir(rid)
        assert not list(d.rglob("*.log")) and list(d.rglob("*.log.gz"))
    size_logs = sum(p.stat().st_size for p in st.folder.joinpath("runs").rglob("*.gz"))
    assert size_logs < 3 * 100_000  # data rows moved to final.npz: the gzipped logs are small
    harvest_study(st.folder, rebuild=True)
    with open_results(st.folder) as r:
        np.testing.assert_array_equal(r.displacements(), u)
        np.testing.assert_array_equal(r.points, points)
        assert list(r.status) == ["ok", "ok", "ok", "failed"]
        for k, v in diagnostics.items():  # rebuilt from final.npz: the same diagnostics
            np.testing.assert_array_equal(r.diagnostics[k], v)


def test_harvest_of_a_partly_run_study_leaves_the_rest_pending(tmp_path, monkeypatch):
    st, exe = _study(tmp_path, 4)
    monkeypatch.setenv("TONGUEPIPE_FEBIO", str(exe))
    run_study(st, RunSettings(solve=solve_settings(backend="febio"), runs=RunSelection(slice_=(0, 2)), jobs=1))
    assert harvest_study(st.folder)["pending"] == 2
    run_study(st, RunSettings(solve=solve_settings(backend="febio"), jobs=1))
    c = harvest_study(st.folder)
    assert c["harvested"] == 2 and c["pending"] == 0


@pytest.mark.slow
def test_kill_9_during_harvest_then_rerun_gives_each_run_once_and_a_readable_store(tmp_path, monkeypatch):
    st, exe = _study(tmp_path, 12)
    monkeypatch.setenv("TONGUEPIPE_FEBIO", str(exe))
    run_study(st, RunSettings(solve=solve_settings(backend="febio"), jobs=2, archive=False))  # the harvest then parses and gzips every log
    cmd = [str(Path(sys.executable).with_name("tonguepipe")), "harvest", str(st.folder), "-q"]
    proc = subprocess.Popen(cmd)
    deadline = time.time() + 60
    while time.time() < deadline and len(list(st.folder.glob("runs/*/final.npz"))) < 3:
        time.sleep(0.01)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    assert len(list(st.folder.glob("runs/*/final.npz"))) < 11  # it was killed mid-way
    assert subprocess.run(cmd).returncode == 0
    ref = parse_log(DEV / "c02_sl" / "febio.log.gz").final()
    with open_results(st.folder) as r:
        assert r.completed == r.n_runs == 12 and "pending" not in set(r.status)
        assert len(set(r.run_id)) == 12 and int(r.ok.sum()) == 11
        u = r.displacements(runs=r.ok)
        np.testing.assert_allclose(u[:, ref.ids - 1], np.broadcast_to(ref.values.astype(np.float32), u.shape))


def test_runs_archived_by_the_workers_harvest_and_rebuild_from_final_npz(tmp_path, monkeypatch):
    st, exe = _study(tmp_path, 3)
    monkeypatch.setenv("TONGUEPIPE_FEBIO", str(exe))
    run_study(st, RunSettings(solve=solve_settings(backend="febio"), jobs=1))  # archive=True: workers leave final.npz + stripped run.log.gz
    ok_dir = st.run_dir(st.run_ids[0])
    assert (ok_dir / "final.npz").is_file() and (ok_dir / "run.log.gz").is_file() and not (ok_dir / "run.log").exists()
    assert "data rows moved to final.npz" in gzip.open(ok_dir / "run.log.gz", "rt").read()
    failed_dir = st.run_dir(st.run_ids[2])
    assert not (failed_dir / "final.npz").exists() and (failed_dir / "run.log.gz").is_file()
    harvest_study(st.folder)
    ref = parse_log(DEV / "c02_sl" / "febio.log.gz").final()
    with open_results(st.folder) as r:
        assert list(r.status) == ["ok", "ok", "failed"]
        np.testing.assert_allclose(r.displacements(runs=[0])[0][ref.ids - 1], ref.values.astype(np.float32))
        u = r.displacements()
    (st.folder / "results.h5").write_bytes(b"garbage: a store killed mid-flush")
    harvest_study(st.folder)  # an unreadable store is rebuilt from the run folders
    with open_results(st.folder) as r:
        np.testing.assert_array_equal(r.displacements(), u)
