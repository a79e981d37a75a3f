"""Which runs touch the palate, and where: the contact table and the palatograms (issue 31, item 4).

A study whose model has a palate (``assign --palate``) keeps, per run, the contact area and peak pressure
and the pressure at each boundary node of the tongue (``tonguepipe.store``). Here:

* **Where on the palate.** Each palate face takes the pressure of the tongue's dorsum node nearest to it
  in the run's final (deformed) state, when that node is within one dorsum edge length (the tongue mesh's
  resolution) of it; a face so pressed is in the run's *footprint*. The palate is split into the zones
  of articulatory phonetics by the distance behind the incisors' lingual faces along y: *dental* (the
  incisors themselves: faces whose normal points back rather than down), *alveolar* (the first
  :data:`ALVEOLAR_MM` behind them), *post-alveolar* (to :data:`POSTALVEOLAR_MM`) and *palatal* (the rest of
  the hard palate; the soft palate, where *velar* contacts are made, is not modelled).
* **The palatogram** (as electropalatography and static palatography draw it): the palate seen from
  below, unrolled (:func:`unrolled`: x across, the distance along the surface from its back edge up, so
  the incisors' upright lingual faces are the band at the top), zone boundaries drawn faintly, the
  footprint filled and coloured by pressure. ``palatograms.png`` holds one per touching run (the single-muscle runs first,
  then by contact area, at most :data:`MAX_PANELS`).

``tonguepipe analyse contact STUDY`` writes ``contact_runs.csv/.md`` (every ok run: its active controls,
whether it touches, area, peak pressure, the share of the footprint in each zone, the footprint's
centre), ``contact_zones.csv/.md`` (how many runs touch each zone), ``contact.json`` and
``palatograms.png`` into ``<study>/analysis/``; the report shows them.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

from tonguepipe.errors import AnalysisError
from tonguepipe.layout.model import ModelDir, PalateMesh
from tonguepipe.layout.study import StudyDir

from .tables import atomic_write_text, write_table

ZONES = ("dental", "alveolar", "post-alveolar", "palatal")
ALVEOLAR_MM = 10.0
POSTALVEOLAR_MM = 20.0
MAX_PANELS = 24
PALATOGRAMS_PNG = "palatograms.png"


def palate_zones(palate: PalateMesh) -> np.ndarray:
    """(f,) index into :data:`ZONES` of each palate face (see the module docstring)."""
    v = palate.points[palate.faces]
    c = v.mean(axis=1)
    n = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
    dental = -n[:, 1] > -n[:, 2]  # facing back (the incisors' lingual faces), not down
    front = float(c[dental, 1].min()) if dental.any() else float(c[:, 1].max())
    behind = front - c[:, 1]
    zone = np.where(behind <= ALVEOLAR_MM, 1, np.where(behind <= POSTALVEOLAR_MM, 2, 3))
    zone[dental] = 0
    return zone


def footprints(palate: PalateMesh, points: np.ndarray, surface_nodes: np.ndarray, u: np.ndarray,
               pressure: np.ndarray) -> np.ndarray:
    """(n_runs, f) pressure on each palate face (0 outside the footprint) of runs with surface-node
    displacements ``u`` (n_runs, n_surface, 3) and pressures (n_runs, n_surface)."""
    dorsum = np.unique(palate.dorsum)
    rows = np.searchsorted(surface_nodes, dorsum)
    if (rows >= len(surface_nodes)).any() or not np.array_equal(surface_nodes[np.minimum(rows, len(surface_nodes) - 1)], dorsum):
        raise AnalysisError("the dorsum contact surface is not on the store's surface nodes")
    e = points[palate.dorsum]
    edge = float(np.median(np.linalg.norm(e - np.roll(e, 1, axis=1), axis=2)))
    centres = palate.points[palate.faces].mean(axis=1)
    out = np.zeros((len(u), len(palate.faces)))
    for k in range(len(u)):
        p = pressure[k, rows]
        if not (p > 0).any():
            continue
        q = points[dorsum] + u[k, rows]
        d, near = cKDTree(q).query(centres)
        out[k] = np.where(d <= edge, p[near], 0.0)
    return out


def contact_table(res, palate: PalateMesh) -> dict:
    """Per ok run: touches, area, peak, zone shares and the footprint's centre; and the face pressures."""
    ok = np.flatnonzero(res.ok)
    surf = np.asarray(res.surface_nodes, np.int64)
    u = res.displacements(runs=ok, nodes=surf).astype(np.float64)
    pc = res.contact_pressure(runs=ok).astype(np.float64)
    faces = footprints(palate, np.asarray(res.points, float), surf, u, pc)
    zone = palate_zones(palate)
    v = palate.points[palate.faces]
    area = 0.5 * np.linalg.norm(np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0]), axis=1)
    centres = v.mean(axis=1)
    rows = []
    for k, i in enumerate(ok):
        hit = faces[k] > 0
        a = area * hit
        shares = [float(a[zone == z].sum() / a.sum()) if a.sum() > 0 else 0.0 for z in range(len(ZONES))]
        centre = (a @ centres / a.sum()) if a.sum() > 0 else np.full(3, np.nan)
        active = [c for c, lv in zip(res.controls, res.activations[i], strict=True) if lv > 0]
        rows.append({"run": res.run_id[i], "row": int(i), "active": " ".join(active) or "none",
                     "touches": bool(res.contact_area[i] > 0), "area_mm2": float(res.contact_area[i]),
                     "peak_kpa": 1000.0 * float(res.contact_peak[i]), "shares": shares,
                     "centre": [float(x) for x in centre]})
    return {"rows": rows, "faces": faces, "zone": zone}


