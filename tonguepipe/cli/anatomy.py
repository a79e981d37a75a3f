"""`tonguepipe anatomy`: make the phantom, summarise, render and check an anatomy folder, import a segmented
tongue from NIfTI/NRRD and export one (tonguepipe.anatomy)."""

from __future__ import annotations

import json
from pathlib import Path

import typer

app = typer.Typer(
    help="Anatomy folders (App. B label volume, fibres, attachments): phantom, info, render, check, import, export.",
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


@app.command("import")
def import_cmd(
    labels: Path = typer.Argument(..., help="Label map: NIfTI (.nii, .nii.gz) or NRRD (.nrrd, .seg.nrrd, .nhdr)."),
    mapping: Path = typer.Option(..., "--mapping", help="TOML: label value = region (GG HG SG TV VR SL IL, _left/_right, "
                                 "tongue, mucosa, mandible, hyoid, styloid, bone, ignore); optional [control_vectors]."),
    out: Path = typer.Option(..., "--out", help="Anatomy folder to write."),
    fibres: Path = typer.Option(None, "--fibres", help="Fibre image on the label map's grid: 3-component vectors or a "
                                "6-component diffusion tensor (its principal eigenvector and FA are taken)."),
    fa: Path = typer.Option(None, "--fa", help="FA image for a vector fibre image (without it FA = 1)."),
    bone: list[str] = typer.Option(None, "--bone", help="NAME=FILE: a bone surface (STL, OBJ) for the attachments; "
                                   "NAME is mandible, hyoid, styloid or bone. Repeat for each."),
    voxel_mm: float = typer.Option(None, "--voxel-mm", help="Voxel edge of the anatomy grid (default: the image's "
                                   "smallest); labels are resampled by nearest voxel when needed."),
    resample_fibres: bool = typer.Option(False, "--resample-fibres", help="Allow a fibre image on another grid "
                                         "(nearest voxel by its affine; outside it the control vectors fill in)."),
    fa_threshold: float = typer.Option(0.2, "--fa-threshold", help="Below this FA, assign takes the control vectors."),
) -> None:
    """Import a segmented tongue (label map + mapping, optional fibre image and bone surfaces) as an anatomy folder."""
    from tonguepipe.anatomy.formats import write_anatomy
    from tonguepipe.anatomy.importing import import_anatomy
    from tonguepipe.errors import UsageError

    bones = {}
    for item in bone or []:
        name, sep, file = item.partition("=")
        if not sep or not file:
            raise UsageError(f"--bone {item!r}: expected NAME=FILE")
        bones[name] = Path(file)
    anatomy = import_anatomy(labels, mapping, fibres_path=fibres, fa_path=fa, bones=bones, voxel_mm=voxel_mm,
                             resample_fibres=resample_fibres, fa_threshold=fa_threshold)
    write_anatomy(anatomy, out)
    s, imp = anatomy.shape, anatomy.meta["import"]
    how = "resampled (nearest voxel, labels kept)" if imp["resampled"] else "moved, not resampled"
    typer.echo(f"wrote {out} ({s[0]}x{s[1]}x{s[2]} voxels, {anatomy.spacing:g} mm, {how}; "
               f"fibres: {'image + control vectors' if anatomy.fibre_image is not None else 'control vectors'})")


@app.command("export")
def export_cmd(
    folder: Path = typer.Argument(..., help="Anatomy folder (the phantom's, an imported one, App. B data)."),
    fmt: str = typer.Option(..., "--format", help="nifti (.nii.gz) or nrrd (.nrrd)."),
    out: Path = typer.Option(..., "--out", help="Folder for labels, mapping.toml, fibres (+ fa), control_vectors/."),
) -> None:
    """Export an anatomy folder as a label map, its mapping TOML and a fibre vector image (for Slicer, ITK-SNAP)."""
    from tonguepipe.anatomy.exporting import FORMATS, export_anatomy
    from tonguepipe.anatomy.formats import read_anatomy
    from tonguepipe.errors import UsageError

    if fmt not in FORMATS:
        raise UsageError(f"--format {fmt!r}: nifti or nrrd")
    files = export_anatomy(read_anatomy(folder), out, fmt, source=str(folder))
    typer.echo(f"wrote {out}: " + ", ".join(p.relative_to(out).as_posix() for p in files
                                             if p.parent == out))
