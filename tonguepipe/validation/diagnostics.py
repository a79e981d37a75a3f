"""Per-run solid-mechanics diagnostics of a whole study, from its store: ``<study>/diagnostics.csv``.

One row per run: min/max J (all elements, and those that touch no fixed node), the mesh's volume change,
and, where the study recorded element stresses, the peak von Mises stress away from clamp-adjacent
elements and at them (:func:`tonguepipe.validation.criteria.diagnose`). The file sits beside the study's
results store (whose format is issue 14's) and is rewritten from the store, so it is always rebuildable.
"""

from __future__ import annotations

import csv
import io
import os
from pathlib import Path

import numpy as np

from tonguepipe.atomic import atomic_write_text

from .criteria import diagnose

FILE = "diagnostics.csv"
COLUMNS = ("run_id", "label", "status", "j_min", "j_max", "j_min_free", "j_max_free", "volume_change",
           "vm_peak", "vm_peak_element", "vm_peak_clamped")


def study_diagnostics(study_dir: str | os.PathLike) -> list[dict]:
    """The diagnostics of every run of a harvested study (status only for runs that are not ok)."""
    from tonguepipe.store import open_results
    from tonguepipe.studies import load_study


    st = load_study(study_dir)
    rows = []
    with open_results(st.folder) as r:
        fixed = fixed_nodes(st.folder / "model", r.node_ids)
        for k in range(r.n_runs):
            row = {"run_id": r.run_id[k], "label": st.labels[k] if k < len(st.labels) else "", "status": r.status[k]}
            if r.ok[k]:
                u = r.displacements(runs=[k])[0].astype(np.float64)
                s = r.stresses(runs=[k])[0].astype(np.float64) if r.has_stresses else None
                row.update(diagnose(r.points, r.tets, u, fixed, s).as_dict())
            rows.append(row)
    return rows


def write_diagnostics(study_dir: str | os.PathLike) -> Path:
    """Write ``<study>/diagnostics.csv``; returns its path."""
    rows = study_diagnostics(study_dir)
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=COLUMNS, lineterminator="\n", extrasaction="ignore")
    w.writeheader()
    w.writerows(rows)
    return atomic_write_text(Path(study_dir) / FILE, buf.getvalue())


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


def fixed_nodes(model_dir: Path, node_ids: np.ndarray) -> np.ndarray:
    """0-based indices (in the order of ``node_ids``, FEBio ids) of the model's ``fixed`` node set."""
    from lxml import etree

    feb = Path(model_dir) / "model.feb"
    ids: list[int] = []
    parser_opts = {"events": ("end",), "tag": "NodeSet", "resolve_entities": False, "no_network": True}
    for _, el in etree.iterparse(str(feb), **parser_opts):
        if el.get("name") == "fixed" and el.text:
            ids = [int(v) for v in el.text.replace(",", " ").split()]
        el.clear()
    if not ids:
        return np.zeros(0, np.int64)
    lookup = {int(n): i for i, n in enumerate(np.asarray(node_ids))}
    return np.array(sorted(lookup[i] for i in ids if i in lookup), dtype=np.int64)
