"""App. B formats: byte-level decoding, round trips, consolidation precedence, bad input."""

from __future__ import annotations

import numpy as np
import pytest

from tonguepipe.anatomy import formats
from tonguepipe.anatomy.formats import (
    consolidate,
    read_anatomy,
    read_labels,
    region_mask,
    write_anatomy,
    write_labels,
)
from tonguepipe.errors import AnatomyError, InputFileError
from tonguepipe.model import Anatomy, FibreField

SHAPE = (5, 4, 3)  # I, J, K: small and all different, so a transposed axis cannot pass


def offset(i, j, k, shape=SHAPE):
    return k * shape[0] * shape[1] + j * shape[0] + i


def raw_bytes(voxels: dict, shape=SHAPE) -> bytes:
    buf = bytearray(shape[0] * shape[1] * shape[2])
    for (i, j, k), b in voxels.items():
        buf[offset(i, j, k, shape)] = b
    return bytes(buf)


def small_anatomy(labels=None) -> Anatomy:
    if labels is None:
        labels = np.zeros(SHAPE, np.uint8)
        labels[1:4, 1:3, 0:2] = formats.BIT_TV
        labels[2, 1, 1] |= formats.BIT_GG
        labels[0, :, :] = formats.BIT_MUCOSA
        labels[4, 0, 2] = formats.BIT_BONE
    fibres = {
        "tr": FibreField(
            loc=np.array([[0.33, 0.66, 0.99], [1.0, 2.0, 0.5]]), dir=np.array([[1.0, 0, 0], [0.6, 0.8, 0]])
        ),
        "gg": FibreField(loc=np.array([[0.5, 0.5, 0.5]]), dir=np.array([[0, 0, 1.0]])),
    }
    attachments = {"gg_mandible": np.array([[2, 1, 1], [3, 1, 1]]), "hyoid": np.array([[4, 0, 2]])}
    return Anatomy(
        labels=labels, spacing=0.33, fibres=fibres, attachments=attachments, meta={"note": {"by": "test"}}
    )


@pytest.mark.parametrize("r", range(1, 9))
def test_every_bit_decodes_from_hand_made_bytes(tmp_path, r):
    voxel = (3, 2, 1)
    path = tmp_path / "seg.raw"
    path.write_bytes(raw_bytes({voxel: 1 << (r - 1)}))
    labels = read_labels(path, SHAPE)
    assert labels.shape == SHAPE
    assert labels[voxel] == 1 << (r - 1)
    for q in range(1, 9):
        mask = region_mask(labels, q)
        assert mask.sum() == (1 if q == r else 0), (r, q)
        if q == r:
            assert tuple(np.argwhere(mask)[0]) == voxel


def test_mixed_byte_and_table_b3_typo(tmp_path):
    # 0b10100101: bits 1, 3, 6, 8 -> GG, SG, IL, mucosa. Masking every region with 2 (Table B.3's typo)
    # would report HG only.
    path = tmp_path / "seg.raw"
    path.write_bytes(raw_bytes({(0, 0, 0): 0b10100101, (4, 3, 2): 0b00000010}))
    labels = read_labels(path, SHAPE)
    present = [r for r in range(1, 9) if region_mask(labels, r)[0, 0, 0]]
    assert present == [1, 3, 6, 8]
    assert region_mask(labels, 2)[4, 3, 2] and not region_mask(labels, 2)[0, 0, 0]


def test_write_labels_uses_app_b_offsets(tmp_path):
    labels = np.zeros(SHAPE, np.uint8)
    labels[4, 1, 2] = 7
    labels[1, 3, 0] = 200
    write_labels(labels, tmp_path / "seg.raw")
    data = (tmp_path / "seg.raw").read_bytes()
    assert len(data) == 60
    assert data[offset(4, 1, 2)] == 7 and data[offset(1, 3, 0)] == 200
    assert sum(1 for b in data if b) == 2


