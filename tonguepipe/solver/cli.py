"""``tonguepipe-solve``: the bundled solver with FEBio's command-line interface, a drop-in for ``febio4``.

    tonguepipe-solve -i deck.feb [-o deck.log] [-p plot.xplt|plot.vtu | -noplot] [-silent] [-nosplash]
                     [-time_limit S] [-strategy exact|fast] [-threads N] [-memory SIZE]
    tonguepipe-solve --check deck.feb        # every feature the deck uses and its state; solves nothing

Without ``-p`` it writes the plot file febio4 writes: the deck's ``<plotfile file=...>`` or ``<deck>.xplt``
beside the deck; ``-noplot`` (ours, FEBio has none) writes none.

It accepts every flag a script may pass to febio4 (``-i -o -p -silent -nosplash -noconfig -config F
-noappend -no_log -task=solve -g -break B -norun -info [F] -version``), honours those that mean something
here and says once, on stderr, which it ignores. Exit status: 0 normal termination, 1 input error or error
termination (as FEBio), 2 usage error (one ``error:`` line; FEBio itself exits 1 there), 130 interrupted
(Ctrl-C: ``error: interrupted``).
"""

from __future__ import annotations

import contextlib
import os
import sys
from dataclasses import dataclass, field
from pathlib import Path

USAGE = """usage: tonguepipe-solve -i deck.feb [-o deck.log] [-p plot.xplt|plot.vtu | -noplot] [-silent]
                        [-nosplash] [-time_limit S] [-strategy exact|fast] [-threads N] [-memory SIZE]
       tonguepipe-solve --check deck.feb

A FEBio-compatible nonlinear static solver (FEBio 4.11's materials, BFGS/Newton, line search and
auto time stepper) for spec-4.0 and spec-2.5 decks; a drop-in for febio4 in scripts.

  -i file        input deck (".feb" is added when missing; a bare file name also works)
  -o file        log file in FEBio's format (default: the deck's <logfile file=...>, else the deck
                 name with .log)
  -p file        plot file: .xplt = FEBio's binary plot file (FEBio Studio) with the states of the
                 deck's plot_level; .vtu = the final state for ParaView; other suffixes are an error.
                 Default, as febio4: the deck's <plotfile file=...>, else the deck name with .xplt,
                 beside the deck (plot variables the writer lacks are left out, with a note)
  -noplot        write no plot file (tonguepipe-solve only: febio4 always writes one)
  -silent        no screen output (an input error is still reported on stderr, one line)
  -nosplash      no banner
  -no_log        write no log file
  -norun         stop after reading the command line (with -info: print the version only)
  -info [file]   print the version information (to the file if given), then go on
  -task=solve    the only task there is (other FEBio tasks are a usage error)
  -task=test     FEBio's TestSuite task (what FEBio's test runner passes): the same solve
  -time_limit S  stop the solve after S seconds of wall time (at most a year): the log ends with
                 E R R O R   T E R M I N A T I O N and the reason, exit status 1 (also --time-limit S)
  -strategy S    exact (default): FEBio 4.11's path (its time steps, iterations, RHS evaluations and
                 reformations, displacements equal to round-off); fast: the deck's convergence test at
                 the final time with few factorisations (large load steps, BFGS on a kept single-
                 precision factor), FEBio's path when it fails (also --strategy=S)
  -threads N     threads for Pardiso and the element loop (default: $TONGUEPIPE_SOLVER_THREADS, else 1)
  -memory SIZE   refuse a model that needs more than SIZE (e.g. 2G, 1500M) before solving (default: the
                 machine's available memory, or $TONGUEPIPE_SOLVER_MEMORY)
  --check        solve nothing: list every feature the deck uses (materials, loads, boundary
                 conditions, ...) with its state in FEBio 4.11's registry (exact, close, unsupported,
                 out of scope), then run the reader's checks; exit 0 when all is supported (also -check)
  -version, --version   print the version and exit
  -noconfig, -config file, -noappend, -g, -g1, -g2, -break B, -no_title, -dump[=n] [file],
  -dump_stride=n, -output_negative_jacobians[=n]
                 accepted for scripts written for FEBio and ignored (one note on stderr says so)
  -h, --help     this text

Exit status: 0 = N O R M A L   T E R M I N A T I O N, 1 = input error or E R R O R   T E R M I N A T I O N,
2 = usage error, 130 = interrupted (Ctrl-C).
"""

