"""`tonguepipe export viewer` and the viewer model on a synthetic study (no solver): App. C files that read
back to the model, the full eigenvector matrix, the hull, the networks and the CLI."""

from __future__ import annotations

import numpy as np
import pytest
from _viewer_study import viewer_model, viewer_study

from tonguepipe.cli import main
from tonguepipe.errors import AnalysisError
from tonguepipe.export import viewer_files as vf
from tonguepipe.export.viewer import export_viewer, full_basis
from tonguepipe.export.viewer_model import _nets_from_file, load_viewer_model


@pytest.fixture(scope="module")
def study():
    return viewer_study()


@pytest.fixture(scope="module")
def vm():
    return viewer_model()


@pytest.fixture(scope="module")
def exported(study, vm, tmp_path_factory):
    out = tmp_path_factory.mktemp("appc")
    return out, export_viewer(study, out, model=vm)


def test_model_uses_the_analysis_networks_and_evaluates_like_them(study, vm):
    assert any("nets.npz" in n for n in vm.notes)
    a = np.array([0.1, 0.2, 0.3, 0.05])
    p = vm.forward(a)
    np.testing.assert_array_equal(p, vm.forward_net.predict(a[None])[0])
    x = vm.posture(p)
    assert x.shape == (vm.n_points, 3)
    np.testing.assert_allclose(x.ravel(), vm.mean + p @ vm.components[:7], rtol=0, atol=1e-12)
    # networks trained on other parameters (k = 5 here, or another basis) are recognised by their scaling
    nets = study / "analysis" / "nets.npz"
    assert _nets_from_file(nets, vm.activations, vm.scores) is not None
    assert _nets_from_file(nets, vm.activations, vm.scores[:, :5]) is None
    assert _nets_from_file(nets, vm.activations, vm.scores * 1.01) is None
    with pytest.raises(AnalysisError, match="not trained on D2"):
        load_viewer_model(study, n_components=5, nets=str(nets))


def test_full_basis_is_orthogonal_and_starts_with_the_components(vm):
    E = full_basis(vm.components)
    k_all, m = vm.components.shape
    assert E.shape == (m, m)
    np.testing.assert_array_equal(E[:, :k_all], vm.components.T)
    # the completion is orthonormal and orthogonal to the components (which are orthonormal to the
    # round-off of the PCA's Gram route, ~1e-8 for its weakest directions)
    N = E[:, k_all:]
    np.testing.assert_allclose(N.T @ N, np.eye(m - k_all), atol=1e-12)
    assert np.abs(vm.components @ N).max() < 1e-12
    np.testing.assert_allclose(E.T @ E, np.eye(m), atol=1e-7)


def test_exported_files_read_back_to_the_model(exported, vm):
    out, r = exported
    s = vf.read_settings(r.settings)
    n, k = s.d_n_points, len(s.parameters)
    assert (n, k, s.controls) == (vm.n_points, 7, vm.controls)
    # App. C's byte counts (§C.2)
    sizes = {s.d_eigen: 72 * n * n, s.d_means: 24 * n, s.d_range: 48 * n, s.d_initial: 24 * n,
             s.d_hull: 8 * k * s.d_n_hull, s.d_connectivity: 6 * s.d_n_triangles,
             s.s_connectivity: 6 * s.s_n_triangles}
    assert {f: s.path(f).stat().st_size for f in sizes} == sizes
    np.testing.assert_array_equal(vf.read_connectivity(s.path(s.d_connectivity), s.d_n_triangles), vm.faces)
    E = vf.read_eigenvectors(s.path(s.d_eigen), 3 * n)
    mean = vf.read_vector(s.path(s.d_means), 3 * n)
    initial = vf.read_vector(s.path(s.d_initial), 3 * n)
    # every parameter of the rest posture: mean + E · initial is the rest shape itself
    np.testing.assert_allclose(mean + E @ initial, vm.rest.ravel(), atol=1e-9)
    lo, hi = vf.read_ranges(s.path(s.d_range), 3 * n)
    np.testing.assert_allclose(lo[:k], vm.scores.min(axis=0), atol=1e-9)
    np.testing.assert_allclose(hi[:k], vm.scores.max(axis=0), atol=1e-9)
    assert np.abs(np.r_[lo[vm.components.shape[0]:], hi[vm.components.shape[0]:]]).max() < 1e-6
    rows = vf.read_hull(s.path(s.d_hull), s.d_n_hull, k)
    assert vf.inside_hull(rows, vm.scores).all()
    assert not vf.inside_hull(rows, 1.5 * vm.scores.max(axis=0))[0]
    fwd = vf.read_network(s.path(s.ann_controls_to_parameters))
    assert fwd.n_inputs == 4 and fwd.layer_sizes == [7, 7, 7]
    assert vf.read_network(s.path(s.ann_parameters_to_controls)).layer_sizes == [20, 4]
    # static postures: the whole surface, rest and every run, float32
    assert r.n_static_postures == 1 + 80
    rest = vf.read_static(out / "D2_static" / "rest.bin", s.s_n_points)
    assert vf.read_connectivity(s.path(s.s_connectivity), s.s_n_triangles).max() == s.s_n_points - 1
    run = vf.read_static(out / f"D2_static/{vm.run_ids[0]}.bin", s.s_n_points)
    assert 0 < np.abs(run - rest).max() < 100
    sc = vf.read_score(out / "D2_p1_illustration.txt", width=k)
    assert sc.values[1, 0] == pytest.approx(vm.scores[:, 0].max()) and sc.values[0, 1] == pytest.approx(vm.rest_params[1])
    assert vf.read_score(out / "D2_controls_illustration.txt", width=4).values.max() == pytest.approx(0.35)


def test_cli_export_viewer_and_one_line_errors(study, tmp_path, capsys):
    assert main(["export", "viewer", str(study), "--out", str(tmp_path / "v"), "--no-static", "-k", "7"]) == 0
    out = capsys.readouterr().out
    assert "D2.xml" in out and "1 static postures" in out
    assert (tmp_path / "v" / "D2.xml").is_file() and not (tmp_path / "v" / "D2_static" / "r0000.bin").exists()
    assert main(["export", "viewer", str(tmp_path / "nowhere"), "--out", str(tmp_path / "w")]) != 0
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: ") and "no results store" in err and "\n" not in err
