"""FEBio's math load controllers (FECore/FEMathController.cpp, FEMathIntervalController.cpp): an expression
of the time t (solver/mathexpr.py), with the same ``value(t)`` as a point curve (loadcurve.LoadCurve), so
``FEModel.curve_value`` and every reader of a load curve take either."""

from __future__ import annotations

import math

import numpy as np

from .fe_model import FebError
from .mathexpr import MathError


class MathController:
    """FEBio's ``math`` load controller (FECore/FEMathController.cpp): ``<math>`` an expression of the time t,
    evaluated as the controller's value at each time (FEBio's ``var`` model-parameter variables are not
    read). ``expr`` is a :class:`mathexpr.Expression` whose symbols the reader has checked."""

    def __init__(self, expr, name: str = "", where: str = ""):
        self.expr = expr
        self.name = name
        self.where = where          # deck:line, for an error while evaluating (log(t) at t = 0, ...)

    @property
    def times(self) -> np.ndarray:
        return np.zeros(0)      # no points: FEBio's must points come from point curves only

    def value(self, t: float) -> float:
        try:
            return float(self.expr(t=np.float64(t)))
        except MathError as exc:
            raise FebError(f"{self.where}: {exc} (at t = {t:g})") from None


class MathIntervalController(MathController):
    """FEBio's ``math-interval`` controller (FECore/FEMathIntervalController.cpp): the expression on
    ``interval`` [t0, t1] (default 0, 1); outside it ``left_extend`` / ``right_extend`` is ``zero`` (0),
    ``constant`` (t clamped to the interval's end; the default) or ``repeat`` (t shifted into it by fmod)."""

    EXTENDS = ("zero", "constant", "repeat")

    def __init__(self, expr, interval=(0.0, 1.0), left: str = "constant", right: str = "constant",
                 name: str = "", where: str = ""):
        super().__init__(expr, name, where)
        self.t0, self.t1 = float(interval[0]), float(interval[1])
        if not self.t1 - self.t0 > 0:
            raise ValueError(f"interval {self.t0:g},{self.t1:g} must have t1 > t0")
        for e in (left, right):
            if e not in self.EXTENDS:
                raise ValueError(f"unknown extend mode {e!r} (one of: {', '.join(self.EXTENDS)})")
        self.left, self.right = left, right

    def value(self, t: float) -> float:
        t0, t1 = self.t0, self.t1
        if t <= t0:
            if self.left == "zero":
                return 0.0
            t = t0 if self.left == "constant" else t1 - math.fmod(t0 - t, t1 - t0)
        elif t >= t1:
            if self.right == "zero":
                return 0.0
            t = t1 if self.right == "constant" else t0 + math.fmod(t - t0, t1 - t0)
        return super().value(t)
