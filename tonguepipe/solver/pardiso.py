"""MKL Pardiso through ctypes on the ``mkl_rt`` the environment installs (the ``mkl`` wheel).

pypardiso repeats the ordering and symbolic analysis (phase 12) at every factorisation and copies the
matrix at every solve; this wrapper keeps the analysis (phase 11) of one sparsity pattern and redoes only
the numeric factorisation (phase 22) when the values change, as a Newton solver needs. FEBio's wrapper
(``NumCore/PardisoSolver.cpp``) runs phase 11 before every phase 22: the ordering depends only on the
pattern (METIS is deterministic), so analysing once gives the same factor, bit for bit.

``PardisoFactor(A_upper, mtype=-2, iparm={...})``: A_upper is the CSR upper triangle (symmetric mtypes)
or the whole matrix (mtype 11); ``refactor(data)`` takes new values on the same pattern;
``solve(b)`` back-substitutes. ``single=True`` factors in single precision (iparm[27] = 1): half the
memory and about half the flops; the caller refines the answer (see linsolve.refined_solve).
"""

from __future__ import annotations

import ctypes
import glob
import os
import sys
import threading

import numpy as np

_LIB = None
_LOCK = threading.Lock()

# iparm indices (0-based, as in MKL's documentation)
IPARM_NAMES = {
    1: "ordering (0 minimum degree, 2 METIS, 3 parallel METIS)",
    3: "preconditioned CGS/CG (10*L + K)",
    7: "max iterative refinement steps",
    9: "pivot perturbation 10^-x",
    10: "scaling",
    12: "weighted matching",
    17: "nnz in factors (out)",
    18: "Mflops of factorisation (out)",
    20: "pivoting (symmetric indefinite)",
    21: "positive eigenvalues (out)",
    22: "negative eigenvalues (out)",
    23: "parallel factorisation control",
    24: "parallel forward/backward solve",
    26: "matrix checker",
    27: "single precision",
    34: "zero-based indexing",
    36: "BSR block size (0 = CSR)",
}


class PardisoError(RuntimeError):
    """MKL Pardiso returned an error code."""

    MESSAGES = {-1: "input inconsistent", -2: "not enough memory", -3: "reordering problem",
                -4: "zero pivot, numerical factorization or iterative refinement problem",
                -5: "unclassified (internal) error", -6: "reordering failed",
                -7: "diagonal matrix is singular", -8: "32-bit integer overflow problem",
                -9: "not enough memory for OOC", -10: "error opening OOC files",
                -11: "read/write error with OOC files", -12: "pardiso_64 called from 32-bit library",
                -13: "not in MKL's error table (seen from a failed Cholesky of block input)"}

    def __init__(self, code: int, phase: int):
        self.code = code
        self.phase = phase
        super().__init__(f"Pardiso error {code} in phase {phase}: {self.MESSAGES.get(code, 'unknown')}")


def mkl_rt_path() -> str | None:
    """The mkl_rt shared library of this environment ($PYPARDISO_MKL_RT wins), or None."""
    env = os.environ.get("TONGUEPIPE_MKL_RT") or os.environ.get("PYPARDISO_MKL_RT")
    if env:
        return env
    for pattern in (f"{sys.prefix}/lib/libmkl_rt.so*", f"{sys.prefix}/lib/libmkl_rt*.dylib",
                    f"{sys.prefix}/Library/bin/mkl_rt*.dll"):
        hits = sorted(glob.glob(pattern), key=len)
        if hits:
            return hits[0]
    from ctypes.util import find_library

    return find_library("mkl_rt")


def library():
    """The loaded mkl_rt (ctypes.CDLL); raises OSError when MKL is not installed."""
    global _LIB
    with _LOCK:
        if _LIB is None:
            path = mkl_rt_path()
            if not path:
                raise OSError("MKL (mkl_rt) not found")
            lib = ctypes.CDLL(path)
            p_int = ctypes.POINTER(ctypes.c_int32)
            lib.pardiso.argtypes = [ctypes.c_void_p, p_int, p_int, p_int, p_int, p_int, ctypes.c_void_p,
                                    ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p, p_int, ctypes.c_void_p,
                                    p_int, ctypes.c_void_p, ctypes.c_void_p, p_int]
            lib.pardiso.restype = None
            lib.pardisoinit.argtypes = [ctypes.c_void_p, p_int, ctypes.c_void_p]
            lib.pardisoinit.restype = None
            lib.MKL_Set_Num_Threads.argtypes = [ctypes.c_int]
            lib.MKL_Get_Max_Threads.restype = ctypes.c_int
            _LIB = lib
    return _LIB


def available() -> bool:
    try:
        library()
    except OSError:
        return False
    return True


def set_threads(n: int) -> None:
    """MKL's thread count for this process (Pardiso's factorisation and solves)."""
    library().MKL_Set_Num_Threads(int(n))


def get_threads() -> int:
    return int(library().MKL_Get_Max_Threads())


