"""The phantom looks and measures like a tongue (docs/design/frame-and-units.md §7), in the App. B formats.

Most checks run on the same anatomy sampled at 0.66 mm (1 s); the full 0.33 mm ROI is checked in the slow
test at the end.
"""

from __future__ import annotations

import hashlib

import numpy as np
import pytest
from scipy import ndimage
from scipy.spatial import cKDTree

from tonguepipe.anatomy import formats
from tonguepipe.anatomy.fibres import interpolate
from tonguepipe.anatomy.formats import consolidate, read_anatomy, region_mask, write_anatomy
from tonguepipe.anatomy.phantom import MIDLINE_X, make_phantom
from tonguepipe.anatomy.summary import summarise
from tonguepipe.errors import AnatomyError
from tonguepipe.frame import nearest_voxel, voxel_to_mm
from tonguepipe.model import ATTACHMENT_SITES, BONE_SITES, FIBRE_FILES

TIP = np.array([56.8, 102.6, 28.5])
PAIRED = {2: "HG", 3: "SG", 6: "IL"}
SITE_BITS = {
    "gg_mandible": (1, "mandible"),
    "gg_hyoid": (1, "hyoid"),
    "hg_hyoid_left": (2, "hyoid"),
    "hg_hyoid_right": (2, "hyoid"),
    "sg_styloid_left": (3, "styloid"),
    "sg_styloid_right": (3, "styloid"),
}


@pytest.fixture(scope="module")
def coarse():
    return make_phantom(spacing=0.66)


def pieces(mask):
    return ndimage.label(mask)[1]


def plausibility(a, info, tol_tip_mm):
    """The checks shared by the coarse and the full-resolution phantom."""
    vol = info["tissue_volume_cm3"]
    assert 60 <= vol <= 100
    ext = info["body_extent_mm"]
    assert 65 <= ext["y_length"] <= 85
    assert 42 <= ext["x_width"] <= 58
    assert 28 <= ext["z_height"] <= 42
    assert np.linalg.norm(np.array(info["tip_mm"]) - TIP) < tol_tip_mm
    shares = {k: v["volume_cm3"] / vol for k, v in info["regions"].items() if k not in ("bone", "mucosa")}
    assert 0.15 <= shares["GG"] <= 0.40 and 0.30 <= shares["TV"] <= 0.60
    for name in ("HG", "SG", "SL", "IL"):
        assert 0.02 <= shares[name] <= 0.20, name
    left = (np.arange(a.shape[0]) * a.spacing > MIDLINE_X)[:, None, None]
    for r in range(1, 9):
        mask = region_mask(a.labels, r)
        if r in PAIRED:
            assert pieces(mask & left) == 1 and pieces(mask & ~left) == 1, PAIRED[r]
        elif r == 7:
            assert pieces(mask) == 4  # mandible, hyoid, two styloid stubs
        else:
            assert pieces(mask) == 1, r


def test_plausible_coarse(coarse):
    plausibility(coarse, summarise(coarse), tol_tip_mm=1.5)


def test_regions_and_overlap(coarse):
    grid = consolidate(coarse.labels)
    assert set(np.unique(grid)) == set(range(9))
    # GG∩TV sits near the midline, inside GG.
    both = np.argwhere(grid == 8)
    x = voxel_to_mm(both, coarse.shape, coarse.spacing)[:, 0]
    assert np.abs(x - MIDLINE_X).max() < 8.0
    # Bone carries no other bit.
    bone = region_mask(coarse.labels, 7)
    assert np.all(coarse.labels[bone] == formats.BIT_BONE)


def test_mucosa_is_a_thin_shell(coarse):
    body = consolidate(coarse.labels) > 0
    mucosa = region_mask(coarse.labels, 8)
    # Mucosa voxels lie within ~1.5 voxels (the coarse-grid minimum) of the outside, except where the
    # muscles that leave the body (GG, HG, SG) cover it.
    depth = ndimage.distance_transform_edt(body | mucosa, sampling=coarse.spacing)
    assert np.quantile(depth[mucosa], 0.9) <= 1.5 * coarse.spacing + 1e-9


