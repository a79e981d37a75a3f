"""``<LoadData>``: load curves (spec 4.0 ``<load_controller type="loadcurve">``, spec 2.5 ``<loadcurve>``;
``FEBioLoadDataSection3``)."""

from __future__ import annotations

import numpy as np

from ..loadcurve import LoadCurve
from .xml import children, fail, nearest, text, to_id, to_vector

CONTROLLER_TYPES = ("loadcurve",)     # the load controllers read (features.py)


def read_section(r, ctx, el) -> None:
    for lc in children(el):
        if lc.tag == "load_controller":
            if lc.get("type") not in CONTROLLER_TYPES:
                raise fail(ctx, lc, f"unsupported load controller type {lc.get('type')!r}"
                           + nearest(lc.get("type"), CONTROLLER_TYPES))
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
        cid = lc.get("id")
        if cid is None:
            raise fail(ctx, lc, "missing id attribute")
        n = to_id(ctx, lc, cid, "load curve id")
        if n in r.curves:
            raise fail(ctx, lc, f"duplicate load curve id {n}")
        values = np.array(pts).reshape(-1, 2)
        if not np.isfinite(values).all():
            raise fail(ctx, lc, "load curve points must be finite numbers")
        try:
            r.curves[n] = LoadCurve(values, interp, extend, lc.get("name", ""))
        except ValueError as exc:
            raise fail(ctx, lc, str(exc)) from None


def _points(ctx, el, tag: str, entry: str) -> list:
    """The (x, y) points of a curve: the <tag> children of el (spec 4.0 <pt>, spec 2.5 <point>)."""
    pts = []
    for p in children(el):
        if p.tag != tag:
            raise fail(ctx, p, f"unsupported {entry} entry")
        pts.append(to_vector(ctx, p, 2))
    return pts
