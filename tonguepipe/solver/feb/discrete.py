"""``<Discrete>``: discrete materials and the springs that use them (FEBio's ``FEBioDiscreteSection25``).

``<discrete_material id name type>`` is any class of the registry's "discrete" category (linear,
tension-only linear and nonlinear springs) read like a material; ``<discrete dmat="i" discrete_set="S"/>``
makes one spring per node pair of ``<DiscreteSet name="S">``. As in FEBio, ``dmat`` is the position
(1-based) of the ``<discrete_material>`` in the section, not its ``id`` attribute.
"""

from __future__ import annotations

from ..fe_model import SpringDef
from ..materials import registry
from .material import read_node
from .xml import check_attrs, children, fail, to_id, where


def read_section(r, ctx, el) -> None:
    mats = []
    for ch in children(el):
        if ch.tag == "discrete_material":
            check_attrs(ctx, ch, {"id", "name", "type"})
            ci = registry.info((ch.get("type") or "").strip())
            if ci is None or ci.category != "discrete":
                raise fail(ctx, ch, f"unsupported discrete material type {ch.get('type')!r} "
                                    f"(supported: {', '.join(registry.known('discrete'))})")
            mats.append(read_node(r, ctx, ch, ci))
        elif ch.tag == "discrete":
            check_attrs(ctx, ch, {"dmat", "discrete_set", "type"})
            if ch.get("type", "spring") != "spring":
                raise fail(ctx, ch, f"unsupported discrete type {ch.get('type')!r} (only spring)")
            if ch.get("dmat") is None:
                raise fail(ctx, ch, "missing dmat attribute")
            mid = to_id(ctx, ch, ch.get("dmat"), "dmat")
            if not 1 <= mid <= len(mats):
                raise fail(ctx, ch, f"dmat {mid} is not a discrete_material above (1..{len(mats)})")
            name = ch.get("discrete_set")
            if name not in r.discrete_sets:
                raise fail(ctx, ch, f"unknown discrete_set {name!r}")
            r.springs.append(SpringDef(name=name, pairs=r.discrete_sets[name], material=mats[mid - 1],
                                       where=where(ctx, ch)))
        else:
            raise fail(ctx, ch, "unsupported Discrete entry (discrete_material, discrete)")
