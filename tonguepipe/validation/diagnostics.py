"""Per-run solid-mechanics diagnostics of a whole study, read from its results store, and their extremes.

The store holds them per run (computed at harvest by :func:`tonguepipe.deformation.diagnose`: min/max J
over all elements and over those that touch no fixed node, the mesh's volume change, and, where the study
recorded element stresses, the peak von Mises stress away from clamp-adjacent elements and at them), as
the datasets named in :data:`tonguepipe.deformation.DIAGNOSTICS`; this module tabulates them.
"""

from __future__ import annotations

import os

import numpy as np

from tonguepipe.deformation import DIAGNOSTICS

COLUMNS = ("run_id", "label", "status", *(name for name, _, _ in DIAGNOSTICS))


def study_diagnostics(study_dir: str | os.PathLike) -> list[dict]:
    """One row per run of a harvested study (:data:`COLUMNS`; the diagnostics only for ok runs)."""
    from tonguepipe.store import open_results
    from tonguepipe.studies import load_study

    st = load_study(study_dir)
    rows = []
    with open_results(st.folder) as r:
        for k in range(r.n_runs):
            row = {"run_id": r.run_id[k], "label": st.labels[k] if k < len(st.labels) else "", "status": r.status[k]}
            if r.ok[k]:
                row.update({name: r.diagnostics[name][k].item() for name, _, _ in DIAGNOSTICS})
            rows.append(row)
    return rows


def summary(rows: list[dict]) -> dict:
    """Extremes over the ok runs: lowest J min, highest J max (away from the clamps), largest |volume
    change|, highest peak von Mises away from the clamps (NaN where not recorded)."""
    ok = [r for r in rows if r["status"] == "ok"]
    if not ok:
        return {"runs": 0}

    def col(key):
        return np.array([r.get(key, np.nan) for r in ok], float)

    return {"runs": len(ok), "j_min_free": float(np.nanmin(col("j_min_free"))),
            "j_max_free": float(np.nanmax(col("j_max_free"))), "j_min": float(np.nanmin(col("j_min"))),
            "max_abs_volume_change": float(np.nanmax(np.abs(col("volume_change")))),
            "vm_peak": float(np.nanmax(col("vm_peak"))) if np.isfinite(col("vm_peak")).any() else float("nan")}

