"""Feedback for long work: progress lines outside a terminal, what Ctrl-C says, estimates in sensible units."""

from __future__ import annotations

import re
import time

import pytest
from _fixtures import dev_model, fake_febio, levels_csv

from tonguepipe.cli import main
from tonguepipe.cli.study import _Lines
from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study
from tonguepipe.studies.create import duration_text


@pytest.mark.parametrize("seconds, text", [(0, "0.0 s"), (4.2, "4.2 s"), (45, "45 s"), (59.4, "59 s"), (90, "2 min"),
                                           (1800, "30 min"), (3600 * 3.2, "3.2 h"), (3600 * 47, "47.0 h"),
                                           (86400 * 4.5, "4.5 days")])
def test_durations_read_in_their_unit(seconds, text):
    assert duration_text(seconds) == text


def test_lines_every_few_percent_with_done_failed_rate_and_time_left():
    out = []
    lines = _Lines(40, every_s=3600, fraction=0.05, write=out.append)  # a line every 2 runs; no timer line
    lines.start()
    try:
        for i in range(5):
            lines.advance({"status": "failed" if i == 1 else "ok"})
    finally:
        lines.stop()
    assert out[0] == "runs: 0/40 to do"
    assert [re.match(r"runs: (\d+)/40 done \((\d+) failed\)", x).groups() for x in out[1:]] == [("2", "1"), ("4", "1")]
    assert re.search(r", [\d.]+ runs/(s|min|h), about [\d.]+ (s|min|h|days) left$", out[-1])


def test_lines_keep_coming_while_no_run_finishes():
    out = []
    lines = _Lines(10, every_s=0.05, write=out.append)
    lines.start()
    time.sleep(0.4)
    lines.stop()
    n = len(out)
    assert n >= 4 and all(x.endswith("time left unknown until a run finishes") for x in out[1:])
    time.sleep(0.15)
    assert len(out) == n  # stopped means stopped


@pytest.fixture
def study(tmp_path):
    rows = [{"SL": 0.35}, {"GG": 0.35}, {"SL": 0.175}]
    create_study("p", CreateSettings(DesignChoice("csv", csv_path=levels_csv(tmp_path / "d.csv", rows)),
                                     ModelSource(model_dir=dev_model(tmp_path / "m"))),
                 root=tmp_path / "runs")
    return tmp_path / "runs" / "p"


def test_study_run_outside_a_terminal_prints_progress_lines(study, tmp_path, capsys):
    exe = fake_febio(tmp_path / "bin")
    code = main(["study", "run", str(study), "--backend", "febio", "--febio", str(exe), "--jobs", "1"])
    err = capsys.readouterr().err  # captured: not a terminal, as under sbatch or nohup
    assert code == 0
    done = re.findall(r"^runs: (\d)/3 done \(0 failed\), .* elapsed, .* runs/(?:s|min|h), (?:about .* left|done)$",
                      err, re.M)
    assert done == ["1", "2", "3"]


def test_ctrl_c_says_what_finished_and_how_to_resume(study, monkeypatch, capsys):
    import tonguepipe.dispatch.plan as dispatch

    def interrupted_run(st, settings, *, on_start, on_result):   # the dispatch that workflow.run calls
        on_start(3)
        on_result({"status": "ok"})
        on_result({"status": "failed"})
        raise KeyboardInterrupt

    monkeypatch.setattr(dispatch, "dispatch_runs", interrupted_run)
    code = main(["study", "run", str(study), "--quiet"])
    err = capsys.readouterr().err
    assert code == 130 and err.count("\n") == 1
    assert err.startswith("error: interrupted: 2 of 3 runs finished before it (1 ok, 1 failed) and are kept; "
                          f"results.h5 is up to date with them; resume with `tonguepipe study run {study}`")
    assert (study / "results.h5").is_file()  # harvested after the interrupt


def test_status_says_where_the_store_differs_from_the_run_folders(study, tmp_path, capsys):
    """After an interrupt: a finished run not yet harvested, and a run being redone (its done.json removed, as a
    forced rerun does first) whose earlier row the store keeps, are both named, with the command for each."""
    from tonguepipe.harvest import harvest_study
    from tonguepipe.studies import load_study
    from tonguepipe.studies.status import study_status

    exe = fake_febio(tmp_path / "bin")
    assert main(["study", "run", str(study), "--backend", "febio", "--febio", str(exe), "--jobs", "1", "-q"]) == 0
    st = load_study(study)
    assert study_status(st).store_differs == {}                   # all harvested: they agree
    first, second = (st.run(r) for r in st.run_ids[:2])
    first.done.unlink()                                            # being redone
    second.done.write_text(second.done.read_text() + "\n")        # finished anew, not harvested
    s = study_status(st)
    assert s.store_differs == {"unharvested": 1, "rerun": 1} and s.counts["pending"] == 1
    text = s.text()
    assert f"1 finished run is not in results.h5 yet: tonguepipe harvest {study}" in text
    assert "1 run is being redone: results.h5 keeps its earlier result" in text
    harvest_study(study)
    assert study_status(st).store_differs == {"rerun": 1}
