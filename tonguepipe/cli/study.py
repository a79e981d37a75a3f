"""`tonguepipe study`: create, run and inspect studies (tonguepipe.studies, tonguepipe.dispatch)."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import typer

from .choices import (
    STRATEGY_HELP,
    Backend,
    Cluster,
    Design,
    Strategy,
    Target,
    chosen_strategy,
    scheme_option,
)
from .options import GATHERED, gathered, json_option
from .output import echo_json, progress_bar, say_to

if TYPE_CHECKING:
    from tonguepipe.dispatch import ClusterResources
    from tonguepipe.studies import ModelSource

app = typer.Typer(help="Studies: a design of runs on a model, dispatched locally, on Dask or on Slurm.",
                  no_args_is_help=True)

#: --samples beyond this is refused before a design is drawn (the runs cap, studies.create.MAX_RUNS, is checked
#: only after: a draw of 1e8 lhs samples took 5.2 GB before it was refused).
MAX_SAMPLES = 1_000_000
#: The largest --runs-from file read (a run id is 17 bytes a line: 4 million runs).
MAX_RUN_LIST_BYTES = 64 << 20


def _levels(text: str | None) -> list[float] | None:
    if not text:
        return None
    from tonguepipe.errors import UsageError

    try:
        return [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise UsageError(f"--levels {text!r}: give numbers in MPa separated by commas, e.g. 0,0.175,0.35") from None


# ------------------------------------------------------------------- option groups (cli.options.gathered)

def _model_source(mesh: Path | None, anatomy: Path | None, scheme: str, hyoid: bool, model: Path | None):
    from tonguepipe.studies import ModelSource

    return ModelSource(model_dir=model, mesh=mesh, anatomy=anatomy, scheme=scheme, hyoid=hyoid)


#: --mesh, --anatomy, --scheme, --hyoid, --model: where `study create`'s model comes from, as a ModelSource
#: (an existing model folder, or a mesh assigned now).
with_model_source = gathered("source", {
    "mesh": (Path, typer.Option(None, "--mesh", help="mesh folder or base (assigned now with --scheme)")),
    "anatomy": (Path, typer.Option(None, "--anatomy", help="anatomy folder (default: the mesh's own)")),
    "scheme": (str, scheme_option(" (for --mesh)")),
    "hyoid": (bool, typer.Option(False, "--hyoid", help="prescribed hyoid/jaw sets (for shift designs)")),
    "model": (Path, typer.Option(None, "--model", help="an existing model folder (from `tonguepipe assign`)")),
}, _model_source)


def _cluster_resources(time: str | None, mem: str | None, partition: str | None, account: str | None,
                       sbatch_opts: list[str], throttle: int | None):
    from tonguepipe.dispatch import ClusterResources

    return ClusterResources.from_options(time=time, mem=mem, partition=partition, account=account,
                                         sbatch_opts=sbatch_opts, throttle=throttle)


#: --time, --mem, --partition, --account, --sbatch-opt, --throttle: what a Slurm task (or a Dask worker on
#: Slurm) asks for, as ClusterResources (checked when the command starts).
with_cluster_resources = gathered("resources", {
    "time": (str, typer.Option(None, "--time", help="slurm, dask --cluster slurm: time limit per task, minutes "
                               "or [D-]HH:MM:SS (default: the estimate with a margin)")),
    "mem": (str, typer.Option(None, "--mem", help="slurm, dask --cluster slurm: memory per task, e.g. 3G "
                              "(default: the estimate with a margin)")),
    "partition": (str, typer.Option(None, "--partition", "-p", help="slurm: partition (queue)")),
    "account": (str, typer.Option(None, "--account", "-A", help="slurm: account to charge")),
    "sbatch_opts": (list[str], typer.Option([], "--sbatch-opt", help="slurm: one more sbatch option, e.g. "
                                            "--sbatch-opt=--qos=long (repeatable)")),
    "throttle": (int, typer.Option(None, "--throttle", help="slurm: at most N array tasks running at once (%N)")),
}, _cluster_resources)


def plan_dict(plan, jobs: int) -> dict:
    """What `study create` (or its --dry-run) prints with --json."""
    from tonguepipe.dispatch.resources import run_estimate

    seconds, mb = run_estimate(plan.n_nodes)
    return {"name": plan.name, "folder": str(plan.folder), "design": plan.design.name, "runs": plan.design.n_runs,
            "controls": list(plan.design.controls), "nodes": plan.n_nodes, "elements": plan.n_el,
            "store_bytes": plan.store_bytes, "run_folders_bytes": plan.run_folders_bytes,
            "peak_log_bytes": plan.peak_log_bytes, "cpu_seconds": round(plan.cpu_seconds, 1),
            "hours_on_workers": round(plan.cpu_seconds / max(jobs, 1) / 3600, 3), "workers": jobs,
            "seconds_per_run": round(seconds, 2), "memory_per_run_mb": mb,
            "created": plan.created, "reused": plan.reused}


@app.command("create")
@with_model_source
def create(
    name: str = typer.Argument(..., help="study name (a folder under runs/) or a path"),
    design: Design = typer.Option(..., "--design", "-d", case_sensitive=False, help="the design (docs/design/pipeline.md §4 lists them)"),
    source: ModelSource = GATHERED,  # --mesh, --anatomy, --scheme, --hyoid, --model (with_model_source)
    csv: Path = typer.Option(None, "--csv", help="design csv: header of control names, one row per run (MPa)"),
    levels: str = typer.Option(None, "--levels", help="levels per control for --design levels, e.g. 0,0.35"),
    samples: int = typer.Option(None, "--samples", min=1, max=MAX_SAMPLES, help="run count for test/sobol/lhs"),
    seed: int = typer.Option(0, "--seed", min=0, help="seed for test/sobol/lhs (a whole number >= 0)"),
    from_study: str = typer.Option(None, "--from-study", help="D3: the D2 study whose store gives the patterns"),
    basis: str = typer.Option(None, "--basis", help="D3: the D1 study whose PCA is P1, the basis of the extremes "
                              "(default: the D2 study's own runs at D1's levels, A1 ⊂ A2)"),
    stresses: bool = typer.Option(False, "--stresses", help="also record element stresses"),
    dry_run: bool = typer.Option(False, "--dry-run", help="print run count, disk and time estimates only"),
    force: bool = typer.Option(False, "--force", help="allow a design over the size cap / replace a study's inputs"),
    jobs: int = typer.Option(2, "--jobs", min=1, help="workers assumed by the time estimate"),
    strategy: Strategy = typer.Option(Strategy.family, "--strategy", help=STRATEGY_HELP + " (the study's default "
                                      "for `study run`)"),
    json_out: bool = json_option("the plan (counts, estimates)"),
) -> None:
    """Write a study: design.csv, the shared model and two decks (auto + fallback stepping) per run."""
    from tonguepipe.studies import CreateSettings, DesignChoice
    from tonguepipe.workflow import create_study

    settings = CreateSettings(
        DesignChoice(design.value, csv_path=csv, levels=_levels(levels), samples=samples, seed=seed,
                     from_study=from_study),
        source, stresses=stresses, strategy=strategy.value, dry_run=dry_run, force=force)
    plan = create_study(name, settings, basis=basis, log=say_to(json_out))
    if json_out:
        echo_json(plan_dict(plan, jobs))
        return
    typer.echo(plan.summary(jobs))
    if plan.created:
        typer.echo(f"wrote {plan.folder} ({plan.design.n_runs} runs, {plan.reused} run folders reused)")


def _progress(total: int, quiet: bool):
    """A progress bar of runs (done / failed, ETA) on a terminal's stderr and the callback that advances it."""
    from .output import on_terminal

    if quiet or total == 0 or not on_terminal():
        return None, lambda rec: None
    from rich.progress import MofNCompleteColumn, TextColumn, TimeRemainingColumn

    prog = progress_bar(TextColumn("runs"), MofNCompleteColumn(), TextColumn("failed {task.fields[failed]}"),
                        TextColumn("ETA"), TimeRemainingColumn())
    task = prog.add_task("runs", total=total, failed=0)
    failed = [0]

    def advance(rec: dict) -> None:
        if rec["status"] == "failed":
            failed[0] += 1
        prog.update(task, advance=1, failed=failed[0])

    return prog, advance


