"""The solved-run basis: a study's solved runs as the starts of its unsolved ones (issue 11).

The runs of a study are quasi-static hyperelastic equilibria of one model, sampled in its control space
(7 or 14 activations, a bone shift): the final displacement is a smooth function u(c) of the controls.
:class:`SolvedRuns` holds the displacement fields of runs already solved (read from their ``final.npz``,
so a restarted worker or a Slurm array task rebuilds it from the runs on disk). The family strategy
continues each new run from :meth:`SolvedRuns.nearest` (the solved run that switches the fewest controls on
or off, then the nearest). It can also predict u(c) as a weighted sum of the solved fields,
``u ≈ Σ_j w_j u_j`` (start guesses along a continuation, off by default: measured no better), with weights
from one of :data:`PREDICTORS`:

* ``nearest``: the nearest solved run in control space (w = e_j);
* ``superposition``: the single-control runs, each scaled to the new run's level of its control;
* ``linear``: least squares u ≈ A·c + b on the k nearest solved runs (k = 2·dim + 1);
* ``quadratic``: least squares on every solved run with the quadratic monomials of c (no constant:
  u(0) = 0), ridge-regularised; the ``linear`` fit while there are fewer runs than monomials;
* ``rbf``: interpolation with a cubic radial basis (r³) and a linear tail, over every solved run;
* ``rbf-quadratic``: the same with a quadratic tail;
* ``auto`` (default): ``rbf`` once there are dim + 2 solved runs, else ``superposition``, else no
  guess.

Measured on the phantom (benchmarks/bench_predictors.py, docs/performance.md): on a D2-like sample the cubic
RBF is the best or near-best predictor at every stage (median max-norm error 12 % over runs 14–49, 5 %
after 50, against 24 % / 5.4 % for quadratic least squares, 61 % / 49 % for the nearest run). The predictor only starts the solve: the answer is always the full model solved to
the deck's tolerances (``tonguepipe.solver``), so a poor prediction costs time, never accuracy.

Memory is bounded: at most ``max_runs`` fields (float32; 1,000 at 46k nodes is 0.55 GB) are kept; past
that, a new run replaces the oldest one (the schedule solves runs in order of total activation, so the oldest
are the least likely starts for the runs still to come; a run's same-support neighbour one level lower is at
most ~800 runs back in D2's schedule).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from tonguepipe.layout.study import StudyDir
from tonguepipe.studies import load_study
from tonguepipe.studies.archive import load_final

from .costs import SwitchCosts

PREDICTORS = ("auto", "nearest", "superposition", "linear", "quadratic", "rbf", "rbf-quadratic")
#: Fields kept per worker at most (46k nodes: 0.55 MB each in float32).
MAX_FIELDS = 1000
RIDGE = 1e-8


class SolvedRuns:
    """Solved runs of one study: coordinates (n, d) and displacement fields (n, n_nodes·3) float32."""

    def __init__(self, study_folder: Path, *, max_runs: int = MAX_FIELDS):
        self.study = load_study(study_folder)
        self.files = StudyDir(self.study.folder)
        shifts = np.array([0.0 if s is None else float(s) for s in self.study.shift_mm])
        coords = np.asarray(self.study.activations, dtype=float)
        if np.any(shifts != 0):
            coords = np.column_stack([coords, shifts])
        self._coords_of = {rid: coords[i] for i, rid in enumerate(self.study.run_ids)}
        self.max_runs = max_runs
        self.ids: list[str] = []
        self.C = np.zeros((0, coords.shape[1]))
        self.U: np.ndarray | None = None
        self.node_ids: np.ndarray | None = None
        self._seen: set[str] = set()
        self._replaced = 0
        self.costs = SwitchCosts(len(self.study.controls))
        self._costed: set[str] = set()

    # ------------------------------------------------------------------ the runs
    def coords(self, run_id: str) -> np.ndarray:
        return self._coords_of[run_id]

    def __len__(self) -> int:
        return len(self.ids)

    def __contains__(self, run_id: str) -> bool:
        return run_id in self._seen

    def add(self, run_id: str, u: np.ndarray, node_ids: np.ndarray | None = None) -> None:
        """Add a solved run's (n_nodes, 3) displacements (in ``node_ids`` order, if given)."""
        if run_id in self._seen or run_id not in self._coords_of:
            return
        u = np.asarray(u, dtype=np.float32)
        if node_ids is not None:
            node_ids = np.asarray(node_ids)
            if self.node_ids is None:
                self.node_ids = node_ids.copy()
            elif not np.array_equal(node_ids, self.node_ids):
                order = np.argsort(node_ids)
                pos = np.searchsorted(node_ids[order], self.node_ids)
                u = u[order[pos]]
        if not np.all(np.isfinite(u)):
            return
        row = u.reshape(1, -1)
        if self.U is None:
            self.U = np.empty((0, row.shape[1]), np.float32)
        if row.shape[1] != self.U.shape[1]:
            return      # another mesh: not this study's field
        self._seen.add(run_id)
        if len(self.ids) < self.max_runs:
            self.ids.append(run_id)
            self.C = np.vstack([self.C, self.coords(run_id)])
            self.U = np.vstack([self.U, row])
        else:       # bounded: replace the oldest
            k = self._replaced % self.max_runs
            self._replaced += 1
            self.ids[k] = run_id
            self.C[k] = self.coords(run_id)
            self.U[k] = row

    def refresh(self) -> int:
        """Load the ok runs on disk not seen yet (solved by this worker's siblings or an earlier
        `study run`); returns how many were added."""
        n0 = len(self._seen)
        for rid in self.study.run_ids:
            if rid in self._seen and rid in self._costed:
                continue
            run = self.files.run(rid)
            if not run.final.is_file():
                continue
            done = run.read_done()
            if not done or done.get("status") != "ok":
                continue
            if rid not in self._costed:     # this worker's own runs too: their done.json comes after add()
                self._costed.add(rid)
                self._note_cost(rid, done)
            if rid in self._seen:
                continue
            try:
                raw = load_final(run.final)
            except Exception:  # noqa: BLE001 - an unreadable file only means one basis field fewer
                continue
            self.add(rid, raw["displacements"], raw.get("node_ids"))
        return len(self._seen) - n0

    def _note_cost(self, run_id: str, done: dict) -> None:
        """Record what the run cost (its done.json wall time) against the controls it switched on."""
        seconds = done.get("wall_time")
        attempts = done.get("attempts") or [{}]
        start = (attempts[0].get("solve") or {}).get("start_from")
        if seconds is None or run_id not in self._coords_of:
            return
        c = self._coords_of[run_id][: len(self.study.controls)]
        c0 = self._coords_of[start][: len(c)] if start in self._coords_of else np.zeros_like(c)
        self.costs.note((c > 0) & (c0 <= 0), float(seconds))

    @property
    def has_shifts(self) -> bool:
        """Whether the design shifts bones (its coordinates then carry the shift as the last column)."""
        return self.C.shape[1] != len(self.study.controls)

    def nearest(self, c: np.ndarray, exclude: str | None = None):
        """(run id, (n_nodes, 3) float64 displacements, coordinates) of the solved run to continue from
        to reach ``c``, leaving out ``exclude``; None if the unloaded state (zero controls) is as near.

        "Nearest" counts first the controls that would switch on or off on the way (a control ramped from
        zero, or to zero), then the Euclidean distance (MPa): on the phantom a continuation that keeps the
        set of active muscles and changes their levels converges in about half the iterations and
        factorisations of one that switches a muscle on, even a nearer one (docs/performance.md). Among
        starts equally near by both counts, the one whose switched-on controls have cost least so far
        (:class:`SwitchCosts`)."""
        c = np.asarray(c, dtype=float)
        keep = np.array([r != exclude for r in self.ids], dtype=bool)
        if not keep.any():
            return None
        switches = np.count_nonzero((self.C > 0) != (c > 0), axis=1)
        dist = np.linalg.norm(self.C - c, axis=1)
        order = [int(k) for k in np.lexsort((dist, switches)) if keep[k]]
        j = order[0]
        ties = [k for k in order if switches[k] == switches[j] and dist[k] <= dist[j] + 1e-9]
        if len(ties) > 1 and self.costs.known():     # equally near: switch on what has been cheap to switch on
            n = self.costs.total.size       # the activations (a shift, if any, is the last column)
            j = min(ties, key=lambda k: self.costs.estimate((c[:n] > 0) & (self.C[k, :n] <= 0)))
        if (int(np.count_nonzero(c > 0)), float(np.linalg.norm(c))) <= (int(switches[j]), float(dist[j])):
            return None      # as near to zero: the run starts unloaded, as FEBio's does
        return self.ids[j], self.U[j].astype(np.float64).reshape(-1, 3), self.C[j].copy()

    # ------------------------------------------------------------------ prediction
    def predict(self, c: np.ndarray, method: str = "auto", exclude: str | None = None
                ) -> tuple[np.ndarray | None, str]:
        """(u (n_nodes, 3) float64 or None, the method used) for controls ``c``, from every solved run but
        ``exclude`` (the run being solved: a forced rerun must not be predicted from its own old answer)."""
        if method not in PREDICTORS:
            raise ValueError(f"unknown predictor {method!r}; known: {', '.join(PREDICTORS)}")
        keep = np.array([r != exclude for r in self.ids], dtype=bool)
        if not keep.any():
            return None, "none"
        full_C = self.C
        try:
            self.C = full_C[keep]
            w, used = self.weights(np.asarray(c, dtype=float), method)
        finally:
            self.C = full_C
        if w is None:
            return None, "none"
        U = self.U if keep.all() else self.U[keep]
        u = (w.astype(np.float64) @ U.astype(np.float64)) if len(w) < 64 else (w.astype(np.float32) @ U).astype(np.float64)
        return u.reshape(-1, 3), used

    def weights(self, c: np.ndarray, method: str) -> tuple[np.ndarray | None, str]:
        C = self.C
        n, d = C.shape
        if method == "auto":   # the nearest run alone is a poor guess here (61 % off early on): zero instead
            if n < d + 2 and _superposition(C, c) is None:
                return None, "none"
            method = "rbf" if n >= d + 2 else "superposition"
        if method == "quadratic" and n < _n_quadratic(d):
            method = "linear"
        if method == "linear" and n < d + 2:
            method = "nearest"
        if method == "nearest":
            w = np.zeros(n)
            w[int(np.argmin(np.linalg.norm(C - c, axis=1)))] = 1.0
            return w, method
        if method == "superposition":
            w = _superposition(C, c)
            if w is None:      # a control without a single-control run yet
                return self.weights(c, "nearest")
            return w, method
        if method == "linear":
            k = min(n, 2 * d + 1)
            near = np.argsort(np.linalg.norm(C - c, axis=1))[:k]
            F = np.column_stack([C[near], np.ones(k)])
            w_near = _ls_weights(F, np.append(c, 1.0))
            w = np.zeros(n)
            w[near] = w_near
            return w, method
        if method in ("rbf", "rbf-quadratic"):
            return _rbf_weights(C, c, quadratic=method == "rbf-quadratic"), method
        F = _quadratic(C)
        return _ls_weights(F, _quadratic(c[None])[0]), method


