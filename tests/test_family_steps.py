"""The family strategy's load steps (issue 24): one load step where the continuation keeps the active set.

``FamilyOptions.steps_kept`` (``StrategySettings.steps_kept``, ``bench_study_family.py --steps-kept``) sets
the load steps of a continuation that switches no control on or off; one that switches keeps ``steps``.
On the DEV model (c02, 1.9k nodes) a study run with ``steps_kept=1`` solves the kept-set run in one load step,
the switching run in two, and both answers agree with the same runs solved from zero to 1e-6 of max |u|.
"""

from __future__ import annotations

import os
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from _fixtures import dev_model, levels_csv

from tonguepipe.backends.settings import StrategySettings
from tonguepipe.dispatch import RunSettings, run_study, solve_settings
from tonguepipe.errors import UsageError
from tonguepipe.family import worker as family
from tonguepipe.family.plan import FamilyOptions, load_steps
from tonguepipe.solver.api import SolveOptions, solve
from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study, load_study
from tonguepipe.studies.archive import load_final

ROWS = [{"SL": 0.15}, {"SL": 0.3}, {"SL": 0.3, "VR": 0.1}]


def test_the_kept_set_takes_steps_kept_and_a_switch_takes_steps():
    opts = FamilyOptions(steps=2, steps_kept=1)
    assert load_steps(np.array([0.3, 0.0]), np.array([0.15, 0.0]), opts) == 1      # SL raised
    assert load_steps(np.array([0.3, 0.1]), np.array([0.3, 0.0]), opts) == 2       # VR switched on
    assert load_steps(np.array([0.3, 0.0]), np.array([0.3, 0.1]), opts) == 2       # VR switched off
    assert load_steps(np.array([0.3, 0.0]), np.array([0.15, 0.0]), FamilyOptions(steps=3)) == 3   # None: steps
    with pytest.raises(UsageError, match="steps_kept 0"):
        StrategySettings("family", steps_kept=0)


def _from_zero(deck: Path) -> np.ndarray:
    old = os.getcwd()
    os.chdir(deck.parent)
    try:
        res = solve(deck.name, log=None, options=SolveOptions(strategy="fast"))
    finally:
        os.chdir(old)
    assert res.ok, res.message
    return res.displacements


def test_one_load_step_where_the_set_is_kept_gives_the_runs_own_answer(tmp_path):
    model = dev_model(tmp_path / "model")
    create_study("steps", CreateSettings(DesignChoice("csv", csv_path=levels_csv(tmp_path / "d.csv", ROWS)),
                                         ModelSource(model_dir=model), strategy="family"), root=tmp_path / "runs")
    st = load_study(tmp_path / "runs" / "steps")
    family.forget_all()
    settings = solve_settings(backend="bundled", strategy="family")
    settings = replace(settings, strategy=replace(settings.strategy, steps_kept=1))
    run_study(st, RunSettings(solve=settings, jobs=1))
    family.forget_all()
    done = [st.run(r).read_done() for r in st.run_ids]
    assert [d["status"] for d in done] == ["ok"] * 3
    solve1, solve2 = (d["attempts"][0]["solve"] for d in done[1:])
    assert solve1["start_from"] == st.run_ids[0] and solve1["steps"] == 1 and done[1]["counters"][0] == 1
    assert solve2["start_from"] == st.run_ids[1] and "steps" not in solve2 and done[2]["counters"][0] == 2
    for k in (1, 2):
        ref = _from_zero(st.run(st.run_ids[k]).folder / "run.feb")
        got = load_final(st.run(st.run_ids[k]).final)["displacements"]
        assert np.abs(ref).max() > 0.1
        assert np.abs(got - ref).max() <= 1e-6 * np.abs(ref).max()
