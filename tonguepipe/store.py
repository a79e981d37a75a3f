"""The results store: one HDF5 file per study (docs/INTERFACES.md §5; layout fixed there).

Layout (h5py, readable by MATLAB, pandas and ParaView users):

* attrs ``study``, ``design``, ``scheme``, ``mesh_hash``, ``controls`` (JSON list), ``versions`` (JSON),
  ``n_runs`` and ``completed`` (how many runs have been harvested, ok or failed).
* datasets ``run_id`` (n_runs,) str; ``activations`` (n_runs, n_controls) float64 MPa; ``status``
  (n_runs,) str in {ok, failed, pending}; ``message`` (n_runs,) str; ``counters`` (n_runs, 4) int32
  (time steps, equilibrium iterations, RHS evaluations, reformations); ``wall_time`` (n_runs,) float64 s;
  ``displacements`` (n_runs, n_nodes, 3) float32 at the final time (NaN until harvested); ``points``
  (n_nodes, 3) float64 mm; ``tets`` (n_el, 4) int64 0-based; ``node_ids`` (n_nodes,) int64 FEBio ids;
  ``surface_nodes`` (n_surf,) int64 0-based; optional ``stresses`` (n_runs, n_el, 6) float32.

Why it is written this way (NUMERICS.md §6): the per-run arrays are preallocated with one chunk per run
and the file is flushed after every run, with the ``completed`` counter bumped in the same flush. A
writer killed without a flush leaves an HDF5 file that cannot be opened at all; with the flush every
harvested run survives. A new store is built in a temporary file and moved into place, so a store
either exists whole or not at all.
"""

from __future__ import annotations

import json
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from tonguepipe.errors import StoreError
from tonguepipe.layout.study import StudyDir

STATUSES = ("ok", "failed", "pending")
COUNTER_NAMES = ("time_steps", "iterations", "rhs_evaluations", "reformations")
#: Runs read per block when a node subset is asked for: whole chunks are read and indexed in memory,
#: which NUMERICS.md §6 measured 3-4x faster than h5py's fancy indexing on chunked data.
_READ_BLOCK_BYTES = 64 * 2**20


def _h5py():
    import h5py  # imported lazily: `tonguepipe --help` must stay fast

    return h5py


def store_file(study_or_h5: str | os.PathLike) -> Path:
    """The store's path: an ``.h5`` file as given, a folder's ``results.h5``, or a study name's."""
    from tonguepipe.config import study_path

    p = Path(study_or_h5)
    if p.suffix in (".h5", ".hdf5") or p.is_file():
        return p
    return StudyDir(study_path(p)).store


def default_versions() -> dict[str, str]:
    """Versions of the packages that shape the numbers in a store (recorded in its ``versions`` attr)."""
    import importlib.metadata as md

    out = {}
    for pkg in ("tonguepipe", "numpy", "scipy", "h5py"):
        try:
            out[pkg] = md.version(pkg)
        except md.PackageNotFoundError:
            out[pkg] = "unknown"
    return out


# --------------------------------------------------------------------------------------------- writing


