"""Pytest fixtures shared by several test modules (plain helpers: tests/_fixtures.py)."""

from __future__ import annotations

import subprocess
import sys

import pytest
from _fixtures import PLOTTED_ROWS, cli_env, dev_model, levels_csv


@pytest.fixture(scope="module")
def plotted_study(tmp_path_factory):
    """A two-run study (PLOTTED_ROWS) run with --plot and harvested, through the CLI: (study folder, env)."""
    tmp = tmp_path_factory.mktemp("plotted")
    model = dev_model(tmp / "model")
    env = cli_env(tmp)
    cmd = [sys.executable, "-m", "tonguepipe"]
    subprocess.run([*cmd, "study", "create", "p", "--design", "csv", "--csv",
                    str(levels_csv(tmp / "d.csv", PLOTTED_ROWS)), "--model", str(model)],
                   env=env, check=True, capture_output=True)
    r = subprocess.run([*cmd, "study", "run", "p", "--plot", "-j", "1", "-q"], env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return tmp / "runs" / "p", env