def test_anatomy_round_trip(tmp_path):
    a = small_anatomy()
    write_anatomy(a, tmp_path / "anat")
    b = read_anatomy(tmp_path / "anat")
    assert np.array_equal(a.labels, b.labels)
    assert b.spacing == pytest.approx(0.33)
    assert set(b.fibres) == {"tr", "gg"}
    for k in a.fibres:
        np.testing.assert_allclose(b.fibres[k].loc, a.fibres[k].loc, atol=1e-6)
        np.testing.assert_allclose(b.fibres[k].dir, a.fibres[k].dir, atol=1e-7)
    for k in a.attachments:
        assert np.array_equal(b.attachments[k], a.attachments[k])
    assert b.meta["volume"]["shape"] == list(SHAPE)
    assert b.meta["note"]["by"] == "test"
    # Files hold voxel units (mm / 0.33) and "i j k" integer rows.
    loc = np.loadtxt(tmp_path / "anat/fibres/tr_loc.txt")
    np.testing.assert_allclose(loc[0], [1, 2, 3], atol=1e-6)
    assert (tmp_path / "anat/attachments/gg_mandible.txt").read_text().splitlines()[0] == "2 1 1"
    # Writing again gives the same bytes (deterministic), and no temp files are left.
    before = {p.name: p.read_bytes() for p in (tmp_path / "anat").rglob("*") if p.is_file()}
    write_anatomy(b, tmp_path / "anat")
    after = {p.name: p.read_bytes() for p in (tmp_path / "anat").rglob("*") if p.is_file()}
    assert before == after
    assert not [p for p in (tmp_path / "anat").rglob("*.tmp")]


def test_folder_without_toml_defaults_to_roi(tmp_path):
    a = small_anatomy()
    write_anatomy(a, tmp_path / "anat")
    (tmp_path / "anat/anatomy.toml").unlink()
    with pytest.raises(InputFileError, match="truncated label file"):
        read_anatomy(tmp_path / "anat")  # 60 bytes are not the 434x339x277 ROI


# ------------------------------------------------------------------------------------ consolidation
G, H, S, T, SL, IL, B, M = (1 << r for r in range(8))


def grid_of(values, extra=()):
    """A 1-D 'volume' (n, 1, 1) of the given bytes; ``extra`` pads to set voxel counts."""
    return np.array(list(values) + list(extra), np.uint8).reshape(-1, 1, 1)


@pytest.mark.parametrize(
    "byte, expected",
    [
        (0, 0),
        (M, 1),
        (G, 2),
        (H, 3),
        (S, 4),
        (T, 5),
        (SL, 6),
        (IL, 7),
        (G | T, 8),
        (G | T | M, 8),
        (G | M, 2),  # a muscle bit beats mucosa
        (B, 0),
        (B | G, 0),  # bone is not tongue tissue
        (B | M, 0),
    ],
)
def test_consolidation_single_cases(byte, expected):
    assert consolidate(grid_of([byte]))[0, 0, 0] == expected


def test_other_overlaps_go_to_the_smaller_muscle():
    # Counts over the whole volume: GG 4, HG 4, SG 2, SL 4, IL 2.
    labels = grid_of([H | S, SL | IL, G | H], extra=[H, H, S, SL, SL, SL, IL, G, G, G])
    grid = consolidate(labels)[:, 0, 0]
    assert grid[0] == 4  # SG (2 voxels) beats HG (4)
    assert grid[1] == 7  # IL (2) beats SL (4)
    assert grid[2] == 2  # GG and HG tie at 4: the lower bit, GG


def test_tie_goes_to_lower_bit():
    labels = grid_of([H | S], extra=[H, S])
    assert consolidate(labels)[0, 0, 0] == 3  # HG (bit 2) before SG (bit 3)


def test_consolidate_rejects_non_uint8():
    with pytest.raises(AnatomyError, match="uint8"):
        consolidate(np.zeros((2, 2, 2), np.int32))


# ---------------------------------------------------------------------------------------- bad input
@pytest.fixture
def folder(tmp_path):
    return write_anatomy(small_anatomy(), tmp_path / "anat")


def test_truncated_label_file(folder):
    p = folder / "segmentation.raw"
    p.write_bytes(p.read_bytes()[:-1])
    with pytest.raises(
        InputFileError, match=r"segmentation.raw: truncated label file: 59 bytes, expected 60"
    ):
        read_anatomy(folder)


