"""FEBio's ``isotropic elastic`` (FEIsotropicElastic, St Venant-Kirchhoff) and ``isotropic Hencky`` (FEIsoHencky).

isotropic elastic: S = λ tr(E) I + 2μ E, W = λ/2 (tr E)² + μ E:E; σ = (1/J)[(λ tr E − μ) B + μ B²];
𝕔 = (1/J)[λ B⊗B + 2μ B⊙B].
isotropic Hencky: h = ½ ln B (spectral), σ = (2μ/J) h + (λ ln J/J) I, W = λ/2 (tr H)² + μ H:H with H the
right Hencky strain; FEBio's tangent is the small-strain form (λ/J) I⊗I + (2μ/J) 𝕀, which is NOT the
linearisation of the stress away from F = I (we reproduce FEBio).
"""

from __future__ import annotations

import math

import numpy as np

from .base import Law
from .febio_eigen import tred2_tql2
from .tensors import I3, I4, IxI, dyad, odot, scal, scal4, trace


def _lame(E, v):
    return v * E / ((1 + v) * (1 - 2 * v)), 0.5 * E / (1 + v)


class IsotropicElastic(Law):
    def stress_tangent(self, mp, want_c=True):
        lam, mu = _lame(self.value("E", mp), self.value("v", mp))
        Ji = 1.0 / mp.J
        B = mp.F @ np.swapaxes(mp.F, -1, -2)
        trE = 0.5 * (trace(B) - 3.0)
        s = B * scal(Ji * (lam * trE - mu)) + (B @ B) * scal(Ji * mu)
        if not want_c:
            return s, None
        return s, scal4(Ji * lam) * dyad(B, B) + scal4(Ji * 2.0 * mu) * odot(B, B)

    def energy(self, mp):
        lam, mu = _lame(self.value("E", mp), self.value("v", mp))
        E = 0.5 * (np.swapaxes(mp.F, -1, -2) @ mp.F - I3)
        return 0.5 * lam * trace(E) ** 2 + mu * np.einsum("nij,nij->n", E, E)


def _hencky(M: np.ndarray) -> np.ndarray:
    """½ ln M of a symmetric positive definite M (N, 3, 3)."""
    l2, v = np.linalg.eigh(M)
    return np.einsum("nik,nk,njk->nij", v, 0.5 * np.log(l2), v)


def left_hencky(F: np.ndarray) -> np.ndarray:
    """h = ½ ln B (N, 3, 3) as FEBio's LeftHencky forms it: B = F Fᵀ in FEElasticMaterialPoint's order,
    FEBio's eigen2 (Householder and QL, febio_eigen.py) and Σ_k (v_k⊗v_k ln l_k)/2 in eigenvector order.
    LAPACK's eigenvectors differ in the last bits where eigenvalues repeat (uniaxial stretch), enough to
    change a Newton iteration's line search late in a run (ma73); one matrix at a time, in Python."""
    out = np.empty((len(F), 3, 3))
    for n, f in enumerate(F.tolist()):
        r0, r1, r2 = f
        b = (r0[0] * r0[0] + r0[1] * r0[1] + r0[2] * r0[2], r1[0] * r1[0] + r1[1] * r1[1] + r1[2] * r1[2],
             r2[0] * r2[0] + r2[1] * r2[1] + r2[2] * r2[2], r0[0] * r1[0] + r0[1] * r1[1] + r0[2] * r1[2],
             r1[0] * r2[0] + r1[1] * r2[1] + r1[2] * r2[2], r0[0] * r2[0] + r0[1] * r2[1] + r0[2] * r2[2])
        lams, vecs = tred2_tql2(*b)
        h = [0.0] * 6        # xx, yy, zz, xy, yz, xz
        for k in range(3):
            x, y, z = vecs[k]
            g = math.log(lams[k])
            for i, d in enumerate((x * x, y * y, z * z, x * y, y * z, x * z)):
                h[i] += d * g * 0.5
        xx, yy, zz, xy, yz, xz = h
        out[n] = ((xx, xy, xz), (xy, yy, yz), (xz, yz, zz))
    return out


class IsotropicHencky(Law):
    consistent_tangent = False     # FEBio's tangent is the small-strain one (see the module docstring)

    def stress_tangent(self, mp, want_c=True):
        lam, mu = _lame(self.value("E", mp), self.value("v", mp))
        J = mp.J
        h = left_hencky(mp.F)
        s = h * scal(2 * mu / J) + scal(lam * np.log(J) / J) * I3
        if not want_c:
            return s, None
        return s, scal4(lam / J) * IxI + scal4(2 * mu / J) * I4

    def energy(self, mp):
        lam, mu = _lame(self.value("E", mp), self.value("v", mp))
        H = _hencky(np.swapaxes(mp.F, -1, -2) @ mp.F)
        return 0.5 * lam * trace(H) ** 2 + mu * np.einsum("nij,nij->n", H, H)
