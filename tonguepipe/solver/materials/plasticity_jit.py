"""The reactive plasticity point update, stress and secant tangent of plasticity.py compiled by numba: the same
steps in the same order (plasticity.py stays the reference; tests/test_solver_plasticity.py checks that both
agree), for the base laws neo-Hookean (0), isotropic elastic (1) and natural neo-Hookean (2) and the yield
criteria von Mises (0) and Deshpande-Fleck (1). FEBio's return map calls the base law thousands of times per
step, which numpy's per-call overhead makes slow.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ._jit import JIT

EPS = np.finfo(np.float64).eps


@njit(**JIT)
def _eye():
    return np.eye(3)


@njit(**JIT)
def _sym(A):
    return 0.5 * (A + A.T)


@njit(**JIT)
def right_stretch(F, inverse):
    l2, v = np.linalg.eigh(F.T @ F)
    U = np.zeros((3, 3))
    for k in range(3):
        f = 1.0 / math.sqrt(l2[k]) if inverse else math.sqrt(l2[k])
        for i in range(3):
            for j in range(3):
                U[i, j] += v[i, k] * f * v[j, k]
    return U


@njit(**JIT)
def _trace(A):
    return A[0, 0] + A[1, 1] + A[2, 2]


@njit(**JIT)
def base_stress(F, kind, p1, p2):
    """σ of the base law: 0 neo-Hookean (μ, λ), 1 isotropic elastic (λ, μ), 2 natural neo-Hookean (k, μ)."""
    J = np.linalg.det(F)
    I = _eye()
    if kind == 0:
        return (p1 / J) * (F @ F.T - I) + (p2 * math.log(J) / J) * I
    if kind == 1:
        Ji = 1.0 / J
        B = F @ F.T
        return B * (Ji * (p1 * (0.5 * (_trace(B) - 3.0)) - p2)) + (B @ B) * (Ji * p2)
    l2, v = np.linalg.eigh(F @ F.T)
    h = np.zeros((3, 3))
    for k in range(3):
        f = math.log(l2[k]) / 2
        for i in range(3):
            for j in range(3):
                h[i, j] += v[i, k] * f * v[j, k]
    K1 = _trace(h)
    hdev = h - (K1 / 3) * I
    K2 = math.sqrt(np.sum(hdev * hdev))
    Phi = hdev / K2 if K2 != 0 else np.zeros((3, 3))
    return (I * (p1 * K1) + Phi * (2 * p2 * K2)) / J


@njit(**JIT)
def _add4(A, B, out, w, odot):
    """out += w A⊗B (A_ij B_kl), or where ``odot`` w A⊙B (½(A_ik B_jl + A_il B_jk))."""
    for i in range(3):
        for j in range(3):
            for k in range(3):
                for l in range(3):
                    if odot:
                        out[i, j, k, l] += w * 0.5 * (A[i, k] * B[j, l] + A[i, l] * B[j, k])
                    else:
                        out[i, j, k, l] += w * A[i, j] * B[k, l]


@njit(**JIT)
def base_tangent(F, kind, p1, p2):
    J = np.linalg.det(F)
    I = _eye()
    c = np.zeros((3, 3, 3, 3))
    if kind == 0:
        lnJ = math.log(J)
        _add4(I, I, c, p2 / J, False)
        _add4(I, I, c, 2.0 * (p1 - p2 * lnJ) / J, True)
        return c
    if kind == 1:
        Ji = 1.0 / J
        B = F @ F.T
        _add4(B, B, c, Ji * p1, False)
        _add4(B, B, c, Ji * 2.0 * p2, True)
        return c
    k, mu = p1, p2
    l2, v = np.linalg.eigh(F @ F.T)
    l2 = l2.copy()
    eps = 1e-12
    d01 = abs(l2[0] - l2[1])
    d12 = abs(l2[1] - l2[2])
    d02 = abs(l2[0] - l2[2])
    if d01 < eps:
        l2[1] = l2[0]
    if d02 < eps:
        l2[2] = l2[0]
    if d12 < eps:
        l2[2] = l2[1]
    lnl = np.log(np.sqrt(l2))
    a = np.zeros((3, 3, 3))
    for m in range(3):
        for i in range(3):
            for j in range(3):
                a[m, i, j] = v[i, m] * v[j, m]
    c1, c2, c3 = 3 * k + 4 * mu, 3 * k - 2 * mu, 3 * k + mu
    s = np.zeros(3)
    ss = np.zeros(3)
    ds = np.zeros(3)
    for i in range(3):
        j, m = (i + 1) % 3, (i + 2) % 3
        s[i] = (c1 * lnl[i] + c2 * (lnl[j] + lnl[m])) / (3 * J)
        ss[i] = (c1 * (1 - 2 * lnl[i]) - 2 * c2 * (lnl[j] + lnl[m])) / (3 * J)
    ddW = c2 / (3 * J)
    for i in range(3):
        j, m = (i + 1) % 3, (i + 2) % 3
        if l2[j] != l2[m]:
            ds[i] = 2 * (l2[m] * s[j] - l2[j] * s[m]) / (l2[j] - l2[m])
        else:
            ds[i] = (6 * mu - 4 * c3 * lnl[j] - 2 * c2 * lnl[i]) / (3 * J)
    for i in range(3):
        _add4(a[i], a[i], c, ss[i], False)
    for i in range(3):
        j, m = (i + 1) % 3, (i + 2) % 3
        _add4(a[j], a[m], c, ddW, False)
        _add4(a[m], a[j], c, ddW, False)
        _add4(a[j], a[m], c, ds[i], True)
        _add4(a[m], a[j], c, ds[i], True)
    return c


@njit(**JIT)
def _vms(s):
    return math.sqrt(((s[0, 0] - s[1, 1]) ** 2 + (s[1, 1] - s[2, 2]) ** 2 + (s[2, 2] - s[0, 0]) ** 2
                      + 6 * (s[0, 1] ** 2 + s[1, 2] ** 2 + s[0, 2] ** 2)) / 2)


@njit(**JIT)
def criterion(s, ctype, beta):
    se = _vms(s)
    if ctype == 0:
        return se
    sm = _trace(s) / 3
    return math.sqrt((se * se + (3 * beta * sm) ** 2) / (1 + beta * beta))


@njit(**JIT)
def criterion_tangent(s, ctype, beta):
    I = _eye()
    se = _vms(s)
    dev = s - _trace(s) / 3.0 * I
    if ctype == 0:
        return dev * (1.5 / se) if se > EPS else I
    sm = _trace(s) / 3
    return (dev / 2 + I * (beta * beta * sm)) * (3 / (math.sqrt(se * se + (3 * beta * sm) ** 2)
                                                      * math.sqrt(1 + beta * beta)))


@njit(**JIT)
def normal(F, kind, p1, p2, ctype, beta):
    s = base_stress(F, kind, p1, p2)
    c = base_tangent(F, kind, p1, p2)
    dPhi = criterion_tangent(s, ctype, beta)
    dPs = dPhi @ s
    M = dPs * 2 - _trace(dPs) * _eye()
    for i in range(3):
        for j in range(3):
            acc = 0.0
            for k in range(3):
                for l in range(3):
                    acc += c[i, j, k, l] * dPhi[k, l]
            M[i, j] += acc
    Ui = right_stretch(F, True)
    R = F @ Ui
    return _sym(R.T @ M @ R @ Ui)


@njit(**JIT)
def return_start(Fe, kind, p1, p2, ctype, beta):
    """The return map's state at λ = 0: F_v = F_e, the yield-surface normal N_v there (its direction for
    every λ) and |N_v|, β = 1 and I − λ N̂ = I."""
    Nv = normal(Fe, kind, p1, p2, ctype, beta)
    return Fe.copy(), Nv, math.sqrt(np.sum(Nv * Nv)), 1.0, _eye()


@njit(**JIT)
def trial(F, Fu, kind, p1, p2, ctype, beta):
    """A family's elastic trial at F from its last yield state F_u: F_e = F·F_u, U_e and the criterion K."""
    Fe = F @ Fu
    return Fe, right_stretch(Fe, False), criterion(base_stress(Fe, kind, p1, p2), ctype, beta)


