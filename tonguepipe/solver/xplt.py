"""FEBio's binary plot file, ``.xplt`` (FEBio 4.x, plot format 0x35): the writer and the reader side by side.

Read from FEBio 4.11's source (``FEBioPlot/PltArchive.cpp``, ``FEBioPlotFile.cpp``, ``FEBioPlotFile.h``): the
file is the tag ``0x00464542`` ("BEF") then chunks ``(uint32 id, uint32 size, payload)``; a branch's payload
is its child chunks. Written, in FEBio's order:

* ``PLT_ROOT``: header (format version, compression flag, software string) and the dictionary (nodal, then
  domain variables: type, storage format, array size, a 64-byte name);
* ``PLT_MESH``: nodes (count, dimension, then per node its id as int32 bits and x y z float32), one domain
  per solid domain (element type, part id = material id, element count, name; elements as
  ``id, node index ...``), surfaces, node sets (0-based indices), element sets (element ids), facet sets,
  and parts (material id and 64-byte name);
* one ``PLT_STATE`` per plotted time: time (float32) and status (0 = a converged time step, 2 = a state
  FEBio adds at the end, 1 = a new mesh), element flags, then each variable's data in dictionary order:
  nodal data as one block, domain data one block per domain (block id = domain index + 1).

With ``<compression>1</compression>`` every state is its own zlib stream (FEBio's ``deflateInit(-1)``); the
root and the mesh are never compressed. FEBio leaves stack bytes after the NUL of names and in unused facet
slots; we write zeros (the reader and the tests compare names up to the NUL and facets up to their size).

Variables (FEBio 4.11's names; each element value is the equal-weight average over the element's
integration points, as FEBio's ``writeAverageElementValue``): ``displacement`` (nodal vec3f), ``stress``
(Cauchy, mat3fs xx yy zz xy yz xz), ``relative volume`` (J), ``Lagrange strain`` (the Green-Lagrange strain
E = ½(C − I), mat3fs; FEBio 4.11 has no variable called "Green strain": ``febio4`` stops with 'Output
variable "Green strain" is not defined'), ``right Cauchy-Green`` (C = FᵀF, mat3fs), ``infinitesimal strain``
(½(F + Fᵀ) − I, mat3fs), ``fiber vector`` (the unit deformed fibre F·a0/|F·a0|, vec3f) and ``fiber stretch``
(|F·a0|). The two fibre variables have a block only for the domains whose material has a fibre (FEBio's
``Save`` returns false for the others, and an isotropic domain gets no block); no ``<var>`` means FEBio's
defaults (displacement, stress).
"""

from __future__ import annotations

import os
import struct
import tempfile
import zlib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .fe_model import FebInputError, FEModel

MAGIC = 0x00464542
VERSION = 0x0035
NAME_SIZE = 64          # FEBio's STR_SIZE: dictionary and part names are fixed 64-byte fields
FACET_MAX_NODES = 10    # FEFacetSet::FACET::MAX_NODES: the slot count of a facet-set facet

# chunk ids (FEBioPlotFile.h)
ROOT, HEADER, HDR_VERSION, HDR_COMPRESSION, HDR_SOFTWARE = 0x01000000, 0x01010000, 0x01010001, 0x01010004, 0x01010006
DICTIONARY, DIC_ITEM, DIC_ITEM_TYPE, DIC_ITEM_FMT = 0x01020000, 0x01020001, 0x01020002, 0x01020003
DIC_ITEM_NAME, DIC_ITEM_ARRAYSIZE, DIC_ITEM_ARRAYNAME, DIC_ITEM_UNITS = 0x01020004, 0x01020005, 0x01020006, 0x01020007
DIC_GLOBAL, DIC_NODAL, DIC_DOMAIN, DIC_SURFACE, DIC_EDGE = 0x01021000, 0x01023000, 0x01024000, 0x01025000, 0x01026000
MESH, NODE_SECTION, NODE_HEADER, NODE_SIZE, NODE_DIM, NODE_COORDS = (0x01040000, 0x01041000, 0x01041100, 0x01041101,
                                                                      0x01041102, 0x01041200)
