"""Creating a study: the shared model copied in, the design written, two decks per run, content-addressed.

Layout of what is written: :mod:`tonguepipe.layout.study`. A run's id is the first 16 hex digits of the
sha256 of its two decks and of the shared model (so the same pattern on the same model is the same run);
decks are written into a staging folder beside the run folders, hashed, then moved to ``runs/<run_id>``.
``study.json`` is written last: a folder without it is not a study.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path

from tonguepipe import locks
from tonguepipe.atomic import atomic_folder, atomic_write_text
from tonguepipe.errors import StudyError
from tonguepipe.layout.model import ModelDir, ModelFiles
from tonguepipe.layout.study import MODEL_DIR as MODEL_DIR_NAME
from tonguepipe.layout.study import RunDir, StudyDir, check_study_name, run_id_of

from .designs import Design
from .settings import CreateSettings, ModelSource
from .study import design_csv_text, model_files_hashes

#: Designs larger than this need --force (D2's 2,186 runs pass; a 3^14 factorial does not).
MAX_RUNS = 3000
#: Rough solver cost for the dry-run estimate: seconds per node per run on one core. Measured: the bundled
#: solver on the 3,094-node demo mesh, 2.8 s per D1 run (0.9 ms/node); FEBio on the 1,886-node DEV deck
#: 1.8-2.9 s (1-1.5 ms/node). Bigger meshes cost more per node (sparse factorisation): 1.5 ms is a floor.
SECONDS_PER_NODE = 1.5e-3


def _durable(path: Path, text: str) -> None:
    """Study files: atomic and fsync'ed, so a created study survives a crash."""
    atomic_write_text(path, text, durable=True)


def resolve_model(source: ModelSource, out: Path) -> Path:
    """The model to copy into the study: ``source.model_dir`` as is, or one assigned now from its mesh into
    ``out``."""
    model_dir, mesh, anatomy = source.model_dir, source.mesh, source.anatomy
    if model_dir is not None:
        src = ModelFiles(Path(model_dir))
        if not src.is_complete():
            raise StudyError(f"{src.folder}: not a whole model folder (needs {src.model_json.name}, "
                             f"{src.model_feb.name} and {src.mesh_npz.name} from `tonguepipe assign`)")
        return src.folder
    if mesh is None:
        raise StudyError("give the model: --model MODEL_DIR, or --mesh MESH (with --anatomy) and --scheme")
    mesh_p = Path(mesh)
    if not mesh_p.exists() and not Path(str(mesh_p) + "_node.ascii").exists():
        raise StudyError(f"{mesh_p}: mesh not found")
    if anatomy is None:
        anatomy = _anatomy_of_mesh(mesh_p)
    return assign_model(mesh_p, Path(anatomy), source.scheme, source.hyoid, out)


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
            f"time: about {duration_text(self.cpu_seconds)} of CPU, {duration_text(self.cpu_seconds / max(jobs, 1))} "
            f"on {jobs} workers (estimate: {SECONDS_PER_NODE * 1e3:.1f} ms per node per run)"
        )


def duration_text(seconds: float) -> str:
    """A duration in the unit that reads best: ``45 s``, ``12 min``, ``3.2 h``, ``4.5 days``."""
    s = max(0.0, float(seconds))
    if s < 59.5:
        return f"{s:.0f} s" if s >= 9.5 else f"{s:.1f} s"
    if s < 59.5 * 60:
        return f"{s / 60:.0f} min"
    if s < 48 * 3600:
        return f"{s / 3600:.1f} h"
    return f"{s / 86400:.1f} days"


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


