"""FEBio's elastic fibre materials (FEElasticFiberMaterial: a0 = Q · unit(fiber), λ = |F a0|, a = F a0/λ):

* ``fiber-exp-linear`` (FEElasticFiberExpLinear/FEFiberExpLinear, coupled): for λ ≥ 1,
  σ = W_λ a⊗a / J with W_λ = c3 (exp(c4(λ − 1)) − 1) below ``lambda``, c5 λ + c6 above; 𝕔 = 4 W44 λ⁴/J a⊗a⊗a⊗a,
  W44 = (F_λλ − F_λ/λ)/(4λ²), F_λ = W_λ/λ; c3 = 0 means c5/c4 exp(−c4(lambda − 1)) (slope continuity).
* ``uncoupled fiber-exp-linear`` (FEUncoupledFiberExpLinear): the deviatoric fibre of trans iso Mooney-Rivlin on
  λ̃ = J^(−1/3) λ (trans_iso.fibre_dev), with the same c3 rule.
"""

from __future__ import annotations

import numpy as np

from .base import Law
from .tensors import dyad, scal, scal4
from .trans_iso import effective_c3, fibre_dev, fibre_energy


class _Fibre(Law):
    def __init__(self, node, build):
        super().__init__(node, build)
        self.fiber = build.valuator(node.props["fiber"][0], "fiber")

    def a0(self, mp) -> np.ndarray:
        f = self.fiber(mp)
        f = f / np.linalg.norm(f, axis=1, keepdims=True)
        return np.einsum("nij,nj->ni", self.local_axes(mp), f)

    def _c(self, mp):
        c3, c4, c5, lam1 = (self.value(k, mp, d) for k, d in (("c3", 0.0), ("c4", 0.0), ("c5", 0.0), ("lambda", 1.0)))
        return effective_c3(c3, c4, c5, lam1), c4, c5, lam1


class FiberExpLinear(_Fibre):
    def stress_tangent(self, mp, want_c=True):
        c3, c4, c5, lam1 = self._c(mp)
        a = np.einsum("nij,nj->ni", mp.F, self.a0(mp))
        l = np.linalg.norm(a, axis=1)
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
