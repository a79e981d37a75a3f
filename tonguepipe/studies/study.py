"""A study on disk: design + shared model + one content-addressed run folder per pattern.

Layout (docs/INTERFACES.md §5)::

    <study>/study.json        name, design, scheme, controls, options, inputs hash
    <study>/design.csv        run_id, label, shift_mm and one column per control (MPa), one row per run
    <study>/model/            the shared model (model.feb, model.json, ...)
    <study>/runs/<run_id>/    run.feb (auto stepping), fallback/run.feb (fixed 20 x 0.005 s),
                              run.log, done.json (written last, atomically), history.jsonl
    <study>/results.h5        the results store (harvest)

A run's id is the first 16 hex digits of the sha256 of its two decks and of the shared model, so the
same pattern on the same model is the same run, and any change of input is a new run.
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import os
import shutil
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np

from tonguepipe.atomic import atomic_write_text as _atomic_write_text
from tonguepipe.errors import InputFileError, StudyError

from .designs import Design, make_design

STUDY_FILE = "study.json"
DESIGN_FILE = "design.csv"
DONE_FILE = "done.json"
MODEL_DIR = "model"
RUNS_DIR = "runs"
FALLBACK_DIR = "fallback"
#: Designs larger than this need --force (D2's 2,186 runs pass; a 3^14 factorial does not).
MAX_RUNS = 3000
#: Rough solver cost for the dry-run estimate: seconds per node per run on one core. Measured: the bundled
#: solver on the 3,094-node demo mesh, 2.8 s per D1 run (0.9 ms/node); FEBio on the 1,886-node DEV deck
#: 1.8-2.9 s (1-1.5 ms/node). Bigger meshes cost more per node (sparse factorisation): 1.5 ms is a floor.
SECONDS_PER_NODE = 1.5e-3


# ----------------------------------------------------------------------------------------- file helpers


def atomic_write_text(path: Path, text: str) -> None:
    """Study files and completion markers: atomic and fsync'ed, so a finished run survives a crash."""
    _atomic_write_text(path, text, durable=True)


def sha256_file(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        while chunk := fh.read(1 << 20):
            h.update(chunk)
    return h.hexdigest()


def read_done(run_dir: Path) -> dict | None:
    """A run's done.json, or None while it has not finished (or the marker is unreadable)."""
    p = Path(run_dir) / DONE_FILE
    try:
        return json.loads(p.read_text())
    except FileNotFoundError:
        return None
    except (OSError, json.JSONDecodeError):
        return None  # cannot happen with atomic writes; treat as unfinished so it reruns


# ------------------------------------------------------------------------------------------- the study


@dataclass
class Study:
    """A study folder, read back. Rows are in design order; ``run_ids[i]`` is row i's run."""

    folder: Path
    name: str
    design: str
    scheme: str
    controls: list[str]
    run_ids: list[str]
    activations: np.ndarray  # (n_runs, n_controls) MPa
    labels: list[str]
    shift_mm: list[float | None]
    options: dict = field(default_factory=dict)
    mesh_hash: str = ""
    model_hash: str = ""
    inputs_hash: str = ""

    @property
    def n_runs(self) -> int:
        return len(self.run_ids)

    @property
    def model_dir(self) -> Path:
        return self.folder / MODEL_DIR

    def run_dir(self, run_id: str) -> Path:
        return self.folder / RUNS_DIR / run_id

    def status_of(self, run_id: str) -> str:
        """'ok', 'failed' (with done.json) or 'pending'."""
        done = read_done(self.run_dir(run_id))
        return "pending" if done is None else str(done.get("status", "failed"))

    @cached_property
    def model(self) -> dict:
        p = self.model_dir / "model.json"
        try:
            return json.loads(p.read_text())
        except (OSError, json.JSONDecodeError) as exc:
            raise InputFileError(f"{p}: cannot read the model description ({exc})") from exc

    def mesh_arrays(self) -> dict[str, np.ndarray]:
        """points (n_nodes, 3) mm, tets (n_el, 4) 0-based, node_ids (n_nodes,) FEBio ids and
        surface_nodes (0-based) of the shared model, read from its model.feb."""
        return read_feb_mesh(self.model_dir / "model.feb", model=self.model, model_dir=self.model_dir)


def load_study(name_or_path: str | os.PathLike) -> Study:
    """Read a study folder (a name under ``runs/`` or a path); :class:`StudyError` if it is not one."""
    from tonguepipe.config import study_path

    folder = study_path(name_or_path)
    sj = folder / STUDY_FILE
    if not sj.is_file():
        raise StudyError(f"{folder}: no study here (no {STUDY_FILE}); create it with `tonguepipe study create`")
    meta = json.loads(sj.read_text())
    ids, labels, shifts, A = read_design_csv(folder / DESIGN_FILE, meta["controls"])
    return Study(
        folder=folder,
        name=meta["name"],
        design=meta["design"],
        scheme=meta.get("scheme", ""),
        controls=list(meta["controls"]),
        run_ids=ids,
        activations=A,
        labels=labels,
        shift_mm=shifts,
        options=meta.get("options", {}),
        mesh_hash=meta.get("mesh_hash", ""),
        model_hash=meta.get("model_hash", ""),
        inputs_hash=meta.get("inputs_hash", ""),
    )


def design_csv_text(run_ids: list[str], design: Design) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["run_id", "label", "shift_mm", *design.controls])
    for i, rid in enumerate(run_ids):
        s = design.shift_mm[i]
        w.writerow([rid, design.labels[i], "" if s is None else repr(float(s)),
                    *(repr(float(v)) for v in design.levels[i])])
    return buf.getvalue()


