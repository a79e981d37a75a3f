"""Control schemes as data (docs/design/pipeline.md §3): TOML files naming controls as muscles ∩ selectors.

Built-in schemes live in ``templates/schemes/<name>.toml`` (package data: ``tonguepipe.config``; testing, symmetric, antisymmetric, halle and
an example of the user's compartments scheme); a user's scheme is any TOML file of the same form, given
by path. A scheme file holds ``name``, ``description``, optional ``hyoid`` (the scheme needs the hyoid /
mandible sets), ``shift`` (what ``shift_mm`` of a run deck means: "jaw_hyoid", the default, moves hyoid and
mandible nodes by (0, s, −s) mm, anterior plus inferior as in §6.1.1; "geniohyoid" moves the hyoid nodes
s mm along the geniohyoid line), ``fan_split_deg``, ``split_sides`` (each control becomes _L and _R) and
``muscle_law`` (the material of every muscle control, one of :data:`MUSCLE_LAWS`; ``assign --muscle-law``
overrides it) and ``[[control]]`` tables with ``name``, ``muscles`` and selectors, all ANDed:

* ``side = "left" | "right"``: of the midsagittal plane x = x_mid (the centre sagittal slice of TV);
  left is the side of the anatomy's ``*_left`` attachment sites (x < x_mid unless those sites lie at x > x_mid).
* ``plane = {point, normal, side}`` or ``planes = [...]``: side "positive" keeps (c − point)·normal ≥ 0,
  "negative" keeps < 0, so two planes with opposite sides partition exactly.
* ``box = {min, max}`` or ``boxes``: min ≤ c < max componentwise (mm).
* ``fan = "horizontal" | "oblique"``: the genioglossus fan split of the halle scheme.
* ``fibre = [fx, fy, fz]``: a uniform fibre direction instead of the anatomy's (the testing scheme).

Every muscle element must fall in exactly one control; anything else is an AssignError naming the muscle,
the control(s) and the count.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tonguepipe.config import builtin_scheme_files
from tonguepipe.errors import AssignError

from .properties import MUCOSA, TISSUES

MUSCLE_NAMES = TISSUES[:MUCOSA]
_SELECTORS = {"name", "muscles", "side", "plane", "planes", "box", "boxes", "fan", "fibre"}
_SCHEME_KEYS = {"name", "description", "hyoid", "shift", "fan_split_deg", "split_sides", "muscle_law", "control"}
#: The muscle laws a scheme (or ``assign --muscle-law``) may choose for its controls' materials, the first the
#: default: FEBio's ``trans iso Mooney-Rivlin`` with its (Guccione) active contraction, as the dissertation's
#: Table 4.2, or FEBio's ``muscle material`` (Blemker's active muscle). The deck writer
#: (``tonguepipe.deck.run``) owns the FEBio material each name becomes.
MUSCLE_LAWS = {"trans-iso-mr": "FEBio's trans iso Mooney-Rivlin with active_contraction (Table 4.2)",
               "muscle": "FEBio's muscle material (Blemker's active muscle)"}
DEFAULT_MUSCLE_LAW = "trans-iso-mr"


@dataclass(frozen=True)
class Control:
    """One control: a name, the muscles it drives and its selectors (raw TOML tables)."""

    name: str
    muscles: tuple[str, ...]
    selectors: dict = field(default_factory=dict)

    @property
    def fibre(self) -> np.ndarray | None:
        f = self.selectors.get("fibre")
        return None if f is None else np.asarray(f, float) / np.linalg.norm(f)


@dataclass(frozen=True)
class Scheme:
    name: str
    description: str
    controls: tuple[Control, ...]
    hyoid: bool = False
    shift: str = "jaw_hyoid"
    fan_split_deg: float = 30.0
    source: str = ""
    muscle_law: str = DEFAULT_MUSCLE_LAW

    @property
    def control_names(self) -> list[str]:
        return [c.name for c in self.controls]


@dataclass(frozen=True)
class Geometry:
    """What selectors need to know about the anatomy (mm, mesh frame).

    x_mid: midsagittal plane. left_is_low_x: whether the anatomy's left lies at x < x_mid.
    gg_origin: (3,) centroid of the gg_mandible voxels; gg_hyoid: (3,) centroid of the gg_hyoid voxels.
    """

    x_mid: float
    left_is_low_x: bool = True
    gg_origin: np.ndarray | None = None
    gg_hyoid: np.ndarray | None = None


def builtin_schemes() -> list[str]:
    """Names of the schemes shipped in templates/schemes/, sorted."""
    return list(builtin_scheme_files())


def load_scheme(name_or_path: str | Path) -> Scheme:
    """A built-in scheme by name, or a user's scheme file by path. Raises AssignError on bad input."""
    p = Path(name_or_path)
    builtin = builtin_scheme_files()
    if not p.suffix and p.name in builtin and not p.is_file():
        p = builtin[p.name]
    if not p.is_file():
        raise AssignError(f"unknown scheme {str(name_or_path)!r}: not a built-in ({', '.join(builtin_schemes())}) nor a file")
    try:
        data = tomllib.loads(p.read_text())
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise AssignError(f"{p}: not a valid TOML scheme file ({exc})") from exc
    return parse_scheme(data, source=str(p))


