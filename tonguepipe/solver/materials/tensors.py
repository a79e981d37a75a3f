"""Batched tensor algebra for the reference (pure numpy) material path.

Every function works on stacks: a "2-tensor" is an array (..., 3, 3), a "4-tensor" is (..., 3, 3, 3, 3).
The spatial tangent of FEBio (docs/design/febio-reference.md §0) is written with the same building blocks FEBio names:
``dyad(A, B)`` = A⊗B, ``odot(A, B)`` = A⊙B (the symmetrised "4s" product), ``I4`` = 𝕀, ``IxI`` = I⊗I.
Voigt order everywhere in the solver is FEBio's: [xx, yy, zz, xy, yz, xz].
"""

from __future__ import annotations

import numpy as np

I3 = np.eye(3)

#: Voigt index pairs in FEBio's order [xx, yy, zz, xy, yz, xz].
VOIGT_PAIRS = ((0, 0), (1, 1), (2, 2), (0, 1), (1, 2), (0, 2))


def dyad(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """(A⊗B)_ijkl = A_ij B_kl."""
    return np.einsum("...ij,...kl->...ijkl", A, B)


def odot(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """(A⊙B)_ijkl = ½(A_ik B_jl + A_il B_jk); odot(I, I) is the symmetric identity 𝕀."""
    return 0.5 * (np.einsum("...ik,...jl->...ijkl", A, B) + np.einsum("...il,...jk->...ijkl", A, B))


IxI = dyad(I3, I3)
I4 = odot(I3, I3)


def trace(A: np.ndarray) -> np.ndarray:
    """tr A, shape (...)."""
    return np.einsum("...ii->...", A)


def dev(A: np.ndarray) -> np.ndarray:
    """Deviator A − (tr A / 3) I."""
    return A - trace(A)[..., None, None] / 3.0 * I3


def sym_outer(a: np.ndarray) -> np.ndarray:
    """a⊗a for vectors (..., 3) -> (..., 3, 3)."""
    return a[..., :, None] * a[..., None, :]


def ddot4(C: np.ndarray, d: np.ndarray) -> np.ndarray:
    """C : d, (..., 3,3,3,3) with (..., 3,3) -> (..., 3, 3)."""
    return np.einsum("...ijkl,...kl->...ij", C, d)


def to_voigt6x6(C: np.ndarray) -> np.ndarray:
    """4-tensor with minor symmetries -> (..., 6, 6) in FEBio's Voigt order (tensor components, no 2s)."""
    out = np.empty(C.shape[:-4] + (6, 6))
    for I, (i, j) in enumerate(VOIGT_PAIRS):
        for J, (k, l) in enumerate(VOIGT_PAIRS):
            out[..., I, J] = C[..., i, j, k, l]
    return out


def to_voigt6(s: np.ndarray) -> np.ndarray:
    """Symmetric 2-tensor (..., 3, 3) -> (..., 6) [xx, yy, zz, xy, yz, xz]."""
    return np.stack([s[..., i, j] for i, j in VOIGT_PAIRS], axis=-1)


def scal(x: np.ndarray) -> np.ndarray:
    """Broadcast a (...) scalar against (..., 3, 3)."""
    return np.asarray(x)[..., None, None]


def scal4(x: np.ndarray) -> np.ndarray:
    """Broadcast a (...) scalar against (..., 3, 3, 3, 3)."""
    return np.asarray(x)[..., None, None, None, None]


# --- FEBio's tens4ds building blocks, by FEBio's names (FECore/tens4ds.hpp), so laws read as FEBio's do
def dyad1s(A: np.ndarray, B: np.ndarray | None = None) -> np.ndarray:
    """FEBio dyad1s: A⊗A, or A⊗B + B⊗A."""
    return dyad(A, A) if B is None else dyad(A, B) + dyad(B, A)


def dyad4s(A: np.ndarray, B: np.ndarray | None = None) -> np.ndarray:
    """FEBio dyad4s: A⊙A, or A⊙B + B⊙A."""
    return odot(A, A) if B is None else odot(A, B) + odot(B, A)


def ddot44(C: np.ndarray, D: np.ndarray) -> np.ndarray:
    """(C : D)_ijkl = C_ijmn D_mnkl."""
    return np.einsum("...ijmn,...mnkl->...ijkl", C, D)


def ddots(C: np.ndarray, D: np.ndarray) -> np.ndarray:
    """FEBio ddots: C:D + D:C."""
    return ddot44(C, D) + ddot44(D, C)


def trace4(C: np.ndarray) -> np.ndarray:
    """FEBio tens4ds::tr: C_iijj, shape (...)."""
    return np.einsum("...iijj->...", C)


def deviatoric_tangent(c: np.ndarray, s: np.ndarray) -> np.ndarray:
    """The deviatoric spatial tangent of an uncoupled law from the tangent c and stress s of its fictitious
    (distortional) part, as FEBio's uncoupled laws write it:
    c − ⅓(c:I⊗I + I⊗I:c − I⊗I tr(c)/3) + ⅔((𝕀 − I⊗I/3) tr s − (dev s ⊗ I + I ⊗ dev s))."""
    Ib = np.broadcast_to(I3, s.shape)
    return (c - (ddots(c, IxI) - scal4(trace4(c) / 3.0) * IxI) / 3.0
            + 2.0 / 3.0 * (scal4(trace(s)) * (I4 - IxI / 3.0) - dyad1s(dev(s), Ib)))
