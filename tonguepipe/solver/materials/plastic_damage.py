"""FEBio's ``reactive plastic damage`` (FEReactivePlasticDamage.cpp, FEReactivePlasticDamageMaterialPoint.cpp of
FEBio 4.11): reactive plasticity (plasticity.py: the same flow curves, yield criteria and yield-surface normal)
whose bonds also break.

Per point and bond family i FEBio keeps, beside plasticity's F_us⁻¹, F_vs⁻¹, K_u, K_v and the yielded flags
(``byld`` committed, ``byldt`` this step), the yielded fraction w_y,i, the damage criteria of the yielded bonds
(Ξ_y,i now and its committed maximum), the damage d_i of intact and dy_i of yielded bonds, and Ξ_e (now, and
the committed maximum) of the intact bonds.

* ElasticDeformationGradient (4.11's own return map, not plasticity's): F_e = F F_us⁻¹, K_v = Φ(σ(F_e)); no
  yield when K_v − K_y ≤ rtol K_y; else a family that starts to yield (K_v > K_u, K_u < K_y(1 + rtol)) gets
  ``byldt`` and w_y = (1 − d_i) w_i once, one that does not and never yielded loses them; then at most three
  Newton steps on λ along the normal N (U_v = sym(U_e (I − λN/|N|)) β), the third replaced by the root of the
  parabola through (0, φ0), (λ1, φ1), (λ2, φ2) nearer 0 (its vertex if no real root), stopping early when
  |Δλ| ≤ rtol |λ| or |λ| ≤ rtol²;
* UpdateSpecializedMaterialPoints (before the stress of every residual evaluation): the above, then
  Ξ_e = elastic_damage_criterion(F), Es = max(Ξ_e, Ξ_e,max); a family not yielding gets d_i = CDF_e(Es),
  damage d_i w_i; a yielding one Ξ_y,i = plastic_damage_criterion(F_p = F_vs⁻¹⁻¹) (with the total J, as FEBio
  sets only F), dy_i = CDF_y(max(Ξ_y,i, Ξ_y,max,i)), w_y,i = (1 − dy_i)(1 − d_i) w_i, damage
  (d_i + dy_i(1 − d_i)) w_i; the never-yielding fraction w_n is damaged by CDF_e(Es);
* σ = σ_base(F)(1 − Σ(w_y,i + dam_i) − dam_n) + Σ w_y,i σ_base(F F_vs,i⁻¹);
* FEBio's secant tangent as plasticity's (each perturbed stress runs ElasticDeformationGradient, not the
  damage update); a converged step commits F_us⁻¹ = F_vs⁻¹, K_u = K_v, byld |= w_y > 0, the maxima of Ξ.

CDFs are used without Dmax, as FEBio's ``cdf()`` calls are. The numba kernels (plastic_damage_jit.py) run the
same steps for the common base laws, criteria and CDFs; this module is their reference.
"""

from __future__ import annotations

import math

import numpy as np

from .base import Points
from .damage import cdf, criterion
from .plasticity import ReactivePlasticity, right_stretch_inverse

_I = np.eye(3)