def parse_scheme(data: dict, *, source: str = "<scheme>") -> Scheme:
    """A Scheme from the parsed TOML of a scheme file (see the module docstring)."""
    extra = set(data) - _SCHEME_KEYS
    if extra:
        raise AssignError(f"{source}: unknown scheme key(s) {sorted(extra)}")
    raw = data.get("control") or []
    if not raw:
        raise AssignError(f"{source}: the scheme defines no [[control]]")
    controls = []
    for n, c in enumerate(raw):
        if "name" not in c or "muscles" not in c:
            raise AssignError(f"{source}: control #{n + 1} needs a name and a list of muscles")
        bad = set(c) - _SELECTORS
        if bad:
            raise AssignError(f"{source}: control {c['name']!r}: unknown key(s) {sorted(bad)}")
        muscles = tuple(c["muscles"])
        unknown = [m for m in muscles if m not in MUSCLE_NAMES]
        if unknown:
            raise AssignError(f"{source}: control {c['name']!r}: unknown muscle(s) {unknown} (known: {' '.join(MUSCLE_NAMES)})")
        _check_selectors(source, c)
        sel = {k: v for k, v in c.items() if k not in ("name", "muscles")}
        if data.get("split_sides"):
            if "side" in c:
                raise AssignError(f"{source}: control {c['name']!r} has a side but the scheme splits sides itself")
            controls.append(Control(f"{c['name']}_L", muscles, {**sel, "side": "left"}))
            controls.append(Control(f"{c['name']}_R", muscles, {**sel, "side": "right"}))
        else:
            controls.append(Control(str(c["name"]), muscles, sel))
    names = [c.name for c in controls]
    for nm in names:
        if not nm.replace("_", "").isalnum() or nm == "mucosa" or not nm[0].isalpha():
            raise AssignError(f"{source}: control name {nm!r} must be letters, digits and _, start with a letter, not 'mucosa'")
    dup = sorted({nm for nm in names if names.count(nm) > 1})
    if dup:
        raise AssignError(f"{source}: control name(s) {dup} used twice")
    shift = data.get("shift", "jaw_hyoid")
    if shift not in ("jaw_hyoid", "geniohyoid"):
        raise AssignError(f"{source}: shift must be 'jaw_hyoid' or 'geniohyoid', not {shift!r}")
    law = check_muscle_law(data.get("muscle_law", DEFAULT_MUSCLE_LAW), source)
    return Scheme(
        name=str(data.get("name", Path(source).stem)),
        description=str(data.get("description", "")),
        controls=tuple(controls),
        hyoid=bool(data.get("hyoid", False)),
        shift=shift,
        fan_split_deg=float(data.get("fan_split_deg", 30.0)),
        source=source,
        muscle_law=law,
    )


def check_muscle_law(law, source: str = "--muscle-law") -> str:
    """``law`` if it is one of :data:`MUSCLE_LAWS`, else an AssignError naming them."""
    if law not in MUSCLE_LAWS:
        raise AssignError(f"{source}: muscle_law must be one of {', '.join(MUSCLE_LAWS)}, not {law!r}")
    return law


def _vec3(source, cname, what, v) -> np.ndarray:
    a = np.asarray(v, dtype=float) if isinstance(v, list) else None
    if a is None or a.shape != (3,) or not np.isfinite(a).all():
        raise AssignError(f"{source}: control {cname!r}: {what} must be a list of 3 numbers, not {v!r}")
    return a


