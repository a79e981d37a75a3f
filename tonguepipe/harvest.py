"""Logfiles -> arrays -> the results store.

:func:`parse_log` reads a FEBio-format log (FEBio's own or the bundled solver's, docs/design/deck-conventions.md §4) with the
solver's log reader (:mod:`tonguepipe.solver.logfile`, the project's one log parser): its data records,
the end-of-run counters and how the run terminated. :func:`harvest_study` puts every finished run of a
study into its ``results.h5`` (one flush per run, so a killed harvest loses nothing it wrote), with each
ok run's solid-mechanics diagnostics (:func:`tonguepipe.deformation.diagnose`: J, volume change, peak von
Mises away from the clamps), and gzips each harvested log; ``rebuild=True`` throws the store away and
rebuilds it from the run folders.

Harvest trusts nothing it reads (issue 26): it refuses a study whose shared model changed (one line naming
the file); a path in done.json must stay inside the run folder; final.npz must be this run's, from the
deck in its folder; the values must be finite and physically possible (|u| under the mesh's size, J > 0),
else the run fails with the reason. Every row of an existing store is verified against its checksums, and
a damaged one is rebuilt from its run folder (or reported, when the run folder has nothing to give). A
rebuild keeps the old store's verified rows of runs whose folders are gone or unfinished, says so, and
never replaces a store another process has open. A run folder that is not a folder is reported and its
row kept; temporary files left by a kill are removed.
"""

from __future__ import annotations

import contextlib
import fcntl
import os
from pathlib import Path

import numpy as np

from tonguepipe import locks
from tonguepipe.atomic import atomic_path
from tonguepipe.deformation import Diagnostics, diagnose
from tonguepipe.errors import BusyError, InputFileError
from tonguepipe.layout.study import RunDir, member, real_folder
from tonguepipe.solver.logfile import ERROR, NORMAL, UNFINISHED, LogResult, Record
from tonguepipe.store import RunArrays, RunRow
from tonguepipe.studies.archive import (
    FINAL_ARRAYS,
    archive_run,
    check_final,
    final_arrays,
    gzip_log,
    load_final,
    parse_log,
    save_final,
)

__all__ = ["ERROR", "FINAL_ARRAYS", "NORMAL", "UNFINISHED", "LogResult", "Record", "archive_run", "final_arrays",
           "gzip_log", "harvest_study", "parse_log", "save_final"]


def displacements_from(log: LogResult, node_ids: np.ndarray) -> np.ndarray:
    """(n_nodes, 3) float32 final ``ux;uy;uz`` in the order of ``node_ids`` (FEBio ids).

    :class:`InputFileError` if the log has no displacement record or misses nodes.
    """
    raw = final_arrays(log)
    return _reorder(raw["node_ids"], raw["displacements"], node_ids, "displacement", log.path)


def _reorder(ids: np.ndarray, values: np.ndarray, want: np.ndarray, what: str, where) -> np.ndarray:
    """Rows of ``values`` (keyed by FEBio ``ids``) in the order of ``want``; InputFileError if some miss."""
    lookup = np.full(max(int(ids.max(initial=0)), int(np.max(want, initial=0))) + 1, -1, np.int64)
    lookup[ids] = np.arange(len(ids))
    rows = lookup[np.asarray(want, np.int64)]
    if (rows < 0).any():
        raise InputFileError(f"{where}: {what} record misses {(rows < 0).sum()} of the model's ids")
    return values[rows]


def run_arrays(run_dir: Path, done: dict, node_ids: np.ndarray, n_el: int, want_stresses: bool):
    """(displacements (n_nodes, 3) float32, stresses (n_el, 6) or None, counters or None) of a finished ok
    run, in the model's node order: from its log if still there, else final.npz (archived), else the
    gzipped log. InputFileError if none has the final displacements, a file is unreadable, a path in
    done.json leads out of the run folder, or final.npz is another run's (or from other decks)."""
    u, s, counters, _raw = _run_arrays(run_dir, done, node_ids, n_el, want_stresses)
    return u, s, counters


