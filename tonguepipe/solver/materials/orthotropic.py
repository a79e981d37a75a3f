"""FEBio's orthotropic laws on the local axes Q (columns a0_1, a0_2, a0_3: the ``mat_axis``), with the
"texture" K_i = a0_i·C a0_i, L_i = a0_i·C² a0_i, a_i = F a0_i/√K_i, A_i = a_i⊗a_i and Lamé constants from the
engineering constants (μ1 = G12 + G31 − G23, μ2 = G12 − G31 + G23, μ3 = −G12 + G31 + G23; λ = the inverse of
the compliance matrix less 2μ_i on the diagonal):

* ``orthotropic elastic`` (FEOrthoElastic, coupled): σ = (1/2J) Σ_i [2μ_i K_i sym(A_i(B − I))
  + Σ_j λ_ij ((K_i − 1) K_j A_j + (K_j − 1) K_i A_i)/2];  𝕔 = (1/J) Σ_i [μ_i K_i (A_i⊙B + B⊙A_i)
  + Σ_j λ_ij K_i K_j (A_i⊗A_j + A_j⊗A_i)/2].
* ``Fung orthotropic`` (FEFungOrthotropic, uncoupled): the same on C̃, B̃ and F̃ = J^(−1/3) F, times e^Q/… with
  Q = (1/4c) Σ_i [2μ_i (L_i − 2K_i + 1) + Σ_j λ_ij (K_i − 1)(K_j − 1)]: σ̃ = dev(e^Q s/(2J)) and
  𝕔̃ = projection of (e^Q/J) 𝕔_0 + (2J/(c e^Q)) s̃⊗s̃ with s̃ = e^Q s/(2J).
* ``Fung-ortho-compressible`` (FEFungOrthoCompressible, coupled): the same on C, B, F plus k ln J / J I, and
  k/J (I⊗I − 2 ln J 𝕀) in the tangent.
"""

from __future__ import annotations

import numpy as np

from .base import Law
from .tensors import I3, I4, IxI, dev, deviatoric_tangent, dyad1s, dyad4s, scal, scal4

_PARAMS = ("E1", "E2", "E3", "G12", "G23", "G31", "v12", "v23", "v31")


def lame(E1, E2, E3, G12, G23, G31, v12, v23, v31):
    """(λ (3, 3), μ (3,)) as FEBio's Validate/EvaluateLameCoefficients."""
    mu = np.array([G12 + G31 - G23, G12 - G31 + G23, -G12 + G31 + G23])
    comp = np.array([[1.0 / E1, -v12 / E1, -v31 / E3],
                     [-v12 / E1, 1.0 / E2, -v23 / E2],
                     [-v31 / E3, -v23 / E2, 1.0 / E3]])
    lam = np.linalg.inv(comp)
    lam[np.diag_indices(3)] -= 2.0 * mu
    return lam, mu


def check_poisson(E1, E2, E3, v12, v23, v31) -> None:
    """FEBio's Validate: v12 <= √(E1/E2), v23 <= √(E2/E3), v31 <= √(E3/E1)."""
    for name, v, lim in (("v12", v12, np.sqrt(E1 / E2)), ("v23", v23, np.sqrt(E2 / E3)),
                         ("v31", v31, np.sqrt(E3 / E1))):
        if v > lim:
            raise ValueError(f"invalid value for {name}: it must be <= {lim:g}")


def texture(F: np.ndarray, Q: np.ndarray):
    """K (N, 3), L (N, 3), A (3 × (N, 3, 3)) for the deformation F (or F̃) and the axes Q."""
    C = np.swapaxes(F, -1, -2) @ F
    C2 = C @ C
    K = np.einsum("nji,njk,nki->ni", Q, C, Q)
    L = np.einsum("nji,njk,nki->ni", Q, C2, Q)
    a = np.einsum("nij,njk->nik", F, Q) / np.sqrt(K)[:, None, :]     # columns a_i
    A = [np.einsum("ni,nj->nij", a[:, :, i], a[:, :, i]) for i in range(3)]
    return K, L, A


def _sym(M):
    return 0.5 * (M + np.swapaxes(M, -1, -2))


