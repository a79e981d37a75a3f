"""The progress archive of an unfinished part: ``<archive>/parts/<part>/progress/chunk-*.npz``.

A part of thousands of runs (D2, D5: about seven hours each at 46k nodes on two cores) outlasts a working
session, and the next session may start with ``runs/`` gone. So while a part runs, its finished runs are
archived at run granularity: every checkpoint (every N finished runs or M minutes of `reproduce run`, and
`reproduce checkpoint` on demand) writes one new chunk holding the runs finished since the chunks before it.
A chunk is written atomically and never rewritten, so a kill loses at most the runs since the last one and a
git diff adds one small file. A later `reproduce run` recreates the part's study, solves only the runs no
chunk holds, and hands the archived runs to the analyses through the study's kept postures
(:func:`tonguepipe.analysis.postures.write_kept`): store and archive read as one study.

Per run a chunk keeps: run id, design row, label, status and message, solve path, solver wall seconds, the
solver's counters, the posture measures (:mod:`.measures`) and the displacements on the analyses' surface
subset (:mod:`tonguepipe.analysis.subset`, about 1,000 nodes × 3) as int16 with a per-run scale
``max|u| / 32767``: the rounding error is at most half a step, ``max|u| / 65534`` (1.6e-5 of the run's
largest displacement). Each chunk also keeps the subset's node ids and the part's key (anatomy, mesh, model,
design: :func:`tonguepipe.reproduce.job.part_key`); a chunk from other inputs is refused with one line, as a
finished part from other inputs is. Two writers at once (the job and `reproduce checkpoint`) may archive a run
twice: the first chunk that holds a run wins, the copies are equal.
"""

from __future__ import annotations

import datetime as dt
import io
import json
import os
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tonguepipe.atomic import atomic_write_bytes
from tonguepipe.errors import InputFileError, ValidationError

PROGRESS = "progress"
#: int16's largest magnitude: a run's displacements are stored as round(u / scale), scale = max|u| / Q.
Q = 32767
#: Checkpoint defaults of `reproduce run`: every this many finished runs, or this many seconds.
EVERY_RUNS = 50
EVERY_S = 600.0


def quantise(U: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(int16 (n, m, 3), scale (n,)) of displacements U (n, m, 3): U ≈ q · scale, |error| ≤ scale / 2."""
    U = np.asarray(U, np.float64)
    top = np.abs(U).reshape(len(U), -1).max(axis=1, initial=0.0)
    scale = top / Q
    safe = np.where(scale > 0, scale, 1.0)
    return np.rint(U / safe[:, None, None]).astype(np.int16), scale


def dequantise(q: np.ndarray, scale: np.ndarray) -> np.ndarray:
    return q.astype(np.float64) * np.asarray(scale, np.float64)[:, None, None]


def key_difference(key: dict, old: dict) -> str | None:
    """The first of anatomy, mesh, model, design in which an archived ``old`` key differs from ``key``."""
    return next((k for k in ("anatomy", "mesh", "model", "design") if key.get(k) and old.get(k) != key.get(k)), None)


@dataclass
class Progress:
    """The runs a part's chunks hold: ``runs`` run id -> record (row, label, status, message, path, wall_s,
    counters, measures), ``node_ids`` the surface subset, ``mesh_hash``, and the runs' subset displacements."""

    runs: dict[str, dict]
    node_ids: np.ndarray
    mesh_hash: str
    U: dict[str, np.ndarray]

    def write_kept(self, study_folder: Path) -> None:
        """The archived runs as the study's kept postures (read by every analysis beside its store)."""
        from tonguepipe.analysis.postures import write_kept

        ids = list(self.runs)
        U = np.stack([self.U[r] for r in ids]) if ids else np.zeros((0, len(self.node_ids), 3))
        write_kept(study_folder, ids, [self.runs[r]["status"] for r in ids], self.node_ids, self.mesh_hash, U)


def chunks(archive, part: str) -> list[Path]:
    return sorted((archive.part_dir(part) / PROGRESS).glob("chunk-*.npz"))


def archived_statuses(archive, part: str) -> dict[str, str]:
    """run id -> status of the runs the part's chunks hold, read without their postures or a key check
    (for `reproduce status`'s counts; :func:`read_progress` checks the key before any run is used)."""
    out: dict[str, str] = {}
    for path in chunks(archive, part):
        try:
            with np.load(path, allow_pickle=False) as z:
                for rid, status in zip(z["run_id"].astype(str), z["status"].astype(str), strict=True):
                    out.setdefault(rid, status)
        except (OSError, ValueError, KeyError):
            continue  # read_progress names it when the part runs
    return out


