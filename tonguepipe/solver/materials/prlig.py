"""FEBio's ``PRLig`` (FEPRLig, coupled; a ligament law with a Poisson's-ratio function of the fibre stretch):
invariants of C (i1, i2, i3) and of the fibre a0 = Q e1 (i4 = a0·C a0, i5 = a0·C² a0), a = F a0/|F a0|;
with CT1 = i2 − i1 i4 + i5, CT3 = √i4 − 1, CT4 = e^(4 m CT3), CT5 = i4^(−2(m − v0)), CT6 = k ln(CT4 CT5 CT1)/CT1:
w1 = μ/2 − i4 CT6, w2 = w5 = CT6, w3 = −μ/(2 i3), w4 = c1 e^(c2 CT3²) CT3/(2√i4) + (its volumetric part),
σ = (2/J)(i3 w3 I + (w1 + i1 w2) B − w2 B² + i4 w4 a⊗a + i4 w5 (a⊗Ba + Ba⊗a)), J = √i3; FEBio's tangent from
its second derivatives w11 … w55 (those FEBio sets to zero left out), transcribed term by term. FEBio's energy
is not the one of its stress, so none is given here.
"""

from __future__ import annotations

import numpy as np

from .base import Law
from .tensors import I3, I4, IxI, dyad, dyad1s, odot, scal, scal4, trace


