"""Issue 26, part B: inputs, outputs and the viewer. One test per row of the issue that this module owns:

- row 3: the solver refuses impossible controls (``step_size`` or ``time_steps`` <= 0);
- row 8: ``tonguepipe-solve -o/-p`` write only regular files, never the input deck;
- row 9: ``viewer build`` and ``export viewer`` refuse a folder holding files they did not write;
- row 11: a page of another origin cannot read a served study;
- row 12: the viewer server serves only its own files (no symbolic links, no folder listings);
- row 17: the command-line inputs that ended in tracebacks are one line each, with the right exit code;
- row 18: every malformed request to the viewer server gets a 400 and an answer;
- row 21: a full disk during `study create`, Ctrl-C and a repeated option are one clear line each.

Real files, real processes, the real server on a free port; docs/studies.md ("Inputs, outputs and the
viewer") and docs/viewer.md state the guarantees these tests keep.
"""

from __future__ import annotations

import http.client
import json
import os
import resource
import shutil
import signal
import socket
import stat
import subprocess
import sys
import threading
import time
from pathlib import Path
from urllib.parse import urlsplit

import pytest
from _fixtures import _one_line_error, _small_disk, dev_model, levels_csv
from _paths import dev_deck
from _viewer_study import viewer_model, viewer_study

from tonguepipe.cli import main
from tonguepipe.solver.cli import main as solve_main

BIN = Path(sys.executable).parent
TONGUEPIPE, SOLVE = str(BIN / "tonguepipe"), str(BIN / "tonguepipe-solve")


def _deck(tmp_path: Path, name: str = "run.feb", **control) -> Path:
    """The DEV deck c02_sl in ``tmp_path`` with some of its <Control> values replaced."""
    text = dev_deck("c02_sl").read_text()
    for tag, value in control.items():
        start, end = text.index(f"<{tag}>"), text.index(f"</{tag}>")
        text = text[: start + len(tag) + 2] + value + text[end:]
    deck = tmp_path / name
    deck.write_text(text)
    return deck


def _solve(args, capsys) -> tuple[int, str]:
    capsys.readouterr()
    code = solve_main([str(a) for a in args])
    err = capsys.readouterr().err
    return code, err


# --------------------------------------------------------------------------------- row 3: solver controls


@pytest.mark.parametrize(("tag", "value"), [("step_size", "0"), ("step_size", "-0.01"), ("time_steps", "-5"),
                                            ("time_steps", "0")])
def test_a_zero_or_negative_step_is_an_input_error_not_a_normal_termination(tmp_path, capsys, tag, value):
    """FEBio 4.11 refuses a negative step ("Invalid value for parameter: .step_size", exit 1) and ends one of
    0 as a normal termination that solved nothing; tonguepipe-solve refuses both, before writing a log."""
    deck = _deck(tmp_path, **{tag: value})
    code, err = _solve(["-i", deck, "-silent", "-noplot"], capsys)
    assert code == 1 and err.count("\n") == 1 and err.startswith("error: "), err
    assert f"<{tag}>" in err and "not a positive number" in err and f"Invalid value for parameter: .{tag}" in err
    assert not deck.with_suffix(".log").exists()


# ------------------------------------------------------------------------------- row 8: solver outputs


