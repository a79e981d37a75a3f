"""FEBio's ``Mooney-Rivlin von Mises Fibers`` (FEMRVonMisesFibers, uncoupled): Mooney-Rivlin (c1, c2) plus the
exp-linear fibre of trans iso Mooney-Rivlin (FEFiberExpLinearUC: c3, c4, c5, lam_max; trans_iso.fibre_dev)
spread in the plane of the local e1, e2 with a von Mises density around the angle tp:

n0(θ) = cos θ e1 + sin θ e2, θ on gipt Gauss points (gipt/10 intervals of π around tp − π/2, 10 Gauss-Legendre
points each), density ρ(θ) = e^(kf cos 2(θ − tp))/(π I0(kf)) (vmc = 1) or (1 − β)/π + β ρ (vmc = 2,
β = (I1(kf)/I0(kf))^var_n), I0, I1 FEBio's polynomial Bessel approximations; σ̃ = σ̃_MR + Σ w ρ σ̃_f(n0).
FEBio's tangent adds +⅔ (σ̃_MR⊗I + I⊗σ̃_MR) where the Mooney-Rivlin tangent has −⅔ (reproduced: not the
linearisation). FEBio gives no strain energy.
"""

from __future__ import annotations

import math

import numpy as np

from . import mooney_rivlin, trans_iso
from .base import Law
from .tensors import I3, dyad1s

_GAUSS = ((0.14887434, 0.29552422), (0.43339539, 0.26926672), (0.67940957, 0.21908636), (0.86506337, 0.14945135),
          (0.97390653, 0.06667134))
_PI = 3.14159265358979323846


def bessi0(x: float) -> float:
    """FEBio's bessi0 (the polynomial approximation of the modified Bessel function I0)."""
    if abs(x) < 3.75:
        y = (x / 3.75) * (x / 3.75)
        return 1.0 + y * (3.5156229 + y * (3.0899424 + y * (1.2067429 + y * (0.2659732 + y * (0.360768e-1
                                                                                          + y * 0.45813e-2)))))
    ax = abs(x)
    y = 3.75 / ax
    bx = math.exp(ax) / math.sqrt(ax)
    return (0.39894228 + y * (0.1328592e-1 + y * (0.225319e-2 + y * (-0.157565e-2 + y * (0.916281e-2 + y * (
        -0.2057706e-1 + y * (0.2635537e-1 + y * (-0.1647633e-1 + y * 0.392377e-2)))))))) * bx


def bessi1(x: float) -> float:
    """FEBio's bessi1 (I1)."""
    if abs(x) < 3.75:
        y = (x / 3.75) * (x / 3.75)
        return x * (0.5 + y * (0.87890594 + y * (0.51498869 + y * (0.15084934 + y * (0.2658733e-1 + y * (
            0.301532e-2 + y * 0.32411e-3))))))
    ax = abs(x)
    y = 3.75 / ax
    bx = math.exp(ax) / math.sqrt(ax)
    return (0.39894228 + y * (-0.3988024e-1 + y * (-0.362018e-2 + y * (0.163801e-2 + y * (-0.1031555e-1 + y * (
        0.2282967e-1 + y * (-0.2895312e-1 + y * (0.1787654e-1 + y * -0.420059e-2)))))))) * bx


class MRVonMisesFibers(Law):
    def __init__(self, node, build):
        super().__init__(node, build)
        self.gipt = int(self.param("gipt"))
        self.vmc = int(self.param("vmc"))
        if self.gipt < 10 or self.gipt % 10:
            raise ValueError(f"{node.where}: gipt must be a positive multiple of 10, got {self.gipt}")
        if self.vmc not in (1, 2):
            raise ValueError(f"{node.where}: vmc must be 1 (semi-circular) or 2 (constrained von Mises), got {self.vmc}")
        self.rule = self._rule(self.param("kf"), self.param("tp"), self.param("var_n"))

    def _rule(self, kf, tp, var_n):
        """[(θ, w ρ(θ))] of FEBio's points (its order and arithmetic)."""
        pas = _PI / (self.gipt // 10)
        out = []
        for j in range(0, self.gipt, 10):
            aa = tp - _PI / 2.0 + j // 10 * pas
            bb = tp - _PI / 2.0 + (j // 10 + 1) * pas
            for x, w in _GAUSS:
                for sgn in (1.0, -1.0):
                    out.append((pas / 2.0 * (sgn * x) + (aa + bb) / 2.0, w * pas / 2.0))
        rule = []
        for th, w in out:
            rho = 1.0 / (_PI * bessi0(kf)) * math.exp(kf * math.cos(2.0 * (th - tp)))
            if self.vmc == 2:
                beta = (bessi1(kf) / bessi0(kf)) ** var_n
                rho = (1.0 - beta) / _PI + beta / (_PI * bessi0(kf)) * math.exp(kf * math.cos(2.0 * (th - tp)))
            rule.append((th, w * rho))
        return rule

    def stress_tangent(self, mp, want_c=True):
        c1, c2 = self.value("c1", mp), self.value("c2", mp)
        c4, c5, lam_max = self.value("c4", mp), self.value("c5", mp), self.value("lam_max", mp)
        c3 = trans_iso.effective_c3(self.value("c3", mp), c4, c5, lam_max)
        F = mp.F
        s = mooney_rivlin.dev_stress(F, c1, c2)
        c = None
        if want_c:
            c = mooney_rivlin.dev_tangent(F, c1, c2) + dyad1s(s, np.broadcast_to(I3, s.shape)) * (4.0 / 3.0)
        Q = self.local_axes(mp)
        for th, wr in self.rule:
            n0 = math.cos(th) * Q[:, :, 0] + math.sin(th) * Q[:, :, 1]
            sf, cf = trans_iso.fibre_dev(F, n0, c3, c4, c5, lam_max)
            s = s + wr * sf
            if want_c:
                c = c + wr * cf
        return s, c
