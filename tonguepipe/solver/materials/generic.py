"""FEBio's laws whose strain energy is the deck's math expression ``W`` (FEGenericHyperelastic,
FEGenericHyperelasticUC), in the variables FEBio gives it and the deck's user parameters
(``<add_param name="mu">0.3</add_param>``, in deck order; feb/material.py reads them):

* ``hyperelastic`` (coupled): W(I1, I2, J, X, Y, Z) on B = F Fᵀ; σ = (2/J)[(W1 + W2 I1) B − W2 B²] + W_J I;
  𝕔 = (W_JJ J + W_J) I⊗I − 2 W_J 𝕀 + (4/J) ĉ;
* ``uncoupled hyperelastic``: W̃(I1, I2, X, Y, Z) on B̃ = J^(−2/3) B; σ̃ = (2/J) dev T, T = (W1 + W2 Ĩ1) B̃ − W2 B̃²;
  𝕔̃ = (𝕀 − I⊗I/3) ⅔ tr T′ − ⅔ (dev T′⊗I + I⊗dev T′) + (4/J)(ĉ − ⅓ (ĉ:I⊗I + I⊗ĉ:I) + tr ĉ/9 I⊗I), T′ = (2/J) T;

with ĉ = (W11 + 2 W12 I1 + W22 I1² + W2) B⊗B − (W12 + W22 I1)(B⊗B² + B²⊗B) + W22 B²⊗B² − W2 B⊙B. X, Y, Z are
the point's reference position. The derivatives are symbolic (``solver/mathdiff.py``), as FEBio's MDerive;
FEBio's coupled tangent has no W_1J or W_2J term (W is taken as a sum of an I1, I2 part and a J part):
reproduced. The text goes through FEBio's string definitions first (``mu = 0.3; mu*(I1 - 3)/2``).
"""

from __future__ import annotations

import numpy as np

from ..fe_model import FebError
from ..mathdiff import derive, febio_text
from ..mathexpr import Expression, MathError
from . import registry
from .base import Law
from .tensors import I3, I4, IxI, dev, dyad, dyad1s, odot, scal, scal4, trace, trace4


class GenericHyperelastic(Law):
    def __init__(self, node, build):
        super().__init__(node, build)
        ci = registry.info(node.type)
        self._uc = ci.category == "uncoupled"
        self.user = [k for k in node.params if k not in ci.params]     # the deck's add_param, in order
        names = ["I1", "I2", "X", "Y", "Z"] if self._uc else ["I1", "I2", "J", "X", "Y", "Z"]
        try:
            W = Expression(febio_text(str(node.params["W"][0]) if "W" in node.params else ""))
            W.check_symbols(names + self.user)
            d1, d2 = derive(W, "I1"), derive(W, "I2")
            self.W, self.W1, self.W2 = W, d1, d2
            self.W11, self.W12, self.W22 = derive(d1, "I1"), derive(d1, "I2"), derive(d2, "I2")
            if not self._uc:
                dJ = derive(W, "J")
                self.WJ, self.WJJ = dJ, derive(dJ, "J")
        except MathError as exc:
            raise ValueError(f"{node.where}: W: {exc}") from None

    def _values(self, mp, I1, I2):
        v = {"I1": I1, "I2": I2}
        if not self._uc:
            v["J"] = mp.J
        X0 = mp.X0 if mp.X0 is not None else np.zeros((mp.n, 3))
        v.update(X=X0[:, 0], Y=X0[:, 1], Z=X0[:, 2])
        v.update({k: self.value(k, mp) for k in self.user})
        return v

    def _eval(self, e: Expression, v, t: float) -> np.ndarray:
        """e at the points; a division by zero or an invalid value there ends the solve naming the deck line."""
        try:
            out = e(**{k: v[k] for k in e.variables})
        except MathError as exc:
            raise FebError(f"{self.node.where}: W: {exc} (at t = {t:g})") from None
        return np.broadcast_to(np.asarray(out, dtype=float), v["I1"].shape)

    def _B(self, mp):
        B = mp.F @ np.swapaxes(mp.F, -1, -2)
        if self._uc:
            B = B * scal(mp.J ** (-2.0 / 3.0))
        B2 = B @ B
        I1 = trace(B)
        return B, B2, I1, 0.5 * (I1 * I1 - trace(B2))

    def stress_tangent(self, mp, want_c=True):
        J = mp.J
        B, B2, I1, I2 = self._B(mp)
        v = self._values(mp, I1, I2)
        W1, W2 = self._eval(self.W1, v, mp.t), self._eval(self.W2, v, mp.t)
        T = (B * scal(W1 + W2 * I1) - B2 * scal(W2)) * scal(2.0 / J)
        if self._uc:
            s = dev(T)
        else:
            WJ = self._eval(self.WJ, v, mp.t)
            s = T + I3 * scal(WJ)
        if not want_c:
            return s, None
        W11, W12, W22 = self._eval(self.W11, v, mp.t), self._eval(self.W12, v, mp.t), self._eval(self.W22, v, mp.t)
        cw = (dyad(B, B) * scal4(W11 + 2.0 * W12 * I1 + W22 * I1 * I1 + W2) - dyad1s(B, B2) * scal4(W12 + W22 * I1)
              + dyad(B2, B2) * scal4(W22) - odot(B, B) * scal4(W2))
        if self._uc:
            Ib = np.broadcast_to(I3, B.shape)
            dwoI = np.einsum("...ijkk->...ij", cw)
            cw = cw - dyad1s(dwoI, Ib) / 3.0 + IxI * scal4(trace4(cw) / 9.0)
            c = ((I4 - IxI / 3.0) * scal4(2.0 * trace(T) / 3.0) - dyad1s(s, Ib) * (2.0 / 3.0)
                 + cw * scal4(4.0 / J))
            return s, c
        WJJ = self._eval(self.WJJ, v, mp.t)
        return s, IxI * scal4(WJJ * J + WJ) - I4 * scal4(2 * WJ) + cw * scal4(4.0 / J)

    def energy(self, mp):
        _, _, I1, I2 = self._B(mp)
        return self._eval(self.W, self._values(mp, I1, I2), mp.t)


