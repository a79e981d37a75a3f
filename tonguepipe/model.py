"""Core data of the pipeline: small frozen dataclasses with arrays inside and no I/O.

Derived quantities are computed lazily (``functools.cached_property``); transforms return new objects.
Shapes are named in the docstrings: ``n_nodes``, ``n_el``.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import Any

import numpy as np

# Region codes of the App. B bit-coded label file (bit r, 1 = least significant) and of the
# consolidated grid (docs/design/frame-and-units.md §4).
BIT_REGIONS = {1: "GG", 2: "HG", 3: "SG", 4: "TV", 5: "SL", 6: "IL", 7: "bone", 8: "mucosa"}
CONSOLIDATED = {0: "empty", 1: "mucosa", 2: "GG", 3: "HG", 4: "SG", 5: "TV", 6: "SL", 7: "IL", 8: "GG+TV"}
# The seven fibre fields (App. B.2 file prefixes) and the muscles of the symmetric scheme.
FIBRE_FILES = ("gg", "hg", "sg", "tr", "ve", "sl", "il")
MUSCLES = ("GG", "HG", "SG", "TV", "VR", "SL", "IL")
ATTACHMENT_SITES = (
    "gg_mandible",
    "gg_hyoid",
    "hg_hyoid_left",
    "hg_hyoid_right",
    "sg_styloid_left",
    "sg_styloid_right",
)
BONE_SITES = ("hyoid", "mandible")


@dataclass(frozen=True)
class FibreField:
    """Control vectors of one muscle: points ``loc`` and directions ``dir``, both (n, 3), mesh-frame mm."""

    loc: np.ndarray
    dir: np.ndarray


@dataclass(frozen=True)
class FibreImage:
    """Fibre directions from imaging (a diffusion MRI's principal eigenvectors), on the label grid.

    dir: (I, J, K, 3) float32 unit vectors in the mesh frame (sign meaningless; 0 where there is none).
    fa: (I, J, K) float32 fractional anisotropy 0..1, −1 where the image held no data (outside it).
    fa_threshold: below it, AssignProperties takes the control-vector interpolation instead.
    """

    dir: np.ndarray
    fa: np.ndarray
    fa_threshold: float = 0.2


@dataclass(frozen=True)
class Anatomy:
    """A labelled tongue volume (docs/design/frame-and-units.md §4).

    labels: (I, J, K) uint8, bit-coded as App. B, indexed [i, j, k].
    fibres: fibre-file prefix (``gg``, ``tr``, …) -> FibreField (mm, mesh frame).
    attachments: site -> (n, 3) int voxel indices (i, j, k).
    meta: the contents of ``anatomy.toml``.
    fibre_image: fibre directions from imaging (``anatomy import --fibres``), or None.
    palate: the hard palate and upper incisors as a surface facing the tongue (mesh-frame mm), or None.
    """

    labels: np.ndarray
    spacing: float = 0.33
    fibres: dict[str, FibreField] = field(default_factory=dict)
    attachments: dict[str, np.ndarray] = field(default_factory=dict)
    meta: dict[str, Any] = field(default_factory=dict)
    fibre_image: FibreImage | None = None
    palate: Surface | None = None

    @property
    def shape(self) -> tuple[int, int, int]:
        return tuple(self.labels.shape)  # type: ignore[return-value]


@dataclass(frozen=True)
class Surface:
    """A triangulated surface (the palate of issue 31): vertices (n, 3) mm (mesh frame), faces (m, 3) 0-based vertex ids."""

    vertices: np.ndarray
    faces: np.ndarray

    @property
    def normals(self) -> np.ndarray:
        """(m, 3) unit normals by the right-hand rule of each face's vertex order."""
        v = self.vertices[self.faces]
        n = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
        return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)

    @property
    def centroids(self) -> np.ndarray:
        return self.vertices[self.faces].mean(axis=1)


@dataclass(frozen=True)
class Mesh:
    """A linear tetrahedral mesh in the mesh frame (mm).

    points: (n_nodes, 3) float64. tets: (n_el, 4) int64, 0-based, positively oriented (FEBio order).
    node_sets / element_sets: name -> 0-based index arrays.
    """

    points: np.ndarray
    tets: np.ndarray
    node_sets: dict[str, np.ndarray] = field(default_factory=dict)
    element_sets: dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def n_nodes(self) -> int:
        return int(self.points.shape[0])

    @property
    def n_el(self) -> int:
        return int(self.tets.shape[0])

    @cached_property
    def signed_volumes(self) -> np.ndarray:
        """(n_el,) signed volumes, positive for FEBio's node order."""
        p = self.points[self.tets]
        a, b, c = p[:, 1] - p[:, 0], p[:, 2] - p[:, 0], p[:, 3] - p[:, 0]
        return np.einsum("ij,ij->i", np.cross(a, b), c) / 6.0

    @cached_property
    def centroids(self) -> np.ndarray:
        """(n_el, 3) element centres (mean of the 4 nodes)."""
        return self.points[self.tets].mean(axis=1)

    def with_sets(self, node_sets=None, element_sets=None) -> Mesh:
        """A copy with extra named sets merged in."""
        return replace(
            self,
            node_sets={**self.node_sets, **(node_sets or {})},
            element_sets={**self.element_sets, **(element_sets or {})},
        )
