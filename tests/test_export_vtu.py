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
from test_study_devmodel import DEV_CONTROLS, cli_env, dev_model, levels_csv

from tonguepipe.export.vtu import read_pvd, von_mises, write_pvd
from tonguepipe.solver.xplt import read_xplt

ROWS = [{"SL": 0.35}, {"GG": 0.2, "TV": 0.1}]


@pytest.fixture(scope="module")
def plotted_study(tmp_path_factory):
    """A two-run study run with --plot and harvested, through the CLI."""
    tmp = tmp_path_factory.mktemp("plotted")
    model = dev_model(tmp / "model")
    env = cli_env(tmp)
    cmd = [sys.executable, "-m", "tonguepipe"]
    subprocess.run([*cmd, "study", "create", "p", "--design", "csv", "--csv", str(levels_csv(tmp / "d.csv", ROWS)),
                    "--model", str(model)], env=env, check=True, capture_output=True)
    r = subprocess.run([*cmd, "study", "run", "p", "--plot", "-j", "1", "-q"], env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return tmp / "runs" / "p", env


def test_study_run_plot_keeps_each_runs_plot_file(plotted_study):
    folder, _ = plotted_study
    runs = sorted((folder / "runs").iterdir())
    assert len(runs) == 2
    for run in runs:
        x = read_xplt(run / "run.xplt")
        np.testing.assert_allclose(x.times(), [0.0, 0.1], rtol=1e-6)   # PLOT_FINAL: reference and final state
        assert x.compression == 1 and [d["name"] for d in x.domains()] == ["SL", "TV", "VR", "GG", "mucosa"]


def test_export_vtu_matches_the_solvers_plot_file(plotted_study, tmp_path):
    folder, env = plotted_study
    out = tmp_path / "vtu"
    r = subprocess.run([sys.executable, "-m", "tonguepipe", "export", "vtu", "p", "--out", str(out)], env=env,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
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
