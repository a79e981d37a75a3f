"""The viewer's range flag (issue 27 item 6): every run of a study is inside its own range, with both
models and by hand, in Python and in the browser; the flag's meaning is in the panel. The hull's gauge by
the small simplex (``analysis.hull.gauge`` and the page's ``HullGauge``) equals HiGHS's LP and the facets.

Two synthetic stores (no solver), built as tests/_viewer_study.py builds its own: D1's design (the 127
on/off patterns of 7 muscles) and a 300-run study of random activations, on the hand-made box mesh with a
non-linear response, so that neither model is exact.
"""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest
from _browser import launch, open_viewer, sync_playwright
from _fixtures import box_mesh, factorial, make_study, mode_fields

from tonguepipe.analysis.hull import gauge, gauge_lp, hull_facets
from tonguepipe.export.viewer_files import HULL_TOLERANCE
from tonguepipe.export.viewer_model import load_viewer_model
from tonguepipe.viewer.site import build_site

CONTROLS7 = ["GGa", "GGp", "HG", "SG", "TV", "SL", "IL"]


#: The gauge by the simplex against HiGHS (which stops at its feasibility tolerances) and against the
#: facets' max a·x (the same number to round-off and analysis.hull.GAUGE_TOL).
RTOL_LP, RTOL_FACETS = 1e-6, 1e-8


def _study(root, name: str, A: np.ndarray, mesh=(6, 8, 5), hull: bool = True):
    points, tets = box_mesh(*mesh)
    folder = make_study(root / name, A, points, tets, mode_fields(points, 14, seed=5), controls=CONTROLS7,
                        quad=1.5)
    return load_viewer_model(folder, nets="train", restarts=1, hull=hull)


def _probes(vm, rng) -> np.ndarray:
    """Parameter points inside (half a run), at runs (the hull's vertices: gauge 1), outside (1.5 runs),
    exactly on the boundary (random directions scaled to gauge 1 by HiGHS) and the rest."""
    S = vm.hull.sample
    runs = S[rng.choice(S.shape[0], 25, replace=False)]
    dirs = rng.normal(size=(25, S.shape[1])) * S.std(axis=0)
    on = dirs / gauge_lp(S, dirs)[:, None]
    return np.vstack([0.5 * runs, runs, 1.5 * runs, on, vm.rest_params[None, : vm.n_components]])


@pytest.fixture(scope="module")
def d1(tmp_path_factory):
    return _study(tmp_path_factory.mktemp("range"), "D1", factorial([0, 0.35], 7))


@pytest.fixture(scope="module")
def big(tmp_path_factory):
    A = np.random.default_rng(11).uniform(0, 0.35, (300, 7))
    return _study(tmp_path_factory.mktemp("range"), "S300", A)


def _check_every_run(vm):
    assert vm.scores.shape[0] in (127, 300)
    for i, p in enumerate(vm.scores):
        assert vm.inside(p), f"run {i}'s own parameters are outside"
    rest = np.zeros(len(vm.controls))
    for model in ("network", "linear"):
        assert vm.hull.tol(model) >= HULL_TOLERANCE
        for i, a in enumerate(vm.activations):
            assert vm.inside(vm.forward(a, model), model=model), f"run {i} by the {model} model is outside"
        assert vm.inside(vm.forward(rest, model), model=model), f"the rest by the {model} model is outside"
    assert vm.inside(vm.rest_params[: vm.n_components])
    # and the flag still says outside: twice a run's parameters is beyond every tolerance here
    far = 2.0 * vm.scores[np.argmax(np.linalg.norm(vm.scores, axis=1))]
    assert max(vm.hull.tol(m) for m in ("network", "linear")) < 2.0
    for model in (None, "network", "linear"):
        assert not vm.inside(far, model=model)


def test_every_d1_run_is_inside_its_own_range(d1):
    assert d1.hull.rows is not None
    _check_every_run(d1)


