"""Run a solver executable in a work folder with a timeout, killing its whole process group on expiry."""

from __future__ import annotations

import os
import signal
import subprocess
import threading
import time
from pathlib import Path

from .base import SolverRun

_running: set[int] = set()  # process groups of the solvers this process is running now
_guard = threading.Lock()
PR_SET_PDEATHSIG = 1


def _prctl():
    """libc's prctl, looked up once (before any fork: nothing is loaded in a child between fork and exec)."""
    try:
        import ctypes

        return ctypes.CDLL(None, use_errno=True).prctl
    except (OSError, AttributeError):
        return None


_PRCTL = _prctl() if os.uname().sysname == "Linux" else None


def set_parent_death_signal() -> None:
    """Have the kernel SIGKILL this process when the thread that started it dies (Linux; no-op elsewhere):
    a solver or pool worker then never outlives a killed dispatcher, whatever it is doing."""
    if _PRCTL is not None:
        _PRCTL(PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0)


def kill_running() -> None:
    """SIGKILL every solver process group this process started and has not reaped (a dying worker's last act)."""
    with _guard:
        groups = list(_running)
    for pgid in groups:
        try:
            os.killpg(pgid, signal.SIGKILL)
        except OSError:
            pass


def run_process(cmd: list[str], *, cwd: Path, log: Path, timeout: float | None, env: dict) -> SolverRun:
    """Run ``cmd`` in ``cwd``; stdout/stderr go to ``<log>.out`` (FEBio's -silent hides input errors there)."""
    out = log.with_name(log.name + ".out")
    t0 = time.perf_counter()
    with open(out, "wb") as fh:
        # the solver dies with this process (kill -9 of a worker or of `study run`), not only on a timeout
        proc = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=fh, stderr=subprocess.STDOUT,
                                start_new_session=True, preexec_fn=set_parent_death_signal)
        with _guard:
            _running.add(proc.pid)
        try:
            rc = proc.wait(timeout=timeout)
            timed_out = False
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            rc = proc.wait()
            timed_out = True
        finally:
            with _guard:
                _running.discard(proc.pid)
    wall = time.perf_counter() - t0
    tail = out.read_text(errors="replace")[-400:].strip() if out.exists() else ""
    if out.exists() and out.stat().st_size == 0:
        out.unlink()
    return SolverRun(log=log, returncode=rc, wall_time=wall, timed_out=timed_out,
                     message=tail.splitlines()[-1] if tail else "")
