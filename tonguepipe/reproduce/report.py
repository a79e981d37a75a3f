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
from tonguepipe.layout.model import ModelFiles, read_model_json
from tonguepipe.layout.study import StudyDir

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
    # a "|" inside a cell (|u|, max |Δu|) would split it: written as "‖"
    out += ["| " + " | ".join(str(c).replace("|", "‖") for c in r) + " |" for r in rows]
    return out + [""]


def _figure(ctx, src: Path | None, name: str, caption: str) -> list[str]:
    """Copy a figure into figures/ and cite it; where its source is gone (a report rebuilt from the archive)
    the copy already there is cited."""
    dst = ctx.out / FIG_DIR / name
    if src is not None and Path(src).is_file():
        dst.parent.mkdir(parents=True, exist_ok=True)
        if Path(src).resolve() != dst.resolve():
            shutil.copyfile(src, dst)
    elif not dst.is_file():
        return []
    return [f"![{caption}]({FIG_DIR}/{name})", ""]


def _reason(ctx) -> str:
    """The one-line reason for a difference: the anatomy, and the mesh when it is not the working density."""
    for key in ("symmetric", "antisymmetric"):
        if ModelFiles(ctx.model_dir(key)).model_json.is_file():
            n = read_model_json(ctx.model_dir(key))["n_nodes"]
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
        if ModelFiles(ctx.model_dir(key)).model_json.is_file():
            model = read_model_json(ctx.model_dir(key))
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
    return lines + _table(["part", "state", "runs", "ok", "failed", "pending", "median solver s"], rows) + \
        _provenance(state)


def _provenance(state: dict) -> list[str]:
    """The archive's provenance (provenance.json): commit, command, date, machine, and per part its wall
    time, solver strategy, the solve paths used and the verification."""
    if not state.get("archive"):
        return []
    try:
        prov = json.loads((Path(state["archive"]) / "provenance.json").read_text())
    except (OSError, ValueError):
        return []
    m = prov.get("machine") or {}
    mem = m.get("memory_bytes")
    lines = ["## Provenance (`provenance.json`)", "",
             f"Commit {prov.get('git_commit')}, tonguepipe {prov.get('tonguepipe')}, {prov.get('date')}; command "
             f"`{prov.get('command')}`; machine: {m.get('cores')} cores, "
             f"{'–' if mem is None else f'{mem / 2**30:.0f} GiB'} memory, {m.get('platform')}.", ""]
    rows = []
    for name, p in (prov.get("parts") or {}).items():
        ver = (p.get("verification") or {}).get("text") or "none"
        paths = ", ".join(f"{k or '?'} {v}" for k, v in (p.get("solve_paths") or {}).items())
        rows.append([name, f"{p.get('wall_s', 0):.0f}", p.get("strategy", ""), paths, ver, p.get("archived", "")])
    return lines + _table(["part", "wall s", "strategy", "solve paths (runs)", "verification", "archived"], rows)


def section_mesh(ctx, state: dict) -> list[str]:
    from tonguepipe.validation import meshval as mv

    lines = ["## Mesh validation (§4.8, Tables 4.3-4.4, Figs. 4.10-4.14)", ""]
    folder = state.get("meshval")
    if not folder or not (Path(folder) / mv.RESULT_FILE).is_file():
        return lines + ["No mesh validation folder was given (`--meshval`): the mesh was chosen by hand.", ""]
    result = mv.read_result(folder)
    ours = [r for r in result["rows"] if "nodes" in r]
    rows = []
    for i in range(max(len(ours), len(T.MESHES))):
        d = T.MESHES[i] if i < len(T.MESHES) else None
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
        lines += _figure(ctx, fig, "pca-d1-postures.png", "D1: rest and mean ± 2σ along each component of P1")
    return lines


def _study_figure(ctx, part: str, kind: str, analysis_dir: Path | None = None) -> Path | None:
    """Issue 15's report figures for a study: ``postures`` (the components, from its pca_basis.npz) or
    ``single`` (each single-control run beside the rest shape). None where it cannot be drawn."""
    from tonguepipe.analysis import report as R
    from tonguepipe.errors import TonguepipeError
    from tonguepipe.store import open_results

    files = StudyDir(ctx.study_dir(part))
    if not files.store.is_file():
        return None
    try:
        with open_results(files.folder) as res:
            if kind == "postures":
                model = read_model_json(files.model.folder)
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
    lines += [f"{equal} of 98 entries equal the dissertation's as they stand. Reason for the rest: {_reason(ctx)}.", ""]
    lines += _table_5_7_chance(res["patterns"], fit)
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


