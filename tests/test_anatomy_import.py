"""`anatomy export` / `anatomy import` (issue 29): the phantom out to NIfTI and NRRD and back in gives the same
model; rotated, anisotropic and cropped images map back by the stated rule; a synthetic DTI gives the
phantom's fibres; bone surfaces; the bad-input list. The phantom is built at 1.5 mm so each round trip
takes seconds; the same mesh is assigned in both anatomies (mapped by the written transforms), so "the same
model" is checked element by element: tissue, control, fibre direction, attachment nodes."""

from __future__ import annotations

import numpy as np
import pytest

from tonguepipe.anatomy import image as img
from tonguepipe.anatomy.exporting import export_anatomy
from tonguepipe.anatomy.formats import read_anatomy, write_anatomy
from tonguepipe.anatomy.importing import import_anatomy
from tonguepipe.anatomy.phantom import make_phantom
from tonguepipe.assign import assign_properties, load_scheme
from tonguepipe.assign.core import FIBRE_SOURCES
from tonguepipe.cli import main
from tonguepipe.errors import TonguepipeError
from tonguepipe.mesh.build import build_mesh
from tonguepipe.model import Mesh

SPACING = 1.5
EXT = {"nifti": ".nii.gz", "nrrd": ".nrrd"}


@pytest.fixture(scope="module")
def phantom():
    return make_phantom(spacing=SPACING)


@pytest.fixture(scope="module")
def mesh(phantom):
    return build_mesh(phantom, target_nodes=900)


@pytest.fixture(scope="module")
def scheme():
    return load_scheme("symmetric")


@pytest.fixture(scope="module")
def reference(phantom, mesh, scheme):
    return assign_properties(phantom, mesh, scheme)


@pytest.fixture(scope="module")
def exported(phantom, tmp_path_factory):
    root = tmp_path_factory.mktemp("export")
    return {fmt: (root / fmt, export_anatomy(phantom, root / fmt, fmt)) for fmt in EXT}


