"""Reactive plasticity (materials/plasticity.py and its numba twin plasticity_jit.py) against what FEBio's
source states: the flow curves' bond families reproduce the homogenised yield curve they are built from, a
point stays elastic below yield (stress and secant tangent of the base law), plastic flow returns the yielded
family to its yield surface and is kept on unloading, the law is objective, FEBio's secant tangent is the
linearisation of the stress (it is a finite-difference one), and the compiled kernels agree with the numpy
reference step for step; reactive plastic damage breaks yielded (and intact) bonds by its CDFs with the mass
balance of FEBio's material point and keeps the damage on unloading. The natural neo-Hookean base law is verified with the other laws in
test_solver_laws.py."""

from __future__ import annotations

import numpy as np
import pytest
from _fixtures import node

from tonguepipe.solver.materials.base import Points
from tonguepipe.solver.materials.build import Builder
from tonguepipe.solver.materials.plasticity import _vms, flow_curve
from tonguepipe.solver.materials.tensors import I3, ddot4

BASES = {"neo-Hookean": node("neo-Hookean", E=1.0, v=0.3),
         "isotropic elastic": node("isotropic elastic", E=1.0, v=0.3),
         "natural neo-Hookean": node("natural neo-Hookean", E=1.0, v=0.3)}
CRITERIA = {"von Mises": node("DC von Mises stress"), "Deshpande-Fleck": node("DC Deshpande-Fleck", beta=0.5)}
ONE_FAMILY = node("PFC paper", Y0=0.05, Ymax=0.05, w0=1.0, we=0.0, nf=1)
THREE_FAMILIES = node("PFC paper", Y0=0.04, Ymax=0.1, w0=0.5, we=0.1, nf=3, r=0.8)


def plastic(base="neo-Hookean", crit="von Mises", flow=ONE_FAMILY, **params):
    return Builder(lambda lc, t: 1.0).law(node("reactive plasticity", {
        "elastic": [BASES[base]], "yield_criterion": [CRITERIA[crit]], "flow_curve": [flow]}, **params))


def stretch(lam):
    """Uniaxial stretch with lateral contraction (≈ isochoric) plus a little shear, as one point."""
    F = np.diag([lam, lam ** -0.5, lam ** -0.5])
    F[0, 1] = 0.02
    return F[None]


def committed(law, Fs):
    """The committed point state after the steps F of Fs (one point)."""
    state = {}
    law.init_state_tree(Points(I3[None], state=state))
    for F in Fs:
        law.commit_tree(Points(F, state=state))
    return state


def evaluate(law, state, F, want_c=True, reference=False):
    """σ, 𝕔 and the updated trial state of one evaluation from the committed ``state`` (not changed)."""
    st = {k: v.copy() for k, v in state[law].items()}
    s, c = law._run(st, Points(F, state=state), want_c, reference=reference)
    return s[0], (None if c is None else c[0]), st


def test_flow_curves_reproduce_their_homogenised_yield_curve():
    """FEBio's InitFlowCurve: with all families i ≤ m yielded, the yield stress grows by
    (K_y,m+1 − K_y,m)(1 − Σ_{j≤m} w_j), so the homogenised curve passes through the flow curve's points."""
    Ky, w = flow_curve(node("PFC paper", Y0=0.04, Ymax=0.1, w0=0.5, we=0.1, nf=4, r=1.0))
    assert Ky[0] == 0.04 and w.sum() == pytest.approx(1.0) and w[-1] == 0.1
    Kp = Ky[0] + np.concatenate([[0.0], np.cumsum(np.diff(Ky) * (1 - np.cumsum(w[:-2])))])
    np.testing.assert_allclose(Kp, np.linspace(0.04, 0.1, 4), rtol=1e-14)
    pts = [(0.01, 0.02), (0.03, 0.045), (0.07, 0.06)]
    user = node("PFC user", {"plastic_response": [node("point", points=pts)]})
    Ky, w = flow_curve(user)
    np.testing.assert_allclose(Ky, [0.02, 0.06, 0.14], rtol=1e-14)     # K_y = E_y ε, E_y the first slope
    Kp = Ky[0] + np.concatenate([[0.0], np.cumsum(np.diff(Ky) * (1 - np.cumsum(w[:-2])))])
    np.testing.assert_allclose(Kp, [y for _, y in pts], rtol=1e-14)
    assert w.sum() == pytest.approx(1.0) and w[-1] == 0.0
    assert flow_curve(ONE_FAMILY)[0].tolist() == [0.05]
    with pytest.raises(ValueError, match="w0 \\+ we"):
        flow_curve(node("PFC paper", Y0=0.04, Ymax=0.1, w0=0.8, we=0.3, nf=3))


