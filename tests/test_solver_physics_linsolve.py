"""The bundled solver's linear solvers on small SPD, indefinite and unsymmetric systems."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import sparse

from tonguepipe.solver.linsolve import LinearSolver, LinearSolverError, pardiso_available


def spd(n=120, seed=0):
    A = sparse.random(n, n, 0.05, random_state=seed)
    return (A @ A.T + n * sparse.eye(n)).tocsr()


KINDS = ["superlu", "amg", "auto"] + (["pardiso"] if pardiso_available() else [])


@pytest.mark.parametrize("kind", KINDS)
def test_solves_spd_system(kind):
    K = spd()
    b = np.arange(K.shape[0], dtype=float)
    ls = LinearSolver(kind)
    ls.factor(K)
    x = ls.solve(b)
    assert np.linalg.norm(K @ x - b) <= 1e-8 * np.linalg.norm(b)
    X = ls.solve(np.column_stack([b, -b]))
    assert np.allclose(X[:, 1], -x, rtol=1e-7, atol=1e-10)


@pytest.mark.parametrize("kind", ["superlu"] + (["pardiso"] if pardiso_available() else []))
def test_indefinite_and_unsymmetric(kind):
    K = spd() - 2.0 * 120 * sparse.eye(120)  # symmetric indefinite
    b = np.ones(120)
    ls = LinearSolver(kind)
    ls.factor(K)
    assert np.linalg.norm(K @ ls.solve(b) - b) < 1e-8 * np.linalg.norm(b)
    N = (spd() + sparse.triu(sparse.random(120, 120, 0.02, random_state=3))).tocsr()
    lu = LinearSolver(kind, symmetric=False)
    lu.factor(N)
    assert np.linalg.norm(N @ lu.solve(b) - b) < 1e-8 * np.linalg.norm(b)


def test_auto_prefers_pardiso_and_errors_are_typed():
    ls = LinearSolver("auto")
    ls.factor(spd(30))
    assert ls.kind == ("pardiso" if pardiso_available() else "superlu")
    with pytest.raises(ValueError, match="unknown linear solver"):
        LinearSolver("cholmod")
    with pytest.raises(LinearSolverError):
        LinearSolver("superlu").solve(np.ones(3))
    empty = LinearSolver("superlu")
    empty.factor(sparse.csr_matrix((0, 0)))
    assert empty.solve(np.zeros(0)).shape == (0,)


@pytest.mark.parametrize("kind", ["superlu"] + (["pardiso"] if pardiso_available() else []))
def test_singular_matrix_is_a_typed_error(kind):
    K = sparse.csr_matrix(np.diag([1.0, 0.0, 2.0]))  # an unconnected dof: an empty row
    with pytest.raises(LinearSolverError):
        LinearSolver(kind).factor(K)
