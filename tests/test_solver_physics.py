"""Verification of the bundled solver's physics: materials, elements, assembly (tonguepipe.solver)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from scipy import sparse
from scipy.sparse.linalg import spsolve

from tonguepipe.solver import elements
from tonguepipe.solver.materials import active, mooney_rivlin, neo_hookean, response, trans_iso, uncoupled
from tonguepipe.solver.materials.tensors import I3, ddot4, dyad, sym_outer
from tonguepipe.solver.mechanics import ActiveSpec, Domain, MaterialSpec, Mechanics, NegativeJacobian

RNG = np.random.default_rng(20261213)
GUCCIONE = dict(Tmax=1.0, ca0=1.0, camax=0.0, beta=2.0, l0=1.0, refl=1.2)
TONGUE_ACTIVE = dict(Tmax=0.35, ca0=4.35, camax=4.35, beta=4.75, l0=1.58, refl=2.04)


def mr(**kw):
    return MaterialSpec("mooney-rivlin", c1=0.3, c2=0.1, k=5.0, **kw)


def timr(active_spec=None, **kw):
    base = dict(c1=0.3, c2=0.1, k=5.0, c3=0.2, c4=3.0, c5=4.0, lam_max=1.1)
    base.update(kw)
    return MaterialSpec("trans-iso-mooney-rivlin", active=active_spec, **base)


def nh():
    return MaterialSpec("neo-hookean", E=1.0, v=0.3)


def random_F(scale=0.25):
    while True:
        F = np.eye(3) + scale * RNG.standard_normal((3, 3))
        if np.linalg.det(F) > 0.2:
            return F


def unit(v):
    return v / np.linalg.norm(v)


def sigma_of(spec, F, a0, ascl=0.0):
    return response.total(spec, F[None], a0[None], ascl)[0][0]


def energy_of(spec, F, a0):
    """Total strain energy W(F) per reference volume (what the stress must derive from)."""
    if spec.kind == "neo-hookean":
        return neo_hookean.energy(F, spec.E, spec.v)
    J = np.linalg.det(F)
    w = mooney_rivlin.energy(F, spec.c1, spec.c2) + uncoupled.U(J, spec.k, uncoupled.pressure_model_code(spec.pressure_model))
    if spec.kind == "trans-iso-mooney-rivlin":
        _, lt, _ = trans_iso.fibre_kinematics(F, a0)
        w = w + trans_iso.fibre_energy(lt, spec.c3, spec.c4, spec.c5, spec.lam_max)
    return float(w)


def oldroyd_fd(spec, F, a0, ascl, h=1e-6):
    """Max relative gap between J𝕔:d and the FD Oldroyd rate of τ = Jσ over random velocity gradients."""
    s, c = response.total(spec, F[None], a0[None], ascl)
    s, c = s[0], c[0]
    J = np.linalg.det(F)
    tau = J * s
    worst = 0.0
    for _ in range(3):
        l = RNG.standard_normal((3, 3))
        Fp, Fm = (I3 + h * l) @ F, (I3 - h * l) @ F
        dtau = (np.linalg.det(Fp) * sigma_of(spec, Fp, a0, ascl) - np.linalg.det(Fm) * sigma_of(spec, Fm, a0, ascl)) / (2 * h)
        lhs = dtau - l @ tau - tau @ l.T
        rhs = J * ddot4(c, 0.5 * (l + l.T))
        worst = max(worst, np.abs(lhs - rhs).max() / np.abs(lhs).max())
    return worst


# ----------------------------------------------------------------------------- materials
@pytest.mark.parametrize(
    "spec, stretch",
    [
        (mr(), None),
        (mr(pressure_model="NIKE3D"), None),
        (mr(pressure_model="Abaqus"), None),
        (mr(pressure_model="Abaqus (GOH)"), None),
        (timr(), 1.05),  # toe region of the exp-linear fibre
        (timr(), 1.3),  # linear region
        (timr(), 0.8),  # compressed fibre: no fibre stress
        (nh(), None),
    ],
)
def test_stress_derives_from_energy(spec, stretch):
    a0 = unit(RNG.standard_normal(3))
    F = random_F()
    if stretch is not None:  # put the deviatoric fibre stretch where the test wants it
        _, lt, _ = trans_iso.fibre_kinematics(F, a0)
        F = F * (stretch / lt)
    P = np.zeros((3, 3))
    h = 1e-6
    for i in range(3):
        for j in range(3):
            E = np.zeros((3, 3))
            E[i, j] = h
            P[i, j] = (energy_of(spec, F + E, a0) - energy_of(spec, F - E, a0)) / (2 * h)
    sigma_fd = P @ F.T / np.linalg.det(F)
    sigma = sigma_of(spec, F, a0)
    assert np.abs(sigma - sigma_fd).max() <= 1e-7 * max(1.0, np.abs(sigma).max())


@pytest.mark.parametrize(
    "spec",
    [
        mr(),
        mr(pressure_model="NIKE3D"),
        mr(pressure_model="Abaqus"),
        mr(pressure_model="Abaqus (GOH)"),
        timr(),
        timr(lam_max=1.01),
        nh(),
        timr(ActiveSpec(**GUCCIONE, consistent_tangent=True)),
        timr(ActiveSpec(**GUCCIONE, uncoupled=True)),
        timr(ActiveSpec(**TONGUE_ACTIVE, uncoupled=True), c3=1e-12, c4=0.0, c5=0.0, lam_max=1.0),
    ],
)
def test_tangent_is_linearisation_of_stress(spec):
    for _ in range(3):
        assert oldroyd_fd(spec, random_F(), unit(RNG.standard_normal(3)), 0.7) < 1e-6


def test_febio_active_tangent_is_the_documented_inconsistent_form():
    """Default coupled active tangent = (λ̃T′ − 2T) a⊗a⊗a⊗a; the consistent one adds (T − λ̃T′/3)(a⊗a)⊗I."""
    F, a0 = random_F(0.1), unit(RNG.standard_normal(3))
    args = tuple(GUCCIONE.values())
    _, lt, a = trans_iso.fibre_kinematics(F[None], a0[None])
    T, dT = active.tension(lt, 0.8, *args)
    assert T[0] > 0
    A = sym_outer(a)
    s_d, c_d = active.coupled(F[None], a0[None], 0.8, *args)
    s_c, c_c = active.coupled(F[None], a0[None], 0.8, *args, consistent=True)
    assert np.allclose(s_d, T[0] * A)
    assert np.allclose(c_d, (lt * dT - 2 * T)[0] * dyad(A, A))
    assert np.allclose(c_c - c_d, (T - lt * dT / 3)[0] * dyad(A, np.broadcast_to(I3, A.shape)))
    febio = timr(ActiveSpec(**GUCCIONE))
    assert oldroyd_fd(febio, F, a0, 0.8) > 1e-3  # FEBio's tangent really is not the linearisation


def test_active_tension_closed_form():
    """T = Tmax·ascl·E/(E + r²), E = exp(β(refl λ̃ − l0)) − 1; zero for l < l0 or ascl ≤ 0; T′ by FD."""
    p = dict(Tmax=0.35, ca0=4.35, camax=2.0, beta=4.75, l0=1.58, refl=2.04)
    lt = np.array([0.7, 0.78, 0.9, 1.0, 1.2])
    T, dT = active.tension(lt, 2.0, *p.values())
    E = np.exp(p["beta"] * (p["refl"] * lt - p["l0"])) - 1.0
    ref = np.where(p["refl"] * lt >= p["l0"], p["Tmax"] * 2.0 * E / (E + (p["camax"] / p["ca0"]) ** 2), 0.0)
    assert np.allclose(T, ref, rtol=1e-14, atol=0)
    assert T[0] == 0.0 and T[1] > 0.0
    h = 1e-7
    fd = (active.tension(lt[2:] + h, 2.0, *p.values())[0] - active.tension(lt[2:] - h, 2.0, *p.values())[0]) / (2 * h)
    assert np.allclose(dT[2:], fd, rtol=1e-6)
    assert np.all(active.tension(lt, 0.0, *p.values())[0] == 0.0)
    camax0 = dict(p, camax=0.0)  # camax 0 means camax = ca0: T = Tmax·ascl·(1 − e^(−βΔl))
    T0, _ = active.tension(lt[2:], 1.0, *camax0.values())
    assert np.allclose(T0, p["Tmax"] * (1 - np.exp(-p["beta"] * (p["refl"] * lt[2:] - p["l0"]))))


@pytest.mark.parametrize(
    "spec",
    [mr(), timr(), nh(), timr(ActiveSpec(**GUCCIONE)), timr(ActiveSpec(**GUCCIONE, uncoupled=True))],
)
def test_objectivity(spec):
    F, a0 = random_F(), unit(RNG.standard_normal(3))
    Q, _ = np.linalg.qr(RNG.standard_normal((3, 3)))
    if np.linalg.det(Q) < 0:
        Q = -Q
    s, c = response.total(spec, F[None], a0[None], 0.6)
    sq, cq = response.total(spec, (Q @ F)[None], a0[None], 0.6)
    assert np.allclose(sq[0], Q @ s[0] @ Q.T, atol=1e-12)
    cr = np.einsum("ia,jb,kc,ld,abcd->ijkl", Q, Q, Q, Q, c[0])
    assert np.allclose(cq[0], cr, atol=1e-10)


@pytest.mark.parametrize("spec", [mr(), timr(), timr(c3=0.0, c4=2.0), nh(), mr(pressure_model="Abaqus")])
def test_reference_state_is_stress_free(spec):
    a0 = unit(RNG.standard_normal(3))
    sigma = response.total(_effective(spec), I3[None], a0[None], 0.0)[0][0]
    assert np.abs(sigma).max() < 1e-14


def _effective(spec):
    return replace(spec, c3=trans_iso.effective_c3(spec.c3, spec.c4, spec.c5, spec.lam_max))


def test_c3_zero_rule_of_febio_4_6():
    assert trans_iso.effective_c3(0.0, 2.0, 3.0, 1.2) == pytest.approx(1.5 * np.exp(-0.4))
    assert trans_iso.effective_c3(0.5, 2.0, 3.0, 1.2) == 0.5
    assert np.isnan(trans_iso.effective_c3(0.0, 0.0, 0.0, 1.0))  # FEBio's NaN for c3 = c4 = c5 = 0
    s, cn = trans_iso.fibre_s_cn(np.array([1.3]), 1e-12, 0.0, 0.0, 1.0)  # the tongue's "fibre off"
    assert s[0] == 0.0 and cn[0] == 0.0


def test_pressure_models():
    J = np.array([0.8, 1.0, 1.3])
    for code in range(4):
        h = 1e-6
        assert uncoupled.U(1.0, 7.0, code) == pytest.approx(0.0, abs=1e-15)
        assert np.allclose(uncoupled.dU(J, 7.0, code), (uncoupled.U(J + h, 7.0, code) - uncoupled.U(J - h, 7.0, code)) / (2 * h), rtol=1e-7)
        assert np.allclose(uncoupled.ddU(J, 7.0, code), (uncoupled.dU(J + h, 7.0, code) - uncoupled.dU(J - h, 7.0, code)) / (2 * h), rtol=1e-6)
    assert uncoupled.pressure_model_code("default") == 0 and uncoupled.pressure_model_code("NIKE3D") == 1
    with pytest.raises(ValueError, match="pressure_model"):
        uncoupled.pressure_model_code("bogus")


# ----------------------------------------------------------------------------- meshes
def cube_hex(n, size=1.0):
    """(X, hex8 conn) of an n³ grid on [0, size]³ in FEBio node order."""
    g = np.linspace(0.0, size, n + 1)
    X = np.array([[x, y, z] for z in g for y in g for x in g])

    def idx(i, j, k):
        return (k * (n + 1) + j) * (n + 1) + i

    H = [
        [idx(i, j, k), idx(i + 1, j, k), idx(i + 1, j + 1, k), idx(i, j + 1, k),
         idx(i, j, k + 1), idx(i + 1, j, k + 1), idx(i + 1, j + 1, k + 1), idx(i, j + 1, k + 1)]
        for k in range(n) for j in range(n) for i in range(n)
    ]
    return X, np.array(H)


def hex_to_tet(H):
    """Six Kuhn tets per hex (conforming, positively oriented on an undistorted grid)."""
    paths = [(1, 2), (1, 5), (3, 2), (3, 7), (4, 5), (4, 7)]
    return np.array([[h[0], h[a], h[b], h[6]] for h in H for a, b in paths])


def fix_orientation(X, T):
    d = np.einsum("mi,mi->m", X[T[:, 1]] - X[T[:, 0]], np.cross(X[T[:, 2]] - X[T[:, 0]], X[T[:, 3]] - X[T[:, 0]]))
    T = T.copy()
    T[d < 0] = T[d < 0][:, [0, 2, 1, 3]]
    return T


def distorted_cube(n=2, amp=0.05):
    X, H = cube_hex(n)
    inner = np.all((X > 1e-9) & (X < 1 - 1e-9), axis=1)
    X = X.copy()
    X[inner] += amp * RNG.standard_normal((inner.sum(), 3))
    return X, H


def random_fibres(m):
    f = RNG.standard_normal((m, 3))
    return f / np.linalg.norm(f, axis=1)[:, None]


def fd_stiffness(mech, u, ascl, h=1e-6):
    n = u.size
    K = np.zeros((n, n))
    for dof in range(n):
        du = np.zeros(n)
        du[dof] = h
        du = du.reshape(u.shape)
        K[:, dof] = ((mech.internal_force(u + du, ascl) - mech.internal_force(u - du, ascl)) / (2 * h)).ravel()
    return K


# ----------------------------------------------------------------------------- assembly
ASSEMBLY_CASES = [
    ("tet4", mr()),
    ("tet4", timr(ActiveSpec(**GUCCIONE, consistent_tangent=True))),
    ("tet4", nh()),
    ("hex8", mr()),  # three-field
    ("hex8", timr(ActiveSpec(**GUCCIONE, consistent_tangent=True))),  # three-field + coupled active
    ("hex8", timr(ActiveSpec(**GUCCIONE, uncoupled=True), pressure_model="NIKE3D")),
    ("hex8", nh()),  # displacement hex8
    ("hex8-displacement", timr(ActiveSpec(**GUCCIONE, consistent_tangent=True))),  # uncoupled, forced displacement
]


@pytest.mark.parametrize("backend", ["numba", "numpy"])
@pytest.mark.parametrize("elem_type, spec", ASSEMBLY_CASES)
def test_assembled_stiffness_matches_fd_of_internal_force(elem_type, spec, backend):
    X, H = distorted_cube(2)
    conn = fix_orientation(X, hex_to_tet(H)) if elem_type == "tet4" else H
    free = np.ones(X.shape, bool)
    free[X[:, 2] < 1e-9] = False
    presc = ~free
    presc[0] = False  # a fixed (neither free nor prescribed) node as well
    formulation = "displacement" if elem_type.endswith("-displacement") else "auto"
    dom = Domain("body", elem_type.split("-")[0], conn, spec, fibres=random_fibres(len(conn)), formulation=formulation)
    mech = Mechanics(X, [dom], free, presc, backend=backend)
    u = 0.06 * RNG.standard_normal(X.shape)
    f, K_ff, K_fp = mech.force_and_stiffness(u, [0.8])
    assert np.allclose(f, mech.internal_force(u, [0.8]))
    Kfd = fd_stiffness(mech, u, [0.8])
    scale = np.abs(Kfd).max()
    assert np.abs(K_ff.toarray() - Kfd[np.ix_(mech.free_dofs, mech.free_dofs)]).max() < 1e-6 * scale
    assert np.abs(K_fp.toarray() - Kfd[np.ix_(mech.free_dofs, mech.prescribed_dofs)]).max() < 1e-6 * scale
    assert K_fp.shape == (mech.n_free, mech.n_prescribed) == (int(free.sum()), int(presc.sum()))


def test_febio_default_stiffness_is_symmetric_and_numba_equals_numpy():
    X, H = distorted_cube(2)
    T = fix_orientation(X, hex_to_tet(H))
    free = np.ones(X.shape, bool)
    free[X[:, 2] < 1e-9] = False
    u = 0.05 * RNG.standard_normal(X.shape)
    doms = [
        Domain("muscle", "tet4", T[: len(T) // 2], timr(ActiveSpec(**GUCCIONE)), fibres=random_fibres(len(T) // 2)),
        Domain("mucosa", "tet4", T[len(T) // 2 :], mr()),
    ]
    ascl = [np.linspace(0.2, 1.0, len(T) // 2), 0.0]
    a = Mechanics(X, doms, free, backend="numba")
    b = Mechanics(X, doms, free, backend="numpy")
    assert a.symmetric
    fa, Ka, _ = a.force_and_stiffness(u, ascl)
    fb, Kb, _ = b.force_and_stiffness(u, ascl)
    assert np.abs(fa - fb).max() < 1e-12 * np.abs(fb).max()
    assert abs(Ka - Kb).max() < 1e-12 * abs(Kb).max()
    assert abs(Ka - Ka.T).max() < 1e-12 * abs(Ka).max()
    oa, ob = a.element_output(u, ascl), b.element_output(u, ascl)
    for da, db in zip(oa, ob, strict=True):
        assert np.allclose(da["stress"], db["stress"], rtol=1e-10, atol=1e-14)
        assert np.allclose(da["J"], db["J"], rtol=1e-12)


def test_consistent_active_option_is_unsymmetric():
    X, H = cube_hex(1)
    spec = timr(ActiveSpec(**GUCCIONE, consistent_tangent=True))
    mech = Mechanics(X, [Domain("b", "hex8", H, spec, fibres=random_fibres(1))], np.ones(X.shape, bool))
    assert not mech.symmetric
    K, _ = mech.stiffness(0.02 * RNG.standard_normal(X.shape), [1.0])
    assert abs(K - K.T).max() > 1e-8


def test_free_dofs_are_node_major():
    X, H = cube_hex(1)
    free = np.ones(X.shape, bool)
    free[0, 1] = False
    free[3, :] = False
    mech = Mechanics(X, [Domain("b", "hex8", H, mr())], free)
    assert np.array_equal(mech.free_dofs, np.flatnonzero(free.ravel()))
    u = np.zeros(X.shape)
    u[:, 0] = 0.1 * X[:, 0]
    f = mech.internal_force(u)
    K, _ = mech.stiffness(u)
    du = np.zeros(X.size)
    du[mech.free_dofs[5]] = 1e-6
    df = (mech.internal_force(u + du.reshape(X.shape)) - f).ravel()[mech.free_dofs] / 1e-6
    assert np.allclose(df, K[:, 5].toarray().ravel(), rtol=1e-4, atol=1e-6)


# ----------------------------------------------------------------------------- homogeneous problems
def newton_solve(mech, u_target, ascl, steps=10, tol=1e-11, maxit=30):
    """Incremental full Newton: prescribed values (non-free entries of u_target) and ascl ramped in steps."""
    fd = mech.free_dofs
    u = np.zeros_like(u_target)
    pd = mech.prescribed_dofs
    for step in range(1, steps + 1):
        frac = step / steps
        a = None if ascl is None else [frac * x for x in ascl]
        dup = u_target.ravel()[pd] / steps
        if len(pd):  # predictor from the prescribed increment (FEBio's F_d = −K_fp Δu_p)
            _, K, Kp = mech.force_and_stiffness(u, a)
            u.ravel()[fd] += spsolve(sparse.csc_matrix(K), -(Kp @ dup))
            u.ravel()[pd] += dup
        for _ in range(maxit):
            f, K, _ = mech.force_and_stiffness(u, a)
            r = -f.ravel()[fd]
            if np.linalg.norm(r) < tol:
                break
            u.ravel()[fd] += spsolve(sparse.csc_matrix(K), r)
        else:
            raise AssertionError("Newton did not converge")
    return u


def symmetry_bcs(X, stretch_x=None):
    """Free mask and initial u for a unit cube with symmetry planes x=0, y=0, z=0 (and x=1 prescribed)."""
    free = np.ones(X.shape, bool)
    free[X[:, 0] < 1e-9, 0] = False
    free[X[:, 1] < 1e-9, 1] = False
    free[X[:, 2] < 1e-9, 2] = False
    u = np.zeros(X.shape)
    presc = np.zeros(X.shape, bool)
    if stretch_x is not None:
        tip = X[:, 0] > 1 - 1e-9
        free[tip, 0] = False
        presc[tip, 0] = True
        u[tip, 0] = stretch_x - 1.0
    return free, presc, u


@pytest.mark.parametrize("elem_type", ["tet4", "hex8"])
def test_uniaxial_mooney_rivlin_matches_analytic(elem_type):
    """Nearly incompressible MR bar: σ_xx = 2(λ² − 1/λ)(c1 + c2/λ) (incompressible limit), σ_yy = σ_zz = 0."""
    X, H = cube_hex(2)
    conn = fix_orientation(X, hex_to_tet(H)) if elem_type == "tet4" else H
    c1, c2, k = 0.3, 0.1, 3000.0
    lam = 1.4
    free, presc, u0 = symmetry_bcs(X, stretch_x=lam)
    mech = Mechanics(X, [Domain("bar", elem_type, conn, MaterialSpec("mooney-rivlin", c1=c1, c2=c2, k=k))], free, presc)
    u = newton_solve(mech, u0, None)
    out = mech.element_output(u)[0]
    s = out["stress"]
    expected = 2 * (lam**2 - 1 / lam) * (c1 + c2 / lam)
    assert np.allclose(s[:, 0], s[0, 0], rtol=1e-9)  # homogeneous
    assert s[0, 0] == pytest.approx(expected, rel=2e-3)
    assert np.abs(s[:, 1:]).max() < 1e-8 * s[0, 0]
    assert np.allclose(out["J"], 1.0, atol=1e-3)
    # lateral stretch equals 1/√λ (incompressible) to the same order
    assert u[X[:, 1] > 1 - 1e-9, 1] + 1 == pytest.approx(lam**-0.5, rel=1e-3)


def test_patch_test_linear_field_gives_uniform_stress():
    X, H = distorted_cube(3, amp=0.06)
    T = fix_orientation(X, hex_to_tet(H))
    A = 0.08 * RNG.standard_normal((3, 3))
    u = X @ A.T
    spec = timr(ActiveSpec(**GUCCIONE))
    a0 = unit(np.array([1.0, 2.0, 0.5]))
    mech = Mechanics(X, [Domain("p", "tet4", T, spec, fibres=np.tile(a0, (len(T), 1)))], np.ones(X.shape, bool))
    out = mech.element_output(u, [0.5])[0]
    F = I3 + A
    expected = response.total(_effective(spec), F[None], a0[None], 0.5)[0][0]
    exp6 = np.array([expected[0, 0], expected[1, 1], expected[2, 2], expected[0, 1], expected[1, 2], expected[0, 2]])
    assert np.allclose(out["stress"], exp6[None], rtol=1e-9, atol=1e-12)
    f = mech.internal_force(u, [0.5])
    interior = np.all((X > 1e-9) & (X < 1 - 1e-9), axis=1)
    assert np.abs(f[interior]).max() < 1e-12 * np.abs(f).max()
    # hex8 patch (three-field) too
    mh = Mechanics(X, [Domain("p", "hex8", H, spec, fibres=np.tile(a0, (len(H), 1)))], np.ones(X.shape, bool))
    oh = mh.element_output(u, [0.5])[0]
    assert np.allclose(oh["stress"], exp6[None], rtol=1e-9, atol=1e-12)


def test_free_active_contraction_obeys_the_tension_law():
    """Coupled active bar, symmetry BCs only: equilibrium σ = 0, i.e. passive σ_xx = −T(λ̃) at the final λ̃."""
    X, H = cube_hex(1)
    act = ActiveSpec(**TONGUE_ACTIVE)
    spec = MaterialSpec("trans-iso-mooney-rivlin", c1=0.03, c2=0.01, k=30.0, c3=1e-12, lam_max=1.0, active=act)
    free, _, u0 = symmetry_bcs(X)
    fib = np.tile([1.0, 0.0, 0.0], (len(H), 1))
    mech = Mechanics(X, [Domain("m", "hex8", H, spec, fibres=fib)], free)
    ascl = 1.0
    u = newton_solve(mech, u0, [ascl])
    lam = 1.0 + u[X[:, 0] > 0.5, 0][0]
    mu = 1.0 + u[X[:, 1] > 0.5, 1][0]
    assert lam < 0.9 and mu > 1.0  # it shortens along the fibre and bulges across
    J = lam * mu * mu
    lt = J ** (-1 / 3) * lam
    T, _ = active.tension(np.array([lt]), ascl, *TONGUE_ACTIVE.values())
    passive = MaterialSpec("mooney-rivlin", c1=0.03, c2=0.01, k=30.0)
    sp = sigma_of(passive, np.diag([lam, mu, mu]), np.array([1.0, 0, 0]))
    assert sp[0, 0] == pytest.approx(-T[0], rel=1e-8)
    assert sp[1, 1] == pytest.approx(0.0, abs=1e-9)
    assert J < 1.0  # the coupled class is not volume preserving (FEBio: J ≠ 1 under contraction)
    out = mech.element_output(u, [ascl])[0]
    assert np.abs(out["stress"]).max() < 1e-9


def test_negative_jacobian_is_raised_for_an_inverted_element():
    X, H = cube_hex(1)
    T = fix_orientation(X, hex_to_tet(H))
    mech = Mechanics(X, [Domain("b", "tet4", T, mr())], np.ones(X.shape, bool))
    u = np.zeros(X.shape)
    u[7] = [-2.0, -2.0, -2.0]  # node (1,1,1), in every Kuhn tet, pushed through the cube
    with pytest.raises(NegativeJacobian) as err:
        mech.internal_force(u)
    assert err.value.n_elements >= 1
    with pytest.raises(NegativeJacobian):
        mech.stiffness(u)
    with pytest.raises(NegativeJacobian):
        Mechanics(X, [Domain("b", "tet4", T[:, [1, 0, 2, 3]], mr())], np.ones(X.shape, bool))


def test_formulation_defaults_follow_febio():
    assert elements.resolve_formulation("auto", "tet4", True) == "displacement"
    assert elements.resolve_formulation("auto", "hex8", True) == "three-field"
    assert elements.resolve_formulation("auto", "hex8", False) == "displacement"
    with pytest.raises(ValueError):
        elements.resolve_formulation("three-field", "hex8", False)


def test_bad_domain_input_is_a_clear_error():
    X, H = cube_hex(1)
    free = np.ones(X.shape, bool)
    with pytest.raises(ValueError, match="needs fibres"):
        Mechanics(X, [Domain("m", "hex8", H, timr())], free)
    with pytest.raises(ValueError, match="out of range"):
        Mechanics(X, [Domain("m", "hex8", H + 100, mr())], free)
    with pytest.raises(ValueError, match="k > 0"):
        Mechanics(X, [Domain("m", "hex8", H, MaterialSpec("mooney-rivlin", c1=1.0))], free)


def test_reference_gradients_follow_febio_rounding():
    """F at u = 0 of a unit hex is the identity up to FEBio's own rounding (a stable, deterministic pattern)."""
    X, H = cube_hex(1)
    G, w0 = elements.reference_gradients(X[H], "hex8")
    F = elements.deformation_gradient(X[H], G)
    assert np.abs(F - I3).max() < 1e-15
    assert np.allclose(w0.sum(), 1.0)
    Gt, wt = elements.reference_gradients(X[fix_orientation(X, hex_to_tet(H))], "tet4")
    assert np.allclose(wt.sum(), 1.0)
    assert np.allclose(Gt.sum(axis=2), 0.0, atol=1e-14)


