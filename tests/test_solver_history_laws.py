"""History laws (viscoelastic, reactive viscoelastic, elastic damage) driven through time on a stack of points,
against their closed forms: relaxation under a held deformation, the RVE limits (no relaxation: elastic
bonds; fast relaxation: the weak bonds forget the reference), damage that grows on loading and is kept on
unloading, and FD tangents where FEBio's tangent is the linearisation."""

from __future__ import annotations

import numpy as np
from _fixtures import node

from tonguepipe.solver.materials.base import Placement, Points, StepContext
from tonguepipe.solver.materials.build import Builder
from tonguepipe.solver.materials.tensors import I3, ddot4

NH = dict(E=1.0, v=0.3)


def build(n):
    return Builder(lambda lc, t: 1.0).law(n)


def stretch(lam):
    """Isochoric-free uniaxial stretch F = diag(λ, 1, 1) as one point."""
    return np.diag([lam, 1.0, 1.0])[None]


def run(law, Fs, times):
    """Drive the law through (F, t) pairs committing each step; returns the stresses."""
    state = {}
    law.init_state_tree(Points(np.eye(3)[None], state=state))
    out, t_prev = [], 0.0
    for F, t in zip(Fs, times, strict=True):
        mp = Points(F, t=t, dt=t - t_prev, state=state,
                    place=Placement(X0=np.zeros((1, 3)), Xe=np.zeros((1, 8, 3))))
        out.append(law.stress_tangent(mp, False)[0][0])
        law.commit_tree(mp)
        t_prev = t
    return out


def test_viscoelastic_relaxes_as_its_prony_series():
    """Step to F and hold: S(t) = g0 S_e + g1 H, H(t_k) = H(t_{k-1}) e^(−Δt/τ) (the jump enters at step 1)."""
    g0, g1, tau = 0.4, 0.6, 0.5
    law = build(node("viscoelastic", {"elastic": [node("neo-Hookean", **NH)]}, g0=g0, g1=g1, t1=tau))
    F = stretch(1.2)
    times = np.arange(1, 9) * 0.1
    s = run(law, [F] * len(times), times)
    base = build(node("neo-Hookean", **NH)).stress_tangent(Points(F), False)[0][0]
    dt = 0.1
    h = (1 - np.exp(-dt / tau)) / (dt / tau)
    for k, sk in enumerate(s):
        expected = base * (g0 + g1 * h * np.exp(-k * dt / tau))
        np.testing.assert_allclose(sk, expected, rtol=1e-12, atol=1e-14)


def _rve(tau):
    return build(node("reactive viscoelastic", {"elastic": [node("neo-Hookean", **NH)],
                                                "bond": [node("neo-Hookean", E=2.0, v=0.3)],
                                                "relaxation": [node("relaxation-exponential", tau=tau)]},
                      kinetics=1, trigger=0, emin=0.0, wmin=0.0))


def test_reactive_viscoelastic_limits():
    F = stretch(1.15)
    times = np.arange(1, 21) * 0.1
    elastic = build(node("neo-Hookean", **NH)).stress(Points(F))[0]
    bond = build(node("neo-Hookean", E=2.0, v=0.3)).stress(Points(F))[0]
    # no relaxation: strong + weak bonds are elastic at every time
    for s in run(_rve(1e12), [F] * len(times), times):
        np.testing.assert_allclose(s, elastic + bond, rtol=1e-9)
    # fast relaxation: the bonds reformed at the held F carry no stress, so the weak part vanishes
    s = run(_rve(1e-3), [F] * len(times), times)
    np.testing.assert_allclose(s[-1], elastic, atol=1e-10)


def test_reactive_viscoelastic_tangent_is_the_linearisation():
    law = _rve(0.3)
    state = {}
    law.init_state_tree(Points(np.eye(3)[None], state=state))
    for k, lam in enumerate((1.05, 1.1, 1.12)):          # build up three generations
        mp = Points(stretch(lam), t=0.1 * (k + 1), dt=0.1, state=state)
        law.commit_tree(mp)
    rng = np.random.default_rng(3)
    F = stretch(1.2) + 0.05 * rng.standard_normal((1, 3, 3))
    mp = Points(F, t=0.4, dt=0.1, state=state)
    s, c = law.stress_tangent(mp)
    h = 1e-6
    l = rng.standard_normal((3, 3))

    def tau(Fx):
        return np.linalg.det(Fx[0]) * law.stress(Points(Fx, t=0.4, dt=0.1, state=state))[0]

    dtau = (tau((I3 + h * l) @ F) - tau((I3 - h * l) @ F)) / (2 * h)
    J = np.linalg.det(F[0])
    lhs = dtau - l @ (J * s[0]) - (J * s[0]) @ l.T
    np.testing.assert_allclose(lhs, J * ddot4(c[0], 0.5 * (l + l.T)), atol=1e-6 * np.abs(lhs).max())


