"""``<Control>``: analysis, time steps, the auto time stepper and the solid solver's settings
(FEBio's ``FEBioControlSection4``; spec 2.5's flat solver tags and ``<integration>`` rules too)."""

from __future__ import annotations

import copy

from ..fe_model import ControlSettings, SolverSettings, TimeStepperSettings
from .meshdomains import ut4_alpha
from .xml import children, fail, text, to_bool, to_float, to_int, to_vector

# Control settings accepted and ignored: they change output or performance, not the answer.
IGNORED_CONTROL = {"adaptor_re_solve", "print_level",
                   "output_stride", "plot_level", "output_level", "optimize_bw", "title",
                   "restart", "cmax"}
IGNORED_SOLVER = {"equation_scheme", "equation_order", "optimize_bw",
                  "ls_check_jacobians", "check_zero_diagonal", "zero_diagonal_tol", "force_partition",
                  "reform_augment", "rhoi", "alpha", "arc_length_scale", "linear_solver",
                  "output_level"}
SYMMETRY = {"symmetric": True, "1": True, "preferred": True, "non-symmetric": False, "0": False}
# the settings that are one typed value, tag (= the settings field) -> reader
TIME_STEPPER = {"max_retries": to_int, "opt_iter": to_int, "dtmin": to_float, "aggressiveness": to_int,
                "cutback": to_float, "dtforce": to_bool}
SOLVER = {**dict.fromkeys(("dtol", "etol", "rtol", "lstol", "lsmin", "min_residual", "max_residual", "cmax", "beta",
                           "gamma"), to_float),
          **dict.fromkeys(("lsiter", "max_refs", "max_ups"), to_int),
          **dict.fromkeys(("reform_each_time_step", "diverge_reform"), to_bool)}
QN_METHOD = {"max_ups": to_int, "cmax": to_float, "max_buffer_size": to_int, "cycle_buffer": to_bool}


def read_section(r, ctx, el) -> None:
    r.control = read_control(r, ctx, el, ControlSettings())
    r.control_seen = True


def read_control(r, ctx, el, base: ControlSettings) -> ControlSettings:
    """A ``<Control>`` block on top of ``base`` (a step's control starts from the model's)."""
    c = copy.deepcopy(base)
    for ch in children(el):
        t = ch.tag
        if t == "analysis":
            kind = (ch.get("type") or text(ch)).strip().lower()
            if kind not in ("static", "0", ""):
                raise fail(ctx, ch, f"unsupported analysis {kind!r} (only STATIC)")
        elif t == "time_steps":
            c.time_steps = _positive(ctx, ch, to_int(ctx, ch))
        elif t == "step_size":
            c.step_size = _positive(ctx, ch, to_float(ctx, ch))
        elif t == "output_level":
            c.output_level = text(ch).upper()
        elif t == "output_stride":
            c.output_stride = max(1, to_int(ctx, ch))
        elif t == "plot_level":
            c.plot_level = text(ch).upper()
        elif t == "plot_stride":
            c.plot_stride = max(1, to_int(ctx, ch))
        elif t == "plot_range":
            rng = to_vector(ctx, ch, 2)
            c.plot_range = (int(rng[0]), int(rng[1]))
        elif t == "plot_zero_state":
            c.plot_zero_state = to_bool(ctx, ch)
        elif t == "time_stepper":
            c.time_stepper = _time_stepper(r, ctx, ch)
        elif t == "solver":
            if ch.get("type", "solid") != "solid":
                raise fail(ctx, ch, f"unsupported solver type {ch.get('type')!r}")
            _solver(ctx, ch, c.solver)
        elif r.spec == "2.5" and _solver_item(ctx, ch, c.solver):
            pass
        elif r.spec == "2.5" and t == "integration":
            _integration_rules(r, ctx, ch)
        elif r.spec == "2.5" and t == "use_three_field_tet":
            raise fail(ctx, ch, "unsupported element formulation option (three-field tets)")
        elif t == "use_three_field_hex":    # FEBio's default (1): hex8 + uncoupled law = three-field element
            if not to_bool(ctx, ch):
                raise fail(ctx, ch, "unsupported use_three_field_hex 0 (hex8 elements of uncoupled materials "
                                    "run FEBio's three-field element)")
        elif t in IGNORED_CONTROL:
            pass
        else:
            raise fail(ctx, ch, "unsupported Control setting")
    return c


def _positive(ctx, el, v):
    """``time_steps`` and ``step_size`` must be > 0. FEBio 4.11 refuses a negative one ("Invalid value for
    parameter: .step_size", exit 1) but ends a deck with 0 as a normal termination that solved nothing (zero
    displacement, exit 0), which a study would store as an ok answer: here 0 is refused too."""
    if not v > 0:
        raise fail(ctx, el, f"{text(el)!r} is not a positive number "
                            f"(FEBio 4.11: Invalid value for parameter: .{el.tag})")
    return v


