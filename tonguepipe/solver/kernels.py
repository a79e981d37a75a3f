"""numba element kernels of the bundled solver (the fast path; ``mechanics`` holds the numpy reference).

``_element`` computes, per element, the nodal forces (nen, 3) and the element stiffness (3·nen, 3·nen) from
the same formulas as the numpy path, written in FEBio's Voigt form (D = 6×6 spatial tangent, stress order
[xx, yy, zz, xy, yz, xz]). Single-threaded (the default) ``_elements_serial`` scatters each element at once
into the force vector and the CSR data [K_ff.data | K_fp.data] through the map built once in
``mechanics._Pattern`` (no per-element matrix buffer). With ``Mechanics(threads=n)``, n > 1, the element loop
runs on n threads (prange, ``_elements_parallel``, not cached) into a buffer that ``_scatter`` adds serially.

``@njit(cache=True)``, no fastmath (FEBio parity: F is formed in FEBio's floating-point order), numpy error
model (0/0 gives NaN as in C++, e.g. FEBio's c3 = 0 rule). UT4 domains are not handled here (numpy path).

The tongue's case, one-point tet4 of (trans iso) Mooney-Rivlin with the active contraction in the displacement
formulation, has its own serial loop, ``_tet4_serial`` with the point law ``_tet4_law`` written out: the same
operations in the same order as the generic path (the tests check the forces and matrices are equal, value
for value), without the generic path's second F, point output and scratch views: about 3x faster for a
residual and 1.6x for a tangent on the 46k tongue (benchmarks/results/kernels.txt). ``set_specialised(False)``
makes every domain take the generic loop. It is a second copy of those laws' arithmetic: a change to
``mooney_rivlin``, ``trans_iso``, ``active`` or ``uncoupled`` in ``materials/`` must be made here too
(tests/test_solver_kernels_tet4.py fails until it is).

The point laws live beside their numpy references in ``materials/`` (``materials.point.material`` dispatches
on the law code); each material's parameters are one float64 vector with the named slots of
``materials.layout``.
"""

from __future__ import annotations

import math
import sys

import numba
import numpy as np
from numba import njit, prange

from .elements import NegativeJacobian
from .materials import layout as L
from .materials._jit import JIT as _JIT
from .materials._jit import VI, VJ, drop_stale_caches
from .materials.point import material as _material
from .materials.uncoupled import point_ddU as _ddU
from .materials.uncoupled import point_dU as _dU

_state = {"parallel": False, "specialised": True}


def set_threads(n: int) -> None:
    """Use ``n`` threads for the element loop (a Mechanics passes its own; 1: the serial loop)."""
    n = int(n)
    if n > 1:
        numba.set_num_threads(min(n, numba.config.NUMBA_NUM_THREADS))
        _state["parallel"] = True
    else:
        _state["parallel"] = False


def set_specialised(on: bool) -> None:
    """Use the specialised tet4 kernel (``_tet4_serial``) where it applies (the default), or the generic
    ``_elements_serial`` everywhere (``benchmarks/bench_kernels.py`` times one beside the other)."""
    _state["specialised"] = bool(on)


@njit(**_JIT)
def _defgrad(x, conn, G, e, q, F):
    nen = conn.shape[1]
    F[:, :] = 0.0
    for a in range(nen):
        n = conn[e, a]
        for i in range(3):
            xi = x[n, i]
            for J in range(3):
                F[i, J] += xi * G[e, q, a, J]


@njit(**_JIT)
def _det(F):
    return (
        F[0, 0] * (F[1, 1] * F[2, 2] - F[1, 2] * F[2, 1])
        - F[0, 1] * (F[1, 0] * F[2, 2] - F[1, 2] * F[2, 0])
        + F[0, 2] * (F[1, 0] * F[2, 1] - F[1, 1] * F[2, 0])
    )


