"""A study worker reads its run decks once (issue 24): :class:`tonguepipe.solver.feb.memo.DeckMemo`.

The run decks of a study differ only in their activation curves; a worker's SolverCache reads the shared
model once and gives every later deck that model with its own curves. Checked on a three-run study of the
DEV model (c02, 1.9k nodes): the memoized answers are bit-identical to full reads, a model file edited
between two runs is read again (its content digest changed), and a deck whose text differs outside its
load curves is read in full.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
from _fixtures import dev_model, levels_csv

from tonguepipe.solver.api import SolveOptions, solve
from tonguepipe.solver.fe_model import FebInputError
from tonguepipe.solver.feb import read_feb
from tonguepipe.solver.feb.memo import DeckMemo
from tonguepipe.solver.reuse import SolverCache
from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study, load_study


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("memo")
    rows = [{"SL": 0.1}, {"SL": 0.2, "GG": 0.05}, {"TV": 0.15}]
    create_study("memo", CreateSettings(DesignChoice("csv", csv_path=levels_csv(tmp / "d.csv", rows)),
                                        ModelSource(model_dir=dev_model(tmp / "model"))), root=tmp / "runs")
    return load_study(tmp / "runs" / "memo")


def _in(folder: Path):
    class _Cd:
        def __enter__(self):
            self.old = os.getcwd()
            os.chdir(folder)

        def __exit__(self, *exc):
            os.chdir(self.old)

    return _Cd()


def _solve(deck: Path, cache=None):
    with _in(deck.parent):
        return solve(deck.name, log=None, options=SolveOptions(strategy="fast", cache=cache))


def test_memoized_decks_give_the_answers_of_full_reads(study):
    cache = SolverCache()
    decks = [study.run(r).folder / "run.feb" for r in study.run_ids]
    memo = [_solve(d, cache) for d in decks]
    assert cache.decks.misses == 1 and cache.decks.hits == 2
    for d, m in zip(decks, memo, strict=True):
        full = _solve(d)
        assert m.ok and full.ok
        assert np.array_equal(m.displacements, full.displacements)      # bit-identical
        assert (m.iterations, m.reformations) == (full.iterations, full.reformations)
    # each deck kept its own activation: the answers differ
    assert not np.allclose(memo[0].displacements, memo[1].displacements)


def test_a_model_edited_between_two_runs_is_read_again(study, tmp_path):
    import shutil

    folder = tmp_path / "copy"
    shutil.copytree(study.folder, folder)
    decks = [folder / "runs" / r / "run.feb" for r in study.run_ids[:2]]
    memo = DeckMemo()
    with _in(decks[0].parent):
        first = memo.read("run.feb")
    model_feb = folder / "model" / "model.feb"
    text = model_feb.read_text()
    model_feb.write_text(_move_first_node(text, 0.5))   # as a user editing the shared model would
    with _in(decks[1].parent):
        second = memo.read("run.feb")
        fresh = read_feb("run.feb")
    assert memo.misses == 2 and memo.hits == 0
    assert np.array_equal(second.X, fresh.X) and not np.array_equal(second.X, first.X)


def _move_first_node(text: str, dx: float) -> str:
    """The model text with the first <node>'s x moved by dx."""
    start = text.index("<node ")
    end = text.index("</node>", start)
    head, coords = text[start:end].split(">", 1)
    xyz = [float(v) for v in coords.split(",")]
    xyz[0] += dx
    return text[:start] + head + ">" + ",".join(repr(v) for v in xyz) + text[end:]


def test_a_deck_that_differs_outside_its_curves_is_read_in_full(study, tmp_path):
    deck = study.run(study.run_ids[0]).folder / "run.feb"
    other = study.run(study.run_ids[1]).folder / "run.feb"
    memo = DeckMemo()
    with _in(deck.parent):
        memo.read("run.feb")
    text = other.read_text().replace("<max_refs>15</max_refs>", "<max_refs>14</max_refs>")
    assert "<max_refs>14</max_refs>" in text
    changed = other.parent / "changed.feb"
    changed.write_text(text)
    try:
        with _in(other.parent):
            m = memo.read("changed.feb")
        assert memo.misses == 2 and m.steps[0].control.solver.max_refs == 14
        # a curve the model needs but the deck lacks is the full read's error, memoized or not
        no_curve = text.replace('<load_controller id="1"', '<load_controller id="99"', 1)
        changed.write_text(no_curve)
        for reader in (memo.read, read_feb):
            with _in(other.parent), pytest.raises(FebInputError, match="load curve 1 is not defined"):
                reader("changed.feb")
    finally:
        changed.unlink()