def _table_5_7_chance(patterns: list, fit: str) -> list[str]:
    """Table 5.7 against a chance baseline: random runs of the same design, compared by the same rule."""
    from tonguepipe.studies import make_design

    from .verdicts import table_5_7_chance

    c = table_5_7_chance(patterns, make_design(fit.upper(), T.MUSCLES).levels)
    beats = c["ours"] > c["chance_p95"]
    return [f"Against chance ({c['rule']}): ours {c['ours']} of 98; 14 runs drawn at random from "
            f"{fit.upper()} ({c['draws']:,} draws) give {c['chance_mean']:.1f} on average, 95th percentile "
            f"{c['chance_p95']:.0f}; {c['p_value']:.1%} of the draws do as well as ours. "
            + ("**Above chance**" if beats else "**Not above chance**")
            + f" (margin over the 95th percentile: {c['ours'] - c['chance_p95']:+.0f} entries).", ""]


def _verdict(an: dict, statement: str) -> str:
    """"✓"/"✗" (does our run reproduce the dissertation's finding) and the weakest margin, for a table cell."""
    from .verdicts import chapter6

    row = next((r for r in chapter6(an) if r["id"] == statement), None)
    if row is None or row["agrees"] is None:
        return "–" if row is None or row["status"] == "waiting for runs" else row["status"]
    return f"{'✓' if row['agrees'] else '✗'} {row['margin']}"


def _measure_rows(an: dict, part: str) -> list[tuple[str, dict | None]]:
    m = an.get("measures", {}).get(part)
    if not m or "labels" not in m:
        return []
    return list(zip(m["labels"], m["measures"], strict=True))


def _tip(m: dict) -> str:
    return "(" + ", ".join(f"{v:+.2f}" for v in m["tip_u"]) + ")"


def section_single(ctx, state: dict, an: dict) -> list[str]:
    lines = ["## Single muscles (§6.1, Figs. 6.1-6.21)", ""]
    runs = _measure_rows(an, "single")
    if not runs:
        return lines + [f"Not run yet ({_pending(state, 'single')}).", ""]
    rows = []
    for lab, m in runs:
        if m is None:
            rows.append([lab, "failed", "", "", "", "", "", ""])
            continue
        muscle, side = lab.split()[0], lab.split()[-1]
        verdict = ""
        if side == "both":
            verdict = _verdict(an, f"{muscle} alone")
        rows.append([lab, _tip(m), f"{m['length']:+.2f}", f"{m['height']:+.2f}", f"{m['width']:+.2f}",
                     f"{m['dorsum']:+.2f}", f"{m['surface_rms']:.2f}", verdict])
    lines += _table(["run", "tip u (x, y, z) mm", "Δ length", "Δ height", "Δ width", "Δ dorsum", "surface rms",
                     "§6.1 check (both sides), weakest margin"], rows)
    lines += ["The dissertation (§6.1): " + "; ".join(f"**{k}** {v}" for k, v in T.SINGLE_MUSCLE.items()) + ". "
              "One-sided runs are \"the expected unilateral analogs\": compare the tip's x (left = +x).", ""]
    fig = _study_figure(ctx, "d1", "single")
    lines += _figure(ctx, fig, fig.name if fig else "report_single_muscle.png",
                     "each muscle alone at 0.35 MPa (both sides, from D1), seen from the right")
    lines += ["The check is the dissertation's statement; the phantom was calibrated on these seven (docs/anatomy.md), "
              "so they are calibration, not validation.", ""]
    sp = _ok(an, "single-muscle pca")
    if sp:
        lines += [f"§6.1.3: the {sp['n_runs']} single-muscle postures of D1 need {sp['n_for_100']} components for "
                  f"all their variance (dissertation: {T.SINGLE_PCA_N100}). Not a check: {sp['n_runs']} postures "
                  f"about their mean span at most {sp['n_runs'] - 1} directions, so this follows from arithmetic; "
                  "§6.1.3's comparison is the range below.", ""]
    ext = _ok(an, f"extremes {an.get('_fit', 'd2')}")
    if ext and ext.get("single"):
        for name, frac in ext["single"].items():
            lines += [f"Range of {name} as a fraction of the full design's, p1-p7: "
                      + " ".join(f"{v:.2f}" for v in frac) + f" (dissertation, Fig. 6.35: "
                      f"{T.SINGLE_RANGE_FRACTION[0]:.0%}-{T.SINGLE_RANGE_FRACTION[1]:.0%}). §6.1.3's finding, single "
                      f"muscles reach only part of the range: {_verdict(an, 'synergies')}.", ""]
    return lines


