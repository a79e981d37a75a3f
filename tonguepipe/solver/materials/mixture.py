"""FEBio's ``solid mixture`` (FEElasticMixture) and ``uncoupled solid mixture`` (FEUncoupledElasticMixture):
σ = Σ_i w_i σ_i and 𝕔 = Σ_i w_i 𝕔_i over the ``solid`` components (w_i = 1; multigeneration changes them),
each evaluated at the same F with the mixture's local axes as its parent's (GetLocalCS). In the uncoupled
mixture the components are uncoupled laws whose deviatoric parts add; the k of the mixture is the only bulk
modulus (a component's k is ignored, as FEBio does). Mixtures inside mixtures are refused, as FEBio does.
"""

from __future__ import annotations

from .base import Law


class SolidMixture(Law):
    def __init__(self, node, build):
        super().__init__(node, build)
        self.parts = [build.law(n) for n in node.props.get("solid", [])]
        if any(isinstance(p, SolidMixture) for p in self.parts):
            raise ValueError("solids in a solid mixture cannot be solid mixtures")
        for p in self.parts:     # FEBio updates a component's generations before it copies F into it
            if hasattr(p, "lagging_update"):
                p.lagging_update = True
        self.has_state = False

    def children(self):
        return list(self.parts)

    def child_points(self, mp):
        return mp if self.axis is None else mp.derive(Q=self.local_axes(mp))

    _sub = child_points

    def stress_tangent(self, mp, want_c=True):
        sub = self._sub(mp)
        s = c = None
        for part in self.parts:
            si, ci = part.stress_tangent(sub, want_c)
            s = si if s is None else s + si
            if want_c:
                c = ci if c is None else c + ci
        return s, c

    def energy(self, mp):
        sub = self._sub(mp)
        return sum(part.energy(sub) for part in self.parts)


class UncoupledSolidMixture(SolidMixture):
    uncoupled = True
