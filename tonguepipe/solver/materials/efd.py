"""FEBio's ellipsoidal fibre distribution of uncoupled laws (FEEFDUncoupled) and the ``EFD Mooney-Rivlin`` /
``EFD Veronda-Westmann`` laws (the matrix plus the distribution, FEEFDMooneyRivlin/FEEFDVerondaWestmann).

Fibres n0 of the unit sphere on FEBio's 45-point rule of one octant (``XYZ2`` below, from FEBio's
FEBioMech/geodesic.h, MIT licence) with weights w_n, mirrored into the four quadrants (±x, ±y, z) and the other
half sphere (factor 2); ξ_n = 1/√Σ(n0_i/ξ_i)², β_n likewise. With F̃ = J^(−1/3) F, n = F̃ Q n0, I_n = n·n, for
fibres in tension (I_n > 1): W_λ = β_n ξ_n (I_n − 1)^(β_n − 1), W_λλ = β_n(β_n − 1) ξ_n (I_n − 1)^(β_n − 2);
σ̃ = dev(4/J Σ w_n W_λ n⊗n), 𝕔̃ = FEBio's projection of 8/J Σ w_n W_λλ n⊗n⊗n⊗n with s = 4/J Σ w_n W_λ n⊗n.
W̃ = 2 Σ w_n ξ_n (I_n − 1)^β_n.
"""

from __future__ import annotations

import numpy as np

from . import invariants, mooney_rivlin
from .base import Law
from .tensors import dev, deviatoric_tangent, dyad, scal, scal4

XYZ2 = np.array([
    (1.0, 0.0, 0.0, 0.003394024),
    (0.0, 1.0, 0.0, 0.003394024),
    (0.0, 0.0, 1.0, 0.003394024),
    (0.7071068, 0.7071068, 0.0, 0.02550091),
    (0.0, 0.7071068, 0.7071068, 0.02550091),
    (0.7071068, 0.0, 0.7071068, 0.02550091),
    (0.9486833, 0.3162278, 0.0, 0.0180476),
    (0.3162278, 0.9486833, 0.0, 0.0180476),
    (0.0, 0.9486833, 0.3162278, 0.0180476),
    (0.0, 0.3162278, 0.9486833, 0.0180476),
    (0.9486833, 0.0, 0.3162278, 0.0180476),
    (0.3162278, 0.0, 0.9486833, 0.0180476),
    (0.4082483, 0.8164966, 0.4082483, 0.06535968),
    (0.4082483, 0.4082483, 0.8164966, 0.06535968),
    (0.8164966, 0.4082483, 0.4082483, 0.06535968),
    (0.9899495, 0.1414214, 0.0, 0.01273219),
    (0.8574929, 0.5144958, 0.0, 0.02322682),
    (0.5144958, 0.8574929, 0.0, 0.02322682),
    (0.1414214, 0.9899495, 0.0, 0.01273219),
    (0.0, 0.9899495, 0.1414214, 0.01273219),
    (0.0, 0.8574929, 0.5144958, 0.02322682),
    (0.0, 0.5144958, 0.8574929, 0.02322682),
    (0.0, 0.1414214, 0.9899495, 0.01273219),
    (0.9899495, 0.0, 0.1414214, 0.01273219),
    (0.8574929, 0.0, 0.5144958, 0.02322682),
    (0.5144958, 0.0, 0.8574929, 0.02322682),
    (0.1414214, 0.0, 0.9899495, 0.01273219),
    (0.5883484, 0.7844645, 0.1961161, 0.05866665),
    (0.1961161, 0.7844645, 0.5883484, 0.05866665),
    (0.5883484, 0.1961161, 0.7844645, 0.05866665),
    (0.1961161, 0.5883484, 0.7844645, 0.05866665),
    (0.7844645, 0.5883484, 0.1961161, 0.05866665),
    (0.7844645, 0.1961161, 0.5883484, 0.05866665),
    (0.9128709, 0.3651484, 0.1825742, 0.04814243),
    (0.9128709, 0.1825742, 0.3651484, 0.04814243),
    (0.9733285, 0.1622214, 0.1622214, 0.03438731),
    (0.1622214, 0.9733285, 0.1622214, 0.03438731),
    (0.1825742, 0.9128709, 0.3651484, 0.04814243),
    (0.3651484, 0.9128709, 0.1825742, 0.04814243),
    (0.1825742, 0.3651484, 0.9128709, 0.04814243),
    (0.1622214, 0.1622214, 0.9733285, 0.03438731),
    (0.3651484, 0.1825742, 0.9128709, 0.04814243),
    (0.6396021, 0.4264014, 0.6396021, 0.07332545),
    (0.4264014, 0.6396021, 0.6396021, 0.07332545),
    (0.6396021, 0.6396021, 0.4264014, 0.07332545)
])
QUADRANTS = np.array([[1, 1, 1], [-1, 1, 1], [-1, -1, 1], [1, -1, 1]], dtype=float)


