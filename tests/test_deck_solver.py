"""Our run decks run as they are on the bundled solver (slow: a real nonlinear solve)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from block_model import block_anatomy, box_mesh

from tonguepipe.assign import assign_properties, load_scheme
from tonguepipe.deck.model_dir import write_model_dir
from tonguepipe.deck.run import DeckOptions, write_run_deck


@pytest.mark.slow
@pytest.mark.parametrize("shift", [None, 2.0])
def test_bundled_solver_runs_our_deck_in_the_run_folder(tmp_path, shift):
    mesh = box_mesh(n=(6, 11, 5))
    a = assign_properties(block_anatomy(), mesh, load_scheme("symmetric"), hyoid=True)
    write_model_dir(a, mesh, tmp_path / "model", base="box", mesh_hash_hex="0" * 64)
    deck = write_run_deck(tmp_path / "model", {"SL": 0.35}, tmp_path / "run", DeckOptions(shift_mm=shift))
    exe = Path(sys.executable).with_name("tonguepipe-solve")
    proc = subprocess.run([str(exe), "-i", "run.feb", "-o", "run.log", "-silent"], cwd=deck.parent,
                          capture_output=True, text=True, timeout=600)
    log = (deck.parent / "run.log").read_text()
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert "N O R M A L   T E R M I N A T I O N" in log
    assert ("Time = 0.2" if shift else "Time = 0.1") in log
