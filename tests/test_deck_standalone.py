"""Decks that travel (`deck write --standalone`): one file, no from=, that FEBio and tonguepipe-solve run
from any folder, solving to what the deck with from= solves to in its run folder."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from _paths import find_febio
from block_model import block_anatomy, box_mesh

from tonguepipe.assign import assign_properties, load_scheme
from tonguepipe.deck.model_dir import write_model_dir
from tonguepipe.deck.run import DeckOptions, write_run_deck
from tonguepipe.deck.shared import MODEL_SECTIONS
from tonguepipe.errors import DeckError
from tonguepipe.solver.logfile import parse_log

SOLVE = Path(sys.executable).with_name("tonguepipe-solve")


@pytest.fixture(scope="module")
def model(tmp_path_factory) -> Path:
    """A hyoid model folder on a small box mesh (the shared model of the block anatomy)."""
    folder = tmp_path_factory.mktemp("standalone") / "model"
    mesh = box_mesh(n=(5, 9, 4))
    a = assign_properties(block_anatomy(), mesh, load_scheme("symmetric"), hyoid=True)
    write_model_dir(a, mesh, folder, base="box", mesh_hash_hex="0" * 64)
    return folder


def _solve(cmd: list[str], cwd: Path, log: Path) -> np.ndarray:
    """Run a solver in ``cwd``; the final ux;uy;uz record of ``log`` (ids in column order)."""
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    res = parse_log(log)
    assert res.ok, res.errors
    rec = res.final()
    assert rec is not None and len(rec.ids) > 0
    return np.column_stack([rec.ids, rec.values])


def _standalone_in(model: Path, tmp_path: Path, levels: dict, shift_mm=None) -> tuple[Path, Path]:
    """(the deck with from= in its run folder, the standalone deck moved to a folder with no model near it)."""
    linked = write_run_deck(model, levels, tmp_path / "runs" / "r1", DeckOptions(shift_mm=shift_mm))
    alone = write_run_deck(model, levels, tmp_path / "pack", DeckOptions(shift_mm=shift_mm, standalone=True))
    moved = tmp_path / "colleague" / "inbox" / "deck.feb"
    moved.parent.mkdir(parents=True)
    shutil.move(alone, moved)
    return linked, moved


def test_a_standalone_deck_holds_the_model_sections_and_no_from(model, tmp_path):
    linked = write_run_deck(model, {"SL": 0.35}, tmp_path / "a")
    alone = write_run_deck(model, {"SL": 0.35}, tmp_path / "b", DeckOptions(standalone=True))
    text, model_text = alone.read_text(), (model / "model.feb").read_text()
    assert "from=" not in text and linked.read_text().count("from=") == len(MODEL_SECTIONS)
    for name in MODEL_SECTIONS:   # each section exactly as model.feb holds it (same digits, same solve)
        start = model_text.index(f"\t<{name}>")
        end = model_text.index(f"</{name}>", start) + len(name) + 3
        assert model_text[start:end] in text
    # the rest of the deck is the linked deck's, line for line
    rest = [x for x in linked.read_text().splitlines() if "from=" not in x and "tonguepipe run deck" not in x]
    assert [x for x in rest if x not in text.splitlines()] == []
    assert "standalone" in text.splitlines()[2]
    again = write_run_deck(model, {"SL": 0.35}, tmp_path / "c", DeckOptions(standalone=True))
    assert again.read_bytes() == alone.read_bytes()


@pytest.mark.parametrize("shift", [None, 2.0])
def test_the_standalone_deck_solved_elsewhere_gives_the_run_folder_displacements(model, tmp_path, shift):
    linked, moved = _standalone_in(model, tmp_path, {"SL": 0.35, "GG": 0.1}, shift_mm=shift)
    there = _solve([str(SOLVE), "-i", "run.feb", "-o", "run.log", "-silent"], linked.parent, linked.parent / "run.log")
    elsewhere = tmp_path / "somewhere" / "else" / "entirely"   # not as deep as runs/r1: from= leads nowhere
    elsewhere.mkdir(parents=True)
    moved_log = elsewhere / "deck.log"
    here = _solve([str(SOLVE), "-i", str(moved), "-o", str(moved_log), "-silent"], elsewhere, moved_log)
    assert np.abs(there[:, 1:]).max() > 0.1            # it moved
    np.testing.assert_array_equal(here, there)         # same ids, same displacements, bit for bit
    # the linked deck moved the same way cannot find its model
    shutil.copy(linked, elsewhere / "linked.feb")
    proc = subprocess.run([str(SOLVE), "-i", "linked.feb", "-silent"], cwd=elsewhere, capture_output=True, text=True)
    assert proc.returncode != 0 and "cannot open from= file" in proc.stdout + proc.stderr


@pytest.mark.skipif(find_febio() is None, reason="FEBio not found (TONGUEPIPE_FEBIO, PATH, the shared folder)")
def test_febio_runs_the_standalone_deck_from_anywhere_and_opens_from_by_its_working_directory(model, tmp_path):
    """FEBio opens from= paths relative to its working directory, not to the deck's folder (what
    docs/assign-deck.md says); a standalone deck has none."""
    febio = find_febio()

    def same(a: np.ndarray, b: np.ndarray) -> None:
        """Two FEBio runs of one deck agree to the last printed digit or so (its threaded linear solver
        varies by ~1e-12 mm from run to run, measured), not bit for bit."""
        np.testing.assert_array_equal(a[:, 0], b[:, 0])
        np.testing.assert_allclose(a[:, 1:], b[:, 1:], rtol=0, atol=1e-9 * np.abs(b[:, 1:]).max())

    local = tmp_path / "model"                    # the study's layout: model/ and runs/r1/run.feb
    shutil.copytree(model, local)
    linked, moved = _standalone_in(local, tmp_path, {"SL": 0.35})
    assert 'from="../../model/model.feb"' in linked.read_text()
    there = _solve([febio, "-i", "run.feb", "-silent"], linked.parent, linked.parent / "run.log")
    elsewhere = tmp_path / "x" / "y"
    elsewhere.mkdir(parents=True)
    here = _solve([febio, "-i", str(moved), "-silent"], elsewhere, moved.with_suffix(".log"))   # FEBio logs beside the deck
    same(here, there)
    # started one folder up: from the deck's folder the path would lead to model/, from FEBio's it does not
    proc = subprocess.run([febio, "-i", "runs/r1/run.feb", "-silent"], cwd=tmp_path, capture_output=True, text=True)
    assert proc.returncode != 0
    # a copy three folders deep (d1/d2/d3/../../model is absent) started in w1/w2 (w1/w2/../../model is there)
    deep = tmp_path / "d1" / "d2" / "d3"
    deep.mkdir(parents=True)
    shutil.copy(linked, deep / "run.feb")
    cwd = tmp_path / "w1" / "w2"
    cwd.mkdir(parents=True)
    same(_solve([febio, "-i", str(deep / "run.feb"), "-silent"], cwd, deep / "run.log"), there)


def test_a_missing_model_is_one_line(model, tmp_path):
    def run(*argv) -> tuple[int, list[str]]:
        proc = subprocess.run([str(Path(sys.executable).with_name("tonguepipe")), *map(str, argv)],
                              capture_output=True, text=True)
        return proc.returncode, [x for x in (proc.stdout + proc.stderr).splitlines() if x.strip()]

    code, lines = run("deck", "write", "--model", tmp_path / "nowhere", "--standalone", "--out", tmp_path / "o")
    assert code == 1 and len(lines) == 1 and lines[0].startswith("error:") and "no model.json" in lines[0], lines
    broken = tmp_path / "broken"
    shutil.copytree(model, broken)
    (broken / "model.feb").unlink()
    code, lines = run("deck", "write", "--model", broken, "--standalone", "--out", tmp_path / "o")
    assert code == 1 and len(lines) == 1 and "model.feb: the shared model" in lines[0] and "missing" in lines[0], lines
    assert not (tmp_path / "o" / "run.feb").exists()


def test_a_model_file_without_its_sections_is_a_deck_error(model, tmp_path):
    broken = tmp_path / "broken"
    shutil.copytree(model, broken)
    text = (broken / "model.feb").read_text()
    start = text.index("\t<Boundary>")
    end = text.index("</Boundary>") + len("</Boundary>")
    (broken / "model.feb").write_text(text[:start] + text[end:])
    with pytest.raises(DeckError, match=r"model\.feb: the shared model has 0 <Boundary> sections"):
        write_run_deck(broken, {"SL": 0.1}, tmp_path / "o", DeckOptions(standalone=True))
    assert not (tmp_path / "o").exists()          # nothing written
    (broken / "model.feb").write_text(text[:start] + '\t<Boundary from="elsewhere.feb"/>' + text[end:])
    with pytest.raises(DeckError, match="points on with from="):
        write_run_deck(broken, {"SL": 0.1}, tmp_path / "o", DeckOptions(standalone=True))
