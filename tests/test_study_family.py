"""The family strategy (issue 11): a study's runs solved together, checked against FEBio's path.

One small study on the DEV model (c02, 1.9k nodes) solved with ``strategy="family"``: the first run by the
per-run fast strategy from zero, each next one by a continuation from the nearest solved run. Each must
meet the deck's own convergence tests (read from its log) and match FEBio's path within 1e-5 · max |u|
(``study run --verify``, recorded in verify.json and shown by `study status`); a start state that is NaN
falls back to the per-run fast strategy and says so; a new worker rebuilds its solved runs from disk.
"""

from __future__ import annotations

import gzip
import json
import re

import numpy as np
import pytest
from _fixtures import dev_model, levels_csv

from tonguepipe.dispatch import RunSettings, run_study, solve_settings
from tonguepipe.dispatch.runner import RunTask, execute_run
from tonguepipe.dispatch.verify import verify_study
from tonguepipe.family import worker as family
from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study, load_study
from tonguepipe.studies.status import study_status

FAMILY = {"strategy": "family"}


def _family_study(tmp, name: str, rows: list[dict]):
    """(study, summary): ``rows`` on the DEV model, created and solved with the family strategy, 1 worker."""
    create_study(name, CreateSettings(DesignChoice("csv", csv_path=levels_csv(tmp / "d.csv", rows)),
                                      ModelSource(model_dir=dev_model(tmp / "model")), strategy="family"),
                 root=tmp / "runs")
    st = load_study(tmp / "runs" / name)
    family.forget_all()
    summary = run_study(st, RunSettings(solve=solve_settings(backend="bundled", strategy="family"), jobs=1))
    return st, summary


@pytest.fixture(scope="module")
def solved(tmp_path_factory):
    return _family_study(tmp_path_factory.mktemp("family"), "fam", [{"SL": 0.1}, {"SL": 0.15}, {"SL": 0.2}])


def _last_norms(log_gz) -> list[tuple[float, float]]:
    """(current, required) of the energy and displacement norms in the log's last iteration block."""
    text = gzip.open(log_gz, "rt").read()
    out = []
    for name in ("energy", "displacement"):
        cur, req = re.findall(rf"^\s+{name}\s+\S+\s+(\S+)\s+(\S+)", text, re.M)[-1]
        out.append((float(cur), float(req)))
    return out


def test_family_runs_meet_the_deck_tolerances_and_match_febios_path(solved):
    st, summary = solved
    assert summary.ok == 3 and st.strategy == "family"
    done = [st.run(r).read_done() for r in st.run_ids]
    # schedule: lowest level first, from zero; each next run continues from the nearest solved one
    assert [d["path"] for d in done] == ["fast", "family", "family"]
    assert done[0]["attempts"][0]["solve"]["start"] == "no solved run nearer than zero"
    for k in (1, 2):
        detail = done[k]["attempts"][0]["solve"]
        assert detail["start_from"] == st.run_ids[k - 1] and detail["distance"] == pytest.approx(0.05)
        assert detail["cache"]["mechanics_reused"] >= 1
    for d in done:
        for cur, req in _last_norms(st.run(d["run_id"]).folder / "run.log.gz"):
            assert cur <= req
    # the continuation takes fewer iterations than the run from zero
    assert done[2]["counters"][1] < done[0]["counters"][1]
    rec = verify_study(st, 2, jobs=1, seed=0)
    assert rec["n_verified"] == 2 and rec["passed"] and rec["max_rel_du"] <= 1e-5
    # the referee: both answers near the tight equilibrium, the accelerated one nearer than FEBio's path
    for r in rec["runs"]:
        assert r["equilibrium"]["counters"][3] >= 1 and r["rel_du_equilibrium"] <= 1e-6
        assert r["rel_du_equilibrium"] <= r["plain_rel_du_equilibrium"]
    assert json.loads(st.files.verify.read_text())["n_verified"] == 2
    text = study_status(st).text()
    assert "solved by: 2 family, 1 fast" in text and "2 run(s) re-solved along FEBio's path" in text


def test_a_new_worker_rebuilds_the_basis_from_the_runs_on_disk(solved):
    st, _ = solved
    family.forget_all()       # a killed worker's memory is gone; its runs are on disk
    rid = st.run_ids[1]
    rec = execute_run(RunTask(run_dir=str(st.run(rid).folder), run_id=rid, solve=solve_settings(strategy="family"),
                              seen=st.run(rid).done_stamp()))
    detail = rec["attempts"][0]["solve"]
    assert detail["loaded"] == 2 and detail["basis"] == 2      # the other two runs, read from disk
    assert rec["status"] == "ok" and rec["path"] == "family"
    assert detail["start_from"] in (st.run_ids[0], st.run_ids[2])


