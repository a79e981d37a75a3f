"""FEBio's ``TC nonlinear orthotropic`` (FETCNonlinearOrthotropic, uncoupled; tension-compression nonlinear
orthotropic): Mooney-Rivlin (c1, c2) plus three fibres along the local axes a0, b0, c0 (Q of mat_axis), each
in tension only: with λ̃ = |F a0| J^(−1/3), W = ξ (λ̃ − 1)^β (β ≥ 2, ξ ≥ 0 per axis);
σ̃ = (2/J) dev[(c1 + c2 Ĩ1) B̃ − c2 B̃² + Σ W4 Ĩ4 a⊗a], W4 = β ξ (λ̃ − 1)^(β−1)/(2λ̃) for λ̃ > 1.

FEBio writes the tangent as a Voigt matrix component by component (here each kind of entry is one loop over
FEBio's index pairs, the terms added in FEBio's order, so the numbers stay FEBio's to the bit), from the
deviatoric part of the point's stress and with its quirks: D[3][4], D[3][5], D[4][5] keep only the third
fibre's term (each line assigns instead of adding) and the tangent takes a fibre for λ̃ ≥ 1. So it is neither the
linearisation nor objective; reproduced.
"""

from __future__ import annotations

import numpy as np

from .base import Law
from .neo_hookean_transiso import _tensor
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
        """FEBio's Voigt tangent D[I][J], its lines grouped by kind of entry (normal-normal, shear-shear,
        normal-shear), each group one loop over FEBio's index pairs with FEBio's terms in FEBio's order."""
        J = mp.J
        Ji = 1.0 / J
        sd = dev(sdev)          # FEBio takes the deviator of the point's stress again

        def up(T, i, j):
            """Component (i, j) of a symmetric tensor as FEBio reads it: the upper triangle."""
            return T[:, min(i, j), max(i, j)]

        def s(i, j):
            return up(sd, i, j)

        def B(i, j):
            return up(Bm, i, j)

        def B2(i, j):
            return up(B2m, i, j)

        I1 = B(0, 0) + B(1, 1) + B(2, 2)
        I2 = 0.5 * (I1 * I1 - (B2(0, 0) + B2(1, 1) + B2(2, 2)))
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

        D = {}
        for i in range(3):                              # D[0][0], D[1][1], D[2][2]
            d = -(4.0/3.0)*s(i, i) + (8.0/9.0)*Ji*WC
            d = quartic(d, i, i, i, i)
            d += (4.0/9.0)*Ji*CWWC
            d -= (8.0/3.0)*Ji*quadratic(W2*I1*B(i, i) - W2*B2(i, i), i, i)
            D[i, i] = d
        for i, j in ((0, 1), (1, 2), (0, 2)):           # D[0][1], D[1][2], D[0][2]
            d = -(2.0/3.0)*(s(i, i) + s(j, j)) - (4.0/9.0)*Ji*WC
            d = quartic(d, i, i, j, j)
            d += 4.0*Ji*W2*(B(i, i)*B(j, j) - B(i, j)*B(i, j))
            d += (4.0/9.0)*Ji*CWWC
            d -= (4.0/3.0)*Ji*quadratic(W2*(I1*B(i, i) - B2(i, i)), i, i)
            d -= (4.0/3.0)*Ji*quadratic(W2*(I1*B(j, j) - B2(j, j)), j, j)
            D[i, j] = d
        for v, (p, q) in zip((3, 4, 5), ((0, 1), (1, 2), (0, 2)), strict=True):
            d = (2.0/3.0)*Ji*WC                         # D[3][3], D[4][4], D[5][5]
            d = quartic(d, p, q, p, q)
            d += 2.0*Ji*W2*(B(p, q)*B(p, q) - B(p, p)*B(q, q))
            D[v, v] = d
            for n in range(3):                          # D[n][3], D[n][4], D[n][5]
                d = -(2.0/3.0)*s(p, q)
                d = quartic(d, n, n, p, q)
                if n not in (p, q):                     # FEBio's cofactor term, on the three entries off the pair
                    d += 4.0*Ji*W2*(B(n, n)*B(p, q) - B(n, p)*B(n, q))
                d -= (4.0/3.0)*Ji*quadratic(W2*(I1*B(p, q) - B2(p, q)), p, q)
                D[n, v] = d
        # FEBio assigns D[3][4], D[3][5], D[4][5] once per fibre (=, not +=): the third fibre's term stays
        D[3, 4] = 4.0*Ji*W44c*I4c*I4c*cx*cy*cy*cz + 2.0*Ji*W2*(B(0, 1)*B(1, 2) - B(0, 2)*B(1, 1))
        D[3, 5] = 4.0*Ji*W44c*I4c*I4c*cx*cy*cx*cz + 2.0*Ji*W2*(B(0, 1)*B(0, 2) - B(0, 0)*B(1, 2))
        D[4, 5] = 4.0*Ji*W44c*I4c*I4c*cy*cz*cx*cz + 2.0*Ji*W2*(B(1, 2)*B(0, 2) - B(0, 1)*B(2, 2))
        return _tensor(D, mp.n)
