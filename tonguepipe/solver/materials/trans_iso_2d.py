"""FEBio's ``2D trans iso Mooney-Rivlin`` (FE2DTransIsoMooneyRivlin.cpp, FEBio 4.11): uncoupled Mooney-Rivlin
plus exp-linear fibres spread over the plane normal to the ``fiber`` vector r.

Twelve directions v_n = (0, cos θ_n, sin θ_n), θ_n = 2πn/12, rotated by FEBio's quaternion from x to r
(quatd(x, r): axis unit(x × r), half-angle from x·r) give the reference fibres a0_n; with a = F a0_n,
λ = |a|, λ̃ = J^(−1/3) λ and the weight w_n = 1/√((v_y/w_1)² + (v_z/w_2)²):

* σ̃ = (2/J) dev[T_MR + Σ_n w_n (W4 Ĩ4 + a_c-term) â⊗â / Σ_n w_n], W4 = ½ λ̃⁻¹ W_l, W_l = λ̃⁻¹ c3 (e^(c4(λ̃−1)) − 1)
  below lam_max, λ̃⁻¹(c5 λ̃ + c6) above (c6 making it continuous), zero unless λ̃ > 1; with
  ``active_contraction`` a_c > 0 each direction adds ½ w_n a_c/√((v_y/a_1)² + (v_z/a_2)²) â⊗â;
* 𝕔̃ = 𝕔̃_MR + Σ_n w_n (J⁻¹ [(4/3) W_C (𝕀 − I⊗I/3) + 4 W_CC Ĩ4² N⊗N − (4/3) W_CC Ĩ4² (N⊗I + I⊗N)
  + (4/9) W_CC Ĩ4² I⊗I]) / Σ_n w_n for λ̃ ≥ 1, N = â⊗â, W_C = W4 Ĩ4 and W_CC from the second derivative.

As in FEBio, the tangent leaves out the −(2/3)(σ̃_f⊗I + I⊗σ̃_f) term of the fibres and the active term (it is
not the linearisation of the stress), the stress switches the fibre on for λ̃ > 1 and the tangent for λ̃ ≥ 1,
and the fibre vector is used as given (normalised, not rotated by a ``mat_axis``). The reference fibres, F·a0,
|a| and J^(−1/3) are formed in FEBio's floating-point order (at F = I the switch is decided by 1-ulp rounding).
"""

from __future__ import annotations

import math

import numpy as np

from . import invariants, mooney_rivlin
from .base import Law
from .tensors import I3, I4, IxI, dev, dyad, scal, scal4

NSTEPS = 12
_PH = [2.0 * math.pi * n / NSTEPS for n in range(NSTEPS)]
_CTH = [math.cos(p) for p in _PH]
_STH = [math.sin(p) for p in _PH]


def _unit(x, y, z):
    d = np.sqrt(x * x + y * y + z * z)
    ok = d != 0
    dd = np.where(ok, d, 1.0)
    return np.where(ok, x / dd, x), np.where(ok, y / dd, y), np.where(ok, z / dd, z), d


def reference_fibres(r: np.ndarray) -> list[np.ndarray]:
    """a0_n (N, 3) for the fibre vectors r (N, 3) (unit), FEBio's quatd(vec3d(1,0,0), r) * v_n."""
    rx, ry, rz = r[:, 0], r[:, 1], r[:, 2]
    zero = np.zeros_like(rx)
    nx, ny, nz, _ = _unit(0.0 * rz - 0.0 * ry, 0.0 * rx - 1.0 * rz, 1.0 * ry - 0.0 * rx)
    d = 1.0 * rx + 0.0 * ry + 0.0 * rz
    sina = np.sqrt((1.0 - d) * 0.5)
    qw = np.sqrt((1.0 + d) * 0.5)
    qx, qy, qz = nx * sina, ny * sina, nz * sina
    out = []
    for c, s in zip(_CTH, _STH, strict=True):
        vx, vy, vz = zero, zero + c, zero + s
        tw = vx * qx + vy * qy + vz * qz
        tx = vx * qw - vy * qz + vz * qy
        ty = vy * qw - vz * qx + vx * qz
        tz = vz * qw - vx * qy + vy * qx
        out.append(np.stack([qw * tx + qx * tw + qy * tz - qz * ty,
                             qw * ty + qy * tw + qz * tx - qx * tz,
                             qw * tz + qz * tw + qx * ty - qy * tx], axis=1))
    return out


