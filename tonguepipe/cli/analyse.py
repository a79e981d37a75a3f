"""`tonguepipe analyse`: see the library module it wraps."""

import typer

app = typer.Typer(help="analyse commands", no_args_is_help=True)
