"""The `tonguepipe assign` and `tonguepipe deck` commands end to end on the hand-built volume and mesh."""

from __future__ import annotations

import json

import pytest
from block_model import block_anatomy, box_mesh

from tonguepipe import cli
from tonguepipe.anatomy import formats
from tonguepipe.mesh import io as mesh_io


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    root = tmp_path_factory.mktemp("cli")
    formats.write_anatomy(block_anatomy(), root / "anatomy")
    mesh_io.write_ascii(box_mesh(), root / "box")
    return root


def _run(capsys, *argv):
    code = cli.main([str(a) for a in argv])
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.fixture(scope="module")
def model(inputs):
    code = cli.main(["assign", "--mesh", str(inputs / "box"), "--anatomy", str(inputs / "anatomy"),
                     "--scheme", "symmetric", "--out", str(inputs / "model")])
    assert code == 0
    return inputs / "model"


def test_assign_writes_the_model_folder_and_reports(inputs, capsys):
    code, out, err = _run(capsys, "assign", "--mesh", inputs / "box", "--anatomy", inputs / "anatomy",
                          "--scheme", "antisymmetric", "--out", inputs / "anti")
    assert code == 0, err
    assert "GG_L" in out and "fixed nodes per attachment site" in out and "26-neighbour fallback" in out
    for f in ("model.feb", "model.json", "box_geometry.txt", "box_elementdata.txt", "box_boundaries.txt", "box_aux.txt"):
        assert (inputs / "anti" / f).is_file(), f
    info = json.loads((inputs / "anti" / "model.json").read_text())
    assert len(info["controls"]) == 14 and len(info["mesh_hash"]) == 64


def test_assign_info_and_schemes(model, capsys):
    code, out, _ = _run(capsys, "assign", "info", model)
    assert code == 0 and "SL" in out and "control" in out
    code, out, _ = _run(capsys, "assign", "schemes")
    assert code == 0 and "halle" in out and "AGG PGG" in out
    code, out, _ = _run(capsys, "assign", "info", model, "--json")
    doc = json.loads(out)
    assert code == 0 and "SL" in doc["controls"] and doc["control_elements"]["SL"] > 0


def test_deck_write_and_check(model, tmp_path, capsys):
    code, out, err = _run(capsys, "deck", "write", "--model", model, "--set", "SL=0.35", "--out", tmp_path / "r")
    assert code == 0, err
    code, out, err = _run(capsys, "deck", "check", tmp_path / "r" / "run.feb")
    assert code == 0 and "valid" in out


@pytest.mark.parametrize("argv, msg", [
    (["deck", "write", "--model", "{model}", "--set", "XX=0.35", "--out", "{tmp}/r"], "unknown control"),
    (["deck", "write", "--model", "{model}", "--set", "SL", "--out", "{tmp}/r"], "CONTROL=MPa"),
    (["deck", "write", "--model", "{tmp}/nomodel", "--out", "{tmp}/r"], "model.json"),
    (["assign", "--mesh", "{inputs}/box", "--anatomy", "{inputs}/anatomy", "--scheme", "nosuch", "--out", "{tmp}/m"], "neither a built-in scheme"),
    (["assign", "--mesh", "{inputs}/nomesh", "--anatomy", "{inputs}/anatomy", "--out", "{tmp}/m"], "nomesh"),
])
def test_bad_input_is_one_line_and_non_zero(model, inputs, tmp_path, capsys, argv, msg):
    argv = [a.format(model=model, tmp=tmp_path, inputs=inputs) for a in argv]
    code, out, err = _run(capsys, *argv)
    assert code != 0
    assert err.startswith("error: ") and msg in err and err.count("\n") == 1


def test_mesh_outside_the_volume_and_empty_site_are_one_line_errors(inputs, tmp_path, capsys):
    import shutil

    from tonguepipe.mesh.io import write_ascii
    from tonguepipe.model import Mesh

    m = box_mesh()
    write_ascii(Mesh(points=m.points + [0.0, 100.0, 0.0], tets=m.tets), tmp_path / "far")
    code, _, err = _run(capsys, "assign", "--mesh", tmp_path / "far", "--anatomy", inputs / "anatomy", "--out", tmp_path / "m1")
    assert code != 0 and err.startswith("error: mesh outside the volume") and err.count("\n") == 1
    shutil.copytree(inputs / "anatomy", tmp_path / "anat")
    (tmp_path / "anat" / "attachments" / "gg_hyoid.txt").write_text("")
    code, _, err = _run(capsys, "assign", "--mesh", inputs / "box", "--anatomy", tmp_path / "anat", "--out", tmp_path / "m2")
    assert code != 0 and "gg_hyoid" in err and "empty" in err and err.count("\n") == 1


def test_render_writes_a_png(model, tmp_path, capsys):
    code, out, err = _run(capsys, "assign", "render", model, "--out", tmp_path / "map.png")
    assert code == 0, err
    assert (tmp_path / "map.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_model_vtu_round_trips_through_meshio(model):
    """model.vtu holds the assignment for ParaView: the same per-element arrays as assignment.npz."""
    import meshio
    import numpy as np

    m = meshio.read(model / "model.vtu")
    info = json.loads((model / "model.json").read_text())
    assert info["vtu_file"] == "model.vtu" and m.points.shape == (info["n_nodes"], 3)
    with np.load(model / "assignment.npz") as z:
        for key in ("control", "tissue", "fibre", "tv_lamina", "gg_lamina"):
            np.testing.assert_array_equal(np.concatenate(m.cell_data[key]), z[key], err_msg=key)
    assert int(m.point_data["fixed"].sum()) == info["fixed_total"]


def test_assign_muscle_law_option(inputs, capsys):
    code, out, err = _run(capsys, "assign", "--mesh", inputs / "box", "--anatomy", inputs / "anatomy",
                          "--scheme", "symmetric", "--muscle-law", "muscle", "--out", inputs / "mus")
    assert code == 0, err
    assert "muscle law: muscle" in out
    assert json.loads((inputs / "mus" / "model.json").read_text())["muscle_law"] == "muscle"
    code, out, err = _run(capsys, "assign", "--mesh", inputs / "box", "--anatomy", inputs / "anatomy",
                          "--muscle-law", "blemker", "--out", inputs / "bad")
    assert code == 1 and not (inputs / "bad" / "model.json").exists()
    assert err.count("\n") == 1 and "muscle_law must be one of trans-iso-mr, muscle" in err