@pytest.mark.parametrize("base", sorted(BASES))
def test_elastic_below_yield(base):
    law = plastic(base, flow=node("PFC paper", Y0=10.0, Ymax=10.0, w0=1.0, we=0.0, nf=1))
    F = stretch(1.1)
    s, c, st = evaluate(law, committed(law, []), F)
    sb, cb = Builder(lambda lc, t: 1.0).law(BASES[base]).stress_tangent(Points(F), True)
    np.testing.assert_allclose(s, sb[0], rtol=1e-14, atol=1e-15)
    np.testing.assert_allclose(c, cb[0], atol=1e-6 * np.abs(cb).max())   # FEBio's secant: forward FD
    assert not st["w"].any()


@pytest.mark.parametrize("crit", sorted(CRITERIA))
@pytest.mark.parametrize("base", sorted(BASES))
def test_plastic_flow_returns_to_the_yield_surface_and_is_kept(base, crit):
    law = plastic(base, crit)
    F = stretch(1.12)
    s, _, st = evaluate(law, committed(law, []), F, want_c=False)
    assert st["w"][0, 0] == 1.0                                  # the one family yielded, all its mass
    # FEBio's return map stops at |Φ − K_y| ≤ rtol (of the parabola fit, every third iterate: at large trial
    # stresses the accepted Φ may be the fit's, not the stress's, as in FEBio; 12 % stretch is well inside)
    assert abs(law._criterion(s) - 0.05) <= 1e-4
    sb = Builder(lambda lc, t: 1.0).law(BASES[base]).stress(Points(F))[0]
    assert law._criterion(sb) > 2 * 0.05                        # ... far below the elastic trial stress
    state = committed(law, [F])
    assert state[law]["byld"][0, 0] and not np.allclose(state[law]["Fus"][0, 0], I3)
    s0 = evaluate(law, state, I3[None], want_c=False)[0]
    assert np.abs(s0).max() > 1e-3                              # residual stress after unloading


def test_hardening_families_yield_in_turn():
    law = plastic(flow=THREE_FAMILIES)
    Ky = law.Ky
    yielded = []
    for lam in (1.02, 1.06, 1.1, 1.2, 1.3):
        st = evaluate(law, committed(law, []), stretch(lam), want_c=False)[2]
        yielded.append(int((st["w"][0] > 0).sum()))
    assert yielded == sorted(yielded) and yielded[0] < yielded[-1] == len(Ky)


@pytest.mark.parametrize("crit", sorted(CRITERIA))
def test_objectivity(crit):
    law = plastic(crit=crit, flow=THREE_FAMILIES)
    rng = np.random.default_rng(18)
    R, _ = np.linalg.qr(rng.standard_normal((3, 3)))
    R *= np.sign(np.linalg.det(R))
    F = stretch(1.2)
    s, c, _ = evaluate(law, committed(law, []), F)
    sr, cr, _ = evaluate(law, committed(law, []), R @ F)
    np.testing.assert_allclose(sr, R @ s @ R.T, atol=1e-10 * np.abs(s).max())
    np.testing.assert_allclose(cr, np.einsum("ia,jb,kc,ld,abcd->ijkl", R, R, R, R, c),
                               atol=1e-5 * np.abs(c).max())


