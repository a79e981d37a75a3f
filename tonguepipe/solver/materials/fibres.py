"""FEBio's elastic fibre materials (FEElasticFiberMaterial: a0 = Q · unit(fiber), λ = |F a0|, a = F a0/λ):

* ``fiber-exp-linear`` (FEElasticFiberExpLinear/FEFiberExpLinear, coupled): for λ ≥ 1,
  σ = W_λ a⊗a / J with W_λ = c3 (exp(c4(λ − 1)) − 1) below ``lambda``, c5 λ + c6 above; 𝕔 = 4 W44 λ⁴/J a⊗a⊗a⊗a,
  W44 = (F_λλ − F_λ/λ)/(4λ²), F_λ = W_λ/λ; c3 = 0 means c5/c4 exp(−c4(lambda − 1)) (slope continuity).
* ``uncoupled fiber-exp-linear`` (FEUncoupledFiberExpLinear): the deviatoric fibre of trans iso Mooney-Rivlin on
  λ̃ = J^(−1/3) λ (trans_iso.fibre_dev), with the same c3 rule.
"""

from __future__ import annotations

import numpy as np

from .base import FibreLaw
from .tensors import I3, dyad, scal, scal4
from .trans_iso import effective_c3, fibre_dev, fibre_energy


class _Fibre(FibreLaw):
    a0 = FibreLaw.fibre_direction

    def _c(self, mp):
        c3, c4, c5, lam1 = (self.value(k, mp, d) for k, d in (("c3", 0.0), ("c4", 0.0), ("c5", 0.0), ("lambda", 1.0)))
        return effective_c3(c3, c4, c5, lam1), c4, c5, lam1


class FiberExpLinear(_Fibre):
    def stress_tangent(self, mp, want_c=True):
        c3, c4, c5, lam1 = self._c(mp)
        a = febio_Fa(mp.F, self.a0(mp))         # FEBio: a = F a0, l = a.unit() (l ≥ 1 decided by 1 ulp at F = I)
        l = np.sqrt(a[:, 0] * a[:, 0] + a[:, 1] * a[:, 1] + a[:, 2] * a[:, 2])
        a = a / l[:, None]
        A = np.einsum("ni,nj->nij", a, a)
        J = mp.J
        on = l >= 1.0
        toe = l < lam1
        c6 = c3 * (np.exp(c4 * (lam1 - 1.0)) - 1.0) - c5 * lam1
        e = np.exp(c4 * (l - 1.0))
        Wl = np.where(toe, c3 * (e - 1.0), c5 * l + c6)
        s = A * scal(np.where(on, Wl / J, 0.0))
        if not want_c:
            return s, None
        Fl = np.where(toe, c3 * (e - 1.0) / l, c5 + c6 / l)
        Fll = np.where(toe, -c3 * (e - 1.0) / (l * l) + c3 * c4 * e / l, -c6 / (l * l))
        W44 = (Fll - Fl / l) / (4 * l * l)
        return s, scal4(np.where(on, 4.0 * W44 * l ** 4 / J, 0.0)) * dyad(A, A)

    def energy(self, mp):
        c3, c4, c5, lam1 = self._c(mp)
        l = np.linalg.norm(np.einsum("nij,nj->ni", mp.F, self.a0(mp)), axis=1)
        return fibre_energy(l, c3, c4, c5, lam1)


class UncoupledFiberExpLinear(_Fibre):
    uncoupled = True

    def stress_tangent(self, mp, want_c=True):
        c3, c4, c5, lam1 = self._c(mp)
        s, c = fibre_dev(mp.F, self.a0(mp), c3, c4, c5, lam1)
        return s, (c if want_c else None)

    def energy(self, mp):
        from .trans_iso import fibre_kinematics

        c3, c4, c5, lam1 = self._c(mp)
        _, lt, _ = fibre_kinematics(mp.F, self.a0(mp))
        return fibre_energy(lt, c3, c4, c5, lam1)