DOMAIN_SECTION, DOMAIN, DOMAIN_HDR, DOM_ELEM_TYPE, DOM_PART_ID = 0x01042000, 0x01042100, 0x01042101, 0x01042102, 0x01042103
DOM_ELEMS, DOM_NAME, DOM_ELEM_LIST, ELEMENT = 0x01032104, 0x01032105, 0x01042200, 0x01042201
SURFACE_SECTION, SURFACE, SURFACE_HDR, SURFACE_ID, SURFACE_FACES = 0x01043000, 0x01043100, 0x01043101, 0x01043102, 0x01043103
SURFACE_NAME, SURFACE_MAX_FACET_NODES, FACE_LIST, FACE = 0x01043104, 0x01043105, 0x01043200, 0x01043201
NODESET_SECTION, NODESET, NODESET_HDR, NODESET_ID = 0x01044000, 0x01044100, 0x01044101, 0x01044102
NODESET_NAME, NODESET_SIZE, NODESET_LIST = 0x01044103, 0x01044104, 0x01044200
PARTS_SECTION, PART, PART_ID, PART_NAME = 0x01045000, 0x01045100, 0x01045101, 0x01045102
ELEMENTSET_SECTION, ELEMENTSET, ELEMENTSET_HDR, ELEMENTSET_ID = 0x01046000, 0x01046100, 0x01046101, 0x01046102
ELEMENTSET_NAME, ELEMENTSET_SIZE, ELEMENTSET_LIST = 0x01046103, 0x01046104, 0x01046200
FACETSET_SECTION, FACETSET, FACETSET_HDR, FACETSET_ID = 0x01047000, 0x01047100, 0x01047101, 0x01047102
FACETSET_NAME, FACETSET_SIZE, FACETSET_MAXNODES, FACETSET_LIST, FACET = (0x01047103, 0x01047104, 0x01047105,
                                                                          0x01047200, 0x01047201)
STATE, STATE_HEADER, STATE_HDR_TIME, STATE_STATUS = 0x02000000, 0x02010000, 0x02010002, 0x02010003
STATE_DATA, STATE_VARIABLE, STATE_VAR_ID, STATE_VAR_DATA = 0x02020000, 0x02020001, 0x02020002, 0x02020003
GLOBAL_DATA, NODE_DATA, ELEMENT_DATA, FACE_DATA = 0x02020100, 0x02020300, 0x02020400, 0x02020500
MESH_STATE, ELEMENT_STATE = 0x02030000, 0x02030001

BRANCHES = frozenset({
    ROOT, HEADER, DICTIONARY, DIC_ITEM, DIC_GLOBAL, DIC_NODAL, DIC_DOMAIN, DIC_SURFACE, DIC_EDGE,
    MESH, NODE_SECTION, NODE_HEADER, DOMAIN_SECTION, DOMAIN, DOMAIN_HDR, DOM_ELEM_LIST,
    SURFACE_SECTION, SURFACE, SURFACE_HDR, FACE_LIST, NODESET_SECTION, NODESET, NODESET_HDR,
    PARTS_SECTION, PART, ELEMENTSET_SECTION, ELEMENTSET, ELEMENTSET_HDR,
    FACETSET_SECTION, FACETSET, FACETSET_HDR, FACETSET_LIST, 0x01048000, 0x01048100, 0x01048101, 0x01048200,
    0x01050000, 0x01051000, 0x01052000, STATE, STATE_HEADER, STATE_DATA, STATE_VARIABLE, STATE_VAR_DATA,
    GLOBAL_DATA, NODE_DATA, ELEMENT_DATA, FACE_DATA, 0x02020600, MESH_STATE, 0x02040000,
})
#: how a leaf's payload reads: int32 / uint32 / float32 arrays, a length-prefixed string, a 64-byte name
LEAF_KIND = {
    HDR_VERSION: "u", HDR_COMPRESSION: "i", HDR_SOFTWARE: "s",
    DIC_ITEM_TYPE: "u", DIC_ITEM_FMT: "u", DIC_ITEM_ARRAYSIZE: "u", DIC_ITEM_NAME: "n", DIC_ITEM_ARRAYNAME: "n",
    DIC_ITEM_UNITS: "n", NODE_SIZE: "i", NODE_DIM: "i", NODE_COORDS: "f",
    DOM_ELEM_TYPE: "i", DOM_PART_ID: "i", DOM_ELEMS: "i", DOM_NAME: "s", ELEMENT: "i",
    SURFACE_ID: "i", SURFACE_FACES: "i", SURFACE_NAME: "s", SURFACE_MAX_FACET_NODES: "i", FACE: "i",
    NODESET_ID: "i", NODESET_NAME: "s", NODESET_SIZE: "i", NODESET_LIST: "i",
    PART_ID: "u", PART_NAME: "n",
    ELEMENTSET_ID: "i", ELEMENTSET_NAME: "s", ELEMENTSET_SIZE: "i", ELEMENTSET_LIST: "i",
    FACETSET_ID: "i", FACETSET_NAME: "s", FACETSET_SIZE: "i", FACETSET_MAXNODES: "i", FACET: "i",
    STATE_HDR_TIME: "f", STATE_STATUS: "i", STATE_VAR_ID: "u", ELEMENT_STATE: "u",
}

