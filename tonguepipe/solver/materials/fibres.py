"""FEBio's elastic fibre materials (FEElasticFiberMaterial: a0 = Q · unit(fiber), λ = |F a0|, a = F a0/λ):

* ``fiber-exp-linear`` (FEElasticFiberExpLinear/FEFiberExpLinear, coupled): for λ ≥ 1,
  σ = W_λ a⊗a / J with W_λ = c3 (exp(c4(λ − 1)) − 1) below ``lambda``, c5 λ + c6 above; 𝕔 = 4 W44 λ⁴/J a⊗a⊗a⊗a,
  W44 = (F_λλ − F_λ/λ)/(4λ²), F_λ = W_λ/λ; c3 = 0 means c5/c4 exp(−c4(lambda − 1)) (slope continuity).
* ``uncoupled fiber-exp-linear`` (FEUncoupledFiberExpLinear): the deviatoric fibre of trans iso Mooney-Rivlin on
  λ̃ = J^(−1/3) λ (trans_iso.fibre_dev), with the same c3 rule.
"""

from __future__ import annotations

import numpy as np

from .base import FibreLaw, Law
from .tensors import I3, dyad, scal, scal4
from .trans_iso import effective_c3, fibre_dev, fibre_energy


class _Fibre(FibreLaw):
    a0 = FibreLaw.fibre_direction

    def _c(self, mp):
        c3, c4, c5, lam1 = (self.value(k, mp, d) for k, d in (("c3", 0.0), ("c4", 0.0), ("c5", 0.0), ("lambda", 1.0)))
        return effective_c3(c3, c4, c5, lam1), c4, c5, lam1


class _Projected(_Fibre):
    """A fibre whose uncoupled form is dev σ and FEBio's projection of its fictitious (σ, 𝕔): ``fictitious``
    gives those before the projection (zero where the fibre is off). Both are linear in (σ, 𝕔), so a
    continuous fibre distribution sums the fictitious parts over its directions and projects once."""

    def fictitious(self, mp, want_c=True):
        raise NotImplementedError

    def stress_tangent(self, mp, want_c=True):
        from .tensors import dev, deviatoric_tangent

        s, c = self.fictitious(mp, want_c)
        if not self.uncoupled:
            return s, c
        return dev(s), (None if c is None else deviatoric_tangent(c, s))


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


class FiberPowLinear(_Projected):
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

    def fictitious(self, mp, want_c=True):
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
                return s, None
            cn = np.where(toe, 4 * In * In * ksi * (beta - 1) * x ** (beta - 2), E * np.sqrt(In))
            c = scal4(np.where(on, cn / J, 0.0)) * dyad(N, N)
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
        i = np.flatnonzero(big)             # sub-steps of DI_MAX (FEFiberCDF::Integrate), all points at once
        if len(i):
            Ip, d2p, dsp, sp, target = I_p[i], d2s_p[i], ds_p[i], sed_p[i], In_1[i]
            going = np.ones(len(i), bool)
            while going.any():
                It = np.where(target > Ip, np.minimum(Ip + self.DI_MAX, target), target)
                d = It - Ip
                d2t = self._cdf(It)
                sp = np.where(going, sp + dsp * d + 0.25 * d * d * (d2t + d2p), sp)
                dsp = np.where(going, dsp + 0.5 * d * (d2t + d2p), dsp)
                Ip, d2p = np.where(going, It, Ip), np.where(going, d2t, d2p)
                going = going & (It < target)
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


class FiberInLaw(_Projected):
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

    def fictitious(self, mp, want_c=True):
        from .tensors import dyad4s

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
            s = N * scal(2.0 * Wl / J)
            if mu != 0.0:              # FEBio adds the shear term only then (so may we: it is zero)
                B = F @ np.swapaxes(F, -1, -2)
                NB = N @ (B - I3)
                s = s + 0.5 * (NB + np.swapaxes(NB, -1, -2)) * scal(mu / J)
            s = s * scal(on.astype(float))
            c = None
            if want_c:
                Wll = ksi * Xp ** (beta - 2.0) * ((tmp + 1.0) * beta - 1.0) * np.exp(tmp)
                c = scal4(on * (4.0 * Wll / J)) * dyad(N, N)
                if mu != 0.0:
                    c = c + scal4(on * (mu / J)) * dyad4s(N, B)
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


