"""`tonguepipe analyse`: PCA, regressions, networks, range of the sample, extremes and the report.

Thin wrappers over ``tonguepipe.analysis.commands`` (and ``report``); everything lands under
``<study>/analysis/`` (or ``--out``). STUDY is a study name (``runs/<name>``) or folder.
"""

from __future__ import annotations

from pathlib import Path

import typer

from .choices import HullMethod
from .options import json_option
from .output import echo_json, steps

app = typer.Typer(help="Analyses of tongue postures: PCA, regressions, networks, hull, extremes, report.",
                  no_args_is_help=True)

_AGAINST = typer.Option(None, "--against", help="a second study on the same mesh (e.g. D2 against D1)")
_TEST = typer.Option(None, "--test", help="a test study (e.g. the random test set)")
_BASIS = typer.Option(None, "--basis", help="take the parameters from this study's PCA (default: STUDY's)")
_K = typer.Option(7, "--components", "-k", min=1, help="PCA components kept")
_OUT = typer.Option(None, "--out", help="output folder (default <study>/analysis)")
_NOFIG = typer.Option(False, "--no-figures", help="tables only, no PNG figures")
_JSON = json_option("the result (the numbers of the tables)")


def _fmt(values, digits: int = 4) -> str:
    return " ".join(f"{v:.{digits}f}" for v in values)


def _excluded(res: dict) -> None:
    if res.get("excluded"):
        parts = ", ".join(f"{v} {k}" for k, v in res["excluded"].items())
        typer.echo(f"  excluded runs: {parts}")


@app.command("pca")
def pca_cmd(study: str, against: str = _AGAINST, components: int = _K, out: Path = _OUT,
            no_figures: bool = _NOFIG, json_out: bool = _JSON) -> None:
    """PCA of STUDY's surface postures; with --against, that study projected onto STUDY's basis."""
    from tonguepipe.analysis.commands import pca

    with steps("analyse pca", json_out):
        r = pca(study, against=against, n_components=components, out=out, figures=not no_figures)
    if json_out:
        echo_json(r)
    else:
        print_pca(r)


def print_pca(r: dict) -> None:
    """The summary lines of a PCA result (also printed by the demo)."""
    typer.echo(f"{r['study']}: {r['n_used']} runs, {r['n_surface_nodes']} surface nodes")
    _excluded(r)
    k = r["n_components"]
    typer.echo(f"  % variance p1..p{k}: {_fmt([100 * e for e in r['explained'][:k]], 2)}")
    typer.echo(f"  cumulative at {k}: {100 * r['cumulative'][min(k, len(r['cumulative'])) - 1]:.2f} %; "
               f"components for 99 %: {r['n_for_99']}")
    if "against" in r:
        a = r["against"]
        typer.echo(f"{a['study']} on this basis: variance ratio {a['variance_ratio']:.8f}, "
                   f"cumulative at {k}: {100 * a['cumulative'][min(k, len(a['cumulative'])) - 1]:.2f} %, "
                   f"components for 99 %: {a['n_for_99']}")
    typer.echo(f"  written to {r['out']}")


@app.command("regress")
def regress_cmd(study: str, against: str = _AGAINST, test: str = _TEST, basis: str = _BASIS,
                compare: str = typer.Option(None, "--compare", help="a study whose scaled coefficients are drawn beside"),
                components: int = _K, out: Path = _OUT, no_figures: bool = _NOFIG, json_out: bool = _JSON) -> None:
    """Linear regressions both ways, adjusted r² on STUDY, AGAINST − STUDY and TEST."""
    from tonguepipe.analysis.commands import regress

    with steps("analyse regress", json_out):
        r = regress(study, against=against, test=test, basis=basis, compare=compare, n_components=components,
                    out=out, figures=not no_figures)
    if json_out:
        echo_json(r)
    else:
        print_regress(r)


def print_regress(r: dict) -> None:
    """The adjusted r² tables of a regression result (also printed by the demo)."""
    _excluded(r)
    _print_r2(r, "activations -> parameters", "parameters -> activations")


