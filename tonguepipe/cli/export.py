"""`tonguepipe export`: see the library module it wraps."""

import typer

app = typer.Typer(help="export commands", no_args_is_help=True)