@njit(**_JIT)
def _inv(F, J, Fi):
    """Fi = F⁻¹ by cofactors (J = det F)."""
    r = 1.0 / J
    Fi[0, 0] = (F[1, 1] * F[2, 2] - F[1, 2] * F[2, 1]) * r
    Fi[0, 1] = (F[0, 2] * F[2, 1] - F[0, 1] * F[2, 2]) * r
    Fi[0, 2] = (F[0, 1] * F[1, 2] - F[0, 2] * F[1, 1]) * r
    Fi[1, 0] = (F[1, 2] * F[2, 0] - F[1, 0] * F[2, 2]) * r
    Fi[1, 1] = (F[0, 0] * F[2, 2] - F[0, 2] * F[2, 0]) * r
    Fi[1, 2] = (F[0, 2] * F[1, 0] - F[0, 0] * F[1, 2]) * r
    Fi[2, 0] = (F[1, 0] * F[2, 1] - F[1, 1] * F[2, 0]) * r
    Fi[2, 1] = (F[0, 1] * F[2, 0] - F[0, 0] * F[2, 1]) * r
    Fi[2, 2] = (F[0, 0] * F[1, 1] - F[0, 1] * F[1, 0]) * r


@njit(**_JIT)
def _element(e, x, conn, G, w0, a0, ascl, kind, prm, three_field, want_K, fe, Ke, J_out, s_out, bad,
             w, D, g, DB, gh, av, ks):
    """One element: forces fe[e], stiffness Ke[ks] (if want_K), point J and σ; w, D, g, DB, gh, av scratch.

    ks is the slot of Ke to fill: e when all element matrices are kept, 0 when the caller scatters at once.
    """
    ngp = G.shape[1]
    nen = G.shape[2]
    F = w[8]
    Fi = w[9]
    s = w[10]
    for a in range(nen):
        for i in range(3):
            fe[e, a, i] = 0.0
            gh[a, i] = 0.0
    if want_K:
        Ke[ks, :, :] = 0.0
    # element volume ratio (three-field) and the negative-Jacobian test
    v = 0.0
    V = 0.0
    neg = False
    for q in range(ngp):
        _defgrad(x, conn, G, e, q, F)
        J = _det(F)
        J_out[e, q] = J
        if not (J > 0.0):
            neg = True
        v += J * w0[e, q]
        V += w0[e, q]
    if neg:
        bad[e] = 1
        return
    bad[e] = 0
    pbar = 0.0
    if three_field:
        pbar = _dU(v / V, prm[L.K], int(prm[L.PRESSURE_MODEL]))
    for q in range(ngp):
        _defgrad(x, conn, G, e, q, F)
        J = J_out[e, q]
        _inv(F, J, Fi)
        for a in range(nen):
            for j in range(3):
                g[a, j] = G[e, q, a, 0] * Fi[0, j] + G[e, q, a, 1] * Fi[1, j] + G[e, q, a, 2] * Fi[2, j]
        dv = J * w0[e, q]
        _material(F, J, a0[e], ascl[e], kind, prm, three_field, pbar, want_K, s, D, w, av)
        for i in range(3):
            for j in range(3):
                s_out[e, q, i, j] = s[i, j]
        for a in range(nen):
            for i in range(3):
                fe[e, a, i] += (s[i, 0] * g[a, 0] + s[i, 1] * g[a, 1] + s[i, 2] * g[a, 2]) * dv
        if not want_K:
            continue
        if three_field:
            for a in range(nen):
                for i in range(3):
                    gh[a, i] += g[a, i] * dv
        for b in range(nen):
            gx = g[b, 0] * dv
            gy = g[b, 1] * dv
            gz = g[b, 2] * dv
            # D·B_b with B_b the engineering-strain operator of node b (dv folded in)
            for I in range(6):
                DB[I, 0] = D[I, 0] * gx + D[I, 3] * gy + D[I, 5] * gz
                DB[I, 1] = D[I, 1] * gy + D[I, 3] * gx + D[I, 4] * gz
                DB[I, 2] = D[I, 2] * gz + D[I, 4] * gy + D[I, 5] * gx
            sgx = s[0, 0] * gx + s[0, 1] * gy + s[0, 2] * gz
            sgy = s[1, 0] * gx + s[1, 1] * gy + s[1, 2] * gz
            sgz = s[2, 0] * gx + s[2, 1] * gy + s[2, 2] * gz
            for a in range(nen):
                hx = g[a, 0]
                hy = g[a, 1]
                hz = g[a, 2]
                kg = hx * sgx + hy * sgy + hz * sgz
                for k in range(3):
                    Ke[ks, 3 * a, 3 * b + k] += hx * DB[0, k] + hy * DB[3, k] + hz * DB[5, k]
                    Ke[ks, 3 * a + 1, 3 * b + k] += hy * DB[1, k] + hx * DB[3, k] + hz * DB[4, k]
                    Ke[ks, 3 * a + 2, 3 * b + k] += hz * DB[2, k] + hy * DB[4, k] + hx * DB[5, k]
                    Ke[ks, 3 * a + k, 3 * b + k] += kg
    if want_K and three_field:
        kd = _ddU(v / V, prm[L.K], int(prm[L.PRESSURE_MODEL])) / V
        for a in range(nen):
            for i in range(3):
                for b in range(nen):
                    for k in range(3):
                        Ke[ks, 3 * a + i, 3 * b + k] += kd * gh[a, i] * gh[b, k]