def test_solver_outputs_are_regular_files_and_never_the_deck(tmp_path, capsys):
    deck = _deck(tmp_path)
    before = deck.read_bytes()
    fifo = tmp_path / "pipe.log"
    os.mkfifo(fifo)
    outside = tmp_path / "outside.txt"
    outside.write_text("precious")
    link = tmp_path / "link.log"
    link.symlink_to(outside)
    (tmp_path / "dir.log").mkdir()
    os.mkfifo(tmp_path / "p.xplt")
    cases = {
        ("-o", fifo): "is a FIFO, not a regular file",
        ("-o", link): "is a symbolic link, not a regular file",
        ("-o", tmp_path / "dir.log"): "is a directory",
        ("-o", deck): "is the input deck",
        ("-o", tmp_path / "." / "run.feb"): "is the input deck",
        ("-p", tmp_path / "run.vtu", "-o", tmp_path / "run.vtu"): "is also the",
        ("-p", tmp_path / "p.xplt"): "plot file",
    }
    for args, why in cases.items():
        code, err = _solve(["-i", deck, *args, "-silent"], capsys)
        assert code in (1, 2) and err.count("\n") == 1 and why in err, (args, err)
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode) and stat.S_ISFIFO(os.lstat(tmp_path / "p.xplt").st_mode)
    # -info FILE over the deck or a FIFO falls back to the screen (as FEBio for an unwritable file)
    for target in (deck, fifo):
        capsys.readouterr()
        assert solve_main(["-i", str(deck), "-info", str(target), "-norun"]) == 0
        assert capsys.readouterr().out.startswith("tonguepipe-solve ")
    assert solve_main(["-info", str(tmp_path / "version.txt"), "-norun"]) == 0
    assert (tmp_path / "version.txt").read_text().startswith("tonguepipe-solve ")
    assert link.is_symlink() and outside.read_text() == "precious" and deck.read_bytes() == before
    assert not list(tmp_path.glob(".*.tmp")) and not (tmp_path / "run.log").exists()
    # a regular file (or a new name) is replaced as before: the log is written whole
    (tmp_path / "old.log").write_text("old")
    code, err = _solve(["-i", deck, "-o", tmp_path / "old.log", "-noplot", "-silent"], capsys)
    assert code == 0, err
    assert "N O R M A L   T E R M I N A T I O N" in (tmp_path / "old.log").read_text()


def test_exports_write_only_regular_files_never_their_input(tmp_path, capsys, request):
    """The exports' side of row 8: `export picture --out` is never its VTU nor a link, `export vtu --out`
    never a folder of someone else's files."""
    deck = _deck(tmp_path)
    assert _solve(["-i", deck, "-p", tmp_path / "run.vtu", "-silent"], capsys)[0] == 0
    vtu = tmp_path / "run.vtu"
    before = vtu.read_bytes()
    (tmp_path / "link.png").symlink_to(tmp_path / "elsewhere.png")
    for out, why in ((vtu, "is the input"), (tmp_path / "link.png", "symbolic link"), (tmp_path, "a folder")):
        capsys.readouterr()
        code = main(["export", "picture", str(vtu), "--field", "J", "--out", str(out)])
        err = capsys.readouterr().err
        assert code == 1 and err.count("\n") == 1 and why in err, err
    assert vtu.read_bytes() == before and not (tmp_path / "elsewhere.png").exists()
    folder, env = request.getfixturevalue("plotted_study")
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "p.pvd").write_text("my own")
    proc = subprocess.run([TONGUEPIPE, "export", "vtu", "p", "--out", str(mine)], env=env, capture_output=True,
                          text=True)
    assert proc.returncode == 1 and "did not write" in _one_line_error(proc)
    assert [p.name for p in mine.iterdir()] == ["p.pvd"] and (mine / "p.pvd").read_text() == "my own"


# --------------------------------------------------------------------------------- row 9: output folders


def test_viewer_build_and_export_viewer_refuse_a_folder_they_did_not_write(tmp_path, capsys):
    study = viewer_study()
    for command, mine in ((["viewer", "build"], "index.html"), (["export", "viewer"], "D2.xml")):
        folder = tmp_path / command[0] / "mine"
        folder.mkdir(parents=True)
        (folder / mine).write_text("my own file")
        capsys.readouterr()
        code = main([*command, str(study), "--out", str(folder), "--nets", str(Path(study) / "analysis" / "nets.npz")])
        err = capsys.readouterr().err
        assert code == 1 and err.count("\n") == 1 and "did not write" in err and str(folder) in err, err
        assert sorted(p.name for p in folder.iterdir()) == [mine] and (folder / mine).read_text() == "my own file"
        # a new folder is theirs, and so is it the next time (its files replaced, nothing else there)
        fresh = tmp_path / command[0] / "fresh"
        for _ in range(2):
            assert main([*command, str(study), "--out", str(fresh)]) == 0, capsys.readouterr().err
        (fresh / "mine.txt").write_text("x")   # what the user puts there later does not make it foreign
        assert main([*command, str(study), "--out", str(fresh)]) == 0
        assert (fresh / "mine.txt").read_text() == "x"


