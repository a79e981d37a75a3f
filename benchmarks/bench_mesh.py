"""Benchmark the mesh series on the phantom: nodes, elements, quality, wall time and peak memory per mesh.

Each mesh is built by its own `tonguepipe mesh build` process, so the peak resident memory (from
``os.wait4``'s rusage) is that mesh's alone. Usage:

    .venv/bin/python benchmarks/bench_mesh.py [--anatomy runs/phantom] [--nodes 1000,2600,...] [--out runs/bench_mesh]

Prints a table and writes it to benchmarks/results/mesh.txt. Targets (issue 3): 46k nodes in < 60 s;
180k nodes in < 10 min and < 8 GB.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_NODES = "1000,2600,15000,29000,46000,106000,180000"


def run_one(anatomy: Path, nodes: int, out: Path) -> dict:
    """Build one mesh in a child process; returns its figures (or the error)."""
    exe = ROOT / ".venv" / "bin" / "tonguepipe"
    cmd = [
        str(exe),
        "mesh",
        "build",
        "--anatomy",
        str(anatomy),
        "--nodes",
        str(nodes),
        "--out",
        str(out),
        "-q",
    ]
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    err = proc.stderr.read().strip()
    proc.returncode = os.waitstatus_to_exitcode(status)
    row = {
        "target": nodes,
        "wall_s": wall,
        "peak_mb": usage.ru_maxrss / 1024.0,
        "cpu_s": usage.ru_utime + usage.ru_stime,
    }
    if proc.returncode != 0:
        row["error"] = err.splitlines()[-1] if err else f"exit {proc.returncode}"
        return row
    doc = json.loads((out / "mesh.json").read_text())
    rep = doc["report"]
    row.update(
        nodes=rep["nodes"],
        elements=rep["elements"],
        min_dih=rep["min_dihedral_deg"],
        p1_dih=rep["p1_min_dihedral_deg"],
        max_dih=rep["max_dihedral_deg"],
        rr=rep["median_radius_ratio"],
        vol_err=100 * rep["volume_error"],
        sharp=100 * rep["sharp_edge_fraction"],
        tries=len(doc["info"]["tries"]),
    )
    return row


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--anatomy", default=str(ROOT / "runs" / "phantom"))
    ap.add_argument("--nodes", default=DEFAULT_NODES)
    ap.add_argument("--out", default=str(ROOT / "runs" / "bench_mesh"))
    ap.add_argument("--results", default=str(ROOT / "benchmarks" / "results" / "mesh.txt"))
    args = ap.parse_args()
    anatomy = Path(args.anatomy)
    if not anatomy.is_dir():
        print(
            f"error: {anatomy}: no anatomy folder (run `tonguepipe anatomy phantom` first)", file=sys.stderr
        )
        return 2
    head = (
        f"{'target':>7} {'nodes':>7} {'elements':>9} {'min dih':>7} {'p1 dih':>6} {'max dih':>7} "
        f"{'med rr':>6} {'vol err%':>8} {'sharp%':>6} {'tries':>5} {'wall s':>7} {'cpu s':>7} {'peak MB':>8}"
    )
    lines = [
        f"# tonguepipe mesh build on {os.path.relpath(anatomy, ROOT)} ({time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, "
        f"{platform.machine()}, {os.cpu_count()} cores; one process per mesh, 1 gmsh thread)",
        f"# command: .venv/bin/python benchmarks/bench_mesh.py --nodes {args.nodes}",
        head,
    ]
    print("\n".join(lines), flush=True)
    for n in [int(x) for x in args.nodes.split(",") if x]:
        r = run_one(anatomy, n, Path(args.out) / f"n{n:07d}")
        if "error" in r:
            line = f"{n:>7} FAILED after {r['wall_s']:.1f} s: {r['error']}"
        else:
            line = (
                f"{n:>7} {r['nodes']:>7} {r['elements']:>9} {r['min_dih']:>7.2f} {r['p1_dih']:>6.2f} "
                f"{r['max_dih']:>7.2f} {r['rr']:>6.3f} {r['vol_err']:>+8.3f} {r['sharp']:>6.2f} {r['tries']:>5} "
                f"{r['wall_s']:>7.1f} {r['cpu_s']:>7.1f} {r['peak_mb']:>8.0f}"
            )
        print(line, flush=True)
        lines.append(line)
        results = Path(args.results)
        results.parent.mkdir(parents=True, exist_ok=True)
        tmp = results.with_suffix(".txt.tmp")
        tmp.write_text("\n".join(lines) + "\n")  # rewritten (atomically) after every mesh
        os.replace(tmp, results)
    return 0


if __name__ == "__main__":
    sys.exit(main())
