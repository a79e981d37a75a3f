"""`tonguepipe assign`: see the library module it wraps."""

import typer

app = typer.Typer(help="assign commands", no_args_is_help=True)