#: FEFiberEntropyChain's f_a: the coefficients of the series of the inverse Langevin function, each the quotient
#: of two double literals as C evaluates it (float(a) / float(b); Python's exact int quotient would differ)
_F_A_TEXT = (("3.0", None),
             ("9.0", "5.0"),
             ("297.0", "175.0"),
             ("1539.0", "875.0"),
             ("126117.0", "67373.0"),
             ("43733439.0", "21896875.0"),
             ("231321177.0", "109484375.0"),
             ("20495009043.0", "9306171875.0"),
             ("1073585186448381.0", "476522530859375.0"),
             ("4387445039583.0", "1944989921875.0"),
             ("1000263375846831627.0", "453346207767578125.0"),
             ("280865021365240713.0", "133337119931640625.0"),
             ("148014872740758343473.0", "75350125192138671875.0"),
             ("137372931237386537808993.0", "76480377070020751953125.0"),
             ("41722474198742657618857192737.0", "25674386102028896409912109375.0"),
             ("12348948373636682700768301125723.0", "8344175483159391333221435546875.0"),
             ("5001286000741585238340074032091091.0", "3590449627018291035442047119140625.0"),
             ("185364329915163811141785118512534489.0", "132846636199676768311355743408203125.0"),
             ("6292216384025878939310787532157558451.0", "4160197291516193533960877227783203125.0"),
             ("299869254759556271677902570230858640837.0", "170568088952163934892395966339111328125.0"),
             ("316689568216860631885141475537178451746044283.0", "148810301691076651811854156590061187744140625.0"),
             ("670194310437429598283653289122392937145371137.0", "258140319260030926612400067554187774658203125.0"),
             ("19697015384373759058671314622426656486031717197919.0", "6332687088594936951180328352888571262359619140625.0"),
             ("178793788985653424246012689916144867915861856840849.0", "49756827124674504616416865629838774204254150390625.0"),
             ("323844166067349737493036492206152479344269351967043143667.0", "82039106319990447886052744467343800746748447418212890625.0"),
             ("200808116689754604893460969866238617668631975356485302537199.0", "49409916306357883385918130190559334540655314922332763671875.0"),
             ("27506481209689719715275759452624078040221544551995885750037973.0", "7164437864421893090958128877631103508395020663738250732421875.0"),
             ("16356939619211770477227805130221533318985185730316048281126247721.0", "5122573073061653560035062147506239008502439774572849273681640625.0"),
             ("30976199222209837888906735596203249520053107250807132769871859115868101.0", "14801698741072505317694781203956860833766632412399612367153167724609375.0"),
             ("519588001407316958447129785511020819131555326399179970047767492196701159.0", "902903623205422824379381653441368510859764577156376354396343231201171875.0"))
F_A = tuple(float(a) / float(b) if b else float(a) for a, b in _F_A_TEXT)


