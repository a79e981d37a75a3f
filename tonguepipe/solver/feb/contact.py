"""``<Contact>`` and the ``<SurfacePair>`` entries of ``<Mesh>`` (``FEBioContactSection``): each ``<contact
type="..." surface_pair="...">`` with its parameters, checked against FEBio 4.11's parameter list of the
type (``solver/contact/`` does the mechanics).

Supported: ``sliding-elastic`` without friction, ``tied-elastic``, ``sliding-facet-on-facet``, ``sticky``,
``tied-node-on-facet``, ``sliding-node-on-facet`` (with friction, ``ktmult`` = 0). Settings that change nothing in FEBio 4.11's frictionless
sliding-elastic are read and kept (``symmetric_stiffness``, ``update_penalty``); the ones the bundled solver
does not implement are refused with the tag and the value, never ignored.
"""

from __future__ import annotations

from ..fe_model import ContactDef
from .xml import check_attrs, children, fail, text, to_bool, to_float, to_int, where

# FEBio 4.11's FESlidingElasticInterface parameters: name -> kind
SLIDING_ELASTIC = {
    "laugon": "laugon", "tolerance": "float", "gaptol": "float", "penalty": "float", "auto_penalty": "bool",
    "update_penalty": "bool", "two_pass": "bool", "knmult": "float", "search_tol": "float",
    "symmetric_stiffness": "bool", "search_radius": "float", "seg_up": "int", "tension": "bool",
    "minaug": "int", "maxaug": "int", "node_reloc": "bool", "fric_coeff": "float", "smooth_aug": "bool",
    "flip_primary": "bool", "flip_secondary": "bool", "shell_bottom_primary": "bool",
    "shell_bottom_secondary": "bool", "offset": "float",
}
# FEBio 4.11's FETiedElasticInterface parameters
TIED_ELASTIC = {
    "laugon": "laugon", "tolerance": "float", "gaptol": "float", "penalty": "float", "auto_penalty": "bool",
    "update_penalty": "bool", "two_pass": "bool", "knmult": "float", "search_tol": "float",
    "symmetric_stiffness": "bool", "search_radius": "float", "minaug": "int", "maxaug": "int",
    "flip_primary": "bool", "flip_secondary": "bool",
}
# FEBio 4.11's FESlidingInterface (sliding-node-on-facet) parameters
SLIDING_NODE_ON_FACET = {
    "laugon": "laugon", "tolerance": "float", "penalty": "float", "auto_penalty": "bool", "two_pass": "bool",
    "gaptol": "float", "fric_coeff": "float", "fric_penalty": "float", "minaug": "int", "maxaug": "int",
    "search_tol": "float", "ktmult": "float", "knmult": "float", "node_reloc": "bool", "seg_up": "int",
    "search_radius": "float", "update_penalty": "bool",
}
# FEBio 4.11's FEFacet2FacetSliding parameters (fric_coeff, fric_penalty, dxtol are hidden there)
FACET_ON_FACET = {
    "laugon": "laugon", "penalty": "float", "auto_penalty": "bool", "update_penalty": "bool",
    "tolerance": "float", "two_pass": "bool", "gaptol": "float", "minaug": "int", "maxaug": "int",
    "smooth_aug": "bool", "search_tol": "float", "search_radius": "float", "seg_up": "int",
    "node_reloc": "bool", "dxtol": "float", "fric_coeff": "float", "fric_penalty": "float", "knmult": "float",
}
# FEBio 4.11's FEStickyInterface parameters
STICKY = {
    "laugon": "laugon", "tolerance": "float", "penalty": "float", "minaug": "int", "maxaug": "int",
    "search_tolerance": "float", "max_traction": "float", "snap_tol": "float", "flip_secondary": "bool",
    "gap_offset": "float",
}
# FEBio 4.11's FETiedInterface parameters
TIED_NODE_ON_FACET = {
    "laugon": "laugon", "tolerance": "float", "penalty": "float", "minaug": "int", "maxaug": "int",
    "search_tolerance": "float", "offset_shells": "bool", "max_distance": "float", "special": "bool",
    "node_reloc": "bool",
}
TYPES = {"sliding-elastic": SLIDING_ELASTIC, "tied-elastic": TIED_ELASTIC,
         "sliding-facet-on-facet": FACET_ON_FACET, "sticky": STICKY, "tied-node-on-facet": TIED_NODE_ON_FACET,
         "sliding-node-on-facet": SLIDING_NODE_ON_FACET}
# settings the bundled solver does not implement: parameter -> the value it supports
UNSUPPORTED = {"fric_coeff": 0.0, "node_reloc": False, "smooth_aug": False, "seg_up": 0,
               "shell_bottom_primary": False, "shell_bottom_secondary": False, "ktmult": 0.0}
