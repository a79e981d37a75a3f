"""FEBio's math expressions in a surface load (``<pressure type="math">``): one evaluator (solver/mathexpr.py),
and every fault one line naming the deck line: a syntax error, an unknown symbol, a division by zero (a
constant one when the deck is read, one that only happens at an integration point when the load is evaluated).
The expression's answer against FEBio's is tests/test_solver_laws_febio.py (case math_pressure)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tonguepipe.solver.check import check_deck
from tonguepipe.solver.fe_model import FebInputError
from tonguepipe.solver.mathexpr import Expression, MathError

DECK = Path(__file__).parent / "data" / "febio" / "laws" / "math_pressure" / "deck.feb"
EXPR = "-0.06*(1+X*Y)+0.02*sin(3*Y)*t"


def _deck(tmp_path, expr):
    text = DECK.read_text()
    assert EXPR in text
    p = tmp_path / "m.feb"
    p.write_text(text.replace(EXPR, expr))
    line = next(i for i, ln in enumerate(p.read_text().splitlines(), 1) if "<pressure" in ln)
    return p, line


@pytest.mark.parametrize("expr, want", [
    ("2*(X", "cannot read math expression '2*(X'"),
    ("q*X", "unknown symbol 'q' in math expression 'q*X' (known here: X, Y, Z, t"),
    ("1/0", "math expression '1/0': division by zero"),
    ("X if t else Y", "unsupported math expression"),
    ("__import__('os')", "unsupported math expression"),
])
def test_bad_expressions_are_one_line_naming_the_deck_line(tmp_path, expr, want):
    p, line = _deck(tmp_path, expr)
    with pytest.raises(FebInputError) as e:
        check_deck(p)
    msg = str(e.value)
    assert msg.startswith(f"{p}:{line}: <pressure>: ") and want in msg and "\n" not in msg


def test_a_division_by_zero_at_a_point_ends_the_solve_naming_the_deck_line(tmp_path):
    p, line = _deck(tmp_path, "1/(X-X)")
    check_deck(p)                                   # not a constant: found where it is evaluated
    r = subprocess.run([sys.executable, "-m", "tonguepipe.solver", "-i", str(p), "-nosplash"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 1
    want = f"{p}:{line}: <pressure>: math expression '1/(X-X)': division by zero (at t = 0.1)"
    assert [ln for ln in r.stderr.splitlines() if want in ln], r.stderr
    log = (tmp_path / "m.log").read_text()
    assert want in log and "E R R O R   T E R M I N A T I O N" in log


def test_the_evaluator_is_febios_grammar():
    e = Expression("2^3^2 - sqrt(X)*max(Y, 1) + pi")
    assert sorted(e.variables) == ["X", "Y"]
    np.testing.assert_allclose(e(X=np.array([4.0, 9.0]), Y=np.array([0.5, 2.0])), [512 - 2 + np.pi, 512 - 6 + np.pi])
    with pytest.raises(MathError, match="invalid value"):
        Expression("log(X)")(X=np.float64(-1.0))
