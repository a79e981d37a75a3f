"""FEBio's ``muscle material`` (FEMuscleMaterial, FEBioMech/FEMuscleMaterial.cpp): Blemker's active muscle,
an uncoupled law of the fibre invariants, reference numpy path.

With B̃ the deviatoric left Cauchy-Green tensor, a the current unit fibre, λ̃ = J^(-1/3)|F a0|:
Ĩ1 = tr B̃, Ĩ4 = λ̃², Ĩ5 = Ĩ4 a·B̃a; B1 = √(Ĩ5/Ĩ4² − 1) (along-fibre shear), B2 = acosh(w),
w = (Ĩ1Ĩ4 − Ĩ5)/(2λ̃) (cross-fibre shear), and

  W̃ = G1 B1² + G2 B2² + (9/16) G3 (ln Ĩ4)² + ∫ smax (Fp(λ̃) + α Fa(λ̃)) / Lofl dλ̃,

Fp the passive exponential-linear fibre force (P1, P2 below lam_max, linear above, C¹ at lam_max), Fa the
piecewise-quadratic force-length curve of Blemker (zero outside (0.4, 1.6) Lofl, 1 at Lofl), α the
``activation`` (a parameter that may carry a load curve). FEBio writes σ̃ and 𝕔̃ from W's first and second
derivatives in Ĩ1, Ĩ4, Ĩ5 (W2 = 0); near w = 1 (w ≤ 1.0001) it takes the limits β = B2/√(w²−1) → 1 and
ξ → −1/3, which this code keeps, as it keeps every other step of FEBio's arithmetic (4.11's tangent, which
uses the law's own deviatoric stress, not the point's stored total stress).
"""

from __future__ import annotations

import numpy as np

from .base import FibreLaw
from .tensors import I3, IxI, dev, dyad1s, dyad4s, scal, scal4, sym_outer, trace
from .tensors import I4 as SYM4

PARAMS = (("g1", 0.0), ("g2", 0.0), ("g3", 0.0), ("p1", 0.0), ("p2", 0.0), ("Lofl", 0.0), ("smax", 0.0),
          ("lam_max", 0.0), ("activation", 0.0))


def fibre_force(lat, P1, P2, Lofl, lam1, alpha, smax):
    """(dW/dλ̃, d²W/dλ̃²) of the fibre: smax (Fp + α Fa)/Lofl and its derivative (FEBio's FfDl, FfDll)."""
    x = lat / Lofl
    toe = (lat > Lofl) & (lat < lam1)
    lin = (lat > Lofl) & ~toe
    e = np.exp(P2 * (x - 1.0))
    P3 = P1 * P2 * np.exp(P2 * (lam1 / Lofl - 1.0))
    P4 = P1 * (np.exp(P2 * (lam1 / Lofl - 1.0)) - 1.0) - P3 * lam1 / Lofl
    Fp = np.where(toe, P1 * (e - 1.0), np.where(lin, P3 * x + P4, 0.0))
    FpDl = np.where(toe, P1 * P2 * e / Lofl, np.where(lin, P3 / Lofl, 0.0))
    # FEBio's branches in its order: outside [0.4, 1.6] Lofl nothing, then the ascending, descending, plateau
    inside = (lat > 0.4 * Lofl) & (lat < 1.6 * Lofl)
    up = inside & (lat <= 0.6 * Lofl)
    down = inside & ~up & (lat >= 1.4 * Lofl)
    top = inside & ~up & ~down
    Fa = np.where(up, 9.0 * (x - 0.4) ** 2, np.where(down, 9.0 * (x - 1.6) ** 2,
                                                     np.where(top, 1.0 - 4.0 * (1.0 - x) ** 2, 0.0)))
    FaDl = np.where(up, 18.0 * (x - 0.4) / Lofl, np.where(down, 18.0 * (x - 1.6) / Lofl,
                                                          np.where(top, 8.0 * (1.0 - x) / Lofl, 0.0)))
    return smax * (Fp + alpha * Fa) / Lofl, smax * (FpDl + alpha * FaDl) / Lofl


