"""`tonguepipe mesh`: see the library module it wraps."""

import typer

app = typer.Typer(help="mesh commands", no_args_is_help=True)
