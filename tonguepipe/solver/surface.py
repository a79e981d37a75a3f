"""Surface loads (FEBio's ``pressure``, ``traction`` and ``force`` surface loads), as FEBio 4.11 integrates them.

Facets and rules (FECore/FEElementTraits.cpp): quad4 with 2×2 Gauss points ±1/√3 (weights 1, FE_QUAD4G4),
tri3 with 3 points (1/6, 1/6), (2/3, 1/6), (1/6, 2/3) and weights 1/6 (FE_TRI3G3). At each point the tangents
x_r = Σ ∂N_a/∂r x_a, x_s likewise, and n = x_r × x_s (|n| is the area factor). The nodal forces f_a = Σ_q w_q N_a
t_q with (FESurface::LoadVector):
* ``pressure`` p: t = −p n (a follower load: current coordinates unless ``linear``); p may be FEBio's math
  expression of X, Y, Z (the reference position of each integration point, FEBio's m_r0) and t
  (``<pressure type="math">``, FEMathValue), times its load curve if it has one; its stiffness
  (FEPressureLoad::StiffnessMatrix, current coordinates, none when ``linear``) is K_ab = Σ_q w_q [v_ab]× with
  v_ab = −p/2 (x_r (N_b ∂_s N_a − N_a ∂_s N_b) − x_s (N_b ∂_r N_a − N_a ∂_r N_b)) (``symmetric_stiffness``, the
  default) or v_ab = −p N_a (x_s ∂_r N_b − x_r ∂_s N_b); [v]× b = v × b. K is FEBio's, −∂f/∂x.
* ``traction`` scale·t0: t = scale·t0 |n| on the current facet (reference with ``linear``); FEBio assembles no
  stiffness for it (FETractionLoad::StiffnessMatrix is empty), nor do we.
* ``force`` scale·F: the uniform traction F / A (A the reference area of the surface) on the reference facets
  (FESurfaceForceUniform), no stiffness.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

_A = 1.0 / np.sqrt(3.0)
_QUAD_R = np.array([-_A, _A, _A, -_A])
_QUAD_S = np.array([-_A, -_A, _A, _A])
_TRI_R = np.array([1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0])
_TRI_S = np.array([1.0 / 6.0, 1.0 / 6.0, 2.0 / 3.0])


def facet_rule(ftype: str):
    """(H (ngp, nen), Hr, Hs, weights (ngp,)) of FEBio's default rule for a facet type."""
    if ftype == "quad4":
        r, s = _QUAD_R, _QUAD_S
        sr = np.array([-1.0, 1.0, 1.0, -1.0])
        ss = np.array([-1.0, -1.0, 1.0, 1.0])
        H = 0.25 * (1 + sr[None] * r[:, None]) * (1 + ss[None] * s[:, None])
        Hr = 0.25 * sr[None] * (1 + ss[None] * s[:, None])
        Hs = 0.25 * ss[None] * (1 + sr[None] * r[:, None])
        return H, Hr, Hs, np.ones(4)
    if ftype == "tri3":
        r, s = _TRI_R, _TRI_S
        H = np.stack([1.0 - r - s, r, s], axis=1)
        Hr = np.broadcast_to([-1.0, 1.0, 0.0], (3, 3)).copy()
        Hs = np.broadcast_to([-1.0, 0.0, 1.0], (3, 3)).copy()
        return H, Hr, Hs, np.full(3, 1.0 / 6.0)
    raise ValueError(f"unsupported facet type {ftype!r} for a surface load (tri3, quad4)")


def _skew(v: np.ndarray) -> np.ndarray:
    """[v]× (..., 3, 3): [v]× b = v × b (FEBio's mat3da)."""
    z = np.zeros(v.shape[:-1])
    x, y, w = v[..., 0], v[..., 1], v[..., 2]
    return np.stack([np.stack([z, -w, y], -1), np.stack([w, z, -x], -1), np.stack([-y, x, z], -1)], -2)