@njit(**_JIT)
def _scratch(nen):
    """The work arrays of one thread's ``_element`` calls: w, D, g, DB, gh, av (all overwritten before use)."""
    return (np.empty((11, 3, 3)), np.empty((6, 6)), np.empty((nen, 3)), np.empty((6, 3)), np.empty((nen, 3)),
            np.empty(3))


@njit(**_JIT)
def _elements_serial(x, conn, G, w0, a0, ascl, kind, prm, three_field, want_K, fe, J_out, s_out, bad,
                     cmap, f, data):
    """Element loop, one thread, scratch allocated once; each element is scattered as soon as it is done
    (forces into f (n_nodes, 3), matrix entries into data = [K_ff.data | K_fp.data] through cmap), so no
    (m, 3nen, 3nen) buffer is needed."""
    nen = G.shape[2]
    nd = 3 * nen
    w, D, g, DB, gh, av = _scratch(nen)
    Ke = np.empty((1, nd, nd))
    for e in range(G.shape[0]):
        _element(e, x, conn, G, w0, a0, ascl, kind, prm, three_field, want_K, fe, Ke, J_out, s_out, bad,
                 w, D, g, DB, gh, av, 0)
        if bad[e]:
            continue
        for a in range(nen):
            n = conn[e, a]
            for i in range(3):
                f[n, i] += fe[e, a, i]
        if want_K:
            for r in range(nd):
                for c in range(nd):
                    q = cmap[e, r * nd + c]
                    if q >= 0:
                        data[q] += Ke[0, r, c]


