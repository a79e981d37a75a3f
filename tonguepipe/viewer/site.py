"""`tonguepipe viewer build`: the static Tongue Viewer site of one study.

The site is the package's ``static/`` files (index.html, viewer.css, viewer.js: three.js and the app, built
from ``viewer-src/``) plus ``data.js``, which sets ``window.TONGUEPIPE_VIEWER_DATA``: a plain script, not a
fetched file, so the page works from a folder opened with ``file://`` as well as from a server. Large float
arrays travel as base64 of their little-endian float64 bytes and small ones as JSON numbers (Python writes
the shortest repr that round-trips), so the page computes with exactly the weights Python has.
"""

from __future__ import annotations

import base64
import json
from dataclasses import dataclass
from importlib.resources import files
from pathlib import Path

import numpy as np

from tonguepipe.atomic import atomic_write_bytes, atomic_write_text
from tonguepipe.errors import InputFileError
from tonguepipe.export.viewer_model import (
    FOOTPRINT_REACH_MM,
    FOOTPRINT_TOUCH_MM,
    SITE_HULL_BYTES,
    ViewerModel,
)
from tonguepipe.layout.output_dir import claim_output_dir

#: The built page, package data of tonguepipe.viewer (pyproject.toml), found through importlib.resources.
STATIC = files("tonguepipe.viewer") / "static"
STATIC_FILES = ("index.html", "viewer.css", "viewer.js")
DATA_FILE = "data.js"
DATA_FORMAT = "tonguepipe-viewer"
DATA_PREFIX = "window.TONGUEPIPE_VIEWER_DATA = "
#: Written first into a site's folder: the folder is a viewer site, whose files `viewer build` may replace.
SITE_MARKER = ".tonguepipe-viewer-site"
#: Posture-parameter sliders reach this fraction of the sample's range beyond it, so that a user can
#: leave the range and see the warning.
SLIDER_MARGIN = 0.15


@dataclass(frozen=True)
class Site:
    folder: Path
    n_bytes: int
    hull_method: str
    n_facets: int

    @property
    def index(self) -> Path:
        return self.folder / "index.html"


def _b64(a: np.ndarray, dtype: str) -> str:
    return base64.b64encode(np.ascontiguousarray(a, dtype=dtype).tobytes()).decode("ascii")


def _floats(a) -> list[float]:
    v = np.asarray(a, dtype=np.float64).ravel()
    if not np.all(np.isfinite(v)):
        raise InputFileError("viewer data: non-finite numbers in the model")
    return [float(x) for x in v]


def _net(net) -> dict:
    return {
        "layers": [{"n_in": int(W.shape[0]), "n_out": int(W.shape[1]), "W": _floats(W), "b": _floats(b)}
                   for W, b in zip(net.weights, net.biases, strict=True)],
        "hidden": "tanh", "output": "linear",
        "in_min": _floats(net.in_min), "in_max": _floats(net.in_max),
        "out_min": _floats(net.out_min), "out_max": _floats(net.out_max),
    }


def _linear(m) -> dict:
    return {"p": int(m.coef.shape[0]), "q": int(m.coef.shape[1]), "coef": _floats(m.coef),
            "intercept": _floats(m.intercept)}


