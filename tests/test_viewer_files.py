"""The Tongue Viewer's file formats (App. C, docs/design/pipeline.md §6): exact bytes, round trips and clear errors."""

from __future__ import annotations

import struct

import numpy as np
import pytest

from tonguepipe.analysis.nets import Net
from tonguepipe.errors import InputFileError
from tonguepipe.export import viewer_files as vf


def _net(sizes=(3, 4, 2), seed=0) -> Net:
    rng = np.random.default_rng(seed)
    W = [rng.normal(size=(a, b)) for a, b in zip(sizes[:-1], sizes[1:], strict=True)]
    b = [rng.normal(size=s) for s in sizes[1:]]
    return Net(weights=W, biases=b, in_min=-rng.uniform(1, 2, sizes[0]), in_max=rng.uniform(1, 2, sizes[0]),
               out_min=-rng.uniform(1, 2, sizes[-1]), out_max=rng.uniform(1, 2, sizes[-1]), n_iter=0)


def test_connectivity_is_uint16_with_the_app_c_winding(tmp_path):
    faces = np.array([[0, 1, 2], [2, 1, 3]])
    p = vf.write_connectivity(tmp_path / "c.bin", faces)
    data = p.read_bytes()
    assert len(data) == 6 * 2
    # App. C's normal is (n3 − n1) × (n2 − n1): the right-hand triangle (0, 1, 2) is stored as (0, 2, 1)
    assert struct.unpack("<6H", data) == (0, 2, 1, 2, 3, 1)
    np.testing.assert_array_equal(vf.read_connectivity(p, 2), faces)
    pts = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)
    n1, n2, n3 = pts[list(struct.unpack("<3H", data[:6]))]
    assert np.cross(n3 - n1, n2 - n1)[2] > 0  # the same direction as the right-hand normal of (0, 1, 2)
    with pytest.raises(InputFileError, match="settings say 18"):
        vf.read_connectivity(p, 3)
    with pytest.raises(InputFileError, match="uint16"):
        vf.write_connectivity(tmp_path / "big.bin", np.array([[0, 1, 70000]]))


def test_static_postures_are_float32_xyz(tmp_path):
    pts = np.array([[1.5, -2.25, 3.0], [4.0, 5.0, 6.125]])
    p = vf.write_static(tmp_path / "s.bin", pts)
    assert p.read_bytes() == struct.pack("<6f", 1.5, -2.25, 3.0, 4.0, 5.0, 6.125)
    np.testing.assert_array_equal(vf.read_static(p, 2), pts)


def test_eigenvectors_are_column_major_float64(tmp_path):
    E = np.arange(9, dtype=float).reshape(3, 3)
    p = vf.write_eigenvectors(tmp_path / "e.bin", E)
    assert len(p.read_bytes()) == 72  # App. C: 72 × dNPoints² bytes for dNPoints = 1 (3 × 3 values)
    assert struct.unpack("<9d", p.read_bytes())[:3] == (0.0, 3.0, 6.0)  # the first column comes first
    np.testing.assert_array_equal(vf.read_eigenvectors(p, 3), E)


def test_ranges_are_all_minima_then_all_maxima(tmp_path):
    p = vf.write_ranges(tmp_path / "r.bin", [1.0, 2.0, 3.0], [4.0, 5.0, 6.0])
    assert struct.unpack("<6d", p.read_bytes()) == (1.0, 2.0, 3.0, 4.0, 5.0, 6.0)
    lo, hi = vf.read_ranges(p, 3)
    assert lo.tolist() == [1, 2, 3] and hi.tolist() == [4, 5, 6]


def test_hull_blocks_and_the_app_c_tolerance(tmp_path):
    rows = np.array([[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]])  # the square |x|, |y| ≤ 1
    p = vf.write_hull(tmp_path / "h.bin", rows)
    assert len(p.read_bytes()) == 8 * 2 * 4
    back = vf.read_hull(p, 4, 2)
    np.testing.assert_array_equal(back, rows)
    inside = vf.inside_hull(back, np.array([[0.5, 0.5], [1.00005, 0.0], [1.001, 0.0]]))
    assert inside.tolist() == [True, True, False]  # ≤ 1.0001 is inside


