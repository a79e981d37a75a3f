"""The results store: one HDF5 file per study (docs/INTERFACES.md §5; layout fixed there).

Layout (``layout`` attribute "tonguepipe results store 5"; netCDF-4 conventions, so h5py, xarray
(``engine="h5netcdf"``) and MATLAB's ``h5read`` all see named dimensions; docs/studies.md shows each):

* **One numbering of nodes and elements: the 0-based row.** The ``node`` and ``element`` dimensions hold
  0..n-1, the rows of ``points`` / ``tets`` and of the per-run arrays, which is also what every index array
  holds (``tets``, ``surface_node``, ``fixed_node``, ``vm_peak_element``, model.json's ``tip_node``), so
  ``sel(node=tip_node)`` in xarray is the tip. FEBio's 1-based ids are the separate coordinates ``febio_id``
  (node) and ``febio_element_id`` (element). Every index array says what it indexes in its attributes
  ``index_of`` (the dimension, or what else it numbers) and ``index_base`` (0 or 1). Stores of layouts 1-3
  held FEBio's ids on the node and element axes; opening one is a :class:`StoreOldNumbering` error naming
  the command that rebuilds it, never an answer with shifted nodes.
* dimensions, each an HDF5 dimension scale holding its coordinate: ``run`` (run ids), ``control``
  (control names), ``node`` (0-based rows), ``xyz``, ``element`` (0-based rows), ``corner`` (0-3),
  ``counter`` (counter names), ``surface_node`` (0-based node rows of the boundary), ``fixed_node``
  (0-based node rows of the model's ``fixed`` set, the clamped attachment nodes), ``component``
  (stress components xx yy zz xy yz xz; stores with stresses).
* per run: ``activations`` (run, control) float64 MPa; ``status`` (run) in {ok, failed, pending};
  ``message`` (run) UTF-8 (:data:`MESSAGE_BYTES`); ``done_stamp`` (run), the fingerprint of the
  done.json each row was harvested from; ``solve_path`` (run) the solution path that produced it (exact,
  fast, family, fast-fallback, exact-fallback, fixed-step; absent in older stores); ``counters`` (run, counter) int32;
  ``wall_time`` (run) s;
  ``displacements`` (run, node, xyz) float32 mm at the final time (NaN until harvested); optional
  ``stresses`` (run, element, component) float32 MPa.
* per run, in the stores of studies whose model has a palate (``assign --palate``, issue 31; a store
  without them reads as before): ``contact_area`` (run) float64 mm² and ``contact_pressure_peak`` (run)
  float64 MPa of the tongue-palate contact at the final time, ``contact_pressure`` (run, surface_node)
  float32 MPa, the contact pressure at each boundary node (the area-weighted mean of its dorsum facets'
  pressures; 0 off the dorsum), with ``contact_pressure_checksum`` (run); the 0-based surface rows of the
  dorsum contact surface are ``contact_surface_node`` (a mask over ``surface_node``).
* per run, the solid-mechanics diagnostics of the final state, computed at harvest
  (:func:`tonguepipe.deformation.diagnose`; names, long names and units from
  :data:`tonguepipe.deformation.DIAGNOSTICS`), each (run) float64, NaN until harvested ok: ``j_min``,
  ``j_max``, ``j_min_free``, ``j_max_free`` (J = det F; *free*: elements that touch no fixed node),
  ``volume_change`` (whole mesh, fraction), ``vm_peak`` MPa (away from the clamps; NaN without stresses),
  ``vm_peak_element`` int64 (its 0-based row in element, -1 if none), ``vm_peak_clamped`` MPa.
* the model: ``febio_id`` (node) int64 and ``febio_element_id`` (element) int64, FEBio's ids;
  ``points`` (node, xyz) float64 mm; ``tets`` (element, corner) int64, 0-based rows of node;
  ``element_label`` (element) the element's domain (the control driving it, or mucosa); ``fibres``
  (element, xyz) unit fibre directions; ``element_order`` (element), each element's index in the mesh.
  Elements are in FEBio's order (grouped by domain, as model.feb and the logs number them), the map to
  the mesh's order (assignment.npz, mesh files) stored beside them.
* attributes ``layout``, ``study``, ``design``, ``scheme``, ``mesh_hash``, ``versions`` (JSON), ``n_runs``,
  ``options`` (JSON); every dataset has ``long_name`` and, where it has one, ``units``.
* checksums (issue 26): ``checksum`` (run) of each harvested row's small values (run id, activations,
  status, message, stamp, path, counters, wall time, diagnostics), ``displacements_checksum`` (run) and
  ``stresses_checksum`` (run) of its arrays, 16 hex digits of blake2b each ("" while pending), and the
  attribute ``model_checksum`` over every dataset that is not per run (the mesh, the run ids, ...) and the
  other attributes. A reader refuses a store whose model or a row's small values do not match
  (:class:`StoreDamaged`, at open) and a row whose arrays do not (when they are read); harvest verifies every
  row and rebuilds a damaged one from its run folder; ``study status --verify-store`` verifies them all.

Why it is written this way (docs/design/numerics.md §6): a kill must not damage what is written. Every dataset gets
its whole space when the store is created (the per-run arrays one chunk per run, allocated early and
filled with NaN; strings fixed-length, never on HDF5's heap), and no attribute changes afterwards, so
writing a run touches only that run's raw data: a writer killed at any moment leaves a file whose
metadata is intact, and a flush after every run keeps each harvested run. A store is created in a
temporary file and moved into place, so it exists whole or not at all. A file that is not a whole store
(a copy cut short, a disk that filled up) is reported as :class:`StoreDamaged` (``harvest`` rebuilds it
from the run folders); a store another process holds open is :class:`~tonguepipe.errors.BusyError`.
"""

from __future__ import annotations

import contextlib
import fcntl
import hashlib
import json
import os
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from tonguepipe.atomic import atomic_path
from tonguepipe.deformation import DIAGNOSTICS, Diagnostics
from tonguepipe.errors import BusyError, StoreError
from tonguepipe.layout.study import StudyDir

STATUSES = ("ok", "failed", "pending")
STATUS_BYTES = 8
#: Bytes (UTF-8) kept of a run's message; longer messages are cut at a character boundary.
MESSAGE_BYTES = 240
#: the solution path of a run (done.json "path": exact, fast, family, fast-fallback, exact-fallback, fixed-step)
PATH_BYTES = 16
STAMP_BYTES = 16
DIGEST_BYTES = 16
COUNTER_NAMES = ("time_steps", "iterations", "rhs_evaluations", "reformations")
#: Runs read per block when a node subset is asked for: whole chunks are read and indexed in memory,
#: which docs/design/numerics.md §6 measured faster than h5py's fancy indexing on chunked data when the
#: file is cached (2.9 s against 7.6 s for all runs of 12,000 nodes; alike from disk).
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


