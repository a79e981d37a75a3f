"""FEBio's coupled ellipsoidal fibre distributions and the laws built on them (FEEllipsoidalFiberDistribution.cpp,
FEEFDNeoHookean.cpp, FEEFDDonnanEquilibrium.cpp). With ξ_n = 1/√Σ(n_i/ξ_i)², β_n likewise, I_n = n0·C n0, fibres
in tension only (I_n > 1), W_n = ξ_n (I_n − 1)^β_n:

* ``ellipsoidal fiber distribution`` (new): FEBio's 45-point octant rule (efd.XYZ2, mirrored into the four
  quadrants ±x, ±y of z ≥ 0), n0 = Q n_r, n = F n0: σ = (4/J) Σ w_n W′ n⊗n, 𝕔 = (8/J) Σ w_n W″ n⊗n⊗n⊗n;
* ``ellipsoidal fiber distribution (old)``: FEBio's 320-point sphere rule (geodesic.py, weights AREAL),
  n0 the rule's global direction, ξ_n, β_n at Qᵀ n0, n = F n0/√I_n: σ = (2/J) Σ w I_n W′ n⊗n,
  𝕔 = (4/J) Σ w I_n² W″ n⊗n⊗n⊗n;
* ``EFD neo-Hookean (new)`` / ``EFD neo-Hookean``: neo-Hookean (E, v) plus the new / old distribution;
* ``EFD Donnan equilibrium``: Donnan equilibrium (osmotic.py) plus the old distribution.
"""

from __future__ import annotations

import math

import numpy as np

from . import geodesic, neo_hookean
from .base import Law
from .efd import QUADRANTS, XYZ2
from .osmotic import DonnanEquilibrium
from .tensors import dyad, scal, scal4

_OLD = np.array([[math.cos(t) * math.sin(p), math.sin(t) * math.sin(p), math.cos(p)]
                 for t, p in zip(geodesic.THETAL, geodesic.PHIL, strict=True)])
_OLD_W = np.asarray(geodesic.AREAL, dtype=float)


def _vec(node, name):
    return [float(x) for x in node.params.get(name, ((0.0, 0.0, 0.0), None))[0]]


def _power(a, ksi, beta):
    """ξ_n, β_n of directions a (..., 3) (FEBio's 1/√Σ(a_i/ξ_i)²)."""
    k = 1.0 / np.sqrt((a[..., 0] / ksi[0]) ** 2 + (a[..., 1] / ksi[1]) ** 2 + (a[..., 2] / ksi[2]) ** 2)
    b = 1.0 / np.sqrt((a[..., 0] / beta[0]) ** 2 + (a[..., 1] / beta[1]) ** 2 + (a[..., 2] / beta[2]) ** 2)
    return k, b


def efd_new(law: Law, mp, Q, want_c):
    ksi, beta = _vec(law.node, "ksi"), _vec(law.node, "beta")
    F, J = mp.F, mp.J
    s = np.zeros((mp.n, 3, 3))
    c = np.zeros((mp.n, 3, 3, 3, 3)) if want_c else None
    for x, y, z, wn in XYZ2:
        a = np.array([x, y, z])
        k, b = _power(a, ksi, beta)
        for sgn in QUADRANTS:
            nt = np.einsum("nij,nj->ni", F, np.einsum("nij,j->ni", Q, sgn * a))
            In = np.einsum("ni,ni->n", nt, nt)
            on = In > 1.0
            x1 = np.where(on, In - 1.0, 1.0)
            N = np.einsum("ni,nj->nij", nt, nt)
            s = s + N * scal(np.where(on, b * k * x1 ** (b - 1.0), 0.0) * wn)
            if want_c:
                c = c + dyad(N, N) * scal4(np.where(on, b * (b - 1.0) * k * x1 ** (b - 2.0), 0.0) * wn)
    s = s * scal(4.0 / J)
    return s, (c * scal4(2.0 * 4.0 / J) if want_c else None)


def efd_old(law: Law, mp, Q, want_c):
    ksi, beta = _vec(law.node, "ksi"), _vec(law.node, "beta")
    F, J = mp.F, mp.J
    C = np.swapaxes(F, -1, -2) @ F
    na = np.einsum("nji,kj->nki", Q, _OLD)           # Qᵀ n0 (points, directions, 3)
    k, b = _power(na, ksi, beta)
    In = np.einsum("ki,nij,kj->nk", _OLD, C, _OLD)
    on = In > 1.0
    x1 = np.where(on, In - 1.0, 1.0)
    nt = np.einsum("nij,kj->nki", F, _OLD) / np.sqrt(np.where(on, In, 1.0))[..., None]
    Wl = np.where(on, b * k * x1 ** (b - 1.0), 0.0)
    N = np.einsum("nki,nkj->nkij", nt, nt)
    s = np.einsum("nk,nkij->nij", 2.0 / J[:, None] * In * Wl * _OLD_W, N)
    if not want_c:
        return s, None
    Wll = np.where(on, b * (b - 1.0) * k * x1 ** (b - 2.0), 0.0)
    wN = N * (4.0 / J[:, None] * In * In * Wll * _OLD_W)[..., None, None]
    c = np.einsum("nkij,nklm->nijlm", wN, N, optimize=True)      # Σ_k w_k N_k⊗N_k as one product
    return s, c


class EFDNeoHookean(Law):
    """``EFD neo-Hookean (new)`` (new rule) and ``EFD neo-Hookean`` (FEEFDNeoHookeanOld: the old rule)."""

    def stress_tangent(self, mp, want_c=True):
        s, c = neo_hookean.stress_tangent(mp.F, self.value("E", mp), self.value("v", mp))
        sf, cf = (efd_new if self.name.endswith("(new)") else efd_old)(self, mp, mp.Q, want_c)
        return s + sf, (c + cf if want_c else None)


class EFDDonnanEquilibrium(DonnanEquilibrium):
    """``EFD Donnan equilibrium`` (FEEFDDonnanEquilibrium): Donnan equilibrium plus the old distribution."""

    def stress_tangent(self, mp, want_c=True):
        s, c = super().stress_tangent(mp, want_c)
        sf, cf = efd_old(self, mp, mp.Q, want_c)
        return s + sf, (c + cf if want_c else None)
