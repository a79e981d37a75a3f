"""The ``tonguepipe`` command: one sub-command group per stage, each a thin wrapper over a library call.

This is the only place where exceptions become messages: :func:`main` prints ``error: <message>`` on one
line to stderr and exits with the code of docs/cli.md: 0 ok, 1 input or data error, 2 usage, 3 finished
but some runs failed, 130 interrupted. Heavy libraries are imported inside the command functions, so
``tonguepipe --help`` (and shell completion) stays fast.
"""

from __future__ import annotations

import errno
import os
import shutil
import sys

import typer
from typer._click.exceptions import ClickException, UsageError

from tonguepipe import __version__
from tonguepipe.errors import Interrupted, TonguepipeError

from . import analyse, anatomy, assign, deck, demo, export, harvest, mesh, reproduce, study, validate, viewer

app = typer.Typer(
    name="tonguepipe",
    help="Finite-element research on the human tongue: anatomy -> mesh -> assign -> deck -> runs -> store -> analysis.",
    no_args_is_help=True,
    add_completion=True,
    pretty_exceptions_enable=False,
)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"tonguepipe {__version__}")
        raise typer.Exit(0)


@app.callback()
def _root(
    version: bool = typer.Option(False, "--version", callback=_version, is_eager=True,
                                 help="print the version and exit"),
) -> None:
    """Finite-element research on the human tongue: anatomy -> mesh -> assign -> deck -> runs -> store -> analysis.

    Exit codes: 0 ok, 1 input or data error, 2 usage error, 3 finished but some runs failed (docs/cli.md).
    """


app.add_typer(anatomy.app, name="anatomy")
app.add_typer(mesh.app, name="mesh")
app.add_typer(assign.app, name="assign")
app.add_typer(deck.app, name="deck")
app.add_typer(study.app, name="study")
app.add_typer(analyse.app, name="analyse")
app.add_typer(validate.app, name="validate")
app.add_typer(reproduce.app, name="reproduce")
app.add_typer(export.app, name="export")
app.add_typer(viewer.app, name="viewer")
harvest.register(app)
demo.register(app)


def usage_line(exc: UsageError) -> str:
    """click's usage error as one line: the message and where the command's help is."""
    msg = " ".join(exc.format_message().split())
    where = exc.ctx.command_path if exc.ctx is not None else "tonguepipe"
    return f"error: {msg} (see `{where} --help`)"


def main(argv: list[str] | None = None) -> int:
    """Entry point of the console script; returns (and, from the shell, exits with) the exit code.

    Usage errors (click's and :class:`tonguepipe.errors.UsageError`, exit 2) and library errors both become
    one ``error:`` line on stderr with the exception's exit code; an operating-system error (a full disk, an
    unwritable output) ``error: <what>: <file>`` with exit 74 (EX_IOERR). A closed pipe (``tonguepipe ... |
    head``) ends the command quietly with 141, as a shell's SIGPIPE would.
    """
    try:
        check_repeated_options(sys.argv[1:] if argv is None else argv)
        rv = app(args=argv, prog_name="tonguepipe", standalone_mode=False)
        code = rv if isinstance(rv, int) else 0
        if code == Interrupted.exit_code:  # typer turns Ctrl-C inside a command into a bare return of 130
            print("error: interrupted", file=sys.stderr)
    except RepeatedOption as exc:
        print(f"error: {exc}", file=sys.stderr)
        code = 2
    except UsageError as exc:
        print(usage_line(exc), file=sys.stderr)
        code = 2
    except ClickException as exc:  # e.g. a file that click itself could not open
        print(f"error: {' '.join(exc.format_message().split())}", file=sys.stderr)
        code = exc.exit_code or 1
    except SystemExit as exc:  # click ends this way in completion, and on a closed output pipe (| head)
        code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
        if type(sys.stdout).__name__ == "PacifyFlushWrapper":  # click's EPIPE handler wrapped stdout: a pipe
            _silence_stdout()
            code = 141
    except TonguepipeError as exc:
        print(f"error: {exc}", file=sys.stderr)
        code = exc.exit_code
    except BrokenPipeError:
        _silence_stdout()
        code = 141
    except OSError as exc:
        print(f"error: {os_error_message(exc)}", file=sys.stderr)
        code = 74
    except (KeyboardInterrupt, typer.Abort):
        print("error: interrupted", file=sys.stderr)
        code = 130
    if argv is None:
        sys.exit(code)
    return code


