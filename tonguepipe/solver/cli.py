"""``tonguepipe-solve``: the bundled solver with FEBio's command-line interface.

    tonguepipe-solve -i deck.feb [-o deck.log] [-p plot.xplt|plot.vtu] [-silent] [-nosplash]

Exit status 0 on normal termination, 1 on an input error or an error termination (as FEBio).
"""

from __future__ import annotations

import sys
from pathlib import Path

USAGE = """usage: tonguepipe-solve -i deck.feb [-o deck.log] [-p plot.xplt|plot.vtu] [-silent] [-nosplash]

A FEBio-compatible nonlinear static solver (FEBio 4.11's materials, BFGS/Newton, line search and
auto time stepper) for spec-4.0 and spec-2.5 decks.

  -i file      input deck (".feb" is added when missing; a bare file name also works)
  -o file      log file in FEBio's format (default: the deck's <logfile file=...>, else the deck
               name with .log)
  -p file      plot file: .xplt = FEBio's binary plot file (FEBio Studio) with the states of the
               deck's plot_level; .vtu = the final state for ParaView; other suffixes are an error
  -silent      no screen output (an input error is still reported on stderr, one line)
  -nosplash    no banner
  -noconfig, -config file   accepted and ignored (FEBio's febio.xml)
  -h, --help   this text

Exit status: 0 = N O R M A L   T E R M I N A T I O N, 1 = input error or E R R O R   T E R M I N A T I O N.
"""


class UsageError(Exception):
    pass


def parse_args(argv: list[str]) -> dict:
    opts = {"input": None, "log": None, "plot": None, "silent": False, "nosplash": False}
    i = 0
    while i < len(argv):
        a = argv[i]
        if a in ("-h", "--help", "-help"):
            opts["help"] = True
        elif a in ("-i", "-o", "-p", "-config"):
            if i + 1 >= len(argv):
                raise UsageError(f"option {a} needs a file name")
            key = {"-i": "input", "-o": "log", "-p": "plot", "-config": "config"}[a]
            opts[key] = argv[i + 1]
            i += 1
        elif a == "-silent":
            opts["silent"] = True
        elif a == "-nosplash":
            opts["nosplash"] = True
        elif a == "-noconfig":
            pass
        elif a.startswith("-"):
            raise UsageError(f"unknown option {a}")
        elif opts["input"] is None:
            opts["input"] = a
        else:
            raise UsageError(f"unexpected argument {a}")
        i += 1
    return opts


def _single_threaded_by_default() -> None:
    """One thread per solve unless the user says otherwise (TONGUEPIPE_SOLVER_THREADS or the usual
    OMP/MKL/OPENBLAS variables), as FEBio is run here (OMP_NUM_THREADS=1); set before numpy loads.

    On this 2-vCPU VM, with other jobs running, c02 took 3.0 s single-threaded against 3.9 s with the
    libraries' default threads (MKL's spinning OpenMP threads slow numpy's vector operations too).
    """
    import os

    n = os.environ.get("TONGUEPIPE_SOLVER_THREADS", "1")
    for var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
        os.environ.setdefault(var, n)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    try:
        opts = parse_args(argv)
    except UsageError as exc:
        print(f"error: {exc}\n\n{USAGE}", file=sys.stderr)
        return 1
    if opts.get("help"):
        print(USAGE)
        return 0
    if opts["input"] is None:
        print(f"error: no input file (-i deck.feb)\n\n{USAGE}", file=sys.stderr)
        return 1
    _single_threaded_by_default()
    from .api import solve

    deck = Path(opts["input"])
    if not deck.exists() and deck.suffix != ".feb" and Path(str(deck) + ".feb").exists():
        deck = Path(str(deck) + ".feb")
    log = opts["log"] or "auto"      # FEBio's default: <logfile file=...> or the deck name with .log
    if not opts["silent"] and not opts["nosplash"]:
        print("tonguepipe-solve: FEBio-compatible solver (FEBio 4.11 definitions)")
    result = solve(deck, log=log, plot=opts["plot"], silent=opts["silent"])
    if result.status == "input error":
        print(f"error: {result.message}", file=sys.stderr)
    elif not result.ok:
        if not opts["silent"]:
            print(f"error termination: {result.message}", file=sys.stderr)
    return result.exit_code


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
