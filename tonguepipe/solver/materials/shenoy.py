"""FEBio's ``Shenoy`` (FEShenoyMaterial, coupled): a neo-Hookean-like matrix and fibres along the principal
directions of B (Shenoy et al.'s collagen law), with B̄ = J^(−2/3) B, Ī1 = tr B̄, λ_a, n_a the principal stretches
and directions of B:

σ = μ/J dev B̄ + k (J − 1) I + Σ_a λ_a f(λ_a)/J n_a⊗n_a, f(λ) = 0 below λ1 = λc − λt/2,
Ef ((λ − λ1)/(λ2 − λ1))ⁿ (λ − λ1)/(n + 1) up to λ2 = λc + λt/2, Ef ((λ2 − λ1)/(n + 1) + ((1 + λ − λ2)^(m+1) − 1)/(m + 1))
above; FEBio's tangent: μ/J (⅔ Ī1 𝕀 − ⅔ (B̄⊗I + I⊗B̄) + 2/9 Ī1 I⊗I) + k ((2J − 1) I⊗I − 2 (J − 1) 𝕀)
+ Σ_a λ_a (λ_a f′ − f)/J N_a⊗N_a + Σ_{a<b} g_ab (n_a⊗n_b + n_b⊗n_a)⊗(n_a⊗n_b + n_b⊗n_a), with
g_ab = (σ_a λ_b² − σ_b λ_a²)/(λ_a² − λ_b²), or ½ λ_a² f′/J − σ_a where |λ_a − λ_b| ≤ 1e-10 (σ_a = λ_a f(λ_a)/J).
FEBio gives no strain energy.
"""

from __future__ import annotations

import numpy as np

from .base import Law
from .tensors import I3, I4, IxI, dev, dyad, dyad1s, scal, scal4, trace

_PAIRS = ((0, 1), (1, 2), (0, 2))


class Shenoy(Law):
    def _p(self):
        return {k: self.param(k) for k in ("mu", "k", "Ef", "lam_c", "lam_t", "n", "m")}

    def _fibre(self, p, lam):
        """f(λ) and f′(λ) (FEBio's fiberStress, fiberTangent)."""
        lam1, lam2 = p["lam_c"] - p["lam_t"] * 0.5, p["lam_c"] + p["lam_t"] * 0.5
        Ef, n, m = p["Ef"], p["n"], p["m"]
        r = (lam - lam1) / (lam2 - lam1)
        up = 1.0 + lam - lam2
        with np.errstate(invalid="ignore"):
            f = np.where(lam < lam1, 0.0, np.where(
                lam > lam2, Ef * ((lam2 - lam1) / (n + 1.0) + (np.power(np.maximum(up, 0.0), m + 1.0) - 1.0) / (m + 1.0)),
                Ef * (np.power(np.maximum(r, 0.0), n) * (lam - lam1)) / (n + 1)))
            df = np.where(lam < lam1, 0.0, np.where(lam > lam2, Ef * np.power(np.maximum(up, 0.0), m),
                                                    Ef * np.power(np.maximum(r, 0.0), n)))
        return f, df

    def stress_tangent(self, mp, want_c=True):
        p = self._p()
        J = mp.J
        B = mp.F @ np.swapaxes(mp.F, -1, -2)
        Bbar = B * scal(J ** (-2.0 / 3.0))
        l2, nv = np.linalg.eigh(B)
        lam = np.sqrt(np.maximum(l2, 0.0))
        f, df = self._fibre(p, lam)
        N = [np.einsum("ni,nj->nij", nv[:, :, a], nv[:, :, a]) for a in range(3)]
        sf = lam * f / J[:, None]
        s = dev(Bbar) * scal(p["mu"] / J) + I3 * scal(p["k"] * (J - 1.0))
        s = s + sum(N[a] * scal(sf[:, a]) for a in range(3))
        if not want_c:
            return s, None
        I1bar = trace(Bbar)
        Ib = np.broadcast_to(I3, B.shape)
        c = ((I4 * scal4(2.0 * I1bar / 3.0) - dyad1s(Bbar, Ib) * (2.0 / 3.0) + IxI * scal4(I1bar * 2.0 / 9.0))
             * scal4(p["mu"] / J) + (IxI * scal4(2.0 * J - 1) - I4 * scal4(2.0 * (J - 1.0))) * p["k"])
        for a in range(3):
            c = c + dyad(N[a], N[a]) * scal4(lam[:, a] * (lam[:, a] * df[:, a] - f[:, a]) / J)
        for a, b in _PAIRS:
            la, lb = lam[:, a], lam[:, b]
            close = np.abs(la - lb) <= 1e-10
            den = np.where(close, 1.0, la * la - lb * lb)
            g = np.where(close, 0.5 * la * la * df[:, a] / J - sf[:, a],
                         (sf[:, a] * lb * lb - sf[:, b] * la * la) / den)
            na, nb = nv[:, :, a], nv[:, :, b]
            Nab = np.einsum("ni,nj->nij", na, nb) + np.einsum("ni,nj->nij", nb, na)
            c = c + dyad(Nab, Nab) * scal4(g)
        return s, c
