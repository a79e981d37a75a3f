"""`tonguepipe deck`: write a run deck for a model folder; check a deck's structure."""

from __future__ import annotations

from pathlib import Path

import typer

from tonguepipe.errors import DeckError, UsageError

app = typer.Typer(help="FEBio decks: one small run deck per activation pattern over a shared model.", no_args_is_help=True)


def parse_levels(items: list[str]) -> dict[str, float]:
    """["SL=0.35", "GG=0.1"] -> {"SL": 0.35, "GG": 0.1}; DeckError on a malformed item."""
    out: dict[str, float] = {}
    for it in items:
        name, sep, val = it.partition("=")
        if not sep or not name:
            raise DeckError(f"--set {it!r}: expected CONTROL=MPa, e.g. SL=0.35")
        if name.strip() in out:   # click keeps every --set: the same control twice is a mistake, not the last
            raise UsageError(f"--set {name.strip()} given twice ({name.strip()}={out[name.strip()]:g} and {it}): "
                            "give each control once")
        try:
            out[name.strip()] = float(val)
        except ValueError as exc:
            raise DeckError(f"--set {it!r}: {val!r} is not a number") from exc
    return out


@app.command("write")
def write(
    model: Path = typer.Option(..., "--model", help="model folder from `tonguepipe assign`"),
    set_: list[str] = typer.Option([], "--set", help="CONTROL=MPa (repeatable; missing controls are 0)"),
    stepping: str = typer.Option("auto", "--stepping", help="auto (10 x 0.01 s, auto stepper) or fixed (20 x 0.005 s)"),
    shift: float = typer.Option(None, "--shift", help="bone shift, mm (model built with --hyoid): (0, s, -s) or along the geniohyoid line"),
    every_step: bool = typer.Option(False, "--every-step", help="log displacements at every step, not just the final time"),
    stresses: bool = typer.Option(False, "--stresses", help="also log element stresses"),
    plot: bool = typer.Option(False, "--plot", help="plot file with every converged step (default: the final state)"),
    standalone: bool = typer.Option(False, "--standalone", help="carry the model's mesh, domains, fibres and boundary inline (no from=): one file that runs from any folder"),
    out: Path = typer.Option(..., "--out", help="run folder; the deck is OUT/run.feb"),
) -> None:
    """Write OUT/run.feb: `febio4 -i run.feb` (started in OUT; from any folder with --standalone) and tonguepipe-solve run it as it is."""
    from tonguepipe.deck.run import DeckOptions, write_run_deck

    options = DeckOptions(stepping=stepping, shift_mm=shift, record_every_step=every_step, stresses=stresses, plot=plot,
                          standalone=standalone)
    path = write_run_deck(model, parse_levels(set_), out, options)
    typer.echo(f"wrote {path} ({path.stat().st_size} bytes)")


@app.command("check")
def check(deck: Path = typer.Argument(..., help="a .feb deck (from= includes are followed)")) -> None:
    """Check a deck's structure against what FEBio expects; exit 0 when it is valid."""
    from tonguepipe.deck.validate import check_deck

    problems = check_deck(deck)
    if problems:
        raise DeckError(f"{deck}: {len(problems)} problem(s): " + "; ".join(problems))
    typer.echo(f"{deck}: valid")