#: FEBio's flags that take the next argument and mean nothing here.
_IGNORED_WITH_VALUE = ("-config", "-cnf", "-break")
#: FEBio's flags without an argument that mean nothing here.
_IGNORED = ("-noconfig", "-noappend", "-g", "-g1", "-g2", "-no_title")
#: FEBio's tasks other than solve, which the bundled solver does not do.
_OTHER_TASKS = {"-r": "restart", "-d": "diagnose", "-s": "optimize"}


#: The longest -time_limit (a year, in seconds): longer is a typo, and the system's timer cannot hold 1e12 s.
MAX_TIME_LIMIT = 365 * 24 * 3600.0


class UsageError(Exception):
    pass


@dataclass
class Options:
    input: str | None = None
    log: str | None = None
    plot: str | None = None
    noplot: bool = False
    silent: bool = False
    nosplash: bool = False
    no_log: bool = False
    norun: bool = False
    info: bool = False
    info_file: str | None = None
    version: bool = False
    help: bool = False
    time_limit: float | None = None
    strategy: str = "exact"
    threads: int | None = None
    memory: float | None = None
    check: bool = False
    ignored: list[str] = field(default_factory=list)


#: the flags that switch one option on, flag -> Options field
_SWITCHES = {"-h": "help", "--help": "help", "-help": "help", "-version": "version", "--version": "version",
             "--check": "check", "-check": "check", "-silent": "silent", "-nosplash": "nosplash",
             "-no_log": "no_log", "-noplot": "noplot", "-norun": "norun"}


def _value(argv: list[str], i: int, flag: str) -> str:
    if i + 1 >= len(argv):
        raise UsageError(f"option {flag} needs a value")
    return argv[i + 1]


def parse_args(argv: list[str]) -> Options:
    """FEBio's command line (FEBioApp::ParseCmdLine) as the bundled solver understands it."""
    o = Options()
    i = 0
    while i < len(argv):
        a = argv[i]
        if a in _SWITCHES:
            setattr(o, _SWITCHES[a], True)
        elif a in ("-i", "-o", "-p"):
            setattr(o, {"-i": "input", "-o": "log", "-p": "plot"}[a], _value(argv, i, a))
            i += 1
        elif a in ("-time_limit", "--time-limit") or a.startswith(("-time_limit=", "--time-limit=")):
            text = a.split("=", 1)[1] if "=" in a else _value(argv, i, a)
            i += 0 if "=" in a else 1
            try:
                o.time_limit = float(text)
            except ValueError:
                raise UsageError(f"{a.split('=')[0]} {text!r}: give seconds, e.g. 3600") from None
            if not 0 < o.time_limit <= MAX_TIME_LIMIT:
                raise UsageError(f"{a.split('=')[0]} {text!r}: give a positive number of seconds, at most "
                                 f"{MAX_TIME_LIMIT:.0f} (a year)")
        elif a.split("=", 1)[0] in ("-strategy", "--strategy", "-threads", "--threads", "-memory", "--memory"):
            flag = a.split("=", 1)[0]
            text = a.split("=", 1)[1] if "=" in a else _value(argv, i, a)
            i += 0 if "=" in a else 1
            _solve_option(o, flag.lstrip("-"), text)
        elif a == "-info":
            o.info = True
            if i + 1 < len(argv) and not argv[i + 1].startswith("-"):
                o.info_file = argv[i + 1]
                i += 1
        elif a.startswith("-task"):
            if not a.startswith("-task="):
                raise UsageError(f"option {a}: write it as -task=solve")
            # FEBio's TestSuite runner calls febio4 with -task=test: the ordinary solve (FEBio's test task
            # only adds a solution-norm record when the deck has none, which changes no answer)
            if a[6:] not in ("solve", "test"):
                raise UsageError(f"task {a[6:]!r} is not supported: tonguepipe-solve only solves "
                                 f"(-task=solve, or -task=test as FEBio's TestSuite runner passes it)")
            if i + 1 < len(argv) and not argv[i + 1].startswith("-"):
                raise UsageError(f"{a} takes no control file (got {argv[i + 1]!r})")
        elif a in _OTHER_TASKS:
            raise UsageError(f"option {a} ({_OTHER_TASKS[a]}) is not supported: tonguepipe-solve only solves")
        elif a in _IGNORED_WITH_VALUE:
            o.ignored.append(f"{a} {_value(argv, i, a)}")
            i += 1
        elif a in _IGNORED or a.startswith(("-dump_stride=", "-output_negative_jacobians")):
            o.ignored.append(a)
        elif a.startswith("-dump"):
            o.ignored.append(a)
            if i + 1 < len(argv) and not argv[i + 1].startswith("-"):
                o.ignored[-1] += f" {argv[i + 1]}"
                i += 1
        elif a.startswith("-"):
            raise UsageError(f"unknown option {a} (see tonguepipe-solve -h)")
        elif o.input is None:
            o.input = a
        else:
            raise UsageError(f"unexpected argument {a}")
        i += 1
    return o