@njit(**_JIT)
def _tet4_law(F, J, a0, e, asc, kind, prm, c6, r2, want_D, s, D, Bm, Mm, Sd, av):
    """σ into s (and D) of Mooney-Rivlin or trans iso Mooney-Rivlin with its active contraction (ascl asc),
    displacement formulation, at the point of tet4 element e: ``materials.point.material`` written out for
    this case, with the same operations in the same order, so the same values (only the terms that the
    generic loops multiply by a Kronecker zero, or by one, are left out: x·0 + y = y, x·1 = x). c6 (the
    fibre's) and r² (the active contraction's) are constants of the material. Bm, Mm, Sd (3×3), av (3):
    scratch for the tangent (B̃, M, σ̃ and the current unit fibre)."""
    c1 = prm[L.C1]
    c2 = prm[L.C2]
    f = J ** (-2.0 / 3.0)
    F00, F01, F02 = F[0, 0], F[0, 1], F[0, 2]
    F10, F11, F12 = F[1, 0], F[1, 1], F[1, 2]
    F20, F21, F22 = F[2, 0], F[2, 1], F[2, 2]
    # Mooney-Rivlin (materials.mooney_rivlin.point_dev): B̃ = J^(-2/3) F Fᵀ and B̃², symmetric bit for bit
    B00 = f * (F00 * F00 + F01 * F01 + F02 * F02)
    B01 = f * (F00 * F10 + F01 * F11 + F02 * F12)
    B02 = f * (F00 * F20 + F01 * F21 + F02 * F22)
    B11 = f * (F10 * F10 + F11 * F11 + F12 * F12)
    B12 = f * (F10 * F20 + F11 * F21 + F12 * F22)
    B22 = f * (F20 * F20 + F21 * F21 + F22 * F22)
    Q00 = B00 * B00 + B01 * B01 + B02 * B02
    Q01 = B00 * B01 + B01 * B11 + B02 * B12
    Q02 = B00 * B02 + B01 * B12 + B02 * B22
    Q11 = B01 * B01 + B11 * B11 + B12 * B12
    Q12 = B01 * B02 + B11 * B12 + B12 * B22
    Q22 = B02 * B02 + B12 * B12 + B22 * B22
    I1 = B00 + B11 + B22
    trQ = Q00 + Q11 + Q22
    a = c1 + c2 * I1
    trT = (a * I1 - c2 * trQ) / 3.0
    r = 2.0 / J
    d00 = r * (a * B00 - c2 * Q00 - trT)
    d11 = r * (a * B11 - c2 * Q11 - trT)
    d22 = r * (a * B22 - c2 * Q22 - trT)
    d01 = r * (a * B01 - c2 * Q01)
    d02 = r * (a * B02 - c2 * Q02)
    d12 = r * (a * B12 - c2 * Q12)
    s00, s11, s22, s01, s02, s12 = d00, d11, d22, d01, d02, d12
    s10, s20, s21 = d01, d02, d12
    if want_D:
        _sym3(Bm, B00, B11, B22, B01, B02, B12)
        _sym3(Sd, d00, d11, d22, d01, d02, d12)
        _sym3(Mm, c2 * (I1 * B00 - Q00), c2 * (I1 * B11 - Q11), c2 * (I1 * B22 - Q22), c2 * (I1 * B01 - Q01),
              c2 * (I1 * B02 - Q02), c2 * (I1 * B12 - Q12))
        I2 = 0.5 * (I1 * I1 - trQ)
        WC = c1 * I1 + 2.0 * c2 * I2
        _mr_tangent(4.0 / (3.0 * J) * WC, 4.0 * c2 / J, 4.0 / (3.0 * J), 4.0 / (9.0 * J) * 2.0 * c2 * I2,
                    Bm, Mm, Sd, D)
    if kind == L.TRANS_ISO_MOONEY_RIVLIN:
        b0 = a0[e, 0]
        b1 = a0[e, 1]
        b2 = a0[e, 2]
        vx = F00 * b0 + F01 * b1 + F02 * b2
        vy = F10 * b0 + F11 * b1 + F12 * b2
        vz = F20 * b0 + F21 * b1 + F22 * b2
        lam = math.sqrt(vx * vx + vy * vy + vz * vz)
        vx = vx / lam
        vy = vy / lam
        vz = vz / lam
        av[0] = vx
        av[1] = vy
        av[2] = vz
        lt = J ** (-1.0 / 3.0) * lam
        if lt >= 1.0:       # passive fibre (materials.trans_iso.point_fibre)
            c3 = prm[L.C3]
            c4 = prm[L.C4]
            c5 = prm[L.C5]
            if lt < prm[L.LAM_MAX]:
                ex = math.exp(c4 * (lt - 1.0))
                sf = c3 * (ex - 1.0)
                cn = c3 * (2.0 + ex * (c4 * lt - 2.0))
            else:
                sf = c5 * lt + c6
                cn = -c5 * lt - 2.0 * c6
            t = sf / J
            s00 += t * (vx * vx - 1.0 / 3.0)
            s11 += t * (vy * vy - 1.0 / 3.0)
            s22 += t * (vz * vz - 1.0 / 3.0)
            s01 += t * (vx * vy)
            s02 += t * (vx * vz)
            s12 += t * (vy * vz)
            s10 += t * (vy * vx)
            s20 += t * (vz * vx)
            s21 += t * (vz * vy)
            if want_D:
                _fibre_tangent(sf, cn, av, J, D)
        dl = prm[L.REFL] * lt - prm[L.L0]
        if prm[L.HAS_ACTIVE] != 0.0 and asc > 0.0 and dl >= 0.0:   # materials.active.point_active
            E = math.expm1(prm[L.BETA] * dl)
            T = prm[L.TMAX] * asc * E / (E + r2)
            dT = 0.0
            if want_D:
                dT = prm[L.TMAX] * asc * prm[L.BETA] * prm[L.REFL] * (E + 1.0) * r2 / ((E + r2) * (E + r2))
            if prm[L.ACTIVE_UNCOUPLED] != 0.0:
                t = T / J
                s00 += t * (vx * vx - 1.0 / 3.0)
                s11 += t * (vy * vy - 1.0 / 3.0)
                s22 += t * (vz * vz - 1.0 / 3.0)
                s01 += t * (vx * vy)
                s02 += t * (vx * vz)
                s12 += t * (vy * vz)
                s10 += t * (vy * vx)
                s20 += t * (vz * vx)
                s21 += t * (vz * vy)
                if want_D:
                    _fibre_tangent(T, lt * dT - 2.0 * T, av, J, D)
            else:
                s00 += T * vx * vx
                s01 += T * vx * vy
                s02 += T * vx * vz
                s10 += T * vy * vx
                s11 += T * vy * vy
                s12 += T * vy * vz
                s20 += T * vz * vx
                s21 += T * vz * vy
                s22 += T * vz * vz
                if want_D:
                    cI = (T - lt * dT / 3.0) if prm[L.ACTIVE_CONSISTENT] != 0.0 else 0.0
                    _active_tangent(lt * dT - 2.0 * T, cI, av, D)
    pm = int(prm[L.PRESSURE_MODEL])
    p = _dU(J, prm[L.K], pm)
    s[0, 0] = s00 + p
    s[0, 1] = s01
    s[0, 2] = s02
    s[1, 0] = s10
    s[1, 1] = s11 + p
    s[1, 2] = s12
    s[2, 0] = s20
    s[2, 1] = s21
    s[2, 2] = s22 + p
    if want_D:      # materials.uncoupled.point_add_pressure
        Jupp = J * _ddU(J, prm[L.K], pm)
        for I in range(3):
            for M in range(3):
                D[I, M] += p + Jupp
            D[I, I] -= 2.0 * p
        for I in range(3, 6):
            D[I, I] -= p


