"""A study solved as a family against FEBio's path, per run and per study (issue 11).

    .venv/bin/python benchmarks/bench_study_family.py --model runs/model_15k_sym --tag 15k --runs 240 \\
        --jobs 2 --verify 20 [--strategy family|fast] [--minutes 60]

1. A D2-like sample: ``--sample random`` (``--runs`` rows: the 14 single-muscle rows of D2 plus rows drawn
   at random, seed 0, from the rest of D2's factorial {0, 0.175, 0.35}^7) or ``--sample subfactorial``
   (the 242 rows of D2 whose two controls outside a seeded choice of five are zero: a complete 3^5
   factorial, which keeps D2's neighbourhoods), in a study on ``--model`` (created or reused:
   ``bench-family-<tag>``); or a real design: ``--sample d2`` (the whole D2, of which the first ``--runs``
   runs in the study's own order are solved and summarised) or ``--sample lhs`` (``--runs`` LHS samples,
   ``--seed``), as `study create --design D2 / --design lhs --samples N --seed S` makes them.
2. ``study run`` with ``--strategy`` on ``--jobs`` workers, in chunks of 10 runs in the family schedule
   (the loky workers, and so their caches, live across chunks) until every run is done or ``--minutes``
   have passed; per run: wall and CPU seconds, path, counters, predictor and its error, phase timings.
3. ``--verify N``: N random accelerated runs re-solved along FEBio's path on the same workers: their
   walls are the plain per-run baseline (same runs, same invocation), and max |Δu| / max |u| is checked.

Writes ``benchmarks/results/study_family_<tag>.txt`` (appended) and ``study_family_<tag>_<strategy>.json``
(per-run records), with the
load average before, during and after. D2 extrapolation: the first 50 runs as measured plus 2,136 runs at
the mean after the first 50, divided among the workers.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
D2_RUNS = 2186


def d2_sample(controls: list[str], n: int, seed: int = 0, kind: str = "random") -> np.ndarray:
    """``random``: D2's single-control rows plus random rows (n in all). ``subfactorial``: every D2 row
    whose controls outside a random choice of five (seed) are zero: the complete {0, 0.175, 0.35}^5
    factorial (242 runs, n ignored), which keeps D2's neighbourhoods (every run's neighbours one level
    away are in it, as in D2 itself; a random sample of D2 has few of them)."""
    from tonguepipe.studies import make_design

    levels = make_design("D2", controls).levels
    if kind == "subfactorial":
        off = np.random.default_rng(seed).choice(len(controls), size=len(controls) - 5, replace=False)
        return levels[np.all(levels[:, off] == 0, axis=1)]
    nz = np.count_nonzero(levels, axis=1)
    singles = np.flatnonzero(nz == 1)
    rest = np.flatnonzero(nz > 1)
    pick = np.random.default_rng(seed).choice(rest, size=max(0, n - len(singles)), replace=False)
    return levels[np.concatenate([singles, np.sort(pick)])]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", required=True)
    ap.add_argument("--tag", required=True)
    ap.add_argument("--runs", type=int, default=240)
    ap.add_argument("--sample", default="random", choices=("random", "subfactorial", "d2", "lhs"),
                    help="random/subfactorial: D2-like samples (below); d2: the whole D2 design, of which the first "
                         "--runs in the study's own (family) order are solved; lhs: --runs Latin-hypercube "
                         "samples (`study create --design lhs --samples N --seed S`)")
    ap.add_argument("--seed", type=int, default=0, help="the sample's seed")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--verify", type=int, default=20)
    ap.add_argument("--strategy", default="family", choices=("family", "fast", "exact"))
    ap.add_argument("--predictor", default="none", help="family: start guesses along the path")
    ap.add_argument("--steps", type=int, default=2, help="family: load steps from the nearest solved run")
    ap.add_argument("--steps-kept", type=int, default=None,
                    help="family: load steps where no control switches on or off (default: --steps)")
    ap.add_argument("--max-ups", type=int, default=30, help="family: BFGS updates before a refactorisation")
    ap.add_argument("--minutes", type=float, default=None, help="stop dispatching after this long")
    ap.add_argument("--chunk", type=int, default=10)
    ap.add_argument("--study", default=None, help="study folder (default runs/bench-family-<tag>)")
    ap.add_argument("--summarise", action="store_true",
                    help="only summarise the study's runs on disk and its verify.json (no solves)")
    a = ap.parse_args()

    from tonguepipe.dispatch import run_study
    from tonguepipe.dispatch.selection import select_tasks
    from tonguepipe.dispatch.verify import verify_study
    from tonguepipe.family.schedule import family_order
    from tonguepipe.layout.model import ModelDir
    from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study, load_study

    model = ModelDir.read(Path(a.model))
    folder = Path(a.study) if a.study else ROOT / "runs" / f"bench-family-{a.tag}"
    csv = folder.parent / f".{folder.name}.csv"
    folder.parent.mkdir(parents=True, exist_ok=True)
    if a.sample in ("d2", "lhs") and not a.summarise:
        if a.sample == "d2":
            create_study(folder.name, CreateSettings(DesignChoice("D2"),
                                                     ModelSource(model_dir=Path(a.model)),
                                                     strategy=a.strategy), root=folder.parent)
        else:
            create_study(folder.name, CreateSettings(DesignChoice("lhs", samples=a.runs, seed=a.seed),
                                                     ModelSource(model_dir=Path(a.model)),
                                                     strategy=a.strategy), root=folder.parent)
    elif not a.summarise:
        rows = d2_sample(list(model.controls), a.runs, seed=a.seed, kind=a.sample)
        csv.write_text(",".join(model.controls) + "\n"
                       + "".join(",".join(repr(float(v)) for v in r) + "\n" for r in rows))
        create_study(folder.name, CreateSettings(DesignChoice("csv", csv_path=csv),
                                                 ModelSource(model_dir=Path(a.model)), strategy=a.strategy,
                                                 force=True), root=folder.parent)
    st = load_study(folder)
    from tonguepipe.backends.settings import SolveSettings, StrategySettings
    from tonguepipe.dispatch import RunSelection, RunSettings

    solve = SolveSettings(strategy=StrategySettings(a.strategy, predictor=a.predictor if a.strategy == "family"
                                                    else "none", steps=a.steps if a.strategy == "family" else 2,
                                                    steps_kept=a.steps_kept if a.strategy == "family" else None,
                                                    max_ups=a.max_ups))
    load0 = os.getloadavg()
    t0 = time.perf_counter()
    records, loads = [], []
    first = [t.run_id for t in family_order(st, select_tasks(st, solve, force=True))][:a.runs]
    open_ids = {t.run_id for t in select_tasks(st, solve)}
    todo = [] if a.summarise else [r for r in first if r in open_ids]
    deadline = None if a.minutes is None else t0 + 60 * a.minutes
    for k in range(0, len(todo), a.chunk):
        if deadline is not None and time.perf_counter() > deadline:
            break
        run_study(st, RunSettings(solve=solve, jobs=a.jobs, runs=RunSelection(run_ids=tuple(todo[k:k + a.chunk]))),
                  on_result=lambda rec: (records.append({**rec, "t_done": time.perf_counter() - t0}),
                                         loads.append(os.getloadavg()[0])))
        print(f"{len(records)} runs, {time.perf_counter() - t0:.0f} s, load {os.getloadavg()[0]:.2f}", flush=True)
    t_runs = time.perf_counter() - t0
    load1 = os.getloadavg()
    if a.summarise:
        from tonguepipe.studies.verification import read_verify

        ver = read_verify(st)
    else:
        ver = verify_study(st, a.verify, jobs=a.jobs, seed=0) if a.verify else None
    load2 = os.getloadavg()
    now = len(records)
    # every run of the study on disk, in the order they finished: a resumed benchmark counts them all
    records = on_disk(st, first if a.sample == "d2" else None)
    out = summarise(st, records, ver, a, t_runs, (load0, loads, load1, load2), model, now)
    res = ROOT / "benchmarks" / "results"
    res.mkdir(parents=True, exist_ok=True)
    with open(res / f"study_family_{a.tag}.txt", "a") as fh:
        fh.write(out + "\n")
    (res / f"study_family_{a.tag}_{a.strategy}.json").write_text(json.dumps(
        {"records": [_slim(r) for r in records], "verify": ver, "args": vars(a)}, indent=0, default=str))
    print(out)
    return 0


def on_disk(st, ids=None) -> list[dict]:
    """The done.json records of the study's runs (with a status; of ``ids`` only, if given), in the order
    they finished."""
    out = []
    for rid in st.run_ids if ids is None else ids:
        done = st.run(rid).read_done()
        if done and done.get("status"):
            out.append(done)
    return sorted(out, key=lambda r: r.get("finished", ""))


def _slim(r: dict) -> dict:
    keep = ("run_id", "status", "path", "counters", "wall_time", "cpu_time", "finished", "pid")
    d = {k: r.get(k) for k in keep}
    a0 = (r.get("attempts") or [{}])[0]
    d["solve"] = a0.get("solve")
    return d


def _sample_label(st, a) -> str:
    """What the summarised runs are: a summarised study (``--summarise``) is named by its own design, since
    it may be any study (a reproduction part, for one), not the sample this script would have made."""
    if a.summarise:
        return f"the study's design {st.design}"
    return {"d2": "D2 in its own order", "lhs": "LHS sample"}.get(a.sample, "D2-like sample")


def summarise(st, records, ver, a, t_runs, loads, model, now: int) -> str:
    load0, during, load1, load2 = loads
    ok = [r for r in records if r["status"] == "ok"]
    order = records
    wall = np.array([r["wall_time"] for r in order])
    cpu = np.array([r.get("cpu_time", np.nan) for r in order])
    paths: dict[str, int] = {}
    for r in ok:
        paths[r["path"]] = paths.get(r["path"], 0) + 1
    lines = [f"## {time.strftime('%Y-%m-%d %H:%M')} {st.name}: {model.n_nodes} nodes, {len(records)} of "
             f"{st.n_runs} runs ({_sample_label(st, a)}) "
             f"with --strategy {a.strategy}"
             f", {a.jobs} workers, 1 thread each",
             f"command: .venv/bin/python benchmarks/bench_study_family.py {' '.join(sys.argv[1:])}",
             f"load average before {load0[0]:.2f}/{load0[1]:.2f}/{load0[2]:.2f}, during mean "
             f"{np.mean(during) if during else float('nan'):.2f} (max {max(during) if during else float('nan'):.2f}), "
             f"after runs {load1[0]:.2f}, after verify {load2[0]:.2f}",
             f"ok {len(ok)} / failed {len(records) - len(ok)}; paths: "
             + ", ".join(f"{n} {p}" for p, n in sorted(paths.items())),
             f"this invocation: {now} runs in {t_runs:.0f} s of study wall = {t_runs / max(1, now):.1f} s per run "
             f"({a.jobs} workers); the figures below are over all {len(records)} runs on disk, in finishing order"]
    if len(wall):
        first, rest = wall[:50], wall[50:]
        lines.append(f"solver wall per run (one worker): mean {wall.mean():.1f} s, median {np.median(wall):.1f} s; "
                     f"first 50: {first.mean():.1f} s; after 50: "
                     + (f"{rest.mean():.1f} s (n = {len(rest)}), CPU {np.nanmean(cpu[50:]):.1f} s" if len(rest) else "n/a"))
        if len(rest):
            est = (first.sum() + (D2_RUNS - len(first)) * rest.mean()) / a.jobs
            lines.append(f"D2 extrapolation ({D2_RUNS} runs, {a.jobs} workers): {est / 3600:.2f} h "
                         f"(first 50 as measured + {D2_RUNS - len(first)} at the after-50 mean)")
        errs = [r["attempts"][0].get("solve", {}).get("prediction_error") for r in order[50:]]
        errs = [e for e in errs if e is not None]
        if errs:
            lines.append(f"prediction error max|u0-u|/max|u| after 50: median {np.median(errs):.2e}, "
                         f"max {np.max(errs):.2e}")
        by_path: dict[str, list] = {}
        for r in order[50:]:
            by_path.setdefault(r.get("path", "?"), []).append(r["wall_time"])
        if by_path:
            lines.append("after 50, by path: " + ", ".join(f"{p} {len(v)} runs, mean {np.mean(v):.1f} s"
                                                         for p, v in sorted(by_path.items())))
        cnt = np.array([r["counters"] for r in order[50:]] or [[0, 0, 0, 0]])
        lines.append("counters after 50 (steps/iterations/RHS/factorisations), mean: "
                     + "/".join(f"{x:.1f}" for x in cnt.mean(axis=0)))
        ph: dict[str, list] = {}
        for r in order[50:]:
            for k, v in ((r["attempts"][0].get("solve") or {}).get("timings") or {}).items():
                ph.setdefault(k, []).append(v)
        if ph:
            lines.append("phases after 50, mean s per run: " + ", ".join(
                f"{k} {np.mean(v):.2f}" for k, v in sorted(ph.items(), key=lambda kv: -np.mean(kv[1]))))
        firsts = [(r["attempts"][0].get("solve") or {}).get("timings", {}) for r in order[:2]]
        if firsts:
            lines.append("phases of the first run(s): " + "; ".join(
                ", ".join(f"{k} {v:.2f}" for k, v in sorted(t.items(), key=lambda kv: -kv[1])[:5]) for t in firsts))
    if ver:
        by_id = {r["run_id"]: r for r in records}
        pairs = [(by_id[v["run_id"]]["wall_time"], v["wall_time"]) for v in ver["runs"]
                 if v["run_id"] in by_id and v.get("max_rel_du") is not None]
        lines.append(f"verify: {ver['n_verified']} runs re-solved along FEBio's path, max |Δu|/max|u| = "
                     f"{ver['max_rel_du']:.2e} (tolerance 1e-5): {'passed' if ver['passed'] else 'FAILED'}")
        if pairs:
            acc, plain = np.array(pairs).T
            lines.append(f"same runs, per run: plain (FEBio's path) {plain.mean():.1f} s, accelerated "
                         f"{acc.mean():.1f} s: {plain.mean() / acc.mean():.1f}x")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    sys.exit(main())
