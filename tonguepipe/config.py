"""Paths and settings shared by the stages."""

from __future__ import annotations

import os
from importlib.resources import files
from importlib.resources.abc import Traversable
from pathlib import Path

#: Where outputs land unless a command is told otherwise (git-ignored).
RUNS_DIR = Path(os.environ.get("TONGUEPIPE_RUNS", "runs"))
#: The package that holds the small hand-edited .feb pieces and the built-in schemes: the checkout's top-level
#: templates/ folder, mapped into the package by pyproject.toml (``package-dir``), so a wheel ships it.
TEMPLATES_PACKAGE = "tonguepipe.templates"
#: Its subfolder of built-in control schemes (``<name>.toml``).
SCHEMES_FOLDER = "schemes"


def templates() -> Traversable:
    """The templates folder, found through importlib.resources (a checkout, an editable install or a wheel)."""
    return files(TEMPLATES_PACKAGE)


def builtin_scheme_files() -> dict[str, Traversable]:
    """The built-in control schemes shipped with the package: name -> its TOML file, sorted by name."""
    folder = templates() / SCHEMES_FOLDER
    found = [f for f in folder.iterdir() if f.is_file() and f.name.endswith(".toml")] if folder.is_dir() else []
    return {f.name[: -len(".toml")]: f for f in sorted(found, key=lambda f: f.name)}


def study_path(name_or_path: str | os.PathLike) -> Path:
    """A study's folder: a bare name means ``RUNS_DIR/<name>``; anything with a folder in it (``runs/d1``,
    ``./d1``, an absolute path) or an existing folder is taken as the path itself."""
    p = Path(name_or_path)
    if p.is_dir() or p.is_absolute() or len(p.parts) > 1 or str(name_or_path).startswith("."):
        return p
    return RUNS_DIR / p
