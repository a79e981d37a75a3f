"""The deck reader: the state shared by the section readers, the section dispatch and the final checks.

As FEBio's importer (``FEBioXML/FEBioImport.cpp``) maps each top-level tag to a section class, ``SECTIONS``
maps it to the function of the module that reads that section; every function takes the reader (the model
being built), the reading context and the section element.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import linear_constraints
from ..fe_model import (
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
    StepDef,
)
from ..loadcurve import LoadCurve
from . import (
    boundary,
    contact,
    control,
    discrete,
    loaddata,
    loads,
    material,
    mesh,
    meshdata,
    meshdomains,
    output,
    rigid,
    step,
)
from .xml import Ctx, expand_sections, fail, parse_file, to_id


def _module(r: Reader, ctx, el) -> None:
    if el.get("type", "solid") != "solid":
        raise fail(ctx, el, f"unsupported module type {el.get('type')!r} (only solid)")


def _globals(r: Reader, ctx, el) -> None:
    """<Globals><Constants>: FEBio's global constants (R, T, Fc, ...), read by the laws that ask for them
    (materials/registry.GLOBAL_CONSTANTS; e.g. the osmotic laws' R and T)."""
    from .xml import children, to_float

    for c in children(el):
        if c.tag != "Constants":
            raise fail(ctx, c, "unsupported Globals entry")
        for k in children(c):
            r.constants[k.tag] = to_float(ctx, k)


SECTIONS = {
    "Module": _module, "Control": control.read_section, "Globals": _globals,
    "Material": material.read_section, "Mesh": mesh.read_section, "Geometry": mesh.read_section,
    "MeshDomains": meshdomains.read_section, "MeshData": meshdata.read_section,
    "Boundary": boundary.read_section, "Loads": loads.read_section, "Discrete": discrete.read_section,
    "LoadData": loaddata.read_section,
    "Output": output.read_section, "Step": step.read_section, "Rigid": rigid.read_section,
    "Contact": contact.read_section, "Constraints": boundary.read_constraints,
}


class Reader:
    """The model being built from one deck (the section readers fill it in)."""

    def __init__(self, path: Path):
        self.ctx = Ctx(path)
        self.path = path
        self.spec = "4.0"
        self.node_index: dict[int, int] = {}
        self.coords: list[np.ndarray] = []
        self.node_id_list: list[np.ndarray] = []
        self.parts: dict[str, dict] = {}          # name -> {"type", "conn_ids", "ids", "mat", "el", "ctx"}
        self.part_order: list[str] = []
        self.nodesets: dict[str, np.ndarray] = {}
        self.elemsets_ids: dict[str, np.ndarray] = {}  # name -> FEBio element ids
        self.surfaces: set[str] = set()
        self.surface_node_ids: dict[str, np.ndarray] = {}  # name -> FEBio node ids of its faces (unique)
        self.surface_facets: dict[str, dict] = {}      # name -> {facet type: (nf, nen) FEBio node ids}
        self.surface_facet_list: dict[str, list[list[int]]] = {}  # name -> facets as FEBio node ids, in order
        self.surface_where: dict[str, tuple] = {}      # name -> (ctx, element) for messages
        self.discrete_sets: dict[str, np.ndarray] = {}  # <DiscreteSet name>: (k, 2) node indices
        self.springs: list = []                   # fe_model.SpringDef of the <Discrete> section
        self.param_maps: list = []                # (ctx, el, ElementData name) of type="map" parameters
        self.nodedata: dict[str, np.ndarray] = {}    # <NodeData name>: a value per node of its node set
        self.elemset_order: list[str] = []        # element sets as FEBio lists them (parts, sets, part lists)
        self.plot = PlotRequest()
        self.partlists: dict[str, list[str]] = {}      # <PartList name>: part names
        self.fibre_maps: dict[str, str] = {}           # material name -> fiber type="map" data name
        self.materials: dict[str, MaterialDef] = {}
        self.mat_by_id: dict[int, str] = {}
        self.domains: list[DomainDef] = []
        self.tet4_ut4: dict | None = None         # spec 2.5 <integration> UT4 rule: {"ut4_alpha", "ut4_iso_stab"}
        self.curves: dict[int, LoadCurve] = {}
        self.constants: dict[str, float] = {}        # <Globals><Constants>: name -> value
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
        self.rigid_bcs: list = []                 # fe_model.RigidBCDef of the <Rigid> section
        self.rigid_nodesets: list = []            # (rigid material name, node indices) of <bc type="rigid">
        self.surface_pairs: dict[str, tuple[str, str]] = {}   # <SurfacePair name>: (primary, secondary)
        self.contacts: list = []                  # fe_model.ContactDef of the <Contact> section
        self.constraints: list = []               # constraints.LinearConstraintSet of <Constraints>
        self.linear_constraints: list = []        # linear_constraints.LinearConstraint of <Boundary>

    # -- entry --------------------------------------------------------------------------------
    def read(self) -> FEModel:
        root = parse_file(self.ctx, self.path)
        version = root.get("version", "")
        if version.startswith("4") or version.startswith("3"):
            self.spec = "4.0"
        elif version == "2.5":
            self.spec = "2.5"
        else:
            raise FebInputError(f"{self.path}:{root.sourceline}: unsupported febio_spec version "
                                f"{version!r} (supported: 4.0, 2.5)")
        for ctx, sec in expand_sections(self.ctx, root):
            handler = SECTIONS.get(sec.tag)
            if handler is None:
                raise fail(ctx, sec, "unsupported section")
            handler(self, ctx, sec)
        return self._finish()

    # -- shared look-ups ------------------------------------------------------------------------
    def node_indices(self, ctx, el, ids) -> np.ndarray:
        """0-based node indices of FEBio node ids."""
        try:
            return np.array([self.node_index[i] for i in ids], dtype=np.int64)
        except KeyError as exc:
            raise fail(ctx, el, f"missing node {exc.args[0]}") from None

    def lc_attr(self, ctx, el) -> int | None:
        """The ``lc`` attribute of a parameter (checked to exist at the end)."""
        lc = el.get("lc")
        if lc is None:
            return None
        n = to_id(ctx, el, lc, "lc")
        self.curve_refs.append((ctx, el, n))
        return n

    # -- finish -------------------------------------------------------------------------------
    def _finish(self) -> FEModel:
        if not self.coords:
            raise FebInputError(f"{self.path}: no nodes")
        if not self.domains:
            raise FebInputError(f"{self.path}: no solid domains")
        for ctx, el in self.elementdata:
            meshdata.element_data(self, ctx, el)
        for d in self.domains:
            md = self.materials[d.material]
            if md.fibre_user and d.fibres is None and d.mat_axis is None:
                raise FebInputError(f"{self.path}: material {md.name!r} has fiber type 'user' but "
                                    f"domain {d.name!r} has no fiber ElementData")
            if d.fibres is not None and np.isnan(d.fibres).any():
                raise FebInputError(f"{self.path}: fiber ElementData of domain {d.name!r} does not "
                                    f"cover every element")
        self._check_param_maps()
        for ctx, el, n in self.curve_refs:
            if n not in self.curves:
                raise fail(ctx, el, f"load curve {n} is not defined")
            if el.tag == "dtmax" and not isinstance(self.curves[n], LoadCurve):
                # FEBio's time stepper takes its must points and dtmax from a point curve only
                raise fail(ctx, el, f"load controller {n} is not a load curve (a must-point curve must be one)")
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
            del req._ctx_el     # an lxml element keeps the whole parsed deck alive (400 MB at 46k nodes)
            if req.kind in ("rigid", "face", "surface"):
                continue
            if isinstance(req.items, tuple):
                try:
                    req.items = np.array([pos[int(i)] for i in req.items[1]], dtype=np.int64)
                except KeyError as exc:
                    raise fail(ctx, rec, f"missing element {exc.args[0]}") from None
        steps = self.steps or [StepDef(name="Step1", control=self.control)]
        model = FEModel(path=str(self.path), spec=self.spec, X=X, node_ids=node_ids,
                       materials=self.materials, domains=self.domains, nodesets=self.nodesets,
                       elemsets=elemsets, load_curves=self.curves, steps=steps, fixed=self.fixed,
                       prescribed=self.prescribed, loads=self.loads, outputs=self.outputs,
                       log_file=self.log_file, plot=self.plot, surfaces=self._surface_facets(),
                       springs=self.springs, rigid_bodies=rigid.rigid_bodies(self, X),
                       rigid_bcs=self.rigid_bcs, contacts=self.contacts, constraints=self.constraints,
                       linear_constraints=self.linear_constraints)
        rigid.check_constraints(model)
        linear_constraints.check(model)
        from ..contact import build

        build(model)     # the contact surfaces exist, are not empty and have supported facets
        return model

    def _check_param_maps(self) -> None:
        """Every type="map" parameter names an ElementData that covers each domain of its material."""
        for ctx, el, name in self.param_maps:
            mat = next((m for m in self.materials.values() if _uses_map(m.tree, name)), None)
            doms = [d for d in self.domains if mat is not None and d.material == mat.name]
            for d in doms:
                v = d.maps.get(name)
                if v is None:
                    raise fail(ctx, el, f"no ElementData {name!r} on domain {d.name!r}")
                if np.isnan(v).any():
                    raise FebInputError(f"{self.path}: ElementData {name!r} does not cover every element of "
                                        f"domain {d.name!r}")

    def _surface_facets(self) -> dict[str, list[np.ndarray]]:
        """Each <Surface>'s facets as 0-based node indices (the plot file's surface sections)."""
        out = {}
        for name, facets in self.surface_facet_list.items():
            try:
                out[name] = [np.array([self.node_index[i] for i in f], dtype=np.int64) for f in facets]
            except KeyError as exc:
                raise FebInputError(f"{self.path}: Surface {name!r} refers to missing node {exc.args[0]}") from None
        return out


def _uses_map(node, name: str) -> bool:
    """True when a material tree has a parameter mapped to the ElementData ``name``."""
    if node is None:
        return False
    if any(getattr(v, "name", None) == name for v, _ in node.params.values()):
        return True
    return any(_uses_map(c, name) for cs in node.props.values() for c in cs)
