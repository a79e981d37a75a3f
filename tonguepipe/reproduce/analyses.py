"""The analyses of the reproduction, each run when its studies are finished (Chapter 5's through
``tonguepipe.analysis.commands``, Chapter 6's posture measures and the inverse loop here).

Where D2 has not run yet, the analyses that the dissertation does on D2 run on D1 instead and say so
(``"on": "d1"``); the report marks those numbers as stand-ins.
"""

from __future__ import annotations

import json
from collections.abc import Callable

import numpy as np

from tonguepipe.atomic import atomic_write_text
from tonguepipe.errors import TonguepipeError
from tonguepipe.layout.model import ModelFiles, read_model_json
from tonguepipe.layout.study import StudyDir

from .measures import study_measures

RESULT_FILE = "analyses.json"
CHAPTER6_PARTS = ("single", "hydrostat", "abd-el-malek", "halle", "styloglossus", "inverse", "d1")


def _try(results: dict, name: str, fn: Callable[[], dict], say) -> None:
    try:
        results[name] = {"ok": fn()}
    except TonguepipeError as exc:
        results[name] = {"error": str(exc)}
        say(f"analysis {name}: {exc}")


def single_muscle_pca(d1) -> dict:
    """§6.1.3: PCA of the postures in which one muscle alone is active (a subset of D1)."""
    from tonguepipe.analysis.extremes import single_muscle
    from tonguepipe.analysis.pca import fit_pca
    from tonguepipe.analysis.postures import load_postures

    data = load_postures(str(d1))
    m = single_muscle(data.activations, data.controls)
    basis = fit_pca(data.X[m])
    return {"n_runs": int(m.sum()), "explained": basis.explained.tolist(), "n_for_99": basis.n_for(0.99),
            "n_for_100": basis.n_for(1.0 - 1e-9)}


def inverse_comparison(ctx) -> dict:
    """The inverse loop (Tables 6.1-6.2): each target, the predicted activations, and the re-simulated
    posture's parameters in P1 and its distance from the target."""
    from tonguepipe.analysis.postures import basis_of, load_postures

    info = json.loads((ctx.out / "derived" / "inverse.json").read_text())
    runs = load_postures(str(ctx.study_dir("inverse")))
    ref = load_postures(str(ctx.study_dir("d1")), subset=runs.subset, mesh_hash=runs.mesh_hash)
    basis = basis_of(ref, 7)
    from tonguepipe.studies import load_study

    labels = load_study(ctx.study_dir("inverse")).labels
    by_id = {rid: i for i, rid in enumerate(runs.run_ids)}
    ids = load_study(ctx.study_dir("inverse")).run_ids
    from .derived import target_measures

    out = {}
    for label, rid in zip(labels, ids, strict=True):
        t = info["targets"].get(label)
        if t is None or rid not in by_id:
            continue
        X = runs.X[by_id[rid]]
        achieved = basis.scores(X[None], 7)[0]
        target_X = basis.posture(np.array(t["params"]))
        rms = float(np.sqrt(((X - target_X).reshape(-1, 3) ** 2).sum(axis=1).mean()))
        meas = float(target_measures(X[None], runs.rest)[t["measure"]][0])
        out[label] = {**t, "achieved_params": achieved.tolist(), "rms_distance_mm": rms, "measure_achieved": meas}
    return out


def styloglossus_effects(ctx) -> dict:
    """§6.1.1, Fig. 6.22: SG's own effect after each jaw/hyoid shift, the shifted rest subtracted: surface rms
    and tip displacement (mm) per "shift/level" (the runs that failed are left out)."""
    from tonguepipe.store import open_results
    from tonguepipe.studies import load_study

    from .derived import SG_LEVELS, SG_SHIFTS

    folder = ctx.study_dir("styloglossus")
    labels = load_study(folder).labels
    with open_results(folder) as r:
        U = {lab: r.displacements(runs=[k])[0] for k, lab in enumerate(labels) if r.ok[k]}
        surf, tip = r.surface_nodes, int(np.argmax(r.points[:, 1]))
    out = {}
    for shift in SG_SHIFTS:
        base = 0.0 if shift == 0 else U.get(f"SG 0 MPa, shift {shift:g} mm")
        for level in SG_LEVELS[1:]:
            u = U.get(f"SG {level:g} MPa, shift {shift:g} mm")
            if u is None or base is None:
                continue
            d = u - base
            out[f"{shift:g}/{level:g}"] = {"rms": float(np.sqrt((np.linalg.norm(d[surf], axis=1) ** 2).mean())),
                                           "tip": float(np.linalg.norm(d[tip]))}
    return out


def model_facts(ctx) -> dict:
    """What the report needs of each model (its model.json): nodes, elements, the bone shift per mm."""
    out = {}
    for key in ("symmetric", "antisymmetric", "symmetric-hyoid", "halle"):
        if ModelFiles(ctx.model_dir(key)).model_json.is_file():
            m = read_model_json(ctx.model_dir(key))
            out[key] = {k: m.get(k) for k in ("n_nodes", "n_el", "mesh_hash", "scheme", "hyoid", "shift_per_mm")}
    return out