class FiberEntropyChain(_Projected):
    """``fiber-entropy-chain`` (FEFiberEntropyChain, coupled: on (F, C), plus μ/J sym(N(B − I)) as fiber-exp-pow)
    and ``uncoupled fiber-entropy-chain`` (FEFiberEntropyChainUC: on F̃ and C̃, dev σ and FEBio's projection, no μ):
    a freely jointed chain of N links. With α = √I_n/√N, α0 = 1/√N and β(α) the n_term-term series of the inverse
    Langevin function L⁻¹(α) (F_A, in FEBio's Horner order), for I_n − 1 > machine epsilon:
    W_l = ξ N β(α)/(2√(N I_n)) − ξ √N/2 β(α0), σ = 2 W_l/J n⊗n (n = F n0),
    W_ll = ξ N (β′(α) α_I² + β(α) α_II), 𝕔 = 4 W_ll/J n⊗n⊗n⊗n.
    FEBio's strain energy uses a closed-form approximation of L⁻¹ instead of the series (so the stress is not
    exactly its derivative), and the uncoupled one evaluates it on C, not C̃: both reproduced as FEBio has them."""

    def _terms(self):
        m = min(int(self.param("n_term", 30)), len(F_A))
        return m

    def _series(self, a2, m):
        beta = 1 + F_A[m - 1] / F_A[m - 2] * a2
        for i in range(2, m):
            beta = 1 + F_A[m - i] / F_A[m - i - 1] * a2 * beta
        return beta

    def _series_derivative(self, a2, m):
        b = 1 + F_A[m - 1] / F_A[m - 2] * a2 * (2 * m - 1) / (2 * m - 3)
        for i in range(2, m):
            b = 1 + F_A[m - i] / F_A[m - i - 1] * a2 * b * (2 * m - 2 * i + 1) / (2 * m - 2 * i - 1)
        return F_A[0] * b

    def fictitious(self, mp, want_c=True):
        from .tensors import dyad4s

        ksi, Nl = self.value("ksi", mp), self.param("N")
        mu = 0.0 if self.uncoupled else self.value("mu", mp, 0.0)
        m = self._terms()
        F = mp.F * scal(mp.J ** (-1.0 / 3.0)) if self.uncoupled else mp.F
        n0 = self.a0(mp)
        In = febio_In(mp.F, n0, mp.J ** (-2.0 / 3.0) if self.uncoupled else None)
        on = (In - 1.0) > np.finfo(float).eps
        Ip = np.where(on, In, 2.0)
        nt = febio_Fa(F, n0)
        N = np.einsum("ni,nj->nij", nt, nt)
        J = mp.J
        alpha = np.sqrt(Ip) / np.sqrt(Nl)
        alpha0 = 1 / np.sqrt(Nl)
        alphaI = 1 / np.sqrt(Ip) / (2.0 * np.sqrt(Nl))
        a2, a02 = alpha * alpha, alpha0 * alpha0
        beta = F_A[0] * alpha * self._series(a2, m)
        beta0 = F_A[0] * alpha0 * self._series(a02, m)
        Wl = ksi * Nl * alphaI * beta - ksi * np.sqrt(Nl) / 2 * beta0
        s = N * scal(2.0 * Wl / J)
        if mu != 0.0:
            B = F @ np.swapaxes(F, -1, -2)
            NB = N @ (B - I3)
            s = s + 0.5 * (NB + np.swapaxes(NB, -1, -2)) * scal(mu / J)
        s = s * scal(on.astype(float))
        if not want_c:
            return s, None
        alphaII = -Ip ** (-3.0 / 2.0) / (4.0 * np.sqrt(Nl))
        Wll = ksi * Nl * (self._series_derivative(a2, m) * alphaI * alphaI + beta * alphaII)
        c = scal4(4.0 * Wll / J) * dyad(N, N)
        if mu != 0.0:
            c = c + scal4(mu / J) * dyad4s(N, F @ np.swapaxes(F, -1, -2))
        return s, c * scal4(on.astype(float))

    def energy(self, mp):
        ksi, Nl = self.value("ksi", mp), self.param("N")
        mu = 0.0 if self.uncoupled else self.value("mu", mp, 0.0)
        n0 = self.a0(mp)
        In = febio_In(mp.F, n0)          # FEBio: both laws on C here
        on = (In - 1.0) > np.finfo(float).eps
        Ip = np.where(on, In, 2.0)

        def approx(a):      # FEBio's closed-form inverse Langevin of the energy
            return a * (3.0 - a * a) / (1.0 - a * a) - 0.5 * a ** (10.0 / 3.0) + 3.0 * a ** 5.0 * (a - 0.76) * (a - 1.0)

        alpha = np.sqrt(Ip) / np.sqrt(Nl)
        beta = approx(alpha)
        alpha0 = 1 / np.sqrt(Nl)
        beta0 = approx(alpha0)
        alpha00 = ksi * np.sqrt(Nl) / 2 * beta0 + ksi * Nl * np.log(beta0 / np.sinh(beta0))
        w = ksi * Nl * (alpha * beta + np.log(beta / np.sinh(beta))) - ksi * np.sqrt(Nl) / 2 * beta0 * Ip - alpha00
        if mu != 0.0:
            C = np.swapaxes(mp.F, -1, -2) @ mp.F
            w = w + mu * (np.einsum("ni,nij,njk,nk->n", n0, C, C, n0) - 2.0 * (Ip - 1.0) - 1.0) / 4.0
        return np.where(on, w, 0.0)


