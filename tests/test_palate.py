"""The palate (issue 31, items 3-4): the phantom's palate.stl, the anatomy folder's [palate], `assign
--palate` (the fixed layer, the dorsum surface, the contact pair in the decks), bad palates, the store's
contact datasets and harvest's reduction of the contact records, the palatogram analysis; FEBio 4.11 runs
the decks unmodified (skipped without it)."""

from __future__ import annotations

import shutil
import subprocess
import sys

import numpy as np
import pytest
from _paths import find_febio

from tonguepipe.anatomy.formats import read_anatomy, write_anatomy
from tonguepipe.anatomy.palate import (
    PALATE_GAP_MM,
    check_palate,
    closest_points,
    read_palate,
    tongue_voxels_mm,
    write_palate,
)
from tonguepipe.anatomy.phantom import make_phantom
from tonguepipe.deck.model_dir import build_model_dir
from tonguepipe.deck.run import DeckOptions, write_run_deck
from tonguepipe.errors import AnatomyError, AssignError, InputFileError, StoreError
from tonguepipe.harvest import contact_of
from tonguepipe.layout.model import ModelDir
from tonguepipe.mesh.build import build_mesh
from tonguepipe.mesh.io import write_mesh
from tonguepipe.model import Surface
from tonguepipe.store import RunArrays, RunRow, StoreMesh, StoreRuns, StoreWriter, open_results

SPACING = 1.5


@pytest.fixture(scope="module")
def folders(tmp_path_factory):
    """(anatomy folder, mesh base) of a coarse phantom and its ~900-node mesh."""
    root = tmp_path_factory.mktemp("palate")
    anatomy = make_phantom(spacing=SPACING)
    write_anatomy(anatomy, root / "phantom")
    write_mesh(build_mesh(anatomy, target_nodes=900), root / "mesh" / "mesh")
    return root / "phantom", root / "mesh" / "mesh"


@pytest.fixture(scope="module")
def model(folders, tmp_path_factory):
    out = tmp_path_factory.mktemp("model") / "model"
    build_model_dir(folders[1], folders[0], "symmetric", out, palate=True)
    return ModelDir.read(out)


def _tissue(anatomy):
    return (anatomy.labels & np.uint8(0xFF ^ 64)) != 0


# ----------------------------------------------------------------------------------------------- anatomy
def test_phantom_palate_stands_the_gap_above_the_tongue_and_faces_it(folders):
    a = read_anatomy(folders[0])
    assert a.meta["palate"]["file"] == "palate.stl" and a.meta["palate"]["gap_mm"] == PALATE_GAP_MM
    tongue = tongue_voxels_mm(_tissue(a), a.spacing)
    from scipy.spatial import cKDTree

    dist, near = cKDTree(tongue).query(a.palate.vertices)
    assert dist.min() == pytest.approx(PALATE_GAP_MM, abs=1e-4)  # the stated gap (to float32, the STL)
    assert np.median(dist) < PALATE_GAP_MM + 2.0  # and the palate follows the dorsum, not far above it
    c = a.palate.centroids
    _, near = cKDTree(tongue).query(c)
    assert (np.einsum("ij,ij->i", tongue[near] - c, a.palate.normals) > 0).mean() > 0.95  # facing the tongue
    check_palate(a.palate, tongue, "phantom")


def test_palate_reads_back_as_written(folders, tmp_path):
    a = read_anatomy(folders[0])
    write_palate(a.palate, tmp_path / "p.stl")
    b = read_palate(tmp_path / "p.stl")
    assert len(b.faces) == len(a.palate.faces)
    assert np.allclose(np.sort(b.vertices, axis=0), np.sort(a.palate.vertices, axis=0), atol=1e-4)  # float32 STL
    assert np.allclose(np.sort(b.normals, axis=0), np.sort(a.palate.normals, axis=0), atol=1e-3)


def test_a_phantom_without_the_palate_keeps_its_labels(folders):
    # The palate is a surface beside the labels: the segmentation (and so every mesh) is what it was.
    a = read_anatomy(folders[0])
    assert int(np.count_nonzero(a.labels)) == int(np.count_nonzero(make_phantom(spacing=SPACING).labels))


def _copy_anatomy(folders, tmp_path):
    dst = tmp_path / "anat"
    shutil.copytree(folders[0], dst)
    return dst


