"""FEBio's ``TC nonlinear orthotropic`` (FETCNonlinearOrthotropic, uncoupled; tension-compression nonlinear
orthotropic): Mooney-Rivlin (c1, c2) plus three fibres along the local axes a0, b0, c0 (Q of mat_axis), each
in tension only: with λ̃ = |F a0| J^(−1/3), W = ξ (λ̃ − 1)^β (β ≥ 2, ξ ≥ 0 per axis);
σ̃ = (2/J) dev[(c1 + c2 Ĩ1) B̃ − c2 B̃² + Σ W4 Ĩ4 a⊗a], W4 = β ξ (λ̃ − 1)^(β−1)/(2λ̃) for λ̃ > 1.

FEBio writes the tangent as a Voigt matrix component by component (transcribed here line for line), from the
deviatoric part of the point's stress and with its quirks: D[3][4], D[3][5], D[4][5] keep only the third fibre's
term (each line assigns instead of adding) and the tangent takes a fibre for λ̃ ≥ 1. So it is neither the
linearisation nor objective; reproduced.
"""

from __future__ import annotations

import numpy as np

from .base import Law
from .neo_hookean_transiso import _UPPER, _tensor
from .tensors import dev, scal, trace


class TCNonlinearOrthotropic(Law):
    def __init__(self, node, build):
        super().__init__(node, build)
        self._beta = [float(x) for x in node.params.get("beta", ((0.0, 0.0, 0.0), None))[0]]
        self._ksi = [float(x) for x in node.params.get("ksi", ((0.0, 0.0, 0.0), None))[0]]

    def _kinematics(self, mp):
        F, J = mp.F, mp.J
        Jm13 = J ** (-1.0 / 3.0)
        Q = self.local_axes(mp)
        out = []
        for k in range(3):
            a = np.einsum("nij,nj->ni", F, Q[:, :, k])
            la = np.linalg.norm(a, axis=1)
            out.append((a / la[:, None], la * Jm13))
        B = F @ np.swapaxes(F, -1, -2) * scal(J ** (-2.0 / 3.0))
        return out, B

    def _fibre(self, k, lt, want_c):
        """W4, W44 of fibre k at λ̃ (FEBio's Wl, Wll)."""
        beta, ksi = self._beta[k], self._ksi[k]
        on = lt > 1 if not want_c else lt >= 1
        x = np.where(on, lt - 1.0, 0.0)
        lti = 1.0 / lt
        Wl = beta * ksi * np.power(x, beta - 1.0)
        W4 = np.where(on, 0.5 * lti * Wl, 0.0)
        if not want_c:
            return W4, None
        Wll = (beta - 1.0) * beta * ksi * np.power(x, beta - 2.0)
        return W4, np.where(on, 0.25 * lti * lti * (Wll - lti * Wl), 0.0)

    def stress_tangent(self, mp, want_c=True):
        c1, c2 = self.value("c1", mp), self.value("c2", mp)
        J = mp.J
        fib, Bm = self._kinematics(mp)
        B2m = Bm @ Bm
        I1 = trace(Bm)
        T = Bm * scal(c1 + c2 * I1) - B2m * c2
        for k, (a, lt) in enumerate(fib):
            W4, _ = self._fibre(k, lt, False)
            T = T + np.einsum("ni,nj->nij", a, a) * scal(W4 * lt * lt)
        sdev = dev(T) * scal(2.0 / J)
        if not want_c:
            return sdev, None
        return sdev, self._tangent(mp, sdev, fib, Bm, B2m, c1, c2)

    def energy(self, mp):
        fib, Bm = self._kinematics(mp)
        I1 = trace(Bm)
        I2 = 0.5 * (I1 * I1 - trace(Bm @ Bm))
        w = self.value("c1", mp) * (I1 - 3) + self.value("c2", mp) * (I2 - 3)
        for k, (_, lt) in enumerate(fib):
            w = w + np.where(lt > 1, self._ksi[k] * np.power(np.maximum(lt - 1.0, 0.0), self._beta[k]), 0.0)
        return w

    def _tangent(self, mp, sdev, fib, Bm, B2m, c1, c2):
        J = mp.J
        Ji = 1.0 / J
        s = dev(sdev)          # FEBio takes the deviator of the point's stress again
        s00, s11, s22, s01, s12, s02 = (s[:, i, j] for i, j in ((0, 0), (1, 1), (2, 2), (0, 1), (1, 2), (0, 2)))
        B00, B01, B02, B11, B12, B22 = (Bm[:, i, j] for i, j in ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)))
        B200, B201, B202, B211, B212, B222 = (B2m[:, i, j] for i, j in ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)))
        I1 = B00 + B11 + B22
        I2 = 0.5 * (I1 * I1 - (B200 + B211 + B222))
        (a, lat), (b, lbt), (c, lct) = fib
        cx, cy, cz = c[:, 0], c[:, 1], c[:, 2]      # FEBio's three assigning lines read the third fibre
        I4a, I4b, I4c = lat * lat, lbt * lbt, lct * lct
        W4a, W44a = self._fibre(0, lat, True)
        W4b, W44b = self._fibre(1, lbt, True)
        W4c, W44c = self._fibre(2, lct, True)
        W1, W2 = c1, c2
        WC = W1*I1 + 2*W2*I2 + W4a*I4a + W4b*I4b + W4c*I4c
        CWWC = 2*I2*W2 + W44a*I4a*I4a + W44b*I4b*I4b + W44c*I4c*I4c
        axes = ((W44a, I4a, a), (W44b, I4b, b), (W44c, I4c, c))

        def quartic(D, i, j, k, m):
            """D + 4 W44 Ĩ4² f_i f_j f_k f_m of each fibre in turn (FEBio's three += lines)."""
            for W44, I4, f in axes:
                D = D + 4.0*Ji*W44*I4*I4*f[:, i]*f[:, j]*f[:, k]*f[:, m]
            return D

        def quadratic(D, i, j):
            """D + W44 Ĩ4² f_i f_j of each fibre in turn (the fibres' terms of FEBio's deviatoric brackets)."""
            for W44, I4, f in axes:
                D = D + W44*I4*I4*f[:, i]*f[:, j]
            return D

        D00 =  -(4.0/3.0)*s00 + (8.0/9.0)*Ji*WC
        D00 = quartic(D00, 0, 0, 0, 0)
        D00 += (4.0/9.0)*Ji*CWWC
        D00 -= (8.0/3.0)*Ji*quadratic(W2*I1*B00 - W2*B200, 0, 0)
        D11 = -(4.0/3.0)*s11 + 8.0/9.0*Ji*WC
        D11 = quartic(D11, 1, 1, 1, 1)
        D11 += (4.0/9.0)*Ji*CWWC
        D11 -= (8.0/3.0)*Ji*quadratic(W2*I1*B11 - W2*B211, 1, 1)
        D22 = -(4.0/3.0)*s22 + (8.0/9.0)*Ji*WC
        D22 = quartic(D22, 2, 2, 2, 2)
        D22 += (4.0/9.0)*Ji*CWWC
        D22 -= (8.0/3.0)*Ji*quadratic(W2*I1*B22 - W2*B222, 2, 2)
        D01 = -(2.0/3.0)*(s00 + s11) - (4.0/9.0)*Ji*WC
        D01 = quartic(D01, 0, 0, 1, 1)
        D01 += 4.0*Ji*W2*(B00*B11 - B01*B01)
        D01 += (4.0/9.0)*Ji*CWWC
        D01 -= (4.0/3.0)*Ji*quadratic(W2*(I1*B00 - B200), 0, 0)
        D01 -= (4.0/3.0)*Ji*quadratic(W2*(I1*B11 - B211), 1, 1)
        D12 = -(2.0/3.0)*(s11 + s22) - (4.0/9.0)*Ji*WC
        D12 = quartic(D12, 1, 1, 2, 2)
        D12 += 4.0*Ji*W2*(B11*B22 - B12*B12)
        D12 += (4.0/9.0)*Ji*CWWC
        D12 -= (4.0/3.0)*Ji*quadratic(W2*(I1*B11 - B211), 1, 1)
        D12 -= (4.0/3.0)*Ji*quadratic(W2*(I1*B22 - B222), 2, 2)
        D02 = -(2.0/3.0)*(s00 + s22) - (4.0/9.0)*Ji*WC
        D02 = quartic(D02, 0, 0, 2, 2)
        D02 += 4.0*Ji*W2*(B00*B22 - B02*B02)
        D02 += (4.0/9.0)*Ji*CWWC
        D02 -= (4.0/3.0)*Ji*quadratic(W2*(I1*B00 - B200), 0, 0)
        D02 -= (4.0/3.0)*Ji*quadratic(W2*(I1*B22 - B222), 2, 2)
        D33 = (2.0/3.0)*Ji*WC
        D33 = quartic(D33, 0, 1, 0, 1)
        D33 += 2.0*Ji*W2*(B01*B01 - B00*B11)
        D44 = (2.0/3.0)*Ji*WC
        D44 = quartic(D44, 1, 2, 1, 2)
        D44 += 2.0*Ji*W2*(B12*B12 - B11*B22)
        D55 = (2.0/3.0)*Ji*WC
        D55 = quartic(D55, 0, 2, 0, 2)
        D55 += 2.0*Ji*W2*(B02*B02 - B00*B22)
        D03 =  -(2.0/3.0)*s01
        D03 = quartic(D03, 0, 0, 0, 1)
        D03 -= (4.0/3.0)*Ji*quadratic(W2*(I1*B01 - B201), 0, 1)
        D04 =  -(2.0/3.0)*s12
        D04 = quartic(D04, 0, 0, 1, 2)
        D04 += 4.0*Ji*W2*(B00*B12 - B01*B02)
        D04 -= (4.0/3.0)*Ji*quadratic(W2*(I1*B12 - B212), 1, 2)
        D05 =  -(2.0/3.0)*s02
        D05 = quartic(D05, 0, 0, 0, 2)
        D05 -= (4.0/3.0)*Ji*quadratic(W2*(I1*B02 - B202), 0, 2)
        D13 =  -(2.0/3.0)*s01
        D13 = quartic(D13, 1, 1, 0, 1)
        D13 -= (4.0/3.0)*Ji*quadratic(W2*(I1*B01 - B201), 0, 1)
        D14 =  -(2.0/3.0)*s12
        D14 = quartic(D14, 1, 1, 1, 2)
        D14 -= (4.0/3.0)*Ji*quadratic(W2*(I1*B12 - B212), 1, 2)
        D15 =  -(2.0/3.0)*s02
        D15 = quartic(D15, 1, 1, 0, 2)
        D15 += 4.0*Ji*W2*(B11*B02 - B01*B12)
        D15 -= (4.0/3.0)*Ji*quadratic(W2*(I1*B02 - B202), 0, 2)
        D23 =  -(2.0/3.0)*s01
        D23 = quartic(D23, 2, 2, 0, 1)
        D23 += 4.0*Ji*W2*(B22*B01 - B02*B12)
        D23 -= (4.0/3.0)*Ji*quadratic(W2*(I1*B01 - B201), 0, 1)
        D24 =  -(2.0/3.0)*s12
        D24 = quartic(D24, 2, 2, 1, 2)
        D24 -= (4.0/3.0)*Ji*quadratic(W2*(I1*B12 - B212), 1, 2)
        D25 =  -(2.0/3.0)*s02
        D25 = quartic(D25, 2, 2, 0, 2)
        D25 -= (4.0/3.0)*Ji*quadratic(W2*(I1*B02 - B202), 0, 2)
        # FEBio assigns D[3][4], D[3][5], D[4][5] once per fibre (=, not +=): the third fibre's term stays
        D34 = 4.0*Ji*W44c*I4c*I4c*cx*cy*cy*cz
        D34 += 2.0*Ji*W2*(B01*B12 - B02*B11)
        D35 = 4.0*Ji*W44c*I4c*I4c*cx*cy*cx*cz
        D35 += 2.0*Ji*W2*(B01*B02 - B00*B12)
        D45 = 4.0*Ji*W44c*I4c*I4c*cy*cz*cx*cz
        D45 += 2.0*Ji*W2*(B12*B02 - B01*B22)
        D = dict(zip(_UPPER, (D00, D01, D02, D03, D04, D05, D11, D12, D13, D14, D15,
                              D22, D23, D24, D25, D33, D34, D35, D44, D45, D55), strict=True))
        return _tensor(D, mp.n)