# FEBio's Var_Type and Storage_Fmt (FECore/fecore_enum.h)
FLOAT, VEC3F, MAT3FS = 0, 1, 2
FMT_NODE, FMT_ITEM = 0, 1
VALUES = {FLOAT: 1, VEC3F: 3, MAT3FS: 6}
#: Element type codes (FEBioPlotFile::Elem_Type)
ELEM_TYPE = {"hex8": 0, "tet4": 2}

#: The plot variables this writer knows: FEBio's name -> (region, type, storage)
VARIABLES = {
    "displacement": ("node", VEC3F, FMT_NODE),
    "stress": ("domain", MAT3FS, FMT_ITEM),
    "relative volume": ("domain", FLOAT, FMT_ITEM),
    "Lagrange strain": ("domain", MAT3FS, FMT_ITEM),
    "right Cauchy-Green": ("domain", MAT3FS, FMT_ITEM),
    "infinitesimal strain": ("domain", MAT3FS, FMT_ITEM),
    "fiber vector": ("domain", VEC3F, FMT_ITEM),
    "fiber stretch": ("domain", FLOAT, FMT_ITEM),
    # contact surfaces (FEBioMechPlot.cpp: the facet average of the points' m_Ln, m_gap, m_tr; one block per
    # surface of a contact interface, none for other surfaces)
    "contact pressure": ("surface", FLOAT, FMT_ITEM),
    "contact gap": ("surface", FLOAT, FMT_ITEM),
    "contact traction": ("surface", VEC3F, FMT_ITEM),
}
#: which entry of Mechanics.element_output(kinematics=True) each element variable is, and its reference value
ELEMENT_KEYS = {"stress": "stress", "relative volume": "J", "Lagrange strain": "E", "right Cauchy-Green": "C",
                "infinitesimal strain": "eps", "fiber vector": "fibre", "fiber stretch": "fibre_stretch"}
FIBRE_VARIABLES = frozenset({"fiber vector", "fiber stretch"})   # written only for fibred domains
KINEMATIC_VARIABLES = frozenset({"Lagrange strain", "right Cauchy-Green", "infinitesimal strain"} | FIBRE_VARIABLES)
DEFAULT_VARIABLES = ("displacement", "stress")   # FEBioPlotFile::Dictionary::Defaults


def unsupported_variables(model: FEModel) -> list[str]:
    """The deck's plot variables this writer cannot write, in deck order."""
    return list(dict.fromkeys(name for name, _line in model.plot.variables if name not in VARIABLES))


def plot_variables(model: FEModel, *, strict: bool = True) -> list[str]:
    """The deck's plot variables (FEBio's defaults when it names none); FebInputError for one we cannot write
    (``strict=False``: left out; FEBio's defaults when none is left)."""
    names = []
    for name, line in model.plot.variables:
        if name not in VARIABLES:
            if not strict:
                continue
            where = f"{model.path}:{line}" if line else model.path
            hint = " (FEBio's name for the Green-Lagrange strain is 'Lagrange strain')" if "green" in name.lower() else ""
            raise FebInputError(f"{where}: var: plot variable {name!r} is not supported by the .xplt writer "
                                f"(supported: {', '.join(VARIABLES)}){hint}")
        if name not in names:
            names.append(name)
    return names or list(DEFAULT_VARIABLES)


# ----------------------------------------------------------------------------------------- chunk encoding
def _leaf(cid: int, payload: bytes) -> bytes:
    return struct.pack("<II", cid, len(payload)) + payload


def _branch(cid: int, *children: bytes) -> bytes:
    body = b"".join(children)
    return struct.pack("<II", cid, len(body)) + body


def _int(cid: int, v: int) -> bytes:
    return _leaf(cid, struct.pack("<i", int(v)))


def _uint(cid: int, v: int) -> bytes:
    return _leaf(cid, struct.pack("<I", int(v)))


