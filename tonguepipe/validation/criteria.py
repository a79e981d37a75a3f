"""The §4.8 measures and a run's solid-mechanics diagnostics, as functions of arrays.

Frame: the mesh frame of SPEC §1 is the dissertation's own (its Table 4.4 tip near (56.9, 102.6, 28.6) mm
and its stress region are numbers in it), so the §4.8 tip box is used as written: an element is in the
box when its centroid in the *reference* configuration lies anterior of y = 100.98, superior to z = 28.38
and within 54.45 ≤ x ≤ 59.4 mm; elements with a node on a fixed (clamped) node are left out (none lie near
the tip of the tongue; the rule matters for the diagnostics, where the clamps concentrate stress).

Von Mises stress is the full form of the Cauchy stress, √(½((σx−σy)² + (σy−σz)² + (σz−σx)²) + 3(τxy² +
τyz² + τxz²)); eq. 4.20 writes the normal terms only, which is the same quantity in principal axes. The
box mean is the plain mean over its elements, as in §4.8 ("the average σvm for the elements"); the
volume-weighted mean is given beside it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: §4.8's stress region (mm, mesh frame): y > Y, z > Z, X0 <= x <= X1.
TIP_BOX = {"y_min": 100.98, "z_min": 28.38, "x_min": 54.45, "x_max": 59.4}
#: §4.8: from the selected mesh on, the front-most node's displacement lies within these of the finest
#: mesh's (mm): (x, y, z) at full (0.35 MPa) and at half (0.175 MPa) activation of SL.
TOLERANCES = {"full": (0.029, 0.029, 0.79), "half": (0.18, 0.18, 0.95)}


def tet_volumes(points: np.ndarray, tets: np.ndarray) -> np.ndarray:
    """Signed volumes (n_el,) of linear tetrahedra, mm³ (positive for FEBio's node order)."""
    p = points[tets]
    return np.einsum("ij,ij->i", p[:, 1] - p[:, 0], np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 0])) / 6.0


def jacobians(points: np.ndarray, tets: np.ndarray, displacements: np.ndarray) -> np.ndarray:
    """J = det F per element (n_el,): for a linear tetrahedron F is constant, the ratio of the deformed to
    the reference volume."""
    v0 = tet_volumes(points, tets)
    v = tet_volumes(points + displacements, tets)
    return v / v0


def front_node(points: np.ndarray) -> int:
    """The front-most node (largest y; the first such node), the tongue tip of §4.8 and Table 4.4."""
    y = points[:, 1]
    return int(np.flatnonzero(y == y.max())[0])


def elements_touching(tets: np.ndarray, nodes: np.ndarray) -> np.ndarray:
    """Boolean (n_el,): the elements with at least one node in ``nodes`` (0-based)."""
    mark = np.zeros(int(tets.max()) + 1, bool)
    mark[np.asarray(nodes, np.int64)] = True
    return mark[tets].any(axis=1)


def tip_box(points: np.ndarray, tets: np.ndarray, fixed: np.ndarray, box: dict = TIP_BOX) -> np.ndarray:
    """Boolean (n_el,): the elements of §4.8's stress region (reference centroids in ``box``), without
    those that touch a fixed node."""
    c = points[tets].mean(axis=1)
    inside = (
        (c[:, 1] > box["y_min"]) & (c[:, 2] > box["z_min"]) & (c[:, 0] >= box["x_min"]) & (c[:, 0] <= box["x_max"])
    )
    return inside & ~elements_touching(tets, fixed)


def von_mises(stresses: np.ndarray) -> np.ndarray:
    """Von Mises stress (n,) from Cauchy stresses (n, 6) in FEBio's order sx sy sz sxy syz sxz (MPa)."""
    s = np.asarray(stresses, dtype=np.float64)
    sx, sy, sz, sxy, syz, sxz = (s[:, k] for k in range(6))
    return np.sqrt(0.5 * ((sx - sy) ** 2 + (sy - sz) ** 2 + (sz - sx) ** 2) + 3.0 * (sxy**2 + syz**2 + sxz**2))


@dataclass(frozen=True)
class Diagnostics:
    """Solid-mechanics checks of one solved run (see :func:`diagnose`)."""

    j_min: float
    j_max: float
    j_min_free: float  # over the elements that touch no fixed node
    j_max_free: float
    volume_change: float  # (deformed − reference) / reference volume of the whole mesh
    vm_peak: float  # MPa, over elements that touch no fixed node (NaN without stresses)
    vm_peak_element: int  # 0-based element of that peak (-1 without stresses)
    vm_peak_clamped: float  # MPa, over the elements that touch a fixed node

    def as_dict(self) -> dict:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


def diagnose(points: np.ndarray, tets: np.ndarray, displacements: np.ndarray, fixed: np.ndarray,
             stresses: np.ndarray | None = None) -> Diagnostics:
    """min/max J (all elements, and those away from the clamps), the mesh's volume change and the peak von
    Mises stress away from the clamps.

    A nearly incompressible tongue (k/c1 = 1000) keeps J within a few per cent of 1 and its volume within
    a fraction of a per cent; a J ≤ 0 is an inverted element. The clamps (nodes fixed at the attachments)
    carry singular stresses, so the peak is taken over the elements that touch no fixed node, and the
    peak at the clamps is given beside it.
    """
    v0 = tet_volumes(points, tets)
    v = tet_volumes(points + displacements, tets)
    J = v / v0
    clamped = elements_touching(tets, fixed)
    peak, where, peak_c = float("nan"), -1, float("nan")
    if stresses is not None:
        vm = von_mises(stresses)
        free = np.flatnonzero(~clamped & np.isfinite(vm))
        if free.size:
            k = int(free[np.argmax(vm[free])])
            peak, where = float(vm[k]), k
        if clamped.any():
            peak_c = float(np.nanmax(vm[clamped]))
    Jf = J[~clamped] if (~clamped).any() else J
    return Diagnostics(float(J.min()), float(J.max()), float(Jf.min()), float(Jf.max()),
                       float(v.sum() / v0.sum() - 1.0), peak, where, peak_c)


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