def _solve_option(o: Options, key: str, text: str) -> None:
    """-strategy / -threads / -memory (issue 10's solve options)."""
    if key == "strategy":
        from . import STRATEGIES

        if text not in STRATEGIES:
            raise UsageError(f"-strategy {text}: expected {' or '.join(STRATEGIES)}")
        o.strategy = text
    elif key == "threads":
        if not text.isdigit() or int(text) < 1:
            raise UsageError(f"-threads {text}: expected a positive integer")
        o.threads = int(text)
    else:
        from .memory import parse_size

        try:
            o.memory = parse_size(text)
        except ValueError as exc:
            raise UsageError(str(exc)) from None


def _threads_env(n: int | None) -> None:
    """-threads N: MKL, OpenMP, OpenBLAS and the element loop get N threads (set before numpy loads)."""
    import os

    if n is None:
        _single_threaded_by_default()
        return
    os.environ["TONGUEPIPE_SOLVER_THREADS"] = str(n)
    for var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
        os.environ[var] = str(n)


def version_text() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        v = version("tonguepipe")
    except PackageNotFoundError:  # run from a source tree that was never installed
        v = "unknown"
    return f"tonguepipe-solve {v} (FEBio 4.11 definitions)"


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


def _not_a_file(path: str | None, flag: str) -> str | None:
    """Why an output path cannot be written, checked before the solve starts (None if it can)."""
    if path is None:
        return None
    p = Path(path)
    if p.is_dir():
        return f"{flag} {path}: is a directory; give a file name"
    if p.parent != Path("") and p.parent.exists() and not p.parent.is_dir():
        return f"{flag} {path}: {p.parent} is not a directory"
    return None


def _check(deck: str) -> int:
    """--check: the per-deck verdict of features.py (FEBio's registry against the deck), nothing solved."""
    from .fe_model import FebInputError
    from .features import verdict

    try:
        return verdict(deck)
    except FebInputError as exc:    # the deck cannot even be parsed: one line, as for a solve
        print(f"error: {exc}", file=sys.stderr)
        return 1


