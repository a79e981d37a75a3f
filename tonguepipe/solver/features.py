"""FEBio 4.11's registry of solid-analysis classes (``febiomech.json``) against what this solver reads.

``febiomech.json`` lists, one row per registered name, what FEBio 4.11 registers for static solid analysis
(``REGISTER_FECORE_CLASS`` in ``FEBioMech/FEBioMechModule.cpp`` and ``FECore/FECore.cpp`` of tag v4.11):
materials, fibre laws, relaxation functions, damage, flow curves, loads, boundary conditions, constraints,
load controllers and FECore's valuators. Each row carries its state here:

* ``exact``: read and computed as FEBio does (its tests: docs/solver.md);
* ``close``: read and computed, with a known difference (``why`` says which);
* ``unsupported``: a deck using it is a one-line input error (``why`` says what is missing);
* ``out of scope``: needs another kind of analysis than static solid mechanics.

This module is the one owner of that file: :func:`code_supports` answers from the code's own registries
(``materials/registry.py`` and the readers in ``feb/``), and ``tests/test_solver_features.py`` checks that a row
is exact/close exactly where the code reads it, so a state cannot drift from the code. :func:`table` is the
table in docs/solver.md (``python -m tonguepipe.solver.features --docs docs/solver.md`` rewrites it), and
:func:`deck_features` is ``tonguepipe-solve --check``: every feature a deck uses with its state.
"""

from __future__ import annotations

import json
import os
import sys
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources

STATES = ("exact", "close", "unsupported", "out of scope")
SUPPORTED = ("exact", "close")

#: a row's kind -> the category of materials/registry.py that holds the classes of that kind
MATERIAL_KINDS = {
    "elastic": "elastic", "uncoupled": "uncoupled", "active": "active", "relaxation": "relaxation",
    "cdf": "cdf", "criterion": "criterion", "flow curve": "flow", "prestrain": "prestrain", "growth": "growth",
    "discrete": "discrete", "function": "function", "vec3 valuator": "vec3", "fiber": "fiber",
    "uncoupled fiber": "uncoupled fiber", "fiber distribution": "distribution",
    "fiber integration": "fiber integration", "fiber ODF": "fiber ODF", "recruitment": "recruitment",
    "rigid material": "rigid",
    "generation": "generation",
}


@dataclass(frozen=True)
class Feature:
    name: str
    kind: str
    febio_class: str
    state: str
    why: str = ""
    note: str = ""


@lru_cache(maxsize=1)
def registry() -> tuple[Feature, ...]:
    """The rows of febiomech.json, in FEBio's registration order."""
    data = json.loads(resources.files(__package__).joinpath("febiomech.json").read_text(encoding="utf-8"))
    return tuple(Feature(**row) for row in data["features"])


def source() -> dict:
    data = json.loads(resources.files(__package__).joinpath("febiomech.json").read_text(encoding="utf-8"))
    return data["source"]


def code_supports(kind: str, name: str) -> bool:
    """Whether the solver's own code reads this (kind, name): the material registry or the deck readers."""
    from .feb import boundary, loaddata, loads, material, meshdata, rigid
    from .materials.registry import MAT3, info

    if kind == "vec3 valuator" and name in loads.VECTOR_VALUATORS:
        return True
    if kind in MATERIAL_KINDS:
        return info(name, MATERIAL_KINDS[kind]) is not None
    readers = {
        "mat3 valuator": tuple(MAT3),
        "scalar valuator": material.SCALAR_VALUATORS + loads.PRESSURE_VALUATORS,
        "boundary condition": boundary.BC_TYPES,
        "rigid boundary condition": rigid.RIGID_BC_TYPES,
        "nodal load": loads.NODAL_LOAD_TYPES,
        "surface load": tuple(loads.SURFACE_LOAD_SETTINGS),
        "body load": loads.BODY_LOAD_TYPES,
        "constraint": boundary.CONSTRAINT_TYPES,
        "initial condition": boundary.INITIAL_TYPES,
        "load controller": loaddata.CONTROLLER_TYPES,
        "data generator": meshdata.GENERATORS,
    }
    return name in readers.get(kind, ())


# --- the table of docs/solver.md ----------------------------------------------------------------------

BEGIN = "<!-- febiomech table: generated from tonguepipe/solver/febiomech.json by " \
        "`python -m tonguepipe.solver.features --docs docs/solver.md`; do not edit by hand -->"
END = "<!-- end of the febiomech table -->"


def counts(rows=None) -> dict:
    rows = registry() if rows is None else rows
    return {s: sum(r.state == s for r in rows) for s in STATES}