class FiberExpPowLinear(_Fibre):
    """``fiber-exp-pow-linear`` (FEFiberExpPowLinear): an exponential-power toe up to I_n = I0 = lam0², then
    linear in the stretch. X = I_n − 1, ξ = E X0^(2−β) exp(−α X0^β) / (4 I0^1.5 (β − 1 + αβ X0^β)) and
    b = E (2 I0 (β − ½ + αβ X0^β) − 1) / (4 I0^1.5 (β − 1 + αβ X0^β)) (X0 = I0 − 1); for I_n ≥ 1:
    s_n = 2 I_n ξ exp(α X^β) X^(β−1) below I0, 2b I_n − E √I_n above; σ = s_n/J N, N = n⊗n, n = F n0/√I_n;
    c_n = 4ξ I_n² exp(α X^β) X^(β−2) (β − 1 + αβ X^β) below, E √I_n above, 𝕔 = c_n/J N⊗N;
    W = ξ/(αβ)(exp(α X^β) − 1) (ξ/β X^β for α = 0) below, b(I_n − I0) − E(√I_n − √I0) + W(I0) above."""

    def _consts(self, mp):
        E, lam0 = self.value("E", mp), self.value("lam0", mp)
        alpha, beta = self.value("alpha", mp), self.value("beta", mp)
        I0 = lam0 * lam0
        d = 4 * I0 ** 1.5 * (beta - 1 + alpha * beta * (I0 - 1) ** beta)
        ksi = E * (I0 - 1) ** (2 - beta) * np.exp(-alpha * (I0 - 1) ** beta) / d
        b = E * (2 * I0 * (beta - 0.5 + alpha * beta * (I0 - 1) ** beta) - 1) / d
        return E, alpha, beta, I0, ksi, b

    def stress_tangent(self, mp, want_c=True):
        E, alpha, beta, I0, ksi, b = self._consts(mp)
        n0 = self.a0(mp)
        In = febio_In(mp.F, n0)
        on = In - 1 >= 0
        Ip = np.where(on, In, 2.0)
        nt = febio_Fa(mp.F, n0) / np.sqrt(Ip)[:, None]
        N = np.einsum("ni,nj->nij", nt, nt)
        J = mp.J
        X = Ip - 1
        with np.errstate(divide="ignore", invalid="ignore"):
            toe = Ip < I0
            sn = np.where(toe, 2 * Ip * np.exp(alpha * X ** beta) * ksi * X ** (beta - 1), 2 * b * Ip - E * np.sqrt(Ip))
            s = N * scal(np.where(on, sn / J, 0.0))
            if not want_c:
                return s, None
            cn = np.where(toe, 4 * ksi * Ip * Ip * np.exp(alpha * X ** beta) * X ** (beta - 2)
                          * (beta - 1 + alpha * beta * X ** beta), E * np.sqrt(Ip))
        return s, scal4(np.where(on, cn / J, 0.0)) * dyad(N, N)

    def energy(self, mp):
        E, alpha, beta, I0, ksi, b = self._consts(mp)
        In = febio_In(mp.F, self.a0(mp))
        on = In - 1 >= 0
        X = np.where(on, In - 1, 0.0)

        def toe(x):
            return ksi / beta * x ** beta if alpha == 0 else ksi / (alpha * beta) * (np.exp(alpha * x ** beta) - 1)

        w = np.where(In < I0, toe(X), b * (In - I0) - E * (np.sqrt(np.maximum(In, 0)) - np.sqrt(I0)) + toe(I0 - 1))
        return np.where(on, w, 0.0)


class FiberKiousisUncoupled(_Projected):
    """``fiber-Kiousis-uncoupled`` (FEUncoupledFiberKiousis): on C̃ and F̃, X = Ĩ_n − d2; for X ≥ 0
    W̃ = d1/n X^n, σ̃ = dev(2 d1 X^(n−1)/J ñ⊗ñ), 𝕔̃ = FEBio's projection of 4(n − 1) d1 X^(n−2)/J ñ⊗ñ⊗ñ⊗ñ
    (ñ = F̃ n0, not normalised)."""

    def _x(self, mp):
        n0 = self.a0(mp)
        X = febio_In(mp.F, n0, mp.J ** (-2.0 / 3.0)) - self.value("d2", mp)
        return n0, X, X >= 0

    def fictitious(self, mp, want_c=True):
        d1, n = self.value("d1", mp), self.value("n", mp)
        n0, X, on = self._x(mp)
        Xp = np.where(on, X, 1.0)
        nt = febio_Fa(mp.F * scal(mp.J ** (-1.0 / 3.0)), n0)
        N = np.einsum("ni,nj->nij", nt, nt)
        s = N * scal(np.where(on, 2.0 * d1 * Xp ** (n - 1) / mp.J, 0.0))
        if not want_c:
            return s, None
        return s, scal4(np.where(on, 4.0 * (n - 1) * d1 * Xp ** (n - 2) / mp.J, 0.0)) * dyad(N, N)

    def energy(self, mp):
        d1, n = self.value("d1", mp), self.value("n", mp)
        _, X, on = self._x(mp)
        return np.where(on, d1 / n * np.where(on, X, 0.0) ** n, 0.0)


class FiberNeoHookean2D(Law):
    """``2D fiber neo-Hookean`` (FE2DFiberNeoHookean): FEBio's neo-Hookean (E, v; b = F Fᵀ) plus, for
    ``active_contraction`` a_c > 0, an active stress along 12 directions v_n = (cos θ_n, sin θ_n, 0) of the local
    x-y plane (θ_n = 2πn/12): σ += Σ_n (a_c/12) √((a_1 v_x)² + (a_2 v_y)²) â⊗â, â = unit(F Q v_n). As in FEBio
    the tangent is the neo-Hookean one alone (the active term's is commented out there), and FEBio defines no
    strain energy for it."""

    NSTEPS = 12

    def stress_tangent(self, mp, want_c=True):
        import math

        E, v = self.value("E", mp), self.value("v", mp)
        lam = v * E / ((1 + v) * (1 - 2 * v))
        mu = 0.5 * E / (1 + v)
        F, J = mp.F, mp.J
        detFi = 1.0 / J
        lndetF = np.log(J)
        f = [[F[:, i, j] for j in range(3)] for i in range(3)]

        def b(i, j):
            return f[i][0] * f[j][0] + f[i][1] * f[j][1] + f[i][2] * f[j][2]

        s = np.empty((mp.n, 3, 3))
        for i in range(3):
            s[:, i, i] = (mu * (b(i, i) - 1) + lam * lndetF) * detFi
        for i, j in ((0, 1), (1, 2), (0, 2)):
            s[:, i, j] = s[:, j, i] = mu * b(i, j) * detFi
        ac = self.value("active_contraction", mp)
        if ac > 0:
            a1, a2 = self.param_vec("a")
            Q = self.local_axes(mp)
            wa = 1.0 / self.NSTEPS
            for n in range(self.NSTEPS):
                ph = 2.0 * 3.141592653589793 * n / float(self.NSTEPS)
                vx, vy = math.cos(ph), math.sin(ph)
                a = febio_Fa(F, febio_Fa(Q, np.broadcast_to(np.array([vx, vy, 0.0]), (mp.n, 3))))
                a = a / np.sqrt(a[:, 0] * a[:, 0] + a[:, 1] * a[:, 1] + a[:, 2] * a[:, 2])[:, None]
                at = wa * ac * math.sqrt((a1 * vx) * (a1 * vx) + (a2 * vy) * (a2 * vy))
                s = s + (at * a)[:, :, None] * a[:, None, :]
        if not want_c:
            return s, None
        from .tensors import I4, IxI

        lam1 = lam / J
        mu1 = (mu - lam * lndetF) / J
        return s, scal4(lam1) * IxI + scal4(2.0 * mu1) * I4

    def param_vec(self, name):
        p = self.node.params.get(name)
        return tuple(float(x) for x in (p[0] if p is not None else (0.0, 0.0)))


