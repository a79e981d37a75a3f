"""`tonguepipe study`: create, run and inspect studies (tonguepipe.studies, tonguepipe.dispatch)."""

from __future__ import annotations

from pathlib import Path

import typer

app = typer.Typer(help="Studies: a design of runs on a model, dispatched locally, on Dask or on Slurm.",
                  no_args_is_help=True)


def _levels(text: str | None) -> list[float] | None:
    if not text:
        return None
    from tonguepipe.errors import StudyError

    try:
        return [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise StudyError(f"--levels {text!r}: give numbers in MPa separated by commas, e.g. 0,0.175,0.35") from None


@app.command("create")
def create(
    name: str = typer.Argument(..., help="study name (a folder under runs/) or a path"),
    design: str = typer.Option(..., "--design", "-d", help="D1 D2 test D3 D4 D5 single hydrostat abd-el-malek "
                               "halle styloglossus meshval levels sobol lhs csv"),
    mesh: Path = typer.Option(None, "--mesh", help="mesh folder or base (assigned now with --scheme)"),
    anatomy: Path = typer.Option(None, "--anatomy", help="anatomy folder (default: the mesh's own)"),
    scheme: str = typer.Option("symmetric", "--scheme", help="control scheme for --mesh"),
    hyoid: bool = typer.Option(False, "--hyoid", help="prescribed hyoid/jaw sets (for shift designs)"),
    model: Path = typer.Option(None, "--model", help="an existing model folder (from `tonguepipe assign`)"),
    csv: Path = typer.Option(None, "--csv", help="design csv: header of control names, one row per run (MPa)"),
    levels: str = typer.Option(None, "--levels", help="levels per control for --design levels, e.g. 0,0.35"),
    samples: int = typer.Option(None, "--samples", help="run count for test/sobol/lhs"),
    seed: int = typer.Option(0, "--seed", help="seed for test/sobol/lhs"),
    from_study: str = typer.Option(None, "--from-study", help="D3: the D2 study whose store gives the patterns"),
    stresses: bool = typer.Option(False, "--stresses", help="also record element stresses"),
    dry_run: bool = typer.Option(False, "--dry-run", help="print run count, disk and time estimates only"),
    force: bool = typer.Option(False, "--force", help="allow a design over the size cap / replace a study's inputs"),
    jobs: int = typer.Option(2, "--jobs", help="workers assumed by the time estimate"),
) -> None:
    """Write a study: design.csv, the shared model and two decks (auto + fallback stepping) per run."""
    from tonguepipe.studies import create_study

    plan = create_study(name, design=design, model_dir=model, mesh=mesh, anatomy=anatomy, scheme=scheme,
                        hyoid=hyoid, csv_path=csv, levels=_levels(levels), samples=samples, seed=seed,
                        from_study=from_study, stresses=stresses, dry_run=dry_run, force=force, log=typer.echo)
    typer.echo(plan.summary(jobs))
    if plan.created:
        typer.echo(f"wrote {plan.folder} ({plan.design.n_runs} runs, {plan.reused} run folders reused)")


def _progress(total: int, quiet: bool):
    """A rich progress bar (runs done / failed, ETA) and the callback that advances it."""
    if quiet or total == 0:
        return None, lambda rec: None
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    prog = Progress(TextColumn("runs"), BarColumn(), MofNCompleteColumn(), TextColumn("failed {task.fields[failed]}"),
                    TimeElapsedColumn(), TextColumn("ETA"), TimeRemainingColumn())
    task = prog.add_task("runs", total=total, failed=0)
    failed = [0]

    def advance(rec: dict) -> None:
        if rec["status"] != "ok":
            failed[0] += 1
        prog.update(task, advance=1, failed=failed[0])

    return prog, advance


@app.command("run")
def run(
    name: str = typer.Argument(..., help="study name or folder"),
    target: str = typer.Option("local", "--target", "-t", help="local (joblib), dask or slurm"),
    jobs: int = typer.Option(2, "--jobs", "-j", help="worker processes (local/dask) or array tasks (slurm)"),
    backend: str = typer.Option("bundled", "--backend", help="bundled (tonguepipe-solve) or febio"),
    febio: str = typer.Option(None, "--febio", help="FEBio executable (default: $TONGUEPIPE_FEBIO, febio4 on PATH)"),
    timeout: float = typer.Option(None, "--timeout", help="seconds per solver attempt"),
    threads: int = typer.Option(1, "--threads", help="solver threads per worker (OMP/MKL/NUMBA_NUM_THREADS)"),
    force: bool = typer.Option(False, "--force", help="rerun every run, finished ones too"),
    slice_: str = typer.Option(None, "--slice", help="i/n: only every n-th run from the i-th (Slurm array tasks)"),
    scheduler: str = typer.Option(None, "--scheduler", help="dask scheduler address (default: a LocalCluster on 127.0.0.1)"),
    submit: bool = typer.Option(True, "--submit/--no-submit", help="slurm: submit the job script with sbatch"),
    harvest: bool = typer.Option(True, "--harvest/--no-harvest", help="harvest into results.h5 afterwards (local/dask)"),
    archive: bool = typer.Option(True, "--archive/--no-archive", help="as each run ends: final arrays to final.npz, "
                                 "logs gzipped without data rows (keeps disk use near the store's)"),
    plot: bool = typer.Option(False, "--plot", help="keep each run's plot file, runs/<id>/run.xplt (FEBio Studio): "
                              "the states the deck's plot_level asks for"),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="no progress bar"),
) -> None:
    """Run the study's missing and failed runs (each failure is retried once with fixed stepping)."""
    from tonguepipe.dispatch import run_study
    from tonguepipe.studies import load_study

    st = load_study(name)
    opts = {"executable": febio} if (backend == "febio" and febio) else {}
    if plot:
        _check_plots(st)
        opts["plot"] = True
    total = len(set(st.run_ids))
    prog, advance = _progress(total if target != "slurm" else 0, quiet)
    if prog is not None:
        prog.start()
    try:
        summary = run_study(st, target=target, jobs=jobs, backend=backend, backend_options=opts, timeout=timeout,
                            threads=threads, force=force, slice_=slice_, scheduler=scheduler, submit=submit,
                            archive=archive, on_result=advance)
    finally:
        if prog is not None:
            prog.stop()
    if target == "slurm":
        if summary.script:
            typer.echo(f"job script {summary.script}" + (f"; submitted as job {summary.job_id}" if summary.job_id else ""))
            typer.echo(f"harvest later with: tonguepipe harvest {st.folder}")
        else:
            typer.echo("nothing to run: every run is finished")
        return
    if not quiet or summary.failed:
        typer.echo(f"{summary.ok} ok, {summary.failed} failed, {summary.skipped} already done, "
                   f"{summary.selected} run in {summary.wall_time:.1f} s")
        for rid, why in list(summary.failures.items())[:20]:
            typer.echo(f"  failed {rid}: {why}")
    if harvest and slice_ is None:
        from tonguepipe.harvest import harvest_study

        counts = harvest_study(st.folder)
        if not quiet:
            typer.echo(f"store {counts['store']}: {counts['ok']} ok, {counts['failed']} failed, "
                       f"{counts['pending']} pending")


def _check_plots(st) -> None:
    """Decks written before plot files were part of a run say PLOT_NEVER: --plot would keep nothing."""
    from tonguepipe.errors import StudyError

    for rid in st.run_ids[:1]:
        deck = st.run_dir(rid) / "run.feb"
        if deck.is_file() and "PLOT_NEVER" in deck.read_text(errors="replace"):
            raise StudyError(f"study {st.name}: its decks say plot_level PLOT_NEVER, so --plot would write no "
                             "plot files; create the study again (its decks then plot the final state)")


@app.command("status")
def status(
    name: str = typer.Argument(..., help="study name or folder"),
    show: int = typer.Option(20, "--failures", help="how many failures to list"),
) -> None:
    """Counts by status, failures with their reasons, wall time per run."""
    from tonguepipe.studies.status import study_status

    typer.echo(study_status(name).text(show))