#: Outside a terminal (sbatch, nohup, output to a file), a progress line at least this often, in seconds ...
LINE_EVERY_S = 60.0
#: ... and each time this fraction of the runs more has finished.
LINE_EVERY_FRACTION = 0.05


def _rate_text(per_s: float) -> str:
    """A rate of runs in the unit that reads best: ``3.5 runs/s``, ``2.1 runs/min``, ``0.4 runs/h``."""
    unit, r = next(((u, per_s * k) for u, k in (("s", 1.0), ("min", 60.0)) if per_s * k >= 1.0), ("h", per_s * 3600))
    return f"{r:.2g} runs/{unit}" if r < 10 else f"{r:.0f} runs/{unit}"


class _Lines:
    """Progress as plain lines on stderr, for batch jobs: runs done (and failed) of the total, the rate and the
    time left, each time LINE_EVERY_FRACTION more of the runs has finished and at least every LINE_EVERY_S
    seconds while nothing finishes (a background timer), so a log file shows a long study is alive."""

    def __init__(self, total: int, *, every_s: float | None = None, fraction: float | None = None, write=None):
        import math
        import sys
        import threading
        import time

        self.total, self.done, self.failed = total, 0, 0
        self.every_s = LINE_EVERY_S if every_s is None else every_s
        self.step = max(1, math.ceil(total * (LINE_EVERY_FRACTION if fraction is None else fraction)))
        self._clock = time.monotonic
        self._write = write or (lambda line: print(line, file=sys.stderr, flush=True))
        self.t0 = self.last_t = self._clock()
        self.last_done = 0
        self._lock, self._stop = threading.Lock(), threading.Event()
        self._thread = threading.Thread(target=self._tick, name="tonguepipe-progress", daemon=True)

    def start(self) -> None:
        self._write(f"runs: 0/{self.total} to do")
        self._thread.start()

    def advance(self, rec: dict) -> None:
        with self._lock:
            self.done += 1
            self.failed += rec.get("status") == "failed"
            if self.done - self.last_done >= self.step or self.done == self.total:
                self._say()

    def line(self) -> str:
        from tonguepipe.studies.create import duration_text

        elapsed = max(self._clock() - self.t0, 1e-9)
        head = f"runs: {self.done}/{self.total} done ({self.failed} failed), {duration_text(elapsed)} elapsed"
        if self.done == 0:
            return head + ", time left unknown until a run finishes"
        rate = self.done / elapsed
        left = "done" if self.done >= self.total else f"about {duration_text((self.total - self.done) / rate)} left"
        return f"{head}, {_rate_text(rate)}, {left}"

    def _say(self) -> None:
        self._write(self.line())
        self.last_t, self.last_done = self._clock(), self.done

    def _tick(self) -> None:
        while True:
            with self._lock:
                wait = self.last_t + self.every_s - self._clock()
                if wait <= 0:
                    self._say()
                    continue
            if self._stop.wait(wait):
                return

    def stop(self) -> None:
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(timeout=5)