class FiberPowLinear(_Fibre):
    """``fiber-pow-linear`` (FEFiberPowLinear, coupled) and, as ``uncoupled = True``, ``fiber-pow-linear-uncoupled``
    (FEFiberPowLinearUC, on C̃ and F̃): with I_n = n0·C n0, I0 = lam0², ξ = E/(4(β−1)) I0^(−3/2) (I0−1)^(2−β),
    b = ξ (I0−1)^(β−1) + E/(2√I0): for I_n ≥ 1 (``tension_only``, the default) σ = s_n N/J, N = n⊗n,
    n = F n0/√I_n, s_n = 2 I_n ξ (I_n−1)^(β−1) below I0, 2b I_n − E √I_n above; 𝕔 = c_n/J N⊗N with
    c_n = 4 I_n² ξ (β−1)(I_n−1)^(β−2) below I0, E √I_n above (the uncoupled law: dev σ and FEBio's projection);
    W = ξ/β (I_n−1)^β below I0, b(I_n − I0) − E(√I_n − √I0) + ξ/β (I0−1)^β above."""

    def _consts(self, mp):
        E, lam0, beta = self.value("E", mp), self.value("lam0", mp, 1.0), self.value("beta", mp, 2.0)
        I0 = lam0 * lam0
        ksi = E / 4 / (beta - 1) * I0 ** (-1.5) * (I0 - 1) ** (2 - beta)
        b = ksi * (I0 - 1) ** (beta - 1) + E / 2 / np.sqrt(I0)
        return E, beta, I0, ksi, b

    def _F(self, mp):
        return mp.F * scal(mp.J ** (-1.0 / 3.0)) if self.uncoupled else mp.F

    def stress_tangent(self, mp, want_c=True):
        from .tensors import dev, deviatoric_tangent

        E, beta, I0, ksi, b = self._consts(mp)
        F = self._F(mp)
        n0 = self.a0(mp)
        nt = np.einsum("nij,nj->ni", F, n0)
        In = febio_In(mp.F, n0, mp.J ** (-2.0 / 3.0) if self.uncoupled else None)   # FEBio: n0·(C n0)
        on = (In - 1 >= 0) if (self.uncoupled or self.param("tension_only", 1.0)) else np.ones(len(In), bool)
        nt = nt / np.sqrt(In)[:, None]
        N = np.einsum("ni,nj->nij", nt, nt)
        J = mp.J
        with np.errstate(invalid="ignore", divide="ignore"):
            toe = In < I0
            x = np.maximum(In - 1, 0.0)
            sn = np.where(toe, 2 * In * ksi * x ** (beta - 1), 2 * b * In - E * np.sqrt(In))
            s = N * scal(np.where(on, sn / J, 0.0))
            if not want_c:
                return (dev(s) if self.uncoupled else s), None
            cn = np.where(toe, 4 * In * In * ksi * (beta - 1) * x ** (beta - 2), E * np.sqrt(In))
            c = scal4(np.where(on, cn / J, 0.0)) * dyad(N, N)
        if self.uncoupled:
            return dev(s), np.where(on[:, None, None, None, None], deviatoric_tangent(c, s), 0.0)
        return s, c

    def energy(self, mp):
        E, beta, I0, ksi, b = self._consts(mp)
        F = self._F(mp)
        nt = np.einsum("nij,nj->ni", F, self.a0(mp))
        In = np.einsum("ni,ni->n", nt, nt)
        with np.errstate(invalid="ignore"):
            w = np.where(In < I0, ksi / beta * np.maximum(In - 1, 0.0) ** beta,
                         b * (In - I0) - E * (np.sqrt(In) - np.sqrt(I0)) + ksi / beta * (I0 - 1) ** beta)
        return np.where(In - 1 >= 0, w, 0.0)


