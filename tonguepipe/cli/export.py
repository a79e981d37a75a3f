"""`tonguepipe export`: files to open outside tonguepipe (ParaView's VTU/PVD) and pictures of them."""

from __future__ import annotations

from pathlib import Path

import typer

app = typer.Typer(help="Files for other programs: VTU/PVD for ParaView, pictures of VTU files.", no_args_is_help=True)


@app.command("vtu")
def vtu(
    study: str = typer.Argument(..., help="study name (runs/<name>) or folder, harvested"),
    runs: str = typer.Option(None, "--runs", help="run ids separated by commas (default: every ok run)"),
    out: Path = typer.Option(None, "--out", help="output folder (default <study>/export/vtu)"),
) -> None:
    """One VTU per run (displacement, Cauchy and von Mises stress, J, muscle, activations) and a .pvd."""
    from tonguepipe.export.vtu import export_study_vtu

    ids = [r.strip() for r in runs.split(",") if r.strip()] if runs else None
    res = export_study_vtu(study, runs=ids, out=out)
    typer.echo(f"wrote {len(res.files)} VTU files and {res.pvd} (open it in ParaView)")
    if res.skipped:
        typer.echo(f"  skipped {len(res.skipped)} runs that are not ok: "
                   + ", ".join(f"{k} ({v})" for k, v in list(res.skipped.items())[:10]))


@app.command("picture")
def picture(
    vtu_file: Path = typer.Argument(..., help="a VTU file (export vtu, model.vtu, tonguepipe-solve -p run.vtu)"),
    out: Path = typer.Option(..., "--out", help="PNG to write"),
    field: str = typer.Option("von_mises", "--field", help="cell or point field to colour by (vectors: magnitude)"),
    views: str = typer.Option("right,front", "--views", help="right, front, top, separated by commas"),
    no_warp: bool = typer.Option(False, "--no-warp", help="draw the reference shape, not the displaced one"),
    value_range: str = typer.Option(None, "--range", help="MIN,MAX of the colour scale (default: the field's range)"),
) -> None:
    """The surface of a VTU file coloured by a field, seen from the given sides (ParaView-like)."""
    from tonguepipe.errors import InputFileError
    from tonguepipe.export.picture import render_vtu

    rng = None
    if value_range:
        try:
            lo, hi = (float(x) for x in value_range.split(","))
        except ValueError:
            raise InputFileError(f"--range {value_range!r}: give MIN,MAX, e.g. 0,0.2") from None
        rng = (lo, hi)
    p = render_vtu(vtu_file, out, field=field, views=tuple(v.strip() for v in views.split(",") if v.strip()),
                   warp=not no_warp, value_range=rng)
    typer.echo(f"wrote {p}")
