"""Sparse linear solver of the bundled solver: ``LinearSolver(kind).factor(K)`` then ``.solve(rhs)``.

Kinds (docs/design/numerics.md §1):
* ``pardiso``: MKL Pardiso through ctypes (:mod:`.pardiso`). The sparsity pattern is analysed once (phase
  11) and every later ``factor`` with the same pattern does only the numeric factorisation (phase 22).
  Symmetric K: Cholesky (mtype 2) first, symmetric indefinite LDLᵀ (mtype −2, FEBio's choice) from the
  first K that is not positive definite on; the input goes in as 3×3 node blocks (BSR, iparm[36] = 3)
  when the equations' nodes are known (``node_of_eq``). Unsymmetric K: LU (mtype 11).
* ``superlu``: scipy's SuperLU (fine below ~30k dofs).
* ``amg``: pyamg smoothed aggregation (``smooth='energy'``) as a preconditioner of CG (GMRES when unsymmetric),
  relative tolerance ``tol`` (default 1e-10).
* ``auto``: pardiso when MKL loads, else superlu up to 30,000 unknowns, else amg.

Measured on the 46k-node deck (137,526 equations, 134.5 M nonzeros in L, one thread, CPU seconds; see
docs/performance.md): analysis 1.5 s (CSR) / 0.4 s (BSR); numeric factorisation LDLᵀ 15.6 s (CSR), 12.6 s
(BSR), Cholesky 11.4 s (BSR), single-precision Cholesky 5.2 s (BSR); back-substitution 0.5 s double,
0.25 s single.

``single=True`` (the fast strategy) factors in single precision: ``solve`` then refines against the
double-precision K to ``tol`` (``refine_tol``), ``precondition`` applies the raw factor (for Krylov
iterations). ``stats`` counts analyses, factorisations and solves and their seconds.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
from scipy import sparse
from scipy.sparse import linalg as spla

from . import memory

SUPERLU_MAX = 30_000
KINDS = ("auto", "pardiso", "superlu", "amg")


class LinearSolverError(RuntimeError):
    """The factorisation or solve failed (singular matrix, no convergence, missing backend)."""


def pardiso_available() -> bool:
    """True when MKL's mkl_rt loads (the Pardiso backend)."""
    from . import pardiso

    return pardiso.available()


@dataclass
class LinearStats:
    """Counts and seconds (wall) of the linear solver's phases over its life."""

    analyses: int = 0                 # symbolic analyses (orderings) of a sparsity pattern
    factorisations: int = 0           # numeric factorisations that succeeded
    failed_factorisations: int = 0    # numeric factorisations that failed (singular, backend error)
    solves: int = 0                   # back-substitutions
    analyse_s: float = 0.0            # wall seconds in the analyses
    factor_s: float = 0.0             # wall seconds in the factorisations
    solve_s: float = 0.0              # wall seconds in the back-substitutions
    refine_steps: int = 0             # mixed-precision iterative-refinement steps
    mtypes: list = field(default_factory=list)  # the matrix types factorised, in order (Pardiso's mtype)

    def as_dict(self) -> dict:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


@dataclass
class PardisoOptions:
    """How the Pardiso backend factors a symmetric K.

    ``cholesky_first``: try Cholesky (mtype 2) and switch to LDLᵀ (mtype −2) for good when a K is not
    positive definite (Pardiso error −4, found during the factorisation). ``blocks``: 3×3 node-block (BSR)
    input when the nodes of the equations are known. ``single``: single-precision factor. ``ordering``:
    iparm[1] (2 = METIS, 3 = parallel METIS, 0 = minimum degree). ``iparm``: raw overrides (0-based index).
    """

    cholesky_first: bool = True
    blocks: bool = True
    single: bool = False
    ordering: int = 2
    iparm: dict = field(default_factory=dict)
    memory_limit: float | None = None     # bytes; the factorisation is refused (InsufficientMemory) above


