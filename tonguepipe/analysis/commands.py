"""The analysis commands: read postures, call the pure functions, write tables and figures.

Each command loads its studies through :mod:`.postures` (ok runs only, exclusions counted) and writes
under ``<study>/analysis/`` (or ``out``): CSV and Markdown tables, PNG figures and a JSON summary.
"""

from __future__ import annotations

import json
import logging
import os
from pathlib import Path

import numpy as np

from tonguepipe.atomic import atomic_path
from tonguepipe.errors import AnalysisError

from . import extremes as ext
from . import hull as hull_mod
from . import plots
from .pca import DEFAULT_COMPONENTS, PCABasis, align_signs, parameter_ranges, project
from .postures import Postures, basis_of, load_postures, study_and_basis
from .regression import adjusted_r2, fit_linear, n_varying, new_patterns, regress_both, scale_to_unit
from .tables import atomic_write_text, write_table

log = logging.getLogger(__name__)

MAX_TABLE_COMPONENTS = 30


def _out_dir(data: Postures, out: str | os.PathLike | None) -> Path:
    if out is not None:
        d = Path(out)
    elif data.folder is not None:
        d = data.folder / "analysis"
    else:
        raise AnalysisError(f"{data.study}: no study folder known; pass out=")
    d.mkdir(parents=True, exist_ok=True)
    return d


def _params(k: int) -> list[str]:
    return [f"p{j + 1}" for j in range(k)]


def _save_basis(path: Path, basis: PCABasis, data: Postures, k: int) -> None:
    with atomic_path(path) as tmp:
        np.savez(tmp, mean=basis.mean, components=basis.components[:k], variances=basis.variances,
                 total_variance=basis.total_variance, node_ids=data.subset.node_ids, faces=data.subset.faces,
                 mesh_hash=data.mesh_hash, study=data.study)


# ----------------------------------------------------------------------------------------------- pca
def pca(study_dir, *, against=None, n_components: int = DEFAULT_COMPONENTS, out=None, figures: bool = True) -> dict:
    """PCA of a study (§5.2.3-5.2.4) and, with ``against``, that study projected onto this basis (§5.2.5).

    Writes pca_variance.{csv,md}, pca_pareto.png, pca_scores.csv, pca_ranges.{csv,md}, pca_basis.npz,
    pca_postures_pK.png (min/max of each parameter, right/front/top) and, with ``against``,
    pca_projection.{csv,md}, pca_projection_pareto.png and pca_ranges.png. Returns the numbers.
    """
    data = load_postures(study_dir)
    out_dir = _out_dir(data, out)
    basis = basis_of(data, n_components)
    k = n_components
    e, cum = basis.explained, basis.cumulative
    # The table stops at MAX_TABLE_COMPONENTS rows (the Pareto diagrams show 20); pca.json has them all.
    rows = [[f"p{i + 1}", basis.variances[i], 100 * e[i], 100 * cum[i]] for i in range(min(e.size, MAX_TABLE_COMPONENTS))]
    write_table(out_dir / "pca_variance", ["component", "variance_mm2", "percent", "cumulative_percent"], rows,
                title=f"Variance explained, PCA of {data.study} ({data.n_ok} runs, {data.subset.n_nodes} surface nodes)",
                note=data.exclusion_note() + f" Components for 99 %: {basis.n_for(0.99)}; kept: {k}.")
    S = basis.scores(data.X, k)
    _write_scores(out_dir / "pca_scores.csv", data.run_ids, S)
    rng = parameter_ranges(S)
    rest = basis.scores(data.rest[None], k)[0]
    write_table(out_dir / "pca_ranges", ["parameter", "min", "max", "rest"],
                [[p, rng[0, j], rng[1, j], rest[j]] for j, p in enumerate(_params(k))],
                title=f"Parameter ranges of {data.study} on its own basis (mm)")
    _save_basis(out_dir / "pca_basis.npz", basis, data, k)
    result = {
        "study": data.study, "n_runs": data.n_runs, "n_used": data.n_ok, "excluded": dict(data.excluded),
        "n_surface_nodes": data.subset.n_nodes, "n_components": k,
        "explained": e.tolist(), "cumulative": cum.tolist(), "n_for_99": basis.n_for(0.99),
        "ranges": rng.tolist(), "out": str(out_dir),
    }
    if figures:
        plots.pareto(e, out_dir / "pca_pareto.png", title=f"{data.study}: variance per component")
        _posture_figures(out_dir, basis, S, rest, data, k)
    if against is not None:
        other = load_postures(against, subset=data.subset, mesh_hash=data.mesh_hash)
        pr = project(basis, other.X)
        rows = [[f"p{i + 1}", pr.variances[i], 100 * pr.explained[i], 100 * pr.cumulative[i]]
                for i in range(min(pr.explained.size, MAX_TABLE_COMPONENTS))]
        write_table(out_dir / "pca_projection", ["component", "variance_mm2", "percent", "cumulative_percent"], rows,
                    title=f"{other.study} projected onto the basis of {data.study}",
                    note=other.exclusion_note() + f" Total-variance ratio (projected / original): {pr.variance_ratio:.8f}."
                    f" Components for 99 %: {pr.n_for(0.99)}.", digits=4)
        other_rng = parameter_ranges(pr.scores[:, :k])
        result["against"] = {
            "study": other.study, "n_runs": other.n_runs, "n_used": other.n_ok, "excluded": dict(other.excluded),
            "variance_ratio": pr.variance_ratio, "explained": pr.explained.tolist(),
            "cumulative": pr.cumulative.tolist(), "n_for_99": pr.n_for(0.99), "ranges": other_rng.tolist(),
        }
        if figures:
            plots.pareto(pr.explained, out_dir / "pca_projection_pareto.png",
                         title=f"{other.study} on the basis of {data.study}")
            plots.ranges({data.study: rng, other.study: other_rng}, out_dir / "pca_ranges.png",
                         title=f"Parameter ranges on the basis of {data.study}")
    elif figures:
        plots.ranges({data.study: rng}, out_dir / "pca_ranges.png", title=f"Parameter ranges of {data.study}")
    _write_json(out_dir / "pca.json", result)
    return result


