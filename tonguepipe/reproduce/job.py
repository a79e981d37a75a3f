"""The reproduction job: models -> studies -> runs -> harvest -> analyses -> report, resumable.

Layout of ``<out>`` (default ``runs/reproduce``)::

    job.json              the mesh, anatomy, parts and their state (rewritten after every part)
    models/<key>/         one model per scheme (MODELS in parts.py), content-addressed like validate mesh's
    studies/<part>/       one study per part (its own content-addressed runs, results.h5, analysis/)
    derived/<part>.csv    the design CSVs made from other parts' results (and <part>.json, their notes)
    report.md, report.html, figures/

Before anything is built or run, every part whose design does not depend on other parts is made against
its model's controls and checked (``tonguepipe.studies.check_model_expresses``): a design the model cannot
express (a bone shift on a model without hyoid sets, a control the scheme lacks) stops the job with the
reason, before any study exists. A part whose inputs are not finished is left "waiting"; rerunning the
same command continues where it stopped.
"""

from __future__ import annotations

import json
import statistics
import time
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

from tonguepipe.atomic import atomic_write_text
from tonguepipe.errors import TonguepipeError, ValidationError
from tonguepipe.layout.model import ModelFiles, read_model_json
from tonguepipe.layout.study import StudyDir

from . import derived
from .parts import MODELS, PARTS, Part
from .settings import PartChoice, ReproducePlaces, ReproduceSteps

if TYPE_CHECKING:
    from tonguepipe.dispatch import RunSettings

JOB_FILE = "job.json"


class Context:
    """Paths and state of one reproduction folder (and the archive it continues from, if any)."""

    def __init__(self, out: Path, anatomy: Path, mesh: Path, model_overrides: dict[str, Path] | None = None,
                 archive=None):
        self.out, self.anatomy, self.mesh = Path(out), Path(anatomy), Path(mesh)
        self.overrides = {k: Path(v) for k, v in (model_overrides or {}).items()}
        self.archive = archive  # a tonguepipe.reproduce.archive.Archive, or None
        self.archived_parts: set[str] = set()  # parts the archive holds from the current inputs
        self._progress: dict = {}  # part -> its archived runs (progress.Progress) or None, read once

    def progress(self, part: str):
        """The runs of an unfinished part that the archive's progress chunks hold (checked against the
        current inputs: other inputs are refused, one line), or None."""
        if self.archive is None:
            return None
        if part not in self._progress:
            if not StudyDir(self.study_dir(part)).study_json.is_file():
                return None  # its key needs the study (made first when the part runs)
            from .parts import BY_NAME
            from .progress import read_progress

            self._progress[part] = read_progress(self.archive, part, part_key(self, BY_NAME[part]))
        return self._progress[part]

    def model_dir(self, key: str) -> Path:
        return self.overrides.get(key, self.out / "models" / key)

    def study_dir(self, part: str) -> Path:
        return self.out / "studies" / part

    def has_store(self, part: str) -> bool:
        """Every run of the part's study has finished (ok or failed) and is in its store here, or in the
        study's kept runs (archived runs of a part resumed after ``runs/`` was lost)."""
        from tonguepipe.analysis.postures import kept_run_ids
        from tonguepipe.store import open_results

        files = StudyDir(self.study_dir(part))
        if not files.store.is_file() or not files.study_json.is_file():
            return False
        folder = files.folder
        kept = kept_run_ids(folder)
        with open_results(folder) as r:
            return bool(r.n_runs) and all(s != "pending" or str(i) in kept for s, i in zip(r.status, r.run_id,
                                                                                            strict=True))

    def archived(self, part: str) -> bool:
        """The part is finished in the archive (checked against the current inputs when the job started)."""
        return self.archive is not None and part in self.archived_parts

    def complete(self, part: str) -> bool:
        """Finished: in its store here, or in the archive."""
        return self.has_store(part) or self.archived(part)


def model_controls(ctx: Context, key: str) -> tuple[list[str], bool]:
    """(controls, has hyoid sets) of a model: from its model.json when it exists, else from its scheme."""
    if ModelFiles(ctx.model_dir(key)).model_json.is_file():
        m = read_model_json(ctx.model_dir(key))
        return list(m["controls"]), bool(m["hyoid"])
    if key in ctx.overrides:
        raise ValidationError(f"reproduce: --model {key}={ctx.overrides[key]}: not a model folder (no model.json)")
    from tonguepipe.assign import load_scheme

    scheme, hyoid = MODELS[key]
    return list(load_scheme(scheme).control_names), hyoid


