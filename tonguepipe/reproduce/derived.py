"""Designs that the reproduction makes itself, as design CSVs for ``tonguepipe.studies`` (design ``csv``).

Each builder takes the model's controls and the folders of the finished studies it needs, and returns
(CSV text, notes): the notes are kept in ``<out>/derived/<part>.json`` for the report.

* :func:`styloglossus_csv` (§6.1.1, Fig. 6.22): jaw and hyoid shifted {0, 5, 10} mm anterior and inferior,
  then SG at {0, 0.35, 0.7} MPa (the shifted rest postures included, so SG's own effect after each shift
  is a difference of two runs);
* :func:`d3_csv` (§5.5): the 14 activation patterns at the extremes of D2 *projected on D1's basis P1*
  (Table 5.7's rule), every left × right pair plus each pattern on one side only: 224 rows;
* :func:`inverse_csv` (§6.2.2, Tables 6.1-6.2, Figs. 6.39-6.40): target postures chosen inside D2's range
  in P1, the activations a 20-7 network trained on D2 predicts for them, to be re-simulated.
"""

from __future__ import annotations

import csv
import io
from pathlib import Path

import numpy as np

from tonguepipe.activation import FULL_ACTIVATION_MPA
from tonguepipe.errors import ValidationError

#: §6.1.1: the jaw/hyoid shifts (mm, applied as (0, s, -s)) and the SG levels (MPa) of Fig. 6.22: rest,
#: full activation and twice it.
SG_SHIFTS = (0.0, 5.0, 10.0)
SG_LEVELS = (0.0, FULL_ACTIVATION_MPA, 2 * FULL_ACTIVATION_MPA)
#: How far from D2's centre (in P1) towards the most extreme D2 posture an inverse-loop target lies: a
#: linear measure is largest over the convex hull at one of its vertices (a D2 run), so the target is
#: taken just inside the hull, where no run sits.
TARGET_FRACTION = 0.9


def design_csv(controls, rows: list[tuple[str, float | None, dict[str, float]]]) -> str:
    """A design CSV: label, shift_mm, then one column per control (MPa)."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["label", "shift_mm", *controls])
    for label, shift, levels in rows:
        w.writerow([label, "" if shift is None else repr(float(shift)),
                    *(repr(float(levels.get(c, 0.0))) for c in controls)])
    return buf.getvalue()


def styloglossus_csv(controls, studies: dict[str, Path]) -> tuple[str, dict]:
    if "SG" not in controls:
        raise ValidationError(f"styloglossus part: the model has no SG control ({', '.join(controls)})")
    rows = []
    for shift in SG_SHIFTS:
        for level in SG_LEVELS:
            if shift == 0 and level == 0:
                continue  # the rest posture
            rows.append((f"SG {level:g} MPa, shift {shift:g} mm", shift or None, {"SG": level}))
    return design_csv(controls, rows), {"shifts_mm": SG_SHIFTS, "levels_mpa": SG_LEVELS}


def d3_csv(controls, studies: dict[str, Path]) -> tuple[str, dict]:
    from tonguepipe.analysis.extremes import d3_patterns
    from tonguepipe.studies import make_design

    # the same rule and design as `study create D3 --from-study d2 --basis d1`
    P, tags, notes = d3_patterns(str(studies["d2"]), basis=str(studies["d1"]))
    design = make_design("D3", list(controls), patterns=(P, tags, notes))
    rows = [(design.labels[i], None, design.row_levels(i)) for i in range(design.n_runs)]
    distinct = len({tuple(np.round(r, 6)) for r in P})
    return design_csv(controls, rows), {"patterns": {t: p.tolist() for t, p in zip(tags, P, strict=True)},
                                        "distinct_patterns": distinct, **notes}


def d3_csv_from_archive(controls, archive) -> tuple[str, dict]:
    """D3 from an archived D2 (its store gone): the same rule on D2's archived scores in P1 and activations."""
    from tonguepipe.analysis.extremes import extreme_rows
    from tonguepipe.studies import make_design

    if archive is None or archive.part("d2") is None or not (archive.part_dir("d2") / "scores_P1.csv").is_file():
        raise ValidationError("d3: D2's store is gone and the archive holds no D2 scores in P1 to build D3 from")
    ids, S = archive.scores("d2", "P1")
    run_ids, _, A, _ = archive.runs("d2")
    by_id = {rid: A[i] for i, rid in enumerate(run_ids)}
    rows = extreme_rows(S)
    P = np.array([by_id[ids[i]] for _, _, i in rows])
    tags = [f"{p} {side}" for p, side, _ in rows]
    notes = {"patterns_from": "d2 (archived scores in P1)", "basis": "d1 (archived)"}
    design = make_design("D3", list(controls), patterns=(P, tags, notes))
    out = [(design.labels[i], None, design.row_levels(i)) for i in range(design.n_runs)]
    return design_csv(controls, out), {"patterns": {t: p.tolist() for t, p in zip(tags, P, strict=True)},
                                       "distinct_patterns": len({tuple(np.round(r, 6)) for r in P}), **notes}


