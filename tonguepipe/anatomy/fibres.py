"""Fibre direction interpolation (§3.2.3, Verestóy et al. 1999; docs/design/frame-and-units.md §5).

For a query point p: the control points within ``radius_mm`` (100 voxels = 33 mm); d_i² their squared
distances; d̄² the mean of d_i² over them; α_i = exp(−d_i²/d̄²); v = Σ α_i v_i / Σ α_i. Fibres have no sign,
so each v_i is first flipped to agree with the control vector nearest to p (sign of v_i · v_nearest, + on a
tie); the result is normalised to unit length. With no control point within the radius, the nearest
control vector is returned.

Two implementations with the same maths: a numba kernel (default; one pass over the controls per query,
no temporaries, parallel over queries) and a numpy reference (``method="numpy"``: a cKDTree gives each
query's nearest control point, then the weights are a dense (chunk, n_controls) block per chunk of queries,
a few million entries at a time). Tests check that they agree.
"""

from __future__ import annotations

import warnings

import numpy as np
from scipy.spatial import cKDTree

from tonguepipe.errors import AnatomyError
from tonguepipe.model import FibreField

RADIUS_MM = 100 * 0.33
_BLOCK_ENTRIES = 2_000_000


def interpolate(
    field: FibreField, points_mm, *, radius_mm: float = RADIUS_MM, method: str = "numba"
) -> np.ndarray:
    """Unit fibre directions at ``points_mm``.

    field: control points ``loc`` (n, 3) mm and directions ``dir`` (n, 3) (any non-zero length).
    points_mm: (m, 3) query points, mm, mesh frame. Returns (m, 3) float64 unit vectors.
    method: "numba" (fast kernel) or "numpy" (the vectorised reference).
    """
    if method not in ("numba", "numpy"):
        raise AnatomyError(f"fibre interpolation: unknown method {method!r} (numba or numpy)")
    loc = np.asarray(field.loc, dtype=float).reshape(-1, 3)
    dirs = np.asarray(field.dir, dtype=float).reshape(-1, 3)
    q = np.asarray(points_mm, dtype=float)
    if q.ndim != 2 or q.shape[1] != 3:
        raise AnatomyError(f"fibre interpolation: query points must be (m, 3), got {q.shape}")
    if loc.shape != dirs.shape or len(loc) == 0:
        raise AnatomyError(f"fibre interpolation: {len(loc)} control points and {len(dirs)} directions")
    lengths = np.linalg.norm(dirs, axis=1)
    if not (np.isfinite(loc).all() and np.isfinite(dirs).all()) or (lengths == 0).any():
        raise AnatomyError("fibre interpolation: control vectors must be finite and non-zero")
    units = dirs / lengths[:, None]
    if len(q) == 0:
        return np.zeros((0, 3))

    r2 = radius_mm * radius_mm
    kernel = _kernel() if method == "numba" else None
    if kernel is not None:
        out, nearest = kernel(np.ascontiguousarray(q), loc, dirs, units, r2)
    else:
        _, nearest = cKDTree(loc).query(q)
        # sign[a, b] = orientation of control b relative to control a (+1 on a tie).
        sign = np.where(units @ units.T >= 0, 1.0, -1.0)
        out = np.empty((len(q), 3))
        chunk = max(1, _BLOCK_ENTRIES // len(loc))
        loc_sq = np.einsum("ij,ij->i", loc, loc)
        for start in range(0, len(q), chunk):
            stop = min(start + chunk, len(q))
            out[start:stop] = _interpolate_block(
                q[start:stop], nearest[start:stop], loc, loc_sq, dirs, sign, r2
            )
    norm = np.linalg.norm(out, axis=1)
    # No neighbour within the radius (or the weighted sum cancelled): the nearest control vector.
    fallback = ~(norm > 1e-12)
    out[fallback] = dirs[nearest[fallback]]
    norm[fallback] = lengths[nearest[fallback]]
    return out / norm[:, None]


def _interpolate_block(q, nearest, loc, loc_sq, dirs, sign, r2) -> np.ndarray:
    """Weighted, sign-aligned sums (not normalised) for one block of queries, (b, 3)."""
    d2 = np.einsum("ij,ij->i", q, q)[:, None] + loc_sq[None, :] - 2.0 * (q @ loc.T)
    np.maximum(d2, 0.0, out=d2)  # rounding can make a zero distance slightly negative
    within = d2 <= r2
    count = within.sum(axis=1)
    mean_d2 = np.where(within, d2, 0.0).sum(axis=1) / np.maximum(count, 1)
    # A query on top of its only neighbours has mean 0: all its weights are exp(0) = 1.
    scale = np.where(mean_d2 > 0, mean_d2, 1.0)
    alpha = np.exp(-d2 / scale[:, None]) * within
    weights = alpha * sign[nearest]
    return weights @ dirs


# pip's `tbb` wheel (pulled in by MKL) is older than numba's TBB layer wants; numba then says so on every
# parallel launch and uses its OpenMP/workqueue layer instead, which is what we want anyway.
warnings.filterwarnings("ignore", message="The TBB threading layer requires TBB version")

_KERNEL = None


def _kernel():
    """The numba kernel, compiled on first use (cached on disk); None without numba (numpy path then)."""
    global _KERNEL
    if _KERNEL is None:
        try:
            import numba
        except ImportError:  # pragma: no cover - numba is a dependency; this keeps the maths available
            return None

        @numba.njit(parallel=True, cache=True)
        def kernel(q, loc, dirs, units, r2):  # pragma: no cover - compiled
            m, n = q.shape[0], loc.shape[0]
            out = np.zeros((m, 3))
            nearest = np.zeros(m, np.int64)
            for a in numba.prange(m):
                qx, qy, qz = q[a, 0], q[a, 1], q[a, 2]
                best, best_d2, total, count = 0, np.inf, 0.0, 0
                for b in range(n):
                    d2 = (loc[b, 0] - qx) ** 2 + (loc[b, 1] - qy) ** 2 + (loc[b, 2] - qz) ** 2
                    if d2 < best_d2:
                        best, best_d2 = b, d2
                    if d2 <= r2:
                        total += d2
                        count += 1
                nearest[a] = best
                if count == 0:
                    continue
                mean = total / count
                if mean <= 0.0:
                    mean = 1.0
                rx, ry, rz = units[best, 0], units[best, 1], units[best, 2]
                sx = sy = sz = 0.0
                for b in range(n):
                    d2 = (loc[b, 0] - qx) ** 2 + (loc[b, 1] - qy) ** 2 + (loc[b, 2] - qz) ** 2
                    if d2 <= r2:
                        w = np.exp(-d2 / mean)
                        if rx * units[b, 0] + ry * units[b, 1] + rz * units[b, 2] < 0.0:
                            w = -w
                        sx += w * dirs[b, 0]
                        sy += w * dirs[b, 1]
                        sz += w * dirs[b, 2]
                out[a, 0], out[a, 1], out[a, 2] = sx, sy, sz
            return out, nearest

        _KERNEL = kernel
    return _KERNEL


# --------------------------------------------------------------------------------- from an image
#: corners of the trilinear cell, (8, 3)
_CORNERS = np.array([[a, b, c] for a in (0, 1) for b in (0, 1) for c in (0, 1)])


def interpolate_image(image, grid: np.ndarray, codes: np.ndarray, points_mm, spacing: float):
    """Fibre directions at ``points_mm`` from a fibre image, in the tensor sense, within one region each.

    image: a :class:`~tonguepipe.model.FibreImage` (unit directions ``dir`` (I, J, K, 3), ``fa``, −1 where
    there is no data). grid: the (I, J, K) consolidated codes; codes: (m,) the code of each point's element;
    points_mm: (m, 3) mesh-frame mm. Of the 8 voxels around a point, those of the same code with data are
    weighted trilinearly; the weighted sum of their outer products d dᵀ is the interpolated tensor and its
    principal eigenvector the direction (so d and −d count the same: no averaging of opposite vectors);
    the FA is the same weighted mean. Returns ((m, 3) unit directions, (m,) FA, −1 where no voxel qualified).
    """
    from tonguepipe.frame import mm_to_voxel

    q = np.asarray(points_mm, float).reshape(-1, 3)
    codes = np.asarray(codes).reshape(-1)
    shape = np.asarray(grid.shape)
    f = mm_to_voxel(q, shape=tuple(shape), spacing=spacing)
    base = np.floor(f).astype(np.int64)
    frac = f - base
    tensor = np.zeros((len(q), 3, 3))
    fa_sum = np.zeros(len(q))
    w_sum = np.zeros(len(q))
    for corner in _CORNERS:
        idx = base + corner
        inside = ((idx >= 0) & (idx < shape)).all(axis=1)
        idx = np.where(inside[:, None], idx, 0)
        w = np.prod(np.where(corner == 1, frac, 1.0 - frac), axis=1)
        d = np.asarray(image.dir[idx[:, 0], idx[:, 1], idx[:, 2]], float)
        fa = np.asarray(image.fa[idx[:, 0], idx[:, 1], idx[:, 2]], float)
        ok = inside & (grid[idx[:, 0], idx[:, 1], idx[:, 2]] == codes) & (fa >= 0) & (np.abs(d).sum(axis=1) > 0)
        w = np.where(ok, w, 0.0)
        tensor += w[:, None, None] * d[:, :, None] * d[:, None, :]
        fa_sum += w * np.where(ok, fa, 0.0)
        w_sum += w
    out = np.zeros((len(q), 3))
    fa_out = np.full(len(q), -1.0)
    has = w_sum > 1e-12
    if has.any():
        _, vec = np.linalg.eigh(tensor[has])
        out[has] = vec[:, :, 2]
        fa_out[has] = fa_sum[has] / w_sum[has]
    return out, fa_out
