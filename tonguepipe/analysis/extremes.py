"""Extreme postures and range comparisons (dissertation Table 5.7, Figs. 6.35 and 6.61).

- The activation patterns at each parameter's minimum and maximum (Table 5.7) feed design D3:
  :func:`d3_patterns` is the one rule, used by `study create D3 --from-study` and by `reproduce`.
- Single-muscle ranges as a fraction of the full design's (§6.1.3: "34 %-62 %").
- Intrinsic-only (TV VR SL IL) against extrinsic-only (GG HG SG) ranges (§6.2.4).
"""

from __future__ import annotations

import dataclasses
import re

import numpy as np

from tonguepipe.activation import FULL_ACTIVATION_MPA
from tonguepipe.errors import AnalysisError

INTRINSIC = ("TV", "VR", "SL", "IL")
EXTRINSIC = ("GG", "HG", "SG")
_MUSCLE = re.compile(r"^(GG|HG|SG|TV|VR|SL|IL)", re.IGNORECASE)


def extreme_rows(scores: np.ndarray) -> list[tuple[str, str, int]]:
    """(n, k) scores -> [(param, "min"|"max", row index)]: all minima p1..pk, then all maxima (Table 5.7)."""
    S = np.asarray(scores, float)
    if S.ndim != 2 or S.shape[0] == 0:
        raise AnalysisError(f"extremes: need (runs, parameters) scores, got shape {S.shape}")
    lo, hi = np.argmin(S, axis=0), np.argmax(S, axis=0)
    return [(f"p{j + 1}", "min", int(lo[j])) for j in range(S.shape[1])] + [
        (f"p{j + 1}", "max", int(hi[j])) for j in range(S.shape[1])
    ]


def extreme_patterns(results, n_components: int = 7, *, basis=None) -> list[tuple[str, str, np.ndarray]]:
    """The activation pattern (MPa, one value per control) at each parameter's min and max.

    results: a ``tonguepipe.store.Results`` (or a study name/folder/results.h5 path). The study's own
    PCA basis (surface subset, ok runs only; or ``basis``, another study on the same mesh, as Table 5.7
    takes D2's extremes in P1) with ``n_components`` parameters. Returns
    ``[(param, "min"|"max", activations (n_controls,))]``, minima p1..pk then maxima: the 14 patterns of
    Table 5.7 for k = 7, from which design D3 is built.
    """
    from .postures import study_and_basis

    data, pca_basis, _ = study_and_basis(results, basis, n_components)
    S = pca_basis.scores(data.X, n_components)
    return [(p, side, data.activations[i].copy()) for p, side, i in extreme_rows(S)]


#: D1's levels (A1 = {0, full}^7, §5.1): the runs of a D2 store at these levels are D1 (A1 ⊂ A2).
D1_LEVELS = (0.0, FULL_ACTIVATION_MPA)


def d3_patterns(d2, basis=None, n_components: int = 7) -> tuple[np.ndarray, list[str], dict]:
    """D3's 14 patterns by Table 5.7's rule: the runs of D2 at each parameter's min and max *in P1*, the PCA
    basis of D1 (§5.5 builds D3 from "the extreme values of D2 in P1", not from D2's own basis P2).

    d2: the D2 study (name, folder, results.h5 or Results). basis: the D1 study whose PCA is P1; None
    takes P1 from the runs of D2 at D1's levels (every activation 0 or full: D1's patterns, A1 ⊂ A2).
    Returns (patterns (14, n_controls) MPa, tags "p1 min" ..., notes {"patterns_from", "basis"}).
    """
    from .postures import basis_of, load_postures

    data = load_postures(d2)
    if basis is None:
        a1 = np.all(np.isclose(data.activations[..., None], D1_LEVELS, atol=1e-9).any(axis=-1), axis=1)
        name = f"{data.study}'s runs at D1's levels"
        if a1.sum() < n_components + 1:
            raise AnalysisError(f"{data.study}: {int(a1.sum())} of its ok runs have D1's levels (0, "
                                f"{FULL_ACTIVATION_MPA:g} MPa), too few for P1; give the D1 study (--basis D1NAME)")
        sub = dataclasses.replace(data, study=name, X=data.X[a1], activations=data.activations[a1],
                                  run_ids=data.run_ids[a1])
        pbasis, label = basis_of(sub, n_components), f"{name} ({int(a1.sum())} runs)"
    else:
        bdata = load_postures(basis, subset=data.subset, mesh_hash=data.mesh_hash)
        pbasis, label = basis_of(bdata, n_components), f"{bdata.study} ({bdata.n_ok} runs)"
    rows = extreme_rows(pbasis.scores(data.X, n_components))
    P = np.array([data.activations[i] for _, _, i in rows])
    return P, [f"{p} {side}" for p, side, _ in rows], {"patterns_from": data.study, "basis": label}


def range_fraction(sub_scores: np.ndarray, full_scores: np.ndarray) -> np.ndarray:
    """(k,) range (max − min) of a subset's parameters over the full set's range (Fig. 6.35)."""
    sub, full = np.asarray(sub_scores, float), np.asarray(full_scores, float)
    if sub.shape[0] == 0:
        raise AnalysisError("range fraction: the subset has no runs")
    span = np.ptp(full, axis=0)
    return np.ptp(sub, axis=0) / np.where(span > 0, span, np.nan)


def muscle_of(control: str) -> str | None:
    """The muscle a control name belongs to ('GG', 'GG_L', 'gg_right' -> 'GG'), or None."""
    m = _MUSCLE.match(control)
    return m.group(1).upper() if m else None


def only_active(activations: np.ndarray, controls: list[str], muscles: tuple[str, ...]) -> np.ndarray:
    """(n,) bool: runs with some activation and none outside ``muscles`` (zero = below 1e-12 MPa)."""
    A = np.asarray(activations, float)
    inside = np.array([muscle_of(c) in muscles for c in controls], dtype=bool)
    active = np.abs(A) > 1e-12
    return active.any(axis=1) & ~(active[:, ~inside]).any(axis=1)


def single_muscle(activations: np.ndarray, controls: list[str]) -> np.ndarray:
    """(n,) bool: runs in which one muscle only is active (either side or both, for sided schemes)."""
    active = np.abs(np.asarray(activations, float)) > 1e-12
    muscles = np.array([muscle_of(c) or c for c in controls])
    return np.array([len(set(muscles[row])) == 1 for row in active], dtype=bool)