class StoreDamaged(StoreError):
    """The file is there but is not a whole results store (cut short, overwritten, a disk that filled up)."""


class StoreOldNumbering(StoreDamaged):
    """A store of layout 1-3, whose node and element axes hold FEBio's 1-based ids: harvest rebuilds it."""


def _is_lock_error(exc: OSError) -> bool:
    return isinstance(exc, BlockingIOError) or "unable to lock file" in str(exc)


def _busy(path: Path) -> BusyError:
    """The store is locked by another process: name the study's writer if one holds the study lock."""
    from tonguepipe import locks

    lock = StudyDir(path.parent).lock
    who = ""
    if lock.is_file() and not locks.held_here(lock):
        fd = os.open(lock, os.O_RDONLY | os.O_CLOEXEC)
        try:
            fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)
        except BlockingIOError:
            who = locks.holder(lock)
        finally:
            os.close(fd)
    if who:
        return BusyError(f"{path}: the results store is being written: held by {who}; retry when it is done")
    return BusyError(f"{path}: the results store is open in another process (a reader such as "
                     "`tonguepipe analyse`, or h5py/MATLAB); close it and retry")


def open_h5(path: Path, mode: str, *, locking: bool = True):
    """h5py.File(path, mode) with the two failures told apart: BusyError (locked), StoreDamaged (unreadable).
    ``locking=False``: without HDF5's file lock (for the one process that holds the file locked itself)."""
    try:
        return _h5py().File(path, mode) if locking else _h5py().File(path, mode, locking=False)
    except OSError as exc:
        if _is_lock_error(exc):
            raise _busy(path) from None
        if isinstance(exc, FileNotFoundError):
            raise StoreError(f"{path}: no results store here (run `tonguepipe harvest` first)") from None
        raise StoreDamaged(f"{path}: cannot read the results store ({exc}); `tonguepipe harvest` rebuilds it "
                           "from the run folders") from None


@contextlib.contextmanager
def _writing(path: Path):
    """HDF5's write failures as the errors they are: an OSError with its errno (a full disk: ENOSPC, which
    h5py reports as RuntimeError or OSError with 'errno = 28' in the text), else StoreError."""
    try:
        yield
    except (OSError, RuntimeError) as exc:
        if isinstance(exc, OSError) and exc.errno and not isinstance(exc, BlockingIOError):
            raise
        m = re.search(r"errno = (\d+)", str(exc))
        if m and int(m.group(1)):
            code = int(m.group(1))
            raise OSError(code, os.strerror(code), str(path)) from None
        raise StoreError(f"{path}: cannot write the results store ({type(exc).__name__}: {exc})") from None


def _build_in_child(tmp: Path, build) -> None:
    """Write a new HDF5 file ``tmp`` with ``build(h5file)`` in a forked child process.

    Why: HDF5 that runs out of disk space while it creates a file leaves its objects in a state in which
    freeing them later crashes the process (a segfault at exit, issue 26). In a child, the crash stays there:
    the parent gets the child's one-line reason (OSError with its errno, else StoreError) through a pipe.
    """
    if not hasattr(os, "fork"):  # no fork (not POSIX): build here
        with _writing(tmp), _h5py().File(tmp, "w") as f:
            build(f)
        return
    _h5py()
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: build, report, and leave without running any cleanup
        code = 0
        try:
            os.close(r)
            with _writing(tmp), _h5py().File(tmp, "w") as f:
                build(f)
        except BaseException as exc:  # everything is reported to the parent
            code = 1
            errno_ = exc.errno if isinstance(exc, OSError) and exc.errno else 0
            os.write(w, json.dumps({"errno": errno_, "message": f"{type(exc).__name__}: {exc}"[:2000]}).encode())
        finally:
            os._exit(code)
    os.close(w)
    with os.fdopen(r, "rb") as fh:
        report = fh.read()
    _, status = os.waitpid(pid, 0)
    if os.waitstatus_to_exitcode(status) == 0 and not report:
        return
    try:
        why = json.loads(report.decode()) if report else {}
    except (UnicodeDecodeError, json.JSONDecodeError):
        why = {}
    if why.get("errno"):
        raise OSError(why["errno"], os.strerror(why["errno"]), str(tmp))
    raise StoreError(f"{tmp}: cannot write the results store ({why.get('message') or 'the writer crashed'})")


def _text(values, nbytes: int) -> np.ndarray:
    """Strings -> fixed-length UTF-8 bytes (each cut to ``nbytes`` at a character boundary)."""
    out = [str(v).encode("utf-8")[:nbytes].decode("utf-8", "ignore").encode("utf-8") for v in values]
    return np.array(out, dtype=f"S{nbytes}")


def _strings(ds) -> np.ndarray:
    return np.array([b.decode("utf-8", "replace") for b in ds[...]], dtype=str)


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



# --------------------------------------------------------------------------------------------- records
# What a store is made from and what a row holds, each a frozen value checked once when it is made (as
# tonguepipe.dispatch.settings checks a run's settings): a bad shape is a StoreError before any file exists.


@dataclass(frozen=True, eq=False)
class StoreRuns:
    """The study a store is made for: its name, design, control scheme, the controls and, per run (in design
    order), its id and activations (n_runs, n_controls) MPa."""

    study: str
    controls: Sequence[str]
    run_id: Sequence[str]
    activations: np.ndarray
    design: str = ""
    scheme: str = ""

    def __post_init__(self) -> None:
        object.__setattr__(self, "controls", [str(c) for c in self.controls])
        object.__setattr__(self, "run_id", list(self.run_id))
        a = np.asarray(self.activations, dtype=np.float64)
        object.__setattr__(self, "activations", a)
        if a.shape != (len(self.run_id), len(self.controls)):
            raise StoreError(f"activations {a.shape} do not match {len(self.run_id)} runs x {len(self.controls)} "
                             "controls")


