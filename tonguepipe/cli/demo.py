"""`tonguepipe demo`: the main job on the embedded default (the README's first command)."""

import typer


def register(app: typer.Typer) -> None:
    """Add the `demo` command to the main app."""
