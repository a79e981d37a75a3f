"""`study run --plot` keeps each run's .xplt; `tonguepipe export vtu` writes a VTU per run and a .pvd.

One real study on the DEV tongue model (two runs, bundled solver): the exported fields are checked against
the solver's own plot file of the same run, read back through meshio and the .xplt reader.
"""

from __future__ import annotations

import subprocess
import sys

import meshio
import numpy as np
import pytest
from _fixtures import DEV_CONTROLS, PLOTTED_ROWS, cli_env, dev_model, levels_csv

from tonguepipe.export.vtu import read_pvd, read_pvd_labels, von_mises, write_pvd
from tonguepipe.solver.xplt import read_xplt

ROWS = PLOTTED_ROWS   # the runs of conftest.plotted_study


def test_study_run_plot_keeps_each_runs_plot_file(plotted_study):
    folder, _ = plotted_study
    runs = sorted((folder / "runs").iterdir())
    assert len(runs) == 2
    for run in runs:
        x = read_xplt(run / "run.xplt")
        np.testing.assert_allclose(x.times(), [0.0, 0.1], rtol=1e-6)   # PLOT_FINAL: reference and final state
        assert x.compression == 1 and [d["name"] for d in x.domains()] == ["SL", "TV", "VR", "GG", "mucosa"]