def test_dorsal_sheet_and_inferior_bundles(coarse):
    sl = voxel_to_mm(np.argwhere(region_mask(coarse.labels, 5)), coarse.shape, coarse.spacing)
    il = voxel_to_mm(np.argwhere(region_mask(coarse.labels, 6)), coarse.shape, coarse.spacing)
    gg = voxel_to_mm(np.argwhere(region_mask(coarse.labels, 1)), coarse.shape, coarse.spacing)
    assert sl[:, 2].mean() > gg[:, 2].mean() + 8  # SL on top
    assert il[:, 2].mean() < sl[:, 2].mean() - 8  # IL below
    assert np.ptp(sl[:, 1]) > 60  # SL tip to root


def test_inferior_longitudinalis_runs_low_and_lateral_from_root_to_tip(coarse):
    """§3.1.0.7: IL lies beneath TV, its fibres run front to back; lateral to GG, from near the root to the
    tip (it converges under the tip, so lateral is checked behind it)."""
    il = voxel_to_mm(np.argwhere(region_mask(coarse.labels, 6)), coarse.shape, coarse.spacing)
    body = voxel_to_mm(np.argwhere(consolidate(coarse.labels) > 0), coarse.shape, coarse.spacing)
    tip_y, root_y = body[:, 1].max(), body[:, 1].min()
    assert il[:, 1].max() > tip_y - 6  # reaches under the tip
    assert il[:, 1].min() < root_y + 0.35 * (tip_y - root_y)  # and back into the root's third
    oral = il[il[:, 1] < tip_y - 15]
    assert np.abs(oral[:, 0] - MIDLINE_X).min() > 3  # lateral to GG's floor (|u| <= 4.5 mm)
    # Low in the body: at every 5 mm along the tongue IL sits below the middle of the tissue column there.
    for y in np.arange(root_y + 20, tip_y - 10, 5.0):
        col = body[np.abs(body[:, 1] - y) < 1.0]
        band = il[np.abs(il[:, 1] - y) < 1.0]
        if len(band):
            assert band[:, 2].mean() < 0.5 * (col[:, 2].min() + col[:, 2].max()), y


def test_styloglossus_ends_at_its_junction_with_hyoglossus(coarse):
    """§3.2.2.3, Fig. 3.16, §6.1.1: SG enters the posterior lateral tongue and ends about where it meets HG,
    lateral to it; it does not run on to the tip."""
    sg = voxel_to_mm(np.argwhere(region_mask(coarse.labels, 3)), coarse.shape, coarse.spacing)
    hg = voxel_to_mm(np.argwhere(region_mask(coarse.labels, 2)), coarse.shape, coarse.spacing)
    body = voxel_to_mm(np.argwhere(consolidate(coarse.labels) > 0), coarse.shape, coarse.spacing)
    tip_y, root_y = body[:, 1].max(), body[:, 1].min()
    assert sg[:, 1].max() < hg[:, 1].max() + 3  # no further forward than HG reaches
    assert sg[:, 1].max() < root_y + 0.5 * (tip_y - root_y)  # in the posterior half of the tongue
    front = sg[sg[:, 1] > sg[:, 1].max() - 5]  # its anterior end ...
    near_hg = hg[(hg[:, 1] > front[:, 1].min() - 5) & (hg[:, 1] < front[:, 1].max() + 5)]
    assert np.abs(front[:, 0] - MIDLINE_X).mean() > np.abs(near_hg[:, 0] - MIDLINE_X).mean()  # ... lateral to HG
    gap = cKDTree(hg).query(front)[0]
    assert gap.min() < 3 * coarse.spacing  # ... and touching it