def _current(F, a0):
    """â (N, 3) and λ = |F a0| in FEBio's order (mat3d * vec3d, vec3d::unit)."""
    ax = F[:, 0, 0] * a0[:, 0] + F[:, 0, 1] * a0[:, 1] + F[:, 0, 2] * a0[:, 2]
    ay = F[:, 1, 0] * a0[:, 0] + F[:, 1, 1] * a0[:, 1] + F[:, 1, 2] * a0[:, 2]
    az = F[:, 2, 0] * a0[:, 0] + F[:, 2, 1] * a0[:, 1] + F[:, 2, 2] * a0[:, 2]
    x, y, z, lam = _unit(ax, ay, az)
    return np.stack([x, y, z], axis=1), lam


def febio_det(F: np.ndarray) -> np.ndarray:
    """det F in FEBio's floating-point order (mat3d::det)."""
    d = [[F[:, i, j] for j in range(3)] for i in range(3)]
    return (d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1])
            + d[0][1] * (d[1][2] * d[2][0] - d[2][2] * d[1][0])
            + d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0]))


def fibre_fan(F, J, a0s, ws, v, want_c, a_active=(1.0, 1.0)):
    """Σ_n w_n of the fibres' T (the part of T = F ∂W/∂C Fᵀ before dev) and tangent, and Σ_n w_n, over the
    reference fibres a0s (each (N, 3)) with weights ws; v holds c3, c4, c5, lam_max and active_contraction."""
    n_pts = len(F)
    Jm13 = J ** (-1.0 / 3.0)
    c3, c4, c5, lam1, ac = v["c3"], v["c4"], v["c5"], v["lam_max"], v["active_contraction"]
    c6 = c3 * (np.exp(c4 * (lam1 - 1)) - 1) - c5 * lam1
    Tf = np.zeros((n_pts, 3, 3))
    cf = np.zeros((n_pts, 3, 3, 3, 3)) if want_c else None
    wtot = 0.0
    Ib = np.broadcast_to(I3, (n_pts, 3, 3))
    for n, (a0, w) in enumerate(zip(a0s, ws, strict=True)):
        a, lam = _current(F, a0)
        lamd = lam * Jm13
        In = lamd * lamd
        lamdi = 1.0 / lamd
        e = np.exp(c4 * (lamd - 1))
        toe = lamd < lam1
        W4_ = np.where(toe, lamdi * c3 * (e - 1), lamdi * (c5 * lamd + c6))
        W4 = np.where(lamd > 1, 0.5 * lamdi * W4_, 0.0)
        wtot += w
        N = np.einsum("ni,nj->nij", a, a)
        Tf += N * scal(W4 * In * w)
        if np.any(ac > 0):
            at = 0.5 * w * ac / math.sqrt((_CTH[n] / a_active[0]) ** 2 + (_STH[n] / a_active[1]) ** 2)
            Tf += N * scal(np.where(ac > 0, at, 0.0))
        if want_c:
            on = lamd >= 1
            W44 = np.where(toe, c3 * lamdi * (c4 * e - lamdi * (e - 1)), -c6 * lamdi * lamdi)
            Wl = np.where(on, 0.5 * lamdi * W4_, 0.0)
            Wll = np.where(on, 0.25 * lamdi * lamdi * (W44 - lamdi * W4_), 0.0)
            WC = Wl * In
            CWWC = Wll * In * In
            M = N * scal(CWWC)
            cfw = (dyad(N, N) * scal4(4.0 * CWWC) - (dyad(M, Ib) + dyad(Ib, M)) * (4.0 / 3.0)
                   + IxI * scal4(4.0 / 9.0 * CWWC))
            cf += (I4 - IxI / 3.0) * scal4(4.0 / 3.0 / J * WC * w) + cfw * scal4(w / J)
    return Tf, cf, wtot


