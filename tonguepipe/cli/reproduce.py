"""`tonguepipe reproduce`: the dissertation's studies on the validated mesh and the report beside its numbers
(tonguepipe.reproduce). Resumable: rerun the same command after a kill and it does only what is missing.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING

import typer

from tonguepipe.reproduce.progress import EVERY_RUNS, EVERY_S, CheckpointEvery

from .choices import Strategy
from .options import GATHERED, gathered, run_settings, solve_options

if TYPE_CHECKING:
    from tonguepipe.dispatch import RunSettings
    from tonguepipe.reproduce.settings import ReproducePlaces


app = typer.Typer(help="Reproduce the dissertation's studies on the mesh selected by `validate mesh`, and report.",
                  no_args_is_help=True)


def _names(text: str | None) -> list[str] | None:
    return [t.strip() for t in text.split(",") if t.strip()] if text else None


def _models(items: list[str] | None) -> dict[str, Path]:
    from tonguepipe.errors import ValidationError

    out = {}
    for item in items or []:
        key, sep, path = item.partition("=")
        if not sep or not key or not path:
            raise ValidationError(f"--model {item!r}: give KEY=MODEL_DIR, e.g. halle=runs/model_halle")
        out[key.strip()] = Path(path.strip())
    return out


def _places(anatomy: Path, out: Path, meshval: Path, mesh: Path | None):
    from tonguepipe.reproduce.settings import ReproducePlaces

    return ReproducePlaces(anatomy, out, meshval=meshval, mesh=mesh)


#: --anatomy, --out, --meshval, --mesh: where every reproduce command reads and writes, as a ReproducePlaces
with_places = gathered("places", {
    "anatomy": (Path, typer.Option(Path("runs/phantom"), "--anatomy",
                                   help="anatomy folder (the models are assigned from it)")),
    "out": (Path, typer.Option(Path("runs/reproduce"), "--out", help="reproduction folder")),
    "meshval": (Path, typer.Option(Path("runs/meshval"), "--meshval",
                                   help="`validate mesh` folder: its selected mesh")),
    "mesh": (Path, typer.Option(None, "--mesh", help="use this mesh instead of the validation's selection")),
}, _places)


@app.command("run")
@with_places
@gathered("settings", solve_options(jobs_help="worker processes", threads_help="solver threads per worker"),
          run_settings)
def run_cmd(
    places: ReproducePlaces = GATHERED,  # --anatomy, --out, --meshval, --mesh (with_places)
    parts: str = typer.Option(None, "--parts", help="only these parts (comma-separated), e.g. d1,test,single"),
    skip: str = typer.Option(None, "--skip", help="leave these parts out"),
    large: bool = typer.Option(True, "--large/--no-large", help="--no-large: leave out D2, D3 and D5"),
    model: list[str] = typer.Option(None, "--model", help="KEY=MODEL_DIR: run KEY's parts on an existing model "
                                    "(keys: symmetric, antisymmetric, symmetric-hyoid, halle)"),
    archive: Path = typer.Option(None, "--archive", help="the reproduction archive (make reproduce: reproduction/): "
                                 "each part archived as it finishes; parts archived from the same inputs are not "
                                 "solved again"),
    verify: bool = typer.Option(True, "--verify/--no-verify", help="re-solve a sample of each part's accelerated "
                                "runs along FEBio's path (as study run does)"),
    settings: RunSettings = GATHERED,  # --jobs, --backend, --strategy, --timeout, --threads
    dry_run: bool = typer.Option(False, "--dry-run", help="check every design and print the plan; run nothing"),
    checkpoint_runs: int = typer.Option(EVERY_RUNS, "--checkpoint-runs", help="with --archive: archive a part's "
                                        "finished runs every this many runs (a killed job loses at most that)"),
    checkpoint_minutes: float = typer.Option(EVERY_S / 60, "--checkpoint-minutes", help="... or every this many "
                                             "minutes, whichever comes first"),
) -> None:
    """Models, studies, runs, analyses and report, in dependency order; continues where it stopped, also on a
    fresh folder from the archive (a part's runs archived by its checkpoints are not solved again)."""
    from tonguepipe.reproduce.job import format_state, reproduce
    from tonguepipe.reproduce.settings import PartChoice, ReproduceSteps

    steps = ReproduceSteps(dry_run=dry_run, verify=verify,
                           checkpoint=CheckpointEvery(runs=checkpoint_runs, seconds=checkpoint_minutes * 60))
    state = reproduce(replace(places, models=_models(model), archive=archive),
                      parts=PartChoice(_names(parts), _names(skip), large=large), run=settings,
                      steps=steps, say=typer.echo)
    typer.echo(format_state(state, _per_run(places.meshval, state), settings.jobs))


def _per_run(meshval: Path | None, state: dict) -> float | None:
    """Seconds per run on the selected mesh, from the mesh validation's SL runs (for the estimates)."""
    from tonguepipe.errors import TonguepipeError
    from tonguepipe.validation.meshval import read_result

    if meshval is None:
        return None
    try:
        result = read_result(meshval)
    except TonguepipeError:
        return None
    for r in result["rows"]:
        if r.get("mesh") == state.get("mesh") and "full" in r:
            return r["full"].get("solver_wall_s")
    return None


@app.command("checkpoint")
@with_places
def checkpoint_cmd(
    places: ReproducePlaces = GATHERED,  # --anatomy, --out, --meshval, --mesh (with_places)
    archive: Path = typer.Option(..., "--archive", help="the reproduction archive (make reproduce: reproduction/)"),
    parts: str = typer.Option(None, "--parts", help="only these parts (comma-separated)"),
) -> None:
    """Archive the finished runs of every unfinished part now (run it before a session ends, while or after
    `reproduce run` runs): a later run on a fresh folder solves only the runs the archive does not hold."""
    from tonguepipe.reproduce.job import checkpoint_parts
    from tonguepipe.reproduce.parts import select

    names = [p.name for p in select(_names(parts))] if parts else None
    for name, n in checkpoint_parts(replace(places, archive=archive), names).items():
        typer.echo(f"{name}: {n} runs archived now")


@app.command("status")
@with_places
def status_cmd(
    places: ReproducePlaces = GATHERED,  # --anatomy, --out, --meshval, --mesh (with_places)
    jobs: int = typer.Option(2, "--jobs", help="workers assumed by the time estimate"),
    archive: Path = typer.Option(None, "--archive", help="the reproduction archive (its parts count as done)"),
    strategy: Strategy = typer.Option(None, "--strategy", help="the strategy whose measured per-run times the "
                                      "estimate uses (default: the job's, from job.json; else family)"),
) -> None:
    """Each part's runs (ok, failed, pending) and the hours the pending runs need at the measured speed of the
    strategy (the median solver time of the runs that strategy solved; the archive's parts count too)."""
    import json

    from tonguepipe.dispatch import RunSettings, solve_settings
    from tonguepipe.reproduce.job import format_state, reproduce
    from tonguepipe.reproduce.settings import ReproduceSteps

    job = places.out / "job.json"
    chosen = strategy.value if strategy is not None else (
        json.loads(job.read_text()).get("strategy", "family") if job.is_file() else "family")

    state = reproduce(replace(places, archive=archive), run=RunSettings(solve=solve_settings(strategy=chosen)),
                      steps=ReproduceSteps(dry_run=True))
    typer.echo(format_state(state, _per_run(places.meshval, state), jobs))


@app.command("report")
@with_places
def report_cmd(
    places: ReproducePlaces = GATHERED,  # --anatomy, --out, --meshval, --mesh (with_places)
    from_archive: Path = typer.Option(None, "--from", help="rebuild report.md / report.html in this reproduction "
                                      "archive from its own files alone (no runs/, no stores)"),
    archive: Path = typer.Option(None, "--archive", help="the reproduction archive: the analyses of parts whose "
                                 "stores are gone are kept from it"),
) -> None:
    """Redo the analyses of what has finished and rewrite report.md / report.html (runs nothing)."""
    if from_archive is not None:
        from tonguepipe.reproduce.archive import report_from_archive

        md, html = report_from_archive(from_archive)
        typer.echo(f"written: {md}, {html}")
        return
    from tonguepipe.reproduce.analyses import run_analyses
    from tonguepipe.reproduce.archive import Archive
    from tonguepipe.reproduce.job import Context, reproduce
    from tonguepipe.reproduce.report import write_report
    from tonguepipe.reproduce.settings import ReproduceSteps

    state = reproduce(replace(places, archive=archive), steps=ReproduceSteps(dry_run=True))
    ctx = Context(places.out, places.anatomy, Path(state["mesh"]),
                  archive=Archive(archive) if archive is not None else None)
    ctx.archived_parts = {p for p, s in state["parts"].items() if s.get("state") == "done (archived)"}
    state["analyses"] = run_analyses(ctx, typer.echo)
    md, html = write_report(ctx, state)
    typer.echo(f"written: {md}, {html}")
