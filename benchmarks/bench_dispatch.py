"""Dispatch benchmark: joblib parallel efficiency on 2 workers and per-run overhead beyond the solver.

Runs a slice of D1 on the coarse demo model (runs/demo/model, made by `tonguepipe demo` or here) with the
bundled solver: once on 1 worker (in this process), once on 2 loky workers (forced rerun of the same runs).

* parallel efficiency = T(1 worker) / (2 x T(2 workers)), wall times of the same runs;
* per-run overhead = (wall time of the 1-worker dispatch - solver time summed over runs) / runs: everything
  tonguepipe adds per run (task set-up, log judging, done.json, bookkeeping) beyond solve() itself;
  also the loky cost: 2 x T(2 workers) - (sum of execute_run times), per run.

Usage: python benchmarks/bench_dispatch.py [N_RUNS]   (default 16) -> benchmarks/results/dispatch.txt
"""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from tonguepipe.demo import _assign, _mesh, _phantom  # noqa: E402
from tonguepipe.dispatch import RunSelection, RunSettings, TargetSettings, run_study, solve_settings  # noqa: E402
from tonguepipe.layout.model import ModelDir, ModelFiles  # noqa: E402
from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study, load_study  # noqa: E402


def model_dir() -> Path:
    demo = ROOT / "runs" / "demo"
    if not ModelFiles(demo / "model").is_complete():
        if not (demo / "anatomy" / "anatomy.toml").is_file():
            _phantom(demo / "anatomy")
        if not (demo / "mesh" / "mesh.json").is_file():
            _mesh(demo / "anatomy", demo / "mesh", 3000)
        _assign(demo / "mesh", demo / "anatomy", demo / "model")
    return demo / "model"


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 16
    model = model_dir()
    root = ROOT / "runs" / "bench_dispatch"
    create_study("d1", CreateSettings(DesignChoice("D1"), ModelSource(model_dir=model)), root=root)
    st = load_study(root / "d1")
    stride = max(1, st.n_runs // n)
    sl = (0, stride)
    run_study(st, RunSettings(solve=solve_settings(backend="bundled"), target=TargetSettings("local"), runs=RunSelection(slice_=(1, stride * 8)), jobs=1))  # warm caches (numba)
    load0 = os.getloadavg()
    t = time.perf_counter()
    s1 = run_study(st, RunSettings(solve=solve_settings(backend="bundled"), target=TargetSettings("local"), runs=RunSelection(force=True, slice_=sl), jobs=1))
    t1 = time.perf_counter() - t
    t = time.perf_counter()
    s2 = run_study(st, RunSettings(solve=solve_settings(backend="bundled"), target=TargetSettings("local"), runs=RunSelection(force=True, slice_=sl), jobs=2))
    t2 = time.perf_counter() - t
    load1 = os.getloadavg()
    k = s1.selected
    solver1 = sum(r["wall_time"] for r in s1.records)
    over1 = sum(r["overhead"] for r in s1.records) / k
    exec2 = sum(r["wall_time"] + r["overhead"] for r in s2.records)
    eff = t1 / (2 * t2)
    cpu1 = sum(r["cpu_time"] for r in s1.records) / k
    cpu2 = sum(r["cpu_time"] for r in s2.records) / k
    busy = exec2 / (2 * t2)
    nodes = ModelDir.read(model).n_nodes
    lines = [
        f"bench_dispatch: {k} runs of D1 (every {stride}th) on the coarse demo model ({nodes} nodes), bundled solver",
        f"command: .venv/bin/python benchmarks/bench_dispatch.py {n}",
        f"load average before/after: {load0[0]:.2f} / {load1[0]:.2f} (2 cores, shared machine)",
        f"1 worker : wall {t1:.2f} s, solver {solver1:.2f} s, {s1.ok} ok {s1.failed} failed",
        f"2 workers: wall {t2:.2f} s, {s2.ok} ok {s2.failed} failed",
        f"parallel efficiency on 2 workers: {100 * eff:.1f} % of ideal (target >= 90 %)",
        f"per-run dispatch overhead beyond the solver, 1 worker: {(t1 - solver1) / k:.3f} s "
        f"(execute_run's own share {over1:.3f} s) (target <= 0.2 s)",
        f"per-run loky cost on 2 workers: {(2 * t2 - exec2) / k:.3f} s (2 x wall - sum of run times, per run)",
        f"worker busy fraction on 2 workers: {100 * exec2 / (2 * t2):.1f} % (time inside execute_run / 2 x wall);"
        f" solver time per run {solver1 / k:.2f} s on 1 worker, "
        f"{sum(r['wall_time'] for r in s2.records) / k:.2f} s on 2 workers",
        f"solver CPU time per run: {cpu1:.2f} s on 1 worker, {cpu2:.2f} s on 2 workers",
        f"load-independent efficiency estimate = busy fraction x CPU(1)/CPU(2) = {100 * busy * cpu1 / cpu2:.1f} %"
        " (the wall-time ratio above also counts cores taken by other users of the machine)",
    ]
    text = "\n".join(lines) + "\n"
    print(text, end="")
    out = ROOT / "benchmarks" / "results" / "dispatch.txt"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text)


if __name__ == "__main__":
    main()