def read_design_csv(path: Path, controls: list[str]) -> tuple[list[str], list[str], list, np.ndarray]:
    try:
        with path.open(newline="") as fh:
            rows = list(csv.reader(fh))
    except OSError as exc:
        raise StudyError(f"{path}: cannot read the study's design ({exc})") from exc
    header = rows[0]
    if header[:3] != ["run_id", "label", "shift_mm"] or header[3:] != list(controls):
        raise StudyError(f"{path}: header does not match the study's controls")
    ids = [r[0] for r in rows[1:]]
    labels = [r[1] for r in rows[1:]]
    shifts = [float(r[2]) if r[2] else None for r in rows[1:]]
    A = np.array([[float(v) for v in r[3:]] for r in rows[1:]], dtype=np.float64).reshape(len(ids), len(controls))
    return ids, labels, shifts, A


# ------------------------------------------------------------------------------------------ the model


def read_feb_mesh(feb: Path, *, model: dict | None = None, model_dir: Path | None = None) -> dict[str, np.ndarray]:
    """Nodes and tet4 elements of a .feb file (spec 4.0 ``<Mesh>`` or 2.5 ``<Geometry>``).

    Returns points (n_nodes, 3) mm, tets (n_el, 4) 0-based (element-id order), node_ids (n_nodes,) the
    FEBio ids, surface_nodes (0-based; from model.json's surface_nodes_file, else the boundary of the tets).
    """
    from lxml import etree

    if not feb.is_file():
        raise InputFileError(f"{feb}: the model's .feb file is missing")
    ids, xyz, eids, conn = [], [], [], []
    try:
        for _, el in etree.iterparse(str(feb), events=("end",), tag=("node", "elem")):
            if el.tag == "node":
                ids.append(int(el.get("id")))
                xyz.append(el.text)
            else:
                eids.append(int(el.get("id")))
                conn.append(el.text)
            el.clear()
    except etree.XMLSyntaxError as exc:
        raise InputFileError(f"{feb}: not a readable .feb file ({exc})") from exc
    if not ids or not eids:
        raise InputFileError(f"{feb}: no nodes or elements in the model")
    node_ids = np.array(ids, dtype=np.int64)
    points = np.array(",".join(xyz).replace(" ", "").split(","), dtype=np.float64).reshape(-1, 3)
    raw = np.array(",".join(conn).replace(" ", "").split(","), dtype=np.int64)
    if raw.size != 4 * len(eids):
        raise InputFileError(f"{feb}: only tet4 meshes are supported")
    order = np.argsort(node_ids)
    node_ids, points = node_ids[order], points[order]
    lookup = np.full(int(node_ids.max()) + 1, -1, np.int64)
    lookup[node_ids] = np.arange(len(node_ids))
    tets = lookup[raw.reshape(-1, 4)][np.argsort(np.array(eids))]
    surf = None
    if model and model_dir and model.get("surface_nodes_file"):
        p = model_dir / model["surface_nodes_file"]
        if p.is_file():
            surf = np.loadtxt(p, dtype=np.int64, ndmin=1)
    if surf is None:
        from tonguepipe.mesh.surface import boundary_nodes

        surf = np.asarray(boundary_nodes(tets), dtype=np.int64)
    return {"points": points, "tets": tets, "node_ids": node_ids, "surface_nodes": surf}


