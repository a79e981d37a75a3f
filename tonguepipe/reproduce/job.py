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
import os
import statistics
import time
from collections.abc import Callable
from pathlib import Path

from tonguepipe.atomic import atomic_write_text
from tonguepipe.errors import TonguepipeError, ValidationError

from . import derived
from .parts import MODELS, PARTS, Part, select

JOB_FILE = "job.json"


class Context:
    """Paths and state of one reproduction folder."""

    def __init__(self, out: Path, anatomy: Path, mesh: Path, model_overrides: dict[str, Path] | None = None):
        self.out, self.anatomy, self.mesh = Path(out), Path(anatomy), Path(mesh)
        self.overrides = {k: Path(v) for k, v in (model_overrides or {}).items()}

    def model_dir(self, key: str) -> Path:
        return self.overrides.get(key, self.out / "models" / key)

    def study_dir(self, part: str) -> Path:
        return self.out / "studies" / part

    def complete(self, part: str) -> bool:
        """Every run of the part's study has finished (ok or failed) and is in its store."""
        from tonguepipe.store import open_results

        folder = self.study_dir(part)
        if not (folder / "results.h5").is_file() or not (folder / "study.json").is_file():
            return False
        with open_results(folder) as r:
            return bool(r.n_runs) and not any(s == "pending" for s in r.status)


def model_controls(ctx: Context, key: str) -> tuple[list[str], bool]:
    """(controls, has hyoid sets) of a model: from its model.json when it exists, else from its scheme."""
    mj = ctx.model_dir(key) / "model.json"
    if mj.is_file():
        m = json.loads(mj.read_text())
        return list(m["controls"]), bool(m.get("hyoid"))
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


def create_part(ctx: Context, part: Part) -> bool:
    """Create (or complete) the part's study; False when its inputs are not finished yet."""
    from tonguepipe.studies import create_study

    if any(not ctx.complete(n) for n in part.needs):
        return False
    kwargs = dict(part.options)
    if part.builder is not None:
        controls, _ = model_controls(ctx, part.model)
        text, notes = getattr(derived, part.builder)(controls, {n: ctx.study_dir(n) for n in part.needs})
        csv_path = ctx.out / "derived" / f"{part.name}.csv"
        atomic_write_text(csv_path, text)
        atomic_write_text(csv_path.with_suffix(".json"), json.dumps(notes, indent=1, default=float) + "\n")
        kwargs["csv_path"] = csv_path
    create_study(str(ctx.study_dir(part.name)), design=part.design, model_dir=ctx.model_dir(part.model),
                 force=part.builder is not None and bool(part.needs), **kwargs)
    return True


def part_state(ctx: Context, part: Part, expected_runs: int = 0) -> dict:
    """Runs done/failed/pending of a part's study (from its run folders), and median solver wall time."""
    from tonguepipe.studies import load_study, read_done

    folder = ctx.study_dir(part.name)
    if not (folder / "study.json").is_file():
        waiting = [n for n in part.needs if not ctx.complete(n)]
        return {"state": f"waiting for {', '.join(waiting)}" if waiting else "not created", "runs": expected_runs,
                "pending": expected_runs}
    st = load_study(folder)
    ids = list(dict.fromkeys(st.run_ids))
    ok = failed = 0
    walls = []
    for rid in ids:
        d = read_done(st.run_dir(rid))
        if d is None:
            continue
        if d.get("status") == "ok":
            ok += 1
            if d.get("wall_time") is not None:
                walls.append(float(d["wall_time"]))
        else:
            failed += 1
    pending = len(ids) - ok - failed
    return {"state": "done" if pending == 0 else ("running" if ok + failed else "created"), "rows": st.n_runs,
            "runs": len(ids), "ok": ok, "failed": failed, "pending": pending,
            "median_solver_s": statistics.median(walls) if walls else None}


