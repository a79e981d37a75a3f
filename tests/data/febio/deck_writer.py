"""The command line shared by the block-deck generators of tests/data/febio/ (features/make_decks.py,
laws/make_decks.py): write each case's ``deck.feb`` into its folder and, with ``--febio``, run FEBio 4.11 on it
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
