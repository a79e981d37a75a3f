"""The laminae of transversus/verticalis and of the GG/VR interdigitation (docs/design/pipeline.md §2 steps 3–4, §4.6).

TV/VR: on the centre sagittal slice of the TV label (the slice at the mean ``i`` of the TV voxels), the
dissertation drew a centre line by hand (a cubic B-spline, Fig. 4.6). Here it is found automatically:
the longest path through the slice's skeleton, trimmed at both ends (where a skeleton forks into the
corners), smoothed by a cubic smoothing B-spline (scipy ``splprep``) and extended along its end tangents
so that it spans the whole region. The length of the line over the TV region is cut into N equal
intervals; an element's lamina is the interval of its nearest point on the line in the (y, z) plane. For
points near the line this is the interval between the planes normal to the line (extruded along x) of
the dissertation; far from a strongly curved line, nearest-point projection is the well-defined version
of "between two normal planes" (those planes would cross). Even lamina -> transversus, odd -> verticalis.

GG/VR: in the top view of GG (the union of its axial slices), the left and right boundaries are fitted
by two straight lines x = a + b·y (least squares over the rows' extreme voxels); M lines interpolated
between them, extruded vertically, bound M interleaved laminae: even -> genioglossus, odd -> verticalis.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import interpolate as spi
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components, dijkstra
from scipy.spatial import cKDTree

from tonguepipe.errors import AssignError

#: Fraction of the skeleton path dropped at each end before fitting the spline.
TRIM_FRACTION = 0.15
#: Samples of the dense centre line (per mm of the region's extent, at least 2000).
DENSE_SAMPLES = 4000


@dataclass(frozen=True)
class CentreLine:
    """A centre line in the (y, z) plane, mm: dense samples (n, 2) with arc length s (n,), and the
    arc-length interval [s0, s1] that the TV region spans on the slice. ``x_mm`` is the slice position."""

    points: np.ndarray
    s: np.ndarray
    s0: float
    s1: float
    x_mm: float
    control: np.ndarray  # (m, 2) spline control points (for pictures)

    def arc_length(self, yz: np.ndarray) -> np.ndarray:
        """(n, 2) points (y, z) mm -> (n,) arc length of the nearest point on the line.

        The nearest sample (cKDTree) is refined by exact projection onto its two adjacent segments.
        """
        q = np.asarray(yz, float).reshape(-1, 2)
        _, idx = cKDTree(self.points).query(q)
        best_s = self.s[idx].astype(float)
        best_d = np.linalg.norm(q - self.points[idx], axis=1)
        for a in (idx - 1, idx):
            ok = (a >= 0) & (a < len(self.points) - 1)
            a = np.clip(a, 0, len(self.points) - 2)
            p0, p1 = self.points[a], self.points[a + 1]
            seg = p1 - p0
            ll = np.maximum((seg**2).sum(axis=1), 1e-300)
            t = np.clip(((q - p0) * seg).sum(axis=1) / ll, 0.0, 1.0)
            d = np.linalg.norm(q - (p0 + t[:, None] * seg), axis=1)
            better = ok & (d < best_d)
            best_d = np.where(better, d, best_d)
            best_s = np.where(better, self.s[a] + t * np.sqrt(ll), best_s)
        return best_s

    def lamina(self, yz: np.ndarray, n_laminae: int) -> np.ndarray:
        """(n, 2) points -> (n,) lamina index 0..n_laminae-1 (clipped at both ends)."""
        t = (self.arc_length(yz) - self.s0) / max(self.s1 - self.s0, 1e-12)
        return np.clip(np.floor(t * n_laminae), 0, n_laminae - 1).astype(np.int64)


def centre_slice(tv_mask: np.ndarray) -> int:
    """The centre sagittal slice i of a (I, J, K) bool mask: the rounded mean i of its voxels."""
    i = np.nonzero(tv_mask.any(axis=(1, 2)))[0]
    if i.size == 0:
        raise AssignError("anatomy: the TV label is empty, so there is no centre line for the laminae")
    counts = tv_mask.sum(axis=(1, 2))
    return int(np.rint((np.arange(tv_mask.shape[0]) * counts).sum() / counts.sum()))


def _longest_skeleton_path(mask2d: np.ndarray) -> np.ndarray:
    """(J, K) bool -> (n, 2) pixel coordinates of the longest geodesic path of the mask's skeleton."""
    from skimage.morphology import skeletonize

    skel = skeletonize(mask2d)
    pix = np.argwhere(skel)
    if len(pix) < 2:
        return np.argwhere(mask2d)[[0, -1]] if mask2d.sum() >= 2 else pix
    index = -np.ones(mask2d.shape, dtype=np.int64)
    index[pix[:, 0], pix[:, 1]] = np.arange(len(pix))
    rows, cols, w = [], [], []
    for dj, dk in ((0, 1), (1, 0), (1, 1), (1, -1)):
        q = pix + (dj, dk)
        ok = (q[:, 0] < mask2d.shape[0]) & (q[:, 1] >= 0) & (q[:, 1] < mask2d.shape[1])
        nb = np.full(len(pix), -1)
        nb[ok] = index[q[ok, 0], q[ok, 1]]
        has = nb >= 0
        rows.append(np.flatnonzero(has))
        cols.append(nb[has])
        w.append(np.full(has.sum(), np.hypot(dj, dk)))
    r, c, ww = np.concatenate(rows), np.concatenate(cols), np.concatenate(w)
    g = coo_matrix((ww, (r, c)), shape=(len(pix), len(pix))).tocsr()
    g = g + g.T
    _, comp = connected_components(g, directed=False)
    big = np.bincount(comp).argmax()
    nodes = np.flatnonzero(comp == big)
    # Two sweeps: farthest from an arbitrary node, then farthest from that one.
    d0 = dijkstra(g, indices=nodes[0])
    a = nodes[np.argmax(np.where(np.isfinite(d0[nodes]), d0[nodes], -1))]
    d1, pred = dijkstra(g, indices=a, return_predecessors=True)
    b = nodes[np.argmax(np.where(np.isfinite(d1[nodes]), d1[nodes], -1))]
    path = [b]
    while path[-1] != a:
        path.append(pred[path[-1]])
    return pix[np.array(path[::-1])]