def test_every_run_of_a_300_run_study_is_inside_its_own_range(big):
    _check_every_run(big)


def test_the_lp_range_agrees_with_the_facets(d1):
    """Without facets (a hull too large for the page) the LP gauge gives the same flag."""
    lp = dataclasses.replace(d1, hull=dataclasses.replace(d1.hull, rows=None))
    for model in ("network", "linear"):
        for i in range(0, 127, 9):
            assert lp.inside(d1.forward(d1.activations[i], model), model=model)
    x = d1.scores[:20] * 1.01
    np.testing.assert_allclose(gauge_lp(d1.hull.sample, x), (x @ d1.hull.rows.T).max(axis=1), rtol=1e-6)
    f = hull_facets(d1.hull.sample)
    assert f.vertices.size > 100  # nearly every run of D1 is a vertex: why a model needs its tolerance


def test_browser_flags_every_d1_run_inside_and_states_the_meaning(d1, tmp_path):
    site = build_site(d1, tmp_path / "site")
    assert site.hull_method == "facets"
    with sync_playwright() as pw:
        b = launch(pw)
        try:
            page = open_viewer(b, site.index.as_uri())
            st = page.evaluate("tongueViewer.reset(), tongueViewer.state()")
            assert st["inside"] is True, st["rangeText"]  # green at start-up
            meaning = page.inner_text("#range-meaning")
            assert "convex hull of the PCA parameters p1\u2013p7 of the study's 127 runs and the rest posture" in meaning
            assert f"t = {HULL_TOLERANCE:.4f}" in meaning and f"network t = {d1.hull.tol('network'):.4f}" in meaning
            flags = page.evaluate("""([A, P]) => {
                const out = {network: [], linear: [], parameters: []};
                for (const model of ['network', 'linear']) {
                  tongueViewer.setMode('forward'); tongueViewer.setModel(model);
                  for (const a of A) { tongueViewer.setSliders('activations', a); out[model].push(tongueViewer.state().inside); }
                }
                tongueViewer.setMode('inverse');
                for (const p of P) { tongueViewer.setSliders('parameters', p); out.parameters.push(tongueViewer.state().inside); }
                return out;
            }""", [d1.activations.tolist(), d1.scores.tolist()])
            for how, f in flags.items():
                assert f == [True] * 127, f"{how}: {f.count(False)} of 127 runs flagged outside"
            st = page.evaluate(f"tongueViewer.setSliders('parameters', {json.dumps((2 * d1.scores[0]).tolist())}),"
                               " tongueViewer.state()")
            assert st["inside"] is False and "outside the sampled range" in st["rangeText"]
        finally:
            b.close()


def _check_gauge(vm, X, g):
    np.testing.assert_allclose(g, gauge_lp(vm.hull.sample, X), rtol=RTOL_LP)
    if vm.hull.rows is not None:
        np.testing.assert_allclose(g, (X @ vm.hull.rows.T).max(axis=1), rtol=RTOL_FACETS)


def test_the_simplex_gauge_equals_the_lp_and_the_facets(d1):
    X = _probes(d1, np.random.default_rng(3))
    g = gauge(d1.hull.sample, X)
    _check_gauge(d1, X, g)
    assert np.all(g[25:50] <= 1 + 1e-12) and np.all(g[50:75] > 1.4)  # runs inside, 1.5 runs outside


def test_the_simplex_gauge_on_a_d2_sized_grid():
    """3⁷ points (D2's 2,186 runs and the rest) through a separable quadratic map, as the synthetic stores
    make them but without their noise: the hull's faces hold many exactly coplanar points, the simplex's
    degenerate case (with a tolerance of 1e-12 instead of GAUGE_TOL it meets a singular basis here)."""
    import itertools

    rng = np.random.default_rng(5)
    F = np.array(list(itertools.product([0, 0.175, 0.35], repeat=7)))
    S = F @ rng.normal(size=(7, 7)) + 1.5 * F**2 @ rng.normal(size=(7, 7))
    S -= S[1:].mean(axis=0)
    X = np.vstack([S[::97], 0.5 * S[::89], 1.5 * S[::83], rng.normal(size=(10, 7))])
    np.testing.assert_allclose(gauge(S, X), gauge_lp(S, X), rtol=RTOL_LP)
    assert np.all(gauge(S, S[::3]) <= 1 + 1e-9)
    assert np.all(np.isfinite(gauge(S, rng.normal(size=(100, 7)))))


