"""FEBio's conewise linear elastic laws ``orthotropic CLE`` (FEOrthotropicCLE) and ``cubic CLE`` (FECubicCLE).

On the local axes a0_i (columns of Q), E the Green-Lagrange strain, A0_i = a0_i⊗a0_i, AE_i = a0_i·E a0_i: the
diagonal λ_ii is the tensile λ⁺ (AE_i ≥ 0) or compressive λ⁻ value; S = Σ_i [μ_i sym(A0_i E) + Σ_j λ_ij AE_i
A0_j] and σ = F S Fᵀ/J; 𝕔 = (1/J) Σ_i [μ_i (A_i⊙B + B⊙A_i) + Σ_j λ_ij (A_i⊗A_j + A_j⊗A_i)/2], A_i = (F a0_i)⊗(F a0_i).
As FEBio has them, the μ terms of the stress are half the derivative of FEBio's strain energy and the tangent's
μ term is twice the derivative of the stress: neither is consistent, and we reproduce FEBio. The cubic law has
λ⁺ = lp1, λ⁻ = lm1, λ_ij = l2, μ_i = mu. FEBio's positive-definiteness checks of the stiffness are input checks.
"""

from __future__ import annotations

import numpy as np

from .base import Law
from .tensors import dyad1s, dyad4s, scal, scal4


class _CLE(Law):
    consistent_tangent = False

    def _constants(self):
        raise NotImplementedError

    def __init__(self, node, build):
        super().__init__(node, build)
        lp, lm, off, mu = self._constants()
        self.lp, self.lm, self.off, self.mu = np.asarray(lp), np.asarray(lm), np.asarray(off), np.asarray(mu)
        for diag in (lm, lp):
            c = np.array(off, dtype=float)
            c[np.diag_indices(3)] = np.asarray(diag) + 2 * np.asarray(mu)
            if (np.linalg.eigvalsh(c) < 0).any():
                raise ValueError(f"{node.type}: stiffness matrix is not positive definite")

    def _lam(self, AE):
        lam = np.broadcast_to(self.off, (len(AE), 3, 3)).copy()
        for i in range(3):
            lam[:, i, i] = np.where(AE[:, i] >= 0, self.lp[i], self.lm[i])
        return lam

    def stress_tangent(self, mp, want_c=True):
        F, J = mp.F, mp.J
        Q = self.local_axes(mp)
        E = 0.5 * (np.swapaxes(F, -1, -2) @ F - np.eye(3))
        AE = np.einsum("nji,njk,nki->ni", Q, E, Q)
        lam = self._lam(AE)
        A0 = [np.einsum("ni,nj->nij", Q[:, :, i], Q[:, :, i]) for i in range(3)]
        S = np.zeros_like(E)
        for i in range(3):
            AEm = A0[i] @ E
            S = S + 0.5 * (AEm + np.swapaxes(AEm, -1, -2)) * self.mu[i]
            for j in range(3):
                S = S + A0[j] * scal(lam[:, i, j] * AE[:, i])
        s = F @ S @ np.swapaxes(F, -1, -2) / scal(J)
        s = 0.5 * (s + np.swapaxes(s, -1, -2))
        if not want_c:
            return s, None
        B = F @ np.swapaxes(F, -1, -2)
        a = np.einsum("nij,njk->nik", F, Q)
        A = [np.einsum("ni,nj->nij", a[:, :, i], a[:, :, i]) for i in range(3)]
        c = np.zeros(s.shape + (3, 3))
        for i in range(3):
            c = c + dyad4s(A[i], B) * self.mu[i]
            for j in range(3):
                c = c + dyad1s(A[i], A[j]) * scal4(lam[:, i, j] / 2)
        return s, c / scal4(J)


class OrthotropicCLE(_CLE):
    def _constants(self):
        p = self.param
        off = np.array([[0.0, p("l12"), p("l31")], [p("l12"), 0.0, p("l23")], [p("l31"), p("l23"), 0.0]])
        return ([p("lp11"), p("lp22"), p("lp33")], [p("lm11"), p("lm22"), p("lm33")], off,
                [p("mu1"), p("mu2"), p("mu3")])


class CubicCLE(_CLE):
    def _constants(self):
        p = self.param
        off = np.full((3, 3), p("l2"))
        np.fill_diagonal(off, 0.0)
        return [p("lp1")] * 3, [p("lm1")] * 3, off, [p("mu")] * 3
