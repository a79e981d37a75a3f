"""The specialised tet4 kernel (kernels._tet4_serial) gives the generic kernel's forces and matrices bit for bit.

It is the same arithmetic in the same order with F formed once and no element buffers (issue 24's faster
residual); these tests switch between the two (kernels.set_specialised) on one Mechanics.
"""

from __future__ import annotations

import numpy as np
import pytest

from tonguepipe.solver import elements, kernels
from tonguepipe.solver.mechanics import ActiveSpec, Domain, MaterialSpec, Mechanics, NegativeJacobian

RNG = np.random.default_rng(20261222)
TONGUE_ACTIVE = dict(Tmax=0.35, ca0=4.35, camax=4.35, beta=4.75, l0=1.58, refl=2.04)


def _tets(n=3):
    """(X, tet4 conn) of a distorted n³ grid, six positively oriented Kuhn tets per cell."""
    g = np.linspace(0.0, 1.0, n + 1)
    X = np.array([[x, y, z] for z in g for y in g for x in g])
    inner = np.all((X > 1e-9) & (X < 1 - 1e-9), axis=1)
    X[inner] += 0.04 * RNG.standard_normal((inner.sum(), 3))

    def idx(i, j, k):
        return (k * (n + 1) + j) * (n + 1) + i

    T = []
    for k in range(n):
        for j in range(n):
            for i in range(n):
                h = [idx(i, j, k), idx(i + 1, j, k), idx(i + 1, j + 1, k), idx(i, j + 1, k), idx(i, j, k + 1),
                     idx(i + 1, j, k + 1), idx(i + 1, j + 1, k + 1), idx(i, j + 1, k + 1)]
                T += [[h[0], h[a], h[b], h[6]] for a, b in [(1, 2), (1, 5), (3, 2), (3, 7), (4, 5), (4, 7)]]
    T = np.array(T)
    d = np.einsum("mi,mi->m", X[T[:, 1]] - X[T[:, 0]], np.cross(X[T[:, 2]] - X[T[:, 0]], X[T[:, 3]] - X[T[:, 0]]))
    T[d < 0] = T[d < 0][:, [0, 2, 1, 3]]
    return X, T


def _timr(active=None, **kw):
    base = dict(c1=0.03, c2=0.01, k=30.0, c3=0.2, c4=3.0, c5=4.0, lam_max=1.1)
    base.update(kw)
    return MaterialSpec("trans-iso-mooney-rivlin", active=active, **base)


MATERIALS = {
    "mooney-rivlin": MaterialSpec("mooney-rivlin", c1=0.03, c2=0.01, k=30.0),
    "trans-iso, coupled active": _timr(ActiveSpec(**TONGUE_ACTIVE)),
    "trans-iso, coupled active, consistent tangent": _timr(ActiveSpec(**TONGUE_ACTIVE, consistent_tangent=True)),
    "trans-iso, uncoupled active, NIKE3D pressure": _timr(ActiveSpec(**TONGUE_ACTIVE, uncoupled=True),
                                                          pressure_model="NIKE3D"),
    "trans-iso, c3 = 0 (FEBio's toe rule), camax 0": _timr(ActiveSpec(Tmax=1.0, ca0=1.0, camax=0.0, beta=2.0,
                                                                      l0=1.0, refl=1.2), c3=0.0),
}


def _both(mech, u, ascl):
    out = {}
    try:
        for spec in (False, True):
            kernels.set_specialised(spec)
            out[spec] = (mech.internal_force(u, ascl), *mech.force_and_stiffness(u, ascl))
    finally:
        kernels.set_specialised(True)
    return out[False], out[True]


@pytest.mark.parametrize("name", list(MATERIALS))
def test_specialised_tet4_kernel_is_bit_identical_to_the_generic_one(name):
    X, T = _tets()
    free = np.ones(X.shape, bool)
    free[X[:, 2] < 1e-9] = False
    presc = ~free
    presc[0] = False                   # a fixed node, neither free nor prescribed
    half = len(T) // 2
    fib = RNG.standard_normal((len(T), 3))
    doms = [Domain("muscle", "tet4", T[:half], MATERIALS[name], fibres=fib[:half]),
            Domain("mucosa", "tet4", T[half:], MaterialSpec("mooney-rivlin", c1=0.01, c2=0.0, k=10.0))]
    mech = Mechanics(X, doms, free, presc, backend="numba")
    assert kernels._tet4_applies(mech.kernel_domain(0)) and kernels._tet4_applies(mech.kernel_domain(1))
    # stretches on both sides of the fibre's toe and of the active threshold, per-element activation
    u = 0.05 * RNG.standard_normal(X.shape) * X[:, 2:3]
    ascl = [np.linspace(0.0, 1.0, half), 0.0]
    F = elements.deformation_gradient((X + u)[T[:half]], mech.kernel_domain(0).G)[:, 0]
    a = np.einsum("mij,mj->mi", F, mech.kernel_domain(0).a0)
    lt = np.linalg.det(F) ** (-1.0 / 3.0) * np.linalg.norm(a, axis=1)
    if MATERIALS[name].kind == "trans-iso-mooney-rivlin":      # every branch of the fibre law is met
        assert (lt < 1.0).any() and ((lt >= 1.0) & (lt < 1.1)).any() and (lt >= 1.1).any()
    (r0, f0, K0, P0), (r1, f1, K1, P1) = _both(mech, u, ascl)
    assert np.abs(r0).max() > 0 and K0.nnz > 0
    assert np.array_equal(r0, r1) and np.array_equal(f0, f1)
    assert np.array_equal(K0.data, K1.data) and np.array_equal(P0.data, P1.data)


def test_specialised_tet4_kernel_reports_inverted_elements_as_the_generic_one():
    X, T = _tets(2)
    doms = [Domain("muscle", "tet4", T, _timr(ActiveSpec(**TONGUE_ACTIVE)), fibres=np.tile([1.0, 0, 0], (len(T), 1)))]
    free = np.ones(X.shape, bool)
    mech = Mechanics(X, doms, free, backend="numba")
    u = np.zeros(X.shape)
    u[13] = [-3.0, -3.0, -3.0]           # the centre node through its neighbours
    counts = []
    for spec in (False, True):
        kernels.set_specialised(spec)
        try:
            with pytest.raises(NegativeJacobian) as err:
                mech.internal_force(u, [0.5])
        finally:
            kernels.set_specialised(True)
        counts.append(str(err.value))
    assert counts[0] == counts[1]


def test_other_domains_keep_the_generic_kernel():
    X, T = _tets(1)
    nh = Mechanics(X, [Domain("b", "tet4", T, MaterialSpec("neo-hookean", E=1.0, v=0.3))], np.ones(X.shape, bool),
                   backend="numba")
    assert not kernels._tet4_applies(nh.kernel_domain(0))