@dataclass
class SurfaceLoad:
    """One surface load on facets of one type: conn (nf, nen) 0-based nodes."""

    name: str
    kind: str                    # "pressure" | "traction" | "force"
    ftype: str                   # "tri3" | "quad4"
    conn: np.ndarray
    value: np.ndarray            # pressure: (1,) p; traction: (3,) t0; force: (3,) F
    scale: float = 1.0           # traction/force: the scale parameter
    lc: int | None = None        # load curve of the pressure or of the scale
    linear: bool = False
    symmetric: bool = True
    expr: object = None          # pressure: a mathexpr.Expression of X, Y, Z, t (p = expr × lc), else None
    where: str = ""              # deck:line of the load (for an error while evaluating expr)

    def __post_init__(self):
        self.rule = facet_rule(self.ftype)

    def point_pressure(self, X: np.ndarray, curve, t: float) -> np.ndarray:
        """The math pressure at every integration point, (nf, ngp): expr(X, Y, Z of the point's reference
        position, t) × lc(t). A division by zero or an invalid value is a FebError naming the deck line."""
        from .fe_model import FebError
        from .mathexpr import MathError

        Xq = np.einsum("qa,fai->fqi", self.rule[0], X[self.conn])
        try:
            p = self.expr(X=Xq[..., 0], Y=Xq[..., 1], Z=Xq[..., 2], t=np.float64(t))
        except MathError as exc:
            raise FebError(f"{self.where}: <pressure>: {exc} (at t = {t:g})") from None
        p = np.broadcast_to(np.asarray(p, dtype=float), Xq.shape[:2])
        return p if self.lc is None else p * curve(self.lc, t)

    def magnitude(self, curve, t: float) -> float:
        """p, or the scale of a traction/force, at time t."""
        base = float(self.value[0]) if self.kind == "pressure" else float(self.scale)
        return base if self.lc is None else base * curve(self.lc, t)

    def forces(self, X: np.ndarray, x: np.ndarray, curve, t: float, want_K: bool):
        """(f (nf, nen, 3) external nodal forces, K (nf, nen, 3, nen, 3) FEBio's stiffness or None)."""
        H, Hr, Hs, w = self.rule
        mag = self.magnitude(curve, t) if self.expr is None else self.point_pressure(X, curve, t)[..., None]
        ref = self.linear or self.kind == "force"
        xe = (X if ref else x)[self.conn]
        xr = np.einsum("qa,fai->fqi", Hr, xe)
        xs = np.einsum("qa,fai->fqi", Hs, xe)
        n = np.cross(xr, xs)
        if self.kind == "pressure":
            t_q = -mag * n
        elif self.kind == "traction":
            t_q = mag * self.value[None, None, :] * np.linalg.norm(n, axis=-1)[..., None]
        else:
            t_q = (mag * self.traction(X))[None, None, :] * np.linalg.norm(n, axis=-1)[..., None]
        f = np.einsum("q,qa,fqi->fai", w, H, t_q)
        if not want_K or self.kind != "pressure" or self.linear:
            return f, None
        xe = x[self.conn]    # the stiffness is always on the current facet
        xr = np.einsum("qa,fai->fqi", Hr, xe)
        xs = np.einsum("qa,fai->fqi", Hs, xe)
        P = -mag if self.expr is None else -mag[:, :, 0, None, None, None]    # per point: (nf, ngp, 1, 1, 1)
        if self.symmetric:
            cr = H[:, None, :] * Hs[:, :, None] - H[:, :, None] * Hs[:, None, :]   # (q, a, b): N_b Gs_a − N_a Gs_b
            cs = H[:, None, :] * Hr[:, :, None] - H[:, :, None] * Hr[:, None, :]
            v = 0.5 * P * (np.einsum("qab,fqi->fqabi", cr, xr) - np.einsum("qab,fqi->fqabi", cs, xs))
        else:
            v = P * H[None, :, :, None, None] * (np.einsum("qb,fqi->fqbi", Hr, xs)[:, :, None]
                                                 - np.einsum("qb,fqi->fqbi", Hs, xr)[:, :, None])
        K = np.einsum("q,fqabij->faibj", w, _skew(v))
        return f, K

    def traction(self, X: np.ndarray) -> np.ndarray:
        """force: the uniform traction F / (reference area of the surface)."""
        if not hasattr(self, "_t"):
            H, Hr, Hs, w = self.rule
            xe = X[self.conn]
            n = np.cross(np.einsum("qa,fai->fqi", Hr, xe), np.einsum("qa,fai->fqi", Hs, xe))
            self._t = self.value / float(np.einsum("q,fq->", w, np.linalg.norm(n, axis=-1)))
        return self._t