def contact(study_dir, *, out=None, figures: bool = True) -> dict:
    """`tonguepipe analyse contact`: the contact table, zone counts and palatograms of a study with a palate
    (see the module docstring); AnalysisError when its store holds no contact results."""
    from tonguepipe.config import study_path
    from tonguepipe.store import open_results

    folder = study_path(study_dir)
    files = StudyDir(folder)
    out_dir = Path(out) if out is not None else folder / "analysis"
    with open_results(folder) as res:
        if not res.has_contact:
            raise AnalysisError(f"{folder}: the study's model has no palate, so there is no contact to analyse "
                                "(`tonguepipe assign --palate`)")
        palate = ModelDir.read(files.model.folder).palate_mesh()
        table = contact_table(res, palate)
        n_ok, study = int(res.ok.sum()), res.study
    out_dir.mkdir(parents=True, exist_ok=True)
    rows = table["rows"]
    header = ["run", "active controls", "touches", "area mm²", "peak kPa", *(f"{z} %" for z in ZONES),
              "centre x mm", "centre y mm"]
    body = [[r["run"], r["active"], "yes" if r["touches"] else "no", r["area_mm2"], r["peak_kpa"],
             *(100 * s for s in r["shares"]), r["centre"][0], r["centre"][1]] for r in rows]
    touching = [r for r in rows if r["touches"]]
    write_table(out_dir / "contact_runs", header, body, digits=3,
                title=f"Runs against the palate: {len(touching)} of {n_ok} ok runs touch it",
                note="area: FEBio's contact area of the dorsum surface; peak: the largest facet pressure; zone %: "
                     "share of the footprint on the palate (tonguepipe/analysis/contact.py).")
    zone_rows = [[z, sum(1 for r in touching if r["shares"][k] > 0)] for k, z in enumerate(ZONES)]
    write_table(out_dir / "contact_zones", ["zone", "runs touching it"], zone_rows,
                title="Where the runs touch the palate",
                note=f"dental: the upper incisors; alveolar: up to {ALVEOLAR_MM:g} mm behind them; post-alveolar: to "
                     f"{POSTALVEOLAR_MM:g} mm; palatal: the rest of the hard palate.")
    summary = {"study": study, "out": str(out_dir), "ok_runs": n_ok, "touching": len(touching),
               "zones": {z: n for z, n in zone_rows}, "max_area_mm2": max((r["area_mm2"] for r in rows), default=0.0),
               "max_peak_kpa": max((r["peak_kpa"] for r in rows), default=0.0)}
    atomic_write_text(out_dir / "contact.json", json.dumps(summary, indent=1) + "\n")
    if figures and touching:
        palatogram_figure(out_dir / PALATOGRAMS_PNG, palate, table, title=f"{study}: palatograms")
        summary["figure"] = PALATOGRAMS_PNG
    return summary


