"""The reproduction report: every number the dissertation reports beside ours, the difference, and where they
differ the reason in one line. ``report.md`` and its self-contained twin ``report.html`` (figures inlined
as data URIs by ``tonguepipe.analysis.report.markdown_to_html``, issue 15's converter).

A section whose studies have not run yet says so and how many runs it waits for; numbers computed on a
stand-in (D1 where the dissertation used D2) are marked.
"""

from __future__ import annotations

import datetime as dt
import json
import shutil
from pathlib import Path

import numpy as np

from tonguepipe.atomic import atomic_write_text

from . import dissertation as T
from .derived import SG_LEVELS, SG_SHIFTS

FIG_DIR = "figures"
MESH_REASON = "mesh density"
ANATOMY = "phantom anatomy (a procedural tongue, not the Visible Human segmentation)"


def _f(v, digits: int = 4) -> str:
    if v is None or (isinstance(v, float) and not np.isfinite(v)):
        return "–"
    if isinstance(v, (int, np.integer)):
        return f"{int(v):,}"
    return f"{float(v):.{digits}f}"


def _table(headers: list[str], rows: list[list]) -> list[str]:
    out = ["| " + " | ".join(headers) + " |", "|" + "---|" * len(headers)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return out + [""]


def _figure(ctx, src: Path, name: str, caption: str) -> list[str]:
    if not src.is_file():
        return []
    dst = ctx.out / FIG_DIR / name
    dst.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(src, dst)
    return [f"![{caption}]({FIG_DIR}/{name})", ""]


def _reason(ctx) -> str:
    """The one-line reason for a difference: the anatomy, and the mesh when it is not the working density."""
    for key in ("symmetric", "antisymmetric"):
        mj = ctx.model_dir(key) / "model.json"
        if mj.is_file():
            n = json.loads(mj.read_text())["n_nodes"]
            return f"{ANATOMY}; mesh of {n:,} nodes (the dissertation's: 46,490)"
    return ANATOMY


def _ok(analyses: dict, name: str) -> dict | None:
    entry = analyses.get(name) or {}
    return entry.get("ok")


def _pending(state: dict, *parts: str) -> str:
    bits = []
    for p in parts:
        s = state["parts"].get(p)
        if s is None:
            bits.append(f"{p}: not selected")
        elif s.get("state") != "done":
            bits.append(f"{p}: {s.get('state')}, {s.get('pending', s.get('runs', 0))} runs to go")
    return "; ".join(bits)


# ------------------------------------------------------------------------------------------ sections


def section_provenance(ctx, state: dict) -> list[str]:
    from importlib.metadata import PackageNotFoundError, version

    try:
        ver = version("tonguepipe")
    except PackageNotFoundError:
        ver = "unknown"
    model = {}
    for key in ("symmetric", "antisymmetric"):
        mj = ctx.model_dir(key) / "model.json"
        if mj.is_file():
            model = json.loads(mj.read_text())
            break
    lines = ["# Reproduction of the dissertation's studies on the validated mesh", "",
             f"tonguepipe {ver}, {dt.datetime.now().strftime('%Y-%m-%d %H:%M')}. Mesh: `{ctx.mesh}` "
             f"({_f(model.get('n_nodes'))} nodes, {_f(model.get('n_el'))} elements; the dissertation's working "
             f"mesh: 46,490 nodes, 245,223 elements). Anatomy: `{ctx.anatomy}`. Solver: the bundled solver "
             "(FEBio 4.11's algorithms, matching FEBio to the log's 12 digits: docs/validation.md).",
             "", "Where our numbers differ, the usual reasons are the " + ANATOMY + " and the mesh; the "
             "reason column names the one that applies.", "", "## Parts", ""]
    rows = []
    for name, s in state["parts"].items():
        rows.append([name, s.get("state", ""), _f(s.get("runs", 0)), _f(s.get("ok", 0)), _f(s.get("failed", 0)),
                     _f(s.get("pending", 0)), _f(s.get("median_solver_s"), 1)])
    return lines + _table(["part", "state", "runs", "ok", "failed", "pending", "median solver s"], rows)


def section_mesh(ctx, state: dict) -> list[str]:
    from tonguepipe.validation import meshval as mv

    lines = ["## Mesh validation (§4.8, Tables 4.3-4.4, Figs. 4.10-4.14)", ""]
    folder = state.get("meshval")
    if not folder or not (Path(folder) / mv.RESULT_FILE).is_file():
        return lines + ["No mesh validation folder was given (`--meshval`): the mesh was chosen by hand.", ""]
    result = mv.read_result(folder)
    ours = [r for r in result["rows"] if "nodes" in r]
    rows = []
    for i in range(max(len(ours), len(mv.DISSERTATION_MESHES))):
        d = mv.DISSERTATION_MESHES[i] if i < len(mv.DISSERTATION_MESHES) else None
        o = ours[i] if i < len(ours) else None
        rows.append([
            _f(d[0]) if d else "", _f(d[1]) if d and d[1] else "", " ".join(f"{v:.2f}" for v in d[2]) if d else "",
            _f(o["nodes"]) if o else "", _f(o["elements"]) if o else "",
            " ".join(f"{v:.2f}" for v in o["tip_xyz"]) if o else "",
            " ".join(f"{v:+.3f}" for v in o["full"]["tip_u"]) if o and "tip_u" in o.get("full", {}) else "",
            "yes" if o and o.get("selected") else "",
        ])
    lines += _table(["diss. nodes", "diss. elements", "diss. tip (Table 4.4)", "our nodes", "our elements",
                     "our tip", "our tip u at 0.35 MPa", "selected"], rows)
    sel = result.get("selected")
    lines += [f"Selected: **{_f(sel['nodes']) if sel else '–'} nodes** (the dissertation: 46,490), by §4.8's rule: "
              "the coarsest mesh from which every finer mesh's front-most-node displacement is within "
              f"{result['tolerances_mm']['full']} mm (x, y, z; full) and {result['tolerances_mm']['half']} mm "
              "(half activation) of the finest mesh's. Reason for any difference: " + ANATOMY + "; our series "
              f"is {len(ours)} meshes, finest {_f(result['finest']['nodes']) if result.get('finest') else '–'} nodes.",
              "", "Full table: `" + str(Path(folder) / "meshval.md") + "`.", ""]
    for key, cap in (("tip", "front-most node displacement"), ("sl_volume", "SL volume"),
                     ("stress", "tip-region stress"), ("box", "tip-region volume")):
        from tonguepipe.validation.plots import FIGURES

        lines += _figure(ctx, Path(folder) / FIGURES[key], FIGURES[key], cap)
    return lines


def section_pca(ctx, state: dict, an: dict) -> list[str]:
    lines = ["## Principal components (§5.2.3-5.2.5)", ""]
    rows = []
    d1, d2 = _ok(an, "pca d1"), _ok(an, "pca d2")

    def row(name, res, diss, reason):
        if res is None:
            rows.append([name, "–", "–", "–", "–", f"{diss['p1']} / {diss['first3']} / {diss['first7']}",
                         diss["n99"], _pending(state, "d1", "d2")])
            return
        e, c = res["explained"], res["cumulative"]
        ours = (100 * e[0], 100 * c[2], 100 * c[min(6, len(c) - 1)])
        diffs = " / ".join(f"{o - d:+.2f}" for o, d in zip(ours, (diss["p1"], diss["first3"], diss["first7"]),
                                                                strict=True))
        rows.append([name, f"{ours[0]:.2f}", f"{ours[1]:.2f}", f"{ours[2]:.2f}", res["n_for_99"],
                     f"{diss['p1']} / {diss['first3']} / {diss['first7']} (Δ {diffs})", diss["n99"],
                     "" if res["n_for_99"] == diss["n99"] else reason])

    row("D1 on P1", d1, T.PCA["D1 on P1"], _reason(ctx))
    row("D2 on P2", d2, T.PCA["D2 on P2"], _reason(ctx))
    row("D2 on P1", (d1 or {}).get("against"), T.PCA["D2 on P1"], _reason(ctx))
    lines += _table(["set", "p1 %", "first 3 %", "first 7 %", "for 99 %", "dissertation p1 / 3 / 7 %",
                     "diss. for 99 %", "reason / pending"], rows)
    if d1 and d1.get("against"):
        r = d1["against"]["variance_ratio"]
        lines += [f"D2 projected on D1's full basis keeps {r:.8f} of its variance (dissertation: > 0.999999).", ""]
    if d1:
        lines += _figure(ctx, Path(d1["out"]) / "pca_pareto.png", "pca-d1-pareto.png", "Pareto diagram of D1")
        fig = _study_figure(ctx, "d1", "postures", Path(d1["out"]))
        lines += _figure(ctx, fig, "pca-d1-postures.png", "D1: rest and mean ± 2σ along each component of P1") if fig else []
    return lines


def _study_figure(ctx, part: str, kind: str, analysis_dir: Path | None = None) -> Path | None:
    """Issue 15's report figures for a study: ``postures`` (the components, from its pca_basis.npz) or
    ``single`` (each single-control run beside the rest shape). None where it cannot be drawn."""
    from tonguepipe.analysis import report as R
    from tonguepipe.errors import TonguepipeError
    from tonguepipe.store import open_results

    folder = ctx.study_dir(part)
    if not (folder / "results.h5").is_file():
        return None
    try:
        with open_results(folder) as res:
            if kind == "postures":
                model = json.loads((folder / "model" / "model.json").read_text())
                return R.posture_figure(analysis_dir, res, model)
            out = ctx.out / FIG_DIR
            out.mkdir(parents=True, exist_ok=True)
            return R.single_muscle_figure(out, res)
    except (TonguepipeError, OSError, ValueError):
        return None


def _r2_table(title: str, names: list[str], ours: dict | None, ours_sets: list[str], diss: dict,
              diss_sets: list[str], reason: str, pending: str) -> list[str]:
    lines = [f"### {title}", ""]
    if ours is None:
        return lines + [f"Not computed yet ({pending}). Dissertation: " + "; ".join(
            f"{s}: {' '.join(f'{v:.4f}' for v in diss[s])}" for s in diss_sets), ""]
    headers = [""]
    for o, d in zip(ours_sets, diss_sets, strict=True):
        headers += [f"ours {o}", f"diss. {d}", "Δ"]
    rows = []
    for j, n in enumerate(names):
        row = [n]
        for o, d in zip(ours_sets, diss_sets, strict=True):
            v, w = ours[o][j], diss[d][j]
            row += [f"{v:.4f}", f"{w:.4f}", f"{v - w:+.4f}"]
        rows.append(row)
    return lines + _table(headers, rows) + [f"Differences: {reason}.", ""]


def section_regressions(ctx, state: dict, an: dict) -> list[str]:
    lines = ["## Statistical models (§5.3, Tables 5.1-5.6)", ""]
    rd1, rd2 = _ok(an, "regress d1"), _ok(an, "regress d2")
    fit = an.get("_fit", "d2")
    nets = _ok(an, f"nets {fit}")
    stand = "" if fit == "d2" else " (D2 not run yet: the networks are fitted on D1, a stand-in)"

    def sets(res, want):
        if res is None:
            return None, []
        names = res["sets"]
        found = []
        for w in want:
            hit = next((n for n in names if n == w or n.startswith(w)), None)
            if hit is None:
                return None, []
            found.append(hit)
        return res, found

    pend = _pending(state, "d1", "d2", "test")
    for title, res, want, diss, dsets, key, names in (
        ("Table 5.1: activations -> parameters, linear, fitted on D1", rd1, ["d1", "d2 −", "test"], T.TABLE_5_1,
         ["D1", "D2 - D1", "test"], "forward", T.PARAMS),
        ("Table 5.4: parameters -> activations, linear, fitted on D1", rd1, ["d1", "d2 −", "test"], T.TABLE_5_4,
         ["D1", "D2 - D1", "test"], "backward", T.MUSCLES),
        ("Table 5.2: activations -> parameters, linear, fitted on D2", rd2, ["d2", "test"], T.TABLE_5_2,
         ["D2", "test"], "forward", T.PARAMS),
        ("Table 5.5: parameters -> activations, linear, fitted on D2", rd2, ["d2", "test"], T.TABLE_5_5,
         ["D2", "test"], "backward", T.MUSCLES),
        ("Table 5.3: network 7-7-7, activations -> parameters" + stand, nets, [fit, "test"], T.TABLE_5_3,
         ["D2", "test"], "forward", T.PARAMS),
        ("Table 5.6: network 20-7, parameters -> activations" + stand, nets, [fit, "test"], T.TABLE_5_6,
         ["D2", "test"], "backward", T.MUSCLES),
    ):
        r, found = sets(res, want)
        if r is None and res is not None:  # some sets missing (e.g. no D2 - D1 yet): show what there is
            avail = [(w, n, d) for w, d in zip(want, dsets, strict=True)
                     for n in res["sets"] if n == w or n.startswith(w)]
            if avail:
                lines += _r2_table(title + " (partial)", list(names), res[key], [a[1] for a in avail], diss,
                                   [a[2] for a in avail], _reason(ctx), pend)
                continue
        lines += _r2_table(title, list(names), r[key] if r else None, found, diss, dsets, _reason(ctx), pend)
    return lines


def section_extremes(ctx, state: dict, an: dict) -> list[str]:
    fit = an.get("_fit", "d2")
    res = _ok(an, f"extremes {fit}")
    lines = ["## Extremes in P1 (Table 5.7) and D3 (§5.5)", ""]
    if res is None:
        return lines + [f"Not computed yet ({_pending(state, 'd1')}).", ""]
    if fit != "d2":
        lines += ["D2 has not run yet: these are the extremes of **D1** in P1 (a stand-in for D2's).", ""]
    rows, equal = [], 0
    for p, side, acts in res["patterns"]:
        d = T.TABLE_5_7[(p, side)]
        same = sum(abs(a - b) < 1e-9 for a, b in zip(acts, d, strict=True))
        equal += same
        rows.append([f"{p} {side}", " ".join(f"{a:g}" for a in acts), " ".join(f"{b:g}" for b in d), f"{same}/7"])
    lines += _table(["", "ours GG HG SG TV VR SL IL", "dissertation", "equal"], rows)
    lines += [f"{equal} of 98 entries equal the dissertation's (a PCA sign is arbitrary, so a min and a max may "
              f"swap). Reason for the rest: {_reason(ctx)}.", ""]
    d3 = _ok(an, "pca d3")
    if d3:
        lines += [f"D3 (224 rows): {d3['n_for_99']} components for > 99 % (dissertation: {T.D3_N99}).", ""]
    else:
        lines += [f"D3: not run yet ({_pending(state, 'd3')}); the dissertation needs {T.D3_N99} components.", ""]
    hull = _ok(an, f"hull {fit}")
    if hull:
        sets = "; ".join(f"{k}: {v['in_hull']} of {v['n']} inside the hull, {v['in_box']} inside the box"
                         for k, v in hull["sets"].items())
        lines += [f"Range of the sample (§5.4), in the {fit.upper()} hull in P1: {sets or 'no other set yet'} "
                  "(dissertation: D1 inside D2's range).", ""]
    return lines


def _measure_rows(an: dict, part: str) -> list[tuple[str, dict | None]]:
    m = an.get("measures", {}).get(part)
    if not m or "labels" not in m:
        return []
    return list(zip(m["labels"], m["measures"], strict=True))


def _tip(m: dict) -> str:
    return "(" + ", ".join(f"{v:+.2f}" for v in m["tip_u"]) + ")"


#: §6.1's statements as checks on the single-muscle measures (both sides): (muscle, check, what is checked).
SINGLE_CHECKS = {
    "GG": (lambda m: m["tip_u"][1] > 0.5 and m["tip_u"][2] < -0.5, "tip forward and down"),
    "HG": (lambda m: m["tip_u"][2] > 0 and m["tip_u"][1] < 0 and m["dorsum"] < 0, "dorsum down, tip up and back"),
    "SG": (lambda m: None, "tip moves < 20 % of SL's"),
    "TV": (lambda m: m["width"] < 0 and m["height"] > 0 and m["tip_u"][1] > 0, "narrower, taller, tip forward"),
    "VR": (lambda m: m["height"] < 0 and m["tip_u"][2] < -0.5, "flatter, tip down"),
    "SL": (lambda m: m["tip_u"][2] > 0.5, "tip up"),
    "IL": (lambda m: m["length"] < 0 and m["height"] > 0 and m["tip_u"][1] < 0 and m["tip_u"][2] < 0,
           "shorter, taller, tip back and down"),
}


def section_single(ctx, state: dict, an: dict) -> list[str]:
    lines = ["## Single muscles (§6.1, Figs. 6.1-6.21)", ""]
    runs = _measure_rows(an, "single")
    if not runs:
        return lines + [f"Not run yet ({_pending(state, 'single')}).", ""]
    both = {lab.split()[0]: m for lab, m in runs if lab.endswith("both") and m}
    sl = np.linalg.norm(both["SL"]["tip_u"]) if "SL" in both else np.nan
    rows = []
    for lab, m in runs:
        if m is None:
            rows.append([lab, "failed", "", "", "", "", "", ""])
            continue
        muscle, side = lab.split()[0], lab.split()[-1]
        verdict = ""
        if side == "both":
            check, what = SINGLE_CHECKS[muscle]
            ok = (np.linalg.norm(m["tip_u"]) < 0.2 * sl) if muscle == "SG" else check(m)
            verdict = f"{'✓' if ok else '✗'} {what}"
        rows.append([lab, _tip(m), f"{m['length']:+.2f}", f"{m['height']:+.2f}", f"{m['width']:+.2f}",
                     f"{m['dorsum']:+.2f}", f"{m['surface_rms']:.2f}", verdict])
    lines += _table(["run", "tip u (x, y, z) mm", "Δ length", "Δ height", "Δ width", "Δ dorsum", "surface rms",
                     "§6.1 check (both sides)"], rows)
    lines += ["The dissertation (§6.1): " + "; ".join(f"**{k}** {v}" for k, v in T.SINGLE_MUSCLE.items()) + ". "
              "One-sided runs are \"the expected unilateral analogs\": compare the tip's x (left = +x).", ""]
    fig = _study_figure(ctx, "d1", "single")
    if fig is not None:  # drawn straight into figures/
        lines += [f"![each muscle alone at 0.35 MPa (both sides, from D1), seen from the right]({FIG_DIR}/{fig.name})", ""]
    sp = _ok(an, "single-muscle pca")
    if sp:
        lines += [f"§6.1.3: the {sp['n_runs']} single-muscle postures of D1 need {sp['n_for_100']} components for "
                  f"all their variance (dissertation: {T.SINGLE_PCA_N100}).", ""]
    ext = _ok(an, f"extremes {an.get('_fit', 'd2')}")
    if ext and ext.get("single"):
        for name, frac in ext["single"].items():
            lines += [f"Range of {name} as a fraction of the full design's, p1-p7: "
                      + " ".join(f"{v:.2f}" for v in frac) + f" (dissertation, Fig. 6.35: "
                      f"{T.SINGLE_RANGE_FRACTION[0]:.0%}-{T.SINGLE_RANGE_FRACTION[1]:.0%}).", ""]
    return lines


def section_styloglossus(ctx, state: dict, an: dict) -> list[str]:
    lines = ["## Styloglossus after a jaw/hyoid shift (§6.1.1, Fig. 6.22)", ""]
    runs = _measure_rows(an, "styloglossus")
    if not runs:
        return lines + [f"Not run yet ({_pending(state, 'styloglossus')}).", ""]
    from tonguepipe.store import open_results

    with open_results(ctx.study_dir("styloglossus")) as r:
        U = {lab: r.displacements(runs=[k])[0] for k, lab in enumerate(r_labels(ctx)) if r.ok[k]}
        surf = r.surface_nodes
        tip = int(np.argmax(r.points[:, 1]))
    rows = []
    effect = {}
    for shift in SG_SHIFTS:
        base = None if shift == 0 else U.get(f"SG 0 MPa, shift {shift:g} mm")
        for level in SG_LEVELS[1:]:
            u = U.get(f"SG {level:g} MPa, shift {shift:g} mm")
            if u is None or (shift and base is None):
                rows.append([f"{shift:g} mm", f"{level:g} MPa", "run failed", ""])
                continue
            d = u - (base if base is not None else 0.0)
            rms = float(np.sqrt((np.linalg.norm(d[surf], axis=1) ** 2).mean()))
            effect[(shift, level)] = rms
            rows.append([f"{shift:g} mm", f"{level:g} MPa", f"{rms:.3f}", f"{np.linalg.norm(d[tip]):.3f}"])
    lines += _table(["jaw/hyoid shift", "SG", "SG's own effect: surface rms (mm)", "at the tip (mm)"], rows)

    def verdict(pairs):
        have = [(a, b) for a, b in pairs if a in effect and b in effect]
        if not have:
            return "– (runs failed)"
        ok = all(effect[b] > effect[a] for a, b in have)
        return ("✓" if ok else "✗") + ("" if len(have) == len(pairs) else f" ({len(have)} of {len(pairs)} pairs ran)")

    by_shift = [((a, lv), (b, lv)) for lv in SG_LEVELS[1:] for a, b in ((0.0, 5.0), (5.0, 10.0))]
    by_level = [((sh, 0.35), (sh, 0.7)) for sh in SG_SHIFTS]
    lines += [f"Dissertation: SG has a greater effect after the 5 mm shift, more after 10 mm, and more at 0.7 than "
              f"at 0.35 MPa. Ours: grows with the shift {verdict(by_shift)}; with the level {verdict(by_level)}.", ""]
    return lines


def r_labels(ctx) -> list[str]:
    from tonguepipe.studies import load_study

    return load_study(ctx.study_dir("styloglossus")).labels


def section_hydrostat(ctx, state: dict, an: dict) -> list[str]:
    lines = ["## Hydrostat predictions (§6.2.2, Kier and Smith 1985) and the inverse loop (Tables 6.1-6.2)", ""]
    runs = dict((lab, m) for lab, m in _measure_rows(an, "hydrostat") if m)
    single = {lab.split()[0]: m for lab, m in _measure_rows(an, "single") if m and lab.endswith("both")}
    if runs:
        checks = []
        if "TV+VR" in runs:
            checks.append(("TV+VR: elongation (protrusion)", runs["TV+VR"]["length"] > 0, runs["TV+VR"]))
        if "SL+IL" in runs:
            checks.append(("SL+IL: shortening", runs["SL+IL"]["length"] < 0, runs["SL+IL"]))
        for combo, alone in (("SL+TV", "SL"), ("IL+TV", "IL")):
            if combo in runs and alone in single:
                checks.append((f"{combo}: body raised relative to {alone} alone",
                               runs[combo]["dorsum"] > single[alone]["dorsum"], runs[combo]))
        rows = [[t, _tip(m), f"{m['length']:+.2f}", f"{m['dorsum']:+.2f}", f"{m['tip_rise']:+.2f}", "✓" if ok else "✗"]
                for t, ok, m in checks]
        lines += _table(["prediction", "tip u", "Δ length", "Δ dorsum", "Δ tip over dorsum", "holds"], rows)
        lines += ["Dissertation: TV+VR protrude the tongue, SL+IL shorten it; SL and IL bend it even alone, TV "
                  "raises the body (and with IL increases the curvature).", ""]
    else:
        lines += [f"Hydrostat runs: not run yet ({_pending(state, 'hydrostat')}).", ""]
    inv = _ok(an, "inverse loop")
    if inv:
        rows = []
        for name, t in inv.items():
            d = T.TABLE_6_2.get(name)
            rows.append([name, t["description"], " ".join(f"{a:.3f}" for a in t["activations"]),
                         " ".join(f"{a:.3f}" for a in d) if d else "–", f"{t['measure_target']:+.2f}",
                         f"{t['measure_achieved']:+.2f}", f"{t['rms_distance_mm']:.2f}"])
        lines += _table(["posture", "", "predicted GG HG SG TV VR SL IL (MPa)", "dissertation (Table 6.2)",
                         "target measure (mm)", "re-simulated", "surface rms to target (mm)"], rows)
        lines += ["Table 6.1's parameter values are in the dissertation's own P1 and do not transfer to ours "
                  "(another anatomy, another basis); the targets here are taken 90 % of the way from D2's centre "
                  "to its most extreme posture by each measure (derived.py).", ""]
    else:
        lines += [f"Inverse loop: not run yet ({_pending(state, 'inverse')}).", ""]
    return lines


def section_abd(ctx, state: dict, an: dict) -> list[str]:
    lines = ["## Abd-El-Malek's postures (§6.2.1)", ""]
    runs = _measure_rows(an, "abd-el-malek")
    if not runs:
        return lines + [f"Not run yet ({_pending(state, 'abd-el-malek')}).", ""]
    rows = [[lab, _tip(m), f"{m['groove']:+.2f}", f"{m['dorsum']:+.2f}", f"{m['tip_rise']:+.2f}"]
            for lab, m in runs if m]
    lines += _table(["activation", "tip u", "Δ groove (lateral over medial)", "Δ dorsum", "Δ tip over dorsum"], rows)
    return lines + ["Dissertation: GG+HG+SG should lower the medial and raise the lateral surface, +SL make a "
                    "trough, right SG + left IL throw the tip; the model reproduced only the preparatory stage, "
                    "and that with VR, SL and TV (Figs. 6.36-6.40).", ""]


def section_halle(ctx, state: dict, an: dict) -> list[str]:
    lines = ["## Halle's vowels (§6.2.3, Table 6.3)", ""]
    runs = dict((lab, m) for lab, m in _measure_rows(an, "halle") if m)
    mj = ctx.model_dir("halle") / "model.json"
    if mj.is_file():
        d = json.loads(mj.read_text()).get("shift_per_mm", {}).get("hyoid")
        if d:
            ang = np.degrees(np.arctan2(d[2], d[1]))
            lines += [f"Geniohyoid proxy: the hyoid moves 5 mm along ({d[0]:.3f}, {d[1]:.3f}, {d[2]:.3f}), "
                      f"anterior and {'superior' if d[2] > 0 else 'inferior'} ({ang:+.1f}°; the dissertation: "
                      "anterior-superior along the geniohyoid, Fig. 6.53).", ""]
    if not runs:
        return lines + [f"Not run yet ({_pending(state, 'halle')}).", ""]
    rows = [[v, _tip(m), f"{m['dorsum']:+.2f}", f"{m['tip_rise']:+.2f}"] for v, m in runs.items()]
    lines += _table(["vowel", "tip u", "Δ dorsum", "Δ tip over dorsum"], rows)
    checks = []
    if {"u", "o", "i"} <= runs.keys():
        checks.append(("[u]: tip lower than [o] (rest)", runs["u"]["tip_u"][2] < runs["o"]["tip_u"][2]))
        checks.append(("[i]: tip lower than [u]", runs["i"]["tip_u"][2] < runs["u"]["tip_u"][2]))
    if {"e", "i"} <= runs.keys():
        checks.append(("[e]: body higher than [i]", runs["e"]["dorsum"] > runs["i"]["dorsum"]))
    if {"a", "o"} <= runs.keys():
        checks.append(("[a]: slightly back from [o]", runs["a"]["tip_u"][1] < runs["o"]["tip_u"][1]))
    if runs and "ae" in runs:
        checks.append(("[æ]: tip most depressed", min(runs, key=lambda v: runs[v]["tip_u"][2]) == "ae"))
    lines += _table(["dissertation's description", "ours"], [[t, "✓" if ok else "✗"] for t, ok in checks])
    return lines


def section_intrinsic(ctx, state: dict, an: dict) -> list[str]:
    lines = ["## Intrinsic against extrinsic muscles (§6.2.4, Fig. 6.61)", ""]
    fit = an.get("_fit", "d2")
    ext = _ok(an, f"extremes {fit}")
    if not ext or "intrinsic only" not in ext:
        return lines + [f"Not computed yet ({_pending(state, 'd1')}).", ""]
    i, e = ext["intrinsic only"]["fraction"], ext["extrinsic only"]["fraction"]
    rows = [[f"p{j + 1}", f"{a:.2f}", f"{b:.2f}", "✓" if a > b else "✗"] for j, (a, b) in enumerate(zip(i, e, strict=True))]
    lines += _table(["parameter", "intrinsic-only range / full", "extrinsic-only range / full", "intrinsic larger"], rows)
    note = "" if fit == "d2" else " (on D1: D2 has not run yet)"
    return lines + [f"Dissertation: the intrinsic-only postures have the greater range in all seven parameters{note}.", ""]


def section_hemiplegia(ctx, state: dict, an: dict) -> list[str]:
    lines = ["## Hemiplegia: D4, D5 (§6.3, Tables 6.4-6.5)", ""]
    p4 = _ok(an, "pca d4")
    if not p4:
        return lines + [f"Not run yet ({_pending(state, 'd4')}).", ""]
    lines += [f"P4 (PCA of D4): {p4['n_for_99']} components for > 99 % (dissertation: {T.D4_N99}); p1 "
              f"{100 * p4['explained'][0]:.2f} %, first 7 {100 * p4['cumulative'][min(6, len(p4['cumulative']) - 1)]:.2f} %."]
    if p4.get("against"):
        lines += [f"D5 on P4: {p4['against']['n_for_99']} components for > 99 % (dissertation: {T.D5_ON_P4_N99})."]
    else:
        lines += [f"D5: not run yet ({_pending(state, 'd5')})."]
    lines += [""]
    rd4 = _ok(an, "regress d4")
    pend = _pending(state, "d5")
    for title, key, names, diss in (("Table 6.4: activations -> P4 parameters, fitted on D4", "forward", T.PARAMS, T.TABLE_6_4),
                                    ("Table 6.5: P4 parameters -> activations, fitted on D4", "backward", T.MUSCLES, T.TABLE_6_5)):
        if rd4 is None:
            lines += _r2_table(title, list(names), None, [], diss, list(diss), _reason(ctx), _pending(state, "d4"))
            continue
        sets = rd4["sets"]
        pairs = [(sets[0], "D4")] + [(s, "D5 - D4") for s in sets[1:] if "−" in s]
        vals = rd4[key]
        if key == "backward":  # D4's controls are the 14 sided ones; the left side carries the activation
            idx = [rd4["controls"].index(c) for c in rd4["controls"] if c.endswith("_L")]
            vals = {s: [v[k] for k in idx] for s, v in vals.items()}
        lines += _r2_table(title, list(names), vals, [p[0] for p in pairs], diss, [p[1] for p in pairs], _reason(ctx), pend)
    if _ok(an, "regress d2 vs d5"):
        out = Path(_ok(an, "regress d2 vs d5")["out"])
        for j in (1, 2, 3):
            lines += _figure(ctx, out / f"regress_coef_p{j}.png", f"hemiplegia-coef-p{j}.png",
                             f"normal against hemiplegic contributions to p{j} (Figs. 6.149-6.151)")
    return lines


def section_diagnostics(ctx, state: dict, an: dict) -> list[str]:
    lines = ["## Solid-mechanics diagnostics of the runs", ""]
    diags = an.get("diagnostics") or {}
    if not diags:
        return lines + ["No finished study yet.", ""]
    rows = []
    for part, d in diags.items():
        if "error" in d:
            rows.append([part, d["error"], "", "", "", ""])
        elif d.get("runs"):
            rows.append([part, _f(d["runs"]), f"{d['j_min_free']:.4f}", f"{d['j_max_free']:.4f}",
                         f"{100 * d['max_abs_volume_change']:.4f}", f"{d['j_min']:.4f}"])
    lines += _table(["part", "ok runs", "lowest J min*", "highest J max*", "largest abs. ΔV %",
                     "lowest J min, clamps too"],
                    rows)
    return lines + ["* over the elements that touch no fixed node. Per run: the datasets j_min, j_max, "
                    "j_min_free, j_max_free, volume_change, vm_peak, vm_peak_element, vm_peak_clamped of "
                    "`studies/<part>/results.h5` (computed at harvest); peak von Mises stresses are there "
                    "where a study records stresses (the mesh validation's do).", ""]


def write_report(ctx, state: dict) -> tuple[Path, Path]:
    """Write ``report.md`` and ``report.html`` into the reproduction folder."""
    from tonguepipe.analysis.report import markdown_to_html

    an = state.get("analyses") or {}
    lines = section_provenance(ctx, state) + section_mesh(ctx, state)
    for section in (section_pca, section_regressions, section_extremes, section_single, section_styloglossus,
                    section_hydrostat, section_abd, section_halle, section_intrinsic, section_hemiplegia,
                    section_diagnostics):
        if section is section_styloglossus and not (ctx.study_dir("styloglossus") / "results.h5").is_file():
            lines += ["## Styloglossus after a jaw/hyoid shift (§6.1.1, Fig. 6.22)", "",
                      f"Not run yet ({_pending(state, 'styloglossus')}).", ""]
            continue
        lines += section(ctx, state, an)
    md = "\n".join(lines) + "\n"
    md_path = atomic_write_text(ctx.out / "report.md", md)
    html_path = atomic_write_text(ctx.out / "report.html", markdown_to_html(md, "tonguepipe: reproduction report",
                                                                            ctx.out))
    return md_path, html_path