def test_missing_empty_or_foreign_palate_files_are_one_line_errors(folders, tmp_path):
    anat = _copy_anatomy(folders, tmp_path)
    (anat / "palate.stl").unlink()
    with pytest.raises(InputFileError, match=r"palate\.stl: palate surface not found"):
        read_anatomy(anat)
    (anat / "palate.stl").write_bytes(b"solid empty\nendsolid empty\n")
    with pytest.raises(InputFileError, match=r"palate\.stl: .*(no triangles|not a readable)"):
        read_anatomy(anat)
    a = read_anatomy(folders[0])
    write_palate(Surface(a.palate.vertices + [0.0, 0.0, 500.0], a.palate.faces), anat / "palate.stl")
    with pytest.raises(InputFileError, match=r"palate\.stl: the palate surface lies outside the volume .*another frame"):
        read_anatomy(anat)


def test_closest_points_on_a_surface():
    v = np.array([[0.0, 0, 0], [2, 0, 0], [0, 2, 0], [2, 2, 0]])
    s = Surface(v, np.array([[0, 1, 2], [1, 3, 2]]))
    cp, d, f = closest_points(s, np.array([[0.5, 0.5, 3.0], [3.0, 3.0, 0.0], [-1.0, 0.5, 0.0]]))
    assert np.allclose(cp, [[0.5, 0.5, 0], [2, 2, 0], [0, 0.5, 0]])
    assert np.allclose(d, [3.0, np.sqrt(2), 1.0]) and f[0] == 0 and f[1] == 1


def test_flipped_and_low_palates_are_refused():
    tongue = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    v = np.array([[-5.0, -5.0, 3.0], [5.0, -5.0, 3.0], [0.0, 5.0, 3.0]])
    down = Surface(v, np.array([[0, 2, 1]]))  # normal -z: towards the tongue below
    check_palate(down, tongue, "ok")
    with pytest.raises(AnatomyError, match=r"normals point away from the tongue \(flipped"):
        check_palate(Surface(v, np.array([[0, 1, 2]])), tongue, "flipped.stl")
    with pytest.raises(AnatomyError, match="below the tongue"):
        check_palate(Surface(v - [0, 0, 6.0], np.array([[0, 1, 2]])), np.vstack([tongue, tongue + [0, 0, 1]]), "low.stl")


# ----------------------------------------------------------------------------------------------- assign
def test_assign_palate_writes_the_layer_the_dorsum_and_the_pair(model):
    info = model.palate
    pal = model.palate_mesh()
    n = model.n_nodes
    assert info["contact"] == "sliding-elastic" and 0 < info["gap_mm"] < PALATE_GAP_MM + 1.0
    assert len(pal.points) == 2 * (pal.faces.max() + 1) and len(pal.tets) == 3 * len(pal.faces)
    p = pal.points[pal.tets]
    vol = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0])
    assert (vol > 0).all()  # positively oriented, as FEBio needs
    assert pal.dorsum.max() < n and len(pal.dorsum) == info["dorsum_faces"]
    feb = model.files.model_feb.read_text()
    assert f'<node id="{n + 1}">' in feb and '<SurfacePair name="tongue_palate">' in feb
    assert '<bc name="fix_palate" node_set="palate" type="zero displacement">' in feb
    deck = write_run_deck(model.folder, {"TV": 0.35}, model.folder.parent / "run").read_text()
    assert '<contact name="tongue_palate" surface_pair="tongue_palate" type="sliding-elastic">' in deck
    assert '<face_data data="contact pressure;contact gap" surface="dorsum"/>' in deck
    assert 'name="palate" type="neo-Hookean"' in deck


def test_without_the_flag_the_model_and_decks_have_no_palate(folders, tmp_path):
    build_model_dir(folders[1], folders[0], "symmetric", tmp_path / "m")
    m = ModelDir.read(tmp_path / "m")
    assert m.palate is None and not m.files.palate.exists()
    assert "palate" not in m.files.model_feb.read_text()
    assert "palate" not in write_run_deck(m.folder, {"TV": 0.35}, tmp_path / "run").read_text()


