"""numba element kernels of the bundled solver (the fast path; ``mechanics`` holds the numpy reference).

``_element`` computes, per element, the nodal forces (nen, 3) and the element stiffness (3·nen, 3·nen) from
the same formulas as the numpy path, written in FEBio's Voigt form (D = 6×6 spatial tangent, stress order
[xx, yy, zz, xy, yz, xz]). Single-threaded (the default) ``_elements_serial`` scatters each element at once
into the force vector and the CSR data [K_ff.data | K_fp.data] through the map built once in
``mechanics._Pattern`` (no per-element matrix buffer). With TONGUEPIPE_SOLVER_THREADS=n > 1 the element loop
runs on n threads (prange, ``_elements_parallel``, not cached) into a buffer that ``_scatter`` adds serially.
``@njit(cache=True)``, no fastmath (FEBio parity: F is formed in FEBio's floating-point order), numpy error
model (0/0 gives NaN as in C++, e.g. FEBio's c3 = 0 rule). UT4 domains are not handled here (numpy path).

Material codes: 0 Mooney-Rivlin, 1 trans-iso Mooney-Rivlin (+ active), 2 neo-Hookean.
Parameter vector prm (float64[19]): c1 c2 k pressure_model c3eff c4 c5 lam_max mu lambda has_active Tmax ca0
camax beta l0 refl active_uncoupled active_consistent.
"""

from __future__ import annotations

import math
import os

import numba
import numpy as np
from numba import njit, prange

from .elements import NegativeJacobian

VI = np.array([0, 1, 2, 0, 1, 0], dtype=np.int64)
VJ = np.array([0, 1, 2, 1, 2, 2], dtype=np.int64)

KIND_CODES = {"mooney-rivlin": 0, "trans-iso-mooney-rivlin": 1, "neo-hookean": 2}
_state = {"parallel": False}


def set_threads_from_env() -> None:
    """Use TONGUEPIPE_SOLVER_THREADS (default 1) threads for the element loop."""
    try:
        n = int(os.environ.get("TONGUEPIPE_SOLVER_THREADS", "1"))
    except ValueError:
        n = 1
    if n > 1:
        numba.set_num_threads(min(n, numba.config.NUMBA_NUM_THREADS))
        _state["parallel"] = True
    else:
        _state["parallel"] = False


_JIT = {"cache": True, "error_model": "numpy"}


@njit(**_JIT)
def _kd(i, j):
    return 1.0 if i == j else 0.0


@njit(**_JIT)
def _dU(J, K, pm):
    if pm == 0:
        return K * math.log(J) / J
    if pm == 1 or pm == 3:
        return 0.5 * K * (J - 1.0 / J)
    return K * (J - 1.0)


@njit(**_JIT)
def _ddU(J, K, pm):
    if pm == 0:
        return K * (1.0 - math.log(J)) / (J * J)
    if pm == 1 or pm == 3:
        return 0.5 * K * (1.0 + 1.0 / (J * J))
    return K


@njit(**_JIT)
def _mooney_rivlin(F, J, c1, c2, want_D, s, D, w):
    """Add σ̃ (3×3) into s and 𝕔̃ (Voigt 6×6) into D; w is (≥5, 3, 3) scratch."""
    Bt = w[0]
    Bt2 = w[1]
    sd = w[2]
    M = w[3]
    f = J ** (-2.0 / 3.0)
    for i in range(3):
        for j in range(3):
            Bt[i, j] = f * (F[i, 0] * F[j, 0] + F[i, 1] * F[j, 1] + F[i, 2] * F[j, 2])
    for i in range(3):
        for j in range(3):
            Bt2[i, j] = Bt[i, 0] * Bt[0, j] + Bt[i, 1] * Bt[1, j] + Bt[i, 2] * Bt[2, j]
    I1 = Bt[0, 0] + Bt[1, 1] + Bt[2, 2]
    I2 = 0.5 * (I1 * I1 - (Bt2[0, 0] + Bt2[1, 1] + Bt2[2, 2]))
    a = c1 + c2 * I1
    trT = (a * I1 - c2 * (Bt2[0, 0] + Bt2[1, 1] + Bt2[2, 2])) / 3.0
    for i in range(3):
        for j in range(3):
            sd[i, j] = 2.0 / J * (a * Bt[i, j] - c2 * Bt2[i, j] - trT * _kd(i, j))
            s[i, j] += sd[i, j]
    if not want_D:
        return
    for i in range(3):
        for j in range(3):
            M[i, j] = c2 * (I1 * Bt[i, j] - Bt2[i, j])
    WC = c1 * I1 + 2.0 * c2 * I2
    a1 = 4.0 / (3.0 * J) * WC
    a2 = 4.0 * c2 / J
    a3 = 4.0 / (3.0 * J)
    a4 = 4.0 / (9.0 * J) * 2.0 * c2 * I2
    for I in range(6):
        i = VI[I]
        j = VJ[I]
        dij = _kd(i, j)
        for L in range(I, 6):
            k = VI[L]
            l = VJ[L]
            dkl = _kd(k, l)
            i4 = 0.5 * (_kd(i, k) * _kd(j, l) + _kd(i, l) * _kd(j, k))
            v = (
                -2.0 / 3.0 * (sd[i, j] * dkl + dij * sd[k, l])
                + a1 * (i4 - dij * dkl / 3.0)
                + a2 * (Bt[i, j] * Bt[k, l] - 0.5 * (Bt[i, k] * Bt[j, l] + Bt[i, l] * Bt[j, k]))
                - a3 * (M[i, j] * dkl + dij * M[k, l])
                + a4 * dij * dkl
            )
            D[I, L] += v
            if L != I:
                D[L, I] += v


