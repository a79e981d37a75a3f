"""One small run deck per activation pattern (docs/design/deck-conventions.md §2–§3): Control, Material, LoadData and
Output written here; Mesh, MeshDomains, MeshData and Boundary pulled in from the shared model with FEBio's
section include ``<Section from="REL/model.feb"/>``. FEBio opens ``from=`` paths relative to its working
directory, so the path written is relative to the run folder: start FEBio (or tonguepipe-solve) there.
A *standalone* deck (``DeckOptions(standalone=True)``, ``deck write --standalone``) carries those four sections inline,
copied from model.feb, and runs from any folder: the one to move or send.

Levels are MPa per control, checked and encoded by :mod:`tonguepipe.activation`; a control's material (the
model's muscle law, :func:`muscle_material`) has its activation on load curve n (``<ascl lc="n">`` and
``<Tmax>`` of trans iso Mooney-Rivlin's active contraction, or ``<activation lc="n">`` and ``<smax>`` of muscle
material), and its curve ``act_<control>`` ramps to the level's curve value. With a bone
shift, a first phase [0, 0.1] s moves the hyoid/mandible nodes along their curves and activation ramps over
[0.1, 0.2] s (reference deck dev/c06). Stepping "auto": 10 steps of 0.01 s per phase with FEBio's auto stepper (max_retries 5,
opt_iter 10, dtmin 0.001, dtmax 0.01); "fixed": 20 steps of 0.005 s per phase, no time_stepper.
The logfile records ``ux;uy;uz`` of every node (no set) at t = 0 and the final time (every step with
``record_every_step``), and Cauchy stresses of every element with ``stresses`` (element ids are FEBio's:
see the model's element_order.txt). The plot file (``<plotfile>``: displacement, stress, relative volume,
zlib-compressed) holds the reference and the final state (``PLOT_FINAL``), every converged step with
``plot``; a solver writes it only when asked (``-p``, ``study run --plot``). Same inputs -> same bytes.

A model with a palate (``assign --palate``) adds the palate's material (``templates/material_palate.xml``),
the tongue-palate contact interface (``templates/contact_palate.xml``: FEBio's sliding-elastic on
model.feb's SurfacePair) and, to the logfile, the contact pressure and gap of every dorsum facet
(``face_data``, ids = facets of the dorsum surface) and the contact area (``surface_data``), recorded
when the displacements are; the plot file gets the contact pressure and gap.
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from tonguepipe import activation
from tonguepipe.atomic import atomic_write_text
from tonguepipe.errors import DeckError
from tonguepipe.layout.model import ModelDir
from tonguepipe.layout.study import RunDir

from .shared import (
    DORSUM_SURFACE,
    MODEL_SECTIONS,
    N_SHIFT_CURVES,
    PALATE_DOMAIN,
    SHIFT_CURVES,
    XML_HEAD,
    model_sections,
)
from .templates import fmt, render, set_text, template

PHASE_S = 0.1
STEPPING = {"auto": (10, 0.01), "fixed": (20, 0.005)}
#: Output stride when only the first and final records are wanted (larger than any step count).
FINAL_ONLY_STRIDE = 100000


def _levels(model: ModelDir, levels: Mapping[str, float]) -> dict[str, float]:
    return activation.check_levels(model.controls, levels, f"scheme {model.scheme}")


def _shift_vectors(model: ModelDir, shift_mm) -> dict[str, tuple[float, float, float]]:
    """{set: (dx, dy, dz) mm} from a run's shift: a number s (times the model's shift_per_mm), or a
    mapping {"hyoid": (dx, dy, dz), "mandible": (...)} in mm."""
    if shift_mm is None:
        return {}
    if not model.hyoid:
        raise DeckError(f"model {model.folder}: a bone shift needs a model built with --hyoid")
    if isinstance(shift_mm, Mapping):
        out = {}
        for k, v in shift_mm.items():
            if k not in ("hyoid", "mandible"):
                raise DeckError(f"shift: unknown bone set {k!r} (hyoid, mandible)")
            vec = tuple(float(x) for x in v)
            if len(vec) != 3 or not all(math.isfinite(x) for x in vec):
                raise DeckError(f"shift of {k}: need 3 finite numbers (mm)")
            out[k] = vec
        return out
    try:
        s = float(shift_mm)
    except (TypeError, ValueError) as exc:
        raise DeckError(f"shift {shift_mm!r} is not a number (mm)") from exc
    if not math.isfinite(s):
        raise DeckError(f"shift {s} mm is not finite")
    per = model.shift_per_mm
    return {k: tuple(s * float(x) for x in per.get(k, (0.0, 0.0, 0.0))) for k in ("hyoid", "mandible")}


def _curve(lc_id: int, name: str, points: Sequence[tuple[float, float]]) -> str:
    el = template("load_controller.xml")
    el.set("id", str(lc_id))
    el.set("name", name)
    pts = el.find("points")
    for child in list(pts):
        pts.remove(child)
    for t, v in points:
        pt = pts.makeelement("pt", {})
        pt.text = f"{fmt(t)},{fmt(v)}"
        pts.append(pt)
    return render(el, 2)


def _control(n_steps: int, dt: float, stepping: str, stride: int, plot: bool) -> str:
    el = template("control.xml")
    set_text(el, "time_steps", n_steps)
    set_text(el, "step_size", fmt(dt))
    set_text(el, "output_stride", stride)
    set_text(el, "plot_level", "PLOT_MAJOR_ITRS" if plot else "PLOT_FINAL")
    if stepping == "fixed":
        el.remove(el.find("time_stepper"))
    return render(el, 1)


#: The template of each muscle law (tonguepipe.assign.schemes.MUSCLE_LAWS names them).
MUSCLE_TEMPLATES = {"trans-iso-mr": "material_muscle.xml", "muscle": "material_muscle_blemker.xml"}


def muscle_material(law: str, name: str, lc: int):
    """The ``<material>`` element of control ``name`` under muscle law ``law``, its activation on load curve
    ``lc`` at full scale :data:`tonguepipe.activation.FULL_ACTIVATION_MPA`: the one place that knows how each law takes its activation
    (trans iso Mooney-Rivlin: active_contraction's ascl and Tmax; muscle material: activation and smax)."""
    if law not in MUSCLE_TEMPLATES:
        raise DeckError(f"unknown muscle law {law!r} (known: {', '.join(MUSCLE_TEMPLATES)})")
    el = template(MUSCLE_TEMPLATES[law])
    el.set("name", name)
    scale, full = ("active_contraction/ascl", "active_contraction/Tmax") if law == "trans-iso-mr" else \
        ("activation", "smax")
    el.find(scale).set("lc", str(lc))
    set_text(el, scale, fmt(activation.DECK_ASCL))
    set_text(el, full, fmt(activation.FULL_ACTIVATION_MPA))
    return el


def _control_curves(model: ModelDir) -> dict[str, int]:
    """The load-controller id of each control's activation curve (after the bone-shift curves)."""
    first_lc = N_SHIFT_CURVES + 1 if model.hyoid else 1
    return {name: first_lc + k for k, name in enumerate(model.controls)}


def activation_curve_values(model: ModelDir, levels: Mapping[str, float]) -> dict[int, float]:
    """{load-controller id: its value at the end of the activation ramp} of the run deck for ``levels``
    (MPa per control): the state a solved run of these levels was at, as the solver's continuation start
    (``tonguepipe.solver.fast.Continuation``) names it."""
    lv = _levels(model, levels)
    return {lc: activation.curve_end(lv[name]) for name, lc in _control_curves(model).items()}


@dataclass(frozen=True)
class DeckOptions:
    """How a run deck is written, beside its levels (the module docstring says what each does), checked once.

    stepping: "auto" or "fixed". shift_mm: None, a number (times the model's shift_per_mm: (0, s, −s) for
    hyoid and mandible, or s along the geniohyoid line for the halle scheme) or {"hyoid": (dx, dy, dz),
    "mandible": (...)} mm. record_every_step: log every step, not only the final time. stresses: log element
    stresses. plot: the plot file holds every converged step (default: the reference and the final state
    only, which keeps plotted studies small). standalone: the model's Mesh, MeshDomains, MeshData and Boundary
    inline (no from=): the deck runs from any folder, and is as large as model.feb.
    """

    stepping: str = "auto"
    shift_mm: float | Mapping[str, Sequence[float]] | None = None
    record_every_step: bool = False
    stresses: bool = False
    plot: bool = False
    standalone: bool = False

    def __post_init__(self) -> None:
        if self.stepping not in STEPPING:
            raise DeckError(f"stepping must be 'auto' or 'fixed', not {self.stepping!r}")


#: The options of a plain run deck (auto stepping, no shift, displacements at the final time).
PLAIN = DeckOptions()


def run_deck_text(
    model: ModelDir,
    levels: Mapping[str, float],
    rel_model: str | None,
    options: DeckOptions = PLAIN,
    inline: Mapping[str, str] | None = None,
) -> str:
    """The run deck as text (see the module docstring); ``rel_model`` is the path written in from=, or
    None with ``inline`` ({section: text}, :func:`tonguepipe.deck.shared.model_sections`) for a
    standalone deck."""
    if (rel_model is None) == (inline is None) or options.standalone != (inline is not None):
        raise DeckError("a run deck takes exactly one of rel_model (the path in from=) and inline (the model's "
                        "sections), inline exactly when it is standalone")
    stepping = options.stepping
    lv = _levels(model, levels)
    shifts = _shift_vectors(model, options.shift_mm)
    two_phase = any(any(v != 0 for v in vec) for vec in shifts.values())
    per_phase, dt = STEPPING[stepping]
    n_steps = per_phase * (2 if two_phase else 1)
    stride = 1 if options.record_every_step else FINAL_ONLY_STRIDE
    domains = model.domains
    hyoid = model.hyoid
    lc_of = _control_curves(model)

    desc = ", ".join(f"{k}={fmt(v)}" for k, v in lv.items() if v)
    head = (
        f"tonguepipe run deck: scheme {model.scheme}, mesh sha256 {model.mesh_hash[:16]}, "
        f"levels (MPa) {desc or 'none'}, stepping {stepping}"
        + (", standalone (the shared model's sections inline)" if inline is not None else "")
        + (f", shift {', '.join(f'{k}=' + ','.join(fmt(x) for x in v) for k, v in shifts.items())} mm" if two_phase else "")
    )
    out = [XML_HEAD, '<febio_spec version="4.0">\n', f"\t<!-- {head.replace('--', '- -')} -->\n", '\t<Module type="solid"/>\n']
    out.append(_control(n_steps, dt, stepping, stride, options.plot))
    out.append("\t<Material>\n")
    mat_id = 1
    for name in domains:
        if name == "mucosa":
            el = template("material_mucosa.xml")
        else:
            el = muscle_material(model.muscle_law, name, lc_of[name])
        el.set("id", str(mat_id))
        mat_id += 1
        out.append(render(el, 2))
    palate = model.palate is not None
    if palate:
        el = template("material_palate.xml")
        el.set("id", str(mat_id))
        el.set("name", PALATE_DOMAIN)
        out.append(render(el, 2))
    out.append("\t</Material>\n")
    for section in MODEL_SECTIONS:
        out.append(inline[section] if inline is not None else f'\t<{section} from="{rel_model}"/>\n')
    if palate:
        out += ["\t<Contact>\n", render(template("contact_palate.xml"), 2), "\t</Contact>\n"]
    out.append("\t<LoadData>\n")
    if hyoid:
        for (bone, dof), lc in sorted(SHIFT_CURVES.items(), key=lambda kv: kv[1]):
            d = shifts.get(bone, (0.0, 0.0, 0.0))["xyz".index(dof)] if two_phase else 0.0
            out.append(_curve(lc, f"shift_{bone}_{dof}", [(0.0, 0.0), (PHASE_S, d)]))
    for name in model.controls:
        a = activation.curve_end(lv[name])
        pts = [(0.0, 0.0), (PHASE_S, 0.0), (2 * PHASE_S, a)] if two_phase else [(0.0, 0.0), (PHASE_S, a)]
        out.append(_curve(lc_of[name], activation.curve_name(name), pts))
    out.append("\t</LoadData>\n")
    out.append("\t<Output>\n")
    contact_vars = '\t\t\t<var type="contact pressure"/>\n\t\t\t<var type="contact gap"/>\n' if palate else ""
    out.append('\t\t<plotfile type="febio">\n\t\t\t<var type="displacement"/>\n\t\t\t<var type="stress"/>\n'
               '\t\t\t<var type="relative volume"/>\n' + contact_vars + '\t\t\t<compression>1</compression>\n\t\t</plotfile>\n')
    out.append('\t\t<logfile>\n\t\t\t<node_data data="ux;uy;uz"/>\n')
    if options.stresses:
        out.append('\t\t\t<element_data data="sx;sy;sz;sxy;syz;sxz"/>\n')
    if palate:
        out.append(f'\t\t\t<face_data data="contact pressure;contact gap" surface="{DORSUM_SURFACE}"/>\n'
                   f'\t\t\t<surface_data data="contact area" surface="{DORSUM_SURFACE}"/>\n')
    out.append("\t\t</logfile>\n\t</Output>\n</febio_spec>\n")
    return "".join(out)


def write_run_deck(model_dir: str | Path, levels: Mapping[str, float], out_dir: str | Path,
                   options: DeckOptions = PLAIN) -> Path:
    """Write the run deck ``out_dir/run.feb`` for the model folder ``model_dir`` (docs/INTERFACES.md §3).

    levels: MPa per control name (missing = 0; unknown names raise DeckError); options: :class:`DeckOptions`.
    """
    model = ModelDir.read(model_dir)
    out_dir = Path(out_dir)
    standalone = options.standalone
    inline = model_sections(model.files.model_feb) if standalone else None   # before anything is written
    out_dir.mkdir(parents=True, exist_ok=True)
    rel = None if standalone else os.path.relpath(model.files.model_feb.resolve(), out_dir.resolve()).replace(os.sep, "/")
    return atomic_write_text(RunDir(out_dir).deck, run_deck_text(model, levels, rel, options, inline))
