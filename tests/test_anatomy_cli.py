"""`tonguepipe anatomy phantom | info | render | check` end to end on a coarse phantom, and bad input."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tonguepipe import cli


@pytest.fixture(scope="module")
def phantom_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("anat") / "phantom"
    assert cli.main(["anatomy", "phantom", "--out", str(out), "--spacing", "1.0", "--seed", "3"]) == 0
    return out


def test_phantom_writes_the_folder(phantom_dir):
    names = {p.relative_to(phantom_dir).as_posix() for p in phantom_dir.rglob("*") if p.is_file()}
    assert {"segmentation.raw", "anatomy.toml", "fibres/gg_loc.txt", "fibres/il_dir.txt"} <= names
    assert "attachments/sg_styloid_left.txt" in names and "attachments/hyoid.txt" in names
    assert "seed = 3" in (phantom_dir / "anatomy.toml").read_text()


def test_info_prints_regions_and_json(phantom_dir, capsys):
    assert cli.main(["anatomy", "info", str(phantom_dir)]) == 0
    out = capsys.readouterr().out
    for word in ("shape", "GG+TV", "mucosa", "gg_mandible", "fibres", "tip"):
        assert word in out
    assert cli.main(["anatomy", "info", str(phantom_dir), "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["shape"] == [143, 112, 91]  # the ROI (143.2 x 111.9 x 91.4 mm) at 1 mm
    assert 60 < info["tissue_volume_cm3"] < 100
    assert info["fibres"]["tr"] > 0 and info["attachments"]["gg_hyoid"] > 0


def test_render_writes_a_png(phantom_dir, tmp_path):
    out = tmp_path / "pic.png"
    assert cli.main(["anatomy", "render", str(phantom_dir), "--out", str(out)]) == 0
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000
    import matplotlib.image

    img = matplotlib.image.imread(out)
    assert img.shape[0] > 300 and np.unique(img.reshape(-1, img.shape[2]), axis=0).shape[0] > 8


def test_check_ok(phantom_dir, capsys):
    assert cli.main(["anatomy", "check", str(phantom_dir)]) == 0
    assert "ok" in capsys.readouterr().out


def copy_folder(src, dst):
    import shutil

    shutil.copytree(src, dst)
    return dst


def test_truncated_label_file_is_one_line_error(phantom_dir, tmp_path, capsys):
    bad = copy_folder(phantom_dir, tmp_path / "bad")
    raw = bad / "segmentation.raw"
    raw.write_bytes(raw.read_bytes()[:1000])
    for cmd in (
        ["info", str(bad)],
        ["render", str(bad), "--out", str(tmp_path / "x.png")],
        ["check", str(bad)],
    ):
        code = cli.main(["anatomy", *cmd])
        err = capsys.readouterr().err
        assert code != 0
        assert err.count("\n") == 1 and err.startswith("error: ")
        assert "segmentation.raw: truncated label file: 1000 bytes" in err


def test_nan_direction_and_empty_region(phantom_dir, tmp_path, capsys):
    bad = copy_folder(phantom_dir, tmp_path / "bad")
    (bad / "fibres/sl_dir.txt").write_text(
        "nan 0 1\n" * len((bad / "fibres/sl_loc.txt").read_text().splitlines())
    )
    assert cli.main(["anatomy", "info", str(bad)]) != 0
    assert "sl_dir.txt: NaN or infinite value in row 1" in capsys.readouterr().err

    empty = copy_folder(phantom_dir, tmp_path / "empty")
    raw = empty / "segmentation.raw"
    data = np.frombuffer(raw.read_bytes(), np.uint8) & np.uint8(0xFF ^ 0b10)  # clear HG
    raw.write_bytes(data.tobytes())
    assert cli.main(["anatomy", "check", str(empty)]) != 0
    assert "region HG (bit 2) is empty" in capsys.readouterr().err


def test_bad_phantom_option(tmp_path, capsys):
    assert cli.main(["anatomy", "phantom", "--out", str(tmp_path / "p"), "--scale", "3"]) != 0
    assert "error: phantom: scale 3.0 outside 0.6-1.25" in capsys.readouterr().err
