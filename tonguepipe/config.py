"""Paths and settings shared by the stages."""

from __future__ import annotations

import os
from pathlib import Path

#: Where outputs land unless a command is told otherwise (git-ignored).
RUNS_DIR = Path(os.environ.get("TONGUEPIPE_RUNS", "runs"))
#: The folder of small hand-edited .feb pieces.
TEMPLATES_DIR = Path(__file__).resolve().parent.parent / "templates"


def study_path(name_or_path: str | os.PathLike) -> Path:
    """A study's folder: a bare name means ``RUNS_DIR/<name>``; anything with a folder in it (``runs/d1``,
    ``./d1``, an absolute path) or an existing folder is taken as the path itself."""
    p = Path(name_or_path)
    if p.is_dir() or p.is_absolute() or len(p.parts) > 1 or str(name_or_path).startswith("."):
        return p
    return RUNS_DIR / p
