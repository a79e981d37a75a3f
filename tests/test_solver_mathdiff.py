"""Symbolic derivatives of FEBio's math expressions (solver/mathdiff.py) and the laws that take a strain energy
as an expression (``hyperelastic``, ``uncoupled hyperelastic``): each rule against a central difference,
FEBio's string definitions, the deck's user parameters (add_param) and every fault one line naming the deck
line. The laws' answers against FEBio's are tests/test_solver_laws_febio.py (cases hyperelastic,
uncoupled_hyperelastic); their tangents and energies tests/test_solver_laws.py."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tonguepipe.solver.check import check_deck
from tonguepipe.solver.fe_model import FebInputError
from tonguepipe.solver.mathdiff import derive, febio_text
from tonguepipe.solver.mathexpr import Expression, MathError

DECK = Path(__file__).parent / "data" / "febio" / "laws" / "uncoupled_hyperelastic" / "deck.feb"
W = "c1*(1+0.5*Z)*(I1-3) + c2*(I2-3) + c3*(I1-3)^2"


@pytest.mark.parametrize("text", [
    "x^3 - 2*x*y + y/x", "sin(x)*cos(y) + tan(x*y)", "exp(-x^2)*log(x) + ln(y)*log10(x)", "sqrt(x*y) - x^y",
    "asin(x/3) + acos(y/4) + atan(x*y)", "sinh(x)*cosh(y) + tanh(x-y)", "pow(x, 2.5) + pow(2, x*y)",
    "-(x - y)^2/(1 + x)", "max(x, y)*min(x^2, 2*y) + abs(x - y)", "3", "y",
])
def test_each_rule_agrees_with_a_central_difference(text):
    e = Expression(text)
    x, y = np.array([0.7, 1.3, 2.1]), np.array([1.9, 0.6, 1.2])
    h = 1e-6
    for name in ("x", "y"):
        d = derive(e, name)
        assert set(d.variables) <= {"x", "y"}
        vals = {"x": x, "y": y}
        got = np.broadcast_to(d(**{k: vals[k] for k in d.variables}), x.shape)
        up, dn = dict(vals), dict(vals)
        up[name], dn[name] = vals[name] + h, vals[name] - h
        fd = (np.broadcast_to(e(**{k: up[k] for k in e.variables}), x.shape)
              - np.broadcast_to(e(**{k: dn[k] for k in e.variables}), x.shape)) / (2 * h)
        np.testing.assert_allclose(got, fd, rtol=1e-6, atol=1e-8)


def test_derivatives_fold_zeros_and_ones():
    assert derive(Expression("2*x + y"), "x").text == "2.0"
    assert derive(Expression("x*y"), "x").text == "y"
    assert derive(derive(Expression("x*y"), "x"), "x").text == "0.0"


def test_febio_string_definitions_are_substituted_into_the_last_statement():
    assert febio_text("mu = 0.4;\n lam = 2*mu;\n mu*(I1-3) + lam") == "(0.4)*(I1-3)+(2*(0.4))"
    assert febio_text(" c1*(I1 - 3) ") == "c1*(I1-3)"
    with pytest.raises(MathError, match="not a definition"):
        febio_text("0.4; 2*I1")
    with pytest.raises(MathError, match="refer to themselves"):
        febio_text("a = a + 1; a")


def _deck(tmp_path, w=W, extra=""):
    text = DECK.read_text()
    assert f"<W>{W}</W>" in text
    p = tmp_path / "h.feb"
    p.write_text(text.replace(f"<W>{W}</W>", f"<W>{w}</W>{extra}"))
    line = next(i for i, ln in enumerate(p.read_text().splitlines(), 1) if "<material" in ln)
    return p, line


@pytest.mark.parametrize("w, extra, want", [
    ("c1*(I1-3", "", "W: cannot read math expression"),
    ("c1*(I1-3) + q*I2", "", "W: unknown symbol 'q'"),
    ("c1*(I1-3) + J", "", "W: unknown symbol 'J'"),            # the uncoupled W has no J
])
def test_bad_strain_energies_are_one_line_naming_the_deck_line(tmp_path, w, extra, want):
    p, line = _deck(tmp_path, w, extra)
    with pytest.raises(FebInputError) as e:
        check_deck(p)
    msg = str(e.value)
    assert f"{p}:{line}: " in msg and want in msg and "\n" not in msg, msg


@pytest.mark.parametrize("extra, want", [
    ('<add_param name="c1">0.1</add_param>', "add_param: parameter 'c1' exists already"),
    ('<add_param name="k">0.1</add_param>', "add_param: parameter 'k' exists already"),
    ('<add_param name="2x">0.1</add_param>', "add_param needs a name"),
])
def test_user_parameters_are_new_names(tmp_path, extra, want):
    p, _ = _deck(tmp_path, W, extra)
    with pytest.raises(FebInputError, match=want):
        check_deck(p)


def test_add_param_is_read_only_by_the_classes_that_use_it(tmp_path):
    p = tmp_path / "mr.feb"
    text = (DECK.parent.parent / "incomp_neo_hookean" / "deck.feb").read_text()
    p.write_text(text.replace("<G>0.7</G>", '<G>0.7</G><add_param name="c1">0.1</add_param>'))
    with pytest.raises(FebInputError, match="unrecognized tag for material type 'incomp neo-Hookean'"):
        check_deck(p)


def test_a_division_by_zero_at_a_point_ends_the_solve_naming_the_deck_line(tmp_path):
    # W1 = c1/(I1 - 3) is a division by zero at the undeformed points: found when the stress is evaluated
    p, line = _deck(tmp_path, "c1*ln(I1-3) + c2*(I2-3)")
    check_deck(p)
    r = subprocess.run([sys.executable, "-m", "tonguepipe.solver", "-i", str(p), "-nosplash"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 1
    want = f"{p}:{line}: W: math expression"
    assert [ln for ln in r.stderr.splitlines() if want in ln and "(at t = " in ln], r.stderr
