"""FEBio's ``fiber neo-Hookean`` (FEFiberEFDNeoHookean, coupled): neo-Hookean (E, v) plus an active stress over
FEBio's 320 directions of the unit sphere (``geodesic.py``): for each n_r = (cos θ sin φ, sin θ sin φ, cos φ),
n0 = Q n_r (Q of mat_axis), n = F n0 and a_t = a_c √((a1 n_r1)² + (a2 n_r2)² + (a3 n_r3)²), σ += a_t n⊗n (FEBio
sums without the rule's weights and without 1/J: reproduced). The tangent is neo-Hookean's (no active term).
"""

from __future__ import annotations

import math

import numpy as np

from . import geodesic
from .base import Law
from .tensors import I3, I4, IxI, scal, scal4

_NR = np.array([[math.cos(t) * math.sin(p), math.sin(t) * math.sin(p), math.cos(p)]
                for t, p in zip(geodesic.THETAL, geodesic.PHIL, strict=True)])


class FiberNeoHookean(Law):
    def _lame(self):
        E, v = self.param("E"), self.param("v")
        return v * E / ((1 + v) * (1 - 2 * v)), 0.5 * E / (1 + v)

    def stress_tangent(self, mp, want_c=True):
        lam, mu = self._lame()
        F, J = mp.F, mp.J
        lnJ = np.log(J)
        b = F @ np.swapaxes(F, -1, -2)
        s = ((b - I3) * mu + I3 * scal(lam * lnJ)) * scal(1.0 / J)
        ac = self.value("active_contraction", mp)
        if ac:
            a = [float(x) for x in self.node.params.get("a", ((0.0, 0.0, 0.0), None))[0]]
            at = ac * np.sqrt((a[0] * _NR[:, 0]) ** 2 + (a[1] * _NR[:, 1]) ** 2 + (a[2] * _NR[:, 2]) ** 2)
            n0 = np.einsum("pij,kj->pki", self.local_axes(mp), _NR)         # (points, directions, 3)
            nt = np.einsum("pij,pkj->pki", F, n0)
            s = s + np.einsum("k,pki,pkj->pij", at, nt, nt)
        if not want_c:
            return s, None
        lam1 = lam / J
        mu1 = (mu - lam * lnJ) / J
        return s, IxI * scal4(lam1) + I4 * scal4(2.0 * mu1)

    def energy(self, mp):
        if self.value("active_contraction", mp):
            raise NotImplementedError("fiber neo-Hookean: the active stress has no strain energy")
        lam, mu = self._lame()
        lnJ = np.log(mp.J)
        I1 = np.einsum("nij,nij->n", mp.F, mp.F)
        return mu * ((I1 - 3) / 2.0 - lnJ) + lam * lnJ * lnJ / 2.0
