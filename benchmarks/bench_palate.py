"""The palate on a phantom model (issue 31, items 3-4): a palate study's contact summary, and one palate
deck solved by FEBio 4.11 and by tonguepipe-solve side by side, both on the same unmodified deck.

    tonguepipe anatomy phantom --out runs/phantom
    tonguepipe mesh build --anatomy runs/phantom --nodes 3000 --out runs/mesh_3k
    tonguepipe assign --mesh runs/mesh_3k --anatomy runs/phantom --palate --out runs/model_3k_palate
    tonguepipe study create runs/d1p --design d1 --model runs/model_3k_palate --strategy exact
    tonguepipe study run runs/d1p --backend febio --jobs 2
    .venv/bin/python benchmarks/bench_palate.py --study runs/d1p --set TV=0.35 > benchmarks/results/palate_3k.txt

At 46k (`benchmarks/results/palate_46k.txt`): the same with `--nodes 46000`, a study of the seven muscles
alone (`study create runs/singles46p --design csv --csv singles.csv`, solved by tonguepipe-solve) and
`--febio-threads 1`. Both solvers get the same thread count (OMP_NUM_THREADS), so the times compare.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from tonguepipe.analysis.contact import contact
from tonguepipe.deck.run import DeckOptions, write_run_deck
from tonguepipe.layout.model import ModelDir
from tonguepipe.layout.study import StudyDir
from tonguepipe.solver.logfile import parse_log
from tonguepipe.store import open_results


def contact_rows(study: Path) -> list[dict]:
    from tonguepipe.analysis.contact import contact_table

    with open_results(study) as r:
        return contact_table(r, ModelDir.read(StudyDir(study).model.folder).palate_mesh())["rows"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--study", required=True)
    ap.add_argument("--set", default="TV=0.35", help="the deck's levels, NAME=MPa[,NAME=MPa]")
    ap.add_argument("--febio", default=os.environ.get("TONGUEPIPE_FEBIO", "febio4"))
    ap.add_argument("--threads", type=int, default=1, help="OMP_NUM_THREADS for both solvers")
    args = ap.parse_args()
    study = Path(args.study)
    print(f"# bench_palate.py --study {args.study} --set {args.set}; load {os.getloadavg()[0]:.1f} at start")
    model = ModelDir.read(StudyDir(study).model.folder)
    print(f"model: {model.n_nodes} nodes, {model.n_el} elements; palate {json.dumps(model.palate)}")
    with open_results(study) as r:
        done = [p.stat().st_mtime for p in (study / "runs").glob("*/done.json")]
        made = (study / "study.json").stat().st_mtime
        print(f"study {r.study}: {int(r.ok.sum())} of {r.n_runs} runs ok; solver time median {np.nanmedian(r.wall_time):.1f} s, "
              f"sum {np.nansum(r.wall_time):.0f} s; first to last done.json {max(done) - made:.0f} s after study.json")
    s = contact(study)
    rows = json.loads(json.dumps(contact_rows(study)))
    for r in rows:
        if len(r["active"].split()) == 1:
            print(f"  {r['active']} alone: area {r['area_mm2']:.1f} mm², peak {r['peak_kpa']:.1f} kPa")
    print(f"contact: {s['touching']} of {s['ok_runs']} ok runs touch the palate; largest area {s['max_area_mm2']:.1f} mm², "
          f"largest peak {s['max_peak_kpa']:.1f} kPa; runs touching each zone {s['zones']}")
    levels = {k: float(v) for k, v in (kv.split("=") for kv in args.set.split(","))}
    with tempfile.TemporaryDirectory() as tmp:
        deck = write_run_deck(StudyDir(study).model.folder, levels, Path(tmp) / "run", DeckOptions(standalone=True))
        env = {**os.environ, "OMP_NUM_THREADS": str(args.threads)}
        t = time.perf_counter()
        subprocess.run([args.febio, "-i", deck.name, "-o", "febio.log", "-silent"], cwd=deck.parent, check=True,
                       capture_output=True, env=env)
        t_febio = time.perf_counter() - t
        t = time.perf_counter()
        subprocess.run([sys.executable, "-m", "tonguepipe.solver", "-i", deck.name, "-o", "bundled.log", "-silent", "-noplot"],
                       cwd=deck.parent, check=True, capture_output=True, env=env)
        t_ours = time.perf_counter() - t
        a, b = parse_log(deck.parent / "febio.log"), parse_log(deck.parent / "bundled.log")
        ua, ub = a.final().values, b.final().values
        c = a.final("contact pressure;contact gap")
        cb = b.final("contact pressure;contact gap")
        area_b = b.final("contact area").values[0, 0]
        area = a.final("contact area").values[0, 0]
        print(f"deck {args.set}: FEBio 4.11 {t_febio:.1f} s, counters {a.counters}; contact {int((c.values[:, 0] > 0).sum())} "
              f"facets, area {area:.1f} mm², peak {1000 * c.values[:, 0].max():.1f} kPa")
        top = float(np.linalg.norm(ua, axis=1).max())
        print(f"  tonguepipe-solve {t_ours:.1f} s, counters {b.counters}; max|u| {top:.4f} mm, max|u_ours - u_febio| "
              f"{np.abs(ua - ub).max():.3g} mm = {np.abs(ua - ub).max() / top:.3g} of max|u|")
        dp = np.abs(c.values[:, 0] - cb.values[:, 0]).max()
        print(f"  contact pressure max|p_ours - p_febio| {1000 * dp:.3g} kPa = {dp / max(c.values[:, 0].max(), 1e-300):.3g} "
              f"of the peak; area {area_b:.4f} against {area:.4f} mm²")
    print(f"# load {os.getloadavg()[0]:.1f} at the end")


if __name__ == "__main__":
    main()