@dataclass(frozen=True, eq=False)
class StoreElements:
    """Per element, in the store's (FEBio's) element order: its domain (``label``), unit fibre direction
    (n_el, 3), index in the mesh (``order``) and FEBio id (``ids``); None: "", 0, the row, row + 1."""

    label: Sequence[str] | None = None
    fibres: np.ndarray | None = None
    order: np.ndarray | None = None
    ids: np.ndarray | None = None

    def filled(self, n_el: int) -> tuple[list[str], np.ndarray, np.ndarray, np.ndarray]:
        """(labels, fibres, order, ids) for ``n_el`` elements, the defaults filled in; StoreError unless each
        has one row per element."""
        labels = [""] * n_el if self.label is None else [str(x) for x in self.label]
        fib = np.zeros((n_el, 3)) if self.fibres is None else np.asarray(self.fibres, np.float64)
        order = np.arange(n_el, dtype=np.int64) if self.order is None else np.asarray(self.order, np.int64)
        eids = np.arange(1, n_el + 1, dtype=np.int64) if self.ids is None else np.asarray(self.ids, np.int64)
        if len(labels) != n_el or fib.shape != (n_el, 3) or order.shape != (n_el,) or eids.shape != (n_el,):
            raise StoreError(f"element labels, fibres, order and ids must each have one row per element ({n_el})")
        return labels, fib, order, eids


@dataclass(frozen=True, eq=False)
class StoreMesh:
    """The model a store's runs share: points (n_nodes, 3) mm, tets (n_el, 4) 0-based, the mesh's hash, FEBio's
    node ids (None: 1..n_nodes), the 0-based boundary and fixed (clamped) nodes (None: none), the 0-based nodes
    of the dorsum contact surface for a study with a palate (the contact datasets; None: no contact), and the
    per-element data (:class:`StoreElements`)."""

    points: np.ndarray
    tets: np.ndarray
    mesh_hash: str = ""
    node_ids: np.ndarray | None = None
    surface_nodes: np.ndarray | None = None
    fixed_nodes: np.ndarray | None = None
    contact_nodes: np.ndarray | None = None
    elements: StoreElements = field(default_factory=StoreElements)

    def __post_init__(self) -> None:
        points, tets = np.asarray(self.points, dtype=np.float64), np.asarray(self.tets, dtype=np.int64)
        object.__setattr__(self, "points", points)
        object.__setattr__(self, "tets", tets)
        if points.ndim != 2 or points.shape[1] != 3:
            raise StoreError(f"points must be (n_nodes, 3), got {points.shape}")
        if tets.ndim != 2 or tets.shape[1] != 4:
            raise StoreError(f"tets must be (n_el, 4), got {tets.shape}")
        n_nodes = points.shape[0]
        fixed = self.fixed
        if fixed.ndim != 1 or (fixed.size and (fixed.min() < 0 or fixed.max() >= n_nodes)):
            raise StoreError(f"fixed_nodes must be 0-based rows of the {n_nodes} nodes")
        self.elements.filled(tets.shape[0])
        if self.febio_ids.shape != (n_nodes,):
            raise StoreError(f"node_ids must be (n_nodes,) = ({n_nodes},), got {self.febio_ids.shape}")

    @property
    def febio_ids(self) -> np.ndarray:
        n = self.points.shape[0]
        return np.arange(1, n + 1, dtype=np.int64) if self.node_ids is None else np.asarray(self.node_ids, np.int64)

    @property
    def surface(self) -> np.ndarray:
        return np.zeros(0, np.int64) if self.surface_nodes is None else np.asarray(self.surface_nodes, np.int64)

    @property
    def fixed(self) -> np.ndarray:
        return np.zeros(0, np.int64) if self.fixed_nodes is None else np.asarray(self.fixed_nodes, np.int64)


@dataclass(frozen=True)
class RunRow:
    """A run's small values as a store row holds them: status (ok, failed, pending), message, the solver
    counters, wall time s, the :class:`~tonguepipe.deformation.Diagnostics` (None: NaN / -1), the fingerprint
    of the done.json it comes from (``stamp``, see RunDir.done_stamp) and the solution path that produced it
    (done.json's ``path``; stores written before it existed keep none)."""

    status: str
    message: str = ""
    counters: Sequence[int] = (0, 0, 0, 0)
    wall_time: float = float("nan")
    diagnostics: Diagnostics | None = None
    stamp: str = ""
    path: str = ""

    def __post_init__(self) -> None:
        if self.status not in STATUSES:
            raise StoreError(f"run status {self.status!r} is not one of {STATUSES}")


@dataclass(frozen=True, eq=False)
class RunArrays:
    """A run's arrays at the final time: displacements (n_nodes, 3) mm (required for an ok row; NaN is written
    without), stresses (n_el, 6) MPa (a store made with stresses; NaN without) and, in a store with contact,
    ``contact`` = {"area": mm², "peak": MPa, "pressure": (n_surface,) MPa} (NaN without)."""

    displacements: np.ndarray | None = None
    stresses: np.ndarray | None = None
    contact: dict | None = None


@dataclass(frozen=True, eq=False)
class StoreResults:
    """Every run's values at once, one entry per run (for :func:`write_results`): displacements
    (n_runs, n_nodes, 3) mm, status (default ``ok`` where displacements are given, ``pending`` otherwise),
    message, counters (n_runs, 4), wall_time (n_runs,) s, stresses (n_runs, n_el, 6) MPa and diagnostics (a
    :class:`~tonguepipe.deformation.Diagnostics` or None per run)."""

    displacements: np.ndarray | None = None
    status: Sequence[str] | None = None
    message: Sequence[str] | None = None
    counters: np.ndarray | None = None
    wall_time: np.ndarray | None = None
    stresses: np.ndarray | None = None
    diagnostics: Sequence[Diagnostics | None] | None = None

    def row(self, i: int) -> tuple[RunRow, RunArrays]:
        """Run ``i``'s row and arrays."""
        given = self.displacements is not None
        status = self.status[i] if self.status is not None else ("ok" if given else "pending")
        row = RunRow(status, message="" if self.message is None else self.message[i],
                     counters=(0, 0, 0, 0) if self.counters is None else self.counters[i],
                     wall_time=float("nan") if self.wall_time is None else float(self.wall_time[i]),
                     diagnostics=None if self.diagnostics is None else self.diagnostics[i])
        return row, RunArrays(None if self.displacements is None else self.displacements[i],
                              None if self.stresses is None else self.stresses[i])


# --------------------------------------------------------------------------------------------- writing


def _whole(name: str, doc: str) -> property:
    """A property that reads the whole dataset ``name`` of the open store."""
    return property(lambda self: self._f[name][...], doc=doc)


class _OpenStore:
    """What the writer and the reader of an open store (``self._f``) both say about the file."""

    _f: Any

    @property
    def has_stresses(self) -> bool:
        """Whether the store holds each run's element stresses (a study created with them)."""
        return "stresses" in self._f

    @property
    def has_contact(self) -> bool:
        """Whether the store holds tongue-palate contact results (a study whose model has a palate)."""
        return "contact_pressure" in self._f


