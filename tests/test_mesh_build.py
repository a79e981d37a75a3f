"""Volume -> surface -> tets (tonguepipe.mesh.build) and the `tonguepipe mesh` commands, on a small blob."""

import csv
import json

import numpy as np
import pytest

from tonguepipe.cli import main
from tonguepipe.errors import MeshError
from tonguepipe.mesh import io as mio
from tonguepipe.mesh import quality, surface
from tonguepipe.mesh.build import BuildOptions, build, build_mesh
from tonguepipe.model import Anatomy

SPACING = 0.33


def curved_blob(shape=(48, 60, 44)) -> Anatomy:
    """A bent ellipsoid (mucosa shell around GG) in the superior half of the grid (small k)."""
    I, J, K = shape
    i, j, k = np.meshgrid(np.arange(I), np.arange(J), np.arange(K), indexing="ij")
    x, y, z = (i - I / 2) / (0.42 * I), (j - J / 2) / (0.45 * J), (k - 0.35 * K) / (0.3 * K)
    z = z - 0.5 * y**2  # the dorsum arches upwards (k decreases superiorly)
    r = x**2 + y**2 + z**2
    labels = np.zeros(shape, np.uint8)
    labels[r < 1] = 1 << 7  # mucosa (bit 8)
    labels[r < 0.8] = 1  # GG (bit 1)
    return Anatomy(labels=labels, spacing=SPACING)


@pytest.fixture(scope="module")
def blob():
    return curved_blob()


@pytest.fixture(scope="module")
def built(blob):
    return build(blob, BuildOptions(target_nodes=900))


def tissue_volume(anatomy):
    return np.count_nonzero(anatomy.labels) * anatomy.spacing**3


def test_built_mesh_hits_the_node_target_and_is_valid(built, blob):
    mesh = built.mesh
    assert abs(mesh.n_nodes / 900 - 1) <= 0.10
    assert mesh.signed_volumes.min() > 0  # FEBio order: (p1-p0)x(p2-p0)·(p3-p0) > 0
    assert abs(mesh.signed_volumes.sum() / tissue_volume(blob) - 1) < 0.02
    rep = quality.report(mesh, reference_volume=tissue_volume(blob))
    assert rep["valid"], rep["failures"]
    assert rep["boundary_edges_not_in_two_faces"] == 0 and rep["inconsistently_oriented_edges"] == 0
    assert rep["min_dihedral_deg"] > 5
    assert rep["max_normal_angle_deg"] < 60 and rep["sharp_edge_fraction"] == 0  # smooth, no voxel steps
    faces = surface.boundary_faces(mesh.tets)
    assert np.isclose(surface.enclosed_volume(mesh.points, faces), mesh.signed_volumes.sum())


def test_mesh_is_in_the_mesh_frame(built, blob):
    # The blob lies in the superior part (small k); the frame's z = s·(K-1-k) puts it high in z.
    K = blob.shape[2]
    z = built.mesh.points[:, 2]
    k_voxels = np.argwhere(blob.labels)[:, 2]
    assert z.max() == pytest.approx(SPACING * (K - 1 - k_voxels.min()), abs=0.5)
    assert z.min() == pytest.approx(SPACING * (K - 1 - k_voxels.max()), abs=0.5)
    lo = built.mesh.points[:, :2].min(axis=0)
    ij_min = np.argwhere(blob.labels)[:, :2].min(axis=0) * SPACING
    assert np.allclose(lo, ij_min, atol=0.5)


def test_build_is_deterministic_and_edge_length_mode_works(blob, built):
    again = build_mesh(blob, target_nodes=900)
    assert np.array_equal(again.tets, built.mesh.tets) and np.array_equal(again.points, built.mesh.points)
    coarse = build(blob, BuildOptions(edge_length=2.0))
    assert coarse.mesh.n_nodes < built.mesh.n_nodes
    assert 1.4 < coarse.report["mean_edge_mm"] < 3.0


