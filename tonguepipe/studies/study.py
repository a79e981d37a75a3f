"""A study read back: its design rows, run ids, shared model and run folders (layout: tonguepipe.layout.study).

A run's id is the first 16 hex digits of the sha256 of its two decks and of the shared model, so the
same pattern on the same model is the same run, and any change of input is a new run. study.json keeps
the hashes of the shared model's files and of design.csv as `study create` wrote them: a design.csv
changed since is refused when the study is read, and a changed model by :meth:`Study.check_model` before
`study run` or `harvest` trusts a run (issue 26; `study run --new-model` redoes the runs on it).
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import os
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np

from tonguepipe.errors import StudyError
from tonguepipe.layout.model import ModelDir, ModelFiles, ModelMesh, sha256_file
from tonguepipe.layout.study import RUN_ID_LENGTH, RunDir, StudyDir, is_run_id, read_done

from .designs import Design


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
    strategy: str = "exact"     # how `study run` solves by default (tonguepipe.family.STRATEGIES)
    #: sha256 of the shared model's files as `study create` installed them ({} in older studies)
    model_files: dict = field(default_factory=dict)

    @property
    def n_runs(self) -> int:
        return len(self.run_ids)

    @property
    def files(self) -> StudyDir:
        return StudyDir(self.folder)

    @property
    def model_dir(self) -> Path:
        return self.files.model.folder

    def run(self, run_id: str) -> RunDir:
        return self.files.run(run_id)

    def run_dir(self, run_id: str) -> Path:
        return self.run(run_id).folder

    def status_of(self, run_id: str) -> str:
        """'ok', 'failed' (with done.json) or 'pending'."""
        done = read_done(self.run_dir(run_id))
        return "pending" if done is None else str(done.get("status", "failed"))

    @cached_property
    def model(self) -> ModelDir:
        return ModelDir.read(self.model_dir)

    def mesh(self) -> ModelMesh:
        """The shared model's mesh (its mesh.npz)."""
        return self.model.mesh()

    def model_changes(self) -> list[str]:
        """The shared model's files that differ from what the study's runs were made on ([] if none)."""
        expected = dict(self.model_files) or ({MODEL_FEB: self.model_hash} if self.model_hash else {})
        files = self.files.model
        changed = []
        for name, sha in expected.items():
            p = files.folder / name
            try:
                now = sha256_file(p) if not p.is_symlink() else "symlink"
            except OSError:
                now = "missing"
            if now != sha:
                changed.append(f"{name} ({now if now in ('missing', 'symlink') else 'changed'})")
        return changed

    def check_model(self) -> None:
        """StudyError in one line if the shared model changed after the study was made: its runs' ids and
        answers belong to the old model, so nothing may be solved or harvested on the new one."""
        changed = self.model_changes()
        if changed:
            raise StudyError(f"study {self.name}: its shared model changed after its runs were made "
                             f"({', '.join(f'model/{c}' for c in changed)}); put the old model back, or redo "
                             f"every run on the new one: tonguepipe study run {self.folder} --new-model")


MODEL_FEB = "model.feb"
#: the shared model's files a run's answer depends on: the deck read by every run, the mesh the store and
#: the diagnostics are built on, the description (controls, domains, fixed nodes)
MODEL_INPUTS = ("model.feb", "mesh.npz", "model.json")


def model_files_hashes(files: ModelFiles) -> dict[str, str]:
    """sha256 of each of :data:`MODEL_INPUTS` in a model folder (what study.json keeps)."""
    return {name: sha256_file(files.folder / name) for name in MODEL_INPUTS if (files.folder / name).is_file()}


def load_study(name_or_path: str | os.PathLike) -> Study:
    """Read a study folder (a name under ``runs/`` or a path); :class:`StudyError` if it is not one."""
    from tonguepipe.config import study_path

    files = StudyDir(study_path(name_or_path))
    if not files.is_study():
        raise StudyError(f"{files.folder}: no study here (no {files.study_json.name}); create it with "
                         "`tonguepipe study create`")
    try:
        meta = json.loads(files.study_json.read_text())
        if not isinstance(meta, dict) or not isinstance(meta.get("controls"), list):
            raise ValueError("not a study description")
        for key, typ in (("name", str), ("design", str), ("scheme", str), ("options", dict), ("model_hash", str),
                         ("inputs_hash", str), ("mesh_hash", str), ("strategy", str)):
            if key in meta and not isinstance(meta[key], typ) or (key in ("name", "design") and key not in meta):
                raise ValueError(f"{key!r} missing or not a {typ.__name__}")
        if not all(isinstance(c, str) for c in meta["controls"]):
            raise ValueError("'controls' must be names")
    except (OSError, UnicodeDecodeError, ValueError) as exc:
        raise StudyError(f"{files.study_json}: unreadable ({exc})") from None
    ids, labels, shifts, A = read_design_csv(files.design_csv, meta["controls"])
    want = meta.get("design_sha256")
    if want:
        try:
            now = hashlib.sha256(files.design_csv.read_bytes()).hexdigest()
        except OSError:
            now = ""
        if now and now != want:
            raise StudyError(f"{files.design_csv}: changed after `study create` wrote it (its runs' levels would no "
                             "longer be their decks'); create the study again with the design you want")
    return Study(
        folder=files.folder,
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
        strategy=str(meta.get("strategy", "exact")),
        model_files=meta.get("model_files") if isinstance(meta.get("model_files"), dict) else {},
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
    """A study's design.csv (as `study create` wrote it): run ids, labels, shifts, levels (n_runs, n_controls).

    StudyError naming the line for anything else: a run id that is not a content address (a path such as
    ``../../x`` would point outside the study), a short row, a value that is not a number."""
    try:
        with path.open(newline="", encoding="utf-8") as fh:
            rows = list(csv.reader(fh))
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        raise StudyError(f"{path}: cannot read the study's design ({exc})") from None
    if not rows or rows[0][:3] != ["run_id", "label", "shift_mm"] or rows[0][3:] != list(controls):
        raise StudyError(f"{path}: header does not match the study's controls")
    ids, labels, shifts, levels = [], [], [], []
    for lineno, r in enumerate(rows[1:], start=2):
        if len(r) != 3 + len(controls):
            raise StudyError(f"{path}:{lineno}: {len(r)} fields, the header has {3 + len(controls)}")
        if not is_run_id(r[0]):
            raise StudyError(f"{path}:{lineno}: run id {r[0]!r} is not {RUN_ID_LENGTH} hex digits")
        try:
            shifts.append(float(r[2]) if r[2] else None)
            levels.append([float(v) for v in r[3:]])
        except ValueError:
            raise StudyError(f"{path}:{lineno}: a shift or level is not a number") from None
        ids.append(r[0])
        labels.append(r[1])
    A = np.array(levels, dtype=np.float64).reshape(len(ids), len(controls))
    return ids, labels, shifts, A