class _Bar:
    """The run progress, shown only once `run_study` has checked its options and chosen the runs: a bar on a
    terminal, plain lines (:class:`_Lines`) otherwise. It also counts the runs that finished, for the message
    of an interrupt."""

    def __init__(self, quiet: bool):
        self.quiet, self.prog, self.lines = quiet, None, None
        self.total, self.finished = None, {"ok": 0, "failed": 0}
        self._advance = lambda rec: None

    def start(self, total: int) -> None:
        from .output import on_terminal

        self.total = total
        if self.quiet or total == 0:
            return
        if on_terminal():
            self.prog, self._advance = _progress(total, self.quiet)
            self.prog.start()
        else:
            self.lines = _Lines(total)
            self._advance = self.lines.advance
            self.lines.start()

    def advance(self, rec: dict) -> None:
        status = rec.get("status", "failed")
        self.finished[status] = self.finished.get(status, 0) + 1
        self._advance(rec)

    def stop(self) -> None:
        if self.prog is not None:
            self.prog.stop()
        if self.lines is not None:
            self.lines.stop()
        self.prog = self.lines = None

    def interrupted(self, st, harvested: bool | None) -> str:
        """What an interrupt leaves behind and how to go on, in one line. ``harvested``: whether results.h5
        was brought up to date after it (None: not tried, as for a --slice run)."""
        n = sum(self.finished.values())
        of = f" of {self.total}" if self.total is not None else ""
        parts = ", ".join(f"{v} {k}" for k, v in self.finished.items() if v) or "none"
        store = {True: "; results.h5 is up to date with them",
                 False: f"; results.h5 is not (run `tonguepipe harvest {st.folder}`)", None: ""}[harvested]
        return (f"interrupted: {n}{of} runs finished before it ({parts}) and are kept{store}; resume with "
                f"`tonguepipe study run {st.folder}` (it runs only what is missing)")


