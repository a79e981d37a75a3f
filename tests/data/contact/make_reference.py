"""Rebuild FEBio 4.11's answers for the project's own rigid-body and contact decks (tests/contact_decks.py,
tests/contact_decks_facet.py).

    .venv/bin/python tests/data/contact/make_reference.py [--febio PATH]

For each case: write the deck to a temporary folder, run ``febio4 -i deck.feb -o deck.log -p deck.xplt
-silent`` (OMP_NUM_THREADS=1, as FEBio's test runner), and keep in ``<case>.json`` what the tests compare:
FEBio's status and four counters, the final node displacements (the log's last ``ux;uy;uz`` record, by node
id), the last rigid_body_data, face_data and surface_data records where the deck has them, and the final contact pressure and gap of the
primary surface's facets (the plot file's float32 values). The decks are ours and a log is FEBio's output for
our input (FEBio is MIT-licensed), so the project may carry these files.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1]))          # tests/: contact_decks

import contact_decks  # noqa: E402
import contact_decks_facet  # noqa: E402
from _paths import find_febio  # noqa: E402

CASES = {**contact_decks.CASES, **contact_decks_facet.CASES}


def records(log: str) -> list[tuple[str, list[list[float]]]]:
    """(data, rows) of every Data Record of a log, in order."""
    out = []
    for part in log.split("Data Record #")[1:]:
        data = re.search(r"Data = (.*)", part).group(1).strip()
        rows = []
        for line in part.split("Data =", 1)[1].splitlines()[1:]:
            if not re.match(r"^-?\d+[, ]", line.strip()):
                if rows:
                    break
                continue
            rows.append([float(v) for v in re.split(r"[, ]+", line.strip())])
        out.append((data, rows))
    return out


def counters(log: str) -> dict:
    def grab(label):
        return int(re.search(label + r"[ .]*: (\d+)", log).group(1))
    return {"status": "Normal" if "N O R M A L   T E R M I N A T I O N" in log else "Error",
            "time_steps": grab("Number of time steps completed"),
            "equilibrium_iterations": grab("Total number of equilibrium iterations"),
            "rhs_evaluations": grab("Total number of right hand evaluations"),
            "stiffness_reformations": grab("Total number of stiffness reformations")}


def run_case(name: str, febio: str) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        deck = Path(tmp) / f"{name}.feb"
        deck.write_text(CASES[name]())
        env = dict(os.environ, OMP_NUM_THREADS="1")
        subprocess.run([febio, "-i", deck.name, "-o", f"{name}.log", "-p", f"{name}.xplt", "-silent"],
                       cwd=tmp, env=env, check=False, capture_output=True)
        log = (Path(tmp) / f"{name}.log").read_text(errors="replace")
        out = {"febio": "4.11", "counters": counters(log)}
        recs = records(log)
        nodes = [r for d, r in recs if d == "ux;uy;uz"]
        if nodes:
            out["displacement"] = {str(int(r[0])): r[1:] for r in nodes[-1]}
        faces = [r for d, r in recs if d == "contact pressure;contact gap"]
        if faces:
            out["face_data"] = {str(int(r[0])): r[1:] for r in faces[-1]}
        area = [r for d, r in recs if d == "contact area"]
        if area:
            out["contact area"] = area[-1][0][1]
        rigid = [r for d, r in recs if d.startswith("Fx")]
        if rigid:
            out["rigid_body_data"] = {str(int(r[0])): r[1:] for r in rigid[-1]}
        xplt = Path(tmp) / f"{name}.xplt"
        if xplt.exists():
            from tonguepipe.solver.xplt import read_xplt

            p = read_xplt(xplt)
            for var in ("contact pressure", "contact gap", "contact traction"):
                if any(n == var for _r, n, _t, _f in p.variables):     # the primary surface's block
                    out[var] = [float(v) for v in p.state_data(len(p.states) - 1, var)[0].ravel()]
        return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--febio", default=find_febio(), help="FEBio 4.11's febio4 (default: tests/_paths.py)")
    ap.add_argument("cases", nargs="*")
    a = ap.parse_args()
    for name in a.cases or CASES:
        res = run_case(name, a.febio)
        (HERE / f"{name}.json").write_text(json.dumps(res, indent=1, sort_keys=True) + "\n")
        print(name, res["counters"])


if __name__ == "__main__":
    main()