class StoreWriter:
    """An open store that harvested runs are written into, one at a time, each followed by a flush.

    Build a new one with :meth:`create`, reopen an existing one with :meth:`open`.
    """

    def __init__(self, h5file: Any, path: Path):
        self._f = h5file
        self.path = path
        status = self._f["status"].asstr()[...]
        self._status = np.array(status, dtype=object)
        self.completed = int(np.count_nonzero(self._status != "pending"))

    # -- construction
    @classmethod
    def create(
        cls,
        path: str | os.PathLike,
        *,
        study: str,
        design: str,
        scheme: str,
        mesh_hash: str,
        controls: Sequence[str],
        run_id: Sequence[str],
        activations: np.ndarray,
        points: np.ndarray,
        tets: np.ndarray,
        node_ids: np.ndarray | None = None,
        surface_nodes: np.ndarray | None = None,
        with_stresses: bool = False,
        versions: dict[str, str] | None = None,
        extra_attrs: dict[str, Any] | None = None,
    ) -> StoreWriter:
        """Create an empty store (every run ``pending``) atomically and return it open for writing.

        activations: (n_runs, n_controls) MPa; points: (n_nodes, 3) mm; tets: (n_el, 4) 0-based;
        node_ids: (n_nodes,) FEBio ids (default 1..n_nodes); surface_nodes: 0-based ids (default none).
        """
        path = Path(path)
        tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
        try:
            with _h5py().File(tmp, "w") as f:
                _init_layout(
                    f,
                    study=study,
                    design=design,
                    scheme=scheme,
                    mesh_hash=mesh_hash,
                    controls=list(controls),
                    run_id=list(run_id),
                    activations=np.asarray(activations, dtype=np.float64),
                    points=np.asarray(points, dtype=np.float64),
                    tets=np.asarray(tets, dtype=np.int64),
                    node_ids=node_ids,
                    surface_nodes=surface_nodes,
                    with_stresses=with_stresses,
                    versions=versions if versions is not None else default_versions(),
                    extra_attrs=extra_attrs or {},
                )
            os.replace(tmp, path)
        finally:
            if tmp.exists():
                tmp.unlink()
        return cls.open(path)

    @classmethod
    def open(cls, path: str | os.PathLike) -> StoreWriter:
        """Reopen an existing store for writing; :class:`StoreError` if it is missing or unreadable."""
        path = Path(path)
        if not path.is_file():
            raise StoreError(f"{path}: no results store here")
        try:
            f = _h5py().File(path, "r+")
        except OSError as exc:
            raise StoreError(f"{path}: cannot open the results store for writing ({exc})") from exc
        try:
            _check_layout(f, path)
            return cls(f, path)
        except Exception:
            f.close()
            raise

    # -- per-run writes
    @property
    def n_runs(self) -> int:
        return int(self._f.attrs["n_runs"])

    @property
    def run_ids(self) -> list[str]:
        return list(self._f["run_id"].asstr()[...])

    @property
    def status(self) -> np.ndarray:
        """(n_runs,) object array of the statuses as written so far."""
        return self._status.copy()

    @property
    def has_stresses(self) -> bool:
        return "stresses" in self._f

    def write_run(
        self,
        index: int,
        *,
        status: str,
        message: str = "",
        counters: Sequence[int] = (0, 0, 0, 0),
        wall_time: float = float("nan"),
        displacements: np.ndarray | None = None,
        stresses: np.ndarray | None = None,
        flush: bool = True,
    ) -> None:
        """Write run ``index`` (0-based row of the design) and flush, so the run survives a kill.

        displacements: (n_nodes, 3) mm at the final time (required for ``ok``; NaN is kept for failed
        runs). stresses: (n_el, 6) MPa, only if the store was created ``with_stresses``.
        """
        if status not in STATUSES:
            raise StoreError(f"{self.path}: run status {status!r} is not one of {STATUSES}")
        if not 0 <= index < self.n_runs:
            raise StoreError(f"{self.path}: run index {index} outside 0..{self.n_runs - 1}")
        f = self._f
        n_nodes = f["points"].shape[0]
        if displacements is not None:
            u = np.asarray(displacements, dtype=np.float32)
            if u.shape != (n_nodes, 3):
                raise StoreError(
                    f"{self.path}: run {self.run_ids[index]}: displacements {u.shape}, store has ({n_nodes}, 3)"
                )
            f["displacements"][index] = u
        elif status == "ok":
            raise StoreError(f"{self.path}: run {index} marked ok without displacements")
        if stresses is not None and "stresses" in f:
            s = np.asarray(stresses, dtype=np.float32)
            if s.shape != f["stresses"].shape[1:]:
                raise StoreError(f"{self.path}: run {index}: stresses {s.shape}, store has {f['stresses'].shape[1:]}")
            f["stresses"][index] = s
        f["counters"][index] = np.asarray(counters, dtype=np.int32)
        f["wall_time"][index] = float(wall_time)
        f["message"][index] = str(message)
        # The status is written after the arrays it vouches for, and the counter with it.
        f["status"][index] = status
        if self._status[index] == "pending" and status != "pending":
            self.completed += 1
        elif self._status[index] != "pending" and status == "pending":
            self.completed -= 1
        self._status[index] = status
        f.attrs["completed"] = self.completed
        if flush:
            f.flush()

    def set_attr(self, name: str, value: Any) -> None:
        """Set a top-level attribute (JSON-encodes dicts and lists)."""
        self._f.attrs[name] = json.dumps(value) if isinstance(value, dict | list) else value

    def flush(self) -> None:
        self._f.flush()

    def close(self) -> None:
        if self._f:
            self._f.close()
            self._f = None

    def __enter__(self) -> StoreWriter:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def _init_layout(f, *, study, design, scheme, mesh_hash, controls, run_id, activations, points, tets,
                 node_ids, surface_nodes, with_stresses, versions, extra_attrs) -> None:
    """Create every dataset and attribute of a fresh store (all runs pending, arrays NaN)."""
    h5py = _h5py()
    n_runs = len(run_id)
    n_nodes = points.shape[0]
    if activations.shape != (n_runs, len(controls)):
        raise StoreError(f"activations {activations.shape} do not match {n_runs} runs x {len(controls)} controls")
    if points.ndim != 2 or points.shape[1] != 3:
        raise StoreError(f"points must be (n_nodes, 3), got {points.shape}")
    if tets.ndim != 2 or tets.shape[1] != 4:
        raise StoreError(f"tets must be (n_el, 4), got {tets.shape}")
    text = h5py.string_dtype()
    f.attrs.update(
        {
            "study": study,
            "design": design,
            "scheme": scheme,
            "mesh_hash": mesh_hash,
            "controls": json.dumps(list(controls)),
            "versions": json.dumps(versions),
            "n_runs": n_runs,
            "completed": 0,
        }
    )
    for k, v in extra_attrs.items():
        f.attrs[k] = json.dumps(v) if isinstance(v, dict | list) else v
    f.create_dataset("run_id", data=np.array(run_id, dtype=object), dtype=text)
    f.create_dataset("activations", data=activations)
    f.create_dataset("status", data=np.array(["pending"] * n_runs, dtype=object), dtype=text)
    f.create_dataset("message", data=np.array([""] * n_runs, dtype=object), dtype=text)
    f.create_dataset("counters", data=np.zeros((n_runs, 4), np.int32))
    f["counters"].attrs["columns"] = json.dumps(COUNTER_NAMES)
    f.create_dataset("wall_time", data=np.full(n_runs, np.nan))
    # One chunk per run: the layout NUMERICS.md §6 kill-tested; NaN marks runs not harvested.
    f.create_dataset(
        "displacements",
        shape=(n_runs, n_nodes, 3),
        dtype=np.float32,
        chunks=(1, n_nodes, 3) if n_runs else None,
        fillvalue=np.float32(np.nan),
    )
    f["displacements"].attrs["units"] = "mm"
    f.create_dataset("points", data=points)
    f["points"].attrs["units"] = "mm"
    f.create_dataset("tets", data=tets)
    ids = np.arange(1, n_nodes + 1, dtype=np.int64) if node_ids is None else np.asarray(node_ids, np.int64)
    f.create_dataset("node_ids", data=ids)
    surf = np.zeros(0, np.int64) if surface_nodes is None else np.asarray(surface_nodes, np.int64)
    f.create_dataset("surface_nodes", data=surf)
    if with_stresses:
        n_el = tets.shape[0]
        f.create_dataset(
            "stresses",
            shape=(n_runs, n_el, 6),
            dtype=np.float32,
            chunks=(1, n_el, 6) if n_runs else None,
            fillvalue=np.float32(np.nan),
        )