def _write_scores(path: Path, run_ids: np.ndarray, S: np.ndarray) -> None:
    lines = ["run_id," + ",".join(_params(S.shape[1]))]
    lines += [f"{r}," + ",".join(repr(float(v)) for v in row) for r, row in zip(run_ids, S, strict=True)]
    atomic_write_text(path, "\n".join(lines) + "\n")


def _write_json(path: Path, obj: dict) -> None:
    atomic_write_text(path, json.dumps(obj, indent=1, default=float) + "\n")


def _posture_figures(out_dir: Path, basis: PCABasis, S: np.ndarray, rest: np.ndarray, data: Postures, k: int) -> None:
    """The postures at each parameter's min and max, the others at their rest values (§5.2.3.1)."""
    n = data.subset.n_nodes
    for j in range(k):
        coords, labels = [], []
        for side, val in (("min", S[:, j].min()), ("max", S[:, j].max())):
            p = rest.copy()
            p[j] = val
            coords.append(basis.posture(p).reshape(n, 3))
            labels.append(f"p{j + 1} {side} ({val:+.2f})")
        plots.postures(coords, data.subset.faces, labels, out_dir / f"pca_postures_p{j + 1}.png",
                       title=f"{data.study}: p{j + 1} at its minimum and maximum")


# ----------------------------------------------------------------------------------------------- regress
def _projected(basis: PCABasis, data: Postures, k: int) -> np.ndarray:
    return basis.scores(data.X, k)


