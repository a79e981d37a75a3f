"""FEBio's one-dimensional functions (FECore/FEFunction1D.cpp, FEPointFunction.cpp): the ``function``
properties of laws (a relaxation time of K2, a spring's force of its elongation, ...), built from the node the
deck reader made (``fe_model.MatNode``).

* ``const`` <value> (0): f(x) = value, f' = 0;
* ``linear ramp`` <slope>, <intercept> (0, 0): f(x) = slope x + intercept, f' = slope;
* ``step`` <x0>, <left_val>, <right_val> (0, 0, 1): f(x) = left_val for x < x0, else right_val; f' = 0;
* ``math`` <math>: the expression of its one free variable (mathexpr; FEBio differentiates it symbolically,
  which is not built: :attr:`Function.derive` is None);
* ``point``: a point curve (loadcurve.LoadCurve; f' by FEBio's finite difference, LoadCurve.derive).

``value`` takes a number or an array.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

INTERPOLATION_NAMES = {"smooth-step": "smooth step"}


@dataclass(frozen=True)
class Function:
    value: Callable
    derive: Callable | None


def _p(node, name, default):
    v = node.params.get(name)
    return default if v is None else v[0]


def _each(f):
    """A scalar function applied to a number or elementwise to an array."""
    def g(x):
        a = np.asarray(x, dtype=float)
        return f(float(a)) if a.ndim == 0 else np.array([f(float(v)) for v in a.ravel()]).reshape(a.shape)
    return g


def function(node) -> Function:
    """The function of a ``function`` property node."""
    k = node.type
    if k == "const":
        c = float(_p(node, "value", 0.0))
        return Function(lambda x: np.full_like(np.asarray(x, dtype=float), c)[()],
                        lambda x: np.zeros_like(np.asarray(x, dtype=float))[()])
    if k == "linear ramp":
        m, b = float(_p(node, "slope", 0.0)), float(_p(node, "intercept", 0.0))
        return Function(lambda x: (m * np.asarray(x, dtype=float) + b)[()],
                        lambda x: np.full_like(np.asarray(x, dtype=float), m)[()])
    if k == "step":
        x0, lv, rv = (float(_p(node, n, d)) for n, d in (("x0", 0.0), ("left_val", 0.0), ("right_val", 1.0)))
        return Function(lambda x: np.where(np.asarray(x, dtype=float) < x0, lv, rv)[()],
                        lambda x: np.zeros_like(np.asarray(x, dtype=float))[()])
    if k == "math":
        from ..mathexpr import Expression

        return Function(Expression(str(node.params["math"][0])).of, None)
    if k == "point":
        from ..loadcurve import LoadCurve

        p = node.params
        interp = p.get("interpolate", ("linear", None))[0]
        curve = LoadCurve(np.array(p["points"][0], dtype=float).reshape(-1, 2),
                          INTERPOLATION_NAMES.get(interp, interp), p.get("extend", ("constant", None))[0])
        return Function(_each(curve.value), _each(curve.derive))
    raise ValueError(f"{node.where}: unsupported function type {k!r} (const, linear ramp, step, math, point)")
