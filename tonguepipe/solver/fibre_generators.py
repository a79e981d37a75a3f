"""FEBio's generated fibre fields (MeshData ``ElementData type="surface-to-surface vector"``).

FEBio 4.11's surface-to-surface vector generator (FECore, an element-data generator), restated:

1. On the nodes of the element set, solve the Laplace equation ∫ ∇N_a·∇N_b dV φ_b = 0 (reference
   configuration, the elements' own Gauss rules) with φ = 0 on the nodes of ``surface1`` and φ = 1 on the
   nodes of ``surface2`` (a node on both takes 1: surface2 is written last).
2. Per element (one value per element, not per integration point): g = Σ_q ∇φ(ξ_q) (unweighted sum over the
   Gauss points), normalised.
3. ``cross``: g ← unit(g × N) with N = unit(``normal``).
4. ``out_angle`` ≠ 0: rotate g by out_angle (degrees, right-handed) about unit(g × N).
5. ``in_angle`` ≠ 0: rotate g by in_angle about N.

The result is used as the material's ``fiber type="map"`` vector of that element, which FEBio normalises
(it is a unit vector already).
"""

from __future__ import annotations

import numpy as np
from scipy import sparse
from scipy.sparse.linalg import spsolve

from .elements import reference_gradients

__all__ = ["surface_to_surface_vectors", "laplace_between_surfaces"]


def _unit(v: np.ndarray) -> np.ndarray:
    """Row-wise v/|v| for (m, 3); zero rows stay zero (FEBio's vec3d::unit leaves a null vector alone)."""
    n = np.linalg.norm(v, axis=1, keepdims=True)
    return np.divide(v, n, out=np.zeros_like(v), where=n > 0)


def _rotate(v: np.ndarray, axis: np.ndarray, angle_deg: float) -> np.ndarray:
    """Rotate rows of v (m, 3) by angle_deg about the rows of axis (m, 3) or (3,), right-handed (Rodrigues);
    rows with a null axis are left unrotated (as FEBio's quaternion rotation does)."""
    k = _unit(np.broadcast_to(axis, v.shape).astype(float))
    th = np.deg2rad(angle_deg)
    kv = np.einsum("mi,mi->m", k, v)[:, None]
    return v * np.cos(th) + np.cross(k, v) * np.sin(th) + k * kv * (1.0 - np.cos(th))


def laplace_between_surfaces(X: np.ndarray, blocks: list[tuple[np.ndarray, str]], nodes0: np.ndarray,
                             nodes1: np.ndarray) -> tuple[np.ndarray, list[np.ndarray]]:
    """Harmonic field φ on the nodes of the element blocks, φ = 0 on nodes0 and 1 on nodes1.

    X (n, 3) reference coordinates; blocks: [(conn (m, nen) 0-based, elem_type)]; nodes0/nodes1: global node
    indices. Returns φ (n,) (zero off the element set) and, per block, the reference gradients G
    (m, ngp, nen, 3) it was computed with.
    """
    n = len(X)
    rows, cols, vals, grads = [], [], [], []
    for conn, etype in blocks:
        G, w0 = reference_gradients(X[conn], etype)
        grads.append(G)
        ke = np.einsum("mqai,mqbi,mq->mab", G, G, w0)
        nen = conn.shape[1]
        rows.append(np.repeat(conn, nen, axis=1).ravel())
        cols.append(np.tile(conn, (1, nen)).ravel())
        vals.append(ke.ravel())
    K = sparse.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n))
    in_set = np.zeros(n, dtype=bool)
    for conn, _ in blocks:
        in_set[conn.ravel()] = True
    phi = np.zeros(n)
    fixed = np.zeros(n, dtype=bool)
    fixed[nodes0] = True
    fixed[nodes1] = True
    phi[nodes0] = 0.0
    phi[nodes1] = 1.0          # surface2 is written after surface1
    fixed &= in_set
    free = np.flatnonzero(in_set & ~fixed)
    pres = np.flatnonzero(fixed)
    if len(free):
        rhs = -K[free][:, pres] @ phi[pres]
        phi[free] = spsolve(K[free][:, free].tocsc(), rhs)
    phi[~in_set] = 0.0
    return phi, grads


def surface_to_surface_vectors(X: np.ndarray, blocks: list[tuple[np.ndarray, str]], nodes1: np.ndarray,
                               nodes2: np.ndarray, normal=(0.0, 0.0, 1.0), cross: bool = False,
                               in_angle: float = 0.0, out_angle: float = 0.0) -> list[np.ndarray]:
    """FEBio's surface-to-surface vector per element: a list of (m, 3) unit vectors, one per block.

    X (n, 3) reference coordinates (mm); blocks [(conn (m, nen), elem_type)] in the element set's order;
    nodes1/nodes2 the global node indices of surface1/surface2; angles in degrees.
    """
    phi, grads = laplace_between_surfaces(X, blocks, nodes1, nodes2)
    N = np.asarray(normal, dtype=float)
    N = N / np.linalg.norm(N) if np.linalg.norm(N) > 0 else N
    out = []
    for (conn, _), G in zip(blocks, grads, strict=True):
        g = _unit(np.einsum("mqai,ma->mi", G, phi[conn]))     # Σ over Gauss points of ∇φ, then unit
        if cross:
            g = _unit(np.cross(g, N))
        if out_angle != 0:
            g = _rotate(g, np.cross(g, N), out_angle)
        if in_angle != 0:
            g = _rotate(g, N, in_angle)
        out.append(g)
    return out