@njit(**_JIT)
def _sym3(A, a00, a11, a22, a01, a02, a12):
    A[0, 0] = a00
    A[1, 1] = a11
    A[2, 2] = a22
    A[0, 1] = A[1, 0] = a01
    A[0, 2] = A[2, 0] = a02
    A[1, 2] = A[2, 1] = a12


@njit(**_JIT)
def _mr_tangent(a1, a2, a3, a4, Bm, Mm, Sd, D):
    """D = 𝕔̃ of Mooney-Rivlin (``mooney_rivlin.point_dev``'s loop, D set, not added: it is the first term).
    Voigt pairs I ≤ M: both normal, normal-shear, shear-shear; the Kronecker factors are those of the pairs."""
    for I in range(6):
        i = VI[I]
        j = VJ[I]
        for M in range(I, 6):
            k = VI[M]
            l = VJ[M]
            t3 = a2 * (Bm[i, j] * Bm[k, l] - 0.5 * (Bm[i, k] * Bm[j, l] + Bm[i, l] * Bm[j, k]))
            if M < 3:
                v = (-2.0 / 3.0 * (Sd[i, i] + Sd[k, k]) + a1 * ((1.0 if i == k else 0.0) - 1.0 / 3.0) + t3
                     - a3 * (Mm[i, i] + Mm[k, k]) + a4)
            elif I < 3:
                v = -2.0 / 3.0 * Sd[k, l] + t3 - a3 * Mm[k, l]
            elif I == M:
                v = a1 * 0.5 + t3
            else:
                v = t3
            D[I, M] = v
            D[M, I] = v


@njit(**_JIT)
def _fibre_tangent(sf, cn, a, J, D):
    """D += the deviatoric tangent of (1/J) dev(sf a⊗a) (``trans_iso.point_fibre_like``'s loop)."""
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