#: Runs of the parts whose design is made from other parts' results (§5.5: 224 rows; Tables 6.1-6.2: 4
#: postures plus Abd-El-Malek's preparatory stage).
DERIVED_RUNS = {"d3": 224, "inverse": 5}


def preflight(ctx: Context, parts: list[Part]) -> tuple[list[str], dict[str, int]]:
    """Make every independent part's design against its model and check the model can run it; returns
    (the problems, empty when all is well; the run count of each part). Nothing is written."""
    from tonguepipe.studies import check_model_expresses, make_design

    problems, counts = [], {}
    for part in parts:
        try:
            controls, hyoid = model_controls(ctx, part.model)
            if part.builder is None:
                des = make_design(part.design, controls, **part.options)
            elif not part.needs:
                text, _ = getattr(derived, part.builder)(controls, {})
                des = _design_from_text(text, controls)
            else:
                counts[part.name] = DERIVED_RUNS.get(part.name, 0)
                continue  # checked when its inputs are there
            check_model_expresses(des, {"hyoid": hyoid}, ctx.model_dir(part.model))
            counts[part.name] = des.n_runs
        except TonguepipeError as exc:
            problems.append(f"{part.name}: {exc}")
    return problems, counts


def _design_from_text(text: str, controls: list[str]):
    """A CSV design's text -> Design (through the one CSV reader), via a scratch file outside the job."""
    import tempfile

    from tonguepipe.studies.designs import make_design

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "design.csv"
        path.write_text(text)
        return make_design("csv", controls, csv_path=path)


def ensure_models(ctx: Context, parts: list[Part], say) -> None:
    from tonguepipe.validation.meshval import anatomy_hash, ensure_model

    sha = None
    for key in dict.fromkeys(p.model for p in parts):
        if key in ctx.overrides:
            continue
        scheme, hyoid = MODELS[key]
        sha = sha or anatomy_hash(ctx.anatomy)
        t0 = time.perf_counter()
        ensure_model(ctx.mesh, ctx.anatomy, sha, ctx.model_dir(key), scheme=scheme, hyoid=hyoid)
        say(f"model {key}: ready ({time.perf_counter() - t0:.0f} s)")


def derived_design(ctx: Context, part: Part) -> Path:
    """Write a derived part's design CSV (and its notes) under ``<out>/derived``: from the stores of the parts
    it needs, or from the archive where those stores are gone (D3 and the inverse loop need D2's P1 scores,
    activations and D1's basis, not their fields)."""
    controls, _ = model_controls(ctx, part.model)
    csv_path = ctx.out / "derived" / f"{part.name}.csv"
    if all(ctx.has_store(n) for n in part.needs):
        text, notes = getattr(derived, part.builder)(controls, {n: ctx.study_dir(n) for n in part.needs})
    elif ctx.archive is not None and (ctx.archive.folder / "derived" / csv_path.name).is_file():
        text = (ctx.archive.folder / "derived" / csv_path.name).read_text()  # made when D2 was here
        notes = json.loads((ctx.archive.folder / "derived" / f"{part.name}.json").read_text())
    else:
        text, notes = getattr(derived, f"{part.builder}_from_archive")(controls, ctx.archive)
    for folder in [csv_path.parent] + ([ctx.archive.folder / "derived"] if ctx.archive is not None else []):
        # into the archive at once: a run that loses runs/ before the end still has the design
        atomic_write_text(folder / csv_path.name, text)
        atomic_write_text(folder / f"{part.name}.json", json.dumps(notes, indent=1, default=float) + "\n")
    return csv_path


def create_part(ctx: Context, part: Part) -> bool:
    """Create (or complete) the part's study; False when its inputs are not finished yet."""
    from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study

    if any(not ctx.complete(n) for n in part.needs):
        return False
    csv_path = derived_design(ctx, part) if part.builder is not None else None
    settings = CreateSettings(DesignChoice(part.design, csv_path=csv_path, **part.options),
                              ModelSource(model_dir=ctx.model_dir(part.model)),
                              force=part.builder is not None and bool(part.needs))
    create_study(str(ctx.study_dir(part.name)), settings)
    return True


#: The solve paths (done.json "path") that measure a strategy's per-run time.
STRATEGY_PATHS = {"exact": ("exact",), "fast": ("fast",), "family": ("family",)}