def test_assign_palate_without_one_names_the_anatomy(folders, tmp_path):
    anat = _copy_anatomy(folders, tmp_path)
    text = (anat / "anatomy.toml").read_text()
    (anat / "anatomy.toml").write_text(text.split("[palate]")[0])
    with pytest.raises(AssignError, match="--palate, but the anatomy has no palate surface"):
        build_model_dir(folders[1], anat, "symmetric", tmp_path / "m", palate=True)


def test_a_penetrating_or_flipped_palate_is_refused_by_assign(folders, tmp_path):
    anat = _copy_anatomy(folders, tmp_path)
    a = read_anatomy(folders[0])
    write_palate(Surface(a.palate.vertices - [0.0, 0.0, 4.5], a.palate.faces), anat / "palate.stl")
    with pytest.raises(AssignError, match=r"palate\.stl: the palate penetrates the tongue at rest: \d+ tongue surface"):
        build_model_dir(folders[1], anat, "symmetric", tmp_path / "m", palate=True)
    write_palate(Surface(a.palate.vertices, a.palate.faces[:, [0, 2, 1]]), anat / "palate.stl")
    with pytest.raises(AssignError, match=r"palate\.stl: .*flipped"):
        build_model_dir(folders[1], anat, "symmetric", tmp_path / "m", palate=True)


def test_the_cli_flag_and_its_error(folders, tmp_path, capsys):
    from tonguepipe.cli import main

    assert main(["assign", "--mesh", str(folders[1]), "--anatomy", str(folders[0]), "--palate",
                 "--out", str(tmp_path / "m")]) == 0
    assert "palate: " in capsys.readouterr().out
    anat = _copy_anatomy(folders, tmp_path)
    (anat / "palate.stl").write_bytes(b"")
    assert main(["assign", "--mesh", str(folders[1]), "--anatomy", str(anat), "--palate",
                 "--out", str(tmp_path / "m2")]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "palate.stl" in err[0]


# ----------------------------------------------------------------------------------------------- harvest, store
def test_contact_of_spreads_facet_pressures_to_nodes_by_area():
    points = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [3, 0, 0]])
    dorsum = np.array([[0, 1, 2], [1, 3, 2]])
    raw = {"contact_face_ids": np.array([1, 2]), "contact_pressure": np.array([0.02, 0.0], np.float32),
           "contact_gap": np.zeros(2, np.float32), "contact_area": np.array([0.5])}
    c = contact_of(raw, dorsum, points, np.array([0, 1, 2, 3, 4]), "run")
    assert c["area"] == 0.5 and c["peak"] == pytest.approx(0.02)
    assert np.allclose(c["pressure"], [0.02, 0.01, 0.01, 0.0, 0.0])  # shared nodes: the mean of equal areas
    with pytest.raises(InputFileError, match="run: no contact records"):
        contact_of({}, dorsum, points, np.arange(5), "run")
    with pytest.raises(InputFileError, match="facet ids outside 1..2"):
        contact_of({**raw, "contact_face_ids": np.array([1, 3])}, dorsum, points, np.arange(5), "run")
    with pytest.raises(InputFileError, match="not finite numbers >= 0"):
        contact_of({**raw, "contact_pressure": np.array([-1.0, 0.0])}, dorsum, points, np.arange(5), "run")


def _store(path, contact_nodes):
    pts = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    runs = StoreRuns("s", ["A"], ["r0", "r1"], np.array([[0.0], [0.35]]), design="csv", scheme="symmetric")
    mesh = StoreMesh(pts, np.array([[0, 1, 2, 3]]), mesh_hash="h", surface_nodes=np.arange(4),
                     contact_nodes=contact_nodes)
    return StoreWriter.create(path, runs, mesh)


def test_the_store_keeps_contact_per_run_and_old_stores_read_as_before(tmp_path):
    u = np.zeros((4, 3))
    with _store(tmp_path / "c.h5", np.array([1, 2])) as w:
        w.write_run(0, RunRow("ok"), RunArrays(u, contact={"area": 0.0, "peak": 0.0, "pressure": np.zeros(4)}))
        w.write_run(1, RunRow("ok"), RunArrays(u, contact={"area": 2.5, "peak": 0.03,
                                                                    "pressure": [0, 0.02, 0.01, 0]}))
        with pytest.raises(StoreError, match="3 contact pressures, store has 4 surface nodes"):
            w.write_run(1, RunRow("ok"), RunArrays(u, contact={"area": 1, "peak": 1, "pressure": [0, 0, 0]}))
    with open_results(tmp_path / "c.h5") as r:
        assert r.has_contact and list(r.contact_surface) == [False, True, True, False]
        assert r.contact_area.tolist() == [0.0, 2.5] and r.contact_peak[1] == pytest.approx(0.03)
        assert np.allclose(r.contact_pressure(runs=[1])[0], [0, 0.02, 0.01, 0])
    with _store(tmp_path / "old.h5", None) as w:  # a store without a palate: no contact datasets at all
        w.write_run(0, RunRow("ok"), RunArrays(u))
    with open_results(tmp_path / "old.h5") as r:
        assert not r.has_contact and r.contact_area is None
        with pytest.raises(StoreError, match="holds no contact results"):
            r.contact_pressure()


