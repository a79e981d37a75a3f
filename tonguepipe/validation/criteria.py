"""The §4.8 measures (the tip box and its stress, the tolerances, the selection), as functions of arrays.

Frame: the mesh frame of docs/design/frame-and-units.md §2 is the dissertation's own (its Table 4.4 tip near (56.9, 102.6, 28.6) mm
and its stress region are numbers in it), so the §4.8 tip box is used as written: an element is in the
box when its centroid in the *reference* configuration lies anterior of y = 100.98, superior to z = 28.38
and within 54.45 ≤ x ≤ 59.4 mm; elements with a node on a fixed (clamped) node are left out (none lie near
the tip of the tongue; the rule matters for the diagnostics, where the clamps concentrate stress).

The box mean is the plain mean of the von Mises stress (:func:`tonguepipe.deformation.von_mises`) over
its elements, as in §4.8 ("the average σvm for the elements"); the volume-weighted mean is given beside
it. Element volumes, J and a run's diagnostics are :mod:`tonguepipe.deformation`'s (re-exported here).
"""

from __future__ import annotations

import numpy as np

from tonguepipe.deformation import Diagnostics, diagnose, elements_touching, jacobians, tet_volumes, von_mises

__all__ = ["TIP_BOX", "TIP_REFERENCE_MM", "TOLERANCES", "Diagnostics", "diagnose", "displacement_at",
           "elements_touching", "front_node", "jacobians",
           "region_stress", "select_mesh", "tet_volumes", "tip_box", "von_mises", "within_tolerance"]

#: §4.8's stress region (mm, mesh frame): y > Y, z > Z, X0 <= x <= X1.
TIP_BOX = {"y_min": 100.98, "z_min": 28.38, "x_min": 54.45, "x_max": 59.4}
#: §4.8: from the selected mesh on, the front-most node's displacement lies within these of the finest
#: mesh's (mm): (x, y, z) at full (0.35 MPa) and at half (0.175 MPa) activation of SL.
TOLERANCES = {"full": (0.029, 0.029, 0.79), "half": (0.18, 0.18, 0.95)}


#: A material point for the tip that is the same on every mesh: the front-most node of the dissertation's
#: selected 46,490-node mesh (Table 4.4), in the mesh frame. The front-most node itself is another point of
#: the tip on each mesh (its position moves by up to 2 mm over the series), so its displacement mixes the
#: mesh's convergence with where the node sits; the displacement interpolated at this fixed point does not.
TIP_REFERENCE_MM = (56.867, 102.582, 28.6478)


def displacement_at(points: np.ndarray, tets: np.ndarray, u: np.ndarray, x) -> tuple[np.ndarray, float]:
    """(u (3,), distance mm): the linear (tet4) interpolation of the nodal field u (n_nodes, 3) at the
    reference point x, in the element that contains it; for a point just outside the mesh (its surface is
    another polygon on every mesh) the nearest element's barycentric weights clipped to it. ``distance``
    is how far x lies outside that element's clipped point (0 inside)."""
    from scipy.spatial import cKDTree

    x = np.asarray(x, dtype=float)
    centroids = points[tets].mean(axis=1)
    k = min(64, len(tets))
    _, near = cKDTree(centroids).query(x, k=k)
    best, best_min, best_w = None, -np.inf, None
    for e in np.atleast_1d(near):
        v = points[tets[e]]
        T = (v[1:] - v[0]).T
        lam = np.linalg.solve(T, x - v[0])
        w = np.array([1.0 - lam.sum(), *lam])
        if w.min() > best_min:
            best, best_min, best_w = e, w.min(), w
    w = np.clip(best_w, 0.0, None)
    w /= w.sum()
    v = points[tets[best]]
    return w @ u[tets[best]], float(np.linalg.norm(w @ v - x))


def front_node(points: np.ndarray) -> int:
    """The front-most node (largest y; the first such node), the tongue tip of §4.8 and Table 4.4."""
    y = points[:, 1]
    return int(np.flatnonzero(y == y.max())[0])


def tip_box(points: np.ndarray, tets: np.ndarray, fixed: np.ndarray, box: dict = TIP_BOX) -> np.ndarray:
    """Boolean (n_el,): the elements of §4.8's stress region (reference centroids in ``box``), without
    those that touch a fixed node."""
    c = points[tets].mean(axis=1)
    inside = (
        (c[:, 1] > box["y_min"]) & (c[:, 2] > box["z_min"]) & (c[:, 0] >= box["x_min"]) & (c[:, 0] <= box["x_max"])
    )
    return inside & ~elements_touching(tets, fixed)


def region_stress(points: np.ndarray, tets: np.ndarray, stresses: np.ndarray, mask: np.ndarray) -> dict:
    """Mean von Mises stress over the elements of ``mask``: plain and volume-weighted (MPa), their count
    and the region's reference volume (mm³); NaN means when the region is empty."""
    vol = tet_volumes(points, tets)[mask]
    n = int(mask.sum())
    if n == 0:
        return {"vm_mean": float("nan"), "vm_mean_volume_weighted": float("nan"), "elements": 0, "volume_mm3": 0.0}
    vm = von_mises(stresses[mask])
    return {
        "vm_mean": float(vm.mean()),
        "vm_mean_volume_weighted": float((vm * vol).sum() / vol.sum()),
        "elements": n,
        "volume_mm3": float(vol.sum()),
    }


def within_tolerance(tip_u: np.ndarray, finest: np.ndarray, tolerance) -> np.ndarray:
    """Per mesh: is the front-most node's displacement (n, 3) within ``tolerance`` (x, y, z mm) of the
    finest mesh's (3,) in every component?"""
    return np.all(np.abs(np.asarray(tip_u) - np.asarray(finest)) <= np.asarray(tolerance), axis=-1)


def select_mesh(nodes: np.ndarray, ok_by_level: dict[str, np.ndarray]) -> int:
    """Index of the coarsest mesh from which on every finer mesh is within tolerance at every activation
    level (§4.8: "starting from the 46,490-node mesh, the x and y displacements are within …").

    ``nodes`` (n,) node counts, ``ok_by_level`` {level: (n,) bool}. Meshes are ordered by node count here;
    the finest is always within tolerance of itself, so there is always an answer (the finest, when no
    coarser mesh qualifies).
    """
    order = np.argsort(np.asarray(nodes), kind="stable")
    ok = np.ones(len(order), bool)
    for flags in ok_by_level.values():
        ok &= np.asarray(flags, bool)
    chosen = order[-1]
    for idx in reversed(order):
        if not ok[idx]:
            break
        chosen = idx
    return int(chosen)