class StoreWriter(_OpenStore):
    """An open store that harvested runs are written into, one at a time, each followed by a flush.

    Build a new one with :meth:`create`, reopen an existing one with :meth:`open`.
    """

    def __init__(self, h5file: Any, path: Path):
        self._f = h5file
        self.path = path
        self._status = np.array(_strings(self._f["status"]), dtype=object)
        self._stamps = np.array(_strings(self._f["done_stamp"]), dtype=object)
        self.completed = int(np.count_nonzero(self._status != "pending"))
        self._fixed: dict | None = None  # run ids and activations, read once for the row checksums

    # -- construction
    @classmethod
    def create(cls, path: str | os.PathLike, runs: StoreRuns, mesh: StoreMesh, *, with_stresses: bool = False,
               versions: dict[str, str] | None = None, extra_attrs: dict[str, Any] | None = None) -> StoreWriter:
        """Create an empty store (every run ``pending``) of ``runs`` on ``mesh`` atomically and return it open
        for writing; ``with_stresses``: with the per-run stresses; ``versions``: the packages recorded (default
        :func:`default_versions`); ``extra_attrs``: more root attributes (dicts and lists as JSON)."""
        path = Path(path)
        versions = versions if versions is not None else default_versions()

        def build(f) -> None:
            _init_layout(f, runs, mesh, with_stresses=with_stresses, versions=versions,
                         extra_attrs=extra_attrs or {})

        with atomic_path(path) as tmp:
            _build_in_child(tmp, build)
        return cls.open(path)

    @classmethod
    def open(cls, path: str | os.PathLike) -> StoreWriter:
        """Reopen an existing store for writing; :class:`StoreError` if it is missing or unreadable."""
        path = Path(path)
        if not path.is_file():
            raise StoreError(f"{path}: no results store here")
        f = open_h5(path, "r+")
        try:
            _check_layout(f, path)
            return cls(f, path)
        except StoreError:
            f.close()
            raise
        except Exception as exc:  # h5py raises many kinds on a damaged file: all mean the same
            f.close()
            raise StoreDamaged(f"{path}: damaged results store ({type(exc).__name__}: {exc})") from None

    # -- per-run writes
    @property
    def n_runs(self) -> int:
        return int(self._f.attrs["n_runs"])

    @property
    def run_ids(self) -> list[str]:
        return list(_strings(self._f["run"]))

    @property
    def status(self) -> np.ndarray:
        """(n_runs,) object array of the statuses as written so far."""
        return self._status.copy()

    @property
    def stamps(self) -> np.ndarray:
        """(n_runs,) object array: the done.json fingerprint each row was harvested from ("" = none)."""
        return self._stamps.copy()

    @property
    def n_el(self) -> int:
        return int(self._f["tets"].shape[0])

    node_ids = _whole("febio_id", "(n_nodes,) FEBio's node ids, row by row (the ``febio_id`` coordinate).")
    points = _whole("points", "(n_nodes, 3) reference coordinates, mm.")
    tets = _whole("tets", "(n_el, 4) connectivity, 0-based node rows.")
    fixed_nodes = _whole("fixed_node", "0-based rows of the fixed (clamped) nodes.")
    surface_nodes = _whole("surface_node", "0-based rows of the boundary nodes.")

    def write_run(self, index: int, row: RunRow, arrays: RunArrays | None = None, *, flush: bool = True) -> None:
        """Write run ``index`` (0-based row of the design): its small values ``row`` and its ``arrays`` (None:
        none, NaN written), and flush, so the run survives a kill."""
        if not 0 <= index < self.n_runs:
            raise StoreError(f"{self.path}: run index {index} outside 0..{self.n_runs - 1}")
        with _writing(self.path):
            self._write_run(index, row, arrays or RunArrays(), flush)

    def _write_run(self, index: int, row: RunRow, arrays: RunArrays, flush: bool) -> None:
        f = self._f
        status = row.status
        small_contact = self._contact_row(index, arrays.contact)
        n_nodes = f["points"].shape[0]
        if arrays.displacements is not None:
            u = np.asarray(arrays.displacements, dtype=np.float32)
            if u.shape != (n_nodes, 3):
                raise StoreError(
                    f"{self.path}: run {self.run_ids[index]}: displacements {u.shape}, store has ({n_nodes}, 3)"
                )
        elif status == "ok":
            raise StoreError(f"{self.path}: run {index} marked ok without displacements")
        else:
            u = np.full((n_nodes, 3), np.nan, np.float32)  # a redone run's old values must not linger
        if "stresses" in f:
            s = np.full(f["stresses"].shape[1:], np.nan, np.float32) if arrays.stresses is None else \
                np.asarray(arrays.stresses, dtype=np.float32)
            if s.shape != f["stresses"].shape[1:]:
                raise StoreError(f"{self.path}: run {index}: stresses {s.shape}, store has {f['stresses'].shape[1:]}")
        # The status and the stamp vouch for the arrays: they are written after them, in a flush of their
        # own, and a row being rewritten is first made pending. A kill between any two steps leaves the
        # row pending or whole, never an old verdict over new (or half-written) arrays.
        if flush and self._status[index] != "pending":
            f["status"][index] = _text(["pending"], STATUS_BYTES)[0]
            f.flush()
        f["displacements"][index] = u
        if "stresses" in f:
            f["stresses"][index] = s
        if small_contact is not None:
            area, peak, pc = small_contact
            f["contact_pressure"][index] = pc
            f["contact_area"][index], f["contact_pressure_peak"][index] = area, peak
            f["contact_pressure_checksum"][index] = _text([_digest(pc)], DIGEST_BYTES)[0]
        f["counters"][index] = np.asarray(row.counters, dtype=np.int32)
        f["wall_time"][index] = float(row.wall_time)
        for name, _, _ in DIAGNOSTICS:
            f[name][index] = _NO_DIAGNOSTICS[name] if row.diagnostics is None else getattr(row.diagnostics, name)
        f["message"][index] = _text([row.message], MESSAGE_BYTES)[0]
        if "solve_path" in f:
            f["solve_path"][index] = _text([row.path], PATH_BYTES)[0]
        f["displacements_checksum"][index] = _text([_digest(u)], DIGEST_BYTES)[0]
        if "stresses" in f:
            f["stresses_checksum"][index] = _text([_digest(s)], DIGEST_BYTES)[0]
        f["checksum"][index] = _text([self._digest_of(index, row, small_contact)], DIGEST_BYTES)[0]
        if flush:
            f.flush()
        f["done_stamp"][index] = _text([row.stamp], STAMP_BYTES)[0]
        f["status"][index] = _text([status], STATUS_BYTES)[0]
        self.completed += (status != "pending") - (self._status[index] != "pending")
        self._status[index] = status
        self._stamps[index] = row.stamp
        if flush:
            f.flush()

    def _contact_row(self, index: int, contact: dict | None):
        """(area, peak, pressure (n_surface,) float32) to write in a store with contact (NaN without one), or
        None in a store without; StoreError on a pressure row of the wrong length."""
        f = self._f
        if "contact_pressure" not in f:
            return None
        n = f["contact_pressure"].shape[1]
        if contact is None:
            return float("nan"), float("nan"), np.full(n, np.nan, np.float32)
        pc = np.asarray(contact["pressure"], np.float32).reshape(-1)
        if pc.shape != (n,):
            raise StoreError(f"{self.path}: run {index}: {pc.shape[0]} contact pressures, store has {n} surface nodes")
        return float(contact["area"]), float(contact["peak"]), pc

    def _digest_of(self, index: int, row: RunRow, small_contact=None) -> str:
        """The row checksum of the values being written, from memory, byte for byte what damaged_rows reads
        back (a read-back of each small dataset costs ~1 ms a run)."""
        f = self._f
        if self._fixed is None:
            self._fixed = {"run": f["run"][...], "activations": f["activations"][...]}
        fixed = {k: v[index:index + 1] for k, v in self._fixed.items()}
        cols = {"run": fixed["run"], "activations": fixed["activations"],
                "status": _text([row.status], STATUS_BYTES), "done_stamp": _text([row.stamp], STAMP_BYTES),
                "message": _text([row.message], MESSAGE_BYTES),
                "counters": np.asarray(row.counters, dtype=np.int32).reshape(1, -1),
                "wall_time": np.array([float(row.wall_time)], dtype=np.float64)}
        for name, _, _ in DIAGNOSTICS:
            value = _NO_DIAGNOSTICS[name] if row.diagnostics is None else getattr(row.diagnostics, name)
            cols[name] = np.array([value], dtype=f[name].dtype)
        if "solve_path" in f:
            cols["solve_path"] = _text([row.path], PATH_BYTES)
        if small_contact is not None:
            cols["contact_area"] = np.array([small_contact[0]], np.float64)
            cols["contact_pressure_peak"] = np.array([small_contact[1]], np.float64)
        return _row_digest(cols, 0)

    def flush(self) -> None:
        with _writing(self.path):
            self._f.flush()

    def damaged_rows(self) -> dict[int, str]:
        """Every harvested row whose values or arrays do not match their checksums: {row: why}."""
        return damaged_rows(self._f)

    def close(self) -> None:
        f, self._f = self._f, None
        if f:
            with _writing(self.path):
                f.close()

    def __enter__(self) -> StoreWriter:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


