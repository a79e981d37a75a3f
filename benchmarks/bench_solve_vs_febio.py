"""One deck, side by side: real FEBio 4.11 and tonguepipe-solve (exact and fast strategies), in one run.

Each solver runs as a child process, one after the other (``--repeat`` alternates them), one thread each
(OMP_NUM_THREADS = MKL_NUM_THREADS = TONGUEPIPE_SOLVER_THREADS = 1) unless ``--threads`` says otherwise for
ours. Printed and written to benchmarks/results/solve_vs_febio.txt: wall seconds, wall ratio to FEBio, peak
memory (ru_maxrss of each child), the counters (steps/iterations/RHS/reformations), max|Δu|/max|u| of the
final displacement record against FEBio's, the phase profile of our runs (from the log's timing block:
assembly, residuals, analysis, factorisation, back-substitution, records), and the machine load
(1-minute load average) before and after.

FEBio is ``--febio``, else what tests/_paths.py finds ($TONGUEPIPE_FEBIO, febio4 on PATH, the developers'
shared folder); without it FEBio is
skipped and the deck's reference log (febio.log.gz beside the deck) gives the comparison values.

    .venv/bin/python benchmarks/bench_solve_vs_febio.py                       # c02_sl_large, 46k nodes
    .venv/bin/python benchmarks/bench_solve_vs_febio.py --deck runs/sl15k/run.feb --runs fast,exact
    .venv/bin/python benchmarks/bench_solve_vs_febio.py --runs exact:2,fast:2 --skip-febio   # 2 threads
"""

from __future__ import annotations

import argparse
import gzip
import os
import platform
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results" / "solve_vs_febio.txt"

sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))     # the shared reference folder and FEBio are found by tests/_paths.py
sys.path.insert(0, str(Path(__file__).resolve().parent))   # benchmarks/_results.py, also when loaded by a test
from _paths import SHARED_DEV  # noqa: E402
from _paths import find_febio as _find_febio  # noqa: E402
from _results import command_line  # noqa: E402

from tonguepipe.solver.logfile import read_log  # noqa: E402

DEFAULT_DECK = SHARED_DEV / "c02_sl_large" / "deck.feb.gz"

PHASES = ("initialisation (pattern)", "evaluating stiffness", "evaluating residual", "symbolic factorisation", "numeric factorisation",
          "time in linear solver",
          "back-substitution", "IO-time (plot, dmp, data)", "Input time")


def find_febio(explicit: str | None) -> str | None:
    if explicit:
        return explicit if Path(explicit).is_file() and os.access(explicit, os.X_OK) else None
    return _find_febio()


def prepare_deck(deck: Path, work: Path) -> Path:
    """The deck as a plain .feb in the work folder (the large reference deck is gzipped)."""
    work.mkdir(parents=True, exist_ok=True)
    if deck.suffix == ".gz":
        out = work / deck.name[:-3]
        if not out.exists() or out.stat().st_mtime < deck.stat().st_mtime:
            with gzip.open(deck, "rb") as src, open(out, "wb") as dst:
                shutil.copyfileobj(src, dst)
        return out
    return deck.resolve()


def run_child(cmd: list[str], threads: int, cwd: Path) -> dict:
    """Run cmd; wall seconds and the child's own peak RSS (wait4's rusage)."""
    env = dict(os.environ)
    for var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS", "TONGUEPIPE_SOLVER_THREADS"):
        env[var] = str(threads)
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, ru = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    err = proc.stderr.read().decode(errors="replace") if proc.stderr else ""
    proc.returncode = os.waitstatus_to_exitcode(status)
    return {"wall": wall, "peak_mib": ru.ru_maxrss / 1024, "cpu": ru.ru_utime + ru.ru_stime,
            "rc": proc.returncode, "stderr": err.strip()[-300:]}


def final_displacements(log_text: str):
    recs = [r for r in read_log(log_text)["records"] if r["data"] == "ux;uy;uz"]
    return recs[-1] if recs else None


def phase_seconds(log_text: str) -> dict:
    out = {}
    for label in PHASES:
        m = re.search(re.escape(label) + r" \.* : \S+ \(([0-9.eE+-]+) sec\)", log_text)
        if m:
            out[label] = float(m.group(1))
    return out