def _base(F, Q, lam, mu, want_c):
    """s0 = Σ_i [2μ_i K_i sym(A_i(B − I)) + Σ_j λ_ij (...)/2] and 𝕔_0 (un-scaled), plus Q's exponent sum."""
    K, L, A = texture(F, Q)
    B = F @ np.swapaxes(F, -1, -2)
    bmi = B - I3
    s = np.zeros_like(B)
    c = np.zeros(B.shape + (3, 3)) if want_c else None
    q = np.zeros(len(F))
    for i in range(3):
        s = s + _sym(A[i] @ bmi) * scal(2.0 * mu[i] * K[:, i])
        q = q + 2 * mu[i] * (L[:, i] - 2 * K[:, i] + 1)
        for j in range(3):
            s = s + lam[i, j] * ((K[:, i] - 1) * K[:, j])[:, None, None] * A[j] / 2.0 \
                + lam[i, j] * ((K[:, j] - 1) * K[:, i])[:, None, None] * A[i] / 2.0
            q = q + lam[i, j] * (K[:, i] - 1) * (K[:, j] - 1)
        if want_c:
            c = c + scal4(mu[i] * K[:, i]) * dyad4s(A[i], B)
            for j in range(3):
                c = c + scal4(lam[i, j] * K[:, i] * K[:, j]) * dyad1s(A[i], A[j]) / 2.0
    return s, c, q


class _Ortho(Law):
    def __init__(self, node, build):
        super().__init__(node, build)
        p = {k: self.param(k, 0.0) for k in _PARAMS}
        check_poisson(p["E1"], p["E2"], p["E3"], p["v12"], p["v23"], p["v31"])
        self.lam, self.mu = lame(*(p[k] for k in _PARAMS))


class OrthoElastic(_Ortho):
    def stress_tangent(self, mp, want_c=True):
        s, c, _ = _base(mp.F, self.local_axes(mp), self.lam, self.mu, want_c)
        J = mp.J
        return s / scal(2.0 * J), (None if c is None else c / scal4(J))

    def energy(self, mp):
        Q = self.local_axes(mp)
        E = 0.5 * (np.swapaxes(mp.F, -1, -2) @ mp.F - I3)
        AE = np.einsum("nji,njk,nki->ni", Q, E, Q)
        AE2 = np.einsum("nji,njk,nki->ni", Q, E @ E, Q)
        w = (self.mu * AE2).sum(axis=1)
        return w + 0.5 * np.einsum("ni,ij,nj->n", AE, self.lam, AE)


class FungOrthotropic(_Ortho):
    uncoupled = True

    def stress_tangent(self, mp, want_c=True):
        J = mp.J
        Fd = mp.F * scal(J ** (-1.0 / 3.0))
        s0, c0, q = _base(Fd, self.local_axes(mp), self.lam, self.mu, want_c)
        eQ = np.exp(q / (4.0 * self.param("c")))
        sd = s0 * scal(eQ / (2.0 * J))
        if not want_c:
            return dev(sd), None
        C = c0 * scal4(eQ / J) + scal4(2 * J / self.param("c") / eQ) * dyad1s(sd)
        return dev(sd), deviatoric_tangent(C, sd)

    def energy(self, mp):
        Q = self.local_axes(mp)
        Fd = mp.F * scal(mp.J ** (-1.0 / 3.0))
        E = 0.5 * (np.swapaxes(Fd, -1, -2) @ Fd - I3)
        AE = np.einsum("nji,njk,nki->ni", Q, E, Q)
        AE2 = np.einsum("nji,njk,nki->ni", Q, E @ E, Q)
        eq = 2 * (self.mu * AE2).sum(axis=1) + np.einsum("ni,ij,nj->n", AE, self.lam, AE)
        c = self.param("c")
        return 0.5 * c * (np.exp(eq / c) - 1.0)


class FungOrthoCompressible(_Ortho):
    def stress_tangent(self, mp, want_c=True):
        J = mp.J
        k = self.param("k")
        s0, c0, q = _base(mp.F, self.local_axes(mp), self.lam, self.mu, want_c)
        eQ = np.exp(q / (4.0 * self.param("c")))
        s = s0 * scal(eQ / (2.0 * J))
        sig = s + scal(k * np.log(J) / J) * I3
        if not want_c:
            return sig, None
        C = c0 * scal4(eQ / J) + scal4(2 * J / self.param("c") / eQ) * dyad1s(s)
        C = C + scal4(k / J) * (IxI - scal4(2 * np.log(J)) * I4)
        return sig, C

    def energy(self, mp):
        Q = self.local_axes(mp)
        E = 0.5 * (np.swapaxes(mp.F, -1, -2) @ mp.F - I3)
        AE = np.einsum("nji,njk,nki->ni", Q, E, Q)
        AE2 = np.einsum("nji,njk,nki->ni", Q, E @ E, Q)
        eq = 2 * (self.mu * AE2).sum(axis=1) + np.einsum("ni,ij,nj->n", AE, self.lam, AE)
        c = self.param("c")
        return 0.5 * c * (np.exp(eq / c) - 1.0) + 0.5 * self.param("k") * np.log(mp.J) ** 2