def fit_centre_line(tv_mask: np.ndarray, spacing: float, *, slice_i: int | None = None) -> CentreLine:
    """The TV centre line on the centre sagittal slice of ``tv_mask`` (I, J, K) bool; mm, mesh frame."""
    i = centre_slice(tv_mask) if slice_i is None else slice_i
    sl = tv_mask[i]  # (J, K)
    if sl.sum() < 4:
        raise AssignError(f"anatomy: the centre sagittal slice i = {i} of the TV label has fewer than 4 voxels")
    k_max = tv_mask.shape[2] - 1
    to_yz = lambda jk: np.c_[spacing * jk[:, 0], spacing * (k_max - jk[:, 1])]  # noqa: E731
    path = to_yz(_longest_skeleton_path(sl).astype(float))
    # Root (posterior, small y) first, so lamina 0 is at the root: deterministic orientation.
    if path[0, 0] > path[-1, 0] or (path[0, 0] == path[-1, 0] and path[0, 1] > path[-1, 1]):
        path = path[::-1]
    n = len(path)
    cut = int(TRIM_FRACTION * n)
    core = path[cut : n - cut] if n - 2 * cut >= 4 else path
    # Thin the pixel path to control points about 1 mm apart, then a cubic smoothing spline through them.
    seg = np.r_[0, np.cumsum(np.linalg.norm(np.diff(core, axis=0), axis=1))]
    step = max(1.0, seg[-1] / 40)
    keep = np.unique(np.searchsorted(seg, np.arange(0, seg[-1] + 1e-9, step)).clip(0, len(core) - 1))
    ctrl = core[np.r_[keep, len(core) - 1]] if keep[-1] != len(core) - 1 else core[keep]
    ctrl = ctrl[np.r_[True, np.any(np.diff(ctrl, axis=0) != 0, axis=1)]]
    if len(ctrl) >= 4:
        tck, _ = spi.splprep(ctrl.T, k=3, s=len(ctrl) * (0.5 * spacing) ** 2)
        curve = np.array(spi.splev(np.linspace(0, 1, DENSE_SAMPLES), tck)).T
    elif len(ctrl) >= 2:
        curve = np.linspace(ctrl[0], ctrl[-1], DENSE_SAMPLES)
    else:
        raise AssignError(f"anatomy: the TV slice i = {i} is too small to define a centre line")
    # Extend along the end tangents so every point of the region projects inside the line's span.
    extent = float(np.ptp(to_yz(np.argwhere(sl).astype(float)), axis=0).max()) + 10.0
    curve = _extend(curve, extent)
    s = np.r_[0, np.cumsum(np.linalg.norm(np.diff(curve, axis=0), axis=1))]
    line = CentreLine(points=curve, s=s, s0=0.0, s1=1.0, x_mm=spacing * i, control=ctrl)
    s_region = line.arc_length(to_yz(np.argwhere(sl).astype(float)))
    return CentreLine(points=curve, s=s, s0=float(s_region.min()), s1=float(s_region.max()), x_mm=spacing * i, control=ctrl)


