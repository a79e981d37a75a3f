"""A finished run's files, kept small: final.npz (writer and reader) and the logs gzipped.

As a run ends its worker (:mod:`tonguepipe.dispatch.runner`) keeps an ok run's final arrays in
``final.npz`` (compressed float32, byte-shuffled) and gzips its logs without their data rows; harvest does
the same for any log left. final.npz records whose it is (``run_id``, and ``deck_sha256``, the sha256 of the
deck that produced it), so harvest can refuse one copied from another run or left from other decks.
:func:`parse_log` is the solver's log parser
(:func:`tonguepipe.solver.logfile.parse_log`, the project's one) with its error as :class:`InputFileError`.
"""

from __future__ import annotations

import gzip
import os
import zipfile
import zlib
from pathlib import Path

import numpy as np

from tonguepipe.atomic import atomic_path
from tonguepipe.errors import InputFileError
from tonguepipe.layout.model import sha256_file
from tonguepipe.layout.study import FINAL, RUN_DECK, RunDir, member
from tonguepipe.solver.logfile import LogReadError, LogResult, is_data_row
from tonguepipe.solver.logfile import parse_log as _solver_parse_log

FINAL_ARRAYS = FINAL


def parse_log(path: str | os.PathLike) -> LogResult:
    """Parse a FEBio-format logfile (``.log`` or ``.log.gz``); :class:`InputFileError` if it cannot be read."""
    try:
        return _solver_parse_log(path)
    except LogReadError as exc:
        raise InputFileError(str(exc)) from None


def gzip_log(log: Path, *, strip_records: bool = False) -> Path:
    """Compress ``run.log`` to ``run.log.gz`` atomically, then remove the original; returns the .gz path.

    ``strip_records`` drops the data rows (their values are kept in final.npz and the store), keeping the
    record headers, the iteration history and the summary: a harvested 46k-node run then takes a few kB
    of log instead of ~1 MB.
    """
    gz = log.with_name(log.name + ".gz")
    with atomic_path(gz) as tmp, open(log, errors="replace") as src, gzip.open(tmp, "wt", compresslevel=6) as dst:
        dropped = 0
        for line in src:
            if strip_records and is_data_row(line):
                dropped += 1
                continue
            if dropped:
                dst.write(f"({dropped} data rows moved to {FINAL_ARRAYS})\n")
                dropped = 0
            dst.write(line)
        if dropped:
            dst.write(f"({dropped} data rows moved to {FINAL_ARRAYS})\n")
    log.unlink()
    return gz


def final_arrays(log: LogResult) -> dict[str, np.ndarray]:
    """The final records of a log as raw arrays in log order: node_ids, displacements (n, 3) float32 and,
    if recorded, element_ids, stresses (m, 6) float32, and the tongue-palate contact of a deck with a palate
    (:func:`_contact_arrays`). InputFileError if there is no displacement record."""
    rec = log.final("ux;uy;uz")
    if rec is None:
        raise InputFileError(f"{log.path}: no 'ux;uy;uz' data record")
    try:
        if rec.values.shape[1] != 3:
            raise InputFileError(f"{log.path}: displacement record has {rec.values.shape[1]} columns, expected 3")
        out = {"node_ids": rec.ids, "displacements": rec.values.astype(np.float32)}
        for r in reversed(log.records):
            if r.columns[:6] == ["sx", "sy", "sz", "sxy", "syz", "sxz"]:
                out["element_ids"], out["stresses"] = r.ids, r.values[:, :6].astype(np.float32)
                break
        out |= _contact_arrays(log, rec.time)
    except LogReadError as exc:  # a record's rows are parsed on first use
        raise InputFileError(f"{log.path}: {exc}") from None
    return out


#: The run deck's contact records (tonguepipe.deck.run: face_data on the dorsum, surface_data).
CONTACT_FACES, CONTACT_AREA = "contact pressure;contact gap", "contact area"


def _contact_arrays(log: LogResult, time: float) -> dict[str, np.ndarray]:
    """contact_face_ids (f,) (1-based facets of the dorsum surface), contact_pressure and contact_gap (f,)
    float32, contact_area (1,) float64 at ``time`` (the final displacements' time); {} for a log without
    contact records. InputFileError when a deck with them has none at that time (a run whose contact is
    not reported must not pass as a contact run)."""
    faces, area = log.final(CONTACT_FACES), log.final(CONTACT_AREA)
    if faces is None and area is None:
        return {}
    if faces is None or area is None or faces.time != time or area.time != time:
        raise InputFileError(f"{log.path}: the contact records ({CONTACT_FACES!r}, {CONTACT_AREA!r}) are missing "
                             f"or not at the final time {time:g}")
    if faces.values.shape[1] != 2 or area.values.shape != (1, 1):
        raise InputFileError(f"{log.path}: contact records of shapes {faces.values.shape} and {area.values.shape}, "
                             "expected (facets, 2) and (1, 1)")
    return {"contact_face_ids": faces.ids, "contact_pressure": faces.values[:, 0].astype(np.float32),
            "contact_gap": faces.values[:, 1].astype(np.float32), "contact_area": area.values[0].astype(np.float64)}


