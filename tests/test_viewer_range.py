"""The viewer's range flag (issue 27 item 6): every run of a study is inside its own range, with both
models and by hand, in Python and in the browser; the flag's meaning is in the panel.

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
from test_analysis_synth import box_mesh, factorial, make_study, mode_fields

from tonguepipe.analysis.hull import gauge_lp, hull_facets
from tonguepipe.export.viewer_files import HULL_TOLERANCE
from tonguepipe.export.viewer_model import load_viewer_model
from tonguepipe.viewer.site import build_site

CONTROLS7 = ["GGa", "GGp", "HG", "SG", "TV", "SL", "IL"]


def _study(root, name: str, A: np.ndarray):
    points, tets = box_mesh()
    folder = make_study(root / name, A, points, tets, mode_fields(points, 14, seed=5), controls=CONTROLS7,
                        quad=1.5)
    return load_viewer_model(folder, nets="train", restarts=1)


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
