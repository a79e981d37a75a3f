"""FEBio's ``Arruda-Boyce`` (FEArrudaBoyce, uncoupled): the five-term series in f = Ĩ1/N,
W̃ = μ Σ_i a_i (Ĩ1^i − 3^i)/N^(i−1), a = (1/2, 1/10, 11/350, 19/1750, 519/134750);
W1 = μ (a1 + (2a2 + (3a3 + (4a4 + 5a5 f) f) f) f), W11 = 2μ (a2 + (3a3 + (6a4 + 10a5 f) f) f)/N.

``Arruda-Boyce unconstrained`` (FEABUnconstrained, coupled): see :class:`ArrudaBoyceUnconstrained`."""

from __future__ import annotations

import numpy as np

from . import invariants
from .base import Law
from .tensors import I3, I4, IxI, dyad, scal, scal4, trace

A = (0.5, 0.1, 11.0 / 350.0, 19.0 / 1750.0, 519.0 / 134750.0)


class ArrudaBoyce(Law):
    uncoupled = True

    def stress_tangent(self, mp, want_c=True):
        mu, N = self.value("mu", mp), self.value("N", mp, 1.0)
        B, B2, I1, I2 = invariants.dev_cauchy_green(mp.F, mp.J)
        a = A
        f = I1 / N
        W1 = mu * (a[0] + (2 * a[1] + (3 * a[2] + (4 * a[3] + 5 * a[4] * f) * f) * f) * f)
        W11 = 2.0 * mu * (a[1] + (3 * a[2] + (6 * a[3] + 10 * a[4] * f) * f) * f) / N
        return invariants.response(B, B2, I1, I2, mp.J, W1, 0.0, W11, want_c)

    def energy(self, mp):
        mu, N = self.value("mu", mp), self.value("N", mp, 1.0)
        _, _, I1, _ = invariants.dev_cauchy_green(mp.F, mp.J)
        sed = A[0] * (I1 - 3.0)
        I1i, ti, Ni = I1, 3.0, 1.0
        for i in range(1, 5):
            Ni *= N
            ti *= 3.0
            I1i = I1i * I1
            sed = sed + A[i] * (I1i - ti) / Ni
        return mu * sed


#: FEABUnconstrained's coefficients of the series of the inverse Langevin function, as FEBio lists them (f_a)
F_A = (3.0, 9.0 / 5.0, 297.0 / 175.0, 1539.0 / 875.0, 126117.0 / 67373.0, 43733439.0 / 21896875.0,
       231321177.0 / 109484375.0, 20495009043.0 / 9306171875.0, 1073585186448381.0 / 476522530859375.0,
       4387445039583.0 / 1944989921875.0, 1000263375846831627.0 / 453346207767578125.0,
       280865021365240713.0 / 133337119931640625.0, 148014872740758343473.0 / 75350125192138671875.0,
       137372931237386537808993.0 / 76480377070020751953125.0,
       41722474198742657618857192737.0 / 25674386102028896409912109375.0,
       12348948373636682700768301125723.0 / 8344175483159391333221435546875.0,
       5001286000741585238340074032091091.0 / 3590449627018291035442047119140625.0,
       185364329915163811141785118512534489.0 / 132846636199676768311355743408203125.0,
       6292216384025878939310787532157558451.0 / 4160197291516193533960877227783203125.0,
       299869254759556271677902570230858640837.0 / 170568088952163934892395966339111328125.0,
       316689568216860631885141475537178451746044283.0 / 148810301691076651811854156590061187744140625.0,
       670194310437429598283653289122392937145371137.0 / 258140319260030926612400067554187774658203125.0,
       19697015384373759058671314622426656486031717197919.0 / 6332687088594936951180328352888571262359619140625.0,
       178793788985653424246012689916144867915861856840849.0 / 49756827124674504616416865629838774204254150390625.0,
       323844166067349737493036492206152479344269351967043143667.0
       / 82039106319990447886052744467343800746748447418212890625.0,
       200808116689754604893460969866238617668631975356485302537199.0
       / 49409916306357883385918130190559334540655314922332763671875.0,
       27506481209689719715275759452624078040221544551995885750037973.0
       / 7164437864421893090958128877631103508395020663738250732421875.0,
       16356939619211770477227805130221533318985185730316048281126247721.0
       / 5122573073061653560035062147506239008502439774572849273681640625.0,
       30976199222209837888906735596203249520053107250807132769871859115868101.0
       / 14801698741072505317694781203956860833766632412399612367153167724609375.0,
       519588001407316958447129785511020819131555326399179970047767492196701159.0
       / 902903623205422824379381653441368510859764577156376354396343231201171875.0)