def resolve_model(*, model_dir: str | os.PathLike | None, mesh: str | os.PathLike | None,
                  anatomy: str | os.PathLike | None, scheme: str, hyoid: bool, out: Path) -> Path:
    """The model to copy into the study: ``model_dir`` as is, or one assigned now from ``mesh``."""
    if model_dir is not None:
        src = Path(model_dir)
        if not (src / "model.json").is_file() or not (src / "model.feb").is_file():
            raise StudyError(f"{src}: not a model folder (needs model.json and model.feb from `tonguepipe assign`)")
        return src
    if mesh is None:
        raise StudyError("give the model: --model MODEL_DIR, or --mesh MESH (with --anatomy) and --scheme")
    mesh_p = Path(mesh)
    if not mesh_p.exists() and not Path(str(mesh_p) + "_node.ascii").exists():
        raise StudyError(f"{mesh_p}: mesh not found")
    if anatomy is None:
        anatomy = _anatomy_of_mesh(mesh_p)
    return assign_model(mesh_p, Path(anatomy), scheme, hyoid, out)


def _anatomy_of_mesh(mesh: Path) -> Path:
    """The anatomy a mesh folder was built from (its mesh.json), so --anatomy may be left out."""
    mj = (mesh if mesh.is_dir() else mesh.parent) / "mesh.json"
    try:
        meta = json.loads(mj.read_text())
    except (OSError, json.JSONDecodeError):
        raise StudyError(f"{mesh}: give --anatomy DIR (the mesh's mesh.json does not name its anatomy)") from None
    src = meta.get("source") if isinstance(meta.get("source"), dict) else {}
    for key in ("anatomy", "source_anatomy", "source"):
        v = src.get(key) if key in src else meta.get(key)
        if isinstance(v, dict):
            v = v.get("path") or v.get("folder")
        if isinstance(v, str) and Path(v).is_dir():
            return Path(v)
    raise StudyError(f"{mesh}: give --anatomy DIR (the mesh's mesh.json does not name an existing anatomy)")


def assign_model(mesh: Path, anatomy: Path, scheme: str, hyoid: bool, out: Path) -> Path:
    """Run AssignProperties (docs/INTERFACES.md §3) into ``out``; returns ``out``."""
    try:
        from tonguepipe.deck.model_dir import build_model_dir
    except ImportError as exc:
        raise StudyError(f"AssignProperties is not available ({exc}); give --model MODEL_DIR") from exc
    build_model_dir(mesh, anatomy, scheme, out, hyoid=hyoid)
    return out


# ---------------------------------------------------------------------------------------- create


@dataclass
class Plan:
    """What `study create` will make (or has made): counts and estimates shown by --dry-run."""

    name: str
    folder: Path
    design: Design
    n_nodes: int
    n_el: int
    store_bytes: int
    run_folders_bytes: int
    peak_log_bytes: int
    cpu_seconds: float
    created: bool = False
    reused: int = 0

    def summary(self, jobs: int = 2) -> str:
        return (
            f"study {self.name}: design {self.design.name}, {self.design.n_runs} runs over "
            f"{len(self.design.controls)} controls; mesh {self.n_nodes} nodes, {self.n_el} elements\n"
            f"disk: store {_size(self.store_bytes)} (float32), run folders after harvest "
            f"{_size(self.run_folders_bytes)} (text logs, only if kept with --no-archive: up to "
            f"{_size(self.peak_log_bytes)})\n"
            f"time: about {self.cpu_seconds / 3600:.2f} CPU-hours, {self.cpu_seconds / max(jobs, 1) / 3600:.2f} h "
            f"on {jobs} workers (estimate: {SECONDS_PER_NODE * 1e3:.1f} ms per node per run)"
        )


