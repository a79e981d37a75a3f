"""`tonguepipe export`: files for programs outside tonguepipe (the Tongue Viewer's App. C files).

Thin wrappers over ``tonguepipe.export``; STUDY is a study name (``runs/<name>``) or folder.
"""

from __future__ import annotations

from pathlib import Path

import typer

from .viewer import BASIS, COMPONENTS, NETS, RESTARTS, SEED, load_model

app = typer.Typer(help="Export results for other programs: the Tongue Viewer's files (App. C).",
                  no_args_is_help=True)


@app.command("viewer")
def viewer_cmd(study: str,
               out: Path = typer.Option(..., "--out", help="folder for the settings file and the binary files"),
               basis: str = BASIS, components: int = COMPONENTS, nets: str = NETS, seed: int = SEED,
               restarts: int = RESTARTS,
               no_static: bool = typer.Option(False, "--no-static", help="static postures: the rest shape only, not every run"),
               fps: int = typer.Option(30, "--fps", min=1, help="frames per second of the animation scores")) -> None:
    """The Tongue Viewer's files of STUDY (App. C, SPEC §8): settings XML, connectivity, postures, PCA,
    ranges, hull, networks and animation scores."""
    from tonguepipe.export.viewer import export_viewer

    vm = load_model(study, basis, components, nets, seed, restarts)
    r = export_viewer(study, out, model=vm, static=not no_static, fps=fps, say=typer.echo)
    typer.echo(f"{vm.study}: {r.n_points} subset nodes, {r.n_triangles} triangles; {r.n_static_points} surface "
               f"nodes with {r.n_static_postures} static postures; {r.n_facets} hull facets")
    for note in r.notes:
        typer.echo(f"  {note}")
    typer.echo(f"wrote {len(r.files)} files ({r.n_bytes / 1e6:.1f} MB); settings: {r.settings}")
