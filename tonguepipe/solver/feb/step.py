"""``<Step>``: analysis steps, each with its own Control, Boundary and Loads (``FEBioStepSection4``; in
spec 2.5 the section is one step)."""

from __future__ import annotations

from ..fe_model import StepDef
from . import boundary, contact, control, loads, rigid
from .xml import children, fail, resolve_from


def read_section(r, ctx, el) -> None:
    if r.spec == "2.5" or el.find("step") is None:
        groups = [el]
    else:
        groups = []
        for s in children(el):
            if s.tag != "step":
                raise fail(ctx, s, "unsupported Step entry")
            groups.append(s)
    for g in groups:
        step = StepDef(name=g.get("name", f"Step{len(r.steps) + 1}"), control=r.control)
        for ch in children(g):
            ch = resolve_from(ctx, ch)
            if ch.tag == "Control":
                step.control = control.read_control(r, ctx, ch, r.control)
            elif ch.tag == "Boundary":
                boundary.read_section(r, ctx, ch, step)
            elif ch.tag == "Loads":
                loads.read_section(r, ctx, ch, step)
            elif ch.tag == "Rigid":
                rigid.read_section(r, ctx, ch, step)
            elif ch.tag == "Contact":
                contact.read_section(r, ctx, ch, step)
            elif ch.tag == "Constraints":
                boundary.read_constraints(r, ctx, ch, step)
            else:
                raise fail(ctx, ch, "unsupported section inside a step")
        r.steps.append(step)
