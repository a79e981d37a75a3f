"""FEBio's vector and axes valuators of material properties (``fiber``, ``mat_axis``), evaluated on points.

Vectors (FECore/FEConstValueVec3.cpp; a law uses ``a0 = Q · unit(fiber(mp))``):
* ``vector`` <vector>: a constant vector (local coordinates);
* ``local`` <local>n1,n2</local>: the unit vector from the element's local node n1 to n2 (reference
  coordinates; 0,0 means 1,2);
* ``angles`` <theta>, <phi> (degrees): (cos θ sin φ, sin θ sin φ, cos φ); default θ = 0, φ = 90 (x);
* ``spherical`` <center>, <vector>: the vector rotated by the quaternion that turns e1 onto the unit radius
  from the centre to the point (FEBio's quatd(e1, a));
* ``user`` / ``map``: the domain's ``fiber`` ElementData.
Axes (FECore/FEMat3dValuator.cpp, FEMat3dSphericalAngleMap.cpp; columns e1, e2, e3):
* ``vector`` <a>, <d>: e1 = a, e3 = a×d, e2 = e3×e1 (a and d made unit first; d replaced when |a·d| > 0.999);
* ``angles`` <theta>, <phi>: e1 as the vector above, e2 = (−sin θ, cos θ, 0), e3 = (−cos θ cos φ,
  −sin θ cos φ, sin φ);
* ``local`` <local>n1,n2,n3</local>: e1 along n1→n2, e3 = e1×(n1→n3), e2 = e3×e1 (0,0,0 means 1,2,4).
"""

from __future__ import annotations

import numpy as np


def _unit(v: np.ndarray) -> np.ndarray:
    """FEBio's vec3d::unit (a zero vector stays zero)."""
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.where(n != 0, v / np.where(n == 0, 1.0, n), v)


def _axes(a, b, c) -> np.ndarray:
    return np.stack([a, b, c], axis=-1)


def _param(node, name, default):
    p = node.params.get(name)
    return default if p is None else p[0]


class Vec3:
    def __init__(self, node):
        self.node = node
        self.kind = node.type

    def __call__(self, mp) -> np.ndarray:
        k = self.kind
        if k == "vector":
            v = np.asarray(_param(self.node, "vector", (1.0, 0.0, 0.0)), dtype=float)
            return np.broadcast_to(v, (mp.n, 3))
        if k == "local":
            n = [int(x) for x in _param(self.node, "local", (0, 0))]
            if n[0] <= 0 and n[1] <= 0:
                n = [1, 2]
            return _unit(mp.Xe[:, n[1] - 1] - mp.Xe[:, n[0] - 1])
        if k == "angles":
            the = float(_param(self.node, "theta", 0.0)) * np.pi / 180.0
            phi = float(_param(self.node, "phi", 90.0)) * np.pi / 180.0
            v = np.array([np.cos(the) * np.sin(phi), np.sin(the) * np.sin(phi), np.cos(phi)])
            return np.broadcast_to(v, (mp.n, 3))
        if k == "spherical":
            c = np.asarray(_param(self.node, "center", (0.0, 0.0, 0.0)), dtype=float)
            v = _unit(np.asarray(_param(self.node, "vector", (1.0, 0.0, 0.0)), dtype=float))
            a = _unit(mp.X0 - c)
            return rotate_e1_onto(a, np.broadcast_to(v, a.shape))
        if k in ("user", "map"):
            if mp.fibre is None:
                raise ValueError(f"fiber type {k!r} needs fiber ElementData on the domain")
            return mp.fibre
        raise ValueError(f"unsupported fiber type {k!r}")


def rotate_e1_onto(a: np.ndarray, v: np.ndarray) -> np.ndarray:
    """v rotated by FEBio's quatd(e1, a) (the rotation taking e1 onto the unit vector a), per point."""
    e1 = np.array([1.0, 0.0, 0.0])
    n = _unit(np.cross(np.broadcast_to(e1, a.shape), a))
    d = a[:, 0]
    sina = np.sqrt((1.0 - d) * 0.5)
    w = np.sqrt((1.0 + d) * 0.5)
    x, y, z = n[:, 0] * sina, n[:, 1] * sina, n[:, 2] * sina
    vx, vy, vz = v[:, 0], v[:, 1], v[:, 2]
    qw = vx * x + vy * y + vz * z
    qx = vx * w - vy * z + vz * y
    qy = vy * w - vz * x + vx * z
    qz = vz * w - vx * y + vy * x
    out = np.stack([w * qx + x * qw + y * qz - z * qy,
                    w * qy + y * qw + z * qx - x * qz,
                    w * qz + z * qw + x * qy - y * qx], axis=1)
    skip = (w == 0) | ((x == 0) & (y == 0) & (z == 0))
    return np.where(skip[:, None], v, out)


class Mat3:
    def __init__(self, node):
        self.node = node
        self.kind = node.type
        if self.kind == "vector":
            a = _unit(np.asarray(_param(node, "a", (1.0, 0.0, 0.0)), dtype=float))
            d = _unit(np.asarray(_param(node, "d", (0.0, 1.0, 0.0)), dtype=float))
            if abs(a @ d) > 0.999:
                d = np.array([1.0, 0.0, 0.0])
                if abs(a @ d) > 0.999:
                    d = np.array([0.0, 1.0, 0.0])
            c = np.cross(a, d)
            b = np.cross(c, a)
            self.Q = _axes(_unit(a), _unit(b), _unit(c))
        elif self.kind == "angles":
            the = float(_param(node, "theta", 0.0)) * np.pi / 180.0
            phi = float(_param(node, "phi", 90.0)) * np.pi / 180.0
            a = np.array([np.cos(the) * np.sin(phi), np.sin(the) * np.sin(phi), np.cos(phi)])
            b = np.array([-np.sin(the), np.cos(the), 0.0])
            c = np.array([-np.cos(the) * np.cos(phi), -np.sin(the) * np.cos(phi), np.sin(phi)])
            self.Q = _axes(a, b, c)
        elif self.kind != "local":
            raise ValueError(f"unsupported mat_axis type {self.kind!r}")

    def __call__(self, mp) -> np.ndarray:
        if self.kind != "local":
            return np.broadcast_to(self.Q, (mp.n, 3, 3))
        n = [int(x) for x in _param(self.node, "local", (0, 0, 0))]
        if n[0] <= 0 and n[1] <= 0 and n[2] <= 0:
            n = [1, 2, 4]
        if n[2] <= 0:
            n[2] = n[1]
        a = _unit(mp.Xe[:, n[1] - 1] - mp.Xe[:, n[0] - 1])
        if n[2] != n[1]:
            d = mp.Xe[:, n[2] - 1] - mp.Xe[:, n[0] - 1]
        else:
            d = np.broadcast_to([0.0, 1.0, 0.0], a.shape).copy()
            swap = np.abs(a[:, 1]) > 0.999     # |d·a| with d = e2
            d[swap] = [1.0, 0.0, 0.0]
        c = np.cross(a, d)
        b = np.cross(c, a)
        return _axes(a, _unit(b), _unit(c))
