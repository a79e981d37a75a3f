"""Side-by-side speed of the bundled solver: this checkout against another git revision (default ``main``), on
the tongue reference decks carried in tests/data/febio/dev.

Timings on this machine vary by ±40 % with the load, so both solvers run in the same call, alternating A and B
per repeat, each solve in a fresh interpreter (numba's cache warmed by one untimed solve of each side first);
the fastest wall of each side is reported, with the ratio B/A (> 1: this checkout is slower) and the load.

    .venv/bin/python benchmarks/bench_solver_ab.py [--ref main] [--cases c02_sl,c06_hyoid_then_sl]
        [--repeat 3] [--out benchmarks/results/solver_ab.txt]

The revision is unpacked with ``git archive`` into a temporary folder and put first on PYTHONPATH; both sides
use this checkout's virtual environment.
"""

from __future__ import annotations

import argparse
import gzip
import json
import math
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEV = ROOT / "tests" / "data" / "febio" / "dev"
CASES = "c02_sl,c06_hyoid_then_sl,c07c_sl_ut4,c12_sl_tight"

CHILD = r"""
import json, sys, time
from tonguepipe.solver.api import solve
t = time.perf_counter()
r = solve(sys.argv[1], log=None)
print(json.dumps({"wall": time.perf_counter() - t, "status": r.status,
                  "counts": [r.time_steps, r.iterations, r.rhs_evaluations, r.reformations]}))
"""


def _solve(src: Path, deck: Path) -> dict:
    env = dict(os.environ, PYTHONPATH=str(src), OMP_NUM_THREADS="1")
    proc = subprocess.run([sys.executable, "-c", CHILD, str(deck)], capture_output=True, text=True, env=env,
                          cwd=src)
    if proc.returncode != 0:
        raise SystemExit(f"error: solve of {deck.name} with {src} failed: {proc.stderr.strip()[-300:]}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ref", default="main", help="git revision to compare against")
    ap.add_argument("--cases", default=CASES)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "solver_ab.txt"))
    args = ap.parse_args(argv)
    head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True, cwd=ROOT)
    ref = subprocess.run(["git", "rev-parse", "--short", args.ref], capture_output=True, text=True, cwd=ROOT)
    if ref.returncode != 0:
        print(f"error: unknown git revision {args.ref!r}", file=sys.stderr)
        return 1
    tmp = Path(tempfile.mkdtemp(prefix="tonguepipe-ab-"))
    try:
        other = tmp / "ref"
        other.mkdir()
        archive = subprocess.run(["git", "archive", args.ref, "tonguepipe"], capture_output=True, cwd=ROOT,
                                 check=True).stdout
        subprocess.run(["tar", "-x", "-C", str(other)], input=archive, check=True)
        decks = {}
        for case in args.cases.split(","):
            deck = tmp / f"{case}.feb"
            with gzip.open(DEV / case / "deck.feb.gz", "rb") as f_in, open(deck, "wb") as f_out:
                shutil.copyfileobj(f_in, f_out)
            decks[case] = deck
        sides = {"A (" + args.ref + " " + ref.stdout.strip() + ")": other,
                 "B (this checkout " + head.stdout.strip() + ")": ROOT}
        load = os.getloadavg()[0]
        lines = [f"# bench_solver_ab.py  {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}  "
                 f"{platform.machine()} python {platform.python_version()}  load {load:.2f} at start",
                 f"# command: .venv/bin/python benchmarks/bench_solver_ab.py {' '.join(argv or sys.argv[1:])}".rstrip(),
                 f"# A = {list(sides)[0]}, B = {list(sides)[1]}; fastest of {args.repeat} alternating solves each,"
                 " fresh interpreter, one thread",
                 f"{'case':22s} {'counts A':>16s} {'counts B':>16s} {'A s':>7s} {'B s':>7s} {'B/A':>6s}"]
        print("\n".join(lines), flush=True)
        ratios = []
        for case, deck in decks.items():
            for src in sides.values():            # warm numba's cache of each side (not timed)
                _solve(src, deck)
            walls = {k: [] for k in sides}
            counts = {}
            for _ in range(args.repeat):
                for name, src in sides.items():
                    r = _solve(src, deck)
                    walls[name].append(r["wall"])
                    counts[name] = "/".join(map(str, r["counts"]))
            a, b = (min(w) for w in walls.values())
            ratios.append(b / a)
            ca, cb = counts.values()
            row = f"{case:22s} {ca:>16s} {cb:>16s} {a:7.2f} {b:7.2f} {b / a:6.3f}"
            print(row, flush=True)
            lines.append(row)
        geo = math.prod(ratios) ** (1 / len(ratios))
        tail = [f"# geometric mean B/A {geo:.3f}; load {os.getloadavg()[0]:.2f} at end"]
        print("\n".join(tail))
        Path(args.out).write_text("\n".join(lines + tail) + "\n")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