def rel_diff(rec, ref) -> float:
    import numpy as np

    if rec is None or ref is None or len(rec["ids"]) != len(ref["ids"]):
        return float("nan")
    umax = np.abs(ref["values"]).max()
    return float(np.abs(rec["values"] - ref["values"]).max() / umax) if umax > 0 else float("nan")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--deck", default=str(DEFAULT_DECK))
    ap.add_argument("--runs", default="febio,exact,fast",
                    help="comma list of febio, exact, fast; exact:2 / fast:2 = that many threads")
    ap.add_argument("--repeat", type=int, default=1, help="alternate the runs this many times")
    ap.add_argument("--febio", default=None, help="the FEBio binary (else $TONGUEPIPE_FEBIO, PATH, the shared folder)")
    ap.add_argument("--skip-febio", action="store_true")
    ap.add_argument("--work", default=str(ROOT / "runs" / "bench_solve_vs_febio"))
    ap.add_argument("--out", default=str(OUT))
    ap.add_argument("--append", action="store_true", help="append to the results file")
    args = ap.parse_args()

    deck_src = Path(args.deck)
    work = Path(args.work)
    deck = prepare_deck(deck_src, work)
    febio = None if args.skip_febio else find_febio(args.febio)
    solver = [sys.executable, "-m", "tonguepipe.solver.cli"]
    runs = []
    for item in args.runs.split(","):
        name, _, thr = item.strip().partition(":")
        if name == "febio" and febio is None:
            continue
        runs.append((name, int(thr or 1)))
    load_before = os.getloadavg()
    header = [
        f"# bench_solve_vs_febio.py  {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}  "
        f"{platform.machine()} {os.cpu_count()} cores  python {platform.python_version()}",
        command_line("bench_solve_vs_febio.py"),
        f"# deck: {os.path.relpath(deck_src, ROOT)}",
        f"# FEBio: {febio and os.path.relpath(febio, ROOT) or 'not found (skipped; comparison against the deck folder febio.log.gz)'}",
        f"# load average before: {load_before[0]:.2f} {load_before[1]:.2f} {load_before[2]:.2f}",
        "# one child process per run, one after the other; threads = OMP/MKL/TONGUEPIPE_SOLVER_THREADS",
    ]
    print("\n".join(header), flush=True)
    results = []
    ref_rec = None
    for rep in range(args.repeat):
        for name, threads in runs:
            tag = f"{name}{'' if threads == 1 else f'-{threads}t'}-{rep}"
            log = work / f"{tag}.log"
            if name == "febio":
                cmd = [febio, "-i", str(deck), "-o", str(log), "-p", str(work / f"{tag}.xplt"), "-silent"]
            else:
                cmd = [*solver, "-i", str(deck), "-o", str(log), "-noplot", "-silent", "-strategy", name,
                       "-threads", str(threads)]
            r = run_child(cmd, threads, ROOT)
            text = log.read_text(errors="replace") if log.exists() else ""
            parsed = read_log(text) if text else {"counters": {}, "normal": False}
            r.update(name=name, threads=threads, tag=tag, counters=parsed["counters"],
                     normal=parsed.get("normal", False), phases=phase_seconds(text),
                     final=final_displacements(text) if text else None)
            if name == "febio" and r["final"] is not None:
                ref_rec = r["final"]
            results.append(r)
            c = r["counters"]
            print(f"{tag:14s} wall {r['wall']:8.1f} s  cpu {r['cpu']:8.1f} s  peak {r['peak_mib']:6.0f} MiB  "
                  f"{c.get('time_steps')}/{c.get('iterations')}/{c.get('rhs')}/{c.get('reforms')}  "
                  f"{'normal' if r['normal'] else 'FAILED rc=' + str(r['rc']) + ' ' + r['stderr']}",
                  flush=True)
    if ref_rec is None:          # no FEBio run: its reference log beside the deck
        ref_log = deck_src.parent / "febio.log.gz"
        if ref_log.exists():
            ref_rec = final_displacements(gzip.open(ref_log, "rt").read())
    load_after = os.getloadavg()
    feb = [r for r in results if r["name"] == "febio"]
    feb_wall = min(r["wall"] for r in feb) if feb else None
    lines = header + [
        "",
        f"{'run':14s} {'wall s':>8s} {'vs FEBio':>8s} {'cpu s':>8s} {'peak MiB':>8s} "
        f"{'steps/iters/RHS/reforms':>24s} {'max|du|/max|u|':>15s}  status",
    ]
    for r in results:
        c = r["counters"]
        ratio = f"{r['wall'] / feb_wall:8.3f}" if feb_wall else f"{'-':>8s}"
        d = rel_diff(r["final"], ref_rec) if r["name"] != "febio" else 0.0
        cnt = f"{c.get('time_steps')}/{c.get('iterations')}/{c.get('rhs')}/{c.get('reforms')}"
        lines.append(f"{r['tag']:14s} {r['wall']:8.1f} {ratio} {r['cpu']:8.1f} {r['peak_mib']:8.0f} "
                     f"{cnt:>24s} {d:15.2e}  {'normal' if r['normal'] else 'FAILED'}")
    lines += ["", "# where the time goes (seconds, from each log's timing block)"]
    for r in results:
        if r["phases"]:
            lines.append(f"{r['tag']:14s} " + "  ".join(f"{k.split(' (')[0]} {v:.1f}"
                                                         for k, v in r["phases"].items()))
    lines.append(f"# load average after: {load_after[0]:.2f} {load_after[1]:.2f} {load_after[2]:.2f}")
    text = "\n".join(lines) + "\n"
    print("\n".join(lines[len(header):]), flush=True)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    if args.append and out.exists():
        out.write_text(out.read_text() + "\n" + text)
    else:
        out.write_text(text)


if __name__ == "__main__":
    main()
