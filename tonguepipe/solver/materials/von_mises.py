"""FEBio's ``von-Mises plasticity`` (FEVonMisesPlasticity, an FESolidMaterial): J2 plasticity with linear
isotropic hardening on the small-strain measure e = sym(F) − I (not objective; FEBio's), K = E/(3(1 − 2v)),
G = E/(2(1 + v)).

A step's trial stress s* = sₙ + 2G dev(e − eₙ) + 3K iso(e − eₙ); if |dev s*| ≤ √2 Yₙ/√3 the step is elastic
(s = s*), else L = (|dev s*| − √(2/3) Yₙ)/(2G + H), Y = Yₙ + H L/√(2/3) and s = iso s* + (1 − 2GL/|dev s*|) dev s*
(|·| the Frobenius norm). The tangent is the elastic one, less FEBio's (A⊙A)/(n:A + H) with n = 2 dev s,
A = ℂ:n, where the point yields (FEBio's dyad4s: reproduced; not the linearisation). At the start of a step
FEBio re-evaluates every point at its committed strain, where |dev s| = √(2/3) Y to the last bit: the flag
its first tangent uses there is round-off's, so FEBio's answer itself is round-off dependent (a block deck
agrees to 4e-6 of max|u| with equal counters: tests/test_solver_laws_febio.py ROUND_OFF_DECIDED).
History (FEJ2PlasticMaterialPoint::Update at the start of each step): eₙ, sₙ and Yₙ of the converged step;
Yₙ₊₁ is the Y of the step's last evaluation where the point yielded (FEBio's Y1: an iterate that yielded
hardens the point even if the converged state is elastic), Yₙ where it never did.
"""

from __future__ import annotations

import numpy as np

from .base import Law, trial_state
from .tensors import I3, I4, IxI, dev, odot, scal, scal4, trace


def _norm(A: np.ndarray) -> np.ndarray:
    """FEBio's mat3ds::norm, its sum in FEBio's order: at the committed strain the yield test compares
    |dev s| with √(2/3) Y to the last bit, so the bits decide the point's flag there."""
    d = A[:, 0, 0] * A[:, 0, 0] + A[:, 1, 1] * A[:, 1, 1] + A[:, 2, 2] * A[:, 2, 2]
    return np.sqrt(d + 2 * (A[:, 0, 1] * A[:, 0, 1] + A[:, 1, 2] * A[:, 1, 2] + A[:, 0, 2] * A[:, 0, 2]))


class VonMisesPlasticity(Law):
    has_state = True
    consistent_tangent = False

    def _moduli(self):
        E, v = self.param("E"), self.param("v")
        return E / (3.0 * (1.0 - 2 * v)), E / (2.0 * (1.0 + v)), self.param("Y"), self.param("H")

    def init_state(self, mp):
        mp.state[self] = {"e0": np.zeros((mp.n, 3, 3)), "sn": np.zeros((mp.n, 3, 3)),
                          "Y0": np.full(mp.n, self.param("Y"))}

    def _return_map(self, mp):
        """(s, plastic, Y1, e) at the points from the committed state."""
        K, G, _, H = self._moduli()
        st = mp.state[self]
        F = mp.F
        e = 0.5 * (F + np.swapaxes(F, -1, -2)) - I3
        de = e - st["e0"]
        strial = st["sn"] + (dev(de) * (2.0 * G) + I3 * scal(trace(de) / 3.0 * (3.0 * K)))
        dev_strial = dev(strial)
        devs_norm = _norm(dev_strial)
        Y = st["Y0"]
        k = Y / np.sqrt(3.0)
        plastic = devs_norm / (np.sqrt(2.0) * k) > 1
        L = (devs_norm - np.sqrt(2.0 / 3.0) * Y) / (2 * G + H)
        work = self._work(mp)
        Y1 = work["Y1"] = np.where(plastic, Y + H * L / np.sqrt(2.0 / 3.0), work["Y1"])
        scale = np.where(plastic, 1.0 - 2.0 * G * L / np.where(plastic, devs_norm, 1.0), 1.0)
        s = np.where(plastic[:, None, None], I3 * scal(trace(strial) / 3.0) + dev_strial * scal(scale), strial)
        return s, plastic, Y1, e

    def _work(self, mp):
        """FEBio's Y1 of this step attempt: set by every evaluation where the point yields, kept otherwise (so
        a point that yielded at an iterate and not at convergence still hardens, as in FEBio)."""
        return trial_state(self, mp, lambda: {"Y1": mp.state[self]["Y0"].copy()})

    def stress_tangent(self, mp, want_c=True):
        # FEBio's Tangent reads the stress and flag of the point's last Stress call; the solver evaluates
        # both at one state (FEBio's UpdateModel at the start of a step re-evaluates every point at its
        # committed strain, as the first evaluation of a step here does)
        s, plastic, _, _ = self._return_map(mp)
        if not want_c:
            return s, None
        K, G, _, H = self._moduli()
        C = np.broadcast_to(IxI * (K - G * 2.0 / 3.0) + I4 * (2.0 * G), (mp.n, 3, 3, 3, 3))
        n = dev(s) * 2.0
        A = np.einsum("nijkl,nkl->nij", C, n)
        Gp = np.einsum("nij,nij->n", n, A) + H
        c = C - odot(A, A) * scal4(np.where(plastic, 1.0 / Gp, 0.0))
        return s, c

    def commit(self, mp):
        s, _, Y1, e = self._return_map(mp)
        mp.state[self] = {"e0": e, "sn": s, "Y0": Y1}
