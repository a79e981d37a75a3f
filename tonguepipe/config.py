"""Paths and settings shared by the stages."""

from __future__ import annotations

import os
from pathlib import Path

#: Where outputs land unless a command is told otherwise (git-ignored).
RUNS_DIR = Path(os.environ.get("TONGUEPIPE_RUNS", "runs"))
#: The folder of small hand-edited .feb pieces.
TEMPLATES_DIR = Path(__file__).resolve().parent.parent / "templates"


def study_path(name_or_path: str | os.PathLike) -> Path:
    """A study's folder: the argument itself if it is an existing folder, else ``RUNS_DIR/<name>``."""
    p = Path(name_or_path)
    if p.is_dir():
        return p
    return RUNS_DIR / p
