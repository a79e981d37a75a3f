"""FEBio's vector and axes valuators of material properties (``fiber``, ``mat_axis``), evaluated on points.

Vectors (FECore/FEConstValueVec3.cpp; a law uses ``a0 = Q · unit(fiber(mp))``):
* ``vector`` <vector>: a constant vector (local coordinates);
* ``local`` <local>n1,n2</local>: the unit vector from the element's local node n1 to n2 (reference
  coordinates; 0,0 means 1,2);
* ``angles`` <theta>, <phi> (degrees): (cos θ sin φ, sin θ sin φ, cos φ); default θ = 0, φ = 90 (x);
* ``spherical`` <center>, <vector>: the vector rotated by the quaternion that turns e1 onto the unit radius
  from the centre to the point (FEBio's quatd(e1, a));
* ``cylindrical`` <center>, <axis>, <vector>: the vector turned by quatd(e1', b), b the unit radius from the
  axis to the point and e1' the x axis turned by quatd(e3, axis);
* ``user`` / ``map``: the domain's ``fiber`` ElementData.
Axes (FECore/FEMat3dValuator.cpp, FEMat3dSphericalAngleMap.cpp; columns e1, e2, e3):
* ``vector`` <a>, <d>: e1 = a, e3 = a×d, e2 = e3×e1 (a and d made unit first; d replaced when |a·d| > 0.999);
* ``angles`` <theta>, <phi>: e1 as the vector above, e2 = (−sin θ, cos θ, 0), e3 = (−cos θ cos φ,
  −sin θ cos φ, sin φ);
* ``local`` <local>n1,n2,n3</local>: e1 along n1→n2, e3 = e1×(n1→n3), e2 = e3×e1 (0,0,0 means 1,2,4);
* ``const`` <const>: the nine numbers row by row, as given (not checked to be a rotation, as FEBio);
* ``map`` <map>: the identity, as FEBio 4.11 computes it: its FEMappedValueMat3d never looks the named map up
  (the class has no Init), so the axes stay the identity whatever the ElementData (tests/data/febio/features/
  mat_axis_map: FEBio's result equals the deck's without mat_axis). Per-element axes that FEBio does apply
  come from ``<ElementData type="mat_axis">`` (feb/meshdata.py);
* ``spherical`` <center>, <vector>: e1 = the vector turned by quatd(e1, unit radius from the centre), then
  e3 = e1 × d, e2 = e3 × e1 with d = e2 (e3 when |e1·e2| > 0.99);
* ``cylindrical`` <center>, <axis>, <vector>: q = quatd(e1, b), b the unit radius from the axis; e1 = q(vector),
  d = q(e2) (q(e3) when |d·e1| > 0.99), e3 = unit(e1 × d), e2 = e3 × e1;
* ``polar`` <center>, <axis>, <vector1>, <vector2>, <radius1>, <radius2>: as cylindrical, with the vector
  turned from vector1 towards vector2 by FEBio's slerp at w = (R − R1)/(R2 − R1), R the distance to the axis.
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
        if k == "cylindrical":
            a = _unit(_unit(_vec(self.node, "axis", (0.0, 0.0, 1.0))))      # Init's unit, then the call's
            p = mp.X0 - _vec(self.node, "center", (0.0, 0.0, 0.0))
            b = _unit(p - a * _dot(np.broadcast_to(a, p.shape), p)[:, None])
            e1 = rotate(quat_between(np.array([0.0, 0.0, 1.0]), a), np.array([1.0, 0.0, 0.0]))
            r = _unit(_unit(np.broadcast_to(_vec(self.node, "vector", (1.0, 0.0, 0.0)), b.shape)))
            return rotate(quat_between(np.broadcast_to(e1, b.shape), b), r)
        if k in ("user", "map"):
            if mp.fibre is None:
                raise ValueError(f"fiber type {k!r} needs fiber ElementData on the domain")
            return mp.fibre
        raise ValueError(f"unsupported fiber type {k!r}")


def rotate_e1_onto(a: np.ndarray, v: np.ndarray) -> np.ndarray:
    """v rotated by FEBio's quatd(e1, a) (the rotation taking e1 onto the unit vector a), per point."""
    return rotate(quat_between(np.broadcast_to([1.0, 0.0, 0.0], a.shape), a), v)


def _dot(a, b):
    """FEBio's vec3d a*b, summed in its order (x, y, z)."""
    return a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1] + a[..., 2] * b[..., 2]


def quat_between(v1: np.ndarray, v2: np.ndarray) -> tuple:
    """FEBio's quatd(v1, v2) per point: (w, x, y, z), each (N,)."""
    n = _unit(np.cross(v1, v2))
    d = _dot(v1, v2)
    with np.errstate(invalid="ignore"):     # |d| a rounding above 1: NaN, as FEBio's sqrt gives
        sina = np.sqrt((1.0 - d) * 0.5)
        w = np.sqrt((1.0 + d) * 0.5)
    return w, n[..., 0] * sina, n[..., 1] * sina, n[..., 2] * sina


def rotate(q: tuple, v: np.ndarray) -> np.ndarray:
    """FEBio's quatd::RotateVector per point (v unchanged where w = 0 or the axis part is zero)."""
    w, x, y, z = (np.broadcast_to(c, v.shape[:-1]) for c in q)
    vx, vy, vz = v[..., 0], v[..., 1], v[..., 2]
    qw = vx * x + vy * y + vz * z
    qx = vx * w - vy * z + vz * y
    qy = vy * w - vz * x + vx * z
    qz = vz * w - vx * y + vy * x
    out = np.stack([w * qx + x * qw + y * qz - z * qy,
                    w * qy + y * qw + z * qx - x * qz,
                    w * qz + z * qw + x * qy - y * qx], axis=-1)
    skip = (w == 0) | ((x == 0) & (y == 0) & (z == 0))
    return np.where(skip[..., None], v, out)


