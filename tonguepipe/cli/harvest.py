"""`tonguepipe harvest`: logfiles of a study -> its results store (tonguepipe.harvest)."""

from __future__ import annotations

import typer

from .options import json_option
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
        json_out: bool = json_option("the counts"),
    ) -> None:
        """Parse the finished runs' FEBio-format logs into <study>/results.h5 (flushed after each run).

        Rows follow their run folders: a redone run is harvested again. A damaged store is rebuilt from the
        run folders (as --rebuild does), into a temporary file that replaces it once complete.
        """
        from tonguepipe.harvest import harvest_study

        counts = harvest_study(name, rebuild=rebuild, compress=not no_compress, strip_records=not keep_records)
        if json_out:
            echo_json(counts)
        else:
            print_counts(counts, quiet)


def print_counts(counts: dict, quiet: bool) -> None:
    """What a harvest did, in two lines at most (the rebuild reason, then the counts)."""
    if counts["rebuilt"] and counts["rebuilt"] != "asked for":
        typer.echo(f"rebuilt the store from the run folders: {counts['rebuilt']}", err=True)
    for line in warnings(counts):
        typer.echo(line, err=True)
    if quiet:
        return
    extra = "".join([f", {counts['unreadable']} failed to harvest (unreadable files; rerun them with "
                     "`tonguepipe study run`)" if counts["unreadable"] else "",
                     f", {counts['busy']} being solved now" if counts["busy"] else ""])
    typer.echo(f"{counts['store']}: harvested {counts['harvested']} runs now; {counts['ok']} ok, "
               f"{counts['failed']} failed, {counts['pending']} pending{extra}")


def warnings(counts: dict) -> list[str]:
    """What a harvest found wrong and did about it (issue 26): damaged rows, rows kept or lost in a rebuild,
    run folders that are not folders."""
    out = []
    if n := counts.get("damaged"):
        lost = n - counts.get("repaired", 0)
        out.append(f"warning: {n} row(s) of the store did not match their checksums: {counts.get('repaired', 0)} "
                   f"rebuilt from their run folders" + (f", {lost} left pending (their runs have no finished "
                                                         "result to rebuild from: `tonguepipe study run`)"
                                                         if lost else ""))
    if n := counts.get("kept"):
        out.append(f"warning: kept {n} row(s) of the old store whose run folders are gone or unfinished "
                   "(their values verified against their checksums)")
    if n := counts.get("lost"):
        out.append(f"warning: {n} row(s) of the old store were damaged and have no run folder to rebuild from: "
                   "now pending")
    if n := counts.get("bad_folders"):
        first = (counts.get("bad_folder_runs") or ["?"])[0]
        out.append(f"warning: {n} run folder(s) are not folders (first runs/{first}): their rows are kept as they "
                   "were; `tonguepipe study create` with the same arguments recreates them")
    return out
