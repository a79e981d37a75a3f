"""AssignProperties on a hand-built volume and mesh where the right answers are known (block_model.py)."""

from __future__ import annotations

import numpy as np
import pytest
from block_model import FIBRES, SHAPE, block_anatomy, box_mesh

from tonguepipe.assign import TISSUES, assign_properties, load_scheme
from tonguepipe.assign.attachments import attachment_sets
from tonguepipe.assign.laminae import fit_centre_line, fit_gg_bounds
from tonguepipe.assign.properties import centre_codes
from tonguepipe.assign.schemes import builtin_schemes, parse_scheme
from tonguepipe.errors import AssignError
from tonguepipe.frame import voxel_to_mm
from tonguepipe.model import Anatomy, Mesh


@pytest.fixture(scope="module")
def anatomy():
    return block_anatomy()


@pytest.fixture(scope="module")
def mesh():
    return box_mesh()


@pytest.fixture(scope="module")
def symmetric(anatomy, mesh):
    return assign_properties(anatomy, mesh, load_scheme("symmetric"))


def _tet_at(centre, h=0.2) -> np.ndarray:
    """(4, 3) a small positive tet centred at ``centre`` (mm)."""
    base = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float) * h
    return base - base.mean(axis=0) + np.asarray(centre, float)


def _mesh_of_centres(centres) -> Mesh:
    pts = np.concatenate([_tet_at(c) for c in centres])
    return Mesh(points=pts, tets=np.arange(len(pts)).reshape(-1, 4))


def _mm(i, j, k):
    return voxel_to_mm(np.array([i, j, k], float), shape=SHAPE, spacing=1.0)


def test_material_is_the_voxel_at_the_element_centre(anatomy):
    from tonguepipe.assign.upstream import consolidate

    grid = consolidate(anatomy.labels)
    # One element centred in each block: mucosa shell, SL, IL, HG, SG, TV, overlap, pure GG.
    where = {1: (3, 20, 10), 6: (10, 20, 5), 7: (8, 20, 19), 3: (6, 12, 15), 4: (21, 40, 9), 5: (8, 30, 12), 8: (14, 30, 12), 2: (14, 30, 19)}
    centres = np.array([_mm(*v) for v in where.values()])
    cc = centre_codes(grid, centres, 1.0)
    assert cc.codes.tolist() == list(where)
    assert not cc.how.any()


def test_empty_centre_voxel_takes_the_mode_of_its_26_neighbours(anatomy):
    from tonguepipe.assign.upstream import consolidate

    grid = consolidate(anatomy.labels).copy()
    grid[10, 20, 5] = 0  # a hole inside SL: its neighbours are SL (6)
    grid[2, 20, 10] = 0  # outside the body, next to the mucosa shell at i = 3
    cc = centre_codes(grid, np.array([_mm(10, 20, 5), _mm(2, 20, 10)]), 1.0)
    assert cc.codes.tolist() == [6, 1]
    assert cc.how.tolist() == [1, 1]


def test_mesh_outside_the_volume_is_an_error(anatomy):
    from tonguepipe.assign.upstream import consolidate

    grid = consolidate(anatomy.labels)
    with pytest.raises(AssignError, match="outside the volume"):
        centre_codes(grid, np.array([[-5.0, 10.0, 10.0]]), 1.0)
    padded = np.pad(grid, 10)  # room for a point inside the grid but more than 2 mm from any tissue
    far = voxel_to_mm(np.array([1.0, 1.0, 1.0]), shape=padded.shape, spacing=1.0)
    with pytest.raises(AssignError, match="no labelled tissue"):
        centre_codes(padded, far[None], 1.0)


def test_tv_laminae_are_slabs_along_a_straight_centre_line(anatomy, mesh, symmetric):
    line = fit_centre_line(np.isin(__import__("tonguepipe.assign.upstream", fromlist=["x"]).consolidate(anatomy.labels), (5, 8)), 1.0)
    # The TV slice is the rectangle j 4..45 x k 7..17: the centre line is z = 23 - 12 = 11, y from 4 to 45.
    assert np.allclose(line.points[:, 1], 11.0, atol=1e-6)
    assert line.s1 - line.s0 == pytest.approx(41.0, abs=1e-6)
    c = mesh.centroids
    sel = symmetric.tv_lamina >= 0
    t = (c[sel, 1] - 4.0) / 41.0 * 100
    clear = np.abs(t - np.rint(t)) > 1e-6
    expect = np.clip(np.floor(t), 0, 99)
    assert np.array_equal(symmetric.tv_lamina[sel][clear], expect[clear])
    # Even lamina -> TV, odd -> VR, in the pure TV region (code 5).
    tv = symmetric.code == 5
    assert np.all(symmetric.tissue[tv & (symmetric.tv_lamina % 2 == 0)] == TISSUES.index("TV"))
    assert np.all(symmetric.tissue[tv & (symmetric.tv_lamina % 2 == 1)] == TISSUES.index("VR"))