def _rbf_weights(C: np.ndarray, c: np.ndarray, *, quadratic: bool = False) -> np.ndarray:
    """Interpolation weights of a cubic radial basis (φ(r) = r³) with a linear (or quadratic) polynomial
    tail without constant (u(0) = 0): u(c) = Σ λ_j φ(|c − c_j|) + P(c)·β, the system solved for the
    weights w with u(c) = wᵀU (a small ridge keeps repeated points harmless)."""
    n = len(C)
    P = _quadratic(C) if quadratic and n > _n_quadratic(C.shape[1]) else C
    p = _quadratic(c[None])[0] if P.shape[1] != C.shape[1] else c
    r = np.linalg.norm(C[:, None, :] - C[None, :, :], axis=2)
    A = np.block([[r ** 3, P], [P.T, np.zeros((P.shape[1], P.shape[1]))]])
    A[:n, :n] += RIDGE * max(float(np.abs(A[:n, :n]).max()), 1e-30) * np.eye(n)
    rhs = np.concatenate([np.linalg.norm(C - c, axis=1) ** 3, p])
    sol = np.linalg.lstsq(A.T, rhs, rcond=None)[0]
    return sol[:n]


def _n_quadratic(d: int) -> int:
    return d + d * (d + 1) // 2


def _quadratic(C: np.ndarray) -> np.ndarray:
    """Monomials c_i and c_i c_j (i <= j), no constant (u vanishes with the controls)."""
    i, j = np.triu_indices(C.shape[1])
    return np.column_stack([C, C[:, i] * C[:, j]])


def _ls_weights(F: np.ndarray, f: np.ndarray) -> np.ndarray:
    """w with u(c) = wᵀU the ridge least-squares fit of U on the features F, evaluated at f:
    w = F (FᵀF + λI)⁻¹ f (λ relative to FᵀF's scale)."""
    G = F.T @ F
    lam = RIDGE * max(float(np.trace(G)) / len(G), 1e-30)
    return F @ np.linalg.solve(G + lam * np.eye(len(G)), f)


def _superposition(C: np.ndarray, c: np.ndarray) -> np.ndarray | None:
    """Weights that add up the single-control runs, each scaled to c's level of its control."""
    w = np.zeros(len(C))
    nz = np.count_nonzero(C, axis=1)
    for k in np.flatnonzero(c):
        cand = np.flatnonzero((nz == 1) & (C[:, k] != 0))
        if not len(cand):
            return None
        j = cand[np.argmin(np.abs(C[cand, k] - c[k]))]
        w[j] += c[k] / C[j, k]
    return w
