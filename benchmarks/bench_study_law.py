"""A small tongue study with a muscle law, end to end through the CLI, and one of its runs against FEBio 4.11.

Runs ``tonguepipe study create NAME --design csv --csv CSV --model MODEL`` and ``tonguepipe study run NAME
--jobs J`` (the default strategy, family, with its verification sample), then FEBio (``febio4 -i run.feb``,
one thread) and ``tonguepipe-solve`` (FEBio's path, ``-strategy exact``) on the deck of one run (the last of
the csv, or ``--run-index``) in its run folder, and prints: the study's summary lines, both solvers' counters
and wall seconds, and max|Δu|/max|u| of the study's answer (final.npz) and of the exact solve against FEBio's
final displacement record. The machine load is printed before and after.

    .venv/bin/python benchmarks/bench_study_law.py --model runs/model_3k_mus --csv levels.csv \\
        --study runs/study_mus [--jobs 2] [--out benchmarks/results/study_law_3k_muscle.txt]

MODEL is a model folder of `tonguepipe assign` (e.g. ``--muscle-law muscle``); CSV a design csv (a header of
control names, one row of levels in MPa per run). The study folder must not exist.
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(Path(__file__).resolve().parent))   # benchmarks/_results.py, also when loaded by a test
from _paths import find_febio  # noqa: E402
from _results import command_line  # noqa: E402

from tonguepipe.layout.study import RunDir  # noqa: E402
from tonguepipe.solver.logfile import read_log  # noqa: E402
from tonguepipe.studies.archive import load_final  # noqa: E402

BIN = Path(sys.executable).parent
COUNTERS = ("Number of time steps completed", "Total number of equilibrium iterations",
            "Total number of right hand evaluations", "Total number of stiffness reformations")


def load() -> str:
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def counters(text: str) -> str:
    vals = []
    for label in COUNTERS:
        line = next((ln for ln in text.splitlines() if label in ln), "")
        vals.append(line.rsplit(":", 1)[-1].strip() or "?")
    return "/".join(vals)


def last_u(text: str) -> tuple[np.ndarray, np.ndarray]:
    rec = [r for r in read_log(text)["records"] if r["data"] == "ux;uy;uz"][-1]
    return np.asarray(rec["ids"]), np.asarray(rec["values"])


def timed(cmd, cwd, env=None) -> tuple[float, subprocess.CompletedProcess]:
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, env=env)
    return time.perf_counter() - t0, proc


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", required=True)
    ap.add_argument("--csv", required=True)
    ap.add_argument("--study", required=True)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--run-index", type=int, default=-1, help="which run (csv row, 0-based) to check against FEBio")
    ap.add_argument("--febio", default=None)
    ap.add_argument("--out", default=None, help="also write the report here")
    args = ap.parse_args()
    febio = args.febio or find_febio()
    lines = [f"# bench_study_law.py  {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}  {platform.machine()} "
             f"{os.cpu_count()} cores  python {platform.python_version()}",
             command_line("bench_study_law.py"),
             f"# load average before: {load()}"]
    tp = str(BIN / "tonguepipe")
    _, proc = timed([tp, "study", "create", args.study, "--design", "csv", "--csv", args.csv, "--model", args.model],
                    ".")
    if proc.returncode:
        sys.exit(f"study create failed: {proc.stderr.strip()}")
    lines += ["$ tonguepipe study create ...", *proc.stdout.strip().splitlines()]
    wall, proc = timed([tp, "study", "run", args.study, "--jobs", str(args.jobs)], ".")
    lines += [f"$ tonguepipe study run {args.study} --jobs {args.jobs}   ({wall:.1f} s wall, rc {proc.returncode})",
              *[ln for ln in (proc.stdout + proc.stderr).strip().splitlines() if not ln.startswith("runs: ")]]
    design = Path(args.study) / "design.csv"
    run_id = design.read_text().splitlines()[1:][args.run_index].split(",")[0]
    run = RunDir(Path(args.study) / "runs" / run_id)
    lines.append(f"# run {run_id}: {run.deck.read_text().splitlines()[2].strip()}")
    env = {**os.environ, "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1", "TONGUEPIPE_SOLVER_THREADS": "1"}
    raw = load_final(run.final)
    u_study = np.asarray(raw["displacements"], float)
    if febio is None:
        lines.append("# FEBio: not found (skipped)")
    else:
        fw, fp = timed([febio, "-i", "run.feb", "-o", "bench_febio.log", "-p", "bench_febio.xplt", "-silent"],
                       run.folder, env)
        ew, ep = timed([str(BIN / "tonguepipe-solve"), "-i", "run.feb", "-o", "bench_exact.log", "-silent",
                        "-strategy", "exact"], run.folder, env)
        ftext = (run.folder / "bench_febio.log").read_text()
        etext = (run.folder / "bench_exact.log").read_text()
        ids, u_febio = last_u(ftext)
        eids, u_exact = last_u(etext)
        assert (ids == np.asarray(raw["node_ids"])).all() and (ids == eids).all()
        scale = float(np.abs(u_febio).max())
        lines += [f"# FEBio: {febio}",
                  "solver                      wall s  steps/iters/RHS/reforms  max|du|/max|u| vs FEBio  rc",
                  f"febio4                    {fw:8.1f}  {counters(ftext):>23s}  {0.0:24.2e}  {fp.returncode}",
                  f"tonguepipe-solve exact    {ew:8.1f}  {counters(etext):>23s}  "
                  f"{np.abs(u_exact - u_febio).max() / scale:24.2e}  {ep.returncode}",
                  f"the study's answer ({raw_path(run)})  {'':23s}  {np.abs(u_study - u_febio).max() / scale:24.2e}",
                  f"# max|u| (largest component) {scale:.4f} mm"]
        for f in ("bench_febio.log", "bench_febio.xplt", "bench_exact.log"):
            (run.folder / f).unlink(missing_ok=True)
    lines.append(f"# load average after: {load()}")
    text = "\n".join(lines) + "\n"
    print(text, end="")
    if args.out:
        Path(args.out).write_text(text)


def raw_path(run: RunDir) -> str:
    done = run.read_done() or {}
    return f"path {done.get('path', '?')}"


if __name__ == "__main__":
    main()
