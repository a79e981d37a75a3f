"""The numba options of every point law and element kernel (one place).

``cache=True``; no fastmath (FEBio parity: F is formed in FEBio's floating-point order); numpy's error
model (0/0 gives NaN as in C++, e.g. FEBio's c3 = 0 rule). ``VI``/``VJ`` are FEBio's Voigt index pairs
[xx, yy, zz, xy, yz, xz] and ``kd`` the Kronecker delta, for the Voigt-form tangents D (6×6).
"""

from __future__ import annotations

import numpy as np
from numba import njit

JIT = {"cache": True, "error_model": "numpy"}

VI = np.array([0, 1, 2, 0, 1, 0], dtype=np.int64)
VJ = np.array([0, 1, 2, 1, 2, 2], dtype=np.int64)


@njit(**JIT)
def kd(i, j):
    return 1.0 if i == j else 0.0


@njit(**JIT)
def sym3(A, a00, a11, a22, a01, a02, a12):
    """Fill the symmetric 3×3 A from its six components."""
    A[0, 0] = a00
    A[1, 1] = a11
    A[2, 2] = a22
    A[0, 1] = A[1, 0] = a01
    A[0, 2] = A[2, 0] = a02
    A[1, 2] = A[2, 1] = a12


def drop_stale_caches(dispatchers, sources) -> None:
    """Delete numba's cached machine code of ``dispatchers`` when any file in ``sources`` changed.

    numba caches a kernel with the point laws it calls compiled into it, but keys that cache on the kernel's
    own source file only: after an edit of a law in ``materials/`` the element kernels would run the old law.
    A stamp of all the sources beside each cache folder catches that (best effort: a read-only or unusual
    cache location is left alone).
    """
    import hashlib
    from pathlib import Path

    digest = hashlib.sha1()
    for src in sorted(str(s) for s in sources):
        digest.update(Path(src).read_bytes())
    stamp_text = digest.hexdigest()
    folders = {}
    for d in dispatchers:
        try:
            folder = Path(d._cache._cache_path)
        except AttributeError:
            continue
        folders.setdefault(folder, set()).add(d.py_func.__module__.rsplit(".", 1)[-1])
    for folder, modules in folders.items():
        stamp = folder / "tonguepipe-kernel-sources.sha1"
        try:
            if stamp.exists() and stamp.read_text() == stamp_text:
                continue
            for f in folder.glob("*.nb[ic]"):
                if f.name.split(".", 1)[0] in modules:
                    f.unlink(missing_ok=True)
            folder.mkdir(parents=True, exist_ok=True)
            stamp.write_text(stamp_text)
        except OSError:
            pass
