"""FEBio's prestrain materials (FEPreStrainElastic.cpp, FEPreStrainUncoupledElastic.cpp): the ``elastic``
law evaluated at F F_p, its Cauchy stress and spatial tangent taken as they are (FEBio's ``Stress`` and
``Tangent`` swap F for F F_p and J for det(F F_p)); the uncoupled form does the same to the deviatoric stress
and tangent, the element adding U′(J) of the actual J.

F_p = F_c F_0 with the correction F_c = I (only FEBio's prestrain constraints update it) and F_0 from the
``prestrain`` property (identity without one):

* ``prestrain gradient`` (FEConstPrestrainGradient): F_0 = I (1 − ramp) + F0 ramp (F0 a mat3 or a mapped
  mat3 ElementData);
* ``in-situ stretch`` (FEInSituStretchGradient): with a = Q · unit(fiber of the elastic law), A = a⊗a and
  λ the stretch (constant or mapped), F_0 = λ A + λ_i (I − A), λ_i = 1/√λ if ``isochoric`` (the default) else 1.
"""

from __future__ import annotations

import numpy as np

from .base import Law


class PrestrainElastic(Law):
    def __init__(self, node, build):
        super().__init__(node, build)
        self.base = build.law(node.props["elastic"][0])
        if self.base.uncoupled != (node.type == "uncoupled prestrain elastic"):
            raise ValueError(f"the elastic material of {node.type} must {'' if self.base.uncoupled else 'not '}"
                             f"be uncoupled")
        self.uncoupled = self.base.uncoupled
        self.prestrain = node.props.get("prestrain", [None])[0]
        self.fiber = None
        if self.prestrain is not None and self.prestrain.type == "in-situ stretch":
            fib = node.props["elastic"][0].props.get("fiber")
            if not fib:
                raise ValueError("in-situ stretch needs an elastic material with a fiber property")
            self.fiber = build.valuator(fib[0], "fiber")

    def children(self):
        return [self.base]

    def prestrain_gradient(self, mp) -> np.ndarray:
        """(N, 3, 3) F_p at the points."""
        I = np.eye(3)
        ps = self.prestrain
        if ps is None:
            return np.broadcast_to(I, (mp.n, 3, 3))
        if ps.type == "prestrain gradient":
            ramp = float(self.field("ramp", mp, 1.0, node=ps)[0])
            F0 = self.field("F0", mp, np.eye(3).ravel(), node=ps).reshape(mp.n, 3, 3)
            return I * (1.0 - ramp) + F0 * ramp
        lam = self.field("stretch", mp, 1.0, node=ps)
        iso = ps.params.get("isochoric", (True, None))[0]
        f = self.fiber(mp)
        n = np.linalg.norm(f, axis=1, keepdims=True)
        a0 = np.where(n != 0, f / np.where(n == 0, 1.0, n), f)
        a = np.einsum("nij,nj->ni", self.local_axes(mp), a0)
        A = a[:, :, None] * a[:, None, :]
        li = 1.0 / np.sqrt(lam) if iso else np.ones_like(lam)
        return A * lam[:, None, None] + (I - A) * li[:, None, None]

    def stress_tangent(self, mp, want_c=True):
        return self.base.stress_tangent(mp.derive(F=mp.F @ self.prestrain_gradient(mp)), want_c)
