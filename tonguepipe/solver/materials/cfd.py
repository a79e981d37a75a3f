"""FEBio's continuous fibre distributions: ``continuous fiber distribution`` (FEContinuousFiberDistribution) and
``continuous fiber distribution uncoupled`` (FEContinuousFiberDistributionUC), with their fibre densities
(FEBioMech/FEFiberDensityDistribution.cpp) and integration schemes (FEFiberIntegration*.cpp).

At each material point the law sums its ``fibers`` law over the scheme's directions N (local coordinates),
each fibre along n0 = Q N (Q: the parent's axes times the law's own ``mat_axis``), weighted by the scheme's
weight w and the ``distribution``'s density R(N), and divides by the integrated density
IFD = Σ R w of the scheme's undeformed rule (1 where that is 0):

    σ = Σ R w σ_f(n0) / IFD,   𝕔 = Σ R w 𝕔_f(n0) / IFD,   W = Σ R w W_f(n0) / IFD

(the uncoupled law sums the fibres' deviatoric σ̃, 𝕔̃). The fibre laws are those of ``fibres.py`` (FEBio's
FEFiberMaterial twins of the FEElasticFiber* classes), given their direction through ``Points.n0``.

Schemes: ``fibers-2d-trapezoidal`` (nth directions in the local x-y plane), ``fibers-3d-geodesic`` and
``fibers-3d-fei`` (fixed rules on the sphere, tables of ``fibre_rules.json.gz``), ``fibers-3d-gauss`` and
``fibers-3d-gkt`` (Gauss / Gauss-Kronrod in ξ = cos φ times trapezoidal in θ over the part of the sphere in
tension, in the eigenvector frame of C, C̃ for an uncoupled law: their directions move with the deformation, so
their tangent is FEBio's, not the linearisation). As FEBio, the density of those two is evaluated at the frame's
direction N and the fibre placed at Q N, although N is already global; the undeformed rule of IFD is the
identity frame. The eigenvectors come from FEBio's own solvers (``febio_eigen.py``).
"""

from __future__ import annotations

import gzip
import json
import math
from functools import lru_cache
from importlib import resources

import numpy as np

from .base import Law, Points
from .febio_eigen import jacobi, tred2_tql2
from .fibres import febio_Fa
from .tensors import dev, deviatoric_tangent

PI = 4 * math.atan(1.0)
#: FEFiberIntegrationTriangle's resolution enum ("  20", ..., " 1796": the number of points)
FEI_RESOLUTIONS = (20, 34, 60, 74, 196, 210, 396, 410, 596, 610, 796, 810, 996, 1010, 1196, 1210, 1396, 1410,
                   1596, 1610, 1796)
#: points of the fibre laws evaluated at once (a chunk of material points times the scheme's directions)
CHUNK = 16384


@lru_cache(maxsize=1)
def rules() -> dict:
    """The quadrature tables (make_fibre_rules.py wrote them from FEBio's headers)."""
    raw = resources.files(__package__).joinpath("fibre_rules.json.gz").read_bytes()
    return json.loads(gzip.decompress(raw))


# --- fibre densities R(N) ---------------------------------------------------------------------------

def density(law: Law, dnode, N: np.ndarray, mp: Points) -> np.ndarray:
    """R at directions N (n, M, 3) of the n points (FEFiberDensityDistribution::FiberDensity)."""
    t = dnode.type
    x, y, z = N[..., 0], N[..., 1], N[..., 2]

    def p(name):
        return law.field(name, mp, node=dnode)[:, None]

    if t in ("spherical", "circular"):
        return np.ones(N.shape[:-1])
    if t == "ellipsoidal":
        a = law.field("spa", mp, node=dnode)
        return 1.0 / np.sqrt((x / a[:, 0:1]) ** 2 + (y / a[:, 1:2]) ** 2 + (z / a[:, 2:3]) ** 2)
    if t == "elliptical":
        return 1.0 / np.sqrt((x / p("spa1")) ** 2 + (y / p("spa2")) ** 2)
    if t in ("von-Mises-3d", "von-Mises-2d"):
        return np.exp(p("b") * (2 * (x * x) - 1))
    if t == "von-Mises-3d-two-axisym":
        b, c = p("b"), p("cosg")
        cphi = x
        sphi = np.sqrt(1 - cphi * cphi)
        sing = np.sqrt(1 - c * c)
        cp = cphi * c - sphi * sing
        cm = cphi * c + sphi * sing
        return np.exp(b * (2 * (cp * cp) - 1)) + np.exp(b * (2 * (cm * cm) - 1))
    if t == "structure-tensor":     # n·(SPD n), mat3ds × vec3d in FEBio's order
        xx, yy, zz, xy, yz, xz = (law.field("spd", mp, node=dnode)[:, k:k + 1] for k in range(6))
        return x * (xx * x + xy * y + xz * z) + y * (xy * x + yy * y + yz * z) + z * (xz * x + yz * y + zz * z)
    raise ValueError(f"{dnode.where}: no fibre density {t!r}")