class LinearSolver:
    """Factor once, solve many times (BFGS re-uses one factorisation for several right-hand sides).

    ``node_of_eq`` (n,) gives the node of each equation (node-major, non-decreasing): with it, Pardiso
    gets 3×3 node blocks. Successive ``factor`` calls with the same sparsity pattern reuse the analysis.
    """

    def __init__(self, kind: str = "auto", *, symmetric: bool = True, tol: float = 1e-10,
                 node_of_eq: np.ndarray | None = None, options: PardisoOptions | None = None,
                 refine_tol: float = 1e-12, max_refine: int = 30):
        if kind not in KINDS:
            raise ValueError(f"unknown linear solver {kind!r} ({', '.join(KINDS)})")
        self.requested = kind
        self.symmetric = symmetric
        self.tol = tol
        self.kind = kind
        self.node_of_eq = None if node_of_eq is None else np.asarray(node_of_eq, dtype=np.int64)
        self.options = options or PardisoOptions()
        self.refine_tol = refine_tol
        self.max_refine = max_refine
        self.stats = LinearStats()
        self._impl = None
        self._pardiso: _PardisoPattern | None = None    # kept across factorisations of one pattern
        self._factored = False
        self._K = None
        self.n = 0

    def _choose(self, n: int) -> str:
        if self.requested != "auto":
            return self.requested
        if pardiso_available():
            return "pardiso"
        return "superlu" if n <= SUPERLU_MAX else "amg"

    @property
    def single(self) -> bool:
        """True when the factor is in single precision (solve refines, precondition does not)."""
        return self.kind == "pardiso" and self._pardiso is not None and self._pardiso.single

    def factor(self, K: sparse.spmatrix, *, symmetric: bool | None = None) -> None:
        """Factor K (n, n); ``symmetric`` overrides the constructor's flag for this matrix."""
        if not sparse.isspmatrix_csr(K):
            K = sparse.csr_matrix(K)
        sym = self.symmetric if symmetric is None else symmetric
        self.n = K.shape[0]
        self.kind = self._choose(self.n)
        self._factored = False
        self._K = K
        if self.n == 0:
            self._factored = True
            self._impl = None
            return
        t0 = time.perf_counter()
        try:
            if self.kind == "pardiso":
                if self._pardiso is None or not self._pardiso.matches(K, sym):
                    self.release()
                    self._pardiso = _PardisoPattern(K, sym, self.node_of_eq, self.options, self.stats)
                self._pardiso.factor(K)
                self._impl = self._pardiso
            elif self.kind == "superlu":
                self.release()
                self._impl = spla.splu(K.tocsc())
            else:
                self.release()
                self._impl = _AMG(K, sym, self.tol)
        except memory.InsufficientMemory:
            raise
        except (RuntimeError, ValueError) as exc:
            self.stats.failed_factorisations += 1
            raise LinearSolverError(f"factorisation failed ({self.kind}): {exc}") from exc
        finally:
            self.stats.factor_s += time.perf_counter() - t0
        self.stats.factorisations += 1
        self._factored = True

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        """x with K x = rhs (rhs (n,) or (n, k)); a single-precision factor is refined to ``refine_tol``."""
        rhs = np.asarray(rhs, dtype=float)
        if not self._factored:
            raise LinearSolverError("solve called before factor")
        if self.n == 0:
            return np.zeros_like(rhs)
        t0 = time.perf_counter()
        x = self._impl.solve(rhs)
        if self.single:
            x = self._refine(rhs, x)
        self.stats.solve_s += time.perf_counter() - t0
        self.stats.solves += 1
        if not np.all(np.isfinite(x)):
            raise LinearSolverError(f"linear solve ({self.kind}) produced non-finite values")
        return x

    def precondition(self, r: np.ndarray) -> np.ndarray:
        """The factor applied once (no refinement): M⁻¹r, for Krylov iterations on another K."""
        if not self._factored:
            raise LinearSolverError("precondition called before factor")
        if self.n == 0:
            return np.zeros_like(r)
        t0 = time.perf_counter()
        x = np.asarray(self._impl.solve(r), dtype=float)
        self.stats.solve_s += time.perf_counter() - t0
        self.stats.solves += 1
        return x

    def _refine(self, b: np.ndarray, x: np.ndarray) -> np.ndarray:
        """Iterative refinement in double against the factored K (mixed precision)."""
        x = np.asarray(x, dtype=float)
        nb = np.linalg.norm(b)
        if nb == 0:
            return x
        for _ in range(self.max_refine):
            r = b - self._K @ x
            if np.linalg.norm(r) <= self.refine_tol * nb:
                break
            x = x + self._impl.solve(r)
            self.stats.refine_steps += 1
        else:
            if np.linalg.norm(b - self._K @ x) > 1e-6 * nb:
                raise LinearSolverError("mixed-precision refinement did not converge")
        return x

    def release(self) -> None:
        """Free the backend's memory (Pardiso's factor and analysis)."""
        if self._pardiso is not None:
            self._pardiso.free()
        self._pardiso = None
        self._impl = None
        self._factored = False

    def __del__(self):
        try:
            self.release()
        except Exception:
            pass