@njit(**JIT)
def multiplier_step(phi, Ue, Nv, Nvmag, ImN, bet, iso):
    """The Newton correction dλ of the return map's multiplier at φ (FEBio's dU and its trace)."""
    dU = -(Ue @ Nv) * (bet / Nvmag)
    if iso:
        dU = dU + (Ue @ ImN) * (_trace(np.linalg.inv(ImN) @ Nv / Nvmag) * bet / 3.0)
    return -phi / _trace(Nv @ dU.T)


@njit(**JIT)
def viscous(I, Nv, lam, Nvmag, iso, Fus, Ue, R, bet):
    """(I − λ N_v/|N_v|, β, F_v = R·sym(U_e·(I − λ N̂))·β) for a multiplier λ; β is recomputed (volume
    preserving) when ``iso``, else kept."""
    ImN = I - Nv * (lam / Nvmag)
    if iso:
        bet = np.linalg.det(Fus @ ImN) ** (-1.0 / 3.0)
    return ImN, bet, R @ (_sym(Ue @ ImN) * bet)


@njit(**JIT)
def stretch_of_strain(E):
    """U, U⁻¹ and J = det U of the right stretch with U² = I + 2E (how pk2 evaluates σ at a strain)."""
    l2, v = np.linalg.eigh(_eye() + E * 2)
    lam = np.sqrt(l2)
    U = np.zeros((3, 3))
    Ui = np.zeros((3, 3))
    for k in range(3):
        for i in range(3):
            for j in range(3):
                U[i, j] += v[i, k] * lam[k] * v[j, k]
                Ui[i, j] += v[i, k] / lam[k] * v[j, k]
    return U, Ui, lam[0] * lam[1] * lam[2]