class FiberCDF(_Fibre):
    """``fiber-CDF`` (FEFiberCDF) and ``fiber-CDF-uncoupled`` (FEFiberCDFUncoupled, on C̃ and F̃, dev and FEBio's
    projection): a fibre whose stiffness follows the ``cdf`` (the damage CDFs, without Dmax) of I_n − 1, integrated
    by the trapezoidal rule along the loading path from the last converged step (FEFiberCDFMaterialPoint: steps of
    at most 0.01 in I_n − 1), d2s = max(cdf, 0), ds = ∫ d2s, sed = ∫ ds. For I_n − 1 ≥ eps (machine epsilon):
    σ = 2 W_l/J n⊗n with W_l = E/4 ds (I_n − 1), 𝕔 = 4 W_ll/J n⊗n⊗n⊗n with W_ll = E/4 d2s, n = F n0."""

    has_state = True
    consistent_tangent = False
    DI_MAX = 1e-2

    def init_state(self, mp):
        z = np.zeros(mp.n)
        mp.state[self] = {"In_1": z.copy(), "sed": z.copy(), "ds": z.copy(), "d2s": z.copy()}

    def _F(self, mp):
        return mp.F * scal(mp.J ** (-1.0 / 3.0)) if self.uncoupled else mp.F

    def _cdf(self, X):
        from .damage import cdf

        return cdf(self.node.props["cdf"][0], X)

    def _integrate(self, mp, In_1):
        """(sed_t, ds_t, d2s_t) along the path from the committed state to In_1 (points in tension)."""
        st = mp.state[self]
        sed_p, ds_p, d2s_p, I_p = st["sed"].copy(), st["ds"].copy(), st["d2s"].copy(), st["In_1"].copy()
        big = np.abs(In_1 - I_p) > self.DI_MAX
        # a single step where the increment is small (FEFiberCDFMaterialPoint::Integrate)
        d2s_t = np.maximum(self._cdf(In_1), 0.0)
        dIn = In_1 - I_p
        sed_t = sed_p + ds_p * dIn + 0.25 * dIn * dIn * (d2s_t + d2s_p)
        ds_t = ds_p + 0.5 * dIn * (d2s_t + d2s_p)
        for i in np.flatnonzero(big):       # sub-steps of DI_MAX (FEFiberCDF::Integrate)
            Ip, d2p, dsp, sp = I_p[i], d2s_p[i], ds_p[i], sed_p[i]
            while True:
                It = min(Ip + self.DI_MAX, In_1[i]) if In_1[i] > Ip else In_1[i]
                d = It - Ip
                d2t = float(self._cdf(np.array([It]))[0])
                sp = sp + dsp * d + 0.25 * d * d * (d2t + d2p)
                dsp = dsp + 0.5 * d * (d2t + d2p)
                Ip, d2p = It, d2t
                if not It < In_1[i]:
                    break
            sed_t[i], ds_t[i], d2s_t[i] = sp, dsp, d2p
        return sed_t, ds_t, d2s_t

    def _trial(self, mp):
        F = self._F(mp)
        n0 = self.a0(mp)
        C = np.swapaxes(F, -1, -2) @ F
        In_1 = np.einsum("ni,nij,nj->n", n0, C, n0) - 1.0
        on = In_1 >= np.finfo(float).eps
        st = mp.state[self]
        sed, ds, d2s = st["sed"].copy(), st["ds"].copy(), np.where(In_1 <= 0, 0.0, st["d2s"])
        if on.any():
            s_t, ds_t, d2_t = self._integrate(mp, In_1)
            sed, ds, d2s = np.where(on, s_t, sed), np.where(on, ds_t, ds), np.where(on, d2_t, d2s)
        return F, n0, In_1, on, sed, ds, d2s

    def stress_tangent(self, mp, want_c=True):
        from .tensors import dev, deviatoric_tangent

        F, n0, In_1, on, _, ds, d2s = self._trial(mp)
        ksi = self.value("E", mp) / 4
        nt = np.einsum("nij,nj->ni", F, n0)
        N = np.einsum("ni,nj->nij", nt, nt)
        J = mp.J
        s = N * scal(np.where(on, 2.0 * ksi * ds * In_1 / J, 0.0))
        if not want_c:
            return (dev(s) if self.uncoupled else s), None
        c = dyad(N, N) * scal4(np.where(on, 4.0 * ksi * d2s / J, 0.0))
        if self.uncoupled:
            return dev(s), np.where(on[:, None, None, None, None], deviatoric_tangent(c, s), 0.0)
        return s, c

    def commit(self, mp):
        _, _, In_1, _, sed, ds, d2s = self._trial(mp)
        mp.state[self] = {"In_1": In_1, "sed": sed, "ds": ds, "d2s": d2s}


def febio_Fa(F: np.ndarray, a: np.ndarray) -> np.ndarray:
    """F a per point in FEBio's order (mat3d × vec3d: each row F_i0 a_x + F_i1 a_y + F_i2 a_z, left to right)."""
    x, y, z = a[..., 0], a[..., 1], a[..., 2]
    return np.stack([F[..., i, 0] * x + F[..., i, 1] * y + F[..., i, 2] * z for i in range(3)], axis=-1)


