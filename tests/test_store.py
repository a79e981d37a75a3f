"""The results store: layout of docs/INTERFACES.md §5, subset reads, flush-per-run durability."""

import os
import subprocess
import sys
import textwrap

import h5py
import numpy as np
import pytest

from tonguepipe.deformation import DIAGNOSTICS, diagnose
from tonguepipe.errors import StoreError
from tonguepipe.store import (
    RunArrays,
    RunRow,
    StoreMesh,
    StoreResults,
    StoreRuns,
    StoreWriter,
    open_results,
    write_results,
)


def _arrays(n_runs=5, n_nodes=40, n_el=30, n_controls=3, seed=0):
    rng = np.random.default_rng(seed)
    return dict(
        study="s",
        design="D1",
        scheme="symmetric",
        mesh_hash="abc",
        controls=[f"C{i}" for i in range(n_controls)],
        run_id=[f"r{i:03d}" for i in range(n_runs)],
        activations=rng.uniform(0, 0.35, (n_runs, n_controls)),
        points=rng.normal(size=(n_nodes, 3)),
        tets=rng.integers(0, n_nodes, (n_el, 4)),
        surface_nodes=np.arange(0, n_nodes, 2),
    )


def _spec(a, **mesh):
    """The store's StoreRuns and StoreMesh from an _arrays() dict (``mesh``: more StoreMesh fields)."""
    runs = StoreRuns(a["study"], a["controls"], a["run_id"], a["activations"], design=a["design"], scheme=a["scheme"])
    return runs, StoreMesh(a["points"], a["tets"], mesh_hash=a["mesh_hash"], surface_nodes=a["surface_nodes"], **mesh)


def test_write_results_roundtrip_has_the_contract_layout(tmp_path):
    a = _arrays()
    u = np.random.default_rng(1).normal(size=(5, 40, 3)).astype(np.float32)
    p = write_results(tmp_path / "results.h5", *_spec(a),
                      StoreResults(displacements=u, counters=np.ones((5, 4)), wall_time=np.arange(5.0)))
    with h5py.File(p) as f:
        for name in ("run", "control", "node", "xyz", "element", "counter", "surface_node", "activations",
                     "status", "message", "counters", "wall_time", "displacements", "points", "tets", "element_label",
                     "fibres", "element_order"):
            assert name in f, name
        assert f["displacements"].dtype == np.float32 and f["displacements"].shape == (5, 40, 3)
        assert f["counters"].dtype == np.int32 and f["activations"].dtype == np.float64
        assert f.attrs["n_runs"] == 5 and "completed" not in f.attrs  # no attribute changes after creation
        assert f["status"].dtype.kind == "S" and f["message"].dtype.kind == "S"  # fixed length: no heap
        np.testing.assert_array_equal(f["node"][...], np.arange(40))  # the node axis is the 0-based row
        np.testing.assert_array_equal(f["febio_id"][...], np.arange(1, 41))  # FEBio's ids beside it
        for name, of, base in (("node", "node", 0), ("tets", "node", 0), ("surface_node", "node", 0),
                               ("fixed_node", "node", 0), ("vm_peak_element", "element", 0),
                               ("febio_id", "FEBio node numbering", 1), ("febio_element_id", "FEBio element numbering", 1)):
            assert (f[name].attrs["index_of"], f[name].attrs["index_base"]) == (of, base), name
    with open_results(p) as r:
        assert r.controls == ["C0", "C1", "C2"] and r.study == "s" and r.mesh_hash == "abc"
        assert r.ok.all() and list(r.status) == ["ok"] * 5
        np.testing.assert_array_equal(r.displacements(), u)
        nodes = [3, 1, 7]
        np.testing.assert_array_equal(r.displacements(runs=[4, 0], nodes=nodes), u[[4, 0]][:, nodes])
        np.testing.assert_array_equal(r.displacements(runs=["r002"]), u[[2]])
        mask = np.array([True, False, True, False, False])
        np.testing.assert_array_equal(r.displacements(runs=mask), u[mask])
        np.testing.assert_array_equal(r.activations, a["activations"])
        np.testing.assert_array_equal(r.surface_nodes, a["surface_nodes"])


def test_writer_counts_completed_runs_once_and_leaves_pending_as_nan(tmp_path):
    p = tmp_path / "results.h5"
    with StoreWriter.create(p, *_spec(_arrays())) as w:
        w.write_run(1, RunRow("ok", counters=(10, 20, 30, 2), wall_time=1.5), RunArrays(np.ones((40, 3))))
        w.write_run(1, RunRow("ok"), RunArrays(np.ones((40, 3))))  # a rewrite is not a second run
        w.write_run(3, RunRow("failed", message="error termination"))
    with open_results(p) as r:
        assert r.completed == 2
        assert list(r.status) == ["pending", "ok", "pending", "failed", "pending"]
        assert r.message[3] == "error termination"
        assert np.isnan(r.displacements(runs=[0])).all()
        assert (r.displacements(runs=[1]) == 1).all()
    with StoreWriter.open(p) as w:  # reopen: the counter is rebuilt from the statuses
        assert w.completed == 2


