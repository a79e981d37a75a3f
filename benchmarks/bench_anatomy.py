"""Benchmark of the anatomy stage: the full-resolution phantom (wall time, peak RSS) and fibre
interpolation at 250,000 query points. Prints the results and writes benchmarks/results/anatomy.txt.

Run: .venv/bin/python benchmarks/bench_anatomy.py
The phantom runs in a fresh subprocess so that its peak RSS (resource.getrusage) is its own.
"""

from __future__ import annotations

import os
import platform
import subprocess
import sys
import time
from pathlib import Path

RESULTS = Path(__file__).resolve().parent / "results" / "anatomy.txt"

PHANTOM_CHILD = """
import resource, time
t0 = time.perf_counter()
from tonguepipe.anatomy.phantom import make_phantom
a = make_phantom()
t1 = time.perf_counter()
print(f"{t1 - t0:.2f} {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} {a.shape}")
"""


def bench_phantom() -> str:
    cpu0 = os.times()
    out = subprocess.run(
        [sys.executable, "-c", PHANTOM_CHILD], capture_output=True, text=True, check=True
    ).stdout
    cpu1 = os.times()
    wall, rss, shape = out.split(" ", 2)
    cpu = (cpu1.children_user - cpu0.children_user) + (cpu1.children_system - cpu0.children_system)
    return (
        f"phantom (make_phantom(), 434x339x277 = 40.7 M voxels): wall {float(wall):.1f} s (incl. imports), "
        f"cpu {cpu:.1f} s, peak RSS {int(rss)} MB; shape {shape.strip()}"
    )


def bench_interpolation() -> list[str]:
    import numpy as np

    from tonguepipe.anatomy.fibres import interpolate
    from tonguepipe.anatomy.phantom import make_phantom
    from tonguepipe.frame import voxel_to_mm

    a = make_phantom(spacing=0.66)  # the same control vectors as full resolution, to within a lattice shift
    rng = np.random.default_rng(0)
    lines = []
    tissue = np.argwhere(a.labels != 0)
    pts = voxel_to_mm(tissue[rng.choice(len(tissue), 250_000)], a.shape, a.spacing) + rng.uniform(
        -0.3, 0.3, (250_000, 3)
    )
    t0 = time.perf_counter()
    interpolate(a.fibres["gg"], pts[:10])
    lines.append(f"numba kernel first call (compile, or load from cache): {time.perf_counter() - t0:.2f} s")
    for prefix in ("sl", "tr", "gg"):
        f = a.fibres[prefix]
        t0 = time.perf_counter()
        out = interpolate(f, pts)
        dt = time.perf_counter() - t0
        assert np.allclose(np.linalg.norm(out, axis=1), 1.0)
        lines.append(f"interpolate 250,000 points, field {prefix} ({len(f.loc)} control vectors): {dt:.2f} s")
    f = a.fibres["tr"]
    t0 = time.perf_counter()
    interpolate(f, pts, method="numpy")
    lines.append(
        f"numpy reference, 250,000 points, field tr ({len(f.loc)} control vectors): {time.perf_counter() - t0:.2f} s"
    )
    return lines


def main() -> None:
    load = os.getloadavg()[0]
    lines = [
        f"# bench_anatomy ({time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, {platform.python_version()}, "
        f"{os.cpu_count()} cores, 1-min load {load:.1f} at start)",
        bench_phantom(),
        *bench_interpolation(),
    ]
    text = "\n".join(lines) + "\n"
    print(text, end="")
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(text)


if __name__ == "__main__":
    main()