def write_run_decks(model_dir: Path, levels: dict, run: RunDir, model_hash: str, *, shift=None,
                    stresses: bool = False, writer: DeckWriter | None = None) -> str:
    """A run's two decks in ``run``'s folder, run.feb (auto stepping) and fallback/run.feb (fixed stepping,
    what a failed run is retried with), both with the run's bone shift and stress output; returns the run id
    they make (:func:`~tonguepipe.layout.study.run_id_of`: the same pattern on the same model is the same
    run, in a study and in the viewer's solves alike). ``writer``: what writes one deck (default
    tonguepipe.deck.write_run_deck)."""
    from tonguepipe.deck.run import DeckOptions

    writer = writer or _default_deck_writer()
    auto = DeckOptions(stepping="auto", shift_mm=shift, stresses=stresses)
    writer(model_dir, levels, run.deck.parent, options=auto)
    writer(model_dir, levels, run.fallback_deck.parent, options=replace(auto, stepping="fixed"))
    return run_id_of(run.decks, model_hash)


def create_study(name: str, settings: CreateSettings, *, root: str | os.PathLike | None = None,
                 deck_writer: DeckWriter | None = None, log: Callable[[str], None] | None = None) -> Plan:
    """Create (or complete) the study ``name``: its design, the shared model and two decks per run.

    ``settings`` (:class:`~tonguepipe.studies.settings.CreateSettings`): the design, the model and the
    options. Re-creating a study with the same inputs only writes what is missing; the same name with
    different inputs is a :class:`StudyError` unless ``settings.force``. ``settings.dry_run`` only returns the
    :class:`Plan`. ``root``: the folder of a relative ``name`` (default: the configured runs folder);
    ``deck_writer``: what writes a run's decks (default tonguepipe.deck.write_run_deck); ``log``: progress
    lines.
    """
    from tonguepipe.config import study_path

    stresses, force = settings.stresses, settings.force

    given = str(name)
    check_study_name(given if given in ("", ".", "..") else Path(given).name)
    folder = Path(root) / name if root is not None and not Path(name).is_absolute() else study_path(name)
    files = StudyDir(folder)
    name = folder.name
    _check_not_foreign(files)
    say = log or (lambda _msg: None)
    staging = folder.parent / f".{name}.model.{os.getpid()}"
    try:
        src = resolve_model(settings.model, staging)
        model = ModelDir.read(src)
        controls = list(model.controls)
        des = settings.design.make(controls)
        check_model_expresses(des, {"hyoid": model.hyoid}, src)
        n_nodes, n_el = model.n_nodes, model.n_el
        est = estimate(des, n_nodes, n_el, stresses=stresses)
        plan = Plan(name, folder, des, n_nodes, n_el, est["store"], est["folders"], est["peak_logs"], est["cpu_s"])
        if settings.dry_run:
            return plan
        if des.n_runs > MAX_RUNS and not force:
            raise StudyError(f"design {des.name} has {des.n_runs} runs, over the cap of {MAX_RUNS}: "
                             "check it with --dry-run, then pass --force")
        model_hash = model.model_hash()
        options = settings.recorded_options(des.notes)
        inputs = {"design": des.name, "controls": controls, "model_hash": model_hash,
                  "levels": des.levels.round(12).tolist(), "shift_mm": list(des.shift_mm), "options": options}
        inputs_hash = hashlib.sha256(json.dumps(inputs, sort_keys=True).encode()).hexdigest()[:16]
        new_study = not files.folder.exists()
        try:
            _claim(files)
            with locks.hold(files.lock, f"study {name}"):
                _remove_leftovers(files)
                _check_clash(files, inputs_hash, force)
                files.runs.mkdir(parents=True, exist_ok=True)
                _install_model(model, files.model, model_hash)
                run_ids, reused = _write_all_decks(files, des, model_hash, stresses,
                                                   deck_writer or _default_deck_writer(), say)
                _write_study(files, name, des, model, controls, model_hash, inputs_hash, options, run_ids,
                             settings.strategy)
        except Exception:
            if new_study:  # a create that fails on a new study leaves no partial study behind (issue 12)
                shutil.rmtree(files.folder, ignore_errors=True)
            raise
        plan.created, plan.reused = True, reused
        return plan
    finally:
        if staging.exists():
            shutil.rmtree(staging, ignore_errors=True)


