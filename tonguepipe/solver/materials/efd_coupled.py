"""FEBio's coupled ellipsoidal fibre distributions and the laws built on them (FEEllipsoidalFiberDistribution.cpp,
FEEFDNeoHookean.cpp, FEEFDDonnanEquilibrium.cpp). With ξ_n = 1/√Σ(n_i/ξ_i)², β_n likewise, I_n = n0·C n0, fibres
in tension only (I_n > 1), W_n = ξ_n (I_n − 1)^β_n:

* ``ellipsoidal fiber distribution`` (new): FEBio's 45-point octant rule (efd.XYZ2, mirrored into the four
  quadrants ±x, ±y of z ≥ 0), n0 = Q n_r, n = F n0: σ = (4/J) Σ w_n W′ n⊗n, 𝕔 = (8/J) Σ w_n W″ n⊗n⊗n⊗n;
* ``ellipsoidal fiber distribution (old)``: FEBio's 320-point sphere rule, n0 the rule's global direction,
  ξ_n, β_n at Qᵀ n0, n = F n0/√I_n: σ = (2/J) Σ w I_n W′ n⊗n, 𝕔 = (4/J) Σ w I_n² W″ n⊗n⊗n⊗n;

both summed by efd.py's distributions (``coupled_fibres``/``coupled_response``, ``old_fibres``/``old_response``),
here with the element's axes Q (FEBio's member distributions take the element's axes, not a mat_axis):
* ``EFD neo-Hookean (new)`` / ``EFD neo-Hookean``: neo-Hookean (E, v) plus the new / old distribution;
* ``EFD Donnan equilibrium``: Donnan equilibrium (osmotic.py) plus the old distribution.
"""

from __future__ import annotations

import numpy as np

from . import efd, neo_hookean
from .base import Law
from .osmotic import DonnanEquilibrium


def _vec(node, name):
    return np.asarray(node.params.get(name, ((0.0, 0.0, 0.0), None))[0], dtype=float)


def efd_new(law: Law, mp, Q, want_c):
    fibres = efd.coupled_fibres(mp.F, Q, _vec(law.node, "ksi"), _vec(law.node, "beta"))
    return efd.coupled_response(fibres, mp.J, efd.power_fibre, want_c)


def efd_old(law: Law, mp, Q, want_c):
    return efd.old_response(efd.old_fibres(mp.F, Q, _vec(law.node, "ksi"), _vec(law.node, "beta")), mp.J, want_c)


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