def test_bad_requests_are_mesh_errors(blob):
    with pytest.raises(MeshError, match="exactly one"):
        build(blob, BuildOptions())
    with pytest.raises(MeshError, match="no tissue"):
        build_mesh(Anatomy(labels=np.zeros((8, 8, 8), np.uint8)), target_nodes=500)


@pytest.fixture(scope="module")
def anatomy_dir(tmp_path_factory, blob):
    from tonguepipe.anatomy.formats import write_anatomy

    return write_anatomy(blob, tmp_path_factory.mktemp("anat") / "blob")


def test_cli_build_info_render_convert(tmp_path, anatomy_dir, capsys, monkeypatch):
    out = tmp_path / "m"
    monkeypatch.setenv("FORCE_COLOR", "1")  # progress is drawn on a terminal only; rich takes this as one
    assert main(["mesh", "build", "--anatomy", str(anatomy_dir), "--nodes", "700", "--out", str(out)]) == 0
    err = capsys.readouterr().err  # each stage, with its time, once it ends
    assert "mesh build: surface: marching cubes and Taubin smoothing (" in err and "mesh build: quality checks (" in err
    monkeypatch.delenv("FORCE_COLOR")
    for name in ("mesh_node.ascii", "mesh_element.ascii", "mesh.json", "mesh.vtu"):
        assert (out / name).is_file()
    doc = json.loads((out / "mesh.json").read_text())
    assert doc["report"]["valid"] and doc["options"]["target_nodes"] == 700
    assert doc["source"]["anatomy"].endswith("blob") and len(doc["mesh_hash"]) == 64
    assert abs(doc["nodes"] / 700 - 1) <= 0.1
    capsys.readouterr()
    assert main(["mesh", "info", str(out)]) == 0
    text = capsys.readouterr().out
    assert "min_dihedral_deg" in text and "volume_error" in text and "yes" in text
    png = tmp_path / "m.png"
    assert main(["mesh", "render", str(out), "--out", str(png)]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert main(["mesh", "convert", str(out), str(tmp_path / "m.msh")]) == 0
    assert mio.read_mesh(tmp_path / "m.msh").n_el == doc["elements"]
    assert main(["mesh", "info", str(tmp_path / "m.msh"), "--anatomy", str(anatomy_dir)]) == 0


def test_cli_info_rejects_an_inverted_mesh(tmp_path, built, capsys):
    tets = built.mesh.tets.copy()
    tets[0] = tets[0][[0, 1, 3, 2]]
    base = tmp_path / "broken"
    mio.write_mesh(type(built.mesh)(built.mesh.points, tets), base)
    assert main(["mesh", "info", str(base)]) != 0
    assert "error:" in capsys.readouterr().err


def test_cli_series_writes_folders_and_summary(tmp_path, anatomy_dir):
    out = tmp_path / "series"
    assert (
        main(
            ["mesh", "series", "--anatomy", str(anatomy_dir), "--nodes", "400,1200", "--out", str(out), "-q"]
        )
        == 0
    )
    rows = list(csv.DictReader((out / "summary.csv").open()))
    assert [r["target_nodes"] for r in rows] == ["400", "1200"]
    assert all(r["status"] == "ok" for r in rows)
    assert int(rows[0]["nodes"]) < int(rows[1]["nodes"])
    assert (out / "n0000400" / "mesh_node.ascii").is_file()
    assert "| target_nodes |" in (out / "summary.md").read_text()


def test_cli_errors_are_one_line_and_non_zero(tmp_path, anatomy_dir, capsys):
    assert main(["mesh", "build", "--anatomy", str(anatomy_dir), "--out", str(tmp_path / "x")]) != 0
    assert "exactly one of --nodes" in capsys.readouterr().err
    assert main(["mesh", "info", str(tmp_path / "nothing")]) != 0
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "no such mesh" in err and err.count("\n") == 1