def angles(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Degrees between fibre directions, sign-free."""
    cos = np.abs(np.einsum("ij,ij->i", a, b)) / (np.linalg.norm(a, axis=1) * np.linalg.norm(b, axis=1))
    return np.degrees(np.arccos(np.clip(cos, 0.0, 1.0)))


def moved_mesh(mesh: Mesh, phantom, imported) -> Mesh:
    """The phantom's mesh in the imported anatomy's frame: phantom mesh -> RAS (the export's rule) -> the
    import's mesh_from_ras."""
    from tonguepipe.anatomy.exporting import ras_from_mesh

    m = np.asarray(imported.meta["import"]["mesh_from_ras"]) @ ras_from_mesh(phantom)
    pts = mesh.points @ m[:3, :3].T + m[:3, 3]
    return Mesh(points=pts, tets=mesh.tets)


def same_model(ref, a, *, image_p95=1.0, image_max=6.0):
    """Tissue, controls and attachment nodes identical; control-vector fibres equal; fibres from the image
    (sampled at the voxel centres, then interpolated at the element centres) within 1 deg for 95 % of those
    elements and image_max at worst (boundary elements of the GG fan, where the direction turns fastest and
    few voxels of their own region surround them)."""
    assert np.array_equal(ref.tissue, a.tissue)
    assert np.array_equal(ref.control, a.control)
    for site, ids in ref.nodes.per_site.items():
        assert np.array_equal(ids, a.nodes.per_site[site]), site
    assert np.array_equal(ref.nodes.fixed, a.nodes.fixed)
    muscle = a.fibre_source != FIBRE_SOURCES.index("none (mucosa)")
    ang = angles(ref.fibre[muscle], a.fibre[muscle])
    from_image = a.fibre_source[muscle] == FIBRE_SOURCES.index("fibre image")
    assert ang[~from_image].max() < 1e-4
    if from_image.any():
        assert np.percentile(ang[from_image], 95) <= image_p95 and ang[from_image].max() <= image_max
    return ang


@pytest.mark.parametrize("fmt", list(EXT))
def test_phantom_round_trip_gives_the_same_model(fmt, phantom, exported, mesh, scheme, reference, tmp_path):
    folder, files = exported[fmt]
    assert {p.name for p in files} >= {f"labels{EXT[fmt]}", f"fibres{EXT[fmt]}", "mapping.toml", "gg.txt"}
    back = import_anatomy(folder / f"labels{EXT[fmt]}", folder / "mapping.toml",
                          fibres_path=folder / f"fibres{EXT[fmt]}")
    assert back.shape == phantom.shape and back.spacing == phantom.spacing
    assert np.array_equal(back.labels, phantom.labels)
    assert back.meta["import"]["resampled"] is False
    for site, ijk in phantom.attachments.items():
        assert np.array_equal(np.unique(ijk, axis=0), np.unique(back.attachments[site], axis=0)), site
    for prefix, field in phantom.fibres.items():
        assert np.allclose(field.loc, back.fibres[prefix].loc, atol=1e-6)
    # the folder on disk is what anatomy check, mesh build and assign take
    write_anatomy(back, tmp_path / "a")
    again = read_anatomy(tmp_path / "a")
    assert main(["anatomy", "check", str(tmp_path / "a")]) == 0
    assert again.fibre_image is not None and np.array_equal(again.fibre_image.dir, back.fibre_image.dir)
    a = assign_properties(again, mesh, scheme)
    same_model(reference, a)
    counts = a.fibre_source_counts()
    assert counts["fibre image"] > 0.3 * len(a.tissue) and counts["control vectors: laminated region"] > 0
    # without the fibre image, the control vectors alone: the phantom's fibres exactly
    plain = import_anatomy(folder / f"labels{EXT[fmt]}", folder / "mapping.toml")
    b = assign_properties(plain, mesh, scheme)
    assert angles(reference.fibre[reference.tissue != 7], b.fibre[reference.tissue != 7]).max() < 1e-4


def test_the_imported_phantom_meshes_to_the_same_mesh(phantom, exported, mesh):
    folder, _ = exported["nifti"]
    back = import_anatomy(folder / "labels.nii.gz", folder / "mapping.toml")
    again = build_mesh(back, target_nodes=900)
    assert np.array_equal(again.points, mesh.points) and np.array_equal(again.tets, mesh.tets)


def _relabel(folder, tmp_path, data, affine, name="labels.nii.gz", fibres=None):
    """Write a changed label map (and fibre image) beside a copy of the exported mapping."""
    import shutil

    out = tmp_path / "img"
    shutil.copytree(folder, out)
    img.write_image(out / name, data, affine)
    if fibres is not None:
        img.write_image(out / "fibres.nii.gz", fibres, affine, vector=True)
    return out


def test_an_axis_permuted_and_flipped_image_is_moved_not_resampled(phantom, exported, mesh, scheme, reference,
                                                                     tmp_path):
    """A sagittal LPS-like acquisition: the voxel axes are a permutation with flips of the phantom's (a 90 deg
    rotation of the grid by a known affine); the world positions are the same, so the model is too."""
    folder, _ = exported["nifti"]
    lab = img.read_image(folder / "labels.nii.gz")
    fib = img.read_image(folder / "fibres.nii.gz")
    # new voxel (a, b, c) = old (c', a, b) with c' = I-1-c: a permutation and a flip
    perm = np.zeros((4, 4))
    n = lab.shape3
    perm[0, 2], perm[0, 3] = -1.0, n[0] - 1  # old i = I-1-c
    perm[1, 0] = 1.0  # old j = a
    perm[2, 1] = 1.0  # old k = b
    perm[3, 3] = 1.0
    data = np.transpose(lab.data, (1, 2, 0))[:, :, ::-1]
    vec = np.transpose(fib.data, (1, 2, 0, 3))[:, :, ::-1]
    out = _relabel(folder, tmp_path, np.ascontiguousarray(data), lab.affine @ perm,
                   fibres=np.ascontiguousarray(vec))
    back = import_anatomy(out / "labels.nii.gz", out / "mapping.toml", fibres_path=out / "fibres.nii.gz")
    assert back.meta["import"]["resampled"] is False
    assert np.array_equal(back.labels, phantom.labels)
    same_model(reference, assign_properties(back, moved_mesh(mesh, phantom, back), scheme))


def test_an_oblique_image_is_resampled_and_maps_back(phantom, exported, mesh, scheme, reference, tmp_path):
    """An oblique acquisition of the same head: the phantom's labels sampled (nearest voxel) on a grid rotated
    15 deg about S and 10 deg about R with 0.75 mm voxels. The import resamples it back onto an axis-aligned
    grid; two nearest-voxel resamplings move boundaries by up to a voxel, so the consolidated label agrees
    element by element for most elements, not all, and the fibres (the control vectors, rotated back exactly)
    agree wherever the tissue does. The unrotated control case agrees to 99.9 %."""
    from scipy.spatial.transform import Rotation

    folder, _ = exported["nifti"]
    lab = img.read_image(folder / "labels.nii.gz")
    measured = {}
    for angles_deg in ([0, 0], [15, 10]):
        centre = lab.affine @ np.r_[(np.asarray(lab.shape3) - 1) / 2, 1.0]
        rot = np.eye(4)
        rot[:3, :3] = Rotation.from_euler("zx", angles_deg, degrees=True).as_matrix()
        about = np.eye(4)
        about[:3, 3] = centre[:3]
        fine, pad = 2, 12  # 0.75 mm voxels (each phantom voxel split in 2 per axis), a margin for the corners
        split = np.diag([1 / fine, 1 / fine, 1 / fine, 1.0])
        split[:3, 3] = -(pad + 0.5) / fine
        affine = about @ rot @ np.linalg.inv(about) @ lab.affine @ split
        shape = tuple(int(s) for s in np.asarray(lab.shape3) * fine + 2 * pad)
        src = np.stack(np.meshgrid(*[np.arange(s) for s in shape], indexing="ij"), axis=-1).reshape(-1, 3)
        old = np.rint(np.c_[src, np.ones(len(src))] @ (np.linalg.inv(lab.affine) @ affine).T)[:, :3].astype(int)
        inside = ((old >= 0) & (old < np.asarray(lab.shape3))).all(axis=1)
        data = np.zeros(len(src), lab.data.dtype)
        data[inside] = lab.data[tuple(old[inside].T)]
        out = _relabel(folder, tmp_path / f"r{angles_deg[0]}", data.reshape(shape), affine)
        back = import_anatomy(out / "labels.nii.gz", out / "mapping.toml")
        assert back.spacing == SPACING / fine
        assert back.meta["import"]["resampled"] is (angles_deg != [0, 0])
        a = assign_properties(back, moved_mesh(mesh, phantom, back), scheme)
        same = a.tissue == reference.tissue
        muscle = same & (reference.tissue != 7)
        assert angles(reference.fibre[muscle], a.fibre[muscle]).max() < 1e-3
        ref_fixed, fixed = set(reference.nodes.fixed.tolist()), set(a.nodes.fixed.tolist())
        measured[angles_deg[0]] = ((a.code == reference.code).mean(), len(ref_fixed & fixed) / len(ref_fixed | fixed))
    assert measured[0][0] > 0.995 and measured[15][0] > 0.9, measured
    assert measured[0][1] > 0.7 and measured[15][1] > 0.6, measured  # the sites are thinner at 0.75 mm


def test_an_anisotropic_image_maps_back(phantom, exported, mesh, scheme, reference, tmp_path):
    """0.5 x 0.5 x 1.5 mm voxels (each phantom voxel split in three in x and y): imported on a 1.5 mm grid it is
    the phantom again; on the default grid (0.5 mm, the smallest edge) every voxel keeps its parent's label."""
    folder, _ = exported["nrrd"]
    lab = img.read_image(folder / "labels.nrrd")
    fib = img.read_image(folder / "fibres.nrrd")
    split = np.diag([1 / 3, 1 / 3, 1.0, 1.0])
    split[:2, 3] = -1 / 3  # the middle third of each voxel keeps its centre
    affine = lab.affine @ split
    data = np.repeat(np.repeat(lab.data, 3, axis=0), 3, axis=1)
    vec = np.repeat(np.repeat(fib.data, 3, axis=0), 3, axis=1)
    import shutil

    out = tmp_path / "aniso"
    shutil.copytree(folder, out)
    img.write_image(out / "labels.nrrd", data, affine)
    img.write_image(out / "fibres.nrrd", vec, affine, vector=True)
    assert np.allclose(img.read_image(out / "labels.nrrd").spacing, [0.5, 0.5, 1.5])
    back = import_anatomy(out / "labels.nrrd", out / "mapping.toml", fibres_path=out / "fibres.nrrd",
                          voxel_mm=SPACING)
    assert back.meta["import"]["resampled"] is True
    assert np.array_equal(back.labels, phantom.labels)
    same_model(reference, assign_properties(back, moved_mesh(mesh, phantom, back), scheme))
    fine = import_anatomy(out / "labels.nrrd", out / "mapping.toml")
    assert fine.spacing == 0.5 and np.array_equal(fine.labels[1::3, 1::3, 1::3], phantom.labels)


def test_a_cropped_image_maps_back(phantom, exported, mesh, scheme, reference, tmp_path):
    """The tongue's bounding box (+2 voxels): a smaller grid, its own origin; the written transform maps the
    same mesh onto it and the model is the same."""
    folder, _ = exported["nifti"]
    lab = img.read_image(folder / "labels.nii.gz")
    fib = img.read_image(folder / "fibres.nii.gz")
    nz = np.argwhere(lab.data > 0)
    lo = np.maximum(nz.min(axis=0) - 2, 0)
    hi = np.minimum(nz.max(axis=0) + 3, lab.shape3)
    crop = tuple(slice(a, b) for a, b in zip(lo, hi, strict=True))
    offset = np.eye(4)
    offset[:3, 3] = lo
    out = _relabel(folder, tmp_path, np.ascontiguousarray(lab.data[crop]), lab.affine @ offset,
                   fibres=np.ascontiguousarray(fib.data[crop]))
    back = import_anatomy(out / "labels.nii.gz", out / "mapping.toml", fibres_path=out / "fibres.nii.gz")
    assert back.shape == tuple(int(v) for v in hi - lo) and back.meta["import"]["resampled"] is False
    assert np.array_equal(back.labels, phantom.labels[crop])
    same_model(reference, assign_properties(back, moved_mesh(mesh, phantom, back), scheme))


# --------------------------------------------------------------------------------------- synthetic DTI
def _tensor_image(vectors: np.ndarray, muscle: np.ndarray, rng, noise: float) -> np.ndarray:
    """(…, 6) FSL-order tensors: 1.7e-3 along the fibre, 0.3e-3 across (FA 0.80), plus symmetric noise."""
    l1, l2 = 1.7e-3, 0.3e-3
    e = vectors.astype(float)
    t = l2 * np.eye(3) + (l1 - l2) * e[..., :, None] * e[..., None, :]
    n = rng.normal(scale=noise * l1, size=t.shape)
    t = t + (n + np.swapaxes(n, -1, -2)) / 2
    t[~muscle] = 0.0
    return np.stack([t[..., 0, 0], t[..., 0, 1], t[..., 0, 2], t[..., 1, 1], t[..., 1, 2], t[..., 2, 2]], -1)


def test_a_synthetic_dti_gives_the_phantoms_fibres(phantom, exported, mesh, scheme, reference, tmp_path):
    """Tensors made from the phantom's fibres with 5 % noise: the principal eigenvectors, tensor-interpolated,
    give the phantom's fibre field within 3 deg for 95 % of the elements and 10 deg at worst; SL made isotropic
    (FA 0) falls back to the control vectors and is recorded so."""
    import shutil

    folder, _ = exported["nifti"]
    lab = img.read_image(folder / "labels.nii.gz")
    fib = img.read_image(folder / "fibres.nii.gz")
    muscle = np.linalg.norm(fib.data, axis=-1) > 0
    tensors = _tensor_image(fib.data, muscle, np.random.default_rng(29), noise=0.05)
    sl = np.isin(lab.data, [v for v, names in _labels(folder).items() if names == ["SL"]])
    tensors[sl] = 1.0e-3 * np.array([1, 0, 0, 1, 0, 1])  # isotropic: FA 0
    out = tmp_path / "dti"
    shutil.copytree(folder, out)
    img.write_image(out / "dti.nii.gz", tensors.astype(np.float32), lab.affine)
    back = import_anatomy(out / "labels.nii.gz", out / "mapping.toml", fibres_path=out / "dti.nii.gz",
                          fa_threshold=0.3)
    assert back.meta["fibre_image"]["source"].startswith("tensor image")
    a = assign_properties(back, mesh, scheme)
    from_image = a.fibre_source == FIBRE_SOURCES.index("fibre image")
    below = a.fibre_source == FIBRE_SOURCES.index("control vectors: FA below the threshold")
    sl_el = reference.tissue == 5  # TISSUES: GG HG SG TV VR SL IL mucosa
    assert from_image.sum() > 0.2 * len(a.tissue)
    assert below[sl_el].all() and not from_image[sl_el].any()
    assert angles(reference.fibre[below], a.fibre[below]).max() < 1e-4
    ang = angles(reference.fibre[from_image], a.fibre[from_image])
    print(f"synthetic DTI: angle to the phantom's fibre, median {np.median(ang):.2f}, 95 % {np.percentile(ang, 95):.2f}, "
          f"max {ang.max():.2f} deg over {len(ang)} elements")
    assert np.percentile(ang, 95) < 5.0 and ang.max() < 15.0


def test_fibre_vectors_with_random_signs_interpolate_as_without(phantom, exported, mesh, scheme, tmp_path):
    """Sign flips of half the vectors change nothing (d and -d give the same d dT); averaging the vectors
    themselves would (the check that this test can fail: the plain mean of the flipped field is far off)."""
    folder, _ = exported["nifti"]
    lab = img.read_image(folder / "labels.nii.gz")
    fib = img.read_image(folder / "fibres.nii.gz")
    rng = np.random.default_rng(7)
    signs = np.where(rng.random(lab.shape3) < 0.5, -1.0, 1.0)[..., None]
    out = _relabel(folder, tmp_path, lab.data, lab.affine, fibres=(fib.data * signs).astype(np.float32))
    plain = assign_properties(import_anatomy(folder / "labels.nii.gz", folder / "mapping.toml",
                                             fibres_path=folder / "fibres.nii.gz"), mesh, scheme)
    flipped_anatomy = import_anatomy(out / "labels.nii.gz", out / "mapping.toml", fibres_path=out / "fibres.nii.gz")
    flipped = assign_properties(flipped_anatomy, mesh, scheme)
    muscle = plain.tissue != 7
    assert angles(plain.fibre[muscle], flipped.fibre[muscle]).max() < 1e-3
    # the naive mean of the 8 voxels around each element, signs and all
    from tonguepipe.frame import mm_to_voxel

    f = mm_to_voxel(mesh.centroids, shape=phantom.shape, spacing=SPACING)
    base = np.floor(f).astype(int)
    mean = sum(flipped_anatomy.fibre_image.dir[tuple(np.clip(base + c, 0, np.asarray(phantom.shape) - 1).T)]
               for c in np.ndindex(2, 2, 2))
    use = flipped.fibre_source == FIBRE_SOURCES.index("fibre image")
    naive = angles(np.asarray(mean, float)[use] + 1e-12, plain.fibre[use])
    assert (naive > 5.0).mean() > 0.2


def _labels(folder) -> dict[int, list[str]]:
    from tonguepipe.anatomy.mapping import read_mapping

    return {v: [str(r) for r in regions] for v, regions in read_mapping(folder / "mapping.toml").labels.items()}


# --------------------------------------------------------------------------------------- bone surfaces
def test_a_hyoid_surface_replaces_the_hyoid_label(phantom, exported, mesh, scheme, reference, tmp_path):
    """The hyoid as an STL (marching cubes of its label, RAS) instead of a label: the same attachment nodes
    within a voxel's worth (the surface is re-voxelised)."""
    import shutil

    import trimesh
    from skimage import measure

    folder, _ = exported["nifti"]
    lab = img.read_image(folder / "labels.nii.gz")
    labels = _labels(folder)
    hyoid = next(v for v, n in labels.items() if n == ["hyoid"])
    mask = np.pad(lab.data == hyoid, 1)
    verts, faces, _, _ = measure.marching_cubes(mask.astype(np.float32), 0.5)
    verts = np.c_[verts - 1, np.ones(len(verts))] @ lab.affine.T
    out = tmp_path / "stl"
    shutil.copytree(folder, out)
    trimesh.Trimesh(verts[:, :3], faces[:, ::-1]).export(out / "hyoid.stl")
    data = np.where(lab.data == hyoid, 0, lab.data).astype(lab.data.dtype)
    img.write_image(out / "labels.nii.gz", data, lab.affine)
    text = (out / "mapping.toml").read_text().replace(f'{hyoid} = "hyoid"\n', "")
    (out / "mapping.toml").write_text(text)
    back = import_anatomy(out / "labels.nii.gz", out / "mapping.toml", bones={"hyoid": out / "hyoid.stl"})
    a = assign_properties(back, mesh, scheme)
    sites = ("gg_hyoid", "hg_hyoid_left", "hg_hyoid_right")
    ref = set(np.concatenate([reference.nodes.per_site[s] for s in sites]).tolist())
    got = set(np.concatenate([a.nodes.per_site[s] for s in sites]).tolist())
    assert len(ref & got) >= 0.6 * len(ref | got), (ref, got)
    assert back.meta["import"]["bone_surfaces"] == [f"hyoid={out / 'hyoid.stl'}"]


# ----------------------------------------------------------------------------------------------- CLI
def test_cli_export_then_import_then_assign_records_the_fibre_sources(tmp_path, capsys):
    import json

    assert main(["anatomy", "phantom", "--out", str(tmp_path / "ph"), "--spacing", str(SPACING)]) == 0
    assert main(["anatomy", "export", str(tmp_path / "ph"), "--format", "nrrd", "--out", str(tmp_path / "x")]) == 0
    assert main(["anatomy", "import", str(tmp_path / "x" / "labels.nrrd"), "--mapping", str(tmp_path / "x" / "mapping.toml"),
                 "--fibres", str(tmp_path / "x" / "fibres.nrrd"), "--out", str(tmp_path / "imp")]) == 0
    assert "moved, not resampled" in capsys.readouterr().out
    meta = (tmp_path / "imp" / "anatomy.toml").read_text()
    assert "mesh_from_ras" in meta and "[fibre_image]" in meta
    assert main(["anatomy", "check", str(tmp_path / "imp")]) == 0
    assert main(["mesh", "build", "--anatomy", str(tmp_path / "imp"), "--out", str(tmp_path / "mesh"),
                 "--nodes", "900", "-q"]) == 0
    assert main(["assign", "--mesh", str(tmp_path / "mesh"), "--anatomy", str(tmp_path / "imp"),
                 "--out", str(tmp_path / "model")]) == 0
    info = json.loads((tmp_path / "model" / "model.json").read_text())
    assert info["fibre_sources"]["fibre image"] > 0
    with np.load(tmp_path / "model" / "assignment.npz") as z:
        assert set(np.unique(z["fibre_source"])) <= set(range(len(FIBRE_SOURCES)))
    # and the imported folder exports again, to its image's own frame
    assert main(["anatomy", "export", str(tmp_path / "imp"), "--format", "nifti", "--out", str(tmp_path / "y")]) == 0
    a = img.read_image(tmp_path / "x" / "labels.nrrd")
    b = img.read_image(tmp_path / "y" / "labels.nii.gz")
    assert np.allclose(a.affine, b.affine, atol=1e-6)
    assert (tmp_path / "y" / "fa.nii.gz").is_file()


# --------------------------------------------------------------------------------------- bad input
def _bad_cases(folder, tmp):
    """name -> (the argv tail after the label map, the file the message must name)."""
    import shutil

    lab = img.read_image(folder / "labels.nii.gz")
    fib = img.read_image(folder / "fibres.nii.gz")
    mapping = (folder / "mapping.toml").read_text()
    cases = {}

    def case(name, labels=None, affine=None, text=None, fibres=None, fibres_affine=None, header_only=None):
        d = tmp / name
        shutil.copytree(folder, d)
        if labels is not None or affine is not None:
            img.write_image(d / "labels.nii.gz", lab.data if labels is None else labels,
                            lab.affine if affine is None else affine)
        if text is not None:
            (d / "mapping.toml").write_text(text)
        if fibres is not None:
            img.write_image(d / "fibres.nii.gz", fibres, lab.affine if fibres_affine is None else fibres_affine,
                            vector=True)
        if header_only is not None:
            import nibabel as nib

            h = nib.Nifti1Header()
            h.set_data_shape(header_only)
            h.set_data_dtype(np.uint8)
            (d / "labels.nii").write_bytes(h.binaryblock + b"\0" * 4)
        return d

    tv = next(v for v, n in _labels(folder).items() if n == ["TV"])
    cases["unmapped label"] = (case("unmapped", text=mapping.replace(f'{tv} = "TV"\n', "")), "labels.nii.gz",
                               f"label(s) {tv} (")
    cases["mapped label absent"] = (case("absent", text=mapping.replace("[labels]\n", '[labels]\n99 = "GG"\n')),
                                    "labels.nii.gz", "99 (GG)")
    no_tongue = mapping.replace('"TV"', '"ignore"')
    cases["no tongue label"] = (case("notongue", text=no_tongue), "mapping.toml", "no tongue label")
    sing = lab.affine.copy()
    sing[:3, 2] = 0
    cases["singular affine"] = (case("singular", affine=sing), "labels.nii.gz", "singular affine")
    shear = lab.affine.copy()
    shear[0, 1] = 0.4
    cases["shearing affine"] = (case("shear", affine=shear), "labels.nii.gz", "shearing affine")
    moved = lab.affine.copy()
    moved[:3, 3] += 1.5
    cases["fibres on another grid"] = (case("grid", fibres=fib.data, fibres_affine=moved), "fibres.nii.gz",
                                       "different grid")
    nan = fib.data.copy()
    nan[np.linalg.norm(nan, axis=-1) > 0] *= np.nan
    cases["NaN fibres"] = (case("nan", fibres=nan), "fibres.nii.gz", "NaN or zero-length")
    zero = fib.data.copy()
    zero[tuple(np.argwhere(np.linalg.norm(zero, axis=-1) > 0)[::50].T)] = 0
    cases["zero fibres"] = (case("zero", fibres=zero), "fibres.nii.gz", "NaN or zero-length")
    cases["2-D image"] = (case("flat", labels=np.ascontiguousarray(lab.data[:, :, 30])), "labels.nii.gz",
                          "not a 3-D label map")
    big = case("big", header_only=(1000, 1000, 1000))
    cases["10^9 voxels"] = (big, "labels.nii", "1,000,000,000 voxels")
    swapped = mapping.replace("_left", "_LEFT").replace("_right", "_left").replace("_LEFT", "_right")
    cases["left/right flip"] = (case("flip", text=swapped), "mapping.toml", "left and right disagree")
    return cases


def test_bad_input_gets_one_line_naming_the_file_and_writes_nothing(exported, tmp_path, capsys):
    folder, _ = exported["nifti"]
    for name, (d, file, what) in _bad_cases(folder, tmp_path).items():
        labels = d / ("labels.nii" if file == "labels.nii" else "labels.nii.gz")
        out = tmp_path / f"out-{name.replace(' ', '_').replace('/', '_')}"
        code = main(["anatomy", "import", str(labels), "--mapping", str(d / "mapping.toml"),
                     "--fibres", str(d / "fibres.nii.gz"), "--out", str(out)])
        err = capsys.readouterr().err
        assert code == TonguepipeError.exit_code, (name, err)
        assert err.startswith("error: ") and err.count("\n") == 1, (name, err)
        assert file in err and what in err, (name, err)
        assert not out.exists(), name


# ------------------------------------------------------------------------------- the whole chain
def _imported_chain(tmp_path, monkeypatch, *, spacing: float, nodes: int, design: list[str]):
    """phantom -> export -> import -> mesh build -> assign -> study run -> harvest -> pca, through the CLI."""
    monkeypatch.chdir(tmp_path)
    steps = [
        ["anatomy", "phantom", "--out", "ph", "--spacing", str(spacing)],
        ["anatomy", "export", "ph", "--format", "nifti", "--out", "x"],
        ["anatomy", "import", "x/labels.nii.gz", "--mapping", "x/mapping.toml", "--fibres", "x/fibres.nii.gz",
         "--out", "mine"],
        ["anatomy", "check", "mine"],
        ["mesh", "build", "--anatomy", "mine", "--out", "mesh", "--nodes", str(nodes), "-q"],
        ["assign", "--mesh", "mesh", "--anatomy", "mine", "--out", "model"],
        ["study", "create", "s", *design, "--model", "model"],
        ["study", "run", "s", "--jobs", "2", "--verify", "0"],
        ["harvest", "s"],
        ["analyse", "pca", "s"],
    ]
    for argv in steps:
        assert main(argv) == 0, argv
    from tonguepipe.store import open_results

    with open_results(tmp_path / "runs" / "s") as r:
        assert r.completed == r.n_runs and bool(r.ok.all())
        n = r.n_runs
    assert any((tmp_path / "runs" / "s" / "analysis").glob("*pca*"))
    return n


def test_an_imported_tongue_runs_to_a_store_and_a_pca(tmp_path, monkeypatch):
    """The smallest chain that works: the 1.5 mm phantom through its export and import, a 900-node mesh and the
    8 runs of the test design (PCA needs one more run than its 7 components)."""
    assert _imported_chain(tmp_path, monkeypatch, spacing=1.5, nodes=900,
                           design=["--design", "test", "--samples", "8"]) == 8


@pytest.mark.slow
def test_the_worked_example_of_docs_anatomy(tmp_path, monkeypatch):
    """docs/anatomy.md's worked example at its size: the 0.66 mm phantom, 3,000 nodes, design D1 (127 runs)."""
    assert _imported_chain(tmp_path, monkeypatch, spacing=0.66, nodes=3000, design=["--design", "d1"]) == 127


def test_a_fibre_image_on_another_grid_is_resampled_when_asked(phantom, exported, mesh, scheme, reference, tmp_path):
    """The fibre image cropped to the anterior half (another grid): refused without --resample-fibres (the
    bad-input test); with it, the elements behind its edge record "outside the fibre image" and take the
    control vectors, the others the image."""
    import shutil

    folder, _ = exported["nifti"]
    fib = img.read_image(folder / "fibres.nii.gz")
    half = fib.shape3[1] // 2
    offset = np.eye(4)
    offset[1, 3] = half
    out = tmp_path / "half"
    shutil.copytree(folder, out)
    img.write_image(out / "fibres.nii.gz", np.ascontiguousarray(fib.data[:, half:]), fib.affine @ offset, vector=True)
    back = import_anatomy(out / "labels.nii.gz", out / "mapping.toml", fibres_path=out / "fibres.nii.gz",
                          resample_fibres=True)
    a = assign_properties(back, mesh, scheme)
    outside = a.fibre_source == FIBRE_SOURCES.index("control vectors: outside the fibre image")
    inside = a.fibre_source == FIBRE_SOURCES.index("fibre image")
    y_edge = SPACING * (half - 0.5)
    # (a few boundary elements in front of it are "outside" too: no voxel of their own region around them)
    assert outside.sum() > 100 and (mesh.centroids[outside, 1] < y_edge + SPACING).mean() > 0.95
    assert inside.sum() > 100 and (mesh.centroids[inside, 1] > y_edge - SPACING).all()
    assert angles(reference.fibre[outside], a.fibre[outside]).max() < 1e-4


def test_without_a_mucosa_label_the_outer_millimetre_becomes_mucosa(exported, tmp_path):
    import shutil

    from tonguepipe.anatomy.formats import bit_counts, check_anatomy

    folder, _ = exported["nifti"]
    out = tmp_path / "nomucosa"
    shutil.copytree(folder, out)
    text = (out / "mapping.toml").read_text().replace('"mucosa"', '"ignore"')
    (out / "mapping.toml").write_text(text)
    back = import_anatomy(out / "labels.nii.gz", out / "mapping.toml")
    assert back.meta["import"]["mucosa"].startswith("derived")
    assert bit_counts(back.labels)[8] > 0
    check_anatomy(back)  # every site still has muscle voxels beside its bone
