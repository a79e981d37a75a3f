"""Sparse linear solver of the bundled solver: ``LinearSolver(kind).factor(K)`` then ``.solve(rhs)``.

Kinds (NUMERICS.md Q1):
* ``pardiso``: MKL Pardiso through pypardiso on the upper triangle, symmetric indefinite (mtype −2, safe under
  active stress) for symmetric K, real unsymmetric (mtype 11) otherwise.
* ``superlu``: scipy's SuperLU (fine below ~30k dofs).
* ``amg``: pyamg smoothed aggregation (``smooth='energy'``) as a preconditioner of CG (GMRES when unsymmetric),
  relative tolerance ``tol`` (default 1e-10).
* ``auto``: pardiso when importable, else superlu up to 30,000 unknowns, else amg.
"""

from __future__ import annotations

import numpy as np
from scipy import sparse
from scipy.sparse import linalg as spla

SUPERLU_MAX = 30_000
KINDS = ("auto", "pardiso", "superlu", "amg")


class LinearSolverError(RuntimeError):
    """The factorisation or solve failed (singular matrix, no convergence, missing backend)."""


def pardiso_available() -> bool:
    """True when pypardiso (and MKL) import."""
    try:
        import pypardiso  # noqa: F401
    except Exception:  # MKL load errors are not ImportError on every platform
        return False
    return True


class LinearSolver:
    """Factor once, solve many times (BFGS re-uses one factorisation for several right-hand sides)."""

    def __init__(self, kind: str = "auto", *, symmetric: bool = True, tol: float = 1e-10):
        if kind not in KINDS:
            raise ValueError(f"unknown linear solver {kind!r} ({', '.join(KINDS)})")
        self.requested = kind
        self.symmetric = symmetric
        self.tol = tol
        self.kind = kind
        self._impl = None
        self._factored = False
        self.n = 0

    def _choose(self, n: int) -> str:
        if self.requested != "auto":
            return self.requested
        if pardiso_available():
            return "pardiso"
        return "superlu" if n <= SUPERLU_MAX else "amg"

    def factor(self, K: sparse.spmatrix, *, symmetric: bool | None = None) -> None:
        """Factor K (n, n); ``symmetric`` overrides the constructor's flag for this matrix."""
        K = sparse.csr_matrix(K)
        sym = self.symmetric if symmetric is None else symmetric
        self.n = K.shape[0]
        self.kind = self._choose(self.n)
        self._release()
        self._factored = False
        if self.n == 0:
            self._factored = True
            self._impl = None
            return
        try:
            if self.kind == "pardiso":
                self._impl = _Pardiso(K, sym)
            elif self.kind == "superlu":
                self._impl = spla.splu(K.tocsc())
            else:
                self._impl = _AMG(K, sym, self.tol)
        except (RuntimeError, ValueError) as exc:  # pypardiso raises ValueError for empty rows (singular)
            raise LinearSolverError(f"factorisation failed ({self.kind}): {exc}") from exc
        self._factored = True

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        """x with K x = rhs (rhs (n,) or (n, k))."""
        rhs = np.asarray(rhs, dtype=float)
        if not self._factored:
            raise LinearSolverError("solve called before factor")
        if self.n == 0:
            return np.zeros_like(rhs)
        x = self._impl.solve(rhs)
        if not np.all(np.isfinite(x)):
            raise LinearSolverError(f"linear solve ({self.kind}) produced non-finite values")
        return x

    def _release(self) -> None:
        if isinstance(self._impl, _Pardiso):
            self._impl.free()
        self._impl = None

    def __del__(self):
        try:
            self._release()
        except Exception:
            pass


class _Pardiso:
    def __init__(self, K, symmetric: bool):
        import pypardiso

        self.symmetric = symmetric
        self.solver = pypardiso.PyPardisoSolver(mtype=-2 if symmetric else 11)
        self.solver.set_phase(12)
        self.A = sparse.triu(K, format="csr") if symmetric else K
        self.A.sort_indices()
        self.solver.factorize(self.A)

    def solve(self, rhs):
        return self.solver.solve(self.A, rhs)

    def free(self):
        try:
            self.solver.free_memory(everything=True)
        except Exception:
            pass


class _AMG:
    def __init__(self, K, symmetric: bool, tol: float):
        import pyamg

        self.K = K
        self.symmetric = symmetric
        self.tol = tol
        n = K.shape[0]
        bs = 3 if n % 3 == 0 else 1
        Kb = sparse.bsr_matrix(K, blocksize=(bs, bs)) if bs == 3 else K
        self.ml = pyamg.smoothed_aggregation_solver(Kb, smooth="energy", symmetry="symmetric" if symmetric else "nonsymmetric")
        self.M = self.ml.aspreconditioner()

    def solve(self, rhs):
        if rhs.ndim == 2:
            return np.column_stack([self.solve(r) for r in rhs.T])
        method = spla.cg if self.symmetric else spla.gmres
        x, info = method(self.K, rhs, rtol=self.tol, M=self.M, maxiter=5000)
        if info != 0:
            raise RuntimeError(f"iterative solve did not converge (info {info})")
        return x
