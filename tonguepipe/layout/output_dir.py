"""Where the exports write.

An output folder that one command owns (`viewer build`, `export viewer`, `export vtu --out`), as
`study create` owns a study folder: the command writes its files only into a new or empty folder, or one
holding its marker file (written first, so a folder it was killed in is still its own). A folder that
holds anything else is refused before a file is written: same-named files of someone else (an
``index.html``, a ``<study>.xml``) are never replaced.

An output file (`export picture --out`): new or a regular file, never one of the command's inputs. Files
are written through a temporary file and a rename (``tonguepipe.atomic``), and a rename replaces whatever
the name held, a device node or a link included: hence the check first. (The solver, which imports nothing
of tonguepipe, has its own: ``tonguepipe.solver.outputs``.)
"""

from __future__ import annotations

import os
import stat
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


def check_output_file(path: str | os.PathLike, *inputs: str | os.PathLike, option: str = "--out") -> Path:
    """``path`` if a command may write it: absent or a regular file (not a link, folder or device), and none
    of ``inputs``; else InputFileError."""
    path = Path(path)
    try:
        mode = os.lstat(path).st_mode
    except OSError:
        mode = None
    if mode is not None and not stat.S_ISREG(mode):
        what = "a symbolic link" if stat.S_ISLNK(mode) else "a folder" if stat.S_ISDIR(mode) else "not a regular file"
        raise InputFileError(f"{option} {path}: is {what}; give the name of a file to write")
    for src in inputs:
        try:
            same = mode is not None and os.path.samefile(path, src)
        except OSError:
            same = False
        if same or os.path.abspath(path) == os.path.abspath(src):
            raise InputFileError(f"{option} {path}: is the input {src}; give another name")
    return path
