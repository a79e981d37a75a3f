"""Bad input to the registry entries of issue 30d (math controllers, functions, valuators, body and target
loads, the BCs prescribing a vector per node): one FebInputError line naming the deck line, never a traceback
or a run; and the units of functions.py, controllers.py's math controllers and valuators' quaternions."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
from _fixtures import deck_generator

from tonguepipe.solver.api import solve
from tonguepipe.solver.check import check_deck
from tonguepipe.solver.fe_model import FebError, FebInputError, MatNode

DECKS = Path(__file__).parent / "data" / "febio" / "features"


def _decks() -> dict:
    return deck_generator("features").decks()


DECK_TEXT = _decks()


@pytest.mark.parametrize("case, old, new, needle", [
    ("math_controllers", "<math>t^2</math>", "<math>t^2+s</math>", "unknown symbol 's'"),
    ("math_controllers", "<math>t^2</math>", "<math>t^(2</math>", "cannot read math expression"),
    ("math_controllers", "<math>t^2</math>", "<math>1/0</math>", "division by zero"),
    ("math_controllers", "<math>t^2</math>", "<var>fem.x</var><math>t^2</math>", "model-parameter variables"),
    ("math_controllers", "<left_extend>zero</left_extend>", "<left_extend>mirror</left_extend>",
     "unknown extend mode 'mirror'"),
    ("math_controllers", "<interval>0,0.6</interval>", "<interval>0.6,0.6</interval>", "must have t1 > t0"),
    ("math_controllers", '<load_controller id="1" type="math"><math>t^2</math>',
     '<load_controller id="1" type="math">', "math controller needs <math>"),
    ("spring_functions", "<slope>0.5</slope>", "<slope>0.5</slope><gradient>1</gradient>", "unrecognized tag"),
    ("body_non_const", '<x type="math">0.06*Z</x>', '<x type="math">0.06*W</x>', "unknown symbol 'W'"),
    ("body_non_const", '<x type="math">0.06*Z</x>', '<x type="map">zmap</x>', "component of type 'map'"),
    ("body_const", '<y lc="2">0.03</y>', '<y lc="2">0.03</y><w>1</w>', "unsupported const body load setting"),
    ("body_force_math", "0.04*Z,0.02*(X-Y),-0.1*(1+t*X)", "0.04*Z,0.02*(X-Y)", "three components"),
    ("centrifugal", 'type="centrifugal"', 'type="centripetal"', "unsupported body_load type 'centripetal'"),
    ("radial_force", "<p>1</p>", "<p>1</p><q>2</q>", "unsupported radial force body load setting"),
    ("axial_force", "<axis>0.2,0.3,1</axis>", "<axis>0.2,0.3</axis>", "<axis>"),
    ("nodal_target_force", "<force>0.02,0,-0.03</force>", "<target>1</target>",
     "unsupported nodal_target_force setting"),
    ("normal_displacement", 'surface="topside"', 'surface="nowhere"', "needs surface="),
    ("prescribed_deformation", "<F>1.1,0.1,0,0,0.95,0.05,0.02,0,1.2</F>", "<F>1.1,0.1,0</F>", "<F>"),
    ("rigid_deformation", "<pos>0.5,0.5,1</pos>", "<position>0.5,0.5,1</position>",
     "unsupported rigid deformation setting"),
    ("mat_axis_polar", "<radius2>1.6</radius2>", "<radius3>1.6</radius3>", "unrecognized tag"),
    ("symmetry_plane", 'surface="xzero"><laugon>1</laugon>', 'surface="xone"><laugon>1</laugon>', "needs surface="),
    ("symmetry_plane", "<laugon>1</laugon>", "<laugon>2</laugon>", "Lagrange multipliers are not built"),
    ("symmetry_plane", "<maxaug>10</maxaug>", "<maxaug>10</maxaug><gaptol>1</gaptol>",
     "unsupported symmetry plane setting"),
    ("three_field_laugon", "<minaug>1</minaug>", "<minaug>-1</minaug>", "expected a count >= 0"),
    ("three_field_laugon", "<atol>0.01</atol>", "<atol>0.01</atol><gaptol>1</gaptol>",
     "unsupported SolidDomain setting"),
    ("fixed_normal_displacement", 'type="fixed normal displacement"', 'type="fixed tangential displacement"',
     "unsupported constraint type"),
    ("rigid_old_spec25", '<rigid_body mat="2">', '<rigid_body mat="1">', "mat '1' is not a rigid body"),
    ("rigid_old_spec25", '<fixed bc="x"/>', '<force bc="x" lc="1">1</force>', "needs free rigid dofs"),
    ("rigid_old_spec25", '<prescribed bc="z" lc="1">', '<prescribed bc="z" lc="1" type="total">',
     "invalid type 'total'"),
    ("node_data_math", "0.2+0.1*X-0.05*Y*X", "0.2+t", "unknown symbol 't'"),
    ("node_data_math", 'type="math"><math>', 'type="random"><math>', "unsupported NodeData generator 'random'"),
    ("node_data_math", 'type="map">lift</value>', 'type="map">lifts</value>', "no NodeData 'lifts' above"),
    ("node_data_math", '<NodeData name="lift" node_set="top" type="math"><math>0.2+0.1*X-0.05*Y*X</math></NodeData>',
     '<NodeData name="lift" node_set="top"><node lid="1">0.1</node></NodeData>', "does not give every node"),
])
def test_bad_input_is_one_line_naming_the_deck_line(tmp_path, case, old, new, needle):
    text = DECK_TEXT[case]
    assert old in text
    p = tmp_path / "deck.feb"
    p.write_text(text.replace(old, new, 1))
    with pytest.raises(FebInputError) as exc:
        check_deck(p)
    msg = str(exc.value)
    assert needle in msg and "\n" not in msg, msg
    assert re.match(rf"{re.escape(str(p))}:\d+: ", msg), msg      # the deck and its line
    r = solve(p, log=tmp_path / "x.log")
    assert r.status == "input error" and needle in r.message


def test_a_math_controller_that_fails_at_run_time_names_its_line(tmp_path):
    """log(t − 0.5) is fine to read and invalid before t = 0.5: the run stops with the deck line."""
    p = tmp_path / "deck.feb"
    p.write_text(DECK_TEXT["math_controllers"].replace("<math>t^2</math>", "<math>log(t-0.5)</math>"))
    r = solve(p, log=tmp_path / "x.log")
    assert not r.ok and re.search(rf"{re.escape(str(p))}:\d+: .*log\(t-0.5\).*at t = ", r.message), r.message


def test_a_dtmax_curve_must_be_a_point_curve(tmp_path):
    text = DECK_TEXT["math_controllers"].replace(
        "<step_size>0.1</step_size>", '<step_size>0.1</step_size><time_stepper><dtmax lc="1">0.1</dtmax></time_stepper>')
    p = tmp_path / "deck.feb"
    p.write_text(text)
    with pytest.raises(FebInputError, match="load controller 1 is not a load curve"):
        check_deck(p)


def test_math_interval_extends_as_febio():
    from tonguepipe.solver.controllers import MathIntervalController
    from tonguepipe.solver.mathexpr import Expression

    c = MathIntervalController(Expression("t*t"), (1.0, 3.0), "zero", "repeat")
    assert c.value(0.5) == 0.0 and c.value(1.0) == 0.0           # t <= t0: zero, the end itself included
    assert c.value(2.0) == 4.0
    assert c.value(3.5) == pytest.approx(1.5 ** 2)                # t0 + fmod(t − t0, Δ)
    c = MathIntervalController(Expression("t"), (1.0, 3.0), "repeat", "constant")
    assert c.value(0.5) == pytest.approx(3.0 - math.fmod(0.5, 2.0)) and c.value(7.0) == 3.0


@pytest.mark.parametrize("kind, params, x, f, df", [
    ("const", {"value": -0.5}, np.array([0.0, 2.0]), [-0.5, -0.5], [0.0, 0.0]),
    ("linear ramp", {"slope": 2.0, "intercept": 1.0}, np.array([0.0, 3.0]), [1.0, 7.0], [2.0, 2.0]),
    ("step", {"x0": 1.0, "left_val": 3.0, "right_val": 4.0}, np.array([0.5, 1.0, 2.0]), [3.0, 4.0, 4.0],
     [0.0, 0.0, 0.0]),
    ("step", {}, np.array([-1.0, 0.0]), [0.0, 1.0], [0.0, 0.0]),            # FEBio's defaults 0, 0, 1
])
def test_functions_are_febios(kind, params, x, f, df):
    from tonguepipe.solver.materials.functions import function

    fn = function(MatNode(type=kind, tag="force", params={k: (v, None) for k, v in params.items()}))
    np.testing.assert_array_equal(fn.value(x), f)
    np.testing.assert_array_equal(fn.derive(x), df)
    assert float(fn.value(float(x[0]))) == f[0]      # a number in, a number out


def test_a_math_function_has_no_derivative_for_a_spring(tmp_path):
    p = tmp_path / "deck.feb"
    p.write_text(DECK_TEXT["spring_functions"].replace(
        '<force type="const"><value>-0.02</value></force>', '<force type="math"><math>-0.02+0*x</math></force>'))
    r = solve(p, log=tmp_path / "x.log")
    assert not r.ok and "unsupported force function type 'math'" in r.message


def test_quaternion_helpers_rotate_as_rotations():
    from tonguepipe.solver.materials.valuators import quat_between, rotate, slerp

    rng = np.random.default_rng(3)
    a = rng.normal(size=(20, 3))
    a /= np.linalg.norm(a, axis=1, keepdims=True)
    b = rng.normal(size=(20, 3))
    b /= np.linalg.norm(b, axis=1, keepdims=True)
    q = quat_between(a, b)
    np.testing.assert_allclose(rotate(q, a), b, atol=1e-14)        # takes a onto b
    v = rng.normal(size=(20, 3))
    np.testing.assert_allclose(np.linalg.norm(rotate(q, v), axis=1), np.linalg.norm(v, axis=1), rtol=1e-14)
    q1 = tuple(float(c[0]) for c in q)
    ends = slerp((1.0, 0.0, 0.0, 0.0), q1, np.array([0.0, 1.0]))
    np.testing.assert_allclose([c[0] for c in ends], (1.0, 0.0, 0.0, 0.0), atol=1e-15)
    np.testing.assert_allclose([c[1] for c in ends], q1, atol=1e-15)


def test_math_runtime_errors_of_a_body_force_name_the_load(tmp_path):
    p = tmp_path / "deck.feb"
    p.write_text(DECK_TEXT["body_non_const"].replace('<x type="math">0.06*Z</x>', '<x type="math">0.06*log(Z-0.5)</x>'))
    r = solve(p, log=tmp_path / "x.log")
    assert not r.ok and re.search(rf"{re.escape(str(p))}:\d+: <x>: .*invalid value", r.message), r.message
    assert issubclass(FebInputError, FebError)

