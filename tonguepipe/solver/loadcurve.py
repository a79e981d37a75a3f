"""FEBio load curves (``<load_controller type="loadcurve">`` in spec 4.0, ``<loadcurve>`` in 2.5).

A curve is a sorted table of points (t_i, y_i) with an interpolation rule between the points and an
extension rule outside [t_0, t_n]:

* interpolate: ``LINEAR`` (piecewise linear), ``STEP`` (the value of the last point at or before t),
  ``SMOOTH`` (cubic Hermite through the points with Catmull-Rom tangents; one-sided at the ends).
* extend: ``CONSTANT`` (hold the end values), ``EXTRAPOLATE`` (continue the end segments linearly),
  ``REPEAT`` (periodic), ``REPEAT OFFSET`` (periodic, each period shifted by y_n - y_0).

FEBio scales a parameter as ``value × lc(t)``; the curve itself knows nothing of the parameter.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

INTERPOLATIONS = ("linear", "step", "smooth")
EXTENSIONS = ("constant", "extrapolate", "repeat", "repeat offset")


@dataclass
class LoadCurve:
    """One load curve. ``points`` is (n, 2) float64 [t, y], sorted by t (n >= 1)."""

    points: np.ndarray
    interpolate: str = "linear"
    extend: str = "constant"
    name: str = ""

    def __post_init__(self) -> None:
        pts = np.asarray(self.points, dtype=float).reshape(-1, 2)
        if len(pts) == 0:
            raise ValueError("load curve has no points")
        if np.any(np.diff(pts[:, 0]) < 0):
            raise ValueError("load curve points are not sorted by time")
        self.points = pts
        self.interpolate = self.interpolate.lower()
        self.extend = self.extend.lower()
        if self.interpolate not in INTERPOLATIONS:
            raise ValueError(f"unsupported interpolation {self.interpolate!r}")
        if self.extend not in EXTENSIONS:
            raise ValueError(f"unsupported extend mode {self.extend!r}")

    @property
    def times(self) -> np.ndarray:
        """(n,) the curve's x values (the must points of a ``<dtmax lc=...>`` curve)."""
        return self.points[:, 0]

    def value(self, t: float) -> float:
        """The curve's value at time t (float)."""
        x, y = self.points[:, 0], self.points[:, 1]
        if len(x) == 1:
            return float(y[0])
        t0, t1 = x[0], x[-1]
        if t < t0 or t > t1:
            if self.extend == "constant":
                return float(y[0] if t < t0 else y[-1])
            if self.extend == "extrapolate":
                if t < t0:
                    return float(y[0] + (t - t0) * _slope(x[0], x[1], y[0], y[1]))
                return float(y[-1] + (t - t1) * _slope(x[-2], x[-1], y[-2], y[-1]))
            period = t1 - t0
            if period <= 0:
                return float(y[-1])
            k = np.floor((t - t0) / period)
            tr = t - k * period
            base = self._inside(tr)
            if self.extend == "repeat offset":
                base += k * (y[-1] - y[0])
            return float(base)
        return float(self._inside(t))

    def _inside(self, t: float) -> float:
        x, y = self.points[:, 0], self.points[:, 1]
        i = int(np.searchsorted(x, t, side="right")) - 1
        i = min(max(i, 0), len(x) - 2)
        if self.interpolate == "step":
            return float(y[i + 1] if t >= x[i + 1] else y[i])
        h = x[i + 1] - x[i]
        if h <= 0:
            return float(y[i + 1])
        s = (t - x[i]) / h
        if self.interpolate == "linear":
            return float(y[i] + s * (y[i + 1] - y[i]))
        # smooth: cubic Hermite with Catmull-Rom tangents (one-sided differences at the ends)
        m0 = _tangent(x, y, i)
        m1 = _tangent(x, y, i + 1)
        h00 = 2 * s**3 - 3 * s**2 + 1
        h10 = s**3 - 2 * s**2 + s
        h01 = -2 * s**3 + 3 * s**2
        h11 = s**3 - s**2
        return float(h00 * y[i] + h10 * h * m0 + h01 * y[i + 1] + h11 * h * m1)


def _slope(xa: float, xb: float, ya: float, yb: float) -> float:
    return 0.0 if xb == xa else (yb - ya) / (xb - xa)


def _tangent(x: np.ndarray, y: np.ndarray, i: int) -> float:
    if i == 0:
        return _slope(x[0], x[1], y[0], y[1])
    if i == len(x) - 1:
        return _slope(x[-2], x[-1], y[-2], y[-1])
    return _slope(x[i - 1], x[i + 1], y[i - 1], y[i + 1])