def viewer_data(vm: ViewerModel, hull_bytes: int = SITE_HULL_BYTES) -> dict:
    """The page's data: everything ``ViewerModel.forward/inverse/posture/inside`` need, and labels.
    hull_bytes: the most base64 the hull's facets, and apart from them its sample, may take."""
    from tonguepipe import __version__

    k = vm.n_components
    lo, hi = vm.param_range
    rest_p = vm.rest_params[:k]
    span = np.where(hi > lo, hi - lo, 1.0)
    s_lo = np.minimum(lo - SLIDER_MARGIN * span, rest_p)
    s_hi = np.maximum(hi + SLIDER_MARGIN * span, rest_p)
    box_lo, box_hi = vm.hull_box
    tolerance = {m: vm.hull.tol(None if m == "parameters" else m) for m in ("parameters", "network", "linear")}
    common = {"n_facets": vm.hull.n_facets, "tolerance": tolerance, "box_min": _floats(box_lo),
              "box_max": _floats(box_hi), "n_sample": int(vm.hull.sample.shape[0])}
    # The sample (runs and rest) travels whenever it fits and spans the parameters, so the page can compute
    # the gauge itself (HullGauge in model.js) where the facets are too many to ship.
    if vm.hull.full and 4 * vm.hull.sample.nbytes / 3 <= hull_bytes:
        common["sample"] = _b64(vm.hull.sample, "<f8")
    if vm.hull.rows is not None and 4 * vm.hull.rows.nbytes / 3 <= hull_bytes:
        hull = {"method": "facets", "rows": _b64(vm.hull.rows, "<f8"), **common}
    elif "sample" in common:
        hull = {"method": "gauge", "note": vm.hull.note, **common}
    else:
        hull = {"method": "lp", "note": vm.hull.note, **common}
    return {
        "format": DATA_FORMAT, "version": 1, "tonguepipe": __version__,
        "study": vm.study, "basis": vm.basis_study, "notes": vm.notes,
        "controls": list(vm.controls), "parameters": vm.parameters, "n_runs": int(vm.scores.shape[0]),
        "n_points": vm.n_points, "n_faces": int(vm.faces.shape[0]),
        "faces": _b64(vm.faces, "<u4"), "rest": _b64(vm.rest, "<f8"), "mean": _b64(vm.mean, "<f8"),
        "components": _b64(vm.components[:k], "<f8"),
        "param_min": _floats(lo), "param_max": _floats(hi), "param_rest": _floats(rest_p),
        "box_tolerance": vm.box_tolerance,
        "param_slider_min": _floats(s_lo), "param_slider_max": _floats(s_hi),
        "act_min": _floats(vm.activations.min(axis=0)), "act_slider_max": _floats(vm.activations.max(axis=0)),
        "u_max": vm.u_max,
        "forward": _net(vm.forward_net), "backward": _net(vm.backward_net),
        "linear_forward": _linear(vm.linear_forward), "linear_backward": _linear(vm.linear_backward),
        "hull": hull,
        "palate": None if vm.palate is None else {
            "n_points": int(len(vm.palate[0])), "n_faces": int(len(vm.palate[1])),
            "points": _b64(vm.palate[0], "<f8"), "faces": _b64(vm.palate[1], "<u4"),
            "reach_mm": FOOTPRINT_REACH_MM, "touch_mm": FOOTPRINT_TOUCH_MM},
    }


def _earlier_site(folder: Path) -> bool:
    """A site an earlier tonguepipe built (before SITE_MARKER): the site's files only, our data.js among them."""
    names = {p.name for p in folder.iterdir()}
    if not names <= {*STATIC_FILES, DATA_FILE} or DATA_FILE not in names:
        return False
    with open(folder / DATA_FILE, "rb") as fh:
        return fh.read(len(DATA_PREFIX)) == DATA_PREFIX.encode()


def build_site(vm: ViewerModel, out, hull_bytes: int = SITE_HULL_BYTES, *, command: str = "viewer build") -> Site:
    """Write the site into ``out``: a new or empty folder, or a site built before (whose files are replaced);
    a folder holding anything else is refused (``layout.output_dir``). hull_bytes as for :func:`viewer_data`."""
    missing = [f for f in STATIC_FILES if not (STATIC / f).is_file()]
    if missing:
        raise InputFileError(f"{STATIC}: the built viewer is missing {', '.join(missing)} "
                             "(rebuild it: cd viewer-src && npm ci && npm run build)")
    out = claim_output_dir(out, SITE_MARKER, command, legacy=_earlier_site)
    for f in STATIC_FILES:
        atomic_write_bytes(out / f, (STATIC / f).read_bytes())
    data = viewer_data(vm, hull_bytes)
    text = DATA_PREFIX + json.dumps(data, separators=(",", ":"), allow_nan=False) + ";\n"
    atomic_write_text(out / DATA_FILE, text)
    n_bytes = sum((out / f).stat().st_size for f in (*STATIC_FILES, DATA_FILE))
    return Site(folder=out, n_bytes=n_bytes, hull_method=data["hull"]["method"], n_facets=vm.hull.n_facets)