# --- integration schemes: directions and weights --------------------------------------------------------

class Scheme:
    """A scheme's directions N (n, M, 3) and weights w (n, M) at n points; ``valid`` (n,) False where FEBio's
    iterator has no point (Gauss rules with no fibre in tension)."""

    moving = False      # True: the directions follow C (the Gauss rules)

    def __init__(self, node):
        self.node = node

    def fixed(self) -> tuple[np.ndarray, np.ndarray]:
        raise NotImplementedError

    def at(self, C: np.ndarray | None, n: int):
        N, w = self.fixed()
        return (np.broadcast_to(N, (n,) + N.shape), np.broadcast_to(w, (n,) + w.shape), np.ones(n, bool))


def _p(node, name):
    """A scheme's parameter as the deck gives it, else FEBio's default (materials/registry.py)."""
    from .registry import info

    v = node.params.get(name)
    return info(node.type, node.category).params[name].default if v is None else v[0]


class Trapezoidal(Scheme):
    """fibers-2d-trapezoidal: θ_i = i π/nth in the local x-y plane, w = 2π/nth (the fibres at θ + π)."""

    def __init__(self, node):
        super().__init__(node)
        nth = int(_p(node, "nth"))
        dth = PI / nth
        th = [i * dth for i in range(nth)]
        self._N = np.array([[math.cos(t), math.sin(t), 0.0] for t in th])
        self._w = np.full(nth, dth * 2.0)

    def fixed(self):
        return self._N, self._w


class SphereTable(Scheme):
    """fibers-3d-geodesic (resolution low/high) and fibers-3d-fei (resolution 20 … 1796 points): a table of
    (θ, φ, area), N = (cos θ sin φ, sin θ sin φ, cos φ), w = area."""

    def __init__(self, node):
        super().__init__(node)
        res = str(_p(node, "resolution")).strip()
        if node.type == "fibers-3d-geodesic":
            key = {"low": "low", "0": "low", "high": "high", "1": "high"}.get(res.lower())
            table = rules()["geodesic"].get(key) if key else None
            if table is None:
                raise ValueError(f"{node.where}: fibers-3d-geodesic resolution must be low or high, got {res!r}")
        else:
            table = rules()["triangle"].get(str(self._fei_points(node, res)))
        th, ph, area = table
        self._N = np.array([[math.cos(t) * math.sin(p), math.sin(t) * math.sin(p), math.cos(p)]
                            for t, p in zip(th, ph, strict=True)])
        self._w = np.array(area, float)

    @staticmethod
    def _fei_points(node, res: str) -> int:
        """FEBio's reading: the enum's entries carry leading spaces ("  20", …, " 1796"), so a deck's number is
        read as a number, and FEFiberIntegrationTriangle::Init takes one above 21 as the point count and 0 … 20 as
        the index into the enum: ``<resolution>20</resolution>`` is the 1796-point rule, 60 the 60-point one."""
        if res.isdigit() and int(res) > 21 and int(res) in FEI_RESOLUTIONS:
            return int(res)
        if res.isdigit() and int(res) < len(FEI_RESOLUTIONS):
            return FEI_RESOLUTIONS[int(res)]
        raise ValueError(f"{node.where}: fibers-3d-fei resolution must be one of "
                         f"{', '.join(map(str, FEI_RESOLUTIONS))}, got {res!r}")

    def fixed(self):
        return self._N, self._w


