"""How commands talk: results on stdout (text, or one JSON document with --json), progress and notes on
stderr, so that `tonguepipe ... --json | jq` and `... > file` get only the result."""

from __future__ import annotations

import contextlib
import json
import logging
import math
import time
from collections.abc import Callable, Iterator

import typer


def plain(o):
    """``o`` in JSON's types: numpy arrays and scalars as lists and numbers, NaN and infinities as null
    (JSON has neither), paths and other objects as their text."""
    if isinstance(o, dict):
        return {str(k): plain(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [plain(v) for v in o]
    if hasattr(o, "tolist"):  # numpy array or scalar
        return plain(o.tolist())
    if isinstance(o, float):
        return o if math.isfinite(o) else None
    if o is None or isinstance(o, (bool, int, str)):
        return o
    return str(o)


def echo_json(doc) -> None:
    """One JSON document on stdout."""
    typer.echo(json.dumps(plain(doc), indent=2, allow_nan=False))


def say_to(json_out: bool) -> Callable[[str], None]:
    """Where a command's notes go: stdout as usual, stderr when stdout carries JSON."""
    return (lambda msg: typer.echo(msg, err=True)) if json_out else typer.echo


def _console():
    from rich.console import Console

    return Console(stderr=True)


def on_terminal() -> bool:
    """Whether progress can be drawn: stderr is a terminal (or FORCE_COLOR says to act as one)."""
    return _console().is_terminal


def progress_bar(*columns):
    """A rich Progress on stderr: a bar, the given columns, elapsed time."""
    from rich.progress import BarColumn, Progress, TimeElapsedColumn

    return Progress(BarColumn(), *columns, TimeElapsedColumn(), console=_console(), transient=False)


@contextlib.contextmanager
def steps(title: str, quiet: bool = False, *, logger: str = "tonguepipe") -> Iterator[Callable[[str], None]]:
    """Progress of a long call on a terminal's stderr: a spinner showing the current stage, and a line with
    the time of each stage once it ends. The stages are the library's INFO log messages under ``logger``
    (the library logs as it goes; the CLI shows it) and whatever the caller passes to the yielded
    ``stage(name)``. Off a terminal (a pipe, a batch job's log) it shows nothing, so stderr keeps only
    warnings and the one-line error (``FORCE_COLOR=1`` counts as a terminal, as for rich)."""
    console = _console()
    if quiet or not console.is_terminal:
        yield lambda name: None
        return
    state = {"name": None, "t": time.perf_counter(), "live": None}

    def stage(name: str | None) -> None:
        if state["name"] is not None:
            console.print(f"  {title}: {state['name']} ({time.perf_counter() - state['t']:.1f} s)", highlight=False,
                          markup=False)
        state.update(name=name, t=time.perf_counter())
        if state["live"] is not None and name is not None:
            state["live"].update(f"{title}: {name}")

    class _Handler(logging.Handler):
        def emit(self, record: logging.LogRecord) -> None:
            if record.levelno >= logging.WARNING:
                console.print(f"warning: {record.getMessage()}", highlight=False, markup=False)
            else:
                stage(record.getMessage())

    lg = logging.getLogger(logger)
    handler, old_level = _Handler(logging.INFO), lg.level
    lg.addHandler(handler)
    if lg.getEffectiveLevel() > logging.INFO:
        lg.setLevel(logging.INFO)
    try:
        with console.status(title) as live:
            state["live"] = live
            try:
                yield stage
            finally:
                stage(None)
    finally:
        lg.removeHandler(handler)
        lg.setLevel(old_level)