def _run_arrays(run_dir: Path, done: dict, node_ids: np.ndarray, n_el: int, want_stresses: bool,
                palate_elements: int = 0):
    """:func:`run_arrays` and the raw final arrays they came from (for the contact records); the stresses
    of a model with a palate also hold its ``palate_elements`` (ids after the tongue's), dropped here."""
    run = RunDir(run_dir)
    log_path = member(run_dir, str(done.get("log", run.log.name)), "log named by done.json")
    gz = Path(str(log_path) + ".gz")
    final = member(run_dir, run.final.name, "final arrays")
    counters = None
    if log_path.exists() or (gz.exists() and not gz.is_symlink() and not final.exists()):
        lg = parse_log(log_path if log_path.exists() else gz)
        raw, counters, where = final_arrays(lg), lg.counters, lg.path
    elif final.exists():
        raw, where = load_final(final), final
        check_final(raw, run, log_path.with_name(run.deck.name), final)
    else:
        raise InputFileError(f"{run_dir}: finished run has neither its log nor {run.final.name}")
    u = _reorder(raw["node_ids"], raw["displacements"], node_ids, "displacement", where).astype(np.float32)
    if u.ndim != 2 or u.shape[1] != 3:
        raise InputFileError(f"{where}: displacements of shape {u.shape}, expected (n_nodes, 3)")
    s = None
    if want_stresses and "stresses" in raw:
        ids = np.asarray(raw["element_ids"], np.int64)
        if ids.size and (ids.min() < 1 or ids.max() > n_el + palate_elements):
            raise InputFileError(f"{where}: stress record has element ids outside 1..{n_el}")
        tongue = ids <= n_el
        ids = ids[tongue]
        s = np.full((n_el, 6), np.nan, np.float32)
        s[ids - 1] = raw["stresses"][tongue]
        if not np.isfinite(s[ids - 1]).all():
            raise InputFileError(f"{where}: stresses that are not finite numbers")
    return u, s, counters, raw


def contact_of(raw: dict, dorsum: np.ndarray, points: np.ndarray, surface_nodes: np.ndarray, where) -> dict:
    """The tongue-palate contact of a run with a palate (its final arrays ``raw``): {"area" mm², "peak" MPa,
    "pressure" (n_surface,) MPa at ``surface_nodes``}, a node's pressure the area-weighted mean of its
    ``dorsum`` facets' (0-based node triangles, the deck's dorsum surface in order). InputFileError when the
    run's log has no contact records, or they do not fit the dorsum or are not finite and >= 0."""
    if "contact_pressure" not in raw:
        raise InputFileError(f"{where}: no contact records (contact pressure, contact area) in a run with a palate")
    ids = np.asarray(raw["contact_face_ids"], np.int64)
    p = np.asarray(raw["contact_pressure"], np.float64)
    area = float(np.asarray(raw["contact_area"]).reshape(-1)[0])
    if ids.size and (ids.min() < 1 or ids.max() > len(dorsum)):
        raise InputFileError(f"{where}: contact record has facet ids outside 1..{len(dorsum)} (the dorsum surface)")
    if not (np.isfinite(p).all() and np.isfinite(area)) or (p < 0).any() or area < 0:
        raise InputFileError(f"{where}: contact pressures or area that are not finite numbers >= 0")
    facet = np.zeros(len(dorsum))
    facet[ids - 1] = p
    v = points[dorsum]
    w = 0.5 * np.linalg.norm(np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0]), axis=1)  # reference facet areas
    n = len(points)
    num = np.bincount(dorsum.ravel(), weights=np.repeat(facet * w, 3), minlength=n)
    den = np.bincount(dorsum.ravel(), weights=np.repeat(w, 3), minlength=n)
    node_p = np.divide(num, den, out=np.zeros(n), where=den > 0)
    return {"area": area, "peak": float(facet.max(initial=0.0)), "pressure": node_p[surface_nodes]}