@app.command("run")
@with_cluster_resources
def run(
    name: str = typer.Argument(..., help="study name or folder"),
    target: Target = typer.Option(Target.local, "--target", "-t", help="local (joblib), dask or slurm (job array)"),
    jobs: int = typer.Option(2, "--jobs", "-j", min=1,
                             help="worker processes (local), workers (dask) or array tasks (slurm)"),
    backend: Backend = typer.Option(Backend.bundled, "--backend", help="bundled (tonguepipe-solve) or febio"),
    febio: str = typer.Option(None, "--febio", help="FEBio executable (default: $TONGUEPIPE_FEBIO, febio4 on PATH)"),
    timeout: float = typer.Option(None, "--timeout", help="seconds per solver attempt (> 0)"),
    threads: int = typer.Option(1, "--threads", min=1, help="solver threads per worker (OMP/MKL/NUMBA_NUM_THREADS)"),
    force: bool = typer.Option(False, "--force", help="rerun every run, finished ones too"),
    slice_: str = typer.Option(None, "--slice", help="i/n: only every n-th run from the i-th (Slurm array tasks)"),
    runs_from: Path = typer.Option(None, "--runs-from", help="only the run ids listed in this file, one per line "
                                   "(with --slice: every n-th of them)"),
    scheduler: str = typer.Option(None, "--scheduler", help="dask: a scheduler address, e.g. tcp://head:8786"),
    cluster: Cluster = typer.Option(None, "--cluster", help="dask: where the workers come from: local "
                                    "(a LocalCluster, the default) or slurm (dask-jobqueue)"),
    resources: ClusterResources = GATHERED,  # --time, --mem, --partition, --account, --sbatch-opt, --throttle
    submit: bool = typer.Option(True, "--submit/--no-submit", help="slurm: submit the scripts with sbatch"),
    harvest: bool = typer.Option(True, "--harvest/--no-harvest", help="harvest into results.h5 afterwards "
                                 "(slurm: a harvest job after the array, --dependency=afterany)"),
    archive: bool = typer.Option(True, "--archive/--no-archive", help="as each run ends: final arrays to final.npz, "
                                 "logs gzipped without data rows (keeps disk use near the store's)"),
    plot: bool = typer.Option(False, "--plot", help="keep each run's plot file, runs/<id>/run.xplt (FEBio Studio): "
                              "the states the deck's plot_level asks for"),
    strategy: Strategy = typer.Option(None, "--strategy", help=STRATEGY_HELP + " (default: the study's, "
                                      "set by `study create --strategy` (family unless told), exact with "
                                      "--backend febio)"),
    verify: int = typer.Option(None, "--verify", min=0, help="afterwards re-solve N random runs solved by another "
                               "strategy along FEBio's path and record the largest relative |Δu| (verify.json); "
                               "default: 1 in 200 of them, at least 2 (0: none)"),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="no progress (a bar on a terminal, else a line at "
                               "least every 60 s and every 5 % of the runs, on stderr)"),
    json_out: bool = json_option("the summary (or the submission)"),
    new_model: bool = typer.Option(False, "--new-model", help="the shared model (model/) was changed on purpose: "
                                   "redo every run on it, under new run ids (without it such a study is refused)"),
) -> None:
    """Run the study's missing and failed runs (each failure is retried once with fixed stepping).

    Exit code 3 when every run was tried but some failed (their reasons: `tonguepipe study status`).
    One `study run` (or `harvest`) per study at a time: a second one stops with "busy: held by pid N".
    A --slice run (a Slurm array task) shares the study with the other slices; each run is locked alone.
    """
    from dataclasses import replace

    from tonguepipe.backends.settings import SolveSettings
    from tonguepipe.dispatch import RunSelection, RunSettings, TargetSettings, read_run_list
    from tonguepipe.studies import load_study

    settings = RunSettings(   # every option checked here, before the study is read or any work starts
        solve=SolveSettings(backend=backend.value, timeout=timeout, threads=threads, plot=plot,
                            executable=febio if backend == Backend.febio else None),
        target=TargetSettings(target.value, scheduler=scheduler, cluster=None if cluster is None else cluster.value,
                              resources=resources, submit=submit),
        runs=RunSelection(force=force, slice_=slice_, new_model=new_model),
        jobs=jobs, archive=archive, verify=verify, harvest=harvest)
    st = load_study(name)
    settings = settings.with_strategy(chosen_strategy(strategy, backend, default=st.strategy))
    if runs_from is not None:
        settings = replace(settings, runs=replace(settings.runs,
                                                  run_ids=tuple(read_run_list(_run_list_file(runs_from), st))))
    if plot:
        _check_plots(st)
    _run_and_report(st, settings, quiet=quiet, json_out=json_out)


