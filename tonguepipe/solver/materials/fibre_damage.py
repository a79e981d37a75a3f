"""FEBio's continuous-damage fibres (FEBioMech/FEContinuousElasticDamage.cpp, FEDamageElasticFiber):
``damage fiber power``, ``damage fiber exponential`` and ``damage fiber exp-linear``.

A fibre of strain energy m(P), P = (1 − D) ψ0 − ψc (P ≥ 0), on a fibre invariant ψ0 of C and the fibre a0
(power: ψ0 = κ I1 + (1 − 3κ/2)(I1 I4 − I5), ψc = 2, m = a1 P^a2 (its ∂²ψ0/∂C² uses FEBio's dyad4s(a0, I, a0));
exponential: ψ0 = κ I1 + (1 − 3κ) I4, ψc = 1, m = k1/(2k2)(exp(k2 P²) − 1); exp-linear: ψ0 = √I4, ψc = 1,
m the exponential-linear fibre in the stretch with c3, c4, c5 and ``lambda``). From the time t0 on the damage
D = D1 + D2 grows with β = ⟨b_t − b_ini⟩, b_t = b_prev + ⟨ψ0 − ψ0_prev⟩ (the fatigue part D1 = Ds (1 − (1 − r_s)^(β/β_s)),
Ds = Dmax (1 − (1 − r_inf)^(γ/γmax)) with γ the largest ⟨ψ0 − ψ0_ini⟩ so far, D2 = D3(γ) (D2_a(e^(D2_b β) − 1)
+ D2_c(e^(D2_d β) − 1)), r_s = r_inf = 0.99); ψ0_ini and b_ini are those of the first evaluation from t0 on.
σ = (1 − D) m′(P) F (2 ∂ψ0/∂C) Fᵀ/J; 𝕔 is FEBio's: the elastic part at fixed D minus the damage growth terms
where ψ0 grows (FEBio's thresholds 1e-9), so it is not the linearisation.

As FEBio's material point does, the state of a step attempt is kept from one evaluation to the next (the
"first evaluation" values), and a converged step commits the last evaluation's b_t, γ and ψ0 as the
previous ones.
"""

from __future__ import annotations

import math

import numpy as np

from .base import FibreLaw, trial_state
from .fibres import febio_In
from .tensors import dyad, scal, scal4

R_S = R_INF = 0.99
EPS = 1e-9          # FEBio's "NOTE: should be machine eps"


def _mb(x):
    return np.maximum(x, 0.0)


def _sign(x):
    return np.where(x > 0.0, 1.0, 0.0)