def _browser_gauges(site, X, hows):
    with sync_playwright() as pw:
        b = launch(pw)
        try:
            page = open_viewer(b, site.index.as_uri())
            return {h: page.evaluate("([X, how]) => tongueViewer.rangeGauge(X, how).values", [X.tolist(), h])
                    for h in hows}, page.evaluate("tongueViewer.state()")
        finally:
            b.close()


def test_browser_gauge_equals_the_lp_and_the_facets_on_d1(d1, tmp_path):
    site = build_site(d1, tmp_path / "site")
    X = _probes(d1, np.random.default_rng(4))
    got, _ = _browser_gauges(site, X, ("simplex", "facets"))
    _check_gauge(d1, X, np.array(got["simplex"]))
    np.testing.assert_allclose(got["facets"], (X @ d1.hull.rows.T).max(axis=1), rtol=1e-12)
    np.testing.assert_allclose(got["simplex"], gauge(d1.hull.sample, X), rtol=1e-12)


@pytest.fixture(scope="module")
def d2(tmp_path_factory):
    """D2's size: the 2,186 patterns of {0, 0.175, 0.35}⁷ and the rest; no facets (qhull would take minutes
    and give ~1 M of them), as for the real D2, whose page gets the sample."""
    return _study(tmp_path_factory.mktemp("range"), "D2", factorial([0, 0.175, 0.35], 7), mesh=(3, 4, 3),
                  hull=False)


@pytest.mark.slow
def test_browser_gauge_at_d2_size_equals_the_lp_and_every_run_is_inside(d2, tmp_path):
    assert d2.scores.shape == (2186, 7) and d2.hull.rows is None
    site = build_site(d2, tmp_path / "site")
    assert site.hull_method == "gauge"
    X = _probes(d2, np.random.default_rng(6))
    preds = {m: np.array([d2.forward(a, m) for a in d2.activations]) for m in ("network", "linear")}
    allx = np.vstack([X, d2.scores, preds["network"], preds["linear"]])
    got, st = _browser_gauges(site, allx, ("simplex",))
    g = np.array(got["simplex"])
    np.testing.assert_allclose(g, gauge(d2.hull.sample, allx), rtol=1e-12)
    _check_gauge(d2, X, g[: len(X)])
    n = 2186
    runs, net, lin = g[len(X) : len(X) + n], g[len(X) + n : len(X) + 2 * n], g[len(X) + 2 * n :]
    assert np.all(runs <= HULL_TOLERANCE), "a run's own parameters are outside"
    assert np.all(net <= d2.hull.tol("network")) and np.all(lin <= d2.hull.tol("linear"))
    assert st["inside"] is True and "gauge" in st["rangeText"], st["rangeText"]  # green at start-up
    assert "small simplex on the 2187 points" in st["rangeMeaning"]


def test_a_flat_sample_keeps_the_lp(d1, tmp_path):
    """A sample that does not span the parameters (a small study on another's basis) has no interior
    origin: the simplex does not apply, the LP answers (inf off the span), and the page gets no sample."""
    S = d1.hull.sample.copy()
    S[:, -1] = 0.0
    flat = dataclasses.replace(d1, hull=dataclasses.replace(d1.hull, rows=None, sample=S))
    assert d1.hull.full and not flat.hull.full
    assert flat.inside(0.5 * S[3]) and not flat.inside(0.5 * S[3] + np.eye(7)[-1])
    assert build_site(flat, tmp_path / "site").hull_method == "lp"