def slerp(q1: tuple, q2: tuple, t: np.ndarray) -> tuple:
    """FEBio's quatd::slerp of two constant quaternions at parameters t (N,): the spherical blend, or the
    normalised linear one when their dot product is at least 0.95f."""
    dot = q1[1] * q2[1] + q1[2] * q2[2] + q1[3] * q2[3] + q1[0] * q2[0]
    q3 = q2
    if dot < 0:
        dot, q3 = -dot, tuple(-c for c in q2)
    if dot < float(np.float32(0.95)):
        ang = np.arccos(dot)
        s1, s2, sa = np.sin(ang * (1 - t)), np.sin(ang * t), np.sin(ang)
        return tuple((a * s1 + b * s2) / sa for a, b in zip(q1, q3, strict=True))
    q = [a * (1.0 - t) + b * t for a, b in zip(q1, q3, strict=True)]
    N = np.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
    ok = N != 0
    out = [np.where(ok, c / np.where(ok, N, 1.0), c) for c in q]
    out[0] = np.where(ok, out[0], 1.0)
    return tuple(out)


def _vec(node, name, default) -> np.ndarray:
    return np.asarray(_param(node, name, default), dtype=float)


def _frame(e1: np.ndarray, d: np.ndarray) -> np.ndarray:
    """FEBio's cylindrical/polar frame: e3 = unit(e1 × d), e2 = e3 × e1, columns e1, e2, e3."""
    e3 = _unit(np.cross(e1, d))
    return _axes(e1, np.cross(e3, e1), e3)


def _radial(node, mp):
    """The unit vector from the axis to each point, b = (p − c) − a (a·(p − c)), and its length (FEBio's
    b.unit()), with the axis a made unit as FEBio's Init does."""
    a = _unit(_vec(node, "axis", (0.0, 0.0, 1.0)))
    pc = mp.X0 - _vec(node, "center", (0.0, 0.0, 0.0))
    b = pc - a * _dot(np.broadcast_to(a, pc.shape), pc)[:, None]
    return _unit(b), np.linalg.norm(b, axis=-1)


def _turned_frame(q, v) -> np.ndarray:
    """The frame of a rotated vector v: d = q(e2), or q(e3) when |d·v| > 0.99 (FEBio's cylindrical and
    polar maps)."""
    shape = v.shape
    d = rotate(q, np.broadcast_to([0.0, 1.0, 0.0], shape).copy())
    d2 = rotate(q, np.broadcast_to([0.0, 0.0, 1.0], shape).copy())
    d = np.where((np.abs(_dot(d, v)) > 0.99)[:, None], d2, d)
    return _frame(v, d)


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
        elif self.kind == "const":
            self.Q = np.asarray(_param(node, "const", (0.0,) * 9), dtype=float).reshape(3, 3)
        elif self.kind == "map":
            self.Q = np.eye(3)
        elif self.kind not in POINT_KINDS and self.kind != "local":   # local: per element, in __call__
            raise ValueError(f"unsupported mat_axis type {self.kind!r}")

    def __call__(self, mp) -> np.ndarray:
        if self.kind in POINT_KINDS:
            return getattr(self, "_" + self.kind)(mp)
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

    def _spherical(self, mp) -> np.ndarray:
        e1 = np.broadcast_to([1.0, 0.0, 0.0], mp.X0.shape)
        a = _unit(mp.X0 - _vec(self.node, "center", (0.0, 0.0, 0.0)))
        v = _unit(np.broadcast_to(_vec(self.node, "vector", (1.0, 0.0, 0.0)), a.shape))
        a = rotate(quat_between(e1, a), v)
        d = np.broadcast_to([0.0, 1.0, 0.0], a.shape).copy()
        d[np.abs(a[:, 1]) > 0.99] = [0.0, 0.0, 1.0]
        c = np.cross(a, d)
        b = np.cross(c, a)
        return _axes(_unit(a), _unit(b), _unit(c))

    def _cylindrical(self, mp) -> np.ndarray:
        b, _ = _radial(self.node, mp)
        q = quat_between(np.broadcast_to([1.0, 0.0, 0.0], b.shape), b)
        r = _unit(_unit(np.broadcast_to(_vec(self.node, "vector", (1.0, 0.0, 0.0)), b.shape)))  # Init, then use
        return _turned_frame(q, rotate(q, r))

    def _polar(self, mp) -> np.ndarray:
        b, R = _radial(self.node, mp)
        R0, R1 = float(_param(self.node, "radius1", 0.0)), float(_param(self.node, "radius2", 1.0))
        if R1 == R0:
            R1 += 1
        w = (R - R0) / (R1 - R0)
        v0 = _unit(_vec(self.node, "vector1", (1.0, 0.0, 0.0)))
        v1 = _unit(_vec(self.node, "vector2", (1.0, 0.0, 0.0)))
        Q1 = tuple(float(c[0]) for c in quat_between(v0[None], v1[None]))
        Qw = slerp((1.0, 0.0, 0.0, 0.0), Q1, w)         # from quatd(0, e3): the identity
        v = rotate(Qw, np.broadcast_to(v0, b.shape).copy())
        q = quat_between(np.broadcast_to([1.0, 0.0, 0.0], b.shape), b)
        return _turned_frame(q, rotate(q, v))


#: the mat_axis kinds evaluated per point (the others are one Q for every point, or "local")
POINT_KINDS = ("spherical", "cylindrical", "polar")
