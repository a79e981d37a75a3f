"""Feed-forward networks between activations and posture parameters (dissertation §5.3.1.2, §5.3.2.2).

The dissertation's networks (MATLAB, conjugate-gradient backpropagation) are tanh in every layer with
biases and early stopping on a random 10-20 % validation split: 7-7-7 for activations -> parameters (two
hidden layers of 7, 7 outputs) and 20-7 for parameters -> activations (one hidden layer of 20).

Here: scikit-learn ``MLPRegressor(activation="tanh", early_stopping=True, validation_fraction=0.15)``,
seeded. **Difference:** scikit-learn's output layer is linear (identity), not tanh; the hidden layers are
tanh. Inputs and outputs are min/max-scaled to [−1, 1] (MATLAB's ``mapminmax`` convention, and the input
and output min/max that the Tongue Viewer's network file stores, App. C Table C.1), so the linear output
stays in the range a tanh output would have. Solver: L-BFGS cannot early-stop in scikit-learn, so Adam
(full batch up to 200 runs). As in the dissertation ("several runs each with different initial conditions",
validation error as the guide), ``restarts`` networks are trained from seeds ``seed, seed+1, …`` and the
one with the best validation score (r² on its held-out split) is kept.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from tonguepipe.errors import AnalysisError

#: Hidden layers of the dissertation's networks (Tables 5.3, 5.6).
FORWARD_HIDDEN = (7, 7)
BACKWARD_HIDDEN = (20,)
VALIDATION_FRACTION = 0.15


@dataclass(frozen=True)
class Network:
    """A network with its scaling: what App. C's Table C.1 file holds (``export.viewer_files``).

    weights: per layer (n_in, n_out) arrays; biases: per layer (n_out,). Hidden layers tanh, output linear.
    in_min/in_max (p,), out_min/out_max (q,): the [−1, 1] scaling of inputs and outputs.
    """

    weights: list[np.ndarray]
    biases: list[np.ndarray]
    in_min: np.ndarray
    in_max: np.ndarray
    out_min: np.ndarray
    out_max: np.ndarray

    @property
    def n_inputs(self) -> int:
        return int(self.weights[0].shape[0])

    @property
    def layer_sizes(self) -> list[int]:
        return [int(w.shape[1]) for w in self.weights]

    def predict(self, X: np.ndarray) -> np.ndarray:
        """(n, p) -> (n, q), in the outputs' own units."""
        X = np.asarray(X, float)
        if X.ndim != 2 or X.shape[1] != self.in_min.shape[0]:
            raise AnalysisError(f"network: inputs have {np.shape(X)[-1]} columns, expected {self.in_min.shape[0]}")
        h = _scale(X, self.in_min, self.in_max)
        for i, (W, b) in enumerate(zip(self.weights, self.biases, strict=True)):
            h = h @ W + b
            if i < len(self.weights) - 1:
                h = np.tanh(h)
        return _unscale(h, self.out_min, self.out_max)


@dataclass(frozen=True)
class Net(Network):
    """A trained :class:`Network` with how its training went: iterations, the seed kept, its validation score."""

    n_iter: int
    seed: int = 0
    validation_score: float = float("nan")


def _span(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    return np.where(hi > lo, hi - lo, 1.0)


def _scale(X: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    return 2.0 * (X - lo) / _span(lo, hi) - 1.0


def _unscale(Z: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    return (Z + 1.0) * 0.5 * _span(lo, hi) + lo


def train_net(
    X: np.ndarray,
    Y: np.ndarray,
    hidden: tuple[int, ...],
    *,
    seed: int = 0,
    validation_fraction: float = VALIDATION_FRACTION,
    max_iter: int = 3000,
    restarts: int = 1,
) -> Net:
    """Train a tanh network X (n, p) -> Y (n, q) with early stopping; deterministic for a given seed.

    restarts: networks trained from seeds seed … seed+restarts−1; the best validation score wins.
    """
    from sklearn.exceptions import ConvergenceWarning
    from sklearn.neural_network import MLPRegressor

    X, Y = np.asarray(X, float), np.asarray(Y, float)
    if X.ndim != 2 or Y.ndim != 2 or X.shape[0] != Y.shape[0]:
        raise AnalysisError(f"network: inputs {X.shape} and targets {Y.shape} do not pair up")
    n_val = int(np.ceil(validation_fraction * X.shape[0]))
    if X.shape[0] - n_val < max(10, X.shape[1] + 2) or n_val < 2:
        raise AnalysisError(
            f"network: {X.shape[0]} runs are too few for a {validation_fraction:.0%} validation split"
        )
    in_min, in_max = X.min(axis=0), X.max(axis=0)
    out_min, out_max = Y.min(axis=0), Y.max(axis=0)
    Xs, Ys = _scale(X, in_min, in_max), _scale(Y, out_min, out_max)
    best, best_seed = None, seed
    for s in range(seed, seed + max(1, restarts)):
        mlp = MLPRegressor(
            hidden_layer_sizes=hidden,
            activation="tanh",
            solver="adam",
            early_stopping=True,
            validation_fraction=validation_fraction,
            n_iter_no_change=50,
            max_iter=max_iter,
            learning_rate_init=1e-2,
            tol=1e-5,
            random_state=s,
        )
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ConvergenceWarning)
            mlp.fit(Xs, Ys)
        if best is None or mlp.best_validation_score_ > best.best_validation_score_:
            best, best_seed = mlp, s
    mlp = best
    return Net(
        weights=[w.copy() for w in mlp.coefs_],
        biases=[b.copy() for b in mlp.intercepts_],
        in_min=in_min,
        in_max=in_max,
        out_min=out_min,
        out_max=out_max,
        n_iter=int(mlp.n_iter_),
        seed=best_seed,
        validation_score=float(mlp.best_validation_score_),
    )
