"""FEBio's ``natural neo-Hookean`` (FENaturalNeoHookean.cpp): a neo-Hookean law in the natural (Hencky)
strain h = ½ ln b. With k = E/(3(1 − 2v)), μ = E/(2(1 + v)), K1 = tr h, K2 = |dev h| and Φ = dev h/K2 (0 when
K2 = 0): W = k K1²/2 + μ K2², σ = (k K1 I + 2μ K2 Φ)/J.

The tangent is FEBio's spectral form in the eigenvalues λ_i² of b (equal within 1e-12 counted as equal,
as FEBio's EigenValues): with c1 = 3k + 4μ, c2 = 3k − 2μ, c3 = 3k + μ,
s_i = (c1 ln λ_i + c2 (ln λ_j + ln λ_k))/(3J), ss_i = (c1 (1 − 2 ln λ_i) − 2 c2 (ln λ_j + ln λ_k))/(3J),
ddW = c2/(3J) and ds_i = 2(λ_k² s_j − λ_j² s_k)/(λ_j² − λ_k²) (FEBio's limit where λ_j = λ_k),
𝕔 = Σ ss_i a_i⊗a_i + ddW Σ (a_j⊗a_k + a_k⊗a_j) + Σ ds_i (a_j⊙a_k + a_k⊙a_j).
"""

from __future__ import annotations

import numpy as np

from .base import Law
from .tensors import I3, dyad1s, dyad4s


def _moduli(E, v):
    return E / 3 / (1 - 2 * v), E / 2 / (1 + v)


class NaturalNeoHookean(Law):
    def stress_tangent(self, mp, want_c=True):
        k, mu = _moduli(self.value("E", mp), self.value("v", mp))
        J = mp.J
        b = mp.F @ np.swapaxes(mp.F, -1, -2)
        l2, v = np.linalg.eigh(b)
        h = np.einsum("nik,nk,njk->nij", v, np.log(l2) / 2, v)
        K1 = np.trace(h, axis1=1, axis2=2)
        hdev = h - (K1 / 3)[:, None, None] * I3
        K2 = np.sqrt(np.einsum("nij,nij->n", hdev, hdev))
        Phi = np.where((K2 != 0)[:, None, None], hdev / np.where(K2 == 0, 1.0, K2)[:, None, None], 0.0)
        s = (I3 * (k * K1)[:, None, None] + Phi * (2 * mu * K2)[:, None, None]) / J[:, None, None]
        if not want_c:
            return s, None
        return s, self._tangent(l2, v, J, k, mu)

    @staticmethod
    def _tangent(l2, v, J, k, mu):
        l2 = l2.copy()
        eps = 1e-12
        d01 = np.abs(l2[:, 0] - l2[:, 1])
        d12 = np.abs(l2[:, 1] - l2[:, 2])
        d02 = np.abs(l2[:, 0] - l2[:, 2])
        l2[:, 1] = np.where(d01 < eps, l2[:, 0], l2[:, 1])
        l2[:, 2] = np.where(d02 < eps, l2[:, 0], l2[:, 2])
        l2[:, 2] = np.where(d12 < eps, l2[:, 1], l2[:, 2])
        lnl = np.log(np.sqrt(l2))
        a = [np.einsum("ni,nj->nij", v[:, :, i], v[:, :, i]) for i in range(3)]
        c1, c2, c3 = 3 * k + 4 * mu, 3 * k - 2 * mu, 3 * k + mu
        s_ = [(c1 * lnl[:, i] + c2 * (lnl[:, (i + 1) % 3] + lnl[:, (i + 2) % 3])) / (3 * J) for i in range(3)]
        ss = [(c1 * (1 - 2 * lnl[:, i]) - 2 * c2 * (lnl[:, (i + 1) % 3] + lnl[:, (i + 2) % 3])) / (3 * J)
              for i in range(3)]
        ddW = c2 / (3 * J)
        ds = []
        for i in range(3):
            j, m = (i + 1) % 3, (i + 2) % 3
            same = l2[:, j] == l2[:, m]
            den = np.where(same, 1.0, l2[:, j] - l2[:, m])
            ds.append(np.where(same, (6 * mu - 4 * c3 * lnl[:, j] - 2 * c2 * lnl[:, i]) / (3 * J),
                               2 * (l2[:, m] * s_[j] - l2[:, j] * s_[m]) / den))

        def w(x):
            return x[:, None, None, None, None]
        return (dyad1s(a[0]) * w(ss[0]) + dyad1s(a[1]) * w(ss[1]) + dyad1s(a[2]) * w(ss[2])
                + (dyad1s(a[1], a[2]) + dyad1s(a[2], a[0]) + dyad1s(a[0], a[1])) * w(ddW)
                + dyad4s(a[1], a[2]) * w(ds[0]) + dyad4s(a[2], a[0]) * w(ds[1]) + dyad4s(a[0], a[1]) * w(ds[2]))

    def energy(self, mp):
        k, mu = _moduli(self.value("E", mp), self.value("v", mp))
        b = mp.F @ np.swapaxes(mp.F, -1, -2)
        l2, v = np.linalg.eigh(b)
        h = np.einsum("nik,nk,njk->nij", v, np.log(l2) / 2, v)
        K1 = np.trace(h, axis1=1, axis2=2)
        hdev = h - (K1 / 3)[:, None, None] * I3
        return K1 * K1 * k / 2 + np.einsum("nij,nij->n", hdev, hdev) * mu