#: The layout written here (root attribute ``layout``); a store with another one is rebuilt by harvest.
#: 3: the per-run diagnostics and the fixed_node dimension (issue 12). 4: node and element axes are 0-based
#: rows, FEBio's ids the coordinates febio_id and febio_element_id, index arrays say what they index (issue 27).
#: 5: per-row checksums and the model checksum (issue 26).
LAYOUT = "tonguepipe results store 5"
#: The layouts whose node and element axes held FEBio's 1-based ids.
FEBIO_ID_LAYOUTS = ("tonguepipe results store 1", "tonguepipe results store 2", "tonguepipe results store 3")
#: What a row without diagnostics holds (a pending or failed run): NaN, and -1 for an element index.
_NO_DIAGNOSTICS = {name: (-1 if name == "vm_peak_element" else np.nan) for name, _, _ in DIAGNOSTICS}
STRESS_COMPONENTS = ("xx", "yy", "zz", "xy", "yz", "xz")


def _scale(f, name: str, data: np.ndarray, long_name: str, units: str | None = None):
    """A dimension: a 1-D dataset that is its own coordinate (HDF5 dimension scale named ``name``)."""
    ds = f.create_dataset(name, data=data)
    _describe(ds, long_name, units)
    ds.make_scale(name)
    return ds


def _index(of: str, base: int) -> dict:
    """The attributes that say what an index array indexes: ``index_of`` (a dimension, or another numbering)
    and ``index_base`` (0: rows; 1: FEBio's ids)."""
    return {"index_of": of, "index_base": np.int64(base)}


def _describe(ds, long_name: str, units: str | None = None, **more) -> None:
    ds.attrs["long_name"] = long_name
    if units is not None:
        ds.attrs["units"] = units
    if ds.dtype.kind == "S":
        ds.attrs["_Encoding"] = "utf-8"  # netCDF/xarray: decode these bytes as text
    for k, v in more.items():
        ds.attrs[k] = v


def _attach(ds, *dims) -> None:
    for i, scale in enumerate(dims):
        ds.dims[i].attach_scale(scale)