def _integration_rules(r, ctx, el) -> None:
    """Spec 2.5 ``<integration><rule elem="tet4">UT4</rule></integration>`` (or ``type="UT4"`` with
    ``<alpha>``/``<iso_stab>`` children): every tet4 part becomes a UT4 domain (GAUSS1 = the default)."""
    if r.parts:   # FEBio's builder applies the rule to the parts read after it
        raise fail(ctx, el, "integration rules after the Geometry section are not supported")
    for rule in children(el):
        if rule.tag != "rule":
            raise fail(ctx, rule, "unsupported integration entry")
        if (rule.get("elem") or "").lower() != "tet4":
            raise fail(ctx, rule, f"unsupported integration rule for elem={rule.get('elem')!r} (tet4 only)")
        kind = (rule.get("type") or text(rule)).upper()
        if kind == "GAUSS1":
            r.tet4_ut4 = None
            continue
        if kind != "UT4":
            raise fail(ctx, rule, f"unsupported tet4 integration rule {kind!r} (GAUSS1, UT4)")
        opts = {}
        for ch in children(rule):
            if ch.tag == "alpha":
                opts["ut4_alpha"] = ut4_alpha(ctx, ch)
            elif ch.tag == "iso_stab":
                opts["ut4_iso_stab"] = to_bool(ctx, ch)
            else:
                raise fail(ctx, ch, "unsupported UT4 setting")
        r.tet4_ut4 = opts


def _time_stepper(r, ctx, el) -> TimeStepperSettings:
    ts = TimeStepperSettings()
    if el.get("type", "default") != "default":
        raise fail(ctx, el, f"unsupported time_stepper type {el.get('type')!r}")
    for ch in children(el):
        if _set_typed(ctx, ch, ts, TIME_STEPPER):
            continue
        if ch.tag != "dtmax":
            raise fail(ctx, ch, "unsupported time_stepper setting")
        if ch.get("lc") is not None:
            ts.dtmax_lc = r.lc_attr(ctx, ch)
        if text(ch):
            ts.dtmax = to_float(ctx, ch)
    return ts


def _set_typed(ctx, ch, target, readers: dict) -> bool:
    """Set the field of ``target`` named as the tag to its value as ``readers[tag]`` reads it; False if
    the tag is not one of ``readers``."""
    read = readers.get(ch.tag)
    if read is None:
        return False
    setattr(target, ch.tag, read(ctx, ch))
    return True


def _solver(ctx, el, s: SolverSettings) -> None:
    for ch in children(el):
        if not _solver_item(ctx, ch, s):
            raise fail(ctx, ch, "unsupported solver setting")


def _solver_item(ctx, ch, s: SolverSettings) -> bool:
    t = ch.tag
    if _set_typed(ctx, ch, s, SOLVER):
        if t == "max_ups" and s.max_ups == 0:
            s.qn_method = "full Newton"
    elif t == "qn_method":
        kind = ch.get("type", "BFGS")
        if kind in ("BFGS", "Broyden"):
            s.qn_method = kind
        elif kind == "full Newton":
            s.qn_method = "full Newton"
            s.max_ups = 0
        else:
            raise fail(ctx, ch, f"unsupported qn_method {kind!r} (BFGS, Broyden, full Newton)")
        for q in children(ch):
            if not _set_typed(ctx, q, s, QN_METHOD):
                raise fail(ctx, q, "unsupported qn_method setting")
        if s.qn_method == "BFGS" and 0 < s.max_buffer_size < s.max_ups - 1:
            raise fail(ctx, ch, "a BFGS max_buffer_size smaller than max_ups - 1 is not supported")
        if s.qn_method == "full Newton":
            s.max_ups = 0
    elif t == "qnmethod":   # spec 2.5
        kind = text(ch).upper()
        if kind in ("BFGS", "0"):
            s.qn_method = "BFGS"
        elif kind in ("BROYDEN", "1"):
            s.qn_method = "Broyden"
        else:
            raise fail(ctx, ch, f"unsupported qnmethod {text(ch)!r} (BFGS, BROYDEN)")
    elif t == "symmetric_stiffness":
        sym = SYMMETRY.get(text(ch).lower())
        if sym is None:
            raise fail(ctx, ch, f"unknown symmetric_stiffness {text(ch)!r}")
        s.symmetric_stiffness = sym
    elif t == "logSolve":
        s.log_solve = to_bool(ctx, ch)
    elif t == "arc_length":
        if to_float(ctx, ch) != 0:
            raise fail(ctx, ch, "the arc-length method is not supported")
    elif t == "linear_solver":
        s.linear_solver = ch.get("type", "auto")
    elif t in IGNORED_SOLVER:
        pass
    else:
        return False
    return True
