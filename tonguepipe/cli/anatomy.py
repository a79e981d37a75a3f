"""`tonguepipe anatomy`: make the phantom, summarise and render an anatomy folder (tonguepipe.anatomy)."""

from __future__ import annotations

import json
from pathlib import Path

import typer

app = typer.Typer(
    help="Anatomy folders (App. B label volume, fibres, attachments): phantom, info, render, check.",
    no_args_is_help=True,
)


@app.command("phantom")
def phantom_cmd(
    out: Path = typer.Option(..., "--out", help="Anatomy folder to write."),
    seed: int = typer.Option(0, help="Shape perturbation seed (deterministic)."),
    asymmetry: float = typer.Option(0.04, help="Left/right width imbalance, 0-0.2."),
    scale: float = typer.Option(1.0, help="Size about the tip, 0.6-1.25."),
    spacing: float = typer.Option(0.33, help="Voxel edge (mm); 0.33 = the 434x339x277 ROI."),
) -> None:
    """Generate the anatomical phantom in the App. B formats."""
    from tonguepipe.anatomy.formats import write_anatomy
    from tonguepipe.anatomy.phantom import make_phantom

    anatomy = make_phantom(seed=seed, asymmetry=asymmetry, scale=scale, spacing=spacing)
    write_anatomy(anatomy, out)
    s = anatomy.shape
    typer.echo(f"wrote {out} ({s[0]}x{s[1]}x{s[2]} voxels, {anatomy.spacing} mm, seed {seed})")


@app.command("info")
def info_cmd(
    folder: Path = typer.Argument(..., help="Anatomy folder."),
    as_json: bool = typer.Option(False, "--json", help="Print JSON instead of a table."),
) -> None:
    """Shape, voxels and volume per region, body extent and tip, attachments, fibre control vectors."""
    from tonguepipe.anatomy.formats import read_anatomy
    from tonguepipe.anatomy.summary import format_summary, summarise

    info = summarise(read_anatomy(folder))
    typer.echo(json.dumps(info, indent=2) if as_json else format_summary(info))


@app.command("render")
def render_cmd(
    folder: Path = typer.Argument(..., help="Anatomy folder."),
    out: Path = typer.Option(..., "--out", help="PNG to write."),
) -> None:
    """Mid-sagittal, axial and coronal slices with regions coloured and fibre directions drawn."""
    from tonguepipe.anatomy.formats import read_anatomy
    from tonguepipe.anatomy.render import render_anatomy

    render_anatomy(read_anatomy(folder), out)
    typer.echo(f"wrote {out}")


@app.command("check")
def check_cmd(folder: Path = typer.Argument(..., help="Anatomy folder.")) -> None:
    """Validate a folder: readable files, every region non-empty, fibres finite and non-zero."""
    from tonguepipe.anatomy.formats import check_anatomy, read_anatomy

    check_anatomy(read_anatomy(folder), str(folder))
    typer.echo(f"{folder}: ok")
