"""The §4.8 mesh validation: its measures on known arrays, and the command end to end on a tiny series
(the block volume of block_model.py, two structured meshes, two SL runs each with the bundled solver)."""

from __future__ import annotations

import json

import numpy as np
import pytest
from block_model import block_anatomy, box_mesh

from tonguepipe import cli
from tonguepipe.validation import criteria


def test_von_mises_of_known_stresses():
    s = np.array([[1.0, 0, 0, 0, 0, 0], [1.0, 1.0, 1.0, 0, 0, 0], [0, 0, 0, 1.0, 0, 0], [2.0, -1.0, 0, 0, 0.5, 0]])
    np.testing.assert_allclose(criteria.von_mises(s), [1.0, 0.0, np.sqrt(3.0), np.sqrt(7.0 + 0.75)])


def test_jacobians_volumes_and_diagnostics():
    pts = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]], float)
    tets = np.array([[0, 1, 2, 3], [1, 2, 3, 4]])
    assert criteria.tet_volumes(pts, tets)[0] == pytest.approx(1 / 6)
    u = np.zeros_like(pts)
    u[:, 2] = 0.1 * pts[:, 2]  # stretch z by 10 %: J = 1.1 everywhere
    np.testing.assert_allclose(criteria.jacobians(pts, tets, u), 1.1)
    stresses = np.array([[0.5, 0, 0, 0, 0, 0], [3.0, 0, 0, 0, 0, 0]])
    d = criteria.diagnose(pts, tets, u, fixed=np.array([4]), stresses=stresses)
    assert d.j_min == pytest.approx(1.1) and d.volume_change == pytest.approx(0.1)
    assert d.vm_peak == pytest.approx(0.5) and d.vm_peak_element == 0  # element 1 touches the clamp
    assert d.vm_peak_clamped == pytest.approx(3.0)


def test_tip_box_uses_reference_centroids_and_drops_clamped_elements():
    pts = np.array([[56, 101, 29], [57, 101.5, 29], [56.5, 102, 30], [56.5, 101.2, 31],
                    [56, 90, 20], [57, 90, 20], [56, 91, 21], [57, 91, 22]], float)
    tets = np.array([[0, 1, 2, 3], [4, 5, 6, 7], [0, 1, 2, 7]])
    np.testing.assert_array_equal(criteria.tip_box(pts, tets, fixed=np.array([], int)), [True, False, False])
    np.testing.assert_array_equal(criteria.tip_box(pts, tets, fixed=np.array([3])), [False, False, False])


def test_displacement_at_a_material_point_interpolates_linear_fields_exactly_and_clips_outside():
    m = box_mesh(n=(3, 4, 3))
    P, T = np.asarray(m.points, float), np.asarray(m.tets)
    u = P @ np.array([[0.1, 0.0, 0.3], [0.0, -0.2, 0.0], [0.05, 0.0, 0.1]]) + np.array([1.0, 2.0, 3.0])
    x = P.mean(axis=0) + 0.123
    got, off = criteria.displacement_at(P, T, u, x)
    assert off == 0.0 or off < 1e-12
    np.testing.assert_allclose(got, x @ np.array([[0.1, 0.0, 0.3], [0.0, -0.2, 0.0], [0.05, 0.0, 0.1]])
                               + np.array([1.0, 2.0, 3.0]), rtol=1e-12, atol=1e-12)
    outside = P.max(axis=0) + np.array([0.0, 5.0, 0.0])
    got, off = criteria.displacement_at(P, T, u, outside)
    assert off > 4.0 and np.all(got >= u.min(axis=0) - 1e-12) and np.all(got <= u.max(axis=0) + 1e-12)