def test_a_damaged_contact_row_is_caught(tmp_path):
    import h5py

    from tonguepipe.store import StoreDamaged

    u = np.zeros((4, 3))
    with _store(tmp_path / "c.h5", np.array([1, 2])) as w:
        w.write_run(1, RunRow("ok"), RunArrays(u, contact={"area": 2.5, "peak": 0.03,
                                                            "pressure": [0, .02, .01, 0]}))
    with h5py.File(tmp_path / "c.h5", "r+") as f:
        f["contact_pressure"][1, 1] = 5.0
    with open_results(tmp_path / "c.h5") as r, pytest.raises(StoreDamaged, match="contact_pressure do not match"):
        r.contact_pressure(runs=[1])
    with h5py.File(tmp_path / "c.h5", "r+") as f:
        f["contact_area"][1] = 9.0
    with pytest.raises(StoreDamaged, match="do not match their checksum"):
        open_results(tmp_path / "c.h5")


# ----------------------------------------------------------------------------------------------- FEBio
@pytest.mark.skipif(find_febio() is None, reason="FEBio 4.11 not found ($TONGUEPIPE_FEBIO, febio4 on PATH or the "
                    "shared folder): the palate decks' check against FEBio needs it")
def test_febio_runs_the_palate_deck_unmodified_and_tv_touches(model, tmp_path):
    from tonguepipe.studies.archive import final_arrays, parse_log

    deck = write_run_deck(model.folder, {"TV": 0.35}, tmp_path / "run", DeckOptions(standalone=True))
    proc = subprocess.run([find_febio(), "-i", deck.name, "-o", "run.log", "-p", "run.xplt", "-silent"],
                          cwd=deck.parent, capture_output=True, text=True, timeout=600)
    log = parse_log(deck.parent / "run.log")
    assert proc.returncode == 0 and log.ok, proc.stdout[-2000:]
    raw = final_arrays(log)
    pal = model.palate_mesh()
    c = contact_of(raw, pal.dorsum, model.mesh().points, model.mesh().surface_nodes, "febio")
    assert c["area"] > 0 and 0 < c["peak"] < 0.5  # TV raises the dorsum against the palate; kPa, not MPa, range
    assert np.isclose(c["pressure"].max(), raw["contact_pressure"].max(), rtol=0.8)


def test_the_contact_table_of_the_docs_is_the_store(tmp_path):
    import re
    from pathlib import Path

    import h5py

    doc = (Path(__file__).resolve().parents[1] / "docs" / "palate.md").read_text().split("<!-- contact-layout:", 1)[1]
    rows = [[c.strip() for c in ln.strip("|").split("|")] for ln in doc.splitlines()[1:] if ln.startswith("|")][2:]
    with _store(tmp_path / "c.h5", np.array([1, 2])) as w:
        w.write_run(0, RunRow("ok"), RunArrays(np.zeros((4, 3)), contact={"area": 1.0, "peak": 0.1,
                                                                           "pressure": np.zeros(4)}))
    with _store(tmp_path / "plain.h5", None):
        pass
    types = {"string": "S", "int8": np.int8, "float32": np.float32, "float64": np.float64}
    with h5py.File(tmp_path / "c.h5", "r") as f, h5py.File(tmp_path / "plain.h5", "r") as plain:
        documented = set()
        for cell, dims, typ, units, _ in rows:
            name = re.findall(r"`([^`]+)`", cell)[0]
            documented.add(name)
            ds = f[name]
            assert [d[0].name.lstrip("/") for d in ds.dims] == [d.strip() for d in dims.split(",")], name
            assert ds.dtype.kind == "S" if typ == "string" else ds.dtype == types[typ], name
            assert ds.attrs.get("units", "") == units and ds.attrs["long_name"], name
        assert documented == set(f) - set(plain)  # exactly what a palate adds
        assert f.attrs["layout"] == plain.attrs["layout"] == "tonguepipe results store 5"


