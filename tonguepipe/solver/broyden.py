"""FEBio's Broyden quasi-Newton strategy (FECore/FEBroydenStrategy.cpp), as a NewtonSolver that differs from the
BFGS one only in how it solves with the updated matrix and how it updates.

With K the last factored stiffness and, per update n, vectors D_n, R_n and ρ_n = 1/(D_n·R_n):
* update after an iteration with direction Δu and line-search step s: q = K⁻¹R1, then for the stored updates
  q ← q + ρ_n (D_n·q)(D_n − R_n); store R = q − Δu, D = −sΔu, ρ = 1/(D·R). FEBio does no cmax test for Broyden;
  the update counter resets at every reformation and an update is refused (a reformation) at max_ups − 1.
* solve K̂ x = b: no update yet: x = K⁻¹b. Otherwise, at the first solve of a time step q = K⁻¹b with all but the
  newest update applied (later solves reuse the q the update left), then x = q + ρ_n1 (D_n1·q)(D_n1 − R_n1).
The update buffer holds ``max_buffer_size`` updates (0: max_ups), cycled when ``cycle_buffer``.
"""

from __future__ import annotations

import numpy as np

from .newton import NewtonSolver


class BroydenSolver(NewtonSolver):
    """NewtonSolver with FEBio's Broyden update (select with ``<qn_method type="Broyden">``)."""

    def _buffer(self) -> int:
        b = int(getattr(self.s, "max_buffer_size", 0) or 0)
        return b if b > 0 else max(int(self.s.max_ups), 1)

    def _reform(self, u, *, want_force: bool = False):
        f = super()._reform(u, want_force=want_force)
        self._nups = 0
        self._D: dict[int, np.ndarray] = {}
        self._Rv: dict[int, np.ndarray] = {}
        self._rho: dict[int, float] = {}
        return f

    def solve_step(self, p):
        self._new_step = True        # FEBio's PreSolveUpdate at QNInit
        return super().solve_step(p)

    def _pre_solve_update(self) -> None:
        self._new_step = True        # and after an augmentation (FENewtonSolver::DoAugmentations)

    # -- the solve with the updated matrix --------------------------------------------------------
    def _solve(self, R: np.ndarray) -> np.ndarray:
        if self._k_bad:
            return np.full_like(R, np.nan)
        nups = getattr(self, "_nups", 0)
        if nups == 0:
            self._new_step = False
            return self._backsolve(R)
        buf = self._buffer()
        n_used = min(nups, buf)
        n0, n1 = 0, n_used - 1
        if nups > buf and self._cycle():
            n0, n1 = nups % buf, (nups - 1) % buf
        if self._new_step:
            q = self._backsolve(R)
            for j in range(n_used - 1):
                q = self._apply(q, (n0 + j) % buf)
            self._q = q
            self._new_step = False
        q = self._q
        rho = self._rho[n1] * float(self._D[n1] @ q)
        return q + rho * (self._D[n1] - self._Rv[n1])

    def _bfgs_update(self, s: float, du: np.ndarray, R0: np.ndarray, R1: np.ndarray) -> bool:
        """The Broyden update (the base class has already refused it at max_ups − 1 updates)."""
        q = self._backsolve(R1)
        buf = self._buffer()
        nups = self._nups
        if nups < buf or self._cycle():
            n_prev = buf - 1 if nups >= buf else nups
            n0 = (nups + 1) % buf if nups >= buf else 0
            n1 = nups % buf if nups >= buf else nups
            for j in range(n_prev):
                q = self._apply(q, (n0 + j) % buf)
            r = q - du
            d = -s * du
            self._Rv[n1], self._D[n1] = r, d
            self._rho[n1] = 1.0 / float(d @ r)
        self._q = q
        self._nups += 1
        self.V.append(None)          # the base class counts updates (and prints them) by len(V)
        self.W.append(None)
        return True

    # -- helpers ---------------------------------------------------------------------------------
    def _cycle(self) -> bool:
        return bool(getattr(self.s, "cycle_buffer", True))

    def _apply(self, q: np.ndarray, n: int) -> np.ndarray:
        g = self._rho[n] * float(self._D[n] @ q)
        return q + g * (self._D[n] - self._Rv[n])

    def _backsolve(self, b: np.ndarray) -> np.ndarray:
        try:
            return np.asarray(self.lin.solve(b), dtype=float).ravel()
        except Exception:   # non-finite output: FEBio's NaN-in-solution case
            return np.full_like(b, np.nan)