#: The step of the secant tangent's finite differences in E.
SECANT_EPS = 1e-9


@njit(**JIT)
def strain_perturbations(E):
    """The six strains E + dE_kl, k ≤ l in row order, dE_kl = ε/2 (e_k⊗e_l + e_l⊗e_k): the points of the
    secant tangent's finite differences."""
    out = np.empty((6, 3, 3))
    m = 0
    for k in range(3):
        for l in range(k, 3):
            dE = np.zeros((3, 3))
            dE[k, l] += SECANT_EPS / 2
            dE[l, k] += SECANT_EPS / 2
            out[m] = E + dE
            m += 1
    return out


@njit(**JIT)
def spatial_secant(F, J, S, S_kl):
    """The secant tangent c (3, 3, 3, 3): C_IJkl = (S(E + dE_kl) − S)/ε from :func:`strain_perturbations`'
    stresses ``S_kl`` (symmetric in kl), pushed forward, c_ijkl = F_iI F_jJ F_kK F_lL C_IJKL / J."""
    C = np.zeros((3, 3, 3, 3))
    m = 0
    for k in range(3):
        for l in range(k, 3):
            dS = (S_kl[m] - S) / SECANT_EPS
            m += 1
            for i in range(3):
                for j in range(3):
                    C[i, j, k, l] = dS[i, j]
                    C[i, j, l, k] = dS[i, j]
    c = np.zeros((3, 3, 3, 3))
    for i in range(3):
        for j in range(3):
            for k in range(3):
                for l in range(3):
                    acc = 0.0
                    for I_ in range(3):
                        for J_ in range(3):
                            for K_ in range(3):
                                for L_ in range(3):
                                    acc += F[i, I_] * F[j, J_] * F[k, K_] * F[l, L_] * C[I_, J_, K_, L_]
                    c[i, j, k, l] = acc / J
    return c


