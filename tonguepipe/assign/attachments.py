"""Fixed and prescribed node sets from the attachment voxels (docs/design/frame-and-units.md §6, docs/design/pipeline.md §2 step 6).

A node is attached to a site when it lies within ``radius_mm`` (2 mm) of any of the site's voxels
(voxel centres in the mesh frame; one cKDTree over the nodes, queried with every site's voxels).

Without the hyoid option every attachment node is fixed (all three dofs). With it, the nodes of the
hyoid-side sites (``gg_hyoid``, ``hg_hyoid_left``, ``hg_hyoid_right``, plus the ``hyoid`` bone set) form
the ``hyoid`` set and those of the mandible (``gg_mandible`` plus the ``mandible`` bone set) the ``mandible``
set; both get prescribed displacements (zero unless a run deck shifts them), and only the styloid nodes
stay in the fixed set. A node in both moving sets belongs to the hyoid.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.spatial import cKDTree

from tonguepipe.errors import AssignError
from tonguepipe.frame import voxel_to_mm
from tonguepipe.model import ATTACHMENT_SITES

HYOID_SITES = ("gg_hyoid", "hg_hyoid_left", "hg_hyoid_right", "hyoid")
MANDIBLE_SITES = ("gg_mandible", "mandible")


@dataclass(frozen=True)
class NodeSets:
    """0-based sorted node ids. per_site: site -> ids within the radius of that site's voxels."""

    fixed: np.ndarray
    hyoid: np.ndarray
    mandible: np.ndarray
    per_site: dict[str, np.ndarray] = field(default_factory=dict)


def site_nodes(points: np.ndarray, voxels: np.ndarray, shape, spacing: float, radius_mm: float) -> np.ndarray:
    """Sorted ids of the nodes (points (n_nodes, 3) mm) within radius_mm of any voxel (m, 3) i j k."""
    tree = cKDTree(points)
    centres = voxel_to_mm(np.asarray(voxels, float).reshape(-1, 3), shape=shape, spacing=spacing)
    hits = tree.query_ball_point(centres, radius_mm)
    if len(hits) == 0:
        return np.zeros(0, dtype=np.int64)
    return np.unique(np.concatenate([np.asarray(h, dtype=np.int64) for h in hits] + [np.zeros(0, np.int64)]))


def attachment_sets(
    points: np.ndarray,
    attachments: dict[str, np.ndarray],
    shape,
    spacing: float,
    *,
    hyoid: bool = False,
    radius_mm: float = 2.0,
) -> NodeSets:
    """Fixed / hyoid / mandible node sets of a mesh (points (n_nodes, 3) mm) from the anatomy's sites.

    Raises AssignError when one of the six attachment sites of docs/design/frame-and-units.md §4 is missing or has no voxels, or
    when no node at all is fixed.
    """
    for site in ATTACHMENT_SITES:
        vox = attachments.get(site)
        if vox is None or len(vox) == 0:
            raise AssignError(f"anatomy: attachment site {site!r} is empty (attachments/{site}.txt has no voxels)")
    sites = [s for s in ATTACHMENT_SITES] + [s for s in ("hyoid", "mandible") if hyoid and len(attachments.get(s, ())) > 0]
    per_site = {s: site_nodes(points, attachments[s], shape, spacing, radius_mm) for s in sites}
    empty = np.zeros(0, dtype=np.int64)
    if hyoid:
        hy = np.unique(np.concatenate([per_site.get(s, empty) for s in HYOID_SITES]))
        mand = np.setdiff1d(np.unique(np.concatenate([per_site.get(s, empty) for s in MANDIBLE_SITES])), hy)
        rest = [per_site[s] for s in ATTACHMENT_SITES if s not in HYOID_SITES + MANDIBLE_SITES]
        fixed = np.setdiff1d(np.unique(np.concatenate(rest + [empty])), np.r_[hy, mand])
    else:
        hy, mand = empty, empty
        fixed = np.unique(np.concatenate([per_site[s] for s in ATTACHMENT_SITES]))
    if fixed.size + hy.size + mand.size == 0:
        raise AssignError(f"no mesh node lies within {radius_mm} mm of any attachment voxel: the model would float")
    return NodeSets(fixed=fixed, hyoid=hy, mandible=mand, per_site=per_site)
