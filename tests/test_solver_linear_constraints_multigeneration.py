"""Issue 30g: FEBio's ``multigeneration`` law (materials/multigeneration.py) and its ``linear constraint`` BC
(solver/linear_constraints.py), beside their block decks against FEBio 4.11 (tests/data/febio/laws/multigeneration,
tests/data/febio/features/linear_constraint): the births of generations as FEBio's material point has them, the
tangent and objectivity of a born state, the condensed system against finite differences, and the decks FEBio
refuses as one-line input errors."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from _fixtures import node, write

from tonguepipe.solver.fe_model import FebInputError, MatNode
from tonguepipe.solver.feb import read_feb
from tonguepipe.solver.materials.base import Points, StepContext
from tonguepipe.solver.materials.build import Builder
from tonguepipe.solver.materials.tensors import I3, ddot4

RNG = np.random.default_rng(30)
LC_DECK = Path(__file__).parent / "data" / "febio" / "features" / "linear_constraint" / "deck.feb"


def generation(start: float, E: float, v: float, beta: float) -> MatNode:
    solid = node("Holmes-Mow", E=E, v=v, beta=beta)
    solid.tag = "solid"
    g = node("generation", {"solid": [solid]}, start_time=start)
    g.category = "generation"
    return g


def multigeneration(*starts: float):
    gens = [generation(s, 1.0 + i, 0.3 - 0.1 * i, 0.2 + 0.3 * i) for i, s in enumerate(starts)]
    return Builder(lambda lc, t: 1.0).law(node("multigeneration", {"generation": gens}))


def points(F, t, state, F_prev):
    F = np.asarray(F)[None] if np.ndim(F) == 2 else F
    return Points(F, t=t, state=state, step=StepContext(F_prev=np.broadcast_to(F_prev, F.shape)))


def random_F(scale=0.15):
    while True:
        F = I3 + scale * RNG.standard_normal((3, 3))
        if np.linalg.det(F) > 0.5:
            return F


def born_state(law, Fb, t_birth):
    """The state after a step at t_birth that followed a converged step at Fb."""
    state: dict = {}
    law.init_state(points(I3, 0.0, state, I3))
    law.commit(points(Fb, t_birth, state, Fb))
    return state


def test_a_generation_is_born_in_the_state_of_the_last_converged_step():
    law = multigeneration(0.0, 0.5)
    g0, g1 = law.solids
    Fb, F = random_F(), random_F()
    state: dict = {}
    law.init_state(points(I3, 0.0, state, I3))
    law.commit(points(Fb, 0.4, state, I3))              # before its start time: one generation
    assert len(state[law][0]) == 1
    s_before = law.stress_tangent(points(F, 0.4, state, Fb), False)[0]
    np.testing.assert_allclose(s_before, g0.stress_tangent(Points(F[None]), False)[0], rtol=1e-12)
    # the step at t = 0.5 after the converged Fb: the second generation sees F Fb⁻¹ (stress free at Fb)
    s = law.stress_tangent(points(F, 0.5, state, Fb), False)[0]
    expected = (g0.stress_tangent(Points(F[None]), False)[0]
                + g1.stress_tangent(Points((F @ np.linalg.inv(Fb))[None]), False)[0])
    np.testing.assert_allclose(s, expected, rtol=1e-12)
    s_at_birth = law.stress_tangent(points(Fb, 0.5, state, Fb), False)[0]
    np.testing.assert_allclose(s_at_birth, g0.stress_tangent(Points(Fb[None]), False)[0], atol=1e-12)
    law.commit(points(F, 0.5, state, Fb))
    law.commit(points(I3, 0.6, state, F))               # born once: the birth gradient stays Fb
    np.testing.assert_allclose(state[law][0][1][0], np.linalg.inv(Fb), rtol=1e-12)


def test_one_birth_per_step_even_past_several_start_times():
    """FEBio's Update adds one generation (the next in order) per step and records the start time of the
    generation t belongs to: a step past two start times (0.2, 0.3) gives one birth, the later one is never born."""
    law = multigeneration(0.0, 0.2, 0.3)
    Fb = random_F()
    state = born_state(law, Fb, 0.5)
    assert len(state[law][0]) == 2 and state[law][1] == 0.3
    law.commit(points(random_F(), 0.6, state, random_F()))
    assert len(state[law][0]) == 2
    np.testing.assert_allclose(state[law][0][1][0], np.linalg.inv(Fb), rtol=1e-12)


def test_born_state_tangent_linearises_the_stress_and_is_objective():
    law = multigeneration(0.0, 0.5)
    Fb = random_F()
    state = born_state(law, Fb, 0.5)
    h = 1e-6
    for _ in range(3):
        F = random_F()
        s, c = (a[0] for a in law.stress_tangent(points(F, 0.6, state, I3)))
        J = np.linalg.det(F)
        l = RNG.standard_normal((3, 3))
        Fp, Fm = (I3 + h * l) @ F, (I3 - h * l) @ F
        tau = [np.linalg.det(G) * law.stress_tangent(points(G, 0.6, state, I3), False)[0][0] for G in (Fp, Fm)]
        dtau = (tau[0] - tau[1]) / (2 * h)
        lhs = dtau - l @ (J * s) - (J * s) @ l.T
        assert np.abs(lhs - J * ddot4(c, 0.5 * (l + l.T))).max() <= 1e-6 * max(1.0, np.abs(lhs).max())
        R, _ = np.linalg.qr(RNG.standard_normal((3, 3)))
        R *= np.sign(np.linalg.det(R))
        sr, cr = (a[0] for a in law.stress_tangent(points(R @ F, 0.6, state, I3)))
        np.testing.assert_allclose(sr, R @ s @ R.T, atol=1e-10 * np.abs(s).max())
        np.testing.assert_allclose(cr, np.einsum("ia,jb,kc,ld,abcd->ijkl", R, R, R, R, c), atol=1e-10 * np.abs(c).max())


def test_generations_with_history_are_refused():
    visco = node("viscoelastic", {"elastic": [node("neo-Hookean", E=1.0, v=0.3)],
                                  "relaxation": [node("relaxation-exponential", tau=1.0)]}, g1=0.5)
    visco.tag = "solid"
    g = node("generation", {"solid": [visco]}, start_time=0.0)
    g.category = "generation"
    with pytest.raises(ValueError, match="no history"):
        Builder(lambda lc, t: 1.0).law(node("multigeneration", {"generation": [g]}))


# ---------------------------------------------------------------------------------- linear constraints
def _condensed(t=0.7):
    """The carried deck's Mechanics and its condensed view at time t, at a state off the constraints."""
    from tonguepipe.solver.api import build_domains
    from tonguepipe.solver.linear_constraints import Condensed
    from tonguepipe.solver.mechanics import Mechanics
    from tonguepipe.solver.timestepper import _Masks

    model = read_feb(LC_DECK)
    masks = _Masks(model, model.steps[0], np.zeros((model.n_nodes, 3)))
    mech = Mechanics(model.X, build_domains(model), masks.free, masks.prescribed, backend="numpy")
    mech.set_time(t, 0.1)
    return model, mech, Condensed(mech, model.linear_constraints, model.curve_value)