@njit(**_JIT)
def _active_tangent(cA, cI, a, D):
    """D += FEBio's tangent of the coupled active stress T a⊗a (``active.point_active``'s loop)."""
    for I in range(6):
        Aij = a[VI[I]] * a[VJ[I]]
        for M in range(6):
            v = cA * Aij * a[VI[M]] * a[VJ[M]]
            if cI != 0.0 and M < 3:
                v = v + cI * Aij
            D[I, M] += v


@njit(**_JIT)
def _tet4_serial(x, conn, G, w0, a0, ascl, kind, prm, want_K, bad, cmap, f, data):
    """``_elements_serial`` for tet4 (one point) of ``_tet4_law``'s materials in the displacement formulation:
    the same sums in the same order, with F formed once, no point output (J, σ) and no element buffers, the
    forces and matrix entries added at once into f and data (through cmap). Returns the number of inverted
    elements (flagged in bad)."""
    c6 = prm[L.C3] * (math.exp(prm[L.C4] * (prm[L.LAM_MAX] - 1.0)) - 1.0) - prm[L.C5] * prm[L.LAM_MAX]
    camax = prm[L.CAMAX]
    if camax <= 0.0:
        camax = prm[L.CA0]
    r2 = (camax / prm[L.CA0]) ** 2
    F = np.empty((3, 3))
    s = np.empty((3, 3))
    D = np.empty((6, 6))
    g = np.empty((4, 3))
    DB = np.empty((6, 3))
    Bm = np.empty((3, 3))
    Mm = np.empty((3, 3))
    Sd = np.empty((3, 3))
    av = np.empty(3)
    nbad = 0
    for e in range(conn.shape[0]):
        n0 = conn[e, 0]
        n1 = conn[e, 1]
        n2 = conn[e, 2]
        n3 = conn[e, 3]
        for i in range(3):
            x0 = x[n0, i]
            x1 = x[n1, i]
            x2 = x[n2, i]
            x3 = x[n3, i]
            for j in range(3):
                F[i, j] = x0 * G[e, 0, 0, j] + x1 * G[e, 0, 1, j] + x2 * G[e, 0, 2, j] + x3 * G[e, 0, 3, j]
        J = _det(F)
        if not (J > 0.0):
            bad[e] = 1
            nbad += 1
            continue
        r = 1.0 / J
        i00 = (F[1, 1] * F[2, 2] - F[1, 2] * F[2, 1]) * r
        i01 = (F[0, 2] * F[2, 1] - F[0, 1] * F[2, 2]) * r
        i02 = (F[0, 1] * F[1, 2] - F[0, 2] * F[1, 1]) * r
        i10 = (F[1, 2] * F[2, 0] - F[1, 0] * F[2, 2]) * r
        i11 = (F[0, 0] * F[2, 2] - F[0, 2] * F[2, 0]) * r
        i12 = (F[0, 2] * F[1, 0] - F[0, 0] * F[1, 2]) * r
        i20 = (F[1, 0] * F[2, 1] - F[1, 1] * F[2, 0]) * r
        i21 = (F[0, 1] * F[2, 0] - F[0, 0] * F[2, 1]) * r
        i22 = (F[0, 0] * F[1, 1] - F[0, 1] * F[1, 0]) * r
        for a in range(4):
            G0 = G[e, 0, a, 0]
            G1 = G[e, 0, a, 1]
            G2 = G[e, 0, a, 2]
            g[a, 0] = G0 * i00 + G1 * i10 + G2 * i20
            g[a, 1] = G0 * i01 + G1 * i11 + G2 * i21
            g[a, 2] = G0 * i02 + G1 * i12 + G2 * i22
        dv = J * w0[e, 0]
        _tet4_law(F, J, a0, e, ascl[e], kind, prm, c6, r2, want_K, s, D, Bm, Mm, Sd, av)
        for a in range(4):
            n = conn[e, a]
            for i in range(3):
                f[n, i] += (s[i, 0] * g[a, 0] + s[i, 1] * g[a, 1] + s[i, 2] * g[a, 2]) * dv
        if not want_K:
            continue
        for b in range(4):
            gx = g[b, 0] * dv
            gy = g[b, 1] * dv
            gz = g[b, 2] * dv
            for I in range(6):
                DB[I, 0] = D[I, 0] * gx + D[I, 3] * gy + D[I, 5] * gz
                DB[I, 1] = D[I, 1] * gy + D[I, 3] * gx + D[I, 4] * gz
                DB[I, 2] = D[I, 2] * gz + D[I, 4] * gy + D[I, 5] * gx
            sgx = s[0, 0] * gx + s[0, 1] * gy + s[0, 2] * gz
            sgy = s[1, 0] * gx + s[1, 1] * gy + s[1, 2] * gz
            sgz = s[2, 0] * gx + s[2, 1] * gy + s[2, 2] * gz
            for a in range(4):
                hx = g[a, 0]
                hy = g[a, 1]
                hz = g[a, 2]
                kg = hx * sgx + hy * sgy + hz * sgz
                row = 36 * a          # cmap[e] holds the element matrix by rows of 12: rows 3a, 3a+1, 3a+2
                for k in range(3):
                    c = 3 * b + k
                    # the generic kernel's Ke rows 3a..3a+2, column c; kg on the block diagonal
                    v0 = hx * DB[0, k] + hy * DB[3, k] + hz * DB[5, k]
                    v1 = hy * DB[1, k] + hx * DB[3, k] + hz * DB[4, k]
                    v2 = hz * DB[2, k] + hy * DB[4, k] + hx * DB[5, k]
                    if k == 0:
                        v0 = v0 + kg
                    elif k == 1:
                        v1 = v1 + kg
                    else:
                        v2 = v2 + kg
                    q = cmap[e, row + c]
                    if q >= 0:
                        data[q] += v0
                    q = cmap[e, row + 12 + c]
                    if q >= 0:
                        data[q] += v1
                    q = cmap[e, row + 24 + c]
                    if q >= 0:
                        data[q] += v2
    return nbad