def _series(alpha2, n_term, derivative=False):
    """FEABUnconstrained's nested series (Horner form over its first n_term coefficients) of β/(f_a[0] α),
    or, with ``derivative``, of dβ/dα / f_a[0] (each level's coefficient times its (2k + 1), as FEBio nests)."""
    m = n_term
    r = F_A[m - 1] / F_A[m - 2] * alpha2
    b = 1 + (r * (2 * m - 1) / (2 * m - 3) if derivative else r)
    for i in range(2, m):
        r = F_A[m - i] / F_A[m - i - 1] * alpha2 * b
        b = 1 + (r * (2 * m - 2 * i + 1) / (2 * m - 2 * i - 1) if derivative else r)
    return b


class ArrudaBoyceUnconstrained(Law):
    """``Arruda-Boyce unconstrained`` (FEABUnconstrained, coupled): with α = √(I1/(3N)), β = f_a[0] α × the
    series above (the inverse Langevin function of α), W_I = ξN β/(2√I1 √(3N)), W_II its derivative in I1
    (FEBio's β_α series), W10 = ξN β(1/√N)/(√3 √(3N)) (the reference-state term) and T = κ (J² − 1)/J:
    σ = 2 W_I/J B + (T − W10/J) I; 𝕔 = 4 W_II/J B⊗B + 2 (W10/J − T) 𝕀 + 2κJ I⊗I.

    FEBio writes both in the principal frame of B (σ = Σ T_i N_i, T_i = λ_i W1_i/J + T with W1_i = 2λ_i W_I −
    W10/λ_i; 𝕔 from D_ij and E_ij = 2(λ_j² T_i − λ_i² T_j)/(λ_i² − λ_j²)): summed over the frame, these are the
    closed forms above (E_ij = 2 (W10/J − T) for every pair), so no eigen decomposition is needed.
    FEBio's strain energy uses another approximation of β than its stress (and a κ term that is not the
    stress's), so none is given here."""

    def _terms(self, mp):
        ksi, N, kappa = self.value("ksi", mp), self.value("N", mp), self.value("kappa", mp)
        n_term = min(int(self.param("n_term")), len(F_A))
        B = mp.F @ np.swapaxes(mp.F, -1, -2)
        I1 = trace(B)
        alpha = np.sqrt(I1) / np.sqrt(3.0 * N)
        alpha0 = 1.0 / np.sqrt(N)
        beta = F_A[0] * alpha * _series(alpha * alpha, n_term)
        beta0 = F_A[0] * alpha0 * _series(alpha0 * alpha0, n_term)
        WI = ksi * N * (beta / np.sqrt(I1) / 2.0 / np.sqrt(3.0 * N))
        W10 = ksi * N * (beta0 / np.sqrt(3.0) / 2.0 / np.sqrt(3.0 * N)) * 2.0
        return ksi, N, kappa, n_term, B, I1, beta, WI, W10

    def stress_tangent(self, mp, want_c=True):
        ksi, N, kappa, n_term, B, I1, beta, WI, W10 = self._terms(mp)
        J = mp.J
        T = kappa * (J * J - 1) / J
        s = B * scal(2.0 * WI / J) + I3 * scal(T - W10 / J)
        if not want_c:
            return s, None
        alpha = np.sqrt(I1) / np.sqrt(3.0 * N)
        beta_a = F_A[0] * _series(alpha * alpha, n_term, derivative=True)
        WII = ksi * N * (beta_a / I1 / np.sqrt(3.0 * N) - beta * I1 ** (-1.5)) / 4.0 / np.sqrt(3.0 * N)
        c = dyad(B, B) * scal4(4.0 * WII / J) + I4 * scal4(2.0 * (W10 / J - T)) + IxI * scal4(2.0 * kappa * J)
        return s, c