def test_gg_interdigitation_laminae_between_the_band_edges(anatomy, mesh):
    a = assign_properties(anatomy, mesh, load_scheme("symmetric"), m_laminae=4)
    b = fit_gg_bounds(np.isin(__import__("tonguepipe.assign.upstream", fromlist=["x"]).consolidate(anatomy.labels), (2, 8)), 1.0)
    assert b.left[0] == pytest.approx(12.5) and b.right[0] == pytest.approx(16.5)
    over = a.code == 8
    assert over.sum() > 0
    x = mesh.centroids[over, 0]
    expect = np.clip(np.floor(x - 12.5), 0, 3)
    assert np.array_equal(a.gg_lamina[over], expect)
    assert np.all(a.tissue[over] == np.where(expect % 2 == 1, TISSUES.index("VR"), TISSUES.index("GG")))


def test_fibre_is_the_muscles_control_vector(symmetric):
    files = {"GG": "gg", "HG": "hg", "SG": "sg", "TV": "tr", "VR": "ve", "SL": "sl", "IL": "il"}
    for t, name in enumerate(TISSUES[:-1]):
        sel = symmetric.tissue == t
        assert sel.any(), name
        v = np.asarray(FIBRES[files[name]])
        assert np.allclose(np.abs(symmetric.fibre[sel] @ v), 1.0, atol=1e-9), name
    assert np.all(symmetric.fibre[symmetric.tissue == TISSUES.index("mucosa")] == 0)


def test_testing_scheme_one_control_fibres_along_y(anatomy, mesh):
    a = assign_properties(anatomy, mesh, load_scheme("testing"))
    muscle = a.tissue != TISSUES.index("mucosa")
    assert a.control_names == ["ALL"]
    assert np.all(a.control[muscle] == 0) and np.all(a.control[~muscle] == -1)
    assert np.allclose(a.fibre[muscle], [0, 1, 0])


def test_fixed_nodes_are_those_within_2mm_of_attachment_voxels(anatomy, mesh, symmetric):
    brute = set()
    for site in ("gg_mandible", "gg_hyoid", "hg_hyoid_left", "hg_hyoid_right", "sg_styloid_left", "sg_styloid_right"):
        vox = voxel_to_mm(anatomy.attachments[site].astype(float), shape=SHAPE, spacing=1.0)
        d = np.linalg.norm(mesh.points[:, None, :] - vox[None], axis=2).min(axis=1)
        ids = np.flatnonzero(d <= 2.0)
        assert np.array_equal(symmetric.nodes.per_site[site], ids), site
        brute |= set(ids.tolist())
    assert symmetric.nodes.fixed.tolist() == sorted(brute)


def test_hyoid_option_moves_hyoid_and_mandible_nodes_out_of_the_fixed_set(anatomy, mesh):
    a = assign_properties(anatomy, mesh, load_scheme("symmetric"), hyoid=True)
    assert a.nodes.hyoid.size and a.nodes.mandible.size
    assert not set(a.nodes.fixed) & (set(a.nodes.hyoid) | set(a.nodes.mandible))
    assert not set(a.nodes.hyoid) & set(a.nodes.mandible)
    styloid = set(a.nodes.per_site["sg_styloid_left"]) | set(a.nodes.per_site["sg_styloid_right"])
    assert set(a.nodes.fixed) == styloid - set(a.nodes.hyoid) - set(a.nodes.mandible)
    assert a.shift_per_mm == {"hyoid": [0.0, 1.0, -1.0], "mandible": [0.0, 1.0, -1.0]}


def test_empty_attachment_site_is_an_error(anatomy, mesh):
    att = dict(anatomy.attachments, gg_hyoid=np.zeros((0, 3), np.int64))
    with pytest.raises(AssignError, match="gg_hyoid.*empty"):
        attachment_sets(mesh.points, att, SHAPE, 1.0)


@pytest.mark.parametrize("name", builtin_schemes())
def test_every_scheme_partitions_the_muscle_elements(anatomy, mesh, name):
    a = assign_properties(anatomy, mesh, load_scheme(name))
    muscle = a.tissue != TISSUES.index("mucosa")
    assert np.all(a.control[muscle] >= 0) and np.all(a.control[~muscle] == -1)
    counts = a.control_counts()
    assert sum(counts.values()) == muscle.sum()
    for k, c in enumerate(a.scheme.controls):  # each control holds only its own muscles
        own = [TISSUES.index(m) for m in c.muscles]
        assert np.isin(a.tissue[a.control == k], own).all()


def test_antisymmetric_sides_split_at_the_midsagittal_plane(anatomy, mesh):
    a = assign_properties(anatomy, mesh, load_scheme("antisymmetric"))
    assert len(a.control_names) == 14 and a.control_names[:2] == ["GG_L", "GG_R"]
    x = mesh.centroids[:, 0]
    left = np.isin(a.control, [k for k, n in enumerate(a.control_names) if n.endswith("_L")])
    right = np.isin(a.control, [k for k, n in enumerate(a.control_names) if n.endswith("_R")])
    # Left sites are at low i in the test volume, so _L is x < x_mid (= 15 mm, the TV centre slice).
    assert a.geometry.x_mid == pytest.approx(15.0)
    assert np.all(x[left] < 15.0) and np.all(x[right] >= 15.0)