def _rve_w(tau, wmin):
    return build(node("reactive viscoelastic", {"elastic": [node("neo-Hookean", **NH)],
                                                "bond": [node("neo-Hookean", E=2.0, v=0.3)],
                                                "relaxation": [node("relaxation-exponential", tau=tau)]},
                      kinetics=1, trigger=0, emin=1e-4, wmin=wmin))


def test_reactive_viscoelastic_culls_relaxed_generations():
    """FEBio's CullGenerations: a ramp makes a generation per step; with wmin > 0 the oldest, once its
    weight f₀ g(t − v₀) is below wmin, merges into the next (weighted times), so the list stops growing."""
    law = _rve_w(0.05, 0.05)
    state = {}
    law.init_state_tree(Points(np.eye(3)[None], state=state))
    counts = []
    for k in range(1, 13):
        mp = Points(stretch(1 + 0.01 * k), t=0.1 * k, dt=0.1, state=state)
        law.commit_tree(mp)
        counts.append(int(state[law]["n"][0]))
    assert counts[:2] == [1, 2] and max(counts) == 2   # the third generation culls the first at once
    st = state[law]
    n = st["n"][0]
    assert np.all(np.diff(st["v"][0, :n]) > 0)          # merged times stay ordered
    np.testing.assert_allclose(st["J"][0, :n], np.linalg.det(st["U"][0, :n]))
    # without wmin every step keeps its generation
    law0, state0 = _rve_w(0.05, 0.0), {}
    law0.init_state_tree(Points(np.eye(3)[None], state=state0))
    for k in range(1, 13):
        law0.commit_tree(Points(stretch(1 + 0.01 * k), t=0.1 * k, dt=0.1, state=state0))
    assert state0[law0]["n"][0] == 12


def test_reactive_viscoelastic_generation_stays_within_a_step_attempt():
    """As FEBio's material points: a generation born at one iterate of an attempt stays (following F) when
    a later iterate of the same attempt would not trigger one; a new attempt starts from the committed list."""
    law = _rve_w(0.5, 0.0)
    state = {}
    law.init_state_tree(Points(np.eye(3)[None], state=state))
    law.commit_tree(Points(stretch(1.1), t=0.1, dt=0.1, state=state))
    assert state[law]["n"][0] == 1
    far, near = stretch(1.2), stretch(1.1 + 1e-6)               # near: below emin relative to gen 0
    fresh = law.stress(Points(near, t=0.2, dt=0.1, state=state, step=StepContext(attempt=7)))
    law.stress(Points(far, t=0.2, dt=0.1, state=state, step=StepContext(attempt=8)))      # attempt 8 makes a generation
    assert state[(law, "trial")][1]["n"][0] == 2
    kept = law.stress(Points(near, t=0.2, dt=0.1, state=state, step=StepContext(attempt=8)))
    assert state[(law, "trial")][1]["n"][0] == 2 and not np.array_equal(kept, fresh)
    again = law.stress(Points(near, t=0.2, dt=0.1, state=state, step=StepContext(attempt=9)))
    np.testing.assert_array_equal(again, fresh)
    assert state[law]["n"][0] == 1                                      # nothing committed


def test_damage_grows_on_loading_and_is_kept_on_unloading():
    """Log-normal CDF on the max normal Lagrange strain: D = ½ erfc(−ln(E1/μ)/(σ√2)) at the largest E1 so far."""
    from math import erfc, log, sqrt

    mu, sigma = 0.1, 0.3
    law = build(node("elastic damage", {"elastic": [node("neo-Hookean", **NH)],
                                        "damage": [node("CDF log-normal", Dmax=1.0, mu=mu, sigma=sigma)],
                                        "criterion": [node("DC max normal Lagrange strain")]}))
    lams = [1.05, 1.1, 1.2, 1.1, 1.05]
    s = run(law, [stretch(x) for x in lams], np.arange(1, 6) * 0.1)
    base = build(node("neo-Hookean", **NH))
    Emax = 0.0
    for lam, sk in zip(lams, s, strict=True):
        Emax = max(Emax, 0.5 * (lam * lam - 1))
        D = 0.5 * erfc(-log(Emax / mu) / sigma / sqrt(2.0))
        np.testing.assert_allclose(sk, (1 - D) * base.stress(Points(stretch(lam)))[0], rtol=1e-12, atol=1e-15)