def test_anatomy_check_refuses_a_flipped_palate(folders, tmp_path, capsys):
    from tonguepipe.cli import main

    assert main(["anatomy", "check", str(folders[0])]) == 0
    anat = _copy_anatomy(folders, tmp_path)
    a = read_anatomy(folders[0])
    write_palate(Surface(a.palate.vertices, a.palate.faces[:, [0, 2, 1]]), anat / "palate.stl")
    capsys.readouterr()
    assert main(["anatomy", "check", str(anat)]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "palate.stl" in err[0] and "flipped" in err[0]


def _solve_bundled(deck, log="run.log"):
    proc = subprocess.run([sys.executable, "-m", "tonguepipe.solver", "-i", deck.name, "-o", log, "-silent", "-noplot"], cwd=deck.parent,
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    from tonguepipe.solver.logfile import parse_log as solver_log

    return solver_log(deck.parent / log)


def test_the_bundled_solver_runs_the_palate_deck_unmodified_and_tv_touches(model, tmp_path):
    from tonguepipe.studies.archive import final_arrays, parse_log

    deck = write_run_deck(model.folder, {"TV": 0.35}, tmp_path / "run", DeckOptions(standalone=True))
    _solve_bundled(deck)
    log = parse_log(deck.parent / "run.log")       # the log harvest reads, with FEBio's contact records
    assert log.ok
    raw = final_arrays(log)
    pal = model.palate_mesh()
    c = contact_of(raw, pal.dorsum, model.mesh().points, model.mesh().surface_nodes, "bundled")
    assert c["area"] > 0 and 0 < c["peak"] < 0.5


@pytest.mark.skipif(find_febio() is None, reason="FEBio 4.11 not found ($TONGUEPIPE_FEBIO, febio4 on PATH or the "
                    "shared folder): the bundled solver is compared with it on the same deck")
def test_the_bundled_solver_agrees_with_febio_on_a_palate_deck(model, tmp_path):
    deck = write_run_deck(model.folder, {"TV": 0.35, "GG": 0.175}, tmp_path / "run", DeckOptions(standalone=True))
    subprocess.run([find_febio(), "-i", deck.name, "-o", "febio.log", "-silent"], cwd=deck.parent,
                   capture_output=True, timeout=600, check=True)
    from tonguepipe.solver.logfile import parse_log as solver_log

    ours, febio = _solve_bundled(deck, "ours.log"), solver_log(deck.parent / "febio.log")
    assert ours.counters == febio.counters
    u, uf = ours.final().values, febio.final().values
    assert np.abs(u - uf).max() <= 1e-6 * np.abs(uf).max()          # issue 31: ≤ 1e-6 of max|u|
    p, pf = (x.final("contact pressure;contact gap").values[:, 0] for x in (ours, febio))
    assert pf.max() > 0 and np.abs(p - pf).max() <= 1e-5 * pf.max()
    assert np.isclose(ours.final("contact area").values[0, 0], febio.final("contact area").values[0, 0], rtol=1e-6)


def test_a_palate_study_runs_exact_and_says_why(model, tmp_path):
    from tonguepipe.dispatch import RunSettings, solve_settings
    from tonguepipe.studies import create_study, load_study, read_done
    from tonguepipe.studies.settings import CreateSettings, DesignChoice, ModelSource
    from tonguepipe.workflow import run

    csv = tmp_path / "d.csv"
    csv.write_text("TV\n0.35\n")
    create_study("p", CreateSettings(DesignChoice("csv", csv_path=csv), ModelSource(model_dir=model.folder),
                                     strategy="family"), root=tmp_path)
    st = load_study(tmp_path / "p")
    out = run(st, RunSettings(solve=solve_settings(strategy="family"), jobs=1))
    assert out.exit_status == 0 and len(out.notes) == 1 and "palate" in out.notes[0]
    assert read_done(st.run_dir(st.run_ids[0]))["attempts"][-1]["path"] == "exact"