@pytest.fixture(scope="module")
def exported(plotted_study, tmp_path_factory):
    """The study exported once by `tonguepipe export vtu`: (study folder, output folder)."""
    folder, env = plotted_study
    out = tmp_path_factory.mktemp("export") / "vtu"
    r = subprocess.run([sys.executable, "-m", "tonguepipe", "export", "vtu", "p", "--out", str(out)], env=env,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return folder, out


def test_export_vtu_matches_the_solvers_plot_file(exported):
    folder, out = exported
    sets = read_pvd(out / "p.pvd")
    assert [t for t, _ in sets] == [0.0, 1.0]
    for (_, path), levels in zip(sets, ROWS, strict=True):
        m = meshio.read(path)
        assert {f"activation_{c}" for c in DEV_CONTROLS} <= set(m.field_data)
        assert float(m.field_data["activation_GG"][0]) == pytest.approx(levels.get("GG", 0.0))
        x = read_xplt(folder / "runs" / path.stem / "run.xplt")
        np.testing.assert_allclose(m.point_data["displacement"], x.state_data(-1, "displacement")[0], atol=1e-6)
        stress = np.concatenate(m.cell_data["stress"])
        ref = np.concatenate(x.state_data(-1, "stress"))
        # the store keeps float32 displacements: the re-evaluated stress agrees to ~1e-5 of its scale
        assert np.abs(stress - ref).max() <= 1e-4 * np.abs(ref).max()
        np.testing.assert_allclose(np.concatenate(m.cell_data["J"]),
                                   np.concatenate(x.state_data(-1, "relative volume")).ravel(), atol=1e-5)
        np.testing.assert_allclose(np.concatenate(m.cell_data["von_mises"]), von_mises(stress), rtol=1e-5)
        muscle = np.concatenate(m.cell_data["muscle"])
        assert np.bincount(muscle).tolist() == [len(d["ids"]) for d in x.domains()]


def _deck_fibres(deck) -> dict[str, np.ndarray]:
    """The unit fibres of each <ElementData type="fiber" elem_set=...> of a deck, read with lxml alone."""
    from lxml import etree

    out = {}
    for ed in etree.parse(str(deck)).getroot().iter("ElementData"):
        if ed.get("type") == "fiber":
            rows = sorted((int(e.get("lid")), [float(v) for v in e.text.split(",")]) for e in ed.iter("e"))
            a = np.array([r for _, r in rows])
            out[ed.get("elem_set")] = a / np.linalg.norm(a, axis=1, keepdims=True)
    return out


def test_export_vtu_carries_strain_fibres_muscle_names_and_labelled_steps(exported):
    """Read back by meshio: E = ½(FᵀF − I) and F·a0/|F·a0| with F from the file's own points and displacement
    (tet4: F = dx·dX⁻¹), a0 = the deck's fibres, zero fibres and NaN stretch in the mucosa, the muscle-name
    table; the .pvd labels each step by design row, run id and activations."""
    folder, out = exported
    sets = read_pvd(out / "p.pvd")
    labels = read_pvd_labels(out / "p.pvd")
    assert labels == [f"row 0, run {sets[0][1].stem}: SL 0.35 MPa", f"row 1, run {sets[1][1].stem}: GG 0.2, TV 0.1 MPa"]
    text = (out / "p.pvd").read_text()
    assert all(f"<!-- time step {k}: {label} -->" in text for k, label in enumerate(labels))
    fibres = _deck_fibres(folder.parent.parent / "model" / "model.feb")
    for _, path in sets:
        m = meshio.read(path)
        names = [k for k in m.field_data if k.startswith("muscle_")]
        assert names == ["muscle_SL", "muscle_TV", "muscle_VR", "muscle_GG", "muscle_mucosa"]
        assert [int(m.field_data[k][0]) for k in names] == [0, 1, 2, 3, 4]
        X, u = m.points, np.asarray(m.point_data["displacement"], float)
        conn = np.concatenate([b.data for b in m.cells])   # meshio joins the tet blocks into one
        cd = {k: np.concatenate(v) for k, v in m.cell_data.items()}
        dX = (X[conn[:, 1:]] - X[conn[:, :1]]).transpose(0, 2, 1)
        dx = dX + (u[conn[:, 1:]] - u[conn[:, :1]]).transpose(0, 2, 1)
        F = dx @ np.linalg.inv(dX)
        E = 0.5 * (np.einsum("mki,mkj->mij", F, F) - np.eye(3))
        E6 = E[:, [0, 1, 2, 0, 1, 0], [0, 1, 2, 1, 2, 2]]
        assert np.abs(cd["lagrange_strain"] - E6).max() <= 1e-5 * np.abs(E6).max()
        assert np.abs(E6).max() > 0.05
        seen_turn = 0.0
        for j, key in enumerate(names):
            name, rows = key.removeprefix("muscle_"), cd["muscle"] == j
            a0 = cd["fibre_reference"][rows]
            if name == "mucosa":
                assert not np.any(cd["fibre"][rows]) and not np.any(a0)
                assert np.isnan(cd["fibre_stretch"][rows]).all()
                continue
            np.testing.assert_allclose(a0, fibres[name], atol=1e-6)
            Fa = np.einsum("mij,mj->mi", F[rows], a0.astype(float))
            lam = np.linalg.norm(Fa, axis=1)
            np.testing.assert_allclose(cd["fibre"][rows], Fa / lam[:, None], atol=2e-6)
            np.testing.assert_allclose(cd["fibre_stretch"][rows], lam, rtol=2e-6)
            seen_turn = max(seen_turn, float(np.abs(cd["fibre"][rows] - a0).max()))
        assert seen_turn > 1e-2   # the fibres turn with the tongue


def test_export_of_unknown_run_is_a_one_line_error(plotted_study):
    _, env = plotted_study
    r = subprocess.run([sys.executable, "-m", "tonguepipe", "export", "vtu", "p", "--runs", "nosuchrun"], env=env,
                       capture_output=True, text=True)
    assert r.returncode != 0 and r.stderr.startswith("error:") and len(r.stderr.strip().splitlines()) == 1


def test_plot_on_a_study_whose_decks_never_plot_is_refused(tmp_path):
    model = dev_model(tmp_path / "model")
    env = cli_env(tmp_path)
    cmd = [sys.executable, "-m", "tonguepipe"]
    subprocess.run([*cmd, "study", "create", "n", "--design", "csv", "--csv",
                    str(levels_csv(tmp_path / "d.csv", ROWS[:1])), "--model", str(model)], env=env, check=True,
                   capture_output=True)
    deck = next((tmp_path / "runs" / "n" / "runs").iterdir()) / "run.feb"
    deck.write_text(deck.read_text().replace("PLOT_FINAL", "PLOT_NEVER"))   # a study written before plot files
    r = subprocess.run([*cmd, "study", "run", "n", "--plot"], env=env, capture_output=True, text=True)
    assert r.returncode != 0 and "PLOT_NEVER" in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_pvd_round_trip(tmp_path):
    p = write_pvd(tmp_path / "s.pvd", [(0, "a.vtu"), (1, "b b.vtu")], comment="runs -- two")
    assert read_pvd(p) == [(0.0, tmp_path / "a.vtu"), (1.0, tmp_path / "b b.vtu")]
    assert read_pvd_labels(p) == ["", ""]
    p = write_pvd(tmp_path / "l.pvd", [(0, "a.vtu", 'row 0, run a: SL 0.35 MPa <"--">')])
    assert read_pvd_labels(p) == ['row 0, run a: SL 0.35 MPa <"--">'] and read_pvd(p) == [(0.0, tmp_path / "a.vtu")]


def test_export_picture_draws_a_vtu_and_names_unknown_fields(plotted_study, tmp_path):
    folder, env = plotted_study
    cmd = [sys.executable, "-m", "tonguepipe", "export"]
    subprocess.run([*cmd, "vtu", "p", "--out", str(tmp_path / "vtu")], env=env, check=True, capture_output=True)
    vtu = sorted((tmp_path / "vtu").glob("*.vtu"))[0]
    r = subprocess.run([*cmd, "picture", str(vtu), "--out", str(tmp_path / "a.png")], env=env, capture_output=True,
                       text=True)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "a.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and (tmp_path / "a.png").stat().st_size > 20000
    r = subprocess.run([*cmd, "picture", str(vtu), "--field", "muscle", "--views", "top", "--out",
                        str(tmp_path / "b.png")], env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    r = subprocess.run([*cmd, "picture", str(vtu), "--field", "nope", "--out", str(tmp_path / "c.png")], env=env,
                       capture_output=True, text=True)
    assert r.returncode != 0 and "no field 'nope'" in r.stderr and "von_mises" in r.stderr
    assert not (tmp_path / "c.png").exists()


def test_run_fields_of_a_muscle_material_model_carry_the_activation(tmp_path):
    """A model of ``assign --muscle-law muscle``: its laws read the activation from the run deck's curves, so
    the exported fields set them to the levels' values (at F = I: σ = dev(smax·activation a⊗a) in SL)."""
    from dataclasses import replace

    from block_model import block_anatomy, box_mesh

    from tonguepipe.assign import assign_properties, load_scheme
    from tonguepipe.deck.model_dir import write_model_dir
    from tonguepipe.deck.run import write_run_deck
    from tonguepipe.export.vtu import RunFields

    mesh = box_mesh(n=(6, 11, 5))
    a = assign_properties(block_anatomy(), mesh, replace(load_scheme("symmetric"), muscle_law="muscle"))
    write_model_dir(a, mesh, tmp_path / "model", base="box", mesh_hash_hex="0" * 64)
    deck = write_run_deck(tmp_path / "model", {"SL": 0.35}, tmp_path / "run")
    rf = RunFields(deck, tmp_path / "model")
    out = rf.fields(np.zeros((rf.model.n_nodes, 3)), {"SL": 0.175})
    names = rf.domain_names
    sl, gg = out[names.index("SL")]["stress"], out[names.index("GG")]["stress"]
    fib = np.asarray(rf.mech.domains[names.index("SL")].elem_fibres, float)
    fib = fib / np.linalg.norm(fib, axis=1, keepdims=True)
    A = np.einsum("ni,nj->nij", fib, fib)
    want = 0.175 * (A - np.eye(3) / 3.0)
    voigt = np.stack([want[:, i, j] for i, j in ((0, 0), (1, 1), (2, 2), (0, 1), (1, 2), (0, 2))], axis=1)
    np.testing.assert_allclose(sl, voigt, atol=1e-12)
    assert np.abs(gg).max() < 1e-12
    assert rf.model.ramp is None
