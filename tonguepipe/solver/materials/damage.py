"""FEBio's ``elastic damage`` (FEDamageMaterial) and ``uncoupled elastic damage`` (FEDamageMaterialUC): the
``elastic`` law scaled by (1 − D), D = Dmax · CDF(Ξ), Ξ = max(criterion now, the largest criterion of the
converged steps) (FEDamageCDF::Damage; FEDamageMaterialPoint keeps Ξ_max, updated at the start of each step).
The tangent is FEBio's (1 − D) 𝕔 (the dependence of D on the deformation is left out, as FEBio does).

CDFs (FEDamageCDF.cpp): ``CDF Simo`` 1 − b − (1 − b)(1 − e^(−X/a)) a/X (X > 1e-12, else (1 − b)X/(2a));
``CDF log-normal`` ½ erfc(−ln(X/μ)/(σ√2)); ``CDF Weibull`` 1 − exp(−((X − ploc)/μ)^α) for X > ploc;
``CDF step`` 1 for X > μ; ``CDF quintic`` x³(10 − 15x + 6x²), x = (X − μmin)/(μmax − μmin), clipped.
Criteria (FEDamageCriterion.cpp): ``DC Simo`` √(2W), ``DC strain energy density`` W, ``DC specific strain
energy`` W/ρ, ``DC von Mises stress``, ``DC max shear stress`` (σ3 − σ1)/2, ``DC max normal stress`` σ3,
``DC max normal Lagrange strain`` E3, ``DC octahedral shear strain`` √(⅔ dev E : dev E), with W and σ those
of the ``elastic`` law (its deviatoric part for the uncoupled material).
"""

from __future__ import annotations

import math

import numpy as np

from .base import HistoryLaw, Law

_erfc = np.vectorize(math.erfc, otypes=[float])


def cdf(node, X: np.ndarray) -> np.ndarray:
    """The CDF value at X (N,) (not yet scaled by Dmax)."""
    from .registry import info

    k = node.type
    p = {n: float(prm.default) for n, prm in info(k).params.items()}
    p.update({n: float(v) for n, (v, _) in node.params.items()})
    X = np.asarray(X, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        if k == "CDF Simo":
            a, b = p.get("a", 0.0), p.get("b", 0.0)
            if a == 0:
                return np.zeros_like(X)
            big = 1 - b - (1.0 - b) * (1.0 - np.exp(-X / a)) * a / np.where(X > 1e-12, X, 1.0)
            return np.where(X >= 0, np.where(X > 1e-12, big, 0.5 * (1.0 - b) / a * X), 0.0)
        if k == "CDF log-normal":
            mu, sigma = p.get("mu", 1.0), p.get("sigma", 1.0)
            arg = -np.log(np.where(X > 0, X, 1.0) / mu) / sigma / math.sqrt(2.0)
            val = 0.5 * _erfc(np.where(X > 0, arg, math.inf))
            return np.where(X >= 0, val, 0.0)
        if k == "CDF Weibull":
            alpha, mu, ploc = p.get("alpha", 1.0), p.get("mu", 1.0), p.get("ploc", 0.0)
            return np.where(X > ploc, 1 - np.exp(-np.power(np.maximum(X - ploc, 0.0) / mu, alpha)), 0.0)
        if k == "CDF step":
            return np.where(X > p.get("mu", 1.0), 1.0, 0.0)
        if k == "CDF quintic":
            lo, hi = p.get("mumin", 0.0), p.get("mumax", 1.0)
            x = (X - lo) / (hi - lo)
            return np.where(X <= lo, 0.0, np.where(X >= hi, 1.0, x ** 3 * (10 - 15 * x + 6 * x * x)))
    raise ValueError(f"unsupported damage CDF {k!r}")


def _principal(A: np.ndarray) -> np.ndarray:
    return np.linalg.eigvalsh(A)      # ascending


def criterion(c: str, base: Law, mp) -> np.ndarray:
    """The damage criterion ``c`` (a ``DC …`` class name) at the points mp, W and σ those of the law ``base``."""
    if c in ("DC Simo", "DC strain energy density", "DC specific strain energy"):
        W = base.energy(mp)
        if c == "DC Simo":
            return np.sqrt(2 * np.maximum(W, 0.0))
        if c == "DC specific strain energy":
            return W / base.param("density", 1.0)
        return W
    if c in ("DC von Mises stress", "DC max shear stress", "DC max normal stress"):
        s = base.stress(mp)
        if c == "DC von Mises stress":
            d = s - np.trace(s, axis1=1, axis2=2)[:, None, None] / 3 * np.eye(3)
            return np.sqrt(1.5 * np.einsum("nij,nij->n", d, d))
        ps = _principal(s)
        return (ps[:, 2] - ps[:, 0]) / 2 if c == "DC max shear stress" else ps[:, 2]
    E = 0.5 * (np.swapaxes(mp.F, -1, -2) @ mp.F - np.eye(3))
    if c == "DC max normal Lagrange strain":
        return _principal(E).max(axis=1)
    if c == "DC octahedral shear strain":
        d = E - np.trace(E, axis1=1, axis2=2)[:, None, None] / 3 * np.eye(3)
        return np.sqrt(np.einsum("nij,nij->n", d, d) * (2.0 / 3.0))
    raise ValueError(f"unsupported damage criterion {c!r}")


class ElasticDamage(HistoryLaw):
    def __init__(self, node, build):
        super().__init__(node, build)
        self.cdf_node = node.props["damage"][0]
        self.crit = node.props["criterion"][0].type
        self.Dmax = float(self.cdf_node.params.get("Dmax", (1.0, None))[0])
        if self.base.uncoupled != self.uncoupled:
            raise ValueError("the elastic material of an elastic damage material must be "
                             + ("uncoupled" if self.uncoupled else "coupled (not uncoupled)"))

    def children(self):
        return [self.base]

    def init_state(self, mp):
        mp.state[self] = {"Emax": np.zeros(mp.n)}

    def criterion(self, mp) -> np.ndarray:
        return criterion(self.crit, self.base, mp)

    def damage(self, mp) -> np.ndarray:
        X = np.maximum(self.criterion(mp), mp.state[self]["Emax"])
        return cdf(self.cdf_node, X) * self.Dmax

    def stress_tangent(self, mp, want_c=True):
        d = self.damage(mp)
        s, c = self.base.stress_tangent(mp, want_c)
        return s * (1 - d)[:, None, None], (None if c is None else c * (1 - d)[:, None, None, None, None])

    def energy(self, mp):
        return self.base.energy(mp) * (1 - self.damage(mp))

    def commit(self, mp):
        st = mp.state[self]
        mp.state[self] = {"Emax": np.maximum(st["Emax"], self.criterion(mp))}


class UncoupledElasticDamage(ElasticDamage):
    uncoupled = True
