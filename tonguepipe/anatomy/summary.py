"""What an anatomy holds, as plain data (for ``tonguepipe anatomy info`` and the README): shape, voxel
counts and volumes per region (App. B bits and the consolidated grid), the tongue body's extent and tip,
attachment sites and sizes, fibre control vectors per muscle, and the bone landmarks (GG origin, hyoid).
"""

from __future__ import annotations

import numpy as np

from tonguepipe.frame import voxel_to_mm
from tonguepipe.model import BIT_REGIONS, CONSOLIDATED, Anatomy

from .formats import BIT_MUCOSA, bit_counts, consolidation_table


def body_measures(labels: np.ndarray, grid: np.ndarray, spacing: float) -> dict:
    """Extent (mm) of the tongue body (the mucosa's bounding box, the envelope of the body) and the tip:
    the centroid of the tissue voxels within 0.5 mm of the front-most (largest y) tissue voxel."""
    out: dict = {}
    shape = labels.shape
    mucosa = np.argwhere((labels & np.uint8(BIT_MUCOSA)) != 0)
    if len(mucosa):
        xyz = voxel_to_mm(mucosa, shape, spacing)
        ext = xyz.max(axis=0) - xyz.min(axis=0) + spacing
        out["body_extent_mm"] = {
            "x_width": round(float(ext[0]), 1),
            "y_length": round(float(ext[1]), 1),
            "z_height": round(float(ext[2]), 1),
        }
    tissue_j = np.nonzero((grid > 0).any(axis=(0, 2)))[0]
    if len(tissue_j):
        j = tissue_j[-1]
        ik = np.argwhere(grid[:, j, :] > 0)
        ijk = np.column_stack([ik[:, 0], np.full(len(ik), j), ik[:, 1]])
        tip = voxel_to_mm(ijk, shape, spacing).mean(axis=0)
        out["tip_mm"] = [round(float(v), 2) for v in tip]
    return out


def landmarks(anatomy: Anatomy) -> dict:
    """Bone landmarks from the attachment sets, as AssignProperties uses them for the §6.2.3 geniohyoid
    shift: the GG origin (centroid of ``gg_mandible``), the body of the hyoid (centroid of ``gg_hyoid``, GG's
    insertion), and the geniohyoid line between them: its length, how far the hyoid lies behind and below
    the GG origin, and the angle by which the line rises anteriorly. {} if either set is missing."""
    sets = [anatomy.attachments.get(site) for site in ("gg_mandible", "gg_hyoid")]
    if any(s is None or len(s) == 0 for s in sets):
        return {}
    origin, hyoid = (voxel_to_mm(np.asarray(s), anatomy.shape, anatomy.spacing).mean(axis=0) for s in sets)
    behind, below = float(origin[1] - hyoid[1]), float(origin[2] - hyoid[2])
    return {
        "gg_origin_mm": [round(float(v), 2) for v in origin],
        "hyoid_mm": [round(float(v), 2) for v in hyoid],
        "hyoid_behind_mm": round(behind, 2),
        "hyoid_below_mm": round(below, 2),
        "geniohyoid_length_mm": round(float(np.hypot(behind, below)), 2),
        "geniohyoid_rise_deg": round(float(np.degrees(np.arctan2(below, behind))), 2),
    }


def summarise(anatomy: Anatomy) -> dict:
    """A JSON-able summary of ``anatomy`` (volumes in cm³ = 1000 mm³)."""
    labels = anatomy.labels
    voxel_cm3 = anatomy.spacing**3 / 1000.0
    counts = bit_counts(labels)
    lut = consolidation_table(counts)
    hist = np.bincount(labels.ravel(order="K"), minlength=256)
    grid_counts = np.bincount(lut, weights=hist, minlength=9).astype(np.int64)
    grid = lut[labels]
    regions = {
        BIT_REGIONS[r]: {"bit": r, "voxels": counts[r], "volume_cm3": round(counts[r] * voxel_cm3, 3)}
        for r in range(1, 9)
    }
    consolidated = {
        CONSOLIDATED[v]: {
            "value": v,
            "voxels": int(grid_counts[v]),
            "volume_cm3": round(grid_counts[v] * voxel_cm3, 3),
        }
        for v in range(1, 9)
    }
    tissue = int(grid_counts[1:].sum())
    return {
        "shape": list(anatomy.shape),
        "voxel_mm": anatomy.spacing,
        "source": anatomy.meta.get("volume", {}).get("source", "unknown"),
        "tissue_voxels": tissue,
        "tissue_volume_cm3": round(tissue * voxel_cm3, 3),
        "regions": regions,
        "consolidated": consolidated,
        **body_measures(labels, grid, anatomy.spacing),
        "attachments": {site: int(len(ijk)) for site, ijk in anatomy.attachments.items()},
        "fibres": {prefix: int(len(f.loc)) for prefix, f in anatomy.fibres.items()},
        "landmarks": landmarks(anatomy),
        "phantom": anatomy.meta.get("phantom"),
    }


def format_summary(info: dict) -> str:
    """The summary as an aligned text block (what ``tonguepipe anatomy info`` prints)."""
    s = info["shape"]
    lines = [
        f"shape        {s[0]} x {s[1]} x {s[2]} voxels, {info['voxel_mm']} mm ({info['source']})",
        f"tissue       {info['tissue_voxels']:,} voxels, {info['tissue_volume_cm3']:.2f} cm3 (consolidated > 0)",
    ]
    if "body_extent_mm" in info:
        e = info["body_extent_mm"]
        lines.append(
            f"body         {e['y_length']} mm tip to root, {e['x_width']} mm wide, {e['z_height']} mm high"
        )
    if "tip_mm" in info:
        lines.append("tip          ({}, {}, {}) mm".format(*info["tip_mm"]))
    lines.append("region       bit    voxels      cm3  | consolidated  value    voxels      cm3")
    cons = list(info["consolidated"].items())
    for (name, r), (cname, c) in zip(info["regions"].items(), cons, strict=True):
        lines.append(
            f"  {name:<9}  {r['bit']:>3} {r['voxels']:>10,} {r['volume_cm3']:>8.2f}  |   {cname:<10}  {c['value']:>5}"
            f" {c['voxels']:>10,} {c['volume_cm3']:>8.2f}"
        )
    lines.append("attachments  " + ("  ".join(f"{k} {v}" for k, v in info["attachments"].items()) or "none"))
    lines.append("fibres       " + ("  ".join(f"{k} {v}" for k, v in info["fibres"].items()) or "none"))
    lm = info.get("landmarks")
    if lm:
        lines.append(
            "hyoid        {:.1f} mm behind and {:.1f} mm below the GG origin ({}, {}, {}) mm; geniohyoid line "
            "{:.1f} mm, rising {:.1f} deg anteriorly".format(
                lm["hyoid_behind_mm"], lm["hyoid_below_mm"], *lm["gg_origin_mm"], lm["geniohyoid_length_mm"],
                lm["geniohyoid_rise_deg"])
        )
    if info.get("phantom"):
        p = info["phantom"]
        lines.append(
            f"phantom      seed {p.get('seed')}  asymmetry {p.get('asymmetry')}  scale {p.get('scale')}"
        )
    return "\n".join(lines)