def test_selection_is_the_coarsest_mesh_from_which_all_finer_are_within_tolerance():
    nodes = np.array([1000, 15000, 46000, 106000, 180000])
    full = np.array([False, True, True, False, True])  # 106k fails: only 180k qualifies from there on
    assert criteria.select_mesh(nodes, {"full": full}) == 4
    full[3] = True
    half = np.array([False, False, True, True, True])
    assert criteria.select_mesh(nodes, {"full": full, "half": half}) == 2
    tip = np.array([[0.0, 1.0, 2.0], [0.02, 1.0, 2.5], [0.05, 1.0, 2.0]])
    np.testing.assert_array_equal(criteria.within_tolerance(tip, tip[0], (0.029, 0.029, 0.79)), [True, True, False])


@pytest.fixture(scope="module")
def tiny_series(tmp_path_factory):
    from tonguepipe.anatomy.formats import write_anatomy
    from tonguepipe.mesh.io import write_ascii

    root = tmp_path_factory.mktemp("meshval")
    write_anatomy(block_anatomy(), root / "anatomy")
    for name, n in (("coarse", (4, 8, 3)), ("fine", (6, 11, 5))):
        (root / name).mkdir()
        write_ascii(box_mesh(n=n), root / name / "mesh")
    return root


def test_validate_mesh_runs_a_tiny_series_end_to_end_and_resumes(tiny_series, capsys):
    root = tiny_series
    args = ["validate", "mesh", "--anatomy", str(root / "anatomy"), "--out", str(root / "out"),
            "--meshes", f"{root / 'coarse'},{root / 'fine'}", "--tip-box", "12,18,44,10",
            "--archive", str(root / "archive")]
    assert cli.main(args) == 0
    result = json.loads((root / "out" / "meshval.json").read_text())
    # the reproduction archive holds the series as it finished, with per-mesh time and memory in provenance
    assert json.loads((root / "archive" / "meshval.json").read_text()) == result
    assert (root / "archive" / "meshval.md").read_text() == (root / "out" / "meshval.md").read_text()
    assert (root / "archive" / "figures" / "meshval-tip-displacement.png").stat().st_size > 0
    prov = json.loads((root / "archive" / "provenance.json").read_text())
    assert [m["folder"] for m in prov["meshval"]["meshes"]] == ["coarse", "fine"]
    assert all(m["solver_wall_s"] > 0 and m["peak_rss_mb"] > 0 for m in prov["meshval"]["meshes"])
    assert prov["machine"]["cores"] >= 1 and prov["git_commit"]
    rows = result["rows"]
    assert [r["status"] for r in rows] == ["ok", "ok"]
    assert result["finest"]["folder"] == "fine" and result["selected"]["folder"] in ("coarse", "fine")
    fine = rows[1]
    assert fine["tip_xyz"][1] == pytest.approx(46.5)  # the front-most node of the box
    assert fine["full"]["within_tolerance"] and fine["half"]["within_tolerance"]  # the finest, of itself
    assert fine["box_elements"] > 0 and fine["full"]["box_vm_mean"] > 0
    for r in rows:
        # the default: the family strategy (a mesh's first run from zero by the fast strategy, the other one
        # continued from it or, equally near zero, also from zero)
        assert {r["full"]["solve_path"], r["half"]["solve_path"]} <= {"fast", "family"}
        d = r["full"]["diagnostics"]
        assert 0.5 < d["j_min"] <= 1.0 <= d["j_max"] < 1.5 and abs(d["volume_change"]) < 0.01
        # SL shortens its layer: the front-most node moves back, and half activation moves it less
        assert r["full"]["tip_u"][1] < r["half"]["tip_u"][1] < 0
    # IL and SG alone beside §4.8's SL runs: measured against the finest mesh, with the density each needs,
    # and each mesh's solver time and the workers' memory
    for m in ("IL", "SG"):
        assert fine[m]["status"] == "ok" and fine[m]["within_tolerance"]
        assert result["muscles"][m]["needs_nodes"] in [r["nodes"] for r in rows]
    assert all(r["solver_wall_s"] > 0 and r["peak_rss_mb"] > 50 for r in rows)
    assert "IL needs:" in (root / "out" / "meshval.md").read_text()
    # the displacement at a fixed material point beside each mesh's own front-most node (a diagnostic)
    assert all(len(r["full"]["reference_u"]) == 3 for r in rows)
    assert result["reference_point"]["point_mm"] == list(criteria.TIP_REFERENCE_MM)
    assert fine["full"]["reference_within_tolerance"]
    for name in ("meshval.md", "meshval.csv", "meshval-sl-volume.png", "meshval-tip-displacement.png",
                 "meshval-tip-stress.png", "meshval-box-volume.png"):
        assert (root / "out" / name).stat().st_size > 0, name
    capsys.readouterr()
    assert cli.main(args) == 0  # everything is reused: no solve runs again
    assert "0 ok, 0 failed, 4 reused" in capsys.readouterr().out
    (root / "out" / "models" / "fine" / "mesh.npz").unlink()  # a model from before mesh.npz existed
    assert cli.main(args) == 0  # the model is rebuilt, the same model.feb comes back: the runs are reused
    assert (root / "out" / "models" / "fine" / "mesh.npz").is_file()
    assert capsys.readouterr().out.count("0 ok, 0 failed, 4 reused") == 2


