"""Principal components of tongue postures (dissertation §5.2, docs/design/pipeline.md §5).

A posture is the deformed position (reference + displacement, mm) of the surface-subset nodes stacked as
one row ``[x0 y0 z0 x1 y1 z1 …]``: a data set is ``X`` (n_runs, 3·n_sub). The basis is computed by a thin
SVD of the centred data (n_runs ≪ 3·n_sub), which gives the eigenvectors of the sample covariance with
non-zero eigenvalue; variances use the n−1 denominator. Percent explained follows eq. 5.3 (Jolliffe 2002):
variance along component i over the total variance of the original coordinates.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tonguepipe.errors import AnalysisError

#: Components kept by default (P1 of the dissertation).
DEFAULT_COMPONENTS = 7
#: Components carrying less than this fraction of the total variance are numerical null directions.
NULL_FRACTION = 1e-10


def stack_postures(points: np.ndarray, displacements: np.ndarray) -> np.ndarray:
    """Deformed coordinates as PCA rows.

    points: (n_sub, 3) mm reference; displacements: (n_runs, n_sub, 3) mm -> (n_runs, 3·n_sub) float64.
    """
    d = np.asarray(displacements, dtype=np.float64)
    if d.ndim != 3 or d.shape[1:] != np.shape(points):
        raise AnalysisError(f"postures: displacements {d.shape} do not match points {np.shape(points)}")
    return (d + np.asarray(points, float)[None]).reshape(d.shape[0], -1)


@dataclass(frozen=True)
class PCABasis:
    """A PCA basis with every non-null component.

    mean: (3n,) mm. components: (k_all, 3n) orthonormal rows, by decreasing variance, k_all ≤ n_runs − 1.
    variances: (k_all,) mm² per component. total_variance: sum of the coordinates' variances (mm²).
    """

    mean: np.ndarray
    components: np.ndarray
    variances: np.ndarray
    total_variance: float

    @property
    def explained(self) -> np.ndarray:
        """(k_all,) fraction of the total variance per component (eq. 5.3)."""
        return self.variances / self.total_variance

    @property
    def cumulative(self) -> np.ndarray:
        """(k_all,) cumulative fraction explained."""
        return np.cumsum(self.explained)

    def n_for(self, fraction: float = 0.99) -> int:
        """Fewest components whose cumulative fraction reaches ``fraction``."""
        cum = self.cumulative
        hit = np.flatnonzero(cum >= fraction - 1e-12)
        return int(hit[0] + 1) if hit.size else int(cum.size)

    def scores(self, X: np.ndarray, k: int | None = None) -> np.ndarray:
        """(n, 3n) postures -> (n, k) parameters (mm), centred on this basis's mean."""
        C = self.components if k is None else self.components[:k]
        return (np.asarray(X, float) - self.mean) @ C.T

    def posture(self, params: np.ndarray) -> np.ndarray:
        """(k,) or (m, k) parameters -> (3n,) or (m, 3n) postures: mean + params · components[:k]."""
        p = np.asarray(params, float)
        return self.mean + p @ self.components[: p.shape[-1]]


