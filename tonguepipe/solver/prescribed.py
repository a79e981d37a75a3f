"""FEBio's boundary conditions that prescribe all three displacements of a node set by a vector per node
(FEPrescribedNodeSet / FEPrescribedSurface subclasses of FEBioMech 4.11), as the motions the time stepper
asks for: ``motion(curve, t)`` is the (n, 3) displacement of the BC's nodes at time t, FEBio's
GetNodalValues. The deck reader turns each into three ``fe_model.PrescribedBC`` (one per dof) that share it.

* ``prescribed deformation`` (FEBCPrescribedDeformation): u = (F X − X) s, s = ``scale`` × lc(t);
* ``normal displacement`` (FEPrescribedNormalDisplacement): u = n s, n the node's unit normal on the
  surface (``surface_hint`` 0: the sum over its facets of (X₊ − X) × (X₋ − X), X₊ and X₋ the facet's next
  and previous nodes; 1: the unit vector −X);
* ``rigid deformation`` (FEBCRigidDeformation): x = Q(θ(t)) (X − r₀) + r(t), u = x − X, r = ``pos`` × its lc,
  θ = ``rot`` × its lc (a rotation vector, FEBio's quatd(v)) and r₀ the position at the step's start.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def _value(v, lc, curve, t):
    return v if lc is None else v * curve(lc, t)


@dataclass
class Deformation:
    X: np.ndarray            # (n, 3) reference positions of the nodes
    F: np.ndarray            # (3, 3)
    scale: float = 1.0
    lc: int | None = None

    def __call__(self, curve, t: float) -> np.ndarray:
        X, F = self.X, self.F
        x = np.stack([F[i, 0] * X[:, 0] + F[i, 1] * X[:, 1] + F[i, 2] * X[:, 2] for i in range(3)], axis=1)
        return (x - X) * _value(self.scale, self.lc, curve, t)


@dataclass
class NormalDisplacement:
    normals: np.ndarray      # (n, 3) unit node normals
    scale: float = 0.0
    lc: int | None = None

    def __call__(self, curve, t: float) -> np.ndarray:
        return self.normals * _value(self.scale, self.lc, curve, t)


def node_normals(X: np.ndarray, facets: list[np.ndarray], nodes: np.ndarray) -> np.ndarray:
    """FEPrescribedNormalDisplacement::Activate with surface_hint 0: each node's sum, facet by facet, of
    (X₊ − X) × (X₋ − X) over the tri3/quad4 facets (0-based node rows) it is on, made unit."""
    row = {int(n): i for i, n in enumerate(nodes)}
    out = np.zeros((len(nodes), 3))
    for f in facets:
        nn = len(f)
        for k in range(nn):
            r0, rp, rm = X[f[k]], X[f[(k + 1) % nn]], X[f[(k + nn - 1) % nn]]
            out[row[int(f[k])]] += np.cross(rp - r0, rm - r0)
    return unit_rows(out)


def unit_rows(v: np.ndarray) -> np.ndarray:
    n = np.sqrt(v[:, 0] * v[:, 0] + v[:, 1] * v[:, 1] + v[:, 2] * v[:, 2])[:, None]
    return np.where(n != 0, v / np.where(n == 0, 1.0, n), v)


def rotate_by_vector(theta: np.ndarray, v: np.ndarray) -> np.ndarray:
    """FEBio's quatd(θ) * v: the rotation by |θ| about θ/|θ| (no rotation for θ = 0), per row of v."""
    a = float(np.sqrt(theta[0] * theta[0] + theta[1] * theta[1] + theta[2] * theta[2]))
    k = theta / a if a != 0 else theta
    w, s = np.cos(a * 0.5), np.sin(a * 0.5)
    x, y, z = k * s
    vx, vy, vz = v[:, 0], v[:, 1], v[:, 2]
    qw = vx * x + vy * y + vz * z
    qx = vx * w - vy * z + vz * y
    qy = vy * w - vz * x + vx * z
    qz = vz * w - vx * y + vy * x
    return np.stack([w * qx + x * qw + y * qz - z * qy,
                     w * qy + y * qw + z * qx - x * qz,
                     w * qz + z * qw + x * qy - y * qx], axis=1)


@dataclass
class RigidDeformation:
    X: np.ndarray            # (n, 3)
    pos: np.ndarray          # (3,) r, × pos_lc
    rot: np.ndarray          # (3,) θ, × rot_lc
    pos_lc: int | None = None
    rot_lc: int | None = None
    r0: np.ndarray | None = None     # r at the step's start (set when the step starts: FEBio's Activate)

    def position(self, curve, t: float) -> np.ndarray:
        return _value(self.pos, self.pos_lc, curve, t)

    def __call__(self, curve, t: float) -> np.ndarray:
        r0 = self.pos if self.r0 is None else self.r0
        theta = _value(self.rot, self.rot_lc, curve, t)
        return rotate_by_vector(theta, self.X - r0) + self.position(curve, t) - self.X
