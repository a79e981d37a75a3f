"""A headless Chromium for the viewer's browser tests: Debian's chromium driven by Playwright.

Skips (with the reason) where Playwright or the browser is missing; `.ci/run` installs both. The flags are
the ones that work as root on a machine with no network:
--no-sandbox for root, the background-networking ones so that Chromium does not try to reach Google, and
SwiftShader for WebGL without a GPU.
"""

from __future__ import annotations

import os
import shutil

import pytest

CHROMIUM_FLAGS = [
    "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
    "--disable-component-update", "--disable-sync", "--enable-unsafe-swiftshader", "--use-angle=swiftshader",
]


def chromium_path() -> str | None:
    for c in (os.environ.get("TONGUEPIPE_CHROMIUM"), shutil.which("chromium"), shutil.which("chromium-browser")):
        if c and os.path.exists(c):
            return c
    return None


def launch(playwright):
    exe = chromium_path()
    if exe is None:
        why = "no Chromium: install Debian's chromium (apt-get install chromium) or set TONGUEPIPE_CHROMIUM"
        if os.environ.get("TONGUEPIPE_REQUIRE_BROWSER"):  # CI installed it: a missing browser is a failure there
            pytest.fail(why)
        pytest.skip(why)
    return playwright.chromium.launch(executable_path=exe, args=CHROMIUM_FLAGS, headless=True)


def sync_playwright():
    from playwright.sync_api import sync_playwright as sp  # the dev extra: a broken install fails, not skips

    return sp()


def open_viewer(browser, url: str, viewport=(1280, 800)):
    """A new page on ``url`` once the viewer is ready; page errors fail the test."""
    page = browser.new_page(viewport={"width": viewport[0], "height": viewport[1]}, accept_downloads=True)
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(url)
    page.wait_for_function("window.tongueViewer && window.tongueViewer.ready", timeout=30_000)
    assert not errors, errors
    page.errors = errors  # type: ignore[attr-defined]
    return page