class _PardisoPattern:
    """One sparsity pattern of K analysed for Pardiso; numeric factorisations of its values.

    Precomputes, once, where every entry of the Pardiso input (upper triangle, CSR or 3×3 BSR) comes from
    in K.data, so a factorisation is a gather plus phase 22.
    """

    def __init__(self, K: sparse.csr_matrix, symmetric: bool, node_of_eq, options: PardisoOptions,
                 stats: LinearStats):
        from . import pardiso

        self._pardiso = pardiso
        self.K_indptr = K.indptr
        self.K_indices = K.indices
        self.n = K.shape[0]
        self.symmetric = symmetric
        self.options = options
        self.single = bool(options.single)
        self.stats = stats
        if not np.diff(K.indptr).all():
            raise ValueError("matrix is singular: it has an empty row")
        self.blocksize = 1
        self.perm = None          # equation -> position in the (padded) Pardiso vector
        if symmetric and options.blocks and node_of_eq is not None and len(node_of_eq) == self.n:
            self._build_bsr(K, np.asarray(node_of_eq, dtype=np.int64))
        else:
            self._build_csr(K, symmetric)
        if symmetric:
            self.mtype = 2 if options.cholesky_first else -2
        else:
            self.mtype = 11
        self._factor_obj = None

    # -------------------------------------------------------------- input layouts
    def _build_csr(self, K, symmetric: bool) -> None:
        n = self.n
        rows = np.repeat(np.arange(n, dtype=np.int64), np.diff(K.indptr))
        cols = K.indices.astype(np.int64)
        keep = cols >= rows if symmetric else np.ones(len(cols), bool)
        src = np.flatnonzero(keep)
        r, c = rows[src], cols[src]
        # Pardiso needs every diagonal entry in the pattern of a symmetric matrix: add structural zeros
        if symmetric:
            has_diag = np.zeros(n, bool)
            has_diag[r[r == c]] = True
            miss = np.flatnonzero(~has_diag)
            if len(miss):
                r = np.concatenate([r, miss])
                c = np.concatenate([c, miss])
                src = np.concatenate([src, np.full(len(miss), -1, np.int64)])
        if len(r) > 1 and np.any((r[1:] == r[:-1]) & (c[1:] <= c[:-1]) | (r[1:] < r[:-1])):
            order = np.lexsort((c, r))        # Pardiso wants sorted column indices in each row
            r, c, src = r[order], c[order], src[order]
        indptr = np.zeros(n + 1, np.int64)
        np.cumsum(np.bincount(r, minlength=n), out=indptr[1:])
        self.A = sparse.csr_matrix((np.zeros(len(src)), c.astype(np.int32), indptr.astype(np.int32)),
                                   shape=(n, n))
        self.src = src
        self.const = np.zeros(len(src))   # value where src == −1
        self.n_pardiso = n

    def _build_bsr(self, K, node_of_eq: np.ndarray) -> None:
        """3×3 blocks per node; a node with fewer than 3 free dofs is padded with identity equations."""
        n = self.n
        nodes, blk = np.unique(node_of_eq, return_inverse=True)
        nb = len(nodes)
        # the component slot of each equation inside its node block (0, 1, 2), in equation order
        first = np.searchsorted(blk, np.arange(nb))
        slot = np.arange(n) - first[blk]
        if slot.max(initial=0) > 2:
            raise ValueError("more than three equations per node")
        self.perm = 3 * blk + slot
        N = 3 * nb
        rows = np.repeat(np.arange(n, dtype=np.int64), np.diff(K.indptr))
        cols = K.indices.astype(np.int64)
        br, bc = blk[rows], blk[cols]
        keep = np.flatnonzero(bc >= br)
        # unique upper block pairs, plus every diagonal block
        keys = np.concatenate([br[keep] * nb + bc[keep], np.arange(nb, dtype=np.int64) * (nb + 1)])
        ublocks = np.unique(keys)
        bi, bj = ublocks // nb, ublocks % nb
        indptr = np.zeros(nb + 1, np.int64)
        np.cumsum(np.bincount(bi, minlength=nb), out=indptr[1:])
        src = np.full(9 * len(ublocks), -1, np.int64)
        pos_block = np.searchsorted(ublocks, br[keep] * nb + bc[keep])
        slot_r, slot_c = slot[rows[keep]], slot[cols[keep]]
        src[9 * pos_block + 3 * slot_r + slot_c] = keep
        const = np.zeros(9 * len(ublocks))
        # identity for the padded (non-existent) components of diagonal blocks
        count = np.bincount(blk, minlength=nb)
        dpos = np.searchsorted(ublocks, np.arange(nb, dtype=np.int64) * (nb + 1))
        for s in range(3):
            pad = np.flatnonzero(count <= s)
            const[9 * dpos[pad] + 4 * s] = 1.0
        self.A = sparse.bsr_matrix((np.zeros((len(ublocks), 3, 3)), bj.astype(np.int32),
                                    indptr.astype(np.int32)), shape=(N, N))
        self.src = src
        self.const = const
        self.blocksize = 3
        self.n_pardiso = N

    def matches(self, K, symmetric: bool) -> bool:
        if symmetric != self.symmetric or K.shape[0] != self.n:
            return False
        if K.indptr is self.K_indptr and K.indices is self.K_indices:
            return True
        return np.array_equal(K.indptr, self.K_indptr) and np.array_equal(K.indices, self.K_indices)

    def values(self, K) -> np.ndarray:
        """The Pardiso input's values gathered from K.data (padding and structural zeros from const)."""
        if not hasattr(self, "_take"):
            neg = np.flatnonzero(self.src < 0)
            self._take = np.where(self.src < 0, 0, self.src)
            self._const_at = (neg, self.const[neg])
            del self.src, self.const       # 60 MB at 46k nodes, not needed again
        out = np.take(K.data, self._take)
        neg, vals = self._const_at
        out[neg] = vals
        return out

    # -------------------------------------------------------------- phases
    def _new_factor(self, data):
        f = self._pardiso.PardisoFactor(self.A, mtype=self.mtype, single=self.single,
                                        blocksize=self.blocksize,
                                        iparm={1: self.options.ordering, **self.options.iparm})
        t0 = time.perf_counter()
        f.analyse(data)
        self.stats.analyse_s += time.perf_counter() - t0
        self.stats.analyses += 1
        self.memory_kib = f.memory_kib()
        self.factor_nnz = f.factor_nnz * self.blocksize ** 2
        try:
            memory.check_factor(self.memory_kib, "Pardiso", self.options.memory_limit)
        except memory.InsufficientMemory:
            f.free()
            raise
        return f

    def factor(self, K) -> None:
        data = self.values(K)
        if self._factor_obj is None:
            self._factor_obj = self._new_factor(data)
        try:
            self._factor_obj.factor(data)
        except self._pardiso.PardisoError:
            if self.mtype == 2:
                # Cholesky failed: K is not positive definite. LDLᵀ from now on (FEBio's mtype), a new
                # analysis. Any error code counts, not only −4: with 3×3 block input MKL 2026.2 returns −4
                # or −13 for the same matrix, at random from one Pardiso handle to the next (iparm[29] comes
                # back with garbage too), and taking −13 for a failed factorisation made the Newton solver
                # cut the time step in some runs only. A real problem (memory, singular K) fails again in
                # LDLᵀ and is raised from there.
                self.stats.failed_factorisations += 1
                self._factor_obj.free()
                self.mtype = -2
                self._factor_obj = self._new_factor(data)
                self._factor_obj.factor(data)
            else:
                raise
        self.stats.mtypes.append(self.mtype)

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        f = self._factor_obj
        if self.perm is None:
            return np.asarray(f.solve(rhs), dtype=float)
        shape = (self.n_pardiso,) + rhs.shape[1:]
        b = np.zeros(shape)
        b[self.perm] = rhs
        x = f.solve(b)
        return np.asarray(x[self.perm], dtype=float)

    def free(self) -> None:
        if self._factor_obj is not None:
            self._factor_obj.free()
            self._factor_obj = None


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