@njit(**_JIT)
def _fibre_like(sf, cn, a, J, want_D, s, D):
    """Add (1/J) dev(sf a⊗a) into s and its consistent deviatoric tangent into D."""
    for i in range(3):
        for j in range(3):
            s[i, j] += sf / J * (a[i] * a[j] - _kd(i, j) / 3.0)
    if not want_D:
        return
    for I in range(6):
        i = VI[I]
        j = VJ[I]
        Aij = a[i] * a[j]
        dij = _kd(i, j)
        for L in range(I, 6):
            k = VI[L]
            l = VJ[L]
            Akl = a[k] * a[l]
            dkl = _kd(k, l)
            i4 = 0.5 * (_kd(i, k) * _kd(j, l) + _kd(i, l) * _kd(j, k))
            AI = Aij * dkl + dij * Akl
            v = (cn * (Aij * Akl - AI / 3.0 + dij * dkl / 9.0) + 2.0 * sf / 3.0 * (i4 + dij * dkl / 3.0 - AI)) / J
            D[I, L] += v
            if L != I:
                D[L, I] += v


@njit(**_JIT)
def _fibre(F, J, a0, ascl, prm, want_D, s, D, av):
    """Passive exp-linear fibre and the active contraction of trans-iso Mooney-Rivlin (av: (3,) scratch)."""
    for i in range(3):
        av[i] = F[i, 0] * a0[0] + F[i, 1] * a0[1] + F[i, 2] * a0[2]
    lam = math.sqrt(av[0] * av[0] + av[1] * av[1] + av[2] * av[2])
    for i in range(3):
        av[i] = av[i] / lam
    a = av
    lt = J ** (-1.0 / 3.0) * lam
    c3 = prm[4]
    c4 = prm[5]
    c5 = prm[6]
    lm = prm[7]
    if lt >= 1.0:
        c6 = c3 * (math.exp(c4 * (lm - 1.0)) - 1.0) - c5 * lm
        if lt < lm:
            e = math.exp(c4 * (lt - 1.0))
            sf = c3 * (e - 1.0)
            cn = c3 * (2.0 + e * (c4 * lt - 2.0))
        else:
            sf = c5 * lt + c6
            cn = -c5 * lt - 2.0 * c6
        _fibre_like(sf, cn, a, J, want_D, s, D)
    if prm[10] != 0.0:
        Tmax = prm[11]
        ca0 = prm[12]
        camax = prm[13]
        if camax <= 0.0:
            camax = ca0
        beta = prm[14]
        dl = prm[16] * lt - prm[15]
        if ascl > 0.0 and dl >= 0.0:
            r2 = (camax / ca0) ** 2
            E = math.expm1(beta * dl)
            T = Tmax * ascl * E / (E + r2)
            dT = Tmax * ascl * beta * prm[16] * (E + 1.0) * r2 / ((E + r2) * (E + r2))
            if prm[17] != 0.0:
                _fibre_like(T, lt * dT - 2.0 * T, a, J, want_D, s, D)
            else:
                for i in range(3):
                    for j in range(3):
                        s[i, j] += T * a[i] * a[j]
                if want_D:
                    cA = lt * dT - 2.0 * T
                    cI = (T - lt * dT / 3.0) if prm[18] != 0.0 else 0.0
                    for I in range(6):
                        Aij = a[VI[I]] * a[VJ[I]]
                        for L in range(6):
                            D[I, L] += cA * Aij * a[VI[L]] * a[VJ[L]] + cI * Aij * _kd(VI[L], VJ[L])


