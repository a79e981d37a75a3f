"""The browser viewer on the demo's study: site size, time per slider move, and the docs' screenshots.

Needs `make demo` first (runs/demo/d1) and Debian's chromium (apt-get install chromium). Builds the site of
D1 into runs/viewer-demo-d1/, opens it headless and moves the sliders: each move sets a slider, fires its
input event (the page re-evaluates the network, the PCA posture, the colours, the normals and the range
check) and draws the frame, waiting for the GL pipeline to finish (gl.finish), so the time is the whole
cost of one move. Chromium renders with SwiftShader (software WebGL on the CPU) here: a real GPU is faster.
Also writes the App. C files of D1 (runs/viewer-demo-d1-appc/) and, with --solve, serves the viewer and
runs "solve this" once for a pattern D1 does not have.

Run: .venv/bin/python benchmarks/bench_viewer.py [--study runs/demo/d1] [--solve]
Writes benchmarks/results/viewer.txt, docs/img/viewer-demo-d1.png (and viewer-demo-d1-solve.png).
"""

from __future__ import annotations

import argparse
import os
import sys
import threading
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from _results import write_results  # noqa: E402  (benchmarks/, this script's folder)

REPO = Path(__file__).resolve().parents[1]
MOVES = 300
PATTERN = [0.306, 0.147, 0.029, 0.324, 0.218, 0.041, 0.04]  # mostly GG, TV, VR: inside D1's range
SOLVE_PATTERN = {"GG": 0.2, "SL": 0.3, "TV": 0.1}


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--study", default="runs/demo/d1")
    ap.add_argument("--solve", action="store_true", help="also serve the viewer and run one FE solve")
    args = ap.parse_args()
    from _browser import launch, open_viewer, sync_playwright

    from tonguepipe.export.viewer import export_viewer
    from tonguepipe.export.viewer_model import load_viewer_model
    from tonguepipe.viewer.site import build_site

    lines = [f"# bench_viewer.py on {args.study}; load before: {os.getloadavg()[0]:.2f} (1-min average, 2 cores)"]
    t = time.perf_counter()
    vm = load_viewer_model(args.study, say=print)
    lines.append(f"viewer model (PCA, networks {'from nets.npz' if any('nets.npz' in n for n in vm.notes) else 'trained'}, "
                 f"qhull): {time.perf_counter() - t:.1f} s; {vm.n_points} surface nodes, {vm.faces.shape[0]} triangles, "
                 f"{vm.scores.shape[0]} runs, {vm.hull.n_facets} hull facets")
    t = time.perf_counter()
    site = build_site(vm, REPO / "runs" / "viewer-demo-d1")
    sizes = {f.name: f.stat().st_size for f in site.folder.iterdir()}
    lines.append(f"site: {site.n_bytes / 1e6:.2f} MB ({', '.join(f'{k} {v / 1e3:.0f} kB' for k, v in sorted(sizes.items()))}); "
                 f"hull in the page: {site.hull_method}; built in {time.perf_counter() - t:.2f} s")
    t = time.perf_counter()
    r = export_viewer(args.study, REPO / "runs" / "viewer-demo-d1-appc", model=vm)
    lines.append(f"App. C files: {len(r.files)} files, {r.n_bytes / 1e6:.1f} MB (eigenvectors {72 * vm.n_points ** 2 / 1e6:.1f} MB), "
                 f"{time.perf_counter() - t:.1f} s")
    with sync_playwright() as pw:
        browser = launch(pw)
        t = time.perf_counter()
        page = open_viewer(browser, site.index.as_uri(), viewport=(1400, 860))
        lines.append(f"page load to ready (file://): {time.perf_counter() - t:.2f} s")
        lines.append(_agreement(page, vm))
        page.evaluate("tongueViewer.benchmark(50)")  # warm-up: JIT and shader compilation
        for rep in range(3):
            cpu = _browser_cpu()
            b = page.evaluate(f"tongueViewer.benchmark({MOVES})")
            cpu = (_browser_cpu() - cpu) / MOVES * 1e3
            lines.append(f"slider move -> redrawn frame, run {rep + 1}: median {b['median']:.2f} ms, p95 {b['p95']:.2f} ms, "
                         f"max {b['max']:.2f} ms over {b['moves']} moves; browser CPU {cpu:.1f} ms per move "
                         f"({b['points']} nodes, {b['faces']} triangles, WebGL {'software' if b['software'] else 'GPU'}, "
                         f"antialias {b['antialias']}, canvas {b['canvas'][0]} x {b['canvas'][1]})")
        for parts, what in (("compute", "re-evaluation alone (network, posture, colours, normals, range check)"),
                            ("draw", "draw alone")):
            b = page.evaluate(f"tongueViewer.benchmark({MOVES}, '{parts}')")
            lines.append(f"{what}: median {b['median']:.2f} ms, p95 {b['p95']:.2f} ms")
        f = page.evaluate("tongueViewer.frameRate(240)")
        lines.append(f"one move per animation frame (a drag), 240 frames: frame interval median {f['median']:.1f} ms, "
                     f"p95 {f['p95']:.1f} ms (60 Hz = 16.7)")
        page.evaluate(f"tongueViewer.setSliders('activations', {PATTERN})")
        page.click("[data-view=sagittal]")
        page.evaluate("tongueViewer.renderNow()")
        shot = REPO / "docs" / "img" / "viewer-demo-d1.png"
        page.screenshot(path=shot)
        lines.append(f"screenshot: {shot.relative_to(REPO)}")
        page.close()
        if args.solve:
            lines.append(_solve(browser, vm, site, open_viewer))
        browser.close()
    lines.append(f"load after: {os.getloadavg()[0]:.2f}")
    return write_results(lines, "viewer.txt")


