"""`tonguepipe validate`: the dissertation's own validation criteria (tonguepipe.validation).

``validate mesh`` is §4.8: a mesh series, SL at full and half activation on each mesh, the three
criteria, the selected working mesh, a table and figures. ``validate laminae`` is §4.6's laminae count.
Both are resumable: rerun the same command after a kill and it does only what is missing.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import typer

from .options import GATHERED, gathered, run_settings, solve_options

if TYPE_CHECKING:
    from tonguepipe.dispatch import RunSettings


app = typer.Typer(help="The dissertation's validation criteria: the §4.8 mesh series, the §4.6 laminae count.",
                  no_args_is_help=True)


def _counts(text: str, what: str) -> list[int]:
    from tonguepipe.errors import ValidationError

    try:
        values = [int(float(x)) for x in text.split(",") if x.strip()]
    except ValueError:
        raise ValidationError(f"--{what} {text!r}: give whole numbers separated by commas") from None
    if not values or min(values) <= 0:
        raise ValidationError(f"--{what} {text!r}: give positive whole numbers separated by commas")
    return values


def _paths(text: str | None) -> list[Path] | None:
    return [Path(p.strip()) for p in text.split(",") if p.strip()] if text else None


def _box(text: str | None) -> dict | None:
    from tonguepipe.errors import ValidationError

    if not text:
        return None
    try:
        x0, x1, y0, z0 = (float(v) for v in text.split(","))
    except ValueError:
        raise ValidationError(f"--tip-box {text!r}: give four numbers x_min,x_max,y_min,z_min (mm)") from None
    if not x0 < x1:
        raise ValidationError(f"--tip-box {text!r}: x_min must be below x_max")
    return {"x_min": x0, "x_max": x1, "y_min": y0, "z_min": z0}


@app.command("mesh")
@gathered("settings", solve_options(jobs_help="worker processes per mesh (two runs per mesh)",
                                    threads_help="solver and mesher threads per worker"), run_settings)
def mesh_cmd(
    anatomy: Path = typer.Option(..., "--anatomy", help="anatomy folder the meshes are built from"),
    out: Path = typer.Option(Path("runs/meshval"), "--out", help="validation folder (meshes, models, studies, tables)"),
    nodes: str = typer.Option("1000,2600,15000,29000,46000,106000,180000", "--nodes",
                              help="target node counts of the series (Table 4.3 spans 988-347,298)"),
    meshes: str = typer.Option(None, "--meshes", help="validate these mesh folders/bases (comma-separated) "
                               "instead of building --nodes"),
    tip_box: str = typer.Option(None, "--tip-box", help="stress region x_min,x_max,y_min,z_min mm "
                                "(default §4.8's 54.45,59.4,100.98,28.38, for the dissertation's frame)"),
    settings: RunSettings = GATHERED,  # --jobs, --backend, --strategy, --timeout, --threads
    run: bool = typer.Option(True, "--run/--no-run", help="--no-run: only tabulate what has finished"),
    archive: Path = typer.Option(None, "--archive", help="also copy the results into this reproduction archive "
                                 "after every mesh (make reproduce: reproduction)"),
) -> None:
    """§4.8: build the series, run SL at 0.35 and 0.175 MPa (and IL, SG alone) on each mesh, select the working
    mesh."""
    from tonguepipe.validation.meshval import MeshSeries, format_markdown, run_mesh_validation

    after_mesh = None
    if archive is not None:
        from tonguepipe.reproduce.archive import Archive

        after_mesh = Archive(archive).archive_meshval
    targets, given, box = _counts(nodes, "nodes"), _paths(meshes), _box(tip_box)
    series = MeshSeries(targets=targets, meshes=given)
    result = run_mesh_validation(anatomy, out, series=series, tip_box=box, settings=settings, run=run,
                                 say=typer.echo, after_mesh=after_mesh)
    typer.echo(format_markdown(result))
    typer.echo(f"written: {out}/meshval.md, meshval.csv, meshval.json and meshval-*.png"
               + (f"; archived in {archive}" if archive is not None else ""))


@app.command("laminae")
def laminae_cmd(
    anatomy: Path = typer.Option(..., "--anatomy", help="anatomy folder"),
    meshes: list[Path] = typer.Argument(None, help="mesh folders or bases (default: every mesh of --series)"),
    series: Path = typer.Option(None, "--series", help="a `validate mesh` folder: check its meshes"),
    counts: str = typer.Option("20,100,200", "--laminae", help="total laminae N to try (§4.6: 20, 100, 200)"),
    out: Path = typer.Option(None, "--out", help="folder for laminae.md / laminae.json (default: --series)"),
) -> None:
    """§4.6: how many TV/VR laminae each mesh carries, for N = 20, 100, 200."""
    from tonguepipe.errors import ValidationError
    from tonguepipe.validation.laminae import HEADER, check_laminae, write_laminae

    found = list(meshes or [])
    if series is not None:
        found += sorted(p for p in (series / "meshes").glob("n*") if (p / "mesh_node.ascii").is_file())
    if not found:
        raise ValidationError("validate laminae: give mesh folders, or --series with a `validate mesh` folder")
    typer.echo(HEADER)
    rows = check_laminae(found, anatomy, _counts(counts, "laminae"), say=typer.echo)
    target = out or series
    if target is not None:
        typer.echo(f"written: {write_laminae(rows, target)}")