def _string(cid: int, s: str) -> bytes:
    b = s.encode("latin-1", "replace")
    return _leaf(cid, struct.pack("<i", len(b)) + b)


def _name(cid: int, s: str) -> bytes:
    b = s.encode("latin-1", "replace")[: NAME_SIZE - 1]
    return _leaf(cid, b + b"\0" * (NAME_SIZE - len(b)))


def _ints(cid: int, a) -> bytes:
    return _leaf(cid, np.ascontiguousarray(a, dtype="<i4").tobytes())


def _floats(cid: int, a) -> bytes:
    return _leaf(cid, np.ascontiguousarray(a, dtype="<f4").tobytes())


# ----------------------------------------------------------------------------------------------- writer
class XpltWriter:
    """An open .xplt being written: the root and mesh sections at once, then :meth:`write_state` per state.

    Written to a temporary file beside ``path`` and moved into place by :meth:`close`, so the name only
    ever holds a complete file.
    """

    def __init__(self, path: str | os.PathLike, model: FEModel, *, software: str = "tonguepipe-solve",
                 strict: bool = True, fibres: list | None = None):
        self.path = Path(path)
        self.model = model
        self.variables = plot_variables(model, strict=strict)
        #: per domain the unit reference fibres (m, 3) or None (no fibre: no fibre-variable block)
        self.fibres = list(fibres) if fibres is not None else [None] * len(model.domains)
        self.compression = 1 if model.plot.compression else 0
        self.contact_surfaces = {n for c in model.contacts for n in (c.primary, c.secondary)}
        self.n_states = 0
        self.path.parent.mkdir(parents=True, exist_ok=True)
        fd, self._tmp = tempfile.mkstemp(prefix=f".{self.path.name}.", dir=str(self.path.parent))
        self._fh = os.fdopen(fd, "wb")
        self._fh.write(struct.pack("<I", MAGIC))
        self._fh.write(self._root(software))
        self._fh.write(self._mesh())

    # -- sections written once
    def _root(self, software: str) -> bytes:
        header = _branch(HEADER, _uint(HDR_VERSION, VERSION), _int(HDR_COMPRESSION, self.compression),
                         _string(HDR_SOFTWARE, software))
        dic = []
        for region, tag in (("node", DIC_NODAL), ("domain", DIC_DOMAIN), ("surface", DIC_SURFACE)):
            items = [_branch(DIC_ITEM, _uint(DIC_ITEM_TYPE, VARIABLES[v][1]), _uint(DIC_ITEM_FMT, VARIABLES[v][2]),
                             _uint(DIC_ITEM_ARRAYSIZE, 0), _name(DIC_ITEM_NAME, v))
                     for v in self.variables if VARIABLES[v][0] == region]
            if items:
                dic.append(_branch(tag, *items))
        return _branch(ROOT, header, _branch(DICTIONARY, *dic))

    def _mesh(self) -> bytes:
        m = self.model
        coords = np.empty((m.n_nodes, 4), dtype="<f4")
        coords[:, 1:] = m.X
        coords[:, 0] = m.node_ids.astype("<i4").view("<f4")
        sections = [_branch(NODE_SECTION, _branch(NODE_HEADER, _int(NODE_SIZE, m.n_nodes), _int(NODE_DIM, 3)),
                            _leaf(NODE_COORDS, coords.tobytes()))]
        mat_id = {name: md.mat_id for name, md in m.materials.items()}
        doms = []
        for d in m.domains:
            rows = np.column_stack([d.elem_ids, d.conn]).astype("<i4")
            hdr = _branch(DOMAIN_HDR, _int(DOM_ELEM_TYPE, ELEM_TYPE[d.elem_type]), _int(DOM_PART_ID, mat_id[d.material]),
                          _int(DOM_ELEMS, len(d.conn)), _string(DOM_NAME, d.name))
            doms.append(_branch(DOMAIN, hdr, _branch(DOM_ELEM_LIST, *(_leaf(ELEMENT, r.tobytes()) for r in rows))))
        sections.append(_branch(DOMAIN_SECTION, *doms))
        if m.surfaces:
            sections.append(_branch(SURFACE_SECTION, *self._surfaces()))
        if m.nodesets:
            sections.append(_branch(NODESET_SECTION, *(
                _branch(NODESET, _branch(NODESET_HDR, _int(NODESET_ID, k + 1), _int(NODESET_SIZE, len(idx)),
                                         _string(NODESET_NAME, name)), _ints(NODESET_LIST, idx))
                for k, (name, idx) in enumerate(m.nodesets.items()))))
        if m.elemsets:
            eids = m.elem_ids()
            sections.append(_branch(ELEMENTSET_SECTION, *(
                _branch(ELEMENTSET, _branch(ELEMENTSET_HDR, _int(ELEMENTSET_ID, k + 1), _int(ELEMENTSET_SIZE, len(idx)),
                                            _string(ELEMENTSET_NAME, name)), _ints(ELEMENTSET_LIST, eids[idx]))
                for k, (name, idx) in enumerate(m.elemsets.items()))))
        if m.surfaces:
            sections.append(_branch(FACETSET_SECTION, *self._facet_sets()))
        if m.materials:
            sections.append(_branch(PARTS_SECTION, *(
                _branch(PART, _uint(PART_ID, md.mat_id), _name(PART_NAME, md.name)) for md in m.materials.values())))
        return _branch(MESH, *sections)

    def _surfaces(self) -> list[bytes]:
        out = []
        for k, (name, facets) in enumerate(self.model.surfaces.items()):
            width = max((len(f) for f in facets), default=0)
            rows = [_ints(FACE, _padded([i + 1, len(f), *f], width + 2)) for i, f in enumerate(facets)]
            hdr = _branch(SURFACE_HDR, _int(SURFACE_ID, k + 1), _int(SURFACE_FACES, len(facets)),
                          _string(SURFACE_NAME, name), _int(SURFACE_MAX_FACET_NODES, width))
            out.append(_branch(SURFACE, hdr, _branch(FACE_LIST, *rows)))
        return out

    def _facet_sets(self) -> list[bytes]:
        out = []
        for k, (name, facets) in enumerate(self.model.surfaces.items()):
            rows = [_ints(FACET, _padded([i + 1, len(f), *f], FACET_MAX_NODES + 2)) for i, f in enumerate(facets)]
            hdr = _branch(FACETSET_HDR, _int(FACETSET_ID, k + 1), _int(FACETSET_SIZE, len(facets)),
                          _string(FACETSET_NAME, name), _int(FACETSET_MAXNODES, FACET_MAX_NODES))
            out.append(_branch(FACETSET, hdr, _branch(FACETSET_LIST, *rows)))
        return out

    # -- one state
    def write_state(self, time: float, u: np.ndarray | None, elem_out: list[dict] | None, status: int = 0,
                    surface_out: dict | None = None) -> None:
        """Append the state at ``time``: displacement u (n_nodes, 3) (None = zero), the per-domain element
        output of ``Mechanics.element_output`` (None = the reference state: zero stress, J = 1) and the
        contact surfaces' facet values ``surface_out`` (surface name -> {variable: (nf[, 3])}; a contact
        surface missing from it, or None, is written as zeros)."""
        m = self.model
        u = np.zeros((m.n_nodes, 3)) if u is None else u
        header = _branch(STATE_HEADER, _floats(STATE_HDR_TIME, [time]), _int(STATE_STATUS, status))
        flags = _leaf(ELEMENT_STATE, np.ones(m.n_elements, dtype="<u4").tobytes())
        node_vars, dom_vars, surf_vars = [], [], []
        for v in self.variables:
            region = VARIABLES[v][0]
            if region == "node":
                blocks = [_floats(0, u)]
            elif region == "surface":
                blocks = self._surface_blocks(v, surface_out or {})
            else:
                blocks = [_floats(j + 1, _element_values(v, d, None if elem_out is None else elem_out[j],
                                                         self.fibres[j]))
                          for j, d in enumerate(m.domains) if v not in FIBRE_VARIABLES or self.fibres[j] is not None]
            var = _branch(STATE_VARIABLE, _uint(STATE_VAR_ID, self._var_id(v)), _branch(STATE_VAR_DATA, *blocks))
            {"node": node_vars, "surface": surf_vars}.get(region, dom_vars).append(var)
        data = []
        if node_vars:
            data.append(_branch(NODE_DATA, *node_vars))
        if dom_vars:
            data.append(_branch(ELEMENT_DATA, *dom_vars))
        if surf_vars:
            data.append(_branch(FACE_DATA, *surf_vars))
        chunk = _branch(STATE, header, _branch(MESH_STATE, flags), _branch(STATE_DATA, *data))
        if self.compression:
            z = zlib.compressobj(-1)
            chunk = z.compress(chunk) + z.flush()
        self._fh.write(chunk)
        self.n_states += 1

    def _surface_blocks(self, v: str, surface_out: dict) -> list[bytes]:
        """One block per contact surface (block id = the surface's 1-based position in the mesh section)."""
        k = VALUES[VARIABLES[v][1]]
        out = []
        for j, (name, facets) in enumerate(self.model.surfaces.items()):
            if name not in self.contact_surfaces:
                continue
            vals = surface_out.get(name, {}).get(v)
            vals = np.zeros((len(facets), k)) if vals is None else np.asarray(vals, float).reshape(len(facets), k)
            out.append(_floats(j + 1, vals))
        return out

    def _var_id(self, name: str) -> int:
        """1-based position among the variables of the same region (FEBio numbers each list from 1)."""
        region = VARIABLES[name][0]
        return [v for v in self.variables if VARIABLES[v][0] == region].index(name) + 1

    def close(self) -> Path:
        self._fh.close()
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(self._tmp, 0o666 & ~umask)
        os.replace(self._tmp, self.path)
        return self.path

    def discard(self) -> None:
        self._fh.close()
        if os.path.exists(self._tmp):
            os.unlink(self._tmp)


