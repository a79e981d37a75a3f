"""Run options as one settings object, checked once (issue 28 item 2), and `study run` as a library function
that locks, dispatches, verifies, harvests and returns its exit status (item 3)."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest
from _fixtures import dev_model, fake_febio, levels_csv

from tonguepipe.backends.settings import SolveSettings, StrategySettings
from tonguepipe.dispatch import RunSelection, RunSettings, TargetSettings, solve_settings
from tonguepipe.errors import RunsFailed, UsageError
from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study, load_study
from tonguepipe.workflow import StudyRun, run

PACKAGE = Path(__file__).resolve().parents[1] / "tonguepipe"


@pytest.mark.parametrize("make, words", [
    (lambda: RunSettings(jobs=0), "--jobs 0"),
    (lambda: SolveSettings(timeout=-1.0), "--timeout -1"),
    (lambda: SolveSettings(timeout=float("nan")), "--timeout nan"),
    (lambda: SolveSettings(threads=0), "--threads 0"),
    (lambda: SolveSettings(backend="abaqus"), "unknown backend 'abaqus'"),
    (lambda: SolveSettings(backend="febio", strategy=StrategySettings("family")), "needs the bundled solver"),
    (lambda: StrategySettings("quick"), "unknown strategy 'quick'"),
    (lambda: StrategySettings("family", predictor="oracle"), "unknown predictor 'oracle'"),
    (lambda: TargetSettings("cloud"), "unknown target 'cloud'"),
    (lambda: TargetSettings("local", cluster="slurm"), "--cluster slurm goes with --target dask"),
    (lambda: TargetSettings("local", scheduler="tcp://head:8786"), "--scheduler goes with --target dask"),
    (lambda: RunSelection(slice_="5/2"), "--slice '5/2'"),
    (lambda: RunSelection(slice_=(0, 2), new_model=True), "--new-model redoes the whole study"),
])
def test_a_bad_option_is_one_usage_error_when_the_settings_are_made(make, words):
    with pytest.raises(UsageError, match=None) as exc:
        make()
    assert words in str(exc.value)


def test_settings_are_frozen_and_the_strategy_is_replaced_whole():
    s = RunSettings(solve=solve_settings(strategy="fast"), runs=RunSelection(slice_="1/4", run_ids=["a"]))
    assert s.runs.slice_ == (1, 4) and s.runs.run_ids == ("a",) and not s.runs.whole
    with pytest.raises(AttributeError):
        s.jobs = 3  # type: ignore[misc]
    f = s.with_strategy("family")
    assert (s.strategy, f.strategy, f.solve.threads) == ("fast", "family", 1)
    with pytest.raises(UsageError):
        RunSettings(solve=solve_settings(backend="febio")).with_strategy("fast")


def _params(fn: ast.FunctionDef) -> int:
    a = fn.args
    n = len(a.posonlyargs) + len(a.args) + len(a.kwonlyargs) + (a.vararg is not None) + (a.kwarg is not None)
    return n - (bool(a.args) and a.args[0].arg in ("self", "cls"))


def _exempt(node: ast.FunctionDef) -> bool:
    """A typer command or callback (its options are the command line's), or a numba kernel (@njit, @jit,
    @numba.*: its arguments are arrays passed as they are, a record type would not compile)."""
    for d in node.decorator_list:
        f = d.func if isinstance(d, ast.Call) else d
        name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", "")
        if name in ("command", "callback", "njit", "jit"):
            return True
        if isinstance(f, ast.Attribute) and getattr(f.value, "id", "") == "numba":
            return True
    return False


def test_no_public_function_takes_more_than_ten_parameters():
    """Issue 28: outside the CLI command functions and the numba kernels, options travel as settings objects
    (frozen, checked once), not as long keyword lists; the solver package too (its Newton solver and
    integration points take frozen groups: newton.Departures, materials.base.Placement/StepContext)."""
    wide = []
    for f in sorted(PACKAGE.rglob("*.py")):
        for node in ast.walk(ast.parse(f.read_text())):
            if not isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                continue
            public = not node.name.startswith("_") or (node.name.startswith("__") and node.name.endswith("__"))
            if public and _params(node) > 10 and not _exempt(node):
                wide.append(f"{f.relative_to(PACKAGE)}:{node.lineno} {node.name} ({_params(node)})")
    assert wide == []


@pytest.fixture
def study3(tmp_path, monkeypatch):
    """A 3-run study on the DEV model, solved by the FEBio test double: ok, ok, crash."""
    monkeypatch.setenv("TONGUEPIPE_FEBIO", str(fake_febio(tmp_path / "bin")))
    rows = [{"SL": 0.35}, {"GG": 0.35}, {"TV": 0.35, "VR": 0.35}]
    create_study("s", CreateSettings(DesignChoice("csv", csv_path=levels_csv(tmp_path / "d.csv", rows)),
                                     ModelSource(model_dir=dev_model(tmp_path / "model")), strategy="exact"),
                 root=tmp_path / "runs")
    return load_study(tmp_path / "runs" / "s")


def test_the_library_run_harvests_and_says_its_exit_status(study3):
    out = run(study3, RunSettings(solve=solve_settings(backend="febio"), jobs=2))
    assert isinstance(out, StudyRun)
    assert (out.summary.ok, out.summary.failed) == (2, 1)
    assert out.store is not None and study3.files.store.is_file()   # harvested, as `study run` does
    assert out.verify is None                                        # FEBio's path: nothing to verify
    assert out.exit_status == RunsFailed.exit_code == 3
    assert out.problem.startswith("1 of 3 runs failed")
    again = run(study3, RunSettings(solve=solve_settings(backend="febio"), jobs=1, harvest=False))
    assert (again.summary.selected, again.summary.failed, again.store) == (1, 1, None)


def test_the_library_run_without_failures_exits_zero(study3):
    first = study3.run_ids[:2]          # the two runs that solve
    out = run(study3, RunSettings(solve=solve_settings(backend="febio"), jobs=1,
                                  runs=RunSelection(run_ids=tuple(first))))
    assert (out.summary.ok, out.summary.failed, out.exit_status, out.problem) == (2, 0, 0, "")
    assert out.store is None            # a run list is not the whole study: no harvest