def _browser_cpu() -> float:
    """CPU seconds used so far by this process's children (Playwright's driver and Chromium's processes)."""
    import psutil

    total = 0.0
    for p in psutil.Process().children(recursive=True):
        try:
            t = p.cpu_times()
            total += t.user + t.system
        except psutil.Error:
            pass
    return total


def _agreement(page, vm) -> str:
    """Largest |page − Python| (mm) of the surface over random sliders, forward (both models) and inverse."""
    import numpy as np

    rng = np.random.default_rng(0)
    worst = {}
    for mode, model in (("forward", "network"), ("forward", "linear"), ("inverse", "network")):
        page.evaluate(f"tongueViewer.setMode('{mode}'); tongueViewer.setModel('{model}')")
        w = 0.0
        for _ in range(20):
            if mode == "forward":
                page.evaluate(f"tongueViewer.setSliders('activations', {rng.uniform(0, 0.35, len(vm.controls)).tolist()})")
            else:
                lo, hi = vm.param_range
                page.evaluate(f"tongueViewer.setSliders('parameters', {rng.uniform(lo, hi).tolist()})")
            st = page.evaluate("tongueViewer.state()")
            p = vm.forward(st["activations"], model) if mode == "forward" else np.array(st["params"])
            w = max(w, float(np.abs(np.array(st["positions"]) - vm.posture(p).ravel()).max()))
            if mode == "inverse":
                w = max(w, float(np.abs(np.array(st["activations"]) - vm.inverse(p, model)).max()))
        worst[f"{mode} {model}"] = w
    page.evaluate("tongueViewer.setMode('forward'); tongueViewer.setModel('network'); tongueViewer.reset()")
    return "page vs Python, max |difference| over 20 random slider settings: " + ", ".join(
        f"{k} {v:.1e}" for k, v in worst.items()) + " (mm; MPa for the inverse activations)"


def _solve(browser, vm, site, open_viewer) -> str:
    from tonguepipe.viewer.server import make_server

    srv = make_server(vm, site.folder, port=0)
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    try:
        page = open_viewer(browser, srv.url, viewport=(1400, 860))
        page.evaluate(f"tongueViewer.setSliders('activations', {SOLVE_PATTERN})")
        t = time.perf_counter()
        page.evaluate("tongueViewer.solve()")
        wall = time.perf_counter() - t
        fe = page.evaluate("tongueViewer.state().fe")
        if fe is None:
            return f"solve this: failed ({page.inner_text('#status')})"
        page.click("[data-view=sagittal]")
        page.evaluate("tongueViewer.renderNow()")
        shot = REPO / "docs" / "img" / "viewer-demo-d1-solve.png"
        page.screenshot(path=shot)
        page.close()
        how = "reused an earlier solve" if fe["reused"] else f"bundled solver {fe['seconds']:.1f} s"
        return (f"solve this {SOLVE_PATTERN}: {wall:.1f} s in the page ({how}); "
                f"|FE - network| max {fe['max']:.3f} mm, RMS {fe['rms']:.3f} mm; screenshot {shot.relative_to(REPO)}")
    finally:
        srv.shutdown()
        srv.server_close()


if __name__ == "__main__":
    raise SystemExit(main())
