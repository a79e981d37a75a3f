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
formulation, has its own serial loop, ``_tet4_serial``, with the point law written out
(``materials.point.tet4_law``): the same operations in the same order as the generic path (the tests check
the forces and matrices are equal, value for value), without the generic path's second F, point output and
scratch views: about 3x faster for a residual and 1.6x for a tangent on the 46k tongue
(benchmarks/results/kernels.txt). ``set_specialised(False)`` makes every domain take the generic loop. Both
loops share the element-matrix block (``_db``, ``_sg``, ``_bdb``); the laws' arithmetic lives in
``materials/`` only (``tet4_law`` calls the laws' point helpers; tests/test_solver_kernels_tet4.py fails if
its written-out forms and the generic ones part).

The point laws live beside their numpy references in ``materials/`` (``materials.point.material`` dispatches
on the law code); each material's parameters are one float64 vector with the named slots of
``materials.layout``.
"""

from __future__ import annotations

import sys

import numba
import numpy as np
from numba import njit, prange

from .elements import NegativeJacobian
from .materials import layout as L
from .materials._jit import JIT as _JIT
from .materials._jit import drop_stale_caches
from .materials.point import material as _material
from .materials.point import tet4_constants, tet4_law, tet4_scratch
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


@njit(inline="always", **_JIT)
def _gradients(G, e, q, Fi, g):
    """g[a] = ∇N_a in the current configuration at point q of element e (G: reference gradients, Fi = F⁻¹)."""
    for a in range(G.shape[2]):
        for j in range(3):
            g[a, j] = G[e, q, a, 0] * Fi[0, j] + G[e, q, a, 1] * Fi[1, j] + G[e, q, a, 2] * Fi[2, j]


@njit(inline="always", **_JIT)
def _db_sg(D, s, g, b, dv, DB):
    """DB = D·B_b with B_b the engineering-strain operator of node b (dv folded in); returns σ·∇N_b dv, the
    geometric stiffness's factor of node b."""
    gx = g[b, 0] * dv
    gy = g[b, 1] * dv
    gz = g[b, 2] * dv
    for I in range(6):
        DB[I, 0] = D[I, 0] * gx + D[I, 3] * gy + D[I, 5] * gz
        DB[I, 1] = D[I, 1] * gy + D[I, 3] * gx + D[I, 4] * gz
        DB[I, 2] = D[I, 2] * gz + D[I, 4] * gy + D[I, 5] * gx
    return (s[0, 0] * gx + s[0, 1] * gy + s[0, 2] * gz, s[1, 0] * gx + s[1, 1] * gy + s[1, 2] * gz,
            s[2, 0] * gx + s[2, 1] * gy + s[2, 2] * gz)


@njit(inline="always", **_JIT)
def _bdb(hx, hy, hz, DB, k):
    """Column k of B_aᵀ·DB (h = ∇N_a): the material stiffness's rows 3a, 3a+1, 3a+2 of node pair (a, b)."""
    return (hx * DB[0, k] + hy * DB[3, k] + hz * DB[5, k], hy * DB[1, k] + hx * DB[3, k] + hz * DB[4, k],
            hz * DB[2, k] + hy * DB[4, k] + hx * DB[5, k])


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
        _gradients(G, e, q, Fi, g)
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
            sgx, sgy, sgz = _db_sg(D, s, g, b, dv, DB)
            for a in range(nen):
                hx = g[a, 0]
                hy = g[a, 1]
                hz = g[a, 2]
                kg = hx * sgx + hy * sgy + hz * sgz
                for k in range(3):
                    v0, v1, v2 = _bdb(hx, hy, hz, DB, k)
                    Ke[ks, 3 * a, 3 * b + k] += v0
                    Ke[ks, 3 * a + 1, 3 * b + k] += v1
                    Ke[ks, 3 * a + 2, 3 * b + k] += v2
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
def _tet4_serial(x, conn, G, w0, a0, ascl, kind, prm, want_K, bad, cmap, f, data):
    """``_elements_serial`` for tet4 (one point) of ``materials.point.tet4_law``'s materials in the displacement formulation:
    the same sums in the same order, with F formed once, no point output (J, σ) and no element buffers, the
    forces and matrix entries added at once into f and data (through cmap). Returns the number of inverted
    elements (flagged in bad)."""
    c6, r2 = tet4_constants(prm)
    F = np.empty((3, 3))
    g = np.empty((4, 3))
    DB = np.empty((6, 3))
    s, D, Bm, Mm, Sd, av = tet4_scratch()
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
        tet4_law(F, J, a0, e, ascl[e], kind, prm, c6, r2, want_K, s, D, Bm, Mm, Sd, av)
        for a in range(4):
            n = conn[e, a]
            for i in range(3):
                f[n, i] += (s[i, 0] * g[a, 0] + s[i, 1] * g[a, 1] + s[i, 2] * g[a, 2]) * dv
        if not want_K:
            continue
        for b in range(4):
            sgx, sgy, sgz = _db_sg(D, s, g, b, dv, DB)
            for a in range(4):
                hx = g[a, 0]
                hy = g[a, 1]
                hz = g[a, 2]
                kg = hx * sgx + hy * sgy + hz * sgz
                row = 36 * a          # cmap[e] holds the element matrix by rows of 12: rows 3a, 3a+1, 3a+2
                for k in range(3):
                    c = 3 * b + k
                    # the generic kernel's Ke rows 3a..3a+2, column c; kg on the block diagonal
                    v0, v1, v2 = _bdb(hx, hy, hz, DB, k)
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