def test_oversized_label_file(folder):
    p = folder / "segmentation.raw"
    p.write_bytes(p.read_bytes() + b"\0")
    with pytest.raises(InputFileError, match="oversized label file: 61 bytes"):
        read_anatomy(folder)


def test_wrong_shape_in_toml(folder):
    toml = folder / "anatomy.toml"
    toml.write_text(toml.read_text().replace("shape = [5, 4, 3]", "shape = [5, 4, 4]"))
    with pytest.raises(InputFileError, match="truncated label file: 60 bytes, expected 80"):
        read_anatomy(folder)
    toml.write_text(toml.read_text().replace("shape = [5, 4, 4]", "shape = [5, 4]"))
    with pytest.raises(InputFileError, match="anatomy.toml: volume.shape must be three positive integers"):
        read_anatomy(folder)


def test_invalid_toml(folder):
    (folder / "anatomy.toml").write_text("shape = [")
    with pytest.raises(InputFileError, match="anatomy.toml: invalid TOML"):
        read_anatomy(folder)


def test_loc_and_dir_of_different_lengths(folder):
    (folder / "fibres/tr_dir.txt").write_text("1 0 0\n")
    with pytest.raises(InputFileError, match=r"tr_loc.txt: 2 rows but tr_dir.txt has 1"):
        read_anatomy(folder)


def test_missing_partner_file(folder):
    (folder / "fibres/gg_dir.txt").unlink()
    with pytest.raises(InputFileError, match=r"gg_dir.txt: fibre file not found"):
        read_anatomy(folder)


@pytest.mark.parametrize(
    "text, message",
    [
        ("0 0 0\n0.6 0.8 0\n", "zero-length direction in row 1"),
        ("1 0 0\nnan 0 1\n", "NaN or infinite value in row 2"),
        ("1 0\n0 1 0\n", "tr_dir.txt:1: expected 3 numbers, got 2"),
        ("1 0 x\n0 1 0\n", "tr_dir.txt:1: not a number"),
    ],
)
def test_bad_directions(folder, text, message):
    (folder / "fibres/tr_dir.txt").write_text(text)
    with pytest.raises(InputFileError, match=message):
        read_anatomy(folder)


def test_empty_fibre_files(folder):
    (folder / "fibres/gg_loc.txt").write_text("")
    (folder / "fibres/gg_dir.txt").write_text("")
    with pytest.raises(InputFileError, match="gg_dir.txt: no control vectors"):
        read_anatomy(folder)


def test_attachment_outside_volume_or_fractional(folder):
    (folder / "attachments/hyoid.txt").write_text("4 0 2\n5 0 0\n")
    with pytest.raises(InputFileError, match=r"hyoid.txt: voxel \(5, 0, 0\) \(row 2\) outside the volume"):
        read_anatomy(folder)
    (folder / "attachments/hyoid.txt").write_text("4 0 2.5\n")
    with pytest.raises(InputFileError, match="hyoid.txt: voxel indices must be integers"):
        read_anatomy(folder)


def test_missing_folder_and_label_file(tmp_path, folder):
    with pytest.raises(InputFileError, match="anatomy folder not found"):
        read_anatomy(tmp_path / "nope")
    (folder / "segmentation.raw").unlink()
    with pytest.raises(InputFileError, match="segmentation.raw: label file not found"):
        read_anatomy(folder)


def test_volume_without_tissue(folder):
    (folder / "segmentation.raw").write_bytes(raw_bytes({(4, 0, 2): B}))
    with pytest.raises(AnatomyError, match="segmentation.raw: no tongue tissue"):
        read_anatomy(folder)


def test_check_reports_an_empty_region(folder):
    a = read_anatomy(folder)
    with pytest.raises(AnatomyError, match=r"anat: region HG \(bit 2\) is empty"):
        formats.check_anatomy(a, "anat")


def test_write_rejects_bad_fibres(tmp_path):
    a = small_anatomy()
    bad = Anatomy(labels=a.labels, fibres={"tr": FibreField(loc=np.zeros((2, 3)), dir=np.zeros((1, 3)))})
    with pytest.raises(AnatomyError, match="fibre field tr: 2 control points but 1 directions"):
        write_anatomy(bad, tmp_path / "x")
