"""The label mapping of ``anatomy import`` / ``anatomy export`` (a TOML file): reader beside writer.

::

    [labels]                 # label value of the image -> a region name, or a list of them (an overlap)
    0 = "background"
    1 = "GG"
    2 = ["GG", "TV"]         # the GG/TV interdigitation carries both
    3 = "HG_left"            # _left / _right: the subject's side; checked against the image's affine
    11 = "tongue"            # tongue tissue that no muscle label covers (the App. B TV region)
    20 = "mucosa"
    30 = "mandible"
    31 = "hyoid"
    32 = "styloid_left"
    40 = "ignore"            # present in the image, not anatomy (teeth, air...)

    [control_vectors]        # optional: App. B.2 control vectors, one "x y z dx dy dz" row each, RAS mm,
    gg = "control_vectors/gg.txt"   # paths relative to this file; XX of gg hg sg tr ve sl il

Region names: the muscles GG HG SG TV VR SL IL (VR shares App. B's TV bit: the laminae split them in
``assign``), ``tongue`` (= the TV bit), ``mucosa``, the bones ``mandible`` ``hyoid`` ``styloid`` (the sites
of the attachments) and ``bone`` (bone without attachments), ``background`` and ``ignore``. Every label
in the image must be mapped (0 is background unless mapped), and every mapped label must be in the image.
"""

from __future__ import annotations

import os
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tonguepipe.atomic import atomic_write_text
from tonguepipe.errors import InputFileError
from tonguepipe.model import FIBRE_FILES

from .formats import BIT_BONE, BIT_GG, BIT_HG, BIT_IL, BIT_MUCOSA, BIT_SG, BIT_SL, BIT_TV

REGION_BITS = {"GG": BIT_GG, "HG": BIT_HG, "SG": BIT_SG, "TV": BIT_TV, "VR": BIT_TV, "tongue": BIT_TV,
               "SL": BIT_SL, "IL": BIT_IL, "mucosa": BIT_MUCOSA, "mandible": BIT_BONE, "hyoid": BIT_BONE,
               "styloid": BIT_BONE, "bone": BIT_BONE, "background": 0, "ignore": 0}
BONES = ("mandible", "hyoid", "styloid", "bone")
SIDES = ("left", "right")
#: the tongue tissue that the laminae of ``assign`` split: an import without it has no tongue
TONGUE_NAMES = ("TV", "VR", "tongue")


@dataclass(frozen=True)
class Region:
    name: str
    side: str | None = None  # "left", "right" or None

    def __str__(self) -> str:
        return self.name + (f"_{self.side}" if self.side else "")


@dataclass(frozen=True)
class Mapping:
    """labels: value -> its regions; control_vectors: fibre prefix -> file (resolved); path: the TOML."""

    labels: dict[int, tuple[Region, ...]]
    path: Path
    control_vectors: dict[str, Path] = field(default_factory=dict)

    def byte(self, value: int) -> int:
        """The App. B byte of a label value (OR of its regions' bits)."""
        b = 0
        for r in self.labels[value]:
            b |= REGION_BITS[r.name]
        return b

    def side(self, value: int) -> str | None:
        sides = {r.side for r in self.labels[value] if r.side}
        return sides.pop() if len(sides) == 1 else None

    def bone(self, value: int) -> str | None:
        names = [r.name for r in self.labels[value] if r.name in BONES]
        return names[0] if names else None

    def values_named(self, *names: str) -> list[int]:
        return [v for v, regions in self.labels.items() if any(r.name in names for r in regions)]


def parse_region(text: str, where: str) -> Region:
    if not isinstance(text, str):
        raise InputFileError(f"{where}: a region name must be a string, got {text!r}")
    name, side = text, None
    for s in SIDES:
        if text.endswith("_" + s):
            name, side = text[: -len(s) - 1], s
    if name not in REGION_BITS:
        raise InputFileError(f"{where}: unknown region {text!r} (one of {', '.join(REGION_BITS)}, "
                             "muscles and bones with _left/_right)")
    if side and name in ("background", "ignore", "mucosa", "tongue"):
        raise InputFileError(f"{where}: {name} has no side ({text!r})")
    return Region(name, side)


