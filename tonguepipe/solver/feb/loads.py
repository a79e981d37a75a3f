"""``<Loads>``: nodal loads (``FEBioLoadsSection3``; spec 2.5's ``<nodal_load bc=..>``)."""

from __future__ import annotations

import numpy as np

from ..fe_model import NodalLoad, StepDef
from .boundary import DOF, nodeset_attr
from .xml import children, fail, text, to_bool, to_float, to_vector


def read_section(r, ctx, el, step: StepDef | None = None) -> None:
    loads = step.loads if step else r.loads
    for ld in children(el):
        if ld.tag != "nodal_load":
            raise fail(ctx, ld, "unsupported load (only nodal_load)")
        nodes = nodeset_attr(r, ctx, ld)
        value = np.zeros(3)
        lc = None
        ltype = ld.get("type", "nodal_force" if r.spec == "4.0" else None)
        if r.spec == "2.5" or ltype == "nodal_load":
            dof_txt = ld.get("bc") or ""
            dof = None
            for ch in children(ld):
                if ch.tag == "scale":
                    value = np.zeros(3)
                    scale = to_float(ctx, ch)
                    lc = r.lc_attr(ctx, ch)
                elif ch.tag == "dof":
                    dof_txt = text(ch)
                elif ch.tag in ("relative", "node"):
                    pass
                else:
                    raise fail(ctx, ch, "unsupported nodal_load setting")
            dof = DOF.get(dof_txt)
            if dof is None:
                raise fail(ctx, ld, f"bad nodal load dof {dof_txt!r}")
            value[dof] = scale
        elif ltype == "nodal_force":
            for ch in children(ld):
                if ch.tag == "value":
                    value = to_vector(ctx, ch)
                    lc = r.lc_attr(ctx, ch)
                elif ch.tag == "relative":
                    if to_bool(ctx, ch):
                        raise fail(ctx, ch, "relative nodal loads are not supported")
                elif ch.tag == "shell_bottom":
                    pass
                else:
                    raise fail(ctx, ch, "unsupported nodal_force setting")
        else:
            raise fail(ctx, ld, f"unsupported nodal_load type {ltype!r}")
        loads.append(NodalLoad(ld.get("name", "nodal_load"), nodes, value, lc))
