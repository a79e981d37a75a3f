"""FEBio's augmented Lagrangian on the pressure of the three-field element (FE3FieldElasticSolidDomain with
``<laugon>1</laugon>`` in a ``three-field-solid`` SolidDomain): each element carries a multiplier L that
enforces the constraint h(J̄) = ln J̄ = 0 beyond what the penalty U(J̄) of the bulk modulus k does.

* element pressure p̄ = L h′(J̄) + U′(J̄) = L/J̄ + U′(J̄), dilatational stiffness (U″(J̄) + L h″(J̄))/V =
  (U″(J̄) − L/J̄²)/V (FEUncoupledMaterial's h = ln J whatever the pressure model);
* augmentation (after a converged iteration, FE3FieldElasticSolidDomain::Augment): L0 = |L|, L1 = |L + k h(J̄)|
  over the domain's elements, change = |(L1 − L0)/L1| (0 when L1 ≤ 1e-10); converged unless change ≥ atol or
  fewer than minaug augmentations were made, and always once maxaug > 0 augmentations were made; if not
  converged, L += k h(J̄).

L starts at 0 and is kept over the time steps and analysis steps (FEBio never resets it; a retried step
starts again from the multipliers it began with).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class PressureLagrange:
    """The settings and multipliers of one three-field domain (FEBio's parameter names and defaults)."""

    atol: float = 0.01     # augmentation tolerance on the relative change of |L|
    minaug: int = 0        # augmentations at least
    maxaug: int = 0        # augmentations at most (0: no limit)
    mat_id: int = 1        # the domain material's id (the augmentation log line)
    lam: np.ndarray | None = None   # (m,) the element multipliers L (None: all zero, not yet used)

    def multipliers(self, m: int) -> np.ndarray:
        if self.lam is None or len(self.lam) != m:
            self.lam = np.zeros(m)
        return self.lam

    def pressure_terms(self, Jbar: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(L h′(J̄), L h″(J̄)) per element: added to U′(J̄) and U″(J̄)."""
        lam = self.multipliers(len(Jbar))
        return lam / Jbar, -lam / (Jbar * Jbar)

    def augment(self, naug: int, Jbar: np.ndarray, k: float) -> tuple[bool, str]:
        """One augmentation at the element volume ratios J̄: (converged, FEBio's log lines)."""
        lam = self.multipliers(len(Jbar))
        new = lam + k * np.log(Jbar)
        L0, L1 = float(np.sqrt(lam @ lam)), float(np.sqrt(new @ new))
        change = abs((L1 - L0) / L1) if abs(L1) > 1e-10 else 0.0
        text = (f" material {self.mat_id}\n"
                "                        CURRENT         CHANGE        REQUIRED\n"
                f"   pressure norm : {L1:15e}{change:15e}{self.atol:15e}\n")
        conv = not (change >= self.atol or self.minaug > naug)
        if self.maxaug > 0 and self.maxaug <= naug:
            conv = True
        if not conv:
            self.lam = new
        return conv, text
