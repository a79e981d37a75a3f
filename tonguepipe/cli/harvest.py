"""`tonguepipe harvest`: logfiles of a study -> its results store."""

import typer


def register(app: typer.Typer) -> None:
    """Add the `harvest` command to the main app (filled in by the dispatch/harvest work)."""
