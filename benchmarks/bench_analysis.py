"""Timings of the analysis stage at the dissertation's sizes, on synthetic data.

- decimation of a closed surface (gmsh sphere, ~23k triangles) to 2,000 triangles, kept ids checked;
- PCA of D2-sized postures: 2,186 runs x 960 nodes x 3 (thin SVD);
- linear regressions both ways on 2,186 x 7;
- the 7-7-7 and 20-7 networks on 2,186 runs (one seed each);
- point-in-hull on 7-D scores of the 3^7 factorial: LP per query against qhull facets, 200 queries.

Run: .venv/bin/python benchmarks/bench_analysis.py [--qhull-full]  -> prints and writes benchmarks/results/analysis.txt
"""

from __future__ import annotations

import itertools
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))  # the analysis tests' gmsh mesh
from _fixtures import gmsh_mesh  # noqa: E402


def timed(fn, *a, **k):
    t0, c0 = time.perf_counter(), time.process_time()
    out = fn(*a, **k)
    return out, time.perf_counter() - t0, time.process_time() - c0


def sphere_mesh(size: float):
    """A gmsh sphere's surface triangles (radius 20 mm) at mesh size ``size``."""
    return gmsh_mesh("s", lambda occ: occ.addSphere(0, 0, 0, 20), size, 2)


def main() -> None:
    from tonguepipe.analysis.hull import hull_facets, in_hull, in_hull_lp
    from tonguepipe.analysis.nets import BACKWARD_HIDDEN, FORWARD_HIDDEN, train_net
    from tonguepipe.analysis.pca import fit_pca
    from tonguepipe.analysis.regression import regress_both
    from tonguepipe.analysis.subset import decimate_surface

    lines = [f"bench_analysis  {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}  python {platform.python_version()}"
             f"  load {os.getloadavg()[0]:.1f}", "(wall s / cpu s; the machine is shared, expect +-40 %)", ""]

    pts, tri = sphere_mesh(0.75)
    sub, w, c = timed(decimate_surface, pts, tri, 2000)
    ok = np.all(np.isin(sub.node_ids, np.unique(tri)))
    lines.append(f"decimate {tri.shape[0]} -> {sub.faces.shape[0]} triangles, {sub.n_nodes} kept nodes "
                 f"(all original ids: {ok}): {w:.3f} / {c:.3f}")

    rng = np.random.default_rng(0)
    A = np.array(list(itertools.product([0, 0.175, 0.35], repeat=7)))[1:]
    n_coord = 3 * 960
    modes = rng.normal(size=(14, n_coord))
    X = 50 + A @ modes[:7] * 10 + (A**2) @ modes[7:] * 5 + 1e-3 * rng.normal(size=(A.shape[0], n_coord))
    basis, w, c = timed(fit_pca, X)
    lines.append(f"PCA {X.shape[0]} x {X.shape[1]}: {w:.3f} / {c:.3f}; components for 99 %: {basis.n_for(0.99)}")
    P = basis.scores(X, 7)
    _, w, c = timed(regress_both, A, P)
    lines.append(f"linear regressions both ways, {A.shape[0]} x 7: {w:.4f} / {c:.4f}")
    net, w, c = timed(train_net, A, P, FORWARD_HIDDEN, seed=0)
    lines.append(f"network 7-7-7 ({net.n_iter} epochs): {w:.2f} / {c:.2f}")
    net, w, c = timed(train_net, P, A, BACKWARD_HIDDEN, seed=0)
    lines.append(f"network 20-7 ({net.n_iter} epochs): {w:.2f} / {c:.2f}")

    Q = P[rng.choice(P.shape[0], 200)] * rng.uniform(0.7, 1.3, size=(200, 1))
    lp, w_lp, c_lp = timed(in_hull_lp, P, Q)
    _, w_a, _ = timed(in_hull, P, Q)
    lines.append(f"hull 7-D, {P.shape[0]} points, 200 queries: LP {w_lp:.2f} s ({1e3 * w_lp / 200:.1f} ms/query); "
                 f"in_hull(auto: box and sample shortcuts, then LP) {w_a:.2f} s; inside {int(lp.sum())}")
    # qhull on all 2,186 points took 68 s and 1.1 M facets here (load 3): run it on a subsample unless asked.
    m = P.shape[0] if "--qhull-full" in sys.argv else 600
    Pm = P[rng.choice(P.shape[0], m, replace=False)]
    lp, w_lp, _ = timed(in_hull_lp, Pm, Q)
    fac, w_h, c_h = timed(hull_facets, Pm)
    inside, w_q, c_q = timed(fac.contains, Q, 1e-9 * np.abs(Pm).max())
    lines.append(f"hull 7-D, {m} points, 200 queries: LP {1e3 * w_lp / 200:.1f} ms/query; qhull {w_h:.2f} s "
                 f"({fac.normals.shape[0]} facets) + test {1e3 * w_q / 200:.2f} ms/query; "
                 f"LP and facets agree on {int((lp == inside).sum())}/200")

    text = "\n".join(lines) + "\n"
    print(text, end="")
    out = Path(__file__).parent / "results" / "analysis.txt"
    out.parent.mkdir(exist_ok=True)
    out.write_text(text)


if __name__ == "__main__":
    main()