class GaussRule(Scheme):
    """fibers-3d-gauss (FEFiberIntegrationGauss: Jacobi eigenvectors, tension where λ_C > 1 + 1e-9, nph ≤ 10)
    and fibers-3d-gkt (FEFiberIntegrationGaussKronrod: eigen2 of E = (C − I)/2, tension where λ_E > 0 and
    machine epsilon, nph 7, 11, …, 27). nth trapezoidal steps in θ over 2π, nph points in ξ = cos φ over the part
    of the upper half sphere in tension (×2 for the lower half)."""

    moving = True

    def __init__(self, node):
        super().__init__(node)
        self.kronrod = node.type == "fibers-3d-gkt"
        nph = int(_p(node, "nph"))
        self.nth = int(_p(node, "nth"))
        table = rules()["gauss-kronrod" if self.kronrod else "gauss"].get(str(nph))
        if table is None:
            allowed = "7, 11, 15, 19, 23, or 27" if self.kronrod else "1 to 10"
            raise ValueError(f"{node.where}: {node.type} nph must be {allowed}, got {nph}")
        if self.nth < 1:
            raise ValueError(f"{node.where}: {node.type} nth must be > 0, got {self.nth}")
        self.gp, self.gw = np.array(table[0]), np.array(table[1])
        dth = 2 * PI / self.nth
        self.dth = dth
        th = [i * dth for i in range(self.nth)]
        self.cth = np.array([math.cos(t) for t in th])[:, None]
        self.sth = np.array([math.sin(t) for t in th])[:, None]

    def _frame(self, C):
        """(case, eigenvalues, eigenvectors) as FEBio's iterator sets them up; case -1: no point."""
        xx, yy, zz, xy, yz, xz = C[0, 0], C[1, 1], C[2, 2], C[0, 1], C[1, 2], C[0, 2]
        if self.kronrod:
            eps = np.finfo(float).eps
            l, v = tred2_tql2((xx - 1) * 0.5, (yy - 1) * 0.5, (zz - 1) * 0.5, xy * 0.5, yz * 0.5, xz * 0.5)
            if l[2] <= 0:
                return -1, l, v
            case = 0 if l[0] >= 0 else (1 if l[1] <= eps else 2)
        else:
            eps = 1e-9
            l, v = jacobi(xx, yy, zz, xy, yz, xz)
            if l[0] <= 1 + eps and l[1] <= 1 + eps and l[2] <= 1 + eps:
                return -1, l, v
            swp = True
            while swp:                      # FEBio's bubble sort, smallest first
                swp = False
                for i in range(1, 3):
                    if l[i] < l[i - 1]:
                        l[i], l[i - 1] = l[i - 1], l[i]
                        v[i], v[i - 1] = v[i - 1], v[i]
                        swp = True
            case = 0 if l[0] > 1 + eps else (1 if l[1] <= 1 + eps else 2)
        if case == 2:
            l[0], l[2] = l[2], l[0]
            v[0], v[2] = v[2], v[0]
        return case, l, v

    def _rule(self, case, l, v):
        """N (nth·nph, 3) and w (nth·nph,) of one frame."""
        c2, s2 = self.cth * self.cth, self.sth * self.sth
        ones = np.ones_like(self.cth)
        with np.errstate(invalid="ignore", divide="ignore"):
            if case == 0:
                ka, kb = 0.0 * ones, ones
            elif case == 1:
                if self.kronrod:
                    nu = np.maximum(-l[0] * c2 - l[1] * s2, 0.0)
                    de = l[2] - l[0] * c2 - l[1] * s2
                    ka = np.where(de <= 0, 1.0, np.sqrt(nu) / np.sqrt(np.where(de <= 0, 1.0, de)))
                else:
                    ka = np.sqrt(1 - l[0] * c2 - l[1] * s2) / np.sqrt(l[2] - l[0] * c2 - l[1] * s2)
                kb = ones
            else:
                ka = 0.0 * ones
                if self.kronrod:
                    nu = np.maximum(l[0] * c2 + l[1] * s2, 0.0)
                    de = l[0] * c2 + l[1] * s2 - l[2]
                    kb = np.where(de <= 0, 0.0, np.sqrt(nu) / np.sqrt(np.where(de <= 0, 1.0, de)))
                else:
                    kb = np.sqrt(l[0] * c2 + l[1] * s2 - 1) / np.sqrt(l[0] * c2 + l[1] * s2 - l[2])
        dksi = (kb - ka) / 2
        sksi = (kb + ka) / 2
        ksi = sksi + dksi * self.gp[None, :]                 # (nth, nph)
        sph = np.sqrt(1.0 - ksi * ksi)
        a, b = self.cth * sph, self.sth * sph
        v0, v1, v2 = (np.asarray(x) for x in v)
        N = v0 * a[..., None] + v1 * b[..., None] + v2 * ksi[..., None]
        w = (self.gw[None, :] * self.dth * dksi) * 2.0
        return N.reshape(-1, 3), w.reshape(-1)

    def fixed(self):
        return self._rule(0, None, [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])

    def at(self, C, n):
        if C is None:
            return super().at(None, n)
        M = self.nth * len(self.gp)
        N, w, valid = np.zeros((n, M, 3)), np.zeros((n, M)), np.zeros(n, bool)
        N[..., 0] = 1.0             # a point with no fibre: any unit direction (its weights are 0; not evaluated)
        for k in range(n):
            case, l, v = self._frame(C[k])
            if case >= 0:
                N[k], w[k] = self._rule(case, l, v)
                valid[k] = True
        return N, w, valid


