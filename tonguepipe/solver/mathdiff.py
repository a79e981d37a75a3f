"""Symbolic derivatives of FEBio's math expressions (``mathexpr.Expression``), as FECore's ``MDerive`` gives
them to the laws that take a strain energy as an expression (FEGenericHyperelastic and its kin).

``derive(expr, name)`` returns a new :class:`~tonguepipe.solver.mathexpr.Expression` of ∂expr/∂name, built
on the checked syntax tree by the rules of calculus for FEBio's grammar (+ − * / ^, unary minus and the
functions of ``mathexpr.FUNCTIONS``), with constant folding of 0 and 1 so the results stay small. FEBio
simplifies its derivatives too (``MSimplify``); the two differ in the order of the operations only, i.e. at
round-off. A function without a derivative here (sign, min, max, abs at the kink) is differentiated where it
is smooth (sign′ = 0; abs′ = sign; min/max by the branch taken).

``febio_text(text)`` applies FECore's string definitions before parsing (``MObjBuilder::processStrings``):
white space is removed and every ``name = value;`` before the last statement is substituted, as text in
parentheses, into the last statement (repeatedly, first occurrence first, as FEBio does).
"""

from __future__ import annotations

import ast

from .mathexpr import Expression, MathError


def febio_text(text: str) -> str:
    """The expression FEBio parses from ``text`` (its ``name = value;`` definitions substituted)."""
    tmp = "".join(c for c in text if not c.isspace())
    *defs, out = tmp.split(";")
    subs = {}
    for d in defs:
        name, eq, value = d.partition("=")
        if not eq or not name:
            raise MathError(f"cannot read math expression {text!r}: {d!r} is not a definition name = value")
        subs[name] = value
    for _ in range(1000):      # FEBio loops until nothing is replaced; a self-reference would never end
        changed = False
        for name, value in sorted(subs.items()):
            i = out.find(name)
            if i >= 0:
                out = out[:i] + "(" + value + ")" + out[i + len(name):]
                changed = True
        if not changed:
            return out
    raise MathError(f"math expression {text!r}: its definitions refer to themselves")


def derive(expr: Expression, name: str) -> Expression:
    """∂expr/∂name as an Expression (its variables are those it still uses)."""
    d = _simplify(_d(expr._tree, name))
    return Expression(ast.unparse(d))


def _num(v: float) -> ast.expr:
    return ast.Constant(float(v)) if v >= 0 else ast.UnaryOp(ast.USub(), ast.Constant(float(-v)))


def _value(n):
    """The number a constant node stands for, else None."""
    if isinstance(n, ast.Constant):
        return float(n.value)
    if isinstance(n, ast.UnaryOp) and isinstance(n.operand, ast.Constant):
        return -float(n.operand.value) if isinstance(n.op, ast.USub) else float(n.operand.value)
    return None


def _bin(a, op, b):
    return ast.BinOp(a, op, b)


def _call(f: str, *args):
    return ast.Call(ast.Name(f, ast.Load()), list(args), [])


def _mul(a, b):
    return _bin(a, ast.Mult(), b)


def _div(a, b):
    return _bin(a, ast.Div(), b)


def _add(a, b):
    return _bin(a, ast.Add(), b)


def _sub(a, b):
    return _bin(a, ast.Sub(), b)


def _neg(a):
    return ast.UnaryOp(ast.USub(), a)


def _pow(a, b):
    return _bin(a, ast.Pow(), b)


def _uses(n, name: str) -> bool:
    return any(isinstance(m, ast.Name) and m.id == name for m in ast.walk(n))