class ReactivePlasticDamage(ReactivePlasticity):
    def __init__(self, node, build):
        super().__init__(node, build)
        props = node.props

        def one(name):
            got = props.get(name)
            return got[0] if got else None
        self.y_cdf, self.y_crit = one("plastic_damage"), one("plastic_damage_criterion")
        self.e_cdf, self.e_crit = one("elastic_damage"), one("elastic_damage_criterion")
        self._dmg = self._jit_damage_args() if self._jit is not None else None

    def _jit_damage_args(self):
        """(y criterion, y cdf, e criterion, e cdf, qy, qe) codes of plastic_damage_jit, or None."""
        from .plastic_damage_jit import CDFS, DAMAGE_CRITERIA
        from .registry import info

        out = []
        for crit, dist in ((self.y_crit, self.y_cdf), (self.e_crit, self.e_cdf)):
            if crit is not None and crit.type not in DAMAGE_CRITERIA or dist is not None and dist.type not in CDFS:
                return None
            if dist is not None and any(lc is not None for _, lc in dist.params.values()):
                return None
            code, names = CDFS[dist.type] if dist is not None else (0, ())
            q = {n: float(prm.default) for n, prm in info(dist.type).params.items()} if dist is not None else {}
            if dist is not None:
                q.update({n: float(v) for n, (v, _) in dist.params.items()})
            out.append((DAMAGE_CRITERIA[crit.type] if crit is not None else 0, code,
                         np.array([q[n] for n in names] + [0.0] * (3 - len(names)))))
        (yc, yd, qy), (ec, ed, qe) = out
        return yc, yd, ec, ed, qy, qe

    # -- state ------------------------------------------------------------------------------------
    def init_state(self, mp):
        N, n = mp.n, self.n
        eye = np.broadcast_to(_I, (N, n, 3, 3))
        mp.state[self] = {"Fus": eye.copy(), "Fvs": eye.copy(), "Ku": np.zeros((N, n)), "Kv": np.zeros((N, n)),
                          "wy": np.zeros((N, n)), "byld": np.zeros((N, n), dtype=bool),
                          "byldt": np.zeros((N, n), dtype=bool), "Eyt": np.zeros((N, n)),
                          "Eym": np.zeros((N, n)), "di": np.zeros((N, n + 1)), "dy": np.zeros((N, n)),
                          "d": np.zeros((N, n + 1)), "Etrial": np.zeros(N), "Emax": np.zeros(N)}

    def _committed(self, st: dict) -> dict:
        """ReactivePlasticity's, plus the damage state: the largest yield and trial energies so far."""
        new = {k: v.copy() for k, v in st.items()}
        new["Fus"] = st["Fvs"].copy()
        new["Ku"] = st["Kv"].copy()
        new["byld"] = st["byld"] | (st["wy"] > 0)
        new["Eym"] = np.maximum(st["Eym"], st["Eyt"])
        new["Emax"] = np.maximum(st["Emax"], st["Etrial"])
        return new

    # -- FEBio 4.11's ElasticDeformationGradient of this material ------------------------------------
    def _update(self, st, p, F, mp) -> None:
        rtol = self.rtol
        R = F @ right_stretch_inverse(F)
        Fsi = np.linalg.inv(F)
        for i in range(self.n):
            Ky = self.Ky[i]
            Fus = st["Fus"][p, i]
            Fe, Ue, Kv = self._trial(F, Fus, mp, p)
            st["Kv"][p, i] = Kv
            if Kv - Ky <= rtol * Ky:
                st["Fvs"][p, i] = Fus
                continue
            if Kv > st["Ku"][p, i] and st["Ku"][p, i] < Ky * (1 + rtol):
                if not st["byldt"][p, i]:
                    st["byldt"][p, i] = True
                    st["wy"][p, i] = (1.0 - st["di"][p, i]) * self.fw[i]
            elif not st["byld"][p, i]:
                st["byldt"][p, i] = False
                st["wy"][p, i] = 0.0
            Fv = self._return_map_411(Fe, Ue, R, Fus, Ky, mp, p)
            st["Kv"][p, i] = self._criterion(self._sb(Fv, mp, p))
            st["Fvs"][p, i] = Fsi @ Fv

    def _return_map_411(self, Fe, Ue, R, Fus, Ky, mp, p):
        rtol = self.rtol
        conv = False
        it = 0
        lam = 0.0
        Fv, Nv, Nvmag, beta, ImN = self._return_start(Fe, mp)
        phi0 = phi1 = phi2 = lam1 = lam2 = c = 0.0
        while not conv:
            it += 1
            phi = self._criterion(self._sb(Fv, mp, p)) - Ky
            if it == 1:
                phi0 = phi
                c = phi0
            elif it == 2:
                phi1, lam1 = phi, lam
            elif it == 3:
                phi2, lam2 = phi, lam
            dlam = self._multiplier_step(phi, Ue, Nv, Nvmag, ImN, beta)
            lam += dlam
            if it == 3:
                d = lam1 * lam2 * (lam1 - lam2)
                if d == 0:
                    lam = 0.0 if lam1 * lam2 == 0 else lam2
                else:
                    a = (lam2 * (phi1 - phi0) - lam1 * (phi2 - phi0)) / d
                    b = ((phi2 - phi0) * lam1 * lam1 - (phi1 - phi0) * lam2 * lam2) / d
                    d = b * b - 4 * a * c
                    if d >= 0:
                        if a != 0:
                            r1 = (-b + math.sqrt(d)) / (2 * a)
                            r2 = (-b - math.sqrt(d)) / (2 * a)
                            lam = r1 if abs(r1) < abs(r2) else r2
                        elif b != 0:
                            lam = -c / b
                        else:
                            lam = 0.0
                    elif a != 0:
                        lam = -b / (2 * a)
                    else:
                        lam = 0.0
                conv = True
            ImN, beta, Fv = self._viscous(Nv, lam, Nvmag, Fus, Ue, R, beta)
            if abs(dlam) <= rtol * abs(lam):
                conv = True
            if abs(lam) <= rtol * rtol:
                conv = True
        return Fv

    # -- FEBio's UpdateSpecializedMaterialPoints: the damage of intact and yielded bonds ----------------
    def _damage_update(self, st, p, F, mp) -> None:
        self._update(st, p, F, mp)
        n = self.n
        J = np.array([np.linalg.det(F)])
        if self.e_crit is not None:
            st["Etrial"][p] = criterion(self.e_crit.type, self.base, Points(F[None], t=mp.t, dt=mp.dt))[0]
        Es = max(st["Etrial"][p], st["Emax"][p])
        de = float(cdf(self.e_cdf, np.array([Es]))[0]) if self.e_cdf is not None else 0.0
        for i in range(n):
            if not st["byldt"][p, i]:
                st["di"][p, i] = de
                st["d"][p, i] = de * self.fw[i]
            else:
                Fp = np.linalg.inv(st["Fvs"][p, i])
                if self.y_crit is not None:
                    st["Eyt"][p, i] = criterion(self.y_crit.type, self.base,
                                                Points(Fp[None], J=J, t=mp.t, dt=mp.dt))[0]
                Ey = max(st["Eyt"][p, i], st["Eym"][p, i])
                dy = float(cdf(self.y_cdf, np.array([Ey]))[0]) if self.y_cdf is not None else 0.0
                st["dy"][p, i] = dy
                di = st["di"][p, i]
                st["wy"][p, i] = (1.0 - dy) * (1.0 - di) * self.fw[i]
                st["d"][p, i] = (di + dy * (1.0 - di)) * self.fw[i]
        st["di"][p, n] = de
        st["d"][p, n] = de * self.fw[n]

    # -- stress ----------------------------------------------------------------------------------
    def _stress(self, st, p, F, mp):
        self._update(st, p, F, mp)
        wy = st["wy"][p]
        intact = 1.0 - (float(np.sum(wy)) + float(np.sum(st["d"][p, :self.n]))) - st["d"][p, self.n]
        s = self._sb(F, mp, p) * intact
        for i in range(self.n):
            s = s + self._sb(F @ st["Fvs"][p, i], mp, p) * wy[i]
        return s

    def _run(self, st, mp, want_c, *, reference=False):
        """σ and the secant tangents of the points, updating the point state st (numba, or this module's
        reference code with ``reference``)."""
        if self._dmg is not None and not reference:
            from . import plastic_damage_jit

            kind, p1, p2 = self._jit
            s, c = plastic_damage_jit.points(
                st["Fus"], st["Fvs"], st["Ku"], st["Kv"], st["wy"], st["byld"], st["byldt"], st["di"], st["Eyt"],
                st["Eym"], st["dy"], st["d"], st["Etrial"], st["Emax"], np.ascontiguousarray(mp.F, dtype=float),
                self.Ky, self.fw, self.rtol, self.isochoric, kind, p1, p2,
                0 if self.crit.type == "DC von Mises stress" else 1, self.dpf_beta, *self._dmg, want_c)
            return s, (c if want_c else None)
        return self._reference(st, mp, want_c)

    def _point_stress(self, st, p, F, mp):
        """ReactivePlasticity's, after the point's damage update (FEBio's UpdateSpecializedMaterialPoints)."""
        self._damage_update(st, p, F, mp)
        return self._stress(st, p, F, mp)
