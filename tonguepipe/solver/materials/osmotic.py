"""FEBio's osmotic swelling laws of a solid (no fluid): an isotropic pressure σ = −p I of the solid's volume J.

* ``perfect osmometer`` (FEPerfectOsmometer): p = R T (c − bosm), c = iosm φw0/(J − 1 + φw0);
* ``Donnan equilibrium`` (FEDonnanEquilibrium): c_F = φw0 cF0/(J − 1 + φw0) (with phis0 ≥ 0 given:
  φw0 = 1 − phis0 and c_F = φw0 cF0/(J − phis0)), p = R T Φ (√(c_F² + bosm²) − bosm);
* ``osmotic virial expansion`` (FEOsmoticVirialExpansion): c = φw0 cr/(J − 1 + φw0), p = c1 c + c2 c² + c3 c³.

𝕔 = −J p′ I⊗I + p (2𝕀 − I⊗I) (Donnan: FEBio's bpi = −J p′ written out). R and T are the deck's global
constants (feb/material.py reads them into the law's parameters, as FEBio's GetGlobalConstant). No strain
energy (FEBio gives none).
"""

from __future__ import annotations

import numpy as np

from .base import Law
from .tensors import I3, I4, IxI, scal, scal4


class _Osmotic(Law):
    def pressure(self, mp):
        """(p, −J p′) at the points."""
        raise NotImplementedError

    def stress_tangent(self, mp, want_c=True):
        p, bpi = self.pressure(mp)
        s = -I3 * scal(p)
        if not want_c:
            return s, None
        return s, IxI * scal4(bpi) + (2.0 * I4 - IxI) * scal4(p)


class PerfectOsmometer(_Osmotic):
    def pressure(self, mp):
        phiwr, iosm0, bosm = self.value("phiw0", mp), self.value("iosm", mp), self.value("bosm", mp)
        RT = self.param("R") * self.param("T")
        J = mp.J
        iosm = iosm0 * phiwr / (J - 1 + phiwr)
        p = RT * (iosm - bosm)
        dp = -RT * iosm / (J - 1 + phiwr)
        return p, -J * dp


class DonnanEquilibrium(_Osmotic):
    def pressure(self, mp):
        phisr = self.param("phis0", -1.0)      # not a parameter of EFD Donnan equilibrium: FEBio's -1
        new = phisr >= 0
        phiwr = 1 - phisr if new else self.value("phiw0", mp)
        cFr, bosm, Phi = self.value("cF0", mp), self.value("bosm", mp), self.value("Phi", mp)
        RT = self.param("R") * self.param("T")
        J = mp.J
        den = J - phisr if new else J - 1 + phiwr
        cF = phiwr * cFr / den
        tosm = np.sqrt(cF * cF + bosm * bosm)
        p = RT * Phi * (tosm - bosm)
        return p, RT * Phi * J * cF * cF / den / tosm


class OsmoticVirialExpansion(_Osmotic):
    def pressure(self, mp):
        phiwr, cr = self.value("phiw0", mp), self.value("cr", mp)
        c1, c2, c3 = self.value("c1", mp), self.value("c2", mp), self.value("c3", mp)
        J = mp.J
        c = phiwr * cr / (J - 1 + phiwr)
        p = c1 * c + c2 * c * c + c3 * c ** 3
        dpdJ = -(c1 + 2 * c2 * c + 3 * c3 * c * c) * c / (J - 1 + phiwr)
        return p, -J * dpdJ