SCHEMES = {"fibers-2d-trapezoidal": Trapezoidal, "fibers-3d-geodesic": SphereTable, "fibers-3d-fei": SphereTable,
           "fibers-3d-gauss": GaussRule, "fibers-3d-gkt": GaussRule}


def _febio_C(F: np.ndarray, J: np.ndarray | None) -> np.ndarray:
    """C = Fᵀ F (C̃ = J^(−2/3) C when J is given) in FEBio's order of operations, per point."""
    C = np.einsum("nki,nkj->nij", F, F)
    if J is not None:
        C = C * (J ** (-2.0 / 3.0))[:, None, None]
    return C


class ContinuousFibreDistribution(Law):
    def __init__(self, node, build):
        super().__init__(node, build)
        uc = node.type == "continuous fiber distribution uncoupled"
        self.fibre = build.law(node.props["fibers"][0], "uncoupled fiber" if uc else "fiber")
        # a fibre with history (fiber-CDF) keeps ONE history per point for all directions, as FEBio's
        # FEFiberCDFMaterialPoint does: each direction integrates from it, and the converged step leaves in it
        # what the last directions left (see commit)
        self.has_state = self.fibre.has_state
        self.dnode = _with_category(node.props["distribution"][0], "distribution")
        snode = _with_category(node.props["scheme"][0], "fiber integration")
        self.scheme = SCHEMES[snode.type](snode)
        self.consistent_tangent = not self.scheme.moving

    def _ifd(self, mp):
        N, w, _ = self.scheme.at(None, mp.n)
        ifd = np.sum(density(self, self.dnode, np.asarray(N), mp) * w, axis=1)
        return np.where(ifd == 0.0, 1.0, ifd)

    def _sum(self, mp, what):
        """Σ R w f(n0) / IFD for f = the fibre's stress and tangent (``what`` = "s", "sc") or energy ("w")."""
        Q = self.local_axes(mp)
        C = None
        if self.scheme.moving:
            C = _febio_C(mp.F, mp.J if self.uncoupled else None)
        N, w, valid = self.scheme.at(C, mp.n)
        N, w = np.asarray(N), np.asarray(w)
        Rw = density(self, self.dnode, N, mp) * w
        ifd = self._ifd(mp)
        M = N.shape[1]
        n0 = febio_Fa(Q[:, None], N)                  # Q N in FEBio's order (a fibre switches on by 1 ulp)
        s = np.zeros((mp.n, 3, 3)) if what != "w" else np.zeros(mp.n)
        c = np.zeros((mp.n, 3, 3, 3, 3)) if what == "sc" else None
        # an uncoupled fibre's projection is linear: sum its fictitious parts and project once (FEBio projects
        # each direction; the same to round-off, and the projection is most of the cost)
        project = self.uncoupled and hasattr(self.fibre, "fictitious")
        evaluate = self.fibre.fictitious if project else self.fibre.stress_tangent
        step = max(1, CHUNK // max(M, 1))
        idx = np.flatnonzero(valid)
        # the fibre law sees F, J, the time and the maps of each point, repeated over the directions
        bare = mp.derive(Q=None, X0=None, Xe=None, fibre=None, F_prev=None)
        for lo in range(0, len(idx), step):
            pts = idx[lo:lo + step]
            sub = bare.take(np.repeat(pts, M))
            sub.n0 = n0[pts].reshape(-1, 3)
            if self.has_state:
                sub.state = {self.fibre: {k: np.repeat(v[pts], M) for k, v in mp.state[self.fibre].items()}}
            rw = Rw[pts][:, None, :]                  # (p, 1, M): Σ_m R w f_m as one product per point
            if what == "w":
                s[pts] = (rw @ self.fibre.energy(sub).reshape(len(pts), M, 1))[:, 0, 0]
                continue
            si, ci = evaluate(sub, what == "sc")
            s[pts] = (rw @ si.reshape(len(pts), M, 9)).reshape(-1, 3, 3)
            if c is not None:
                c[pts] = (rw @ ci.reshape(len(pts), M, 81)).reshape(-1, 3, 3, 3, 3)
        if project and what != "w":
            s, c = dev(s), (None if c is None else deviatoric_tangent(c, s))
        s = s / (ifd[:, None, None] if what != "w" else ifd)
        return s, (None if c is None else c / ifd[:, None, None, None, None])

    def stress_tangent(self, mp, want_c=True):
        return self._sum(mp, "sc" if want_c else "s")

    def energy(self, mp):
        return self._sum(mp, "w")[0]

    def children(self):
        return [self.fibre]

    # -- a fibre with history: one per point, as FEBio's ----------------------------------------------------
    def init_state_tree(self, mp):
        if self.has_state:
            self.fibre.init_state(mp)

    def commit_tree(self, mp):
        if self.has_state:
            self.commit(mp)

    def commit(self, mp):
        """FEBio's FEFiberCDFMaterialPoint after the last stress loop over the directions: each direction sets
        I_n − 1 (and d2s = 0 when I_n − 1 ≤ 0) and, when on, integrates from the committed state; what the
        loop leaves is committed: I_n − 1 of the last direction, sed and ds of the last direction on, d2s of
        the last direction on or with I_n − 1 ≤ 0 (a point without directions keeps its state)."""
        C = _febio_C(mp.F, mp.J if self.uncoupled else None) if self.scheme.moving else None
        N, _, valid = self.scheme.at(C, mp.n)
        N = np.asarray(N)
        M = N.shape[1]
        n0 = febio_Fa(self.local_axes(mp)[:, None], N)
        old = mp.state[self.fibre]
        new = {k: v.copy() for k, v in old.items()}
        idx = np.flatnonzero(valid)
        if len(idx):
            sub = mp.derive(Q=None, X0=None, Xe=None, fibre=None, F_prev=None).take(np.repeat(idx, M))
            sub.n0 = n0[idx].reshape(-1, 3)
            sub.state = {self.fibre: {k: np.repeat(v[idx], M) for k, v in old.items()}}
            _, _, In_1, on, sed, ds, d2s = self.fibre._trial(sub)
            In_1, on, sed, ds, d2s = (x.reshape(len(idx), M) for x in (In_1, on, sed, ds, d2s))
            new["In_1"][idx] = In_1[:, -1]
            for key, val, mask in (("sed", sed, on), ("ds", ds, on), ("d2s", d2s, on | (In_1 <= 0))):
                last = M - 1 - np.argmax(mask[:, ::-1], axis=1)
                new[key][idx] = np.where(mask.any(axis=1), val[np.arange(len(idx)), last], old[key][idx])
        mp.state[self.fibre] = new


def _with_category(node, category):
    import dataclasses

    return node if node.category else dataclasses.replace(node, category=category)
