"""Switch costs: what switching each control on has cost so far in a study, the family strategy's tie-break
between equally near starts (issue 12; :meth:`tonguepipe.family.basis.SolvedRuns.nearest`)."""

from __future__ import annotations

import numpy as np


class SwitchCosts:
    """What switching each control on has cost so far in a study: the mean wall time of the runs that
    switched that control alone on (from a solved run, or from zero for its single-control run).

    It breaks ties between equally near starts. In D1 every run has one start per active muscle, all one
    switch and 0.35 MPa away, and which muscle is switched on matters: on the 46k phantom model switching GG
    or SL on cost several times what switching SG on did (docs/performance.md, "Which of the equally near
    starts")."""

    def __init__(self, n_controls: int):
        self.total = np.zeros(n_controls)
        self.count = np.zeros(n_controls, dtype=int)

    def note(self, switched_on: np.ndarray, seconds: float) -> None:
        """Count ``seconds`` against the one control switched on (runs that switched several: not used)."""
        on = np.flatnonzero(switched_on)
        if on.size == 1 and np.isfinite(seconds):
            self.total[on[0]] += seconds
            self.count[on[0]] += 1

    def known(self) -> bool:
        return bool(self.count.any())

    def estimate(self, switched_on: np.ndarray) -> float:
        """Expected cost of switching these controls on: the sum of their means (a control never seen
        switched on counts as the median of the others)."""
        seen = self.count > 0
        mean = np.where(seen, self.total / np.maximum(self.count, 1), 0.0)
        unknown = float(np.median(mean[seen])) if seen.any() else 0.0
        return float(np.where(seen, mean, unknown)[np.asarray(switched_on, dtype=bool)].sum())
