"""Designs (docs/design/pipeline.md §4) and study folders: counts, validation, content-addressed runs, name clashes."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest
from _fixtures import DEV_CONTROLS, dev_model, levels_csv

from tonguepipe.cli import main
from tonguepipe.errors import AnalysisError, StudyError
from tonguepipe.studies import (
    CreateSettings,
    DesignChoice,
    ModelSource,
    create_study,
    d3_from_patterns,
    load_study,
    make_design,
)
from tonguepipe.studies.designs import SYMMETRIC, split_side

SYM = list(SYMMETRIC)
ANTI = [f"{m}_{s}" for m in SYMMETRIC for s in ("L", "R")]


@pytest.mark.parametrize(
    "name, controls, n",
    [("D1", SYM, 127), ("D2", SYM, 2186), ("test", SYM, 100), ("single", SYM, 7), ("single", ANTI, 21),
     ("hydrostat", SYM, 4), ("abd-el-malek", ANTI, 3), ("styloglossus", SYM, 6), ("meshval", SYM, 4),
     ("D4", ANTI, 127), ("D5", ANTI, 2186)],
)
def test_named_designs_have_the_run_counts_of_spec_table_6(name, controls, n):
    d = make_design(name, controls)
    assert d.n_runs == n
    assert d.levels.shape == (n, len(controls))
    assert (d.levels >= 0).all() and (d.levels <= 1).all()


def test_d1_is_inside_d2_and_excludes_rest():
    d1, d2 = make_design("D1", SYM), make_design("D2", SYM)
    rows2 = {tuple(r) for r in d2.levels}
    assert all(tuple(r) in rows2 for r in d1.levels)
    assert not (d2.levels == 0).all(axis=1).any()
    assert len(rows2) == 2186


def test_hemiplegic_designs_leave_the_right_side_silent():
    d = make_design("D4", ANTI)
    right = [j for j, c in enumerate(ANTI) if c.endswith("_R")]
    assert (d.levels[:, right] == 0).all()


def test_d3_pairs_every_left_and_right_pattern_plus_one_side_only():
    P = np.random.default_rng(0).uniform(0, 0.35, (14, 7))
    d = d3_from_patterns(ANTI, P)
    assert d.n_runs == 224
    left = [ANTI.index(f"{m}_L") for m in SYMMETRIC]
    right = [ANTI.index(f"{m}_R") for m in SYMMETRIC]
    np.testing.assert_allclose(d.levels[14 * 3 + 5][left], P[3])
    np.testing.assert_allclose(d.levels[14 * 3 + 5][right], P[5])
    assert (d.levels[196:210][:, right] == 0).all() and (d.levels[210:][:, left] == 0).all()


def test_halle_vowels_use_the_hyoid_shift_for_geniohyoid():
    d = make_design("halle", ["GG_ant", "GG_post", "HG", "SG"])
    assert d.labels == ("u", "i", "o", "e", "a", "ae")
    assert [s is not None for s in d.shift_mm] == [False, True, False, True, False, True]
    np.testing.assert_allclose(d.levels[0], [0, 0.35, 0, 0.35])  # u: PGG + SG


def test_seeded_samplers_repeat_and_stay_in_range():
    for name in ("sobol", "lhs", "test"):
        a = make_design(name, SYM, samples=16, seed=3)
        b = make_design(name, SYM, samples=16, seed=3)
        np.testing.assert_array_equal(a.levels, b.levels)
        assert a.levels.max() <= 0.35 and a.levels.min() >= 0


def test_levels_design_is_a_factorial():
    assert make_design("levels", ["A", "B"], levels=[0, 0.1, 0.2]).n_runs == 8


def test_side_names_are_recognised():
    assert split_side("GG_L") == ("GG", "L") and split_side("sg_right") == ("SG", "R")
    assert split_side("L_IL") == ("IL", "L") and split_side("SL") == ("SL", None)


def test_bad_designs_raise_one_clear_error(tmp_path):
    with pytest.raises(StudyError, match="unknown control.*XX"):
        make_design("csv", SYM, csv_path=_csv(tmp_path / "a.csv", "GG,XX\n0.1,0.2\n"))
    with pytest.raises(StudyError, match=r"outside \[0, 1\] MPa"):
        make_design("csv", SYM, csv_path=_csv(tmp_path / "b.csv", "GG,SL\n0.1,1.5\n"))
    with pytest.raises(StudyError, match="outside"):
        make_design("csv", SYM, csv_path=_csv(tmp_path / "c.csv", "GG\n-0.1\n"))
    with pytest.raises(StudyError, match="unknown design"):
        make_design("D9", SYM)
    with pytest.raises(StudyError, match="symmetric scheme"):
        make_design("D1", ANTI)
    with pytest.raises(StudyError, match="antisymmetric"):
        make_design("abd-el-malek", SYM)
    with pytest.raises(StudyError, match="from-study"):
        make_design("D3", ANTI)


def _csv(path, text):
    path.write_text(text)
    return path


def test_create_study_writes_content_addressed_runs_and_reuses_them(tmp_path):
    model = dev_model(tmp_path / "model")
    csv = levels_csv(tmp_path / "d.csv", [{"SL": 0.35}, {"GG": 0.175}, {"SL": 0.35}])
    plan = create_study("s", CreateSettings(DesignChoice("csv", csv_path=csv), ModelSource(model_dir=model)),
                        root=tmp_path / "runs")
    st = load_study(tmp_path / "runs" / "s")
    assert st.controls == DEV_CONTROLS and st.n_runs == 3
    assert st.run_ids[0] == st.run_ids[2] != st.run_ids[1]  # same deck + model -> same run
    for rid in st.run_ids:
        assert (st.run_dir(rid) / "run.feb").is_file() and (st.run_dir(rid) / "fallback" / "run.feb").is_file()
    assert "stepping fixed" in (st.run_dir(st.run_ids[0]) / "fallback" / "run.feb").read_text()
    assert plan.created
    again = create_study("s", CreateSettings(DesignChoice("csv", csv_path=csv), ModelSource(model_dir=model)),
                         root=tmp_path / "runs")
    assert again.reused == 3 and load_study(tmp_path / "runs" / "s").run_ids == st.run_ids
    meta = json.loads((tmp_path / "runs" / "s" / "study.json").read_text())
    assert meta["design"] == "csv" and meta["controls"] == DEV_CONTROLS


def test_a_study_name_with_different_inputs_is_refused(tmp_path):
    model = dev_model(tmp_path / "model")
    a = levels_csv(tmp_path / "a.csv", [{"SL": 0.35}])
    b = levels_csv(tmp_path / "b.csv", [{"SL": 0.175}])
    create_study("s", CreateSettings(DesignChoice("csv", csv_path=a), ModelSource(model_dir=model)),
                 root=tmp_path / "runs")
    before = (tmp_path / "runs" / "s" / "design.csv").read_text()
    with pytest.raises(StudyError, match="exists .* different inputs"):
        create_study("s", CreateSettings(DesignChoice("csv", csv_path=b), ModelSource(model_dir=model)),
                     root=tmp_path / "runs")
    assert (tmp_path / "runs" / "s" / "design.csv").read_text() == before  # nothing half-written
    create_study("s", CreateSettings(DesignChoice("csv", csv_path=b), ModelSource(model_dir=model),
                                     force=True), root=tmp_path / "runs")
    assert load_study(tmp_path / "runs" / "s").activations[0, 0] == 0.175


def test_cli_dry_run_prints_counts_and_estimates_and_writes_nothing(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("TONGUEPIPE_RUNS", str(tmp_path / "runs"))
    model = dev_model(tmp_path / "model")
    code = main(["study", "create", str(tmp_path / "runs" / "s"), "--design", "levels", "--levels", "0,0.175,0.35",
                 "--model", str(model), "--dry-run"])
    out = capsys.readouterr().out
    assert code == 0 and "80 runs" in out and "store" in out and re.search(r"time: about [\d.]+ (s|min|h|days) of CPU", out)
    assert not (tmp_path / "runs" / "s").exists()


def test_cli_bad_inputs_exit_non_zero_with_one_line(tmp_path, capsys):
    model = dev_model(tmp_path / "model")
    code = main(["study", "create", str(tmp_path / "s"), "--design", "D1", "--mesh", str(tmp_path / "nope")])
    err = capsys.readouterr().err.strip()
    assert code != 0 and err.startswith("error:") and "mesh not found" in err and "\n" not in err
    code = main(["study", "create", str(tmp_path / "s"), "--design", "levels", "--levels", "0,0.35,0.7,1,1.2",
                 "--model", str(model)])
    assert code != 0 and "outside [0, 1] MPa" in capsys.readouterr().err
    assert not (tmp_path / "s").exists()


def test_a_design_over_the_size_cap_needs_force(tmp_path, monkeypatch):
    import tonguepipe.studies.create as study_mod

    monkeypatch.setattr(study_mod, "MAX_RUNS", 10)
    model = dev_model(tmp_path / "model")
    with pytest.raises(StudyError, match="over the cap"):
        create_study("s", CreateSettings(DesignChoice("levels", levels=[0, 0.35]),
                                         ModelSource(model_dir=model)), root=tmp_path)
    assert not (tmp_path / "s" / "study.json").exists()


def test_d3_takes_its_patterns_from_a_symmetric_store(tmp_path):
    """D3 from a store: the 14 patterns are rows of the store's activations (Table 5.7's rule)."""
    from _paths import dev_deck

    from tonguepipe.deck.reader import model_mesh_of_deck
    from tonguepipe.store import StoreMesh, StoreResults, StoreRuns, write_results

    mesh = model_mesh_of_deck(dev_deck("c02_sl"))
    d1 = make_design("D1", SYM)
    rng = np.random.default_rng(0)
    fields = rng.normal(size=(7, mesh.n_nodes, 3))
    u = np.einsum("rk,knc->rnc", d1.levels, fields).astype(np.float32)
    write_results(tmp_path / "results.h5", StoreRuns("d2", SYM, [f"r{i}" for i in range(d1.n_runs)], d1.levels,
                                                     design="D1"),
                  StoreMesh(mesh.points, mesh.tets, surface_nodes=mesh.surface_nodes), StoreResults(displacements=u))
    from tonguepipe.analysis.extremes import d3_patterns as _extreme_patterns

    with pytest.raises(StudyError, match="--from-study"):
        make_design("D3", ANTI)
    d3 = make_design("D3", ANTI, patterns=_extreme_patterns(str(tmp_path / "results.h5")))
    assert d3.n_runs == 224
    rows = {tuple(r) for r in d1.levels}
    left = [ANTI.index(f"{m}_L") for m in SYMMETRIC]
    assert all(tuple(r[left]) in rows for r in d3.levels[:196])


def test_d3_from_a_d2_store_takes_its_extremes_in_p1_as_table_5_7_and_reproduce_do(tmp_path, capsys):
    """`study create D3 --from-study D2` (issue 25 item 5): D2's extremes in D1's basis P1, not in D2's own P2;
    the same patterns as `--basis D1` and as reproduce's D3 (one rule: analysis.extremes.d3_patterns)."""
    from _fixtures import box_mesh, factorial, make_study, mode_fields

    from tonguepipe.analysis.extremes import extreme_patterns
    from tonguepipe.reproduce.derived import d3_csv

    points, tets = box_mesh()
    modes = mode_fields(points, 14, seed=3)
    d2 = make_study(tmp_path / "d2", factorial([0, 0.175, 0.35], 7), points, tets, modes, controls=SYM, quad=4.0)
    d1 = make_study(tmp_path / "d1", factorial([0, 0.35], 7), points, tets, modes, controls=SYM, quad=4.0)
    in_p1 = np.array([a for _, _, a in extreme_patterns(d2, basis=d1)])
    in_p2 = np.array([a for _, _, a in extreme_patterns(d2)])
    assert not np.allclose(in_p1, in_p2)  # the two bases give other extremes here, so the test can tell
    from tonguepipe.analysis.extremes import d3_patterns as _extreme_patterns

    P, tags, notes = _extreme_patterns(d2)  # no --basis: D2's own runs at D1's levels
    np.testing.assert_allclose(P, in_p1)
    assert tags[0] == "p1 min" and notes["basis"] == "d2's runs at D1's levels (127 runs)"
    np.testing.assert_allclose(_extreme_patterns(d2, d1)[0], in_p1)
    text, info = d3_csv(ANTI, {"d1": d1, "d2": d2})
    np.testing.assert_allclose([info["patterns"][t] for t in tags], in_p1)
    d3 = make_design("D3", ANTI, patterns=(P, tags, notes))
    assert d3.notes == notes and d3.n_runs == 224
    with pytest.raises(AnalysisError, match="give the D1 study"):  # no D1 levels inside: say what to give
        _extreme_patterns(make_study(tmp_path / "t", np.random.default_rng(0).uniform(0.01, 0.3, (20, 7)),
                                     points, tets, modes, controls=SYM))