def test_three_field_tet4_equals_displacement_tet4():
    """With one point the three-field tet is the displacement tet (docs/design/febio-reference.md §4: checked in FEBio)."""
    X, H = distorted_cube(2)
    T = fix_orientation(X, hex_to_tet(H))
    free = np.ones(X.shape, bool)
    free[X[:, 2] < 1e-9] = False
    u = 0.05 * RNG.standard_normal(X.shape)
    spec = timr(ActiveSpec(**GUCCIONE))
    fib = random_fibres(len(T))
    a = Mechanics(X, [Domain("d", "tet4", T, spec, fibres=fib)], free)
    b = Mechanics(X, [Domain("d", "tet4", T, spec, fibres=fib, formulation="three-field")], free)
    fa, Ka, _ = a.force_and_stiffness(u, [0.7])
    fb, Kb, _ = b.force_and_stiffness(u, [0.7])
    assert np.allclose(fa, fb, rtol=1e-10, atol=1e-13)
    assert abs(Ka - Kb).max() < 1e-10 * abs(Ka).max()


@pytest.mark.slow
def test_threaded_kernels_equal_the_numpy_path(monkeypatch):
    """threads=2 runs the prange element loop (compiles a second kernel: slow)."""
    from tonguepipe.solver import kernels

    X, H = distorted_cube(2)
    free = np.ones(X.shape, bool)
    free[X[:, 2] < 1e-9] = False
    u = 0.05 * RNG.standard_normal(X.shape)
    doms = [Domain("h", "hex8", H, timr(ActiveSpec(**GUCCIONE)), fibres=random_fibres(len(H)))]
    ref = Mechanics(X, doms, free, backend="numpy").force_and_stiffness(u, [0.5])
    try:
        f, K, _ = Mechanics(X, doms, free, backend="numba", threads=2).force_and_stiffness(u, [0.5])
    finally:
        kernels.set_threads(1)
    assert np.allclose(f, ref[0], rtol=1e-12, atol=1e-14)
    assert abs(K - ref[1]).max() < 1e-12 * abs(K).max()