def _write_study(files: StudyDir, name: str, des: Design, model: ModelDir, controls: list[str], model_hash: str,
                 inputs_hash: str, options: dict, run_ids: list[str], strategy: str = "exact") -> None:
    meta = {
        "name": name,
        "design": des.name,
        "scheme": model.scheme,
        "controls": controls,
        "model": files.model.folder.name,
        "mesh_hash": model.mesh_hash,
        "model_hash": model_hash,
        # what `study run` and `harvest` check before they trust a run (issue 26): the shared model's files
        # and the design as written here
        "model_files": model_files_hashes(files.model),
        "inputs_hash": inputs_hash,
        "n_runs": des.n_runs,
        "options": options,
        "strategy": strategy,
        "created": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
    }
    text = design_csv_text(run_ids, des)
    _durable(files.design_csv, text)
    meta["design_sha256"] = hashlib.sha256(text.encode()).hexdigest()
    # study.json last: a study without it is not a study, so a killed create leaves nothing to trust.
    _durable(files.study_json, json.dumps(meta, indent=1))


def _check_not_foreign(files: StudyDir) -> None:
    """StudyError if the folder exists, holds something, and is not a study (nor one being created here)."""
    if files.folder.exists() and not files.folder.is_dir():
        raise StudyError(f"{files.folder} exists and is not a folder: choose another name")
    if files.folder.is_dir() and not files.is_ours() and any(files.folder.iterdir()):
        raise StudyError(f"{files.folder} exists and is not a study (no {files.study_json.name}): choose another "
                         "name; nothing there was changed")


def check_model_expresses(design: Design, model: dict, model_dir: Path) -> None:
    """StudyError, before anything is written, if the model cannot run every row of ``design``: a bone shift
    (hyoid/jaw phase, §6.1.1, §6.2.3) needs a model assigned with the hyoid and mandible node sets."""
    shifted = [i for i, s in enumerate(design.shift_mm) if s is not None and s != 0]
    if shifted and not model.get("hyoid"):
        raise StudyError(f"design {design.name}: {len(shifted)} of its {design.n_runs} runs shift the hyoid/jaw "
                         f"(e.g. run {shifted[0] + 1}: {design.shift_mm[shifted[0]]:g} mm), but the model "
                         f"{model_dir} has no hyoid/mandible node sets; assign it with --hyoid")


def _claim(files: StudyDir) -> None:
    """Make the folder (if new) and mark it as a study being created, so a killed create may be resumed."""
    _check_not_foreign(files)
    files.folder.mkdir(parents=True, exist_ok=True)
    if not files.marker.exists():
        _durable(files.marker, "a tonguepipe study folder (see study.json)\n")


def _check_clash(files: StudyDir, inputs_hash: str, force: bool) -> None:
    if not files.is_study():
        return
    old = json.loads(files.study_json.read_text()).get("inputs_hash")
    if old != inputs_hash and not force:
        raise StudyError(f"study {files.name} exists at {files.folder} with different inputs (design, model or "
                         "options); choose another name or pass --force to replace its design")
    if old != inputs_hash and files.store.exists():
        files.store.unlink()  # its rows belong to the old design


def _remove_leftovers(files: StudyDir) -> None:
    """What a killed `study create` left (issue 26): deck staging folders, a half-copied model, temporary files
    of atomic writes in the study folder, and model staging folders beside it whose creator is dead. Called
    holding the study's lock (so no other create, run or harvest of the study is live)."""
    for d in [*files.runs.glob(".staging-*"), *files.folder.glob(f".{MODEL_DIR_NAME}.*.tmp")]:
        shutil.rmtree(d, ignore_errors=True)
    keep = {files.lock.name, files.marker.name}
    for p in files.folder.iterdir():
        if p.name.startswith(".") and p.name not in keep and p.is_file() and not p.is_symlink():
            p.unlink()
    for d in files.folder.parent.glob(f".{files.name}.model.*"):
        pid = d.name.rsplit(".", 1)[-1]
        if pid.isdigit() and not _alive(int(pid)):
            shutil.rmtree(d, ignore_errors=True)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _install_model(src: ModelDir, dst: ModelFiles, model_hash: str) -> None:
    if dst.is_complete() and ModelDir.read(dst.folder).model_hash() == model_hash:
        return
    with atomic_folder(dst.folder) as tmp:
        shutil.copytree(src.folder, tmp, dirs_exist_ok=True)