def _fitting_and_sets(study_dir, against, test, basis_study, n_components):
    data = load_postures(study_dir)
    bdata = data if basis_study is None else load_postures(basis_study, subset=data.subset, mesh_hash=data.mesh_hash)
    basis = basis_of(bdata, n_components)
    sets: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    notes = [data.exclusion_note()]
    if basis_study is not None:
        notes.append(f"Parameters on the basis of {bdata.study}. " + bdata.exclusion_note())
    if against is not None:
        big = load_postures(against, subset=data.subset, mesh_hash=data.mesh_hash)
        if big.controls != data.controls:
            raise AnalysisError(f"{big.study}: controls {big.controls} differ from {data.study}'s {data.controls}")
        mask = new_patterns(big.activations, data.activations)
        name = f"{big.study} − {data.study}"
        if mask.sum() == 0:
            raise AnalysisError(f"{name}: every activation pattern of {big.study} is already in {data.study}")
        sets[name] = (big.activations[mask], _projected(basis, big, n_components)[mask])
        notes.append(big.exclusion_note() + f" {name}: {int(mask.sum())} runs with new patterns.")
    if test is not None:
        t = load_postures(test, subset=data.subset, mesh_hash=data.mesh_hash)
        if t.controls != data.controls:
            raise AnalysisError(f"{t.study}: controls {t.controls} differ from {data.study}'s {data.controls}")
        sets[t.study] = (t.activations, _projected(basis, t, n_components))
        notes.append(t.exclusion_note())
    return data, basis, sets, notes


def regress(study_dir, *, against=None, test=None, basis=None, compare=None,
            n_components: int = DEFAULT_COMPONENTS, out=None, figures: bool = True) -> dict:
    """Linear regressions both ways (§5.3, Tables 5.1, 5.2, 5.4, 5.5) and scaled coefficients (§6.3.3).

    Fitted on ``study_dir``; adjusted r² on it, on ``against`` minus the study's patterns (D2 − D1) and on
    ``test``; parameters are the first ``n_components`` of ``basis`` (default: the study's own PCA).
    ``compare``: a second study (e.g. the hemiplegic D5) whose own-basis coefficients, on parameters
    scaled to [−1, 1] and sign-aligned to this basis, are drawn beside this study's (Figs. 6.149-6.151).
    Writes regress_forward.{csv,md}, regress_backward.{csv,md}, regress_coefficients.{csv,md},
    regress_coef_p1..3.png.
    """
    data, pbasis, sets, notes = _fitting_and_sets(study_dir, against, test, basis, n_components)
    out_dir = _out_dir(data, out)
    P = _projected(pbasis, data, n_components)
    rep = regress_both(data.activations, P, sets, fit_name=data.study)
    set_names = list(rep.r2_forward)
    params = _params(n_components)
    fwd_rows = [[p] + [rep.r2_forward[s][j] for s in set_names] for j, p in enumerate(params)]
    bwd_rows = [[c] + [rep.r2_backward[s][j] for s in set_names] for j, c in enumerate(data.controls)]
    note = " ".join(notes) + (" Adjusted r² = 1 − (1 − r²)(n − 1)/(n − p − 1) on each set, r² about that set's mean;"
                             f" p = the predictors that vary in {data.study} ({rep.forward.n_predictors} controls,"
                             f" {rep.backward.n_predictors} parameters).")
    write_table(out_dir / "regress_forward", ["parameter"] + set_names, fwd_rows,
                title=f"Adjusted r², linear regression of parameters on activations (fit: {data.study})", note=note)
    write_table(out_dir / "regress_backward", ["control"] + set_names, bwd_rows,
                title=f"Adjusted r², linear regression of activations on parameters (fit: {data.study})", note=note)
    coefs = {data.study: _scaled_coefficients(data.activations, P)}
    if compare is not None:
        cdata = load_postures(compare, subset=data.subset, mesh_hash=data.mesh_hash)
        cbasis = basis_of(cdata, n_components)
        A_c, present = _columns_by_muscle(cdata, data.controls)
        # The sign of a component is arbitrary: align each with this basis's component it most resembles.
        sign = align_signs(cbasis.components[:n_components], pbasis.components[:n_components])
        c = np.full((len(data.controls), n_components), np.nan)
        c[present] = _scaled_coefficients(A_c[:, present], cbasis.scores(cdata.X, n_components) * sign)
        coefs[cdata.study] = c
    coef_rows = [[name, p] + list(c[:, j]) for name, c in coefs.items() for j, p in enumerate(params)]
    write_table(out_dir / "regress_coefficients", ["study", "parameter"] + list(data.controls), coef_rows,
                title="Regression coefficients of each control on parameters scaled to [−1, 1] (per MPa)")
    if figures:
        for j in range(min(3, n_components)):
            plots.coefficients({n: c[:, j] for n, c in coefs.items()}, data.controls, f"p{j + 1}",
                               out_dir / f"regress_coef_p{j + 1}.png", title=f"Contribution of each control to p{j + 1}")
    result = {
        "study": data.study, "n_used": data.n_ok, "excluded": dict(data.excluded), "sets": set_names,
        "forward": {s: rep.r2_forward[s].tolist() for s in set_names},
        "backward": {s: rep.r2_backward[s].tolist() for s in set_names},
        "parameters": params, "controls": list(data.controls),
        "coefficients": {n: c.tolist() for n, c in coefs.items()}, "out": str(out_dir),
    }
    _write_json(out_dir / "regress.json", result)
    return result


def _columns_by_muscle(other: Postures, controls: list[str]) -> tuple[np.ndarray, np.ndarray]:
    """``other``'s activations re-ordered as ``controls`` (n, len(controls)) and a mask of those it has.

    Same control names: taken as they are. Otherwise matched by muscle among the controls ``other``
    activates at all, so the hemiplegic D5 (left-side controls of the antisymmetric scheme, right side
    silent) compares with the symmetric D2 (§6.3.3). A muscle active on both sides cannot be matched.
    """
    if list(other.controls) == list(controls):
        return other.activations, np.ones(len(controls), dtype=bool)
    active = np.abs(other.activations).max(axis=0) > 1e-12
    A = np.zeros((other.n_ok, len(controls)))
    present = np.zeros(len(controls), dtype=bool)
    for j, c in enumerate(controls):
        m = ext.muscle_of(c) or c
        cols = [i for i, oc in enumerate(other.controls) if active[i] and (ext.muscle_of(oc) or oc) == m]
        if len(cols) > 1:
            raise AnalysisError(f"{other.study}: muscle {m} has {len(cols)} active controls; cannot compare with {c}")
        if cols:
            A[:, j], present[j] = other.activations[:, cols[0]], True
    if not present.any():
        raise AnalysisError(f"{other.study}: none of its controls {other.controls} matches {controls}")
    return A, present


def _scaled_coefficients(A: np.ndarray, P: np.ndarray) -> np.ndarray:
    """(n_controls, k) coefficients of P scaled to [−1, 1] regressed on activations A (with intercept)."""
    return fit_linear(A, scale_to_unit(P)).coef