def test_condensed_stiffness_is_the_derivative_of_the_condensed_force():
    """K_qq = Tᵀ K T is the derivative of the folded force along the free equations, the parents following
    their children (FEBio's Update), and K_qp that along the prescribed dofs."""
    model, mech, cond = _condensed()
    u = 0.02 * RNG.standard_normal((model.n_nodes, 3))
    u[~(mech.free | mech.prescribed)] = 0.0
    cond.complete(u)
    _, K_qq, K_qp = cond.force_and_stiffness(u)
    q = np.flatnonzero(cond.free.ravel())
    p = np.flatnonzero(cond.prescribed.ravel())
    h = 1e-6

    def force(du_dofs, dofs, v):
        w = u.copy()
        w.ravel()[dofs] += v * du_dofs
        cond.complete(w)
        return cond.internal_force(w).ravel()[q]

    for dofs, K in ((q, K_qq), (p, K_qp)):
        v = RNG.standard_normal(len(dofs))
        fd = (force(h, dofs, v) - force(-h, dofs, v)) / (2 * h)
        assert np.abs(fd - K @ v).max() <= 1e-6 * np.abs(fd).max()


def test_complete_sets_each_parent_from_its_children_at_the_time():
    model, mech, cond = _condensed(t=0.7)
    u = RNG.standard_normal((model.n_nodes, 3))
    cond.complete(u)
    late = model.curve_value(2, 0.7)     # the deck's second curve: 0 until 0.5, then up to 1 at t = 1
    n = {i: k for k, i in enumerate(model.node_ids)}
    assert u[n[12], 0] == pytest.approx(0.5 * u[n[16], 0] + 0.02 * late)
    assert u[n[14], 1] == pytest.approx(late * u[n[23], 0])
    assert u[n[10], 2] == pytest.approx(0.5 * u[n[17], 2] + 0.5 * u[n[15], 2])


