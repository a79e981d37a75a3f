"""The reactive plastic damage point update, stress and secant tangent of plastic_damage.py compiled by numba: the
same steps in the same order (plastic_damage.py stays the reference; tests/test_solver_plasticity.py checks
that both agree), on plasticity_jit's base laws, yield criteria and yield-surface normal. Damage criteria:
none (0), ``DC octahedral shear strain`` (1), ``DC max normal Lagrange strain`` (2); CDFs: none (0),
``CDF Weibull`` (1: α, μ, ploc), ``CDF step`` (2: μ), ``CDF quintic`` (3: μmin, μmax). Other choices run the
numpy reference.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ._jit import JIT
from .plasticity_jit import (
    _sym,
    _trace,
    base_stress,
    criterion,
    multiplier_step,
    quadratic_roots,
    return_start,
    spatial_secant,
    strain_perturbations,
    stretch_of_strain,
    trial,
    update_start,
    viscous,
)

DAMAGE_CRITERIA = {"DC octahedral shear strain": 1, "DC max normal Lagrange strain": 2}
CDFS = {"CDF Weibull": (1, ("alpha", "mu", "ploc")), "CDF step": (2, ("mu",)),
        "CDF quintic": (3, ("mumin", "mumax"))}


@njit(**JIT)
def damage_criterion(F, kind):
    E = 0.5 * (F.T @ F - np.eye(3))
    if kind == 1:
        d = E - _trace(E) / 3 * np.eye(3)
        return math.sqrt(np.sum(d * d) * (2.0 / 3.0))
    return np.linalg.eigvalsh(E)[2]


@njit(**JIT)
def cdf(X, kind, q):
    if kind == 1:
        if X > q[2]:
            return 1 - math.exp(-((max(X - q[2], 0.0) / q[1]) ** q[0]))
        return 0.0
    if kind == 2:
        return 1.0 if X > q[0] else 0.0
    if X <= q[0]:
        return 0.0
    if X >= q[1]:
        return 1.0
    x = (X - q[0]) / (q[1] - q[0])
    return x ** 3 * (10 - 15 * x + 6 * x * x)


@njit(**JIT)
def return_map(Fe, Ue, R, Fus, Ky, rtol, iso, kind, p1, p2, ctype, beta):
    """FEBio 4.11's three-step return map of FEReactivePlasticDamage: F_v."""
    I = np.eye(3)
    conv = False
    it = 0
    lam = 0.0
    Fv, Nv, Nvmag, bet, ImN = return_start(Fe, kind, p1, p2, ctype, beta)
    phis, lams = np.zeros(3), np.zeros(3)          # (φ, λ) of the first three iterations
    while not conv:
        it += 1
        phi = criterion(base_stress(Fv, kind, p1, p2), ctype, beta) - Ky
        if it <= 3:
            phis[it - 1], lams[it - 1] = phi, lam
        dlam = multiplier_step(phi, Ue, Nv, Nvmag, ImN, bet, iso)
        lam += dlam
        if it == 3:
            phi0, phi1, phi2 = phis
            _, lam1, lam2 = lams
            c = phi0
            d = lam1 * lam2 * (lam1 - lam2)
            if d == 0:
                lam = 0.0 if lam1 * lam2 == 0 else lam2
            else:
                a = (lam2 * (phi1 - phi0) - lam1 * (phi2 - phi0)) / d
                b = ((phi2 - phi0) * lam1 * lam1 - (phi1 - phi0) * lam2 * lam2) / d
                d = b * b - 4 * a * c
                if d >= 0:
                    if a != 0:
                        r1, r2 = quadratic_roots(a, b, d)
                        lam = r1 if abs(r1) < abs(r2) else r2
                    elif b != 0:
                        lam = -c / b
                    else:
                        lam = 0.0
                elif a != 0:
                    lam = -b / (2 * a)
                else:
                    lam = 0.0
            conv = True
        ImN, bet, Fv = viscous(I, Nv, lam, Nvmag, iso, Fus, Ue, R, bet)
        if abs(dlam) <= rtol * abs(lam):
            conv = True
        if abs(lam) <= rtol * rtol:
            conv = True
    return Fv


@njit(**JIT)
def update(S, F, Ky, fw, rtol, iso, kind, p1, p2, ctype, beta):
    """ElasticDeformationGradient at one point; S = (Fus, Fvs, Ku, Kv, wy, byld, byldt, di) of the point."""
    Fus, Fvs, Ku, Kv, wy, byld, byldt, di = S
    n = len(Ky)
    R, Fsi = update_start(F)
    for i in range(n):
        Fe, Ue, K = trial(F, Fus[i], kind, p1, p2, ctype, beta)
        Kv[i] = K
        if K - Ky[i] <= rtol * Ky[i]:
            Fvs[i] = Fus[i]
            continue
        if K > Ku[i] and Ku[i] < Ky[i] * (1 + rtol):
            if not byldt[i]:
                byldt[i] = True
                wy[i] = (1.0 - di[i]) * fw[i]
        elif not byld[i]:
            byldt[i] = False
            wy[i] = 0.0
        Fv = return_map(Fe, Ue, R, Fus[i], Ky[i], rtol, iso, kind, p1, p2, ctype, beta)
        Kv[i] = criterion(base_stress(Fv, kind, p1, p2), ctype, beta)
        Fvs[i] = Fsi @ Fv