def reproduce(
    anatomy: str | os.PathLike,
    out: str | os.PathLike,
    *,
    meshval: str | os.PathLike | None = None,
    mesh: str | os.PathLike | None = None,
    only: list[str] | None = None,
    skip: list[str] | None = None,
    large: bool = True,
    models: dict[str, Path] | None = None,
    jobs: int = 2,
    backend: str = "bundled",
    strategy: str = "exact",
    timeout: float | None = None,
    threads: int = 1,
    dry_run: bool = False,
    analyse: bool = True,
    report: bool = True,
    say: Callable[[str], None] | None = None,
) -> dict:
    """Run (or continue) the reproduction on the selected mesh; returns the job state (job.json).

    ``strategy``: how the bundled solver solves the runs still to do (exact, fast, family; in job.json).
    """
    from tonguepipe.dispatch import check_options, run_study
    from tonguepipe.harvest import harvest_study
    from tonguepipe.studies import load_study
    from tonguepipe.validation.meshval import selected_mesh

    # before anything: a bad combination (e.g. --strategy fast with FEBio) is a usage error, not a failed part
    check_options(timeout=timeout, jobs=jobs, threads=threads, backend=backend, strategy=strategy)
    backend_options = {"strategy": strategy} if strategy != "exact" else {}
    say = say or (lambda _m: None)
    if mesh is None:
        if meshval is None:
            raise ValidationError("reproduce: give the mesh validation folder (--meshval) or a mesh (--mesh)")
        mesh = selected_mesh(meshval)
    if not (Path(mesh).exists() or Path(f"{mesh}_node.ascii").exists()):
        raise ValidationError(f"reproduce: mesh {mesh} not found")
    unknown = set(models or {}) - set(MODELS)
    if unknown:
        raise ValidationError(f"reproduce: unknown model key(s) {', '.join(sorted(unknown))}; known: {', '.join(MODELS)}")
    ctx = Context(Path(out), Path(anatomy), Path(mesh), models)
    parts = select(only, skip, large=large)
    problems, counts = preflight(ctx, parts)
    if problems:
        raise ValidationError("reproduce: designs the models cannot express, nothing was run: " + "; ".join(problems))
    others = [p for p in PARTS if p not in parts]
    counts.update(preflight(ctx, others)[1])  # the parts not run now are still reported
    state = {"mesh": str(ctx.mesh), "anatomy": str(ctx.anatomy), "meshval": str(meshval) if meshval else None,
             "strategy": strategy, "selected": [p.name for p in parts],
             "parts": {p.name: part_state(ctx, p, counts.get(p.name, 0)) for p in PARTS}}
    if dry_run:
        return state
    ctx.out.mkdir(parents=True, exist_ok=True)
    ensure_models(ctx, parts, say)
    for part in parts:
        t0 = time.perf_counter()
        try:
            if not create_part(ctx, part):
                state["parts"][part.name] = part_state(ctx, part, counts.get(part.name, 0))
                say(f"{part.name}: {state['parts'][part.name]['state']}")
                continue
            st = load_study(ctx.study_dir(part.name))
            summary = run_study(st, jobs=jobs, backend=backend, backend_options=backend_options, timeout=timeout,
                                threads=threads)
            harvest_study(st.folder)  # with each run's diagnostics
            say(f"{part.name}: {summary.ok} ok, {summary.failed} failed, {summary.skipped} already done "
                f"({time.perf_counter() - t0:.0f} s)")
        except TonguepipeError as exc:
            say(f"{part.name}: failed: {exc}")
            state["parts"][part.name] = {"state": f"failed: {exc}"}
            _write_state(ctx, state)
            continue
        state["parts"][part.name] = part_state(ctx, part)
        _write_state(ctx, state)
    if analyse:
        from .analyses import run_analyses

        state["analyses"] = run_analyses(ctx, say)
    _write_state(ctx, state)
    if report:
        from .report import write_report

        md, html = write_report(ctx, state)
        say(f"report: {md} and {html}")
    return state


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