def test_a_bad_start_state_falls_back_to_the_per_run_solve_and_says_why(solved, monkeypatch):
    from tonguepipe.family.basis import SolvedRuns

    st, _ = solved

    def bad(self, c, exclude=None):
        return self.ids[0], np.full((len(self.U[0]) // 3, 3), np.nan), self.C[0]

    monkeypatch.setattr(SolvedRuns, "nearest", bad)
    rid = st.run_ids[2]
    rec = execute_run(RunTask(run_dir=str(st.run(rid).folder), run_id=rid, solve=solve_settings(strategy="family"),
                              seen=st.run(rid).done_stamp()))
    assert rec["status"] == "ok" and rec["path"] == "fast-fallback"
    assert "not finite" in rec["attempts"][0]["solve"]["correction_failed"]


def test_a_continuation_ramps_the_activations_from_the_start_state_and_refuses_other_loads():
    from _paths import dev_deck

    from tonguepipe.solver.fast import Continuation, FastAnalysis, continuation_problem
    from tonguepipe.solver.feb import read_feb
    from tonguepipe.solver.timestepper import activation

    model = read_feb(dev_deck("c02_sl"))
    assert continuation_problem(model) == ""
    lcs = {md.ascl_lc for md in model.materials.values() if md.active is not None}
    start = Continuation(u=np.zeros((model.n_nodes, 3)), curves={lc: 0.25 for lc in lcs})
    FastAnalysis(model, [], None, None, None, start=start)
    t_end = model.steps[0].control.time_steps * model.steps[0].control.step_size
    end = activation(model, t_end)
    mats = [model.materials[d.material] for d in model.domains]
    begin = [0.25 * md.ascl if md.active is not None else 0.0 for md in mats]
    model.ramp = (0.0, t_end, start.curves)    # as FastAnalysis._run_step sets it for the continuation
    assert activation(model, 0.0) == pytest.approx(begin)
    assert activation(model, t_end) == pytest.approx(end)
    assert activation(model, t_end / 2) == pytest.approx([(a + b) / 2 for a, b in zip(begin, end, strict=True)])
    model.ramp = None
    model.steps.append(model.steps[0])
    assert "2 analysis steps" in continuation_problem(model)


def test_an_inverting_guess_is_refused_before_any_solve():
    from _paths import dev_deck

    from tonguepipe.solver.api import check_guess
    from tonguepipe.solver.feb import read_feb

    model = read_feb(dev_deck("c02_sl"))
    u = np.zeros((model.n_nodes, 3))
    assert check_guess(model, u) == ""
    u[model.domains[0].conn[0, 0]] = 1e3      # one node thrown far through its elements
    assert "inverts" in check_guess(model, u)
    assert "3 values" in check_guess(model, np.zeros(3))


def test_the_run_to_continue_from_keeps_the_active_muscles_then_is_nearest():
    from tonguepipe.family.basis import SolvedRuns
    from tonguepipe.family.costs import SwitchCosts

    runs = SolvedRuns.__new__(SolvedRuns)       # the choice alone: coordinates and fields, no study folder
    runs.costs = SwitchCosts(3)
    runs.ids = ["a", "b", "c"]
    runs.C = np.array([[0.35, 0.0, 0.0], [0.175, 0.175, 0.0], [0.0, 0.175, 0.175]])
    runs.U = np.arange(9, dtype=np.float32).reshape(3, 3)
    # (0.175, 0.175, 0.175) is nearest to b and c (one control switches on) and farther from a (two)
    assert runs.nearest(np.array([0.175, 0.175, 0.175]))[0] == "b"
    # (0.35, 0.175, 0) keeps b's muscles (nearer, 0.175) and a's plus one: b
    assert runs.nearest(np.array([0.35, 0.175, 0.0]))[0] == "b"
    # (0.0, 0.35, 0.175): c keeps its muscles and is 0.175 away; b would switch two
    rid, u, c = runs.nearest(np.array([0.0, 0.35, 0.175]))
    assert rid == "c" and u.shape == (1, 3) and u.dtype == np.float64 and c.tolist() == [0.0, 0.175, 0.175]
    # a single muscle at a low level: as near to the unloaded state as to any run -> None (start from zero)
    assert runs.nearest(np.array([0.0, 0.0, 0.175])) is None
    # without a: b switches one muscle off and is nearer (0.247) than zero (0.35), which switches one on
    assert runs.nearest(np.array([0.35, 0.0, 0.0]), exclude="a")[0] == "b"


def test_a_verified_run_passes_near_febios_path_or_nearer_the_equilibrium_than_it():
    from tonguepipe.dispatch.verify import run_passes

    assert run_passes({"max_rel_du": 5e-6})
    assert not run_passes({"max_rel_du": 3e-5})                      # no referee: FEBio's path decides
    assert run_passes({"max_rel_du": 3e-5, "rel_du_equilibrium": 1e-7, "plain_rel_du_equilibrium": 3e-5})
    assert not run_passes({"max_rel_du": 3e-5, "rel_du_equilibrium": 2e-5, "plain_rel_du_equilibrium": 1e-5})
    assert not run_passes({"max_rel_du": None})


def test_past_its_bound_the_oldest_solved_run_makes_room():
    from tonguepipe.family.basis import SolvedRuns
    from tonguepipe.family.costs import SwitchCosts

    runs = SolvedRuns.__new__(SolvedRuns)
    runs._coords_of = {k: np.array([v]) for k, v in (("a", 0.1), ("b", 0.2), ("c", 0.3), ("d", 0.4))}
    runs.max_runs, runs.ids, runs.C, runs.U, runs.node_ids = 2, [], np.zeros((0, 1)), None, None
    runs._seen, runs._replaced, runs.costs = set(), 0, SwitchCosts(1)
    for k in "abcd":
        runs.add(k, np.full((1, 3), ord(k), dtype=float))
    assert sorted(runs.ids) == ["c", "d"] and len(runs.U) == 2
    assert runs.nearest(np.array([0.35]))[0] == "c"


def test_equally_near_starts_switch_on_the_control_that_has_been_cheapest_to_switch_on():
    from tonguepipe.family.basis import SolvedRuns
    from tonguepipe.family.costs import SwitchCosts

    runs = SolvedRuns.__new__(SolvedRuns)
    runs.ids = ["g", "s"]                        # D1-like: (0.35, 0.35, 0) from GG alone or from SL alone
    runs.C = np.array([[0.35, 0.0, 0.0], [0.0, 0.35, 0.0]])
    runs.U = np.zeros((2, 3), dtype=np.float32)
    runs.costs = SwitchCosts(3)
    target = np.array([0.35, 0.35, 0.0])
    assert runs.nearest(target)[0] == "g"        # nothing measured yet: the first of the tied starts
    runs.costs.note(np.array([False, True, False]), 250.0)     # switching SL on was expensive ...
    runs.costs.note(np.array([True, False, False]), 60.0)      # ... GG on cheap: start from SL, switch GG on
    assert runs.nearest(target)[0] == "s"
    runs.costs.note(np.array([True, True, False]), 1.0)        # a run that switched two on says nothing
    assert runs.costs.count.tolist() == [1, 1, 0]
    # a nearer start still wins over a cheaper switch (costs break ties only): to (0.35, 0.175, 0) both
    # switch one control on, g (switching SL on, 250 s) is 0.175 away and s (GG on, 60 s) 0.35
    runs.ids, runs.C = ["g", "s"], np.array([[0.35, 0.0, 0.0], [0.0, 0.175, 0.0]])
    assert runs.nearest(np.array([0.35, 0.175, 0.0]))[0] == "g"
    # a control never seen switched on counts as the median of the others
    assert runs.costs.estimate(np.array([False, False, True])) == pytest.approx(155.0)


def test_a_worker_learns_the_switch_costs_from_the_done_records_on_disk(solved):
    from tonguepipe.family.basis import SolvedRuns

    st, _ = solved
    runs = SolvedRuns(st.folder)
    runs.refresh()
    # the three runs are SL alone; the first was solved from zero (SL switched on), the others continued
    # from a run with SL on (nothing switched on): one cost is known, SL's, the first run's wall time
    sl = list(st.controls).index("SL")
    assert runs.costs.count[sl] == 1 and runs.costs.count.sum() == 1
    assert runs.costs.total[sl] == pytest.approx(st.run(st.run_ids[0]).read_done()["wall_time"])
    runs.refresh()                               # a second refresh counts nothing twice
    assert runs.costs.count.sum() == 1


def test_the_rest_posture_is_taken_as_it_stands_and_left_out_of_the_verification(tmp_path):
    from tonguepipe.dispatch.verify import candidates
    from tonguepipe.studies.archive import load_final

    st, summary = _family_study(tmp_path, "rest", [{"SL": 0.0}, {"SL": 0.1}])
    assert summary.ok == 2
    rest, sl = (st.run(rid).read_done() for rid in st.run_ids)
    assert rest["path"] != "exact" and rest["counters"][1] == 0          # no update: no force acting
    assert np.abs(load_final(st.run(st.run_ids[0]).final)["displacements"]).max() == 0.0
    assert candidates(st) == [st.run_ids[1]] and sl["counters"][1] > 0
