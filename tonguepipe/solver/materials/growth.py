"""FEBio's ``kinematic growth`` (FEKinematicGrowth, FEGrowthTensor.cpp): the ``elastic`` law evaluated at the
elastic part F_e = F F_g⁻¹ of F, its Cauchy stress and tangent taken as they are (FEBio neither pushes them
forward nor scales them by det F_g). With n0 = Q · unit(fiber) (default x) and the multipliers at the time of
the evaluation (they may carry load curves):
* ``volume growth`` F_g = g I;
* ``area growth`` g_iso = √g, g_ani = 2 − g_iso;  * ``fiber growth`` g_iso = 1, g_ani = g;
* ``general growth`` g_iso = ``iso``, g_ani = ``ani``;
F_g = g_iso I + (g_ani − 1) n0⊗n0, and FEBio's closed-form inverses (the general one as FEBio writes it).
"""

from __future__ import annotations

import numpy as np

from .base import Law


class KinematicGrowth(Law):
    consistent_tangent = False

    def __init__(self, node, build):
        super().__init__(node, build)
        self.base = build.law(node.props["elastic"][0])
        if self.base.uncoupled:
            raise ValueError("the elastic material of kinematic growth must not be uncoupled")
        self.growth = node.props["growth"][0]
        fib = self.growth.props.get("fiber")
        self.fiber = build.valuator(fib[0], "fiber") if fib else None

    def children(self):
        return [self.base]

    def _g(self, name, mp, default):
        p = self.growth.params.get(name)
        if p is None:
            return default
        v, lc = p
        return float(v) if lc is None else float(v) * self._curve(lc, mp.t)

    def elastic_F(self, mp) -> np.ndarray:
        kind = self.growth.type
        if self.fiber is None:
            n0 = np.broadcast_to([1.0, 0.0, 0.0], (mp.n, 3))
        else:
            f = self.fiber(mp)
            n0 = f / np.linalg.norm(f, axis=1, keepdims=True)
        n0 = np.einsum("nij,nj->ni", self.local_axes(mp), n0)
        NN = np.einsum("ni,nj->nij", n0, n0)
        I = np.eye(3)
        if kind == "volume growth":
            Fgi = np.broadcast_to(I / self._g("multiplier", mp, 1.0), (mp.n, 3, 3))
        elif kind == "general growth":
            gi, ga = self._g("iso", mp, 1.0), self._g("ani", mp, 1.0)
            den = gi + ga - 1
            da = (ga - 1) / gi
            Fgi = I * ((1 + da) / den) - NN * (da / den)
        else:
            g = self._g("multiplier", mp, 1.0)
            gi, ga = (np.sqrt(g), 2 - np.sqrt(g)) if kind == "area growth" else (1.0, g)
            Fgi = I * (1.0 / gi) - NN * ((ga - 1) / gi / (gi + ga - 1))
        return mp.F @ Fgi

    def stress_tangent(self, mp, want_c=True):
        Fe = self.elastic_F(mp)
        return self.base.stress_tangent(mp.derive(F=Fe), want_c)
