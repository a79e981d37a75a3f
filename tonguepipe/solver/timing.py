"""Where a solve's time goes: seconds and call counts per phase, cheap enough to be always on.

    t = Timings()
    with t("assembly"):
        ...
    t.seconds["assembly"], t.calls["assembly"]

Phases used by the solver (``SolveResult.timings``, the log's timing block, the benchmarks):
``read`` (deck reading and model set-up), ``setup`` (mechanics: reference gradients, sparsity pattern),
``stiffness`` (tangent + force assembly at a reformation), ``residual`` (internal force evaluations),
``analyse`` (Pardiso ordering + symbolic factorisation), ``factor`` (numeric factorisation),
``solve`` (back-substitutions, with their refinement), ``records`` (logfile data records), ``log`` (the
end-of-run statistics and the timing block).
"""

from __future__ import annotations

import time
from contextlib import contextmanager


class Timings:
    """Accumulated wall seconds and calls per named phase."""

    def __init__(self):
        self.seconds: dict[str, float] = {}
        self.calls: dict[str, int] = {}

    @contextmanager
    def __call__(self, name: str):
        t0 = time.perf_counter()
        try:
            yield
        finally:
            self.add(name, time.perf_counter() - t0)

    def add(self, name: str, seconds: float, calls: int = 1) -> None:
        self.seconds[name] = self.seconds.get(name, 0.0) + seconds
        self.calls[name] = self.calls.get(name, 0) + calls

    def as_dict(self) -> dict:
        return {k: {"s": round(v, 4), "calls": self.calls.get(k, 0)} for k, v in self.seconds.items()}

    def table(self, total: float | None = None) -> str:
        """One line per phase, largest first (for logs and benchmark output)."""
        rows = sorted(self.seconds.items(), key=lambda kv: -kv[1])
        out = []
        for k, v in rows:
            share = f" {100 * v / total:5.1f} %" if total else ""
            out.append(f"{k:12s} {v:9.2f} s{share}  ({self.calls.get(k, 0)} calls)")
        return "\n".join(out)
