"""A study folder and its run folders (docs/INTERFACES.md §5): every file name, ``done.json``, the run id.

Layout::

    <study>/study.json        name, design, scheme, controls, options, inputs hash (written last)
    <study>/design.csv        run_id, label, shift_mm and one column per control (MPa), one row per run
    <study>/model/            the shared model (a model folder, :mod:`tonguepipe.layout.model`)
    <study>/runs/<run_id>/    a run folder (:class:`RunDir`)
    <study>/results.h5        the results store (harvest)
    <study>/slurm/            the job-array script and its task logs
    <study>/analysis/         tables, figures and summaries of the analyses
    <study>/verify.json       `study run --verify N`: runs re-solved along FEBio's path and their |Δu|
    <study>/.lock             held (flock) by the one `study run` or `harvest` writing the study
    <study>/.tonguepipe-study written first by `study create`: the folder is a study (being) created

A run folder::

    run.feb                   the run deck (auto stepping)
    fallback/run.feb          the retry deck (fixed 20 x 0.005 s)
    run.log, run.log.gz       each deck's FEBio-format log beside it (gzipped once archived)
    final.npz                 the final arrays of an ok run (kept when the log is archived)
    history.jsonl             one line per finished attempt of the run
    done.json                 the verdict, written last and atomically: a run without it is unfinished
    .lock                     held (flock) by the one worker solving the run

A run's id is the first 16 hex digits of the sha256 of its two decks and of the shared model
(:data:`RUN_ID_PATTERN`), so the same pattern on the same model is the same run.
"""

from __future__ import annotations

import hashlib
import json
import re
from dataclasses import dataclass
from pathlib import Path

from tonguepipe.atomic import atomic_write_text
from tonguepipe.errors import StudyError

from .model import ModelFiles

STUDY_JSON = "study.json"
DESIGN_CSV = "design.csv"
MODEL_DIR = "model"
RUNS_DIR = "runs"
STORE = "results.h5"
SLURM_DIR = "slurm"
ANALYSIS_DIR = "analysis"
LOCK = ".lock"
MARKER = ".tonguepipe-study"
VERIFY = "verify.json"

RUN_DECK = "run.feb"
FALLBACK_DIR = "fallback"
LOG = "run.log"
DONE = "done.json"
HISTORY = "history.jsonl"
FINAL = "final.npz"

#: A run id: 16 lower-case hex digits (a content address).
RUN_ID_PATTERN = re.compile(r"[0-9a-f]{16}")
RUN_ID_LENGTH = 16
#: A study's name (its folder's name): letters, digits, '.', '_', '-', starting with a letter or digit. It
#: goes into file names, job names and batch scripts, so nothing that a shell or a path would read.
STUDY_NAME_PATTERN = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]{0,99}")


def is_run_id(text: str) -> bool:
    return isinstance(text, str) and RUN_ID_PATTERN.fullmatch(text) is not None


def check_study_name(name: str) -> str:
    """``name`` if it is a safe study name (see STUDY_NAME_PATTERN); StudyError saying why not."""
    if name in ("", ".", ".."):
        raise StudyError(f"study name {name!r}: give a name (a folder under runs/ or a path ending in one)")
    if STUDY_NAME_PATTERN.fullmatch(name) is None:
        raise StudyError(f"study name {name!r}: use letters, digits, '.', '_' and '-' only, starting with a "
                         "letter or digit (at most 100 characters)")
    return name


@dataclass(frozen=True)
class RunDir:
    """The files of one run folder."""

    folder: Path

    @property
    def run_id(self) -> str:
        return self.folder.name

    @property
    def deck(self) -> Path:
        return self.folder / RUN_DECK

    @property
    def fallback_deck(self) -> Path:
        return self.folder / FALLBACK_DIR / RUN_DECK

    @property
    def decks(self) -> tuple[Path, Path]:
        return self.deck, self.fallback_deck

    @staticmethod
    def log_of(deck: Path) -> Path:
        """The log a deck's solver writes: ``run.log`` beside the deck."""
        return deck.parent / LOG

    @property
    def log(self) -> Path:
        return self.folder / LOG

    @property
    def done(self) -> Path:
        return self.folder / DONE

    @property
    def history(self) -> Path:
        return self.folder / HISTORY

    @property
    def final(self) -> Path:
        return self.folder / FINAL

    @property
    def lock(self) -> Path:
        return self.folder / LOCK

    def logs(self) -> list[Path]:
        """Every plain-text log of the run (both decks' folders), sorted."""
        return sorted(self.folder.rglob("*.log"))

    def read_done(self) -> dict | None:
        """The run's done.json, or None while it has not finished (or the marker is unreadable)."""
        return read_done(self.folder)

    def done_stamp(self) -> str:
        """A fingerprint of done.json (16 hex digits of its sha256; "" when there is none): it changes
        whenever the run is finished anew, which is how harvest and dispatch notice a redone run."""
        return done_stamp(self.done)

    def write_done(self, record: dict) -> None:
        """Write done.json atomically and durably: the run is now finished."""
        atomic_write_text(self.done, json.dumps(record, indent=1), durable=True)


def read_done(run_dir: Path) -> dict | None:
    """A run's done.json, or None while it has not finished (or the marker is unreadable)."""
    p = Path(run_dir) / DONE
    try:
        done = json.loads(p.read_text())
    except FileNotFoundError:
        return None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError):
        return None  # cannot happen with atomic writes; treat as unfinished so it reruns
    return done if isinstance(done, dict) else None


def done_stamp(done_json: Path) -> str:
    try:
        return hashlib.sha256(Path(done_json).read_bytes()).hexdigest()[:16]
    except FileNotFoundError:
        return ""


@dataclass(frozen=True)
class StudyDir:
    """The files of one study folder."""

    folder: Path

    @property
    def name(self) -> str:
        return self.folder.name

    @property
    def study_json(self) -> Path:
        return self.folder / STUDY_JSON

    @property
    def design_csv(self) -> Path:
        return self.folder / DESIGN_CSV

    @property
    def model(self) -> ModelFiles:
        return ModelFiles(self.folder / MODEL_DIR)

    @property
    def runs(self) -> Path:
        return self.folder / RUNS_DIR

    @property
    def store(self) -> Path:
        return self.folder / STORE

    @property
    def slurm(self) -> Path:
        return self.folder / SLURM_DIR

    @property
    def analysis(self) -> Path:
        return self.folder / ANALYSIS_DIR

    @property
    def lock(self) -> Path:
        return self.folder / LOCK

    @property
    def marker(self) -> Path:
        return self.folder / MARKER

    @property
    def verify(self) -> Path:
        return self.folder / VERIFY

    def is_study(self) -> bool:
        return self.study_json.is_file()

    def is_ours(self) -> bool:
        """A study, or one whose creation started here (so `study create` may complete it)."""
        return self.is_study() or self.marker.is_file()

    def run(self, run_id: str) -> RunDir:
        """The run folder of ``run_id``; StudyError unless it is a content address (no path tricks)."""
        if not is_run_id(run_id):
            raise StudyError(f"{self.design_csv}: run id {run_id!r} is not {RUN_ID_LENGTH} hex digits")
        return RunDir(self.runs / run_id)

    def staging(self, tag: str) -> Path:
        """A hidden folder beside the run folders (same depth, so relative from= paths stay valid)."""
        return self.runs / f".staging-{tag}"
