"""Chapter 6's statements judged against the dissertation's own verdicts, each with its margin.

For every statement of :data:`tonguepipe.reproduce.dissertation.CHAPTER_6` the report gives what was
predicted (and by whom), what the dissertation itself found on its model (its failures included: the
bending prediction, Abd-El-Malek's postures, Halle's vowels) and what we find: whether our runs reproduce
*the dissertation's finding*, with the measured values against stated thresholds. A check is a list of
:class:`Cond` (value, ``>`` or ``<``, threshold); it agrees when every one holds, and its margin is the
weakest one's distance from its threshold, so a check passed by a hair reads as such.

The checks read only the analyses' results (``analyses.json``: posture measures per part, extremes,
the inverse loop, regressions, the styloglossus effects), so the report can be rebuilt from the archive.
Statements the phantom was calibrated on (``calibrated``) are counted apart: calibration, not validation.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import dissertation as T
from .derived import SG_LEVELS, SG_SHIFTS

#: mm: a tip or dorsum movement smaller than this is "not moved" (about a tenth of SL's tip motion).
MOVED_MM = 0.5
#: §6.1: "practically no effect on the tongue tip": SG's tip motion below this fraction of SL's.
SG_TIP_FRACTION = 0.2
#: MPa: a muscle "involved" in a network-derived posture (Table 6.2's main muscles are all above it).
INVOLVED_MPA = 0.1
#: §6.2.4: two ranges are "the same range" when they overlap by at least this share of the shorter one.
SAME_RANGE_OVERLAP = 0.5


@dataclass(frozen=True)
class Cond:
    """One measured value against a threshold."""

    what: str
    value: float
    op: str  # ">" or "<"
    threshold: float
    unit: str = "mm"

    @property
    def margin(self) -> float:
        return self.value - self.threshold if self.op == ">" else self.threshold - self.value

    @property
    def ok(self) -> bool:
        return bool(np.isfinite(self.value)) and self.margin > 0

    def text(self) -> str:
        u = f" {self.unit}" if self.unit else ""
        return f"{self.what} {self.value:+.3g} {self.op} {self.threshold:+.3g}{u} (margin {self.margin:+.3g})"


def _measures(an: dict, part: str) -> dict[str, dict]:
    m = (an.get("measures") or {}).get(part) or {}
    return {lab: v for lab, v in zip(m.get("labels", []), m.get("measures", []), strict=False) if v}


def _ok(an: dict, name: str) -> dict | None:
    return (an.get(name) or {}).get("ok")


def _both(an: dict) -> dict[str, dict]:
    """The single-muscle runs with both sides active (the sided study's "X both"; a symmetric one's "X")."""
    runs = _measures(an, "single")
    return {lab.split()[0]: m for lab, m in runs.items() if lab.endswith("both") or " " not in lab}


def _tip(m, k):
    return float(m["tip_u"][k])


def _single_checks(an: dict) -> dict[str, list[Cond] | None]:
    b = _both(an)
    g = b.get
    sl = float(np.linalg.norm(b["SL"]["tip_u"])) if "SL" in b else np.nan
    return {
        "GG alone": g("GG") and [Cond("tip y", _tip(b["GG"], 1), ">", MOVED_MM), Cond("tip z", _tip(b["GG"], 2), "<", -MOVED_MM)],
        "HG alone": g("HG") and [Cond("dorsum", b["HG"]["dorsum"], "<", 0), Cond("tip z", _tip(b["HG"], 2), ">", 0),
                                 Cond("tip y", _tip(b["HG"], 1), "<", 0)],
        "SG alone": g("SG") and g("SL") and [Cond("tip ‖u‖ / SL's", float(np.linalg.norm(b["SG"]["tip_u"])) / sl, "<",
                                      SG_TIP_FRACTION, "")],
        "TV alone": g("TV") and [Cond("width", b["TV"]["width"], "<", 0), Cond("height", b["TV"]["height"], ">", 0),
                                 Cond("tip y", _tip(b["TV"], 1), ">", 0)],
        "VR alone": g("VR") and [Cond("height", b["VR"]["height"], "<", 0), Cond("tip z", _tip(b["VR"], 2), "<", -MOVED_MM)],
        "SL alone": g("SL") and [Cond("tip z", _tip(b["SL"], 2), ">", MOVED_MM)],
        "IL alone": g("IL") and [Cond("length", b["IL"]["length"], "<", 0), Cond("height", b["IL"]["height"], ">", 0),
                                 Cond("tip y", _tip(b["IL"], 1), "<", 0), Cond("tip z", _tip(b["IL"], 2), "<", 0)],
    }


def _one_side(an: dict) -> list[Cond] | None:
    runs = _measures(an, "single")
    conds = []
    for m in T.MUSCLES:
        r, left = runs.get(f"{m} right"), runs.get(f"{m} left")
        if r and left:  # mirror images: the tip's x moves to opposite sides
            conds.append(Cond(f"{m}: tip x right × left", _tip(r, 0) * _tip(left, 0), "<", 0, "mm²"))
    return conds or None


def _sg_shift(an: dict) -> list[Cond] | None:
    e = _ok(an, "styloglossus effects")
    if not e:
        return None
    conds = []
    # the analysis's keys "shift/level" (analyses.styloglossus_effects) of the design's SG levels and shifts
    full, double = (f"{lv:g}" for lv in SG_LEVELS[1:])
    shifts = [f"{sh:g}" for sh in SG_SHIFTS]
    for lv in (full, double):
        for a, b in zip(shifts, shifts[1:], strict=False):      # consecutive shifts
            if f"{a}/{lv}" in e and f"{b}/{lv}" in e:
                conds.append(Cond(f"{lv} MPa: effect after {b} mm / after {a} mm",
                                  e[f"{b}/{lv}"]["rms"] / e[f"{a}/{lv}"]["rms"], ">", 1.0, ""))
    for sh in shifts:
        if f"{sh}/{full}" in e and f"{sh}/{double}" in e:
            conds.append(Cond(f"shift {sh} mm: effect at {double} / at {full} MPa",
                              e[f"{sh}/{double}"]["rms"] / e[f"{sh}/{full}"]["rms"], ">", 1.0, ""))
    return conds or None


def _synergies(an: dict) -> list[Cond] | None:
    ext = _ok(an, f"extremes {an.get('_fit', 'd2')}") or {}
    singles = ext.get("single") or {}
    if not singles:
        return None
    frac = np.array(next(iter(singles.values())), float)
    return [Cond("largest single-muscle range / full range, p1-p7", float(np.nanmax(frac)), "<", 1.0, "")]


def _abd(an: dict) -> dict[str, list[Cond] | None]:
    runs = _measures(an, "abd-el-malek")
    prep, trough, throw = runs.get("GG+HG+SG"), runs.get("GG+HG+SG+SL"), runs.get("right SG + left IL")
    # The dissertation's finding is that his patterns do *not* give the shapes: the finding holds where
    # our measure stays below the threshold a shape would need.
    return {
        "preparatory stage": prep and [Cond("groove (sides over middle)", prep["groove"], "<", MOVED_MM)],
        "trough": trough and [Cond("groove (sides over middle)", trough["groove"], "<", MOVED_MM)],
        "throwing": throw and [Cond("tip sideways ‖x‖ (with the tip lowered)",
                                    abs(_tip(throw, 0)) if _tip(throw, 2) < 0 else 0.0, "<", 1.0)],
    }


def _network_prep(an: dict) -> list[Cond] | None:
    inv = _ok(an, "inverse loop") or {}
    p = inv.get("prep")
    if not p:
        return None
    a = dict(zip(T.MUSCLES, p["activations"], strict=True))
    main = ("VR", "SL", "TV")
    rest = max(v for k, v in a.items() if k not in main)
    return [Cond("smallest of VR SL TV − largest other", min(a[k] for k in main) - rest, ">", 0, "MPa"),
            Cond("re-simulated groove", p["measure_achieved"], ">", MOVED_MM)]


def _hydrostat(an: dict) -> dict[str, list[Cond] | None]:
    h, b = _measures(an, "hydrostat"), _both(an)
    tvvr, slil, sltv, iltv = (h.get(k) for k in ("TV+VR", "SL+IL", "SL+TV", "IL+TV"))
    sl, il = b.get("SL"), b.get("IL")
    return {
        "elongation": tvvr and [Cond("TV+VR: Δ length", tvvr["length"], ">", 0), Cond("TV+VR: tip y", _tip(tvvr, 1), ">", MOVED_MM)],
        "shortening": slil and [Cond("SL+IL: Δ length", slil["length"], "<", 0)],
        # the finding: each bends alone (the tip rises over the dorsum with SL, sinks with IL)
        "bending": sl and il and [Cond("SL alone: Δ tip over dorsum", sl["tip_rise"], ">", MOVED_MM),
                                  Cond("IL alone: Δ tip over dorsum", il["tip_rise"], "<", -MOVED_MM)],
        "TV with SL, IL": sl and il and sltv and iltv and [
            Cond("dorsum SL+TV − SL", sltv["dorsum"] - sl["dorsum"], ">", 0),
            Cond("dorsum IL+TV − IL", iltv["dorsum"] - il["dorsum"], ">", 0),
            Cond("tip over dorsum IL+TV − IL (more downward)", iltv["tip_rise"] - il["tip_rise"], "<", 0),
            Cond("tip over dorsum SL+TV − SL (not more upward)", sltv["tip_rise"] - sl["tip_rise"], "<", 0)],
    }


def _extreme_postures(an: dict) -> list[Cond] | None:
    inv = _ok(an, "inverse loop") or {}
    conds = [Cond(f"posture {k}: muscles ≥ {INVOLVED_MPA} MPa", float((np.array(inv[k]["activations"]) >= INVOLVED_MPA).sum()),
                  ">", 1, "") for k in ("a", "b", "c", "d") if k in inv]
    return conds or None


def _halle(an: dict) -> list[Cond] | None:
    v = _measures(an, "halle")
    conds = []
    if {"u", "o"} <= v.keys():
        conds.append(Cond("[u] tip z − [o]'s", _tip(v["u"], 2) - _tip(v["o"], 2), "<", 0))
    if {"i", "u"} <= v.keys():
        conds.append(Cond("[i] tip z − [u]'s", _tip(v["i"], 2) - _tip(v["u"], 2), "<", 0))
    if {"e", "i"} <= v.keys():
        conds.append(Cond("[e] dorsum − [i]'s", v["e"]["dorsum"] - v["i"]["dorsum"], ">", 0))
    if {"a", "o"} <= v.keys():
        conds.append(Cond("[a] tip y − [o]'s", _tip(v["a"], 1) - _tip(v["o"], 1), "<", 0))
    if "ae" in v and len(v) > 1:
        conds.append(Cond("[æ] tip z − the next lowest", _tip(v["ae"], 2) - min(_tip(m, 2) for k, m in v.items() if k != "ae"),
                          "<", 0))
    return conds or None


def _geniohyoid(an: dict) -> list[Cond] | None:
    d = ((an.get("models") or {}).get("halle") or {}).get("shift_per_mm", {}) or {}
    d = d.get("hyoid")
    if not d:
        return None
    return [Cond("hyoid forward per mm", d[1], ">", 0, "mm"),
            Cond("hyoid up (angle)", float(np.degrees(np.arctan2(d[2], d[1]))), ">", 0, "°")]


def range_overlap(lo_a, hi_a, lo_b, hi_b) -> np.ndarray:
    """Per parameter: the overlap of two ranges as a share of the shorter one (0 = disjoint, 1 = nested)."""
    lo_a, hi_a, lo_b, hi_b = (np.asarray(v, float) for v in (lo_a, hi_a, lo_b, hi_b))
    inter = np.minimum(hi_a, hi_b) - np.maximum(lo_a, lo_b)
    short = np.minimum(hi_a - lo_a, hi_b - lo_b)
    return np.clip(inter / np.where(short > 0, short, np.nan), 0.0, 1.0)


def _split(an: dict) -> dict[str, list[Cond] | None]:
    ext = _ok(an, f"extremes {an.get('_fit', 'd2')}") or {}
    i, e = ext.get("intrinsic only"), ext.get("extrinsic only")
    if not i or not e:
        return {"intrinsic/extrinsic split": None, "intrinsic range": None}
    larger = np.array(i["fraction"]) - np.array(e["fraction"])
    out = {"intrinsic range": [Cond("smallest (intrinsic − extrinsic) range / full", float(larger.min()), ">", 0, "")]}
    if "min" in i and "min" in e:
        ov = range_overlap(i["min"], i["max"], e["min"], e["max"])
        same = int((ov >= SAME_RANGE_OVERLAP).sum())
        out["intrinsic/extrinsic split"] = [Cond(f"parameters whose ranges overlap ≥ {SAME_RANGE_OVERLAP:.0%} "
                                                 "of the shorter", same, ">", len(ov) - 2, "")]
    else:
        out["intrinsic/extrinsic split"] = None
    return out


def _hemiplegia(an: dict) -> dict[str, list[Cond] | None]:
    p4, p1 = _ok(an, "pca d4"), _ok(an, "pca d1")
    r4, cmp_ = _ok(an, "regress d4"), _ok(an, "regress d2 vs d5")
    out: dict[str, list[Cond] | None] = {"hemiplegic PCA": None, "hemiplegic regression": None, "hemiplegic strategies": None}
    if p4 and p1:
        out["hemiplegic PCA"] = [Cond("components for 99 %: P4 − P1", abs(p4["n_for_99"] - p1["n_for_99"]), "<", 1, "")]
    if r4:
        gen = [s for s in r4["sets"] if "−" in s]
        if gen:
            out["hemiplegic regression"] = [Cond("lowest adj. r² on D5 − D4 (activations → P4)",
                                                 float(np.nanmin(r4["forward"][gen[0]])), ">", 0.8, "")]
    if cmp_:
        c = cmp_["coefficients"]
        names = list(c)
        if len(names) == 2:
            a, b = (np.array(c[n], float)[:, :3] for n in names)
            flips = np.nansum(np.sign(a) * np.sign(b) < 0)
            out["hemiplegic strategies"] = [Cond("contributions to p1-p3 that change sign (of 21)", float(flips), ">", 0, "")]
    return out


def chapter6(an: dict) -> list[dict]:
    """Every Chapter 6 statement: the dissertation's prediction and verdict, our conditions, whether our runs
    reproduce its finding (``agrees``: True, False, or None when its runs have not finished), the margin."""
    checks: dict[str, list[Cond] | None] = {}
    checks.update(_single_checks(an))
    checks["one side"] = _one_side(an)
    checks["SG after a shift"] = _sg_shift(an)
    checks["synergies"] = _synergies(an)
    checks.update(_abd(an))
    checks["preparatory, by the network"] = _network_prep(an)
    checks.update(_hydrostat(an))
    checks["extreme postures"] = _extreme_postures(an)
    checks["Halle's vowels"] = _halle(an)
    checks["geniohyoid line"] = _geniohyoid(an)
    checks.update(_split(an))
    checks.update(_hemiplegia(an))
    rows = []
    for st in T.CHAPTER_6:
        conds = checks.get(st["id"]) or None
        # a measure that cannot be taken on this mesh (NaN: e.g. no dorsal middle and sides) judges nothing
        measurable = conds is not None and all(np.isfinite(c.value) for c in conds)
        agrees = all(c.ok for c in conds) if measurable else None
        weakest = min(conds, key=lambda c: c.margin) if measurable else None
        status = "checked" if measurable else ("waiting for runs" if conds is None else "not measurable")
        rows.append({**st, "agrees": agrees, "status": status, "conditions": [c.text() for c in conds or []],
                     "margin": None if weakest is None else weakest.text(),
                     # our verdict on the prediction itself: the dissertation's, or its opposite where we disagree
                     "held_here": None if agrees is None else (st["held"] if agrees else not st["held"])})
    return rows


def summary(rows: list[dict]) -> dict:
    """Counts for the report's summary: validation (not calibrated) and calibration apart."""
    out = {}
    for kind, calibrated in (("validation", False), ("calibration", True)):
        sel = [r for r in rows if r["calibrated"] == calibrated]
        out[kind] = {"statements": len(sel), "agree": sum(r["agrees"] is True for r in sel),
                     "disagree": sum(r["agrees"] is False for r in sel),
                     "waiting": sum(r["status"] == "waiting for runs" for r in sel),
                     "not_measurable": sum(r["status"] == "not measurable" for r in sel)}
    return out