def response(F, J, a0, v, want_c=True):
    """σ̃ (N, 3, 3) and 𝕔̃ (N, 3,3,3,3) of FEMuscleMaterial; v: the parameter values by FEBio's names."""
    Fa0 = np.einsum("nij,nj->ni", F, a0)
    la = np.linalg.norm(Fa0, axis=1)
    a = Fa0 / la[:, None]
    lat = la * J ** (-1.0 / 3.0)
    B = F @ np.swapaxes(F, -1, -2) * scal(J ** (-2.0 / 3.0))
    Ba = np.einsum("nij,nj->ni", B, a)
    I1 = trace(B)
    I4 = lat * lat
    I5 = I4 * np.einsum("ni,ni->n", a, Ba)
    w = 0.5 * (I1 * I4 - I5) / lat
    b2 = np.arccosh(np.maximum(w, 1.0))   # FEBio's acosh of w < 1 (round-off) is NaN but then unused
    far = w > 1.0001
    root = np.sqrt(np.where(far, w * w - 1.0, 1.0))
    beta = np.where(far, b2 / root, 1.0)
    ksi = np.where(far, (1.0 - w * b2 / root) / np.where(far, w * w - 1.0, 1.0), -1.0 / 3.0)
    G1, G2, G3 = v["g1"], v["g2"], v["g3"]
    FfDl, FfDll = fibre_force(lat, v["p1"], v["p2"], v["Lofl"], v["lam_max"], v["activation"], v["smax"])

    W1 = G2 * beta * lat
    W4 = (-2.0 * G1 * I5 / I4 ** 3 + G2 * beta * (I1 * I4 + I5) * 0.5 * I4 ** -1.5
          + 9.0 * G3 * 0.125 * np.log(I4) / I4 + 0.5 * FfDl / lat)
    W5 = G1 / (I4 * I4) - G2 * beta / lat
    AxA = sym_outer(a)
    ABA = a[:, :, None] * Ba[:, None, :] + Ba[:, :, None] * a[:, None, :]   # FEBio dyads(a, Ba)
    T = scal(W1) * B + scal(I4 * W4) * AxA + scal(I4 * W5) * ABA
    devs = scal(2.0 / J) * dev(T)
    if not want_c:
        return devs, None

    W11 = ksi * G2 * I4 * 0.5
    W14 = G2 * beta * 0.5 / lat + G2 * ksi * (I1 * I4 + I5) * 0.25 / I4
    W15 = -0.5 * G2 * ksi
    W44 = (6.0 * G1 * I5 / I4 ** 4
           + 2.0 * G2 * ksi * (0.25 * (I1 * I4 + I5) / I4 ** 1.5) ** 2
           - G2 * beta * (0.25 * (I1 * I4 + 3.0 * I5) / I4 ** 2.5)
           + 9.0 * G3 * 0.125 * (1.0 - np.log(I4)) / (I4 * I4)
           + 0.25 * (FfDll - FfDl / lat) / I4)
    W45 = -2.0 * G1 / I4 ** 3 + G2 * beta * 0.5 * I4 ** -1.5 - G2 * ksi * 0.25 * (I1 * I4 + I5) / (I4 * I4)
    W55 = 0.5 * G2 * ksi / I4
    # FEBio's expressions with W2 = W12 = W22 = W24 = W25 = 0
    WCC = W1 * I1 + W4 * I4 + 2.0 * W5 * I5
    r1 = W11 * I1 + W14 * I4 + 2.0 * W15 * I5
    r4 = W14 * I1 + W44 * I4 + 2.0 * W45 * I5
    r5 = W15 * I1 + W45 * I4 + 2.0 * W55 * I5
    CW2CCC = r1 * I1 + r4 * I4 + r5 * 2.0 * I5 + 2.0 * W5 * I5
    I5C = scal(I4) * ABA
    Ib = np.broadcast_to(I3, B.shape)
    WCCC = scal(r1) * B + scal(r4 * I4) * AxA + scal(r5 + W5) * I5C
    W2CC = (scal4(W11) * dyad1s(B) + scal4(W14 * I4) * dyad1s(B, AxA) + scal4(W15) * dyad1s(B, I5C)
            + scal4(W44 * I4 * I4) * dyad1s(AxA) + scal4(W45 * I4) * dyad1s(AxA, I5C) + scal4(W55) * dyad1s(I5C)
            + scal4(W5 * I4) * dyad4s(AxA, B))
    cw = scal4(4.0 / (9.0 * J) * CW2CCC) * IxI + scal4(4.0 / J) * W2CC - scal4(4.0 / (3.0 * J)) * dyad1s(WCCC, Ib)
    c = -2.0 / 3.0 * dyad1s(devs, Ib) + scal4(4.0 * WCC / (3.0 * J)) * (SYM4 - IxI / 3.0) + cw
    return devs, c


def energy(F, J, a0, v):
    """W̃ per reference volume for P1 = 0 (the fibre's active part integrated in closed form); the tests
    derive the stress from it."""
    if np.any(np.asarray(v["p1"]) != 0.0):
        raise NotImplementedError("muscle material: the energy is written for p1 = 0 only")
    Fa0 = np.einsum("nij,nj->ni", F, a0)
    lat = np.linalg.norm(Fa0, axis=1) * J ** (-1.0 / 3.0)
    a = Fa0 / np.linalg.norm(Fa0, axis=1)[:, None]
    B = F @ np.swapaxes(F, -1, -2) * scal(J ** (-2.0 / 3.0))
    I1, I4 = trace(B), lat * lat
    I5 = I4 * np.einsum("ni,nij,nj->n", a, B, a)
    b1sq = np.maximum(I5 / (I4 * I4) - 1.0, 0.0)
    b2 = np.arccosh(np.maximum(0.5 * (I1 * I4 - I5) / lat, 1.0))
    L = v["Lofl"]

    def prim(x):  # ∫ Fa dλ̃ from 0.4 L to x L, in units of L (Fa's pieces integrated)
        x = np.clip(x, 0.4, 1.6)
        p1 = 3.0 * (np.minimum(x, 0.6) - 0.4) ** 3
        m = np.clip(x, 0.6, 1.4)
        p2 = (m - 0.6) + 4.0 / 3.0 * ((1.0 - m) ** 3 - 0.4 ** 3)
        p3 = 3.0 * ((np.maximum(x, 1.4) - 1.6) ** 3 + 0.2 ** 3)
        return p1 + p2 + p3

    Wf = v["smax"] * v["activation"] * (prim(lat / L) - prim(1.0 / L))
    return v["g1"] * b1sq + v["g2"] * b2 * b2 + 9.0 / 16.0 * v["g3"] * np.log(I4) ** 2 + Wf


class MuscleMaterial(FibreLaw):
    """``muscle material``: parameters read at the time of the evaluation (``activation`` on its load curve)."""

    uncoupled = True

    def values(self, mp) -> dict:
        return {k: self.value(k, mp, d) for k, d in PARAMS}

    def stress_tangent(self, mp, want_c=True):
        return response(mp.F, mp.J, self.fibre_direction(mp), self.values(mp), want_c)

    def energy(self, mp):
        return energy(mp.F, mp.J, self.fibre_direction(mp), self.values(mp))
