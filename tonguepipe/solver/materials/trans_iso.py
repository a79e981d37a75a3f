"""Passive fibre of FEBio's ``trans iso Mooney-Rivlin`` (FEUncoupledFiberExpLinear, docs/design/febio-reference.md §1).

Fibre function s(λ̃) = λ̃ dF2/dλ̃ of the deviatoric fibre stretch λ̃ = J^(-1/3)|F a0|:
0 below 1, c3 (exp(c4(λ̃−1)) − 1) on [1, lam_max), c5 λ̃ + c6 above (c6 makes s continuous).
σ̃_f = (1/J) dev(s a⊗a) with a the current unit fibre. ``effective_c3`` applies FEBio 4.6+'s c3 = 0 rule
(c3 := c5/c4·exp(−c4(lam_max − 1)); 0/0 gives NaN exactly as FEBio does).

``point_fibre_like`` / ``point_fibre`` are the same law at one point for the numba element kernels (Voigt D);
the numpy functions are the reference the tests check them against.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from scipy.special import expi

from . import layout as L
from ._jit import JIT, VI, VJ, kd
from .base import FibreLaw
from .tensors import I3, I4, IxI, dev, dyad, scal, scal4, sym_outer


def effective_c3(c3: float, c4: float, c5: float, lam_max: float) -> float:
    """FEBio ≥ 4.6: c3 = 0 means 'slope-continuous toe': c3 = (c5/c4) exp(−c4 (lam_max − 1))."""
    if c3 != 0.0:
        return float(c3)
    with np.errstate(divide="ignore", invalid="ignore"):
        return float(np.float64(c5) / np.float64(c4) * np.exp(-c4 * (lam_max - 1.0)))


def c6_of(c3, c4, c5, lam_max):
    """The constant that makes s continuous at lam_max."""
    return c3 * (np.exp(c4 * (lam_max - 1.0)) - 1.0) - c5 * lam_max


def fibre_kinematics(F: np.ndarray, a0: np.ndarray):
    """J (...), λ̃ (...), current unit fibre a (..., 3) for reference fibres a0 (..., 3) (unit)."""
    J = np.linalg.det(F)
    Fa = np.einsum("...ij,...j->...i", F, a0)
    lam = np.linalg.norm(Fa, axis=-1)
    return J, J ** (-1.0 / 3.0) * lam, Fa / lam[..., None]


def fibre_s_cn(lt, c3, c4, c5, lam_max):
    """s(λ̃) and cn = λ̃ s′ − 2 s (both (...)); c3 must already be the effective c3."""
    lt = np.asarray(lt, dtype=float)
    c6 = c6_of(c3, c4, c5, lam_max)
    e = np.exp(c4 * (lt - 1.0))
    toe = (lt >= 1.0) & (lt < lam_max)
    lin = lt >= lam_max
    s = np.where(toe, c3 * (e - 1.0), np.where(lin, c5 * lt + c6, 0.0))
    cn = np.where(toe, c3 * (2.0 + e * (c4 * lt - 2.0)), np.where(lin, -c5 * lt - 2.0 * c6, 0.0))
    return s, cn


def fibre_energy(lt, c3, c4, c5, lam_max):
    """F2(λ̃) (used for output and tests; c4 > 0 needed for the Ei form)."""
    lt = np.asarray(lt, dtype=float)
    c6 = c6_of(c3, c4, c5, lam_max)

    def toe(x):
        return c3 * np.exp(-c4) * (expi(c4 * x) - expi(c4)) - c3 * np.log(x)

    above = c5 * (lt - lam_max) + c6 * np.log(lt / lam_max) + toe(lam_max)
    return np.where(lt < 1.0, 0.0, np.where(lt < lam_max, toe(np.maximum(lt, 1.0)), above))


def fibre_like_dev(s, cn, a, J):
    """σ = (1/J) dev(s a⊗a) and its consistent deviatoric tangent, given s, cn = λ̃ s′ − 2 s (docs/design/febio-reference.md §1–§2).

    Shared by the passive fibre and the uncoupled active contraction (s → T).
    """
    A = sym_outer(a)
    Ib = np.broadcast_to(I3, A.shape)
    sigma = scal(s / J) * dev(A)
    AI = dyad(A, Ib) + dyad(Ib, A)
    c = scal4(1.0 / J) * (
        scal4(cn) * (dyad(A, A) - AI / 3.0 + IxI / 9.0) + scal4(2.0 * s / 3.0) * (I4 + IxI / 3.0 - AI)
    )
    return sigma, c


def fibre_dev(F, a0, c3, c4, c5, lam_max):
    """Passive fibre σ̃_f (..., 3, 3) and 𝕔_f (..., 3,3,3,3); c3 effective."""
    J, lt, a = fibre_kinematics(F, a0)
    s, cn = fibre_s_cn(lt, c3, c4, c5, lam_max)
    return fibre_like_dev(s, cn, a, J)


@njit(**JIT)
def point_fibre_like(sf, cn, a, J, want_D, s, D):
    """Add (1/J) dev(sf a⊗a) into s and its consistent deviatoric tangent into D (cn = λ̃ sf′ − 2 sf)."""
    for i in range(3):
        for j in range(3):
            s[i, j] += sf / J * (a[i] * a[j] - kd(i, j) / 3.0)
    if not want_D:
        return
    for I in range(6):
        i = VI[I]
        j = VJ[I]
        Aij = a[i] * a[j]
        dij = kd(i, j)
        for M in range(I, 6):
            k = VI[M]
            l = VJ[M]
            Akl = a[k] * a[l]
            dkl = kd(k, l)
            i4 = 0.5 * (kd(i, k) * kd(j, l) + kd(i, l) * kd(j, k))
            AI = Aij * dkl + dij * Akl
            v = (cn * (Aij * Akl - AI / 3.0 + dij * dkl / 9.0) + 2.0 * sf / 3.0 * (i4 + dij * dkl / 3.0 - AI)) / J
            D[I, M] += v
            if M != I:
                D[M, I] += v


@njit(**JIT)
def point_fibre(F, J, a0, prm, want_D, s, D, av):
    """Passive exp-linear fibre at one point; leaves the current unit fibre a in av and returns λ̃."""
    for i in range(3):
        av[i] = F[i, 0] * a0[0] + F[i, 1] * a0[1] + F[i, 2] * a0[2]
    lam = math.sqrt(av[0] * av[0] + av[1] * av[1] + av[2] * av[2])
    for i in range(3):
        av[i] = av[i] / lam
    lt = J ** (-1.0 / 3.0) * lam
    if lt >= 1.0:
        sf, cn = point_s_cn(lt, prm, point_c6(prm))
        point_fibre_like(sf, cn, av, J, want_D, s, D)
    return lt


@njit(**JIT)
def point_c6(prm):
    """c6 of the material parameters ``prm`` (``c6_of`` at one point)."""
    return prm[L.C3] * (math.exp(prm[L.C4] * (prm[L.LAM_MAX] - 1.0)) - 1.0) - prm[L.C5] * prm[L.LAM_MAX]


@njit(**JIT)
def point_s_cn(lt, prm, c6):
    """s(λ̃) and cn = λ̃ s′ − 2 s of a stretched fibre (λ̃ ≥ 1; ``fibre_s_cn`` at one point), c6 = point_c6."""
    c3 = prm[L.C3]
    c4 = prm[L.C4]
    c5 = prm[L.C5]
    if lt < prm[L.LAM_MAX]:
        e = math.exp(c4 * (lt - 1.0))
        return c3 * (e - 1.0), c3 * (2.0 + e * (c4 * lt - 2.0))
    return c5 * lt + c6, -c5 * lt - 2.0 * c6


@njit(**JIT)
def point_fibre_like_tangent(sf, cn, a, J, D):
    """``point_fibre_like``'s tangent loop with its Kronecker factors resolved (the specialised tet4 law,
    ``point.tet4_law``): the same sums wherever a factor is not an exact 0 or 1, so the same values.
    Voigt pairs I ≤ M: both normal, normal-shear, shear-shear."""
    c2s = 2.0 * sf / 3.0
    for I in range(6):
        Aij = a[VI[I]] * a[VJ[I]]
        i = VI[I]
        for M in range(I, 6):
            Akl = a[VI[M]] * a[VJ[M]]
            if M < 3:
                AI = Aij + Akl
                v = (cn * (Aij * Akl - AI / 3.0 + 1.0 / 9.0) + c2s * ((1.0 if i == VI[M] else 0.0) + 1.0 / 3.0 - AI)) / J
            elif I < 3:
                v = (cn * (Aij * Akl - Akl / 3.0) + c2s * (0.0 - Akl)) / J
            else:
                v = (cn * (Aij * Akl) + c2s * (0.5 if I == M else 0.0)) / J
            D[I, M] += v
            if M != I:
                D[M, I] += v


class TransIsoMooneyRivlin(FibreLaw):
    """``trans iso Mooney-Rivlin`` as a law of the numpy framework: any fibre valuator, parameters on load
    curves, active contraction whose ascl is read at the time of the evaluation."""

    uncoupled = True

    def __init__(self, node, build):
        super().__init__(node, build)
        act = node.props.get("active_contraction")
        self.active = build.law(act[0]) if act else None

    def isotropic(self, mp, c1, c2, want_c):
        """The isotropic (matrix) part: Mooney-Rivlin."""
        from . import mooney_rivlin

        return (mooney_rivlin.dev_stress(mp.F, c1, c2),
                mooney_rivlin.dev_tangent(mp.F, c1, c2) if want_c else None)

    def stress_tangent(self, mp, want_c=True):
        v = {k: self.value(k, mp, d) for k, d in (("c1", 0.0), ("c2", 0.0), ("c3", 0.0), ("c4", 0.0),
                                                  ("c5", 0.0), ("lam_max", 1.0))}
        F = mp.F
        a0 = self.fibre_direction(mp)
        s, c = self.isotropic(mp, v["c1"], v["c2"], want_c)
        c3 = effective_c3(v["c3"], v["c4"], v["c5"], v["lam_max"])
        sf, cf = fibre_dev(F, a0, c3, v["c4"], v["c5"], v["lam_max"])
        s = s + sf
        c = None if c is None else c + cf
        if self.active is not None:
            sa, ca = self.active.stress_tangent(mp, a0)
            s = s + sa
            c = None if c is None else c + ca
        return s, c

    def children(self):
        return [] if self.active is None else [self.active]

    def isotropic_energy(self, mp, c1, c2):
        from . import mooney_rivlin

        return mooney_rivlin.energy(mp.F, c1, c2)

    def energy(self, mp):
        v = {k: self.value(k, mp, d) for k, d in (("c1", 0.0), ("c2", 0.0), ("c3", 0.0), ("c4", 0.0),
                                                  ("c5", 0.0), ("lam_max", 1.0))}
        _, lt, _ = fibre_kinematics(mp.F, self.fibre_direction(mp))
        c3 = effective_c3(v["c3"], v["c4"], v["c5"], v["lam_max"])
        return self.isotropic_energy(mp, v["c1"], v["c2"]) + fibre_energy(lt, c3, v["c4"], v["c5"], v["lam_max"])


class TransIsoVerondaWestmann(TransIsoMooneyRivlin):
    """``trans iso Veronda-Westmann`` (FETransIsoVerondaWestmann): the Veronda-Westmann matrix with the same
    exp-linear fibre (FEUncoupledFiberExpLinear) and optional active contraction as trans iso Mooney-Rivlin."""

    def isotropic(self, mp, c1, c2, want_c):
        from . import invariants

        B, B2, I1, I2 = invariants.dev_cauchy_green(mp.F, mp.J)
        W1 = c1 * c2 * np.exp(c2 * (I1 - 3.0))
        return invariants.response(B, B2, I1, I2, mp.J, W1, -0.5 * c1 * c2, c2 * W1, want_c)

    def isotropic_energy(self, mp, c1, c2):
        from . import invariants

        _, _, I1, I2 = invariants.dev_cauchy_green(mp.F, mp.J)
        return c1 * (np.exp(c2 * (I1 - 3.0)) - 1.0) - c1 * c2 * (I2 - 3.0) / 2.0