def _run_list_file(path: Path) -> Path:
    """--runs-from must name a regular file of sensible size (not /dev/zero, a FIFO or a folder)."""
    import stat

    from tonguepipe.errors import InputFileError

    try:
        st = path.stat()
    except OSError as exc:
        raise InputFileError(f"--runs-from {path}: cannot read the run list ({exc.strerror or exc})") from None
    if not stat.S_ISREG(st.st_mode):
        raise InputFileError(f"--runs-from {path}: not a regular file (give a file of run ids, one per line)")
    if st.st_size > MAX_RUN_LIST_BYTES:
        raise InputFileError(f"--runs-from {path}: {st.st_size} bytes, more than a run list of "
                             f"{MAX_RUN_LIST_BYTES >> 20} MiB can be (one run id per line)")
    return path


def _run_and_report(st, settings, *, quiet: bool, json_out: bool) -> None:
    """`study run`'s workflow (tonguepipe.workflow.run) with a progress bar, then its result printed."""
    from tonguepipe.errors import Interrupted, RunsFailed
    from tonguepipe.workflow import RunInterrupted, run

    bar = _Bar(quiet or json_out or settings.target.name == "slurm")
    try:
        out = run(st, settings, on_start=bar.start, on_result=bar.advance)
    except RunInterrupted as exc:
        bar.stop()
        raise Interrupted(bar.interrupted(st, exc.harvested)) from None
    finally:
        bar.stop()
    summary, counts, checked = out.summary, out.store, out.verify
    for note in out.notes:
        typer.echo(f"note: {note}", err=True)
    if settings.target.name == "slurm":
        _report_submission(st, summary, json_out)
        return
    if json_out:
        echo_json({**summary.as_dict(), "store": counts, "verify": checked})
    else:
        if not quiet or summary.failed:
            busy = f" ({summary.busy} busy in another process)" if summary.busy else ""
            typer.echo(f"{summary.ok} ok, {summary.failed} failed, {summary.skipped} already done{busy}, "
                       f"{summary.selected} run in {summary.wall_time:.1f} s")
            for rid, why in list(summary.failures.items())[:20]:
                typer.echo(f"  failed {rid}: {why}")
        if counts is not None:
            from tonguepipe.cli.harvest import print_counts

            print_counts(counts, quiet)
    if checked is not None:
        from tonguepipe.dispatch.verify import verify_text

        typer.echo(verify_text(checked), err=not checked["passed"])
    if out.problem:
        raise RunsFailed(out.problem)