def _init_layout(f, runs: StoreRuns, mesh: StoreMesh, *, with_stresses: bool, versions: dict[str, str],
                 extra_attrs: dict[str, Any]) -> None:
    """Create every dataset and attribute of a fresh store (all runs pending, arrays NaN).

    Self-describing (netCDF-4 conventions, so xarray and MATLAB see named dimensions): the dimensions
    run, control, node, xyz, element, corner, component, counter, surface_node and fixed_node are HDF5
    dimension scales holding their coordinates (run ids, control names, 0-based node and element rows, ...),
    FEBio's ids are the coordinates febio_id and febio_element_id (named in the ``coordinates`` attribute of
    the variables on those axes, as CF has it), every dataset has its dimensions attached, a ``long_name``
    and, where it has one, ``units``; every index array has ``index_of`` and ``index_base``.
    """
    study, design, scheme, mesh_hash = runs.study, runs.design, runs.scheme, mesh.mesh_hash
    controls, run_id, activations = runs.controls, runs.run_id, runs.activations
    points, tets, contact_nodes = mesh.points, mesh.tets, mesh.contact_nodes
    n_runs, n_nodes, n_el = len(run_id), points.shape[0], tets.shape[0]
    labels, fib, order, eids = mesh.elements.filled(n_el)
    nids, surf, fixed = mesh.febio_ids, mesh.surface, mesh.fixed
    f.attrs.update({"layout": LAYOUT, "study": study, "design": design, "scheme": scheme, "mesh_hash": mesh_hash,
                    "versions": json.dumps(versions), "n_runs": n_runs})
    for k, v in extra_attrs.items():
        f.attrs[k] = json.dumps(v) if isinstance(v, dict | list) else v
    id_bytes = max([16, *(len(str(r).encode()) for r in run_id)])
    run = _scale(f, "run", _text(run_id, id_bytes), "run id (content address of the run's decks and model)")
    control = _scale(f, "control", _text(controls, max([1, *(len(c.encode()) for c in controls)])),
                     "muscle control (activation input)")
    node = _scale(f, "node", np.arange(n_nodes, dtype=np.int64), "node: 0-based row (of points, tets' entries "
                  "and the per-run arrays)")
    node.attrs.update(_index("node", 0))
    xyz = _scale(f, "xyz", _text("xyz", 1), "Cartesian component (mesh frame)")
    element = _scale(f, "element", np.arange(n_el, dtype=np.int64), "element: 0-based row (elements grouped by "
                     "domain, in model.feb's order)")
    element.attrs.update(_index("element", 0))
    corner = _scale(f, "corner", np.arange(4, dtype=np.int64), "tet4 corner, FEBio node order")
    counter = _scale(f, "counter", _text(COUNTER_NAMES, 16), "solver counter")
    surface = _scale(f, "surface_node", surf, "0-based row in node of a boundary node")
    surface.attrs.update(_index("node", 0))
    fixed_ds = _scale(f, "fixed_node", fixed, "0-based row in node of a fixed (clamped) node: the model's fixed set")
    fixed_ds.attrs.update(_index("node", 0))

    def var(name, data, dims, long_name, units=None, **more):
        ds = f.create_dataset(name, data=data)
        _describe(ds, long_name, units, **more)
        _attach(ds, *dims)

    var("febio_id", nids, (node,), "FEBio node id (1-based, as in the .feb and .log files)",
        **_index("FEBio node numbering", 1))
    var("febio_element_id", eids, (element,), "FEBio element id (1-based, as in the .feb and .log files)",
        **_index("FEBio element numbering", 1))
    on_node, on_element = {"coordinates": "febio_id"}, {"coordinates": "febio_element_id"}

    var("activations", activations, (run, control), "activation level of each control", "MPa")
    var("status", _text(["pending"] * n_runs, STATUS_BYTES), (run,), "run status",
        flag_meanings="ok failed pending")
    var("message", _text([""] * n_runs, MESSAGE_BYTES), (run,), "failure reason or note")
    var("done_stamp", _text([""] * n_runs, STAMP_BYTES), (run,), "fingerprint of the done.json harvested")
    var("solve_path", _text([""] * n_runs, PATH_BYTES), (run,), "solution path that produced the run",
        flag_meanings="exact fast family fast-fallback exact-fallback fixed-step")
    var("checksum", _text([""] * n_runs, DIGEST_BYTES), (run,), "checksum of the row's values (blake2b, hex; "
        "'' while pending)")
    var("displacements_checksum", _text([""] * n_runs, DIGEST_BYTES), (run,), "checksum of the row's "
        "displacements (blake2b of the float32 bytes, hex)")
    if with_stresses:
        var("stresses_checksum", _text([""] * n_runs, DIGEST_BYTES), (run,), "checksum of the row's stresses "
            "(blake2b of the float32 bytes, hex)")
    var("counters", np.zeros((n_runs, 4), np.int32), (run, counter), "end-of-run solver counters")
    var("wall_time", np.full(n_runs, np.nan), (run,), "solver wall time, all attempts", "s")
    for name, long_name, units in DIAGNOSTICS:
        empty = _NO_DIAGNOSTICS[name]
        var(name, np.full(n_runs, empty, np.int64 if name == "vm_peak_element" else np.float64), (run,),
            long_name, units, **(_index("element", 0) if name == "vm_peak_element" else {}))
    _per_run_dataset(f, "displacements", (n_runs, n_nodes, 3))
    _describe(f["displacements"], "nodal displacement at the final time (NaN: not harvested)", "mm", **on_node)
    _attach(f["displacements"], run, node, xyz)
    var("points", points, (node, xyz), "reference coordinates (mesh frame)", "mm", **on_node)
    var("tets", tets, (element, corner), "element connectivity: 0-based rows in node", **on_element,
        **_index("node", 0))
    var("element_label", _text(labels, max([1, *(len(x.encode()) for x in labels)])), (element,),
        "domain of the element: the control driving it, or mucosa", **on_element)
    var("fibres", fib, (element, xyz), "unit fibre direction (0 for passive elements)", "1", **on_element)
    var("element_order", order, (element,), "0-based element index in the mesh (assignment.npz order)",
        **on_element, **_index("mesh element (assignment.npz order)", 0))
    if with_stresses:
        _per_run_dataset(f, "stresses", (n_runs, n_el, 6))
        f.create_dataset("component", data=_text(STRESS_COMPONENTS, 2))
        _describe(f["component"], "symmetric tensor component")
        f["component"].make_scale("component")
        _describe(f["stresses"], "element Cauchy stress at the final time (NaN: not harvested)", "MPa", **on_element)
        _attach(f["stresses"], run, element, f["component"])
    if contact_nodes is not None:
        mask = np.isin(surf, np.asarray(contact_nodes, np.int64)).astype(np.int8)
        var("contact_surface_node", mask, (surface,), "1 where the boundary node is on the dorsum contact surface "
            "(the tongue's side of the tongue-palate contact)", flag_values="0 1")
        var("contact_area", np.full(n_runs, np.nan), (run,), "tongue-palate contact area at the final time", "mm2")
        var("contact_pressure_peak", np.full(n_runs, np.nan), (run,), "peak tongue-palate contact pressure at the "
            "final time (largest facet value)", "MPa")
        var("contact_pressure_checksum", _text([""] * n_runs, DIGEST_BYTES), (run,), "checksum of the row's "
            "contact pressures (blake2b of the float32 bytes, hex)")
        _per_run_dataset(f, "contact_pressure", (n_runs, len(surf)))
        _describe(f["contact_pressure"], "tongue-palate contact pressure at each boundary node at the final time "
                  "(area-weighted mean of its dorsum facets; 0 off the dorsum; NaN: not harvested)", "MPa")
        _attach(f["contact_pressure"], run, surface)
    f.attrs["model_checksum"] = _model_digest(f)


#: The datasets with one row per run that harvest writes (everything else is fixed when the store is made).
_PER_RUN = ("activations", "status", "message", "done_stamp", "solve_path", "counters", "wall_time", "displacements",
            "stresses", "checksum", "displacements_checksum", "stresses_checksum",
            "contact_area", "contact_pressure_peak", "contact_pressure", "contact_pressure_checksum",
            *(name for name, _, _ in DIAGNOSTICS))
#: The small per-run datasets of a store with contact, in its row checksums (absent in other stores).
_CONTACT_SMALL = ("contact_area", "contact_pressure_peak")


