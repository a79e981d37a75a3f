"""The ``tonguepipe`` command: one sub-command group per stage, each a thin wrapper over a library call.

This is the only place where library exceptions become messages: :func:`main` prints
``error: <message>`` on one line to stderr and exits non-zero. Heavy libraries are imported inside the
command functions, so ``tonguepipe --help`` stays fast.
"""

from __future__ import annotations

import errno
import os
import sys

import typer

from tonguepipe.errors import TonguepipeError

from . import analyse, anatomy, assign, deck, demo, export, harvest, mesh, study, viewer

app = typer.Typer(
    name="tonguepipe",
    help="Finite-element research on the human tongue: anatomy -> mesh -> assign -> deck -> runs -> store -> analysis.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
app.add_typer(anatomy.app, name="anatomy")
app.add_typer(mesh.app, name="mesh")
app.add_typer(assign.app, name="assign")
app.add_typer(deck.app, name="deck")
app.add_typer(study.app, name="study")
app.add_typer(analyse.app, name="analyse")
app.add_typer(export.app, name="export")
app.add_typer(viewer.app, name="viewer")
harvest.register(app)
demo.register(app)


def main(argv: list[str] | None = None) -> int:
    """Entry point of the console script; returns (and, from the shell, exits with) the exit code.

    Typer/click handle usage errors themselves (exit 2); a :class:`TonguepipeError` raised by the library
    becomes ``error: <message>`` on stderr with the exception's exit code; an operating-system error (a
    full disk, an unwritable output) ``error: <what>: <file>`` with exit 74 (EX_IOERR). A closed pipe
    (``tonguepipe ... | head``) ends the command quietly with 141, as a shell's SIGPIPE would.
    """
    try:
        app(args=argv, prog_name="tonguepipe")
        code = 0
    except SystemExit as exc:  # click's standalone mode always ends this way
        code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    except TonguepipeError as exc:
        print(f"error: {exc}", file=sys.stderr)
        code = exc.exit_code
    except BrokenPipeError:
        _silence_stdout()
        code = 141
    except OSError as exc:
        print(f"error: {os_error_message(exc)}", file=sys.stderr)
        code = 74
    except KeyboardInterrupt:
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