class ActiveFiberStress(Law):
    """``active fiber stress`` (FEActiveFiberStress) and ``uncoupled active fiber stress`` (FEActiveFiberStressUC):
    an active stress along the first local axis a0 = Q e1, a = unit(F a0), λ = |F a0| (the uncoupled: J^(−1/3)|F a0|),
    s_f = activation · smax · stl(λ) · stv(0) (the optional ``stl``/``stv`` point functions; 1 without; FEBio
    evaluates stv at a zero fibre velocity):
    σ = s_f/J a⊗a, 𝕔 = (λ s_f′ − 2 s_f)/J a⊗a⊗a⊗a with s_f′ = activation · smax · (stl′ stv + stl stv′);
    uncoupled: σ̃ = s_f/J dev(a⊗a), 𝕔̃ = [(λ s_f′ − 2 s_f) dev(a⊗a)⊗dev(a⊗a) − (2 s_f/3)(a⊗a⊗I + I⊗a⊗a − 𝕀
    − I⊗I/3)]/J (both linearise the stress)."""

    def __init__(self, node, build):
        super().__init__(node, build)
        self.curves = {k: _point_function(node.props[k][0]) for k in ("stl", "stv") if node.props.get(k)}

    def _f(self, name, x):
        """(value, derivative) of the stl or stv function at x (1, 0 without one)."""
        c = self.curves.get(name)
        return (1.0, 0.0) if c is None else (c.value(x), c.derive(x))

    def stress_tangent(self, mp, want_c=True):
        from .tensors import I4, IxI, dev, dyad1s

        Q = self.local_axes(mp)
        a = febio_Fa(mp.F, Q[:, :, 0])
        lam = np.sqrt(a[:, 0] * a[:, 0] + a[:, 1] * a[:, 1] + a[:, 2] * a[:, 2])
        a = a / lam[:, None]
        J = mp.J
        if self.uncoupled:
            lam = lam / J ** (1.0 / 3.0)
        ac, smax = self.value("activation", mp), self.value("smax", mp)
        stl = np.array([self._f("stl", float(x)) for x in lam]).reshape(-1, 2)
        stv, dstv = self._f("stv", 0.0)
        sf = ac * smax * stl[:, 0] * stv
        A = np.einsum("ni,nj->nij", a, a)
        if not want_c:
            return (dev(A) if self.uncoupled else A) * scal(sf / J), None
        sf_l = ac * smax * (stl[:, 1] * stv + stl[:, 0] * dstv)
        if not self.uncoupled:
            return A * scal(sf / J), dyad(A, A) * scal4((lam * sf_l - 2.0 * sf) / J)
        Ad = dev(A)
        cff = dyad(Ad, Ad) * scal4(lam * sf_l - 2.0 * sf)
        cf = (dyad1s(A, np.broadcast_to(I3, A.shape)) - I4 - IxI / 3.0) * scal4(2.0 * sf / 3.0)
        return Ad * scal(sf / J), (cff - cf) * scal4(1.0 / J)


def _point_function(node):
    """A ``point`` function property (FEBio's FEPointFunction): its value and derivative (loadcurve.LoadCurve)."""
    from ..loadcurve import point_function

    if node.type != "point":
        raise ValueError(f"{node.where}: unsupported {node.tag} function type {node.type!r} (point)")
    return point_function(node.params)