def febio_In(F: np.ndarray, n0: np.ndarray, Jm23: np.ndarray | None = None) -> np.ndarray:
    """I_n = n0·(C n0) in FEBio's floating-point order (FEElasticMaterialPoint::RightCauchyGreen, or
    DevRightCauchyGreen with J^(−2/3), then mat3ds × vec3d and the dot product): at F ≈ I a fibre switches on
    I_n − 1 ≥ 0, which 1 ulp decides, and only FEBio's order takes FEBio's branch (else the first time step
    of a deck differs from FEBio's by 1e-6 of its displacement)."""
    f = [[F[:, i, j] for j in range(3)] for i in range(3)]

    def cc(a, b):
        v = f[0][a] * f[0][b] + f[1][a] * f[1][b] + f[2][a] * f[2][b]
        return v if Jm23 is None else Jm23 * v

    xx, yy, zz, xy, yz, xz = cc(0, 0), cc(1, 1), cc(2, 2), cc(0, 1), cc(1, 2), cc(0, 2)
    x, y, z = n0[:, 0], n0[:, 1], n0[:, 2]
    vx = x * xx + y * xy + z * xz
    vy = x * xy + y * yy + z * yz
    vz = x * xz + y * yz + z * zz
    return x * vx + y * vy + z * vz


