"""Posture measures for Chapter 6's statements, from a mesh's surface and a run's displacements (mm).

The tongue's parts are found from the rest geometry, so the measures suit any anatomy in the mesh frame:
the *tip* is the front-most node (§4.8), the *body* is the middle third of the surface's antero-posterior
extent. ``length`` is the surface's extent in y; ``height`` and ``width`` are the body's extents in z and
x; ``dorsum`` is the body's highest point; ``groove`` is how far the dorsum's lateral parts (half to
four fifths of the half-width out) stand above its middle (within a fifth of the half-width), the
"lowered medial surface with raised lateral surface" of Abd-El-Malek's postures (§6.2.1); ``tip_rise``
is the tip's height over the dorsum (upward bending when it grows). Every value of :func:`measure` is
the change from rest, so 0 means "as at rest".
"""

from __future__ import annotations

import numpy as np

NAMES = ("length", "height", "width", "dorsum", "groove", "tip_rise")


class Geometry:
    """The rest-shape landmarks that :func:`measure` uses (computed once per mesh)."""

    def __init__(self, points: np.ndarray, surface_nodes: np.ndarray):
        self.points = np.asarray(points, float)
        self.surface = np.asarray(surface_nodes, np.int64)
        P = self.points[self.surface]
        y0, y1 = P[:, 1].min(), P[:, 1].max()
        self.tip = int(np.flatnonzero(self.points[:, 1] == self.points[:, 1].max())[0])
        self.body = self.surface[(P[:, 1] > y0 + (y1 - y0) / 3) & (P[:, 1] < y0 + 2 * (y1 - y0) / 3)]
        B = self.points[self.body]
        self.x_mid = 0.5 * (B[:, 0].min() + B[:, 0].max())
        half = 0.5 * (B[:, 0].max() - B[:, 0].min())
        upper = B[:, 2] > np.median(B[:, 2])
        off = np.abs(B[:, 0] - self.x_mid) / half
        self.medial = self.body[upper & (off < 0.2)]
        self.lateral = self.body[upper & (off > 0.5) & (off < 0.8)]

    def values(self, X: np.ndarray) -> dict[str, float]:
        """The measures of a posture X (n_nodes, 3) in absolute terms."""
        S, B = X[self.surface], X[self.body]
        dorsum = float(B[:, 2].max())
        groove = float(X[self.lateral, 2].mean() - X[self.medial, 2].mean()) if len(self.medial) and len(
            self.lateral) else float("nan")
        return {"length": float(S[:, 1].max() - S[:, 1].min()), "height": float(B[:, 2].max() - B[:, 2].min()),
                "width": float(B[:, 0].max() - B[:, 0].min()), "dorsum": dorsum, "groove": groove,
                "tip_rise": float(X[self.tip, 2]) - dorsum}


def measure(geom: Geometry, displacements: np.ndarray) -> dict:
    """Tip displacement (x, y, z) and the changes of :data:`NAMES` from rest, for one run."""
    u = np.asarray(displacements, float)
    rest, now = geom.values(geom.points), geom.values(geom.points + u)
    out = {"tip_u": [float(v) for v in u[geom.tip]]}
    out.update({k: now[k] - rest[k] for k in NAMES})
    surf = np.linalg.norm(u[geom.surface], axis=1)
    out["surface_rms"] = float(np.sqrt((surf**2).mean()))
    out["surface_max"] = float(surf.max())
    return out


def study_measures(study_dir, held=None) -> tuple[list[str], list[dict], list[str]]:
    """(labels, measures per run (None for a run that is not ok), statuses) of a study's store, a run that
    the store has not finished taken from ``held`` (:class:`.progress.Progress`: archived in an earlier
    session) where it holds it."""
    from tonguepipe.store import open_results
    from tonguepipe.studies import load_study

    st = load_study(study_dir)
    kept = held.runs if held is not None else {}
    with open_results(st.folder) as r:
        geom = Geometry(r.points, r.surface_nodes)
        rows, status = [], []
        for k, rid in enumerate(r.run_id):
            if str(r.status[k]) == "pending" and rid in kept:
                rows.append(kept[rid]["measures"])
                status.append(kept[rid]["status"])
                continue
            rows.append(measure(geom, r.displacements(runs=[k])[0]) if r.ok[k] else None)
            status.append(str(r.status[k]))
    return list(st.labels), rows, status