# ------------------------------------------------------------------------------------------ inverse loop


def _tip_and_body(subset_points: np.ndarray) -> tuple[int, np.ndarray, np.ndarray, np.ndarray]:
    """In a surface subset (n, 3): the front-most node, the middle-third body nodes, and their dorsal
    medial and lateral nodes (as in :mod:`.measures`)."""
    y = subset_points[:, 1]
    tip = int(np.argmax(y))
    y0, y1 = y.min(), y.max()
    body = np.flatnonzero((y > y0 + (y1 - y0) / 3) & (y < y0 + 2 * (y1 - y0) / 3))
    B = subset_points[body]
    xm, half = 0.5 * (B[:, 0].min() + B[:, 0].max()), 0.5 * np.ptp(B[:, 0])
    upper = B[:, 2] > np.median(B[:, 2])
    off = np.abs(B[:, 0] - xm) / half
    return tip, body, body[upper & (off < 0.2)], body[upper & (off > 0.5) & (off < 0.8)]


def target_measures(X: np.ndarray, rest: np.ndarray) -> dict[str, np.ndarray]:
    """Per posture (rows of X, the stacked subset coordinates): the measures the targets maximise, as
    changes from ``rest``: tip forward (elongation), tip up, tip forward with the tip not lowered, minus
    the length (shortening), and the groove (Abd-El-Malek's preparatory stage)."""
    R = rest.reshape(-1, 3)
    tip, body, medial, lateral = _tip_and_body(R)
    P = X.reshape(len(X), -1, 3)
    U = P - R
    length = P[:, :, 1].max(axis=1) - P[:, :, 1].min(axis=1)
    groove = P[:, lateral, 2].mean(axis=1) - P[:, medial, 2].mean(axis=1)
    rest_groove = R[lateral, 2].mean() - R[medial, 2].mean()
    return {"tip_forward": U[:, tip, 1], "tip_up": U[:, tip, 2],
            "minus_length": -(length - (R[:, 1].max() - R[:, 1].min())), "groove": groove - rest_groove}


#: name -> (the measure maximised, a constraint (measure, lower bound) or None, description)
INVERSE_TARGETS = {
    "a": ("tip_forward", None, "maximum elongation"),
    "b": ("tip_forward", ("tip_up", 0.0), "maximum elongation without tongue-tip lowering"),
    "c": ("minus_length", None, "maximum shortening"),
    "d": ("tip_up", None, "maximum upward bending"),
    "prep": ("groove", None, "Abd-El-Malek's preparatory stage: lowered medial, raised lateral surface"),
}


def inverse_targets(d2: Path, d1: Path, *, seed: int = 0) -> dict:
    """Target postures in P1 (D1's basis, 7 parameters), inside D2's range, and the activations that a
    20-7 network trained on D2 (parameters -> activations, §5.3.2.2) predicts for them."""
    from tonguepipe.analysis.postures import basis_of, load_postures

    data = load_postures(str(d2))
    basis = basis_of(load_postures(str(d1), subset=data.subset, mesh_hash=data.mesh_hash), 7)
    return targets_from_scores(basis.scores(data.X, 7), data.activations, target_measures(data.X, data.rest),
                               data.run_ids, basis.mean, basis.components[:7], data.rest, data.controls, seed=seed)


