"""FEBio's bond relaxation functions g(t) of reactive viscoelasticity (FEBioMech/FEBondRelaxation.cpp).

Each is evaluated for a generation's elapsed time t at the generation's deformation U (the functions of the
distortion use K2 = |dev h| with h = ½ ln(U Uᵀ), FEBio's left Hencky strain), vectorised over points:
* ``relaxation-exponential`` exp(−t/τ);
* ``relaxation-exp-distortion`` exp(−t/(τ0 + τ1 K2^α));
* ``relaxation-Fung`` [τ2 e^(−t/τ2) − τ1 e^(−t/τ1) + t (Ei(−t/τ2) − Ei(−t/τ1))]/(τ2 − τ1) for t > 0, else 1,
  clipped at 0;
* ``relaxation-power`` (1 + t/τ)^(−β);
* ``relaxation-CSexp`` ts K1(ts), ts = 2√(t/τ) (1 at t = 0);
* ``relaxation-CSexp-dist-user`` the same with τ(K2) a math function;
* ``relaxation-Malkin-dist-user`` with τ1(K2), τ2(K2), β(K2): (β−1) t^(1−β) (Γ(β−1, t/τ2) − Γ(β−1, t/τ1))
  /(τ1^(1−β) − τ2^(1−β)) for β ≠ 1, else (Ei(−t/τ2) − Ei(−t/τ1))/ln(τ1/τ2); 1 at t = 0.
Ei, K1 and Γ(a, x) are FEBio's own approximations (special.py; Γ(a, x) = 0 for a < 0, as FEBio's).
"""

from __future__ import annotations

import numpy as np

from . import special

_Ei = special.Ei
_k1 = special.K1
_Q = special.Q


def distortion(U: np.ndarray) -> np.ndarray:
    """K2 = |dev(½ ln(U Uᵀ))| (N,)."""
    B = U @ np.swapaxes(U, -1, -2)
    l2, v = np.linalg.eigh(B)
    h = np.einsum("nik,nk,njk->nij", v, 0.5 * np.log(l2), v)
    hd = h - np.trace(h, axis1=1, axis2=2)[:, None, None] / 3.0 * np.eye(3)
    return np.sqrt(np.einsum("nij,nij->n", hd, hd))


class Relaxation:
    """One relaxation function of a MatNode (type, params, function-valued properties)."""

    def __init__(self, node):
        from .registry import info

        self.kind = node.type
        defaults = {k: prm.default for k, prm in info(node.type).params.items()}
        self.p = {k: float(v) for k, v in defaults.items()}
        self.p.update({k: float(v) for k, (v, _) in node.params.items() if isinstance(v, (int, float))})
        self.f = {k: _function(n[0]) for k, n in node.props.items()}

    def __call__(self, t: np.ndarray, U: np.ndarray) -> np.ndarray:
        """g at elapsed times t (N,) for the generation deformations U (N, 3, 3)."""
        t = np.asarray(t, dtype=float)
        k = self.kind
        p = self.p
        if k == "relaxation-exponential":
            return np.exp(-t / p["tau"])
        if k == "relaxation-exp-distortion":
            tau = p["tau0"] + p.get("tau1", 0.0) * distortion(U) ** p.get("alpha", 1.0)
            return np.exp(-t / tau)
        if k == "relaxation-power":
            return (1 + t / p["tau"]) ** (-p["beta"])
        if k == "relaxation-Fung":
            t1, t2 = p["tau1"], p["tau2"]
            with np.errstate(divide="ignore", invalid="ignore"):
                tt = np.where(t > 0, t, 1.0)
                g = (t2 * np.exp(-tt / t2) - t1 * np.exp(-tt / t1) + tt * (_Ei(-tt / t2) - _Ei(-tt / t1))) / (t2 - t1)
            g = np.where(t > 0, g, 1.0)
            return np.where(g < 0, 0.0, g)
        if k in ("relaxation-CSexp", "relaxation-CSexp-dist-user"):
            tau = p["tau"] if k == "relaxation-CSexp" else self.f["tau"](distortion(U))
            tt = np.where(t == 0, 1.0, t)
            ts = 2 * np.sqrt(tt / tau)
            return np.where(t == 0, 1.0, ts * _k1(ts))
        if k == "relaxation-Malkin-dist-user":
            K2 = distortion(U)
            tau1, tau2, beta = self.f["tau1"](K2), self.f["tau2"](K2), self.f["beta"](K2)
            tt = np.where(t == 0, 1.0, t)
            bm1 = beta - 1
            with np.errstate(divide="ignore", invalid="ignore"):
                Q1 = _Q(bm1, tt / tau1)
                Q2 = _Q(bm1, tt / tau2)
                den = tau1 ** (-bm1) - tau2 ** (-bm1)
                g_b = bm1 * tt ** (-bm1) * (Q2 - Q1) / den
                g_1 = (_Ei(-tt / tau2) - _Ei(-tt / tau1)) / np.log(tau1 / tau2)
            return np.where(t == 0, 1.0, np.where(beta != 1, g_b, g_1))
        raise ValueError(f"unsupported relaxation {k!r}")


def _function(node):
    """A function-valued property (FEBio's FEFunction1D): type "math" with a <math> expression."""
    from ..mathexpr import Expression

    if node.type != "math":
        raise ValueError(f"unsupported function type {node.type!r} (math)")
    expr = Expression(str(node.params["math"][0]))
    return expr.of