@njit(**_JIT)
def _add_pressure(p, Jupp, want_D, s, D):
    """σ += p I; 𝕔 += p (I⊗I − 2𝕀) + Jupp I⊗I."""
    for i in range(3):
        s[i, i] += p
    if not want_D:
        return
    for I in range(3):
        for L in range(3):
            D[I, L] += p + Jupp
        D[I, I] -= 2.0 * p
    for I in range(3, 6):
        D[I, I] -= p


@njit(**_JIT)
def _material(F, J, a0, ascl, kind, prm, three_field, pbar, want_D, s, D, w, av):
    """σ (3×3) and D (6×6) at one point; pbar is the element pressure of the three-field formulation."""
    s[:, :] = 0.0
    if want_D:
        D[:, :] = 0.0
    if kind == 2:
        mu = prm[8]
        lmb = prm[9]
        lnJ = math.log(J)
        for i in range(3):
            for j in range(3):
                Bij = F[i, 0] * F[j, 0] + F[i, 1] * F[j, 1] + F[i, 2] * F[j, 2]
                s[i, j] = mu / J * (Bij - _kd(i, j)) + lmb * lnJ / J * _kd(i, j)
        if want_D:
            m2 = 2.0 * (mu - lmb * lnJ) / J
            for I in range(3):
                for L in range(3):
                    D[I, L] = lmb / J
                D[I, I] += m2
            for I in range(3, 6):
                D[I, I] = 0.5 * m2
        return
    _mooney_rivlin(F, J, prm[0], prm[1], want_D, s, D, w)
    if kind == 1:
        _fibre(F, J, a0, ascl, prm, want_D, s, D, av)
    pm = int(prm[3])
    if three_field:
        _add_pressure(pbar, 0.0, want_D, s, D)
    else:
        _add_pressure(_dU(J, prm[2], pm), J * _ddU(J, prm[2], pm), want_D, s, D)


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
        pbar = _dU(v / V, prm[2], int(prm[3]))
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
        kd = _ddU(v / V, prm[2], int(prm[3])) / V
        for a in range(nen):
            for i in range(3):
                for b in range(nen):
                    for k in range(3):
                        Ke[ks, 3 * a + i, 3 * b + k] += kd * gh[a, i] * gh[b, k]


@njit(**_JIT)
def _elements_serial(x, conn, G, w0, a0, ascl, kind, prm, three_field, want_K, fe, J_out, s_out, bad,
                     cmap, f, data):
    """Element loop, one thread, scratch allocated once; each element is scattered as soon as it is done
    (forces into f (n_nodes, 3), matrix entries into data = [K_ff.data | K_fp.data] through cmap), so no
    (m, 3nen, 3nen) buffer is needed."""
    nen = G.shape[2]
    nd = 3 * nen
    w = np.empty((11, 3, 3))
    D = np.empty((6, 6))
    g = np.empty((nen, 3))
    DB = np.empty((6, 3))
    gh = np.empty((nen, 3))
    av = np.empty(3)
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


@njit(parallel=True, error_model="numpy")
def _elements_parallel(x, conn, G, w0, a0, ascl, kind, prm, three_field, want_K, fe, Ke, J_out, s_out, bad):
    """Element loop over numba threads (chunks of elements share scratch); not cached (opt-in)."""
    nen = G.shape[2]
    m = G.shape[0]
    nchunk = 64
    for c in prange(nchunk):
        w = np.empty((11, 3, 3))
        D = np.empty((6, 6))
        g = np.empty((nen, 3))
        DB = np.empty((6, 3))
        gh = np.empty((nen, 3))
        av = np.empty(3)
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