def _size(n: float) -> str:
    for unit, scale in (("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if n >= scale:
            return f"{n / scale:.2f} {unit}"
    return f"{int(n)} B"


def estimate(design: Design, n_nodes: int, n_el: int, *, stresses: bool = False, deck_bytes: int = 6000) -> dict:
    """Disk and time estimates (bytes, CPU seconds) for a design on a mesh.

    Store: n_runs x n_nodes x 3 float32 (+ n_el x 6 float32 stresses). A harvested run folder keeps its
    decks, a record-stripped gzipped log (~20 kB) and the final arrays compressed (~0.9 of their float32
    size), so the folders stay under the store. Before harvest a log holds the t = 0 and final records as
    text (~55 bytes per node and record).
    """
    n = design.n_runs
    per_run = n_nodes * 3 * 4 + (n_el * 6 * 4 if stresses else 0)
    store = n * per_run + n_nodes * 3 * 8 + n_el * 4 * 8
    folders = int(n * (0.9 * per_run + 20_000 + 2 * deck_bytes))
    peak = int(n * (2 * 55 * n_nodes + (2 * 110 * n_el if stresses else 0) + 50_000))
    return {"store": int(store), "folders": folders, "peak_logs": peak, "cpu_s": n * SECONDS_PER_NODE * n_nodes}


DeckWriter = Callable[..., Path]


def _default_deck_writer() -> DeckWriter:
    try:
        from tonguepipe.deck import write_run_deck
    except ImportError as exc:
        raise StudyError(f"tonguepipe.deck.write_run_deck is not available ({exc})") from exc
    return write_run_deck


def _write_decks(writer: DeckWriter, model_dir: Path, levels: dict, out: Path, *, shift, stresses) -> None:
    kwargs = {}
    if shift is not None:
        kwargs["shift_mm"] = shift
    if stresses:
        kwargs["stresses"] = True
    writer(model_dir, levels, out, stepping="auto", **kwargs)
    writer(model_dir, levels, out / FALLBACK_DIR, stepping="fixed", **kwargs)


def _run_id(tmp: Path, model_hash: str) -> str:
    h = hashlib.sha256(model_hash.encode())
    for p in (tmp / "run.feb", tmp / FALLBACK_DIR / "run.feb"):
        h.update(p.read_bytes())
    return h.hexdigest()[:16]


def create_study(
    name: str,
    *,
    design: str,
    model_dir: str | os.PathLike | None = None,
    mesh: str | os.PathLike | None = None,
    anatomy: str | os.PathLike | None = None,
    scheme: str = "symmetric",
    hyoid: bool = False,
    csv_path: str | os.PathLike | None = None,
    levels: list[float] | None = None,
    samples: int | None = None,
    seed: int = 0,
    from_study: str | None = None,
    stresses: bool = False,
    dry_run: bool = False,
    force: bool = False,
    root: str | os.PathLike | None = None,
    deck_writer: DeckWriter | None = None,
    log: Callable[[str], None] | None = None,
) -> Plan:
    """Create (or complete) the study ``name``: its design, the shared model and two decks per run.

    Re-creating a study with the same inputs only writes what is missing; the same name with different
    inputs is a :class:`StudyError` unless ``force``. ``dry_run`` only returns the :class:`Plan`.
    """
    from tonguepipe.config import study_path

    folder = Path(root) / name if root is not None and not Path(name).is_absolute() else study_path(name)
    name = folder.name
    say = log or (lambda _msg: None)
    staging = folder.parent / f".{name}.model.{os.getpid()}"
    try:
        src = resolve_model(model_dir=model_dir, mesh=mesh, anatomy=anatomy, scheme=scheme, hyoid=hyoid,
                            out=staging)
        model = json.loads((src / "model.json").read_text())
        controls = list(model["controls"])
        des = make_design(design, controls, csv_path=csv_path, levels=levels, samples=samples, seed=seed,
                          from_study=from_study)
        check_model_expresses(des, model, src)
        n_nodes, n_el = int(model.get("n_nodes", 0)), int(model.get("n_el", 0))
        est = estimate(des, n_nodes, n_el, stresses=stresses)
        plan = Plan(name, folder, des, n_nodes, n_el, est["store"], est["folders"], est["peak_logs"], est["cpu_s"])
        if dry_run:
            return plan
        if des.n_runs > MAX_RUNS and not force:
            raise StudyError(f"design {des.name} has {des.n_runs} runs, over the cap of {MAX_RUNS}: "
                             "check it with --dry-run, then pass --force")
        model_hash = sha256_file(src / "model.feb")
        options = {"stresses": bool(stresses), "hyoid": bool(hyoid), "seed": seed, "samples": samples,
                   "levels": levels, "from_study": from_study, "notes": des.notes}
        inputs = {"design": des.name, "controls": controls, "model_hash": model_hash,
                  "levels": des.levels.round(12).tolist(), "shift_mm": list(des.shift_mm), "options": options}
        inputs_hash = hashlib.sha256(json.dumps(inputs, sort_keys=True).encode()).hexdigest()[:16]
        _check_clash(folder, inputs_hash, force)
        new_study = not folder.exists()
        try:
            (folder / RUNS_DIR).mkdir(parents=True, exist_ok=True)
            _install_model(src, folder / MODEL_DIR, model_hash)
            run_ids, reused = _write_all_decks(folder, des, model_hash, stresses,
                                               deck_writer or _default_deck_writer(), say)
        except BaseException:
            if new_study:  # a failed create of a new study leaves no partial study behind
                shutil.rmtree(folder, ignore_errors=True)
            raise
        meta = {
            "name": name,
            "design": des.name,
            "scheme": model.get("scheme", scheme),
            "controls": controls,
            "model": MODEL_DIR,
            "mesh_hash": model.get("mesh_hash", ""),
            "model_hash": model_hash,
            "inputs_hash": inputs_hash,
            "n_runs": des.n_runs,
            "options": options,
            "created": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        }
        atomic_write_text(folder / DESIGN_FILE, design_csv_text(run_ids, des))
        # study.json last: a study without it is not a study, so a killed create leaves nothing to trust.
        atomic_write_text(folder / STUDY_FILE, json.dumps(meta, indent=1))
        plan.created, plan.reused = True, reused
        return plan
    finally:
        if staging.exists():
            shutil.rmtree(staging, ignore_errors=True)


def check_model_expresses(design: Design, model: dict, model_dir: Path) -> None:
    """StudyError, before anything is written, if the model cannot run every row of ``design``: a bone shift
    (hyoid/jaw phase, §6.1.1, §6.2.3) needs a model assigned with the hyoid and mandible node sets."""
    shifted = [i for i, s in enumerate(design.shift_mm) if s is not None and s != 0]
    if shifted and not model.get("hyoid"):
        raise StudyError(f"design {design.name}: {len(shifted)} of its {design.n_runs} runs shift the hyoid/jaw "
                         f"(e.g. run {shifted[0] + 1}: {design.shift_mm[shifted[0]]:g} mm), but the model "
                         f"{model_dir} has no hyoid/mandible node sets; assign it with --hyoid")


def _check_clash(folder: Path, inputs_hash: str, force: bool) -> None:
    sj = folder / STUDY_FILE
    if not sj.is_file():
        return
    old = json.loads(sj.read_text()).get("inputs_hash")
    if old != inputs_hash and not force:
        raise StudyError(f"study {folder.name} exists at {folder} with different inputs (design, model or "
                         "options); choose another name or pass --force to replace its design")
    if old != inputs_hash:
        store = folder / "results.h5"
        if store.exists():
            store.unlink()  # its rows belong to the old design


def _install_model(src: Path, dst: Path, model_hash: str) -> None:
    if (dst / "model.feb").is_file() and sha256_file(dst / "model.feb") == model_hash:
        return
    tmp = dst.with_name(f".{dst.name}.{os.getpid()}.tmp")
    if tmp.exists():
        shutil.rmtree(tmp)
    shutil.copytree(src, tmp)
    if dst.exists():
        shutil.rmtree(dst)
    os.replace(tmp, dst)


def _write_all_decks(folder: Path, des: Design, model_hash: str, stresses: bool, writer: DeckWriter,
                     say: Callable[[str], None]) -> tuple[list[str], int]:
    """Write each run's decks into a staging folder next to the run folders (same depth, so relative
    ``from=`` paths stay valid), hash them, and move them to runs/<run_id> unless that exists."""
    runs = folder / RUNS_DIR
    model_dir = folder / MODEL_DIR
    ids, reused = [], 0
    for i in range(des.n_runs):
        tmp = runs / f".staging-{os.getpid()}"
        if tmp.exists():
            shutil.rmtree(tmp)
        tmp.mkdir()
        _write_decks(writer, model_dir, des.row_levels(i), tmp, shift=des.shift_mm[i], stresses=stresses)
        rid = _run_id(tmp, model_hash)
        target = runs / rid
        if target.exists():
            shutil.rmtree(tmp)
            reused += 1
        else:
            os.replace(tmp, target)
        ids.append(rid)
        if (i + 1) % 500 == 0:
            say(f"{i + 1}/{des.n_runs} decks")
    return ids, reused
