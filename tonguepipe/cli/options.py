"""Options that several commands share, declared once: :func:`gathered` makes one parameter of a command
stand for a group of command-line options and hands the command the settings object built from them.

Typer reads a command's options from its signature, so two commands with the same options would each list
them; with ``@gathered("settings", solve_options(...), run_settings)`` a command takes ``settings`` (a
:class:`~tonguepipe.dispatch.settings.RunSettings`, checked once) and its help shows the group's options in
that parameter's place, as if they were written there.
"""

from __future__ import annotations

import functools
import inspect
from collections.abc import Callable
from typing import Any

import typer

from .choices import STRATEGY_HELP, Backend, Strategy, chosen_strategy

#: The default of a parameter that @gathered fills (never seen by the command).
GATHERED: Any = None


def gathered(param: str, options: dict[str, tuple[Any, Any]], build: Callable[..., Any]):
    """A decorator: the command's parameter ``param`` becomes the options ``options`` ({name: (type,
    typer.Option)}) in its place, and the command is called with ``param=build(**their values)``."""

    def decorate(command):
        sig = inspect.signature(command)
        params = []
        for p in sig.parameters.values():
            if p.name == param:
                params += [inspect.Parameter(n, p.kind, default=opt, annotation=t)
                           for n, (t, opt) in options.items()]
            else:
                params.append(p)

        @functools.wraps(command)
        def wrapper(**values):
            group = {n: values.pop(n) for n in options}
            return command(**values, **{param: build(**group)})

        wrapper.__signature__ = sig.replace(parameters=params)
        wrapper.__annotations__ = {**{k: v for k, v in command.__annotations__.items() if k != param},
                                   **{n: t for n, (t, _) in options.items()}}
        return wrapper

    return decorate


def json_option(what: str) -> Any:
    """``--json``: print ``what`` (the command's result) as JSON instead of text; one declaration and one
    phrasing of its help for every command that has it."""
    return typer.Option(False, "--json", help=f"print {what} as JSON")


def solve_options(*, jobs_help: str, threads_help: str) -> dict[str, tuple[Any, Any]]:
    """How the runs of a command that runs studies of its own (validate mesh, reproduce run) are solved:
    --jobs, --backend, --strategy, --timeout, --threads (--jobs and --threads say what they mean there)."""
    return {
        "jobs": (int, typer.Option(2, "--jobs", "-j", min=1, help=jobs_help)),
        "backend": (Backend, typer.Option(Backend.bundled, "--backend",
                                          help="bundled (tonguepipe-solve) or febio")),
        "strategy": (Strategy, typer.Option(None, "--strategy", help=STRATEGY_HELP + " (for the runs still to "
                                            "solve; finished runs are reused as they were solved; default: "
                                            "family on the bundled solver, exact with --backend febio)")),
        "timeout": (float, typer.Option(None, "--timeout", help="seconds per solver attempt")),
        "threads": (int, typer.Option(1, "--threads", min=1, help=threads_help)),
    }


def run_settings(jobs: int, backend: Backend, strategy: Strategy | None, timeout: float | None, threads: int):
    """The RunSettings of :func:`solve_options` (checked now: a bad combination, e.g. --strategy fast with
    FEBio, is a usage error before any work starts)."""
    from tonguepipe.dispatch import RunSettings, solve_settings

    solve = solve_settings(backend=backend.value, strategy=chosen_strategy(strategy, backend), timeout=timeout,
                           threads=threads)
    return RunSettings(solve=solve, jobs=jobs)