@app.command("nets")
def nets_cmd(study: str, test: str = _TEST, basis: str = _BASIS, components: int = _K,
             seed: int = typer.Option(0, "--seed", help="first seed (initialisation and validation split)"),
             restarts: int = typer.Option(5, "--restarts", min=1, help="seeds tried; best validation score kept"),
             out: Path = _OUT, no_figures: bool = _NOFIG, json_out: bool = _JSON) -> None:
    """Neural networks 7-7-7 (activations -> parameters) and 20-7 (parameters -> activations)."""
    from tonguepipe.analysis.commands import nets

    with steps("analyse nets", json_out):
        r = nets(study, test=test, basis=basis, n_components=components, seed=seed, restarts=restarts, out=out,
                 figures=not no_figures)
    if json_out:
        echo_json(r)
    else:
        print_nets(r)


def print_nets(r: dict) -> None:
    """The adjusted r² tables of a networks result (also printed by the demo)."""
    _print_r2(r, "7-7-7 activations -> parameters", "20-7 parameters -> activations")


def _print_r2(r: dict, forward: str, backward: str) -> None:
    """A regression's or the networks' adjusted r² per set, forward and backward, and where they were written."""
    for direction, label in (("forward", forward), ("backward", backward)):
        typer.echo(f"adjusted r², {label}:")
        for s in r["sets"]:
            typer.echo(f"  {s}: {_fmt(r[direction][s])}")
    typer.echo(f"  written to {r['out']}")


@app.command("hull")
def hull_cmd(study: str, against: str = _AGAINST, test: str = _TEST, basis: str = _BASIS, components: int = _K,
             method: HullMethod = typer.Option(HullMethod.auto, "--method",
                                               help="point-in-hull test: auto, lp (linear programs) or facets (qhull)"),
             out: Path = _OUT, no_figures: bool = _NOFIG, json_out: bool = _JSON) -> None:
    """Min/max box and convex hull of STUDY's parameters; which runs of AGAINST and TEST are inside."""
    from tonguepipe.analysis.commands import hull

    with steps("analyse hull", json_out):
        r = hull(study, against=against, test=test, basis=basis, n_components=components, method=method.value,
                 out=out, figures=not no_figures)
    if json_out:
        echo_json(r)
        return
    for name, s in r["sets"].items():
        typer.echo(f"{name}: {s['in_box']} of {s['n']} in the box, {s['in_hull']} in the hull")
    typer.echo(f"  written to {r['out']}")


@app.command("extremes")
def extremes_cmd(study: str, against: str = _AGAINST, basis: str = _BASIS, components: int = _K,
                 out: Path = _OUT, no_figures: bool = _NOFIG, json_out: bool = _JSON) -> None:
    """Activation patterns at each parameter's min and max (Table 5.7) and range comparisons."""
    from tonguepipe.analysis.commands import extremes

    with steps("analyse extremes", json_out):
        r = extremes(study, against=against, basis=basis, n_components=components, out=out, figures=not no_figures)
    if json_out:
        echo_json(r)
        return
    for p, side, a in r["patterns"]:
        typer.echo(f"  {p} {side}: {_fmt(a, 3)}")
    typer.echo(f"  written to {r['out']}")


@app.command("contact")
def contact_cmd(study: str, out: Path = _OUT, no_figures: bool = _NOFIG, json_out: bool = _JSON) -> None:
    """Which of STUDY's runs touch the palate and where: the contact table, the zones and the palatograms
    (a study whose model has a palate, `assign --palate`)."""
    from tonguepipe.analysis.contact import contact

    with steps("analyse contact", json_out):
        r = contact(study, out=out, figures=not no_figures)
    if json_out:
        echo_json(r)
        return
    typer.echo(f"{r['touching']} of {r['ok_runs']} ok runs touch the palate (largest area {r['max_area_mm2']:.1f} mm², "
               f"peak pressure {r['max_peak_kpa']:.1f} kPa)")
    typer.echo("  runs touching each zone: " + ", ".join(f"{z} {n}" for z, n in r["zones"].items()))
    typer.echo(f"  written to {r['out']}")


@app.command("report")
def report_cmd(study: str, out: Path = _OUT, json_out: bool = _JSON) -> None:
    """Assemble the tables and figures under <study>/analysis into report.md and report.html."""
    from tonguepipe.analysis.report import build_report

    md, html = build_report(study, out=out)
    if json_out:
        echo_json({"markdown": str(md), "html": str(html)})
        return
    typer.echo(f"wrote {md} and {html}")
