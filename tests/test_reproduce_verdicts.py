"""Chapter 6 judged against the dissertation's verdicts (issue 25 item 4): the checks, their margins, the
calibration kept apart from validation, Table 5.7 against chance. On hand-made analyses (no solver)."""

from __future__ import annotations

import numpy as np
import pytest

from tonguepipe.reproduce import dissertation as T
from tonguepipe.reproduce.verdicts import Cond, chapter6, range_overlap, summary, table_5_7_chance


def _m(tip=(0.0, 0.0, 0.0), **kw):
    base = {"length": 0.0, "height": 0.0, "width": 0.0, "dorsum": 0.0, "groove": 0.0, "tip_rise": 0.0}
    return {"tip_u": list(tip), **base, **kw}


def _analyses(**over):
    single = {"GG": _m((0.3, 3.4, -3.4)), "HG": _m((0, -0.5, 0.4), dorsum=-1.2), "SG": _m((0, -1.27, 0.17)),
              "TV": _m((0, 2.2, 0.4), width=-7.1, height=2.5), "VR": _m((0.3, 2.8, -3.7), height=-2.6),
              "SL": _m((0, -4.7, 4.7), tip_rise=6.6, dorsum=-1.9), "IL": _m((0.1, -1.9, -0.8), length=-1.7,
                                                                         height=0.5, tip_rise=-1.0, dorsum=0.2)}
    labels, rows = [], []
    for k, v in single.items():
        labels += [f"{k} both", f"{k} right", f"{k} left"]
        rows += [v, _m((-0.5, 0, 0)), _m((0.4, 0, 0))]
    hyd = {"TV+VR": _m((0, 6.6, 0), length=6.0), "SL+IL": _m((0, -5, 2), length=-5.0),
           "SL+TV": _m((0, -3, 4), dorsum=0.5, tip_rise=5.0), "IL+TV": _m((0, -1, -2), dorsum=1.0, tip_rise=-2.0)}
    abd = {"GG+HG+SG": _m(groove=0.85), "GG+HG+SG+SL": _m(groove=0.31), "right SG + left IL": _m((0.3, -1, -0.5))}
    an = {"measures": {"single": {"labels": labels, "measures": rows},
                       "hydrostat": {"labels": list(hyd), "measures": list(hyd.values())},
                       "abd-el-malek": {"labels": list(abd), "measures": list(abd.values())}}}
    an.update(over)
    return an


def _row(an, sid):
    return next(r for r in chapter6(an) if r["id"] == sid)


def test_every_chapter_6_statement_has_the_dissertations_verdict_and_section():
    ids = [s["id"] for s in T.CHAPTER_6]
    assert len(ids) == len(set(ids))
    for s in T.CHAPTER_6:
        assert s["section"].startswith("§6.") and s["prediction"] and s["finding"] and isinstance(s["held"], bool)
    # the dissertation's own failures are written as failures
    assert not next(s for s in T.CHAPTER_6 if s["id"] == "bending")["held"]
    assert not next(s for s in T.CHAPTER_6 if s["id"] == "preparatory stage")["held"]
    assert {s["id"] for s in T.CHAPTER_6 if s["calibrated"]} == {
        "GG alone", "HG alone", "SG alone", "TV alone", "VR alone", "SL alone", "IL alone", "geniohyoid line"}


def test_bending_is_judged_against_the_dissertations_finding_not_kier_and_smiths_prediction():
    row = _row(_analyses(), "bending")
    # SL and IL bend alone: the dissertation's finding reproduced, so Kier and Smith's prediction fails here too
    assert row["agrees"] is True and row["held_here"] is False
    assert row["margin"].startswith("IL alone: Δ tip over dorsum -1 < -0.5") and "(margin +0.5)" in row["margin"]
    an = _analyses()
    an["measures"]["single"]["measures"][3 * 5]["tip_rise"] = 0.2  # SL alone no longer bends
    assert _row(an, "bending")["agrees"] is False and _row(an, "bending")["held_here"] is True


def test_abd_el_malek_groove_is_ours_disagreeing_with_the_dissertations_disparity():
    an = _analyses()
    prep = _row(an, "preparatory stage")
    assert prep["agrees"] is False and prep["held_here"] is True  # our GG+HG+SG does groove the dorsum
    assert _row(an, "trough")["agrees"] is True
    assert _row(an, "preparatory, by the network")["agrees"] is None  # the inverse loop has not run
    an["inverse loop"] = {"ok": {"prep": {"activations": [0.01, 0.0, 0.02, 0.2, 0.3, 0.25, 0.05],
                                          "measure_achieved": 0.9}}}
    net = _row(an, "preparatory, by the network")
    assert net["agrees"] is True and "smallest of VR SL TV − largest other +0.15" in net["conditions"][0]