class RepeatedOption(Exception):
    pass


def check_repeated_options(argv: list[str]) -> None:
    """RepeatedOption when a command's option that takes one value is given twice (``--set GG=0.1 --set GG=0.2``
    is fine for click, which keeps the last; here it is an error), or with its opposite (``--harvest
    --no-harvest``). Options declared repeatable (``--sbatch-opt``, ``--set``) may repeat."""
    if sum(a.startswith("-") for a in argv) < 2:   # nothing can repeat (--help, completion): stay fast
        return
    from typer.core import TyperOption

    cmd, i, where = typer.main.get_command(app), 0, ["tonguepipe"]
    while hasattr(cmd, "commands") and i < len(argv):   # down through the groups to the command itself
        if argv[i] in cmd.commands:
            cmd = cmd.commands[argv[i]]
            where.append(argv[i])
        elif not argv[i].startswith("-"):
            return   # an unknown command: click says so
        i += 1
    if hasattr(cmd, "commands"):
        return
    by_name = {n: p for p in cmd.params if isinstance(p, TyperOption) for n in (*p.opts, *p.secondary_opts)}
    seen: dict[str, str] = {}
    while i < len(argv):
        a = argv[i]
        i += 1
        if a == "--":
            return
        p = by_name.get(a.split("=", 1)[0]) if a.startswith("-") else None
        if p is None:
            continue
        if not (p.is_flag or p.count or "=" in a):
            i += max(p.nargs, 1)   # its value(s), whatever they look like
        if p.multiple or p.count:
            continue
        if p.name in seen:
            first = seen[p.name]
            how = "twice" if first == a.split("=", 1)[0] else f"with {first}"
            raise RepeatedOption(f"option {a.split('=', 1)[0]} given {how}: give it once (see "
                                 f"`{' '.join(where)} --help`)")
        seen[p.name] = a.split("=", 1)[0]


def os_error_message(exc: OSError) -> str:
    """One line for an OSError: what failed and on which file (a full disk says so plainly). shutil's copy
    of a folder raises one error for all its files (a list): its first failure stands for them."""
    if isinstance(exc, shutil.Error) and exc.args and isinstance(exc.args[0], list) and exc.args[0]:
        return _copy_error_message(exc.args[0])
    what = exc.strerror or str(exc) or type(exc).__name__
    if exc.errno == errno.ENOSPC:
        what = "no space left on the device (free some and rerun: finished work is kept)"
    files = [f for f in (exc.filename, exc.filename2) if f]
    return f"{what}: {' -> '.join(map(str, files))}" if files else what


def _copy_error_message(failures: list) -> str:
    """shutil.Error's list of (source, destination, reason) as one line."""
    first = failures[0]
    src, dst, why = (list(first) + ["", "", ""])[:3] if isinstance(first, (tuple, list)) else ("", "", first)
    why = str(why)
    if "[Errno 28]" in why or "No space left" in why:
        what = "no space left on the device (free some and rerun: finished work is kept)"
    else:
        what = why.split("] ", 1)[-1].split(": '", 1)[0]
    more = f" (and {len(failures) - 1} more file(s))" if len(failures) > 1 else ""
    return f"{what}: copying {src} -> {dst}{more}"


def _silence_stdout() -> None:
    """After a broken pipe, point stdout at /dev/null so that the interpreter's final flush cannot fail too."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass
