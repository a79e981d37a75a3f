"""FEBio's prescribed active contractions (FEPrescribedActiveContraction*.cpp): an active stress with T0 (on a
load curve) and, as FEBio has it, NO stiffness (their Tangent is zero), so these laws are not hyperelastic
and their tangent is not the linearisation of their stress. n0 = Q e1 (the local x axis), n = F n0, N = n⊗n.

* ``prescribed uniaxial active contraction``: σ = T0 N / J;
* ``prescribed trans iso active contraction``: σ = T0 (B − N) / J;
* ``prescribed isotropic active contraction``: σ = T0 B / J;
* the ``uncoupled`` variants return the same tensors as their deviatoric stress (FEBio does not take dev()),
  with zero deviatoric tangent.
"""

from __future__ import annotations

import numpy as np

from .base import Law
from .tensors import scal


class PrescribedActiveContraction(Law):
    consistent_tangent = False

    def __init__(self, node, build):
        super().__init__(node, build)
        kind = node.type.removeprefix("uncoupled ")
        self.kind = kind.split(" ")[1]            # uniaxial | trans | isotropic

    def stress_tangent(self, mp, want_c=True):
        T0 = self.value("T0", mp)
        F, J = mp.F, mp.J
        if self.kind == "isotropic":
            s = (F @ np.swapaxes(F, -1, -2)) * scal(T0 / J)
        else:
            n = np.einsum("nij,nj->ni", F, self.local_axes(mp)[:, :, 0])
            N = np.einsum("ni,nj->nij", n, n)
            s = N * scal(T0 / J) if self.kind == "uniaxial" else (F @ np.swapaxes(F, -1, -2) - N) * scal(T0 / J)
        return s, (np.zeros(s.shape + (3, 3)) if want_c else None)


class PrescribedFiberActiveContraction(Law):
    """``prescribed fiber active contraction`` (FEPrescribedActiveContractionFiber: a ``fiber`` valuator) and
    ``uncoupled prescribed fiber active contraction`` (FEPrescribedActiveContractionFiberUC: a ``fiber`` vector
    parameter, default x): n0 = Q · unit(fiber), n = F n0, σ = T0 n⊗n / J (the uncoupled one returns it as its
    deviatoric stress, without dev(), as FEBio); no stiffness, as FEBio."""

    consistent_tangent = False

    def __init__(self, node, build):
        super().__init__(node, build)
        self.fiber = build.valuator(node.props["fiber"][0], "fiber") if "fiber" in node.props else None

    def stress_tangent(self, mp, want_c=True):
        if self.fiber is not None:
            f = self.fiber(mp)
        else:
            f = np.broadcast_to(np.asarray(self.node.params.get("fiber", ((1.0, 0.0, 0.0), None))[0], float),
                                (mp.n, 3))
        f = f / np.linalg.norm(f, axis=1, keepdims=True)
        n = np.einsum("nij,nj->ni", mp.F, np.einsum("nij,nj->ni", self.local_axes(mp), f))
        s = np.einsum("ni,nj->nij", n, n) * scal(self.value("T0", mp) / mp.J)
        return s, (np.zeros(s.shape + (3, 3)) if want_c else None)


class UncoupledActiveContraction(Law):
    """``uncoupled active contraction`` (FEUncoupledActiveContraction, not the ``uncoupled active_contraction``
    of trans iso Mooney-Rivlin): a0 = Q e1, a = F a0, λ = |a|, â = a/λ, λ̃ = J^(−1/3) λ, dl = refl λ̃ − l0; for
    dl ≥ 0, e = exp(β dl) − 1 and σ̃ = Tmax e/(e + (camax/ca0)²) â⊗â (FEBio returns it without dev() or 1/J) and
    no stiffness, as FEBio."""

    consistent_tangent = False

    def stress_tangent(self, mp, want_c=True):
        Tmax, ca0, camax, beta, l0, refl = (self.value(k, mp) for k in ("Tmax", "ca0", "camax", "beta", "l0", "refl"))
        F = mp.F
        a0 = self.local_axes(mp)[:, :, 0]
        f = [[F[:, i, j] for j in range(3)] for i in range(3)]
        a = np.stack([f[i][0] * a0[:, 0] + f[i][1] * a0[:, 1] + f[i][2] * a0[:, 2] for i in range(3)], axis=1)
        lam = np.sqrt(a[:, 0] * a[:, 0] + a[:, 1] * a[:, 1] + a[:, 2] * a[:, 2])
        a = a / lam[:, None]
        dl = refl * (lam * mp.J ** (-1.0 / 3.0)) - l0
        with np.errstate(divide="ignore", invalid="ignore"):
            e = np.exp(beta * dl) - 1.0
            rca = camax / ca0
            saf = np.where(dl >= 0, Tmax * (e / (e + rca * rca)), 0.0)
        s = np.einsum("ni,nj->nij", a, a) * scal(saf)
        return s, (np.zeros(s.shape + (3, 3)) if want_c else None)