#: (the carried deck's text, what replaces it, the words of the error)
BAD_DECKS = [
    ("<node>12</node><offset", "<node>22</node><offset", "parent dof is fixed or prescribed"),   # on the top
    ("<node>12</node><offset", "<node>2</node><offset", "parent dof is fixed or prescribed"),    # clamped
    ("<child_dof><dof>x</dof><node>23</node>", "<child_dof><dof>x</dof><node>12</node>", "a child dof is the parent"),
    ("<dof>y</dof><node>14</node>", "<dof>x</dof><node>12</node>", "same parent dof"),
    ("<dof>x</dof><node>16</node>", "<dof>w</dof><node>16</node>", "unsupported dof 'w'"),
    ("<dof>x</dof><node>16</node>", "<dof>x</dof><node>99</node>", "missing node 99"),
    ("<dof>z</dof><node>10</node>", "<node>10</node>", "needs a <dof> and a <node>"),
    ("<value>0.5</value></child_dof></bc><bc", "<scale>0.5</scale></child_dof></bc><bc", "unsupported child_dof"),
]


@pytest.mark.parametrize("old, new, needle", BAD_DECKS)
def test_bad_linear_constraints_are_one_line_input_errors(tmp_path, old, new, needle):
    text = LC_DECK.read_text()
    assert old in text
    with pytest.raises(FebInputError, match=re.escape(needle)) as exc:
        read_feb(write(tmp_path, text.replace(old, new, 1)))
    assert "\n" not in str(exc.value) and "deck.feb:" in str(exc.value)


def test_the_fast_strategy_hands_a_linear_constraint_deck_to_febios_path():
    """The fast strategy's solver sees no condensation: such a deck goes to FEBio's path, with its counters."""
    from tonguepipe.solver.api import solve

    res = solve(LC_DECK, strategy="fast")
    assert res.ok and res.strategy == "exact (fast strategy fell back)"
    assert "linear constraints" in res.fallback_reason
    assert (res.time_steps, res.iterations, res.rhs_evaluations, res.reformations) == (10, 44, 54, 10)


MUST_POINT = Path(__file__).parent / "data" / "febio" / "must-point"


def test_steps_of_0_1_end_on_the_must_point_as_febios_and_the_birth_sees_it(tmp_path):
    """tests/data/febio/must-point (FEBio 4.11's log beside it): dt = 0.1 held, so the tenth step ends at
    0.9999999999999999 + FEBio's clip (t_end·1e-12) = 1.0 exactly and the second generation (start_time 1) is
    born there, as in TestSuite mg01. FEBio's counters, times and displacements every step."""
    import gzip

    import tonguepipe.solver.api as api
    from tonguepipe.solver.logfile import read_log

    theirs = read_log(gzip.open(MUST_POINT / "febio.log.gz", "rt").read())
    log = tmp_path / "run.log"
    res = api.solve(MUST_POINT / "deck.feb", log=log)
    c = theirs["counters"]
    assert res.ok and (res.time_steps, res.iterations, res.rhs_evaluations, res.reformations) == (
        c["time_steps"], c["iterations"], c["rhs"], c["reforms"])
    mine = [r for r in read_log(log.read_text())["records"] if r["data"] == "ux;uy;uz"]
    ref = [r for r in theirs["records"] if r["data"] == "ux;uy;uz"]
    assert [r["time"] for r in mine] == [r["time"] for r in ref]
    for a, b in zip(mine, ref, strict=True):
        assert np.abs(a["values"] - b["values"]).max() <= 1e-10 * 0.3, a["time"]
