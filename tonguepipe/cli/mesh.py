"""`tonguepipe mesh`: build, inspect, draw and convert tetrahedral meshes (tonguepipe.mesh).

Thin wrappers: the work is in tonguepipe.mesh.{build, series, quality, io, render}. Heavy libraries are
imported inside the commands so ``tonguepipe --help`` stays fast.
"""

from __future__ import annotations

from pathlib import Path

import typer

from tonguepipe.errors import MeshError, RunsFailed, UsageError

from .options import json_option
from .output import echo_json, steps

app = typer.Typer(
    help="Tetrahedral meshes of the tongue: build, series, info, render, convert.", no_args_is_help=True
)


def _echo_report(rep: dict, title: str) -> None:
    """Print the quality report as aligned ``key  value`` lines."""
    typer.echo(title)
    keys = [
        ("nodes", "{:,}"),
        ("elements", "{:,}"),
        ("volume_mm3", "{:.1f}"),
        ("reference_volume_mm3", "{:.1f}"),
        ("volume_error", "{:+.3%}"),
        ("inverted_elements", "{}"),
        ("degenerate_elements", "{}"),
        ("min_dihedral_deg", "{:.2f}"),
        ("p1_min_dihedral_deg", "{:.2f}"),
        ("max_dihedral_deg", "{:.2f}"),
        ("min_radius_ratio", "{:.3f}"),
        ("p1_radius_ratio", "{:.3f}"),
        ("median_radius_ratio", "{:.3f}"),
        ("mean_edge_mm", "{:.3f}"),
        ("pieces", "{}"),
        ("boundary_faces", "{:,}"),
        ("surface_nodes", "{:,}"),
        ("boundary_edges_not_in_two_faces", "{}"),
        ("inconsistently_oriented_edges", "{}"),
        ("faces_in_more_than_two_tets", "{}"),
        ("euler_characteristic", "{}"),
        ("max_normal_angle_deg", "{:.1f}"),
        ("p99_normal_angle_deg", "{:.1f}"),
        ("sharp_edge_fraction", "{:.3%}"),
    ]
    for key, fmt in keys:
        if key in rep:
            typer.echo(f"  {key:<34}{fmt.format(rep[key])}")
    typer.echo(f"  {'valid':<34}{'yes' if rep['valid'] else 'NO'}")


@app.command("build")
def build_cmd(
    anatomy: Path = typer.Option(..., "--anatomy", help="anatomy folder (from `tonguepipe anatomy phantom`, or real data in the App. B formats)"),
    out: Path = typer.Option(..., "--out", help="mesh folder to write"),
    nodes: int = typer.Option(None, "--nodes", help="target node count (hit within ±10 %)"),
    edge: float = typer.Option(None, "--edge", help="target edge length, mm"),
    seed: int = typer.Option(1, "--seed", help="gmsh random seed"),
    threads: int = typer.Option(1, "--threads", help="gmsh threads (1 = reproducible node order)"),
    quiet: bool = typer.Option(False, "--quiet", "-q"),
) -> None:
    """Mesh the anatomy's tissue; writes DIR/mesh_node.ascii, mesh_element.ascii, mesh.json, mesh.vtu."""
    from tonguepipe.mesh.build import BuildOptions, build
    from tonguepipe.mesh.series import load_anatomy, write_folder

    if (nodes is None) == (edge is None):
        raise UsageError("mesh build: give exactly one of --nodes N or --edge MM")
    anat, source = load_anatomy(anatomy)
    with steps("mesh build", quiet) as stage:
        result = build(anat, BuildOptions(target_nodes=nodes, edge_length=edge, seed=seed, threads=threads))
        stage("writing the mesh folder")
        folder = write_folder(result, out, source=source)
    if not quiet:
        _echo_report(result.report, f"mesh written to {folder}/ ({result.info['time_total_s']:.1f} s)")