class _EFD(Law):
    uncoupled = True

    def _vec(self, name):
        v = self.node.params.get(name, ((1.0, 1.0, 1.0), None))[0]
        v = (float(v),) * 3 if isinstance(v, (int, float)) else v
        return np.asarray(v, dtype=float)

    def distribution(self, mp, want_c):
        ksi, beta = self._vec("ksi"), self._vec("beta")
        J = mp.J
        Fd = mp.F * scal(J ** (-1.0 / 3.0))
        Q = self.local_axes(mp)
        S = np.zeros((mp.n, 3, 3))
        C = np.zeros((mp.n, 3, 3, 3, 3)) if want_c else None
        for x, y, z, wn in XYZ2:
            a = np.array([x, y, z])
            ksi_n = 1.0 / np.sqrt((a[0] / ksi[0]) ** 2 + (a[1] / ksi[1]) ** 2 + (a[2] / ksi[2]) ** 2)
            beta_n = 1.0 / np.sqrt((a[0] / beta[0]) ** 2 + (a[1] / beta[1]) ** 2 + (a[2] / beta[2]) ** 2)
            for sgn in QUADRANTS:
                n0e = np.einsum("nij,j->ni", Q, sgn * a)
                nt = np.einsum("nij,nj->ni", Fd, n0e)
                In = np.einsum("ni,ni->n", nt, nt)
                on = In > 1.0
                x1 = np.where(on, In - 1.0, 1.0)
                N = np.einsum("ni,nj->nij", nt, nt)
                Wl = np.where(on, beta_n * ksi_n * x1 ** (beta_n - 1.0), 0.0)
                S = S + N * scal(2.0 / J * Wl * wn)
                if want_c:
                    Wll = np.where(on, beta_n * (beta_n - 1.0) * ksi_n * x1 ** (beta_n - 2.0), 0.0)
                    C = C + dyad(N, N) * scal4(4.0 / J * Wll * wn)
        S = S * 2.0
        if not want_c:
            return dev(S), None
        return dev(S), deviatoric_tangent(C * 2.0, S)

    def distribution_energy(self, mp):
        ksi, beta = self._vec("ksi"), self._vec("beta")
        Fd = mp.F * scal(mp.J ** (-1.0 / 3.0))
        Q = self.local_axes(mp)
        w = np.zeros(mp.n)
        for x, y, z, wn in XYZ2:
            a = np.array([x, y, z])
            ksi_n = 1.0 / np.sqrt((a[0] / ksi[0]) ** 2 + (a[1] / ksi[1]) ** 2 + (a[2] / ksi[2]) ** 2)
            beta_n = 1.0 / np.sqrt((a[0] / beta[0]) ** 2 + (a[1] / beta[1]) ** 2 + (a[2] / beta[2]) ** 2)
            for sgn in QUADRANTS:
                nt = np.einsum("nij,nj->ni", Fd, np.einsum("nij,j->ni", Q, sgn * a))
                In = np.einsum("ni,ni->n", nt, nt)
                w = w + np.where(In > 1.0, ksi_n * np.where(In > 1.0, In - 1.0, 0.0) ** beta_n, 0.0) * wn
        return 2.0 * w


class EFDMooneyRivlin(_EFD):
    def stress_tangent(self, mp, want_c=True):
        c1, c2 = self.value("c1", mp), self.value("c2", mp)
        s, c = self.distribution(mp, want_c)
        s = mooney_rivlin.dev_stress(mp.F, c1, c2) + s
        return s, (None if c is None else mooney_rivlin.dev_tangent(mp.F, c1, c2) + c)

    def energy(self, mp):
        return mooney_rivlin.energy(mp.F, self.value("c1", mp), self.value("c2", mp)) + self.distribution_energy(mp)


