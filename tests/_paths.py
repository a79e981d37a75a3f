"""Where the tests find FEBio's reference results.

- The tongue reference cases (our own decks with FEBio 4.11's logs of them) are carried in ``tests/data/febio/dev``
  (see tests/data/README.md), so every tongue parity test runs on a clone of the project alone.
- FEBio's TestSuite decks are not carried (their repository states no licence), nor is FEBio itself: they stay
  in the developers' shared folder, looked for beside the checkout (a folder ``shared`` next to it) or where
  ``TONGUEPIPE_SHARED`` points, and the tests on them skip, saying so, where that folder is absent. This module
  is the one place that knows that folder; the benchmarks and ``tests/data/strip_reference.py`` import it too.
"""

from __future__ import annotations

import atexit
import gzip
import os
import shutil
import tempfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
DEV = REPO / "tests" / "data" / "febio" / "dev"
DEV_CASES = sorted(p.name for p in DEV.iterdir() if p.is_dir())
#: Decks of muscle material, viscoelasticity and relaxation made by the project (tests/data/febio/muscle-visco:
#: make_decks.py's blocks and a tongue deck of the pipeline) with FEBio 4.11's logs.
MUSCLE_VISCO = REPO / "tests" / "data" / "febio" / "muscle-visco"
MUSCLE_VISCO_CASES = sorted(p.name for p in MUSCLE_VISCO.iterdir() if p.is_dir())

SHARED = Path(os.environ.get("TONGUEPIPE_SHARED") or REPO.parent / "shared")
#: FEBio's reference results in the shared folder: dev/ (our decks run by FEBio 4.11), testsuite/ (5 TestSuite
#: decks with FEBio's logs), testsuite-verify/ (FEBio's 108 in-scope verification decks).
REFERENCE = SHARED / "reference" / "febio"
TESTSUITE = REFERENCE / "testsuite"
TESTSUITE_VERIFY = REFERENCE / "testsuite-verify"
TESTSUITE_CONTACT = REFERENCE / "testsuite-contact"    # 28 of FEBio's contact verification decks
#: The FEBio 4.11 build of the shared folder (one of the places :func:`find_febio` looks).
SHARED_FEBIO = SHARED / "febio" / "bin" / "febio4"


def find_febio() -> str | None:
    """FEBio's binary: $TONGUEPIPE_FEBIO, else ``febio4`` on PATH, else the shared folder's build; None if none runs."""
    for c in (os.environ.get("TONGUEPIPE_FEBIO"), shutil.which("febio4"), str(SHARED_FEBIO)):
        if c and Path(c).is_file() and os.access(c, os.X_OK):
            return c
    return None

needs_testsuite = pytest.mark.skipif(
    not TESTSUITE.is_dir(),
    reason=f"FEBio TestSuite decks not found at {TESTSUITE} (not carried: their repository states no "
           "licence; put the shared folder beside the checkout or set TONGUEPIPE_SHARED)")

def needs_verify_deck(name: str):
    """Skip unless FEBio's TestSuite verification deck ``name`` is in the shared folder (not carried)."""
    return pytest.mark.skipif(not (TESTSUITE_VERIFY / "decks" / f"{name}.feb").is_file(),
                              reason=f"FEBio's TestSuite deck {name} not found under {TESTSUITE_VERIFY} (not carried)")


def solve_verify_deck(name: str, folder: Path):
    """FEBio's TestSuite verification deck ``name`` solved in folder: (the result, its counters, the gold
    counters), counters as (time steps, iterations, RHS evaluations, reformations)."""
    import json

    import tonguepipe.solver.api as api

    gold = json.loads((TESTSUITE_VERIFY / "gold.json").read_text())[name]
    shutil.copy(TESTSUITE_VERIFY / "decks" / f"{name}.feb", folder / f"{name}.feb")
    res = api.solve(folder / f"{name}.feb", log=folder / f"{name}.log")
    keys = ("time_steps", "equilibrium_iterations", "rhs_evaluations", "stiffness_reformations")
    return res, (res.time_steps, res.iterations, res.rhs_evaluations, res.reformations), tuple(gold[k] for k in keys)


_unpacked: dict[str, Path] = {}


# The 46k-node deck (7.6 MB) is not carried: only a slow test reads it, from the shared folder.
NOT_CARRIED_DECKS = {"c02_sl_large"}
SHARED_DEV = REFERENCE / "dev"


def dev_deck(case: str) -> Path:
    """The reference deck of a DEV case as a plain ``deck.feb`` (unpacked once per test process); the decks
    of NOT_CARRIED_DECKS come from the shared folder and the test skips where it is absent."""
    if case not in _unpacked:
        src = (SHARED_DEV if case in NOT_CARRIED_DECKS else DEV) / case / "deck.feb.gz"
        if not src.is_file():
            pytest.skip(f"{src} not found (the {case} deck is not carried; put the shared folder beside the "
                        "checkout or set TONGUEPIPE_SHARED)")
        folder = Path(tempfile.mkdtemp(prefix=f"tonguepipe-{case}-"))
        atexit.register(shutil.rmtree, folder, True)
        deck = folder / "deck.feb"
        with gzip.open(src, "rb") as gz, open(deck, "wb") as dst:
            shutil.copyfileobj(gz, dst)
        _unpacked[case] = deck
    return _unpacked[case]


def logged_febio_run(summary: dict) -> dict:
    """The FEBio run of a reference folder's summary.json whose log the folder holds.

    The small decks were run with two FEBio builds (``skyline`` wrote the log); the large deck with Pardiso only.
    """
    return summary["runs"][summary.get("log_build", "skyline")]
