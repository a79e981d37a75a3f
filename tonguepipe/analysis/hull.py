"""The range of a sample in parameter space (dissertation §5.4): min/max box and convex hull.

Point-in-hull has two methods (docs/design/numerics.md §5):

- ``lp``: per query, is x a convex combination of the sample? Find λ ≥ 0, Σλ = 1, Pᵀλ = x
  (``scipy.optimize.linprog``, HiGHS). No precomputation, copes with degenerate samples; ~6-9 ms a query.
- ``facets``: one qhull run (``scipy.spatial.ConvexHull``), then x is inside when every facet inequality
  n·x + d ≤ tol holds; 1-3 ms a query after a 0.3-6 s hull in 7-D. Used for many queries.

``in_hull(..., method="auto")`` picks facets for ≥ FACETS_FROM queries on a full-dimensional sample, else
LP. Before either, queries outside the min/max box are outside and queries equal to a sample point are
inside (D1 ⊂ D2: no LP is needed for those).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tonguepipe.errors import AnalysisError

#: Query count from which "auto" tries qhull. docs/design/numerics.md §5 measured the break-even near a few hundred
#: queries on random 7-D samples, but a noise-free factorial sample gave 1.1 M facets and 68 s of qhull
#: here (benchmarks/results/analysis.txt), so auto stays with the LP until thousands of queries.
FACETS_FROM = 5000


def box(P: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(n, k) sample -> (lo (k,), hi (k,)) the min/max box."""
    P = np.asarray(P, float)
    return P.min(axis=0), P.max(axis=0)


def in_box(P: np.ndarray, X: np.ndarray, tol: float = 1e-9) -> np.ndarray:
    """(m,) bool: is each query of X (m, k) inside the min/max box of P (n, k)?"""
    lo, hi = box(P)
    X = np.atleast_2d(np.asarray(X, float))
    return np.all((X >= lo - tol) & (X <= hi + tol), axis=1)