def material_params(mat, c3eff: float) -> tuple[int, np.ndarray]:
    """(kind code, prm vector) of a MaterialSpec (see module docstring)."""
    from .materials import neo_hookean, uncoupled

    prm = np.zeros(19)
    prm[0:3] = mat.c1, mat.c2, mat.k
    if mat.kind != "neo-hookean":
        prm[3] = uncoupled.pressure_model_code(mat.pressure_model)
    prm[4:8] = c3eff, mat.c4, mat.c5, mat.lam_max
    if mat.kind == "neo-hookean":
        prm[8:10] = neo_hookean.lame(mat.E, mat.v)
    act = mat.active
    if act is not None and mat.kind == "trans-iso-mooney-rivlin":
        prm[10] = 1.0
        prm[11:17] = act.Tmax, act.ca0, act.camax, act.beta, act.l0, act.refl
        prm[17] = float(bool(act.uncoupled))
        prm[18] = float(bool(act.consistent_tangent))
    return KIND_CODES[mat.kind], prm


def _domain_setup(mech, di: int):
    d = mech.domains[di]
    P = d._prep
    if "kprm" not in P:
        m = len(P["conn"])
        P["kprm"] = material_params(d.material, P["c3eff"])
        P["a0k"] = P["a0"] if P["a0"] is not None else np.zeros((m, 3))
    return d, P


def domain_arrays(mech, di: int, x: np.ndarray, ascl, want_K: bool):
    """Element arrays of domain di: (fe (m, nen, 3), Ke (m, 3nen, 3nen) or None, J (m, ngp), σ (m, ngp, 3, 3)).

    Element matrices are kept only on the threaded path; single-threaded, Ke is None (the serial kernel
    scatters each element at once, see ``evaluate``), which is all element output needs.
    """
    d, P = _domain_setup(mech, di)
    conn, G, w0 = P["conn"], P["G"], P["w0"]
    m, ngp, nen, _ = G.shape
    kind, prm = P["kprm"]
    asc = mech._ascl(ascl, di, m)
    fe = np.empty((m, nen, 3))
    Ke = np.empty((m, 3 * nen, 3 * nen)) if (want_K and _state["parallel"]) else np.empty((1, 1, 1))
    J = np.empty((m, ngp))
    sig = np.empty((m, ngp, 3, 3))
    bad = np.zeros(m, np.int8)
    tf = P["formulation"] == "three-field"
    if _state["parallel"]:
        _elements_parallel(x, conn, G, w0, P["a0k"], asc, kind, prm, tf, want_K, fe, Ke, J, sig, bad)
    else:
        want_K = False
        f = np.zeros((mech.n_nodes, 3))
        _elements_serial(x, conn, G, w0, P["a0k"], asc, kind, prm, tf, False, fe, J, sig, bad,
                         np.zeros((1, 1), np.int32), f, np.zeros(0))
    nbad = int(bad.sum())
    if nbad:
        raise NegativeJacobian(nbad, d.name)
    return fe, (Ke if want_K else None), J, sig


def evaluate(mech, u: np.ndarray, ascl, want_K: bool):
    """(f_int (n_nodes, 3), K_ff, K_fp) of a Mechanics through the kernels (K's are None without want_K)."""
    x = mech.X + u
    f = np.zeros((mech.n_nodes, 3))
    pat = mech.pattern
    data = np.zeros(pat.nnz_ff + pat.nnz_fp if want_K else 0)
    for di, d in enumerate(mech.domains):
        if "ut4" in d._prep:  # UT4 domains: numpy path (node stars)
            mech._add_domain_numpy(di, x, ascl, want_K, f, data)
            continue
        cmap = pat.combined_map(di) if want_K else np.zeros((1, 1), np.int32)
        if _state["parallel"]:
            fe, Ke, _, _ = domain_arrays(mech, di, x, ascl, want_K)
            _scatter(d._prep["conn"], cmap, fe, Ke if want_K else np.empty((1, 1, 1)), want_K, f, data)
            continue
        _, P = _domain_setup(mech, di)
        conn, G, w0 = P["conn"], P["G"], P["w0"]
        m, ngp, nen, _ = G.shape
        kind, prm = P["kprm"]
        fe = np.empty((m, nen, 3))
        J = np.empty((m, ngp))
        sig = np.empty((m, ngp, 3, 3))
        bad = np.zeros(m, np.int8)
        _elements_serial(x, conn, G, w0, P["a0k"], mech._ascl(ascl, di, m), kind, prm,
                         P["formulation"] == "three-field", want_K, fe, J, sig, bad, cmap, f, data)
        nbad = int(bad.sum())
        if nbad:
            raise NegativeJacobian(nbad, d.name)
    if not want_K:
        return f, None, None
    K_ff, K_fp = pat.matrices(data[: pat.nnz_ff], data[pat.nnz_ff :])
    return f, K_ff, K_fp