def check_physical(u: np.ndarray, points: np.ndarray, j_min: float | None, where) -> None:
    """InputFileError unless the displacements are finite, each under the mesh's size (its bounding box's
    diagonal: no tongue moves further than it is long), and no element is inverted (J > 0)."""
    if not np.isfinite(u).all():
        raise InputFileError(f"{where}: {int((~np.isfinite(u)).any(axis=1).sum())} node(s) with a displacement "
                             "that is not a finite number")
    size = float(np.linalg.norm(points.max(axis=0) - points.min(axis=0))) if len(points) else 0.0
    top = float(np.linalg.norm(u.astype(np.float64), axis=1).max(initial=0.0))
    if top > size:
        raise InputFileError(f"{where}: a displacement of {top:.3g} mm, more than the mesh's size ({size:.3g} mm)")
    if j_min is not None and not j_min > 0:
        raise InputFileError(f"{where}: an inverted element (J min = {j_min:.3g}) in the final state")


def harvest_study(study: str | os.PathLike, *, rebuild: bool = False, compress: bool = True,
                  strip_records: bool = True, progress=None) -> dict:
    """Harvest every finished run of a study into ``<study>/results.h5``; returns counts.

    The store tracks the run folders: a row is (re)harvested whenever its run's done.json differs from the
    one the row was harvested from (a redone, forced or retried run), so a rerun after a kill finishes the
    job and a redone run replaces its old row. A store that cannot be used (damaged by a kill, or
    ``rebuild``) is rebuilt from the run folders into a temporary file that replaces it only when
    complete. A run whose files cannot be read becomes a failed run "failed to harvest: <why>" (its
    done.json says so too, so `study run` redoes it), never a crash. The harvest holds the study's lock.
    After a run is in the store (flushed) its final arrays go to final.npz and its logs are gzipped
    (``strip_records``: without the data rows). ``progress(done, total)`` is called after each row.
    Returns {"harvested", "ok", "failed", "pending", "busy", "unreadable", "rebuilt", "store"}.
    """
    from tonguepipe import studies

    st = studies.load_study(study)
    with locks.hold(st.files.lock, f"study {st.name}"):
        return _harvest(st, rebuild=rebuild, compress=compress, strip_records=strip_records, progress=progress)


def _harvest(st, *, rebuild: bool, compress: bool, strip_records: bool, progress) -> dict:
    from tonguepipe.store import StoreDamaged, StoreWriter

    st.check_model()
    path = st.files.store
    if path.is_symlink():
        raise InputFileError(f"{path}: the results store is a symbolic link; refused (nothing is followed out "
                             "of a study)")
    for pattern in (f".{path.name}.*", f"..{path.name}.*"):
        for stale in path.parent.glob(pattern):
            stale.unlink()  # left by a harvest killed while it built a store (we hold the study: none is live)
    counts = {"harvested": 0, "ok": 0, "failed": 0, "pending": 0, "busy": 0, "unreadable": 0, "rebuilt": "",
              "store": str(path), "repaired": 0, "damaged": 0, "kept": 0, "lost": 0, "bad_folders": 0,
              "temporaries": _remove_temporaries(st)}
    writer = None
    if path.exists() and not rebuild:
        try:
            writer = StoreWriter.open(path)
            if writer.run_ids != st.run_ids:
                writer.close()
                writer, counts["rebuilt"] = None, "its runs are not the study's design"
        except StoreDamaged as exc:
            counts["rebuilt"] = str(exc)
    elif rebuild and path.exists():
        counts["rebuilt"] = "asked for"
    target, reopened = path, writer is not None
    with contextlib.ExitStack() as stack:
        if writer is None:
            if path.exists():  # build the new store beside the old one; the old one stays until it is complete
                stack.enter_context(_no_reader(path))
                target = stack.enter_context(atomic_path(path))   # replaces the store when the stack closes
            writer = _create_store(st, target)
        try:   # on an error the new store's temporary goes (atomic_path) and the old store stays as it was
            if reopened:
                _forget_damaged(writer, counts)
            _fill(st, writer, counts, compress=compress, strip_records=strip_records, progress=progress)
            if target != path:
                _keep_old_rows(st, path, writer, counts)
            final = writer.status
        finally:
            writer.close()
    counts["ok"] = int((final == "ok").sum())
    counts["failed"] = int((final == "failed").sum())
    counts["pending"] = int((final == "pending").sum())
    return counts


