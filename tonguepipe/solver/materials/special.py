"""FEBio's own special functions, ported operation for operation so that laws using them round as FEBio's do
(they are Numerical-Recipes-style approximations, some only good to ~1e-7, so a library's exact function would
move iteration counts): expint_Ei (FECore/expint_Ei.cpp), the modified Bessel functions i1 and k1
(FECore/besselIK.cpp) and the incomplete Gamma function gamma_inc_Q (FECore/gamma.cpp: the NON-regularised
upper Γ(a, x), and 0 for a < 0 or x < 0, as FEBio returns). Scalar functions compiled by numba (the same IEEE
arithmetic and libm calls as FEBio's C++); ``Ei``, ``K1`` and ``Q`` are their array versions.
"""

from __future__ import annotations

import math
import sys

from numba import njit, vectorize

_JIT = {"cache": True, "error_model": "numpy"}

_EPS = sys.float_info.epsilon
_EULER = 0.5772156649015328606065120900824024310421
_EI_MAXITER = 100   # FEBio's MAXITER in expint_Ei.cpp


@njit(**_JIT)
def expint_Ei(x: float) -> float:
    """FEBio's Ei(x) for x ≠ 0 (series below |ln(10 eps)|, asymptotic above)."""
    if x == 0:
        return -math.inf
    eps = 10 * _EPS
    if abs(x) < abs(math.log(eps)):
        return _ei_sum(x, _EULER + (math.log(x) if x > 0 else math.log(-x)), x, False, eps)
    return _ei_sum(x, 1.0, 1.0 / x, True, eps) * math.exp(x) / x


@njit(**_JIT)
def _ei_sum(x: float, ei: float, d: float, asymptotic: bool, eps: float) -> float:
    """expint_Ei's one loop: ``ei`` plus the terms from ``d`` on until a term is below eps·|sum| (at most 101),
    each term the last times (i+1)/x (the asymptotic series) or i·x/(i+1)² (the power series), as FEBio's two
    loops add them."""
    i = 0
    while True:
        i += 1
        ei += d
        if abs(d) < eps * abs(ei) or i > _EI_MAXITER:
            break
        d *= (i + 1) / x if asymptotic else (i * x) / float(i + 1) ** 2
    return ei


@njit(**_JIT)
def i1(x: float) -> float:
    ax = abs(x)
    if ax < 3.75:
        y = x / 3.75
        y *= y
        ans = ax * (0.5 + y * (0.87890594 + y * (0.51498869 + y * (0.15084934 + y * (0.2658733e-1 + y * (
            0.301532e-2 + y * 0.32411e-3))))))
    else:
        y = 3.75 / ax
        ans = 0.2282967e-1 + y * (-0.2895312e-1 + y * (0.1787654e-1 - y * 0.420059e-2))
        ans = 0.39894228 + y * (-0.3988024e-1 + y * (-0.362018e-2 + y * (0.163801e-2 + y * (
            -0.1031555e-1 + y * ans))))
        ans *= math.exp(ax) / math.sqrt(ax)
    return -ans if x < 0.0 else ans


@njit(**_JIT)
def k1(x: float) -> float:
    if x <= 2.0:
        y = x * x / 4.0
        return (math.log(x / 2.0) * i1(x)) + (1.0 / x) * (1.0 + y * (0.15443144 + y * (-0.67278579 + y * (
            -0.18156897 + y * (-0.1919402e-1 + y * (-0.110404e-2 + y * (-0.4686e-4)))))))
    y = 2.0 / x
    return (math.exp(-x) / math.sqrt(x)) * (1.25331414 + y * (0.23498619 + y * (-0.3655620e-1 + y * (
        0.1504268e-1 + y * (-0.780353e-2 + y * (0.325614e-2 + y * (-0.68245e-3)))))))


_GLN = (76.18009172947146, -86.50532032941677, 24.01409824083091, -1.231739572450155,
        0.1208650973866179e-2, -0.5395239384953e-5)


@njit(**_JIT)
def gammaln(x: float) -> float:
    z = x
    gln = x + 5.5
    gln -= (x + 0.5) * math.log(gln)
    s = 1.000000000190015
    for c in _GLN:
        z += 1
        s += c / z
    return -gln + math.log(2.5066282746310005 * s / x)


@njit(**_JIT)
def _gser(a: float, x: float):
    ITMAX, EPS = 100, 3e-7
    gln = gammaln(a)
    if x > 0:
        ap = a
        s = 1.0 / a
        d = s
        for _ in range(1, ITMAX + 1):
            ap += 1
            d *= x / ap
            s += d
            if abs(d) < abs(s) * EPS:
                break
        return s * math.exp(-x + a * math.log(x) - gln), gln
    return 0.0, gln


@njit(**_JIT)
def _gcf(a: float, x: float):
    ITMAX, EPS = 100, 3e-7
    FPMIN = 10 * _EPS
    gln = gammaln(a)
    b = x + 1 - a
    c = 1.0 / FPMIN
    d = 1.0 / b
    h = d
    for i in range(1, ITMAX + 1):
        an = -i * (i - a)
        b += 2
        d = an * d + b
        if abs(d) < FPMIN:
            d = FPMIN
        c = b + an / c
        if abs(c) < FPMIN:
            c = FPMIN
        d = 1.0 / d
        de = d * c
        h *= de
        if abs(de - 1) < EPS:
            break
    return math.exp(-x + a * math.log(x) - gln) * h, gln


@njit(**_JIT)
def gamma_inc_Q(a: float, x: float) -> float:
    """FEBio's upper incomplete Gamma function Γ(a, x) (not regularised); 0 unless a, x >= 0."""
    if x >= 0 and a >= 0:
        if x < a + 1:
            gamser, gln = _gser(a, x)
            return (1 - gamser) * math.exp(gln)
        gammcf, gln = _gcf(a, x)
        return gammcf * math.exp(gln)
    return 0.0



@vectorize(["float64(float64)"], cache=True)
def Ei(x):
    return expint_Ei(x)


@vectorize(["float64(float64)"], cache=True)
def K1(x):
    return k1(x)


@vectorize(["float64(float64, float64)"], cache=True)
def Q(a, x):
    return gamma_inc_Q(a, x)
