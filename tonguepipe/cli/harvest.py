"""`tonguepipe harvest`: logfiles of a study -> its results store (tonguepipe.harvest)."""

from __future__ import annotations

import typer

from .output import echo_json


def register(app: typer.Typer) -> None:
    """Add the `harvest` command to the main app."""

    @app.command("harvest")
    def harvest(
        name: str = typer.Argument(..., help="study name or folder"),
        rebuild: bool = typer.Option(False, "--rebuild", help="rebuild results.h5 from the run folders"),
        keep_records: bool = typer.Option(False, "--keep-records", help="gzip logs whole (default: data rows "
                                          "move to final.npz, the store's source for --rebuild)"),
        no_compress: bool = typer.Option(False, "--no-compress", help="leave the logs as they are"),
        quiet: bool = typer.Option(False, "--quiet", "-q"),
        json_out: bool = typer.Option(False, "--json", help="print the counts as JSON"),
    ) -> None:
        """Parse the finished runs' FEBio-format logs into <study>/results.h5 (flushed after each run)."""
        from tonguepipe.harvest import harvest_study

        counts = harvest_study(name, rebuild=rebuild, compress=not no_compress, strip_records=not keep_records)
        if json_out:
            echo_json(counts)
        elif not quiet:
            typer.echo(f"{counts['store']}: harvested {counts['harvested']} runs now; {counts['ok']} ok, "
                       f"{counts['failed']} failed, {counts['pending']} pending")
