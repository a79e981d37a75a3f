"""Final displacements and contact pressures of tonguepipe-solve against FEBio 4.11 on FEBio's contact decks.

For each deck: ``febio4 -i X.feb -o X.log -p X.xplt -silent`` (OMP_NUM_THREADS=1) and ``python -m
tonguepipe.solver`` with the same arguments, in fresh folders; from both plot files the last state's nodal
displacement and, per contact surface, the facet ``contact pressure`` (float32, as both write them).

    .venv/bin/python benchmarks/compare_contact.py [FOLDER] --only co32,co34 [--out FILE] [--timeout S]
        [--plot-pressure]

FOLDER: the contact decks (default: ``testsuite-contact`` of the shared reference, tests/_paths.py). Prints
and writes one row per deck: max|u_ours − u_FEBio| / max|u_FEBio| and, per surface with contact pressure,
max|p_ours − p_FEBio| / max|p_FEBio| (float32 storage: ~6e-8 relative is round-off).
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
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(Path(__file__).resolve().parent))   # benchmarks/_results.py, also when loaded by a test
from _paths import REFERENCE, find_febio  # noqa: E402
from _results import command_line  # noqa: E402

from tonguepipe.solver.xplt import read_xplt  # noqa: E402


def _run(cmd, cwd, timeout):
    env = dict(os.environ, OMP_NUM_THREADS="1")
    t0 = time.perf_counter()
    try:
        subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, timeout=timeout, check=False)
    except subprocess.TimeoutExpired:
        return None
    return time.perf_counter() - t0


def _fields(path: Path):
    p = read_xplt(path)
    last = len(p.states) - 1
    u = p.state_data(last, "displacement")[0]
    pressure = []
    if any(n == "contact pressure" for _r, n, _t, _f in p.variables):
        pressure = p.state_data(last, "contact pressure")
    return p.times()[last], u, pressure


def with_pressure_plot(text: str) -> str:
    """The deck with ``contact pressure`` added to its plot file (when it does not plot it): the same
    solve, one more plot variable (--plot-pressure)."""
    if 'type="contact pressure"' in text or "</plotfile>" not in text:
        return text
    return text.replace("</plotfile>", '\t<var type="contact pressure"/>\n\t\t</plotfile>', 1)


def compare(deck: Path, work: Path, febio: str, timeout: float, plot_pressure: bool = False) -> str:
    rows = {}
    text = deck.read_text(errors="replace")
    for who, cmd in (("febio", [febio]), ("ours", [sys.executable, "-m", "tonguepipe.solver"])):
        d = work / who
        d.mkdir(parents=True, exist_ok=True)
        if plot_pressure:
            (d / deck.name).write_text(with_pressure_plot(text))
        else:
            (d / deck.name).write_bytes(deck.read_bytes())
        wall = _run(cmd + ["-i", deck.name, "-o", deck.stem + ".log", "-p", deck.stem + ".xplt", "-silent"],
                    d, timeout)
        if wall is None or not (d / (deck.stem + ".xplt")).exists():
            return f"{deck.stem:6} {who} did not finish in {timeout:g} s"
        rows[who] = (wall, *_fields(d / (deck.stem + ".xplt")))
    (wf, tf, uf, pf), (wo, to, uo, po) = rows["febio"], rows["ours"]
    if tf != to or uf.shape != uo.shape:
        return f"{deck.stem:6} last states differ: t = {tf:g} (FEBio) vs {to:g} (ours)"
    du = float(np.abs(uo - uf).max() / max(np.abs(uf).max(), 1e-300))
    parts = [f"{deck.stem:6} t={tf:<6g} max|u|={np.abs(uf).max():.4g}  du/max|u|={du:.2e}"]
    for k, (a, b) in enumerate(zip(pf, po, strict=False), start=1):
        m = float(np.abs(a).max())
        rel = float(np.abs(b - a).max() / m) if m > 0 else float(np.abs(b - a).max())
        parts.append(f"surface {k}: max p={m:.4g} dp/max p={rel:.2e}")
    parts.append(f"wall FEBio {wf:.0f} s, ours {wo:.0f} s")
    return "  ".join(parts)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("folder", nargs="?", default=str(REFERENCE / "testsuite-contact"))
    ap.add_argument("--only", required=True, help="comma-separated deck names")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "testsuite_contact_fields.txt"))
    ap.add_argument("--work", default=str(ROOT / "runs" / "compare_contact"))
    ap.add_argument("--timeout", type=float, default=900.0)
    ap.add_argument("--plot-pressure", action="store_true",
                    help="add 'contact pressure' to the plot file of decks that do not plot it (both runs)")
    a = ap.parse_args()
    febio = find_febio()
    if febio is None:
        sys.exit("FEBio 4.11 (febio4) not found (tests/_paths.py: find_febio)")
    folder = Path(a.folder)
    decks = folder / "decks" if (folder / "decks").is_dir() else folder
    load = os.getloadavg()[0]
    head = [f"# benchmarks/compare_contact.py  {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}  "
            f"{platform.machine()}  load {load:.1f} at start",
            command_line("compare_contact.py", [a.folder, "--only", a.only]
                         + (["--plot-pressure"] if a.plot_pressure else [])),
            "# last plotted state of each run; float32 plot values (~6e-8 relative is round-off)"]
    print("\n".join(head), flush=True)
    lines = []
    for name in a.only.split(","):
        line = compare(decks / f"{name}.feb", Path(a.work) / name, febio, a.timeout, a.plot_pressure)
        print(line, flush=True)
        lines.append(line)
    Path(a.out).write_text("\n".join(head + lines) + "\n")


if __name__ == "__main__":
    main()
