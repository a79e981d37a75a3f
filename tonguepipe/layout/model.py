"""A model folder (docs/INTERFACES.md §3): its file names, ``model.json`` read and written, ``mesh.npz``.

Files of a model folder written by ``tonguepipe assign`` (the deck stage writes ``model.feb`` and the
App. A.2 fragments through these paths)::

    model.feb            the shared Mesh, MeshDomains, MeshData, Boundary (read by run decks via from=)
    model.json           the description below (written last: a folder without it is not a model)
    mesh.npz             the mesh as model.feb holds it, as arrays (:class:`ModelMesh`): no module
                         parses model.feb to get the mesh back
    surface_nodes.txt    0-based ids of the boundary nodes, one per line
    element_order.txt    FEBio element id k+1 -> 0-based mesh element, one per line
    assignment.npz       per-element arrays of AssignProperties, in mesh order
    model.vtu            the model for ParaView (written by the export stage)
    palate.npz           with ``assign --palate`` only: the palate as model.feb holds it
                         (:class:`PalateMesh`), and model.json's ``palate`` entry
    <base>_geometry.txt, _elementdata.txt, _boundaries.txt, _aux.txt   the dissertation's fragments

``model.json`` contract keys: scheme, controls, control_elements, n_nodes, n_el, mesh_hash, tip_node,
surface_nodes_file, fixed_nodes, hyoid, node_ids_1based; further keys are descriptive (domains,
shift_per_mm, muscle counts and volumes, ...) and kept in :attr:`ModelDir.info`.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tonguepipe.atomic import atomic_write_bytes, atomic_write_text
from tonguepipe.errors import InputFileError

from .folder import Inside

MODEL_FEB = "model.feb"
MODEL_JSON = "model.json"
MESH_NPZ = "mesh.npz"
SURFACE_NODES = "surface_nodes.txt"
ELEMENT_ORDER = "element_order.txt"
ASSIGNMENT = "assignment.npz"
MODEL_VTU = "model.vtu"
PALATE_NPZ = "palate.npz"
FRAGMENT_ROLES = ("geometry", "elementdata", "boundaries", "aux")

#: model.json keys every model has, with their JSON types.
REQUIRED = {
    "scheme": str,
    "controls": list,
    "control_elements": dict,
    "n_nodes": int,
    "n_el": int,
    "mesh_hash": str,
    "tip_node": int,
    "surface_nodes_file": str,
    "fixed_nodes": dict,
    "hyoid": bool,
    "node_ids_1based": bool,
}


@dataclass(frozen=True)
class ModelFiles:
    """The paths of a model folder (whether or not the files exist yet)."""

    folder: Path

    model_feb = Inside(MODEL_FEB)            # Mesh, MeshDomains, MeshData, Boundary: the run decks include it
    model_json = Inside(MODEL_JSON)          # the model's description (written last)
    mesh_npz = Inside(MESH_NPZ)              # the mesh as model.feb holds it, as arrays (``ModelDir.mesh()``)
    surface_nodes = Inside(SURFACE_NODES)    # the surface nodes, 0-based ids, one a line
    element_order = Inside(ELEMENT_ORDER)    # the 0-based mesh element of each FEBio element id
    assignment = Inside(ASSIGNMENT)          # the per-element arrays of the assignment, mesh order
    palate = Inside(PALATE_NPZ)              # the palate's mesh (``PalateMesh``), with --palate only
    vtu = Inside(MODEL_VTU)                  # the model for ParaView

    def fragment(self, base: str, role: str) -> Path:
        """``<base>_<role>.txt``, role one of :data:`FRAGMENT_ROLES`."""
        return self.folder / f"{base}_{role}.txt"

    def is_complete(self) -> bool:
        """Whether the folder holds a whole model (model.json is written last)."""
        return self.model_json.is_file() and self.model_feb.is_file() and self.mesh_npz.is_file()


@dataclass(frozen=True)
class ModelMesh:
    """The mesh of a model as its model.feb holds it.

    points (n_nodes, 3) mm; node_ids (n_nodes,) FEBio ids; tets (n_el, 4) 0-based node rows, in FEBio
    element order (row k is element id k+1; the shared model groups elements by domain); element_order
    (n_el,) the mesh element index of row k; domain (n_el,) index into :attr:`ModelDir.domains`;
    fibres (n_el, 3) unit fibre of row k (zeros for passive elements); surface_nodes (n_surf,) 0-based;
    fixed_nodes (n_fixed,) 0-based.
    """

    points: np.ndarray
    node_ids: np.ndarray
    tets: np.ndarray
    element_order: np.ndarray
    domain: np.ndarray
    fibres: np.ndarray
    surface_nodes: np.ndarray
    fixed_nodes: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))

    @property
    def n_nodes(self) -> int:
        return int(len(self.points))

    @property
    def n_el(self) -> int:
        return int(len(self.tets))

    def check(self, where: object = "mesh") -> ModelMesh:
        """InputFileError if the arrays do not fit together."""
        n, m = self.n_nodes, self.n_el
        problems = []
        if self.points.shape != (n, 3) or not np.isfinite(self.points).all():
            problems.append("points must be finite (n_nodes, 3)")
        if self.node_ids.shape != (n,):
            problems.append("node_ids must be (n_nodes,)")
        if self.tets.shape != (m, 4) or (m and (self.tets.min() < 0 or self.tets.max() >= n)):
            problems.append("tets must be (n_el, 4) rows of points")
        for name in ("element_order", "domain"):
            if getattr(self, name).shape != (m,):
                problems.append(f"{name} must be (n_el,)")
        if self.fibres.shape != (m, 3):
            problems.append("fibres must be (n_el, 3)")
        for name in ("surface_nodes", "fixed_nodes"):
            ids = getattr(self, name)
            if ids.ndim != 1 or (ids.size and (ids.min() < 0 or ids.max() >= n)):
                problems.append(f"{name} must be 0-based node ids")
        if problems:
            raise InputFileError(f"{where}: {'; '.join(problems)}")
        return self

    def save(self, path: Path) -> Path:
        return _save_arrays(path, self, _MESH_KEYS)

    @classmethod
    def load(cls, path: Path) -> ModelMesh:
        arrays = _load_arrays(path, _MESH_KEYS, "mesh", f"the model has no {MESH_NPZ} (a model folder from an "
                              "older tonguepipe: run `tonguepipe assign` again)")
        return cls(**arrays).check(path)


_MESH_KEYS = ("points", "node_ids", "tets", "element_order", "domain", "fibres", "surface_nodes", "fixed_nodes")


def _files_of(folder: str | os.PathLike) -> ModelFiles:
    p = Path(folder)
    return ModelFiles(p.parent if p.name == MODEL_JSON else p)


def read_model_json(folder: str | os.PathLike) -> dict:
    """A model folder's ``model.json`` (or the file itself), checked against the contract keys: the whole JSON.

    For readers that hold the description without the model (a reproduction archive keeps ``model.json``
    alone); :meth:`ModelDir.read` is the model itself. InputFileError naming the file and the problem."""
    files = _files_of(folder)
    path = files.model_json
    if not path.is_file():
        raise InputFileError(f"{path}: no {MODEL_JSON} (make one with `tonguepipe assign --out {files.folder}`)")
    try:
        data = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise InputFileError(f"{path}: not valid JSON ({exc})") from exc
    if not isinstance(data, dict):
        raise InputFileError(f"{path}: not a JSON object")
    for key, typ in REQUIRED.items():
        if key not in data:
            raise InputFileError(f"{path}: missing key {key!r}")
        if not isinstance(data[key], typ) or (typ is int and isinstance(data[key], bool)):
            raise InputFileError(f"{path}: key {key!r} must be {typ.__name__}")
    if set(data["control_elements"]) != set(data["controls"]):
        raise InputFileError(f"{path}: control_elements does not name the same controls as controls")
    if not 0 <= data["tip_node"] < data["n_nodes"]:
        raise InputFileError(f"{path}: tip_node {data['tip_node']} is not a node of the mesh")
    return data


@dataclass(frozen=True)
class PalateMesh:
    """The palate of a model with one (``assign --palate``), as its model.feb holds it.

    points (m, 3) mm: the palate's nodes, FEBio ids n_nodes+1..n_nodes+m (the first ``n_face_nodes`` are the
    palate surface's vertices, the rest the layer behind it); tets (k, 4) 0-based rows of ``points``, FEBio
    element ids n_el+1..n_el+k; faces (f, 3) rows of ``points``: the palate's contact surface (normals
    towards the tongue); dorsum (g, 3) 0-based tongue node rows: the tongue's contact surface (boundary
    faces facing the palate, outward normals).
    """

    points: np.ndarray
    tets: np.ndarray
    faces: np.ndarray
    dorsum: np.ndarray

    @property
    def dorsum_nodes(self) -> np.ndarray:
        """Sorted 0-based tongue node rows of the dorsum contact surface."""
        return np.unique(self.dorsum)

    def save(self, path: Path) -> Path:
        return _save_arrays(path, self, _PALATE_KEYS)

    @classmethod
    def load(cls, path: Path) -> PalateMesh:
        return cls(**_load_arrays(path, _PALATE_KEYS, "palate", "the model's palate arrays are missing (run "
                                  "`tonguepipe assign --palate` again)"))


_PALATE_KEYS = ("points", "tets", "faces", "dorsum")


def _save_arrays(path: Path, obj, keys: tuple[str, ...]) -> Path:
    """The arrays ``keys`` of ``obj`` as one compressed .npz, written atomically (the model's mesh, its palate)."""
    buf = io.BytesIO()
    np.savez_compressed(buf, **{k: getattr(obj, k) for k in keys})
    return atomic_write_bytes(path, buf.getvalue())


def _load_arrays(path: Path, keys: tuple[str, ...], what: str, missing: str) -> dict[str, np.ndarray]:
    """The arrays ``keys`` of the .npz at ``path``; InputFileError ``missing`` when there is none, and one naming
    ``what`` and the cause when it cannot be read."""
    try:
        with np.load(path) as z:
            return {k: z[k] for k in keys}
    except FileNotFoundError:
        raise InputFileError(f"{path}: {missing}") from None
    except (OSError, ValueError, KeyError, EOFError) as exc:  # zip errors are OSError/ValueError
        raise InputFileError(f"{path}: unreadable {what} arrays ({type(exc).__name__}: {exc})") from None


@dataclass(frozen=True)
class ModelDir:
    """A model folder, read back from its model.json (validated) — see the module docstring.

    ``info`` is the whole model.json (descriptive keys included); the fields are its contract.
    """

    files: ModelFiles
    scheme: str
    controls: tuple[str, ...]
    domains: tuple[str, ...]
    control_elements: dict
    n_nodes: int
    n_el: int
    mesh_hash: str
    tip_node: int
    hyoid: bool
    fixed_nodes: dict
    shift_per_mm: dict
    info: dict
    #: the muscle controls' law (tonguepipe.assign.schemes.MUSCLE_LAWS); models from before it was a choice
    #: have no key and were written with the default
    muscle_law: str = "trans-iso-mr"

    @property
    def folder(self) -> Path:
        return self.files.folder

    @classmethod
    def read(cls, folder: str | os.PathLike) -> ModelDir:
        """The model folder ``folder`` (or its model.json); InputFileError naming the file and the problem."""
        files = _files_of(folder)
        path = files.model_json
        data = read_model_json(files.folder)
        if not files.model_feb.is_file():
            raise InputFileError(f"{files.model_feb}: the shared model named by {path} is missing")
        controls = tuple(str(c) for c in data["controls"])
        return cls(
            files=files,
            scheme=data["scheme"],
            controls=controls,
            domains=tuple(data.get("domains") or (*controls, "mucosa")),
            control_elements=dict(data["control_elements"]),
            n_nodes=data["n_nodes"],
            n_el=data["n_el"],
            mesh_hash=data["mesh_hash"],
            tip_node=data["tip_node"],
            hyoid=data["hyoid"],
            fixed_nodes=dict(data["fixed_nodes"]),
            shift_per_mm=dict(data.get("shift_per_mm") or {}),
            info=data,
            muscle_law=str(data.get("muscle_law", "trans-iso-mr")),
        )

    @staticmethod
    def write(folder: str | os.PathLike, info: dict, mesh: ModelMesh,
              assignment: dict[str, np.ndarray] | None = None, palate: PalateMesh | None = None) -> ModelDir:
        """Write the model's arrays and text files beside its model.feb, then model.json (last).

        ``info``: the model.json keys (the file-name keys are filled in here); ``mesh``: its
        :class:`ModelMesh`; ``assignment``: per-element arrays in mesh order (assignment.npz).
        """
        files = ModelFiles(Path(folder))
        files.folder.mkdir(parents=True, exist_ok=True)
        mesh.check(files.mesh_npz)
        mesh.save(files.mesh_npz)
        atomic_write_text(files.element_order, "\n".join(map(str, mesh.element_order.tolist())) + "\n")
        atomic_write_text(files.surface_nodes, "\n".join(map(str, mesh.surface_nodes.tolist())) + "\n")
        names = {"surface_nodes_file": SURFACE_NODES, "model_file": MODEL_FEB, "element_order_file": ELEMENT_ORDER,
                 "mesh_file": MESH_NPZ}
        if assignment is not None:
            buf = io.BytesIO()
            np.savez_compressed(buf, **assignment)
            atomic_write_bytes(files.assignment, buf.getvalue())
            names["assignment_file"] = ASSIGNMENT
        if palate is not None:
            palate.save(files.palate)
            names["palate_file"] = PALATE_NPZ
        elif files.palate.exists():
            files.palate.unlink()  # a model re-assigned without its palate
        data = {**info, **names}
        atomic_write_text(files.model_json, json.dumps(data, indent=1, sort_keys=False) + "\n")
        return ModelDir.read(files.folder)

    @property
    def palate(self) -> dict | None:
        """model.json's ``palate`` entry (the contact pair's settings and counts), None without a palate."""
        entry = self.info.get("palate")
        return entry if isinstance(entry, dict) else None

    def palate_mesh(self) -> PalateMesh:
        """The palate arrays (palate.npz) of a model with a palate; InputFileError otherwise."""
        if self.palate is None:
            raise InputFileError(f"{self.files.model_json}: the model has no palate (`tonguepipe assign --palate`)")
        return PalateMesh.load(self.files.palate)

    def mesh(self) -> ModelMesh:
        """The mesh arrays (mesh.npz); InputFileError if missing or not this model's."""
        m = ModelMesh.load(self.files.mesh_npz)
        if (m.n_nodes, m.n_el) != (self.n_nodes, self.n_el):
            raise InputFileError(f"{self.files.mesh_npz}: {m.n_nodes} nodes and {m.n_el} elements, but "
                                 f"{self.files.model_json} says {self.n_nodes} and {self.n_el}")
        return m

    def model_hash(self) -> str:
        """sha256 of model.feb: what a run's id is built on."""
        return sha256_file(self.files.model_feb)


def sha256_file(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        while chunk := fh.read(1 << 20):
            h.update(chunk)
    return h.hexdigest()
