"""The browser viewer in a real browser (headless Chromium): the page's numbers against Python's, the range
flag, the exports, the views, and `viewer serve` (hull LP and "solve this" through the server)."""

from __future__ import annotations

import dataclasses
import json
import threading
import urllib.error
import urllib.request

import numpy as np
import pytest
from _browser import launch, open_viewer, sync_playwright
from _viewer_study import viewer_model

from tonguepipe.viewer.server import make_server
from tonguepipe.viewer.site import build_site

TOL = 1e-9  # the bar: the page equals Python's float64 evaluation to 1e-9 mm


@pytest.fixture(scope="module")
def vm():
    return viewer_model()


@pytest.fixture(scope="module")
def site(vm, tmp_path_factory):
    return build_site(vm, tmp_path_factory.mktemp("site"))


@pytest.fixture(scope="module")
def browser():
    with sync_playwright() as pw:
        b = launch(pw)
        yield b
        b.close()


@pytest.fixture(scope="module")
def page(browser, site):
    p = open_viewer(browser, site.index.as_uri())  # a plain folder: file://, no server
    yield p
    p.close()


@pytest.fixture
def fresh(page):
    page.evaluate("tongueViewer.setModel('network'); tongueViewer.setMode('forward'); tongueViewer.reset()")
    return page


def state(page) -> dict:
    return page.evaluate("tongueViewer.state()")


def set_sliders(page, kind: str, values) -> dict:
    page.evaluate(f"tongueViewer.setSliders('{kind}', {json.dumps([float(v) for v in values])})")
    return state(page)


def test_forward_network_and_regression_match_python(fresh, vm):
    st = state(fresh)
    assert st["webgl"] and not st["serve"] and st["mode"] == "forward"
    for a in ([0.1, 0.2, 0.3, 0.05], [0.35, 0.0, 0.0, 0.35], [0.0123456789, 0.3, 0.17, 0.2]):
        st = set_sliders(fresh, "activations", a)
        assert st["activations"] == a  # the sliders hold exactly the numbers set
        p = vm.forward(a)
        np.testing.assert_allclose(st["params"], p, rtol=0, atol=TOL)
        np.testing.assert_allclose(np.reshape(st["positions"], (-1, 3)), vm.posture(p), rtol=0, atol=TOL)
        # and the surface on the GPU was redrawn from them (float32)
        np.testing.assert_allclose(fresh.evaluate("tongueViewer.gpuPositions()"), st["positions"], rtol=1e-6)
    fresh.click("#model-linear")
    st = set_sliders(fresh, "activations", [0.2, 0.1, 0.3, 0.0])
    assert st["model"] == "linear"
    p = vm.forward([0.2, 0.1, 0.3, 0.0], model="linear")
    np.testing.assert_allclose(st["params"], p, rtol=0, atol=TOL)
    np.testing.assert_allclose(np.reshape(st["positions"], (-1, 3)), vm.posture(p), rtol=0, atol=TOL)


def test_inverse_mode_matches_python(fresh, vm):
    fresh.click("#mode-inverse")
    p = vm.scores[7] * 0.8 + vm.scores[30] * 0.2
    for model in ("network", "linear"):
        fresh.click(f"#model-{model}")
        st = set_sliders(fresh, "parameters", p)
        assert st["mode"] == "inverse"
        np.testing.assert_allclose(st["activations"], vm.inverse(p, model=model), rtol=0, atol=TOL)
        np.testing.assert_allclose(np.reshape(st["positions"], (-1, 3)), vm.posture(p), rtol=0, atol=TOL)
    bars = fresh.locator("[data-control-out]").all_inner_texts()
    assert bars == [f"{v:.3f}" for v in vm.inverse(p, model="linear")]


def _outside_in_box(vm) -> np.ndarray:
    """A parameter point inside the min/max box but outside the hull."""
    rng = np.random.default_rng(3)
    lo, hi = vm.param_range
    for _ in range(200):
        x = lo + (hi - lo) * rng.uniform(0.05, 0.95, lo.size)
        if not vm.inside(x):
            return x
    raise AssertionError("no point of the box outside the hull")


def test_range_flag_inside_and_outside(fresh, vm):
    fresh.click("#mode-inverse")
    inside = vm.scores.mean(axis=0)
    assert vm.inside(inside)
    st = set_sliders(fresh, "parameters", inside)
    assert st["inside"] is True and fresh.get_attribute("#range", "data-inside") == "true"
    assert "inside the sampled range" in fresh.inner_text("#range")
    out = _outside_in_box(vm)
    st = set_sliders(fresh, "parameters", out)
    assert st["inside"] is False and "hull facet" in st["rangeText"]
    beyond = inside.copy()
    beyond[0] = vm.param_range[1, 0] + 0.1 * np.ptp(vm.scores[:, 0])
    st = set_sliders(fresh, "parameters", beyond)
    assert st["inside"] is False and "p1 beyond the min/max box" in st["rangeText"]


def _download(page, button: str, folder):
    with page.expect_download() as d:
        page.click(button)
    path = folder / d.value.suggested_filename
    d.value.save_as(path)
    return path


def _read_binary_ply(path):
    """(points, faces) of the exporter's little-endian PLY: x y z nx ny nz float32, uchar-int face lists."""
    data = path.read_bytes()
    head, body = data.split(b"end_header\n", 1)
    lines = head.decode().splitlines()
    assert lines[:2] == ["ply", "format binary_little_endian 1.0"]
    n_v = int(next(ln for ln in lines if ln.startswith("element vertex")).split()[-1])
    n_f = int(next(ln for ln in lines if ln.startswith("element face")).split()[-1])
    v = np.frombuffer(body, "<f4", count=6 * n_v).reshape(n_v, 6)
    f = np.frombuffer(body[24 * n_v :], np.dtype([("n", "u1"), ("i", "<i4", 3)]), count=n_f)
    assert (f["n"] == 3).all()
    return v[:, :3].astype(float), f["i"].astype(np.int64)


