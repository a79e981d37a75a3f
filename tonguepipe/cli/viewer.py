"""`tonguepipe viewer`: the browser Tongue Viewer of a study, as a static folder or served on localhost.

Thin wrappers over ``tonguepipe.viewer``; STUDY is a study name (``runs/<name>``) or folder.
"""

from __future__ import annotations

from pathlib import Path

import typer

app = typer.Typer(help="The Tongue Viewer in the browser: build a static site, or serve it with the FE solve.",
                  no_args_is_help=True)

BASIS = typer.Option(None, "--basis", help="take the parameters from this study's PCA (default: STUDY's)")
COMPONENTS = typer.Option(7, "--components", "-k", min=1, help="posture parameters (PCA components)")
NETS = typer.Option("auto", "--nets", help="auto (STUDY's analysis/nets.npz when it fits, else train), train, or a nets.npz")
SEED = typer.Option(0, "--seed", help="first seed when the networks are trained")
RESTARTS = typer.Option(5, "--restarts", min=1, help="seeds tried when the networks are trained")


def load_model(study, basis, components, nets, seed, restarts):
    from tonguepipe.export.viewer_model import load_viewer_model

    return load_viewer_model(study, basis=basis, n_components=components, nets=nets, seed=seed,
                             restarts=restarts, say=typer.echo)


@app.command("build")
def build_cmd(study: str, out: Path = typer.Option(..., "--out", help="folder of the site (index.html)"),
              basis: str = BASIS, components: int = COMPONENTS, nets: str = NETS, seed: int = SEED,
              restarts: int = RESTARTS) -> None:
    """Write STUDY's viewer as a static site: open OUT/index.html in a browser, no server needed."""
    from tonguepipe.viewer.site import build_site

    site = build_site(load_model(study, basis, components, nets, seed, restarts), out)
    typer.echo(f"wrote {site.folder} ({site.n_bytes / 1e6:.2f} MB, hull: {site.hull_method}, "
               f"{site.n_facets} facets); open {site.index}")


@app.command("serve")
def serve_cmd(study: str, port: int = typer.Option(8765, "--port", min=0, max=65535, help="port on 127.0.0.1 (0: any free)"),
              basis: str = BASIS, components: int = COMPONENTS, nets: str = NETS, seed: int = SEED,
              restarts: int = RESTARTS,
              timeout: float = typer.Option(900.0, "--timeout", min=1, help="seconds one FE solve may take"),
              open_browser: bool = typer.Option(False, "--open", help="open the page in the default browser")) -> None:
    """Serve STUDY's viewer on http://127.0.0.1:PORT/ with "Solve this" (the bundled solver) and the hull LP."""
    from tonguepipe.viewer import VIEWER_DIR
    from tonguepipe.viewer.server import make_server
    from tonguepipe.viewer.site import build_site

    vm = load_model(study, basis, components, nets, seed, restarts)
    site = build_site(vm, Path(vm.study_dir) / VIEWER_DIR / "site", command="viewer serve")
    server = make_server(vm, site.folder, port, timeout)
    typer.echo(f"Tongue Viewer of {vm.study} at {server.url}  (Ctrl-C stops it)")
    if open_browser:
        import webbrowser

        webbrowser.open(server.url)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        typer.echo("stopped")
    finally:
        server.server_close()
