"""`tonguepipe export`: files for programs outside tonguepipe: the Tongue Viewer's App. C files, VTU/PVD
for ParaView and pictures of VTU files.

Thin wrappers over ``tonguepipe.export``; STUDY is a study name (``runs/<name>``) or folder.
"""

from __future__ import annotations

from pathlib import Path

import typer

from .viewer import BASIS, COMPONENTS, NETS, RESTARTS, SEED, load_model

app = typer.Typer(help="Export results for other programs: the Tongue Viewer's files (App. C), VTU/PVD for "
                  "ParaView, pictures of VTU files.", no_args_is_help=True)


@app.command("viewer")
def viewer_cmd(study: str,
               out: Path = typer.Option(..., "--out", help="folder for the settings file and the binary files"),
               basis: str = BASIS, components: int = COMPONENTS, nets: str = NETS, seed: int = SEED,
               restarts: int = RESTARTS,
               no_static: bool = typer.Option(False, "--no-static", help="static postures: the rest shape only, not every run"),
               fps: int = typer.Option(30, "--fps", min=1, help="frames per second of the animation scores")) -> None:
    """The Tongue Viewer's files of STUDY (App. C, docs/design/pipeline.md §6): settings XML, connectivity, postures, PCA,
    ranges, hull, networks and animation scores."""
    from tonguepipe.export.viewer import export_viewer

    vm = load_model(study, basis, components, nets, seed, restarts)
    r = export_viewer(study, out, model=vm, static=not no_static, fps=fps, say=typer.echo)
    typer.echo(f"{vm.study}: {r.n_points} subset nodes, {r.n_triangles} triangles; {r.n_static_points} surface "
               f"nodes with {r.n_static_postures} static postures; {r.n_facets} hull facets")
    for note in r.notes:
        typer.echo(f"  {note}")
    typer.echo(f"wrote {len(r.files)} files ({r.n_bytes / 1e6:.1f} MB); settings: {r.settings}")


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