def unrolled(palate: PalateMesh) -> np.ndarray:
    """(n_vertices, 2) the palate surface unrolled for a palatogram: x, and the distance along the surface
    from its posterior edge (shortest paths over its edges), so that the incisors' lingual faces, which stand
    upright, become a band in front of the alveolar ridge instead of a line."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import dijkstra

    v = palate.points[: int(palate.faces.max()) + 1]
    e = np.concatenate([palate.faces[:, [0, 1]], palate.faces[:, [1, 2]], palate.faces[:, [2, 0]]])
    w = np.linalg.norm(v[e[:, 0]] - v[e[:, 1]], axis=1)
    g = coo_matrix((w, (e[:, 0], e[:, 1])), shape=(len(v), len(v))).tocsr()
    back = np.flatnonzero(v[:, 1] <= v[:, 1].min() + 0.5)
    s = dijkstra(g, directed=False, indices=back, min_only=True)
    s[~np.isfinite(s)] = 0.0
    return np.stack([v[:, 0], s], axis=1)


def palatogram_figure(path: Path, palate: PalateMesh, table: dict, *, title: str) -> Path:
    """The palatograms of the touching runs (single-muscle runs first, then by area), see the module docstring."""
    from matplotlib.collections import PolyCollection

    from .plots import _plt, _save

    plt = _plt()
    rows = table["rows"]
    idx = [k for k, r in enumerate(rows) if r["touches"]]
    idx.sort(key=lambda k: (len(rows[k]["active"].split()) != 1, -rows[k]["area_mm2"]))
    idx = idx[:MAX_PANELS]
    faces, zone = table["faces"], table["zone"]
    xy = unrolled(palate)[palate.faces]
    top = float(faces[idx].max()) * 1000.0 if idx else 1.0
    ncol = min(6, len(idx))
    nrow = -(-len(idx) // ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(2.3 * ncol, 2.9 * nrow + 0.6), squeeze=False)
    for ax in axes.ravel():
        ax.set_axis_off()
    for ax, k in zip(axes.ravel(), idx, strict=False):
        p = faces[k] * 1000.0
        ax.add_collection(PolyCollection(xy, facecolors="#f2efe9", edgecolors="none"))
        for z in range(1, len(ZONES)):  # the zones, faintly
            ax.add_collection(PolyCollection(xy[zone == z], facecolors="none", edgecolors="#d8d2c8", linewidths=0.2))
        hit = p > 0
        pc = PolyCollection(xy[hit], array=p[hit], cmap="inferno_r", edgecolors="none")
        pc.set_clim(0.0, top)
        ax.add_collection(pc)
        ax.set_xlim(xy[..., 0].min() - 1, xy[..., 0].max() + 1)
        ax.set_ylim(xy[..., 1].min() - 1, xy[..., 1].max() + 1)  # front (the incisors' edges) at the top
        ax.set_aspect("equal")
        r = rows[k]
        ax.set_title(f"{r['active']}\n{r['area_mm2']:.0f} mm², {r['peak_kpa']:.0f} kPa", fontsize=7)
    fig.suptitle(f"{title} (seen from below, unrolled, incisors at the top; colour: contact pressure, "
                 f"0-{top:.0f} kPa)", fontsize=9)
    fig.tight_layout()
    return _save(fig, path)