def _check_selectors(source: str, c: dict) -> None:
    name = c["name"]
    if "side" in c and c["side"] not in ("left", "right"):
        raise AssignError(f"{source}: control {name!r}: side must be 'left' or 'right'")
    if "fan" in c and c["fan"] not in ("horizontal", "oblique"):
        raise AssignError(f"{source}: control {name!r}: fan must be 'horizontal' or 'oblique'")
    for pl in _as_list(c, "plane", "planes"):
        if not isinstance(pl, dict):
            raise AssignError(f"{source}: control {name!r}: a plane is a table {{point, normal, side}}")
        _vec3(source, name, "plane point", pl.get("point"))
        nrm = _vec3(source, name, "plane normal", pl.get("normal"))
        if np.linalg.norm(nrm) == 0:
            raise AssignError(f"{source}: control {name!r}: plane normal is zero")
        if pl.get("side", "positive") not in ("positive", "negative"):
            raise AssignError(f"{source}: control {name!r}: plane side must be 'positive' or 'negative'")
    for bx in _as_list(c, "box", "boxes"):
        if not isinstance(bx, dict):
            raise AssignError(f"{source}: control {name!r}: a box is a table {{min, max}}")
        _vec3(source, name, "box min", bx.get("min"))
        _vec3(source, name, "box max", bx.get("max"))
    if "fibre" in c:
        f = _vec3(source, name, "fibre", c["fibre"])
        if np.linalg.norm(f) == 0:
            raise AssignError(f"{source}: control {name!r}: fibre is zero")


def _as_list(c: dict, one: str, many: str) -> list:
    out = [c[one]] if one in c else []
    return out + list(c.get(many, []))


def select(control: Control, scheme: Scheme, tissue: np.ndarray, centres: np.ndarray, geo: Geometry) -> np.ndarray:
    """(n_el,) bool: the elements of ``control`` given per-element tissue (n_el,) and centres (n_el, 3) mm."""
    idx = [TISSUES.index(m) for m in control.muscles]
    mask = np.isin(tissue, idx)
    sel = control.selectors
    if "side" in sel:
        low = centres[:, 0] < geo.x_mid
        mask &= low if (sel["side"] == "left") == geo.left_is_low_x else ~low
    for pl in _as_list(sel, "plane", "planes"):
        d = (centres - np.asarray(pl["point"], float)) @ np.asarray(pl["normal"], float)
        mask &= d >= 0 if pl.get("side", "positive") == "positive" else d < 0
    for bx in _as_list(sel, "box", "boxes"):
        lo, hi = np.asarray(bx["min"], float), np.asarray(bx["max"], float)
        mask &= np.all((centres >= lo) & (centres < hi), axis=1)
    if "fan" in sel:
        mask &= _fan_horizontal(centres, scheme, geo) == (sel["fan"] == "horizontal")
    return mask


def _fan_horizontal(centres: np.ndarray, scheme: Scheme, geo: Geometry) -> np.ndarray:
    """(n_el,) bool: the element's ray from the GG origin lies within fan_split_deg of the hyoid line (y, z)."""
    if geo.gg_origin is None or geo.gg_hyoid is None:
        raise AssignError(f"scheme {scheme.name!r}: the fan split needs the gg_mandible and gg_hyoid attachment sites")
    h = (geo.gg_hyoid - geo.gg_origin)[1:]
    r = centres[:, 1:] - geo.gg_origin[1:]
    cos = (r @ h) / np.maximum(np.linalg.norm(r, axis=1) * np.linalg.norm(h), 1e-12)
    return cos >= np.cos(np.radians(scheme.fan_split_deg))


def control_index(scheme: Scheme, tissue: np.ndarray, centres: np.ndarray, geo: Geometry) -> np.ndarray:
    """(n_el,) int64 control index of each element (−1 for mucosa). Raises AssignError unless the
    controls partition the muscle elements exactly (none left over, none controlled twice)."""
    n = len(tissue)
    out = np.full(n, -1, dtype=np.int64)
    hits = np.zeros(n, dtype=np.int64)
    masks = []
    for k, c in enumerate(scheme.controls):
        m = select(c, scheme, tissue, centres, geo)
        masks.append(m)
        out[m] = k
        hits += m
    muscle = tissue != MUCOSA
    twice = np.flatnonzero(hits > 1)
    if twice.size:
        e = twice[0]
        both = [c.name for c, m in zip(scheme.controls, masks, strict=True) if m[e]]
        raise AssignError(
            f"scheme {scheme.name!r}: {twice.size} muscle elements are controlled twice "
            f"(first: a {TISSUES[tissue[e]]} element in controls {both})"
        )
    left = np.flatnonzero(muscle & (hits == 0))
    if left.size:
        counts = {TISSUES[t]: int((tissue[left] == t).sum()) for t in np.unique(tissue[left])}
        raise AssignError(f"scheme {scheme.name!r} leaves muscle elements uncontrolled: {counts}")
    return out