def part_state(ctx: Context, part: Part, expected_runs: int = 0, strategy: str | None = None) -> dict:
    """Runs done/failed/pending of a part's study (from its run folders, or the archive where the part is
    archived), and the median solver wall time of the runs solved by ``strategy`` (all ok runs if None)."""
    from tonguepipe.studies import load_study, read_done

    from .progress import archived_statuses

    folder = ctx.study_dir(part.name)
    if ctx.archived(part.name) and not ctx.has_store(part.name):
        rec = ctx.archive.part(part.name)
        times = rec.get("median_solver_s") or {}
        per = [times[p] for p in STRATEGY_PATHS.get(strategy, ()) if p in times] if strategy else list(times.values())
        return {**rec["state"], "state": "done (archived)", "median_solver_s": statistics.median(per) if per else None}
    if not StudyDir(folder).study_json.is_file():
        waiting = [n for n in part.needs if not ctx.complete(n)]
        state = f"waiting for {', '.join(waiting)}" if waiting else "not created"
        held = {} if ctx.archive is None else archived_statuses(ctx.archive, part.name)  # checked when it runs
        if held:
            ok = sum(s == "ok" for s in held.values())
            return {"state": f"{state} ({len(held)} archived)", "runs": expected_runs, "ok": ok,
                    "failed": len(held) - ok, "pending": max(expected_runs - len(held), 0)}
        return {"state": state, "runs": expected_runs, "pending": expected_runs}
    st = load_study(folder)
    ids = list(dict.fromkeys(st.run_ids))
    ok = failed = 0
    walls = []
    held = ctx.progress(part.name)
    for rid in ids:
        d = read_done(st.run_dir(rid))
        if d is None and held is not None and rid in held.runs:  # solved in an earlier session, archived
            d = {**held.runs[rid], "wall_time": held.runs[rid]["wall_s"]}
        if d is None:
            continue
        if d.get("status") == "ok":
            ok += 1
            if d.get("wall_time") is not None and (strategy is None or d.get("path") in STRATEGY_PATHS.get(strategy, ())):
                walls.append(float(d["wall_time"]))
        else:
            failed += 1
    pending = len(ids) - ok - failed
    return {"state": "done" if pending == 0 else ("running" if ok + failed else "created"), "rows": st.n_runs,
            "runs": len(ids), "ok": ok, "failed": failed, "pending": pending,
            "median_solver_s": statistics.median(walls) if walls else None}


def reproduce(places: ReproducePlaces, *, parts: PartChoice | None = None, run: RunSettings | None = None,
              steps: ReproduceSteps | None = None, say: Callable[[str], None] | None = None) -> dict:
    """Run (or continue) the reproduction on the selected mesh; returns the job state (job.json).

    ``places``: the anatomy, the folder, the mesh, existing models, the archive (:mod:`.archive`: each part is
    archived as it finishes, and a part archived from the same inputs is not solved again; one from other
    inputs stops the job, one line). ``parts``: which (default all). ``run``: how the runs still to do are
    solved (default :class:`~tonguepipe.dispatch.settings.RunSettings`: two workers, the bundled solver,
    FEBio's path; the strategy is recorded in job.json). ``steps``: plan only, or run, verify, analyse,
    report (default: all of them).
    """
    from tonguepipe.dispatch import RunSettings
    from tonguepipe.harvest import harvest_study
    from tonguepipe.studies import load_study

    from .progress import archive_verification

    run = run or RunSettings()
    steps = steps or ReproduceSteps()
    strategy, archive = run.strategy, places.archive
    meshval = places.meshval if places.mesh is None else None  # a mesh given: the validation's selection unused
    say = say or (lambda _m: None)
    from .archive import Archive

    ctx = Context(Path(places.out), Path(places.anatomy), _mesh(places), places.models,
                  Archive(archive) if archive is not None else None)
    parts = (parts or PartChoice()).parts()
    problems, counts = preflight(ctx, parts)
    if problems:
        raise ValidationError("reproduce: designs the models cannot express, nothing was run: " + "; ".join(problems))
    others = [p for p in PARTS if p not in parts]
    counts.update(preflight(ctx, others)[1])  # the parts not run now are still reported
    if ctx.archive is not None:  # which parts the archive holds from these inputs (others: refused, one line)
        needed = {p.name for p in parts} | {n for p in parts for n in p.needs}  # and what they need
        ctx.archived_parts = archived_parts(ctx, [p for p in PARTS if p.name in needed or steps.dry_run],
                                            check=not steps.dry_run)
    state = {"mesh": str(ctx.mesh), "anatomy": str(ctx.anatomy), "meshval": str(meshval) if meshval else None,
             "strategy": strategy, "selected": [p.name for p in parts], "archive": str(archive) if archive else None,
             "parts": {p.name: part_state(ctx, p, counts.get(p.name, 0), strategy) for p in PARTS}}
    if steps.dry_run:
        return state
    ctx.out.mkdir(parents=True, exist_ok=True)
    ensure_models(ctx, parts, say)
    for part in parts:
        t0 = time.perf_counter()
        if ctx.archived(part.name) and not ctx.has_store(part.name):
            say(f"{part.name}: archived in {ctx.archive.folder}, not solved again")
            continue
        try:
            if not create_part(ctx, part):
                state["parts"][part.name] = part_state(ctx, part, counts.get(part.name, 0), strategy)
                say(f"{part.name}: {state['parts'][part.name]['state']}")
                continue
            st = load_study(ctx.study_dir(part.name))
            summary = _solve_part(ctx, part, st, run, steps, say)
            harvest_study(st.folder)  # with each run's diagnostics
            if steps.verify and run.solve.backend == "bundled" and strategy != "exact":
                _verify(st, run.jobs, run.solve.threads, run.solve.timeout, say)
                if ctx.archive is not None:
                    archive_verification(ctx.archive, st)
            say(f"{part.name}: {summary.ok} ok, {summary.failed} failed, {summary.skipped} already done "
                f"({time.perf_counter() - t0:.0f} s)")
        except TonguepipeError as exc:
            say(f"{part.name}: failed: {exc}")
            state["parts"][part.name] = {"state": f"failed: {exc}"}
            _write_state(ctx, state)
            continue
        state["parts"][part.name] = part_state(ctx, part, strategy=strategy)
        solved = summary.ok + summary.failed > 0
        # a part archived before and not solved now keeps its record (its wall time is the real one)
        if ctx.archive is not None and state["parts"][part.name]["state"] == "done" and (
                solved or not ctx.archived(part.name)):
            ctx.archive.archive_part(ctx, part, part_key(ctx, part), state["parts"][part.name],
                                     time.perf_counter() - t0, strategy)
        _write_state(ctx, state)
    if steps.analyse:
        from .analyses import run_analyses

        state["analyses"] = run_analyses(ctx, say)
    _write_state(ctx, state)
    if steps.report:
        from .report import write_report

        md, html = write_report(ctx, state)
        say(f"report: {md} and {html}")
    if ctx.archive is not None:
        ctx.archive.archive_results(ctx, str(meshval) if meshval else None)
        say(f"archive: {ctx.archive.folder}")
    return state


