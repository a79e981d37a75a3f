"""Benchmark of the bundled solver on FEBio's DEV reference cases (and the phantom's big mesh if present).

For each case, one fresh interpreter runs ``tonguepipe.solver.api.solve`` and reports wall time (s),
peak resident memory (MiB, getrusage) and the counters; FEBio 4.11's walls (skyline / Pardiso, one
thread, from summary.json) are printed beside them. Results go to benchmarks/results/solver.txt.

    .venv/bin/python benchmarks/bench_solver.py [--cases c02_sl,c05_all_half] [--big DECK] [--repeat 2]
"""

from __future__ import annotations

import argparse
import json
import platform
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))     # the shared reference folder is found by tests/_paths.py
from _paths import SHARED_DEV as DEV  # noqa: E402

OUT = ROOT / "benchmarks" / "results" / "solver.txt"

_HEADER_LINES: list[str] = []

CHILD = r"""
import json, resource, sys, time
from tonguepipe.solver.api import solve
t = time.perf_counter()
r = solve(sys.argv[1], log=sys.argv[2])
wall = time.perf_counter() - t
ru = resource.getrusage(resource.RUSAGE_SELF)
peak = ru.ru_maxrss / 1024
print(json.dumps({"ok": r.ok, "status": r.status, "wall": wall, "peak_mib": peak,
                  "cpu": ru.ru_utime + ru.ru_stime,
                  "counts": [r.time_steps, r.iterations, r.rhs_evaluations, r.reformations]}))
"""


def run_case(deck: Path, log: Path) -> dict:
    proc = subprocess.run([sys.executable, "-c", CHILD, str(deck), str(log)], capture_output=True,
                          text=True, cwd=ROOT)
    if proc.returncode != 0:
        return {"ok": False, "status": "crash: " + proc.stderr.strip().splitlines()[-1], "wall": 0,
                "cpu": 0, "peak_mib": 0, "counts": [0, 0, 0, 0]}
    return json.loads(proc.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cases", default="")
    ap.add_argument("--big", default="", help="a deck of the phantom's 46k-node mesh (optional)")
    ap.add_argument("--repeat", type=int, default=2, help="runs per case; the fastest is reported")
    ap.add_argument("--append", action="store_true", help="append to the results file (e.g. --cases none --big DECK)")
    args = ap.parse_args()
    cases = [c for c in sorted(p.name for p in DEV.iterdir() if p.is_dir())
             if not args.cases or c in args.cases.split(",")]
    logdir = ROOT / "runs" / "bench_solver"
    logdir.mkdir(parents=True, exist_ok=True)
    lines = [f"# bench_solver.py  {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}  "
             f"{platform.machine()} python {platform.python_version()}",
             "# command: .venv/bin/python benchmarks/bench_solver.py",
             "# one case per fresh interpreter (numba JIT cache warm), fastest of --repeat runs; wall = solve()",
             "# inside the process (start-up excluded), cpu = the whole process; shared VM, other jobs running",
             "# FEBio walls from reference/febio/dev/*/summary.json (quiet VM, OMP_NUM_THREADS=1)",
             f"{'case':28s} {'status':18s} {'steps/iters/rhs/refs':>20s} {'FEBio counts':>16s} "
             f"{'wall s':>7s} {'cpu s':>6s} {'peak MiB':>8s} {'FEBio sky/pard s':>16s}"]
    _HEADER_LINES[:] = lines
    print("\n".join(lines), flush=True)
    for c in cases:
        summ = json.loads((DEV / c / "summary.json").read_text())["runs"]
        sky, par = summ["skyline"], summ["pardiso"]
        fc = f"{sky['steps']}/{sky['equilibrium_iterations']}/{sky['rhs_evaluations']}/{sky['stiffness_reformations']}"
        runs = [run_case(DEV / c / "deck.feb", logdir / f"{c}.log") for _ in range(max(1, args.repeat))]
        r = min(runs, key=lambda x: x["wall"])
        row = (f"{c:28s} {r['status'][:18]:18s} {'/'.join(map(str, r['counts'])):>20s} {fc:>16s} "
               f"{r['wall']:7.2f} {r.get('cpu', 0):6.2f} {r['peak_mib']:8.0f} "
               f"{sky['wall_s']:7.1f}/{par['wall_s']:<7.1f}")
        print(row, flush=True)
        lines.append(row)
    big = Path(args.big) if args.big else None
    if big is None:
        found = sorted((ROOT / "runs").glob("**/phantom*/**/*.feb"))
        big = found[0] if found else None
    if big is not None and big.exists():
        r = run_case(big, logdir / "big.log")
        big = big.resolve()
        row = (f"{'big: ' + str(big.relative_to(ROOT) if big.is_relative_to(ROOT) else big):28s} "
               f"{r['status'][:18]:18s} {'/'.join(map(str, r['counts'])):>20s} {'-':>16s} "
               f"{r['wall']:7.2f} {r.get('cpu', 0):6.2f} {r['peak_mib']:8.0f}")
        print(row, flush=True)
        lines.append(row)
    else:
        lines.append("# phantom 46k-node deck: not present under runs/, skipped")
    OUT.parent.mkdir(parents=True, exist_ok=True)
    if args.append and OUT.exists():
        keep = [ln for ln in lines[len(_HEADER_LINES):] if not ln.startswith("# phantom")]
        body = [ln for ln in OUT.read_text().splitlines() if not ln.startswith("# phantom")]
        OUT.write_text("\n".join(body + [f"# appended: {' '.join(sys.argv[1:])}"] + keep) + "\n")
    else:
        OUT.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