_REQUIRED = ("run_id", "activations", "status", "message", "counters", "wall_time", "displacements",
             "points", "tets", "node_ids", "surface_nodes")
_REQUIRED_ATTRS = ("study", "design", "scheme", "mesh_hash", "controls", "versions", "n_runs", "completed")


def _check_layout(f, path: Path) -> None:
    missing = [k for k in _REQUIRED if k not in f] + [f"attr {k}" for k in _REQUIRED_ATTRS if k not in f.attrs]
    if missing:
        raise StoreError(f"{path}: not a tonguepipe results store (missing {', '.join(missing)})")


def write_results(
    path: str | os.PathLike,
    *,
    study: str,
    controls: Sequence[str],
    run_id: Sequence[str],
    activations: np.ndarray,
    points: np.ndarray,
    tets: np.ndarray,
    displacements: np.ndarray | None = None,
    status: Sequence[str] | None = None,
    message: Sequence[str] | None = None,
    counters: np.ndarray | None = None,
    wall_time: np.ndarray | None = None,
    stresses: np.ndarray | None = None,
    design: str = "",
    scheme: str = "",
    mesh_hash: str = "",
    node_ids: np.ndarray | None = None,
    surface_nodes: np.ndarray | None = None,
    versions: dict[str, str] | None = None,
) -> Path:
    """Build a whole store from arrays in one go (atomic: temp file then rename); returns its path.

    displacements: (n_runs, n_nodes, 3) mm; status defaults to ``ok`` where displacements are given
    (``pending`` otherwise); counters (n_runs, 4); wall_time (n_runs,) s; stresses (n_runs, n_el, 6).
    """
    path = Path(path)
    n_runs = len(run_id)
    if status is None:
        status = ["ok" if displacements is not None else "pending"] * n_runs
    tmp = path.with_name(f".{path.name}.{os.getpid()}.build.h5")
    try:
        with StoreWriter.create(
            tmp,
            study=study,
            design=design,
            scheme=scheme,
            mesh_hash=mesh_hash,
            controls=controls,
            run_id=run_id,
            activations=activations,
            points=points,
            tets=tets,
            node_ids=node_ids,
            surface_nodes=surface_nodes,
            with_stresses=stresses is not None,
            versions=versions,
        ) as w:
            for i in range(n_runs):
                w.write_run(
                    i,
                    status=status[i],
                    message="" if message is None else message[i],
                    counters=(0, 0, 0, 0) if counters is None else counters[i],
                    wall_time=float("nan") if wall_time is None else float(wall_time[i]),
                    displacements=None if displacements is None else displacements[i],
                    stresses=None if stresses is None else stresses[i],
                    flush=False,
                )
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
    return path