@contextlib.contextmanager
def _no_reader(path: Path):
    """Hold an exclusive lock on the old store while a new one is built to replace it: BusyError if a reader
    has it open (HDF5 readers hold a shared flock), so a reader is never left holding a deleted file."""
    from tonguepipe.store import _busy

    fd = os.open(path, os.O_RDONLY | os.O_CLOEXEC | os.O_NOFOLLOW)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise _busy(path) from None
        yield
    finally:
        os.close(fd)


def _remove_temporaries(st) -> int:
    """Remove the temporary files that killed workers or harvests left in run folders (each run held while
    its files go; a run being solved now is left alone)."""
    gone = 0
    for rid in dict.fromkeys(st.run_ids):
        run = st.run(rid)
        if not run.temporaries() or run.folder.is_symlink():
            continue
        try:
            with locks.hold(run.lock, f"run {rid}"):
                gone += run.remove_temporaries()
        except (BusyError, InputFileError):
            pass
    return gone


def _forget_damaged(writer, counts: dict) -> None:
    """Rows that fail their checksums are made pending, so that _fill rebuilds them from their run folders."""
    bad = writer.damaged_rows()
    counts["damaged"] = len(bad)
    for idx in bad:
        writer.write_run(idx, RunRow("pending", message="damaged in the store; rebuilt from its run folder"))
    counts["damaged_rows"] = sorted(bad)


def _keep_old_rows(st, path: Path, writer, counts: dict) -> None:
    """After a rebuild: the old store's verified rows of runs that have nothing to rebuild them from (the run
    folder gone, or unfinished) are copied into the new store, not lost; rows that fail their checksums are
    counted as lost."""
    from tonguepipe.store import Results, StoreError

    pending = [i for i, s in enumerate(writer.status) if s == "pending"]
    if not pending:
        return
    try:
        old = Results(path, locking=False)  # we hold the old store's lock ourselves (_no_reader)
    except StoreError:
        return  # the old store cannot be read: the reason is in counts["rebuilt"]
    with old:
        if old.run_id != st.run_ids:
            return
        for i in pending:
            if old.status[i] == "pending":
                continue
            try:
                u = old.displacements(runs=[i])[0]
                s = old.stresses(runs=[i])[0] if old.has_stresses and writer.has_stresses else None
                contact = None
                if old.has_contact and writer.has_contact:
                    contact = {"area": float(old.contact_area[i]), "peak": float(old.contact_peak[i]),
                               "pressure": old.contact_pressure(runs=[i])[0]}
            except StoreError:
                counts["lost"] += 1
                continue
            diag = Diagnostics(**{n: old.diagnostics[n][i].item() for n in old.diagnostics})
            row = RunRow(str(old.status[i]), message=str(old.message[i]), counters=old.counters[i],
                         wall_time=float(old.wall_time[i]), diagnostics=diag, stamp=str(old.done_stamp[i]),
                         path=str(old.solve_path[i]))
            writer.write_run(i, row, RunArrays(u, s, contact))
            counts["kept"] += 1