def test_network_file_follows_table_c1(tmp_path):
    net = _net((3, 4, 2))
    p = vf.write_network(tmp_path / "n.bin", net)
    data = p.read_bytes()
    assert struct.unpack("<4I", data[:16]) == (2, 3, 4, 2)  # layers, inputs, neurons per layer
    values = np.frombuffer(data[16:], "<f8")
    assert values.size == 3 * 4 + 4 * 2 + 4 + 2 + 3 + 3 + 2 + 2
    # for the first neuron, its weight from each input; then the second neuron's ...
    np.testing.assert_array_equal(values[:3], net.weights[0][:, 0])
    np.testing.assert_array_equal(values[3:6], net.weights[0][:, 1])
    np.testing.assert_array_equal(values[12:20], net.weights[1].T.ravel())
    np.testing.assert_array_equal(values[20:24], net.biases[0])
    np.testing.assert_array_equal(values[-4:-2], net.out_min)
    back = vf.read_network(p)
    assert back.n_inputs == 3 and back.layer_sizes == [4, 2]
    again = Net(weights=back.weights, biases=back.biases, in_min=back.in_min, in_max=back.in_max,
                out_min=back.out_min, out_max=back.out_max, n_iter=0)
    X = np.random.default_rng(1).normal(size=(5, 3))
    np.testing.assert_array_equal(again.predict(X), net.predict(X))
    (tmp_path / "cut.bin").write_bytes(data[:-8])
    with pytest.raises(InputFileError, match="network file has"):
        vf.read_network(tmp_path / "cut.bin")


def test_settings_xml_has_the_dissertation_layout(tmp_path):
    s = vf.Settings(controls=["GG", "HG"], parameters=["P1", "P2", "P3"], s_n_points=10, s_n_triangles=16,
                    s_connectivity="s.bin", d_n_points=5, d_n_triangles=6, d_connectivity="d.bin", d_eigen="e.bin",
                    d_means="m.bin", d_range="r.bin", d_initial="i.bin", d_n_hull=12, d_hull="h.bin",
                    ann_controls_to_parameters="c2p.bin", ann_parameters_to_controls="p2c.bin")
    p = vf.write_settings(tmp_path / "x.xml", s)
    text = p.read_text()
    assert text.startswith('<?xml version="1.0" encoding="utf-8"?>\n<settings>')
    order = ["<controls>", "<control>GG</control>", "<parameters>", "<filenames>", "<static>", "<sNPoints>10<",
             "<sConnectivity>s.bin<", "<dynamic>", "<dNPoints>5<", "<dEigen>e.bin<", "<dNHull>12<",
             "<annControlsToParameters>c2p.bin<", "<annParametersToControls>p2c.bin<"]
    positions = [text.index(t) for t in order]
    assert positions == sorted(positions)
    back = vf.read_settings(p)
    assert back.controls == ["GG", "HG"] and back.parameters == ["P1", "P2", "P3"]
    assert back.d_n_hull == 12 and back.path(back.d_eigen) == tmp_path / "e.bin"
    (tmp_path / "bad.xml").write_text(text.replace("<dNHull>12</dNHull>", "<dNHull>many</dNHull>"))
    with pytest.raises(InputFileError, match="dNHull"):
        vf.read_settings(tmp_path / "bad.xml")


def test_animation_score_round_trip_and_interpolation(tmp_path):
    p = vf.write_score(tmp_path / "a.txt", [0, 1, 2], [[-169.7476, 37.0751], [226.5673, 37.0751], [-169.7476, 37.0751]])
    assert p.read_text().splitlines()[:4] == ["3", "2", "30", "0.0 -169.7476 37.0751"]
    sc = vf.read_score(p, width=2)
    assert sc.fps == 30 and sc.times.tolist() == [0, 1, 2]
    np.testing.assert_allclose(sc.at(0.5), [(-169.7476 + 226.5673) / 2, 37.0751])
    # the dissertation's Figure C.1, tab separated
    (tmp_path / "fig.txt").write_text("3\n2\n30\n0\t1 2\n1\t3 4\n2\t5 6\n")
    assert vf.read_score(tmp_path / "fig.txt").values.tolist() == [[1, 2], [3, 4], [5, 6]]
    with pytest.raises(InputFileError, match="2 values per frame, the settings 7"):
        vf.read_score(p, width=7)
    (tmp_path / "short.txt").write_text("3\n2\n30\n0 1 2\n")
    with pytest.raises(InputFileError, match="promises 3 rows"):
        vf.read_score(tmp_path / "short.txt")