def test_halle_scheme_splits_gg_and_shifts_along_the_geniohyoid_line(anatomy, mesh):
    a = assign_properties(anatomy, mesh, load_scheme("halle"))
    counts = a.control_counts()
    assert counts["AGG"] > 0 and counts["PGG"] > 0
    assert counts["AGG"] + counts["PGG"] == int((a.tissue == TISSUES.index("GG")).sum())
    # PGG is the horizontal compartment: rays from the GG origin within 30 degrees of the line to the hyoid.
    o, h = a.geometry.gg_origin[1:], a.geometry.gg_hyoid[1:]
    r = mesh.centroids[:, 1:] - o
    ang = np.degrees(np.arccos((r @ (h - o)) / (np.linalg.norm(r, axis=1) * np.linalg.norm(h - o))))
    names = a.control_names
    assert np.all(ang[a.control == names.index("PGG")] <= 30 + 1e-9)
    assert np.all(ang[a.control == names.index("AGG")] > 30 - 1e-9)
    assert a.hyoid  # the scheme asks for the hyoid sets
    d = np.array(a.shift_per_mm["hyoid"])
    assert d[0] == 0 and d[1] > 0 and np.linalg.norm(d) == pytest.approx(1.0)  # anterior (and no side shift)
    assert a.shift_per_mm["mandible"] == [0.0, 0.0, 0.0]


def _scheme(controls):
    return parse_scheme({"name": "user", "control": controls}, source="user.toml")


def test_compartment_scheme_file_with_planes_and_boxes(anatomy, mesh):
    plane = {"point": [0, 25.0, 0], "normal": [0, 1.0, 0]}
    s = _scheme([
        {"name": "SL_front", "muscles": ["SL"], "plane": {**plane, "side": "positive"}},
        {"name": "SL_back", "muscles": ["SL"], "plane": {**plane, "side": "negative"}},
        {"name": "BOXED", "muscles": ["GG", "TV", "VR"], "box": {"min": [-1, -1, -1], "max": [100, 100, 100]}},
        {"name": "REST", "muscles": ["HG", "SG", "IL"]},
    ])
    a = assign_properties(anatomy, mesh, s)
    y = mesh.centroids[:, 1]
    k_front = a.control_names.index("SL_front")
    assert np.all(y[a.control == k_front] >= 25.0)
    assert np.all(y[a.control == a.control_names.index("SL_back")] < 25.0)


def test_scheme_leaving_muscle_uncontrolled_or_controlling_twice_is_an_error(anatomy, mesh):
    with pytest.raises(AssignError, match="uncontrolled.*SL"):
        assign_properties(anatomy, mesh, _scheme([{"name": "A", "muscles": ["GG", "HG", "SG", "TV", "VR", "IL"]}]))
    with pytest.raises(AssignError, match="controlled twice"):
        assign_properties(anatomy, mesh, _scheme([
            {"name": "A", "muscles": ["GG", "HG", "SG", "TV", "VR", "SL", "IL"]},
            {"name": "B", "muscles": ["SL"], "box": {"min": [0, 0, 0], "max": [100, 100, 100]}},
        ]))


@pytest.mark.parametrize("bad, msg", [
    ([{"name": "A", "muscles": ["XX"]}], "unknown muscle"),
    ([{"name": "A", "muscles": ["GG"], "wobble": 1}], "unknown key"),
    ([{"name": "A", "muscles": ["GG"]}, {"name": "A", "muscles": ["SL"]}], "used twice"),
    ([{"name": "A", "muscles": ["GG"], "plane": {"point": [0, 0], "normal": [0, 1, 0]}}], "3 numbers"),
    ([{"name": "mucosa", "muscles": ["GG"]}], "must be letters"),
])
def test_bad_scheme_files_are_one_line_errors(bad, msg):
    with pytest.raises(AssignError, match=msg) as info:
        _scheme(bad)
    assert "\n" not in str(info.value)


def test_unknown_scheme_name_is_an_error():
    with pytest.raises(AssignError, match="unknown scheme"):
        load_scheme("no_such_scheme")


def test_missing_fibre_field_is_an_error(anatomy, mesh):
    fib = {k: v for k, v in anatomy.fibres.items() if k != "sl"}
    bad = Anatomy(labels=anatomy.labels, spacing=1.0, fibres=fib, attachments=anatomy.attachments)
    with pytest.raises(AssignError, match="sl_loc"):
        assign_properties(bad, mesh, load_scheme("symmetric"))


def test_assignment_of_a_million_elements_is_vectorised(anatomy):
    """Centre lookup for 10^6 elements: one vectorised pass (no per-element Python loop)."""
    from tonguepipe.assign.upstream import consolidate

    grid = consolidate(anatomy.labels)
    rng = np.random.default_rng(0)
    centres = rng.uniform([4, 4, 4], [25, 45, 19], size=(1_000_000, 3))
    cc = centre_codes(grid, centres, 1.0)
    assert cc.codes.shape == (1_000_000,) and (cc.codes > 0).all()
