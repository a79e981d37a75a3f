"""Small hand-built inputs with known answers: a box volume of labelled blocks and a structured tet mesh.

Used by the assign, deck and CLI tests (and benchmarks/bench_assign.py). Spacing 1 mm, shape
(30, 50, 24) voxels; z = K − 1 − k (the frame of docs/design/frame-and-units.md §2 with K = 24). The blocks (voxel index ranges, inclusive):

* tongue body i 3..26, j 3..46, k 3..20; a one-voxel mucosa shell around it;
* SL: the top interior layer k 4..6; IL: the bottom interior layer k 18..19 except the midline i 13..16;
* GG: the midline band i 13..16, j 4..45, k 7..19: overlapping TV (code 8) for k 7..17, pure GG below;
* TV: the rest of the interior (k 7..17) plus the band;
* HG: i 5..7, j 10..14, k 14..17 (beats TV: smaller); SG: i 20..22, j 38..41, k 8..10;
* y grows anteriorly: mandible (and gg_mandible) at the front (j 44..49), hyoid at the back (j 1..4),
  styloid sites posterior-superior-lateral; attachments are small voxel patches on the body's faces.

Fibre control vectors: one per muscle, at the body's centre, each a different unit vector (FIBRES).
"""

from __future__ import annotations

import numpy as np

from tonguepipe.model import Anatomy, FibreField, Mesh

SHAPE = (30, 50, 24)
SPACING = 1.0
FIBRES = {
    "gg": (0.0, 0.6, 0.8),
    "hg": (0.0, 0.0, 1.0),
    "sg": (0.0, 0.8, 0.6),
    "tr": (1.0, 0.0, 0.0),
    "ve": (0.0, -0.6, 0.8),
    "sl": (0.0, 1.0, 0.0),
    "il": (0.6, 0.8, 0.0),
}
BIT = {"GG": 1, "HG": 2, "SG": 3, "TV": 4, "SL": 5, "IL": 6, "bone": 7, "mucosa": 8}


def _set(labels: np.ndarray, region: str, i, j, k) -> None:
    labels[i[0] : i[1] + 1, j[0] : j[1] + 1, k[0] : k[1] + 1] |= np.uint8(1 << (BIT[region] - 1))


def _clear(labels: np.ndarray, region: str, i, j, k) -> None:
    labels[i[0] : i[1] + 1, j[0] : j[1] + 1, k[0] : k[1] + 1] &= np.uint8(~(1 << (BIT[region] - 1)) & 0xFF)


def _patch(i, j, k) -> np.ndarray:
    g = np.stack(np.meshgrid(np.arange(i[0], i[1] + 1), np.arange(j[0], j[1] + 1), np.arange(k[0], k[1] + 1), indexing="ij"), -1)
    return g.reshape(-1, 3).astype(np.int64)


def block_anatomy() -> Anatomy:
    """The labelled box volume described in the module docstring."""
    lab = np.zeros(SHAPE, dtype=np.uint8)
    _set(lab, "mucosa", (3, 26), (3, 46), (3, 20))
    _set(lab, "TV", (4, 25), (4, 45), (7, 17))
    _set(lab, "SL", (4, 25), (4, 45), (4, 6))
    _set(lab, "IL", (4, 12), (4, 45), (18, 19))
    _set(lab, "IL", (17, 25), (4, 45), (18, 19))
    _set(lab, "GG", (13, 16), (4, 45), (7, 19))  # TV overlap for k 7..17, pure GG below (k 18..19)
    _set(lab, "HG", (5, 7), (10, 14), (14, 17))
    _set(lab, "SG", (20, 22), (38, 41), (8, 10))
    _set(lab, "bone", (12, 17), (47, 49), (17, 20))
    _set(lab, "bone", (8, 21), (1, 2), (21, 22))
    fibres = {
        k: FibreField(loc=np.array([[15.0, 25.0, 12.0]]), dir=np.array([v], dtype=float)) for k, v in FIBRES.items()
    }
    attachments = {
        "gg_mandible": _patch((13, 16), (44, 46), (19, 20)),
        "gg_hyoid": _patch((13, 16), (3, 4), (20, 20)),
        "hg_hyoid_left": _patch((5, 7), (3, 4), (20, 20)),
        "hg_hyoid_right": _patch((22, 24), (3, 4), (20, 20)),
        "sg_styloid_left": _patch((4, 5), (3, 3), (8, 9)),
        "sg_styloid_right": _patch((24, 25), (3, 3), (8, 9)),
        "hyoid": _patch((8, 21), (1, 2), (21, 22)),
        "mandible": _patch((12, 17), (47, 49), (17, 20)),
    }
    return Anatomy(labels=lab, spacing=SPACING, fibres=fibres, attachments=attachments, meta={"source": "block test volume"})


def box_mesh(lo=(3.5, 3.5, 3.5), hi=(26.5, 46.5, 20.5), n=(12, 22, 9)) -> Mesh:
    """A structured tet mesh of a box (mm): n cells per axis, each cube cut into 6 positive tets."""
    axes = [np.linspace(a, b, m + 1) for a, b, m in zip(lo, hi, n, strict=True)]
    g = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    nx, ny, nz = (m + 1 for m in n)
    idx = np.arange(nx * ny * nz).reshape(nx, ny, nz)
    c = [idx[:-1, :-1, :-1], idx[1:, :-1, :-1], idx[1:, 1:, :-1], idx[:-1, 1:, :-1],
         idx[:-1, :-1, 1:], idx[1:, :-1, 1:], idx[1:, 1:, 1:], idx[:-1, 1:, 1:]]
    c = [a.ravel() for a in c]
    # Kuhn split of the cube along its 0-6 diagonal.
    paths = [(1, 2), (2, 3), (3, 7), (7, 4), (4, 5), (5, 1)]
    tets = np.concatenate([np.stack([c[0], c[a], c[b], c[6]], 1) for a, b in paths])
    p = g[tets]
    vol = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0])
    tets[vol < 0] = tets[vol < 0][:, [0, 2, 1, 3]]
    return Mesh(points=g, tets=tets.astype(np.int64))
