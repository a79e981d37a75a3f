"""FEBio's ``Ogden`` (uncoupled) and ``Ogden unconstrained`` (coupled), FEOgdenMaterial / FEOgdenUnconstrained.

Principal stretches λ_i of V (of the deviatoric Ṽ for the uncoupled law), eigenvectors n_i, N_i = n_i⊗n_i,
up to six terms (c_j, m_j; m_j ≠ 0):
* Ogden: W̃ = Σ_j c_j/m_j² (λ̃1^m_j + λ̃2^m_j + λ̃3^m_j − 3); T_i = Σ_j c_j/m_j (λ̃_i^m_j − 1)/J,
  σ̃ = dev(Σ_i T_i N_i).
* Ogden unconstrained: W = Σ_j c_j/m_j² (Σ_i λ_i^m_j − 3 − m_j ln J) + cp/2 (J − 1)²;
  T_i = cp (J − 1) + Σ_j c_j/m_j (λ_i^m_j − 1)/J, σ = Σ_i T_i N_i.
Tangent (both): Σ_j D_jj N_j⊗N_j + Σ_{i>j} [D_ij (N_i⊗N_j + N_j⊗N_i) + E_ij (N_i⊙N_j + N_j⊙N_i)] with
D_jj = [cp] + Σ_k c_k/m_k ((m_k − 2) λ_j^m_k + 2)/J, D_ij = [cp (2J − 1)] (coupled) or 0,
E_ij = 2 (λ_j² T_i − λ_i² T_j)/(λ_i² − λ_j²) or, for equal stretches, [2 cp (1 − J)] + Σ_k c_k/m_k ((m_k − 2)
λ_j^m_k + 2)/J; the uncoupled law then takes FEBio's deviatoric projection (tensors.deviatoric_tangent).
Eigenvalues closer than 1e-12 are made equal (FEBio's EigenValues).
"""

from __future__ import annotations

import numpy as np

from .base import Law
from .tensors import dev, deviatoric_tangent, dyad1s, dyad4s, scal, scal4

MAX_TERMS = 6
EPS = 1e-12


def _principal(b: np.ndarray):
    """Eigenvalues (N, 3) (squares of the principal stretches) and unit eigenvectors (N, 3, 3) columns."""
    lam2, ev = np.linalg.eigh(b)
    l0, l1, l2 = lam2[:, 0].copy(), lam2[:, 1].copy(), lam2[:, 2].copy()
    d01, d12, d02 = np.abs(l0 - l1), np.abs(l1 - l2), np.abs(l0 - l2)
    l1 = np.where(d01 < EPS, l0, l1)
    l2 = np.where(d02 < EPS, l0, l2)
    l2 = np.where(d12 < EPS, l1, l2)
    return np.stack([l0, l1, l2], axis=1), ev


class _OgdenBase(Law):
    coupled_cp = False

    def __init__(self, node, build):
        super().__init__(node, build)
        self.c = [self.param(f"c{i + 1}", 0.0) for i in range(MAX_TERMS)]
        self.m = [self.param(f"m{i + 1}", 1.0) for i in range(MAX_TERMS)]
        self.cp = self.param("cp", 0.0) if self.coupled_cp else 0.0

    def _spectral(self, mp, want_c):
        J = mp.J
        b = mp.F @ np.swapaxes(mp.F, -1, -2)
        if not self.coupled_cp:
            b = b * scal(J ** (-2.0 / 3.0))
        lam2, ev = _principal(b)
        lam = np.sqrt(lam2)
        N = [np.einsum("ni,nj->nij", ev[:, :, i], ev[:, :, i]) for i in range(3)]
        cp = self.cp
        lamp = [[lam[:, i] ** m for m in self.m] for i in range(3)]
        T = []
        for i in range(3):
            Ti = cp * (J - 1.0)
            for k in range(MAX_TERMS):
                Ti = Ti + self.c[k] / self.m[k] * (lamp[i][k] - 1.0) / J
            T.append(Ti)
        s = sum(N[i] * scal(T[i]) for i in range(3))
        if not want_c:
            return s, None
        c = np.zeros(s.shape + (3, 3))
        for j in range(3):
            Djj = cp + sum(self.c[k] / self.m[k] * ((self.m[k] - 2.0) * lamp[j][k] + 2.0) / J
                           for k in range(MAX_TERMS))
            c = c + scal4(Djj) * dyad1s(N[j])
            for i in range(j + 1, 3):
                Dij = cp * (2.0 * J - 1.0)
                equal = 2.0 * cp * (1.0 - J) + sum(
                    self.c[k] / self.m[k] * ((self.m[k] - 2.0) * lamp[j][k] + 2.0) / J for k in range(MAX_TERMS))
                diff = lam2[:, i] - lam2[:, j]
                with np.errstate(divide="ignore", invalid="ignore"):
                    Eij = np.where(lam2[:, j] != lam2[:, i],
                                   2.0 * (lam2[:, j] * T[i] - lam2[:, i] * T[j]) / np.where(diff == 0, 1.0, diff),
                                   equal)
                c = c + scal4(Dij) * dyad1s(N[i], N[j]) + scal4(Eij) * dyad4s(N[i], N[j])
        return s, c

    def _energy_terms(self, mp, lam):
        w = 0.0
        for k in range(MAX_TERMS):
            w = w + self.c[k] / self.m[k] ** 2 * ((lam ** self.m[k]).sum(axis=1) - 3.0)
        return w


class Ogden(_OgdenBase):
    """``Ogden`` (uncoupled): σ̃ and 𝕔̃."""

    uncoupled = True

    def stress_tangent(self, mp, want_c=True):
        s, c = self._spectral(mp, want_c)
        if not want_c:
            return dev(s), None
        return dev(s), deviatoric_tangent(c, s)

    def energy(self, mp):
        b = mp.F @ np.swapaxes(mp.F, -1, -2) * scal(mp.J ** (-2.0 / 3.0))
        return self._energy_terms(mp, np.sqrt(_principal(b)[0]))


class OgdenUnconstrained(_OgdenBase):
    """``Ogden unconstrained`` (coupled, with the volumetric term cp)."""

    coupled_cp = True

    def stress_tangent(self, mp, want_c=True):
        return self._spectral(mp, want_c)

    def energy(self, mp):
        b = mp.F @ np.swapaxes(mp.F, -1, -2)
        lam = np.sqrt(_principal(b)[0])
        lnJ = np.log(mp.J)
        w = 0.5 * self.cp * (mp.J - 1.0) ** 2
        for k in range(MAX_TERMS):
            w = w + self.c[k] / self.m[k] ** 2 * ((lam ** self.m[k]).sum(axis=1) - 3.0 - self.m[k] * lnJ)
        return w
