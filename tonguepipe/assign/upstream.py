"""The calls this stage makes into the anatomy and mesh stages (docs/INTERFACES.md §1–2), in one place.

``consolidate`` and ``interpolate`` are the anatomy stage's (docs/design/frame-and-units.md §4 precedence and fibre interpolation);
``read_anatomy`` and ``read_mesh`` its and the mesh stage's readers. ``mesh_base`` / ``mesh_files`` name
the App. A.2 files of a mesh argument (for the model's mesh hash and the fragments' base name).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from tonguepipe.model import Anatomy, FibreField, Mesh


def consolidate(labels: np.ndarray) -> np.ndarray:
    """(I, J, K) bit-coded labels -> (I, J, K) uint8 consolidated grid 0–8 (docs/design/frame-and-units.md §4 precedence)."""
    from tonguepipe.anatomy.formats import consolidate as real

    return real(labels)


def interpolate(field: FibreField, points_mm: np.ndarray) -> np.ndarray:
    """Unit fibre directions (n, 3) at ``points_mm`` (n, 3) from one muscle's control vectors (docs/design/frame-and-units.md §5)."""
    from tonguepipe.anatomy.fibres import interpolate as real

    return real(field, points_mm)


def interpolate_image(image, grid: np.ndarray, codes: np.ndarray, points_mm: np.ndarray, spacing: float):
    """Directions (n, 3) and FA (n,) at ``points_mm`` from an anatomy's fibre image, each within its code's voxels."""
    from tonguepipe.anatomy.fibres import interpolate_image as real

    return real(image, grid, codes, points_mm, spacing)


def read_anatomy(folder: str | Path) -> Anatomy:
    """The anatomy folder of docs/design/frame-and-units.md §4."""
    from tonguepipe.anatomy.formats import read_anatomy as real

    return real(folder)


def read_mesh(base: str | Path) -> Mesh:
    """A mesh by base path, mesh folder, either App. A.2 file or a meshio file."""
    from tonguepipe.mesh.io import read_mesh as real

    return real(base)


def mesh_base(base: str | Path) -> Path | None:
    """The App. A.2 base path of a mesh argument (folder, base or either file); None for a meshio file."""
    from tonguepipe.mesh.io import resolve_base

    kind, path = resolve_base(base)
    return path if kind == "ascii" else None


def mesh_files(base: str | Path) -> tuple[Path | None, Path | None]:
    """The App. A.2 node and element files of a mesh argument (None, None for a meshio file)."""
    p = mesh_base(base)
    if p is None:
        return None, None
    return Path(f"{p}_node.ascii"), Path(f"{p}_element.ascii")


def boundary_faces(tets: np.ndarray) -> np.ndarray:
    """(n_faces, 3) outward boundary triangles of a tet mesh (0-based node ids)."""
    from tonguepipe.mesh.surface import boundary_faces as real

    return real(tets)


def check_palate(surface, tongue_mm: np.ndarray, name: str) -> None:
    """AnatomyError naming ``name`` unless the palate surface lies above the tongue and faces it."""
    from tonguepipe.anatomy.palate import check_palate as real

    real(surface, tongue_mm, name)


def closest_points(surface, points: np.ndarray):
    """(closest point (n, 3), distance (n,), face (n,)) on a palate surface of each of ``points``."""
    from tonguepipe.anatomy.palate import closest_points as real

    return real(surface, points)