def _digest(*parts) -> str:
    h = hashlib.blake2b(digest_size=8)
    for p in parts:
        h.update(np.ascontiguousarray(p).tobytes() if isinstance(p, np.ndarray) else bytes(p))
    return h.hexdigest()


def _row_digest(f, index: int, *, status: str | None = None, stamp: str | None = None) -> str:
    """The checksum of row ``index``'s small values as stored (status and stamp as given, when they are
    about to be written)."""
    parts = [f["run"][index], f["activations"][index],
             _text([status], STATUS_BYTES)[0] if status is not None else f["status"][index],
             _text([stamp], STAMP_BYTES)[0] if stamp is not None else f["done_stamp"][index],
             f["message"][index], f["counters"][index], np.float64(f["wall_time"][index]),
             *(f[name][index] for name, _, _ in DIAGNOSTICS)]
    if "solve_path" in f:
        parts.append(f["solve_path"][index])
    parts += [np.float64(f[name][index]) for name in _CONTACT_SMALL if name in f]
    return _digest(*(np.asarray(p) for p in parts))


def _model_digest(f) -> str:
    """The checksum of everything fixed when the store was made: each dataset not per run, the attributes."""
    parts = []
    for name in sorted(k for k in f if k not in _PER_RUN):
        parts += [name.encode(), f[name][...]]
    for k in sorted(f.attrs):
        if k != "model_checksum":
            parts += [k.encode(), str(_decode_attr(f.attrs[k])).encode()]
    return _digest(*(p if isinstance(p, bytes) else np.asarray(p) for p in parts))


def _check_model_digest(f, path: Path) -> None:
    if _decode_attr(f.attrs.get("model_checksum", "")) != _model_digest(f):
        raise StoreDamaged(f"{path}: damaged results store (its mesh, run ids or attributes do not match their "
                           "checksum); `tonguepipe harvest` rebuilds it from the run folders")


def damaged_rows(f, *, arrays: bool = True) -> dict[int, str]:
    """{row: why} for every harvested row (status not pending) whose small values, or (``arrays``) its
    displacements and stresses, do not match their checksums; and every row whose status is not one."""
    status = _strings(f["status"])
    sums = _strings(f["checksum"])
    # the small per-run datasets read whole, once (a row-by-row read costs ~1 s per thousand runs)
    cols = {k: f[k][...] for k in ("run", "activations", "status", "done_stamp", "message", "counters", "wall_time",
                                   "solve_path", *(name for name, _, _ in DIAGNOSTICS), *_CONTACT_SMALL) if k in f}
    out: dict[int, str] = {}
    for i, st in enumerate(status):
        if st == "pending":
            continue
        if st not in STATUSES:
            out[i] = f"status {st!r} is not one"
        elif sums[i] != _row_digest(cols, i):
            out[i] = "its values do not match their checksum"
    if arrays:
        for name in ("displacements", "stresses", "contact_pressure"):
            if name in f:
                _array_damage(f, name, status, out)
    return dict(sorted(out.items()))


