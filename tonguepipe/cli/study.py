"""`tonguepipe study`: see the library module it wraps."""

import typer

app = typer.Typer(help="study commands", no_args_is_help=True)