#: f(u) -> f′(u), each as a node of u
_CHAIN = {
    "sin": lambda u: _call("cos", u),
    "cos": lambda u: _neg(_call("sin", u)),
    "tan": lambda u: _div(_num(1.0), _pow(_call("cos", u), _num(2.0))),
    "asin": lambda u: _div(_num(1.0), _call("sqrt", _sub(_num(1.0), _pow(u, _num(2.0))))),
    "acos": lambda u: _neg(_div(_num(1.0), _call("sqrt", _sub(_num(1.0), _pow(u, _num(2.0)))))),
    "atan": lambda u: _div(_num(1.0), _add(_num(1.0), _pow(u, _num(2.0)))),
    "sinh": lambda u: _call("cosh", u),
    "cosh": lambda u: _call("sinh", u),
    "tanh": lambda u: _div(_num(1.0), _pow(_call("cosh", u), _num(2.0))),
    "exp": lambda u: _call("exp", u),
    "log": lambda u: _div(_num(1.0), u),
    "ln": lambda u: _div(_num(1.0), u),
    "log10": lambda u: _div(_num(1.0), _mul(u, _call("log", _num(10.0)))),
    "sqrt": lambda u: _div(_num(0.5), _call("sqrt", u)),
    "abs": lambda u: _call("sign", u),
    "fabs": lambda u: _call("sign", u),
    "sign": lambda u: _num(0.0),
}


def _d(n, x: str):
    if not _uses(n, x):
        return _num(0.0)
    if isinstance(n, ast.Name):
        return _num(1.0)
    if isinstance(n, ast.UnaryOp):
        du = _d(n.operand, x)
        return _neg(du) if isinstance(n.op, ast.USub) else du
    if isinstance(n, ast.BinOp):
        a, b = n.left, n.right
        if isinstance(n.op, ast.Add):
            return _add(_d(a, x), _d(b, x))
        if isinstance(n.op, ast.Sub):
            return _sub(_d(a, x), _d(b, x))
        if isinstance(n.op, ast.Mult):
            return _add(_mul(_d(a, x), b), _mul(a, _d(b, x)))
        if isinstance(n.op, ast.Div):
            return _div(_sub(_mul(_d(a, x), b), _mul(a, _d(b, x))), _pow(b, _num(2.0)))
        return _dpow(a, b, x)
    f = n.func.id
    if f == "pow":
        return _dpow(n.args[0], n.args[1], x)
    if f in ("min", "max"):
        a, b = n.args
        s = _call("sign", _sub(a, b) if f == "max" else _sub(b, a))     # +1 where a is taken, −1 where b is
        return _add(_mul(_div(_add(_num(1.0), s), _num(2.0)), _d(a, x)),
                    _mul(_div(_sub(_num(1.0), s), _num(2.0)), _d(b, x)))
    (u,) = n.args
    return _mul(_CHAIN[f](u), _d(u, x))


def _dpow(a, b, x: str):
    if not _uses(b, x):        # d(a^b) = b a^(b−1) a′
        return _mul(_mul(b, _pow(a, _sub(b, _num(1.0)))), _d(a, x))
    # d(a^b) = a^b (b′ ln a + b a′/a)
    return _mul(_pow(a, b), _add(_mul(_d(b, x), _call("log", a)), _div(_mul(b, _d(a, x)), a)))


def _simplify(n):
    """Fold the 0s and 1s the rules leave (bottom up); other constants are left as written."""
    if isinstance(n, ast.BinOp):
        a, b = _simplify(n.left), _simplify(n.right)
        va, vb = _value(a), _value(b)
        if va is not None and vb is not None and not isinstance(n.op, (ast.Div, ast.Pow)):
            return _num({ast.Add: va + vb, ast.Sub: va - vb, ast.Mult: va * vb}[type(n.op)])
        if isinstance(n.op, ast.Add):
            return b if va == 0.0 else a if vb == 0.0 else _add(a, b)
        if isinstance(n.op, ast.Sub):
            return _neg(b) if va == 0.0 else a if vb == 0.0 else _sub(a, b)
        if isinstance(n.op, ast.Mult):
            if va == 0.0 or vb == 0.0:
                return _num(0.0)
            return b if va == 1.0 else a if vb == 1.0 else _mul(a, b)
        if isinstance(n.op, ast.Div):
            return _num(0.0) if va == 0.0 else a if vb == 1.0 else _div(a, b)
        return _num(1.0) if vb == 0.0 else a if vb == 1.0 else _pow(a, b)
    if isinstance(n, ast.UnaryOp):
        u = _simplify(n.operand)
        vu = _value(u)
        if isinstance(n.op, ast.UAdd):
            return u
        return _num(-vu) if vu is not None else u.operand if isinstance(u, ast.UnaryOp) else _neg(u)
    if isinstance(n, ast.Call):
        return _call(n.func.id, *(_simplify(a) for a in n.args))
    return n
