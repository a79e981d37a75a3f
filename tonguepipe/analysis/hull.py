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


#: The relative tolerance of :func:`gauge`'s small simplex (coordinates scaled by the sample's spread,
#: so the rows and the iterate are O(1)). A row blocks a step d only where it rises by more than
#: GAUGE_TOL · |d| · max|p|, and a multiplier is negative only below −GAUGE_TOL · Σ|λ|: smaller values are
#: round-off on the nearly coplanar faces of grid designs (they made singular bases, and two bases that
#: swap forever at λ ≈ −1e-12 on the synthetic 3⁷ study). What this lets pass moves the gauge by ~1e-9
#: of itself; tests/test_viewer_range.py checks it against HiGHS and the facets.
GAUGE_TOL = 1e-9
#: A row whose slack 1 − p·a is below this counts as active in the ratio test (its step is 0), so that
#: ties on a degenerate vertex go to the smallest index as Bland's rule needs; round-off in p·a is ~1e-15.
SLACK_TOL = 1e-11
#: Pivots after which :func:`gauge` gives up (a cycle through round-off; never seen: the synthetic 3⁷ study
#: needs ≤ 50); in the browser 5,000 pivots at 2,187 points take about 0.2 s.
GAUGE_MAX_PIVOTS = 5000


def _solve(M: np.ndarray, b: np.ndarray) -> np.ndarray:
    try:
        return np.linalg.solve(M, b)
    except np.linalg.LinAlgError as exc:
        raise AnalysisError("hull gauge: a singular basis (the sample is flat)") from exc


def _gauge_one(G: np.ndarray, c: np.ndarray, gmax: float) -> tuple[float, int]:
    """The dual of ``gauge_lp``: max c·a over {a : G a ≤ 1}, by the simplex method on that LP started at
    a = 0 (feasible: the origin is inside the hull). Returns (value, iterations).

    First k "crash" steps reach a vertex: move along the part of c (or, where c lies in the active rows'
    span, of a coordinate axis) orthogonal to the active rows until a row blocks, and add it. Then simplex
    pivots between vertices (k active rows B, a = B⁻¹1): the multipliers λ = B⁻ᵀc are the primal's
    weights on those k sample points; all λ ≥ 0 is optimal (value c·a = Σλ); else the row leaves whose
    λ < 0 has the smallest sample index, and the entering row is the first to block on the edge, ties to
    the smallest index (Bland's rule: no cycling on the degenerate vertices of grid designs).
    """
    k = G.shape[1]
    if not np.any(c):
        return 0.0, 0
    a = np.zeros(k)
    W: list[int] = []
    it = 0

    def block(d: np.ndarray) -> tuple[int, float]:
        """The first row to block the move a + t·d (ties: the smallest index), and its t."""
        gd = G @ d
        s = 1.0 - G @ a
        s[s < SLACK_TOL] = 0.0
        ok = gd > GAUGE_TOL * gmax * np.sqrt(d @ d)
        ok[W] = False
        if not ok.any():
            raise AnalysisError("hull gauge: unbounded (the origin is not inside the hull)")
        idx = np.flatnonzero(ok)
        t = s[idx] / gd[idx]
        return int(idx[np.flatnonzero(t <= t.min())[0]]), float(t.min())

    for _ in range(k):  # crash: one more active row each step
        d = c.copy()
        axis = 0
        while True:
            if W:
                A = G[W]
                d = d - A.T @ _solve(A @ A.T, A @ d)
            if d @ d > GAUGE_TOL * (c @ c if axis == 0 else 1.0):
                break
            d = np.zeros(k)
            d[axis] = 1.0
            axis += 1
        i, t = block(d)
        a = a + t * d
        W.append(i)
        it += 1
    while True:  # simplex pivots
        B = G[W]
        a = _solve(B, np.ones(k))
        lam = _solve(B.T.copy(), c)
        neg = np.flatnonzero(lam < -GAUGE_TOL * np.abs(lam).sum())
        if neg.size == 0:
            return float(c @ a), it
        j = int(neg[np.argmin(np.asarray(W)[neg])])
        e = np.zeros(k)
        e[j] = -1.0
        W[j] = block(_solve(B, e))[0]
        it += 1
        if it > GAUGE_MAX_PIVOTS:
            raise AnalysisError("hull gauge: the simplex did not converge")


def gauge(P: np.ndarray, X: np.ndarray) -> np.ndarray:
    """(m,) the hull's gauge about the origin for each query of X (m, k), as ``gauge_lp`` defines it, by a
    small dense simplex on its dual (max a·x over the k-vector a with P a ≤ 1; ``_gauge_one``): exact to
    round-off (HiGHS stops at its tolerances, ~1e-7) and several times faster. The Tongue Viewer runs the
    same steps in the browser (viewer-src/src/model.js ``HullGauge``); ``gauge_lp`` stays as the check."""
    P, X = _check(P, X)
    s = np.where(P.std(axis=0) > 0, P.std(axis=0), 1.0)
    G, Xn = P / s, X / s
    gmax = float(np.abs(G).max()) or 1.0
    return np.array([_gauge_one(G, x, gmax)[0] for x in Xn])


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