class EFDVerondaWestmann(_EFD):
    def stress_tangent(self, mp, want_c=True):
        c1, c2 = self.value("c1", mp), self.value("c2", mp)
        B, B2, I1, I2 = invariants.dev_cauchy_green(mp.F, mp.J)
        W1 = c1 * c2 * np.exp(c2 * (I1 - 3.0))
        sv, cv = invariants.response(B, B2, I1, I2, mp.J, W1, -0.5 * c1 * c2, c2 * W1, want_c)
        s, c = self.distribution(mp, want_c)
        return sv + s, (None if c is None else cv + c)

    def energy(self, mp):
        c1, c2 = self.value("c1", mp), self.value("c2", mp)
        _, _, I1, I2 = invariants.dev_cauchy_green(mp.F, mp.J)
        return (c1 * (np.exp(c2 * (I1 - 3.0)) - 1.0) - c1 * c2 * (I2 - 3.0) / 2.0) + self.distribution_energy(mp)


def _ellipsoid(v, a):
    """1/√Σ(a_i/v_i)²: an ellipsoidal coefficient along the local direction(s) a (FEBio's SQR(n0a.x / ksi0) …)."""
    return 1.0 / np.sqrt((a[..., 0] / v[0]) ** 2 + (a[..., 1] / v[1]) ** 2 + (a[..., 2] / v[2]) ** 2)


def coupled_fibres(F, Q, ksi, beta):
    """The fibres of the coupled 45-point rule (FEEllipsoidalFiberDistribution): per direction and quadrant
    n = F Q n0 in FEBio's order, x = I_n − 1 (1 where off), on = I_n > 1, ξ_n, β_n at n0 and the weight."""
    from .fibres import febio_Fa

    for x, y, z, wn in XYZ2:
        a = np.array([x, y, z])
        ksi_n, beta_n = _ellipsoid(ksi, a), _ellipsoid(beta, a)
        for sgn in QUADRANTS:
            nt = febio_Fa(F, febio_Fa(Q, np.broadcast_to(sgn * a, (len(F), 3))))
            In = nt[:, 0] * nt[:, 0] + nt[:, 1] * nt[:, 1] + nt[:, 2] * nt[:, 2]
            on = In > 1.0
            yield nt, np.where(on, In - 1.0, 1.0), on, ksi_n, beta_n, wn


def power_fibre(x, ksi, beta):
    """W, W_λ = dW/dI_n, W_λλ of one fibre at x = I_n − 1: the power law ξ x^β."""
    return ksi * x ** beta, beta * ksi * x ** (beta - 1.0), beta * (beta - 1.0) * ksi * x ** (beta - 2.0)


def coupled_response(fibres, J, W, want_c):
    """σ = 4/J Σ w_n W_λ n⊗n and 𝕔 = 8/J Σ w_n W_λλ n⊗n⊗n⊗n over ``coupled_fibres``, W(x, ξ_n, β_n) the fibre's
    (W, W_λ, W_λλ)."""
    s = np.zeros((len(J), 3, 3))
    c = np.zeros((len(J), 3, 3, 3, 3)) if want_c else None
    for nt, x1, on, ksi_n, beta_n, wn in fibres:
        _, Wl, Wll = W(x1, ksi_n, beta_n)
        N = np.einsum("ni,nj->nij", nt, nt)
        s = s + N * scal(np.where(on, Wl, 0.0) * wn)
        if want_c:
            c = c + dyad(N, N) * scal4(np.where(on, Wll, 0.0) * wn)
    return s * scal(4.0 / J), (None if c is None else c * scal4(2.0 * 4.0 / J))


class EllipsoidalFiberDistribution(_EFD):
    """``ellipsoidal fiber distribution`` (FEEllipsoidalFiberDistribution, coupled): the fibres of the 45-point
    octant rule mirrored into four quadrants as above, on F (not F̃), n = F Q n0, I_n = n·n; for I_n > 1:
    σ = 4/J Σ w_n W_λ n⊗n, 𝕔 = 8/J Σ w_n W_λλ n⊗n⊗n⊗n, W = 2 Σ w_n ξ_n (I_n − 1)^β_n."""

    uncoupled = False

    def _fibres(self, mp):
        return coupled_fibres(mp.F, self.local_axes(mp), self._vec("ksi"), self._vec("beta"))

    def _W(self, x, ksi, beta, mp):
        return power_fibre(x, ksi, beta)

    def stress_tangent(self, mp, want_c=True):
        return coupled_response(self._fibres(mp), mp.J, lambda x, k, b: self._W(x, k, b, mp), want_c)

    def energy(self, mp):
        w = np.zeros(mp.n)
        for _, x1, on, ksi_n, beta_n, wn in self._fibres(mp):
            w = w + np.where(on, self._W(x1, ksi_n, beta_n, mp)[0], 0.0) * wn
        return 2.0 * w


