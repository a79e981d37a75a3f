"""The whole `tonguepipe analyse` chain on synthetic studies of the dissertation's sizes, timed.

Builds, under runs/bench-analysis/ (git-ignored), three results stores on one gmsh ellipsoid tet mesh
(about the tongue's size): D1 = {0, 0.35}^7 (127 runs), D2 = {0, 0.175, 0.35}^7 (2,186 runs, D1 ⊂ D2) and
a random test set of 100 runs in [0, 0.35]^7. The displacements are a smooth, saturating, interacting
function of the seven activations (no solver): per muscle a mode field scaled by a tanh of its level,
plus pairwise products of levels on further modes. Then runs the commands of the README, prints each
one's wall time and writes benchmarks/results/analysis_study.txt.

Run: .venv/bin/python benchmarks/bench_analysis_study.py
"""

from __future__ import annotations

import itertools
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))  # the analysis tests' gmsh mesh
from _fixtures import gmsh_mesh  # noqa: E402

ROOT = Path("runs/bench-analysis")
CONTROLS = ["GG", "HG", "SG", "TV", "VR", "SL", "IL"]


def ellipsoid_mesh(radii=(25.0, 37.0, 17.0), size=3.0):
    """A positively oriented tet mesh of an ellipsoid (mm), centred near the tongue tip's frame values."""

    def ellipsoid(occ):
        occ.dilate([(3, occ.addSphere(0, 0, 0, 1.0))], 0, 0, 0, *radii)

    pts, tets = gmsh_mesh("tongue-ish", ellipsoid, size, 3)
    pts = pts + np.array([56.8, 70.0, 20.0])
    # Keep only nodes used by tets (gmsh also returns surface-only/geometry nodes).
    used = np.unique(tets)
    remap = np.full(pts.shape[0], -1)
    remap[used] = np.arange(used.size)
    return pts[used], remap[tets]


def modes(points, n, seed):
    rng = np.random.default_rng(seed)
    c = (points - points.mean(axis=0)) / np.ptp(points, axis=0)
    out = np.empty((n, points.shape[0], 3))
    for m in range(n):
        w = rng.normal(size=(3, 3)) * 2.5
        out[m] = np.sin(c @ w + rng.uniform(0, np.pi, 3)) * rng.uniform(2.0, 12.0) * (1 + c[:, 1:2])
    return out


def displacements(A, M_lin, M_pair):
    """(n, n_nodes, 3) mm: saturating single-muscle effects plus pairwise interactions."""
    g = np.tanh(A / 0.25) / np.tanh(0.35 / 0.25)  # 0 -> 0, 0.35 -> 1, concave
    u = np.tensordot(g, M_lin, axes=(1, 0))
    pairs = list(itertools.combinations(range(A.shape[1]), 2))
    prod = np.column_stack([A[:, i] * A[:, j] for i, j in pairs]) / 0.35**2
    return u + 0.4 * np.tensordot(prod, M_pair, axes=(1, 0))


def build(points, tets) -> dict[str, Path]:
    from tonguepipe.store import StoreMesh, StoreResults, StoreRuns, write_results

    M_lin, M_pair = modes(points, 7, 1), modes(points, 21, 2)
    d1 = np.array(list(itertools.product([0, 0.35], repeat=7)))[1:]
    d2 = np.array(list(itertools.product([0, 0.175, 0.35], repeat=7)))[1:]
    test = np.random.default_rng(12).uniform(0, 0.35, size=(100, 7))
    out = {}
    for name, A in (("D1", d1), ("D2", d2), ("test", test)):
        folder = ROOT / name
        folder.mkdir(parents=True, exist_ok=True)
        runs = StoreRuns(name, CONTROLS, [f"{name}-{i:05d}" for i in range(A.shape[0])], A, design=name,
                         scheme="symmetric")
        write_results(folder / "results.h5", runs, StoreMesh(points, tets, mesh_hash="bench-ellipsoid"),
                      StoreResults(displacements=displacements(A, M_lin, M_pair).astype(np.float32)))
        out[name] = folder
    return out


def main() -> None:
    from tonguepipe.cli import main as cli

    os.environ.setdefault("MPLBACKEND", "Agg")
    t0 = time.perf_counter()
    points, tets = ellipsoid_mesh()
    s = build(points, tets)
    lines = [f"bench_analysis_study  {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}  load {os.getloadavg()[0]:.1f}",
             f"mesh {points.shape[0]} nodes, {tets.shape[0]} tets; stores built in {time.perf_counter() - t0:.1f} s", ""]
    d1, d2, t = (str(s[k]) for k in ("D1", "D2", "test"))
    commands = [
        ["analyse", "pca", d1, "--against", d2],
        ["analyse", "pca", d2],
        ["analyse", "regress", d1, "--against", d2, "--test", t],
        ["analyse", "regress", d2, "--test", t, "--basis", d1],
        ["analyse", "nets", d2, "--test", t, "--basis", d1],
        ["analyse", "hull", d2, "--against", d1, "--test", t, "--basis", d1],
        ["analyse", "extremes", d2, "--basis", d1],
        ["analyse", "report", d1],
    ]
    for argv in commands:
        t1 = time.perf_counter()
        code = cli(argv)
        line = f"{time.perf_counter() - t1:7.1f} s  exit {code}  tonguepipe {' '.join(argv)}"
        print(line, flush=True)
        lines.append(line)
        if code:
            sys.exit(code)
    text = "\n".join(lines) + "\n"
    out = Path(__file__).parent / "results" / "analysis_study.txt"
    out.parent.mkdir(exist_ok=True)
    out.write_text(text)


if __name__ == "__main__":
    main()