def test_bad_inputs_raise_store_errors(tmp_path):
    with pytest.raises(StoreError, match="no results store"):
        open_results(tmp_path / "missing.h5")
    (tmp_path / "junk.h5").write_bytes(b"not hdf5")
    with pytest.raises(StoreError, match="cannot read"):
        open_results(tmp_path / "junk.h5")
    p = tmp_path / "results.h5"
    with StoreWriter.create(p, *_spec(_arrays())) as w:
        with pytest.raises(StoreError, match="displacements"):
            w.write_run(0, RunRow("ok"), RunArrays(np.ones((7, 3))))
        with pytest.raises(StoreError, match="status"):
            w.write_run(0, RunRow("done"))
    bad = _arrays()
    bad["activations"] = bad["activations"][:, :2]
    with pytest.raises(StoreError, match="activations"):
        write_results(tmp_path / "bad.h5", *_spec(bad))
    assert not (tmp_path / "bad.h5").exists()
    assert [q.name for q in tmp_path.iterdir() if q.name.startswith(".")] == []


def test_a_killed_writer_leaves_every_flushed_run_readable(tmp_path):
    """kill -9 of a writer between runs: the flushed runs are intact, the file opens."""
    p = tmp_path / "results.h5"
    with StoreWriter.create(p, *_spec(_arrays(n_runs=50, n_nodes=2000))):
        pass
    code = textwrap.dedent(f"""
        import os, signal, numpy as np
        from tonguepipe.store import RunArrays, RunRow, StoreWriter
        w = StoreWriter.open({str(p)!r})
        for i in range(50):
            w.write_run(i, RunRow("ok"), RunArrays(np.full((2000, 3), i, np.float32)))
            if i == 30:
                os.kill(os.getpid(), signal.SIGKILL)
    """)
    proc = subprocess.run([sys.executable, "-c", code], env={**os.environ})
    assert proc.returncode == -9
    with open_results(p) as r:
        assert r.completed == 31
        assert r.ok[:31].all() and not r.ok[31:].any()
        u = r.displacements(runs=np.arange(31), nodes=[0])
        np.testing.assert_array_equal(u[:, 0, 0], np.arange(31))


@pytest.mark.parametrize(
    "module, forbidden",
    [("tonguepipe.store", ("tonguepipe.harvest", "tonguepipe.dispatch", "tonguepipe.studies", "tonguepipe.cli")),
     ("tonguepipe.backends.bundled", ("tonguepipe.dispatch", "tonguepipe.harvest", "tonguepipe.cli")),
     ("tonguepipe.backends.febio", ("tonguepipe.dispatch", "tonguepipe.harvest", "tonguepipe.cli")),
     ("tonguepipe.harvest", ("tonguepipe.dispatch", "tonguepipe.cli"))],
)
def test_imports_follow_the_data_flow(module, forbidden):
    code = f"import sys, {module}; print(' '.join(m for m in sys.modules if m.startswith('tonguepipe')))"
    loaded = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert not [m for m in loaded if m.startswith(forbidden)]


def test_fixed_nodes_and_diagnostics_are_self_describing_datasets(tmp_path):
    a = _arrays(n_runs=2)
    pts = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]], float)
    a.update(points=pts, tets=np.array([[0, 1, 2, 3], [1, 2, 3, 4]]), surface_nodes=np.arange(5))
    u = np.zeros((2, 5, 3), np.float32)
    u[0, :, 2] = 0.1 * pts[:, 2]  # J = 1.1
    s = np.zeros((2, 2, 6), np.float32)
    s[0, :, 0] = [0.5, 3.0]
    diag = diagnose(pts, a["tets"], u[0].astype(float), np.array([4]), s[0].astype(float))
    p = write_results(tmp_path / "results.h5", *_spec(a, fixed_nodes=np.array([4])),
                      StoreResults(displacements=u, stresses=s, status=["ok", "failed"], diagnostics=[diag, None]))
    with h5py.File(p) as f:
        assert f["fixed_node"].is_scale and f["fixed_node"][...].tolist() == [4]
        for name, long_name, units in DIAGNOSTICS:
            ds = f[name]
            assert ds.shape == (2,) and ds.dims[0][0].name == "/run" and ds.attrs["long_name"] == long_name
            assert ds.attrs.get("units") == units
    with open_results(p) as r:
        np.testing.assert_array_equal(r.fixed_nodes, [4])
        assert r.diagnostics["j_min"][0] == pytest.approx(1.1) and r.diagnostics["vm_peak"][0] == pytest.approx(0.5)
        assert r.diagnostics["vm_peak_element"].tolist() == [0, -1]  # element 1 touches the clamp; run 2 failed
        assert np.isnan(r.diagnostics["vm_peak_clamped"][1])
    with pytest.raises(StoreError, match="fixed_nodes"):
        write_results(tmp_path / "bad.h5", *_spec(a, fixed_nodes=np.array([5])))
