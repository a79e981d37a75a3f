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
(:data:`RUN_ID_PATTERN`, :func:`run_id_of`), so the same pattern on the same model is the same run.

Nothing inside a study is trusted to be what it claims (issue 26): a run folder or file that is a symbolic
link is refused (:func:`real_folder`, :func:`member`), a path named in done.json must stay inside its run
folder, and a done.json whose fields have the wrong types is a failed run (:func:`done_problem`), never a
crash or an ok run. A file whose name starts with "." in a run folder (other than ``.lock``) is a temporary
file of ours left by a kill (:meth:`RunDir.temporaries`); the next command that takes the run removes it.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import stat
from dataclasses import dataclass
from pathlib import Path

from tonguepipe.atomic import atomic_write_text
from tonguepipe.errors import InputFileError, StudyError

from .folder import Inside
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


def run_id_of(decks: tuple[Path, Path], model_hash: str) -> str:
    """A run's content address: 16 hex digits of the sha256 of the model's hash and its two decks."""
    h = hashlib.sha256(model_hash.encode())
    for p in decks:
        h.update(Path(p).read_bytes())
    return h.hexdigest()[:RUN_ID_LENGTH]


def real_folder(path: Path, what: str) -> Path:
    """``path`` if it is a folder and not a symbolic link; InputFileError saying what it is instead."""
    try:
        st = os.lstat(path)
    except FileNotFoundError:
        raise InputFileError(f"{path}: the {what} is missing") from None
    if stat.S_ISLNK(st.st_mode):
        raise InputFileError(f"{path}: the {what} is a symbolic link; refused (nothing is followed out of a study)")
    if not stat.S_ISDIR(st.st_mode):
        raise InputFileError(f"{path}: the {what} is not a folder")
    return path


def member(folder: Path, rel: str, what: str) -> Path:
    """The file ``rel`` inside ``folder``: a relative path without '..' and without a symbolic link on the
    way (or at the end, if it exists). InputFileError otherwise: nothing named in a run's files may lead out."""
    parts = Path(str(rel)).parts
    if not isinstance(rel, str) or not rel or Path(rel).is_absolute() or ".." in parts or "\0" in rel:
        raise InputFileError(f"{folder}: the {what} {rel!r} is not a path inside the run folder; refused")
    p = folder
    for part in parts:
        p = p / part
        if p.is_symlink():
            raise InputFileError(f"{p}: the {what} is a symbolic link; refused (nothing is followed out of a study)")
    return p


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

    # the decks: the run's own, and the fixed-stepping one its retry solves
    deck = Inside(RUN_DECK)
    fallback_deck = Inside(FALLBACK_DIR, RUN_DECK)
    # what a solve leaves: its log, the stamp of a finished run, the attempts, the final arrays
    log = Inside(LOG)
    done = Inside(DONE)
    history = Inside(HISTORY)
    final = Inside(FINAL)
    lock = Inside(LOCK)   # held while a process works on the run

    @property
    def run_id(self) -> str:
        return self.folder.name

    @property
    def decks(self) -> tuple[Path, Path]:
        return self.deck, self.fallback_deck

    @staticmethod
    def log_of(deck: Path) -> Path:
        """The log a deck's solver writes: ``run.log`` beside the deck."""
        return deck.parent / LOG

    def logs(self) -> list[Path]:
        """Every plain-text log of the run (both decks' folders), sorted; symbolic links left out."""
        return sorted(p for p in (self.folder / LOG, self.folder / FALLBACK_DIR / LOG)
                      if p.is_file() and not p.is_symlink())

    def temporaries(self) -> list[Path]:
        """Our temporary files left in the run folder by a kill or a full disk (hidden names, .lock aside)."""
        out = []
        for d in (self.folder, self.folder / FALLBACK_DIR):
            try:
                names = os.listdir(d) if not os.path.islink(d) else []
            except (FileNotFoundError, NotADirectoryError):
                continue
            out += [d / n for n in names if n.startswith(".") and n != LOCK and not os.path.isdir(d / n)]
        return sorted(out)

    def remove_temporaries(self) -> int:
        """Remove :meth:`temporaries` (call with the run's lock held); returns how many were removed."""
        gone = 0
        for p in self.temporaries():
            try:
                p.unlink()
                gone += 1
            except FileNotFoundError:
                pass
        return gone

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
    """A run's done.json, or None while it has not finished (or the marker is unreadable).

    A done.json whose fields are not what a worker writes (:func:`done_problem`) comes back as a failed
    verdict naming the problem, so the run is reported failed and redone, never counted ok."""
    p = Path(run_dir) / DONE
    try:
        if p.is_symlink():
            return {"status": "failed", "reason": f"{DONE} is a symbolic link (refused)", "invalid": True}
        done = json.loads(p.read_text())
    except (FileNotFoundError, NotADirectoryError):
        return None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError, RecursionError):
        return None  # cannot happen with atomic writes; treat as unfinished so it reruns
    if not isinstance(done, dict):
        return None
    why = done_problem(done)
    if why:
        return {"status": "failed", "reason": f"malformed {DONE} ({why})", "invalid": True}
    return done


