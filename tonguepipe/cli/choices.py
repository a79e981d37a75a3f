"""The closed choice lists of the command line (``--target``, ``--backend``, ``--strategy``, ``--cluster``,
``--design``, ``--method``) as Enums, so help shows them, completion offers them and a wrong value is a usage error.

They mirror the library's registries (``dispatch.TARGETS``, ``backends.BACKENDS``, ``family.STRATEGIES``, ``dispatch.dask_cluster
.CLUSTERS``, ``studies.DESIGNS`` + csv, the hull methods) instead of importing them, because those modules
load numpy and scipy and ``tonguepipe --help`` (and every TAB of shell completion) must stay fast;
tests/test_cli_conventions.py checks that each list equals its registry. ``--scheme`` takes a built-in
name or a file, so it is a checked value with completion rather than an Enum (:func:`scheme_value`).
"""

from __future__ import annotations

from enum import Enum, StrEnum
from pathlib import Path

import typer

from tonguepipe.config import builtin_scheme_files


class Target(StrEnum):
    local = "local"
    dask = "dask"
    slurm = "slurm"


class Backend(StrEnum):
    bundled = "bundled"
    febio = "febio"


class Strategy(StrEnum):
    exact = "exact"
    fast = "fast"
    family = "family"


def chosen_strategy(strategy: Strategy | None, backend: Backend, default: str | None = None) -> str:
    """The strategy a command runs with: the one given, else ``default`` (a study's own) on the bundled
    solver, else tonguepipe.family's default for the backend (FEBio has only its own path)."""
    from tonguepipe.family import default_strategy

    if strategy is not None:
        return strategy.value
    if default is not None and backend == Backend.bundled:
        return default
    return default_strategy(backend.value)


#: --strategy's help (study create, study run, validate mesh, reproduce run)
STRATEGY_HELP = ("how the bundled solver solves the runs: exact (FEBio's path, every run on its own), fast "
                 "(the solver's fast strategy, each run on its own), family (runs solved together: each one "
                 "continued from the nearest solved run to the deck's own tolerances)")


class Cluster(StrEnum):
    local = "local"
    slurm = "slurm"


Design = Enum("Design", {n: n for n in ("D1", "D2", "test", "D3", "D4", "D5", "single", "hydrostat",
                                           "abd-el-malek", "halle", "styloglossus", "meshval", "levels", "sobol",
                                           "lhs", "csv")}, type=str)  # noqa: UP042 (functional form: names such as abd-el-malek)


class HullMethod(StrEnum):
    auto = "auto"
    lp = "lp"
    facets = "facets"


def builtin_schemes() -> list[str]:
    """The scheme names shipped in templates/schemes/ (the same list as tonguepipe.assign.schemes)."""
    return list(builtin_scheme_files())


def scheme_value(value: str) -> str:
    """A built-in scheme name or an existing scheme file; anything else is a usage error naming the choices."""
    if value in builtin_schemes() or Path(value).is_file():
        return value
    raise typer.BadParameter(f"{value!r} is neither a built-in scheme ({', '.join(builtin_schemes())}) nor a file")


def complete_scheme(incomplete: str) -> list[str]:
    return [n for n in builtin_schemes() if n.startswith(incomplete)]


SCHEME_HELP = "control scheme: " + ", ".join(builtin_schemes()) + ", or a scheme .toml file"


def scheme_option(help_tail: str):
    """The ``--scheme`` option (default ``symmetric``), checked and completed: one declaration for `assign` and
    `study create`; ``help_tail`` is what the option means to that command."""
    return typer.Option("symmetric", "--scheme", parser=scheme_value, autocompletion=complete_scheme,
                        help=SCHEME_HELP + help_tail)