def test_hyoid_lies_below_and_behind_the_symphysis(coarse):
    """The hyoid body sits well below and behind the GG origin, so the geniohyoid line (§6.2.3, the halle
    scheme's hyoid shift) rises anteriorly: a geniohyoid shift moves the hyoid anterior-superior."""
    lm = summarise(coarse)["landmarks"]
    assert 35 <= lm["hyoid_behind_mm"] <= 55
    assert lm["hyoid_below_mm"] >= 8
    assert 8 <= lm["geniohyoid_rise_deg"] <= 30
    from tonguepipe.assign.core import shift_directions
    from tonguepipe.assign.schemes import load_scheme

    d = np.array(shift_directions(load_scheme("halle"), coarse)["hyoid"])
    assert d[0] == 0 and d[1] > 0 and d[2] > 0.1  # anterior and superior, no side shift


def test_styloglossus_leaves_the_body_posterior_superior_lateral(coarse):
    sg = voxel_to_mm(np.argwhere(region_mask(coarse.labels, 3)), coarse.shape, coarse.spacing)
    mucosa = voxel_to_mm(np.argwhere(region_mask(coarse.labels, 8)), coarse.shape, coarse.spacing)
    top = sg[sg[:, 2] > mucosa[:, 2].max()]
    assert len(top) > 0  # partly outside the body, above it
    assert top[:, 1].mean() < 40 and np.abs(top[:, 0] - MIDLINE_X).min() > 20


def test_attachments_touch_bone_and_muscle(coarse):
    assert set(coarse.attachments) == set(ATTACHMENT_SITES) | set(BONE_SITES)
    bone = region_mask(coarse.labels, 7)
    tissue = consolidate(coarse.labels) > 0
    near_bone = ndimage.binary_dilation(bone, np.ones((3, 3, 3), bool))
    near_tissue = ndimage.binary_dilation(tissue, np.ones((3, 3, 3), bool))
    for site, ijk in coarse.attachments.items():
        assert len(ijk) > 5, site
        idx = tuple(ijk.T)
        if site in SITE_BITS:
            assert region_mask(coarse.labels, SITE_BITS[site][0])[idx].all(), site
            assert near_bone[idx].all(), site
            x = ijk[:, 0] * coarse.spacing
            if site.endswith("_left"):
                assert (x > MIDLINE_X).all()
            if site.endswith("_right"):
                assert (x < MIDLINE_X).all()
        else:
            assert bone[idx].all() and near_tissue[idx].all(), site


def test_fibres_unit_inside_and_oriented(coarse):
    assert set(coarse.fibres) == set(FIBRE_FILES)
    bit_of = {"gg": 1, "hg": 2, "sg": 3, "tr": 4, "ve": 4, "sl": 5, "il": 6}
    for prefix, f in coarse.fibres.items():
        assert len(f.loc) >= 30, prefix
        np.testing.assert_allclose(np.linalg.norm(f.dir, axis=1), 1.0, atol=1e-9)
        vox = nearest_voxel(f.loc, coarse.shape, coarse.spacing)
        assert region_mask(coarse.labels, bit_of[prefix])[tuple(vox.T)].all(), prefix
    mean_abs = {k: np.abs(f.dir).mean(axis=0) for k, f in coarse.fibres.items()}
    assert mean_abs["tr"][0] == pytest.approx(1.0)  # transverse
    assert mean_abs["ve"][2] > 0.6  # vertical
    assert mean_abs["hg"][2] > 0.9  # rises
    for k in ("sl", "il"):
        assert mean_abs[k][1] > 0.75, k  # longitudinal
    # GG fans: its directions point away from one apex (the symphysis), so they spread over many angles.
    gg = coarse.fibres["gg"].dir
    angles = np.degrees(np.arctan2(gg[:, 2], gg[:, 1]))
    assert angles.max() > 160 and angles.min() < 100  # back to the hyoid ... up and forward to the dorsum
    # Interpolated at arbitrary points they stay unit.
    q = coarse.fibres["tr"].loc + 1.3
    np.testing.assert_allclose(np.linalg.norm(interpolate(coarse.fibres["gg"], q), axis=1), 1.0)


