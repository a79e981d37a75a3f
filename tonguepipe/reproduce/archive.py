"""The reproduction archive (``reproduction/``, `make reproduce`): each finished part's numbers, small enough
for git, with the inputs it came from, so a later run that has lost ``runs/`` continues without re-solving
it and the report can be rebuilt from the archive alone (`reproduce report --from reproduction`).

Layout (this module owns it)::

    provenance.json     git commit, command, date, machine (cores, memory), per part: wall time, runs,
                        solver strategy, the solve paths used, verification (study run --verify), per-run times
    report.md, report.html, figures/, verdicts.json, analyses.json, job.json, meshval.json
    models/<key>/model.json
    derived/<part>.csv|json   designs made from other parts (D3, the inverse loop)
    parts/<part>/part.json    the part's key (anatomy, mesh, model, design hashes), state, verification
    parts/<part>/runs.csv     run id, label, status, message, solve path, solver seconds, activations (MPa)
    parts/<part>/measures.json  Chapter 6's posture measures of each run (the parts the verdicts judge)
    parts/<part>/scores_P1.csv, scores_own.csv, basis_P1.npz (D1), target_measures.csv (D2), tables/*.csv

A part is archived when it finishes (all its runs ok or failed and harvested) and again after the analyses
(its tables). The *key* is what the numbers depend on: the anatomy's and mesh's hashes, the model's hash and
the design's (levels, shifts, controls). Code versions are recorded but not part of the key, so a change of
code that gives the same model and design does not invalidate a part; a part whose key differs from the
current inputs, or whose verification found answers beyond the tolerance, is refused (one line).
"""

from __future__ import annotations

import csv
import datetime as dt
import hashlib
import io
import json
import os
import platform
import subprocess
import sys
from pathlib import Path

import numpy as np

from tonguepipe.atomic import atomic_write_bytes, atomic_write_text
from tonguepipe.errors import ValidationError
from tonguepipe.layout.model import MODEL_JSON, ModelFiles
from tonguepipe.layout.study import StudyDir

PROVENANCE = "provenance.json"
PART_FILE = "part.json"
MEASURES_FILE = "measures.json"
#: The archive's size cap (bytes): it lives in git.
MAX_BYTES = 30_000_000
#: Files of a study's analysis folder copied into parts/<part>/tables/ (the r² tables, variances, extremes).
TABLES = ("pca_variance.csv", "pca_ranges.csv", "regress_forward.csv", "regress_backward.csv",
          "regress_coefficients.csv", "nets_forward.csv", "nets_backward.csv", "hull_box.csv",
          "hull_membership.csv", "extremes.csv", "extremes_ranges.csv")
#: Top-level files of the reproduction folder copied as they are.
TOP_FILES = ("report.md", "report.html", "verdicts.json", "analyses.json", "job.json")


def design_hash(controls, levels, shift_mm) -> str:
    """sha256 (16 hex) of what a design asks the solver: controls, levels (12 decimals), shifts."""
    d = {"controls": list(controls), "levels": np.round(np.asarray(levels, float), 12).tolist(),
         "shift_mm": [None if s is None else float(s) for s in shift_mm]}
    return hashlib.sha256(json.dumps(d, sort_keys=True).encode()).hexdigest()[:16]


def _git_commit() -> str:
    here = Path(__file__).resolve().parent
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], cwd=here, capture_output=True, text=True, timeout=10)
        # changes to the code that makes the answers (not to the archive, docs or notes beside it)
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--", ":/tonguepipe",
                                ":/templates"], cwd=here, capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return "unknown (no git)"
    if out.returncode != 0:
        return "unknown (not a git checkout)"
    return out.stdout.strip() + (" (with uncommitted changes)" if dirty.stdout.strip() else "")


def _command() -> str:
    """The command as typed: the program by its name, not by this machine's path to it."""
    return " ".join([Path(sys.argv[0]).name, *sys.argv[1:]]) if sys.argv else ""


def machine() -> dict:
    mem = None
    try:
        mem = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    except (ValueError, OSError, AttributeError):
        pass
    return {"cores": os.cpu_count(), "memory_bytes": mem, "platform": platform.platform(),
            "python": platform.python_version()}