def _extend(curve: np.ndarray, length: float, n: int = 400) -> np.ndarray:
    """Prepend/append straight segments of ``length`` mm along the end tangents of a dense curve (m, 2)."""
    # Tangents over the last 5 % of the curve: robust to a spline's curl right at its ends.
    m = max(1, len(curve) // 20)
    t0 = curve[0] - curve[m]
    t1 = curve[-1] - curve[-1 - m]
    t0 /= max(np.linalg.norm(t0), 1e-12)
    t1 /= max(np.linalg.norm(t1), 1e-12)
    a = np.linspace(length, 0, n, endpoint=False)[:, None]
    return np.vstack([curve[0] + a * t0, curve, curve[-1] + a[::-1] * t1])


@dataclass(frozen=True)
class GGBounds:
    """The two boundary lines of GG in the top view: x = a + b·y for the left (low x) and right edges."""

    left: tuple[float, float]
    right: tuple[float, float]

    def fraction(self, xy: np.ndarray) -> np.ndarray:
        """(n, 2) points (x, y) mm -> (n,) position across GG, 0 at the left line, 1 at the right."""
        xy = np.asarray(xy, float)
        xl = self.left[0] + self.left[1] * xy[:, 1]
        xr = self.right[0] + self.right[1] * xy[:, 1]
        return (xy[:, 0] - xl) / np.maximum(xr - xl, 1e-9)

    def lamina(self, xy: np.ndarray, m_laminae: int) -> np.ndarray:
        return np.clip(np.floor(self.fraction(xy) * m_laminae), 0, m_laminae - 1).astype(np.int64)


def fit_gg_bounds(gg_mask: np.ndarray, spacing: float) -> GGBounds:
    """Left/right boundary lines of the top view (union over k) of a (I, J, K) GG mask; mm."""
    top = gg_mask.any(axis=2)  # (I, J)
    rows = np.flatnonzero(top.any(axis=0))
    if rows.size == 0:
        raise AssignError("anatomy: the GG label is empty, so the GG/VR interdigitation has no bounds")
    lo = np.array([np.flatnonzero(top[:, j])[0] for j in rows], float) - 0.5
    hi = np.array([np.flatnonzero(top[:, j])[-1] for j in rows], float) + 0.5
    y = spacing * rows
    if rows.size >= 2:
        bl, al = np.polyfit(y, spacing * lo, 1)
        br, ar = np.polyfit(y, spacing * hi, 1)
    else:
        al, bl, ar, br = spacing * lo[0], 0.0, spacing * hi[0], 0.0
    return GGBounds(left=(float(al), float(bl)), right=(float(ar), float(br)))
