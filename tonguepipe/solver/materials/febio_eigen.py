"""FEBio's two symmetric 3×3 eigen solvers, step by step, for the fibre integration rules that follow the
eigenvectors of C (``fibers-3d-gauss``, ``fibers-3d-gkt``).

Those rules place their fibres in the eigenvector frame, so the frame FEBio's solver returns (which vector,
its sign, its choice inside a repeated eigenvalue) decides the quadrature; only FEBio's own algorithm gives
FEBio's frame, numpy's LAPACK does not. Both are plain Python on one matrix (the rules need them once per
material point and evaluation).

* :func:`jacobi` is ``mat3ds::eigen`` (FECore/mat3d.cpp: cyclic Jacobi, unsorted);
* :func:`tred2_tql2` is ``mat3ds::eigen2`` (FECore/eig3.cpp: JAMA's Householder tridiagonalisation and QL,
  sorted ascending).

Each returns (eigenvalues [3], eigenvectors [3][3] with vectors[k] the k-th eigenvector).
"""

from __future__ import annotations

import math


def jacobi(xx, yy, zz, xy, yz, xz):
    a = [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]]
    v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    b = [a[0][0], a[1][1], a[2][2]]
    d = [a[0][0], a[1][1], a[2][2]]
    z = [0.0, 0.0, 0.0]

    def rotate(m, i, j, k, l, s, tau):
        g, h = m[i][j], m[k][l]
        m[i][j] = g - s * (h + g * tau)
        m[k][l] = h + s * (g - h * tau)

    for n in range(50):
        sm = abs(a[0][1]) + abs(a[0][2]) + abs(a[1][2])
        if sm <= 0.0:
            break
        tresh = 0.2 * sm / 9.0 if n < 3 else 0.0
        for i in range(2):
            for j in range(i + 1, 3):
                g = 100.0 * abs(a[i][j])
                if n > 3 and (abs(d[i]) + g) == abs(d[i]) and (abs(d[j]) + g) == abs(d[j]):
                    a[i][j] = 0.0
                elif abs(a[i][j]) > tresh:
                    h = d[j] - d[i]
                    if (abs(h) + g) == abs(h):
                        t = a[i][j] / h
                    else:
                        th = 0.5 * h / a[i][j]
                        t = 1.0 / (abs(th) + math.sqrt(1 + th * th))
                        if th < 0.0:
                            t = -t
                    c = 1.0 / math.sqrt(1.0 + t * t)
                    s = t * c
                    tau = s / (1.0 + c)
                    h = t * a[i][j]
                    z[i] -= h
                    z[j] += h
                    d[i] -= h
                    d[j] += h
                    a[i][j] = 0
                    for k in range(0, i):
                        rotate(a, k, i, k, j, s, tau)
                    for k in range(i + 1, j):
                        rotate(a, i, k, k, j, s, tau)
                    for k in range(j + 1, 3):
                        rotate(a, i, k, j, k, s, tau)
                    for k in range(3):
                        rotate(v, k, i, k, j, s, tau)
        for i in range(3):
            b[i] += z[i]
            d[i] = b[i]
            z[i] = 0.0
    return d, [[v[0][k], v[1][k], v[2][k]] for k in range(3)]


