"""Synthetic studies for the analysis tests: a hand-made tet box and displacements of known structure.

Displacements are a sum of ``n_modes`` smooth mode fields driven linearly (plus an optional small
quadratic term) by the activations, so the postures' rank and the regressions' answers are known.
"""

from __future__ import annotations

import itertools

import numpy as np

from tonguepipe.store import write_results

CONTROLS4 = ["GG", "HG", "TV", "SL"]


def box_mesh(nx: int = 6, ny: int = 8, nz: int = 5, size=(20.0, 30.0, 15.0)) -> tuple[np.ndarray, np.ndarray]:
    """A box of nx·ny·nz cubes, each split into 6 positively oriented tets (Kuhn). -> points (mm), tets."""
    xs, ys, zs = (np.linspace(0, s, n + 1) for s, n in zip(size, (nx, ny, nz), strict=True))
    X, Y, Z = np.meshgrid(xs, ys, zs, indexing="ij")
    points = np.column_stack([X.ravel(), Y.ravel(), Z.ravel()])

    def nid(i, j, k):
        return (i * (ny + 1) + j) * (nz + 1) + k

    corners = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0), (0, 0, 1), (1, 0, 1), (0, 1, 1), (1, 1, 1)]
    paths = [(1, 3, 7), (1, 5, 7), (2, 3, 7), (2, 6, 7), (4, 5, 7), (4, 6, 7)]
    tets = []
    for i, j, k in itertools.product(range(nx), range(ny), range(nz)):
        c = [nid(i + a, j + b, k + d) for a, b, d in corners]
        for p in paths:
            tets.append([c[0], c[p[0]], c[p[1]], c[p[2]]])
    tets = np.array(tets, dtype=np.int64)
    p = points[tets]
    vol = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0])
    tets[vol < 0] = tets[vol < 0][:, [0, 2, 1, 3]]
    return points, tets


def mode_fields(points: np.ndarray, n_modes: int, seed: int = 0) -> np.ndarray:
    """(n_modes, n_nodes, 3) smooth displacement fields (mm per MPa), random but deterministic."""
    rng = np.random.default_rng(seed)
    c = (points - points.mean(axis=0)) / np.ptp(points, axis=0)
    out = np.empty((n_modes, points.shape[0], 3))
    for m in range(n_modes):
        w = rng.normal(size=(3, 3)) * 2.0
        ph = rng.uniform(0, np.pi, size=3)
        out[m] = 10.0 * np.sin(c @ w + ph) * rng.uniform(0.3, 1.0)
    return out


def factorial(levels, n_controls: int) -> np.ndarray:
    """Every combination of ``levels`` except the rest posture (all zero): D1/D2 style designs."""
    grid = np.array(list(itertools.product(levels, repeat=n_controls)), dtype=float)
    return grid[np.abs(grid).sum(axis=1) > 0]


def displacements(A: np.ndarray, modes: np.ndarray, quad: float = 0.0) -> np.ndarray:
    """(n_runs, n_nodes, 3) = A @ modes[:n_controls] (+ quad · (A²) @ modes[n_controls:2n_controls])."""
    n_c = A.shape[1]
    u = np.tensordot(A, modes[:n_c], axes=(1, 0))
    if quad:
        u += quad * np.tensordot(A**2, modes[n_c : 2 * n_c], axes=(1, 0))
    return u


def make_study(folder, A: np.ndarray, points, tets, modes, *, controls=CONTROLS4, quad: float = 0.0,
               status=None, name=None, mesh_hash="meshA", noise: float = 1e-3, seed: int = 0) -> str:
    """Write ``folder/results.h5`` for activations A (plus ``noise`` mm of Gaussian noise); returns the folder."""
    from pathlib import Path

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    u = displacements(A, modes, quad)
    # The noise is a function of the activation pattern, so a run shared by two studies (D1 ⊂ D2) has
    # the same posture in both, as a deterministic solver gives.
    import zlib

    for i, a in enumerate(A):
        key = zlib.crc32(np.round(a, 9).tobytes()) + seed
        u[i] += noise * np.random.default_rng(key).normal(size=u.shape[1:])
    if status is not None:
        u = u.copy()
        u[np.asarray(status) != "ok"] = np.nan
    write_results(folder / "results.h5", study=name or folder.name, controls=controls,
                  run_id=[f"r{i:04d}" for i in range(A.shape[0])], activations=A, points=points, tets=tets,
                  displacements=u, status=status, mesh_hash=mesh_hash, design="synthetic", scheme="symmetric")
    return str(folder)


def test_box_mesh_is_positively_oriented_and_closed():
    from tonguepipe.mesh.surface import boundary_faces, enclosed_volume

    points, tets = box_mesh(2, 3, 2)
    p = points[tets]
    vol = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0]) / 6
    assert np.all(vol > 0)
    assert np.isclose(vol.sum(), 20 * 30 * 15)
    assert np.isclose(enclosed_volume(points, boundary_faces(tets)), 20 * 30 * 15)