# --------------------------------------------------------------------------------------------- reading


class Results:
    """A results store opened for reading. Small arrays are loaded at once; displacements on demand.

    Attributes: ``study``, ``design``, ``scheme``, ``mesh_hash``, ``controls`` (list), ``run_id`` (list),
    ``activations`` (n_runs, n_controls) MPa, ``status`` (n_runs,) str, ``ok`` (n_runs,) bool,
    ``message``, ``counters`` (n_runs, 4), ``wall_time`` (n_runs,) s, ``points`` (n_nodes, 3) mm,
    ``tets`` (n_el, 4), ``node_ids``, ``surface_nodes``, ``completed``, ``attrs`` (dict, JSON decoded).
    A design may repeat a pattern: its rows then share a run id (and a run folder).
    """

    def __init__(self, path: str | os.PathLike):
        self.path = Path(path)
        if not self.path.is_file():
            raise StoreError(f"{self.path}: no results store here (run `tonguepipe harvest` first)")
        try:
            self._f = _h5py().File(self.path, "r")
        except OSError as exc:
            raise StoreError(f"{self.path}: cannot read the results store ({exc}); rebuild it with "
                             "`tonguepipe harvest --rebuild`") from exc
        try:
            _check_layout(self._f, self.path)
            self._load_small()
        except Exception:
            self._f.close()
            raise

    def _load_small(self) -> None:
        f = self._f
        self.attrs = {k: _decode_attr(v) for k, v in f.attrs.items()}
        self.study = str(self.attrs["study"])
        self.design = str(self.attrs["design"])
        self.scheme = str(self.attrs["scheme"])
        self.mesh_hash = str(self.attrs["mesh_hash"])
        self.controls = list(self.attrs["controls"])
        self.completed = int(self.attrs["completed"])
        self.run_id = list(f["run_id"].asstr()[...])
        self.activations = f["activations"][...]
        self.status = np.array(f["status"].asstr()[...], dtype=str)
        self.message = np.array(f["message"].asstr()[...], dtype=str)
        self.counters = f["counters"][...]
        self.wall_time = f["wall_time"][...]
        self.points = f["points"][...]
        self.tets = f["tets"][...]
        self.node_ids = f["node_ids"][...]
        self.surface_nodes = f["surface_nodes"][...]

    @property
    def ok(self) -> np.ndarray:
        """(n_runs,) bool: runs harvested with a normal termination."""
        return self.status == "ok"

    @property
    def n_runs(self) -> int:
        return len(self.run_id)

    @property
    def n_nodes(self) -> int:
        return int(self.points.shape[0])

    @property
    def has_stresses(self) -> bool:
        return "stresses" in self._f

    def run_index(self, runs: Any = None) -> np.ndarray:
        """Sorted-as-given 0-based row indices for ``runs``: None (all), a bool mask, ints or run ids."""
        if runs is None:
            return np.arange(self.n_runs)
        if isinstance(runs, slice):
            return np.arange(self.n_runs)[runs]
        arr = np.asarray(runs)
        if arr.dtype == bool:
            if arr.shape != (self.n_runs,):
                raise StoreError(f"{self.path}: run mask of shape {arr.shape}, store has {self.n_runs} runs")
            return np.flatnonzero(arr)
        if arr.dtype.kind in "USO":
            lookup = {r: i for i, r in enumerate(self.run_id)}
            try:
                return np.array([lookup[str(r)] for r in np.atleast_1d(arr)], dtype=np.int64)
            except KeyError as exc:
                raise StoreError(f"{self.path}: no run {exc.args[0]!r} in the store") from None
        idx = np.atleast_1d(arr).astype(np.int64)
        if idx.size and (idx.min() < -self.n_runs or idx.max() >= self.n_runs):
            raise StoreError(f"{self.path}: run index out of range 0..{self.n_runs - 1}")
        return idx % max(self.n_runs, 1)

    def displacements(self, runs: Any = None, nodes: Any = None) -> np.ndarray:
        """Final displacements, float32 mm, shape (len(runs), len(nodes), 3) (all runs / nodes if None).

        Reads whole per-run chunks in blocks and indexes nodes in memory (fast on the chunked layout).
        """
        return self._read_per_run("displacements", runs, nodes)

    def stresses(self, runs: Any = None, elements: Any = None) -> np.ndarray:
        """Final element Cauchy stresses (len(runs), len(elements), 6) float32 MPa, if the store has them."""
        if not self.has_stresses:
            raise StoreError(f"{self.path}: this store holds no stresses")
        return self._read_per_run("stresses", runs, elements)

    def _read_per_run(self, name: str, runs: Any, items: Any) -> np.ndarray:
        ds = self._f[name]
        idx = self.run_index(runs)
        sel = slice(None) if items is None else np.asarray(items, dtype=np.int64)
        n_items = ds.shape[1] if items is None else len(sel)
        out = np.empty((len(idx), n_items, ds.shape[2]), dtype=np.float32)
        if len(idx) == 0:
            return out
        per_run = ds.shape[1] * ds.shape[2] * 4
        block = max(1, _READ_BLOCK_BYTES // max(per_run, 1))
        order = np.argsort(idx, kind="stable")
        sorted_idx = idx[order]
        for start in range(0, len(idx), block):
            part = sorted_idx[start : start + block]
            lo, hi = int(part[0]), int(part[-1]) + 1
            if hi - lo <= 2 * len(part):
                chunk = ds[lo:hi]
                data = chunk[part - lo]
            else:
                data = ds[np.unique(part)]
                data = data[np.searchsorted(np.unique(part), part)]
            out[order[start : start + block]] = data[:, sel, :]
        return out

    def close(self) -> None:
        if getattr(self, "_f", None):
            self._f.close()
            self._f = None

    def __enter__(self) -> Results:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __repr__(self) -> str:
        n_ok = int(self.ok.sum())
        return (f"Results({self.study!r}, design={self.design!r}, runs={self.n_runs}, ok={n_ok}, "
                f"nodes={self.n_nodes}, controls={self.controls})")


def _decode_attr(value: Any) -> Any:
    if isinstance(value, bytes):
        value = value.decode()
    if isinstance(value, str) and value[:1] in "[{":
        try:
            return json.loads(value)
        except json.JSONDecodeError:
            return value
    if isinstance(value, np.generic):
        return value.item()
    return value


def open_results(study_or_h5: str | os.PathLike) -> Results:
    """Open a study's results store for reading: a study name, a study folder or an ``.h5`` path."""
    return Results(store_file(study_or_h5))