@pytest.mark.parametrize("lam", [1.01, 1.2])
@pytest.mark.parametrize("base", sorted(BASES))
def test_secant_tangent_is_the_linearisation_of_the_stress(base, lam):
    """The FD Oldroyd rate of τ = Jσ (each evaluation from the same committed state) equals J𝕔:d, in the
    elastic range and with plastic flow, to the accuracy of FEBio's forward difference."""
    law = plastic(base, flow=THREE_FAMILIES)
    state = committed(law, [stretch(1.0 + (lam - 1) / 2)])
    F = stretch(lam)
    s, c, _ = evaluate(law, state, F)
    rng = np.random.default_rng(3)
    l = rng.standard_normal((3, 3))
    h = 1e-6

    def tau(G):
        return np.linalg.det(G) * evaluate(law, state, G[None], want_c=False)[0]
    dtau = (tau((I3 + h * l) @ F[0]) - tau((I3 - h * l) @ F[0])) / (2 * h)
    lhs = dtau - l @ (np.linalg.det(F[0]) * s) - (np.linalg.det(F[0]) * s) @ l.T
    rhs = np.linalg.det(F[0]) * ddot4(c, 0.5 * (l + l.T))
    assert np.abs(lhs - rhs).max() <= 1e-4 * np.abs(lhs).max()


@pytest.mark.parametrize("crit", sorted(CRITERIA))
@pytest.mark.parametrize("base", sorted(BASES))
def test_numba_kernels_match_the_numpy_reference(base, crit):
    law = plastic(base, crit, flow=THREE_FAMILIES)
    assert law._jit is not None
    Fs = [stretch(lam) for lam in (1.05, 1.15, 1.1, 0.95)]           # load, further, unload, reverse
    for k in range(len(Fs)):
        state = committed(law, Fs[:k])
        s, c, st = evaluate(law, state, Fs[k])
        s_ref, c_ref, st_ref = evaluate(law, state, Fs[k], reference=True)
        np.testing.assert_allclose(s, s_ref, rtol=1e-10, atol=1e-13)
        np.testing.assert_allclose(c, c_ref, atol=1e-5 * np.abs(c_ref).max())
        for key in ("w", "byld"):
            np.testing.assert_array_equal(st[key], st_ref[key])
        np.testing.assert_allclose(st["Fvs"], st_ref["Fvs"], rtol=1e-10, atol=1e-13)
    assert _vms(s) > 0


# --- reactive plastic damage (plastic_damage.py) ------------------------------------------------------
WEIBULL = node("CDF Weibull", Dmax=1.0, alpha=2.0, mu=0.1, ploc=0.0)


def plastic_damage(base="neo-Hookean", crit="von Mises", flow=THREE_FAMILIES, damage=True, elastic_damage=False):
    props = {"elastic": [BASES[base]], "yield_criterion": [CRITERIA[crit]], "flow_curve": [flow]}
    if damage:
        props |= {"plastic_damage": [WEIBULL], "plastic_damage_criterion": [node("DC octahedral shear strain")]}
    if elastic_damage:
        props |= {"elastic_damage": [node("CDF Weibull", Dmax=1.0, alpha=2.0, mu=0.5, ploc=0.0)],
                  "elastic_damage_criterion": [node("DC octahedral shear strain")]}
    return Builder(lambda lc, t: 1.0).law(node("reactive plastic damage", props))


def test_plastic_damage_breaks_yielded_bonds_and_keeps_the_mass_balance():
    """w_y,i = (1 − dy_i)(1 − d_i) w_i with dy_i = CDF(Ξ of F_p), and intact + Σ w_y + Σ damage = 1."""
    law = plastic_damage(elastic_damage=True)
    undamaged = plastic_damage(damage=False)
    F = stretch(1.3)
    s, _, st = evaluate(law, committed(law, []), F, want_c=False)
    s0, _, st0 = evaluate(undamaged, committed(undamaged, []), F, want_c=False)
    yielding = st["byldt"][0]
    assert yielding.any() and (st["dy"][0][yielding] > 0).all()
    np.testing.assert_allclose(st["wy"][0], (1 - st["dy"][0]) * (1 - st["di"][0, :-1]) * law.fw[:-1] * yielding,
                               rtol=1e-14)
    assert st["di"][0, -1] > 0                                        # the elastic bonds are damaged too
    intact = 1 - st["wy"][0].sum() - st["d"][0].sum()
    assert 0 < intact < 1
    assert np.abs(s).max() < np.abs(s0).max()                         # broken bonds carry no stress
    np.testing.assert_array_equal(st0["wy"][0] > 0, yielding)         # damage does not change who yields