def save_final(run_dir: Path, arrays: dict[str, np.ndarray], *, deck: Path | None = None) -> Path:
    """Write final.npz (compressed) atomically, with the run id (its folder's name) and the sha256 of
    ``deck``, the deck that produced the arrays (default: the run's run.feb)."""
    run = RunDir(Path(run_dir))
    path = run.final
    arrays = dict(arrays)
    arrays["run_id"] = np.array(run.run_id)
    arrays["deck_sha256"] = np.array(sha256_file(deck or run.deck))
    for key in ("node_ids", "element_ids"):
        ids = arrays.get(key)
        # ids 1..n in order (FEBio's usual numbering) are kept as their count: 8 bytes, not 8 per row
        if ids is not None and np.array_equal(ids, np.arange(1, len(ids) + 1)):
            arrays[key] = np.array([len(ids)], dtype=np.int64)
            arrays[key + "_is_range"] = np.array(True)
    for key in ("displacements", "stresses"):
        if key in arrays:
            # byte-shuffle float32 (HDF5's shuffle filter by hand): zlib then gains ~18 % instead of ~5 %
            a = np.ascontiguousarray(arrays.pop(key), dtype=np.float32)
            arrays[key + "_shuffled"] = a.view(np.uint8).reshape(-1, 4).T.copy()
            arrays[key + "_shape"] = np.array(a.shape, dtype=np.int64)
    with atomic_path(path) as tmp:   # keeps the .npz suffix: numpy adds none
        np.savez_compressed(tmp, **arrays)
    return path


def load_final(npz: Path) -> dict[str, np.ndarray]:
    """The raw arrays of a final.npz (as :func:`save_final` wrote them); InputFileError if unreadable."""
    try:
        with np.load(npz) as z:
            raw = {k: z[k] for k in z.files}
        for key in ("displacements", "stresses"):
            if key + "_shuffled" in raw:
                b = np.ascontiguousarray(raw.pop(key + "_shuffled").T)
                raw[key] = b.view(np.float32).reshape(tuple(raw.pop(key + "_shape")))
        for key in ("node_ids", "element_ids"):
            if raw.pop(key + "_is_range", False):
                raw[key] = np.arange(1, int(raw[key][0]) + 1, dtype=np.int64)
        for key in ("run_id", "deck_sha256"):
            if key in raw:
                raw[key] = str(raw[key][()])
        if "displacements" not in raw or "node_ids" not in raw:
            raise KeyError("displacements")
    except (OSError, EOFError, ValueError, KeyError, IndexError, TypeError, zipfile.BadZipFile, zlib.error) as exc:
        raise InputFileError(f"{npz}: unreadable ({type(exc).__name__}: {exc})") from None
    return raw


def archive_run(run_dir: Path, done: dict, *, strip_records: bool = True, log: LogResult | None = None) -> None:
    """Keep an ok run's final arrays in final.npz, then gzip every log of the run folder (data rows
    stripped when ``strip_records``). Called by the worker as a run ends and by harvest for any log left."""
    run = RunDir(run_dir)
    logs = run.logs()
    if not logs:
        return
    if done.get("status") == "ok" and strip_records:
        try:
            log_path = member(Path(run_dir), str(done.get("log", run.log.name)), "log named by done.json")
            if log is None:
                log = parse_log(log_path)
            save_final(run_dir, final_arrays(log), deck=log_path.with_name(RUN_DECK))
        except (InputFileError, OSError):
            strip_records = False  # keep the whole log: it is all there is
    for p in logs:
        gzip_log(p, strip_records=strip_records and done.get("status") == "ok")


def check_final(raw: dict, run: RunDir, deck: Path, where: Path) -> None:
    """InputFileError unless final.npz's arrays are this run's (its id) from ``deck`` (its sha256); a
    final.npz written before it recorded them is taken as it is."""
    rid = raw.get("run_id")
    if rid is not None and rid != run.run_id:
        raise InputFileError(f"{where}: holds run {rid}'s answer, not run {run.run_id}'s")
    sha = raw.get("deck_sha256")
    if sha is not None:
        try:
            now = sha256_file(deck)
        except OSError:
            now = "missing"
        if now != sha:
            raise InputFileError(f"{where}: was solved from another {deck.name} than the one in the run folder")
