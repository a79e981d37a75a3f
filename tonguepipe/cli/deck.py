"""`tonguepipe deck`: see the library module it wraps."""

import typer

app = typer.Typer(help="deck commands", no_args_is_help=True)