def _tred2(V, d, e):
    n = 3
    for j in range(n):
        d[j] = V[n - 1][j]
    for i in range(n - 1, 0, -1):
        scale = 0.0
        h = 0.0
        for k in range(i):
            scale = scale + abs(d[k])
        if scale == 0.0:
            e[i] = d[i - 1]
            for j in range(i):
                d[j] = V[i - 1][j]
                V[i][j] = 0.0
                V[j][i] = 0.0
        else:
            for k in range(i):
                d[k] /= scale
                h += d[k] * d[k]
            f = d[i - 1]
            g = math.sqrt(h)
            if f > 0:
                g = -g
            e[i] = scale * g
            h = h - f * g
            d[i - 1] = f - g
            for j in range(i):
                e[j] = 0.0
            for j in range(i):
                f = d[j]
                V[j][i] = f
                g = e[j] + V[j][j] * f
                for k in range(j + 1, i):
                    g += V[k][j] * d[k]
                    e[k] += V[k][j] * f
                e[j] = g
            f = 0.0
            for j in range(i):
                e[j] /= h
                f += e[j] * d[j]
            hh = f / (h + h)
            for j in range(i):
                e[j] -= hh * d[j]
            for j in range(i):
                f = d[j]
                g = e[j]
                for k in range(j, i):
                    V[k][j] -= (f * e[k] + g * d[k])
                d[j] = V[i - 1][j]
                V[i][j] = 0.0
        d[i] = h
    for i in range(n - 1):
        V[n - 1][i] = V[i][i]
        V[i][i] = 1.0
        h = d[i + 1]
        if h != 0.0:
            for k in range(i + 1):
                d[k] = V[k][i + 1] / h
            for j in range(i + 1):
                g = 0.0
                for k in range(i + 1):
                    g += V[k][i + 1] * V[k][j]
                for k in range(i + 1):
                    V[k][j] -= g * d[k]
        for k in range(i + 1):
            V[k][i + 1] = 0.0
    for j in range(n):
        d[j] = V[n - 1][j]
        V[n - 1][j] = 0.0
    V[n - 1][n - 1] = 1.0
    e[0] = 0.0


def _tql2(V, d, e):
    n = 3
    for i in range(1, n):
        e[i - 1] = e[i]
    e[n - 1] = 0.0
    f = 0.0
    tst1 = 0.0
    eps = 2.0 ** -52
    for l in range(n):
        tst1 = max(tst1, abs(d[l]) + abs(e[l]))
        m = l
        while m < n:
            if abs(e[m]) <= eps * tst1:
                break
            m += 1
        if m > l:
            while True:
                g = d[l]
                p = (d[l + 1] - g) / (2.0 * e[l])
                r = math.sqrt(p * p + 1.0 * 1.0)
                if p < 0:
                    r = -r
                d[l] = e[l] / (p + r)
                d[l + 1] = e[l] * (p + r)
                dl1 = d[l + 1]
                h = g - d[l]
                for i in range(l + 2, n):
                    d[i] -= h
                f = f + h
                p = d[m]
                c = c2 = c3 = 1.0
                el1 = e[l + 1]
                s = s2 = 0.0
                for i in range(m - 1, l - 1, -1):
                    c3 = c2
                    c2 = c
                    s2 = s
                    g = c * e[i]
                    h = c * p
                    r = math.sqrt(p * p + e[i] * e[i])
                    e[i + 1] = s * r
                    s = e[i] / r
                    c = p / r
                    p = c * d[i] - s * g
                    d[i + 1] = h + s * (c * g + s * d[i])
                    for k in range(n):
                        h = V[k][i + 1]
                        V[k][i + 1] = s * V[k][i] + c * h
                        V[k][i] = c * V[k][i] - s * h
                p = -s * s2 * c3 * el1 * e[l] / dl1
                e[l] = s * p
                d[l] = c * p
                if not abs(e[l]) > eps * tst1:
                    break
        d[l] = d[l] + f
        e[l] = 0.0
    for i in range(n - 1):
        k = i
        p = d[i]
        for j in range(i + 1, n):
            if d[j] < p:
                k = j
                p = d[j]
        if k != i:
            d[k] = d[i]
            d[i] = p
            for j in range(n):
                p = V[j][i]
                V[j][i] = V[j][k]
                V[j][k] = p


def tred2_tql2(xx, yy, zz, xy, yz, xz):
    V = [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]]
    d = [0.0, 0.0, 0.0]
    e = [0.0, 0.0, 0.0]
    _tred2(V, d, e)
    _tql2(V, d, e)
    return d, [[V[0][k], V[1][k], V[2][k]] for k in range(3)]