def table_5_7_chance(patterns: list, design_levels: np.ndarray, *, draws: int = 20000, seed: int = 0) -> dict:
    """Table 5.7 against chance: how many of the 98 entries equal the dissertation's when the 14 patterns are
    runs drawn at random from the design, compared by the same rule as ours (per parameter, the better of
    min/max as they are and swapped, since a component's sign is arbitrary). Returns our count, the chance
    mean, its 95th percentile and the share of random draws at least as good as ours (a p-value)."""
    keys = [(f"p{j}", s) for s in ("min", "max") for j in range(1, 8)]
    D = np.array([T.TABLE_5_7[k] for k in keys])  # (14, 7)

    def score(P):  # P (..., 14, 7)
        eq = np.isclose(P, D, atol=1e-9).sum(axis=-1)  # (..., 14)
        as_is = eq[..., :7] + eq[..., 7:]
        swapped = np.isclose(P[..., :7, :], D[7:], atol=1e-9).sum(-1) + np.isclose(P[..., 7:, :], D[:7], atol=1e-9).sum(-1)
        return np.maximum(as_is, swapped).sum(axis=-1)

    ours = {(p, s): a for p, s, a in patterns}
    P = np.array([ours[k] for k in keys], float)
    L = np.asarray(design_levels, float)
    rng = np.random.default_rng(seed)
    rand = score(L[rng.integers(0, len(L), size=(draws, 14))])
    got = int(score(P))
    return {"ours": got, "chance_mean": float(rand.mean()), "chance_p95": float(np.percentile(rand, 95)),
            "p_value": float((rand >= got).mean()), "draws": draws, "rule": "per parameter, min/max as they are or swapped"}