# ----------------------------------------------------------------------------------------------- nets
def nets(study_dir, *, test=None, basis=None, n_components: int = DEFAULT_COMPONENTS, seed: int = 0,
         restarts: int = 5, max_iter: int = 3000, out=None, figures: bool = True) -> dict:
    """Neural networks both ways (§5.3.1.2, §5.3.2.2; Tables 5.3, 5.6): 7-7-7 and 20-7, tanh, early stopping.

    Trained on ``study_dir`` (its own validation split inside); adjusted r² on the whole fitting set and
    on ``test``. Writes nets_forward.{csv,md}, nets_backward.{csv,md}, nets_forward.png, nets_backward.png,
    nets.npz (weights, biases, scalings).
    """
    from .nets import BACKWARD_HIDDEN, FORWARD_HIDDEN, train_net

    data, pbasis, sets, notes = _fitting_and_sets(study_dir, None, test, basis, n_components)
    out_dir = _out_dir(data, out)
    P = _projected(pbasis, data, n_components)
    all_sets = {data.study: (data.activations, P), **sets}
    log.info("training the 7-7-7 network (%d seeds)", restarts)
    fwd = train_net(data.activations, P, FORWARD_HIDDEN, seed=seed, restarts=restarts, max_iter=max_iter)
    log.info("training the 20-7 network (%d seeds)", restarts)
    bwd = train_net(P, data.activations, BACKWARD_HIDDEN, seed=seed, restarts=restarts, max_iter=max_iter)
    params = _params(n_components)
    names = list(all_sets)
    # p of adjusted r²: the inputs that vary in the fitting set (a silent control adds nothing; regression.py)
    p_fwd, p_bwd = n_varying(data.activations), n_varying(P)
    r2f = {s: adjusted_r2(Pp, fwd.predict(A), p_fwd) for s, (A, Pp) in all_sets.items()}
    r2b = {s: adjusted_r2(A, bwd.predict(Pp), p_bwd) for s, (A, Pp) in all_sets.items()}
    note = (" ".join(notes) + " Hidden layers tanh, output layer linear (scikit-learn); early stopping on a"
            f" random 15 % of {data.study}; best of {restarts} seeds from {seed} by validation score: seeds"
            f" {fwd.seed} / {bwd.seed}, {fwd.n_iter} / {bwd.n_iter} epochs.")
    write_table(out_dir / "nets_forward", ["parameter"] + names,
                [[p] + [r2f[s][j] for s in names] for j, p in enumerate(params)],
                title="Adjusted r², network 7-7-7 from activations to parameters", note=note)
    write_table(out_dir / "nets_backward", ["control"] + names,
                [[c] + [r2b[s][j] for s in names] for j, c in enumerate(data.controls)],
                title="Adjusted r², network 20-7 from parameters to activations", note=note)
    if figures:
        plots.predicted_vs_target({s: (Pp, fwd.predict(A)) for s, (A, Pp) in all_sets.items()}, params,
                                  out_dir / "nets_forward.png", title="Network: activations -> parameters")
        plots.predicted_vs_target({s: (A, bwd.predict(Pp)) for s, (A, Pp) in all_sets.items()}, data.controls,
                                  out_dir / "nets_backward.png", title="Network: parameters -> activations")
    arrays = {}
    for tag, net in (("forward", fwd), ("backward", bwd)):
        for i, (W, b) in enumerate(zip(net.weights, net.biases, strict=True)):
            arrays[f"{tag}_W{i}"], arrays[f"{tag}_b{i}"] = W, b
        arrays.update({f"{tag}_in_min": net.in_min, f"{tag}_in_max": net.in_max,
                       f"{tag}_out_min": net.out_min, f"{tag}_out_max": net.out_max})
    with atomic_path(out_dir / "nets.npz") as tmp:
        np.savez(tmp, **arrays)
    result = {"study": data.study, "sets": names, "forward": {s: r2f[s].tolist() for s in names},
              "backward": {s: r2b[s].tolist() for s in names}, "epochs": [fwd.n_iter, bwd.n_iter],
              "seed": seed, "restarts": restarts, "seeds_kept": [fwd.seed, bwd.seed],
              "validation_scores": [fwd.validation_score, bwd.validation_score], "out": str(out_dir)}
    _write_json(out_dir / "nets.json", result)
    return result


# ----------------------------------------------------------------------------------------------- hull
def hull(study_dir, *, against=None, test=None, basis=None, n_components: int = DEFAULT_COMPONENTS,
         method: str = "auto", out=None, figures: bool = True) -> dict:
    """Range of the sample (§5.4): box and convex hull of the study's parameters; which runs of ``against``
    and ``test`` fall inside each. Writes hull_box.{csv,md}, hull_membership.{csv,md}, hull_p1p2.png."""
    data, basis, basis_note = study_and_basis(study_dir, basis, n_components)
    out_dir = _out_dir(data, out)
    S = basis.scores(data.X, n_components)
    lo, hi = hull_mod.box(S)
    params = _params(n_components)
    write_table(out_dir / "hull_box", ["parameter", "min", "max"], [[p, lo[j], hi[j]] for j, p in enumerate(params)],
                title=f"Min/max box of {data.study} (mm)", note=data.exclusion_note() + basis_note)
    rows, result_sets, others = [], {}, {}
    for st in (against, test):
        if st is None:
            continue
        o = load_postures(st, subset=data.subset, mesh_hash=data.mesh_hash)
        Q = basis.scores(o.X, n_components)
        inb = hull_mod.in_box(S, Q)
        log.info("hull test of %d points (%s)", len(Q), method)
        inh = hull_mod.in_hull(S, Q, method=method)
        rows.append([o.study, o.n_ok, int(inb.sum()), int(inh.sum()), int((inb & ~inh).sum())])
        result_sets[o.study] = {"n": o.n_ok, "in_box": int(inb.sum()), "in_hull": int(inh.sum()),
                                "outside_hull": o.run_ids[~inh].tolist()}
        others[o.study] = Q
    if rows:
        write_table(out_dir / "hull_membership", ["set", "runs", "in_box", "in_hull", "in_box_not_hull"], rows,
                    title=f"Runs inside the range of {data.study} ({n_components}-D parameters)",
                    note=f"Hull test: {method} (LP = scipy linprog HiGHS per query; facets = qhull).")
    if figures:
        plots.hull2d(S, out_dir / "hull_p1p2.png", title=f"{data.study}: p1-p2 range of the sample",
                     others=others or None)
    result = {"study": data.study, "box": [lo.tolist(), hi.tolist()], "sets": result_sets, "out": str(out_dir)}
    _write_json(out_dir / "hull.json", result)
    return result


