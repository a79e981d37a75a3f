"""The results store is what docs/studies.md says: its layout table, and its h5py, xarray and MATLAB snippets.

A real study on the DEV model (FEBio test double, stresses recorded) is harvested; the table is checked
dataset by dataset (dimensions, type, units), the h5py and xarray snippets are run on the store as they
are written, and the MATLAB one is checked by layout (every dataset it reads exists with the sizes its
comments give, in MATLAB's reversed order).
"""

from __future__ import annotations

import re
from pathlib import Path

import h5py
import numpy as np
import pytest
from _fixtures import dev_model, fake_febio, levels_csv

from tonguepipe.dispatch import RunSettings, run_study, solve_settings
from tonguepipe.harvest import harvest_study
from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study, load_study

DOC = Path(__file__).resolve().parents[1] / "docs" / "studies.md"
DOC_STORE = "runs/d1/results.h5"


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("docs")
    exe = fake_febio(tmp / "bin")
    rows = [{"SL": 0.35}, {"GG": 0.35}, {"TV": 0.35, "VR": 0.35}, {"SL": 0.175}]  # ok, retried ok, crash, ok
    create_study("d1", CreateSettings(DesignChoice("csv", csv_path=levels_csv(tmp / "d.csv", rows)),
                                      ModelSource(model_dir=dev_model(tmp / "model")), stresses=True),
                 root=tmp / "runs")
    st = load_study(tmp / "runs" / "d1")
    run_study(st, RunSettings(solve=solve_settings(backend="febio", executable=str(exe)), jobs=1))
    harvest_study(st.folder)
    return st.files.store


def _snippet(tag: str) -> str:
    text = DOC.read_text()
    m = re.search(rf"<!-- tested: {re.escape(tag)} -->\n```\w+\n(.*?)```", text, re.S)
    assert m, f"docs/studies.md has no snippet tagged {tag!r}"
    return m.group(1)


def _table() -> list[list[str]]:
    text = DOC.read_text().split("<!-- store-layout:", 1)[1]
    rows = [ln for ln in text.splitlines()[1:] if ln.startswith("|")]
    return [[c.strip() for c in ln.strip("|").split("|")] for ln in rows[2:]]


TYPES = {"string": "S", "int64": np.int64, "int32": np.int32, "float32": np.float32, "float64": np.float64}


def test_the_layout_table_is_the_store(store):
    documented = set()
    with h5py.File(store, "r") as f:
        rows = [(name, dims, typ, units) for cell, dims, typ, units, _ in _table()
                for name in re.findall(r"`([^`]+)`", cell.split(" (")[0])]  # a row may name several
        for name, dims, typ, units in rows:
            documented.add(name)
            assert name in f, name
            ds = f[name]
            # each axis' dimension scale (a dimension's own dataset is its scale)
            attached = [name] if ds.is_scale else [d[0].name.lstrip("/") if len(d) else "" for d in ds.dims]
            assert attached == [d.strip() for d in dims.split(",")], name
            if typ == "string":
                assert ds.dtype.kind == "S" and ds.attrs["_Encoding"] == "utf-8", name
            else:
                assert ds.dtype == TYPES[typ], (name, ds.dtype)
            assert ds.attrs.get("units", "") == units, name
            assert ds.attrs["long_name"], name
        assert documented == set(f), set(f) ^ documented  # every dataset is in the table
        assert f.attrs["layout"] == "tonguepipe results store 5"


def test_the_h5py_snippet_runs(store, capsys):
    exec(_snippet("h5py").replace(DOC_STORE, str(store)), {})
    out = capsys.readouterr().out
    assert out.startswith("/node mm (3, 1886, 3)") and "GG" in out


def test_the_xarray_snippet_runs_with_named_dimensions(store, capsys):
    import xarray as xr

    exec(_snippet("xarray").replace(DOC_STORE, str(store)), {})
    assert capsys.readouterr().out.startswith("mm {'run': 3, 'node': 1886, 'xyz': 3}")
    with xr.open_dataset(store, engine="h5netcdf") as ds:
        assert not [d for d in ds.dims if str(d).startswith("phony_dim")]
        assert set(ds.dims) == {"run", "control", "node", "xyz", "element", "corner", "counter", "surface_node",
                                "fixed_node", "component"}
        assert list(ds.control.values) == ["SL", "TV", "VR", "GG"] and ds.run.size == 4
        assert ds.stresses.dims == ("run", "element", "component") and ds.stresses.attrs["units"] == "MPa"
        # the labels are in the store's element order: a GG element's stress is a GG element's
        assert set(np.unique(ds.element_label.values)) == {"SL", "TV", "VR", "GG", "mucosa"}


