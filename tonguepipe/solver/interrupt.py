"""What ``tonguepipe-solve`` does about the world outside a solve: a wall-time limit, a closed stdout.

The limit raises :class:`SolveAborted`, a BaseException, so that no ``except Exception`` inside the solver
(the linear solver's fallbacks, for one) can swallow it; :func:`tonguepipe.solver.api.solve` catches it,
ends the log with FEBio's E R R O R   T E R M I N A T I O N and the reason, and returns an error-termination
result. A reader that goes away (``tonguepipe-solve ... | head``) only ends the screen echo: the solve goes
on and writes its whole log, so an expensive run is not lost to a pipe.
"""

from __future__ import annotations

import contextlib
import os
import signal
import sys
import threading


class SolveAborted(BaseException):  # noqa: N818 (it is a stop, not an error of the deck)
    """The solve was stopped from outside: the message says why (it goes into the log and the result)."""


def acknowledge() -> None:
    """The stop is being handled: no more alarms (the repeating one of :func:`wall_time_limit`)."""
    if threading.current_thread() is threading.main_thread():
        signal.setitimer(signal.ITIMER_REAL, 0)


@contextlib.contextmanager
def wall_time_limit(seconds: float | None):
    """Raise :class:`SolveAborted` in the main thread once ``seconds`` of wall time have passed.

    The alarm repeats every second after it first rings, so one swallowed by code that catches everything
    (numba's compiler on a cold cache does) is raised again; whoever handles the stop calls
    :func:`acknowledge` first, so the log can still be finished."""
    if not seconds or threading.current_thread() is not threading.main_thread():
        yield
        return

    def ring(signum, frame):
        raise SolveAborted(f"wall-time limit of {seconds:g} s reached")

    old = signal.signal(signal.SIGALRM, ring)
    signal.setitimer(signal.ITIMER_REAL, seconds, 1.0)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


INTERRUPTED = "interrupted"


@contextlib.contextmanager
def ctrl_c_stops_solve():
    """Ctrl-C (SIGINT) stops the solve as the wall-time limit does: :class:`SolveAborted` ("interrupted"), the
    log finished with E R R O R   T E R M I N A T I O N. The stop is raised again every second until it is
    acknowledged, because a KeyboardInterrupt that lands in a ``__del__`` (llvmlite's) is only printed and
    the solve goes on. Yields a dict whose ``"hit"`` says whether it happened."""
    state = {"hit": False}
    if threading.current_thread() is not threading.main_thread():
        yield state
        return

    def ring(signum, frame):
        raise SolveAborted(INTERRUPTED)

    def on_interrupt(signum, frame):
        state["hit"] = True
        signal.signal(signal.SIGALRM, ring)
        signal.setitimer(signal.ITIMER_REAL, 1.0, 1.0)
        raise SolveAborted(INTERRUPTED)

    old = signal.signal(signal.SIGINT, on_interrupt)
    try:
        yield state
    finally:
        signal.signal(signal.SIGINT, old)
        if state["hit"]:
            signal.setitimer(signal.ITIMER_REAL, 0)


class GuardedStdout:
    """sys.stdout for the log echo: once the reader has gone away (``| head``) everything written is
    dropped, instead of a BrokenPipeError traceback in the middle of the solve."""

    def __init__(self, stream):
        self.stream = stream
        self.closed_pipe = False

    def write(self, text: str) -> int:
        if self.closed_pipe:
            return len(text)
        try:
            return self.stream.write(text)
        except BrokenPipeError:
            self.close_pipe()
            return len(text)

    def flush(self) -> None:
        if self.closed_pipe:
            return
        try:
            self.stream.flush()
        except BrokenPipeError:
            self.close_pipe()

    def close_pipe(self) -> None:
        """The reader has gone: drop all later output (stdout now points at /dev/null)."""
        self.closed_pipe = True
        # the interpreter flushes stdout once more at exit: point the descriptor at /dev/null so that last
        # flush cannot fail either (the recipe of the Python documentation for SIGPIPE)
        with contextlib.suppress(OSError, ValueError):
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, self.stream.fileno())
            os.close(devnull)

    def __getattr__(self, name):
        return getattr(self.stream, name)


@contextlib.contextmanager
def guarded_stdout():
    """Replace sys.stdout by a :class:`GuardedStdout` for the duration; yields the guard."""
    old = sys.stdout
    guard = GuardedStdout(old)
    sys.stdout = guard
    try:
        yield guard
    finally:
        sys.stdout = old
