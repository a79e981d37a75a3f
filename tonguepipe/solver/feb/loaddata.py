"""``<LoadData>``: load curves (spec 4.0 ``<load_controller type="loadcurve">``, spec 2.5 ``<loadcurve>``;
``FEBioLoadDataSection3``) and FEBio's math controllers (``type="math"``, ``"math-interval"``: an expression of
t, solver/controllers.py)."""

from __future__ import annotations

import numpy as np

from ..controllers import MathController, MathIntervalController
from ..loadcurve import LoadCurve
from .xml import children, fail, nearest, text, to_id, to_vector, where

CONTROLLER_TYPES = ("loadcurve", "math", "math-interval")     # the load controllers read (features.py)
#: the settings of the math controllers (FEMathController, FEMathIntervalController)
MATH_SETTINGS = {"math": {"math"}, "math-interval": {"math", "interval", "left_extend", "right_extend"}}


def read_section(r, ctx, el) -> None:
    for lc in children(el):
        if lc.tag == "load_controller":
            if lc.get("type") not in CONTROLLER_TYPES:
                raise fail(ctx, lc, f"unsupported load controller type {lc.get('type')!r}"
                           + nearest(lc.get("type"), CONTROLLER_TYPES))
            if lc.get("type") in MATH_SETTINGS:
                _add(r, ctx, lc, _math_controller(ctx, lc))
                continue
            interp, extend, pts = "linear", "constant", []
            for ch in children(lc):
                if ch.tag == "interpolate":
                    interp = text(ch)
                elif ch.tag == "extend":
                    extend = text(ch)
                elif ch.tag == "points":
                    pts += _points(ctx, ch, "pt", "points")
                else:
                    raise fail(ctx, ch, "unsupported load curve setting")
        elif lc.tag == "loadcurve":
            interp = lc.get("type", "linear")
            extend = lc.get("extend", "constant")
            pts = _points(ctx, lc, "point", "loadcurve")
        else:
            raise fail(ctx, lc, "unsupported LoadData entry")
        values = np.array(pts).reshape(-1, 2)
        if not np.isfinite(values).all():
            raise fail(ctx, lc, "load curve points must be finite numbers")
        try:
            curve = LoadCurve(values, interp, extend, lc.get("name", ""))
        except ValueError as exc:
            raise fail(ctx, lc, str(exc)) from None
        _add(r, ctx, lc, curve)


def _add(r, ctx, lc, controller) -> None:
    """Keep a controller under its ``id`` (required, unique)."""
    cid = lc.get("id")
    if cid is None:
        raise fail(ctx, lc, "missing id attribute")
    n = to_id(ctx, lc, cid, "load curve id")
    if n in r.curves:
        raise fail(ctx, lc, f"duplicate load curve id {n}")
    r.curves[n] = controller


def _math_controller(ctx, lc):
    """``<load_controller type="math">`` / ``"math-interval"``: the expression of t checked at its line
    (syntax, symbols; a constant one is evaluated, so 1/0 is caught here)."""
    from ..mathexpr import Expression, MathError

    kind = lc.get("type")
    got = {}
    for ch in children(lc):
        if ch.tag == "var":
            raise fail(ctx, ch, "model-parameter variables of a math controller are not supported")
        if ch.tag not in MATH_SETTINGS[kind]:
            raise fail(ctx, ch, f"unsupported {kind} controller setting")
        got[ch.tag] = ch
    if "math" not in got:
        raise fail(ctx, lc, f"{kind} controller needs <math>")
    try:
        expr = Expression(text(got["math"]))
        expr.check_symbols(("t",))
        if not expr.variables:
            expr()
    except MathError as exc:
        raise fail(ctx, got["math"], str(exc)) from None
    if kind == "math":
        return MathController(expr, lc.get("name", ""), where(ctx, got["math"]))
    interval = to_vector(ctx, got["interval"], 2) if "interval" in got else (0.0, 1.0)
    ext = {k: text(got[k]).lower() if k in got else "constant" for k in ("left_extend", "right_extend")}
    try:
        return MathIntervalController(expr, interval, ext["left_extend"], ext["right_extend"], lc.get("name", ""),
                                      where(ctx, got["math"]))
    except ValueError as exc:
        bad = next((got[k] for k in ("left_extend", "right_extend") if k in got and text(got[k]).lower()
                    not in MathIntervalController.EXTENDS), got.get("interval", lc))
        raise fail(ctx, bad, str(exc)) from None


def _points(ctx, el, tag: str, entry: str) -> list:
    """The (x, y) points of a curve: the <tag> children of el (spec 4.0 <pt>, spec 2.5 <point>)."""
    pts = []
    for p in children(el):
        if p.tag != tag:
            raise fail(ctx, p, f"unsupported {entry} entry")
        pts.append(to_vector(ctx, p, 2))
    return pts