def test_the_tip_is_model_json_tip_node_in_xarray(store):
    """One numbering: model.json's tip_node selects the tip on the store's node axis, the fixed nodes do not move,
    and FEBio's id of the same node (febio_id) reads the same numbers from the run's own final arrays."""
    import json

    import xarray as xr

    from tonguepipe.studies.archive import load_final

    st = load_study(store.parent)
    tip = json.loads((st.model_dir / "model.json").read_text())["tip_node"]
    with xr.open_dataset(store, engine="h5netcdf") as ds:
        assert "febio_id" in ds.coords and "febio_element_id" in ds.coords
        ok = ds.status.values == "ok"
        u = ds.displacements.isel(run=np.flatnonzero(ok))
        u_tip = u.sel(node=tip).values                                     # (n_ok, 3) mm
        assert (np.linalg.norm(u_tip, axis=1) > 1.0).all()                 # the tip moves millimetres
        np.testing.assert_array_equal(u.swap_dims(node="febio_id").sel(febio_id=tip + 1).values, u_tip)
        assert float(np.abs(u.sel(node=ds.fixed_node.values)).max()) == 0.0  # the clamped nodes stay put
        # the log of the first ok run, row of FEBio id tip + 1: the same displacement
        first = str(ds.run.values[np.flatnonzero(ok)[0]])
    raw = load_final(st.run(first).final)                                  # keyed by FEBio ids, as the log is
    row = int(np.flatnonzero(raw["node_ids"] == tip + 1)[0])
    np.testing.assert_array_equal(u_tip[0], raw["displacements"][row])


def test_a_store_with_the_old_numbering_says_so_in_one_line(store, tmp_path, capsys):
    import shutil

    from tonguepipe import cli
    from tonguepipe.store import StoreOldNumbering, open_results

    study = tmp_path / "old"
    shutil.copytree(store.parent, study)
    with h5py.File(study / "results.h5", "r+") as f:
        f.attrs["layout"] = "tonguepipe results store 3"                   # as written before issue 27
    with pytest.raises(StoreOldNumbering, match=r"FEBio's 1-based ids.*tonguepipe harvest .* --rebuild"):
        open_results(study)
    code = cli.main(["analyse", "pca", str(study), "--no-figures"])
    err = capsys.readouterr().err
    assert code != 0 and err.startswith("error: ") and err.count("\n") == 1 and "--rebuild" in err
    counts = harvest_study(study)                                          # harvest rebuilds it
    assert "numbers nodes by FEBio" in counts["rebuilt"]
    with open_results(study) as r:
        assert r.attrs["layout"] == "tonguepipe results store 5"


MATLAB_SIZES = {"n_runs": "run", "n_nodes": "node", "n_controls": "control", "n_el": "element"}


def test_the_matlab_snippet_reads_datasets_that_exist_with_the_sizes_it_says(store):
    code = _snippet("matlab (by layout)")
    reads = re.findall(r"h5read\(f, '/(\w+)'\)[^%\n]*(?:%\s*(.*))?", code)
    assert len(reads) >= 6
    with h5py.File(store, "r") as f:
        sizes = {k: f[v].shape[0] for k, v in MATLAB_SIZES.items()}
        for name, comment in reads:
            assert name in f, name
            m = re.match(r"(?:char, )?([\w ]+(?: x [\w ]+)+)", comment or "")
            if not m:
                continue
            want = [int(t) if t.isdigit() else sizes[t] for t in (x.strip() for x in m.group(1).split(" x "))]
            shape = list(f[name].shape)
            if f[name].dtype.kind == "S":  # MATLAB: one column of characters per string
                shape.append(f[name].dtype.itemsize)
            assert want == shape[::-1], (name, want, shape)
        for path, attr in re.findall(r"h5readatt\(f, '([^']+)', '(\w+)'\)", code):
            assert attr in f[path].attrs