# per type: FEBio ignores friction in facet-on-facet (it warns and sets it to 0), so its value is kept
TYPE_UNSUPPORTED = {"sliding-facet-on-facet": {"node_reloc": False, "smooth_aug": False, "seg_up": 0, "dxtol": 0.0},
                    "sticky": {"gap_offset": 0.0, "flip_secondary": False},
                    "tied-node-on-facet": {"offset_shells": False, "node_reloc": False}}
# per type, settings of UNSUPPORTED that it does implement
IMPLEMENTED = {"sliding-node-on-facet": {"fric_coeff"}}
LAUGON = {"PENALTY": "PENALTY", "0": "PENALTY", "AUGLAG": "AUGLAG", "1": "AUGLAG", "LAGMULT": "LAGMULT",
          "2": "LAGMULT"}


def read_surface_pair(r, ctx, el) -> None:
    """``<SurfacePair name><primary>S</primary><secondary>T</secondary></SurfacePair>``."""
    check_attrs(ctx, el, {"name"})
    name = el.get("name", "")
    pair = {}
    for ch in children(el):
        if ch.tag not in ("primary", "secondary"):
            raise fail(ctx, ch, "unsupported SurfacePair entry (primary, secondary)")
        if text(ch) not in r.surfaces:
            raise fail(ctx, ch, f"unknown surface {text(ch)!r}")
        pair[ch.tag] = text(ch)
    for side in ("primary", "secondary"):
        if side not in pair:
            raise fail(ctx, el, f"SurfacePair {name!r} has no {side} surface")
    r.surface_pairs[name] = (pair["primary"], pair["secondary"])


def read_section(r, ctx, el, step=None) -> None:
    """The section at the top level (active in every step) or inside a ``<step>`` (active in that step:
    FEBio activates it when the step starts, in the configuration reached by then)."""
    step_index = None if step is None else len(r.steps)     # the step being read is appended after it
    for c in children(el):
        if c.tag != "contact":
            raise fail(ctx, c, "unsupported Contact entry")
        check_attrs(ctx, c, {"name", "type", "surface_pair"})
        ctype = c.get("type", "")
        if ctype not in TYPES:
            raise fail(ctx, c, f"unsupported contact type {ctype!r} (supported: {', '.join(TYPES)})")
        pair = c.get("surface_pair")
        if pair not in r.surface_pairs:
            raise fail(ctx, c, f"unknown surface_pair {pair!r}")
        params = {}
        for p in children(c):
            kind = TYPES[ctype].get(p.tag)
            if kind is None:
                raise fail(ctx, p, f"unrecognized tag for contact type {ctype!r}")
            params[p.tag] = _value(ctx, p, kind)
        for k, ok in TYPE_UNSUPPORTED.get(ctype, UNSUPPORTED).items():
            if k in params and params[k] != ok and k not in IMPLEMENTED.get(ctype, ()):
                raise fail(ctx, c, f"contact {c.get('name', ctype)!r}: {k} = {params[k]!r} is not supported by "
                                   f"the bundled solver's {ctype} (only {ok!r})")
        if params.get("laugon") == "LAGMULT":
            raise fail(ctx, c, f"contact {c.get('name', ctype)!r}: laugon LAGMULT (Lagrange multipliers as "
                               "unknowns) is not supported by the bundled solver")
        if ctype == "sliding-facet-on-facet" and params.get("knmult", 1.0) < 0:
            raise fail(ctx, c, f"contact {c.get('name', ctype)!r}: knmult = {params['knmult']!r} < 0 (FEBio's "
                               "higher-order terms after n reformations) is not supported by the bundled solver")
        primary, secondary = r.surface_pairs[pair]
        # self-contact: FEBio keeps a point's projection off its own facet's neighbourhood; not built here
        if ctype == "sliding-facet-on-facet" and primary == secondary:
            raise fail(ctx, c, f"contact {c.get('name', ctype)!r}: self-contact (surface {primary!r} on "
                               "itself) is not supported by the bundled solver")
        r.contacts.append(ContactDef(c.get("name", ctype), ctype, primary, secondary, params, where(ctx, c),
                                     step_index))


def _value(ctx, el, kind: str):
    if kind == "float":
        return to_float(ctx, el)
    if kind == "int":
        return to_int(ctx, el)
    if kind == "bool":
        return to_bool(ctx, el)
    v = text(el).upper()
    if v not in LAUGON:
        raise fail(ctx, el, f"invalid laugon {text(el)!r} (PENALTY, AUGLAG)")
    return LAUGON[v]