@njit(**JIT)
def quadratic_roots(a, b, d):
    """(−b ± √d)/(2a): the roots of a λ² + b λ + c with d = b² − 4ac ≥ 0, a ≠ 0 (FEBio's return maps fit φ(λ)
    by a parabola through three iterates)."""
    return (-b + math.sqrt(d)) / (2 * a), (-b - math.sqrt(d)) / (2 * a)


@njit(**JIT)
def return_map(Fe, Ue, R, Fus, Ky, rtol, iso, kind, p1, p2, ctype, beta):
    """FEBio's yield-surface iteration: (F_v, φ)."""
    I = _eye()
    conv = False
    done = False
    maxit = 20
    it_n = 0
    lam = 0.0
    Fv, Nv, Nvmag, bet, ImN = return_start(Fe, kind, p1, p2, ctype, beta)
    phis, lams = np.zeros(3), np.zeros(3)          # the last three (φ, λ), by it_n mod 3
    a = b = c = 0.0
    mroot = False
    lroot = 0.0
    phi = 0.0
    while not done:
        phi = criterion(base_stress(Fv, kind, p1, p2), ctype, beta) - Ky
        it = it_n % 3
        phis[it], lams[it] = phi, lam
        lam += multiplier_step(phi, Ue, Nv, Nvmag, ImN, bet, iso)
        if it == 2:
            phi0, phi1, phi2 = phis
            lam0, lam1, lam2 = lams
            d = (lam0 - lam1) * (lam0 - lam2) * (lam1 - lam2)
            if d == 0:
                if lam0 == lam1:
                    lam = lam1
                elif lam1 == lam2:
                    lam = lam2
                else:
                    lam = lam2
            else:
                a = (lam2 * (phi1 - phi0) + lam1 * (phi0 - phi2) + lam0 * (phi2 - phi1)) / d
                b = (lam2 ** 2 * (phi0 - phi1) + lam0 ** 2 * (phi1 - phi2) + lam1 ** 2 * (phi2 - phi0)) / d
                c = (lam0 * lam2 * (lam2 - lam0) * phi1 + lam1 ** 2 * (lam2 * phi0 - lam0 * phi2)
                     + lam1 * (phi2 * lam0 ** 2 - phi0 * lam2 ** 2)) / d
                d = b * b - 4 * a * c
                if d >= 0:
                    if a != 0:
                        lam1, lam2 = quadratic_roots(a, b, d)
                        if lam1 * lam2 < 0:
                            lam = max(lam1, lam2)
                        else:
                            mroot = True
                            lam = lam1 if abs(lam1) < abs(lam2) else lam2
                            lroot = lam1 if abs(lam1) >= abs(lam2) else lam2
                    elif b != 0:
                        lam = -c / b
                    else:
                        lam = 0.0
                elif a != 0:
                    sx = lam0 + lam1 + lam2
                    sy = phi0 + phi1 + phi2
                    sx2 = lam0 ** 2 + lam1 ** 2 + lam2 ** 2
                    sxy = lam0 * phi0 + lam1 * phi1 + lam2 * phi2
                    slope = (3 * sxy - sx * sy) / (3 * sx2 - sx ** 2)
                    intercept = (sy - slope * sx) / 3
                    lam = -intercept / slope
                    if lam < 0:
                        lam = -b / (2 * a)
                else:
                    lam = -c / b if abs(b) > 0 else 0.0
            phi = a * lam ** 2 + b * lam + c
            if abs(phi) < rtol:
                conv = True
                done = True
        ImN, bet, Fv = viscous(I, Nv, lam, Nvmag, iso, Fus, Ue, R, bet)
        if abs(phi) <= rtol:
            conv = True
            done = True
        it_n += 1
        if it_n > maxit:
            done = True
        if done and not conv and mroot:
            done = False
            mroot = False
            lam = lroot
            ImN, bet, Fv = viscous(I, Nv, lam, Nvmag, iso, Fus, Ue, R, bet)
    return Fv, phi


@njit(**JIT)
def update_start(F):
    """(R, F⁻¹) at a point: the rotation of F's polar decomposition and the inverse every family's update of
    FEBio's ElasticDeformationGradient takes."""
    return F @ right_stretch(F, True), np.linalg.inv(F)


