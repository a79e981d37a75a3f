"""What the solver may write: its outputs (the log, the plot file, a Data Record's own ``file=``) are new files
or regular files, never the input deck and never one another.

Every output is written to a temporary file beside it and renamed into place (``logfile``, ``xplt``, ``vtu``);
a rename replaces whatever the name held, so the check comes first: a device node (``-o /dev/null`` as
root), a FIFO, a socket, a folder or a symbolic link at the name is refused, as is the deck itself
(``-i run.feb -o run.feb``), before anything is solved.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

from .fe_model import FebInputError

_KINDS = ((stat.S_ISDIR, "a directory"), (stat.S_ISLNK, "a symbolic link"), (stat.S_ISCHR, "a character device"),
          (stat.S_ISBLK, "a block device"), (stat.S_ISFIFO, "a FIFO"), (stat.S_ISSOCK, "a socket"))


def not_regular(path: str | os.PathLike) -> str | None:
    """What ``path`` is when it exists and is not a regular file ("a character device", ...), else None."""
    try:
        mode = os.lstat(path).st_mode
    except OSError:   # absent (or a parent that is a file: the writer's own error says so)
        return None
    if stat.S_ISREG(mode):
        return None
    return next((what for test, what in _KINDS if test(mode)), "not a regular file")


def _same(a: Path, b: Path) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:   # one of them does not exist yet: compare the names
        return os.path.abspath(a) == os.path.abspath(b)


def check_outputs(deck: str | os.PathLike, outputs: dict[str, str | os.PathLike | None]) -> None:
    """FebInputError unless each output (``{"log file": path, "plot file": path}``, None = not written) may be
    written: a new or regular file, not the deck, not another output."""
    deck = Path(deck)
    seen: dict[Path, str] = {}
    for what, path in outputs.items():
        if path is None:
            continue
        p = Path(path)
        kind = not_regular(p)
        if kind is not None:
            raise FebInputError(f"{what} {p}: is {kind}, not a regular file; give a file name")
        if _same(p, deck):
            raise FebInputError(f"{what} {p}: is the input deck; give another name")
        for q, other in seen.items():
            if _same(p, q):
                raise FebInputError(f"{what} {p}: is also the {other}; give each its own name")
        seen[p] = what


def record_files(model, log: str | os.PathLike | None) -> dict[str, Path]:
    """The separate files of the deck's Data Records (``<node_data file="...">``), where the log writer puts
    them: relative names in the log's folder, else the deck's."""
    base = Path(log).parent if log is not None else Path(model.path).parent
    return {f"data record file {req.file}": base / req.file for req in model.outputs if req.file}