def _padded(values: list[int], n: int) -> np.ndarray:
    out = np.zeros(n, dtype="<i4")
    out[: len(values)] = values
    return out


def _element_values(name: str, d, out: dict | None, fibres) -> np.ndarray:
    """The element values of one variable in one domain; ``out`` None: the reference state."""
    if out is not None:
        return out[ELEMENT_KEYS[name]]
    m = len(d.conn)
    if name in ("relative volume", "fiber stretch"):
        return np.ones(m)
    if name == "right Cauchy-Green":
        return np.tile([1.0, 1.0, 1.0, 0.0, 0.0, 0.0], (m, 1))
    if name == "fiber vector":
        return fibres
    return np.zeros((m, 6))


# ----------------------------------------------------------------------------------------------- reader
@dataclass
class Chunk:
    """One chunk: ``id``; a branch has ``children``, a leaf ``data`` (decoded by LEAF_KIND: an int, uint or
    float32 array, a str, or raw bytes for state data blocks, which are float32)."""

    id: int
    children: list[Chunk] | None = None
    data: object = None
    size: int = 0

    def find(self, cid: int) -> list[Chunk]:
        return [c for c in (self.children or []) if c.id == cid]

    def first(self, cid: int) -> Chunk:
        for c in self.children or []:
            if c.id == cid:
                return c
        raise KeyError(f"chunk {cid:#010x} not found in {self.id:#010x}")