class TransIso2DMooneyRivlin(Law):
    uncoupled = True
    consistent_tangent = False

    def __init__(self, node, build):
        super().__init__(node, build)
        self.fiber = build.valuator(node.props["fiber"][0], "fiber")
        self.w = tuple(float(x) for x in node.params.get("w", ((1.0, 1.0), None))[0])
        self.a = tuple(float(x) for x in node.params.get("a", ((1.0, 1.0), None))[0])

    def _setup(self, mp):
        v = {k: np.broadcast_to(np.asarray(self.value(k, mp, d), dtype=float), (mp.n,))
             for k, d in (("c1", 0.0), ("c2", 0.0), ("c3", 0.0), ("c4", 0.0), ("c5", 0.0), ("lam_max", 1.0),
                          ("active_contraction", 0.0))}
        r = np.asarray(self.fiber(mp), dtype=float)
        x, y, z, _ = _unit(r[:, 0], r[:, 1], r[:, 2])
        return v, reference_fibres(np.stack([x, y, z], axis=1))

    def _weights(self):
        return [1.0 / math.sqrt((c / self.w[0]) ** 2 + (s / self.w[1]) ** 2) for c, s in zip(_CTH, _STH, strict=True)]

    def stress_tangent(self, mp, want_c=True):
        v, a0s = self._setup(mp)
        F = mp.F
        J, Bt, I1, _, Bt2 = mooney_rivlin.invariants(F)      # J of F, as the Mooney-Rivlin law forms it
        Tf, cf, wtot = fibre_fan(F, J, a0s, self._weights(), v, want_c, self.a)
        c1, c2 = v["c1"], v["c2"]
        T = Bt * scal(c1 + c2 * I1) - Bt2 * scal(c2) + Tf / wtot
        s = dev(T) * scal(2.0 / J)
        if not want_c:
            return s, None
        return s, mooney_rivlin.dev_tangent(F, c1, c2) + cf / wtot

    def energy(self, mp):
        raise NotImplementedError("FEBio's 2D trans iso Mooney-Rivlin has no strain energy")


class TransIso2DVerondaWestmann(TransIso2DMooneyRivlin):
    """``2D trans iso Veronda-Westmann`` (FE2DTransIsoVerondaWestmann): the same fan of fibres on uncoupled
    Veronda-Westmann (W1 = c1 c2 e^(c2 (Ĩ1 − 3)), W2 = −c1 c2/2, W11 = c2 W1); the fibres lie in the plane of the
    local axes' e2, e3 (a0_n = Q v_n, Q of mat_axis), no active contraction."""

    def __init__(self, node, build):
        Law.__init__(self, node, build)
        self.w = tuple(float(x) for x in node.params.get("w", ((1.0, 1.0), None))[0])
        self.a = (1.0, 1.0)

    def _setup(self, mp):
        v = {k: np.broadcast_to(np.asarray(self.value(k, mp, d), dtype=float), (mp.n,))
             for k, d in (("c1", 0.0), ("c2", 0.0), ("c3", 0.0), ("c4", 0.0), ("c5", 0.0), ("lam_max", 0.0))}
        v["active_contraction"] = np.zeros(mp.n)
        Q = self.local_axes(mp)
        # FEBio's Q*v, v = (0, cos θ, sin θ), in its order
        a0s = [np.stack([Q[:, i, 0] * 0.0 + Q[:, i, 1] * c + Q[:, i, 2] * s_ for i in range(3)], axis=1)
               for c, s_ in zip(_CTH, _STH, strict=True)]
        return v, a0s

    def stress_tangent(self, mp, want_c=True):
        v, a0s = self._setup(mp)
        F = mp.F
        c1, c2 = v["c1"], v["c2"]
        J = febio_det(F)      # FEBio's m_J, in its order (λ̃ = λ J^(−1/3) decides the fibres near F = I)
        B, B2, I1, I2 = invariants.dev_cauchy_green(F, J)
        W1 = c1 * c2 * np.exp(c2 * (I1 - 3))
        Tf, cf, wtot = fibre_fan(F, J, a0s, self._weights(), v, want_c)
        T = B * scal(W1 + -0.5 * c1 * c2 * I1) - B2 * scal(-0.5 * c1 * c2) + Tf / wtot
        s = dev(T) * scal(2.0 / J)
        if not want_c:
            return s, None
        _, cm = invariants.response(B, B2, I1, I2, J, W1, -0.5 * c1 * c2, c2 * W1, True)
        return s, cm + cf / wtot

    def energy(self, mp):
        raise NotImplementedError("FEBio's 2D trans iso Veronda-Westmann has no strain energy")
