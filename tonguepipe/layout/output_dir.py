"""An output folder that one command owns (`viewer build`, `export viewer`, `export vtu --out`), as
`study create` owns a study folder: the command writes its files only into a new or empty folder, or one
holding its marker file (written first, so a folder it was killed in is still its own). A folder that
holds anything else is refused before a file is written: same-named files of someone else (an
``index.html``, a ``<study>.xml``) are never replaced.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path

from tonguepipe.atomic import atomic_write_text
from tonguepipe.errors import InputFileError


def claim_output_dir(folder: str | os.PathLike, marker: str, command: str,
                     legacy: Callable[[Path], bool] | None = None) -> Path:
    """Make ``folder`` (if new) the output folder of ``command`` and mark it with ``marker``; InputFileError,
    with nothing changed, if it exists and is not a folder, or holds files without the marker (unless
    ``legacy(folder)`` recognises what an earlier version of the command wrote there)."""
    folder = Path(folder)
    mark = folder / marker
    if folder.exists() and not folder.is_dir():
        raise InputFileError(f"{folder} exists and is not a folder: give a new or empty folder")
    if folder.is_dir() and not mark.is_file():
        names = sorted(p.name for p in folder.iterdir())
        if names and not (legacy is not None and legacy(folder)):
            shown = ", ".join(names[:3]) + (f" and {len(names) - 3} more" if len(names) > 3 else "")
            raise InputFileError(f"{folder} holds files `tonguepipe {command}` did not write ({shown}): give a new or "
                                 "empty folder; nothing there was changed")
    folder.mkdir(parents=True, exist_ok=True)
    if not mark.is_file():
        atomic_write_text(mark, f"written by `tonguepipe {command}`, which replaces its own files here\n")
    return folder