@pytest.mark.parametrize("backend", ["numba", "numpy"])
@pytest.mark.parametrize(
    "spec, iso_stab",
    [(mr(), False), (mr(), True), (timr(ActiveSpec(**GUCCIONE, consistent_tangent=True)), False)],
)
def test_ut4_stiffness_matches_fd_of_internal_force(spec, iso_stab, backend):
    """UT4 (FEBio's ut4-solid): nodal part (1 − α) on node-averaged F plus element part α; K is exact."""
    X, H = distorted_cube(2)
    T = fix_orientation(X, hex_to_tet(H))
    free = np.ones(X.shape, bool)
    free[X[:, 2] < 1e-9] = False
    presc = ~free
    dom = Domain("b", "tet4", T, spec, fibres=random_fibres(len(T)), formulation="ut4", ut4_iso_stab=iso_stab)
    mech = Mechanics(X, [dom], free, presc, backend=backend)
    u = 0.05 * RNG.standard_normal(X.shape)
    f, K_ff, K_fp = mech.force_and_stiffness(u, [0.8])
    Kfd = fd_stiffness(mech, u, [0.8])
    scale = np.abs(Kfd).max()
    assert np.abs(K_ff.toarray() - Kfd[np.ix_(mech.free_dofs, mech.free_dofs)]).max() < 1e-6 * scale
    assert np.abs(K_fp.toarray() - Kfd[np.ix_(mech.free_dofs, mech.prescribed_dofs)]).max() < 1e-6 * scale


