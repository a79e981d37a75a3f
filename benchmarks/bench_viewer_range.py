"""The viewer's range check in the browser at D1's, 600 runs' and D2's size: ms per query.

Three synthetic studies (no solver; tests/test_viewer_range.py builds them the same way): D1's design (the
127 on/off patterns of 7 muscles), 600 random patterns, and D2's size (the 2,186 patterns of
{0, 0.175, 0.35}⁷); each hull's sample is its runs and the rest posture, in 7 PCA parameters. For each the
viewer's site is built (the page gets the sample, and D1's page the facets too), opened in headless
Chromium, and the page computes the hull's gauge (the range flag's number) of 300 parameter points: 100
inside (half a run), 100 on the boundary (random directions scaled to gauge 1), 100 outside (1.5 runs),
three times; each query is timed with performance.now() in the page (Chromium rounds it to 0.1 ms here,
so the batch's mean is given as well). Beside it, the same queries by the server's LP
(``analysis.hull.gauge_lp``, HiGHS, what the page asked for before) and by ``analysis.hull.gauge`` in
Python, and the whole flag (box and gauge, ``state().rangeMs``) for 100 parameter sliders set by hand.

Run: .venv/bin/python benchmarks/bench_viewer_range.py   (about 5 minutes; needs Debian's chromium)
Writes benchmarks/results/viewer_range.txt.
"""

from __future__ import annotations

import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from _results import write_results  # noqa: E402  (benchmarks/, this script's folder)

REPO = Path(__file__).resolve().parents[1]
CONTROLS7 = ["GGa", "GGp", "HG", "SG", "TV", "SL", "IL"]
REPEATS = 3


def _studies(root: Path):
    from test_analysis_synth import box_mesh, factorial, make_study, mode_fields

    from tonguepipe.export.viewer_model import load_viewer_model

    points, tets = box_mesh(3, 4, 3)
    modes = mode_fields(points, 14, seed=5)
    designs = (("D1 design", factorial([0, 0.35], 7), True),
               ("600 random", np.random.default_rng(11).uniform(0, 0.35, (600, 7)), False),
               ("D2 size", factorial([0, 0.175, 0.35], 7), False))
    for name, A, facets in designs:
        t = time.perf_counter()
        folder = make_study(root / name.replace(" ", "_"), A, points, tets, modes, controls=CONTROLS7, quad=1.5)
        vm = load_viewer_model(folder, nets="train", restarts=1, hull=facets)
        yield name, vm, time.perf_counter() - t


def _queries(vm, rng) -> np.ndarray:
    from tonguepipe.analysis.hull import gauge_lp

    S = vm.hull.sample
    runs = S[rng.choice(S.shape[0], 100, replace=S.shape[0] < 100)]
    dirs = rng.normal(size=(100, S.shape[1])) * S.std(axis=0)
    return np.vstack([0.5 * runs, dirs / gauge_lp(S, dirs)[:, None], 1.5 * runs])


def _stats(ms) -> str:
    ms = np.asarray(ms)
    return f"median {np.median(ms):.2f} ms, p95 {np.percentile(ms, 95):.2f} ms, max {ms.max():.2f} ms"


def main() -> int:
    from _browser import launch, open_viewer, sync_playwright

    from tonguepipe.analysis.hull import gauge, gauge_lp
    from tonguepipe.viewer.site import build_site

    lines = [f"# bench_viewer_range.py; load before: {os.getloadavg()[0]:.2f} (1-min average, 2 cores)"]
    rng = np.random.default_rng(0)
    with tempfile.TemporaryDirectory(prefix="bench-viewer-range-") as tmp, sync_playwright() as pw:
        browser = launch(pw)
        for name, vm, secs in _studies(Path(tmp)):
            n = vm.hull.sample.shape[0]
            site = build_site(vm, Path(tmp) / f"site-{n}")
            lines.append(f"\n## {name}: {vm.scores.shape[0]} runs + rest = {n} points, {vm.n_components} parameters; "
                         f"page's hull: {site.hull_method}"
                         + (f" ({vm.hull.n_facets} facets)" if vm.hull.rows is not None else "")
                         + f"; store + viewer model {secs:.0f} s")
            X = _queries(vm, rng)
            page = open_viewer(browser, site.index.as_uri())
            hows = ("simplex", "facets") if vm.hull.rows is not None else ("simplex",)
            for how in hows:
                page.evaluate("([X, how]) => tongueViewer.rangeGauge(X, how)", [X[:50].tolist(), how])  # JIT warm-up
                ms, its, vals = [], [], None
                wall = 0.0
                for _ in range(REPEATS):
                    t0 = page.evaluate("performance.now()")
                    r = page.evaluate("([X, how]) => tongueViewer.rangeGauge(X, how)", [X.tolist(), how])
                    wall += page.evaluate("performance.now()") - t0
                    ms += r["ms"]
                    its += r["iterations"]
                    vals = np.array(r["values"])
                what = "simplex on the sample (HullGauge)" if how == "simplex" else "max a.x over the facets"
                lines.append(f"page, {what}: {_stats(ms)} over {len(ms)} queries; batch mean "
                             f"{wall / len(ms):.3f} ms/query (with the call's overhead)"
                             + (f"; pivots median {np.median(its):.0f}, max {max(its)}" if how == "simplex" else ""))
                if how == "simplex":
                    page_simplex = vals
            t = time.perf_counter()
            lp = gauge_lp(vm.hull.sample, X)
            t_lp = (time.perf_counter() - t) / len(X) * 1e3
            t = time.perf_counter()
            py = gauge(vm.hull.sample, X)
            t_py = (time.perf_counter() - t) / len(X) * 1e3
            lines.append(f"server LP (gauge_lp, HiGHS): mean {t_lp:.2f} ms/query; Python gauge (same simplex): "
                         f"mean {t_py:.2f} ms/query")
            agree = f"page vs LP max rel. difference {np.max(np.abs(page_simplex - lp) / lp):.1e}, " \
                    f"vs Python gauge {np.max(np.abs(page_simplex - py) / py):.1e}"
            if vm.hull.rows is not None:
                fac = (X @ vm.hull.rows.T).max(axis=1)
                agree += f", vs facets {np.max(np.abs(page_simplex - fac) / fac):.1e}"
            verdicts = [(g <= 1.0001) == (lp_ <= 1.0001) for g, lp_ in zip(page_simplex, lp, strict=True)]
            lines.append(f"{agree}; the same verdict (t = 1.0001) on {sum(verdicts)} of {len(verdicts)}")
            lo, hi = vm.hull_box
            flag = page.evaluate("""(P) => { tongueViewer.setMode('inverse'); const ms = [];
                for (const p of P) { tongueViewer.setSliders('parameters', p); ms.push(tongueViewer.state().rangeMs); }
                return ms; }""", rng.uniform(lo, hi, (100, len(lo))).tolist())
            lines.append(f"the flag (box + hull) for 100 parameter sliders set by hand: {_stats(flag)}")
            page.close()
        browser.close()
    lines.append(f"\nload after: {os.getloadavg()[0]:.2f}; Chromium {_chromium_version()} headless")
    return write_results(lines, "viewer_range.txt")


def _chromium_version() -> str:
    import re
    import subprocess

    from _browser import chromium_path

    out = subprocess.run([chromium_path(), "--version"], capture_output=True, text=True, check=False).stdout
    m = re.search(r"\d+\.[\d.]+", out)
    return m.group(0) if m else "?"


if __name__ == "__main__":
    raise SystemExit(main())
