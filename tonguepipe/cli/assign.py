"""`tonguepipe assign`: AssignProperties (docs/design/pipeline.md §2) -> a model folder; `schemes`, `info`, `render`.

`tonguepipe assign --mesh BASE --anatomy DIR --scheme NAME --out MODEL_DIR [--hyoid]` runs through the
group's callback (invoke_without_command), so the sub-commands `schemes`, `info` and `render` sit beside it.
"""

from __future__ import annotations

from pathlib import Path

import typer

from tonguepipe.errors import UsageError

from .choices import scheme_option
from .options import json_option
from .output import echo_json

app = typer.Typer(help="AssignProperties: muscles, laminae, fibres, attachments, control schemes -> model folder.",
                  invoke_without_command=True, no_args_is_help=False)


def print_summary(info: dict) -> None:
    """Per-muscle element counts and volumes, controls, fixed nodes per site, fallback counts."""
    typer.echo(f"scheme {info['scheme']}: {len(info['controls'])} controls; mesh {info['n_nodes']} nodes, {info['n_el']} elements")
    if info.get("muscle_law", "trans-iso-mr") != "trans-iso-mr":   # the default (Table 4.2) goes unsaid
        typer.echo(f"muscle law: {info['muscle_law']} (the muscle controls' material)")
    typer.echo(f"{'tissue':8s} {'elements':>9s} {'volume mm3':>12s}")
    for t, n in info["muscle_elements"].items():
        typer.echo(f"{t:8s} {n:9d} {info['muscle_volumes_mm3'][t]:12.2f}")
    typer.echo(f"{'control':10s} {'elements':>9s}")
    for c in info["controls"]:
        typer.echo(f"{c:10s} {info['control_elements'][c]:9d}")
    typer.echo("fixed nodes per attachment site (within 2 mm): " + ", ".join(f"{s} {n}" for s, n in info["fixed_nodes"].items()))
    typer.echo(f"fixed nodes in total: {info.get('fixed_total', '?')}"
               + (f"; hyoid set {info.get('hyoid_nodes')}, mandible set {info.get('mandible_nodes')} (prescribed)" if info["hyoid"] else ""))
    fb = info.get("fallback_elements", {})
    typer.echo(f"elements assigned by the 26-neighbour fallback: {fb.get('neighbours26', 0)}; by the wider search: {fb.get('wider', 0)}")
    sources = info.get("fibre_sources", {})
    if "fibre image" in sources:
        typer.echo("fibres: " + ", ".join(f"{k} {n}" for k, n in sources.items()))
    pal = info.get("palate")
    if pal:
        typer.echo(f"palate: {pal['palate_faces']} faces ({pal['palate_elements']} fixed tets behind them), "
                   f"{pal['gap_mm']:.2f} mm from the tongue at rest; contact {pal['contact']} on {pal['dorsum_faces']} "
                   f"dorsum faces ({pal['dorsum_nodes']} nodes)")
    if info.get("empty_controls"):
        typer.echo(f"warning: controls with no elements (left out of the deck): {' '.join(info['empty_controls'])}")


@app.callback()
def assign(
    ctx: typer.Context,
    mesh: Path = typer.Option(None, "--mesh", help="mesh base path (BASE_node.ascii, BASE_element.ascii) or mesh folder"),
    anatomy: Path = typer.Option(None, "--anatomy", help="anatomy folder (from `tonguepipe anatomy phantom`, or real data in the App. B formats)"),
    scheme: str = scheme_option(" (see `assign schemes`)"),
    scheme_file: Path = typer.Option(None, "--scheme-file", help="a compartments scheme file (same as --scheme FILE)"),
    out: Path = typer.Option(None, "--out", help="model folder to write"),
    hyoid: bool = typer.Option(False, "--hyoid", help="hyoid and mandible nodes get prescribed displacements instead of being fixed"),
    laminae: int = typer.Option(100, "--laminae", help="N, the number of TV/VR laminae"),
    interdigitation: int = typer.Option(20, "--interdigitation", help="M, the number of GG/VR laminae"),
    muscle_law: str = typer.Option(None, "--muscle-law", help="the muscle controls' material: trans-iso-mr (FEBio's "
                                   "trans iso Mooney-Rivlin with active contraction, Table 4.2) or muscle (FEBio's "
                                   "muscle material, Blemker's); default: the scheme's muscle_law, else trans-iso-mr"),
    palate: bool = typer.Option(False, "--palate/--no-palate",
                                help="put the anatomy's palate (palate.stl) into the model and a tongue-palate contact "
                                     "(FEBio sliding-elastic) into its run decks; off by default, so existing models, "
                                     "studies and the reproduction stay as they were"),
) -> None:
    """Assign muscles, fibres and attachments to a mesh and write the model folder (model.feb, fragments, model.json)."""
    if ctx.invoked_subcommand is not None:
        return
    if mesh is None and anatomy is None and out is None:
        typer.echo(ctx.get_help())
        raise typer.Exit(0)
    missing = [n for n, v in (("--mesh", mesh), ("--anatomy", anatomy), ("--out", out)) if v is None]
    if missing:
        raise UsageError(f"assign needs {' '.join(missing)}")
    from tonguepipe.deck.model_dir import build_model_dir

    if scheme_file is not None:
        scheme = str(scheme_file)
    info, _ = build_model_dir(mesh, anatomy, scheme, out, hyoid=hyoid, n_laminae=laminae, m_laminae=interdigitation,
                               muscle_law=muscle_law, palate=palate)
    print_summary(info)
    from tonguepipe.layout.model import ModelFiles

    files = ModelFiles(out)
    typer.echo(f"wrote {files.model_feb}, {files.model_json} and the fragments {', '.join(info['fragments'].values())}")


@app.command("schemes")
def schemes() -> None:
    """List the built-in control schemes and their controls."""
    from tonguepipe.assign.schemes import builtin_schemes, load_scheme

    for name in builtin_schemes():
        s = load_scheme(name)
        typer.echo(f"{name}: {s.description}")
        typer.echo(f"  controls ({len(s.controls)}): {' '.join(s.control_names)}" + ("  [needs hyoid sets]" if s.hyoid else ""))
    example = load_scheme("compartments_example").source  # the installed file, to copy and edit
    typer.echo(f"compartments: your own scheme file, `--scheme-file FILE.toml` (an example to copy: {example})")


@app.command("info")
def info(model_dir: Path = typer.Argument(..., help="a model folder written by `tonguepipe assign`"),
         json_out: bool = json_option("the model's summary")) -> None:
    """List a model's controls and their element counts (and the rest of its summary)."""
    from tonguepipe.layout.model import ModelDir

    info = ModelDir.read(model_dir).info
    if json_out:
        echo_json(info)
        return
    print_summary(info)


@app.command("render")
def render(
    model_dir: Path = typer.Argument(..., help="a model folder"),
    out: Path = typer.Option(..., "--out", help="PNG to write"),
    thickness: float = typer.Option(1.5, help="half-thickness (mm) of the sagittal cut"),
    offset: float = typer.Option(0.0, help="distance (mm) of the cut from the midsagittal plane"),
) -> None:
    """PNG of the muscle map and fibre directions on a mid-sagittal cut (matplotlib Agg)."""
    from tonguepipe.assign.render import render_model

    path = render_model(model_dir, out, half_thickness_mm=thickness, offset_mm=offset)
    typer.echo(f"wrote {path}")