class SphericalFiberDistribution(EllipsoidalFiberDistribution):
    """``spherical fiber distribution`` (FESphericalFiberDistribution): the same rule with constant ξ, β and an
    exponential-power fibre, W = ξ/α (exp(α x^β) − 1) (ξ x^β for α = 0), W_λ = β ξ x^(β−1) exp(α x^β),
    W_λλ = β ξ x^(β−2) (αβ x^β + β − 1) exp(α x^β)."""

    def _fibres(self, mp):
        ksi, beta = self.value("ksi", mp), self.value("beta", mp)
        for nt, x1, on, _, _, wn in super()._fibres(mp):
            yield nt, x1, on, ksi, beta, wn

    def _vec(self, name):
        return np.ones(3)          # the parent's ξ_n, β_n: replaced by the constants above

    def _W(self, x, ksi, beta, mp):
        alpha = self.value("alpha", mp)
        p = alpha * x ** beta
        W = ksi / alpha * (np.exp(p) - 1) if alpha > 0 else ksi * x ** beta
        return W, beta * ksi * x ** (beta - 1.0) * np.exp(p), beta * ksi * x ** (beta - 2.0) * (beta * p + beta - 1.0) * np.exp(p)


def old_fibres(F, Q, ksi, beta):
    """The fibres of the old 320-point rule (FEEllipsoidalFiberDistributionOld): n0 of the geodesic rule in global
    axes, I_n = n0·C n0 in FEBio's order (2 where off), on = I_n > 1, n = F n0/√I_n, ξ_n, β_n at Qᵀ n0, the
    weight."""
    import math

    from .cfd import rules
    from .fibres import febio_Fa, febio_In

    QT = np.swapaxes(Q, -1, -2)
    th, ph, area = rules()["geodesic"]["low"]
    for t, p, wn in zip(th, ph, area, strict=True):
        n0 = np.broadcast_to(np.array([math.cos(t) * math.sin(p), math.sin(t) * math.sin(p), math.cos(p)]),
                             (len(F), 3))
        In = febio_In(F, n0)
        on = In > 1.0
        Ip = np.where(on, In, 2.0)
        nt = febio_Fa(F, n0) / np.sqrt(Ip)[:, None]
        n0a = febio_Fa(QT, n0)
        yield nt, Ip, on, _ellipsoid(ksi, n0a), _ellipsoid(beta, n0a), wn


def old_response(fibres, J, want_c):
    """σ = Σ 2/J I_n W_λ w n⊗n and 𝕔 = Σ 4/J I_n² W_λλ w n⊗n⊗n⊗n over ``old_fibres`` (the power law)."""
    s = np.zeros((len(J), 3, 3))
    c = np.zeros((len(J), 3, 3, 3, 3)) if want_c else None
    for nt, In, on, ksi_n, beta_n, wn in fibres:
        N = np.einsum("ni,nj->nij", nt, nt)
        Wl = beta_n * ksi_n * (In - 1.0) ** (beta_n - 1.0)
        s = s + N * scal(np.where(on, 2.0 / J * In * Wl * wn, 0.0))
        if want_c:
            Wll = beta_n * (beta_n - 1.0) * ksi_n * (In - 1.0) ** (beta_n - 2.0)
            c = c + dyad(N, N) * scal4(np.where(on, 4.0 / J * In * In * Wll * wn, 0.0))
    return s, c


class EllipsoidalFiberDistributionOld(_EFD):
    """``ellipsoidal fiber distribution (old)`` (FEEllipsoidalFiberDistributionOld, coupled): the fibres n0 of the
    320-point geodesic rule in global axes (cfd's table), the coefficients at Qᵀ n0, I_n = n0·C n0, n = F n0/√I_n;
    for I_n > 1: σ = Σ 2/J I_n W_λ w n⊗n, 𝕔 = Σ 4/J I_n² W_λλ w n⊗n⊗n⊗n, W = Σ w ξ (I_n − 1)^β (W_λ, W_λλ as
    above)."""

    uncoupled = False

    def _fibres(self, mp):
        return old_fibres(mp.F, self.local_axes(mp), self._vec("ksi"), self._vec("beta"))

    def stress_tangent(self, mp, want_c=True):
        return old_response(self._fibres(mp), mp.J, want_c)

    def energy(self, mp):
        w = np.zeros(mp.n)
        for _, In, on, ksi_n, beta_n, wn in self._fibres(mp):
            w = w + np.where(on, ksi_n * (In - 1.0) ** beta_n * wn, 0.0)
        return w