def section_styloglossus(ctx, state: dict, an: dict) -> list[str]:
    lines = ["## Styloglossus after a jaw/hyoid shift (§6.1.1, Fig. 6.22)", ""]
    effect = _ok(an, "styloglossus effects")
    if effect is None:
        return lines + [f"Not run yet ({_pending(state, 'styloglossus')}).", ""]
    rows = []
    for shift in SG_SHIFTS:
        for level in SG_LEVELS[1:]:
            e = effect.get(f"{shift:g}/{level:g}")
            rows.append([f"{shift:g} mm", f"{level:g} MPa", *((f"{e['rms']:.3f}", f"{e['tip']:.3f}") if e else
                                                              ("run failed", ""))])
    lines += _table(["jaw/hyoid shift", "SG", "SG's own effect: surface rms (mm)", "at the tip (mm)"], rows)
    return lines + ["Dissertation: SG has a greater effect after the 5 mm shift, more after 10 mm, and more at 0.7 "
                    f"than at 0.35 MPa. Ours: {_verdict(an, 'SG after a shift')}.", ""]


def section_hydrostat(ctx, state: dict, an: dict) -> list[str]:
    lines = ["## Hydrostat predictions (§6.2.2, Kier and Smith 1985) and the inverse loop (Tables 6.1-6.2)", ""]
    runs = dict((lab, m) for lab, m in _measure_rows(an, "hydrostat") if m)
    if runs:
        rows = [[lab, _tip(m), f"{m['length']:+.2f}", f"{m['dorsum']:+.2f}", f"{m['tip_rise']:+.2f}"]
                for lab, m in runs.items()]
        lines += _table(["activation", "tip u", "Δ length", "Δ dorsum", "Δ tip over dorsum"], rows)
        lines += _table(["statement (Kier and Smith 1985)", "the dissertation found", "ours: its finding reproduced?"],
                        [[st["prediction"], st["finding"], _verdict(an, st["id"])] for st in T.CHAPTER_6
                         if st["id"] in ("elongation", "shortening", "bending", "TV with SL, IL")])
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
    rows = [[st["prediction"], st["finding"], _verdict(an, st["id"])] for st in T.CHAPTER_6
            if st["section"].startswith("§6.2.1")]
    lines += _table(["Abd-El-Malek predicted", "the dissertation found", "ours: its finding reproduced?"], rows)
    return lines + ["The dissertation found a substantial disparity: his patterns did not give his shapes, and the one "
                    "shape it matched, the preparatory stage, came from the network's activations (mostly VR, SL, TV; "
                    "Figs. 6.39-6.40), which the inverse loop's `prep` posture re-simulates here. A groove of "
                    "GG+HG+SG above 0.5 mm is ours *not* reproducing the disparity.", ""]


HALLE = "Halle's vowels"


