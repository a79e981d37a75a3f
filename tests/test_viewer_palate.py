"""The viewer with a palate (issue 31, item 4): the page draws the palate and a posture's footprint on it,
the same faces as Python's ``ViewerModel.footprint`` (headless Chromium; skipped without it)."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest
from _browser import launch, open_viewer, sync_playwright
from _viewer_study import viewer_model

from tonguepipe.viewer.site import build_site, viewer_data


def _palate_over(vm):
    """A flat palate (normals down) over the middle of the rest shape, just under its top: the rest posture
    touches it there, and a posture that moves the top down leaves it."""
    rest = vm.rest
    lo, hi = rest.min(axis=0), rest.max(axis=0)
    mid = (lo + hi) / 2
    xs = np.linspace(mid[0] - (hi[0] - lo[0]) / 4, mid[0] + (hi[0] - lo[0]) / 4, 9)
    ys = np.linspace(mid[1] - (hi[1] - lo[1]) / 4, mid[1] + (hi[1] - lo[1]) / 4, 9)
    X, Y = np.meshgrid(xs, ys)
    v = np.stack([X.ravel(), Y.ravel(), np.full(X.size, hi[2] - 0.2)], axis=1)
    a = (np.arange(8)[:, None] * 9 + np.arange(8)[None, :]).ravel()
    faces = np.concatenate([np.stack([a, a + 9, a + 1], 1), np.stack([a + 1, a + 9, a + 10], 1)])  # -z normals
    return dataclasses.replace(vm, palate=(v, faces.astype(np.int64)))


@pytest.fixture(scope="module")
def vm():
    return _palate_over(viewer_model())


def test_the_site_carries_the_palate_and_python_finds_the_footprint(vm, tmp_path):
    data = viewer_data(vm)
    assert data["palate"]["n_faces"] == 128 and data["palate"]["touch_mm"] > 0
    assert viewer_data(dataclasses.replace(vm, palate=None))["palate"] is None
    assert vm.footprint(vm.rest).any()  # the rest shape's top reaches through the palate
    assert not vm.footprint(vm.rest - [0.0, 0.0, 5.0]).any()  # 5 mm lower it is clear


def test_the_page_shows_the_same_footprint(vm, tmp_path):
    site = build_site(vm, tmp_path / "site")
    with sync_playwright() as pw:
        browser = launch(pw)
        page = open_viewer(browser, site.index.as_uri())
        for acts in ([0.0] * len(vm.controls), list(vm.activations[np.argmax(vm.activations.sum(axis=1))])):
            page.evaluate(f"tongueViewer.setSliders('activations', {json.dumps([float(a) for a in acts])})")
            st = page.evaluate("tongueViewer.state()")
            want = vm.footprint(np.asarray(st["positions"]).reshape(-1, 3))
            assert np.array_equal(np.asarray(st["footprint"], bool), want)
            text = page.locator("#footprint").text_content()
            assert ("touches the palate" in text) == bool(want.any())
        assert page.locator("#palate").is_visible()
        browser.close()
