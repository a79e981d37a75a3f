"""`tonguepipe anatomy`: see the library module it wraps."""

import typer

app = typer.Typer(help="anatomy commands", no_args_is_help=True)