def table() -> str:
    """The markdown block between BEGIN and END: the counts, then one row per registered name."""
    rows = registry()
    c = counts(rows)
    n = len(rows)
    src = source()
    lines = [BEGIN, "",
             f"{n} names registered by FEBio {src['version']} (`{'`, `'.join(src['files'])}`, commit "
             f"{src['commit'][:10]}): **{c['exact']} exact** ({100 * c['exact'] / n:.0f} %), {c['close']} close, "
             f"{c['unsupported']} unsupported, {c['out of scope']} out of scope.", "",
             "| kind | name | FEBio class | state | why |", "|---|---|---|---|---|"]
    for r in rows:
        why = "; ".join(x for x in (r.why, r.note) if x)
        lines.append(f"| {r.kind} | `{r.name}` | {r.febio_class} | {r.state} | {why} |")
    lines += ["", END]
    return "\n".join(lines)


def rewrite_docs(path: str | os.PathLike) -> bool:
    """Replace the table block of a markdown file; True if it changed."""
    with open(path, encoding="utf-8") as f:
        old = f.read()
    head, sep, rest = old.partition(BEGIN)
    if not sep or END not in rest:
        raise ValueError(f"{path}: no febiomech table block ({BEGIN!r} … {END!r})")
    new = head + table() + rest.partition(END)[2]
    if new != old:       # written whole, then renamed over the old file
        tmp = f"{path}.tmp{os.getpid()}"
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(new)
        os.replace(tmp, path)
    return new != old


# --- a deck's features (tonguepipe-solve --check) ---------------------------------------------------

#: the kinds a tag under <Material> may name, in order of preference (FEBio's property tags)
PROPERTY_KINDS = {
    "fiber": ("vec3 valuator",), "mat_axis": ("mat3 valuator",), "relaxation": ("relaxation",),
    "damage": ("cdf",), "cdf": ("cdf",), "plastic_damage": ("cdf",), "elastic_damage": ("cdf",),
    "criterion": ("criterion",), "yield_criterion": ("criterion",), "plastic_damage_criterion": ("criterion",),
    "elastic_damage_criterion": ("criterion",), "flow_curve": ("flow curve",), "prestrain": ("prestrain",),
    "growth": ("growth",), "recruitment": ("recruitment",), "fibers": ("fiber", "uncoupled fiber"),
    "distribution": ("fiber distribution",), "scheme": ("fiber integration",),
    "active_contraction": ("active",),
}
MATERIAL_ORDER = ("elastic", "uncoupled", "active", "discrete", "rigid material", "membrane material",
                  "truss material", "beam material", "fiber", "uncoupled fiber")
SECTION_KINDS = {"bc": ("boundary condition",), "fix": ("boundary condition",),
                 "prescribe": ("boundary condition",), "nodal_load": ("nodal load",),
                 "surface_load": ("surface load",), "body_load": ("body load",), "constraint": ("constraint",),
                 "ic": ("initial condition",), "init": ("initial condition",),
                 "load_controller": ("load controller",), "rigid_bc": ("rigid boundary condition",),
                 "rigid_load": ("rigid load",), "rigid_connector": ("constraint",),
                 "discrete_material": ("discrete",)}


@dataclass(frozen=True)
class Use:
    """One feature a deck uses: where (file:line), what, and its state in febiomech.json."""

    where: str
    kind: str
    name: str
    state: str
    why: str = ""


def _lookup(name: str, kinds) -> Feature | None:
    rows = registry()
    for k in kinds:
        for r in rows:
            if r.name == name and r.kind == k:
                return r
    return None


def _use(where: str, name: str, kinds) -> Use:
    r = _lookup(name, kinds)
    if r is None:
        return Use(where, kinds[0], name, "unsupported", "not a name FEBio 4.11 registers for this")
    return Use(where, r.kind, r.name, r.state, r.why)


def _where(el) -> str:
    url = el.getroottree().docinfo.URL or ""
    return f"{url}:{el.sourceline}"


def deck_features(path: str | os.PathLike) -> list[Use]:
    """Every feature the deck (and its <Include>/from= files) uses, in deck order."""
    from pathlib import Path

    from .feb.xml import Ctx, expand_sections, parse_file

    p = Path(path)
    ctx = Ctx(p)
    root = parse_file(ctx, p)
    spec = "2.5" if root.get("version") == "2.5" else "4.0"
    uses: list[Use] = []
    for _ctx, sec in expand_sections(ctx, root):
        if not isinstance(sec.tag, str):
            continue
        if sec.tag in ("Contact",):
            from .feb.contact import TYPES as CONTACT_TYPES

            for c in sec.iter():
                if isinstance(c.tag, str) and c.tag == "contact":
                    t = c.get("type", "?")
                    uses.append(Use(_where(c), "contact", t, "exact", "") if t in CONTACT_TYPES else
                                Use(_where(c), "contact", t, "unsupported",
                                    f"not built (contact read: {', '.join(CONTACT_TYPES)}, frictionless)"))
            continue
        if sec.tag == "MeshAdaptor":
            uses.append(Use(_where(sec), "section", "MeshAdaptor", "unsupported", "mesh adaptors are not built"))
            continue
        for el in sec.iter():
            if not isinstance(el.tag, str):
                continue
            uses.extend(_element_uses(sec.tag, el, spec))
    return uses