def test_a_site_built_before_the_marker_is_still_rebuilt(tmp_path):
    """A site folder of an earlier tonguepipe (its four files, our data.js) is recognised as the viewer's."""
    from tonguepipe.viewer.site import SITE_MARKER, build_site

    site = build_site(viewer_model(), tmp_path / "site").folder
    (site / SITE_MARKER).unlink()
    assert build_site(viewer_model(), site).folder == site
    (site / SITE_MARKER).unlink()
    (site / "data.js").write_text("var mine = 1;\n")
    from tonguepipe.errors import InputFileError

    with pytest.raises(InputFileError, match="did not write"):
        build_site(viewer_model(), site)


# ------------------------------------------------------------------------------ the viewer server (11, 12, 18)


@pytest.fixture(scope="module")
def served(tmp_path_factory):
    from tonguepipe.viewer.server import make_server
    from tonguepipe.viewer.site import build_site

    site = build_site(viewer_model(), tmp_path_factory.mktemp("served") / "site")
    srv = make_server(viewer_model(), site.folder, port=0)
    t = threading.Thread(target=srv.serve_forever, daemon=True)
    t.start()
    yield srv
    srv.shutdown()
    srv.server_close()


def _request(srv, method: str, path: str, body: bytes | None = None, headers: dict | None = None):
    conn = http.client.HTTPConnection("127.0.0.1", srv.server_address[1], timeout=30)
    try:
        conn.request(method, path, body=body, headers={"Content-Type": "application/json", **(headers or {})})
        r = conn.getresponse()
        return r.status, dict(r.getheaders()), r.read()
    finally:
        conn.close()


def _raw(srv, data: bytes) -> bytes:
    """Send raw bytes, return the whole answer (b"" = the server dropped the connection)."""
    with socket.create_connection(("127.0.0.1", srv.server_address[1]), timeout=30) as s:
        s.sendall(data)
        chunks = []
        while chunk := s.recv(65536):
            chunks.append(chunk)
    return b"".join(chunks)


def _prefix(srv) -> str:
    """The path of the page the server's address names (``/<token>/``)."""
    return urlsplit(srv.url).path


def test_a_page_of_another_origin_cannot_read_the_served_study(served):
    """`<script src="http://127.0.0.1:PORT/data.js">` on another site: the data lives only under this
    server's random token, and the browser is told not to hand it to another origin."""
    prefix = _prefix(served)
    assert len(prefix.strip("/")) >= 20, f"the page lives under a random token, not at {prefix}"
    for path in ("/data.js", "/", "/index.html", "/api/info", "/viewer.js"):
        status, _, body = _request(served, "GET", path)
        assert status == 404 and b"TONGUEPIPE_VIEWER_DATA" not in body, path
    status, headers, body = _request(served, "GET", prefix + "data.js")
    assert status == 200 and body.startswith(b"window.TONGUEPIPE_VIEWER_DATA = {")
    assert headers["Cross-Origin-Resource-Policy"] == "same-origin" and headers["Referrer-Policy"] == "no-referrer"
    # what a browser says when another site's page includes the script: refused even with the token
    for site in ("cross-site", "same-site"):
        status, _, body = _request(served, "GET", prefix + "data.js", headers={"Sec-Fetch-Site": site})
        assert status == 403 and b"TONGUEPIPE" not in body
    # the page itself, from its own address: its data and endpoints are there
    assert _request(served, "GET", prefix)[0] == 200
    assert json.loads(_request(served, "GET", prefix + "api/info")[2])["mode"] == "serve"
    status, headers, _ = _request(served, "GET", prefix[:-1])
    assert status == 301 and headers["Location"] == prefix


