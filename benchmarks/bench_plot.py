"""Plot-file benchmark: what writing FEBio's .xplt (and a VTU) adds to a solve, per state.

On the DEV tongue deck c02_sl (1,886 nodes, 8,441 tets, from tests/data): the mesh section once,
then the state write (uncompressed and zlib, as run decks ask for) and the element output each state needs
(stress and J at the state, the part -p adds to the solve), medians of 11 states, and the VTU of one state.

Usage: python benchmarks/bench_plot.py -> benchmarks/results/plot.txt
"""

from __future__ import annotations

import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))

from _paths import dev_deck  # noqa: E402

from tonguepipe.solver.api import build_domains  # noqa: E402
from tonguepipe.solver.feb import read_feb  # noqa: E402
from tonguepipe.solver.mechanics import Mechanics  # noqa: E402
from tonguepipe.solver.plot import write_final_vtu  # noqa: E402
from tonguepipe.solver.xplt import XpltWriter  # noqa: E402


def _median_ms(fn, n: int = 11) -> float:
    ts = []
    for k in range(n):
        t = time.perf_counter()
        fn(k)
        ts.append(time.perf_counter() - t)
    return 1e3 * float(np.median(ts))


def main() -> None:
    deck = dev_deck("c02_sl")
    m = read_feb(deck)
    mech = Mechanics(m.X, build_domains(m), np.zeros((m.n_nodes, 3), bool))
    ascl = [0.5] * len(m.domains)
    # a smooth displacement field like a solved one (random values would not compress like real data)
    u = 0.05 * np.column_stack([np.sin(m.X[:, 1] / 20), np.cos(m.X[:, 2] / 15), np.sin(m.X[:, 0] / 25)])
    out = mech.element_output(u, ascl)
    load0 = os.getloadavg()
    lines = [f"# c02_sl: {m.n_nodes} nodes, {m.n_elements} tets; medians of 11 states"]
    with tempfile.TemporaryDirectory() as tmp:
        for compression in (0, 1):
            m.plot.compression = compression
            t = time.perf_counter()
            w = XpltWriter(Path(tmp) / f"c{compression}.xplt", m)
            t_mesh = 1e3 * (time.perf_counter() - t)
            t_state = _median_ms(lambda k, w=w: w.write_state(0.01 * k, u, out))
            size = w.close().stat().st_size
            lines.append(f"xplt compression {compression}: mesh section {t_mesh:.1f} ms, state write {t_state:.1f} ms, "
                         f"file of 11 states {size / 1e6:.2f} MB")
        t_out = _median_ms(lambda k: mech.element_output(u, ascl))
        lines.append(f"element output (stress, J) per state: {t_out:.1f} ms")
        t_vtu = _median_ms(lambda k: write_final_vtu(Path(tmp) / "f.vtu", m, u, out, 0.1), n=5)
        lines.append(f"VTU of one state (meshio, binary, zlib): {t_vtu:.1f} ms, "
                     f"{(Path(tmp) / 'f.vtu').stat().st_size / 1e6:.2f} MB")
    load1 = os.getloadavg()
    lines.append(f"load average (1 min) before / after: {load0[0]:.1f} / {load1[0]:.1f} (2-core machine)")
    text = "\n".join(lines) + "\n"
    print(text, end="")
    out_path = ROOT / "benchmarks" / "results" / "plot.txt"
    out_path.write_text(text)


if __name__ == "__main__":
    main()