def test_plastic_damage_is_kept_on_unloading():
    law = plastic_damage()
    state = committed(law, [stretch(1.3)])
    dy = state[law]["dy"][0].copy()
    Eym = state[law]["Eym"][0].copy()
    assert (Eym > 0).any()
    st = evaluate(law, state, stretch(1.05), want_c=False)[2]
    np.testing.assert_allclose(st["dy"][0], dy, rtol=1e-14)          # Ξ_y = max(now, committed maximum)


def test_plastic_damage_return_map_reaches_the_yield_surface():
    law = plastic_damage(flow=ONE_FAMILY, damage=False)
    F = stretch(1.12)
    st = evaluate(law, committed(law, []), F, want_c=False)[2]
    Fv = F[0] @ st["Fvs"][0, 0]
    assert abs(law._criterion(law._sb(Fv, None, 0)) - 0.05) <= 1e-3 * 0.05
    assert abs(st["Kv"][0, 0] - law._criterion(law._sb(Fv, None, 0))) < 1e-15


@pytest.mark.parametrize("lam", [1.01, 1.2])
def test_plastic_damage_objectivity_and_secant_tangent(lam):
    law = plastic_damage(damage=False)
    state = committed(law, [stretch(1.0 + (lam - 1) / 2)])
    F = stretch(lam)
    s, c, _ = evaluate(law, state, F)
    R, _ = np.linalg.qr(np.random.default_rng(5).standard_normal((3, 3)))
    R *= np.sign(np.linalg.det(R))
    sr, cr, _ = evaluate(law, state, R @ F)
    np.testing.assert_allclose(sr, R @ s @ R.T, atol=1e-10 * np.abs(s).max())
    np.testing.assert_allclose(cr, np.einsum("ia,jb,kc,ld,abcd->ijkl", R, R, R, R, c),
                               atol=1e-5 * np.abs(c).max())
    l = np.random.default_rng(3).standard_normal((3, 3))
    h = 1e-6

    def tau(G):
        return np.linalg.det(G) * evaluate(law, state, G[None], want_c=False)[0]
    dtau = (tau((I3 + h * l) @ F[0]) - tau((I3 - h * l) @ F[0])) / (2 * h)
    J = np.linalg.det(F[0])
    lhs = dtau - l @ (J * s) - (J * s) @ l.T
    assert np.abs(lhs - J * ddot4(c, 0.5 * (l + l.T))).max() <= 1e-4 * np.abs(lhs).max()


@pytest.mark.parametrize("elastic_damage", [False, True])
@pytest.mark.parametrize("base", sorted(BASES))
def test_plastic_damage_numba_kernels_match_the_numpy_reference(base, elastic_damage):
    law = plastic_damage(base, "Deshpande-Fleck" if elastic_damage else "von Mises", elastic_damage=elastic_damage)
    assert law._dmg is not None
    Fs = [stretch(lam) for lam in (1.05, 1.2, 1.1, 0.95)]
    for k in range(len(Fs)):
        state = committed(law, Fs[:k])
        s, c, st = evaluate(law, state, Fs[k])
        s_ref, c_ref, st_ref = evaluate(law, state, Fs[k], reference=True)
        np.testing.assert_allclose(s, s_ref, rtol=1e-10, atol=1e-13)
        np.testing.assert_allclose(c, c_ref, atol=1e-5 * np.abs(c_ref).max())
        for key in ("byld", "byldt"):
            np.testing.assert_array_equal(st[key], st_ref[key])
        for key in ("wy", "dy", "di", "d", "Eyt", "Etrial", "Fvs"):
            np.testing.assert_allclose(st[key], st_ref[key], rtol=1e-10, atol=1e-13)