@app.command("series")
def series_cmd(
    anatomy: Path = typer.Option(..., "--anatomy", help="anatomy folder"),
    nodes: str = typer.Option(
        "1000,2600,15000,29000,46000,106000,180000", "--nodes", help="comma-separated node targets"
    ),
    out: Path = typer.Option(..., "--out", help="series folder (one sub-folder per mesh)"),
    seed: int = typer.Option(1, "--seed"),
    threads: int = typer.Option(1, "--threads"),
    quiet: bool = typer.Option(False, "--quiet", "-q"),
) -> None:
    """Build the mesh series (§4.8): one folder per target and summary.csv / summary.md."""
    from tonguepipe.mesh.series import build_series

    try:
        targets = [int(t) for t in nodes.replace(" ", "").split(",") if t]
    except ValueError:
        raise UsageError(f"mesh series: --nodes must be comma-separated integers, got {nodes!r}") from None

    def show(row: dict) -> None:
        if not quiet:
            typer.echo(
                f"{row['target_nodes']:>8} -> {row['nodes'] or '-':>8} nodes {row['elements'] or '-':>9} tets  "
                f"min dihedral {row['min_dihedral_deg'] or '-'}°  {row['time_s']} s  {row['status']}"
            )

    rows = build_series(anatomy, targets, out, seed=seed, threads=threads, progress=show)
    if not quiet:
        typer.echo(f"summary: {out / 'summary.csv'}, {out / 'summary.md'}")
    failed = [r for r in rows if r["status"] != "ok"]
    if failed:
        raise RunsFailed(f"mesh series: {len(failed)} of {len(rows)} meshes failed (see {out / 'summary.csv'})")


@app.command("info")
def info_cmd(
    mesh: Path = typer.Argument(..., help="mesh folder, base path or any meshio file"),
    anatomy: Path = typer.Option(None, "--anatomy", help="anatomy to check the volume against"),
    json_out: bool = json_option("the report"),
) -> None:
    """Check a mesh and print its quality report; exits non-zero if the mesh is invalid."""

    import numpy as np

    from tonguepipe.mesh import quality
    from tonguepipe.mesh.build import clean_mask, tissue_mask
    from tonguepipe.mesh.io import read_mesh
    from tonguepipe.mesh.series import load_anatomy, read_folder_json

    m = read_mesh(mesh)
    reference = None
    if anatomy is not None:
        anat, _ = load_anatomy(anatomy)
        reference = float(np.count_nonzero(clean_mask(tissue_mask(anat))[0])) * anat.spacing**3
    else:
        doc = read_folder_json(mesh)
        if doc is not None:
            reference = doc.get("info", {}).get("tissue_voxel_volume_mm3")
    rep = quality.report(m, reference_volume=reference)
    if json_out:
        echo_json(rep)
    else:
        _echo_report(rep, f"{mesh}")
    if not rep["valid"]:
        raise MeshError(f"{mesh}: invalid mesh: " + "; ".join(rep["failures"]))


@app.command("render")
def render_cmd(
    mesh: Path = typer.Argument(..., help="mesh folder, base path or any meshio file"),
    out: Path = typer.Option(..., "--out", help="PNG to write"),
    dpi: int = typer.Option(110, "--dpi"),
) -> None:
    """Draw the mesh surface from the right, the front and the top (PNG)."""
    from tonguepipe.mesh.io import read_mesh
    from tonguepipe.mesh.render import render

    path = render(read_mesh(mesh), out, dpi=dpi)
    typer.echo(f"wrote {path}")


@app.command("convert")
def convert_cmd(
    src: Path = typer.Argument(..., help="mesh folder, base path or meshio file"),
    dst: Path = typer.Argument(..., help="target: a meshio file (.vtu, .msh, .inp...) or an App. A.2 base"),
) -> None:
    """Convert between App. A.2 node/element files and any meshio format (tetra cells only)."""
    from tonguepipe.mesh.io import read_mesh, write_mesh

    paths = write_mesh(read_mesh(src), dst)
    typer.echo("wrote " + ", ".join(str(p) for p in paths))
