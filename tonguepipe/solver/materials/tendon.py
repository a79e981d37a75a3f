"""FEBio's ``tendon material`` (FETendonMaterial, uncoupled; Quapp and Weiss' law): with the fibre a0 = Q unit(fiber),
a = F a0/|F a0|, λ̃ = |F a0| J^(−1/3), B̃ and Ĩ1, Ĩ2, Ĩ4 = λ̃², Ĩ5 = Ĩ4 a·B̃a:

W̃ = G1 (Ĩ5/Ĩ4² − 1) (the fibre-shear term F1) + G2 acosh-based matrix shear F2 (β = acosh(w)/√(w² − 1),
w = (Ĩ1 Ĩ4 − Ĩ5)/(2 λ̃), β = 1 for w ≤ 1.0001) + the fibre F_f, λ̃ F_f′ = L1 (e^(L2 (λ̃ − 1)) − 1) up to lam_max,
linear beyond (λ̃ > 1 only). FEBio writes σ̃ and 𝕔̃ from W1, W4, W5 and their second derivatives (ξ for β′), in
the general transversely isotropic uncoupled form; transcribed here term by term, with its choices (W2 = 0,
its W11, W14, W15, W44, W45, W55). FEBio gives no strain energy.
"""

from __future__ import annotations

import numpy as np

from .base import FibreLaw
from .tensors import I3, I4, IxI, dev, dyad, dyad1s, odot, scal, scal4, trace


