"""Scripting conventions of `tonguepipe` (docs/cli.md): --version, completion, exit codes (0 ok, 1 input
or data error, 2 usage, 3 finished but runs failed), one-line usage errors, --json, choice lists,
validation before progress, a closed output pipe; and `tonguepipe-solve` as a drop-in for febio4."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
from _fixtures import dev_model, fake_febio, levels_csv
from _paths import dev_deck

from tonguepipe import __version__
from tonguepipe.cli import main
from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study, load_study, read_done

BIN = Path(sys.executable).parent
ROWS = [{"SL": 0.35}, {"GG": 0.35}, {"TV": 0.35, "VR": 0.35}, {"SL": 0.175}]


@pytest.fixture
def study4(tmp_path, monkeypatch):
    """4 runs on the DEV model with the FEBio test double: one of them crashes."""
    monkeypatch.setenv("TONGUEPIPE_FEBIO", str(fake_febio(tmp_path / "bin")))
    create_study("s", CreateSettings(DesignChoice("csv", csv_path=levels_csv(tmp_path / "d.csv", ROWS)),
                                     ModelSource(model_dir=dev_model(tmp_path / "model"))),
                 root=tmp_path / "runs")
    return load_study(tmp_path / "runs" / "s")


def _run(capsys, *argv):
    code = main([str(a) for a in argv])
    out = capsys.readouterr()
    return code, out.out, out.err


# --------------------------------------------------------------------------------------- tonguepipe


def test_version_and_completion():
    proc = subprocess.run([BIN / "tonguepipe", "--version"], capture_output=True, text=True)
    assert proc.returncode == 0 and proc.stdout.strip() == f"tonguepipe {__version__}"
    env = {**os.environ, "_TONGUEPIPE_COMPLETE": "complete_bash", "COMP_WORDS": "tonguepipe study run x --target ",
           "COMP_CWORD": "5"}
    proc = subprocess.run([BIN / "tonguepipe"], env=env, capture_output=True, text=True)
    assert proc.returncode == 0 and proc.stdout.split() == ["local", "dask", "slurm"]
    assert "--install-completion" in subprocess.run([BIN / "tonguepipe", "--help"], capture_output=True,
                                                    text=True).stdout


@pytest.mark.parametrize("argv, says", [
    (["study", "run", "s", "--target", "foo"], "'foo' is not one of 'local', 'dask', 'slurm'"),
    (["study", "run"], "Missing argument"),
    (["study", "create", "s", "--design", "D9"], "--design"),
    (["study", "run", "s", "--no-such-flag"], "No such option"),
    (["analyse", "hull", "s", "--method", "simplex"], "'simplex' is not one of"),
    (["assign", "--scheme", "nosuch"], "neither a built-in scheme"),
    (["mesh", "build", "--anatomy", ".", "--out", "x"], "exactly one of --nodes N or --edge MM"),
])
def test_usage_errors_are_one_error_line_and_exit_2(capsys, argv, says):
    code, out, err = _run(capsys, *argv)
    assert code == 2 and err.startswith("error: ") and says in err and err.count("\n") == 1, err
    assert "Usage:" not in err and "╭" not in err and out == ""


def test_option_values_checked_before_anything_runs_are_usage_errors(study4, capsys):
    for argv, says in [(["--timeout", "-1"], "--timeout -1: must be a positive"),
                       (["--target", "dask", "--scheduler", "not a url"], "not a Dask scheduler address"),
                       (["--scheduler", "tcp://h:1"], "--scheduler goes with --target dask"),
                       (["--cluster", "slurm"], "--cluster slurm goes with --target dask"),
                       (["--target", "slurm", "--time", "soon"], "--time 'soon'"),
                       (["--target", "slurm", "--mem", "lots"], "--mem 'lots'"),
                       (["--target", "slurm", "--sbatch-opt", "qos=long"], "expected an sbatch option"),
                       (["--target", "slurm", "--sbatch-opt", "--array=1-9"], "sets --array itself"),
                       (["--target", "slurm", "--partition", "a\nb"], "control characters")]:
        code, out, err = _run(capsys, "study", "run", study4.folder, "--backend", "febio", *argv)
        assert code == 2 and err.startswith("error: ") and says in err and err.count("\n") == 1, (argv, err)
    assert all(read_done(study4.run_dir(r)) is None for r in study4.run_ids)  # nothing ran


def test_input_errors_exit_1_and_failed_runs_exit_3(study4, capsys, monkeypatch):
    code, out, err = _run(capsys, "study", "status", study4.folder.parent / "nosuch")
    assert code == 1 and err.startswith("error: ") and "no study here" in err
    code, out, err = _run(capsys, "study", "run", study4.folder, "--backend", "febio", "-q")
    assert code == 3 and err.strip().startswith("error: 1 of 4 runs failed") and err.count("\n") == 1
    assert "failed" in out  # the failing run is listed, even with -q
    code, out, err = _run(capsys, "study", "run", study4.folder, "--backend", "febio", "-q")
    assert code == 3  # still failed on the retry
    monkeypatch.setenv("PATH", "/nonexistent")
    monkeypatch.setenv("TONGUEPIPE_FEBIO", "/nonexistent/febio4")
    code, out, err = _run(capsys, "study", "run", study4.folder, "--backend", "febio", "--force")
    assert code == 1 and err.startswith("error: FEBio binary") and err.count("\n") == 1  # before any bar


def test_progress_is_drawn_only_after_validation_and_only_on_a_terminal(study4, capsys, monkeypatch):
    monkeypatch.setenv("FORCE_COLOR", "1")  # rich: act as a terminal
    monkeypatch.setenv("TONGUEPIPE_FEBIO", "/nonexistent/febio4")
    code, out, err = _run(capsys, "study", "run", study4.folder, "--backend", "febio")
    assert code == 1 and err.count("\n") == 1 and "runs" not in err.split("error:")[0]
    monkeypatch.setenv("TONGUEPIPE_FEBIO", str(fake_febio(study4.folder.parent / "bin2")))
    code, out, err = _run(capsys, "study", "run", study4.folder, "--backend", "febio", "--jobs", "1")
    assert code == 3 and "failed 1" in err and "4/4" in err  # the bar, on stderr
    monkeypatch.delenv("FORCE_COLOR")
    code, out, err = _run(capsys, "study", "run", study4.folder, "--backend", "febio", "--force", "--jobs", "1")
    assert code == 3 and "━" not in err  # not a terminal: no bar, but plain progress lines (batch logs)
    assert re.search(r"^runs: 4/4 done \(1 failed\), .* elapsed, .*, done$", err, re.M)


def test_json_outputs(study4, capsys):
    code, out, err = _run(capsys, "study", "create", "t", "--design", "csv", "--csv",
                          levels_csv(study4.folder.parent / "t.csv", ROWS), "--model", study4.model_dir, "--dry-run",
                          "--json")
    doc = json.loads(out)
    assert code == 0 and doc["runs"] == 4 and doc["nodes"] == 1886 and not doc["created"]
    assert doc["seconds_per_run"] > 0 and doc["memory_per_run_mb"] > 250
    code, out, err = _run(capsys, "study", "run", study4.folder, "--backend", "febio", "--json")
    doc = json.loads(out)
    assert code == 3 and (doc["ok"], doc["failed"]) == (3, 1) and doc["store"]["ok"] == 3
    code, out, err = _run(capsys, "study", "status", study4.folder, "--json")
    doc = json.loads(out)
    assert code == 0 and doc["counts"] == {"ok": 3, "failed": 1, "pending": 0} and doc["slurm"] is None
    assert doc["failures"][0]["run_id"] == study4.run_ids[2] and "signal 11" in doc["failures"][0]["reason"]
    code, out, err = _run(capsys, "harvest", study4.folder, "--json")
    assert code == 0 and json.loads(out)["ok"] == 3
    code, out, err = _run(capsys, "study", "run", study4.folder, "--target", "slurm", "--no-submit", "--json")
    doc = json.loads(out)
    assert code == 0 and doc["selected"] == 1 and doc["resources"]["time_from"] == "estimate"


def test_choice_lists_match_the_library_registries():
    from tonguepipe.analysis import hull
    from tonguepipe.assign.schemes import builtin_schemes
    from tonguepipe.backends import BACKENDS
    from tonguepipe.cli import choices
    from tonguepipe.dispatch import TARGETS
    from tonguepipe.dispatch.dask_cluster import CLUSTERS
    from tonguepipe.family import STRATEGIES
    from tonguepipe.studies import DESIGNS

    assert [m.value for m in choices.Target] == list(TARGETS)
    assert [m.value for m in choices.Backend] == list(BACKENDS)
    assert [m.value for m in choices.Strategy] == list(STRATEGIES)
    assert [m.value for m in choices.Cluster] == list(CLUSTERS)
    assert [m.value for m in choices.Design] == [*DESIGNS, "csv"]
    assert [m.value for m in choices.HullMethod] == ["auto", "lp", "facets"]
    assert "method: \"lp\", \"facets\" or \"auto\"" in hull.in_hull.__doc__
    assert choices.builtin_schemes() == builtin_schemes()


def test_a_closed_output_pipe_ends_quietly(study4):
    proc = subprocess.run(f"'{BIN / 'tonguepipe'}' study status '{study4.folder}' --json | head -c 1",
                          shell=True, capture_output=True, text=True)
    assert proc.stdout == "{" and "Traceback" not in proc.stderr and "BrokenPipe" not in proc.stderr


# --------------------------------------------------------------------------------- tonguepipe-solve


@pytest.fixture
def deck(tmp_path):
    import shutil

    shutil.copy(dev_deck("c02_sl"), tmp_path / "deck.feb")
    return tmp_path / "deck.feb"


def _solve(*argv, cwd=None, **kw):
    return subprocess.run([BIN / "tonguepipe-solve", *map(str, argv)], capture_output=True, text=True, cwd=cwd,
                          **kw)


def test_solve_version_info_norun_and_usage_errors(tmp_path):
    for flag in ("-version", "--version"):
        p = _solve(flag)
        assert p.returncode == 0 and p.stdout.startswith(f"tonguepipe-solve {__version__}")
    p = subprocess.run(f"'{BIN / 'tonguepipe-solve'}' -h | head -1", shell=True, capture_output=True, text=True)
    assert p.stdout.startswith("usage: tonguepipe-solve") and "Traceback" not in p.stderr
    p = _solve("-info", tmp_path / "info.txt", "-norun")
    assert p.returncode == 0 and "FEBio 4.11" in (tmp_path / "info.txt").read_text()
    for argv, says in [(["-foo"], "unknown option -foo"), (["-task=optimize", "x.feb"], "not supported"),
                       (["-s", "ctrl.feb"], "optimize"), (["-i"], "needs a value"), ([], "no input file"),
                       (["-i", "x.feb", "-time_limit", "0"], "positive")]:
        p = _solve(*argv)
        assert p.returncode == 2 and p.stderr.startswith("error: ") and says in p.stderr, (argv, p.stderr)
        assert p.stderr.count("\n") == 1 and "usage:" not in p.stderr


FEBIO_FLAGS = ["-nosplash", "-noconfig", "-config", "febio.xml", "-noappend", "-task=solve", "-g", "-break", "3",
               "-dump_stride=2"]


def test_solve_accepts_febio_flags_and_names_the_ignored_ones_once(deck):
    p = _solve("-i", deck, *FEBIO_FLAGS, "-norun")
    assert p.returncode == 0, p.stderr
    assert p.stderr.count("\n") == 1 and "ignoring" in p.stderr
    assert all(f in p.stderr for f in ("-noconfig", "-config febio.xml", "-noappend", "-g", "-break 3"))
    assert _solve("-i", deck, "-silent", *FEBIO_FLAGS, "-norun").stderr == ""  # -silent: not even the note


@pytest.mark.slow
def test_solve_runs_with_febio_flags_and_no_log(deck):
    p = _solve("-i", deck, "-o", deck.with_suffix(".log"), *FEBIO_FLAGS, cwd=deck.parent)
    assert p.returncode == 0, p.stderr
    assert "N O R M A L   T E R M I N A T I O N" in deck.with_suffix(".log").read_text()
    assert "tonguepipe-solve: FEBio-compatible solver" not in p.stdout  # -nosplash
    deck.with_suffix(".log").unlink()
    p = _solve("-i", deck, "-no_log", "-silent", cwd=deck.parent)
    assert p.returncode == 0 and p.stderr == "" and p.stdout == ""
    assert not deck.with_suffix(".log").exists()  # -no_log


def test_solve_refuses_a_directory_as_log_before_solving(deck):
    (deck.parent / "logs").mkdir()
    p = _solve("-i", deck, "-o", deck.parent / "logs", "-silent")
    assert p.returncode == 1 and p.stderr.startswith("error: -o") and "is a directory" in p.stderr
    assert list((deck.parent / "logs").iterdir()) == [] and not list(deck.parent.glob(".*tmp"))


def test_solve_wall_time_limit_ends_the_log_with_error_termination(deck):
    # 0.3 s: well below c02's solve (~1.5 s on an idle machine with today's solver), so the limit always rings
    p = _solve("-i", deck, "-o", "t.log", "-time_limit", "0.3", cwd=deck.parent)
    assert p.returncode == 1 and "wall-time limit of 0.3 s reached" in p.stderr
    log = deck.parent / "t.log"
    if log.exists():  # the limit rang during the solve (on a loaded machine it may ring while the deck is read)
        text = log.read_text()
        assert "Stopped: wall-time limit" in text and text.rstrip().endswith("E R R O R   T E R M I N A T I O N")
    assert not list(deck.parent.glob(".t.log.*"))  # no temporary log left either way


@pytest.mark.slow
def test_solve_piped_into_head_ends_the_echo_not_the_run(deck):
    p = subprocess.run(f"'{BIN / 'tonguepipe-solve'}' -i deck.feb -o h.log | head -2; echo \"rc=${{PIPESTATUS[0]}}\"",
                       shell=True, executable="/bin/bash", cwd=deck.parent, capture_output=True, text=True)
    assert p.stdout.splitlines()[-1] == "rc=0" and len(p.stdout.splitlines()) == 3
    assert "Traceback" not in p.stderr and "BrokenPipe" not in p.stderr, p.stderr
    assert "N O R M A L   T E R M I N A T I O N" in (deck.parent / "h.log").read_text()  # the log is whole