def section_halle(ctx, state: dict, an: dict) -> list[str]:
    lines = ["## Halle's vowels (§6.2.3, Table 6.3)", ""]
    runs = dict((lab, m) for lab, m in _measure_rows(an, "halle") if m)
    facts = (an.get("models") or {}).get("halle") or {}
    if facts:
        d = (facts.get("shift_per_mm") or {}).get("hyoid")
        if d:
            ang = np.degrees(np.arctan2(d[2], d[1]))
            lines += [f"Geniohyoid proxy: the hyoid moves 5 mm along ({d[0]:.3f}, {d[1]:.3f}, {d[2]:.3f}), "
                      f"anterior and {'superior' if d[2] > 0 else 'inferior'} ({ang:+.1f}°; the dissertation: "
                      "anterior-superior along the geniohyoid, Fig. 6.53).", ""]
    if not runs:
        return lines + [f"Not run yet ({_pending(state, 'halle')}).", ""]
    rows = [[v, _tip(m), f"{m['dorsum']:+.2f}", f"{m['tip_rise']:+.2f}"] for v, m in runs.items()]
    lines += _table(["vowel", "tip u", "Δ dorsum", "Δ tip over dorsum"], rows)
    from .verdicts import chapter6

    row = next(r for r in chapter6(an) if r["id"] == "Halle's vowels")
    lines += _table(["the dissertation's description of its runs", "ours"],
                    [[c.split(" (margin")[0], c] for c in row["conditions"]])
    return lines + [f"Halle predicted the vowels' postures; the dissertation found none closely resembles its vowel "
                    f"and described its runs as above. Ours reproduce that description: {_verdict(an, HALLE)}.", ""]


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
    return lines + [f"Dissertation{note}: both sets cover the same range in 6 of the 7 parameters (all but p5), so no "
                    f"functional split (Perkell's prediction fails); ours: {_verdict(an, 'intrinsic/extrinsic split')}. "
                    f"The intrinsic-only postures have the greater range in all seven; ours: "
                    f"{_verdict(an, 'intrinsic range')}.", ""]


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


def section_verdicts(ctx, state: dict, an: dict) -> list[str]:
    """Chapter 6, statement by statement: the prediction, the dissertation's own verdict, ours, the margin;
    the statements the phantom was calibrated on counted apart."""
    from .verdicts import chapter6, summary

    rows = chapter6(an)
    n = summary(rows)
    v, c = n["validation"], n["calibration"]
    lines = ["## Chapter 6 against the dissertation's verdicts", "",
             f"**Validation** ({v['statements']} statements the phantom was not tuned on): our runs reproduce the "
             f"dissertation's finding in {v['agree']}, not in {v['disagree']}; {v['waiting']} wait for runs"
             + (f", {v['not_measurable']} cannot be measured on this mesh" if v["not_measurable"] else "") + ". "
             f"**Calibration** ({c['statements']} statements: {', '.join(r['id'] for r in rows if r['calibrated'])}): "
             f"{c['agree']} reproduced, {c['disagree']} not, {c['waiting']} waiting. The phantom's generator was "
             "changed until the calibration statements held (docs/anatomy.md, \"Calibration against the "
             "dissertation\"), so they show the calibration worked, not that the model is right.", ""]
    table = []
    for r in rows:
        ours = r["status"] if r["agrees"] is None else (
            ("reproduced" if r["agrees"] else "**not reproduced**") + "; the prediction "
            + ("holds" if r["held_here"] else "fails") + " here")
        table.append([r["id"], r["section"], f"{r['prediction']} ({r['by']})",
                      ("holds: " if r["held"] else "fails: ") + r["finding"], ours, r["margin"] or "–",
                      "calibration" if r["calibrated"] else "validation"])
    lines += _table(["statement", "§", "predicted (by)", "the dissertation found", "we find", "weakest margin",
                     "counts as"], table)
    return lines + ["Each check's conditions are in `verdicts.json`; the thresholds are "
                    "`tonguepipe/reproduce/verdicts.py`'s (0.5 mm for a movement, 20 % of SL's tip motion for "
                    "\"practically no effect\", 0.1 MPa for a muscle involved in a posture).", ""]


def write_report(ctx, state: dict) -> tuple[Path, Path]:
    """Write ``report.md`` and ``report.html`` into the reproduction folder."""
    from tonguepipe.analysis.report import markdown_to_html

    an = state.get("analyses") or {}
    from .verdicts import chapter6

    lines = section_provenance(ctx, state) + section_verdicts(ctx, state, an) + section_mesh(ctx, state)
    for section in (section_pca, section_regressions, section_extremes, section_single, section_styloglossus,
                    section_hydrostat, section_abd, section_halle, section_intrinsic, section_hemiplegia,
                    section_diagnostics):
        lines += section(ctx, state, an)
    atomic_write_text(ctx.out / "verdicts.json", json.dumps(chapter6(an), indent=1, default=float) + "\n")
    md = "\n".join(lines) + "\n"
    md_path = atomic_write_text(ctx.out / "report.md", md)
    html_path = atomic_write_text(ctx.out / "report.html", markdown_to_html(md, "tonguepipe: reproduction report",
                                                                            ctx.out))
    return md_path, html_path