@njit(**JIT)
def damage_update(S, D, F, Ky, fw, rtol, iso, kind, p1, p2, ctype, beta, dmg):
    """UpdateSpecializedMaterialPoints; D = (Eyt, Eym, dy, d, E) with E = [Etrial, Emax] of the point;
    dmg = (y criterion, y cdf, e criterion, e cdf) codes and the CDF parameters qy, qe."""
    update(S, F, Ky, fw, rtol, iso, kind, p1, p2, ctype, beta)
    Fus, Fvs, Ku, Kv, wy, byld, byldt, di = S
    Eyt, Eym, dy, d, E = D
    ycrit, ycdf, ecrit, ecdf, qy, qe = dmg
    n = len(Ky)
    if ecrit != 0:
        E[0] = damage_criterion(F, ecrit)
    Es = max(E[0], E[1])
    de = cdf(Es, ecdf, qe) if ecdf != 0 else 0.0
    for i in range(n):
        if not byldt[i]:
            di[i] = de
            d[i] = de * fw[i]
        else:
            if ycrit != 0:
                Eyt[i] = damage_criterion(np.linalg.inv(Fvs[i]), ycrit)
            Ey = max(Eyt[i], Eym[i])
            dyi = cdf(Ey, ycdf, qy) if ycdf != 0 else 0.0
            dy[i] = dyi
            wy[i] = (1.0 - dyi) * (1.0 - di[i]) * fw[i]
            d[i] = (di[i] + dyi * (1.0 - di[i])) * fw[i]
    di[n] = de
    d[n] = de * fw[n]


@njit(**JIT)
def stress(S, d, F, Ky, fw, rtol, iso, kind, p1, p2, ctype, beta):
    update(S, F, Ky, fw, rtol, iso, kind, p1, p2, ctype, beta)
    Fvs, wy = S[1], S[4]
    n = len(Ky)
    intact = 1.0 - (np.sum(wy) + np.sum(d[:n])) - d[n]
    s = base_stress(F, kind, p1, p2) * intact
    for i in range(n):
        s = s + base_stress(F @ Fvs[i], kind, p1, p2) * wy[i]
    return s


@njit(**JIT)
def pk2(S, d, E, Ky, fw, rtol, iso, kind, p1, p2, ctype, beta):
    U, Ui, J = stretch_of_strain(E)
    s = stress(S, d, U, Ky, fw, rtol, iso, kind, p1, p2, ctype, beta)
    return _sym(Ui @ s @ Ui) * J


@njit(**JIT)
def secant(S, d, F, Ky, fw, rtol, iso, kind, p1, p2, ctype, beta):
    J = np.linalg.det(F)
    E = 0.5 * (F.T @ F - np.eye(3))
    S0 = pk2(S, d, E, Ky, fw, rtol, iso, kind, p1, p2, ctype, beta)
    S_kl = np.empty((6, 3, 3))
    for m, Em in enumerate(strain_perturbations(E)):   # in this order: each pk2 updates the point state
        S_kl[m] = pk2(S, d, Em, Ky, fw, rtol, iso, kind, p1, p2, ctype, beta)
    return spatial_secant(F, J, S0, S_kl)


@njit(**JIT)
def points(Fus, Fvs, Ku, Kv, wy, byld, byldt, di, Eyt, Eym, dy, d, Etrial, Emax, F, Ky, fw, rtol, iso, kind,
           p1, p2, ctype, beta, ycrit, ycdf, ecrit, ecdf, qy, qe, want_c):
    """σ (N, 3, 3) and, with want_c, the secant tangents of N points (state arrays (N, ...), mutated)."""
    N = F.shape[0]
    s = np.empty((N, 3, 3))
    c = np.empty((N if want_c else 0, 3, 3, 3, 3))
    dmg = (ycrit, ycdf, ecrit, ecdf, qy, qe)
    for p in range(N):
        S = (Fus[p], Fvs[p], Ku[p], Kv[p], wy[p], byld[p], byldt[p], di[p])
        E = np.array([Etrial[p], Emax[p]])
        Fp = F[p].copy()
        damage_update(S, (Eyt[p], Eym[p], dy[p], d[p], E), Fp, Ky, fw, rtol, iso, kind, p1, p2, ctype, beta,
                      dmg)
        Etrial[p] = E[0]
        s[p] = stress(S, d[p], Fp, Ky, fw, rtol, iso, kind, p1, p2, ctype, beta)
    if want_c:
        for p in range(N):
            S = (Fus[p], Fvs[p], Ku[p], Kv[p], wy[p], byld[p], byldt[p], di[p])
            c[p] = secant(S, d[p], F[p].copy(), Ky, fw, rtol, iso, kind, p1, p2, ctype, beta)
    return s, c
