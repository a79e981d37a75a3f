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
subset (:mod:`tonguepipe.analysis.subset`, about 1,000 nodes × 3) rounded to a per-run step
``max|u| / 16383``: the error is at most half a step, ``max|u| / 32766`` (3.1e-5 of the run's largest
displacement), kept as int16 differences between neighbouring nodes (:func:`encode`; about 4.5 kB a run). Each chunk also keeps the subset's node ids and the part's key (anatomy, mesh, model,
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

from tonguepipe.atomic import atomic_write_bytes, atomic_write_text
from tonguepipe.errors import InputFileError, ValidationError

PROGRESS = "progress"
#: A run's displacements are stored as q = round(u / scale), scale = max|u| / Q, as int16 differences between
#: consecutive nodes (|Δq| ≤ 2Q < 2^15), split into high and low bytes: neighbouring nodes move alike, so the
#: high bytes compress well (the nodes are kept in a space-filling order, :func:`spatial_order`).
Q = 16383
#: Checkpoint defaults of `reproduce run`: every this many finished runs, or this many seconds.
EVERY_RUNS = 50
EVERY_S = 600.0


def quantise(U: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(q (n, m, 3) int32 in [-Q, Q], scale (n,)) of displacements U (n, m, 3): U ≈ q · scale,
    |error| ≤ scale / 2 = max|u| / (2Q)."""
    U = np.asarray(U, np.float64)
    top = np.abs(U).reshape(len(U), -1).max(axis=1, initial=0.0)
    scale = top / Q
    safe = np.where(scale > 0, scale, 1.0)
    return np.rint(U / safe[:, None, None]).astype(np.int32), scale


def encode(U: np.ndarray) -> dict[str, np.ndarray]:
    """Displacements (n, m, 3), nodes in :func:`spatial_order` -> {hi, lo (uint8), scale} for a chunk."""
    q, scale = quantise(U)
    v = np.diff(q, axis=1, prepend=0).astype(np.int16).view(np.uint16)
    return {"hi": (v >> 8).astype(np.uint8), "lo": (v & 0xFF).astype(np.uint8), "scale": scale}


def decode(hi: np.ndarray, lo: np.ndarray, scale: np.ndarray) -> np.ndarray:
    """:func:`encode`'s inverse: displacements (n, m, 3), mm, within max|u| / (2Q) of the encoded ones."""
    d = ((hi.astype(np.uint16) << 8) | lo).view(np.int16)
    return np.cumsum(d, axis=1, dtype=np.int64) * np.asarray(scale, np.float64)[:, None, None]


def spatial_order(points: np.ndarray, bits: int = 10) -> np.ndarray:
    """An order of the points along a Z-order (Morton) curve: consecutive points are mostly neighbours."""
    P = np.asarray(points, np.float64)
    span = max(float(np.ptp(P, axis=0).max(initial=0.0)), 1e-300)
    g = ((P - P.min(axis=0)) / span * (2**bits - 1)).astype(np.int64)
    code = np.zeros(len(P), np.int64)
    for b in range(bits):
        for k in range(3):
            code |= ((g[:, k] >> b) & 1) << (3 * b + k)
    return np.argsort(code, kind="stable")


def key_difference(key: dict, old: dict) -> str | None:
    """The first of anatomy, mesh, model, design in which an archived ``old`` key differs from ``key``."""
    return next((k for k in ("anatomy", "mesh", "model", "design") if key.get(k) and old.get(k) != key.get(k)), None)


@dataclass
class Progress:
    """The runs a part's chunks hold: ``runs`` run id -> record (row, label, status, message, path, wall_s,
    counters, measures), ``node_ids`` the surface subset (in the chunks' order), ``mesh_hash``, and the runs'
    displacements on it."""

    runs: dict[str, dict]
    node_ids: np.ndarray
    mesh_hash: str
    U: dict[str, np.ndarray]

    def write_kept(self, study_folder: Path) -> None:
        """The archived runs as the study's kept postures (read by every analysis beside its store)."""
        from tonguepipe.analysis.postures import write_kept

        ids, by_id = list(self.runs), np.argsort(self.node_ids)
        U = np.stack([self.U[r][by_id] for r in ids]) if ids else np.zeros((0, len(self.node_ids), 3))
        write_kept(study_folder, ids, [self.runs[r]["status"] for r in ids], self.node_ids[by_id], self.mesh_hash, U)


def chunks(archive, part: str) -> list[Path]:
    return sorted((archive.part_dir(part) / PROGRESS).glob("chunk-*.npz"))


def archive_verification(archive, st) -> None:
    """Keep the study's verification (verify.json: the sample of its accelerated runs re-solved along FEBio's
    path) beside its chunks, as ``verify-<time>-<pid>.json``, unless one with the same runs is there: a
    session that loses ``runs/`` loses verify.json too, and the finished part reports every session's."""
    from tonguepipe.studies.verification import read_verify

    ver = verification_summary(read_verify(st))
    if ver is None or any(v["runs"] == ver["runs"] for v in read_verifications(archive, st.name)):
        return
    atomic_write_text(archive.part_dir(st.name) / PROGRESS / f"verify-{_stamp()}.json",
                      json.dumps(ver, indent=1, default=float) + "\n")


def verification_summary(ver: dict | None) -> dict | None:
    """What the archive keeps of a study's verify.json: passed, its one line, the worst relative |Δu|, the
    tolerance, how many runs and which."""
    from tonguepipe.studies.verification import verify_text

    if ver is None:
        return None
    return {"passed": ver.get("passed"), "text": verify_text(ver), "max_rel_du": ver.get("max_rel_du"),
            "tolerance": ver.get("tolerance"), "n_verified": ver.get("n_verified"),
            "runs": sorted(str(r.get("run_id")) for r in ver.get("runs", []))}


def combined_verification(sessions: list[dict]) -> dict | None:
    """One verification record of a part solved over several sessions (each verified its own sample): passed
    only if every session passed, the worst |Δu|, every session's line."""
    # one runs/ folder's verify.json grows as it verifies more: keep each session's latest (largest) record
    kept: list[dict] = []
    for v in sorted(sessions, key=lambda v: -len(v.get("runs", []))):
        if not any(set(v.get("runs", [])) <= set(k.get("runs", [])) for k in kept):
            kept.append(v)
    sessions = kept
    if not sessions:
        return None
    if len(sessions) == 1:
        return sessions[0]
    worst = [v["max_rel_du"] for v in sessions if v.get("max_rel_du") is not None]
    return {"passed": all(v.get("passed") for v in sessions), "text": " | ".join(v["text"] for v in sessions),
            "max_rel_du": max(worst) if worst else None, "tolerance": sessions[0].get("tolerance"),
            "n_verified": sum(int(v.get("n_verified") or 0) for v in sessions),
            "runs": sorted(r for v in sessions for r in v.get("runs", [])), "sessions": len(sessions)}


def read_verifications(archive, part: str) -> list[dict]:
    """The verification summaries kept beside a part's chunks (:func:`archive_verification`)."""
    out = []
    for path in sorted((archive.part_dir(part) / PROGRESS).glob("verify-*.json")):
        try:
            out.append(json.loads(path.read_text()))
        except (OSError, ValueError) as exc:
            raise InputFileError(f"reproduce: {path}: unreadable ({exc})") from None
    return out


def _stamp() -> str:
    """A file name's unique part: UTC time to the microsecond and the writer's pid."""
    return f"{dt.datetime.now(dt.UTC).strftime('%Y%m%dT%H%M%S%fZ')}-{os.getpid()}"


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
        disp = decode(c["hi"], c["lo"], c["scale"])
        for i, rid in enumerate(c["run_id"].astype(str)):
            if rid in runs:
                continue
            runs[rid] = {"row": int(c["row"][i]), "label": str(c["label"][i]), "status": str(c["status"][i]),
                         "message": str(c["message"][i]), "path": str(c["path"][i]), "wall_s": float(c["wall_s"][i]),
                         "counters": [int(v) for v in c["counters"][i]], "measures": measures[i]}
            U[rid] = disp[i]
    for ver in read_verifications(archive, part):
        if ver.get("passed") is False:
            raise ValidationError(f"reproduce: part {part}'s runs archived in {files[0].parent} were solved by a "
                                  f"path whose answers differ beyond the verification tolerance ({ver.get('text')}); "
                                  "not mixing")
    return Progress(runs, node_ids, mesh_hash, U)


def checkpoint(archive, st, key: dict) -> int:
    """Archive the study's runs that have finished (done.json) and that no chunk holds yet, as one new chunk;
    returns how many. Reads the run folders, not the store, so it works while `reproduce run` holds the
    study and solves the other runs."""
    from tonguepipe.analysis.postures import cached_subset
    from tonguepipe.harvest import run_arrays
    from tonguepipe.layout.study import read_done

    from .measures import Geometry, measure

    archive_verification(archive, st)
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
    if held is not None:
        node_ids = held.node_ids
    else:
        node_ids = cached_subset(mesh.points, mesh.tets, st.mesh_hash, st.folder).node_ids
        node_ids = node_ids[spatial_order(mesh.points[node_ids])]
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
    buf = io.BytesIO()
    np.savez_compressed(buf, key=json.dumps(key, sort_keys=True), mesh_hash=st.mesh_hash,
                        node_ids=np.asarray(node_ids, np.int32), run_id=np.array([r for r, _, _ in new], str),
                        row=np.array([r for _, r, _ in new], np.int32),
                        label=np.array([st.labels[r] if r < len(st.labels) else "" for _, r, _ in new], str),
                        status=np.array(cols["status"], str), message=np.array(cols["message"], str),
                        path=np.array(cols["path"], str), wall_s=np.array(cols["wall_s"]),
                        counters=np.array(cols["counters"], np.int64).reshape(len(new), 4),
                        measures=json.dumps(cols["measures"]), **encode(U))
    atomic_write_bytes(archive.part_dir(st.name) / PROGRESS / f"chunk-{_stamp()}.npz", buf.getvalue())
    return len(new)


@dataclass(frozen=True)
class CheckpointEvery:
    """How often `reproduce run` checkpoints a part's finished runs into the archive: every ``runs`` finished
    runs or ``seconds``, whichever comes first, so a killed job loses at most that."""

    runs: int = EVERY_RUNS
    seconds: float = EVERY_S

    def __post_init__(self) -> None:
        if int(self.runs) < 1 or not float(self.seconds) > 0:
            raise ValidationError(f"reproduce: checkpoint every {self.runs} runs or {self.seconds} s: both must "
                                  "be positive")


class Checkpoints:
    """`reproduce run`'s periodic checkpoint of one part: called with each finished run's record (the
    dispatch's ``on_result``), it archives the finished runs as ``every`` says; :meth:`flush` archives the
    rest."""

    def __init__(self, archive, st, key: dict, every: CheckpointEvery = CheckpointEvery()):
        self.archive, self.st, self.key = archive, st, key
        self.every = every
        self.since, self.t0, self.written = 0, time.monotonic(), 0

    def __call__(self, _record: dict) -> None:
        self.since += 1
        if self.since >= self.every.runs or time.monotonic() - self.t0 >= self.every.seconds:
            self.flush()

    def flush(self) -> None:
        self.written += checkpoint(self.archive, self.st, self.key)
        self.since, self.t0 = 0, time.monotonic()
