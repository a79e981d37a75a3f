"""The bundled backend (tonguepipe.solver) behind the same interface: in-process, subprocess, timeouts."""

from __future__ import annotations

import numpy as np
import pytest
from _fixtures import dev_model, levels_csv

from tonguepipe.backends import get_backend
from tonguepipe.dispatch import RunSettings, run_study, solve_settings
from tonguepipe.dispatch.runner import RunTask, execute_run
from tonguepipe.errors import DispatchError
from tonguepipe.store import open_results
from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study, load_study, read_done


def _study(tmp_path, rows):
    model = dev_model(tmp_path / "model")
    create_study("b", CreateSettings(DesignChoice("csv", csv_path=levels_csv(tmp_path / "d.csv", rows)),
                                     ModelSource(model_dir=model)), root=tmp_path / "runs")
    return load_study(tmp_path / "runs" / "b")


def test_an_unreadable_deck_is_a_failed_run_with_the_solver_message(tmp_path):
    run = tmp_path / "r"
    run.mkdir()
    (run / "run.feb").write_text("<febio_spec version='4.0'><Control>")
    done = execute_run(RunTask(run_dir=str(run), run_id="x"))
    assert done["status"] == "failed" and done["reason"].startswith("auto: ")
    assert read_done(run)["status"] == "failed"


def test_subprocess_mode_timeout_kills_the_solver(tmp_path):
    st = _study(tmp_path, [{"SL": 0.35}])
    run = st.run_dir(st.run_ids[0])
    sr = get_backend("bundled", mode="subprocess").run(run / "run.feb", log=run / "run.log", timeout=1.0)
    assert sr.timed_out


def test_in_process_timeout_stops_the_run(tmp_path):
    st = _study(tmp_path, [{"SL": 0.35}])
    s = run_study(st, RunSettings(solve=solve_settings(backend="bundled", timeout=1.0), jobs=1))
    assert s.failed == 1 and s.failures[st.run_ids[0]] == "auto: timeout; fixed: timeout"


def test_unknown_backend_is_refused():
    with pytest.raises(DispatchError, match="unknown backend"):
        get_backend("abaqus")


@pytest.mark.slow
def test_bundled_solver_reproduces_febio_on_the_dev_deck(tmp_path):
    st = _study(tmp_path, [{"SL": 0.35}])
    s = run_study(st, RunSettings(solve=solve_settings(backend="bundled"), jobs=1))
    assert s.ok == 1
    from tonguepipe.harvest import harvest_study

    harvest_study(st.folder)
    with open_results(st.folder) as r:
        tip = r.displacements(nodes=[130])[0, 0]
        np.testing.assert_array_equal(r.counters[0], [11, 82, 98, 13])
    np.testing.assert_allclose(tip, [0.0698939904731, -5.49573106099, 9.1800422046], atol=1e-4)