def _element_uses(section: str, el, spec: str) -> list[Use]:
    t = el.get("type")
    w = _where(el)
    if section == "Material" or (section == "Step" and el.tag == "material"):
        if el.tag == "material":
            return [_use(w, t or "", MATERIAL_ORDER)] if t else []
        if t in ("math", "map") and el.getparent() is not None and el.getparent().tag != "fiber":
            if len(el) == 0 or el.tag not in PROPERTY_KINDS:
                kinds = ("vec3 valuator",) if el.tag in ("fiber",) else ("scalar valuator",)
                return [_use(w, t, kinds)]
        if t is None:
            return []
        kinds = PROPERTY_KINDS.get(el.tag, ()) + MATERIAL_ORDER + ("function",)
        return [_use(w, t, kinds)]
    if section == "Discrete" and el.tag == "discrete_material" and t:
        return [_use(w, t, ("discrete",))]
    if section == "MeshData":
        gen = el.get("generator") or (t if el.tag in ("ElementData", "NodeData", "SurfaceData") else None)
        if gen and gen not in ("fiber", "mat_axis", "scalar", "vec3", "mat3"):
            return [_use(w, gen, ("data generator",))]
        return []
    if section == "LoadData" and el.tag == "loadcurve":
        return [_use(w, "loadcurve", ("load controller",))]
    if el.tag in ("fixed", "prescribed") and el.getparent() is not None and el.getparent().tag == "rigid_body":
        # spec 2.5's rigid constraints, which FEBio reads into these obsolete classes
        return [_use(w, "rigid_fixed_old" if el.tag == "fixed" else "rigid_prescribed_old",
                     ("rigid boundary condition",))]
    if el.tag in SECTION_KINDS:
        name = t
        if el.tag in ("fix", "prescribe"):
            name = el.tag
        elif el.tag == "nodal_load" and name is None:
            name = "nodal_load" if spec == "2.5" else "nodal_force"
        if name:
            return [_use(w, name, SECTION_KINDS[el.tag])]
        return []
    if t in ("math", "map") and section in ("Loads", "Boundary", "Step"):
        vector = el.tag == "force" and el.getparent() is not None and el.getparent().tag == "body_load"
        return [_use(w, t, ("vec3 valuator",) if vector else ("scalar valuator",))]
    return []


def verdict(path: str | os.PathLike, out=sys.stdout) -> int:
    """Print every feature of the deck with its state, then the reader's own check; 0 when all is supported."""
    from .check import check_deck
    from .fe_model import FebError

    uses = deck_features(path)
    seen: dict[tuple, list] = {}
    for u in uses:
        seen.setdefault((u.kind, u.name), []).append(u)
    bad = 0
    for (kind, name), us in seen.items():
        u = us[0]
        more = f" (+{len(us) - 1} more)" if len(us) > 1 else ""
        why = f": {u.why}" if u.why and u.state != "exact" else ""
        print(f"{u.where}{more}: {kind} {name!r}: {u.state}{why}", file=out)
        bad += u.state not in SUPPORTED
    try:
        check_deck(path)
        reader = "ok (the deck reads, every law builds, no inverted element)"
        ok = True
    except (FebError, OSError, ValueError) as exc:
        reader = f"error: {exc}"
        ok = False
    print(f"{len(seen)} features, {len(seen) - bad} supported, {bad} not; reader check: {reader}", file=out)
    return 0 if ok and bad == 0 else 1


def main(argv=None) -> int:
    import argparse

    ap = argparse.ArgumentParser(prog="python -m tonguepipe.solver.features",
                                 description="FEBio 4.11's solid-analysis registry against this solver")
    ap.add_argument("--docs", help="rewrite the table block of this markdown file")
    ap.add_argument("--table", action="store_true", help="print the table")
    a = ap.parse_args(argv)
    if a.docs:
        print(f"{a.docs}: {'rewritten' if rewrite_docs(a.docs) else 'up to date'}")
    if a.table or not a.docs:
        print(table())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
