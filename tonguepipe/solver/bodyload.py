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
  ``rotation_center``;
* ``radial force`` (FERadialBodyForce): with d = x − c, b_i = s_i |d|^p d_i (``sx``, ``sy``, ``sz``, ``p``,
  ``c``) and FEBio's k_ij = −s_i (p |d|^(p−2) d_i d_j + δ_ij |d|^p) (k = −diag(s) for p = 0);
* ``axial force`` (FEAxialBodyForce): r the part of x − c normal to n (``axis``), b = s |r|^p r (``scale``,
  ``p``, ``c``) and FEBio's k = −s (p R^(p−2) r⊗r + R^p I) with R = |x| (FEBio's, not |r|; −s I for p = 0).

FEBio adds −N_a N_b ρ k det(J0) w as each returns k: for the centrifugal load that is +∂b/∂x, for the
radial and axial ones −∂b/∂x; both are reproduced as FEBio has them.

ρ is the element's material density. A body load joins the follower loads of ``Mechanics`` (the surface
loads' interface: ``conn`` and ``forces``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .elements import reference_gradients, shape_values

KINDS = ("body force", "const", "non-const", "centrifugal", "radial force", "axial force")
#: the kinds whose force depends on the current position (a stiffness block)
FOLLOWING = ("centrifugal", "radial force", "axial force")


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
    power: float = 0.0                                 # radial / axial force: p
    scales: list = field(default_factory=list)         # radial: sx, sy, sz; axial: scale (Components)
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

    def _following(self, xq: np.ndarray, curve, t: float):
        """(b, k) at the points' current positions xq (m, ngp, 3) for the position-dependent kinds; k is
        (3, 3) or per point (m, ngp, 3, 3), what FEBio's stiffness() returns."""
        if self.kind == "centrifugal":
            k = self._k(curve, t)
            return np.einsum("ij,mqj->mqi", k, xq - self.center), k
        s = np.array([c.value * (1.0 if c.lc is None else curve(c.lc, t)) for c in self.scales])
        p = self.power
        d = xq - self.center
        if self.kind == "axial force":
            n = self.axis
            d = d - n * (np.einsum("mqi,i->mq", d, n) / (n @ n))[..., None]
            R_force, R_k = np.linalg.norm(d, axis=-1), np.linalg.norm(xq, axis=-1)
        else:
            R_force = R_k = np.linalg.norm(d, axis=-1)
        if p == 0:
            return d * s, np.diag(-np.broadcast_to(s, (3,)))
        b = d * (s * R_force[..., None] ** p)
        dd = np.einsum("mqi,mqj->mqij", d, d)
        k = -(s[..., None] if len(s) == 3 else s) * (p * R_k[..., None, None] ** (p - 2) * dd
                                                     + R_k[..., None, None] ** p * np.eye(3))
        return b, k

    def forces(self, X: np.ndarray, x: np.ndarray, curve, t: float, want_K: bool):
        """(f (m, nen, 3) external nodal forces, K (m, nen, 3, nen, 3) FEBio's stiffness or None)."""
        H = shape_values(self.elem_type)                               # (ngp, nen)
        if self._rw is None:         # ρ det(J0) w per point (m, ngp): the reference never changes
            self._rw = self.rho[:, None] * reference_gradients(X[self.conn], self.elem_type)[1]
        rw = self._rw
        if self.kind in FOLLOWING:
            b, k = self._following(np.einsum("qa,mai->mqi", H, x[self.conn]), curve, t)
        else:
            b = self._b(np.einsum("qa,mai->mqi", H, X[self.conn]), curve, t)
        f = -np.einsum("qa,mq,mqi->mai", H, rw, b)
        if not want_K or self.kind not in FOLLOWING:
            return f, None
        if k.ndim == 2:
            Kab = -np.einsum("qa,qb,mq->mab", H, H, rw)               # (m, a, b)
            return f, np.einsum("mab,ij->maibj", Kab, k)
        return f, -np.einsum("qa,qb,mq,mqij->maibj", H, H, rw, k)
