"""`tonguepipe viewer build|serve` from the command line, and "solve this" with the real bundled solver."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
import urllib.request

import numpy as np
import pytest
from _viewer_study import viewer_study

from tonguepipe.cli import main


@pytest.fixture(scope="module")
def study():
    return viewer_study()


def test_cli_viewer_build_writes_a_static_site(study, tmp_path, capsys):
    assert main(["viewer", "build", str(study), "--out", str(tmp_path / "site")]) == 0
    out = capsys.readouterr().out
    assert "hull: facets" in out and "index.html" in out
    names = sorted(p.name for p in (tmp_path / "site").iterdir())
    assert names == [".tonguepipe-viewer-site", "data.js", "index.html", "viewer.css", "viewer.js"]  # the marker first
    html = (tmp_path / "site" / "index.html").read_text()
    # nothing from the network: every script and style sheet is a file of the folder
    assert "http" not in html and '<script src="data.js">' in html
    data = (tmp_path / "site" / "data.js").read_text()
    assert data.startswith("window.TONGUEPIPE_VIEWER_DATA = {")
    d = json.loads(data[len("window.TONGUEPIPE_VIEWER_DATA = "):].rstrip().rstrip(";"))
    assert d["controls"] == ["GG", "HG", "TV", "SL"] and d["hull"]["method"] == "facets"
    assert main(["viewer", "build", str(study), "--out", str(tmp_path / "s2"), "--nets", str(tmp_path / "no.npz")]) != 0
    assert "no.npz: no such networks file" in capsys.readouterr().err


def test_cli_viewer_serve_listens_on_localhost_only(study):
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    proc = subprocess.Popen([sys.executable, "-m", "tonguepipe", "viewer", "serve", str(study), "--port", "0"],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    try:
        deadline, url = time.monotonic() + 120, None
        while url is None and time.monotonic() < deadline:
            line = proc.stdout.readline()
            if not line:
                break
            if " at http://" in line:
                url = line.split(" at ", 1)[1].split()[0]
        assert url and url.startswith("http://127.0.0.1:"), url
        with urllib.request.urlopen(url + "api/info", timeout=30) as r:
            info = json.loads(r.read())
        assert info["mode"] == "serve" and info["study"] == "D2"
        with urllib.request.urlopen(url, timeout=30) as r:
            assert b"Tongue Viewer" in r.read()
        assert os.path.isfile(os.path.join(study, "viewer", "site", "data.js"))  # served from the study's folder
    finally:
        proc.terminate()
        proc.wait(timeout=30)


def test_serve_on_a_busy_port_is_a_one_line_error(study, capsys):
    from tonguepipe.errors import TonguepipeError
    from tonguepipe.viewer.server import make_server

    class Dummy:
        pass

    first = make_server(Dummy(), study, port=0)
    try:
        with pytest.raises(TonguepipeError, match="cannot listen on 127.0.0.1"):
            make_server(Dummy(), study, port=first.server_address[1])
    finally:
        first.server_close()


@pytest.mark.slow
def test_solve_this_runs_the_bundled_solver_and_matches_febio(tmp_path):
    """A study on the DEV model (its store synthetic: the design's runs are not solved), then "solve this"
    for SL = 0.35, which the design lacks: the bundled solver's posture equals FEBio 4.11's log."""
    from _fixtures import dev_model, levels_csv, make_study
    from _paths import DEV

    from tonguepipe.analysis import commands
    from tonguepipe.export.viewer_model import load_viewer_model
    from tonguepipe.harvest import displacements_from, parse_log
    from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study, load_study
    from tonguepipe.viewer.fe import solve_posture

    rng = np.random.default_rng(0)
    rows = [dict(zip(["SL", "TV", "VR", "GG"], r, strict=True)) for r in rng.uniform(0, 0.35, size=(24, 4)).round(3)]
    create_study("v", CreateSettings(DesignChoice("csv", csv_path=levels_csv(tmp_path / "d.csv", rows)),
                                     ModelSource(model_dir=dev_model(tmp_path / "m"))),
                 root=tmp_path / "runs")
    st = load_study(tmp_path / "runs" / "v")
    mesh = st.mesh()
    modes = rng.normal(size=(8, mesh.n_nodes, 3))
    make_study(st.folder, st.activations, mesh.points, mesh.tets, modes, controls=st.controls, name="v")
    commands.nets(st.folder, restarts=1, max_iter=200, figures=False)
    vm = load_viewer_model(st.folder)
    t = time.perf_counter()
    sol = solve_posture(vm, {"SL": 0.35})
    assert sol.source == "solver" and not sol.reused
    ref = parse_log(DEV / "c02_sl" / "febio.log.gz")
    u_ref = displacements_from(ref, mesh.node_ids[vm.node_ids])
    np.testing.assert_allclose(sol.positions - vm.rest, u_ref, atol=1e-4)
    again = solve_posture(vm, {"SL": 0.35})
    assert again.reused and again.run_id == sol.run_id and time.perf_counter() - t < 600
    np.testing.assert_array_equal(again.positions, sol.positions)


def test_the_shipped_page_is_built_from_the_committed_sources():
    """static/BUILD.json hashes viewer-src as build.mjs does: a stale bundle fails here, without Node.js."""
    import hashlib
    from pathlib import Path

    from tonguepipe.viewer.site import STATIC

    src = Path(__file__).resolve().parents[1] / "viewer-src"
    assert src.is_dir(), f"{src}: the viewer's sources belong to the checkout the tests run from"
    build = json.loads((STATIC / "BUILD.json").read_text())
    h = hashlib.sha256()
    for name in build["inputs"]:
        h.update(name.encode() + b"\0" + (src / name).read_bytes() + b"\0")
    expected = sorted([f"src/{p.name}" for p in (src / "src").iterdir()]) + ["build.mjs", "package.json", "package-lock.json"]
    assert build["inputs"] == expected
    assert h.hexdigest() == build["sources_sha256"], "rebuild the page: cd viewer-src && npm ci && npm run build"
    for name in ("index.html", "viewer.css"):
        assert (STATIC / name).read_bytes() == (src / "src" / name).read_bytes()
