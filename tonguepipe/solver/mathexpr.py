"""FEBio's math expressions (FECore's MathParser: ``<math>1+10*(K2^0.25)</math>``), read into a safe evaluator.

Grammar: numbers, names, + − * / ^ (power, right associative), unary minus, parentheses and FEBio's common
functions (sin cos tan asin acos atan sinh cosh tanh exp log ln log10 sqrt abs sign min max pow); ``pi`` and
``e`` are constants. Any other name is a variable. Evaluation is by numpy, so a variable may be an array.
Nothing outside this grammar is evaluated (the text is parsed by Python's ``ast`` and each node is checked).

This is the one evaluator of FEBio's math expressions in a deck: material functions (``<tau type="math">``),
math pressures of surface loads (``<pressure type="math">``, X Y Z t: feb/loads.py) and the like. Its errors
are :class:`MathError`, one line each (a syntax error, an unknown symbol via :meth:`Expression.check_symbols`,
a division by zero or an invalid value at evaluation); the deck reader puts the deck line in front.
"""

from __future__ import annotations

import ast

import numpy as np

FUNCTIONS = {
    "sin": np.sin, "cos": np.cos, "tan": np.tan, "asin": np.arcsin, "acos": np.arccos, "atan": np.arctan,
    "sinh": np.sinh, "cosh": np.cosh, "tanh": np.tanh, "exp": np.exp, "log": np.log, "ln": np.log,
    "log10": np.log10, "sqrt": np.sqrt, "abs": np.abs, "fabs": np.abs, "sign": np.sign,
    "min": np.minimum, "max": np.maximum, "pow": np.power,
}
CONSTANTS = {"pi": np.pi, "e": np.e}


class MathError(ValueError):
    """The expression is not in FEBio's math grammar."""


class Expression:
    def __init__(self, text: str):
        self.text = text
        try:
            tree = ast.parse(text.replace("^", "**").strip(), mode="eval")
        except SyntaxError as exc:
            raise MathError(f"cannot read math expression {text!r}: {exc.msg}") from None
        self.variables: list[str] = []
        self._check(tree.body)
        self._tree = tree.body

    def _check(self, n) -> None:
        if isinstance(n, ast.BinOp) and isinstance(n.op, (ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Pow)):
            self._check(n.left)
            self._check(n.right)
        elif isinstance(n, ast.UnaryOp) and isinstance(n.op, (ast.USub, ast.UAdd)):
            self._check(n.operand)
        elif isinstance(n, ast.Constant) and isinstance(n.value, (int, float)):
            pass
        elif isinstance(n, ast.Name):
            if n.id not in CONSTANTS and n.id not in FUNCTIONS and n.id not in self.variables:
                self.variables.append(n.id)
        elif isinstance(n, ast.Call) and isinstance(n.func, ast.Name) and n.func.id in FUNCTIONS and not n.keywords:
            for a in n.args:
                self._check(a)
        else:
            raise MathError(f"unsupported math expression {self.text!r}")

    def check_symbols(self, allowed) -> None:
        """MathError naming the first symbol that is neither a function, a constant nor in ``allowed``."""
        unknown = [v for v in self.variables if v not in allowed]
        if unknown:
            raise MathError(f"unknown symbol {unknown[0]!r} in math expression {self.text!r} "
                            f"(known here: {', '.join(sorted(allowed))}, pi, e and FEBio's functions)")

    def __call__(self, **values):
        missing = [v for v in self.variables if v not in values]
        if missing:
            raise MathError(f"math expression {self.text!r}: no value for {', '.join(missing)}")
        # a division by zero or an invalid value (log of a negative number, ...) is an error, not inf/nan
        try:
            with np.errstate(divide="raise", invalid="raise", over="raise"):
                return self._eval(self._tree, values)
        except (ZeroDivisionError, FloatingPointError) as exc:
            what = "division by zero" if "divide" in str(exc) or isinstance(exc, ZeroDivisionError) else str(exc)
            raise MathError(f"math expression {self.text!r}: {what}") from None

    def _eval(self, n, values):
        if isinstance(n, ast.BinOp):
            a, b = self._eval(n.left, values), self._eval(n.right, values)
            if isinstance(n.op, ast.Add):
                return a + b
            if isinstance(n.op, ast.Sub):
                return a - b
            if isinstance(n.op, ast.Mult):
                return a * b
            if isinstance(n.op, ast.Div):
                return a / b
            return np.power(a, b)
        if isinstance(n, ast.UnaryOp):
            v = self._eval(n.operand, values)
            return -v if isinstance(n.op, ast.USub) else v
        if isinstance(n, ast.Constant):
            return np.float64(n.value)     # numpy scalars: 1/0 is caught by errstate like an array's
        if isinstance(n, ast.Name):
            return CONSTANTS[n.id] if n.id in CONSTANTS else values[n.id]
        return FUNCTIONS[n.func.id](*(self._eval(a, values) for a in n.args))

    def of(self, x):
        """The expression as a function of its one free variable (FEBio's FEMathFunction); a constant
        expression ignores x."""
        if len(self.variables) > 1:
            raise MathError(f"math expression {self.text!r} has more than one variable")
        if not self.variables:
            return np.broadcast_to(np.asarray(self(), dtype=float), np.shape(x)).copy()
        return np.asarray(self(**{self.variables[0]: x}), dtype=float)


def split_components(text: str) -> list[str]:
    """A vector expression's components, split at the commas outside brackets (FEMathValueVec3::Init):
    ``"X, sin(Y), max(X,Z)"`` → three expressions. MathError unless there are exactly three."""
    parts, depth, cur = [], 0, []
    for ch in text:
        if ch == "," and depth == 0:
            parts.append("".join(cur))
            cur = []
            continue
        depth += ch in "([{"
        depth -= ch in ")]}"
        cur.append(ch)
    parts.append("".join(cur))
    if len(parts) != 3:
        raise MathError(f"a vector math expression needs three components separated by commas, got {text!r}")
    return parts


def vector_expression(text: str, symbols) -> list[Expression]:
    """The three checked expressions of FEBio's vec3 math valuator (syntax, symbols; a constant component is
    evaluated now, so 1/0 is caught)."""
    out = []
    for part in split_components(text):
        e = Expression(part)
        e.check_symbols(symbols)
        if not e.variables:
            e()
        out.append(e)
    return out