def _array_damage(f, name: str, status: np.ndarray, out: dict[int, str]) -> None:
    """Add to ``out`` the harvested rows of the per-run dataset ``name`` that fail their checksums (read in
    blocks of whole rows, as Results reads them)."""
    ds, want = f[name], _strings(f[f"{name}_checksum"])
    block = max(1, _READ_BLOCK_BYTES // max(int(np.prod(ds.shape[1:])) * 4, 1))
    for lo in range(0, ds.shape[0], block):
        rows = [i for i in range(lo, min(lo + block, ds.shape[0])) if status[i] in STATUSES[:2] and i not in out]
        if not rows:
            continue
        data = ds[rows[0]:rows[-1] + 1]
        for i in rows:
            if want[i] != _digest(np.asarray(data[i - rows[0]], np.float32)):
                out[i] = f"its {name} do not match their checksum"


def _per_run_dataset(f, name: str, shape: tuple[int, ...]) -> None:
    """A float32 (n_runs, n[, k]) dataset, one chunk per run, every chunk allocated (and NaN-filled) now:
    writing a run later changes no metadata (no chunk index to grow), so a kill cannot damage the file."""
    h5py = _h5py()
    if shape[0] == 0:
        f.create_dataset(name, shape=shape, dtype=np.float32)
        return
    dcpl = h5py.h5p.create(h5py.h5p.DATASET_CREATE)
    dcpl.set_chunk((1, *shape[1:]))
    dcpl.set_fill_value(np.array(np.nan, dtype=np.float32))
    dcpl.set_alloc_time(h5py.h5d.ALLOC_TIME_EARLY)
    h5py.h5d.create(f.id, name.encode(), h5py.h5t.IEEE_F32LE, h5py.h5s.create_simple(shape), dcpl=dcpl)


_REQUIRED = ("run", "control", "node", "xyz", "element", "counter", "surface_node", "fixed_node", "febio_id",
             "febio_element_id", "activations", "checksum", "displacements_checksum",
             "status", "message", "done_stamp", "counters", "wall_time", "displacements", "points", "tets",
             "element_label", "fibres", "element_order", *(name for name, _, _ in DIAGNOSTICS))
_REQUIRED_ATTRS = ("layout", "study", "design", "scheme", "mesh_hash", "versions", "n_runs", "model_checksum")


def _check_layout(f, path: Path) -> None:
    layout = _decode_attr(f.attrs.get("layout", "tonguepipe results store 1"))
    if layout in FEBIO_ID_LAYOUTS:
        raise StoreOldNumbering(f"{path}: an older results store ({layout!r}) numbers nodes by FEBio's 1-based ids, "
                                f"not 0-based rows; rebuild it: tonguepipe harvest {path.parent} --rebuild")
    if layout != LAYOUT:
        raise StoreDamaged(f"{path}: a results store of another layout ({layout!r}, this tonguepipe writes "
                           f"{LAYOUT!r}); `tonguepipe harvest` rebuilds it from the run folders")
    missing = [k for k in _REQUIRED if k not in f] + [f"attr {k}" for k in _REQUIRED_ATTRS if k not in f.attrs]
    if missing:
        raise StoreDamaged(f"{path}: not a whole tonguepipe results store (missing {', '.join(missing)}); "
                           "`tonguepipe harvest` rebuilds it from the run folders")
    _check_model_digest(f, path)


def write_results(path: str | os.PathLike, runs: StoreRuns, mesh: StoreMesh, results: StoreResults | None = None,
                  *, versions: dict[str, str] | None = None) -> Path:
    """Build a whole store of ``runs`` on ``mesh`` with every run's ``results`` (None: all pending) in one go
    (atomic: temp file then rename); returns its path. The store has stresses if ``results`` has them."""
    path = Path(path)
    results = results or StoreResults()
    with atomic_path(path) as tmp, StoreWriter.create(tmp, runs, mesh, with_stresses=results.stresses is not None,
                                                      versions=versions) as w:
        for i in range(len(runs.run_id)):
            w.write_run(i, *results.row(i), flush=False)
    return path


# --------------------------------------------------------------------------------------------- reading


class Results(_OpenStore):
    """A results store opened for reading. Small arrays are loaded at once; displacements on demand.

    Attributes: ``study``, ``design``, ``scheme``, ``mesh_hash``, ``controls`` (list), ``run_id`` (list),
    ``element_label`` (n_el,) str, ``fibres`` (n_el, 3), ``element_order`` (n_el,) (store -> mesh element),
    ``activations`` (n_runs, n_controls) MPa, ``status`` (n_runs,) str, ``ok`` (n_runs,) bool,
    ``message``, ``counters`` (n_runs, 4), ``wall_time`` (n_runs,) s, ``points`` (n_nodes, 3) mm,
    ``tets`` (n_el, 4), ``node_ids`` (FEBio's ids of the rows), ``surface_nodes``, ``fixed_nodes`` (0-based
    rows), ``diagnostics``
    ({name: (n_runs,) array}, :data:`~tonguepipe.deformation.DIAGNOSTICS`), ``completed``, ``attrs`` (dict,
    JSON decoded).
    A design may repeat a pattern: its rows then share a run id (and a run folder).
    """

    def __init__(self, path: str | os.PathLike, *, check_rows: bool = True, locking: bool = True):
        self.path = Path(path)
        self._check_rows = check_rows  # False: open a store with damaged rows to list them (damaged_rows)
        if not self.path.is_file():
            raise StoreError(f"{self.path}: no results store here (run `tonguepipe harvest` first)")
        self._f = open_h5(self.path, "r", locking=locking)
        try:
            _check_layout(self._f, self.path)
            self._load_small()
        except StoreError:
            self._f.close()
            raise
        except Exception as exc:  # h5py raises many kinds on a damaged file: all mean the same
            self._f.close()
            raise StoreDamaged(f"{self.path}: damaged results store ({type(exc).__name__}: {exc}); "
                               "`tonguepipe harvest` rebuilds it from the run folders") from None

    def _load_small(self) -> None:
        f = self._f
        self.attrs = {k: _decode_attr(v) for k, v in f.attrs.items()}
        self.study = str(self.attrs["study"])
        self.design = str(self.attrs["design"])
        self.scheme = str(self.attrs["scheme"])
        self.mesh_hash = str(self.attrs["mesh_hash"])
        self.controls = list(_strings(f["control"]))
        self.run_id = list(_strings(f["run"]))
        self.activations = f["activations"][...]
        self.status = _strings(f["status"])
        self.completed = int(np.count_nonzero(self.status != "pending"))
        self.message = _strings(f["message"])
        #: (n_runs,) str: the fingerprint of the done.json each row was harvested from ("" = none)
        self.done_stamp = _strings(f["done_stamp"])
        #: (n_runs,) str: exact, fast, family, fast-fallback, exact-fallback, fixed-step ("" in stores written before it)
        self.solve_path = _strings(f["solve_path"]) if "solve_path" in f else np.full(len(self.run_id), "")
        self.counters = f["counters"][...]
        self.wall_time = f["wall_time"][...]
        self.points = f["points"][...]
        self.tets = f["tets"][...]
        self.node_ids = f["febio_id"][...]  # FEBio's ids, row by row (the rows themselves are 0..n-1)
        self.surface_nodes = f["surface_node"][...]
        self.fixed_nodes = f["fixed_node"][...]
        self.diagnostics = {name: f[name][...] for name, _, _ in DIAGNOSTICS}
        bad = damaged_rows(f, arrays=False) if self._check_rows else {}
        if bad:
            raise StoreDamaged(_damage_text(self.path, bad, self.run_id))
        self._sums = {name: _strings(f[f"{name}_checksum"]) for name in ("displacements", "stresses", "contact_pressure")
                      if f"{name}_checksum" in f}
        #: (n_runs,) mm² and MPa of the tongue-palate contact; None in a store without a palate
        self.contact_area = f["contact_area"][...] if "contact_area" in f else None
        self.contact_peak = f["contact_pressure_peak"][...] if "contact_pressure_peak" in f else None
        #: (n_surface,) bool: the surface nodes on the dorsum contact surface (None without a palate)
        self.contact_surface = f["contact_surface_node"][...].astype(bool) if "contact_surface_node" in f else None
        self.element_label = _strings(f["element_label"])
        self.fibres = f["fibres"][...]
        self.element_order = f["element_order"][...]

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

    def contact_pressure(self, runs: Any = None) -> np.ndarray:
        """Contact pressure (len(runs), n_surface) float32 MPa at the surface nodes (``surface_nodes``), if the
        store has contact results."""
        if not self.has_contact:
            raise StoreError(f"{self.path}: this store holds no contact results (its model has no palate)")
        return self._read_per_run("contact_pressure", runs, None)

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
        out = np.empty((len(idx), n_items, *ds.shape[2:]), dtype=np.float32)
        if len(idx) == 0:
            return out
        per_run = int(np.prod(ds.shape[1:])) * 4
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
            self._verify(name, part, data)
            out[order[start : start + block]] = data[:, sel, ...]
        return out

    def _verify(self, name: str, rows: np.ndarray, data: np.ndarray) -> None:
        """StoreDamaged if a harvested row read (whole, before any subset) does not match its checksum."""
        for k, i in enumerate(rows.tolist()):
            if self.status[i] != "pending" and self._sums[name][i] != _digest(np.asarray(data[k], np.float32)):
                raise StoreDamaged(_damage_text(self.path, {i: f"its {name} do not match their checksum"},
                                                self.run_id))

    def damaged_rows(self) -> dict[int, str]:
        """{row: why} for every harvested row of the store whose values or arrays do not match their checksums
        (reads every row: `study status --verify-store`)."""
        return damaged_rows(self._f)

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


def _damage_text(path: Path, bad: dict[int, str], run_ids: Sequence[str]) -> str:
    first = min(bad)
    more = f" and {len(bad) - 1} more row(s)" if len(bad) > 1 else ""
    return (f"{path}: damaged results store: run {run_ids[first]} (row {first}): {bad[first]}{more}; "
            "`tonguepipe harvest` rebuilds damaged rows from their run folders")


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
