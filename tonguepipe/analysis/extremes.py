"""Extreme postures and range comparisons (dissertation Table 5.7, Figs. 6.35 and 6.61).

- The activation patterns at each parameter's minimum and maximum (Table 5.7) feed design D3.
- Single-muscle ranges as a fraction of the full design's (§6.1.3: "34 %-62 %").
- Intrinsic-only (TV VR SL IL) against extrinsic-only (GG HG SG) ranges (§6.2.4).
"""

from __future__ import annotations

import re

import numpy as np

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