def _principal_axes(Xc: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Squared singular values (decreasing) and right singular vectors (rows) of centred data (n, d).

    With n ≤ d the n×n Gram matrix is diagonalised (eigh) and the axes recovered as Xcᵀu/σ: 4× faster
    than a thin SVD at D2's size (2,186 × 2,880) on this machine, exact for every component above the
    round-off floor that fit_pca keeps. Otherwise the d×d covariance is used.
    """
    n, d = Xc.shape
    if n <= d:
        lam, U = np.linalg.eigh(Xc @ Xc.T)
        lam, U = lam[::-1], U[:, ::-1]
        pos = lam > 0
        lam, U = lam[pos], U[:, pos]
        Vt = (Xc.T @ U / np.sqrt(lam)).T
        Vt /= np.linalg.norm(Vt, axis=1, keepdims=True)
        return lam, Vt
    lam, V = np.linalg.eigh(Xc.T @ Xc)
    lam, V = lam[::-1], V[:, ::-1]
    pos = lam > 0
    return lam[pos], V[:, pos].T


def fit_pca(X: np.ndarray, *, min_runs: int = 2) -> PCABasis:
    """PCA of postures X (n_runs, 3n); raises AnalysisError on too few runs."""
    X = np.asarray(X, dtype=np.float64)
    if X.ndim != 2:
        raise AnalysisError(f"PCA: need a (runs, coordinates) matrix, got shape {X.shape}")
    n = X.shape[0]
    if n < max(2, min_runs):
        raise AnalysisError(f"PCA: {n} usable runs, need at least {max(2, min_runs)}")
    mean = X.mean(axis=0)
    Xc = X - mean
    total = float(Xc.var(axis=0, ddof=1).sum())
    if total <= 0:
        raise AnalysisError("PCA: the postures do not vary (total variance 0)")
    var, Vt = _principal_axes(Xc)
    var = var / (n - 1)
    # Directions with less than NULL_FRACTION of the variance are round-off (the data are float32 and
    # rank ≤ n−1 after centring) and are not reliably orthogonal from the Gram route: drop them.
    keep = var > NULL_FRACTION * total
    Vt, var = Vt[keep], var[keep]
    # Deterministic signs: the largest-magnitude loading of each component is positive (the sign of a
    # principal component is arbitrary, §5.2.3 note 9).
    big = np.argmax(np.abs(Vt), axis=1)
    Vt = Vt * np.sign(Vt[np.arange(Vt.shape[0]), big])[:, None]
    return PCABasis(mean=mean, components=Vt, variances=var, total_variance=total)


@dataclass(frozen=True)
class Projection:
    """A data set projected onto another's full basis (§5.2.5)."""

    variance_ratio: float       # projected variance / the data's own total variance (≤ 1; the dissertation
                                # reports > 0.999999 for D2 onto P1)
    variances: np.ndarray       # (k_all,) mm² per basis component
    explained: np.ndarray       # (k_all,) fraction of the data's total variance per component
    scores: np.ndarray          # (n, k_all) mm, each row's coordinates in the basis

    @property
    def cumulative(self) -> np.ndarray:
        return np.cumsum(self.explained)

    def n_for(self, fraction: float = 0.99) -> int:
        hit = np.flatnonzero(self.cumulative >= fraction - 1e-12)
        return int(hit[0] + 1) if hit.size else int(self.cumulative.size)


def project(basis: PCABasis, X: np.ndarray) -> Projection:
    """Project postures X (n, 3n) onto every component of ``basis``."""
    X = np.asarray(X, dtype=np.float64)
    if X.ndim != 2 or X.shape[1] != basis.mean.shape[0]:
        raise AnalysisError(
            f"projection: postures have {X.shape[-1]} coordinates, the basis {basis.mean.shape[0]}"
        )
    if X.shape[0] < 2:
        raise AnalysisError(f"projection: {X.shape[0]} usable runs, need at least 2")
    S = basis.scores(X)
    var = S.var(axis=0, ddof=1)
    total = float(X.var(axis=0, ddof=1).sum())
    if total <= 0:
        raise AnalysisError("projection: the projected postures do not vary (total variance 0)")
    return Projection(variance_ratio=float(var.sum() / total), variances=var, explained=var / total, scores=S)


def parameter_ranges(scores: np.ndarray) -> np.ndarray:
    """(n, k) scores -> (2, k): row 0 the minima, row 1 the maxima (the viewer's ranges layout)."""
    S = np.asarray(scores, float)
    return np.vstack([S.min(axis=0), S.max(axis=0)])


def align_signs(components: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """(k,) ±1 that turn each row of ``components`` towards the same row of ``reference`` (both (k, 3n)).

    The sign of a principal component is arbitrary (§5.2.3 note 9); §6.3.3 flips P4's parameters to
    match P1's interpretations before comparing coefficients. Here the match is by the dot product.
    """
    k = min(components.shape[0], reference.shape[0])
    sign = np.sign(np.sum(components[:k] * reference[:k], axis=1))
    sign[sign == 0] = 1.0
    return sign
