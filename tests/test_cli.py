"""The CLI boundary: library exceptions become one-line messages and non-zero exits."""

import subprocess
import sys
from pathlib import Path

import pytest
import typer

from tonguepipe import cli
from tonguepipe.errors import MeshError, TonguepipeError


def test_help_lists_every_stage():
    out = subprocess.run(
        [sys.executable, "-m", "tonguepipe", "--help"], capture_output=True, text=True, check=True
    ).stdout
    for group in ("anatomy", "mesh", "assign", "deck", "study", "analyse"):
        assert group in out


@pytest.mark.parametrize("exc", [MeshError("mesh/x_node.ascii: line 3: repeated node id 7"), TonguepipeError("x")])
def test_library_error_becomes_one_line(monkeypatch, capsys, exc):
    probe = typer.Typer()

    @probe.callback()
    def root():
        """A group, so that `boom` is a sub-command."""

    @probe.command()
    def boom():
        raise exc

    monkeypatch.setattr(cli, "app", probe)
    code = cli.main(["boom"])
    err = capsys.readouterr().err
    assert code == exc.exit_code != 0
    assert err.strip() == f"error: {exc}"
    assert "Traceback" not in err


def test_unknown_command_is_a_usage_error():
    proc = subprocess.run([sys.executable, "-m", "tonguepipe", "no-such-stage"], capture_output=True, text=True)
    assert proc.returncode == 2
    assert "No such command" in proc.stderr


def test_study_path_takes_bare_names_under_runs_and_paths_as_given(tmp_path):
    from tonguepipe.config import RUNS_DIR, study_path

    assert study_path("d1") == RUNS_DIR / "d1"
    assert study_path("runs/d1") == Path("runs/d1")  # not runs/runs/d1
    assert study_path(tmp_path / "new") == tmp_path / "new"
