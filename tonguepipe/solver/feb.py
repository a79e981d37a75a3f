"""Reader of FEBio ``.feb`` decks: the spec-4.0 subset our decks and FEBio's tongue-relevant decks use,
plus spec 2.5 (FEBIO.md §3c).

``read_feb(path) -> FEModel``. Anything outside the subset raises :class:`FebInputError` naming the
file, the line (lxml's ``sourceline``) and the tag; nothing is silently ignored, except the settings
listed in ``_IGNORED_*`` (output/plot/bandwidth/linear-solver knobs that do not change the answer).

Paths: ``<Section from="file.feb"/>`` opens the file as given, i.e. relative to the working directory,
as FEBio does; as a convenience, when that fails it falls back to the including deck's folder.
``<Include>file.feb</Include>`` resolves a relative name against the including deck's folder (FEBio
prepends that folder) and splices the included deck's sections in place.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import numpy as np
from lxml import etree

from .elements import NegativeJacobian
from .fe_model import (
    ControlSettings,
    DomainDef,
    FebInputError,
    FEModel,
    FixedBC,
    MaterialDef,
    NodalLoad,
    OutputRequest,
    PlotRequest,
    PrescribedBC,
    SolverSettings,
    StepDef,
    TimeStepperSettings,
)
from .fibre_generators import surface_to_surface_vectors
from .loadcurve import LoadCurve

DOF = {"x": 0, "y": 1, "z": 2}
NODES_PER_ELEMENT = {"tet4": 4, "hex8": 8}
SURFACE_FACE_NODES = {"tri3": 3, "quad4": 4, "tri6": 6, "quad8": 8, "quad9": 9}
MATERIAL_KINDS = {
    "mooney-rivlin": "mooney-rivlin",
    "trans iso mooney-rivlin": "trans-iso-mooney-rivlin",
    "neo-hookean": "neo-hookean",
}
MATERIAL_PARAMS = {
    "mooney-rivlin": {"c1", "c2", "k", "pressure_model", "density"},
    "trans-iso-mooney-rivlin": {"c1", "c2", "c3", "c4", "c5", "lam_max", "k", "pressure_model",
                                "density"},
    "neo-hookean": {"E", "v", "density"},
}
ACTIVE_PARAMS = {"ascl", "Tmax", "ca0", "camax", "beta", "l0", "refl"}
PRESSURE_MODELS = {"default": "default", "0": "default", "nike3d": "NIKE3D", "1": "NIKE3D",
                   "abaqus": "Abaqus", "2": "Abaqus", "abaqus (goh)": "Abaqus (GOH)",
                   "3": "Abaqus (GOH)"}
NODE_VARIABLES = {"x", "y", "z", "ux", "uy", "uz", "vx", "vy", "vz", "ax", "ay", "az",
                  "Rx", "Ry", "Rz"}
ELEMENT_VARIABLES = {"sx", "sy", "sz", "sxy", "syz", "sxz", "s1", "s2", "s3", "effective stress",
                     "J", "x", "y", "z"}
# Control settings accepted and ignored: they change output or performance, not the answer.
_IGNORED_CONTROL = {"adaptor_re_solve", "print_level",
                    "output_stride", "plot_level", "output_level", "optimize_bw", "title",
                    "restart", "cmax", "use_three_field_hex"}
_IGNORED_SOLVER = {"symmetric_stiffness", "equation_scheme", "equation_order", "optimize_bw",
                   "ls_check_jacobians", "check_zero_diagonal", "zero_diagonal_tol", "force_partition",
                   "reform_augment", "rhoi", "alpha", "beta", "gamma", "logSolve", "arc_length",
                   "arc_length_scale", "linear_solver", "output_level"}
_IGNORED_QN = {"max_buffer_size", "cycle_buffer"}


# ------------------------------------------------------------------------------------------------
# small helpers

class _Ctx:
    """Reading context: the deck path (for messages and relative paths)."""

    def __init__(self, path: Path, cache: dict | None = None):
        self.path = path
        self.folder = path.parent
        self.cache = {} if cache is None else cache   # parsed from= files: model.feb is read once


def _where(ctx: _Ctx, el) -> str:
    line = getattr(el, "sourceline", None)
    src = ctx.path
    base = getattr(el.getroottree(), "docinfo", None)
    if base is not None and base.URL:
        src = base.URL
    return f"{src}:{line}" if line else f"{src}"


def _fail(ctx: _Ctx, el, msg: str) -> FebInputError:
    return FebInputError(f"{_where(ctx, el)}: <{el.tag}>: {msg}")


def _children(el):
    """Element children only (comments and processing instructions skipped)."""
    return [c for c in el if isinstance(c.tag, str)]


def _text(el) -> str:
    return (el.text or "").strip()


def _float(ctx, el, text: str | None = None) -> float:
    s = _text(el) if text is None else text.strip()
    try:
        return float(s)
    except ValueError:
        raise _fail(ctx, el, f"expected a number, got {s!r}") from None


def _int(ctx, el) -> int:
    v = _float(ctx, el)
    if v != int(v):
        raise _fail(ctx, el, f"expected an integer, got {_text(el)!r}")
    return int(v)


def _bool(ctx, el) -> bool:
    s = _text(el).lower()
    if s in ("1", "true", "yes", "on"):
        return True
    if s in ("0", "false", "no", "off"):
        return False
    raise _fail(ctx, el, f"expected 0/1, got {_text(el)!r}")


def _vector(ctx, el, n: int = 3, text: str | None = None) -> np.ndarray:
    s = _text(el) if text is None else text
    try:
        v = np.array([float(p) for p in s.replace(";", ",").split(",")], dtype=float)
    except ValueError:
        raise _fail(ctx, el, f"expected {n} comma-separated numbers, got {s!r}") from None
    if len(v) != n:
        raise _fail(ctx, el, f"expected {n} comma-separated numbers, got {s!r}")
    return v


def _check_attrs(ctx, el, allowed: set[str]) -> None:
    for a in el.attrib:
        if a not in allowed:
            raise _fail(ctx, el, f"unknown attribute {a!r}")


def parse_id_list(text: str) -> list[int]:
    """FEBio id list text: ``"1, 2, 3"``, ``"1:10"`` (inclusive) or ``"1:20:2"``; commas or blanks."""
    out: list[int] = []
    for tok in re.split(r"[,\s]+", text.strip()):
        if not tok:
            continue
        if ":" in tok:
            parts = [int(p) for p in tok.split(":")]
            step = parts[2] if len(parts) == 3 else 1
            out.extend(range(parts[0], parts[1] + 1, step))
        else:
            out.append(int(tok))
    return out


def _parse_file(ctx: _Ctx, path: Path, referrer=None):
    try:
        parser = etree.XMLParser(remove_comments=True, huge_tree=True)
        tree = etree.parse(str(path), parser)
    except OSError as exc:
        where = f"{_where(ctx, referrer)}: " if referrer is not None else ""
        raise FebInputError(f"{where}cannot open {path}: {exc}") from None
    except etree.XMLSyntaxError as exc:
        raise FebInputError(f"{path}: malformed XML: {exc}") from None
    root = tree.getroot()
    if root.tag != "febio_spec":
        raise FebInputError(f"{path}:{root.sourceline}: root tag is <{root.tag}>, expected <febio_spec>")
    return root


def _resolve_from(ctx: _Ctx, el):
    """A section with ``from="file"``: the same section read from that file."""
    ref = el.get("from")
    if ref is None:
        return el
    candidates = [Path(ref)]
    if not Path(ref).is_absolute():
        candidates.append(ctx.folder / ref)   # convenience fallback: the deck's folder
    for cand in candidates:
        if cand.is_file():
            key = str(cand.resolve())
            if key not in ctx.cache:
                ctx.cache[key] = _parse_file(ctx, cand, el)
            other = ctx.cache[key]
            found = [c for c in _children(other) if c.tag == el.tag]
            if not found:
                raise _fail(ctx, el, f"section <{el.tag}> not found in {cand}")
            return found[0]
    raise _fail(ctx, el, f"cannot open from= file {ref!r} (tried the working directory and {ctx.folder})")


def _expand_sections(ctx: _Ctx, root) -> list:
    """Top-level sections with ``<Include>`` spliced in and ``from=`` resolved."""
    out = []
    for el in _children(root):
        if el.tag == "Include":
            name = _text(el)
            p = Path(name)
            if not p.is_absolute():
                p = ctx.folder / p
            if not p.is_file():
                raise _fail(ctx, el, f"include file {name!r} not found ({p})")
            inc = _parse_file(ctx, p, el)
            sub = _Ctx(p, ctx.cache)
            for s in _children(inc):
                out.append((sub, _resolve_from(sub, s)))
        else:
            out.append((ctx, _resolve_from(ctx, el)))
    return out


# ------------------------------------------------------------------------------------------------
# the reader state

class _Reader:
    def __init__(self, path: Path):
        self.ctx = _Ctx(path)
        self.path = path
        self.spec = "4.0"
        self.node_index: dict[int, int] = {}
        self.coords: list[np.ndarray] = []
        self.node_id_list: list[np.ndarray] = []
        self.parts: dict[str, dict] = {}          # name -> {"type", "conn", "ids", "mat"}
        self.part_order: list[str] = []
        self.nodesets: dict[str, np.ndarray] = {}
        self.elemsets_ids: dict[str, np.ndarray] = {}  # name -> FEBio element ids
        self.surfaces: set[str] = set()
        self.surface_node_ids: dict[str, np.ndarray] = {}  # name -> FEBio node ids of its faces (unique)
        self.surface_facets: dict[str, list[list[int]]] = {}  # name -> facets as FEBio node ids
        self.elemset_order: list[str] = []        # element sets as FEBio lists them (parts, sets, part lists)
        self.plot = PlotRequest()
        self.partlists: dict[str, list[str]] = {}      # <PartList name>: part names
        self.fibre_maps: dict[str, str] = {}           # material name -> fiber type="map" data name
        self.materials: dict[str, MaterialDef] = {}
        self.mat_by_id: dict[int, str] = {}
        self.domains: list[DomainDef] = []
        self.tet4_ut4: dict | None = None         # spec 2.5 <integration> UT4 rule: {"ut4_alpha", "ut4_iso_stab"}
        self.curves: dict[int, LoadCurve] = {}
        self.control = ControlSettings()
        self.control_seen = False
        self.fixed: list[FixedBC] = []
        self.prescribed: list[PrescribedBC] = []
        self.loads: list[NodalLoad] = []
        self.steps: list[StepDef] = []
        self.outputs: list[OutputRequest] = []
        self.elementdata: list = []               # (ctx, el) deferred until domains exist
        self.curve_refs: list = []                # (ctx, el, lc id) to validate at the end
        self.log_file: str | None = None

    # -- entry --------------------------------------------------------------------------------
    def read(self) -> FEModel:
        root = _parse_file(self.ctx, self.path)
        version = root.get("version", "")
        if version.startswith("4") or version.startswith("3"):
            self.spec = "4.0"
        elif version == "2.5":
            self.spec = "2.5"
        else:
            raise FebInputError(f"{self.path}:{root.sourceline}: unsupported febio_spec version "
                                f"{version!r} (supported: 4.0, 2.5)")
        sections = _expand_sections(self.ctx, root)
        handlers = {
            "Module": self._module, "Control": self._control_section, "Globals": self._globals,
            "Material": self._material_section, "Mesh": self._mesh_section,
            "Geometry": self._mesh_section, "MeshDomains": self._meshdomains_section,
            "MeshData": self._meshdata_section, "Boundary": self._boundary_section,
            "Loads": self._loads_section, "LoadData": self._loaddata_section,
            "Output": self._output_section, "Step": self._step_section,
        }
        for ctx, sec in sections:
            h = handlers.get(sec.tag)
            if h is None:
                raise _fail(ctx, sec, "unsupported section")
            h(ctx, sec)
        return self._finish()

    # -- sections -----------------------------------------------------------------------------
    def _module(self, ctx, el):
        if el.get("type", "solid") != "solid":
            raise _fail(ctx, el, f"unsupported module type {el.get('type')!r} (only solid)")

    def _globals(self, ctx, el):
        for c in _children(el):
            if c.tag != "Constants":
                raise _fail(ctx, c, "unsupported Globals entry")

    def _control_section(self, ctx, el):
        self.control = self._control(ctx, el, ControlSettings())
        self.control_seen = True

    def _control(self, ctx, el, base: ControlSettings) -> ControlSettings:
        import copy
        c = copy.deepcopy(base)
        for ch in _children(el):
            t = ch.tag
            if t == "analysis":
                kind = (ch.get("type") or _text(ch)).strip().lower()
                if kind not in ("static", "0", ""):
                    raise _fail(ctx, ch, f"unsupported analysis {kind!r} (only STATIC)")
            elif t == "time_steps":
                c.time_steps = _int(ctx, ch)
            elif t == "step_size":
                c.step_size = _float(ctx, ch)
            elif t == "output_level":
                c.output_level = _text(ch).upper()
            elif t == "output_stride":
                c.output_stride = max(1, _int(ctx, ch))
            elif t == "plot_level":
                c.plot_level = _text(ch).upper()
            elif t == "plot_stride":
                c.plot_stride = max(1, _int(ctx, ch))
            elif t == "plot_range":
                r = _vector(ctx, ch, 2)
                c.plot_range = (int(r[0]), int(r[1]))
            elif t == "plot_zero_state":
                c.plot_zero_state = _bool(ctx, ch)
            elif t == "time_stepper":
                c.time_stepper = self._time_stepper(ctx, ch)
            elif t == "solver":
                if ch.get("type", "solid") != "solid":
                    raise _fail(ctx, ch, f"unsupported solver type {ch.get('type')!r}")
                self._solver(ctx, ch, c.solver)
            elif self.spec == "2.5" and self._solver_item(ctx, ch, c.solver):
                pass
            elif self.spec == "2.5" and t == "integration":
                self._integration_rules(ctx, ch)
            elif self.spec == "2.5" and t == "use_three_field_tet":
                raise _fail(ctx, ch, "unsupported element formulation option (three-field tets)")
            elif t in _IGNORED_CONTROL:
                pass
            else:
                raise _fail(ctx, ch, "unsupported Control setting")
        return c

    def _integration_rules(self, ctx, el) -> None:
        """Spec 2.5 ``<integration><rule elem="tet4">UT4</rule></integration>`` (or ``type="UT4"`` with
        ``<alpha>``/``<iso_stab>`` children): every tet4 part becomes a UT4 domain (GAUSS1 = the default)."""
        if self.parts:   # FEBio's builder applies the rule to the parts read after it
            raise _fail(ctx, el, "integration rules after the Geometry section are not supported")
        for rule in _children(el):
            if rule.tag != "rule":
                raise _fail(ctx, rule, "unsupported integration entry")
            if (rule.get("elem") or "").lower() != "tet4":
                raise _fail(ctx, rule, f"unsupported integration rule for elem={rule.get('elem')!r} (tet4 only)")
            kind = (rule.get("type") or _text(rule)).upper()
            if kind == "GAUSS1":
                self.tet4_ut4 = None
                continue
            if kind != "UT4":
                raise _fail(ctx, rule, f"unsupported tet4 integration rule {kind!r} (GAUSS1, UT4)")
            opts = {}
            for ch in _children(rule):
                if ch.tag == "alpha":
                    opts["ut4_alpha"] = self._ut4_alpha(ctx, ch)
                elif ch.tag == "iso_stab":
                    opts["ut4_iso_stab"] = _bool(ctx, ch)
                else:
                    raise _fail(ctx, ch, "unsupported UT4 setting")
            self.tet4_ut4 = opts

    def _time_stepper(self, ctx, el) -> TimeStepperSettings:
        ts = TimeStepperSettings()
        if el.get("type", "default") != "default":
            raise _fail(ctx, el, f"unsupported time_stepper type {el.get('type')!r}")
        for ch in _children(el):
            t = ch.tag
            if t == "max_retries":
                ts.max_retries = _int(ctx, ch)
            elif t == "opt_iter":
                ts.opt_iter = _int(ctx, ch)
            elif t == "dtmin":
                ts.dtmin = _float(ctx, ch)
            elif t == "dtmax":
                if ch.get("lc") is not None:
                    ts.dtmax_lc = int(ch.get("lc"))
                    self.curve_refs.append((ctx, ch, ts.dtmax_lc))
                if _text(ch):
                    ts.dtmax = _float(ctx, ch)
            elif t == "aggressiveness":
                ts.aggressiveness = _int(ctx, ch)
            elif t == "cutback":
                ts.cutback = _float(ctx, ch)
            elif t == "dtforce":
                ts.dtforce = _bool(ctx, ch)
            else:
                raise _fail(ctx, ch, "unsupported time_stepper setting")
        return ts

    def _solver(self, ctx, el, s: SolverSettings) -> None:
        for ch in _children(el):
            if not self._solver_item(ctx, ch, s):
                raise _fail(ctx, ch, "unsupported solver setting")

    def _solver_item(self, ctx, ch, s: SolverSettings) -> bool:
        t = ch.tag
        floats = {"dtol", "etol", "rtol", "lstol", "lsmin", "min_residual", "max_residual", "cmax"}
        ints = {"lsiter", "max_refs", "max_ups"}
        bools = {"reform_each_time_step", "diverge_reform"}
        if t in floats:
            setattr(s, t, _float(ctx, ch))
        elif t in ints:
            setattr(s, t, _int(ctx, ch))
            if t == "max_ups" and s.max_ups == 0:
                s.qn_method = "full Newton"
        elif t in bools:
            setattr(s, t, _bool(ctx, ch))
        elif t == "qn_method":
            kind = ch.get("type", "BFGS")
            if kind == "BFGS":
                s.qn_method = "BFGS"
            elif kind == "full Newton":
                s.qn_method = "full Newton"
                s.max_ups = 0
            else:
                raise _fail(ctx, ch, f"unsupported qn_method {kind!r} (BFGS or full Newton)")
            for q in _children(ch):
                if q.tag == "max_ups":
                    s.max_ups = _int(ctx, q)
                elif q.tag == "cmax":
                    s.cmax = _float(ctx, q)
                elif q.tag in _IGNORED_QN:
                    pass
                else:
                    raise _fail(ctx, q, "unsupported qn_method setting")
            if s.qn_method == "full Newton":
                s.max_ups = 0
        elif t == "qnmethod":   # spec 2.5
            kind = _text(ch).upper()
            if kind in ("BFGS", "0"):
                s.qn_method = "BFGS"
            else:
                raise _fail(ctx, ch, f"unsupported qnmethod {_text(ch)!r} (BFGS only)")
        elif t == "linear_solver":
            s.linear_solver = ch.get("type", "auto")
        elif t in _IGNORED_SOLVER:
            pass
        else:
            return False
        return True

    # -- materials ----------------------------------------------------------------------------
    def _material_section(self, ctx, el):
        for m in _children(el):
            if m.tag != "material":
                raise _fail(ctx, m, "unsupported Material entry")
            self._material(ctx, m)

    def _material(self, ctx, el):
        _check_attrs(ctx, el, {"id", "name", "type"})
        ftype = (el.get("type") or "").strip()
        kind = MATERIAL_KINDS.get(ftype.lower())
        if kind is None:
            raise _fail(ctx, el, f"unknown material type {ftype!r} "
                                 f"(supported: Mooney-Rivlin, trans iso Mooney-Rivlin, neo-Hookean)")
        mat_id = int(el.get("id", len(self.materials) + 1))
        name = el.get("name") or f"Material{mat_id}"
        md = MaterialDef(mat_id=mat_id, name=name, kind=kind, params={}, sourceline=el.sourceline)
        allowed = MATERIAL_PARAMS[kind]
        for ch in _children(el):
            t = ch.tag
            if t in allowed:
                if ch.get("lc") is not None:
                    raise _fail(ctx, ch, "a load curve on this material parameter is not supported")
                if t == "pressure_model":
                    pm = PRESSURE_MODELS.get(_text(ch).lower())
                    if pm is None:
                        raise _fail(ctx, ch, f"unknown pressure_model {_text(ch)!r}")
                    md.params[t] = pm  # type: ignore[assignment]
                else:
                    md.params[t] = _float(ctx, ch)
            elif t == "fiber" and kind == "trans-iso-mooney-rivlin":
                self._fiber(ctx, ch, md)
            elif t == "active_contraction" and kind == "trans-iso-mooney-rivlin":
                self._active(ctx, ch, md)
            else:
                raise _fail(ctx, ch, f"unrecognized tag for material type {ftype!r}")
        if kind == "trans-iso-mooney-rivlin" and md.fibre is None and not md.fibre_user:
            if self.spec == "4.0":
                raise _fail(ctx, el, "trans iso Mooney-Rivlin needs to have property fiber")
            md.fibre = np.array([1.0, 0.0, 0.0])
        if kind != "neo-hookean" and md.params.get("k", 0.0) <= 0:
            raise _fail(ctx, el, "the bulk modulus k must be > 0")
        if name in self.materials:
            raise _fail(ctx, el, f"duplicate material name {name!r}")
        self.materials[name] = md
        self.mat_by_id[mat_id] = name

    def _fiber(self, ctx, el, md: MaterialDef):
        ftype = el.get("type", "vector")
        if ftype == "vector":
            vec = [c for c in _children(el) if c.tag == "vector"]
            for c in _children(el):
                if c.tag != "vector":
                    raise _fail(ctx, c, "unsupported fiber setting")
            md.fibre = _vector(ctx, vec[0]) if vec else _vector(ctx, el)
        elif ftype in ("user", "map"):
            for c in _children(el):
                if c.tag != "map":
                    raise _fail(ctx, c, "unsupported fiber setting")
                self.fibre_maps[md.name or ""] = _text(c)
            md.fibre_user = True
        else:
            raise _fail(ctx, el, f"unsupported fiber type {ftype!r} (vector, user)")

    def _active(self, ctx, el, md: MaterialDef):
        atype = el.get("type", "active_contraction")
        if atype == "active_contraction":
            md.active_uncoupled = False
        elif atype == "uncoupled active_contraction":
            md.active_uncoupled = True
        else:
            raise _fail(ctx, el, f"unsupported active contraction class {atype!r}")
        md.active = {}
        for ch in _children(el):
            if ch.tag not in ACTIVE_PARAMS:
                raise _fail(ctx, ch, "unrecognized active_contraction parameter")
            if ch.tag == "ascl":
                md.ascl = _float(ctx, ch)
                if ch.get("lc") is not None:
                    md.ascl_lc = int(ch.get("lc"))
                    self.curve_refs.append((ctx, ch, md.ascl_lc))
            else:
                if ch.get("lc") is not None:
                    raise _fail(ctx, ch, "only ascl may carry a load curve")
                md.active[ch.tag] = _float(ctx, ch)

    # -- mesh ---------------------------------------------------------------------------------
    def _mesh_section(self, ctx, el):
        for ch in _children(el):
            t = ch.tag
            if t == "Nodes":
                self._nodes(ctx, ch)
            elif t == "Elements":
                self._elements(ctx, ch)
            elif t == "NodeSet":
                self.nodesets[self._name(ctx, ch)] = self._node_indices(
                    ctx, ch, self._set_ids(ctx, ch, ("n", "node")))
            elif t == "ElementSet":
                self.elemsets_ids[self._name(ctx, ch)] = np.array(
                    self._set_ids(ctx, ch, ("e", "elem")), dtype=np.int64)
                self.elemset_order.append(self._name(ctx, ch))
            elif t == "Surface":
                self._surface(ctx, ch)
            elif t == "PartList":
                self.partlists[self._name(ctx, ch)] = [p.strip() for p in _text(ch).split(",") if p.strip()]
                self.elemset_order.append("@part_list:" + self._name(ctx, ch))
            else:
                raise _fail(ctx, ch, "unsupported Mesh entry")

    def _surface(self, ctx, el):
        """A <Surface>: its name and the FEBio ids of the nodes of its faces (for @surface: node sets and
        the surface-to-surface fibre generator)."""
        name = el.get("name", "")
        self.surfaces.add(name)
        ids = []
        facets = self.surface_facets.setdefault(name, [])
        for f in _children(el):
            if f.tag not in SURFACE_FACE_NODES:
                raise _fail(ctx, f, f"unsupported surface facet {f.tag!r} "
                                    f"(supported: {', '.join(SURFACE_FACE_NODES)})")
            try:
                nid = [int(v) for v in (f.text or "").split(",")]
            except ValueError:
                raise _fail(ctx, f, "bad facet node ids") from None
            if len(nid) != SURFACE_FACE_NODES[f.tag]:
                raise _fail(ctx, f, f"expected {SURFACE_FACE_NODES[f.tag]} node ids")
            ids.extend(nid)
            facets.append(nid)
        self.surface_node_ids[name] = np.unique(np.array(ids, dtype=np.int64))

    def _surface_nodes(self, ctx, el, name: str) -> np.ndarray:
        """0-based node indices of a named <Surface>, sorted."""
        if name not in self.surface_node_ids:
            raise _fail(ctx, el, f"unknown surface {name!r}")
        return np.sort(self._node_indices(ctx, el, self.surface_node_ids[name].tolist()))

    @staticmethod
    def _name(ctx, el) -> str:
        name = el.get("name")
        if not name:
            raise _fail(ctx, el, "missing name attribute")
        return name

    def _set_ids(self, ctx, el, child_tags) -> list[int]:
        ids = []
        for c in _children(el):
            if c.tag not in child_tags:
                raise _fail(ctx, c, "unsupported set entry")
            if c.get("id") is None:
                raise _fail(ctx, c, "missing id attribute")
            ids.append(int(c.get("id")))
        try:
            ids.extend(parse_id_list(el.text or ""))
        except ValueError:
            raise _fail(ctx, el, f"bad id list {_text(el)[:40]!r}") from None
        return ids

    def _nodes(self, ctx, el):
        kids = _children(el)
        ids = np.empty(len(kids), dtype=np.int64)
        texts = []
        for i, n in enumerate(kids):
            if n.tag != "node":
                raise _fail(ctx, n, "unsupported Nodes entry")
            nid = n.get("id")
            if nid is None:
                raise _fail(ctx, n, "missing id attribute")
            ids[i] = int(nid)
            texts.append(n.text or "")
        try:
            xyz = np.array(",".join(texts).split(","), dtype=float).reshape(len(kids), 3)
        except ValueError:
            for n in kids:   # find the offending node for the message
                _vector(ctx, n)
            raise _fail(ctx, el, "bad node coordinates") from None
        base = sum(len(c) for c in self.coords)
        for i, nid in enumerate(ids.tolist()):
            if nid in self.node_index:
                raise _fail(ctx, kids[i], f"duplicate node id {nid}")
            self.node_index[nid] = base + i
        self.coords.append(xyz)
        self.node_id_list.append(ids)
        if el.get("name"):   # FEBio makes a node set of a named <Nodes> section
            self.nodesets[el.get("name")] = np.arange(base, base + len(ids), dtype=np.int64)

    def _elements(self, ctx, el):
        etype = (el.get("type") or "").lower()
        ut4 = None
        if self.spec == "2.5" and etype == "ut4":     # spec 2.5: UT4 tets as an element type
            etype, ut4 = "tet4", dict(self.tet4_ut4 or {})
        elif self.spec == "2.5" and etype == "tet4" and self.tet4_ut4 is not None:
            ut4 = dict(self.tet4_ut4)
        if etype not in NODES_PER_ELEMENT:
            raise _fail(ctx, el, f"unsupported element type {el.get('type')!r} (tet4, hex8)")
        name = el.get("name") or f"Part{len(self.parts) + 1}"
        nen = NODES_PER_ELEMENT[etype]
        kids = _children(el)
        ids = np.empty(len(kids), dtype=np.int64)
        texts = []
        for i, e in enumerate(kids):
            if e.tag != "elem":
                raise _fail(ctx, e, "unsupported Elements entry")
            ids[i] = int(e.get("id", "0"))
            texts.append(e.text or "")
        try:
            conn = np.array(",".join(texts).split(","), dtype=np.int64).reshape(len(kids), nen)
        except ValueError:
            for e in kids:
                if len((e.text or "").split(",")) != nen:
                    raise _fail(ctx, e, f"expected {nen} node ids") from None
            raise _fail(ctx, el, "bad element connectivity") from None
        if name in self.parts:
            raise _fail(ctx, el, f"duplicate Elements name {name!r}")
        mat = el.get("mat")
        self.parts[name] = {"type": etype, "conn_ids": conn, "ids": ids, "mat": mat, "el": el,
                            "ctx": ctx}
        self.part_order.append(name)
        self.elemsets_ids[name] = ids
        self.elemset_order.append(name)
        if self.spec == "2.5":
            formulation = "auto" if ut4 is None else "ut4"
            self._add_domain(ctx, el, name, self._material_by_id(ctx, el, mat), formulation, None,
                             **(ut4 or {}))

    def _material_by_id(self, ctx, el, mat) -> str:
        if mat is None:
            raise _fail(ctx, el, "missing mat attribute")
        try:
            return self.mat_by_id[int(mat)]
        except (KeyError, ValueError):
            raise _fail(ctx, el, f"unknown material {mat!r}") from None

    def _node_indices(self, ctx, el, ids) -> np.ndarray:
        try:
            return np.array([self.node_index[i] for i in ids], dtype=np.int64)
        except KeyError as exc:
            raise _fail(ctx, el, f"missing node {exc.args[0]}") from None

    def _meshdomains_section(self, ctx, el):
        for d in _children(el):
            if d.tag != "SolidDomain":
                raise _fail(ctx, d, "unsupported domain (only SolidDomain)")
            _check_attrs(ctx, d, {"name", "mat", "type", "elem_type"})
            name = self._name(ctx, d)
            mat = d.get("mat")
            if mat not in self.materials:
                raise _fail(ctx, d, f"unknown material {mat!r}")
            dtype = d.get("type")
            formulation = {None: "auto", "elastic-solid": "displacement",
                           "three-field-solid": "three-field", "ut4-solid": "ut4"}.get(dtype)
            if formulation is None:
                raise _fail(ctx, d, f"unsupported domain type {dtype!r}")
            if d.get("elem_type") is not None:
                raise _fail(ctx, d, f"unsupported elem_type {d.get('elem_type')!r}")
            axis = None
            ut4 = {}
            for ch in _children(d):
                if ch.tag == "mat_axis":
                    axis = self._mat_axis(ctx, ch)
                elif formulation == "ut4" and ch.tag == "alpha":
                    ut4["ut4_alpha"] = self._ut4_alpha(ctx, ch)
                elif formulation == "ut4" and ch.tag == "iso_stab":
                    ut4["ut4_iso_stab"] = _bool(ctx, ch)
                else:
                    raise _fail(ctx, ch, "unsupported SolidDomain setting")
            self._add_domain(ctx, d, name, mat, formulation, axis, **ut4)

    @staticmethod
    def _ut4_alpha(ctx, el) -> float:
        """ut4-solid ``<alpha>``: the element part's weight, in [0, 1]."""
        a = _float(ctx, el)
        if not 0.0 <= a <= 1.0:
            raise _fail(ctx, el, f"UT4 alpha must be in [0, 1], got {a}")
        return a

    def _mat_axis(self, ctx, el) -> np.ndarray:
        if el.get("type", "vector") != "vector":
            raise _fail(ctx, el, f"unsupported mat_axis type {el.get('type')!r}")
        a = d = None
        for ch in _children(el):
            if ch.tag == "a":
                a = _vector(ctx, ch)
            elif ch.tag == "d":
                d = _vector(ctx, ch)
            else:
                raise _fail(ctx, ch, "unsupported mat_axis entry")
        if a is None or d is None:
            raise _fail(ctx, el, "mat_axis needs <a> and <d>")
        return axes_from_a_d(a[None, :], d[None, :])[0]

    def _add_domain(self, ctx, el, name, mat, formulation, axis, **ut4):
        part = self.parts.get(name)
        if part is None:
            raise _fail(ctx, el, f"no Elements part named {name!r}")
        if formulation == "ut4" and part["type"] != "tet4":
            raise _fail(ctx, el, f"UT4 needs tet4 elements, part {name!r} is {part['type']}")
        if any(dd.name == name for dd in self.domains):
            raise _fail(ctx, el, f"duplicate domain {name!r}")
        conn = np.empty_like(part["conn_ids"])
        flat = part["conn_ids"].ravel()
        try:
            conn.ravel()[:] = [self.node_index[i] for i in flat.tolist()]
        except KeyError as exc:
            raise _fail(part["ctx"], part["el"], f"element refers to missing node {exc.args[0]}") from None
        self.domains.append(DomainDef(name=name, elem_type=part["type"], conn=conn,
                                      elem_ids=part["ids"], material=mat, formulation=formulation,
                                      uniform_axis=axis, **ut4))

    def _meshdata_section(self, ctx, el):
        for ch in _children(el):
            if ch.tag != "ElementData":
                raise _fail(ctx, ch, "unsupported MeshData entry")
            self.elementdata.append((ctx, ch))

    def _element_data(self, ctx, el):
        kind = el.get("type") if self.spec == "4.0" else el.get("var")
        if kind == "surface-to-surface vector" and self.spec == "4.0":
            self._surface_to_surface_data(ctx, el)
            return
        if kind not in ("fiber", "mat_axis"):
            raise _fail(ctx, el, f"unsupported ElementData {kind or el.get('name')!r} "
                                 f"(supported: fiber, mat_axis)")
        if el.get("generator") is not None:
            raise _fail(ctx, el, "generated ElementData is not supported")
        setname = el.get("elem_set")
        dom = next((d for d in self.domains if d.name == setname), None)
        if dom is None:
            raise _fail(ctx, el, f"elem_set {setname!r} is not a domain")
        m = len(dom.conn)
        rows = _children(el)
        lids = np.empty(len(rows), dtype=np.int64)
        for i, r in enumerate(rows):
            if r.tag not in ("e", "elem"):
                raise _fail(ctx, r, "unsupported ElementData entry")
            lid = r.get("lid")
            if lid is None:
                raise _fail(ctx, r, "missing lid attribute")
            lids[i] = int(lid) - 1
        if np.any(lids < 0) or np.any(lids >= m):
            bad = rows[int(np.flatnonzero((lids < 0) | (lids >= m))[0])]
            raise _fail(ctx, bad, f"lid out of range 1..{m}")
        if kind == "fiber":
            try:
                vals = np.array(",".join(r.text or "" for r in rows).split(","), dtype=float)
                vals = vals.reshape(len(rows), 3)
            except ValueError:
                for r in rows:
                    _vector(ctx, r)
                raise _fail(ctx, el, "bad fibre vectors") from None
            fib = dom.fibres if dom.fibres is not None else np.full((m, 3), np.nan)
            fib[lids] = vals
            dom.fibres = fib
        else:
            a = np.empty((len(rows), 3))
            d = np.empty((len(rows), 3))
            for i, r in enumerate(rows):
                got = {c.tag: _vector(ctx, c) for c in _children(r)}
                if set(got) != {"a", "d"}:
                    raise _fail(ctx, r, "mat_axis entry needs <a> and <d>")
                a[i], d[i] = got["a"], got["d"]
            q = dom.mat_axis if dom.mat_axis is not None else np.tile(np.eye(3), (m, 1, 1))
            q[lids] = axes_from_a_d(a, d)
            dom.mat_axis = q

    def _elem_set_domains(self, ctx, el) -> list:
        """The domains of an ElementData's elem_set: a domain name or ``@part_list:NAME``."""
        setname = el.get("elem_set") or ""
        if setname.startswith("@part_list:"):
            plist = setname.split(":", 1)[1]
            if plist not in self.partlists:
                raise _fail(ctx, el, f"unknown part list {plist!r}")
            names = self.partlists[plist]
        elif setname.startswith("@"):
            raise _fail(ctx, el, f"unsupported elem_set reference {setname!r}")
        else:
            names = [setname]
        doms = []
        for nm in names:
            dom = next((d for d in self.domains if d.name == nm), None)
            if dom is None:
                raise _fail(ctx, el, f"elem_set {setname!r}: {nm!r} is not a domain")
            doms.append(dom)
        return doms

    def _surface_to_surface_data(self, ctx, el):
        """FEBio's "surface-to-surface vector" generator (fibre_generators): per-element fibres."""
        _check_attrs(ctx, el, {"name", "elem_set", "type"})
        doms = self._elem_set_domains(ctx, el)
        opts = {"normal": np.array([0.0, 0.0, 1.0]), "cross": False, "in_angle": 0.0, "out_angle": 0.0}
        surf = {}
        for ch in _children(el):
            if ch.tag in ("surface1", "surface2"):
                surf[ch.tag] = self._surface_nodes(ctx, ch, _text(ch))
            elif ch.tag == "normal":
                opts["normal"] = _vector(ctx, ch)
            elif ch.tag == "cross":
                opts["cross"] = _bool(ctx, ch)
            elif ch.tag in ("in_angle", "out_angle"):
                opts[ch.tag] = _float(ctx, ch)
            else:
                raise _fail(ctx, ch, "unsupported surface-to-surface vector setting")
        if set(surf) != {"surface1", "surface2"}:
            raise _fail(ctx, el, "surface-to-surface vector needs <surface1> and <surface2>")
        name = el.get("name")
        for d in doms:
            want = self.fibre_maps.get(d.material)
            if want is not None and name != want:
                raise _fail(ctx, el, f"domain {d.name!r}: material {d.material!r} maps fibres from "
                                     f"{want!r}, not {name!r}")
        X = np.concatenate(self.coords)
        try:
            vecs = surface_to_surface_vectors(X, [(d.conn, d.elem_type) for d in doms], surf["surface1"],
                                              surf["surface2"], **opts)
        except NegativeJacobian as exc:
            raise _fail(ctx, el, f"surface-to-surface vector: {exc}") from None
        for d, v in zip(doms, vecs, strict=True):
            if np.any(np.linalg.norm(v, axis=1) == 0):
                raise _fail(ctx, el, f"domain {d.name!r}: generated fibre vector is zero")
            d.fibres = v

    # -- boundary conditions and loads ---------------------------------------------------------
    def _nodeset_attr(self, ctx, el) -> np.ndarray:
        ns = el.get("node_set")
        if ns is None:
            ids = self._set_ids(ctx, el, ("node", "n"))
            if not ids:
                raise _fail(ctx, el, "missing node_set")
            return self._node_indices(ctx, el, ids)
        if ns.startswith("@surface:"):
            return self._surface_nodes(ctx, el, ns.split(":", 1)[1])
        if ns.startswith("@"):
            raise _fail(ctx, el, f"unsupported node_set reference {ns!r}")
        if ns not in self.nodesets:
            raise _fail(ctx, el, f"unknown node_set {ns!r}")
        return self.nodesets[ns]

    def _boundary_section(self, ctx, el, step: StepDef | None = None):
        fixed = step.fixed if step else self.fixed
        presc = step.prescribed if step else self.prescribed
        for bc in _children(el):
            if self.spec == "2.5":
                self._bc25(ctx, bc, fixed, presc)
            else:
                self._bc4(ctx, bc, fixed, presc)

    def _bc4(self, ctx, bc, fixed, presc):
        if bc.tag != "bc":
            raise _fail(ctx, bc, "unsupported Boundary entry")
        _check_attrs(ctx, bc, {"name", "node_set", "type"})
        btype = bc.get("type")
        name = bc.get("name", btype or "bc")
        nodes = self._nodeset_attr(ctx, bc)
        if btype == "zero displacement":
            dofs = []
            for ch in _children(bc):
                if ch.tag not in ("x_dof", "y_dof", "z_dof"):
                    raise _fail(ctx, ch, "unsupported zero displacement setting")
                if _bool(ctx, ch):
                    dofs.append("xyz".index(ch.tag[0]))
            fixed.append(FixedBC(name, nodes, tuple(sorted(dofs))))
        elif btype == "prescribed displacement":
            dof, scale, lc, rel = None, 0.0, None, False
            for ch in _children(bc):
                if ch.tag == "dof":
                    if _text(ch) not in DOF:
                        raise _fail(ctx, ch, f"unsupported dof {_text(ch)!r} (x, y, z)")
                    dof = DOF[_text(ch)]
                elif ch.tag == "value":
                    scale = _float(ctx, ch)
                    lc = self._lc_attr(ctx, ch)
                elif ch.tag == "relative":
                    rel = _bool(ctx, ch)
                else:
                    raise _fail(ctx, ch, "unsupported prescribed displacement setting")
            if dof is None:
                raise _fail(ctx, bc, "missing <dof>")
            presc.append(PrescribedBC(name, nodes, dof, scale, lc, rel))
        else:
            raise _fail(ctx, bc, f"unsupported boundary condition type {btype!r}")

    def _bc25(self, ctx, bc, fixed, presc):
        dofs_txt = bc.get("bc", "")
        try:
            dofs = tuple(sorted(DOF[d.strip()] for d in dofs_txt.split(",")))
        except KeyError:
            raise _fail(ctx, bc, f"invalid value for attribute bc: {dofs_txt!r}") from None
        nodes = self._nodeset_attr(ctx, bc)
        if bc.tag == "fix":
            fixed.append(FixedBC(f"fix {dofs_txt}", nodes, dofs))
        elif bc.tag == "prescribe":
            if len(dofs) != 1:
                raise _fail(ctx, bc, "prescribe takes one dof")
            scale, lc, rel = 1.0, None, False
            for ch in _children(bc):
                if ch.tag == "scale":
                    scale = _float(ctx, ch)
                    lc = self._lc_attr(ctx, ch)
                elif ch.tag == "relative":
                    rel = _bool(ctx, ch)
                elif ch.tag == "node":
                    pass
                else:
                    raise _fail(ctx, ch, "unsupported prescribe setting")
            presc.append(PrescribedBC(f"prescribe {dofs_txt}", nodes, dofs[0], scale, lc, rel))
        else:
            raise _fail(ctx, bc, "unsupported Boundary entry")

    def _lc_attr(self, ctx, el) -> int | None:
        lc = el.get("lc")
        if lc is None:
            return None
        try:
            n = int(lc)
        except ValueError:
            raise _fail(ctx, el, f"bad lc {lc!r}") from None
        self.curve_refs.append((ctx, el, n))
        return n

    def _loads_section(self, ctx, el, step: StepDef | None = None):
        loads = step.loads if step else self.loads
        for ld in _children(el):
            if ld.tag != "nodal_load":
                raise _fail(ctx, ld, "unsupported load (only nodal_load)")
            nodes = self._nodeset_attr(ctx, ld)
            value = np.zeros(3)
            lc = None
            ltype = ld.get("type", "nodal_force" if self.spec == "4.0" else None)
            if self.spec == "2.5" or ltype == "nodal_load":
                dof_txt = ld.get("bc") or ""
                dof = None
                for ch in _children(ld):
                    if ch.tag == "scale":
                        value = np.zeros(3)
                        scale = _float(ctx, ch)
                        lc = self._lc_attr(ctx, ch)
                    elif ch.tag == "dof":
                        dof_txt = _text(ch)
                    elif ch.tag in ("relative", "node"):
                        pass
                    else:
                        raise _fail(ctx, ch, "unsupported nodal_load setting")
                dof = DOF.get(dof_txt)
                if dof is None:
                    raise _fail(ctx, ld, f"bad nodal load dof {dof_txt!r}")
                value[dof] = scale
            elif ltype == "nodal_force":
                for ch in _children(ld):
                    if ch.tag == "value":
                        value = _vector(ctx, ch)
                        lc = self._lc_attr(ctx, ch)
                    elif ch.tag == "relative":
                        if _bool(ctx, ch):
                            raise _fail(ctx, ch, "relative nodal loads are not supported")
                    elif ch.tag == "shell_bottom":
                        pass
                    else:
                        raise _fail(ctx, ch, "unsupported nodal_force setting")
            else:
                raise _fail(ctx, ld, f"unsupported nodal_load type {ltype!r}")
            loads.append(NodalLoad(ld.get("name", "nodal_load"), nodes, value, lc))

    def _loaddata_section(self, ctx, el):
        for lc in _children(el):
            if lc.tag == "load_controller":
                if lc.get("type") != "loadcurve":
                    raise _fail(ctx, lc, f"unsupported load controller type {lc.get('type')!r}")
                interp, extend, pts = "linear", "constant", []
                for ch in _children(lc):
                    if ch.tag == "interpolate":
                        interp = _text(ch)
                    elif ch.tag == "extend":
                        extend = _text(ch)
                    elif ch.tag == "points":
                        for p in _children(ch):
                            if p.tag != "pt":
                                raise _fail(ctx, p, "unsupported points entry")
                            pts.append(_vector(ctx, p, 2))
                    else:
                        raise _fail(ctx, ch, "unsupported load curve setting")
            elif lc.tag == "loadcurve":
                interp = lc.get("type", "linear")
                extend = lc.get("extend", "constant")
                pts = []
                for p in _children(lc):
                    if p.tag != "point":
                        raise _fail(ctx, p, "unsupported loadcurve entry")
                    pts.append(_vector(ctx, p, 2))
            else:
                raise _fail(ctx, lc, "unsupported LoadData entry")
            cid = lc.get("id")
            if cid is None:
                raise _fail(ctx, lc, "missing id attribute")
            try:
                self.curves[int(cid)] = LoadCurve(np.array(pts), interp, extend, lc.get("name", ""))
            except ValueError as exc:
                raise _fail(ctx, lc, str(exc)) from None

    # -- output -------------------------------------------------------------------------------
    def _output_section(self, ctx, el):
        for ch in _children(el):
            if ch.tag == "plotfile":
                self._plotfile(ctx, ch)
                continue
            if ch.tag != "logfile":
                raise _fail(ctx, ch, "unsupported Output entry")
            _check_attrs(ctx, ch, {"file"})
            self.log_file = ch.get("file")
            for rec in _children(ch):
                self.outputs.append(self._output_request(ctx, rec))

    def _plotfile(self, ctx, el):
        """``<plotfile>``: the variables and compression of the plot file (checked by the writer on ``-p``)."""
        _check_attrs(ctx, el, {"type", "file"})
        if el.get("type", "febio") not in ("febio", "vtk"):
            raise _fail(ctx, el, f"unsupported plotfile type {el.get('type')!r}")
        self.plot.file = el.get("file")
        for ch in _children(el):
            if ch.tag == "var":
                _check_attrs(ctx, ch, {"type"})
                self.plot.variables.append((ch.get("type") or "", ch.sourceline))
            elif ch.tag == "compression":
                self.plot.compression = _int(ctx, ch)
            else:
                raise _fail(ctx, ch, "unsupported plotfile entry")

    def _output_request(self, ctx, rec) -> OutputRequest:
        if rec.tag not in ("node_data", "element_data"):
            raise _fail(ctx, rec, "unsupported logfile record (node_data, element_data)")
        kind = "node" if rec.tag == "node_data" else "element"
        setattr_name = "node_set" if kind == "node" else "elem_set"
        _check_attrs(ctx, rec, {"data", "file", "delim", "name", "comments", "format", setattr_name,
                                "set", "elset"})
        data = rec.get("data", "")
        variables = [v.strip() for v in data.split(";") if v.strip()]
        known = NODE_VARIABLES if kind == "node" else ELEMENT_VARIABLES
        for v in variables:
            if v not in known:
                raise _fail(ctx, rec, f"unsupported {rec.tag} variable {v!r}")
        if not variables:
            raise _fail(ctx, rec, "empty data attribute")
        items = None
        setname = rec.get(setattr_name) or rec.get("set") or rec.get("elset")
        if setname is not None:
            if kind == "node":
                if setname not in self.nodesets:
                    raise _fail(ctx, rec, f"unknown node_set {setname!r}")
                items = self.nodesets[setname]
            else:
                if setname not in self.elemsets_ids:
                    raise _fail(ctx, rec, f"unknown elem_set {setname!r}")
                items = ("ids", self.elemsets_ids[setname])
        elif _text(rec):
            ids = parse_id_list(_text(rec))
            items = self._node_indices(ctx, rec, ids) if kind == "node" else ("ids", np.array(ids))
        req = OutputRequest(kind=kind, variables=variables, data=data, file=rec.get("file"),
                            delim=rec.get("delim", " "), name=rec.get("name"),
                            comments=rec.get("comments", "on") not in ("off", "0", "false"),
                            fmt=rec.get("format"))
        req.items = items  # element ids resolved in _finish (domains may come later)
        req._ctx_el = (ctx, rec)  # type: ignore[attr-defined]
        return req

    # -- steps --------------------------------------------------------------------------------
    def _step_section(self, ctx, el):
        if self.spec == "2.5" or el.find("step") is None:
            groups = [el]
        else:
            groups = []
            for s in _children(el):
                if s.tag != "step":
                    raise _fail(ctx, s, "unsupported Step entry")
                groups.append(s)
        for g in groups:
            step = StepDef(name=g.get("name", f"Step{len(self.steps) + 1}"), control=self.control)
            for ch in _children(g):
                ch = _resolve_from(ctx, ch)
                if ch.tag == "Control":
                    step.control = self._control(ctx, ch, self.control)
                elif ch.tag == "Boundary":
                    self._boundary_section(ctx, ch, step)
                elif ch.tag == "Loads":
                    self._loads_section(ctx, ch, step)
                else:
                    raise _fail(ctx, ch, "unsupported section inside a step")
            self.steps.append(step)

    # -- finish -------------------------------------------------------------------------------
    def _finish(self) -> FEModel:
        if not self.coords:
            raise FebInputError(f"{self.path}: no nodes")
        if not self.domains:
            raise FebInputError(f"{self.path}: no solid domains")
        for ctx, el in self.elementdata:
            self._element_data(ctx, el)
        for d in self.domains:
            md = self.materials[d.material]
            if md.fibre_user and d.fibres is None and d.mat_axis is None:
                raise FebInputError(f"{self.path}: material {md.name!r} has fiber type 'user' but "
                                    f"domain {d.name!r} has no fiber ElementData")
            if d.fibres is not None and np.isnan(d.fibres).any():
                raise FebInputError(f"{self.path}: fiber ElementData of domain {d.name!r} does not "
                                    f"cover every element")
        for ctx, el, n in self.curve_refs:
            if n not in self.curves:
                raise _fail(ctx, el, f"load curve {n} is not defined")
        for part in self.parts:
            if not any(d.name == part for d in self.domains):
                raise FebInputError(f"{self.path}: Elements part {part!r} has no SolidDomain")
        X = np.concatenate(self.coords)
        node_ids = np.concatenate(self.node_id_list)
        # global element order = domain order; map FEBio element ids -> global index
        all_ids = np.concatenate([d.elem_ids for d in self.domains])
        pos = {int(e): i for i, e in enumerate(all_ids.tolist())}
        if len(pos) != len(all_ids):
            raise FebInputError(f"{self.path}: duplicate element ids")
        elemsets = {}
        for name in self.elemset_order:     # FEBio's order; part lists are their parts' elements
            if name.startswith("@part_list:"):
                parts = self.partlists[name.split(":", 1)[1]]
                missing = [p for p in parts if p not in self.elemsets_ids]
                if missing:
                    raise FebInputError(f"{self.path}: PartList {name[11:]!r} names unknown part {missing[0]!r}")
                ids = np.concatenate([self.elemsets_ids[p] for p in parts])
            else:
                ids = self.elemsets_ids[name]
            missing = [int(i) for i in ids if int(i) not in pos]
            if missing:
                raise FebInputError(f"{self.path}: ElementSet {name!r} refers to missing element "
                                    f"{missing[0]}")
            elemsets[name] = np.array([pos[int(i)] for i in ids], dtype=np.int64)
        for req in self.outputs:
            ctx, rec = req._ctx_el  # type: ignore[attr-defined]
            if isinstance(req.items, tuple):
                try:
                    req.items = np.array([pos[int(i)] for i in req.items[1]], dtype=np.int64)
                except KeyError as exc:
                    raise _fail(ctx, rec, f"missing element {exc.args[0]}") from None
        steps = self.steps or [StepDef(name="Step1", control=self.control)]
        return FEModel(path=str(self.path), spec=self.spec, X=X, node_ids=node_ids,
                       materials=self.materials, domains=self.domains, nodesets=self.nodesets,
                       elemsets=elemsets, load_curves=self.curves, steps=steps, fixed=self.fixed,
                       prescribed=self.prescribed, loads=self.loads, outputs=self.outputs,
                       log_file=self.log_file, plot=self.plot, surfaces=self._surface_facets())

    def _surface_facets(self) -> dict[str, list[np.ndarray]]:
        """Each <Surface>'s facets as 0-based node indices (the plot file's surface sections)."""
        out = {}
        for name, facets in self.surface_facets.items():
            try:
                out[name] = [np.array([self.node_index[i] for i in f], dtype=np.int64) for f in facets]
            except KeyError as exc:
                raise FebInputError(f"{self.path}: Surface {name!r} refers to missing node {exc.args[0]}") from None
        return out


def axes_from_a_d(a: np.ndarray, d: np.ndarray) -> np.ndarray:
    """FEBio's local axes from mat_axis vectors: e1 = a/|a|, e3 = (a×d)/|a×d|, e2 = e3×e1.

    a, d (m, 3) -> Q (m, 3, 3) with columns e1, e2, e3 (so a0 = Q @ f_local).
    """
    e1 = a / np.linalg.norm(a, axis=1, keepdims=True)
    e3 = np.cross(a, d)
    e3 /= np.linalg.norm(e3, axis=1, keepdims=True)
    e2 = np.cross(e3, e1)
    return np.stack([e1, e2, e3], axis=2)


def read_feb(path: str | os.PathLike) -> FEModel:
    """Read a spec-4.0 or 2.5 deck. Raises FebInputError with file:line: <tag>: problem."""
    p = Path(path)
    if not p.exists() and p.suffix != ".feb" and Path(str(p) + ".feb").exists():
        p = Path(str(p) + ".feb")   # FEBio adds .feb when it is missing
    if not p.is_file():
        raise FebInputError(f"{path}: input file not found")
    return _Reader(p).read()
