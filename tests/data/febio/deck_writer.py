"""What the block-deck generators of tests/data/febio/ (features/make_decks.py, laws/make_decks.py) share: the
block's mesh (:func:`block`) and the command line (:func:`main`): write each case's ``deck.feb`` into its folder and, with ``--febio``, run FEBio 4.11 on it
as the TestSuite runner runs it (``OMP_NUM_THREADS=1 febio4 -i deck.feb -o febio.log -silent``, in the case
folder), remove its plot file and keep the log gzip-compressed (-9, no name or time stamp in the header) as
``febio.log.gz``. FEBio is MIT-licensed; the logs are its output for our decks.
"""

from __future__ import annotations

import argparse
import gzip
import os
import subprocess
from pathlib import Path


def block(n: int):
    """The unit cube as n³ hex8: (node id by grid index (i, j, k), the node lines, the element lines), nodes
    numbered x fastest, elements in the same order, as the decks write them."""
    h = 1.0 / n
    nid = {}
    nodes = []
    for k in range(n + 1):
        for j in range(n + 1):
            for i in range(n + 1):
                nid[i, j, k] = len(nid) + 1
                nodes.append(f'\t\t\t<node id="{nid[i, j, k]}">{i * h:g},{j * h:g},{k * h:g}</node>')
    elems = []
    for k in range(n):
        for j in range(n):
            for i in range(n):
                c = [nid[i, j, k], nid[i + 1, j, k], nid[i + 1, j + 1, k], nid[i, j + 1, k],
                     nid[i, j, k + 1], nid[i + 1, j, k + 1], nid[i + 1, j + 1, k + 1], nid[i, j + 1, k + 1]]
                elems.append(f'\t\t\t<elem id="{len(elems) + 1}">{",".join(map(str, c))}</elem>')
    return nid, nodes, elems


def main(decks: dict, here: Path) -> None:
    """Write (and with --febio run) ``decks`` (case -> deck text) into ``here``/case."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--febio", help="FEBio 4.11's febio4: run it on each deck")
    ap.add_argument("--only", help="comma-separated cases")
    a = ap.parse_args()
    for case, text in decks.items():
        if a.only and case not in a.only.split(","):
            continue
        d = here / case
        d.mkdir(exist_ok=True)
        (d / "deck.feb").write_text(text)
        if a.febio:
            r = subprocess.run([a.febio, "-i", "deck.feb", "-o", "febio.log", "-silent"], cwd=d,
                               env=dict(os.environ, OMP_NUM_THREADS="1"), capture_output=True, text=True)
            (d / "deck.xplt").unlink(missing_ok=True)
            log = d / "febio.log"
            if log.is_file():
                (d / "febio.log.gz").write_bytes(gzip.compress(log.read_bytes(), 9, mtime=0))
                log.unlink()
            print(case, "exit", r.returncode, r.stdout[-300:] if r.returncode else "")