def test_exports_of_the_posture_and_the_sliders(fresh, vm, tmp_path):
    import meshio

    st = set_sliders(fresh, "activations", [0.3, 0.1, 0.0, 0.2])
    x = np.reshape(st["positions"], (-1, 3))
    vtu = meshio.read(_download(fresh, "#export-vtu", tmp_path))
    np.testing.assert_array_equal(vtu.points, x)
    np.testing.assert_array_equal(vtu.cells_dict["triangle"], vm.faces)
    np.testing.assert_allclose(vtu.point_data["displacement"], x - vm.rest, atol=1e-12)
    stl = meshio.read(_download(fresh, "#export-stl", tmp_path))
    np.testing.assert_allclose(stl.points[stl.cells_dict["triangle"]], x[vm.faces], rtol=1e-6)
    points, faces = _read_binary_ply(_download(fresh, "#export-ply", tmp_path))
    np.testing.assert_allclose(points, x, rtol=1e-6)
    np.testing.assert_array_equal(faces, vm.faces)
    saved = json.loads(_download(fresh, "#export-json", tmp_path).read_text())
    assert saved["format"] == "tonguepipe-viewer-sliders" and saved["activations"]["GG"] == 0.3
    fresh.evaluate("tongueViewer.reset()")
    fresh.evaluate(f"tongueViewer.loadJSON({json.dumps(saved)})")
    assert state(fresh)["positions"] == st["positions"]


def test_views_and_screenshot(fresh, tmp_path):
    import matplotlib.image as mpimg

    set_sliders(fresh, "activations", [0.35, 0.1, 0.2, 0.3])
    shots = []
    for view in ("sagittal", "coronal", "axial"):
        fresh.click(f"[data-view={view}]")
        fresh.evaluate("tongueViewer.renderNow()")
        path = tmp_path / f"{view}.png"
        fresh.locator("#canvas").screenshot(path=path)
        img = mpimg.imread(path)[..., :3]
        assert img.std() > 0.02  # a drawn surface, not an empty canvas
        shots.append(img)
    assert np.abs(shots[0] - shots[1]).mean() > 0.005  # the views differ
    assert fresh.inner_text("#colourbar .top").endswith("mm")


@pytest.fixture(scope="module")
def server(vm, tmp_path_factory):
    """`viewer serve` on a free port, for a model whose hull the page must ask the server about (LP): no
    facets, and a hull budget of 0 bytes stands for a sample too large for the page."""
    lp = dataclasses.replace(vm, hull=dataclasses.replace(vm.hull, rows=None))
    site = build_site(lp, tmp_path_factory.mktemp("served"), hull_bytes=0)
    srv = make_server(lp, site.folder, port=0)
    t = threading.Thread(target=srv.serve_forever, daemon=True)
    t.start()
    yield srv
    srv.shutdown()
    srv.server_close()


def test_served_page_checks_the_hull_on_the_server_and_solves(browser, server, vm):
    page = open_viewer(browser, server.url)
    try:
        st = state(page)
        assert st["serve"] and page.locator("#solve").is_visible()
        page.click("#mode-inverse")
        set_sliders(page, "parameters", vm.scores.mean(axis=0))
        page.wait_for_function("document.querySelector('#range').dataset.inside === 'true'")
        assert "on the server" in page.inner_text("#range")
        set_sliders(page, "parameters", _outside_in_box(vm))
        page.wait_for_function("document.querySelector('#range').dataset.inside === 'false'")
        # "solve this" for a pattern the study has run: the FE posture comes from its results store
        page.click("#mode-forward")
        a = vm.activations[11]
        st = set_sliders(page, "activations", a)
        page.evaluate("tongueViewer.solve()")
        fe = state(page)["fe"]
        assert fe["source"] == "study"
        np.testing.assert_allclose(np.reshape(fe["positions"], (-1, 3)), vm.postures[11].reshape(-1, 3), atol=TOL)
        diff = np.linalg.norm(vm.postures[11].reshape(-1, 3) - vm.posture(vm.forward(a)), axis=1)
        assert fe["max"] == pytest.approx(diff.max(), abs=TOL)
        assert page.locator("#fe-info").is_visible() and "max" in page.inner_text("#fe-info")
    finally:
        page.close()


def _post(url, body: bytes, ctype="application/json", host=None):
    req = urllib.request.Request(url, data=body, method="POST", headers={"Content-Type": ctype})
    if host:
        req.add_header("Host", host)
    try:
        with urllib.request.urlopen(req, timeout=30) as r:
            return r.status, json.loads(r.read())
    except urllib.error.HTTPError as e:
        return e.code, json.loads(e.read())


def test_server_refuses_other_sites_and_bad_requests(server, vm):
    api = server.url + "api/"
    assert server.server_address[0] == "127.0.0.1"
    assert _post(api + "hull", b'{"params": [0,0,0,0,0,0,0]}', host="evil.example:80")[0] == 403
    assert _post(api + "solve", b"activations=1", ctype="application/x-www-form-urlencoded")[0] == 415
    code, r = _post(api + "solve", json.dumps({"activations": {"XX": 0.1}}).encode())
    assert code == 400 and "unknown control" in r["error"]
    code, r = _post(api + "solve", json.dumps({"activations": {"GG": -1}}).encode())
    assert code == 400 and "not a level" in r["error"]
    code, r = _post(api + "hull", json.dumps({"params": vm.scores.mean(axis=0).tolist()}).encode())
    assert code == 200 and r["inside"] is True
