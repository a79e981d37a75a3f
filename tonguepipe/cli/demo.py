"""`tonguepipe demo`: the main job on the embedded default (the README's first command)."""

from __future__ import annotations

from pathlib import Path

import typer

from .choices import Design


def register(app: typer.Typer) -> None:
    """Add the `demo` command to the main app."""

    @app.command("demo")
    def demo(
        out: Path = typer.Option(Path("runs/demo"), "--out", help="output folder (steps found there are reused)"),
        jobs: int = typer.Option(2, "--jobs", "-j", help="worker processes"),
        nodes: int = typer.Option(3000, "--nodes", help="target node count of the coarse mesh"),
        design: Design = typer.Option(Design.D1, "--design", case_sensitive=False, help="design to run (D1: 127 runs)"),
        quiet: bool = typer.Option(False, "--quiet", "-q", help="no progress bar"),
    ) -> None:
        """phantom -> coarse mesh -> symmetric scheme -> D1 -> local runs (bundled solver) -> harvest -> summary."""
        from tonguepipe.cli.study import _progress
        from tonguepipe.demo import run_demo

        say = (lambda m: None) if quiet else typer.echo
        bar = {}

        def on_start(total: int) -> None:
            bar["prog"], bar["advance"] = _progress(total, quiet)
            if bar["prog"] is not None:
                bar["prog"].start()

        try:
            res = run_demo(out, jobs=jobs, nodes=nodes, design=design.value, say=say, on_start=on_start,
                           on_result=lambda rec: bar["advance"](rec))
        finally:
            if bar.get("prog") is not None:
                bar["prog"].stop()
        typer.echo(f"demo {res.study}: {res.n_runs} runs, {res.ok} ok, {res.failed} failed; "
                   f"wall time {res.wall_time:.1f} s (runs {res.run_wall_time:.1f} s this time, "
                   f"solver total {res.solver_seconds:.1f} s)")
        typer.echo("tongue-tip displacement of each single-muscle run (mm):")
        for muscle, mag, u in res.tip:
            typer.echo(f"  {muscle:3s} |u| = {mag:6.2f}   u = ({u[0]:+.2f}, {u[1]:+.2f}, {u[2]:+.2f})")
        for rid, why in list(res.failures.items())[:10]:
            typer.echo(f"  failed {rid}: {why}")
        from tonguepipe.layout.study import StudyDir

        typer.echo(f"results store: {StudyDir(res.study).store}")
        typer.echo(f"plot files for FEBio Studio: {StudyDir(res.study).runs}/<run id>/run.xplt")
        if res.single_runs:
            from tonguepipe.export.vtu import export_study_vtu

            pvd = export_study_vtu(res.study, runs=res.single_runs).pvd
            typer.echo(f"single-muscle runs for ParaView: {pvd} (any run: tonguepipe export vtu {res.study})")
        _analyse(res.study)
        if res.failed:
            from tonguepipe.errors import RunsFailed

            raise RunsFailed(f"demo: {res.failed} of {res.n_runs} runs failed; reasons: "
                             f"tonguepipe study status {res.study}")


def _analyse(study: Path) -> None:
    """The demo ends with the PCA, the regressions, the networks and the report of its study."""
    from tonguepipe.analysis.commands import nets, pca, regress
    from tonguepipe.analysis.report import build_report
    from tonguepipe.cli.analyse import print_nets, print_pca, print_regress

    typer.echo("PCA of the surface postures:")
    print_pca(pca(study))
    typer.echo("linear regressions:")
    print_regress(regress(study))
    typer.echo("neural networks:")
    print_nets(nets(study))
    md, html = build_report(study)
    typer.echo(f"report: {html} (one file, figures inside; Markdown beside it: {md.name})")