def _check(P: np.ndarray, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    P = np.asarray(P, float)
    X = np.atleast_2d(np.asarray(X, float))
    if P.ndim != 2 or P.shape[0] == 0:
        raise AnalysisError(f"hull: need a non-empty (n, k) sample, got shape {P.shape}")
    if X.shape[1] != P.shape[1]:
        raise AnalysisError(f"hull: queries have {X.shape[1]} parameters, the sample {P.shape[1]}")
    return P, X


def in_hull_lp(P: np.ndarray, X: np.ndarray, tol: float = 1e-9) -> np.ndarray:
    """(m,) bool by LP feasibility per query. P: (n, k) sample; X: (m, k) queries.

    Coordinates are centred and scaled by the sample's spread so that one tolerance fits every parameter.
    """
    from scipy.optimize import linprog

    P, X = _check(P, X)
    c0, s = P.mean(axis=0), np.where(P.std(axis=0) > 0, P.std(axis=0), 1.0)
    Pn, Xn = (P - c0) / s, (X - c0) / s
    n = Pn.shape[0]
    A_eq = np.vstack([Pn.T, np.ones((1, n))])
    out = np.empty(X.shape[0], dtype=bool)
    for i, x in enumerate(Xn):
        res = linprog(
            np.zeros(n), A_eq=A_eq, b_eq=np.r_[x, 1.0], bounds=(0, None), method="highs",
            options={"primal_feasibility_tolerance": max(tol, 1e-10)},
        )
        out[i] = res.status == 0
    return out


def gauge_lp(P: np.ndarray, X: np.ndarray) -> np.ndarray:
    """(m,) the hull's gauge about the origin for each query of X (m, k): the least t with x/t in the hull
    of P (n, k), min Σλ over λ ≥ 0 with Pᵀλ = x (LP); inf where no t does. It equals max over facets of
    a·x for the viewer rows a·x ≤ 1, so ``gauge ≤ t`` is the same test as ``rows @ x ≤ t``. Needs the
    origin inside the hull (parameters centred on their sample's mean)."""
    from scipy.optimize import linprog

    P, X = _check(P, X)
    s = np.where(P.std(axis=0) > 0, P.std(axis=0), 1.0)
    Pn, Xn = P / s, X / s
    out = np.empty(X.shape[0])
    for i, x in enumerate(Xn):
        res = linprog(np.ones(Pn.shape[0]), A_eq=Pn.T, b_eq=x, bounds=(0, None), method="highs")
        out[i] = res.fun if res.status == 0 else np.inf
    return out


@dataclass(frozen=True)
class HullFacets:
    """Facet inequalities of a convex hull: x is inside when ``normals @ x + offsets ≤ tol`` for all rows.

    normals: (n_facets, k) unit outward normals; offsets: (n_facets,); vertices: hull vertex indices.
    """

    normals: np.ndarray
    offsets: np.ndarray
    vertices: np.ndarray

    def contains(self, X: np.ndarray, tol: float = 1e-9) -> np.ndarray:
        """(m,) bool for queries X (m, k); tol in the sample's units. Chunked to bound memory."""
        X = np.atleast_2d(np.asarray(X, float))
        out = np.empty(X.shape[0], dtype=bool)
        step = max(1, 2_000_000 // max(1, self.normals.shape[0]))
        for a in range(0, X.shape[0], step):
            out[a : a + step] = np.all(X[a : a + step] @ self.normals.T + self.offsets <= tol, axis=1)
        return out

    def viewer_rows(self) -> np.ndarray:
        """(n_facets, k) rows a with a·x ≤ 1 inside (the Tongue Viewer's hull file, docs/design/pipeline.md §6).

        Needs the origin strictly inside, as it is for parameters centred on their own sample's mean.
        """
        if np.any(self.offsets >= 0):
            raise AnalysisError("hull: the origin is not strictly inside the hull; cannot write a·x ≤ 1 rows")
        return self.normals / (-self.offsets)[:, None]


def hull_facets(P: np.ndarray) -> HullFacets:
    """qhull facets of the sample P (n, k); raises AnalysisError for a degenerate (flat) sample."""
    from scipy.spatial import ConvexHull, QhullError

    P = np.asarray(P, float)
    if P.ndim != 2 or P.shape[0] <= P.shape[1]:
        raise AnalysisError(f"hull: {P.shape[0]} points cannot span a {P.shape[1] if P.ndim == 2 else '?'}-D hull")
    # Qt: triangulated output; Qx: exact pre-merges in ≥ 5-D; Q12: allow the wide facets of grid designs
    # (docs/design/numerics.md §5: the 3⁷ factorial needs them).
    opts = "Qt Qx Q12" if P.shape[1] >= 5 else "Qt"
    try:
        h = ConvexHull(P, qhull_options=opts)
    except QhullError as exc:
        raise AnalysisError(f"hull: qhull failed on the {P.shape[0]}-point sample ({str(exc).splitlines()[0]})") from exc
    eq = h.equations
    return HullFacets(normals=eq[:, :-1], offsets=eq[:, -1], vertices=h.vertices)


def in_hull(P: np.ndarray, X: np.ndarray, *, method: str = "auto", tol: float = 1e-9) -> np.ndarray:
    """(m,) bool: is each query of X (m, k) inside the convex hull of P (n, k)?

    method: "lp", "facets" or "auto" (facets for ≥ FACETS_FROM queries when qhull succeeds, else LP).
    """
    P, X = _check(P, X)
    if method not in ("auto", "lp", "facets"):
        raise AnalysisError(f"hull: unknown method {method!r} (auto, lp, facets)")
    scale = float(np.abs(P).max()) or 1.0
    out = np.zeros(X.shape[0], dtype=bool)
    sample = {tuple(r) for r in P}
    is_sample = np.array([tuple(r) in sample for r in X], dtype=bool)
    out[is_sample] = True
    todo = np.flatnonzero(in_box(P, X, tol * scale) & ~is_sample)
    if todo.size == 0:
        return out
    Q = X[todo]
    if method == "lp" or (method == "auto" and Q.shape[0] < FACETS_FROM):
        out[todo] = in_hull_lp(P, Q, tol)
        return out
    try:
        facets = hull_facets(P)
    except AnalysisError:
        if method == "facets":
            raise
        out[todo] = in_hull_lp(P, Q, tol)
        return out
    out[todo] = facets.contains(Q, tol * scale)
    return out
