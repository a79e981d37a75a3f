"""Bone surfaces (STL, OBJ, any mesh trimesh reads) for ``anatomy import --bone NAME=FILE``: reader and
voxeliser. The surface's coordinates are RAS mm, or LPS when the file says so (3D Slicer writes
``SPACE=LPS`` into the header of the STL and OBJ files it exports, and LPS is its default since 4.11).

Voxelising: the surface is subdivided until no edge is longer than half a voxel, every vertex marks its
nearest grid voxel (the shell), and a closed surface is filled (scipy's binary_fill_holes). A shell voxel
of a closed surface is kept only when its centre lies inside (behind the outward normal of the nearest
vertex), so the bone is the voxels whose centres it holds, as a label map's would be. An open surface
stays a shell one voxel thick, which is what an attachment needs (muscle voxels beside bone).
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


def load_triangles(path: Path, what: str) -> tuple[np.ndarray, np.ndarray]:
    """(vertices (n, 3) as the file has them, faces (m, 3)) of a surface file trimesh reads (STL, OBJ, ...);
    InputFileError "``what`` not found" or "not a readable surface". The bone and palate readers' one loader."""
    import trimesh

    if not path.is_file():
        raise InputFileError(f"{path}: {what} not found")
    try:
        mesh = trimesh.load(str(path), force="mesh", process=True)  # merges STL's per-face vertices
    except Exception as exc:  # trimesh raises several types on a bad file
        raise InputFileError(f"{path}: not a readable surface ({exc})") from None
    # an empty file can load as a mesh without vertex or face arrays: read it as no triangles
    return (np.asarray(getattr(mesh, "vertices", np.zeros((0, 3))), float),
            np.asarray(getattr(mesh, "faces", np.zeros((0, 3))), np.int64))


def read_surface(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """(vertices (n, 3) RAS mm, faces (m, 3)) of a triangle surface; InputFileError if unreadable."""
    v, f = load_triangles(path, "bone surface")
    if len(f) == 0 or not np.isfinite(v).all():
        raise InputFileError(f"{path}: no triangles, or NaN coordinates")
    if surface_space(path) == "LPS":
        v = v @ LPS_TO_RAS.T
    return v, f


def voxelise_bone(path: Path, grid) -> np.ndarray:
    """(I, J, K) bool: the grid voxels of the bone surface in ``path`` (``grid``: an importing.Grid)."""
    import trimesh
    from scipy.spatial import cKDTree
    from trimesh import remesh

    from tonguepipe.frame import voxel_to_mm

    v, f = read_surface(path)
    mesh_v = v @ grid.mesh_from_ras[:3, :3].T + grid.mesh_from_ras[:3, 3]
    closed = trimesh.Trimesh(mesh_v, f, process=False).is_watertight
    mesh_v, f = remesh.subdivide_to_size(mesh_v, f, max_edge=grid.spacing / 2, max_iter=20)
    ijk = nearest_voxel(mesh_v, shape=grid.shape, spacing=grid.spacing)
    inside = ((ijk >= 0) & (ijk < np.asarray(grid.shape))).all(axis=1)
    if not inside.any():
        raise InputFileError(f"{path}: the bone surface lies outside the label map's volume")
    shell = np.zeros(grid.shape, bool)
    shell[tuple(ijk[inside].T)] = True
    if not closed:
        return shell
    surface = trimesh.Trimesh(mesh_v, f, process=True)  # one vertex per point again, for the normals
    mesh_v = np.asarray(surface.vertices)
    normals = np.asarray(surface.vertex_normals) * (1.0 if surface.volume >= 0 else -1.0)  # outward
    filled = ndimage.binary_fill_holes(shell)
    cells = np.argwhere(shell)
    centres = voxel_to_mm(cells, shape=grid.shape, spacing=grid.spacing)
    _, near = cKDTree(mesh_v).query(centres)
    outside = np.einsum("ij,ij->i", centres - mesh_v[near], normals[near]) > 0
    filled[tuple(cells[outside].T)] = False
    return filled
