"""The ``tonguepipe`` command: one sub-command group per stage, each a thin wrapper over a library call.

This is the only place where exceptions become messages: :func:`main` prints ``error: <message>`` on one
line to stderr and exits with the code of docs/cli.md: 0 ok, 1 input or data error, 2 usage, 3 finished
but some runs failed, 130 interrupted. Heavy libraries are imported inside the command functions, so
``tonguepipe --help`` (and shell completion) stays fast.
"""

from __future__ import annotations

import errno
import os
import sys

import typer
from typer._click.exceptions import ClickException, UsageError

from tonguepipe import __version__
from tonguepipe.errors import TonguepipeError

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
        rv = app(args=argv, prog_name="tonguepipe", standalone_mode=False)
        code = rv if isinstance(rv, int) else 0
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


def os_error_message(exc: OSError) -> str:
    """One line for an OSError: what failed and on which file (a full disk says so plainly)."""
    what = exc.strerror or str(exc) or type(exc).__name__
    if exc.errno == errno.ENOSPC:
        what = "no space left on the device (free some and rerun: finished work is kept)"
    files = [f for f in (exc.filename, exc.filename2) if f]
    return f"{what}: {' -> '.join(map(str, files))}" if files else what


def _silence_stdout() -> None:
    """After a broken pipe, point stdout at /dev/null so that the interpreter's final flush cannot fail too."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass
