"""FEBio's TestSuite with tonguepipe-solve: run every deck of a folder as FEBio's test runner does and
compare status and the four counters with FEBio's gold standards.

FEBio's runner (TestSuite ``code/runTests.py``) calls ``febio4 -i X.feb -o X.log -p X.xplt -task=test -silent``
with ``OMP_NUM_THREADS=1`` and passes a deck when its termination (Normal/Error) and its numbers of time steps,
equilibrium iterations, right-hand-side evaluations and stiffness reformations equal the gold standard. This
script does the same with ``python -m tonguepipe.solver`` (one fresh process per deck, as the runner does);
it writes no plot file (ours is a VTU, not an .xplt, so the gold plot-file size is not comparable).

    .venv/bin/python benchmarks/testsuite.py [FOLDER] [--only ma01,te02] [--timeout 900]
        [--out benchmarks/results/testsuite.txt] [--work runs/testsuite]

FOLDER holds ``decks/*.feb`` (or ``*.feb``) and ``gold.json`` ({deck: {status, time_steps,
equilibrium_iterations, rhs_evaluations, stiffness_reformations}}); default: the ``testsuite-verify`` folder of
the developers' shared reference (``TESTSUITE_VERIFY`` of tests/_paths.py). The layout of its ``testsuite`` folder (one folder
``<deck>/deck.feb`` per deck, the gold standards under ``gold`` in ``summary.json``) is read as well. Prints one row per deck, the pass count, and the reasons of the
decks that do not pass (an input error names the unsupported tag). Exit status 0 whatever the count.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import re
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))     # the shared reference folder is found by tests/_paths.py
sys.path.insert(0, str(Path(__file__).resolve().parent))   # benchmarks/_results.py, also when loaded by a test
from _paths import TESTSUITE_VERIFY as DEFAULT  # noqa: E402
from _results import command_line  # noqa: E402

COUNTERS = ("time_steps", "equilibrium_iterations", "rhs_evaluations", "stiffness_reformations")


def _read_counters(log: Path) -> tuple[str, tuple[int, ...]]:
    """(status, counters) from a FEBio-format log: 'Normal', 'Error' or '' (no termination line)."""
    text = log.read_text(errors="replace")
    keys = {"Number of time steps completed": 0, "Total number of equilibrium iterations": 1,
            "Total number of right hand evaluations": 2, "Total number of stiffness reformations": 3}
    vals = [0, 0, 0, 0]
    for line in text.splitlines():
        s = line.strip()
        for label, i in keys.items():
            if s.startswith(label):
                m = re.search(r":\s*(-?\d+)\s*$", line)
                if m:
                    vals[i] = int(m.group(1))
    status = ("Normal" if "N O R M A L   T E R M I N A T I O N" in text
              else "Error" if "E R R O R   T E R M I N A T I O N" in text else "")
    return status, tuple(vals)


def _reason(stderr: str) -> str:
    """The one-line input error without the deck path ('<tag>: what' with the line number)."""
    lines = [ln for ln in stderr.strip().splitlines() if ln.strip()]
    if not lines:
        return ""
    msg = lines[-1]
    for ln in lines:
        if ln.startswith("error:"):
            msg = ln
            break
    msg = msg.removeprefix("error: ")
    m = re.match(r"^(?:\S*?/)?([^/:\s]+\.feb):(\d+): (.*)$", msg)
    if m:
        return f"line {m.group(2)}: {m.group(3)}"
    m = re.match(r"^(?:\S*?/)?([^/:\s]+\.feb): (.*)$", msg)
    return m.group(2) if m else msg


def run_deck(deck: Path, work: Path, timeout: float, name: str | None = None) -> dict:
    """One deck through ``python -m tonguepipe.solver`` as FEBio's runner calls febio4."""
    log = work / f"{name or deck.stem}.log"
    log.unlink(missing_ok=True)
    env = dict(os.environ, OMP_NUM_THREADS="1")
    cmd = [sys.executable, "-m", "tonguepipe.solver", "-i", str(deck), "-o", str(log), "-task=test",
           "-noplot", "-silent"]
    t0 = time.perf_counter()
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, cwd=work, env=env, timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"status": "timeout", "counts": None, "wall": time.perf_counter() - t0,
                "reason": f"no result in {timeout:g} s"}
    wall = time.perf_counter() - t0
    if log.exists():
        status, counts = _read_counters(log)
        if status:
            internal = re.search(r"^Internal error: (.*)$", log.read_text(errors="replace"), re.M)
            reason = ("" if status == "Normal" else internal.group(1) if internal
                      else _reason(proc.stderr) or "error termination")
            return {"status": status, "counts": counts, "wall": wall, "reason": reason}
    if proc.returncode != 0 and "Traceback" in proc.stderr:
        last = proc.stderr.strip().splitlines()[-1]
        return {"status": "crash", "counts": None, "wall": wall, "reason": last}
    return {"status": "input error", "counts": None, "wall": wall, "reason": _reason(proc.stderr)}


def compare(result: dict, gold: dict) -> bool:
    """FEBio's criterion: the same termination and the same four counters."""
    want = tuple(int(gold[k]) for k in COUNTERS)
    return result["status"] == gold["status"] and result["counts"] == want


def _decks(folder: Path) -> dict[str, Path]:
    """{deck name: .feb path}: ``decks/*.feb``, ``*.feb`` or ``<name>/deck.feb``."""
    sub = folder / "decks"
    found = {p.stem: p for p in (sub if sub.is_dir() else folder).glob("*.feb")}
    found.update({p.parent.name: p for p in folder.glob("*/deck.feb")})
    return dict(sorted(found.items()))


def _gold(folder: Path, path: str | None) -> dict:
    """{deck: gold standard} from gold.json, or from the ``gold`` entries of a summary.json."""
    if path is None and not (folder / "gold.json").is_file() and (folder / "summary.json").is_file():
        summary = json.loads((folder / "summary.json").read_text())
        return {name: entry["gold"] for name, entry in summary.items() if "gold" in entry}
    return json.loads(Path(path or folder / "gold.json").read_text())


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("folder", nargs="?", default=str(DEFAULT))
    ap.add_argument("--gold", default=None, help="gold standards (default FOLDER/gold.json)")
    ap.add_argument("--only", default="", help="comma-separated deck names")
    ap.add_argument("--timeout", type=float, default=900.0, help="seconds per deck")
    ap.add_argument("--out", default=None, help="results file (default benchmarks/results/testsuite.txt, or "
                    "testsuite_only.txt with --only, so that a partial run never replaces the whole one)")
    ap.add_argument("--work", default=str(ROOT / "runs" / "testsuite"), help="folder for the logs")
    ap.add_argument("-task", dest="task", default="test", help="accepted for FEBio's runner syntax")
    args = ap.parse_args(argv)
    if args.out is None:
        name = "testsuite_only.txt" if args.only else "testsuite.txt"
        args.out = str(ROOT / "benchmarks" / "results" / name)
    folder = Path(args.folder).resolve()
    if not folder.is_dir():
        print(f"error: no TestSuite folder at {folder}", file=sys.stderr)
        return 1
    gold = _gold(folder, args.gold)
    decks = [(name, d) for name, d in _decks(folder).items() if name in gold]
    if args.only:
        want = set(args.only.split(","))
        decks = [(name, d) for name, d in decks if name in want]
    work = Path(args.work).resolve()
    work.mkdir(parents=True, exist_ok=True)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    head = [f"# benchmarks/testsuite.py  {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}  "
            f"{platform.machine()} python {platform.python_version()}  load {load:.1f} at start",
            command_line("testsuite.py", argv),
            f"# decks: {os.path.relpath(folder, ROOT)}  ({len(decks)} with a gold standard)",
            "# pass = status and steps/iterations/RHS evaluations/reformations equal FEBio 4.11's Linux gold",
            f"{'deck':6s} {'pass':4s} {'status':11s} {'ours':>16s} {'gold':>16s} {'wall s':>7s}  reason"]
    print("\n".join(head), flush=True)
    rows, passed, reasons = [], 0, Counter()
    for name, deck in decks:
        g = gold[name]
        r = run_deck(deck, work, args.timeout, name)
        ok = compare(r, g)
        passed += ok
        ours = "/".join(map(str, r["counts"])) if r["counts"] else "-"
        ref = "/".join(str(g[k]) for k in COUNTERS)
        reason = r["reason"]
        if not ok and r["status"] in ("Normal", "Error") and not reason:
            reason = "counters differ" if r["status"] == g["status"] else f"gold status {g['status']}"
        if not ok:
            reasons[_family(reason)] += 1
        row = f"{name:6s} {'yes' if ok else 'no':4s} {r['status']:11s} {ours:>16s} {ref:>16s} " \
              f"{r['wall']:7.1f}  {reason}"
        print(row, flush=True)
        rows.append(row)
    tail = [f"# passed {passed} of {len(decks)}"]
    if reasons:
        tail.append("# decks not passing, by reason:")
        tail += [f"#   {n:3d}  {why}" for why, n in reasons.most_common()]
    print("\n".join(tail))
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text("\n".join(head + rows + tail) + "\n")
    return 0


def _family(reason: str) -> str:
    """A reason without line numbers and deck-specific names, to group the failures."""
    s = re.sub(r"^line \d+: ", "", reason)
    s = re.sub(r"'[^']*'", "'…'", s) if "unknown material type" not in s and "unsupported" not in s else s
    return s[:110]


if __name__ == "__main__":
    sys.exit(main())