def _dyad4s_aKb(a, b):
    """FEBio's tens4ds dyad4s(a, K, b) with K = I (FECore/tens4ds.hpp, entry by entry in Voigt order), full."""
    ax, ay, az = a[:, 0], a[:, 1], a[:, 2]
    bx, by, bz = b[:, 0], b[:, 1], b[:, 2]
    one, zero = 1.0, 0.0
    K = [[one, zero, zero], [zero, one, zero], [zero, zero, one]]
    v = {}
    v[0, 0] = ax * K[0][0] * bx
    v[1, 1] = ay * K[1][1] * by
    v[2, 2] = az * K[2][2] * bz
    v[0, 1] = 0.5 * (ax * K[0][1] * by + ay * K[1][0] * bx)
    v[0, 2] = 0.5 * (ax * K[0][2] * bz + az * K[2][0] * bx)
    v[1, 2] = 0.5 * (ay * K[1][2] * bz + az * K[2][1] * by)
    v[0, 3] = 0.25 * (ax * K[0][0] * by + ax * K[0][1] * bx + ax * K[1][0] * bx + ay * K[0][0] * bx)
    v[0, 4] = 0.25 * (ax * K[0][1] * bz + ax * K[0][2] * by + ay * K[2][0] * bx + az * K[1][0] * bx)
    v[0, 5] = 0.25 * (ax * K[0][0] * bz + ax * K[0][2] * bx + ax * K[2][0] * bx + az * K[0][0] * bx)
    v[1, 3] = 0.25 * (ay * K[1][0] * by + ay * K[1][1] * bx + ax * K[1][1] * by + ay * K[0][1] * by)
    v[1, 4] = 0.25 * (ay * K[1][1] * bz + ay * K[1][2] * by + ay * K[2][1] * by + az * K[1][1] * by)
    v[1, 5] = 0.25 * (ay * K[1][0] * bz + ay * K[1][2] * bx + ax * K[2][1] * by + az * K[0][1] * by)
    v[2, 3] = 0.25 * (az * K[2][0] * by + az * K[2][1] * bx + ax * K[1][2] * bz + ay * K[0][2] * bz)
    v[2, 4] = 0.25 * (az * K[2][1] * bz + az * K[2][2] * by + ay * K[2][2] * bz + az * K[1][2] * bz)
    v[2, 5] = 0.25 * (az * K[2][0] * bz + az * K[2][2] * bx + ax * K[2][2] * bz + az * K[0][2] * bz)
    v[3, 3] = 0.25 * (ax * K[1][0] * by + ax * K[1][1] * bx + ax * K[1][0] * by + ay * K[0][0] * by)
    v[3, 4] = 0.25 * (ax * K[1][1] * bz + ax * K[1][2] * by + ay * K[2][0] * by + az * K[1][0] * by)
    v[3, 5] = 0.25 * (ax * K[1][0] * bz + ax * K[1][2] * bx + ax * K[2][0] * by + az * K[0][0] * by)
    v[4, 4] = 0.25 * (ay * K[2][1] * bz + ay * K[2][2] * by + ay * K[2][1] * bz + az * K[1][1] * bz)
    v[4, 5] = 0.25 * (ay * K[2][0] * bz + ay * K[2][2] * bx + ax * K[2][1] * bz + az * K[0][1] * bz)
    v[5, 5] = 0.25 * (ax * K[2][0] * bz + ax * K[2][2] * bx + ax * K[2][0] * bz + az * K[0][0] * bz)
    pairs = ((0, 0), (1, 1), (2, 2), (0, 1), (1, 2), (0, 2))
    out = np.zeros((len(a), 3, 3, 3, 3))
    for I, (i, j) in enumerate(pairs):
        for J, (k, l) in enumerate(pairs):
            x = v[min(I, J), max(I, J)]
            for p, q in ((i, j), (j, i)):
                for r, t in ((k, l), (l, k)):
                    out[:, p, q, r, t] = x
    return out