def _mesh(places: ReproducePlaces) -> Path:
    """The mesh the parts run on: the one given, else the mesh validation's selection."""
    from tonguepipe.validation.meshval import selected_mesh

    mesh = places.mesh if places.mesh is not None else selected_mesh(places.meshval)
    if not (Path(mesh).exists() or Path(f"{mesh}_node.ascii").exists()):
        raise ValidationError(f"reproduce: mesh {mesh} not found")
    return Path(mesh)


def _solve_part(ctx: Context, part: Part, st, run: RunSettings, steps: ReproduceSteps, say):
    """Run the part's runs that neither its run folders nor the archive's progress chunks hold, checkpointing
    the finished ones into the archive as they come (:mod:`.progress`); the archived runs become the study's
    kept postures, so the analyses read them beside the store."""
    from dataclasses import replace

    from tonguepipe.dispatch import run_study

    if ctx.archive is None:
        return run_study(st, run)
    from .progress import Checkpoints

    held = ctx.progress(part.name)
    if held is not None:
        held.write_kept(st.folder)
        todo = tuple(r for r in dict.fromkeys(st.run_ids) if r not in held.runs)
        say(f"{part.name}: {len(held.runs)} runs archived in {ctx.archive.part_dir(part.name)}, "
            f"{len(todo)} to solve")
        run = replace(run, runs=replace(run.runs, run_ids=todo))
    ckpt = Checkpoints(ctx.archive, st, part_key(ctx, part), steps.checkpoint)
    summary = run_study(st, run, on_result=ckpt)
    ckpt.flush()
    return summary


def checkpoint_parts(places: ReproducePlaces, names: list[str] | None = None) -> dict[str, int]:
    """`reproduce checkpoint`: archive (``places.archive``) the finished runs of every part (or ``names``)
    whose study is in the reproduction folder that no progress chunk holds yet, while or after the job runs;
    returns part -> runs archived now."""
    from tonguepipe.studies import load_study

    from .archive import Archive
    from .progress import checkpoint

    if places.archive is None:
        raise ValidationError("reproduce checkpoint: give the archive (--archive)")
    ctx = Context(Path(places.out), Path(places.anatomy), _mesh(places), places.models, Archive(places.archive))
    written = {}
    for part in PARTS:
        if (names and part.name not in names) or not StudyDir(ctx.study_dir(part.name)).study_json.is_file():
            continue
        written[part.name] = checkpoint(ctx.archive, load_study(ctx.study_dir(part.name)), part_key(ctx, part))
    ctx.archive.check_size()
    return written