@dataclass
class Xplt:
    """A plot file read back: its top-level chunks (root, mesh, states) and the commonest views of them."""

    path: Path
    chunks: list[Chunk]
    compression: int = 0
    software: str = ""
    variables: list[tuple[str, str, int, int]] = field(default_factory=list)   # (region, name, type, fmt)

    @property
    def states(self) -> list[Chunk]:
        return [c for c in self.chunks if c.id == STATE]

    @property
    def mesh(self) -> Chunk:
        return next(c for c in self.chunks if c.id == MESH)

    def times(self) -> np.ndarray:
        return np.array([float(s.first(STATE_HEADER).first(STATE_HDR_TIME).data[0]) for s in self.states])

    def node_coordinates(self) -> tuple[np.ndarray, np.ndarray]:
        """(node ids (n,), reference coordinates (n, 3) float32)."""
        raw = np.asarray(self.mesh.first(NODE_SECTION).first(NODE_COORDS).data, dtype="<f4").reshape(-1, 4)
        return raw[:, 0].view("<i4").astype(np.int64), raw[:, 1:].copy()

    def domains(self) -> list[dict]:
        """Per domain: type code, part id, name, element ids (m,) and 0-based connectivity (m, nen)."""
        out = []
        for d in self.mesh.first(DOMAIN_SECTION).find(DOMAIN):
            hdr = d.first(DOMAIN_HDR)
            rows = np.array([e.data for e in d.first(DOM_ELEM_LIST).find(ELEMENT)], dtype=np.int64)
            out.append({"type": int(hdr.first(DOM_ELEM_TYPE).data[0]), "part": int(hdr.first(DOM_PART_ID).data[0]),
                        "name": hdr.first(DOM_NAME).data, "ids": rows[:, 0], "conn": rows[:, 1:]})
        return out

    def state_data(self, index: int, name: str) -> list[np.ndarray]:
        """A variable's blocks in state ``index``: [(n_nodes, k)] for nodal data, one (m, k) per domain (per
        contact surface, (nf, k), for surface data) else."""
        region, k = next((r, VALUES[t]) for r, n, t, _f in self.variables if n == name)
        tag = {"node": NODE_DATA, "surface": FACE_DATA}.get(region, ELEMENT_DATA)
        pos = [n for r, n, _t, _f in self.variables if r == region].index(name) + 1
        var = next(v for v in self.states[index].first(STATE_DATA).first(tag).find(STATE_VARIABLE)
                   if int(v.first(STATE_VAR_ID).data[0]) == pos)
        return [np.frombuffer(b.data, dtype="<f4").reshape(-1, k) for b in var.first(STATE_VAR_DATA).children]