def _fill(st, writer, counts: dict, *, compress: bool, strip_records: bool, progress) -> None:
    """Bring every row of the store up to date with its run folder."""
    node_ids, n_el = writer.node_ids, writer.n_el
    mesh = (writer.points, writer.tets, writer.fixed_nodes)  # what each run's diagnostics are measured on
    palate = st.model.palate_mesh() if writer.has_contact else None
    stored, rows = writer.stamps, writer.status
    total = len(st.run_ids)
    for idx, rid in enumerate(st.run_ids):
        run = st.run(rid)
        try:
            real_folder(run.folder, "run folder")
        except InputFileError:
            counts["bad_folders"] += 1  # its row keeps what it has; `study run` reports the run failed
            counts.setdefault("bad_folder_runs", []).append(rid)
            if progress is not None:
                progress(idx + 1, total)
            continue
        stamp = run.done_stamp()
        # a row still pending with its stamp: a kill came between the two; harvest it again
        redo = stamp != stored[idx] or rows[idx] == "pending"
        # no done.json: unfinished, or being redone (a forced rerun removes it first): the row keeps what it has
        if stamp and (redo or (compress and run.logs())):
            try:
                with locks.hold(run.lock, f"run {rid}"):
                    if redo:
                        done, stamp = run.read_done(), run.done_stamp()
                        if done is not None:
                            counts["unreadable"] += _harvest_run(writer, idx, run, done, stamp, node_ids, n_el,
                                                                 mesh, palate)
                            counts["harvested"] += 1
                            counts["repaired"] += idx in counts.get("damaged_rows", ())
                    if compress:
                        archive_run(run.folder, run.read_done() or {}, strip_records=strip_records)
            except BusyError:  # a worker is solving it right now: its row waits for the next harvest
                counts["busy"] += 1
        if progress is not None:
            progress(idx + 1, total)


def _create_store(st, path: Path):
    from tonguepipe.store import StoreElements, StoreMesh, StoreRuns, StoreWriter

    mesh = st.mesh()
    domains = st.model.domains
    contact = st.model.palate_mesh().dorsum_nodes if st.model.palate is not None else None
    runs = StoreRuns(st.name, st.controls, st.run_ids, st.activations, design=st.design, scheme=st.scheme)
    elements = StoreElements(label=[domains[k] for k in mesh.domain], fibres=mesh.fibres, order=mesh.element_order)
    model = StoreMesh(mesh.points, mesh.tets, mesh_hash=st.mesh_hash, node_ids=mesh.node_ids,
                      surface_nodes=mesh.surface_nodes, fixed_nodes=mesh.fixed_nodes, contact_nodes=contact,
                      elements=elements)
    return StoreWriter.create(path, runs, model, with_stresses=bool(st.options.get("stresses", False)),
                              extra_attrs={"options": st.options})


def _harvest_run(writer, idx: int, run: RunDir, done: dict, stamp: str, node_ids: np.ndarray, n_el: int,
                 mesh: tuple[np.ndarray, np.ndarray, np.ndarray], palate=None) -> int:
    """Write one finished run (per its done.json) into the store, an ok run with its diagnostics on ``mesh``
    (points, tets, fixed nodes) and, in a study with a palate (``palate``: the model's
    :class:`~tonguepipe.layout.model.PalateMesh`), its contact; returns 1 if its files were unreadable (the run is then failed, in the store and in its
    done.json: "failed to harvest: <why>"), else 0."""
    counters = tuple(done.get("counters") or (0, 0, 0, 0))
    wall = float(done.get("wall_time", float("nan")))
    if done.get("status") != "ok":
        writer.write_run(idx, RunRow("failed", message=done.get("reason") or "failed", counters=counters,
                                     wall_time=wall, stamp=stamp))
        return 0
    points, tets, fixed = mesh
    try:
        n_palate = 0 if palate is None else len(palate.tets)
        u, s, log_counters, raw = _run_arrays(run.folder, done, node_ids, n_el, writer.has_stresses, n_palate)
        check_physical(u, points, None, run.folder)  # before anything computes with them
        contact = None if palate is None else contact_of(raw, palate.dorsum, points, writer.surface_nodes, run.folder)
        diagnostics = diagnose(points, tets, u.astype(np.float64), fixed, None if s is None else s.astype(np.float64))
        check_physical(u, points, diagnostics.j_min, run.folder)
    except InputFileError as exc:
        reason = f"failed to harvest: {exc}"
        run.write_done({**done, "status": "failed", "reason": reason, "harvest_failed": {"was": done.get("status")}})
        writer.write_run(idx, RunRow("failed", message=reason, counters=counters, wall_time=wall,
                                     stamp=run.done_stamp()))
        return 1
    row = RunRow("ok", message=done.get("message", ""), counters=log_counters or counters, wall_time=wall,
                 diagnostics=diagnostics, stamp=stamp, path=str(done.get("path", "exact")))
    writer.write_run(idx, row, RunArrays(u, s, contact))
    return 0
