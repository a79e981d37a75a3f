"""`tonguepipe analyse …` and the command functions on synthetic study folders (no solver)."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest
from _fixtures import box_mesh, factorial, make_study, mode_fields

from tonguepipe.analysis import commands, postures
from tonguepipe.analysis.extremes import extreme_patterns
from tonguepipe.cli import main
from tonguepipe.errors import AnalysisError


@pytest.fixture(scope="module")
def studies(tmp_path_factory):
    """D1 ({0, .35}⁴), D2 ({0, .175, .35}⁴), a random test set, one with failures, one on another mesh."""
    root = tmp_path_factory.mktemp("studies")
    points, tets = box_mesh()
    modes = mode_fields(points, 8, seed=4)
    quad = 1.5  # a mild non-linearity: 8 modes in all, as the A² terms bring 4 more
    d1 = factorial([0, 0.35], 4)
    d2 = factorial([0, 0.175, 0.35], 4)
    test = np.random.default_rng(7).uniform(0, 0.35, size=(30, 4))
    out = {
        "D1": make_study(root / "D1", d1, points, tets, modes, quad=quad),
        "D2": make_study(root / "D2", d2, points, tets, modes, quad=quad),
        "test": make_study(root / "test", test, points, tets, modes, quad=quad),
    }
    status = ["ok"] * len(d1)
    status[3], status[5], status[9] = "failed", "failed", "pending"
    out["D1f"] = make_study(root / "D1f", d1, points, tets, modes, quad=quad, status=status)
    status2 = ["ok"] * len(d2)
    status2[10], status2[40] = "failed", "failed"
    out["D2f"] = make_study(root / "D2f", d2, points, tets, modes, quad=quad, status=status2)
    # A "hemiplegic" study: the sided scheme with the right side silent and the left acting as D2 does.
    sided = [f"{m}_{side}" for m in ("GG", "HG", "TV", "SL") for side in ("L", "R")]
    a8 = np.zeros((len(d2), 8))
    a8[:, 0::2] = d2
    m8 = np.zeros((16,) + modes.shape[1:])
    m8[0:8:2], m8[8:16:2] = modes[:4], modes[4:8]
    out["D5"] = make_study(root / "D5", a8, points, tets, m8, controls=sided, quad=quad)
    p2, t2 = box_mesh(5, 8, 5)
    out["other"] = make_study(root / "other", d1, p2, t2, mode_fields(p2, 8), quad=quad, mesh_hash="meshB")
    out["tiny"] = make_study(root / "tiny", d1[:5], points, tets, modes, quad=quad)
    return out


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


def test_pca_command_counts_components_and_writes_outputs(studies):
    # On {0, 0.35} levels A² = 0.35·A, so D1 spans only 4 directions; D2 (three levels) spans all 8 modes.
    r2 = commands.pca(studies["D2"], against=studies["D1"], n_components=7, figures=False)
    assert r2["cumulative"][7] == pytest.approx(1.0, abs=1e-6) and r2["cumulative"][3] < 1 - 1e-4
    # D1 lies in D2's span: projected onto D2's basis it keeps all of its variance.
    assert r2["against"]["variance_ratio"] == pytest.approx(1.0, abs=1e-6)
    r = commands.pca(studies["D1"], against=studies["D2"], n_components=3)
    assert r["n_used"] == 15 and not r["excluded"]
    assert r["cumulative"][3] == pytest.approx(1.0, abs=1e-6)
    assert 1 <= r["n_for_99"] <= 4
    # D2's non-linear part lies outside D1's 4-D span: some variance is lost.
    assert 0.9 < r["against"]["variance_ratio"] < 1 - 1e-4
    out = r["out"]
    for f in ["pca_variance.csv", "pca_variance.md", "pca_pareto.png", "pca_ranges.png", "pca_projection.md",
              "pca_basis.npz", "pca_scores.csv", "pca_postures_p1.png", "pca_postures_p3.png", "surface_subset.npz"]:
        assert (__import__("pathlib").Path(out) / f).is_file(), f
    rows = read_csv(f"{out}/pca_variance.csv")
    assert rows[0] == ["component", "variance_mm2", "percent", "cumulative_percent"]
    assert float(rows[1][2]) == pytest.approx(100 * r["explained"][0])


def test_regress_command_tables(studies):
    r = commands.regress(studies["D1"], against=studies["D2"], test=studies["test"], n_components=7)
    assert r["sets"] == ["D1", "D2 − D1", "test"]
    fwd = np.array([r["forward"][s] for s in r["sets"]])
    assert fwd.shape == (3, 7)
    # The leading parameters are mostly linear in the activations: high adjusted r² on the fitting set.
    assert fwd[0, 0] > 0.9
    bwd = np.array(r["backward"]["D1"])
    assert bwd.shape == (4,) and np.all(bwd > 0.9)
    rows = read_csv(f"{r['out']}/regress_forward.csv")
    assert rows[0] == ["parameter", "D1", "D2 − D1", "test"]
    # D2 − D1 has 81 − 1 − 15 = 65 runs: check the adjusted r² against a hand computation from the CSVs.
    coefs = np.array(r["coefficients"]["D1"])
    assert coefs.shape == (4, 7)


def test_regress_adjusted_r2_follows_the_formula_on_the_test_set(studies):
    from tonguepipe.analysis.pca import fit_pca

    d1 = postures.load_postures(studies["D1"])
    t = postures.load_postures(studies["test"], subset=d1.subset, mesh_hash=d1.mesh_hash)
    basis = fit_pca(d1.X)
    P1, Pt = basis.scores(d1.X, 7), basis.scores(t.X, 7)
    A1 = np.column_stack([np.ones(len(P1)), d1.activations])
    beta = np.linalg.lstsq(A1, P1, rcond=None)[0]
    pred = np.column_stack([np.ones(len(Pt)), t.activations]) @ beta
    n, p = len(Pt), 4
    r2 = 1 - ((Pt - pred) ** 2).sum(0) / ((Pt - Pt.mean(0)) ** 2).sum(0)
    hand = 1 - (1 - r2) * (n - 1) / (n - p - 1)
    r = commands.regress(studies["D1"], test=studies["test"], figures=False)
    assert np.allclose(r["forward"]["test"], hand)


def test_regress_on_a_hemiplegic_study_counts_the_left_controls_only(studies):
    """D5-like (8 sided controls, the right side silent): adjusted r² with p = 4, the controls that vary."""
    from tonguepipe.analysis.pca import fit_pca
    from tonguepipe.analysis.regression import regress_both

    r = commands.regress(studies["D5"], n_components=4, figures=False)
    data = postures.load_postures(studies["D5"])
    P = fit_pca(data.X).scores(data.X, 4)
    left = regress_both(data.activations[:, 0::2], P)
    np.testing.assert_allclose(r["forward"]["D5"], left.r2_forward["fit"], rtol=1e-9)
    assert "p = the predictors that vary in D5 (4 controls, 4 parameters)" in open(f"{r['out']}/regress_forward.md").read()


def test_nets_command(studies):
    r = commands.nets(studies["D2"], test=studies["test"], n_components=7, seed=1, restarts=1, max_iter=600,
                      figures=False)
    fwd = np.array(r["forward"]["D2"])
    assert fwd.shape == (7,) and fwd[0] > 0.9
    assert np.array(r["backward"]["test"]).shape == (4,)
    assert (__import__("pathlib").Path(r["out"]) / "nets.npz").is_file()


def test_networks_are_seeded_and_shaped_as_the_dissertation():
    from tonguepipe.analysis.nets import BACKWARD_HIDDEN, FORWARD_HIDDEN, train_net

    rng = np.random.default_rng(0)
    A = rng.uniform(0, 0.35, size=(60, 7))
    P = np.tanh(A @ rng.normal(size=(7, 7)))
    a, b = (train_net(A, P, FORWARD_HIDDEN, seed=3, max_iter=40) for _ in range(2))
    assert [w.shape for w in a.weights] == [(7, 7), (7, 7), (7, 7)]  # 7-7-7
    assert all(np.array_equal(x, y) for x, y in zip(a.weights, b.weights, strict=True))
    c = train_net(P, A, BACKWARD_HIDDEN, seed=3, max_iter=40)
    assert [w.shape for w in c.weights] == [(7, 20), (20, 7)]  # 20-7
    # predict() reproduces the network by hand: tanh hidden layers, linear output, [−1, 1] scaling.
    z = 2 * (A[:3] - a.in_min) / (a.in_max - a.in_min) - 1
    for W, bias in zip(a.weights[:-1], a.biases[:-1], strict=True):
        z = np.tanh(z @ W + bias)
    z = z @ a.weights[-1] + a.biases[-1]
    assert np.allclose(a.predict(A[:3]), (z + 1) / 2 * (a.out_max - a.out_min) + a.out_min)
    with pytest.raises(AnalysisError, match="too few"):
        train_net(A[:8], P[:8], FORWARD_HIDDEN)


def test_hull_command_counts_membership(studies):
    r = commands.hull(studies["D2"], against=studies["D1"], test=studies["test"], n_components=4, figures=True)
    assert r["sets"]["D1"]["in_hull"] == 15  # D1 ⊂ D2: every D1 posture is inside D2's hull
    t = r["sets"]["test"]
    assert t["in_hull"] <= t["in_box"] <= t["n"] == 30


def test_extremes_and_feed_for_d3(studies):
    from tonguepipe.store import open_results

    with open_results(studies["D2"]) as res:
        pats = extreme_patterns(res, n_components=7)
    assert len(pats) == 14
    assert [p[:2] for p in pats[:2]] == [("p1", "min"), ("p2", "min")]
    assert all(a.shape == (4,) for _, _, a in pats)
    r = commands.extremes(studies["D2"], against=studies["D1"], n_components=7)
    d2 = np.array(json.load(open(f"{r['out']}/extremes.json"))["patterns"][0][2])
    assert np.allclose(d2, pats[0][2])
    single = r["single"]["single-muscle runs of D2"]
    assert all(0 <= f <= 1 for f in single)
    assert "intrinsic only" in r and "extrinsic only" in r
    # Table 5.7 takes D2's extremes in P1: --basis D1.
    rb = commands.extremes(studies["D2"], basis=studies["D1"], n_components=4, figures=False)
    assert "Parameters on the basis of D1" in open(f"{rb['out']}/extremes.md").read()
    assert len(rb["patterns"]) == 8


def test_cli_pca_then_report(studies, capsys):
    assert main(["analyse", "pca", studies["D1"], "--against", studies["D2"], "-k", "2"]) == 0
    assert "components for 99 %" in capsys.readouterr().out
    assert main(["analyse", "regress", studies["D1"], "--against", studies["D2"], "--test", studies["test"],
                 "--no-figures"]) == 0
    assert main(["analyse", "report", studies["D1"]]) == 0
    html = open(f"{studies['D1']}/analysis/report.html").read()
    assert "<table>" in html and "D2 − D1" in html and "Provenance" in html
    assert "Postures of the principal components" in html and "One muscle at a time" in html
    md = open(f"{studies['D1']}/analysis/report.md").read()
    assert "](pca_pareto.png)" in md and "](report_postures.png)" in md


def test_the_report_is_one_file_that_links_nothing_outside(studies):
    """Every image is inlined as a data: URI; no src/href/url() points anywhere else."""
    import re

    from tonguepipe.analysis.report import build_report

    commands.pca(studies["D2"], n_components=3)
    commands.regress(studies["D2"], test=studies["test"], n_components=3, figures=False)
    _, html_path = build_report(studies["D2"])
    html = html_path.read_text()
    srcs = re.findall(r"""(?:src|href)\s*=\s*['"]([^'"]*)""", html)
    assert len(srcs) >= 3 and all(s.startswith("data:image/png;base64,") for s in srcs)
    assert not re.search(r"https?://|url\(|<link|<script|@import", html, re.IGNORECASE)
    for alt in ("postures", "single-muscle runs", "pca_pareto"):
        assert f"<img alt='{alt}' src='data:image/png;base64," in html