def _write_all_decks(files: StudyDir, des: Design, model_hash: str, stresses: bool, writer: DeckWriter,
                     say: Callable[[str], None]) -> tuple[list[str], int]:
    """Write each run's decks into a staging folder next to the run folders (same depth, so relative
    ``from=`` paths stay valid), hash them, and move them to runs/<run_id> unless that exists."""
    ids, reused = [], 0
    for i in range(des.n_runs):
        tmp = files.staging(str(os.getpid()))
        if tmp.exists():
            shutil.rmtree(tmp)
        tmp.mkdir()
        rid = write_run_decks(files.model.folder, des.row_levels(i), RunDir(tmp), model_hash,
                              shift=des.shift_mm[i], stresses=stresses, writer=writer)
        target = files.run(rid).folder
        if target.is_symlink() or target.is_file():
            target.unlink()  # a file or a link where the run folder belongs: the run is written anew
        if target.exists():
            shutil.rmtree(tmp)
            reused += 1
        else:
            os.replace(tmp, target)
        ids.append(rid)
        if (i + 1) % 500 == 0:
            say(f"{i + 1}/{des.n_runs} decks")
    return ids, reused


def adopt_new_model(st, say: Callable[[str], None] | None = None) -> int:
    """Redo a study on its changed shared model (`study run --new-model`): each run gets the id its decks
    have on the new model, its old verdict and answer are removed (history.jsonl is kept), design.csv and
    study.json are rewritten and results.h5 (the old model's answers) is removed. Returns the number of runs
    whose id changed. Call it holding the study's lock."""
    from .study import Study, load_study, model_files_hashes

    assert isinstance(st, Study)
    files = st.files
    model = ModelDir.read(files.model.folder)
    model_hash = model.model_hash()
    mapping: dict[str, str] = {}
    for rid in dict.fromkeys(st.run_ids):
        run = st.run(rid)
        new = run_id_of(run.decks, model_hash)
        mapping[rid] = new
        with locks.hold(run.lock, f"run {rid}"):
            for p in (run.done, run.final, *run.logs(), *(Path(str(q) + ".gz") for q in (run.log, run.fallback_deck.parent / "run.log"))):
                p.unlink(missing_ok=True)
        if new != rid:
            target = files.run(new).folder
            if target.exists():
                shutil.rmtree(target)
            os.replace(run.folder, target)
    meta = json.loads(files.study_json.read_text())
    csv_text = files.design_csv.read_text()
    for old, new in mapping.items():
        csv_text = csv_text.replace(old, new)
    inputs = {"design": st.design, "controls": st.controls, "model_hash": model_hash,
              "levels": st.activations.round(12).tolist(), "shift_mm": list(st.shift_mm), "options": st.options}
    files.store.unlink(missing_ok=True)
    meta.update(model_hash=model_hash, mesh_hash=model.mesh_hash, model_files=model_files_hashes(files.model),
                inputs_hash=hashlib.sha256(json.dumps(inputs, sort_keys=True).encode()).hexdigest()[:16],
                design_sha256=hashlib.sha256(csv_text.encode()).hexdigest())
    _durable(files.design_csv, csv_text)
    _durable(files.study_json, json.dumps(meta, indent=1))
    changed = sum(old != new for old, new in mapping.items())
    if say is not None:
        say(f"study {st.name}: {len(mapping)} runs to redo on the new model ({changed} new run ids)")
    load_study(files.folder)  # it reads back
    return changed