def test_a_script_include_from_another_origin_reads_nothing_in_a_real_browser(served, tmp_path):
    """Row 11 as the probe did it: a page on another local origin includes the study's data.js (by its bare
    name, and even by its full address with the token) and finds no study data."""
    from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer

    from _browser import launch, sync_playwright

    base = f"http://127.0.0.1:{served.server_address[1]}"
    (tmp_path / "evil.html").write_text(
        f'<script src="{base}/data.js"></script>'
        "<script>window.bare = typeof window.TONGUEPIPE_VIEWER_DATA;</script>"
        f'<script src="{base}{_prefix(served)}data.js"></script>'
        "<script>window.full = typeof window.TONGUEPIPE_VIEWER_DATA; window.done = true;</script>")
    evil = ThreadingHTTPServer(("127.0.0.1", 0), lambda *a: SimpleHTTPRequestHandler(*a, directory=str(tmp_path)))
    threading.Thread(target=evil.serve_forever, daemon=True).start()
    try:
        with sync_playwright() as pw:
            browser = launch(pw)
            try:
                page = browser.new_page()
                page.goto(f"http://127.0.0.1:{evil.server_address[1]}/evil.html")
                page.wait_for_function("window.done === true", timeout=30_000)
                assert page.evaluate("[window.bare, window.full]") == ["undefined", "undefined"]
                # the page's own address still works in the same browser
                own = browser.new_page()
                own.goto(served.url)
                assert own.evaluate("typeof window.TONGUEPIPE_VIEWER_DATA") == "object"
            finally:
                browser.close()
    finally:
        evil.shutdown()
        evil.server_close()


def test_the_server_serves_only_its_own_files(served, tmp_path):
    """No symbolic link inside the site is followed, no folder is listed, nothing else of the folder is served."""
    prefix, site = _prefix(served), served.site
    secret = tmp_path / "secret.txt"
    secret.write_text("SECRET")
    css = (site / "viewer.css").read_bytes()
    (site / "viewer.css").unlink()
    (site / "viewer.css").symlink_to(secret)
    (site / "notes.txt").symlink_to(secret)
    (site / "sub").mkdir()
    (site / "sub" / "index.html").write_text("SECRET")
    (site / "extra.html").write_text("SECRET")
    try:
        for path in ("viewer.css", "notes.txt", "sub/", "sub", "sub/index.html", "extra.html", "../secret.txt",
                     "%2e%2e/secret.txt", "./viewer.css", ".tonguepipe-viewer-site"):
            status, _, body = _request(served, "GET", prefix + path)
            assert status == 404 and b"SECRET" not in body and b"Directory listing" not in body, path
    finally:
        (site / "viewer.css").unlink()
        (site / "viewer.css").write_bytes(css)
        (site / "notes.txt").unlink()
        shutil.rmtree(site / "sub")
        (site / "extra.html").unlink()
    status, headers, body = _request(served, "GET", prefix + "viewer.css")
    assert status == 200 and body == css and headers["Content-Type"].startswith("text/css")


