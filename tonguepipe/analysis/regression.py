"""Linear models between activations and posture parameters (dissertation §5.3.1.1, §5.3.2.1, §6.3.3).

One ordinary-least-squares model per output, with an intercept and the simple effects, no interactions.

Adjusted r² on any set (the fitting set, D2 − D1, the random test set) is, per output,

    r² = 1 − SS_res / SS_tot,   adj r² = 1 − (1 − r²) · (n − 1) / (n − p − 1)

with SS_res the squared prediction errors on that set, SS_tot the squared deviations from *that set's*
mean, n the set's row count and p the number of predictors that vary in the fitting set (not counting
the intercept): a control that is always zero, as the silent right side of the hemiplegic D4/D5 (§6.3)
is, adds nothing to the model and is not counted (the model's fit is the same with or without it). The
dissertation does not write the formula down (§5.3 "Adjusted r² values are reported for each dependent
variable"); this is the textbook definition applied to each set. On a non-fitting set it can fall
below zero, as the dissertation's Table 5.6 does (−0.1711), which a squared correlation could not.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tonguepipe.errors import AnalysisError


@dataclass(frozen=True)
class LinearModel:
    """Y ≈ intercept + X @ coef. coef: (p, q); intercept: (q,)."""

    coef: np.ndarray
    intercept: np.ndarray
    n_varying: int | None = None  # predictors that vary in the fitting set (None: all of them)

    @property
    def n_predictors(self) -> int:
        """The p of adjusted r²: the predictors that varied in the fitting set."""
        return int(self.coef.shape[0]) if self.n_varying is None else int(self.n_varying)

    def predict(self, X: np.ndarray) -> np.ndarray:
        """(n, p) -> (n, q)."""
        X = np.asarray(X, float)
        if X.ndim != 2 or X.shape[1] != self.coef.shape[0]:
            raise AnalysisError(f"linear model: inputs have {np.shape(X)[-1]} columns, expected {self.coef.shape[0]}")
        return self.intercept + X @ self.coef


def _as_2d(a: np.ndarray, name: str) -> np.ndarray:
    a = np.asarray(a, dtype=np.float64)
    if a.ndim == 1:
        a = a[:, None]
    if a.ndim != 2:
        raise AnalysisError(f"{name}: need a (rows, columns) matrix, got shape {a.shape}")
    return a


def n_varying(X: np.ndarray) -> int:
    """The columns of X (n, p) that are not constant: the predictors an adjusted r² counts."""
    X = _as_2d(X, "predictors")
    return int((np.ptp(X, axis=0) > 0).sum()) if X.shape[0] else 0


def fit_linear(X: np.ndarray, Y: np.ndarray) -> LinearModel:
    """Least squares with intercept. X: (n, p) predictors; Y: (n, q) outputs.

    Needs n > p + 1 rows (p: the predictors that vary) so that adjusted r² is defined on the fitting set. A
    constant predictor gets a zero coefficient (the intercept carries it: lstsq's minimum-norm solution).
    """
    X, Y = _as_2d(X, "predictors"), _as_2d(Y, "outputs")
    n = X.shape[0]
    p = n_varying(X)
    if Y.shape[0] != n:
        raise AnalysisError(f"linear model: {n} predictor rows but {Y.shape[0]} output rows")
    if n <= p + 1:
        raise AnalysisError(f"linear model: {n} runs for {p} predictors, need at least {p + 2}")
    A = np.hstack([np.ones((n, 1)), X])
    beta, *_ = np.linalg.lstsq(A, Y, rcond=None)
    return LinearModel(coef=beta[1:], intercept=beta[0], n_varying=p)


def adjusted_r2(y_true: np.ndarray, y_pred: np.ndarray, n_predictors: int) -> np.ndarray:
    """Per-output adjusted r² of predictions on one set. y_*: (n, q) -> (q,); NaN where an output is constant."""
    yt, yp = _as_2d(y_true, "targets"), _as_2d(y_pred, "predictions")
    if yt.shape != yp.shape:
        raise AnalysisError(f"adjusted r²: targets {yt.shape} and predictions {yp.shape} differ")
    n = yt.shape[0]
    if n <= n_predictors + 1:
        raise AnalysisError(f"adjusted r²: {n} rows for {n_predictors} predictors, need at least {n_predictors + 2}")
    ss_res = ((yt - yp) ** 2).sum(axis=0)
    ss_tot = ((yt - yt.mean(axis=0)) ** 2).sum(axis=0)
    with np.errstate(divide="ignore", invalid="ignore"):
        r2 = np.where(ss_tot > 0, 1.0 - ss_res / np.where(ss_tot > 0, ss_tot, 1.0), np.nan)
    return 1.0 - (1.0 - r2) * (n - 1) / (n - n_predictors - 1)


def scale_to_unit(P: np.ndarray, lo: np.ndarray | None = None, hi: np.ndarray | None = None) -> np.ndarray:
    """Scale each column to [−1, 1] by its min/max (or the given ones) so coefficients compare (§6.3.3)."""
    P = _as_2d(P, "parameters")
    lo = P.min(axis=0) if lo is None else np.asarray(lo, float)
    hi = P.max(axis=0) if hi is None else np.asarray(hi, float)
    span = np.where(hi > lo, hi - lo, 1.0)
    return 2.0 * (P - lo) / span - 1.0


def new_patterns(larger: np.ndarray, fitting: np.ndarray, decimals: int = 9) -> np.ndarray:
    """Bool mask (n_larger,) of rows of ``larger`` whose activation pattern is not a row of ``fitting``.

    This is "D2 − D1" of §5.3: the larger study with the fitting study's patterns removed. Patterns are
    compared after rounding to ``decimals`` places (MPa).
    """
    L = np.round(_as_2d(larger, "activations"), decimals)
    F = np.round(_as_2d(fitting, "activations"), decimals)
    if L.shape[1] != F.shape[1]:
        raise AnalysisError(f"D2 − D1: {L.shape[1]} controls against {F.shape[1]}")
    seen = {tuple(r) for r in F}
    return np.array([tuple(r) not in seen for r in L], dtype=bool)


@dataclass(frozen=True)
class RegressionReport:
    """Both directions fitted on one set and evaluated on several.

    forward/backward: activations -> parameters and parameters -> activations.
    r2_forward/r2_backward: set name -> (q,) adjusted r² per output.
    """

    forward: LinearModel
    backward: LinearModel
    r2_forward: dict[str, np.ndarray]
    r2_backward: dict[str, np.ndarray]


def regress_both(
    A_fit: np.ndarray, P_fit: np.ndarray, others: dict[str, tuple[np.ndarray, np.ndarray]] | None = None,
    fit_name: str = "fit",
) -> RegressionReport:
    """Fit A -> P and P -> A on (A_fit, P_fit); adjusted r² on the fitting set and each (A, P) in ``others``."""
    fwd = fit_linear(A_fit, P_fit)
    bwd = fit_linear(P_fit, A_fit)
    sets = {fit_name: (A_fit, P_fit), **(others or {})}
    r2f, r2b = {}, {}
    for name, (A, P) in sets.items():
        r2f[name] = adjusted_r2(P, fwd.predict(A), fwd.n_predictors)
        r2b[name] = adjusted_r2(A, bwd.predict(P), bwd.n_predictors)
    return RegressionReport(forward=fwd, backward=bwd, r2_forward=r2f, r2_backward=r2b)
