"""Solid-mechanics measures of a deformed linear-tetrahedron mesh, as functions of arrays: element volumes,
J = det F, von Mises stress, and a run's diagnostics (:func:`diagnose`).

Below the results store in the layers: harvest computes every ok run's :class:`Diagnostics` and the store
keeps them as per-run datasets named by :data:`DIAGNOSTICS` (with their long names and units), so
nothing above has to recompute them; the validation criteria (§4.8) build on the same functions.

Von Mises stress is the full form of the Cauchy stress, √(½((σx−σy)² + (σy−σz)² + (σz−σx)²) + 3(τxy² +
τyz² + τxz²)); eq. 4.20 of the dissertation writes the normal terms only, which is the same quantity in
principal axes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def tet_volumes(points: np.ndarray, tets: np.ndarray) -> np.ndarray:
    """Signed volumes (n_el,) of linear tetrahedra, mm³ (positive for FEBio's node order)."""
    p = points[tets]
    return np.einsum("ij,ij->i", p[:, 1] - p[:, 0], np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 0])) / 6.0


def jacobians(points: np.ndarray, tets: np.ndarray, displacements: np.ndarray) -> np.ndarray:
    """J = det F per element (n_el,): for a linear tetrahedron F is constant, the ratio of the deformed to
    the reference volume."""
    return tet_volumes(points + displacements, tets) / tet_volumes(points, tets)


def elements_touching(tets: np.ndarray, nodes: np.ndarray) -> np.ndarray:
    """Boolean (n_el,): the elements with at least one node in ``nodes`` (0-based)."""
    mark = np.zeros(int(tets.max(initial=-1)) + 1, bool)
    mark[np.asarray(nodes, np.int64)] = True
    return mark[tets].any(axis=1)


def von_mises(stresses: np.ndarray) -> np.ndarray:
    """Von Mises stress (n,) from Cauchy stresses (n, 6) in FEBio's order sx sy sz sxy syz sxz (MPa)."""
    s = np.asarray(stresses, dtype=np.float64)
    sx, sy, sz, sxy, syz, sxz = (s[:, k] for k in range(6))
    return np.sqrt(0.5 * ((sx - sy) ** 2 + (sy - sz) ** 2 + (sz - sx) ** 2) + 3.0 * (sxy**2 + syz**2 + sxz**2))


#: The fields of :class:`Diagnostics`: (name, long name, units). The store's per-run datasets carry these
#: names, long names and units (an element index has no units).
DIAGNOSTICS = (
    ("j_min", "smallest element volume ratio J = det F", "1"),
    ("j_max", "largest element volume ratio J = det F", "1"),
    ("j_min_free", "smallest J over the elements that touch no fixed node", "1"),
    ("j_max_free", "largest J over the elements that touch no fixed node", "1"),
    ("volume_change", "whole-mesh volume change, (deformed - reference) / reference", "1"),
    ("vm_peak", "peak von Mises stress over the elements that touch no fixed node (NaN: no stresses)", "MPa"),
    ("vm_peak_element", "0-based row in element of that peak (-1: no stresses)", None),
    ("vm_peak_clamped", "peak von Mises stress over the elements that touch a fixed node (NaN: none)", "MPa"),
)


@dataclass(frozen=True)
class Diagnostics:
    """Solid-mechanics checks of one solved run (see :func:`diagnose`); fields as in :data:`DIAGNOSTICS`."""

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
    peak at the clamps is given beside it. Stresses that are NaN (elements not recorded) are skipped.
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
        at_clamps = vm[clamped & np.isfinite(vm)]
        if at_clamps.size:
            peak_c = float(at_clamps.max())
    Jf = J[~clamped] if (~clamped).any() else J
    return Diagnostics(float(J.min()), float(J.max()), float(Jf.min()), float(Jf.max()),
                       float(v.sum() / v0.sum() - 1.0), peak, where, peak_c)
