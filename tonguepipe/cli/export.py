"""`tonguepipe export`: files to open outside tonguepipe (ParaView's VTU/PVD)."""

from __future__ import annotations

from pathlib import Path

import typer

app = typer.Typer(help="Files for other programs: VTU/PVD for ParaView.", no_args_is_help=True)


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
