"""App. A.2 node/element files and meshio formats (tonguepipe.mesh.io)."""

import numpy as np
import pytest
from _fixtures import cube_mesh

from tonguepipe.errors import InputFileError, MeshError
from tonguepipe.mesh import io as mio
from tonguepipe.model import Mesh


@pytest.fixture
def cube():
    points, tets = cube_mesh(n=2, size=10.0)
    return Mesh(points + np.array([0.1234567, 50.0, 20.0]), tets)


def test_ascii_round_trip_and_deterministic_bytes(tmp_path, cube):
    base = tmp_path / "Coarse"
    npath, epath = mio.write_mesh(cube, base)
    assert npath.name == "Coarse_node.ascii" and epath.name == "Coarse_element.ascii"
    first = npath.read_bytes() + epath.read_bytes()
    assert npath.read_text().splitlines()[0] == "1 0.123457 50.000000 20.000000"
    assert epath.read_text().splitlines()[0].split()[0] == "1"
    back = mio.read_mesh(base)
    assert np.allclose(back.points, cube.points, atol=5e-7)
    assert np.array_equal(back.tets, cube.tets)
    assert back.signed_volumes.min() > 0  # order kept: positive Jacobians survive the round trip
    mio.write_mesh(back, base)
    assert npath.read_bytes() + epath.read_bytes() == first
    # Either file, or the folder-less base, names the same mesh.
    assert np.array_equal(mio.read_mesh(npath).tets, cube.tets)
    assert np.array_equal(mio.read_mesh(epath).tets, cube.tets)
    assert not list(tmp_path.glob(".*"))  # no temp files left behind


def test_reader_accepts_commas_comments_and_gapped_ids(tmp_path):
    base = tmp_path / "m"
    mio.node_path(base).write_text("*NODE\n10, 0.0, 0.0, 0.0\n20,1,0,0\n\n30 0 1 0\n# comment\n40\t0\t0\t1\n")
    mio.element_path(base).write_text("*ELEMENT, TYPE=C3D4\n7, 10, 20, 30, 40\n")
    m = mio.read_mesh(base)
    assert m.tets.tolist() == [[0, 1, 2, 3]]
    assert np.allclose(m.points[3], [0, 0, 1])


@pytest.mark.parametrize(
    ("nodes", "elements", "error", "message"),
    [
        ("1 0 0 0\n2 1 0 0\n2 0 1 0\n4 0 0 1\n", "1 1 2 3 4\n", MeshError, "line 3: repeated node id 2"),
        (
            "1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n",
            "1 1 2 3 4\n1 1 2 4 3\n",
            MeshError,
            "line 2: repeated element",
        ),
        ("1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n", "1 1 2 3 5\n", MeshError, "line 1: node id 5 out of range"),
        ("1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n", "1 0 2 3 4\n", MeshError, "node id 0 out of range"),
        ("1 0 0 0\n2 1 0\n3 0 1 0\n4 0 0 1\n", "1 1 2 3 4\n", InputFileError, "line 2: expected 4 columns"),
        ("1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n", "1 1 2 3\n", InputFileError, "line 1: expected 5 columns"),
        ("1 0 0 0\n2 1 0 x\n3 0 1 0\n4 0 0 1\n", "1 1 2 3 4\n", InputFileError, "line 2: not a number"),
        ("1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n", "1 1 2 3 3.5\n", InputFileError, "must be an integer"),
        ("1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n", "1 1 2 3 3\n", MeshError, "repeats a node"),
    ],
)
def test_malformed_files_are_rejected_with_file_and_line(tmp_path, nodes, elements, error, message):
    base = tmp_path / "bad"
    mio.node_path(base).write_text(nodes)
    mio.element_path(base).write_text(elements)
    with pytest.raises(error, match=message) as info:
        mio.read_mesh(base)
    assert "bad_" in str(info.value)  # the message names the file


def test_missing_mesh_is_an_input_error(tmp_path):
    with pytest.raises(InputFileError, match="no such mesh"):
        mio.read_mesh(tmp_path / "nothing")
    with pytest.raises(InputFileError, match="not a mesh folder"):
        mio.read_mesh(tmp_path)


@pytest.mark.parametrize("ext", [".vtu", ".msh", ".inp", ".vtk"])
def test_meshio_round_trip(tmp_path, cube, ext):
    path = tmp_path / f"cube{ext}"
    mio.write_mesh(cube, path)
    back = mio.read_mesh(path)
    assert np.allclose(back.points, cube.points)
    assert np.array_equal(back.tets, cube.tets)


def test_meshio_file_without_tets_is_rejected(tmp_path):
    import meshio

    path = tmp_path / "tri.vtu"
    meshio.write(path, meshio.Mesh(np.eye(3), [("triangle", np.array([[0, 1, 2]]))]))
    with pytest.raises(MeshError, match="no linear tetrahedra"):
        mio.read_mesh(path)


def test_xdmf_and_its_hdf5_are_written_under_their_final_names(tmp_path, cube, capsys):
    """`mesh convert m m.xdmf`: m.xdmf names m.h5, both are there, and no temporary file is left."""
    from tonguepipe import cli

    base = tmp_path / "m"
    mio.write_ascii(cube, base)
    out = tmp_path / "out"
    assert cli.main(["mesh", "convert", str(base), str(out / "m.xdmf")]) == 0
    assert "m.h5" in capsys.readouterr().out
    assert sorted(p.name for p in out.iterdir()) == ["m.h5", "m.xdmf"]
    assert "m.h5:/" in (out / "m.xdmf").read_text()
    back = mio.read_mesh(out / "m.xdmf")
    assert np.allclose(back.points, cube.points) and np.array_equal(back.tets, cube.tets)
    mio.write_mesh(cube, out / "m.xdmf")   # a second write replaces both
    assert sorted(p.name for p in out.iterdir()) == ["m.h5", "m.xdmf"]
