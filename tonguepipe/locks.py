"""Advisory locks on files (``flock``): one writer per study, one solver per run.

:func:`hold` takes an exclusive, non-blocking ``flock`` on a lock file and writes who holds it (pid,
host, command, since when) into it; a second taker gets :class:`~tonguepipe.errors.BusyError` saying
"busy: held by pid N ...". The kernel drops the lock when its holder exits, however it exits (kill -9
included), so a lock is never stale; the file itself stays and is reused. Locks are per open file, so
two threads of one process exclude each other too, but a process that already holds a path may take it
again (nested calls, e.g. `study run` holding the study while it harvests).

A lock file is opened without following a symbolic link (``O_NOFOLLOW``) and must be a regular file: a link
planted as ``.lock`` would otherwise have its target truncated and overwritten (issue 26).
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import os
import socket
import stat
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path

from tonguepipe.errors import BusyError, InputFileError

_held: dict[str, int] = {}  # lock path -> nesting depth, in this process
_guard = threading.Lock()


def holder(path: Path) -> str:
    """What a lock file says about its last holder ('' if nothing)."""
    try:
        return Path(path).read_text(errors="replace").strip()
    except OSError:
        return ""


def held_here(path: str | os.PathLike) -> bool:
    """Whether this process holds the lock ``path`` now."""
    with _guard:
        return str(Path(path).resolve()) in _held


@contextlib.contextmanager
def hold(path: str | os.PathLike, what: str) -> Iterator[None]:
    """Hold the exclusive lock ``path`` for the block; BusyError('<what> is busy: held by ...') if taken."""
    path = Path(path)
    key = str(path.resolve())
    with _guard:
        if key in _held:
            _held[key] += 1
            nested = True
        else:
            nested = False
    if nested:
        try:
            yield
        finally:
            with _guard:
                _held[key] -= 1
        return
    fd = open_lock_file(path)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            who = holder(path) or "another process"
            raise BusyError(f"{what} is busy: held by {who}") from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{describe_self()}\n".encode(), 0)
        with _guard:
            _held[key] = 1
        try:
            yield
        finally:
            with _guard:
                _held.pop(key, None)
    finally:
        os.close(fd)  # releases the flock


def open_lock_file(path: Path) -> int:
    """Open (creating) a lock file for writing, never through a symbolic link and only if it is a regular file;
    InputFileError saying what is there instead (a link, a folder, a missing parent folder)."""
    try:
        fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC | os.O_NOFOLLOW | os.O_NONBLOCK, 0o666)
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            raise InputFileError(f"{path}: the lock file is a symbolic link; refused (nothing is followed out "
                                 "of a study)") from None
        if exc.errno in (errno.ENOENT, errno.ENOTDIR):
            raise InputFileError(f"{path.parent}: not a folder (missing, or a file in its place)") from None
        if exc.errno == errno.EISDIR:
            raise InputFileError(f"{path}: the lock file is a folder; refused") from None
        raise
    if not stat.S_ISREG(os.fstat(fd).st_mode):
        os.close(fd)
        raise InputFileError(f"{path}: the lock file is not a regular file; refused")
    return fd


def describe_self() -> str:
    """'pid N on HOST (tonguepipe harvest d1) since 2024-...Z': written into a lock file by its holder."""
    argv = " ".join([Path(sys.argv[0]).name, *sys.argv[1:]])[:200] if sys.argv and sys.argv[0] else "python"
    since = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())
    return f"pid {os.getpid()} on {socket.gethostname()} ({argv}) since {since}"
