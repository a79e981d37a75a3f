"""What an activation level means: its limits, and how a run deck carries it (the one owner of both).

A *level* is the active stress a control's muscles are asked for, in MPa. Full activation is the active
contraction's Tmax of Table 4.2, :data:`FULL_ACTIVATION_MPA` (0.35 MPa); designs count levels in its
multiples (D1: {0, 0.35}, D2: {0, 0.175, 0.35}, §6.1.1's SG up to 0.7). Every level the pipeline takes, in a
design, a deck or the viewer's "solve this", is checked here, with one set of limits: finite, >= 0 and at
most :data:`MAX_LEVEL_MPA`.

**The deck encoding.** A run deck gives each control's muscle material ``<Tmax>`` = full activation and
``<ascl lc="n">1</ascl>``, and the load curve ``n``, named ``act_<control>``, ramps from 0 to
level / full activation. FEBio (and the bundled solver) apply the active stress Tmax × ascl × lc(t), so at
the end of the ramp a control stands at its level. :func:`curve_end` and the deck constants are what the
deck writer (``tonguepipe.deck.run``) writes; :func:`deck_levels` reads the applied levels back from a read
deck alone, and :func:`domain_scales` gives the solver's per-domain ascl for levels, through the deck's own
domain -> material -> curve -> control mapping (``tonguepipe export vtu``). Change the encoding here and
every reader follows.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from numbers import Real

import numpy as np

from tonguepipe.errors import ActivationError

#: MPa: full activation of a muscle, the active contraction's Tmax (Table 4.2).
FULL_ACTIVATION_MPA = 0.35
#: MPa: the largest level accepted anywhere (the dissertation's range is 0-0.35, 0.7 for §6.1.1's SG).
MAX_LEVEL_MPA = 1.0
#: The deck's nominal ``<ascl>`` of a control's material; its load curve carries the level.
DECK_ASCL = 1.0
#: A control's activation curve in a run deck is named this prefix + the control's name.
CURVE_PREFIX = "act_"


# ------------------------------------------------------------------------------------------ the limits


def level_problem(value) -> str | None:
    """Why ``value`` is not a level (None when it is one): a real number, finite, in [0, MAX_LEVEL_MPA]."""
    if isinstance(value, bool) or not isinstance(value, Real):
        return f"{value!r} is not a number (MPa)"
    v = float(value)
    if not math.isfinite(v) or not 0.0 <= v <= MAX_LEVEL_MPA:
        return (f"{v:g} MPa is not a level: outside [0, {MAX_LEVEL_MPA:g}] MPa "
                f"(a level is finite, >= 0 and at most {MAX_LEVEL_MPA:g} MPa)")
    return None


def check_level(value, where: str = "") -> float:
    """``value`` as a float level; :class:`ActivationError` ``"<where>: <problem>"`` when it is not one."""
    problem = level_problem(value)
    if problem is not None:
        raise ActivationError(f"{where}: {problem}" if where else problem)
    return float(value)


def check_levels(controls: Iterable[str], levels: Mapping, where: str = "") -> dict[str, float]:
    """{control: MPa} for every control, in ``controls``' order (a missing control is 0, at rest).

    :class:`ActivationError` on a name that is not a control or on a value that is not a level."""
    controls = list(controls)
    if not isinstance(levels, Mapping):
        raise ActivationError(f"{where + ': ' if where else ''}expected {{control: MPa}}, not {type(levels).__name__}")
    unknown = [k for k in levels if k not in controls]
    if unknown:
        raise ActivationError(f"{where + ': ' if where else ''}unknown control(s) {', '.join(map(str, unknown))} "
                              f"(controls: {' '.join(controls)})")
    prefix = f"{where}: " if where else ""
    return {c: check_level(levels.get(c, 0.0), f"{prefix}control {c}") for c in controls}


def bad_levels(levels: np.ndarray) -> np.ndarray:
    """Boolean mask of the entries of a level table that are not levels (the table form of :func:`check_level`)."""
    L = np.asarray(levels, dtype=float)
    with np.errstate(invalid="ignore"):
        return ~np.isfinite(L) | (L < 0) | (L > MAX_LEVEL_MPA)


# ------------------------------------------------------------------------------------- the deck encoding


def curve_end(level: float) -> float:
    """The value a control's activation curve ramps to for ``level`` MPa (its ascl is :data:`DECK_ASCL`)."""
    return float(level) / (FULL_ACTIVATION_MPA * DECK_ASCL)


def curve_name(control: str) -> str:
    """The name of ``control``'s activation curve in a run deck."""
    return CURVE_PREFIX + control


def curve_control(name: str | None) -> str | None:
    """The control whose activation curve is named ``name`` (None: not an activation curve)."""
    return name[len(CURVE_PREFIX):] if name and name.startswith(CURVE_PREFIX) else None


def final_time(fe_model) -> float:
    """The end time of a read deck's analysis (every step's time_steps × step_size, as the solver marches)."""
    return float(sum(s.control.time_steps * s.control.step_size for s in fe_model.steps))


def _activation_of(md) -> tuple[int | None, float, float]:
    """(load curve, scale, full MPa) of a read material's activation: trans iso Mooney-Rivlin's active
    contraction (ascl on its curve, Tmax) or muscle material (activation on its curve, smax); (None, 0, 0)
    for a passive material."""
    if md.active is not None:
        return md.ascl_lc, md.ascl, md.active["Tmax"]
    tree = getattr(md, "tree", None)
    if md.kind == "law" and tree is not None and tree.type == "muscle material":
        value, lc = tree.params.get("activation", (0.0, None))
        return lc, float(value), float(tree.params.get("smax", (0.0, None))[0])
    return None, 0.0, 0.0


def domain_controls(fe_model) -> list[str | None]:
    """Per domain of a read deck (``tonguepipe.deck.reader.read_deck``), the control driving it: the name of
    the activation curve of its material; None for a passive domain (the mucosa)."""
    out = []
    for d in fe_model.domains:
        lc = _activation_of(fe_model.materials[d.material])[0]
        out.append(None if lc is None else curve_control(fe_model.load_curves[lc].name))
    return out


def deck_levels(fe_model, t: float | None = None) -> dict[str, float]:
    """{control: MPa} a read deck applies at time ``t`` (default: the end of its analysis), from the deck
    alone: Tmax × ascl × lc(t) (muscle material: smax × activation × lc(t)) of each control's material. Two domains of one control must agree."""
    t = final_time(fe_model) if t is None else float(t)
    out: dict[str, float] = {}
    for d, control in zip(fe_model.domains, domain_controls(fe_model), strict=True):
        if control is None:
            continue
        lc, scale, full = _activation_of(fe_model.materials[d.material])
        level = full * scale * fe_model.curve_value(lc, t)
        if control in out and not math.isclose(out[control], level, rel_tol=1e-12, abs_tol=1e-15):
            raise ActivationError(f"{fe_model.path}: control {control} is at {out[control]:g} MPa in one domain "
                                  f"and {level:g} MPa in {d.name}")
        out[control] = level
    return out


def domain_scales(fe_model, levels: Mapping[str, float]) -> list[float]:
    """Per domain of a read deck, the ascl at which the solver applies ``levels`` (MPa per control): the
    level over the material's own Tmax, so that Tmax × ascl is the level, as :func:`deck_levels` reads it
    (0 for passive domains)."""
    out = []
    for d, control in zip(fe_model.domains, domain_controls(fe_model), strict=True):
        full = _activation_of(fe_model.materials[d.material])[2] if control is not None else 0.0
        out.append(float(levels.get(control, 0.0)) / full if full else 0.0)
    return out