def test_deterministic_and_seeded():
    a, b = make_phantom(spacing=1.0), make_phantom(spacing=1.0)
    c = make_phantom(spacing=1.0, seed=7)

    def digest(x):
        return hashlib.sha256(np.ascontiguousarray(x.labels).tobytes()).hexdigest()

    assert digest(a) == digest(b) and digest(a) != digest(c)
    assert a.meta["phantom"]["seed"] == 0 and c.meta["phantom"]["seed"] == 7


def test_asymmetry_and_scale():
    sym = make_phantom(spacing=1.0, asymmetry=0.0)
    asym = make_phantom(spacing=1.0, asymmetry=0.1)
    left = (np.arange(sym.shape[0]) * 1.0 > MIDLINE_X)[:, None, None]

    def lr(a):
        t = region_mask(a.labels, 4) | region_mask(a.labels, 8)
        return (t & left).sum(), (t & ~left).sum()

    ls, rs = lr(sym)
    la, ra = lr(asym)
    assert abs(ls - rs) / (ls + rs) < 0.05
    assert la / ra > ls / rs + 0.1
    small = make_phantom(spacing=1.0, scale=0.8)
    v0, v1 = summarise(sym)["tissue_volume_cm3"], summarise(small)["tissue_volume_cm3"]
    assert v1 / v0 == pytest.approx(0.8**3, rel=0.12)
    assert np.linalg.norm(np.array(summarise(small)["tip_mm"]) - TIP) < 2.5
    # A larger phantom is lifted so that its hyoid stays inside the ROI: every site is still there.
    big = make_phantom(spacing=1.0, scale=1.25)
    lift = big.meta["phantom"]["lift_mm"]
    assert lift > 0 and all(len(v) for v in big.attachments.values())
    assert summarise(big)["tip_mm"][2] == pytest.approx(TIP[2] + lift, abs=2.0)


@pytest.mark.parametrize("kw", [{"scale": 2.0}, {"scale": 1.3}, {"asymmetry": -0.1}, {"spacing": 5.0},
                                {"overrides": {"no_such_parameter": 1.0}}])
def test_bad_options(kw):
    with pytest.raises(AnatomyError, match="phantom"):
        make_phantom(**kw)


def test_written_phantom_reads_back(coarse, tmp_path):
    write_anatomy(coarse, tmp_path / "ph")
    back = read_anatomy(tmp_path / "ph")
    assert np.array_equal(back.labels, coarse.labels)
    assert back.meta["phantom"]["seed"] == 0 and back.meta["volume"]["source"] == "phantom"
    np.testing.assert_allclose(back.fibres["gg"].loc, coarse.fibres["gg"].loc, atol=1e-5)
    formats.check_anatomy(back, "ph")


@pytest.mark.slow
def test_full_resolution_phantom():
    a = make_phantom()
    assert a.shape == (434, 339, 277) and a.labels.nbytes == 40_753_902
    info = summarise(a)
    plausibility(a, info, tol_tip_mm=1.0)
    # Mucosa about 1 mm: mucosa voxels are within 1 mm of the outside (except under extra-lingual muscle).
    body = a.labels != 0
    sub = ndimage.find_objects(region_mask(a.labels, 8).astype(np.uint8))[0]
    depth = ndimage.distance_transform_edt(body[sub], sampling=a.spacing)
    d = depth[region_mask(a.labels[sub], 8)]
    assert np.quantile(d, 0.9) <= 1.0 + 1e-9 and np.quantile(d, 0.5) >= 0.33


def test_fast_dilation_equals_binary_dilation():
    from tonguepipe.anatomy.phantom import dilate26

    m = np.random.default_rng(0).random((20, 21, 22)) > 0.97
    assert np.array_equal(dilate26(m), ndimage.binary_dilation(m, np.ones((3, 3, 3), bool)))