class PardisoFactor:
    """One sparsity pattern analysed once; numeric factorisations and solves on it.

    ``A`` is a scipy CSR matrix with sorted indices (the upper triangle for symmetric ``mtype`` 2/−2);
    its pattern is kept (``indptr``/``indices`` as int32, zero-based: iparm[34] = 1) and only ``data``
    may change between factorisations.
    """

    def __init__(self, A, *, mtype: int = -2, iparm: dict[int, int] | None = None, single: bool = False,
                 blocksize: int = 1):
        self.lib = library()
        self.blocksize = int(blocksize)
        self.n = int(A.shape[0]) // self.blocksize
        self.mtype = int(mtype)
        self.single = bool(single)
        self.dtype = np.float32 if single else np.float64
        self.indptr = np.ascontiguousarray(A.indptr, dtype=np.int32)
        self.indices = np.ascontiguousarray(A.indices, dtype=np.int32)
        self.nnz = int(self.indptr[-1]) * self.blocksize ** 2
        self.pt = np.zeros(64, dtype=np.int64)
        self.iparm = np.zeros(64, dtype=np.int32)
        mt = ctypes.c_int32(self.mtype)
        self.lib.pardisoinit(self.pt.ctypes.data, ctypes.byref(mt), self.iparm.ctypes.data)
        self.iparm[0] = 1        # we set the parameters (defaults from pardisoinit)
        self.iparm[34] = 1       # zero-based ia/ja: scipy's arrays go in as they are
        self.iparm[17] = -1      # report nnz(L)
        if single:
            self.iparm[27] = 1
        if self.blocksize > 1:
            self.iparm[36] = self.blocksize
        for k, v in (iparm or {}).items():
            self.iparm[int(k)] = int(v)
        self._data = None
        self.analysed = False
        self.factored = False
        self.n_factorisations = 0
        self.n_solves = 0

    # ------------------------------------------------------------------ raw call
    def _call(self, phase: int, data=None, b=None, x=None, nrhs: int = 1) -> None:
        err = ctypes.c_int32(0)
        one = ctypes.c_int32(1)
        ph = ctypes.c_int32(phase)
        n = ctypes.c_int32(self.n)
        mt = ctypes.c_int32(self.mtype)
        nr = ctypes.c_int32(nrhs)
        msg = ctypes.c_int32(0)
        self.lib.pardiso(self.pt.ctypes.data, ctypes.byref(one), ctypes.byref(one), ctypes.byref(mt),
                         ctypes.byref(ph), ctypes.byref(n),
                         None if data is None else data.ctypes.data,
                         self.indptr.ctypes.data, self.indices.ctypes.data, None, ctypes.byref(nr),
                         self.iparm.ctypes.data, ctypes.byref(msg),
                         None if b is None else b.ctypes.data, None if x is None else x.ctypes.data,
                         ctypes.byref(err))
        if err.value != 0:
            raise PardisoError(int(err.value), phase)

    # ------------------------------------------------------------------ phases
    def analyse(self, data=None) -> None:
        """Phase 11: fill-reducing ordering and symbolic factorisation (values may be given, unused)."""
        d = np.ascontiguousarray(np.zeros(self.nnz) if data is None else data, dtype=self.dtype)
        self._call(11, d)
        self.analysed = True

    def factor(self, data) -> None:
        """Phase 22: numeric factorisation of the values ``data`` (the pattern's order)."""
        d = np.ascontiguousarray(data, dtype=self.dtype)
        if d.shape != (self.nnz,):
            raise ValueError(f"{d.shape[0]} values for a pattern of {self.nnz}")
        if not self.analysed:
            self._call(11, d)
            self.analysed = True
        self.factored = False
        self._call(22, d)
        self._data = d           # Pardiso's phase 33 refinement reads the matrix values
        self.factored = True
        self.n_factorisations += 1

    def solve(self, b: np.ndarray) -> np.ndarray:
        """Phase 33: x with A x = b (b (n,) or (n, k)), in the factor's precision's arithmetic."""
        if not self.factored:
            raise RuntimeError("solve before factor")
        b = np.asarray(b)
        nrhs = 1 if b.ndim == 1 else b.shape[1]
        bb = np.asfortranarray(b, dtype=self.dtype)
        x = np.empty_like(bb, order="F")
        self._call(33, self._data, bb, x, nrhs)
        self.n_solves += 1
        return np.ascontiguousarray(x)

    @property
    def factor_nnz(self) -> int:
        """Nonzeros of L (iparm[17], after the analysis)."""
        return int(self.iparm[17])

    @property
    def inertia(self) -> tuple[int, int]:
        """(positive, negative) eigenvalue counts of the last symmetric indefinite factorisation."""
        return int(self.iparm[21]), int(self.iparm[22])

    def memory_kib(self) -> dict:
        """Pardiso's own memory report (KiB): peak in analysis, permanent, numeric factorisation + solve."""
        return {"analysis_peak": int(self.iparm[14]), "permanent": int(self.iparm[15]),
                "factor_solve": int(self.iparm[16])}

    def free(self) -> None:
        """Release Pardiso's memory (phase −1)."""
        if self.analysed:
            try:
                self._call(-1)
            except PardisoError:
                pass
        self.analysed = self.factored = False
        self._data = None

    def __del__(self):
        try:
            self.free()
        except Exception:
            pass