@njit(parallel=True, error_model="numpy")
def _elements_parallel(x, conn, G, w0, a0, ascl, kind, prm, three_field, want_K, fe, Ke, J_out, s_out, bad):
    """Element loop over numba threads (chunks of elements share scratch); not cached (opt-in)."""
    nen = G.shape[2]
    m = G.shape[0]
    nchunk = 64
    for c in prange(nchunk):
        w, D, g, DB, gh, av = _scratch(nen)
        for e in range(c * m // nchunk, (c + 1) * m // nchunk):
            _element(e, x, conn, G, w0, a0, ascl, kind, prm, three_field, want_K, fe, Ke, J_out, s_out, bad,
                     w, D, g, DB, gh, av, e if want_K else 0)


@njit(**_JIT)
def _scatter(conn, cmap, fe, Ke, want_K, f, data):
    """Add element forces into f (n_nodes, 3) and element matrices into data = [K_ff.data | K_fp.data]."""
    m, nen = conn.shape
    nd = 3 * nen
    for e in range(m):
        for a in range(nen):
            n = conn[e, a]
            for i in range(3):
                f[n, i] += fe[e, a, i]
        if not want_K:
            continue
        for r in range(nd):
            for c in range(nd):
                q = cmap[e, r * nd + c]
                if q >= 0:
                    data[q] += Ke[e, r, c]


def domain_arrays(mech, di: int, x: np.ndarray, ascl, want_K: bool):
    """Element arrays of domain di: (fe (m, nen, 3), Ke (m, 3nen, 3nen) or None, J (m, ngp), σ (m, ngp, 3, 3)).

    Element matrices are kept only on the threaded path; single-threaded, Ke is None (the serial kernel
    scatters each element at once, see ``evaluate``), which is all element output needs.
    """
    k = mech.kernel_domain(di)
    m, ngp, nen, _ = k.G.shape
    asc = mech.domain_ascl(ascl, di, m)
    fe = np.empty((m, nen, 3))
    Ke = np.empty((m, 3 * nen, 3 * nen)) if (want_K and _state["parallel"]) else np.empty((1, 1, 1))
    J = np.empty((m, ngp))
    sig = np.empty((m, ngp, 3, 3))
    bad = np.zeros(m, np.int8)
    if _state["parallel"]:
        _elements_parallel(x, k.conn, k.G, k.w0, k.a0, asc, k.kind, k.prm, k.three_field, want_K, fe, Ke, J, sig,
                           bad)
    else:
        want_K = False
        f = np.zeros((mech.n_nodes, 3))
        _elements_serial(x, k.conn, k.G, k.w0, k.a0, asc, k.kind, k.prm, k.three_field, False, fe, J, sig, bad,
                         np.zeros((1, 1), np.int32), f, np.zeros(0))
    nbad = int(bad.sum())
    if nbad:
        raise NegativeJacobian(nbad, mech.domains[di].name)
    return fe, (Ke if want_K else None), J, sig


def _tet4_applies(k) -> bool:
    """Whether ``_tet4_serial`` computes kernel domain k: one-point tet4, (trans iso) Mooney-Rivlin, displacement
    formulation."""
    return (k.G.shape[1] == 1 and k.G.shape[2] == 4 and not k.three_field
            and k.kind in (L.MOONEY_RIVLIN, L.TRANS_ISO_MOONEY_RIVLIN))


def evaluate(mech, u: np.ndarray, ascl, want_K: bool):
    """(f_int (n_nodes, 3), K_ff, K_fp) of a Mechanics through the kernels (K's are None without want_K)."""
    x = mech.X + u
    f = np.zeros((mech.n_nodes, 3))
    pat = mech.pattern
    data = np.zeros(pat.nnz_ff + pat.nnz_fp if want_K else 0)
    for di, d in enumerate(mech.domains):
        k = mech.kernel_domain(di)
        if k.numpy_path:
            mech.add_domain_numpy(di, x, ascl, want_K, f, data)
            continue
        cmap = pat.combined_map(di) if want_K else np.zeros((1, 1), np.int32)
        if _state["parallel"]:
            fe, Ke, _, _ = domain_arrays(mech, di, x, ascl, want_K)
            _scatter(k.conn, cmap, fe, Ke if want_K else np.empty((1, 1, 1)), want_K, f, data)
            continue
        m, ngp, nen, _ = k.G.shape
        if _state["specialised"] and _tet4_applies(k):
            bad = np.zeros(m, np.int8)
            nbad = _tet4_serial(x, k.conn, k.G, k.w0, k.a0, mech.domain_ascl(ascl, di, m), k.kind, k.prm, want_K,
                                bad, cmap, f, data)
            if nbad:
                raise NegativeJacobian(nbad, d.name)
            continue
        fe = np.empty((m, nen, 3))
        J = np.empty((m, ngp))
        sig = np.empty((m, ngp, 3, 3))
        bad = np.zeros(m, np.int8)
        _elements_serial(x, k.conn, k.G, k.w0, k.a0, mech.domain_ascl(ascl, di, m), k.kind, k.prm,
                         k.three_field, want_K, fe, J, sig, bad, cmap, f, data)
        nbad = int(bad.sum())
        if nbad:
            raise NegativeJacobian(nbad, d.name)
    mech.add_surface_loads(x, want_K, f, data)
    if not want_K:
        return f, None, None
    K_ff, K_fp = pat.matrices(data[: pat.nnz_ff], data[pat.nnz_ff :])
    return f, K_ff, K_fp


def _cached_dispatchers():
    """Every cached numba function of the kernels and the point laws (for the stale-cache check), and the
    sources they depend on: the laws' modules, and the slot numbers and law codes compiled into them
    (layout.py, made from registry.py)."""
    import inspect

    from .materials import (
        _jit,
        active,
        layout,
        mooney_rivlin,
        neo_hookean,
        point,
        registry,
        trans_iso,
        uncoupled,
    )

    mods = [_jit, active, mooney_rivlin, neo_hookean, point, trans_iso, uncoupled, sys.modules[__name__],
            layout, registry]
    out = []
    for m in mods:
        out += [f for _, f in inspect.getmembers(m) if isinstance(f, numba.core.dispatcher.Dispatcher)
                and f.py_func.__module__ == m.__name__ and type(f._cache).__name__ != "NullCache"]
    return out, [m.__file__ for m in mods]


drop_stale_caches(*_cached_dispatchers())
