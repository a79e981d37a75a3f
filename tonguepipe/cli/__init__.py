"""The ``tonguepipe`` command: one sub-command group per stage, each a thin wrapper over a library call.

This is the only place where library exceptions become messages: :func:`main` prints
``error: <message>`` on one line to stderr and exits non-zero. Heavy libraries are imported inside the
command functions, so ``tonguepipe --help`` stays fast.
"""

from __future__ import annotations

import sys

import typer

from tonguepipe.errors import TonguepipeError

from . import analyse, anatomy, assign, deck, demo, export, harvest, mesh, reproduce, study, validate, viewer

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
app.add_typer(validate.app, name="validate")
app.add_typer(reproduce.app, name="reproduce")
app.add_typer(export.app, name="export")
app.add_typer(viewer.app, name="viewer")
harvest.register(app)
demo.register(app)


def main(argv: list[str] | None = None) -> int:
    """Entry point of the console script; returns (and, from the shell, exits with) the exit code.

    Typer/click handle usage errors themselves (exit 2); a :class:`TonguepipeError` raised by the library
    becomes ``error: <message>`` on stderr with the exception's exit code.
    """
    try:
        app(args=argv, prog_name="tonguepipe")
        code = 0
    except SystemExit as exc:  # click's standalone mode always ends this way
        code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    except TonguepipeError as exc:
        print(f"error: {exc}", file=sys.stderr)
        code = exc.exit_code
    except KeyboardInterrupt:
        print("error: interrupted", file=sys.stderr)
        code = 130
    if argv is None:
        sys.exit(code)
    return code
