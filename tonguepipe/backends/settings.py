"""How each run of a study is solved: :class:`SolveSettings` (backend, strategy, timeout, threads, outputs).

The part of a study run's settings (:class:`tonguepipe.dispatch.settings.RunSettings`) that travels to the
workers: frozen and picklable, checked once when it is made (a bad value is a :class:`UsageError` naming the
command-line option), and what a worker builds its backend from (:meth:`SolveSettings.backend_options`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from tonguepipe.errors import UsageError

#: The longest --timeout accepted (seconds, 30 days): beyond it the solver's clocks overflow, and no run of
#: a study is meant to take longer (issue 26).
MAX_TIMEOUT = 30 * 86400.0


@dataclass(frozen=True)
class StrategySettings:
    """The bundled solver's strategy (tonguepipe.family.STRATEGIES) and the family strategy's knobs."""

    name: str = "exact"
    predictor: str = "none"   # start guesses along a continuation (tonguepipe.family.basis.PREDICTORS)
    steps: int = 2            # load steps from the nearest solved run's activations to the run's
    steps_kept: int | None = None   # ... where no control switches on or off (None: steps)
    max_ups: int = 30         # BFGS updates before a refactorisation

    def __post_init__(self) -> None:
        from tonguepipe.family import STRATEGIES

        if self.name not in STRATEGIES:
            raise UsageError(f"unknown strategy {self.name!r}; known: {', '.join(STRATEGIES)}")
        if self.predictor != "none":
            from tonguepipe.family.basis import PREDICTORS

            if self.predictor not in PREDICTORS:
                raise UsageError(f"unknown predictor {self.predictor!r}; known: none, {', '.join(PREDICTORS)}")
        kept = 1 if self.steps_kept is None else int(self.steps_kept)
        if int(self.steps) < 1 or int(self.max_ups) < 1 or kept < 1:
            raise UsageError(f"the family strategy needs steps, steps_kept and max_ups >= 1 (got steps {self.steps}, "
                             f"steps_kept {self.steps_kept}, max_ups {self.max_ups})")


@dataclass(frozen=True)
class SolveSettings:
    """What each run is solved with: the backend, its strategy, the limits of one solver attempt (timeout,
    threads) and what the run keeps (the plot file)."""

    backend: str = "bundled"
    strategy: StrategySettings = field(default_factory=StrategySettings)
    timeout: float | None = None     # seconds per solver attempt
    threads: int = 1                 # solver threads per worker
    plot: bool = False               # keep each run's plot file (run.xplt)
    executable: str | None = None    # FEBio's executable (backend febio; None: $TONGUEPIPE_FEBIO, PATH)

    def __post_init__(self) -> None:
        from . import BACKENDS

        if self.backend not in BACKENDS:
            raise UsageError(f"unknown backend {self.backend!r}; known: {', '.join(BACKENDS)}")
        if self.strategy.name != "exact" and self.backend != "bundled":
            raise UsageError(f"--strategy {self.strategy.name} needs the bundled solver (FEBio runs its own "
                             "path): use --backend bundled or --strategy exact")
        t = self.timeout
        if t is not None and not (isinstance(t, int | float) and not isinstance(t, bool) and math.isfinite(t)
                                  and t > 0):
            shown = f"{t:g}" if isinstance(t, int | float) else repr(t)
            raise UsageError(f"--timeout {shown}: must be a positive number of seconds per solver attempt")
        if t is not None and t > MAX_TIMEOUT:
            raise UsageError(f"--timeout {t:g}: at most {MAX_TIMEOUT:g} s (30 days) per solver attempt")
        if int(self.threads) < 1:
            raise UsageError(f"--threads {self.threads}: need at least 1 thread per worker")

    def backend_options(self) -> dict:
        """The keywords of the backend's constructor (tonguepipe.backends.get_backend)."""
        if self.backend == "febio":
            return {"executable": self.executable, "plot": self.plot}
        s = self.strategy
        return {"plot": self.plot, "strategy": s.name, "predictor": s.predictor, "steps": s.steps,
                "steps_kept": s.steps_kept, "max_ups": s.max_ups}