def _info(o: Options) -> None:
    from .fe_model import FebInputError
    from .outputs import check_outputs

    text = version_text() + "\n"
    if o.info_file:
        target = Path(o.info_file)
        tmp = target.with_name(f".{target.name}.{os.getpid()}.tmp")
        try:   # never over the deck nor a device, through a temporary file: the same rule as -o and -p
            check_outputs(o.input or "", {"-info file": target})
            tmp.write_text(text)
            os.replace(tmp, target)
            return
        except (OSError, FebInputError):
            with contextlib.suppress(OSError):
                tmp.unlink()   # as FEBio: an unwritable info file falls back to the screen
    sys.stdout.write(text)


def main(argv: list[str] | None = None) -> int:
    """The console script: FEBio's exit codes (0, 1), 2 for a usage error; a closed stdout is never a traceback."""
    try:
        return _main(sys.argv[1:] if argv is None else argv)
    except KeyboardInterrupt:  # Ctrl-C: one line and the shell's code for SIGINT, not a traceback
        print("error: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # `tonguepipe-solve -h | head`: the solve itself has its own guard (the echo stops)
        from .interrupt import GuardedStdout

        GuardedStdout(sys.stdout).close_pipe()
        return 1


def _main(argv: list[str]) -> int:
    try:
        o = parse_args(argv)
    except UsageError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if o.help:
        print(USAGE)
        return 0
    if o.version:
        print(version_text())
        return 0
    if o.ignored and not o.silent:
        print(f"tonguepipe-solve: ignoring FEBio options that mean nothing here: {', '.join(o.ignored)}",
              file=sys.stderr)
    if o.info:
        _info(o)
    if o.norun:
        return 0
    if o.noplot and o.plot is not None:
        print("error: -p and -noplot contradict each other: give one", file=sys.stderr)
        return 2
    if o.input is None:
        print("error: no input file (-i deck.feb; see tonguepipe-solve -h)", file=sys.stderr)
        return 2
    if o.check:
        return _check(o.input)
    for why in (_not_a_file(o.log, "-o"), _not_a_file(o.plot, "-p")):
        if why:
            print(f"error: {why}", file=sys.stderr)
            return 1
    _threads_env(o.threads)
    from .api import SolveOptions, solve
    from .interrupt import INTERRUPTED, SolveAborted, ctrl_c_stops_solve, guarded_stdout, wall_time_limit

    deck = Path(o.input)
    if not deck.exists() and deck.suffix != ".feb" and Path(str(deck) + ".feb").exists():
        deck = Path(str(deck) + ".feb")
    log = None if o.no_log else (o.log or "auto")  # FEBio's default: <logfile file=...> or the deck name with .log
    plot = None if o.noplot else (o.plot or "auto")  # FEBio's default: <plotfile file=...> or the deck name with .xplt
    with guarded_stdout() as out:
        try:
            if not o.silent and not o.nosplash:
                print("tonguepipe-solve: FEBio-compatible solver (FEBio 4.11 definitions)")
            with wall_time_limit(o.time_limit), ctrl_c_stops_solve() as ctrl_c:
                options = SolveOptions(strategy=o.strategy, threads=o.threads, memory_limit=o.memory)
                result = solve(deck, log=log, plot=plot, silent=o.silent, options=options)
        except SolveAborted as exc:  # the limit rang (or Ctrl-C came) before the log was opened
            print(f"error: {exc}", file=sys.stderr)
            return 130 if str(exc) == INTERRUPTED else 1
    if ctrl_c["hit"]:   # the log ends with E R R O R   T E R M I N A T I O N and "Stopped: interrupted"
        print(f"error: {INTERRUPTED}", file=sys.stderr)
        return 130
    if result.plot_note and not (o.silent or out.closed_pipe):
        print(f"tonguepipe-solve: {result.plot_note}", file=sys.stderr)
    if result.status == "input error":
        print(f"error: {result.message}", file=sys.stderr)
    elif not result.ok and not (o.silent or out.closed_pipe):
        print(f"error termination: {result.message}", file=sys.stderr)
    return result.exit_code


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