def targets_from_scores(S, activations, meas: dict, run_ids, mean, components, rest, controls, *,
                        seed: int = 0) -> dict:
    """The inverse loop's targets from D2's scores in P1 (S), activations and target measures, and P1 (mean,
    components) with the rest posture on the surface subset: all the inverse loop needs of D2 and D1, which
    the archive keeps (a run that lost ``runs/`` continues from it)."""
    from tonguepipe.analysis.nets import BACKWARD_HIDDEN, train_net

    S, mean, components = np.asarray(S, float), np.asarray(mean, float), np.asarray(components, float)
    centre = S.mean(axis=0)
    net = train_net(S, np.asarray(activations, float), BACKWARD_HIDDEN, seed=seed, restarts=5, max_iter=3000)
    out = {}
    for name, (key, constraint, text) in INVERSE_TARGETS.items():
        ok = np.ones(len(S), bool) if constraint is None else np.asarray(meas[constraint[0]]) >= constraint[1]
        if not ok.any():
            continue
        best = int(np.flatnonzero(ok)[np.argmax(np.asarray(meas[key])[ok])])
        target = centre + TARGET_FRACTION * (S[best] - centre)
        X_t = (mean + target @ components)[None]
        acts = np.clip(net.predict(target[None])[0], 0.0, FULL_ACTIVATION_MPA)
        out[name] = {"description": text, "measure": key, "params": target.tolist(),
                     "measure_target": float(target_measures(X_t, rest)[key][0]),
                     "nearest_run": str(run_ids[best]), "activations": acts.tolist()}
    return {"controls": list(controls), "targets": out, "fraction": TARGET_FRACTION,
            "network": {"hidden": list(BACKWARD_HIDDEN), "seed": net.seed, "epochs": net.n_iter}}


def inverse_targets_from_archive(archive, *, seed: int = 0) -> dict:
    """:func:`targets_from_scores` on the archived D2 (scores in P1, activations, target measures) and D1
    (basis_P1.npz: P1 and the rest posture)."""
    import csv as _csv

    need = [archive.part_dir("d2") / "scores_P1.csv", archive.part_dir("d2") / "target_measures.csv",
            archive.part_dir("d1") / "basis_P1.npz"]
    missing = [str(p) for p in need if not p.is_file()]
    if missing:
        raise ValidationError(f"inverse part: D2's or D1's store is gone and the archive lacks {missing[0]}")
    ids, S = archive.scores("d2", "P1")
    run_ids, _, A, controls = archive.runs("d2")
    by_id = {rid: A[i] for i, rid in enumerate(run_ids)}
    with open(need[1], newline="") as f:
        rows = list(_csv.reader(f))
    meas_by = {r[0]: [float(v) for v in r[1:]] for r in rows[1:]}
    meas = {n: np.array([meas_by[i][k] for i in ids]) for k, n in enumerate(rows[0][1:])}
    with np.load(need[2]) as z:
        mean, comps, rest = z["mean"], z["components"][:7], z["rest"]
    return targets_from_scores(S, np.array([by_id[i] for i in ids]), meas, ids, mean, comps, rest, controls, seed=seed)


def inverse_csv(controls, studies: dict[str, Path]) -> tuple[str, dict]:
    return _inverse_design(controls, inverse_targets(studies["d2"], studies["d1"]))


def inverse_csv_from_archive(controls, archive) -> tuple[str, dict]:
    return _inverse_design(controls, inverse_targets_from_archive(archive))


def _inverse_design(controls, info: dict) -> tuple[str, dict]:
    if list(info["controls"]) != list(controls):
        raise ValidationError(f"inverse part: D2's controls {info['controls']} are not the model's {controls}")
    rows = [(name, None, dict(zip(controls, t["activations"], strict=True))) for name, t in info["targets"].items()]
    return design_csv(controls, rows), info
