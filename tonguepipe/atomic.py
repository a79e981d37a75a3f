"""Atomic file writes, for every stage: a file is either the old one or the whole new one, never half.

A temporary file is written in the target's folder (same file system, same suffix so that writers that
infer the format from it still work) and moved over the target with ``os.replace``; on any failure it is
removed. ``durable=True`` also fsyncs the data before the move, for completion markers that must survive
a machine dying right after the call. :func:`atomic_folder` does the same for a folder written whole (a
model folder): it is the old one, none, or the whole new one; :func:`atomic_files` for a file and the files
it names that its writer makes beside it (an XDMF and its HDF5). Every temporary is a hidden name beginning
with ``.<target's name>.``, which is how the stages that clean up after a kill find them.
(The solver, which imports nothing from tonguepipe, has its own few lines for its log and plot files.)
"""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path


@contextmanager
def atomic_path(target: str | os.PathLike) -> Iterator[Path]:
    """Yield a temp path beside ``target`` (same suffix); when the block ends normally it replaces ``target``."""
    target = Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=target.suffix or ".tmp", dir=target.parent)
    os.close(fd)
    tmp_path = Path(tmp)
    # mkstemp makes 0600 files; give the result the usual umask-based mode of a new file.
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp_path, 0o666 & ~umask)
    try:
        yield tmp_path
        os.replace(tmp_path, target)
    finally:
        if tmp_path.exists():
            tmp_path.unlink()


@contextmanager
def atomic_folder(target: str | os.PathLike) -> Iterator[Path]:
    """Yield an empty temp folder beside ``target``; when the block ends normally it takes ``target``'s place.

    A folder cannot replace another in one step: an old ``target`` is removed just before the move, so a
    kill in between leaves no folder (which its writer makes again), never a half-written one."""
    target = Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent))
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o777 & ~umask)   # mkdtemp makes 0700
    try:
        yield tmp
        if target.is_symlink() or target.is_file():
            target.unlink()
        elif target.exists():
            shutil.rmtree(target)
        os.replace(tmp, target)
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)


def atomic_files(target: str | os.PathLike, write: Callable[[Path], None]) -> list[Path]:
    """``write(path)`` writes ``target`` under the name ``path`` in an empty temp folder beside it, with
    whatever files it names there too (an XDMF's HDF5); then each moves into ``target``'s folder, ``target``
    last, so a reader that finds it finds the files it names. Returns the paths moved, ``target`` last."""
    target = Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{target.name}.", dir=target.parent))
    try:
        write(tmp / target.name)
        umask = os.umask(0)
        os.umask(umask)
        files = sorted(tmp.iterdir(), key=lambda f: f.name == target.name)
        for f in files:
            os.chmod(f, 0o666 & ~umask)   # the usual mode of a new file, whatever the writer made
            os.replace(f, target.parent / f.name)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return [target.parent / f.name for f in files]


def atomic_write_bytes(path: str | os.PathLike, data: bytes, *, durable: bool = False) -> Path:
    """Write ``data`` to ``path`` atomically (and fsync'ed first if ``durable``)."""
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as fh:
            fh.write(data)
            if durable:
                fh.flush()
                os.fsync(fh.fileno())
    return Path(path)


def atomic_write_text(path: str | os.PathLike, text: str, *, encoding: str = "utf-8", durable: bool = False) -> Path:
    """Write ``text`` to ``path`` atomically, newlines as given (no platform translation)."""
    return atomic_write_bytes(path, text.encode(encoding), durable=durable)
