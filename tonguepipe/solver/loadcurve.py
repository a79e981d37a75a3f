"""FEBio load curves (``<load_controller type="loadcurve">`` in spec 4.0, ``<loadcurve>`` in 2.5), evaluated
exactly as FEBio's PointCurve::value and ExtendValue (FECore/PointCurve.cpp).

A curve is a sorted table of points (t_i, y_i). At a time equal to the first or last x: that y. Inside, with
n the first point whose x is greater than t (FEBio's binarySearch):

* ``LINEAR``: y_{n-1} + (y_n − y_{n-1})(t − t_{n-1})/(t_n − t_{n-1});
* ``STEP``: y_n (the value of the NEXT point: a step curve jumps at the start of each interval);
* ``SMOOTH``: 2 points linear, 3 points the quadratic through them, more: the quadratic of the first three (first
  interval) or last three (last interval) points, else the linear blend of the two quadratics through
  (n−2, n−1, n) and (n−1, n, n+1);
* ``SMOOTH STEP``: y_{n-1} + (y_n − y_{n-1}) w³ (10 − 15w + 6w²), w the position in the interval.

Outside [t_0, t_N] (extend): ``CONSTANT`` holds the end values; ``EXTRAPOLATE`` continues the end segment
(LINEAR), holds the ends (STEP, SMOOTH STEP) or continues the secant over the last 0.1 % of the range
(SMOOTH); ``REPEAT`` shifts t by the period until inside; ``REPEAT OFFSET`` also adds the rise y_N − y_0 per period.
FEBio scales a parameter as ``value × lc(t)``; the curve itself knows nothing of the parameter.

The other load controllers read (controllers.py: FEBio's math controllers) answer the same ``value(t)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

INTERPOLATIONS = ("linear", "step", "smooth", "smooth step")
EXTENSIONS = ("constant", "extrapolate", "repeat", "repeat offset")


#: FEPointFunction's interpolation names that differ from a load curve's
POINT_INTERPOLATIONS = {"smooth-step": "smooth step"}


def point_function(params: dict) -> LoadCurve:
    """A ``point`` function (FEBio's FEPointFunction, a MatNode's params as read) as a LoadCurve."""
    interp = params.get("interpolate", ("linear", None))[0]
    return LoadCurve(np.array(params["points"][0], dtype=float).reshape(-1, 2),
                     POINT_INTERPOLATIONS.get(interp, interp), params.get("extend", ("constant", None))[0])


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
        N = len(x) - 1
        if N == 0:
            return float(y[0])
        if t == x[0]:
            return float(y[0])
        if t == x[N]:
            return float(y[N])
        if t < x[0] or t > x[N]:
            return float(self._extend(t))
        return float(self._inside(t))

    def derive(self, t: float) -> float:
        """dy/dt as FEBio's PointCurve::derive for these interpolations: a central difference with
        h = 1e-9 (t_N − t_0) inside, the one-sided second-order difference from t_N on and below t_0."""
        x = self.points[:, 0]
        if len(x) <= 1:
            return 0.0
        h = (x[-1] - x[0]) * 1e-9
        if t >= x[-1]:
            return (self.value(t - 2 * h) - 4 * self.value(t - h) + 3 * self.value(t)) / (2 * h)
        if t < x[0]:
            return (-self.value(t + 2 * h) + 4 * self.value(t + h) - 3 * self.value(t)) / (2 * h)
        return (self.value(t + h) - self.value(t - h)) / (2 * h)

    def _inside(self, t: float) -> float:
        x, y = self.points[:, 0], self.points[:, 1]
        npts = len(x)
        n = int(np.searchsorted(x, t, side="right"))      # FEBio's binarySearch: first x > t
        if self.interpolate == "linear":
            return _lerp(t, x[n - 1], y[n - 1], x[n], y[n])
        if self.interpolate == "step":
            return y[n]
        if self.interpolate == "smooth step":
            w = (t - x[n - 1]) / (x[n] - x[n - 1])
            w2 = w * w
            return y[n - 1] + (y[n] - y[n - 1]) * (w * w2) * (10.0 - 15.0 * w + 6.0 * w2)
        # smooth
        if npts == 2:
            return _lerp(t, x[0], y[0], x[1], y[1])
        if npts == 3:
            return _qerp(t, x[0], y[0], x[1], y[1], x[2], y[2])
        if n == 1:
            return _qerp(t, x[0], y[0], x[1], y[1], x[2], y[2])
        if n == npts - 1:
            return _qerp(t, x[n - 2], y[n - 2], x[n - 1], y[n - 1], x[n], y[n])
        q1 = _qerp(t, x[n - 2], y[n - 2], x[n - 1], y[n - 1], x[n], y[n])
        q2 = _qerp(t, x[n - 1], y[n - 1], x[n], y[n], x[n + 1], y[n + 1])
        return _lerp(t, x[n - 1], q1, x[n], q2)

    def _extend(self, t: float) -> float:
        x, y = self.points[:, 0], self.points[:, 1]
        N = len(x) - 1
        Dt = x[N] - x[0]
        dt = 0.001 * Dt
        if dt == 0:
            return y[0]
        if self.extend == "constant":
            return y[0] if t < x[0] else y[N]
        if self.extend == "extrapolate":
            if self.interpolate in ("step", "smooth step"):
                return y[0] if t < x[0] else y[N]
            if self.interpolate == "linear":
                if t < x[0]:
                    return _lerp(t, x[0], y[0], x[1], y[1])
                return _lerp(t, x[N - 1], y[N - 1], x[N], y[N])
            if t < x[0]:
                return _lerp(t, x[0], y[0], x[0] + dt, self.value(x[0] + dt))
            return _lerp(t, x[N] - dt, self.value(x[N] - dt), x[N], y[N])
        k = 0
        if t < x[0]:
            while t < x[0]:
                t += Dt
                k -= 1
        else:
            while t > x[N]:
                t -= Dt
                k += 1
        off = k * (y[N] - y[0]) if self.extend == "repeat offset" else 0.0
        return self.value(t) + off


def _lerp(t, t0, f0, t1, f1):
    return f0 + (f1 - f0) * (t - t0) / (t1 - t0)


def _qerp(t, t0, f0, t1, f1, t2, f2):
    q0 = ((t2 - t) * (t1 - t)) / ((t2 - t0) * (t1 - t0))
    q1 = ((t2 - t) * (t - t0)) / ((t2 - t1) * (t1 - t0))
    q2 = ((t - t1) * (t - t0)) / ((t2 - t1) * (t2 - t0))
    return f0 * q0 + f1 * q1 + f2 * q2

