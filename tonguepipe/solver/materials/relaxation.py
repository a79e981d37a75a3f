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
* ``relaxation-Malkin`` (constant τ1, τ2, β), ``relaxation-Malkin-distortion`` (τi = tic0 + tic1 exp(−K2/tis0))
  and ``relaxation-Malkin-dist-user`` (τ1(K2), τ2(K2), β(K2)): (β−1) t^(1−β) (Γ(β−1, t/τ2) − Γ(β−1, t/τ1))
  /(τ1^(1−β) − τ2^(1−β)) for β ≠ 1, else (Ei(−t/τ2) − Ei(−t/τ1))/ln(τ1/τ2); 1 at t = 0;
* ``relaxation-exp-dist-user`` exp(−t/τ(K2));
* ``relaxation-Park`` 1/(1 + (t/τ)^β), ``relaxation-Park-distortion`` with τ = τ0 + τ1 K2^α, β = β0 + β1 K2^α,
  ``relaxation-Park-dist-user`` with τ(K2), β(K2);
* ``relaxation-power-distortion`` and ``relaxation-power-dist-user``: (1 + t/τ)^(−β) with τ, β as Park's;
* ``relaxation-Prony`` Σ g_i exp(−t/t_i) / Σ g_i (FEBio refuses Σ g_i ≤ 0).
``relaxation-Carreau`` (τ of the rate of deformation) is not built.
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
        if self.kind == "relaxation-Prony" and not sum(self.p[f"g{i}"] for i in range(1, 7)) > 0:
            raise ValueError(f"{node.where}: relaxation-Prony needs g1 + ... + g6 > 0 (FEBio's Validate)")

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
        if k == "relaxation-exp-dist-user":
            return np.exp(-t / self.f["tau"](distortion(U)))
        if k in ("relaxation-Park", "relaxation-Park-distortion", "relaxation-Park-dist-user"):
            tau, beta = self._tau_beta(U)
            return 1.0 / (1.0 + (t / tau) ** beta)
        if k in ("relaxation-power-distortion", "relaxation-power-dist-user"):
            tau, beta = self._tau_beta(U)
            return (1.0 + t / tau) ** (-beta)
        if k == "relaxation-Prony":
            gs = [p[f"g{i}"] for i in range(1, 7)]
            return sum(g * np.exp(-t / p[f"t{i}"]) for i, g in enumerate(gs, 1)) / sum(gs)
        if k in ("relaxation-Malkin", "relaxation-Malkin-distortion", "relaxation-Malkin-dist-user"):
            if k == "relaxation-Malkin":
                tau1, tau2, beta = p["tau1"], p["tau2"], p["beta"]
            elif k == "relaxation-Malkin-distortion":
                K2 = distortion(U)
                tau1 = p["t1c0"] + p["t1c1"] * np.exp(-K2 / p["t1s0"])
                tau2 = p["t2c0"] + p["t2c1"] * np.exp(-K2 / p["t2s0"])
                beta = p["beta"]
            else:
                K2 = distortion(U)
                tau1, tau2, beta = self.f["tau1"](K2), self.f["tau2"](K2), self.f["beta"](K2)
            tau1, tau2, beta = (np.broadcast_to(np.asarray(x, float), t.shape) for x in (tau1, tau2, beta))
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

    def _tau_beta(self, U):
        """(τ, β) of the Park and power families: constants, τ0 + τ1 K2^α and β0 + β1 K2^α, or functions of K2."""
        p = self.p
        if self.kind == "relaxation-Park":
            return p["tau"], p["beta"]
        K2 = distortion(U)
        if self.kind.endswith("dist-user"):
            return self.f["tau"](K2), self.f["beta"](K2)
        K2a = K2 ** p["alpha"]
        return p["tau0"] + p["tau1"] * K2a, p["beta0"] + p["beta1"] * K2a


def _function(node):
    """A function-valued property (FEBio's FEFunction1D, materials/functions.py): its value."""
    from .functions import function

    return function(node).value