class TendonMaterial(FibreLaw):
    def _kinematics(self, mp):
        F, J = mp.F, mp.J
        a0 = self.fibre_direction(mp)
        a = np.einsum("nij,nj->ni", F, a0)
        la = np.linalg.norm(a, axis=1)
        a = a / la[:, None]
        lat = la * J ** (-1.0 / 3.0)
        B = F @ np.swapaxes(F, -1, -2) * scal(J ** (-2.0 / 3.0))
        B2 = B @ B
        Ba = np.einsum("nij,nj->ni", B, a)
        I1 = trace(B)
        I2 = 0.5 * (I1 * I1 - trace(B2))
        I4_ = lat * lat
        I5 = I4_ * np.einsum("ni,ni->n", a, Ba)
        w = 0.5 * (I1 * I4_ - I5) / lat
        big = w > 1.0001
        ww = np.where(big, w, 2.0)
        b2 = np.arccosh(ww)
        beta = np.where(big, b2 / np.sqrt(ww * ww - 1), 1.0)
        ksi = np.where(big, (1.0 / (ww * ww - 1)) * (1 - ww * b2 / np.sqrt(ww * ww - 1)), -1.0 / 3.0)
        return a, lat, B, B2, Ba, I1, I2, I4_, I5, beta, ksi

    def _fibre(self, mp, lat):
        L1, L2, lam1 = self.value("l1", mp), self.value("l2", mp), self.value("lam_max", mp)
        L3 = L1 * L2 * np.exp(L2 * (lam1 - 1))
        L4 = L1 * (np.exp(L2 * (lam1 - 1)) - 1) - L3 * lam1
        toe = lat < lam1
        e = np.exp(L2 * (lat - 1))
        Fp = np.where(lat <= 1, 0.0, np.where(toe, L1 * (e - 1), L3 * lat + L4))
        FpDl = np.where(lat <= 1, 0.0, np.where(toe, L1 * L2 * e, L3))
        return Fp, FpDl

    def stress_tangent(self, mp, want_c=True):
        J = mp.J
        a, lat, B, B2, Ba, I1, I2, I4_, I5, beta, ksi = self._kinematics(mp)
        G1, G2 = self.value("g1", mp), self.value("g2", mp)
        F1D4 = -2 * G1 * (I5 / (I4_ * I4_ * I4_))
        F1D5 = G1 / (I4_ * I4_)
        F2D1 = G2 * beta * lat
        F2D4 = G2 * beta * (I1 * I4_ + I5) * 0.5 * I4_ ** (-1.5)
        F2D5 = -G2 * beta / lat
        Fp, FpDl = self._fibre(mp, lat)
        FfDl = Fp / lat
        FfD4 = 0.5 * FfDl / lat
        W1, W2 = F2D1, 0.0
        W4 = F1D4 + F2D4 + FfD4
        W5 = F1D5 + F2D5
        AxA = np.einsum("ni,nj->nij", a, a)
        ABA = np.einsum("ni,nj->nij", a, Ba) + np.einsum("ni,nj->nij", Ba, a)
        T = B * scal(W1 + W2 * I1) - B2 * W2 + AxA * scal(I4_ * W4) + ABA * scal(I4_ * W5)
        devs = dev(T) * scal(2.0 / J)
        if not want_c:
            return devs, None
        F1D44 = 6 * G1 * (I5 / (I4_ * I4_ * I4_ * I4_))
        F1D45 = -2 * G1 / (I4_ * I4_ * I4_)
        F2D11 = ksi * G2 * I4_ * 0.5
        F2D44 = (2.0 * G2 * ksi * (0.25 * (I1 * I4_ + I5) / I4_ ** 1.5) ** 2
                 - G2 * beta * (0.25 * (I1 * I4_ + 3 * I5) / I4_ ** 2.5))
        F2D55 = 0.5 * G2 * ksi / I4_
        F2D14 = G2 * beta * 0.5 / lat + G2 * ksi * (I1 * I4_ + I5) * 0.25 / I4_
        F2D15 = -0.5 * G2 * ksi
        F2D45 = G2 * beta * 0.5 * I4_ ** (-1.5) - G2 * ksi * 0.25 * (I1 * I4_ + I5) / (I4_ * I4_)
        FfDll = FpDl / lat - Fp / (lat * lat)
        FfD44 = 0.25 * (FfDll - FfDl / lat) / I4_
        W11, W12, W22, W14, W24, W15, W25 = F2D11, 0.0, 0.0, F2D14, 0.0, F2D15, 0.0
        W44 = F1D44 + F2D44 + FfD44
        W45 = F1D45 + F2D45
        W55 = F2D55
        WCC = W1 * I1 + 2 * W2 * I2 + W4 * I4_ + 2 * W5 * I5
        k1 = W11 * I1 + W12 * I1 * I1 + W2 * I1 + 2 * W12 * I2 + 2 * W22 * I1 * I2 + W14 * I4_ + W24 * I1 * I4_ \
            + 2 * W15 * I5 + 2 * W25 * I1 * I5
        k2 = W12 * I1 + 2 * W22 * I2 + W2 + W24 * I4_ + 2 * W25 * I5
        k4 = W14 * I1 + 2 * W24 * I2 + W44 * I4_ + 2 * W45 * I5
        k5 = W15 * I1 + 2 * W25 * I2 + W45 * I4_ + 2 * W55 * I5
        CW2CCC = k1 * I1 - k2 * (I1 * I1 - 2 * I2) + k4 * I4_ + k5 * 2 * I5 + 2 * W5 * I5
        Ib = np.broadcast_to(I3, B.shape)
        I5C = ABA * scal(I4_)
        I5CC = (odot(AxA, B) + odot(B, AxA)) * scal4(I4_)
        WCCC = B * scal(k1) - B2 * scal(k2) + AxA * scal(k4 * I4_) + I5C * scal(k5 + W5)
        W2CC = (dyad(B, B) * scal4(W11 + 2.0 * W12 * I1 + W2 + W22 * I1 * I1)
                + dyad1s(B, B2) * scal4(-(W12 + W22 * I1)) + dyad(B2, B2) * W22 - odot(B, B) * W2
                + dyad1s(B, AxA) * scal4((W14 + W24 * I1) * I4_)
                + dyad1s(B, I5C) * scal4(W15 + W25 * I1)
                + dyad1s(B2, AxA) * scal4(-W24 * I4_)
                + dyad(AxA, AxA) * scal4(W44 * I4_ * I4_)
                + dyad1s(AxA, I5C) * scal4(W45 * I4_)
                + dyad(I5C, I5C) * scal4(W55) + I5CC * scal4(W5))
        cw = IxI * scal4((4.0 / (9.0 * J)) * CW2CCC) + W2CC * scal4(4 / J) - dyad1s(WCCC, Ib) * scal4(4.0 / (3.0 * J))
        c = dyad1s(devs, Ib) * (-2.0 / 3.0) + (I4 - IxI / 3.0) * scal4(4.0 * WCC / (3.0 * J)) + cw
        return devs, c