#: done.json fields and the JSON types a worker writes them with (a missing optional field is fine).
_DONE_TYPES = {"status": str, "reason": str, "message": str, "log": str, "path": str, "wall_time": (int, float),
               "cpu_time": (int, float), "counters": list, "attempts": list, "run_id": str, "backend": str}


def done_problem(done: dict) -> str:
    """What is wrong with a done.json record ("" if nothing): a status other than ok/failed, a field of the
    wrong type, counters that are not four non-negative integers, a wall time that is not finite."""
    import math

    if done.get("status") not in ("ok", "failed"):
        return f"status {done.get('status')!r}"
    for key, typ in _DONE_TYPES.items():
        v = done.get(key)
        if v is not None and (not isinstance(v, typ) or isinstance(v, bool)):
            return f"{key} {v!r} is not a {typ.__name__ if isinstance(typ, type) else 'number'}"
    c = done.get("counters")
    if c is not None and (len(c) != 4 or not all(isinstance(x, int) and not isinstance(x, bool) and
                                                 0 <= x < 2**31 for x in c)):
        return f"counters {c!r} are not four non-negative integers"
    for key in ("wall_time", "cpu_time"):
        if key in done and not math.isfinite(done[key]):
            return f"{key} {done[key]!r} is not finite"
    return ""


def done_stamp(done_json: Path) -> str:
    try:
        return hashlib.sha256(Path(done_json).read_bytes()).hexdigest()[:16]
    except (FileNotFoundError, NotADirectoryError):
        return ""
    except OSError:  # a folder or unreadable file where done.json should be: a stamp that never matches
        return "unreadable"


@dataclass(frozen=True)
class StudyDir:
    """The files of one study folder."""

    folder: Path

    study_json = Inside(STUDY_JSON)      # the study's settings (`study create`)
    design_csv = Inside(DESIGN_CSV)      # its design (`study create`)
    runs = Inside(RUNS_DIR)              # the run folders (``RunDir``)
    store = Inside(STORE)                # the harvested results store
    slurm = Inside(SLURM_DIR)            # Slurm's scripts and logs of a submission
    analysis = Inside(ANALYSIS_DIR)      # what the analyses write
    verify = Inside(VERIFY)              # the verification's report
    lock = Inside(LOCK)                  # held by `study run` and `harvest`
    marker = Inside(MARKER)              # the marker of a creation that started here

    @property
    def name(self) -> str:
        return self.folder.name

    @property
    def model(self) -> ModelFiles:
        return ModelFiles(self.folder / MODEL_DIR)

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


def run_of_deck(deck: Path) -> tuple[StudyDir, RunDir] | None:
    """The study and the run folder that a run deck (``<study>/runs/<run_id>/run.feb``) belongs to, the deck's
    path resolved first; None for a deck that is not in a study's run folder (a fallback deck, a deck of
    one's own). How a worker that is handed only a deck finds its study (the family strategy)."""
    run = RunDir(Path(deck).resolve().parent)
    study = StudyDir(run.folder.parent.parent)
    if run.folder.parent.name != RUNS_DIR or not study.is_study():
        return None
    return study, run