def _decode(cid: int, payload: bytes):
    kind = LEAF_KIND.get(cid)
    if kind == "i":
        return np.frombuffer(payload, dtype="<i4")
    if kind == "u":
        return np.frombuffer(payload, dtype="<u4")
    if kind == "f":
        return np.frombuffer(payload, dtype="<f4")
    if kind == "s":
        (n,) = struct.unpack_from("<i", payload)
        return payload[4:4 + n].decode("latin-1")
    if kind == "n":
        return payload.split(b"\0", 1)[0].decode("latin-1")
    return payload


def _parse(buf: bytes, start: int, end: int) -> list[Chunk]:
    out, pos = [], start
    while pos < end:
        if pos + 8 > end:
            raise ValueError(f"truncated chunk header at byte {pos}")
        cid, n = struct.unpack_from("<II", buf, pos)
        pos += 8
        if pos + n > end:
            raise ValueError(f"chunk {cid:#010x} at byte {pos - 8} runs past its parent ({n} bytes)")
        if cid in BRANCHES:
            out.append(Chunk(cid, children=_parse(buf, pos, pos + n), size=n))
        else:
            out.append(Chunk(cid, data=_decode(cid, buf[pos:pos + n]), size=n))
        pos += n
    return out


def read_xplt(path: str | os.PathLike) -> Xplt:
    """Read an .xplt (FEBio's or ours). ValueError for a file that is not one or is cut short."""
    path = Path(path)
    buf = path.read_bytes()
    if len(buf) < 4 or struct.unpack_from("<I", buf)[0] != MAGIC:
        raise ValueError(f"{path}: not an FEBio plot file (no 'BEF' tag)")
    chunks, pos, compression = [], 4, 0
    while pos < len(buf):
        cid, n = struct.unpack_from("<II", buf, pos) if pos + 8 <= len(buf) else (None, 0)
        if cid in (ROOT, MESH) or (cid == STATE and not compression):
            if pos + 8 + n > len(buf):
                raise ValueError(f"{path}: chunk {cid:#010x} at byte {pos} is cut short")
            chunks.extend(_parse(buf, pos, pos + 8 + n))
            pos += 8 + n
            if cid == ROOT:
                compression = int(chunks[-1].first(HEADER).first(HDR_COMPRESSION).data[0])
        elif compression:
            z = zlib.decompressobj()
            raw = z.decompress(buf[pos:])
            if not z.eof:
                raise ValueError(f"{path}: compressed state at byte {pos} is cut short")
            chunks.extend(_parse(raw, 0, len(raw)))
            pos = len(buf) - len(z.unused_data)
        else:
            raise ValueError(f"{path}: unexpected chunk {cid} at byte {pos}")
    root = chunks[0]
    hdr = root.first(HEADER)
    sw = hdr.find(HDR_SOFTWARE)
    variables = []
    for region, tag in (("global", DIC_GLOBAL), ("node", DIC_NODAL), ("domain", DIC_DOMAIN),
                        ("surface", DIC_SURFACE), ("edge", DIC_EDGE)):
        for sec in root.first(DICTIONARY).find(tag):
            for it in sec.find(DIC_ITEM):
                variables.append((region, it.first(DIC_ITEM_NAME).data, int(it.first(DIC_ITEM_TYPE).data[0]),
                                  int(it.first(DIC_ITEM_FMT).data[0])))
    return Xplt(path=path, chunks=chunks, compression=compression, software=sw[0].data if sw else "",
                variables=variables)
