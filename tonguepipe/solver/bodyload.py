"""FEBio's body loads of static solid analysis (FEBioMech/FEGenericBodyForce.cpp, FECentrifugalBodyForce.cpp),
integrated as FEElasticSolidDomain::BodyForce and ::BodyForceStiffness do.

A body load is a force per unit mass b at each integration point; FEBio's nodal load is
f_a = −Σ_q N_a ρ b det(J0) w_q over the reference volume (its sign: b = (0, 0, g) pulls towards −z for g > 0)
and its stiffness block K_ab = −Σ_q N_a N_b ρ k det(J0) w_q with k = ∂b/∂x, added to the stiffness as FEBio
adds it. The kinds (``kind``):

* ``body force`` (FEGenericBodyForce): ``<force lc>`` a constant vector or (``type="math"``) three expressions
  of X, Y, Z, t; ``const`` (FEConstBodyForceOld, obsolete): a constant vector, each component with its own
  load curve (``<x lc>``, ``<y lc>``, ``<z lc>``); k = 0;
* ``non-const`` (FENonConstBodyForceOld, obsolete): each component a number (× its lc) or FEBio's math
  expression of X, Y, Z (the point's reference position) and t (× its lc); k = 0;
* ``centrifugal`` (FECentrifugalBodyForce): b = k (x − c) with k = −ω² (I − n⊗n), x the point's current
  position, ω ``angular_speed`` (× its lc), n ``rotation_axis`` (as given, not made unit, as FEBio) and c
  ``rotation_center``.

ρ is the element's material density. A body load joins the follower loads of ``Mechanics`` (the surface
loads' interface: ``conn`` and ``forces``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .elements import reference_gradients, shape_values

KINDS = ("body force", "const", "non-const", "centrifugal")


@dataclass
class Component:
    """One component of b: ``value`` × lc(t), or ``expr``(X, Y, Z, t) × lc(t) when expr is given."""

    value: float = 0.0
    lc: int | None = None
    expr: object = None


@dataclass
class BodyLoad:
    """One body load on the elements ``conn`` (m, nen) of one element type, densities ``rho`` (m,)."""

    name: str
    kind: str
    elem_type: str
    conn: np.ndarray
    rho: np.ndarray
    components: list = field(default_factory=list)    # body force / const / non-const: three Components
    omega: Component = field(default_factory=Component)   # centrifugal: ω (× its lc)
    axis: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))
    center: np.ndarray = field(default_factory=lambda: np.zeros(3))
    where: str = ""
    _rw: np.ndarray | None = field(default=None, repr=False)

    def _b(self, Xq: np.ndarray, curve, t: float) -> np.ndarray:
        """b at the points (m, ngp, 3) for the deformation-independent kinds."""
        from .fe_model import FebError
        from .mathexpr import MathError

        out = np.zeros(Xq.shape)
        for i, c in enumerate(self.components):
            if c.expr is None:
                v = c.value
            else:
                try:
                    v = c.expr(X=Xq[..., 0], Y=Xq[..., 1], Z=Xq[..., 2], t=np.float64(t))
                except MathError as exc:
                    raise FebError(f"{self.where}: <{'xyz'[i]}>: {exc} (at t = {t:g})") from None
            out[..., i] = v * (1.0 if c.lc is None else curve(c.lc, t))
        return out

    def _k(self, curve, t: float) -> np.ndarray:
        w = self.omega.value * (1.0 if self.omega.lc is None else curve(self.omega.lc, t))
        n = self.axis
        return (np.eye(3) - np.outer(n, n)) * (-w * w)

    def forces(self, X: np.ndarray, x: np.ndarray, curve, t: float, want_K: bool):
        """(f (m, nen, 3) external nodal forces, K (m, nen, 3, nen, 3) FEBio's stiffness or None)."""
        H = shape_values(self.elem_type)                               # (ngp, nen)
        if self._rw is None:         # ρ det(J0) w per point (m, ngp): the reference never changes
            self._rw = self.rho[:, None] * reference_gradients(X[self.conn], self.elem_type)[1]
        rw = self._rw
        if self.kind == "centrifugal":
            k = self._k(curve, t)
            xq = np.einsum("qa,mai->mqi", H, x[self.conn])
            b = np.einsum("ij,mqj->mqi", k, xq - self.center)
        else:
            b = self._b(np.einsum("qa,mai->mqi", H, X[self.conn]), curve, t)
        f = -np.einsum("qa,mq,mqi->mai", H, rw, b)
        if not want_K or self.kind != "centrifugal":
            return f, None
        Kab = -np.einsum("qa,qb,mq->mab", H, H, rw)                   # (m, a, b)
        return f, np.einsum("mab,ij->maibj", Kab, k)
