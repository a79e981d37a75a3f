"""The anatomical phantom of docs/design/frame-and-units.md §7: a procedural, deterministic tongue in the App. B formats.

Construction (all in mm, in the mesh frame of :mod:`tonguepipe.frame`; midline x = 56.76 mm, i = 172):

* **Tongue coordinates.** A mid-sagittal centreline c(s) (a cubic Bézier in (y, z), arc length s from the
  tip, s = 0, to the root, s = L) runs from the tip (102.3, 26.0; the body's front-most voxel then lies at
  (102.6, 28.5) as the centreline rises) back along the dorsum and curves down
  towards the hyoid. Every point gets s (nearest point on the centreline), n (signed offset along the dorsal
  normal N(s)) and u = x − 56.76 (lateral; u > 0 is the specimen's left, as i runs right to left).
* **Body.** A swept rounded cross-section: (|u|/W(s))^p + (|n|/H(s))^p <= 1 with p = 2.4, half-width
  W(s) (≈ 25 mm), dorsal and ventral half-heights Hd(s), Hv(s), and elliptical caps at tip and root, so the
  dorsum is a smooth curve. The left half is (1 + asymmetry) wider, the right (1 − asymmetry).
* **Mucosa.** The body voxels within 1 mm of its outside (exact Euclidean distance transform).
* **Muscles** (inside the body below the mucosa unless stated): SL a 4 mm dorsal sheet tip to root;
  IL paired flat bundles (≈ 11 × 7 mm) in the inferior-lateral tongue under TV, from 1 mm behind the tip
  to 10 mm before the root; GG a midline slab (|u| <= 4.5 mm at the floor, widening to 7.8 mm under the
  dorsum) fanning from its origin on the mandibular symphysis to the dorsum, plus a band below the body
  from the symphysis back to the body of the hyoid (its inferior fibres); HG paired 4 mm parasagittal
  sheets rising, and fanning forward as they rise, from the greater horns of the hyoid into the lateral
  tongue; SG paired tubes from the styloid processes (posterior, superior, lateral: outside the body) into
  the posterior lateral tongue, then tapering a short way forward, lateral to HG, to end at its junction
  with HG (Fig. 3.16); TV everything else. The GG slab's upper part also carries the TV bit (the GG∩TV
  interdigitation, consolidated value 8). Muscles are otherwise exclusive (SG, HG, IL, SL, GG in that
  order of precedence) and each is kept as its largest connected piece.
* **Bone** (bit 7): the mandibular symphysis, a capsule leaning forward whose lingual face carries the GG
  origin 16.5 mm below the tip; a U-shaped hyoid whose body lies 9.4 mm below and 48 mm behind the GG
  origin and whose greater horns run back under the root (the ROI's floor bounds the depth); and two short
  styloid-process stubs that end where SG starts (so that the SG attachments, like the others, touch
  bone). Bone voxels carry no other bit; where the body meets the mandible or the hyoid, the bone wins.
* **Palate** (not a label: a surface, ``palate.stl``): the hard palate and the lingual faces of the upper
  incisors over the tongue at rest, ``palate_gap`` (3 mm) from it at the narrowest point
  (:mod:`tonguepipe.anatomy.palate`).
* **Attachments.** Site files hold the muscle voxels 26-adjacent to their bone (the dissertation's "regions
  of tongue muscle that are adjacent to bone", §3.2.2.9); the bone sets ``hyoid`` and ``mandible`` hold the
  bone voxels 26-adjacent to tongue tissue.
* **Fibres.** Control points on a lattice (6 mm, 3.6 mm for thin muscles; 40-300 per field) inside each muscle; unit directions:
  GG radial from the symphysis (the fan), HG rising and slightly anterior, SG along its path (styloid to
  entry, entry to its end), TV (``tr``) transverse (x), VE (``ve``, sampled in TV) along the dorsal normal N(s), SL
  and IL along the centreline tangent.

Options: ``seed`` perturbs the shape parameters by a few per cent (deterministically), ``asymmetry`` is the
left/right width imbalance (fraction), ``scale`` scales the whole anatomy about the tip (0.6-1.25; above
1.01 it is also lifted so that the hyoid stays inside the ROI, see :func:`scale_lift`), and
``spacing`` (an addition to the contract, default 0.33 mm) samples the same anatomy on a coarser grid that
covers the same ROI in mm, for fast tests. Memory: the work is done on a box around the tongue in float32
(≈ 1 GB peak at full resolution).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy import ndimage
from scipy.interpolate import PchipInterpolator
from scipy.spatial import cKDTree

from tonguepipe.errors import AnatomyError
from tonguepipe.frame import ROI_SHAPE, VOXEL_MM
from tonguepipe.model import Anatomy, FibreField

from .formats import BIT_BONE, BIT_GG, BIT_HG, BIT_IL, BIT_MUCOSA, BIT_SG, BIT_SL, BIT_TV
from .palate import PALATE_GAP_MM, phantom_palate

GENERATOR_VERSION = "2"
MIDLINE_X = 172 * VOXEL_MM  # 56.76 mm: the centre sagittal slice of TV (docs/design/frame-and-units.md §2)
TIP_YZ = (102.6, 28.5)
SUPERELLIPSE_P = 2.4
MUCOSA_MM = 1.0
MAX_SCALE = 1.25  # the largest phantom whose styloid processes and hyoid still fit the App. B ROI
PAIRED = ("HG", "SG", "IL")
ROI_EXTENT_MM = tuple(n * VOXEL_MM for n in ROI_SHAPE)
# Box (mm, unscaled anatomy) that holds every structure: tongue, bones, styloid processes.
WORK_BOX_MM = ((MIDLINE_X - 38.0, MIDLINE_X + 38.0), (14.0, 111.0), (0.0, 84.0))


@dataclass(frozen=True)
class Params:
    """Shape parameters of the phantom (mm), before ``scale``; :func:`phantom_params` perturbs them."""

    bezier: tuple = ((102.3, 26.0), (80.0, 35.0), (38.0, 42.0), (39.0, 7.0))
    width_knots: tuple = (0.0, 0.15, 0.45, 0.75, 1.0)  # in s/L
    half_width: tuple = (17.0, 22.0, 25.5, 24.0, 20.0)
    half_height_dorsal: tuple = (10.0, 12.0, 13.0, 12.0, 10.0)
    # The free tip is thin underneath (the sublingual region lies below it), so the ventral half-height
    # grows from the tip backwards; the floor of the oral tongue lies about 14-18 mm above the ROI floor.
    half_height_ventral: tuple = (8.5, 12.5, 16.0, 14.0, 10.0)
    tip_cap: float = 14.0
    root_cap: float = 6.0
    asymmetry: float = 0.04
    # bones. The mandibular symphysis is a capsule in the sagittal plane leaning forward (its lingual face
    # slopes down and back from under the tip, as in a sagittal section of the chin), rounded in x. Its
    # lingual face carries the GG origin (the genial tubercles).
    gg_origin: tuple = (92.0, 12.0)  # (y, z) of the GG origin on the lingual face of the symphysis
    symphysis_tilt_deg: float = 22.0  # the symphysis axis leans this far forward of vertical
    symphysis_radius: float = 5.5  # half-thickness (lingual to labial) of the capsule, mm
    symphysis_extent: tuple = (-11.0, 0.0)  # the axis runs from/to these distances of the GG-origin level
    symphysis_half_width: float = 15.0  # x
    # The hyoid: a body across the midline, 9.4 mm below and 48 mm behind the GG origin (the geniohyoid
    # line rises 11 degrees anteriorly; the ROI's floor, 28.5 mm below the tip, bounds the depth), and
    # greater horns that run back ~24 mm, out and slightly up, under the root (where HG rises from them).
    hyoid_y: float = 44.0
    hyoid_z: float = 2.6
    hyoid_half_length: float = 22.0  # |u| of the horn tips
    hyoid_horn_back: float = 0.05  # y of the axis = hyoid_y - hyoid_horn_back * u^2
    hyoid_horn_rise: float = 0.006  # z of the axis = hyoid_z + hyoid_horn_rise * u^2
    hyoid_radius: tuple = (3.5, 2.2)  # (y, z)
    # The styloid processes: posterior, superior and lateral; SG leaves their tips (low enough that a
    # phantom scaled by 1.25 still holds them inside the ROI).
    styloid_tip: tuple = (31.0, 22.0, 66.0)  # (|u|, y, z)
    styloid_base: tuple = (34.0, 16.0, 78.0)
    # muscles
    gg_half_width: float = 6.5
    sl_thickness: float = 4.0
    # IL: a flat bundle (half-axes lateral x ventral-dorsal) in the inferior-lateral tongue under TV,
    # lateral to GG, from near the root to under the tip (§3.1.0.7). It is larger than a dissected IL
    # because, as in the dissertation's segmentation (§3.2.2.3, §6.1.1), it also holds the voxels of
    # SG's anterior bundle that runs along its inferior surface to the tip.
    il_half_axes: tuple = (5.5, 3.5)
    il_lateral: float = 0.55  # u / W of its axis
    il_depth: float = 0.75  # its axis: this fraction of the way from the centreline to the ventral surface
    il_gap: float = 0.4  # mm at least between the bundle and the mucosa
    il_extent: tuple = (1.0, 10.0)  # starts this far behind the tip, ends this far before the root
    sg_radius: float = 3.0
    sg_entry: float = 0.72  # s/L where SG enters the lateral tongue
    # SG ends where it meets HG (Fig. 3.16, §6.1.1: "terminating approximately in the place that it meets
    # hyoglossus"): this s/L, lateral to the HG sheet, at the height of HG's upper edge.
    sg_end: float = 0.58
    sg_end_radius: float = 1.6  # the bundle tapers from sg_radius at the entry to this at its end
    sg_inset: float = 4.2  # mm inside the lateral surface
    hg_offset: float = 13.0  # |u| of the sheet's medial face
    hg_thickness: float = 4.0
    hg_length: float = 22.0  # antero-posterior extent above the hyoid
    # the hard palate's least distance to the tongue at rest, mm (not scaled; tonguepipe.anatomy.palate)
    palate_gap: float = PALATE_GAP_MM


def phantom_params(seed: int = 0, asymmetry: float = 0.04) -> Params:
    """The default parameters with the seed's few-per-cent perturbation (deterministic)."""
    rng = np.random.default_rng(seed)

    def jitter(values, rel):
        v = np.asarray(values, dtype=float)
        return tuple(float(x) for x in v * (1.0 + rel * np.clip(rng.standard_normal(v.shape), -2, 2)))

    base = Params()
    bez = np.asarray(base.bezier, dtype=float)
    bez[1:] += np.clip(rng.standard_normal((3, 2)), -2, 2) * 1.2  # the tip stays put
    return Params(
        bezier=tuple(map(tuple, bez)),
        half_width=jitter(base.half_width, 0.03),
        half_height_dorsal=jitter(base.half_height_dorsal, 0.03),
        half_height_ventral=jitter(base.half_height_ventral, 0.03),
        asymmetry=float(asymmetry),
        il_lateral=jitter([base.il_lateral], 0.04)[0],
        hg_offset=jitter([base.hg_offset], 0.04)[0],
        sg_entry=jitter([base.sg_entry], 0.03)[0],
        sg_end=jitter([base.sg_end], 0.03)[0],
        hyoid_y=jitter([base.hyoid_y], 0.02)[0],
    )