I4_ = I4     # the identity 4-tensor (I4 is FEBio's fourth invariant in the trans-iso law)


class GenericTransIsoHyperelastic(Law):
    """``trans-iso hyperelastic`` (FEGenericTransIsoHyperelastic, coupled: W(I1, I2, I4, I5, J)) and
    ``uncoupled trans-iso hyperelastic`` (FEGenericTransIsoHyperelasticUC: W̃(Ĩ1, Ĩ2, Ĩ4, Ĩ5)), with the deck's
    user parameters; the fibre a0 = unit(fiber) (as FEBio's unitVector: not turned by the local axes),
    a = F a0/|F a0|, I4 = λ² (λ = |F a0|, times J^(−1/3) in the uncoupled law), I5 = I4 a·B a (B̃ in the
    uncoupled law). FEBio gives these no X, Y, Z.

    T = (W1 + W2 I1) B − W2 B² + W4 I4 a⊗a + W5 I4 (a⊗Ba + Ba⊗a); σ = (2/J) T + W_J I (coupled), (2/J) dev T;
    the tangent is FEBio's ĉ_iso + ĉ_ani (ĉ_ani = I4 (W14 + W24 I1)(B⊗A + A⊗B) + I4 (W15 + W25 I1)(B⊗aBa + aBa⊗B)
    − I4 W24 (B²⊗A + A⊗B²) − I4 W25 (B²⊗aBa + aBa⊗B²) + I4² W44 A⊗A + I4² W45 (A⊗aBa + aBa⊗A)
    + I4² W55 aBa⊗aBa + I4 W5 (A⊙B + B⊙A)), then as the isotropic laws above (FEBio leaves out W_4J, W_5J and the
    terms of W14, W15, W45 that are not symmetric in the pairs: reproduced)."""

    _D1 = ("I1", "I2", "I4", "I5")
    _D2 = (("W1", "I1", "W11"), ("W1", "I2", "W12"), ("W1", "I4", "W14"), ("W1", "I5", "W15"), ("W2", "I2", "W22"),
           ("W2", "I4", "W24"), ("W2", "I5", "W25"), ("W4", "I4", "W44"), ("W4", "I5", "W45"), ("W5", "I5", "W55"))

    def __init__(self, node, build):
        super().__init__(node, build)
        ci = registry.info(node.type)
        self._uc = ci.category == "uncoupled"
        self.fiber = build.valuator(node.props["fiber"][0], "fiber")
        self.user = [k for k in node.params if k not in ci.params]
        names = list(self._D1) + ([] if self._uc else ["J"])
        try:
            W = Expression(febio_text(str(node.params["W"][0]) if "W" in node.params else ""))
            W.check_symbols(names + self.user)
            self.d = {"W": W}
            for v in names:
                self.d["WJ" if v == "J" else "W" + v[1:]] = derive(W, v)
            for first, v, name in self._D2:
                self.d[name] = derive(self.d[first], v)
            if not self._uc:
                self.d["WJJ"] = derive(self.d["WJ"], "J")
        except MathError as exc:
            raise ValueError(f"{node.where}: W: {exc}") from None

    def _kinematics(self, mp):
        J = mp.J
        B = mp.F @ np.swapaxes(mp.F, -1, -2)
        if self._uc:
            B = B * scal(J ** (-2.0 / 3.0))
        B2 = B @ B
        a0 = self.fiber(mp)
        a0 = a0 / np.linalg.norm(a0, axis=1, keepdims=True)
        a = np.einsum("nij,nj->ni", mp.F, a0)
        lam = np.linalg.norm(a, axis=1)
        a = a / lam[:, None]
        if self._uc:
            lam = lam * J ** (-1.0 / 3.0)
        I1 = trace(B)
        I4 = lam * lam
        Ba = np.einsum("nij,nj->ni", B, a)
        v = {"I1": I1, "I2": 0.5 * (I1 * I1 - trace(B2)), "I4": I4, "I5": I4 * np.einsum("ni,ni->n", a, Ba)}
        if not self._uc:
            v["J"] = J
        v.update({k: self.value(k, mp) for k in self.user})
        A = np.einsum("ni,nj->nij", a, a)
        aBa = np.einsum("ni,nj->nij", a, Ba) + np.einsum("ni,nj->nij", Ba, a)
        return B, B2, A, aBa, v

    def _eval(self, name, v, t):
        e = self.d[name]
        try:
            out = e(**{k: v[k] for k in e.variables})
        except MathError as exc:
            raise FebError(f"{self.node.where}: W: {exc} (at t = {t:g})") from None
        return np.broadcast_to(np.asarray(out, dtype=float), v["I1"].shape)

    def stress_tangent(self, mp, want_c=True):
        J, t = mp.J, mp.t
        B, B2, A, aBa, v = self._kinematics(mp)
        I1, I4 = v["I1"], v["I4"]
        W1, W2, W4, W5 = (self._eval(n, v, t) for n in ("W1", "W2", "W4", "W5"))
        T = B * scal(W1 + W2 * I1) - B2 * scal(W2) + A * scal(W4 * I4) + aBa * scal(W5 * I4)
        if self._uc:
            s = dev(T) * scal(2.0 / J)
        else:
            WJ = self._eval("WJ", v, t)
            s = T * scal(2.0 / J) + I3 * scal(WJ)
        if not want_c:
            return s, None
        w = {n: self._eval(n, v, t) for _, _, n in self._D2}
        cw = (dyad(B, B) * scal4(w["W11"] + 2 * w["W12"] * I1 + w["W22"] * I1 * I1 + W2)
              - dyad1s(B, B2) * scal4(w["W12"] + w["W22"] * I1) + dyad(B2, B2) * scal4(w["W22"]) - odot(B, B) * scal4(W2))
        cw = cw + (dyad1s(B, A) * scal4(I4 * (w["W14"] + w["W24"] * I1))
                   + dyad1s(B, aBa) * scal4(I4 * (w["W15"] + w["W25"] * I1))
                   - dyad1s(B2, A) * scal4(I4 * w["W24"])
                   - dyad1s(B2, aBa) * scal4(I4 * w["W25"])
                   + dyad(A, A) * scal4(I4 * I4 * w["W44"])
                   + dyad1s(A, aBa) * scal4(I4 * I4 * w["W45"])
                   + dyad1s(aBa, aBa) * scal4(I4 * I4 * w["W55"])     # FEBio's dyad1s(aBa, aBa): twice aBa⊗aBa
                   + (odot(A, B) + odot(B, A)) * scal4(I4 * W5))
        if self._uc:
            Ib = np.broadcast_to(I3, B.shape)
            dwoI = np.einsum("...ijkk->...ij", cw)
            cw = cw - dyad1s(dwoI, Ib) / 3.0 + IxI * scal4(trace4(cw) / 9.0)
            T2 = T * scal(2.0 / J)
            return s, ((I4_ - IxI / 3.0) * scal4(2.0 / 3.0 * trace(T2)) - dyad1s(dev(T2), Ib) * (2.0 / 3.0)
                       + cw * scal4(4.0 / J))
        WJJ = self._eval("WJJ", v, t)
        return s, IxI * scal4(WJJ * J + WJ) - I4_ * scal4(2 * WJ) + cw * scal4(4.0 / J)

    def energy(self, mp):
        return self._eval("W", self._kinematics(mp)[-1], mp.t)