def test_ut4_reduces_to_the_element_for_a_homogeneous_field():
    """Linear field: every nodal F equals the element F, so UT4 gives the plain tet4 forces (any α)."""
    X, H = distorted_cube(2)
    T = fix_orientation(X, hex_to_tet(H))
    u = X @ (0.07 * RNG.standard_normal((3, 3))).T
    free = np.ones(X.shape, bool)
    plain = Mechanics(X, [Domain("d", "tet4", T, mr())], free)
    ut4 = Mechanics(X, [Domain("d", "tet4", T, mr(), formulation="ut4", ut4_alpha=0.3)], free)
    assert np.allclose(ut4.internal_force(u), plain.internal_force(u), rtol=1e-10, atol=1e-13)
    with pytest.raises(ValueError, match="tet4"):
        Mechanics(X, [Domain("d", "hex8", H, mr(), formulation="ut4")], free)


# ----------------------------------------------------------------------------- the numba point laws
@pytest.mark.parametrize("spec", [mr(), mr(pressure_model="Abaqus"), timr(), timr(active_spec=ActiveSpec(**GUCCIONE)),
                                  timr(active_spec=ActiveSpec(uncoupled=True, **GUCCIONE)), nh()])
def test_numba_point_law_equals_its_numpy_reference(spec):
    """materials.point.material (the law the element kernels call) = response.total, σ and D, to 1e-12."""
    from tonguepipe.solver.materials import layout, point
    from tonguepipe.solver.materials.tensors import to_voigt6x6

    kind, prm = layout.pack(spec, trans_iso.effective_c3(spec.c3, spec.c4, spec.c5, spec.lam_max))
    assert prm.shape == (layout.SIZE,) and kind == layout.KIND_CODES[spec.kind]
    for _ in range(4):
        F = random_F()
        a0 = unit(RNG.standard_normal(3))
        F = F @ (np.eye(3) + 0.3 * np.outer(a0, a0))   # stretch the fibre into the toe/linear range
        s, D = np.empty((3, 3)), np.empty((6, 6))
        point.material(F, np.linalg.det(F), a0, 0.7, kind, prm, False, 0.0, True, s, D, np.empty((11, 3, 3)),
                       np.empty(3))
        s_ref, c_ref = response.total(spec, F[None], a0[None], 0.7)
        np.testing.assert_allclose(s, s_ref[0], rtol=0, atol=1e-12 * np.abs(s_ref).max())
        np.testing.assert_allclose(D, to_voigt6x6(c_ref)[0], rtol=0, atol=1e-12 * np.abs(c_ref).max())
