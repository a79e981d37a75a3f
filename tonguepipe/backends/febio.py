"""Real FEBio (febio4, or febio3) as an external program: ``febio4 -i run.feb -o run.log -silent``.

FEBio writes the deck's plot file (``run.xplt``) unless the deck says ``PLOT_NEVER``; it is kept with
``plot=True`` (``study run --plot``) and removed otherwise: the store holds what the pipeline uses."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

from tonguepipe.errors import DispatchError

from .base import SolverRun, thread_env
from .subproc import run_process

SETTING = "TONGUEPIPE_FEBIO"
NAMES = ("febio4", "febio3")


def find_febio(explicit: str | None = None) -> str:
    """The FEBio executable: ``explicit``, else $TONGUEPIPE_FEBIO, else febio4/febio3 on PATH."""
    want = explicit or os.environ.get(SETTING)
    if want:
        path = shutil.which(want) or (want if Path(want).is_file() and os.access(want, os.X_OK) else None)
        if path is None:
            raise DispatchError(f"FEBio binary {want!r} (from {'--febio' if explicit else SETTING}) not found or "
                                "not executable")
        return str(Path(path).resolve())
    for name in NAMES:
        path = shutil.which(name)
        if path:
            return path
    raise DispatchError(f"FEBio not found: no {' or '.join(NAMES)} on PATH; install FEBio or set {SETTING} "
                        "to its executable (or use --backend bundled)")


class FebioBackend:
    """Runs decks with an external FEBio; OMP_NUM_THREADS (and MKL's) set explicitly per run."""

    name = "febio"

    def __init__(self, executable: str | None = None, plot: bool = False):
        self.executable = find_febio(executable)
        self.plot = plot

    def run(self, deck: Path, *, log: Path, timeout: float | None = None, threads: int = 1,
            strategy: str | None = None) -> SolverRun:  # FEBio runs its own path: strategy is ignored
        cmd = [self.executable, "-i", deck.name, "-o", log.name, "-silent"]
        if self.plot:
            cmd[5:5] = ["-p", deck.with_suffix(".xplt").name]
        res = run_process(cmd, cwd=deck.parent, log=log, timeout=timeout, env=thread_env(threads))
        if not self.plot:
            xplt = deck.with_suffix(".xplt")
            if xplt.exists():
                xplt.unlink()  # FEBio writes one by default; the store holds what we use
        return res