def read_progress(archive, part: str, key: dict) -> Progress | None:
    """The part's archived runs, or None if it has no chunks; ValidationError (one line) if a chunk was
    written from other inputs than ``key`` or on another surface subset."""
    files = chunks(archive, part)
    if not files:
        return None
    runs: dict[str, dict] = {}
    U: dict[str, np.ndarray] = {}
    node_ids = mesh_hash = None
    for path in files:
        try:
            with np.load(path, allow_pickle=False) as z:
                c = {k: z[k] for k in z.files}
        except (OSError, ValueError, KeyError) as exc:
            raise InputFileError(f"reproduce: {path}: not a readable progress chunk ({exc})") from None
        old = json.loads(str(c["key"]))
        if (k := key_difference(key, old)) is not None:
            raise ValidationError(f"reproduce: {path} holds runs of part {part} from other inputs ({k} "
                                  f"{str(old.get(k))[:12]}… against {str(key[k])[:12]}… now); not mixing: move "
                                  f"{path.parent} away to re-run them")
        if node_ids is None:
            node_ids, mesh_hash = c["node_ids"].astype(np.int64), str(c["mesh_hash"])
        elif not np.array_equal(node_ids, c["node_ids"]):
            raise ValidationError(f"reproduce: {path} holds part {part}'s runs on another surface subset than "
                                  f"{files[0].name}; not mixing")
        measures = json.loads(str(c["measures"]))
        disp = dequantise(c["q"], c["scale"])
        for i, rid in enumerate(c["run_id"].astype(str)):
            if rid in runs:
                continue
            runs[rid] = {"row": int(c["row"][i]), "label": str(c["label"][i]), "status": str(c["status"][i]),
                         "message": str(c["message"][i]), "path": str(c["path"][i]), "wall_s": float(c["wall_s"][i]),
                         "counters": [int(v) for v in c["counters"][i]], "measures": measures[i]}
            U[rid] = disp[i]
    return Progress(runs, node_ids, mesh_hash, U)


def checkpoint(archive, st, key: dict) -> int:
    """Archive the study's runs that have finished (done.json) and that no chunk holds yet, as one new chunk;
    returns how many. Reads the run folders, not the store, so it works while `reproduce run` holds the
    study and solves the other runs."""
    from tonguepipe.analysis.postures import cached_subset
    from tonguepipe.harvest import run_arrays
    from tonguepipe.layout.study import read_done

    from .measures import Geometry, measure

    held = read_progress(archive, st.name, key)
    have = set(held.runs) if held is not None else set()
    new = []
    for row, rid in enumerate(st.run_ids):
        if rid in have:
            continue
        have.add(rid)  # a run id twice in the design (equal rows) is one run
        done = read_done(st.run_dir(rid))
        if done is not None:
            new.append((rid, row, done))
    if not new:
        return 0
    mesh = st.mesh()
    node_ids = held.node_ids if held is not None else cached_subset(mesh.points, mesh.tets, st.mesh_hash,
                                                                     st.folder).node_ids
    geom = Geometry(mesh.points, mesh.surface_nodes)
    U = np.zeros((len(new), len(node_ids), 3))
    cols = {k: [] for k in ("status", "message", "path", "wall_s", "counters", "measures")}
    for i, (rid, _row, done) in enumerate(new):
        status, message = str(done.get("status", "failed")), str(done.get("reason") or done.get("message") or "")
        meas, counters = None, done.get("counters")
        if status == "ok":
            try:
                u, _s, logged = run_arrays(st.run_dir(rid), done, mesh.node_ids, mesh.n_el, False)
                u = u.astype(np.float64)
                U[i], meas, counters = u[node_ids], measure(geom, u), logged or counters
            except InputFileError as exc:  # as harvest does: the run counts as failed, with the reason
                status, message = "failed", f"failed to harvest: {exc}"
        cols["status"].append(status)
        cols["message"].append(message[:300])
        cols["path"].append(str(done.get("path") or ""))
        cols["wall_s"].append(float(done.get("wall_time", float("nan"))))
        cols["counters"].append([int(v) for v in (counters or (0, 0, 0, 0))][:4])
        cols["measures"].append(meas)
    q, scale = quantise(U)
    buf = io.BytesIO()
    np.savez_compressed(buf, key=json.dumps(key, sort_keys=True), mesh_hash=st.mesh_hash,
                        node_ids=np.asarray(node_ids, np.int32), run_id=np.array([r for r, _, _ in new], str),
                        row=np.array([r for _, r, _ in new], np.int32),
                        label=np.array([st.labels[r] if r < len(st.labels) else "" for _, r, _ in new], str),
                        status=np.array(cols["status"], str), message=np.array(cols["message"], str),
                        path=np.array(cols["path"], str), wall_s=np.array(cols["wall_s"]),
                        counters=np.array(cols["counters"], np.int64).reshape(len(new), 4),
                        measures=json.dumps(cols["measures"]), q=q, scale=scale)
    stamp = dt.datetime.now(dt.UTC).strftime("%Y%m%dT%H%M%S%fZ")
    atomic_write_bytes(archive.part_dir(st.name) / PROGRESS / f"chunk-{stamp}-{os.getpid()}.npz", buf.getvalue())
    return len(new)


class Checkpoints:
    """`reproduce run`'s periodic checkpoint of one part: called with each finished run's record (the
    dispatch's ``on_result``), it archives the finished runs every ``every_runs`` runs or ``every_s``
    seconds; :meth:`flush` archives the rest."""

    def __init__(self, archive, st, key: dict, every_runs: int = EVERY_RUNS, every_s: float = EVERY_S):
        self.archive, self.st, self.key = archive, st, key
        self.every_runs, self.every_s = every_runs, every_s
        self.since, self.t0, self.written = 0, time.monotonic(), 0

    def __call__(self, _record: dict) -> None:
        self.since += 1
        if self.since >= self.every_runs or time.monotonic() - self.t0 >= self.every_s:
            self.flush()

    def flush(self) -> None:
        self.written += checkpoint(self.archive, self.st, self.key)
        self.since, self.t0 = 0, time.monotonic()