def test_every_malformed_request_gets_a_400_and_the_server_stays_up(served):
    prefix = _prefix(served)
    hull, k = prefix + "api/hull", viewer_model().n_components
    bodies = {
        "nested": b"[" * 20000,
        "nested object": b'{"params": ' + b"[" * 5000 + b"]" * 5000 + b"}",
        "huge integer": json.dumps({"params": [int("9" * 400)] + [0] * (k - 1)}).encode(),
        "huge float": b'{"params": [1e400' + b", 0" * (k - 1) + b"]}",
        "NaN": b'{"params": [NaN' + b", 0" * (k - 1) + b"]}",
        "NUL": b'{"params": [0\x00]}',
        "not UTF-8": b'{"params": "\xff\xfe"}',
        "not an object": b"[1, 2]",
        "a string": b'"x"',
    }
    for what, body in bodies.items():
        status, headers, answer = _request(served, "POST", hull, body=body)
        assert status == 400 and "error" in json.loads(answer), (what, status, answer[:200])
    status, _, answer = _request(served, "POST", prefix + "api/solve", body=json.dumps(
        {"activations": {"GG": int("9" * 400)}}).encode())
    assert status == 400, answer
    raw = {
        "NUL in the path": f"GET {prefix}\x00 HTTP/1.1\r\nHost: 127.0.0.1:{served.server_address[1]}\r\n\r\n".encode(),
        "encoded NUL": f"GET {prefix}%00 HTTP/1.1\r\nHost: 127.0.0.1:{served.server_address[1]}\r\n\r\n".encode(),
        "bad UTF-8 path": f"GET {prefix}%ff HTTP/1.1\r\nHost: 127.0.0.1:{served.server_address[1]}\r\n\r\n".encode(),
        "garbage": b"\x16\x03\x01\x02\x00\x01\x00\x01\xfc\x03\x03\r\n\r\n",   # a TLS hello
        "negative length": (f"POST {hull} HTTP/1.1\r\nHost: 127.0.0.1:{served.server_address[1]}\r\n"
                            "Content-Type: application/json\r\nContent-Length: -5\r\n\r\n").encode(),
        "oversized": (f"POST {hull} HTTP/1.1\r\nHost: 127.0.0.1:{served.server_address[1]}\r\n"
                      "Content-Type: application/json\r\nContent-Length: 999999999\r\n\r\n").encode(),
    }
    for what, data in raw.items():
        answer = _raw(served, data)
        assert answer.startswith(b"HTTP/") and b" 400 " in answer.split(b"\r\n", 1)[0], (what, answer[:200])
    # still serving, and a well-formed request still answered
    status, _, answer = _request(served, "POST", hull, body=json.dumps({"params": [0.0] * k}).encode())
    assert status == 200 and "inside" in json.loads(answer)


# ------------------------------------------------------------------------------------ row 17: CLI inputs


def _cli(args, **kw) -> subprocess.CompletedProcess:
    return subprocess.run([TONGUEPIPE, *map(str, args)], capture_output=True, text=True, timeout=120, **kw)