def test_sg_passes_by_a_stated_margin_and_the_summary_counts_calibration_apart():
    an = _analyses()
    sg = _row(an, "SG alone")
    ratio = np.linalg.norm([0, -1.27, 0.17]) / np.linalg.norm([0, -4.7, 4.7])
    assert sg["agrees"] is True and sg["calibrated"] and f"{ratio:+.3g}" in sg["margin"]
    assert f"(margin {0.2 - ratio:+.3g})" in sg["margin"]  # passed by under one percentage point here
    n = summary(chapter6(an))
    assert n["calibration"]["statements"] == 8 and n["calibration"]["agree"] == 7  # GH line: no halle run
    assert n["validation"]["statements"] == len(T.CHAPTER_6) - 8
    v = n["validation"]
    assert v["agree"] + v["disagree"] + v["waiting"] + v["not_measurable"] == v["statements"]


def test_a_measure_that_cannot_be_taken_judges_nothing():
    an = _analyses()
    an["measures"]["abd-el-malek"]["measures"][0]["groove"] = float("nan")  # no dorsal middle and sides
    row = _row(an, "preparatory stage")
    assert row["agrees"] is None and row["status"] == "not measurable" and row["margin"] is None


def test_intrinsic_extrinsic_same_range_is_measured_by_overlap():
    assert np.allclose(range_overlap([0, 0, 0], [1, 1, 1], [0.5, 2, -1], [2, 3, 0.2]), [0.5, 0, 0.2])
    frac_i, frac_e = [0.9] * 7, [0.5] * 7
    lo_i, hi_i = np.zeros(7), np.ones(7)
    lo_e, hi_e = np.full(7, 0.2), np.full(7, 0.8)
    lo_e[4], hi_e[4] = 2.0, 3.0  # p5 apart, as the dissertation found
    ext = {"intrinsic only": {"fraction": frac_i, "min": lo_i.tolist(), "max": hi_i.tolist()},
           "extrinsic only": {"fraction": frac_e, "min": lo_e.tolist(), "max": hi_e.tolist()}}
    an = _analyses(_fit="d1", **{"extremes d1": {"ok": ext}})
    assert _row(an, "intrinsic/extrinsic split")["agrees"] is True  # 6 of 7 the same: the finding reproduced
    assert _row(an, "intrinsic range")["agrees"] is True
    ext["extrinsic only"]["min"][:3] = ext["extrinsic only"]["max"][:3] = [5.0] * 3  # three apart: a split
    assert _row(an, "intrinsic/extrinsic split")["agrees"] is False


def test_cond_margin_and_text():
    c = Cond("tip z", -0.8, "<", -0.5)
    assert c.ok and c.margin == pytest.approx(0.3) and c.text() == "tip z -0.8 < -0.5 mm (margin +0.3)"
    assert not Cond("x", float("nan"), ">", 0).ok


def test_table_5_7_at_chance_is_not_above_chance_and_the_dissertations_own_is():
    from tonguepipe.studies import make_design

    d1 = make_design("D1", T.MUSCLES).levels
    keys = [(p, s) for s in ("min", "max") for p in T.PARAMS]
    own = [(p, s, np.array(T.TABLE_5_7[(p, s)])) for p, s in keys]
    c = table_5_7_chance(own, make_design("D2", T.MUSCLES).levels, draws=2000)
    assert c["ours"] == 98 and c["p_value"] == 0.0 and c["chance_p95"] < 60
    rng = np.random.default_rng(5)
    rand = [(p, s, d1[rng.integers(len(d1))]) for p, s in keys]  # D1's extremes taken at random
    r = table_5_7_chance(rand, d1, draws=2000)
    assert r["ours"] <= r["chance_p95"] + 5 and r["p_value"] > 0.01
    assert 40 < r["chance_mean"] < 60  # entries are 0 or 0.35: about half match by chance (the 44 of 98)


def test_the_chance_baseline_of_d1_quoted_in_the_docs():
    """docs/validation.md: random D1 runs match 56.6 of 98 (95th percentile 62) by the swap rule, 47.0 as is."""
    from tonguepipe.studies import make_design

    d1 = make_design("D1", T.MUSCLES).levels
    keys = [(p, s) for s in ("min", "max") for p in T.PARAMS]
    c = table_5_7_chance([(p, s, d1[0]) for p, s in keys], d1)
    assert round(c["chance_mean"], 1) == 56.6 and c["chance_p95"] == 62
    D = np.array([T.TABLE_5_7[k] for k in keys])
    as_is = sum(np.isclose(d1[:, j], D[i, j]).mean() for i in range(14) for j in range(7))
    assert round(as_is, 1) == 47.0