@njit(**JIT)
def update(Fus, Fvs, Ku, Kv, w, byld, F, Ky, fw, rtol, iso, kind, p1, p2, ctype, beta):
    """FEBio's ElasticDeformationGradient at one point (state arrays of the point's families, mutated)."""
    n = len(Ky)
    R, Fsi = update_start(F)
    for i in range(n):
        Fe, Ue, K = trial(F, Fus[i], kind, p1, p2, ctype, beta)
        Kv[i] = K
        phi = K - Ky[i]
        if phi <= rtol * Ky[i]:
            Fvs[i] = Fus[i]
            continue
        if K > Ku[i] and Ku[i] < Ky[i] * (1 + rtol):
            w[i] = fw[i]
        Fv, phi = return_map(Fe, Ue, R, Fus[i], Ky[i], rtol, iso, kind, p1, p2, ctype, beta)
        Kv[i] = phi + Ky[i]
        Fvs[i] = Fsi @ Fv
    for i in range(n):
        if w[i] > 0 and not byld[i] and Kv[i] < Ky[i] / (1 + rtol):
            w[i] = 0.0


@njit(**JIT)
def stress(Fus, Fvs, Ku, Kv, w, byld, F, Ky, fw, rtol, iso, kind, p1, p2, ctype, beta):
    update(Fus, Fvs, Ku, Kv, w, byld, F, Ky, fw, rtol, iso, kind, p1, p2, ctype, beta)
    s = base_stress(F, kind, p1, p2) * (1 - np.sum(w))
    for i in range(len(Ky)):
        if w[i] > 0:
            s = s + base_stress(F @ Fvs[i], kind, p1, p2) * w[i]
    return s


@njit(**JIT)
def pk2(Fus, Fvs, Ku, Kv, w, byld, E, Ky, fw, rtol, iso, kind, p1, p2, ctype, beta):
    U, Ui, J = stretch_of_strain(E)
    s = stress(Fus, Fvs, Ku, Kv, w, byld, U, Ky, fw, rtol, iso, kind, p1, p2, ctype, beta)
    return _sym(Ui @ s @ Ui) * J


@njit(**JIT)
def secant(Fus, Fvs, Ku, Kv, w, byld, F, Ky, fw, rtol, iso, kind, p1, p2, ctype, beta):
    J = np.linalg.det(F)
    E = 0.5 * (F.T @ F - _eye())
    S = pk2(Fus, Fvs, Ku, Kv, w, byld, E, Ky, fw, rtol, iso, kind, p1, p2, ctype, beta)
    S_kl = np.empty((6, 3, 3))
    for m, Em in enumerate(strain_perturbations(E)):   # in this order: each pk2 updates the point state
        S_kl[m] = pk2(Fus, Fvs, Ku, Kv, w, byld, Em, Ky, fw, rtol, iso, kind, p1, p2, ctype, beta)
    return spatial_secant(F, J, S, S_kl)


@njit(**JIT)
def points(Fus, Fvs, Ku, Kv, w, byld, F, Ky, fw, rtol, iso, kind, p1, p2, ctype, beta, want_c):
    """σ (N, 3, 3) and, with want_c, the secant tangents (N, 3, 3, 3, 3) of N points (state (N, n, ...))."""
    N = F.shape[0]
    s = np.empty((N, 3, 3))
    c = np.empty((N if want_c else 0, 3, 3, 3, 3))
    for p in range(N):
        s[p] = stress(Fus[p], Fvs[p], Ku[p], Kv[p], w[p], byld[p], F[p].copy(), Ky, fw, rtol, iso, kind, p1,
                      p2, ctype, beta)
    if want_c:
        for p in range(N):
            c[p] = secant(Fus[p], Fvs[p], Ku[p], Kv[p], w[p], byld[p], F[p].copy(), Ky, fw, rtol, iso, kind,
                          p1, p2, ctype, beta)
    return s, c
