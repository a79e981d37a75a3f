"""The bundled solver's linear solvers on small SPD, indefinite and unsymmetric systems."""

from __future__ import annotations

import numpy as np
import pytest
from _fixtures import cholesky_trap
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


# ------------------------------------------------------------------ Pardiso through ctypes (issue 10)

needs_mkl = pytest.mark.skipif(not pardiso_available(), reason="MKL Pardiso not available")


def elastic_like(n_nodes=40, seed=1, shift=0.0):
    """An SPD matrix with 3×3 node blocks (a random node graph), minus ``shift``·diag(K) to make it indefinite."""
    rng = np.random.default_rng(seed)
    n = 3 * n_nodes
    pairs = rng.integers(0, n_nodes, (4 * n_nodes, 2))
    rows, cols, vals = [], [], []
    for a, b in pairs:
        B = rng.standard_normal((3, 3))
        for i in range(3):
            for j in range(3):
                rows += [3 * a + i, 3 * b + j]
                cols += [3 * b + j, 3 * a + i]
                vals += [B[i, j], B[i, j]]
    A = sparse.csr_matrix((vals, (rows, cols)), shape=(n, n))
    K = (A @ A.T + sparse.eye(n)).tocsr()
    return (K - shift * sparse.diags(K.diagonal())).tocsr()


@needs_mkl
def test_pardiso_blocks_with_padded_nodes_solve_exactly():
    """3×3 node blocks where some nodes have 1 or 2 free equations (identity padding) = plain CSR."""
    from tonguepipe.solver.linsolve import PardisoOptions

    K = elastic_like()
    keep = np.ones(K.shape[0], bool)
    keep[[0, 1, 5, 30, 31, 32, 100]] = False          # node 0 keeps 1 dof, node 1 two, node 10 none
    Kf = K[keep][:, keep].tocsr()
    node_of_eq = np.flatnonzero(keep) // 3
    b = np.linspace(1, 2, Kf.shape[0])
    x_ref = np.linalg.solve(Kf.toarray(), b)
    for opts in (PardisoOptions(), PardisoOptions(blocks=False), PardisoOptions(cholesky_first=False)):
        ls = LinearSolver("pardiso", node_of_eq=node_of_eq, options=opts)
        ls.factor(Kf)
        assert np.abs(ls.solve(b) - x_ref).max() <= 1e-10 * np.abs(x_ref).max()


@needs_mkl
def test_pardiso_analyses_a_pattern_once_and_switches_to_ldlt_when_not_positive_definite():
    K = elastic_like()
    node_of_eq = np.arange(K.shape[0]) // 3
    ls = LinearSolver("pardiso", node_of_eq=node_of_eq)
    b = np.ones(K.shape[0])
    for scale in (1.0, 2.0, 3.0):                 # new values, same pattern: no new analysis
        ls.factor((scale * K).tocsr())
        assert np.linalg.norm(scale * K @ ls.solve(b) - b) <= 1e-10 * np.linalg.norm(b)
    assert ls.stats.analyses == 1 and ls.stats.factorisations == 3 and ls.stats.mtypes == [2, 2, 2]
    Kind = elastic_like(shift=0.9)                 # indefinite: Cholesky fails, LDLᵀ takes over for good
    assert np.linalg.eigvalsh(Kind.toarray()).min() < 0
    ls.factor(Kind)
    ls.factor(K)
    assert ls.stats.mtypes[-2:] == [-2, -2] and ls.stats.failed_factorisations == 1
    assert np.linalg.norm(K @ ls.solve(b) - b) <= 1e-10 * np.linalg.norm(b)


@needs_mkl
def test_single_precision_factor_is_refined_to_double_accuracy():
    from tonguepipe.solver.linsolve import PardisoOptions

    K = elastic_like(n_nodes=60)
    ls = LinearSolver("pardiso", node_of_eq=np.arange(K.shape[0]) // 3, options=PardisoOptions(single=True))
    ls.factor(K)
    b = np.cos(np.arange(K.shape[0]))
    raw = ls.precondition(b)                       # the factor alone: single-precision accuracy
    assert 1e-12 < np.linalg.norm(K @ raw - b) / np.linalg.norm(b) < 1e-3
    x = ls.solve(b)                                # refined against the double K
    assert np.linalg.norm(K @ x - b) <= 1e-11 * np.linalg.norm(b)
    assert ls.stats.refine_steps >= 1


# ------------------------------------------------------------------ run-to-run determinism


_SOLVE_TRAP = """
import sys, numpy as np
sys.path.insert(0, {tests!r})
from _fixtures import cholesky_trap
from tonguepipe.solver import pardiso
from tonguepipe.solver.linsolve import LinearSolver
pardiso.set_threads(1)
K, node_of_eq = cholesky_trap()
xs = []
for _ in range(4):
    ls = LinearSolver("pardiso", node_of_eq=node_of_eq)
    ls.factor(K)
    xs.append(ls.solve(np.arange(K.shape[0], dtype=float)).tobytes().hex())
print(xs[0] if len(set(xs)) == 1 else "differ")
"""


@needs_mkl
def test_pardiso_is_deterministic_when_cholesky_fails():
    """A failed Cholesky means LDLᵀ whatever code MKL reports: same answer, bit for bit, on every handle and
    in every process (it used to be a failed factorisation when MKL said −13: dm13 cut steps in 2 of 5 runs)."""
    import subprocess
    import sys
    from pathlib import Path

    from tonguepipe.solver import pardiso
    from tonguepipe.solver.linsolve import PardisoOptions

    pardiso.set_threads(1)
    K, node_of_eq = cholesky_trap()
    b = np.arange(K.shape[0], dtype=float)
    ref = LinearSolver("pardiso", node_of_eq=node_of_eq, options=PardisoOptions(cholesky_first=False))
    ref.factor(K)
    x_ref = ref.solve(b)
    assert np.linalg.norm(K @ x_ref - b) <= 1e-10 * np.linalg.norm(b)
    for _ in range(16):                            # a fresh Pardiso handle each time
        ls = LinearSolver("pardiso", node_of_eq=node_of_eq)
        ls.factor(K)
        assert ls.stats.mtypes == [-2] and ls.stats.failed_factorisations == 1
        assert ls.solve(b).tobytes() == x_ref.tobytes()
    code = _SOLVE_TRAP.format(tests=str(Path(__file__).parent))
    for _ in range(2):                             # fresh processes
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
        assert out.stdout.strip() == x_ref.tobytes().hex()