def _report_submission(st, summary, json_out: bool) -> None:
    if json_out:
        echo_json(summary.as_dict())
        return
    if not summary.script:
        typer.echo("nothing to run: every run is finished")
        return
    r = summary.resources
    typer.echo(f"job script {summary.script}: {r['runs']} runs in {r['n_tasks']} array tasks, per task "
               f"time {r['time']} ({r['time_from']}), memory {r['mem']} ({r['mem_from']}), {r['cpus']} CPU(s)")
    if summary.job_id:
        typer.echo(f"submitted array job {summary.job_id}"
                   + (f"; harvest job {summary.harvest_job_id} runs after it" if summary.harvest_job_id else ""))
        typer.echo(f"follow it with: tonguepipe study status {st.folder}")
    else:
        typer.echo(f"not submitted; submit with: sbatch {summary.script}, then "
                   f"sbatch --dependency=afterany:<job id> {r['harvest_script']}")


def status_dict(s, slurm: dict | None) -> dict:
    """What `study status --json` prints."""
    import numpy as np

    w = s.wall_times
    return {"name": s.name, "total": s.total, "counts": dict(s.counts), "retried_ok": s.retried_ok,
            "harvested": s.harvested, "store_differs": dict(s.store_differs), "model_changed": list(s.model_changed),
            "wall_time": None if not w.size else {"mean": float(np.mean(w)), "median": float(np.median(w)),
                                                  "max": float(np.max(w)), "total": float(np.sum(w))},
            "failures": [{"run_id": rid, "label": label, "reason": why} for rid, label, why in s.failures],
            "paths": dict(s.paths),
            "verification": None if s.verification is None else
            {k: v for k, v in s.verification.items() if k != "runs"},
            "slurm": slurm}


def _check_plots(st) -> None:
    """Decks written before plot files were part of a run say PLOT_NEVER: --plot would keep nothing."""
    from tonguepipe.errors import StudyError

    for rid in st.run_ids[:1]:
        deck = st.run(rid).deck
        if deck.is_file() and "PLOT_NEVER" in deck.read_text(errors="replace"):
            raise StudyError(f"study {st.name}: its decks say plot_level PLOT_NEVER, so --plot would write no "
                             "plot files; create the study again (its decks then plot the final state)")


@app.command("status")
def status(
    name: str = typer.Argument(..., help="study name or folder"),
    show: int = typer.Option(20, "--failures", min=0, help="how many failures to list"),
    json_out: bool = json_option("the status"),
    verify_store: bool = typer.Option(False, "--verify-store", help="also check every row of results.h5 against "
                                      "its checksums (reads the whole store); exit 1 if one is damaged"),
) -> None:
    """Counts by status, failures with their reasons, wall time per run; for a study submitted to Slurm,
    its jobs as sacct (or squeue) sees them."""
    from tonguepipe.dispatch.slurm import slurm_status, status_text
    from tonguepipe.studies import load_study
    from tonguepipe.studies.status import study_status

    st = load_study(name)
    s = study_status(st)
    slurm = slurm_status(st)
    if json_out:
        echo_json(status_dict(s, slurm))
        return
    typer.echo(s.text(show))
    if slurm is not None:
        typer.echo(status_text(slurm))
    if verify_store:
        _verify_store(st)


def _verify_store(st) -> None:
    """`study status --verify-store`: every row of results.h5 against its checksums, one line either way."""
    from tonguepipe.store import Results, StoreDamaged, store_file

    with Results(store_file(st.files.store), check_rows=False) as r:
        bad = r.damaged_rows()
        n = r.completed
    if bad:
        first = min(bad)
        raise StoreDamaged(f"{st.files.store}: {len(bad)} of {n} harvested rows are damaged (first: run "
                           f"{st.run_ids[first]}, {bad[first]}); `tonguepipe harvest {st.folder}` rebuilds them "
                           "from their run folders")
    typer.echo(f"results.h5: {n} harvested rows verified against their checksums, none damaged")