class PRLig(Law):
    def _terms(self, mp):
        c1, c2, u, v0, m, k = (self.value(n, mp) for n in ("c1", "c2", "mu", "v0", "m", "k"))
        F = mp.F
        b = F @ np.swapaxes(F, -1, -2)
        c = np.swapaxes(F, -1, -2) @ F
        b2, c2m = b @ b, c @ c
        a0 = self.local_axes(mp)[:, :, 0]
        a = np.einsum("nij,nj->ni", F, a0)
        a = a / np.linalg.norm(a, axis=1)[:, None]
        i1 = trace(c)
        i2 = 0.5 * (i1 * i1 - trace(c2m))
        i3 = np.linalg.det(c)
        i4 = np.einsum("ni,nij,nj->n", a0, c, a0)
        i5 = np.einsum("ni,nij,nj->n", a0, c2m, a0)
        rooti4 = np.sqrt(i4)
        CT1 = i2 - i1 * i4 + i5
        CT3 = -1 + rooti4
        CT4 = np.exp(4 * CT3 * m)
        CT4inv = 1 / CT4
        CT5 = i4 ** (-2 * (m - v0))
        CT5inv = 1 / CT5
        CT6 = k * np.log(CT4 * CT5 * CT1) / CT1
        CTe = np.exp(c2 * CT3 * CT3)
        CT8 = k * (-CT4 * i1 * CT5 + 2 * CT4 * (1 / rooti4) * CT5 * CT1 * m - 2 * CT4 * (1 / i4) * CT5 * CT1 * (m - v0))
        w = {"w1": (u / 2) - (i4 * CT6), "w2": CT6, "w3": (-2 * u) / (4 * i3),
             "w4": c1 * CTe * CT3 / (2 * rooti4) + (1 / CT1) * CT4inv * CT5inv * CT8 * CT6 * CT1 * (1 / k), "w5": CT6}
        t = dict(c1=c1, c2=c2, u=u, v0=v0, m=m, k=k, b=b, b2=b2, a=a, i1=i1, i2=i2, i3=i3, i4=i4, i5=i5,
                 rooti4=rooti4, CT1=CT1, CT3=CT3, CT4=CT4, CT4inv=CT4inv, CT5=CT5, CT5inv=CT5inv, CT6=CT6, CT8=CT8)
        return t, w

    def stress_tangent(self, mp, want_c=True):
        t, w = self._terms(mp)
        b, b2, a, i1, i3, i4 = t["b"], t["b2"], t["a"], t["i1"], t["i3"], t["i4"]
        aa = np.einsum("ni,nj->nij", a, a)
        ba = np.einsum("nij,nj->ni", b, a)
        aobas = np.einsum("ni,nj->nij", a, ba) + np.einsum("ni,nj->nij", ba, a)
        J = np.sqrt(i3)
        s = (I3 * scal(i3 * w["w3"]) + b * scal(w["w1"] + i1 * w["w2"]) - b2 * scal(w["w2"]) + aa * scal(i4 * w["w4"])
             + aobas * scal(i4 * w["w5"])) * scal(2 / J)
        if not want_c:
            return s, None
        return s, self._tangent(t, w, aa, aobas)

    def _tangent(self, t, w, aa, pf_didc):
        c1, c2, u, v0, m, k = (t[n] for n in ("c1", "c2", "u", "v0", "m", "k"))
        b, b2, i1, i2, i3, i4, i5 = (t[n] for n in ("b", "b2", "i1", "i2", "i3", "i4", "i5"))
        rooti4, CT1, CT3, CT4, CT4inv, CT5, CT5inv, CT6, CT8 = (
            t[n] for n in ("rooti4", "CT1", "CT3", "CT4", "CT4inv", "CT5", "CT5inv", "CT6", "CT8"))
        CT1_2 = CT1 * CT1
        i4_2 = i4 * i4
        CT7 = CT6 * 1 / CT1
        CT9 = np.exp(c2 * CT3 * CT3)
        w2, w3, w5 = w["w2"], w["w3"], w["w5"]
        w11 = i4_2 * k / CT1_2 - i4_2 * CT7
        w12 = -i4 * k / CT1_2 + i4 * CT7
        w14 = -(1 / CT1_2) * (1 / CT4) * i4 * (1 / CT5) * CT8 - i1 * i4 * CT7 - CT6
        w15 = w12
        w22 = k / CT1_2 - CT7
        w24 = 1 / CT1_2 * CT4inv * CT5inv * CT8 + i1 * CT7
        w25 = w22
        w33 = (2 * u) / (4 * i3 * i3)
        L = np.log(CT4 * CT5 * CT1)
        w44 = (1 / (4 * i4_2 * CT1_2)) * (
            c1 * CT9 * rooti4 * (1 + 2 * c2 * (rooti4 - 2 * i4 + rooti4 * rooti4 * rooti4)) * CT1_2
            + 4 * k * (-2 * (i2 + i5) * (CT3 * m + v0) + i1 * i4 * (1 + 2 * CT3 * m + 2 * v0)) ** 2
            - 4 * k * (-2 * i1 * i4 * (i2 + i5) * ((-2 + rooti4) * m + 2 * v0)
                       + (i2 + i5) * (i2 + i5) * ((-2 + rooti4) * m + 2 * v0)
                       + i1 * i1 * i4_2 * (1 + (-2 + rooti4) * m + 2 * v0)) * L)
        w45 = (1 / CT1_2 * CT4inv * CT5inv * CT8
               + 1 / CT1 * CT4inv * CT5inv * k * (2 * CT4 * (1 / rooti4) * CT5 * m - 2 * CT4 * (1 / i4) * CT5 * (m - v0))
               * CT6 * CT1 * (1 / k) - 1 / CT1_2 * CT4inv * CT5inv * CT8 * CT6 * CT1 * (1 / k))
        w55 = w22
        terms = (dyad(b, b) * scal4(w11 + 2 * i1 * w12 + w2 + i1 * i1 * w22)
                 - dyad1s(b, b2) * scal4(w12 + i1 * w22)
                 + dyad(b2, b2) * scal4(w22) - odot(b, b) * scal4(w2)
                 + IxI * scal4(i3 * w3 + i3 * i3 * w33)
                 - I4 * scal4(w3 * i3)
                 + dyad1s(b, aa) * scal4(i4 * w14 + i1 * i4 * w24)
                 - dyad1s(b2, aa) * scal4(i4 * w24)
                 + dyad1s(pf_didc, b) * scal4(i4 * w15 + i1 * i4 * w25)
                 - dyad1s(pf_didc, b2) * scal4(i4 * w25)
                 + dyad1s(pf_didc, aa) * scal4(w45 * i4 * i4)
                 + dyad(aa, aa) * scal4(w44 * i4 * i4)
                 + dyad(pf_didc, pf_didc) * scal4(i4 * i4 * w55) + (odot(aa, b) + odot(b, aa)) * scal4(i4 * w5))
        return terms * scal4(4 / np.sqrt(i3))