def _parts():
    from .parts import PARTS

    return PARTS


def run_analyses(ctx, say) -> dict:
    """Run every analysis whose inputs are finished; returns {name: {"ok": result} | {"error": msg}} and
    writes it to ``<out>/analyses.json``."""
    from tonguepipe.analysis import commands as A

    def s(name):
        return str(ctx.study_dir(name))

    # the analyses read the stores here; a part whose store is gone but which is archived keeps the archived
    # results (merged below), and the networks and extremes stay D2's once D2 has finished anywhere
    done = {n: ctx.has_store(n) for n in ("d1", "d2", "test", "single", "d3", "d4", "d5", "inverse")}
    fit = "d2" if ctx.complete("d2") else "d1"
    res: dict = {"_complete": {n: ctx.complete(n) for n in done}, "_fit": fit}
    if fit == "d2" and not done["d2"]:
        done["d1"] = False  # the D1-based analyses fitted on D2 come from the archive
    test = s("test") if done["test"] else None
    if done["d1"]:
        _try(res, "pca d1", lambda: A.pca(s("d1"), against=s("d2") if done["d2"] else None), say)
        _try(res, "regress d1", lambda: A.regress(s("d1"), against=s("d2") if done["d2"] else None, test=test), say)
        _try(res, f"nets {fit}", lambda: A.nets(s(fit), test=test, basis=s("d1")), say)
        _try(res, f"hull {fit}", lambda: A.hull(s(fit), against=s("d1") if fit == "d2" else None, test=test,
                                                basis=s("d1")), say)
        # Fig. 6.35 compares the symmetric single-muscle postures (those of D1) with the full design's.
        _try(res, f"extremes {fit}", lambda: A.extremes(s(fit), basis=s("d1")), say)
        _try(res, "single-muscle pca", lambda: single_muscle_pca(s("d1")), say)
    if done["d2"]:
        _try(res, "pca d2", lambda: A.pca(s("d2")), say)
        _try(res, "regress d2", lambda: A.regress(s("d2"), test=test, basis=s("d1")), say)
    if done["d3"]:
        _try(res, "pca d3", lambda: A.pca(s("d3"), n_components=14), say)
    if done["d4"]:
        _try(res, "pca d4", lambda: A.pca(s("d4"), against=s("d5") if done["d5"] else None), say)
        _try(res, "regress d4", lambda: A.regress(s("d4"), against=s("d5") if done["d5"] else None), say)
    if done["d2"] and done["d5"]:
        _try(res, "regress d2 vs d5", lambda: A.regress(s("d2"), basis=s("d1"), compare=s("d5"),
                                                        out=ctx.out / "analyses" / "hemiplegia"), say)
    if done["inverse"] and done["d1"]:
        _try(res, "inverse loop", lambda: inverse_comparison(ctx), say)
    if StudyDir(ctx.study_dir("styloglossus")).store.is_file():
        _try(res, "styloglossus effects", lambda: styloglossus_effects(ctx), say)
    res["models"] = model_facts(ctx)
    res["measures"] = part_measures(ctx)
    from tonguepipe.validation.diagnostics import study_diagnostics, summary

    diags = {}
    for part in sorted(p.name for p in _parts()):
        folder = ctx.study_dir(part)
        if StudyDir(folder).store.is_file():
            try:
                diags[part] = summary(study_diagnostics(folder))
            except TonguepipeError as exc:
                diags[part] = {"error": str(exc)}
    res["diagnostics"] = diags
    if ctx.archive is not None:
        res = merge_archived(res, ctx.archive.folder / RESULT_FILE)
    atomic_write_text(ctx.out / RESULT_FILE, json.dumps(res, indent=1, default=float) + "\n")
    return res


def part_measures(ctx) -> dict:
    """Chapter 6's posture measures per part: from its store, else from the archive's part (its store gone)."""
    measures = {}
    for part in CHAPTER6_PARTS:
        if StudyDir(ctx.study_dir(part)).store.is_file():
            try:
                labels, rows, status = study_measures(ctx.study_dir(part), ctx.progress(part))
                measures[part] = {"labels": labels, "measures": rows, "status": status}
            except TonguepipeError as exc:
                measures[part] = {"error": str(exc)}
        elif ctx.archive is not None and ctx.archived(part) and (kept := ctx.archive.measures(part)):
            measures[part] = kept
    return measures


def merge_archived(res: dict, archived_file) -> dict:
    """Keep the archived result of every analysis (and part's measures, diagnostics) not computed now, or
    computed now only as an error (its inputs' stores are gone): a finished part's numbers are never lost."""
    try:
        old = json.loads(archived_file.read_text())
    except (OSError, ValueError):
        return res
    for name, entry in old.items():
        if name.startswith("_"):
            continue
        if name in ("measures", "diagnostics", "models"):
            res[name] = {**entry, **{k: v for k, v in res.get(name, {}).items() if "error" not in v}}
        elif name not in res or ("error" in res[name] and "ok" in entry):
            res[name] = entry
    return res