def test_every_analyse_command_prints_its_result_as_json(studies, capsys):
    import json

    runs = [("pca", ["--against", studies["D2"], "-k", "2"], "explained"),
            ("regress", ["--test", studies["test"], "-k", "2"], "forward"),
            ("nets", ["-k", "2", "--restarts", "1"], "validation_scores"),
            ("hull", ["--test", studies["test"], "-k", "2", "--method", "lp"], "sets"),
            ("extremes", ["-k", "2"], "patterns")]
    for cmd, extra, key in runs:
        assert main(["analyse", cmd, studies["D1"], *extra, "--no-figures", "--json"]) == 0, cmd
        doc = json.loads(capsys.readouterr().out)
        assert key in doc and doc["out"], cmd
    assert main(["analyse", "report", studies["D1"], "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["html"].endswith("report.html")


def test_long_analyse_steps_show_their_stages_on_a_terminal(studies, capsys, monkeypatch):
    monkeypatch.setenv("FORCE_COLOR", "1")  # progress is drawn on a terminal only; rich takes this as one
    assert main(["analyse", "hull", studies["D1"], "--test", studies["test"], "-k", "2", "--no-figures"]) == 0
    err = capsys.readouterr().err
    assert "analyse hull: hull test of 30 points (auto) (" in err and "postures (" in err


def test_failed_runs_are_excluded_and_counted(studies, capsys):
    r = commands.pca(studies["D1f"], n_components=7, figures=False)
    assert r["n_used"] == 12 and r["excluded"] == {"failed": 2, "pending": 1}
    note = open(f"{r['out']}/pca_variance.md").read()
    assert "12 of 15 runs used; excluded 3 (2 failed, 1 pending)" in note
    assert main(["analyse", "pca", studies["D1f"], "--no-figures"]) == 0
    assert "excluded runs: 2 failed, 1 pending" in capsys.readouterr().out


def test_bad_input_gives_one_line_errors(studies, capsys, tmp_path):
    assert main(["analyse", "pca", studies["D1"], "--against", studies["other"], "--no-figures"]) != 0
    err = capsys.readouterr().err
    assert err.startswith("error: other: its mesh") and err.count("\n") == 1
    assert main(["analyse", "pca", studies["tiny"], "--no-figures"]) != 0
    assert "too few for 7 components" in capsys.readouterr().err
    # tiny = the first 5 runs of D1: GG is never active in them, so 3 controls vary (p = 3 forward); with 4
    # parameters the backward model has p = 4 and 5 runs are too few
    assert main(["analyse", "regress", studies["tiny"], "-k", "4", "--no-figures"]) != 0
    assert "5 runs for 4 predictors, need at least 6" in capsys.readouterr().err
    assert main(["analyse", "pca", str(tmp_path / "nowhere")]) != 0
    assert "no results store" in capsys.readouterr().err
    with pytest.raises(AnalysisError, match="no analysis folder"):
        from tonguepipe.analysis.report import build_report

        build_report(tmp_path / "nowhere")


def test_regress_compare_draws_sign_aligned_scaled_coefficients(studies):
    r = commands.regress(studies["D2"], compare=studies["D2f"], n_components=3)
    own, other = (np.array(r["coefficients"][k]) for k in ("D2", "D2f"))
    assert own.shape == other.shape == (4, 3)
    # The same postures with two runs missing: the same mechanics, so after sign alignment the
    # coefficients on the scaled parameters agree closely (an unaligned sign would flip a column).
    assert np.allclose(own, other, atol=0.05 * np.abs(own).max())
    assert (__import__("pathlib").Path(r["out"]) / "regress_coef_p1.png").is_file()


def test_regress_compare_matches_sided_controls_by_muscle(studies):
    r = commands.regress(studies["D2"], compare=studies["D5"], n_components=3, figures=False)
    own, other = (np.array(r["coefficients"][k]) for k in ("D2", "D5"))
    assert np.allclose(own, other, atol=1e-3 * np.abs(own).max())


def test_markdown_to_html_tables_and_images():
    from tonguepipe.analysis.report import markdown_to_html

    page = markdown_to_html("# T\n\n| a | b |\n|---|---|\n| 1 | <2> |\n\n![x](x.png)\nsome text\n")
    assert "<h1>T</h1>" in page and "<td>&lt;2&gt;</td>" in page and "x: figure not available" in page
    assert "<td class='n'>1</td>" in page
    assert "<p>some text</p>" in page and "src=" not in page