# ----------------------------------------------------------------------------------------------- extremes
def extremes(study_dir, *, against=None, basis=None, n_components: int = DEFAULT_COMPONENTS, out=None,
             figures: bool = True) -> dict:
    """Table 5.7 (activation patterns at each parameter's min/max), intrinsic-only vs extrinsic-only ranges
    (Fig. 6.61) and single-muscle ranges as a fraction of the full range (Fig. 6.35), the single-muscle runs
    taken from the study itself and, if given, from ``against`` (e.g. the `single` study)."""
    data, basis, basis_note = study_and_basis(study_dir, basis, n_components)
    out_dir = _out_dir(data, out)
    S = basis.scores(data.X, n_components)
    table = ext.extreme_rows(S)
    write_table(out_dir / "extremes", ["parameter", "end", "run_id"] + list(data.controls),
                [[p, side, data.run_ids[i]] + list(data.activations[i]) for p, side, i in table],
                title=f"Activation patterns (MPa) at the extremes of {data.study} (Table 5.7)",
                note=data.exclusion_note() + basis_note, digits=3)
    full = parameter_ranges(S)
    params = _params(n_components)
    ranges = {data.study: full}
    result: dict = {"study": data.study,
                    "patterns": [[p, side, data.activations[i].tolist()] for p, side, i in table]}
    for label, muscles in (("intrinsic only", ext.INTRINSIC), ("extrinsic only", ext.EXTRINSIC)):
        m = ext.only_active(data.activations, data.controls, muscles)
        if m.sum() >= 1:
            ranges[label] = parameter_ranges(S[m])
            result[label] = {"n": int(m.sum()), "fraction": ext.range_fraction(S[m], S).tolist(),
                             "min": S[m].min(axis=0).tolist(), "max": S[m].max(axis=0).tolist()}
    singles = {}
    m = ext.single_muscle(data.activations, data.controls)
    if m.any():
        singles[f"single-muscle runs of {data.study}"] = S[m]
    if against is not None:
        o = load_postures(against, subset=data.subset, mesh_hash=data.mesh_hash)
        mo = ext.single_muscle(o.activations, o.controls)
        if mo.any():
            singles[f"single-muscle runs of {o.study}"] = basis.scores(o.X[mo], n_components)
    rows = []
    for name, Q in singles.items():
        frac = ext.range_fraction(Q, S)
        rows.append([name, Q.shape[0]] + list(frac))
        result.setdefault("single", {})[name] = frac.tolist()
        ranges[name] = parameter_ranges(Q)
    for label in ("intrinsic only", "extrinsic only"):
        if label in result:
            rows.append([label, result[label]["n"]] + result[label]["fraction"])
    if rows:
        write_table(out_dir / "extremes_ranges", ["subset", "runs"] + params, rows,
                    title=f"Range of each parameter as a fraction of the range of {data.study}")
    if figures:
        plots.ranges(ranges, out_dir / "extremes_ranges.png", title=f"Parameter ranges on the basis of {data.study}")
    result["out"] = str(out_dir)
    _write_json(out_dir / "extremes.json", result)
    return result
