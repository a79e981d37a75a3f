"""Results-store benchmark: what the kill-safe layout costs (every chunk allocated and NaN-filled at creation).

A store for N_RUNS runs on a mesh of N_NODES nodes (default 127 x 46,000: design D1 on the 46k-node mesh) is
created (dimension scales, fixed-length strings, early-allocated chunks, per-row checksums), every run is
written with its flushes, the whole file is read back through ``Results.displacements`` and every row is
verified against its checksums as each harvest does (``StoreWriter.damaged_rows``); for scale, the same arrays are
also written once into a plain h5py dataset (default lazy allocation, one chunk per run).

Usage: python benchmarks/bench_store.py [N_RUNS] [N_NODES]   -> benchmarks/results/store.txt
"""

from __future__ import annotations

import os
import sys
import tempfile
import time
from pathlib import Path

import h5py
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from tonguepipe.store import RunArrays, RunRow, StoreMesh, StoreRuns, StoreWriter, open_results  # noqa: E402


def main() -> None:
    n_runs = int(sys.argv[1]) if len(sys.argv) > 1 else 127
    n_nodes = int(sys.argv[2]) if len(sys.argv) > 2 else 46_000
    n_el = 5 * n_nodes
    rng = np.random.default_rng(0)
    u = rng.normal(size=(n_nodes, 3)).astype(np.float32)
    load0 = os.getloadavg()
    with tempfile.TemporaryDirectory(dir=ROOT / "runs") as tmp:
        path = Path(tmp) / "results.h5"
        t = time.perf_counter()
        runs = StoreRuns("b", list("ABCDEFG"), [f"{i:016x}" for i in range(n_runs)], np.zeros((n_runs, 7)),
                         design="bench", scheme="s")
        w = StoreWriter.create(path, runs, StoreMesh(rng.normal(size=(n_nodes, 3)), rng.integers(0, n_nodes, (n_el, 4))))
        t_create = time.perf_counter() - t
        t = time.perf_counter()
        for i in range(n_runs):
            w.write_run(i, RunRow("ok", counters=(10, 20, 30, 4), wall_time=1.0, stamp=f"{i:016x}"), RunArrays(u))
        t_write = time.perf_counter() - t
        w.close()
        size = path.stat().st_size
        t = time.perf_counter()
        with open_results(path) as r:
            total = float(r.displacements().sum())
        t_read = time.perf_counter() - t
        t = time.perf_counter()
        with StoreWriter.open(path) as w2:  # what every harvest does first (issue 26): all rows vs their checksums
            bad = w2.damaged_rows()
        t_verify = time.perf_counter() - t
        plain = Path(tmp) / "plain.h5"
        t = time.perf_counter()
        with h5py.File(plain, "w") as f:
            ds = f.create_dataset("u", shape=(n_runs, n_nodes, 3), dtype=np.float32, chunks=(1, n_nodes, 3),
                                  fillvalue=np.float32(np.nan))
            for i in range(n_runs):
                ds[i] = u
                f.flush()
        t_plain = time.perf_counter() - t
    load1 = os.getloadavg()
    mb = n_runs * n_nodes * 3 * 4 / 1e6
    lines = [
        f"bench_store: {n_runs} runs x {n_nodes} nodes ({mb:.1f} MB of float32 displacements), tmp under runs/",
        f"command: .venv/bin/python benchmarks/bench_store.py {n_runs} {n_nodes}",
        f"load average before/after: {load0[0]:.2f} / {load1[0]:.2f} (2 cores, shared machine)",
        f"create (all chunks allocated, NaN-filled): {t_create:.2f} s; file {size / 1e6:.1f} MB",
        f"write every run (3 flushes each): {t_write:.2f} s = {1e3 * t_write / n_runs:.1f} ms per run",
        f"read all displacements back (each row checked against its checksum): {t_read:.2f} s (sum {total:.3g})",
        f"verify every row against its checksums (StoreWriter.damaged_rows, as harvest does): {t_verify:.2f} s, "
        f"{len(bad)} damaged",
        f"plain h5py dataset, lazy chunks, one flush per run (for scale): {t_plain:.2f} s",
        f"layout create + writes / plain writes: {(t_create + t_write) / t_plain:.2f}",
    ]
    out = ROOT / "benchmarks" / "results" / "store.txt"
    out.write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