class Archive:
    """One reproduction archive folder."""

    def __init__(self, folder: str | os.PathLike):
        self.folder = Path(folder)

    # ---------------------------------------------------------------- reading
    def part_dir(self, part: str) -> Path:
        return self.folder / "parts" / part

    def part(self, part: str) -> dict | None:
        """The archived part's record (part.json), or None."""
        try:
            return json.loads((self.part_dir(part) / PART_FILE).read_text())
        except (OSError, ValueError):
            return None

    def provenance(self) -> dict:
        try:
            return json.loads((self.folder / PROVENANCE).read_text())
        except (OSError, ValueError):
            return {"parts": {}}

    def check_key(self, part: str, key: dict) -> dict | None:
        """The archived record if its key is the current ``key``; ValidationError (one line) if it differs or
        its verification failed; None if the part is not archived."""
        rec = self.part(part)
        if rec is None:
            return None
        old = rec.get("key", {})
        diff = [k for k in ("anatomy", "mesh", "model", "design") if key.get(k) and old.get(k) != key.get(k)]
        if diff:
            k = diff[0]
            raise ValidationError(f"reproduce: part {part} in {self.folder} was archived from other inputs ({k} "
                                  f"{str(old.get(k))[:12]}… against {str(key[k])[:12]}… now); not mixing: move "
                                  f"{self.part_dir(part)} away to re-run it")
        ver = rec.get("verification") or {}
        if ver and ver.get("passed") is False:
            raise ValidationError(f"reproduce: part {part} in {self.folder} was solved by a path whose answers "
                                  f"differ beyond the verification tolerance ({ver.get('text')}); not mixing")
        return rec

    def runs(self, part: str) -> tuple[list[str], list[str], np.ndarray, list[str]]:
        """(run ids, statuses, activations (n, controls) MPa, controls) of an archived part."""
        with open(self.part_dir(part) / "runs.csv", newline="") as f:
            rows = list(csv.reader(f))
        head = rows[0]
        first = head.index("wall_s") + 1
        A = np.array([[float(v) for v in r[first:]] for r in rows[1:]]).reshape(len(rows) - 1, len(head) - first)
        return [r[0] for r in rows[1:]], [r[2] for r in rows[1:]], A, head[first:]

    def measures(self, part: str) -> dict | None:
        """An archived part's posture measures ({labels, measures, status}, as ``analyses.json`` keeps them),
        or None."""
        try:
            return json.loads((self.part_dir(part) / MEASURES_FILE).read_text())
        except (OSError, ValueError):
            return None

    def scores(self, part: str, basis: str = "P1") -> tuple[list[str], np.ndarray]:
        """(run ids, (n, k) scores) of an archived part's ok runs in ``basis``."""
        with open(self.part_dir(part) / f"scores_{basis}.csv", newline="") as f:
            rows = list(csv.reader(f))
        return [r[0] for r in rows[1:]], np.array([[float(v) for v in r[1:]] for r in rows[1:]])

    # ---------------------------------------------------------------- writing
    def archive_part(self, ctx, part, key: dict, state: dict, wall_s: float, strategy: str) -> None:
        """Archive a finished part: its runs (activations, statuses, paths, times), key, verification."""
        from tonguepipe.studies import load_study, read_done
        from tonguepipe.studies.verification import read_verify

        st = load_study(ctx.study_dir(part.name))
        out = self.part_dir(part.name)
        out.mkdir(parents=True, exist_ok=True)
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(["run_id", "label", "status", "message", "solve_path", "wall_s", *st.controls])
        paths: dict[str, int] = {}
        walls: dict[str, list[float]] = {}
        held = ctx.progress(part.name)
        for i, rid in enumerate(st.run_ids):
            d = read_done(st.run_dir(rid))
            if d is None and held is not None and rid in held.runs:  # solved in an earlier session
                r = held.runs[rid]
                d = {"status": r["status"], "message": r["message"], "path": r["path"], "wall_time": r["wall_s"]}
            d = d or {}
            path = str(d.get("path") or "")
            paths[path] = paths.get(path, 0) + 1
            if d.get("status") == "ok" and d.get("wall_time") is not None:
                walls.setdefault(path, []).append(float(d["wall_time"]))
            w.writerow([rid, st.labels[i] if i < len(st.labels) else "", d.get("status", "pending"),
                        str(d.get("message") or "")[:300], path, d.get("wall_time", ""),
                        *(repr(float(v)) for v in st.activations[i])])
        atomic_write_text(out / "runs.csv", buf.getvalue())
        from .progress import combined_verification, read_verifications, verification_summary

        ver = verification_summary(read_verify(st))
        rec = {"part": part.name, "section": part.section, "key": key, "state": state,
               "strategy": strategy, "solve_paths": paths,
               "median_solver_s": {p: float(np.median(v)) for p, v in walls.items()},
               "verification": combined_verification([v for v in (ver, *read_verifications(self, part.name)) if v]),
               "wall_s": wall_s, "archived": dt.datetime.now(dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ")}
        atomic_write_text(out / PART_FILE, json.dumps(rec, indent=1, default=str) + "\n")
        self._archive_measures(ctx, part.name)
        prov = self.provenance()
        prov.setdefault("parts", {})[part.name] = {k: rec[k] for k in ("wall_s", "strategy", "solve_paths",
                                                                        "median_solver_s", "verification", "archived")}
        prov["parts"][part.name]["runs"] = {k: state.get(k) for k in ("runs", "ok", "failed", "pending")}
        self._write_provenance(prov)

    def _write_provenance(self, prov: dict) -> None:
        from importlib.metadata import PackageNotFoundError, version

        try:
            ver = version("tonguepipe")
        except PackageNotFoundError:
            ver = "unknown"
        prov.update({"git_commit": _git_commit(), "tonguepipe": ver, "command": _command(),
                     "date": dt.datetime.now(dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ"), "machine": machine()})
        self.folder.mkdir(parents=True, exist_ok=True)
        atomic_write_text(self.folder / PROVENANCE, json.dumps(prov, indent=1, default=str) + "\n")

    def archive_results(self, ctx, meshval: str | None) -> None:
        """After the analyses: the report and its figures, analyses, verdicts, meshval.json, the models'
        model.json, the derived designs, and each finished part's scores and tables."""
        from tonguepipe.validation import meshval as mv

        self.folder.mkdir(parents=True, exist_ok=True)
        for name in TOP_FILES:
            if (ctx.out / name).is_file():
                _copy(ctx.out / name, self.folder / name)
        _copy_tree(ctx.out / "figures", self.folder / "figures")
        _copy_tree(ctx.out / "derived", self.folder / "derived")
        if meshval and (Path(meshval) / mv.RESULT_FILE).is_file():
            _copy(Path(meshval) / mv.RESULT_FILE, self.folder / mv.RESULT_FILE)
        models = ctx.out / "models"
        for mj in sorted(models.glob(f"*/{MODEL_JSON}")) if models.is_dir() else []:
            _copy(mj, ModelFiles(self.folder / "models" / mj.parent.name).model_json)
        for part_dir in sorted((self.folder / "parts").glob("*")):
            if StudyDir(ctx.study_dir(part_dir.name)).store.is_file():
                self._archive_measures(ctx, part_dir.name)
                self._archive_scores(ctx, part_dir.name)
        self.check_size()

    def archive_meshval(self, meshval_dir: str | os.PathLike) -> None:
        """The §4.8 series as it stands (called after every mesh, so a finished mesh is never lost):
        meshval.json, .md and .csv, its figures under figures/, and in provenance.json per mesh its node
        count, state, solver seconds and the solving workers' peak memory."""
        from tonguepipe.validation import meshval as mv

        src = Path(meshval_dir)
        result = mv.read_result(src)
        for name in (mv.RESULT_FILE, "meshval.md", "meshval.csv"):
            if (src / name).is_file():
                _copy(src / name, self.folder / name)
        for png in sorted(src.glob("meshval-*.png")):
            _copy(png, self.folder / "figures" / png.name)
        prov = self.provenance()
        prov["meshval"] = {
            "selected": result.get("selected"), "finest": result.get("finest"), "muscles": result.get("muscles"),
            "meshes": [{k: r.get(k) for k in ("folder", "target_nodes", "nodes", "elements", "status",
                                              "solver_wall_s", "peak_rss_mb")} for r in result.get("rows", [])],
        }
        self._write_provenance(prov)
        self.check_size()

    def check_size(self) -> None:
        size = sum(p.stat().st_size for p in self.folder.rglob("*") if p.is_file())
        if size > MAX_BYTES:
            raise ValidationError(f"reproduce: the archive {self.folder} holds {size / 1e6:.1f} MB, over the "
                                  f"{MAX_BYTES / 1e6:.0f} MB it may hold in git")

    def _archive_measures(self, ctx, part: str) -> None:
        """The part's posture measures beside its runs, written when it finishes: the verdicts need them, and
        they must not wait for the analyses at the end of a job that may never get there."""
        from tonguepipe.errors import TonguepipeError

        from .analyses import CHAPTER6_PARTS
        from .measures import study_measures

        if part not in CHAPTER6_PARTS or not StudyDir(ctx.study_dir(part)).store.is_file():
            return
        try:
            labels, rows, status = study_measures(ctx.study_dir(part), ctx.progress(part))
        except TonguepipeError:
            return  # the analyses record the error; the part's runs are archived all the same
        text = json.dumps({"labels": labels, "measures": rows, "status": status}, indent=1, default=float)
        atomic_write_text(self.part_dir(part) / MEASURES_FILE, text + "\n")

    def _archive_scores(self, ctx, part: str) -> None:
        """A part's PCA scores in P1 (D1's basis; symmetric parts) and in its own basis, its analysis tables,
        and for D1 the basis itself, for D2 the measures the inverse loop's targets use."""
        from tonguepipe.analysis.postures import basis_of, load_postures
        from tonguepipe.errors import TonguepipeError

        out = self.part_dir(part)
        analysis = ctx.study_dir(part) / "analysis"
        for name in TABLES:
            if (analysis / name).is_file():
                _copy(analysis / name, out / "tables" / name)
        if (analysis / "pca_scores.csv").is_file():
            _copy(analysis / "pca_scores.csv", out / "scores_own.csv")
        d1 = ctx.study_dir("d1")
        if not StudyDir(d1).store.is_file():
            return
        try:
            data = load_postures(str(ctx.study_dir(part)))
            ref = load_postures(str(d1), subset=data.subset, mesh_hash=data.mesh_hash)
            if ref.controls != data.controls:
                return  # a sided part: P1 is the symmetric design's basis, its own scores are kept
            basis = basis_of(ref, 7)
            S = basis.scores(data.X, 7)
        except TonguepipeError:
            return
        _write_scores(out / "scores_P1.csv", data.run_ids, S)
        if part == "d1":  # P1 itself and the rest posture on the surface subset (the inverse loop's targets)
            buf = io.BytesIO()
            np.savez(buf, mean=basis.mean, components=basis.components[:7], rest=data.rest,
                     node_ids=data.subset.node_ids, variances=basis.variances[:7])
            atomic_write_bytes(out / "basis_P1.npz", buf.getvalue())
        if part == "d2":
            from .derived import target_measures

            meas = target_measures(data.X, data.rest)
            names = list(meas)
            _write_rows(out / "target_measures.csv", ["run_id", *names],
                        [[rid, *(repr(float(meas[n][i])) for n in names)] for i, rid in enumerate(data.run_ids)])


class ArchiveView:
    """The report's view of an archive (a :class:`tonguepipe.reproduce.job.Context` without ``runs/``): the
    models' model.json under models/, no study stores, figures already in figures/."""

    def __init__(self, folder: Path, state: dict):
        self.out = Path(folder)
        self.mesh, self.anatomy = Path(state.get("mesh", "?")), Path(state.get("anatomy", "?"))
        self.archive = Archive(folder)

    def model_dir(self, key: str) -> Path:
        return self.out / "models" / key

    def study_dir(self, part: str) -> Path:
        return self.out / "studies" / part  # never there: no figure is redrawn from a store


def report_from_archive(folder: str | os.PathLike) -> tuple[Path, Path]:
    """Rebuild report.md and report.html in the archive from its own files alone (no runs/, no stores)."""
    from tonguepipe.validation import meshval as mv

    from .report import write_report

    folder = Path(folder)
    try:
        state = json.loads((folder / "job.json").read_text())
        an = json.loads((folder / "analyses.json").read_text())
    except (OSError, ValueError) as exc:
        raise ValidationError(f"{folder}: not a reproduction archive (needs job.json and analyses.json: {exc})") from None
    state["analyses"] = an
    state["archive"] = str(folder)
    state["meshval"] = str(folder) if (folder / mv.RESULT_FILE).is_file() else None
    return write_report(ArchiveView(folder, state), state)


def _write_scores(path: Path, run_ids, S: np.ndarray) -> None:
    _write_rows(path, ["run_id", *(f"p{j + 1}" for j in range(S.shape[1]))],
                [[rid, *(repr(float(v)) for v in row)] for rid, row in zip(run_ids, S, strict=True)])


def _write_rows(path: Path, head: list[str], rows: list[list]) -> None:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(head)
    w.writerows(rows)
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(path, buf.getvalue())


def _copy(src: Path, dst: Path) -> None:
    dst.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_bytes(dst, Path(src).read_bytes())


def _copy_tree(src: Path, dst: Path) -> None:
    if src.is_dir():
        for p in sorted(src.rglob("*")):
            if p.is_file():
                _copy(p, dst / p.relative_to(src))


__all__ = ["Archive", "ArchiveView", "design_hash", "machine", "report_from_archive"]