# ----------------------------------------------------------------------------------------- centreline
class Centreline:
    """The mid-sagittal centreline, sampled densely: points c (m, 2) in (y, z), arc length s (m,),
    unit tangents T (m, 2) pointing tip -> root, dorsal normals N (m, 2)."""

    def __init__(self, bezier, n_samples: int = 2000):
        p = np.asarray(bezier, dtype=float)
        t = np.linspace(0.0, 1.0, n_samples)[:, None]
        c = (1 - t) ** 3 * p[0] + 3 * (1 - t) ** 2 * t * p[1] + 3 * (1 - t) * t**2 * p[2] + t**3 * p[3]
        d = -3 * (1 - t) ** 2 * p[0] + 3 * (1 - 4 * t + 3 * t**2) * p[1] + 3 * (2 * t - 3 * t**2) * p[2]
        d = d + 3 * t**2 * p[3]
        self.c = c
        self.T = d / np.linalg.norm(d, axis=1, keepdims=True)
        # Rotate the tangent by -90 degrees: at the tip (T = -y) this gives N = +z (dorsal).
        self.N = np.stack([self.T[:, 1], -self.T[:, 0]], axis=1)
        seg = np.linalg.norm(np.diff(c, axis=0), axis=1)
        self.s = np.concatenate([[0.0], np.cumsum(seg)])
        self.length = float(self.s[-1])
        self._tree = cKDTree(c)

    def project(self, yz: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(n, 2) points -> (s, n_offset, sample index); s is NaN beyond either end."""
        _, idx = self._tree.query(yz)
        rel = yz - self.c[idx]
        along = np.einsum("ij,ij->i", rel, self.T[idx])
        s = self.s[idx] + along
        beyond = ((idx == 0) & (along < 0)) | ((idx == len(self.s) - 1) & (along > 0))
        s[beyond] = np.nan
        return s, np.einsum("ij,ij->i", rel, self.N[idx]), idx

    def at(self, s: np.ndarray | float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Point, tangent and normal at arc length(s) s."""
        idx = np.clip(np.searchsorted(self.s, s), 0, len(self.s) - 1)
        return self.c[idx], self.T[idx], self.N[idx]


class Profiles:
    """Half-width W(s) and half-heights Hd(s), Hv(s) (mm) with elliptical caps at tip and root."""

    def __init__(self, params: Params, length: float):
        knots = np.asarray(params.width_knots) * length
        self.length = length
        self._w = PchipInterpolator(knots, params.half_width)
        self._hd = PchipInterpolator(knots, params.half_height_dorsal)
        self._hv = PchipInterpolator(knots, params.half_height_ventral)
        self.tip_cap, self.root_cap = params.tip_cap, params.root_cap

    def caps(self, s):
        tip = np.clip(s / self.tip_cap, 0.0, 1.0)
        root = np.clip((self.length - s) / self.root_cap, 0.0, 1.0)
        return np.sqrt(1 - (1 - tip) ** 2) * np.sqrt(1 - (1 - root) ** 2)

    def width(self, s):
        return self._w(s) * self.caps(s)

    def dorsal(self, s):
        return self._hd(s) * self.caps(s)

    def ventral(self, s):
        return self._hv(s) * self.caps(s)


# ------------------------------------------------------------------------------------------ the grid
@dataclass
class Box:
    """A box of voxels of the output grid: index offsets and the anatomy-space coordinates (mm, before
    scaling) of its voxel centres along each axis (x (ni,), y (nj,), z (nk,))."""

    lo: tuple[int, int, int]
    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    exact: tuple = ()  # the same axes in float64 (x, y, z float32 are for the bulk arithmetic)

    @property
    def shape(self):
        return (self.x.size, self.y.size, self.z.size)


def work_box(shape, spacing: float, scale: float, lift: float = 0.0) -> Box:
    """The output voxels whose anatomy-space position (p - lift·z - tip)/scale + tip lies in WORK_BOX_MM."""
    tip = np.array([MIDLINE_X, *TIP_YZ])
    shift = np.array([0.0, 0.0, lift])
    lo, axes = [], []
    for axis in range(3):
        n = shape[axis]
        real = spacing * np.arange(n) if axis < 2 else spacing * (n - 1 - np.arange(n))
        anat = tip[axis] + (real - shift[axis] - tip[axis]) / scale
        a0, a1 = WORK_BOX_MM[axis]
        inside = np.nonzero((anat >= a0) & (anat <= a1))[0]
        if inside.size == 0:
            raise AnatomyError(f"phantom: the anatomy does not fit the volume at scale {scale}")
        lo.append(int(inside[0]))
        axes.append(anat[inside[0] : inside[-1] + 1])
    return Box(tuple(lo), *(a.astype(np.float32) for a in axes), exact=tuple(axes))


def scale_lift(params: Params, scale: float, spacing: float) -> float:
    """How far (mm) the scaled anatomy must rise so that the hyoid stays above the ROI's floor (z = 0).

    The anatomy is scaled about the tip (so the tip stays at Table 4.4's position); the hyoid sits near the
    ROI's inferior bound (which includes it, §3.2.2), so a phantom larger than 1.0 would push it out. It is
    then lifted, the tip with it. AnatomyError if the styloid end of SG would then leave the ROI's top.
    """
    tip_z = TIP_YZ[1]
    lowest = params.hyoid_z - params.hyoid_radius[1]  # the mandible's lower border may be cut by the floor
    lift = max(0.0, -(tip_z + scale * (lowest - tip_z)))
    top = tip_z + scale * (params.styloid_tip[2] + params.sg_radius - tip_z) + lift
    if top > ROI_EXTENT_MM[2] - spacing:
        raise AnatomyError(f"phantom: at scale {scale} the anatomy does not fit the ROI's height (the styloid "
                           f"end of SG would lie at z = {top:.1f} mm, the ROI ends at {ROI_EXTENT_MM[2]:.1f} mm)")
    return float(lift)


# ------------------------------------------------------------------------------------------ structures
def segment_distance(px, py, pz, a, b) -> np.ndarray:
    """Distance (mm) of broadcastable coordinate arrays to the segment a-b (3-vectors, x y z)."""
    a, b = np.asarray(a, np.float32), np.asarray(b, np.float32)
    ab = b - a
    t = ((px - a[0]) * ab[0] + (py - a[1]) * ab[1] + (pz - a[2]) * ab[2]) / float(ab @ ab)
    t = np.clip(t, 0.0, 1.0)
    return np.sqrt((px - a[0] - t * ab[0]) ** 2 + (py - a[1] - t * ab[1]) ** 2 + (pz - a[2] - t * ab[2]) ** 2)


def largest_component(mask: np.ndarray) -> np.ndarray:
    """The largest 6-connected piece of a boolean mask (the mask itself when empty or whole)."""
    lab, n = ndimage.label(mask)
    if n <= 1:
        return mask
    sizes = np.bincount(lab.ravel())
    sizes[0] = 0
    return lab == int(np.argmax(sizes))


def largest_per_side(mask: np.ndarray, left: np.ndarray) -> np.ndarray:
    """Paired muscles: the largest connected piece on each side (left: (ni,) bool along i)."""
    out = np.zeros_like(mask)
    out[left] = largest_component(mask[left])
    out[~left] = largest_component(mask[~left])
    return out


def dilate26(mask: np.ndarray) -> np.ndarray:
    """Boolean dilation by one voxel in the 26-neighbourhood (the 3x3x3 cube), as three separable passes
    of shifted ORs: much faster than ndimage.binary_dilation on large boxes."""
    out = mask.copy()
    for axis in range(3):
        src = out.copy()
        lo = [slice(None)] * 3
        hi = [slice(None)] * 3
        lo[axis], hi[axis] = slice(None, -1), slice(1, None)
        out[tuple(hi)] |= src[tuple(lo)]
        out[tuple(lo)] |= src[tuple(hi)]
    return out


class Builder:
    """Evaluates the phantom's regions on a Box (see the module docstring)."""

    def __init__(self, params: Params, box: Box, voxel_mm_anat: float):
        self.p, self.box, self.h = params, box, voxel_mm_anat
        self.line = Centreline(params.bezier)
        self.prof = Profiles(params, self.line.length)
        ni, nj, nk = box.shape
        yy, zz = np.meshgrid(box.y, box.z, indexing="ij")
        s, n, idx = self.line.project(np.stack([yy.ravel(), zz.ravel()], axis=1).astype(float))
        # 2-D tongue coordinates on the (j, k) plane, broadcast against u along i.
        self.s = s.reshape(nj, nk).astype(np.float32)[None]
        self.n = n.reshape(nj, nk).astype(np.float32)[None]
        self.idx = idx.reshape(nj, nk)
        self.u = (box.x - MIDLINE_X)[:, None, None]
        side = np.where(self.u > 0, 1.0 + params.asymmetry, 1.0 - params.asymmetry).astype(np.float32)
        self.side = side
        sf = np.nan_to_num(self.s, nan=-1.0)
        self.W = self.prof.width(sf).astype(np.float32) * side  # (ni, nj, nk) via broadcasting
        self.Hd = self.prof.dorsal(sf).astype(np.float32)
        self.Hv = self.prof.ventral(sf).astype(np.float32)
        self.valid = np.isfinite(self.s)

    # -- body and mucosa ------------------------------------------------------------------------
    def body(self) -> np.ndarray:
        p = SUPERELLIPSE_P
        H = np.where(self.n > 0, self.Hd, self.Hv)
        with np.errstate(divide="ignore", invalid="ignore"):
            val = (np.abs(self.u) / self.W) ** p + (np.abs(self.n) / H) ** p
        return (val <= 1.0) & self.valid

    def interior(self, body: np.ndarray) -> np.ndarray:
        """Body voxels deeper than the mucosa (EDT on the body's bounding box)."""
        sl = ndimage.find_objects(body.astype(np.uint8))[0]
        sl = tuple(slice(max(a.start - 1, 0), a.stop + 1) for a in sl)
        depth = ndimage.distance_transform_edt(body[sl], sampling=self.h)
        out = np.zeros_like(body)
        out[sl] = depth > max(MUCOSA_MM, 1.5 * self.h)  # coarse grids: at least ~1.5 voxels
        return out

    def dorsal_depth(self) -> np.ndarray:
        """Depth (mm) below the dorsal surface along n: Hd (1 - |u/W|^p)^(1/p) - n."""
        p = SUPERELLIPSE_P
        with np.errstate(divide="ignore", invalid="ignore"):
            a = np.clip(np.abs(self.u) / self.W, 0, 1)
        return self.Hd * (1 - a**p) ** (1 / p) - self.n

    # -- bones ------------------------------------------------------------------------------------
    def symphysis_axis(self) -> tuple[np.ndarray, np.ndarray]:
        """The two ends (y, z) of the symphysis capsule's axis (see Params)."""
        p = self.p
        t = np.radians(p.symphysis_tilt_deg)
        along = np.array([np.sin(t), np.cos(t)])  # up, leaning forward
        labial = np.array([np.cos(t), -np.sin(t)])  # from the lingual face into the bone
        level = np.asarray(p.gg_origin) + p.symphysis_radius * labial
        lo, hi = p.symphysis_extent
        return level + lo * along, level + hi * along

    def mandible(self) -> np.ndarray:
        p = self.p
        a, b = self.symphysis_axis()
        y, z = self.box.y[None, :, None], self.box.z[None, None, :]
        d = segment_distance(np.float32(0), y, z, (0.0, *a), (0.0, *b))  # distance in the (y, z) plane
        return (np.abs(self.u) / p.symphysis_half_width) ** 4 + (d / p.symphysis_radius) ** 4 <= 1

    def hyoid_axis(self, u):
        """(y, z) of the hyoid's axis at lateral position u: the body across the midline, the greater horns
        running back and slightly up (a U opening posteriorly)."""
        p = self.p
        return p.hyoid_y - p.hyoid_horn_back * u**2, p.hyoid_z + p.hyoid_horn_rise * u**2

    def hyoid(self) -> np.ndarray:
        ry, rz = self.p.hyoid_radius
        hy, hz = self.hyoid_axis(self.u)
        y, z = self.box.y[None, :, None], self.box.z[None, None, :]
        return (((y - hy) / ry) ** 2 + ((z - hz) / rz) ** 2 <= 1) & (
            np.abs(self.u) <= self.p.hyoid_half_length
        )

    def styloid_points(self, sign: int):
        p = self.p
        tip = np.array([MIDLINE_X + sign * p.styloid_tip[0] * (1 + sign * p.asymmetry), *p.styloid_tip[1:]])
        base = np.array(
            [MIDLINE_X + sign * p.styloid_base[0] * (1 + sign * p.asymmetry), *p.styloid_base[1:]]
        )
        return tip, base

    def styloid(self) -> np.ndarray:
        out = np.zeros(self.box.shape, bool)
        for sign in (-1, 1):
            tip, base = self.styloid_points(sign)
            self.tube(out, tip, base, 1.6)
        return out

    def window(self, a, b, radius: float):
        """The box's index slices and broadcast x, y, z around segment a-b (radius + 1 mm), or None outside."""
        lo, hi = np.minimum(a, b) - radius - 1, np.maximum(a, b) + radius + 1
        sl = []
        for axis, coord in enumerate((self.box.x, self.box.y, self.box.z)):
            idx = np.nonzero((coord >= lo[axis]) & (coord <= hi[axis]))[0]
            if idx.size == 0:
                return None
            sl.append(slice(idx[0], idx[-1] + 1))
        return sl, self.box.x[sl[0], None, None], self.box.y[None, sl[1], None], self.box.z[None, None, sl[2]]

    def tube(self, out: np.ndarray, a, b, radius: float) -> None:
        """Set ``out`` (box-shaped bool) within ``radius`` mm of the segment a-b, working on its bounding box."""
        window = self.window(a, b, radius)
        if window is None:
            return
        sl, x, y, z = window
        out[tuple(sl)] |= segment_distance(x, y, z, a, b) <= radius

    # -- muscles ----------------------------------------------------------------------------------
    def sl(self, interior) -> np.ndarray:
        depth = self.dorsal_depth()
        in_s = (self.s > 3.0) & (self.s < self.line.length - 4.0)
        return (
            interior
            & (depth < MUCOSA_MM + self.p.sl_thickness)
            & (self.n > 0)
            & in_s
            & (np.abs(self.u) < 0.88 * self.W)
        )

    def il(self, interior) -> np.ndarray:
        """Paired bundles in the inferior-lateral tongue (lateral to GG, medial to HG, under TV), from near
        the root to under the tip; elliptical in cross-section, tapering with the body at the tip."""
        p, L = self.p, self.line.length
        au, an = p.il_half_axes
        u0 = np.sign(self.u) * p.il_lateral * self.W
        # The ventral surface at |u| = u0 lies at n = -Hv (1 - il_lateral^p)^(1/p); the bundle's axis sits
        # il_depth of the way from the centreline down to it (never closer to the mucosa than il_gap).
        floor = self.Hv * (1 - p.il_lateral**SUPERELLIPSE_P) ** (1 / SUPERELLIPSE_P)
        an_s = np.minimum(an, 0.3 * floor)
        au_s = np.minimum(au, 0.3 * self.W)
        n0 = -np.minimum(p.il_depth * floor, floor - MUCOSA_MM - p.il_gap - an_s)
        lo, hi = p.il_extent
        in_s = (self.s > lo) & (self.s < L - hi)
        with np.errstate(divide="ignore", invalid="ignore"):
            val = ((self.u - u0) / au_s) ** 2 + ((self.n - n0) / an_s) ** 2
        return interior & in_s & (val <= 1.0)

    def sg_entry_point(self, sign: int) -> np.ndarray:
        """Where SG enters the tongue from the styloid process."""
        return self._sg_point(self.p.sg_entry, sign)

    def sg_end_point(self, sign: int) -> np.ndarray:
        """Where SG ends inside the tongue: its junction with HG (lateral to the sheet, at its upper edge)."""
        return self._sg_point(self.p.sg_end, sign)

    def _sg_point(self, fraction: float, sign: int) -> np.ndarray:
        """SG's point at ``fraction`` of the centre line: inset from the side, a tenth of the way to the dorsum."""
        p, L = self.p, self.line.length
        s_e = fraction * L
        c, _, N = self.line.at(s_e)
        w = float(self.prof.width(s_e)) * (1 + sign * p.asymmetry)
        n0 = 0.1 * float(self.prof.dorsal(s_e))
        return np.array([MIDLINE_X + sign * (w - p.sg_inset), c[0] + n0 * N[0], c[1] + n0 * N[1]])

    def sg(self, interior) -> np.ndarray:
        """From the styloid process into the posterior lateral tongue, then a short way forward along its
        side, tapering, to the junction with HG, where the segmented styloglossus of §3.2.2.3 ends."""
        p = self.p
        out = np.zeros(self.box.shape, bool)
        for sign in (-1, 1):
            tip, _ = self.styloid_points(sign)
            entry, end = self.sg_entry_point(sign), self.sg_end_point(sign)
            self.tube(out, tip, entry, p.sg_radius)
            intra = np.zeros(self.box.shape, bool)
            self.cone(intra, entry, end, p.sg_radius, p.sg_end_radius)
            out |= intra & interior
        return out

    def cone(self, out: np.ndarray, a, b, ra: float, rb: float) -> None:
        """Set ``out`` within a radius tapering linearly from ``ra`` at a to ``rb`` at b of the segment a-b."""
        a, b = np.asarray(a, float), np.asarray(b, float)
        r = max(ra, rb)
        window = self.window(a, b, r)
        if window is None:
            return
        sl, x, y, z = window
        ab = (b - a).astype(np.float32)
        t = ((x - a[0]) * ab[0] + (y - a[1]) * ab[1] + (z - a[2]) * ab[2]) / float(ab @ ab)
        t = np.clip(t, 0.0, 1.0)
        d = segment_distance(x, y, z, a, b)
        out[tuple(sl)] |= d <= ra + (rb - ra) * t

    def hg(self, interior, body) -> np.ndarray:
        p = self.p
        au = np.abs(self.u)
        hy, hz = self.hyoid_axis(self.u)
        y, z = self.box.y[None, :, None], self.box.z[None, None, :]
        plate = (au >= p.hg_offset) & (au <= p.hg_offset + p.hg_thickness)
        # The sheet rises from the greater horn "superiorly and slightly anteriorly" (§3.1.0.2): its front
        # edge runs forward as it rises, so it fans out from the horn to hg_length inside the tongue.
        front = np.minimum(hy + 4.0 + 1.2 * (z - hz), hy + p.hg_length)
        plate = plate & (y >= hy - 2.0) & (y <= front) & (z >= hz)
        # Inside the tongue the sheet reaches mid-height; outside it is kept only low, between the hyoid
        # and the body (tongue coordinates are undefined below the root, so this uses z).
        return plate & ((interior & (self.n < 0.15 * self.Hd)) | (~interior & (z < hz + 18.0)))

    def gg_apex(self) -> np.ndarray:
        """The GG origin on the lingual face of the mandibular symphysis, (x, y, z)."""
        return np.array([MIDLINE_X, *self.p.gg_origin])

    def gg(self, interior, body) -> np.ndarray:
        p, L = self.p, self.line.length
        # The fan widens towards the dorsum: 0.7x the half-width at the floor, 1.2x under the dorsum.
        with np.errstate(invalid="ignore", divide="ignore"):
            height = np.clip((self.n + self.Hv) / (self.Hv + self.Hd), 0.0, 1.0)
        fan = np.abs(self.u) <= p.gg_half_width * (0.7 + 0.5 * np.nan_to_num(height))
        slab = np.abs(self.u) <= 0.7 * p.gg_half_width
        intra = interior & fan & (self.s > 6.0) & (self.s < L - 5.0)
        # The inferior band: below the body, above the line symphysis -> hyoid.
        apex = self.gg_apex()
        hy, hz = self.hyoid_axis(0.0)
        y, z = self.box.y[None, :, None], self.box.z[None, None, :]
        z_line = apex[2] + (y - apex[1]) * (hz - apex[2]) / (hy - apex[1])
        # Below the root the tongue coordinates are undefined (beyond the centreline's end): there the band
        # is kept up to 6 mm above the line, so that it always reaches the hyoid.
        below = (self.n < 0) | (~self.valid & (z <= z_line + 6.0))
        # (forward it runs up to the bone, which is carved out first, so it meets the lingual face)
        band = slab & ~interior & below & (z >= z_line) & (y >= hy - 3.0) & (y <= apex[1] + 3.0)
        band &= ~body | (self.s > 3.0)
        return intra | band

    def overlap_tv(self, gg) -> np.ndarray:
        """The part of GG that also carries the TV bit: the upper, interdigitating fan."""
        L = self.line.length
        return gg & (self.n > -0.3 * self.Hv) & (self.s > 10.0) & (self.s < L - 12.0)


def build_labels(params: Params, box: Box, voxel_mm_anat: float):
    """Labels (box-shaped uint8, App. B bits) and the Builder (for fibres and attachments)."""
    b = Builder(params, box, voxel_mm_anat)
    bone_mand, bone_hyoid = b.mandible(), b.hyoid()
    # Where the tongue meets the mandible or the hyoid the bone wins, and the mucosa covers the tongue there.
    body = b.body() & ~(bone_mand | bone_hyoid)
    if not body.any():
        raise AnatomyError("phantom: empty tongue body (parameters out of range)")
    interior = b.interior(body)
    sg = b.sg(interior) & ~(bone_mand | bone_hyoid)
    # At the styloid the muscle wins: the stub stops at SG's rounded end instead of biting a notch into it
    # (a notch there is a crease that coarse meshes fold on).
    bone_styl = b.styloid() & ~sg
    bone = bone_mand | bone_hyoid | bone_styl

    taken = bone.copy()
    regions = {}
    for name, mask in (
        ("SG", sg),
        ("HG", b.hg(interior, body)),
        ("IL", b.il(interior)),
        ("SL", b.sl(interior)),
        ("GG", b.gg(interior, body)),
    ):
        mask = mask & ~taken
        mask = largest_per_side(mask, b.u[:, 0, 0] > 0) if name in PAIRED else largest_component(mask)
        regions[name] = mask
        taken |= mask
    both = b.overlap_tv(regions["GG"])
    tv = largest_component(interior & ~taken) | both
    regions["TV"] = tv

    labels = np.zeros(box.shape, np.uint8, order="F")
    for name, bit in (
        ("GG", BIT_GG),
        ("HG", BIT_HG),
        ("SG", BIT_SG),
        ("TV", BIT_TV),
        ("SL", BIT_SL),
        ("IL", BIT_IL),
    ):
        labels[regions[name]] |= bit
    labels[body & ~interior & ~bone] |= BIT_MUCOSA
    labels[bone] = BIT_BONE
    bones = {"mandible": bone_mand, "hyoid": bone_hyoid, "styloid": bone_styl}
    return labels, b, regions, bones


# ------------------------------------------------------------------------------------------ fibres
def lattice_points(
    mask: np.ndarray, step_vox: int, min_points: int = 40, max_points: int = 300
) -> np.ndarray:
    """(n, 3) voxel indices of ``mask`` on a regular lattice, refined until at least ``min_points``, thinned
    to at most ``max_points`` (a "small number of vectors" per muscle, §3.2.3)."""
    step = max(int(step_vox), 1)
    while True:
        off = step // 2
        sub = mask[off::step, off::step, off::step]
        ijk = np.argwhere(sub) * step + off
        if len(ijk) >= min_points or step == 1:
            if len(ijk) > max_points:  # an even, deterministic thinning
                ijk = ijk[np.linspace(0, len(ijk) - 1, max_points).round().astype(int)]
            return ijk
        step = max(step * 2 // 3, 1)


def fibre_fields(b: Builder, regions, box: Box, to_real) -> dict[str, FibreField]:
    """Control vectors of the seven fibre files (locations in real mm, unit directions)."""
    step = max(int(round(6.0 / b.h)), 1)
    fields = {}

    def coords(ijk):
        x, y, z = box.exact
        return np.stack([x[ijk[:, 0]], y[ijk[:, 1]], z[ijk[:, 2]]], axis=1)

    def tangent_normal(ijk):
        idx = b.idx[ijk[:, 1], ijk[:, 2]]
        T, N = b.line.T[idx], b.line.N[idx]
        zeros = np.zeros(len(idx))
        return np.stack([zeros, T[:, 0], T[:, 1]], 1), np.stack([zeros, N[:, 0], N[:, 1]], 1)

    for prefix, region in (
        ("gg", "GG"),
        ("hg", "HG"),
        ("sg", "SG"),
        ("tr", "TV"),
        ("ve", "TV"),
        ("sl", "SL"),
        ("il", "IL"),
    ):
        ijk = lattice_points(regions[region], step if region in ("TV", "GG") else max(step * 3 // 5, 1))
        p = coords(ijk)
        T, N = tangent_normal(ijk)
        if prefix == "gg":
            d = p - b.gg_apex()
        elif prefix == "hg":
            d = np.tile([0.0, 0.3, 1.0], (len(p), 1))
        elif prefix == "sg":
            d = np.zeros_like(p)
            for sign in (-1, 1):
                tip, _ = b.styloid_points(sign)
                entry, end = b.sg_entry_point(sign), b.sg_end_point(sign)
                side = np.sign(p[:, 0] - MIDLINE_X) == sign
                # Styloid -> entry outside the tongue (posterior to the entry), entry -> end inside it.
                extra = side & (p[:, 1] < entry[1] + 1.0)
                d[side & ~extra] = end - entry
                d[extra] = entry - tip
        elif prefix == "tr":
            d = np.tile([1.0, 0.0, 0.0], (len(p), 1))
        elif prefix == "ve":
            d = N
        else:  # sl, il: longitudinal
            d = T
        d = d / np.linalg.norm(d, axis=1, keepdims=True)
        fields[prefix] = FibreField(loc=to_real(p), dir=d)
    return fields


def attachment_sets(labels_box, regions, bones, box: Box, shape) -> dict[str, np.ndarray]:
    """Site -> (n, 3) int64 voxel indices in the output grid (see the module docstring)."""
    lo = np.asarray(box.lo)
    near = {name: dilate26(mask) for name, mask in bones.items()}
    tissue = labels_box & ~np.uint8(BIT_BONE) != 0
    left = (box.x > MIDLINE_X)[:, None, None]
    sets = {
        "gg_mandible": regions["GG"] & near["mandible"],
        "gg_hyoid": regions["GG"] & near["hyoid"],
        "hg_hyoid_left": regions["HG"] & near["hyoid"] & left,
        "hg_hyoid_right": regions["HG"] & near["hyoid"] & ~left,
        "sg_styloid_left": regions["SG"] & near["styloid"] & left,
        "sg_styloid_right": regions["SG"] & near["styloid"] & ~left,
    }
    tissue_near = dilate26(tissue)
    sets["hyoid"] = bones["hyoid"] & tissue_near
    sets["mandible"] = bones["mandible"] & tissue_near
    out = {}
    for site, mask in sets.items():
        ijk = np.argwhere(mask)
        if len(ijk) == 0:
            raise AnatomyError(f"phantom: attachment site {site} is empty (parameters out of range)")
        out[site] = ijk + lo
    return out


# ------------------------------------------------------------------------------------------ entry point
def phantom_shape(spacing: float) -> tuple[int, int, int]:
    """The grid that covers the App. B ROI (143.2 x 111.9 x 91.4 mm) at ``spacing`` mm."""
    if spacing == VOXEL_MM:
        return ROI_SHAPE
    return tuple(max(int(round(e / spacing)), 8) for e in ROI_EXTENT_MM)  # type: ignore[return-value]


def make_phantom(
    *,
    seed: int = 0,
    asymmetry: float = 0.04,
    scale: float = 1.0,
    spacing: float = VOXEL_MM,
    overrides: dict | None = None,
) -> Anatomy:
    """Generate the phantom :class:`Anatomy` (labels (I, J, K) uint8 App. B bits; fibres in mm).

    seed: shape perturbation; asymmetry: left/right width imbalance, 0 <= a <= 0.2; scale: size about the
    tip, 0.6-1.25; spacing: voxel edge (mm), 0.33 gives the 434 x 339 x 277 ROI.
    """
    if not 0.6 <= scale <= MAX_SCALE:
        raise AnatomyError(f"phantom: scale {scale} outside 0.6-{MAX_SCALE} (the App. B ROI holds no larger tongue)")
    if not 0.0 <= asymmetry <= 0.2:
        raise AnatomyError(f"phantom: asymmetry {asymmetry} outside 0-0.2")
    if not 0.2 <= spacing <= 2.0:
        raise AnatomyError(f"phantom: voxel spacing {spacing} mm outside 0.2-2.0")
    params = phantom_params(seed, asymmetry)
    if overrides:
        unknown = set(overrides) - set(Params.__dataclass_fields__)
        if unknown:
            raise AnatomyError(f"phantom: unknown shape parameter(s) {', '.join(sorted(unknown))}")
        params = replace(params, **overrides)
    shape = phantom_shape(spacing)
    lift = scale_lift(params, scale, spacing)
    box = work_box(shape, spacing, scale, lift)
    labels_box, builder, regions, bones = build_labels(params, box, spacing / scale)

    labels = np.zeros(shape, np.uint8, order="F")
    lo = box.lo
    labels[lo[0] : lo[0] + box.shape[0], lo[1] : lo[1] + box.shape[1], lo[2] : lo[2] + box.shape[2]] = (
        labels_box
    )
    tip = np.array([MIDLINE_X, *TIP_YZ])

    def to_real(p_anat):
        return tip + scale * (np.asarray(p_anat, float) - tip) + np.array([0.0, 0.0, lift])

    fibres = fibre_fields(builder, regions, box, to_real)
    attachments = attachment_sets(labels_box, regions, bones, box, shape)
    palate = phantom_palate((labels & np.uint8(0xFF ^ BIT_BONE)) != 0, spacing, MIDLINE_X, params.palate_gap)
    meta = {
        "volume": {
            "shape": list(shape),
            "voxel_mm": float(spacing),
            "source": "phantom",
        },
        "phantom": {
            "generator": f"tonguepipe.anatomy.phantom v{GENERATOR_VERSION}",
            "seed": int(seed),
            "asymmetry": float(asymmetry),
            "scale": float(scale),
            "lift_mm": round(lift, 3),
            "midline_x_mm": round(MIDLINE_X, 6),
            "centreline_length_mm": round(builder.line.length * scale, 3),
            "left": "x > midline (i runs right to left)",
        },
        "palate": {"gap_mm": float(params.palate_gap), "source": "phantom (tonguepipe.anatomy.palate)"},
    }
    if overrides:
        meta["phantom_overrides"] = {k: (list(v) if isinstance(v, tuple) else v) for k, v in overrides.items()}
    return Anatomy(labels=labels, spacing=float(spacing), fibres=fibres, attachments=attachments, meta=meta,
                   palate=palate)
