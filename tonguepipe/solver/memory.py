"""Memory: what a solve will need, what the machine has, and a refusal before the kernel kills the run.

Two checks, both before the big allocations:

* :func:`estimate_model` right after the deck is read, from the model's size alone (nodes, elements,
  equations): the assembly's pattern and scatter maps, the state vectors, and the factor, whose nonzeros
  grow like n_eq^(4/3) for a 3-D mesh under nested dissection (fitted on our tongue meshes: 134.5 M
  nonzeros in L for 137,526 equations, 12.5 M for 21,400). Refuses only when even a 0.6× estimate of the
  factor does not fit.
* :func:`check_factor` after Pardiso's symbolic analysis (0.4 s at 46k nodes), from Pardiso's own report
  of the memory its numeric factorisation will take (iparm[14..16]).

``available_bytes()`` is MemAvailable from /proc/meminfo, bounded by the cgroup's memory.max when set.
"""

from __future__ import annotations

import os
import resource
from dataclasses import dataclass

from .fe_model import FebError

GIB = 1024 ** 3
# nnz(L) ≈ C · n^(4/3), C measured on the DEV and phantom tongue meshes (tet4, METIS ordering)
FACTOR_NNZ_COEFF = 19.0


class InsufficientMemory(FebError):
    """The model needs more memory than the machine has (refused before the solve starts)."""


@dataclass
class MemoryEstimate:
    total: float          # bytes
    factor: float
    assembly: float
    available: float

    def describe(self) -> str:
        return (f"about {self.total / GIB:.1f} GiB (factor {self.factor / GIB:.1f} GiB, assembly "
                f"{self.assembly / GIB:.1f} GiB) but {self.available / GIB:.1f} GiB is available")


def available_bytes() -> float:
    """Memory this process may still take: MemAvailable, bounded by the cgroup limit; inf if unknown."""
    avail = float("inf")
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    avail = float(line.split()[1]) * 1024
                    break
    except OSError:
        pass
    for path in ("/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"):
        try:
            raw = open(path).read().strip()
        except OSError:
            continue
        if raw.isdigit() and int(raw) < 2 ** 60:
            try:
                cur = float(open(path.replace("max", "current").replace("limit_in_bytes", "usage_in_bytes"))
                            .read().strip())
            except (OSError, ValueError):
                cur = 0.0
            avail = min(avail, float(raw) - cur)
    return avail


def release_free_heap() -> None:
    """Give the C heap's free pages back to the OS (glibc malloc_trim; a no-op elsewhere).

    Parsing the 46k-node deck leaves ~400 MB of freed libxml2 memory in the heap, which glibc keeps (and
    numpy's large arrays, mapped separately, never reuse); trimming after reading drops RSS to ~70 MB.
    """
    global _LIBC
    if _LIBC is None:
        try:
            import ctypes

            _LIBC = ctypes.CDLL("libc.so.6")
            _LIBC.malloc_trim.argtypes = [ctypes.c_size_t]
        except (OSError, AttributeError):
            _LIBC = False
    if _LIBC:
        _LIBC.malloc_trim(0)


_LIBC = None


def rss_bytes() -> float:
    """Current resident set size of this process (bytes)."""
    try:
        with open("/proc/self/statm") as fh:
            return float(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError):
        return float(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss) * 1024


def estimate_model(n_nodes: int, n_elements: int, n_equations: int, *, nodes_per_element: int = 4,
                   single: bool = False) -> MemoryEstimate:
    """Peak memory of a solve from the model's size (bytes), before anything is allocated."""
    value = 4 if single else 8
    factor = FACTOR_NNZ_COEFF * n_equations ** (4.0 / 3.0) * value * 1.1      # + Pardiso's work arrays
    dofs = 3 * nodes_per_element
    # scatter map (int32 per element entry), CSR pattern + values of K_ff/K_fp, node-pair maps, vectors
    nnz = 3.0 * 9 * 7 * n_nodes         # ~ 27 nonzeros per dof row (tet meshes: ~14 neighbours + itself)
    assembly = n_elements * dofs * dofs * 4 + nnz * (8 + 4 + 16 + 8) + n_nodes * 3 * 8 * 40
    return MemoryEstimate(factor + assembly, factor, assembly, available_bytes())


def parse_size(text: str) -> float:
    """'2G', '1500M', '4096K' or plain bytes -> bytes (binary units)."""
    t = text.strip().upper().removesuffix("B").removesuffix("I")
    mult = {"K": 1024, "M": 1024 ** 2, "G": GIB, "T": 1024 ** 4}.get(t[-1:], 1)
    num = t[:-1] if t[-1:] in "KMGT" else t
    try:
        value = float(num) * mult
    except ValueError:
        raise ValueError(f"memory limit {text!r}: expected e.g. 2G, 1500M or bytes") from None
    if value <= 0:
        raise ValueError(f"memory limit {text!r} must be positive")
    return value


def memory_limit(limit: float | None = None) -> float | None:
    """The solve's own limit in bytes: ``limit``, else $TONGUEPIPE_SOLVER_MEMORY, else None."""
    if limit is not None:
        return float(limit)
    env = os.environ.get("TONGUEPIPE_SOLVER_MEMORY")
    return parse_size(env) if env else None


def headroom(limit: float | None = None) -> float:
    """Bytes this process may still allocate: the machine's, bounded by the solve's own limit."""
    avail = available_bytes()
    lim = memory_limit(limit)
    if lim is not None:
        avail = min(avail, lim - rss_bytes())
    return avail


def apply_limit(est: MemoryEstimate, limit: float | None) -> None:
    est.available = headroom(limit)


def check_model(est: MemoryEstimate, what: str) -> None:
    """Refuse when even a 0.6× factor estimate plus the assembly cannot fit."""
    if 0.6 * est.factor + est.assembly > est.available:
        raise InsufficientMemory(f"{what}: not enough memory for this model: it needs {est.describe()}; "
                                 "use a coarser mesh or a machine with more memory")


def check_factor(kib: dict, what: str, limit: float | None = None) -> None:
    """Refuse when Pardiso's reported numeric-factorisation memory does not fit (iparm[15] + iparm[16])."""
    need = (kib.get("permanent", 0) + kib.get("factor_solve", 0)) * 1024.0
    avail = headroom(limit)
    if need > avail:
        raise InsufficientMemory(f"{what}: not enough memory for this model: the factorisation needs "
                                 f"{need / GIB:.1f} GiB but {avail / GIB:.1f} GiB is available; "
                                 "use a coarser mesh or a machine with more memory")