class DamageFiber(FibreLaw):
    has_state = True
    consistent_tangent = False
    PSI_C = 1.0

    def __init__(self, node, build):
        super().__init__(node, build)
        self.kind = node.type[len("damage fiber "):]
        if self.kind == "power":
            self.PSI_C = 2.0

    # -- the fibre: ψ0, 2 ∂ψ0/∂C (S0), 2 ∂²ψ0/∂C² (C0, None when zero), m and its derivatives ----------------
    def _psi(self, mp, a0):
        I4 = febio_In(mp.F, a0)
        M = np.einsum("ni,nj->nij", a0, a0)
        if self.kind == "power":
            k = 1.0 - 3.0 * self.param("kappa") / 2.0
            C = np.swapaxes(mp.F, -1, -2) @ mp.F
            I1 = np.einsum("nii->n", C)
            Ca = np.einsum("nij,nj->ni", C, a0)
            I5 = np.einsum("ni,ni->n", Ca, Ca)
            ACA = np.einsum("ni,nj->nij", a0, Ca) + np.einsum("ni,nj->nij", Ca, a0)
            T = np.eye(3) * scal(I4) + M * scal(I1) - ACA
            S0 = np.eye(3) * self.param("kappa") + T * k
            I = np.broadcast_to(np.eye(3), M.shape)
            C0 = (dyad(I, M) + dyad(M, I) - _dyad4s_aKb(a0, a0) * 2.0) * k
            return self.param("kappa") * I1 + k * (I1 * I4 - I5), S0 * 2.0, C0 * 2.0
        if self.kind == "exponential":
            k = self.param("kappa")
            C = np.swapaxes(mp.F, -1, -2) @ mp.F
            I1 = np.einsum("nii->n", C)
            return k * I1 + (1.0 - 3.0 * k) * I4, (np.eye(3) * k + M * (1.0 - 3.0 * k)) * 2.0, None
        l = np.sqrt(I4)
        return l, M * scal(0.5 / l) * 2.0, dyad(M, M) * scal4(-1.0 / (4.0 * l * l * l)) * 2.0

    def _m(self, P, order):
        """m (order 0), m′ (1) or m″ (2) at P (≥ 0)."""
        if self.kind == "power":
            a1, a2 = self.param("a1"), self.param("a2")
            return (a1 * P ** a2, a1 * a2 * P ** (a2 - 1.0), a1 * a2 * (a2 - 1.0) * P ** (a2 - 2.0))[order]
        if self.kind == "exponential":
            k1, k2 = self.param("k1"), self.param("k2")
            e = np.exp(k2 * P * P)
            v = ((0.5 * k1 / k2) * (e - 1), (k1 * P) * e, k1 * (1.0 + (2.0 * k2 * P * P)) * e)[order]
            return np.where(P <= 0, 0.0, v)
        c3, c4, c5 = self.param("c3"), self.param("c4"), self.param("c5")
        Pmax = self.param("lambda") - 1.0
        c6 = c3 * (math.exp(c4 * Pmax) - 1) - (Pmax + 1.0) * c5
        if order == 1:
            return np.where(P <= Pmax, c3 * (np.exp(c4 * P) - 1) / (P + 1.0), c5 + c6 / (P + 1.0))
        if order == 2:
            eP = np.exp(c4 * P)
            return np.where(P <= Pmax, c3 * c4 * eP / (P + 1) - c3 * (eP - 1) / ((P + 1) * (P + 1)),
                            -c6 / ((P + 1) * (P + 1)))
        from scipy.special import expi

        d0 = (c3 * (math.exp(-c4) * (expi(c4 * (Pmax + 1.0)) - expi(c4)) - math.log(Pmax + 1)) - c5 * Pmax
              - c6 * math.log(Pmax + 1.0))
        return np.where(P <= Pmax, c3 * (math.exp(-c4) * (expi(c4 * (P + 1.0)) - expi(c4)) - np.log(P + 1)),
                        c5 * P + c6 * np.log(P + 1.0) + d0)

    # -- the damage state ----------------------------------------------------------------------------------
    def init_state(self, mp):
        z = np.zeros(mp.n)
        c = np.full(mp.n, self.PSI_C)
        mp.state[self] = {"g_prev": z.copy(), "bt_prev": z.copy(), "psi_prev": c.copy(), "bt": z.copy(),
                          "g": z.copy(), "psi": c.copy(), "D": z.copy(), "init": np.zeros(mp.n, bool),
                          "psi_ini": c.copy(), "bt_ini": z.copy()}

    def _work(self, mp):
        return trial_state(self, mp, lambda: {k: v.copy() for k, v in mp.state[self].items()})

    def _damage(self, st, psi0, t):
        """FiberStress's update of the point (in place): D, b_t, γ, ψ0 from t0 on."""
        if not t >= self.param("t0") - EPS:
            return
        bt = st["bt_prev"] + _mb(psi0 - st["psi_prev"])
        new = ~st["init"]
        st["psi_ini"] = np.where(new, psi0, st["psi_ini"])
        st["bt_ini"] = np.where(new, bt, st["bt_ini"])
        st["init"] = np.ones_like(new)
        phi = _mb(psi0 - st["psi_ini"]) - st["g_prev"]
        gamma = np.where(phi > EPS, _mb(psi0 - st["psi_ini"]), st["g_prev"])
        beta = _mb(bt - st["bt_ini"])
        D3 = self._d3(gamma)
        D2f = self.param("D2_a") * (np.exp(self.param("D2_b") * beta) - 1) + self.param("D2_c") * (
            np.exp(self.param("D2_d") * beta) - 1)
        st["D"] = self._ds(gamma) * (1.0 - np.exp(math.log(1.0 - R_S) * beta / self.param("beta_s"))) + D3 * D2f
        st["bt"], st["g"], st["psi"] = bt, gamma, psi0

    def _ds(self, gamma):
        gmax, Dmax = self.param("gamma_max"), self.param("Dmax")
        return np.full_like(gamma, Dmax) if gmax == 0.0 else Dmax * (1.0 - np.exp(math.log(1.0 - R_INF) * gamma / gmax))

    def _d3(self, gamma):
        rg, inf, g0 = self.param("D3_rg"), self.param("D3_inf"), self.param("D3_g0")
        return inf / (1.0 + np.exp(-(gamma - g0) / rg)) if rg != 0 else np.full_like(gamma, inf)

    # -- FEBio's stress and tangent ------------------------------------------------------------------------
    def stress_tangent(self, mp, want_c=True):
        a0 = self.fibre_direction(mp)
        psi0, S0, C0 = self._psi(mp, a0)
        st = self._work(mp)
        self._damage(st, psi0, mp.t)
        D = st["D"]
        P = _mb((1.0 - D) * psi0 - self.PSI_C)
        F, J = mp.F, mp.J
        s0 = F @ S0 @ np.swapaxes(F, -1, -2) * scal(1.0 / J)
        dm = self._m(P, 1)
        s = s0 * scal(dm * (1.0 - D))
        if not want_c:
            return s, None
        d2m = self._m(P, 2)
        sxs = dyad(s0, s0)
        c = sxs * scal4(J * d2m * (1.0 - D))
        if C0 is not None:
            c0 = np.einsum("niI,njJ,nkK,nlL,nIJKL->nijkl", F, F, F, F, C0) * scal4(1.0 / J)
            c = c + c0 * scal4((1.0 - D) * dm)
        c = c - self._growth(st, psi0, D, dm, d2m) * sxs
        return s, c

    def _growth(self, st, psi0, D, dm, d2m):
        """The damage growth terms of FEBio's tangent, as scal4 factors of s0⊗s0."""
        bt, gamma, beta_s = st["bt"], st["g"], self.param("beta_s")
        beta = _mb(bt - st["bt_ini"])
        Ds = self._ds(gamma)
        ls = math.log(1 - R_S)
        dD1 = -Ds * (ls / beta_s) * np.exp(ls * beta / beta_s)
        D3 = self._d3(gamma)
        a, b, c_, d = (self.param(k) for k in ("D2_a", "D2_b", "D2_c", "D2_d"))
        dD2_dD3 = a * (np.exp(b * beta) - 1) + c_ * (np.exp(d * beta) - 1)
        dD2 = D3 * (a * b * np.exp(b * beta) + c_ * d * np.exp(d * beta))
        rg, inf, g0 = self.param("D3_rg"), self.param("D3_inf"), self.param("D3_g0")
        dD3 = np.zeros_like(gamma)
        if rg != 0:
            e = np.exp(-(gamma - g0) / rg)
            dD3 = inf * (e / rg) / ((1.0 + e) * (1.0 + e))
        gmax, Dmax = self.param("gamma_max"), self.param("Dmax")
        li = math.log(1 - R_INF)
        dDs = np.zeros_like(gamma) if gmax == 0.0 else -Dmax * (li / gmax) * np.exp(li * gamma / gmax)
        dD_dDs = 1.0 - np.exp(ls * beta / beta_s)
        dbeta = 0.25 * (_sign(bt - st["bt_ini"]) + 1) * (_sign(psi0 - st["psi_prev"]) + 1)
        dgamma = 0.5 * (_sign(psi0 - st["psi_ini"]) + 1)
        k = dm + d2m * (1 - D) * psi0
        out = np.where(psi0 - st["psi_prev"] > EPS, k * (dD1 + dD2) * dbeta, 0.0)
        phi = _mb(psi0 - st["psi_ini"]) - st["g_prev"]
        out = out + np.where(phi > EPS, k * (dD_dDs * dDs + dD2_dD3 * dD3) * dgamma, 0.0)
        return scal4(out)

    def energy(self, mp):
        psi0 = self._psi(mp, self.fibre_direction(mp))[0]
        D = mp.state[self]["D"] if self in mp.state else np.zeros(mp.n)
        return self._m(_mb((1.0 - D) * psi0 - self.PSI_C), 0)

    def commit(self, mp):
        st = self._work(mp)
        self._damage(st, self._psi(mp, self.fibre_direction(mp))[0], mp.t)
        mp.state.pop((self, "trial"), None)
        mp.state[self] = {**st, "g_prev": st["g"].copy(), "bt_prev": st["bt"].copy(), "psi_prev": st["psi"].copy()}
