"""A run's answer does not depend on which runs were solved before it (issue 24).

The family strategy starts each run from the nearest solved run, so the same run gets a different start
in a different schedule. Its answer is the deck's own converged solution either way: solved on the DEV
model (c02, 1.9k nodes) from zero, from one neighbour and from another, the three answers agree to
1e-6 of max |u|, and a worker that has solved other runs first gives the answer a fresh worker gives.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
from _fixtures import dev_model, levels_csv

from tonguepipe.deck.run import activation_curve_values
from tonguepipe.dispatch import RunSelection, RunSettings, run_study, solve_settings
from tonguepipe.family import worker as family
from tonguepipe.layout.model import ModelDir
from tonguepipe.solver.api import SolveOptions, solve
from tonguepipe.solver.fast import Continuation, FastOptions
from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study, load_study
from tonguepipe.studies.archive import load_final

ROWS = [{"SL": 0.15}, {"SL": 0.3}, {"SL": 0.2, "VR": 0.15}, {"SL": 0.3, "VR": 0.1}]
TARGET = 3      # SL 0.3 + VR 0.1: one neighbour keeps VR off (run 1), one has it on (run 2)


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("schedule")
    model = dev_model(tmp / "model")
    create_study("sched", CreateSettings(DesignChoice("csv", csv_path=levels_csv(tmp / "d.csv", ROWS)),
                                         ModelSource(model_dir=model), strategy="family"), root=tmp / "runs")
    return load_study(tmp / "runs" / "sched"), ModelDir.read(model)


def _solve(deck: Path, start=None) -> np.ndarray:
    old = os.getcwd()
    os.chdir(deck.parent)
    try:
        opts = SolveOptions(strategy="fast", start=start, fast=FastOptions(steps=2, max_cuts=3) if start else None,
                            fallback=start is None)
        res = solve(deck.name, log=None, options=opts)
    finally:
        os.chdir(old)
    assert res.ok, res.message
    return res.displacements


def test_the_same_run_from_different_starts_agrees_to_1e_6(study):
    st, model = study
    decks = [st.run(r).folder / "run.feb" for r in st.run_ids]
    solved = {k: _solve(decks[k]) for k in (1, 2)}
    answers = [_solve(decks[TARGET])]                 # from zero (the per-run fast strategy)
    for k in (1, 2):                                  # continued from either neighbour
        levels = {c: float(v) for c, v in zip(st.controls, st.activations[k], strict=True)}
        start = Continuation(u=solved[k], curves=activation_curve_values(model, levels))
        answers.append(_solve(decks[TARGET], start))
    scale = np.abs(answers[0]).max()
    assert scale > 0.1                                 # the run really deforms (mm)
    for other in answers[1:]:
        assert np.abs(other - answers[0]).max() <= 1e-6 * scale
    assert np.abs(answers[1] - answers[2]).max() <= 1e-6 * scale


def test_a_study_solved_in_another_order_stores_the_same_answers(study, tmp_path):
    st, _ = study
    family.forget_all()
    run_study(st, RunSettings(solve=solve_settings(backend="bundled", strategy="family"), jobs=1))
    first = {r: load_final(st.run(r).final)["displacements"] for r in st.run_ids}
    # the same study again with only the target run redone, after a worker solved the others in reverse
    family.forget_all()
    for r in reversed(st.run_ids):
        run_study(st, RunSettings(solve=solve_settings(backend="bundled", strategy="family"), runs=RunSelection(run_ids=tuple([r]), force=True), jobs=1))
    scale = max(np.abs(u).max() for u in first.values())
    for r in st.run_ids:
        again = load_final(st.run(r).final)["displacements"]
        assert np.abs(again - first[r]).max() <= 1e-6 * scale