def test_inputs_that_ended_in_tracebacks_are_one_line_each(tmp_path):
    model = dev_model(tmp_path / "model")
    for design in ("lhs", "test", "sobol"):
        proc = _cli(["study", "create", tmp_path / design, "--design", design, "--samples", 4, "--seed", -1,
                     "--model", model, "--dry-run"])
        assert proc.returncode == 2 and "--seed" in _one_line_error(proc)
    # a huge draw is refused before it is made: the command runs in 2 GB of address space
    def small_memory():
        resource.setrlimit(resource.RLIMIT_AS, (3 << 30, 3 << 30))

    proc = _cli(["study", "create", tmp_path / "big", "--design", "lhs", "--samples", 100_000_000, "--model", model,
                 "--dry-run"], preexec_fn=small_memory, env={**os.environ, "OPENBLAS_NUM_THREADS": "1"})
    assert proc.returncode == 2 and "--samples" in _one_line_error(proc)
    proc = _cli(["study", "create", tmp_path / "s", "--design", "csv", "--csv",
                 levels_csv(tmp_path / "d.csv", [{"SL": 0.35}]), "--model", model])
    assert proc.returncode == 0, proc.stderr
    proc = _cli(["study", "run", tmp_path / "s", "--runs-from", "/dev/zero"])
    assert proc.returncode == 1 and "not a regular file" in _one_line_error(proc)
    (tmp_path / "s" / "slurm").mkdir()
    (tmp_path / "s" / "slurm" / "submissions.jsonl").write_text("[1,2]\n\"x\"\n{\"array_job\": 7, \"n_tasks\": \"x\"}\n")
    proc = _cli(["study", "status", tmp_path / "s"])
    assert proc.returncode == 0 and proc.stderr == "", proc.stderr
    proc = subprocess.run([SOLVE, "-i", _deck(tmp_path), "-time_limit", "1e12"], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 2 and "-time_limit" in _one_line_error(proc) and "at most" in proc.stderr


# ------------------------------------------------------------------------------- row 21: clear messages


def test_a_repeated_option_is_an_error(tmp_path, capsys):
    model = dev_model(tmp_path / "model")
    cases = [
        ["deck", "write", "--model", model, "--set", "GG=0.1", "--set", "GG=0.2", "--out", tmp_path / "r"],
        ["deck", "write", "--model", model, "--set", "GG=0.1", "--stepping", "auto", "--stepping=fixed",
         "--out", tmp_path / "r"],
        ["study", "run", tmp_path / "nowhere", "-j", "1", "--jobs", "2"],
        ["study", "run", tmp_path / "nowhere", "--harvest", "--no-harvest"],
    ]
    for args in cases:
        capsys.readouterr()
        code = main([str(a) for a in args])
        err = capsys.readouterr().err
        assert code == 2 and err.count("\n") == 1 and "given" in err, (args, err)
    assert not (tmp_path / "r").exists()
    # repeatable options still repeat
    assert main(["deck", "write", "--model", str(model), "--set", "GG=0.1", "--set", "SL=0.2",
                 "--out", str(tmp_path / "r")]) == 0


def _interrupt(cmd: list[str], ready, timeout: float = 120) -> subprocess.CompletedProcess:
    """Start ``cmd``, send it SIGINT (as Ctrl-C does) once ``ready()`` is true, return what it printed."""
    proc = subprocess.Popen([str(c) for c in cmd], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.time() + timeout
    while not ready() and proc.poll() is None and time.time() < deadline:
        time.sleep(0.02)
    time.sleep(0.2)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=timeout)
    return subprocess.CompletedProcess(proc.args, proc.returncode, out, err)


def test_ctrl_c_prints_an_interrupted_line(tmp_path):
    model = dev_model(tmp_path / "model")
    folder = tmp_path / "big"
    proc = _interrupt([TONGUEPIPE, "study", "create", folder, "--design", "test", "--samples", 2000,
                       "--model", model], ready=lambda: (folder / "runs").is_dir())
    assert proc.returncode == 130 and _one_line_error(proc).startswith("error: interrupted"), proc
    deck = _deck(tmp_path)
    proc = _interrupt([SOLVE, "-i", deck, "-silent"], ready=lambda: any(tmp_path.glob(".run.log.*")))
    assert proc.returncode == 130 and _one_line_error(proc) == "error: interrupted", proc
    log = deck.with_suffix(".log").read_text()   # the log is whole and says why it stopped
    assert "Stopped: interrupted" in log and "E R R O R   T E R M I N A T I O N" in log
    assert not list(tmp_path.glob(".run.log.*"))


def test_a_full_disk_during_study_create_is_one_clear_line(tmp_path):
    model = dev_model(tmp_path / "model")
    size = sum(p.stat().st_size for p in model.rglob("*") if p.is_file())
    with _small_disk(tmp_path / "disk", f"{size // 2048}k") as disk:
        proc = _cli(["study", "create", disk / "s", "--design", "csv", "--csv",
                     levels_csv(tmp_path / "d.csv", [{"SL": 0.35}]), "--model", model])
        err = _one_line_error(proc)
        assert proc.returncode == 74 and "no space left" in err and "[(" not in err and "Errno" not in err, err
