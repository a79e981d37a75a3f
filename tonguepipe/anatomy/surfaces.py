"""Bone surfaces (STL, OBJ, any mesh trimesh reads) for ``anatomy import --bone NAME=FILE``: reader and
voxeliser. The surface's coordinates are RAS mm, or LPS when the file says so (3D Slicer writes
``SPACE=LPS`` into the header of the STL and OBJ files it exports, and LPS is its default since 4.11).

Voxelising: the surface is subdivided until no edge is longer than half a voxel, every vertex marks its
nearest grid voxel (the shell), and a closed surface is filled (scipy's binary_fill_holes). An open
surface stays a shell one voxel thick, which is what an attachment needs (muscle voxels beside bone).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from scipy import ndimage

from tonguepipe.errors import InputFileError
from tonguepipe.frame import nearest_voxel

from .image import LPS_TO_RAS


def surface_space(path: Path) -> str:
    """"LPS" when the first 200 bytes say SPACE=LPS (Slicer's marker), else "RAS"."""
    with open(path, "rb") as fh:
        head = fh.read(200).upper()
    return "LPS" if b"SPACE=LPS" in head else "RAS"


def read_surface(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """(vertices (n, 3) RAS mm, faces (m, 3)) of a triangle surface; InputFileError if unreadable."""
    import trimesh

    if not path.is_file():
        raise InputFileError(f"{path}: bone surface not found")
    try:
        mesh = trimesh.load(str(path), force="mesh", process=False)
    except Exception as exc:  # trimesh raises several types on a bad file
        raise InputFileError(f"{path}: not a readable surface ({exc})") from None
    v, f = np.asarray(mesh.vertices, float), np.asarray(mesh.faces, np.int64)
    if len(f) == 0 or not np.isfinite(v).all():
        raise InputFileError(f"{path}: no triangles, or NaN coordinates")
    if surface_space(path) == "LPS":
        v = v @ LPS_TO_RAS.T
    return v, f


def voxelise_bone(path: Path, grid) -> np.ndarray:
    """(I, J, K) bool: the grid voxels of the bone surface in ``path`` (``grid``: an importing.Grid)."""
    from trimesh import remesh

    v, f = read_surface(path)
    mesh_v = v @ grid.mesh_from_ras[:3, :3].T + grid.mesh_from_ras[:3, 3]
    mesh_v, f = remesh.subdivide_to_size(mesh_v, f, max_edge=grid.spacing / 2, max_iter=20)
    ijk = nearest_voxel(mesh_v, shape=grid.shape, spacing=grid.spacing)
    inside = ((ijk >= 0) & (ijk < np.asarray(grid.shape))).all(axis=1)
    if not inside.any():
        raise InputFileError(f"{path}: the bone surface lies outside the label map's volume")
    mask = np.zeros(grid.shape, bool)
    mask[tuple(ijk[inside].T)] = True
    return ndimage.binary_fill_holes(mask)