def test_validate_mesh_strategy_reaches_the_solver(tiny_series):
    root = tiny_series
    out = root / "out-fast"
    assert cli.main(["validate", "mesh", "--anatomy", str(root / "anatomy"), "--out", str(out), "--meshes",
                     f"{root / 'coarse'},{root / 'fine'}", "--tip-box", "12,18,44,10", "--strategy", "fast"]) == 0
    done = sorted((out / "studies").glob("*/runs/*/done.json"))
    assert len(done) == 8 and {json.loads(p.read_text())["path"] for p in done} == {"fast"}
    rows = json.loads((out / "meshval.json").read_text())["rows"]
    assert [(r["full"]["solve_path"], r["half"]["solve_path"]) for r in rows] == [("fast", "fast")] * 2


@pytest.mark.parametrize("extra, message", [
    (["--meshes", "coarse"], "at least two meshes"),
    (["--meshes", "coarse,missing"], "mesh not found: missing"),
    (["--nodes", "1000", "--tip-box", "1,2,3"], "--tip-box"),
    (["--nodes", "10,x"], "--nodes"),
    (["--meshes", "coarse,fine", "--backend", "febio", "--strategy", "fast"], "--strategy fast needs the bundled"),
])
def test_validate_mesh_bad_input_is_one_line(tiny_series, capsys, monkeypatch, extra, message):
    monkeypatch.chdir(tiny_series)
    code = cli.main(["validate", "mesh", "--anatomy", str(tiny_series / "anatomy"), "--out",
                     str(tiny_series / "bad"), *extra])
    err = capsys.readouterr().err
    assert code != 0 and message in err and err.count("\n") == 1
    assert not (tiny_series / "bad").exists()  # nothing started


def test_laminae_check_counts_populated_laminae_and_judges_thickness(tiny_series):
    from tonguepipe.anatomy.formats import read_anatomy
    from tonguepipe.assign import assign_properties, load_scheme
    from tonguepipe.mesh.io import read_mesh
    from tonguepipe.validation.laminae import MIN_THICKNESS_OVER_EDGE, lamina_stats

    mesh = read_mesh(tiny_series / "fine" / "mesh")
    anatomy = read_anatomy(tiny_series / "anatomy")
    rows = [lamina_stats(assign_properties(anatomy, mesh, load_scheme("symmetric"), n_laminae=n), mesh, n)
            for n in (4, 100)]
    few, many = rows
    assert few["laminae_with_elements"] == 4 and few["thickness_over_edge"] > many["thickness_over_edge"]
    assert few["carries"] == (few["thickness_over_edge"] >= MIN_THICKNESS_OVER_EDGE)
    assert not many["carries"]  # 100 laminae on a 4 mm mesh of a 40 mm block: far thinner than an element
    assert many["laminae_with_elements"] <= 100