class FiberInLaw(_Fibre):
    """The fibres on I_n = n0·C n0 of FEBio's ``fiber-exp-pow`` (FEFiberExpPow), ``fiber-exp-pow-uncoupled``
    (FEFiberExpPowUC), ``fiber-NH`` (FEFiberNH) and ``fiber-NH-uncoupled`` (FEFiberNHUC); n = F n0 (the uncoupled
    laws on F̃ = J^(−1/3) F and C̃, then dev σ and FEBio's projection of the tangent), N = n⊗n, X = I_n − I0:

    * exp-pow: X = I_n − lam0² (uncoupled: I0 = 1), W_l = ξ X^(β−1) exp(α X^β), σ = 2 W_l/J N + μ/J sym(N (B − I)),
      𝕔 = 4 W_ll/J N⊗N + μ/J (N⊙B + B⊙N), W_ll = ξ X^(β−2) ((α X^β + 1) β − 1) exp(α X^β),
      W = ξ/(αβ) (exp(α X^β) − 1) (ξ/β X^β for α = 0) + μ/4 (n0·C² n0 − 2(I_n − 1) − 1);
    * NH: X = I_n − 1, σ = μ X/J N, 𝕔 = 2μ/J N⊗N, W = μ X²/4;
    * ``fiber-pow`` (FEFiberPow): X = I_n − 1, W = ξ X^β, σ = 2ξβ X^(β−1)/J N, 𝕔 = 4ξβ(β−1) X^(β−2)/J N⊗N, on for
      X ≥ 0 (always when ``tension_only`` is false);
    * ``fiber-natural-NH`` (FEFiberNaturalNH): ε = ln(λ/lam0), λ = |F n0|, n = F n0/λ; σ = ξ ε/J n⊗n,
      𝕔 = ξ (1 − 2ε)/J n⊗n⊗n⊗n, W = ξ ε²/2, on for ε > machine epsilon.

    Each law is on where FEBio's is: coupled exp-pow for X ≥ machine epsilon, coupled NH for X > 0, the
    uncoupled ones for X ≥ 0; zero otherwise (fibres take no compression).
    """

    def __init__(self, node, build):
        super().__init__(node, build)
        self.kind = {"fiber-NH": "nh", "fiber-NH-uncoupled": "nh", "fiber-pow": "pow",
                     "fiber-natural-NH": "natural"}.get(node.type, "exp-pow")
        self.uncoupled = node.type.endswith("uncoupled")

    def _kin(self, mp):
        F = mp.F * scal(mp.J ** (-1.0 / 3.0)) if self.uncoupled else mp.F
        n0 = self.a0(mp)
        nt = np.einsum("nij,nj->ni", F, n0)
        In = febio_In(mp.F, n0, mp.J ** (-2.0 / 3.0) if self.uncoupled else None)
        if self.kind == "natural":        # FEBio: nt = F n0 (mat3d × vec3d), λ = nt.unit()
            f = [[F[:, i, j] for j in range(3)] for i in range(3)]
            x, y, z = n0[:, 0], n0[:, 1], n0[:, 2]
            lam = np.sqrt(sum((f[i][0] * x + f[i][1] * y + f[i][2] * z) ** 2 for i in range(3)))
            X = np.log(lam / self.value("lam0", mp, 1.0))
            return F, n0, nt / lam[:, None], In, X, X > np.finfo(float).eps
        I0 = 1.0 if (self.uncoupled or self.kind in ("nh", "pow")) else self.value("lam0", mp, 1.0) ** 2
        X = In - I0
        if self.kind == "pow":
            on = (X >= 0.0) | (not self.param("tension_only", 1.0))
        elif self.kind == "nh":
            on = X >= 0.0 if self.uncoupled else X > 0.0
        else:
            on = X >= (0.0 if self.uncoupled else np.finfo(float).eps)
        return F, n0, nt, In, X, on

    def stress_tangent(self, mp, want_c=True):
        from .tensors import dev, deviatoric_tangent, dyad4s

        F, n0, nt, In, X, on = self._kin(mp)
        N = np.einsum("ni,nj->nij", nt, nt)
        J = mp.J
        Xp = np.where(on, X, 1.0)          # the off points: any admissible value, their terms are zeroed
        if self.kind == "nh":
            mu = self.value("mu", mp)
            s = N * scal(np.where(on, mu * X / J, 0.0))
            c = scal4(np.where(on, 2.0 * mu / J, 0.0)) * dyad(N, N) if want_c else None
        elif self.kind == "natural":
            ksi = self.value("ksi", mp)
            s = N * scal(np.where(on, ksi * X / J, 0.0))
            c = scal4(np.where(on, ksi * (1 - 2 * X) / J, 0.0)) * dyad(N, N) if want_c else None
        elif self.kind == "pow":
            ksi, beta = self.value("ksi", mp), self.value("beta", mp, 2.0)
            with np.errstate(invalid="ignore"):
                s = N * scal(np.where(on, 2 * ksi * beta * X ** (beta - 1) / J, 0.0))
                c = (scal4(np.where(on, 4 * ksi * beta * (beta - 1) * X ** (beta - 2) / J, 0.0)) * dyad(N, N)
                     if want_c else None)
        else:
            ksi, mu = self.value("ksi", mp), self.value("mu", mp)
            alpha, beta = self.value("alpha", mp), self.value("beta", mp, 2.0)
            tmp = alpha * Xp ** beta
            Wl = ksi * Xp ** (beta - 1.0) * np.exp(tmp)
            B = F @ np.swapaxes(F, -1, -2)
            NB = N @ (B - I3)
            s = (N * scal(2.0 * Wl / J) + 0.5 * (NB + np.swapaxes(NB, -1, -2)) * scal(mu / J))
            s = s * scal(on.astype(float))
            c = None
            if want_c:
                Wll = ksi * Xp ** (beta - 2.0) * ((tmp + 1.0) * beta - 1.0) * np.exp(tmp)
                c = (scal4(4.0 * Wll / J) * dyad(N, N) + scal4(mu / J) * dyad4s(N, B)) * scal4(on.astype(float))
        if self.uncoupled:
            if not want_c:
                return dev(s), None
            return dev(s), np.where(on[:, None, None, None, None], deviatoric_tangent(c, s), 0.0)
        return s, c

    def energy(self, mp):
        F, n0, nt, In, X, on = self._kin(mp)
        Xp = np.where(on, X, 0.0)
        if self.kind == "nh":
            return np.where(on, 0.25 * self.value("mu", mp) * Xp * Xp, 0.0)
        if self.kind == "natural":
            return np.where(on, 0.5 * self.value("ksi", mp) * Xp * Xp, 0.0)
        if self.kind == "pow":
            with np.errstate(invalid="ignore"):     # X < 0 off: its power is discarded
                return np.where(on, self.value("ksi", mp) * X ** self.value("beta", mp, 2.0), 0.0)
        ksi, mu = self.value("ksi", mp), self.value("mu", mp)
        alpha, beta = self.value("alpha", mp), self.value("beta", mp, 2.0)
        w = (ksi / (alpha * beta) * (np.exp(alpha * Xp ** beta) - 1.0) if alpha > 0 else ksi / beta * Xp ** beta)
        C = np.swapaxes(F, -1, -2) @ F
        n0C2n0 = np.einsum("ni,nij,njk,nk->n", n0, C, C, n0)
        w = w + mu * (n0C2n0 - 2.0 * (In - 1.0) - 1.0) / 4.0
        return np.where(on, w, 0.0)
