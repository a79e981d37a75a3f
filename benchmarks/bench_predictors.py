"""Predictors of a run's displacement from the runs solved before it (issue 11), measured offline.

    .venv/bin/python benchmarks/bench_predictors.py runs/bench-family-15k [--start 14]

For a solved study, in the family schedule (tonguepipe.family.schedule), each ok run k from
``--start`` on is predicted from the ok runs before it with every predictor of
tonguepipe.family.basis.PREDICTORS; prints the median and 90th percentile of max|u_pred - u|/max|u|
(and the same in the L2 norm) per predictor, for runs 14-49 and 50+, and the seconds per prediction.
"""

from __future__ import annotations

import sys
import time

import numpy as np


def main() -> int:
    from tonguepipe.family.basis import PREDICTORS, SolvedRuns
    from tonguepipe.family.schedule import schedule
    from tonguepipe.studies import load_study
    from tonguepipe.studies.archive import load_final

    folder = sys.argv[1]
    start = int(sys.argv[sys.argv.index("--start") + 1]) if "--start" in sys.argv else 14
    st = load_study(folder)
    order = [st.run_ids[i] for i in schedule(st.run_ids, st.activations)]
    ok = [r for r in order if (st.run(r).read_done() or {}).get("status") == "ok" and st.run(r).final.is_file()]
    fields = {r: load_final(st.run(r).final)["displacements"].astype(float) for r in ok}
    errs = {m: [] for m in PREDICTORS}
    secs = {m: 0.0 for m in PREDICTORS}
    for k in range(start, len(ok)):
        runs = SolvedRuns(st.folder)
        for r in ok[:k]:
            runs.add(r, fields[r])
        u = fields[ok[k]]
        scale = np.abs(u).max()
        for m in PREDICTORS:
            t = time.perf_counter()
            p, _ = runs.predict(runs.coords(ok[k]), m)
            secs[m] += time.perf_counter() - t
            if p is None:
                errs[m].append((k, np.nan, np.nan))
                continue
            errs[m].append((k, np.abs(p - u).max() / scale, np.linalg.norm(p - u) / np.linalg.norm(u)))
    print(f"{st.name}: {len(ok)} ok runs in schedule order, predicted from the runs before each")
    print(f"{'predictor':14s} {'runs':>6s} {'max-norm median':>16s} {'p90':>9s} {'L2 median':>10s} {'s/pred':>7s}")
    for m in PREDICTORS:
        e = np.array(errs[m], dtype=float)
        for lo, hi in ((start, 50), (50, 10**9)):
            sel = e[(e[:, 0] >= lo) & (e[:, 0] < hi)]
            sel = sel[np.isfinite(sel[:, 1])]
            if len(sel):
                print(f"{m:14s} {f'{lo}-{min(hi, len(ok)) - 1}':>6s} {np.median(sel[:, 1]):16.2e} "
                      f"{np.percentile(sel[:, 1], 90):9.2e} {np.median(sel[:, 2]):10.2e} "
                      f"{secs[m] / max(1, len(e)):7.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
