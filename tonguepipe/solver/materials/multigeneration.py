"""FEBio's ``multigeneration`` (FEElasticMultigeneration.cpp): interstitial growth by generations of one solid.

Each ``generation`` has a ``start_time`` and a ``solid``. The first is there from the start with its reference
configuration; a later one is born in the configuration of the material at its birth. With F_i the deformation
gradient of the material when generation i was born (F_0 = I), generation i sees F F_i⁻¹, and

    σ = Σ_i σ_i(F F_i⁻¹),   𝕔 = Σ_i 𝕔_i(F F_i⁻¹)

over the generations born so far, each term as its solid gives it (FEBio scales neither by a volume fraction).

Birth is FEBio's FEMultigenerationMaterialPoint::Update, run at the start of every time step with the new time t:
the generation g of t is the last one with start_time ≤ t (CheckGeneration); if its start_time is later than that
of the last birth, one more generation is born (the next in order, even if t passed several start times) with
F_i = the F of the last converged step. Here the same check runs in every evaluation of the step (its F_prev is
that F) and again in ``commit``, which stores the births of the converged step; a retried step redoes them.
"""

from __future__ import annotations

import numpy as np

from .base import Law


class Multigeneration(Law):
    has_state = True

    def __init__(self, node, build):
        super().__init__(node, build)
        gens = node.props.get("generation", [])
        if not gens:
            raise ValueError("multigeneration needs at least one generation")
        self.start = [float(g.params.get("start_time", (0.0, None))[0]) for g in gens]
        self.solids = [build.law(g.props["solid"][0]) for g in gens]
        for s in self.solids:
            if s.uncoupled:
                raise ValueError("the solid of a generation must not be uncoupled")
            if any(x.has_state for x in s.walk()):
                raise ValueError(f"the solid of a generation must have no history ({s.name!r} has)")

    def children(self):
        return list(self.solids)

    def _generation(self, t: float) -> int:
        """FEBio's CheckGeneration: the generation that time t belongs to."""
        for g in range(1, len(self.start)):
            if t < self.start[g]:
                return g - 1
        return len(self.start) - 1

    def init_state(self, mp):
        # the inverse birth gradients F_i⁻¹ of the generations born (the first: I) and the last birth time
        mp.state[self] = ([np.broadcast_to(np.eye(3), (mp.n, 3, 3))], 0.0)

    def _born(self, mp):
        """(F_i⁻¹ of each generation born by the step at mp.t, birth time of the last)."""
        inverses, tgen = mp.state[self]
        t = self.start[self._generation(mp.t)]
        if t > tgen and len(inverses) < len(self.solids):
            F = mp.F_prev if mp.F_prev is not None else np.broadcast_to(np.eye(3), (mp.n, 3, 3))
            return inverses + [np.linalg.inv(F)], t
        return inverses, tgen

    def commit(self, mp):
        mp.state[self] = self._born(mp)

    def stress_tangent(self, mp, want_c=True):
        s = c = None
        for solid, Fi_inv in zip(self.solids, self._born(mp)[0], strict=False):
            si, ci = solid.stress_tangent(mp.derive(F=mp.F @ Fi_inv), want_c)
            s = si if s is None else s + si
            if want_c:
                c = ci if c is None else c + ci
        return s, c