def read_mapping(path: str | os.PathLike) -> Mapping:
    """Parse and check a mapping file; InputFileError naming the file and the entry."""
    path = Path(path)
    try:
        with open(path, "rb") as fh:
            data = tomllib.load(fh)
    except OSError as exc:
        raise InputFileError(f"{path}: cannot read the mapping ({exc.strerror})") from None
    except tomllib.TOMLDecodeError as exc:
        raise InputFileError(f"{path}: invalid TOML ({exc})") from None
    table = data.get("labels")
    if not isinstance(table, dict) or not table:
        raise InputFileError(f"{path}: no [labels] table (label value = region name)")
    labels: dict[int, tuple[Region, ...]] = {}
    for key, value in table.items():
        try:
            v = int(key)
        except ValueError:
            raise InputFileError(f"{path}: label {key!r} is not an integer") from None
        names = value if isinstance(value, list) else [value]
        if not names:
            raise InputFileError(f"{path}: label {v} maps to no region")
        regions = tuple(parse_region(n, f"{path}: label {v}") for n in names)
        sides = {r.side for r in regions if r.side}
        if len(sides) > 1:
            raise InputFileError(f"{path}: label {v} is both left and right")
        if sum(r.name in BONES for r in regions) and len(regions) > 1:
            raise InputFileError(f"{path}: label {v}: a bone label cannot also be tongue tissue")
        labels[v] = regions
    if not any(r.name in TONGUE_NAMES for regions in labels.values() for r in regions):
        raise InputFileError(f"{path}: no tongue label: none maps to {', '.join(TONGUE_NAMES)} (the tongue body "
                             "that the TV/VR laminae split)")
    cv = data.get("control_vectors", {})
    if not isinstance(cv, dict):
        raise InputFileError(f"{path}: [control_vectors] must be a table of fibre prefix = file")
    controls = {}
    for prefix, file in cv.items():
        if prefix not in FIBRE_FILES:
            raise InputFileError(f"{path}: control_vectors.{prefix}: not a fibre field ({' '.join(FIBRE_FILES)})")
        p = (path.parent / str(file)) if not Path(str(file)).is_absolute() else Path(str(file))
        if not p.is_file():
            raise InputFileError(f"{path}: control_vectors.{prefix}: {p} not found")
        controls[prefix] = p
    return Mapping(labels=labels, path=path, control_vectors=controls)


def write_mapping(mapping: Mapping, path: str | os.PathLike, comment: str = "") -> Path:
    """Write a mapping file (control-vector paths relative to its folder when they lie under it)."""
    path = Path(path)
    lines = [f"# {line}" for line in comment.splitlines()] + ["[labels]"]
    for v in sorted(mapping.labels):
        names = [str(r) for r in mapping.labels[v]]
        text = f'"{names[0]}"' if len(names) == 1 else "[" + ", ".join(f'"{n}"' for n in names) + "]"
        lines.append(f"{v} = {text}")
    if mapping.control_vectors:
        lines += ["", "[control_vectors]  # one 'x y z dx dy dz' row per control vector, RAS mm"]
        for prefix, p in mapping.control_vectors.items():
            try:
                rel = Path(p).relative_to(path.parent)
            except ValueError:
                rel = Path(p)
            lines.append(f'{prefix} = "{rel.as_posix()}"')
    return atomic_write_text(path, "\n".join(lines) + "\n")


def read_control_vectors(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """(points (n, 3), directions (n, 3)) of a control-vector file: "x y z dx dy dz" rows, RAS mm."""
    rows = []
    try:
        text = path.read_text()
    except OSError as exc:
        raise InputFileError(f"{path}: cannot read control vectors ({exc.strerror})") from None
    for lineno, line in enumerate(text.splitlines(), start=1):
        line = line.split("#", 1)[0].replace(",", " ").strip()
        if not line:
            continue
        try:
            row = [float(v) for v in line.split()]
        except ValueError:
            raise InputFileError(f"{path}:{lineno}: not a number in {line!r}") from None
        if len(row) != 6:
            raise InputFileError(f"{path}:{lineno}: expected 6 numbers (x y z dx dy dz), got {len(row)}")
        rows.append(row)
    a = np.asarray(rows, float).reshape(-1, 6)
    if len(a) == 0:
        raise InputFileError(f"{path}: no control vectors")
    if not np.isfinite(a).all() or (np.linalg.norm(a[:, 3:], axis=1) == 0).any():
        raise InputFileError(f"{path}: NaN, infinite or zero-length control vector")
    return a[:, :3], a[:, 3:]


def write_control_vectors(path: Path, points: np.ndarray, directions: np.ndarray) -> Path:
    rows = np.hstack([np.asarray(points, float), np.asarray(directions, float)])
    body = "\n".join(" ".join(f"{v:.9g}" for v in r) for r in rows)
    return atomic_write_text(path, "# x y z dx dy dz (RAS mm; the direction's sign has no meaning)\n" + body + "\n")