def _verify(st, jobs: int, threads: int, timeout: float | None, say) -> None:
    """The default verification sample of a part's accelerated runs (as `study run` does), into verify.json."""
    from tonguepipe.dispatch.verify import default_sample, verify_study, verify_text

    n = default_sample(st)
    if n:
        say(f"{st.name}: {verify_text(verify_study(st, n, jobs=jobs, threads=threads, timeout=timeout))}")


def part_key(ctx: Context, part: Part) -> dict:
    """What a part's numbers depend on: the anatomy, the mesh, the model and the design (hashes)."""
    from tonguepipe.layout.model import ModelDir
    from tonguepipe.studies import load_study
    from tonguepipe.validation.meshval import anatomy_hash, mesh_files_hash

    from .archive import design_hash

    folder = ctx.study_dir(part.name)
    if StudyDir(folder).study_json.is_file():
        st = load_study(folder)
        model = st.model  # the model its runs were made on (`reproduce checkpoint` is told no --model)
        design = design_hash(st.controls, st.activations, st.shift_mm)
    else:
        model = ModelDir.read(ctx.model_dir(part.model))
        des = current_design(ctx, part)
        design = None if des is None else design_hash(des.controls, des.levels, des.shift_mm)
    return {"anatomy": anatomy_hash(ctx.anatomy), "mesh": mesh_files_hash(ctx.mesh), "model": model.model_hash(),
            "design": design}


def current_design(ctx: Context, part: Part):
    """The part's design now (None for a derived part whose inputs are not finished)."""
    from tonguepipe.studies import make_design

    controls, _ = model_controls(ctx, part.model)
    if part.builder is None:
        return make_design(part.design, controls, **part.options)
    if any(not ctx.complete(n) for n in part.needs):
        return None
    if part.needs:
        return _design_from_text(derived_design(ctx, part).read_text(), controls)
    text, _ = getattr(derived, part.builder)(controls, {})
    return _design_from_text(text, controls)


def archived_parts(ctx: Context, parts: list[Part], *, check: bool = True) -> set[str]:
    """The parts the archive holds, checked against the current inputs (anatomy, mesh, model, design): one
    archived from other inputs stops the job with one line (``check``), before anything runs."""
    from .progress import chunks, read_progress

    held = set()
    for part in parts:
        rec = ctx.archive.part(part.name)
        if rec is None:
            if check and chunks(ctx.archive, part.name):  # an unfinished part's runs: the same check
                ensure_models(ctx, [part], lambda _m: None)
                read_progress(ctx.archive, part.name, part_key(ctx, part))
            continue
        if check:
            ensure_models(ctx, [part], lambda _m: None)
            ctx.archive.check_key(part.name, part_key(ctx, part))
        held.add(part.name)
        ctx.archived_parts = held  # a later derived part's design may read the earlier archived ones
    return held


def _write_state(ctx: Context, state: dict) -> None:
    atomic_write_text(ctx.out / JOB_FILE, json.dumps(state, indent=1, default=str) + "\n")


def format_state(state: dict, per_run_s: float | None = None, jobs: int = 2) -> str:
    """A status table: part, state, runs ok/failed/pending, and the time the pending runs will take.

    A part's estimate takes its own median solver time; a part not started takes the median over the parts
    that have run (the same mesh and, usually, strategy), and only without any the given ``per_run_s``.
    """
    from tonguepipe.studies.create import duration_text

    lines = [f"mesh {state['mesh']}", f"{'part':<14}{'state':<28}{'runs':>6}{'ok':>6}{'failed':>7}{'pending':>8}"
             f"{'est. time':>11}"]
    measured = [s["median_solver_s"] for s in state["parts"].values() if s.get("median_solver_s")]
    fallback = statistics.median(measured) if measured else per_run_s
    for name, s in state["parts"].items():
        pending = s.get("pending", s.get("runs", 0))
        per = s.get("median_solver_s") or fallback
        est = "" if per is None or not pending else duration_text(pending * per / max(jobs, 1))
        lines.append(f"{name:<14}{s['state'][:27]:<28}{s.get('runs', 0):>6}{s.get('ok', 0):>6}"
                     f"{s.get('failed', 0):>7}{pending:>8}{est:>11}")
    return "\n".join(lines)
