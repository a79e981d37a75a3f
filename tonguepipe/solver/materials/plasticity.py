"""FEBio's ``reactive plasticity`` (FEReactivePlasticity.cpp, FEReactivePlasticityMaterialPoint.cpp,
FEPlasticFlowCurve.cpp, the yield criteria of FEDamageCriterion.cpp), step for step as FEBio 4.11 runs it.

Bond families i = 0..n−1 of the flow curve yield at K_y,i with mass fractions w_i (``PFC paper``: n = nf
families between Y0 and Ymax with bias r, w0 and the never-yielding fraction we; ``PFC user``: the points of
a ``plastic_response`` curve, K_y = E_y ε with E_y the first point's slope). Per point and family FEBio
keeps F_us⁻¹ (committed), F_vs⁻¹ (this update), K_u, K_v, the yielded fraction w_i and whether the family
ever yielded. At every stress evaluation (ElasticDeformationGradient):

* F_e = F F_us⁻¹; K_v = Φ(σ_base(F_e)) (``DC von Mises stress`` or ``DC Deshpande-Fleck``); with
  Φ − K_y ≤ rtol K_y the family stays elastic (F_vs⁻¹ = F_us⁻¹);
* else w_i becomes the family's fraction when K_v > K_u and K_u < K_y(1 + rtol), and FEBio's return map
  finds λ on the yield surface along the normal N of FEBio's YieldSurfaceNormal (Newton steps with a
  parabola fit every third iterate, at most 20), U_v = sym(U_e (I − λN/|N|)) β (β the isochoric factor),
  F_v = R U_v, F_vs⁻¹ = F⁻¹ F_v;
* a family that never yielded and now has K_v < K_y/(1 + rtol) gets w_i = 0 again.

σ = σ_base(F) (1 − Σw) + Σ_(w_i > 0) w_i σ_base(F F_vs,i⁻¹). The tangent is FEBio's secant tangent
(``secant_tangent``, FESolidMaterial::SecantTangent): forward differences (ε = 1e-9) of the 2nd Piola
stress at U(E + ΔE) — each of those seven stress evaluations updates the point as one of FEBio's does —
pushed forward; FEBio's element keeps the upper triangle of the resulting non-symmetric matrix
(``febio_upper_ke``). A converged step commits F_us⁻¹ = F_vs⁻¹, K_u = K_v and the yielded flags.

The point state is kept from one evaluation to the next within a step attempt (``mp.attempt``), as FEBio's
material points are: w_i set at one iterate stays for the next.
"""

from __future__ import annotations

import math

import numpy as np

from .base import HistoryLaw, trial_state
from .tensors import I4, IxI, dyad, odot

_I = np.eye(3)
_FD = ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))


def _eig(C):
    l2, v = np.linalg.eigh(C)
    return l2, v


def right_stretch(F):
    l2, v = _eig(F.T @ F)
    return (v * np.sqrt(l2)) @ v.T


def right_stretch_inverse(F):
    l2, v = _eig(F.T @ F)
    return (v / np.sqrt(l2)) @ v.T


def _sym(A):
    return 0.5 * (A + A.T)


def _vms(s):
    return math.sqrt(((s[0, 0] - s[1, 1]) ** 2 + (s[1, 1] - s[2, 2]) ** 2 + (s[2, 2] - s[0, 0]) ** 2
                      + 6 * (s[0, 1] ** 2 + s[1, 2] ** 2 + s[0, 2] ** 2)) / 2)


def _dev(s):
    return s - np.trace(s) / 3.0 * _I


def flow_curve(node):
    """(K_y (n,), w (n+1,)) of a flow curve node (FEBio's InitFlowCurve, in IEEE arithmetic: w0 = 1 with
    several families gives the later ones K_y = inf, as FEBio's division by zero does)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return _flow_curve(node)


def _flow_curve(node):
    p = {k: np.float64(v) if isinstance(v, float) else v for k, (v, _) in node.params.items()}
    if node.type == "PFC paper":
        n = int(p.get("nf", 1))
        wmin, we = np.float64(p.get("w0", 1.0)), np.float64(p.get("we", 0.0))
        Ymin, Ymax, r = np.float64(p.get("Y0", 0.0)), np.float64(p.get("Ymax", 0.0)), np.float64(p.get("r", 0.9))
        wmax = 1 - we
        if wmax < wmin:
            raise ValueError("PFC paper: w0 + we = 1 must be satisfied" if n == 1
                             else "PFC paper: w0 + we < 1 must be satisfied")
        Ky = [np.float64(0.0)] * n
        w = [np.float64(0.0)] * (n + 1)
        Kp = [np.float64(0.0)] * n
        if n == 1:
            Ky[0], w[0] = Ymin, wmin
        elif r == 1:
            w[0] = wmin
            Kp[0] = Ymin
            Ky[0] = Kp[0]
            sw = w[0]
            for i in range(1, n):
                w[i] = (wmax - wmin) / (n - 1)
                Kp[i] = Ymin + (Ymax - Ymin) * i / (n - 1)
                Ky[i] = Ky[i - 1] + (Kp[i] - Kp[i - 1]) / (1 - sw)
                sw += w[i]
        else:
            c = (1 - r) / (1 - r ** (n - 1))
            w[0] = wmin
            w[1] = c * (wmax - wmin)
            Kp[0] = Ymin
            Kp[1] = Kp[0] + c * (Ymax - Ymin)
            sw = w[0]
            Ky[0] = Kp[0]
            Ky[1] = Ky[0] + (Kp[1] - Kp[0]) / (1 - sw)
            sw += w[1]
            for i in range(2, n):
                w[i] = w[i - 1] * r
                Kp[i] = Kp[i - 1] + (Kp[i - 1] - Kp[i - 2]) * r
                Ky[i] = Ky[i - 1] + (Kp[i] - Kp[i - 1]) / (1 - sw)
                sw += w[i]
        w[n] = we
        return np.array(Ky), np.array(w)
    if node.type == "PFC user":
        (fn,) = node.props["plastic_response"]
        if fn.type != "point":
            raise ValueError(f"{fn.where}: unsupported plastic_response type {fn.type!r} (point)")
        pts = [tuple(q) for q in fn.params["points"][0]]
        n = len(pts)
        Ky = [0.0] * n
        w = [0.0] * (n + 1)
        Kp = [0.0] * n
        pts = [(np.float64(x), np.float64(y)) for x, y in pts]
        Ey = pts[0][1] / pts[0][0]
        for i, (x, y) in enumerate(pts):
            Kp[i] = y
            Ky[i] = Ey * x
        if n == 1:
            w[0], w[1] = 1.0, 0.0
        else:
            sw = 0.0
            for i in range(n - 1):
                w[i] = 1 - (Kp[i + 1] - Kp[i]) / (Ky[i + 1] - Ky[i]) - sw
                sw += w[i]
            w[n - 1] = 1 - sw
            w[n] = 0.0
        return np.array(Ky), np.array(w)
    raise ValueError(f"unsupported flow curve {node.type!r} (PFC paper, PFC user)")


class ReactivePlasticity(HistoryLaw):
    febio_upper_ke = True        # FEBio's element keeps the upper triangle of the secant stiffness

    def __init__(self, node, build):
        super().__init__(node, build)
        if self.base.uncoupled or self.base.has_state or any(c.has_state for c in self.base.walk()):
            raise ValueError("the elastic material of reactive plasticity must be a coupled elastic law "
                             "without history")
        self.crit = node.props["yield_criterion"][0]
        if self.crit.type not in ("DC von Mises stress", "DC Deshpande-Fleck"):
            raise ValueError(f"unsupported yield_criterion {self.crit.type!r} (DC von Mises stress, "
                             f"DC Deshpande-Fleck)")
        self.dpf_beta = float(self.crit.params.get("beta", (0.0, None))[0])
        self.Ky, self.fw = flow_curve(node.props["flow_curve"][0])
        self.n = len(self.Ky)
        self.isochoric = bool(node.params.get("isochoric", (True, None))[0])
        self.rtol = self.param("rtol", 1e-4)
        self._fast = self._fast_base()
        self._jit = self._jit_args()
        if not bool(node.params.get("secant_tangent", (True, None))[0]):
            raise ValueError("reactive plasticity with secant_tangent 0 is not supported")

    def children(self):
        return [self.base]

    # -- the base law at one point -------------------------------------------------------------
    def _fast_base(self):
        """σ(F) and (σ, 𝕔)(F) at one point of the base law with constant parameters: the same formulas
        as its numpy law without the stack machinery (the return map calls them thousands of times)."""
        node = self.base.node
        if any(lc is not None for _, lc in node.params.values()):
            return None
        E, v = float(self.base.param("E")), float(self.base.param("v"))
        if node.type == "neo-Hookean":
            from .neo_hookean import lame

            mu, lam = lame(E, v)

            def s_nh(F):
                J = np.linalg.det(F)
                return (mu / J) * (F @ F.T - _I) + (lam * math.log(J) / J) * _I

            def c_nh(F):
                J = np.linalg.det(F)
                lnJ = math.log(J)
                return s_nh(F), (lam / J) * IxI + (2.0 * (mu - lam * lnJ) / J) * I4
            return s_nh, c_nh
        if node.type == "isotropic elastic":
            from .isotropic_elastic import _lame

            lam, mu = _lame(E, v)

            def s_ie(F):
                Ji = 1.0 / np.linalg.det(F)
                B = F @ F.T
                return B * (Ji * (lam * (0.5 * (np.trace(B) - 3.0)) - mu)) + (B @ B) * (Ji * mu)

            def c_ie(F):
                Ji = 1.0 / np.linalg.det(F)
                B = F @ F.T
                return s_ie(F), (Ji * lam) * dyad(B, B) + (Ji * 2.0 * mu) * odot(B, B)
            return s_ie, c_ie
        if node.type == "natural neo-Hookean":
            from .natural_neo_hookean import NaturalNeoHookean, _moduli

            k, mu = _moduli(E, v)

            def s_nn(F, parts=False):
                J = np.linalg.det(F)
                l2, vec = np.linalg.eigh(F @ F.T)
                h = (vec * (np.log(l2) / 2)) @ vec.T
                K1 = np.trace(h)
                hdev = h - (K1 / 3) * _I
                K2 = math.sqrt(float(np.sum(hdev * hdev)))
                Phi = hdev / K2 if K2 != 0 else np.zeros((3, 3))
                sig = (_I * (k * K1) + Phi * (2 * mu * K2)) / J
                return (sig, l2, vec, J) if parts else sig

            def c_nn(F):
                sig, l2, vec, J = s_nn(F, parts=True)
                return sig, NaturalNeoHookean._tangent(l2[None], vec[None], np.array([J]), k, mu)[0]
            return s_nn, c_nn
        return None

    def _jit_args(self):
        """(kind, p1, p2) of the numba kernels (plasticity_jit) for the base law, or None."""
        node = self.base.node
        if self._fast is None or node.params.get("density", (1.0, None))[1] is not None:
            return None
        E, v = float(self.base.param("E")), float(self.base.param("v"))
        if node.type == "neo-Hookean":
            from .neo_hookean import lame

            return (0,) + lame(E, v)
        if node.type == "isotropic elastic":
            from .isotropic_elastic import _lame

            return (1,) + _lame(E, v)
        from .natural_neo_hookean import _moduli

        return (2,) + _moduli(E, v)

    def _sb(self, F, mp, p):
        if self._fast is not None:
            return self._fast[0](F)
        from .base import Points

        return self.base.stress_tangent(Points(F[None], t=mp.t, dt=mp.dt), False)[0][0]

    def _cb(self, F, mp):
        if self._fast is not None:
            return self._fast[1](F)
        from .base import Points

        s, c = self.base.stress_tangent(Points(F[None], t=mp.t, dt=mp.dt), True)
        return s[0], c[0]

    def _criterion(self, s):
        se = _vms(s)
        if self.crit.type == "DC von Mises stress":
            return se
        b = self.dpf_beta
        sm = np.trace(s) / 3
        return math.sqrt((se * se + (3 * b * sm) ** 2) / (1 + b * b))

    def _criterion_tangent(self, s):
        se = _vms(s)
        if self.crit.type == "DC von Mises stress":
            return _dev(s) * (1.5 / se) if se > np.finfo(float).eps else _I.copy()
        b = self.dpf_beta
        sm = np.trace(s) / 3
        return (_dev(s) / 2 + _I * (b * b * sm)) * (3 / (math.sqrt(se * se + (3 * b * sm) ** 2)
                                                         * math.sqrt(1 + b * b)))

    def _normal(self, F, mp):
        """FEBio's YieldSurfaceNormal at F."""
        s, c = self._cb(F, mp)
        dPhi = self._criterion_tangent(s)
        dPs = dPhi @ s
        M = dPs * 2 - np.trace(dPs) * _I + np.einsum("ijkl,kl->ij", c, dPhi)
        Ui = right_stretch_inverse(F)
        R = F @ Ui
        return _sym(R.T @ M @ R @ Ui)

    # -- state ------------------------------------------------------------------------------------
    def init_state(self, mp):
        N, n = mp.n, self.n
        mp.state[self] = {"Fus": np.broadcast_to(_I, (N, n, 3, 3)).copy(),
                          "Fvs": np.broadcast_to(_I, (N, n, 3, 3)).copy(),
                          "Ku": np.zeros((N, n)), "Kv": np.zeros((N, n)), "w": np.zeros((N, n)),
                          "byld": np.zeros((N, n), dtype=bool)}

    def _work(self, mp):
        """The point state of this step attempt (copied from the committed one at the attempt's start)."""
        return trial_state(self, mp, lambda: {k: v.copy() for k, v in mp.state[self].items()})

    def commit(self, mp):
        """The converged state becomes the committed one: this attempt's trial state (solved now if the
        attempt never evaluated the points), turned by :meth:`_committed`."""
        key = (self, "trial")
        got = mp.state.get(key)
        if got is None or got[0] != mp.attempt:
            st = self._work(mp)
            self._run(st, mp, False)
        else:
            st = got[1]
        mp.state[self] = self._committed(st)
        mp.state.pop(key, None)

    def _committed(self, st: dict) -> dict:
        """The committed state after a converged step with trial state ``st``: the last converged yield
        state (Fvs, Kv) becomes the one the next step starts from (Fus, Ku)."""
        return {"Fus": st["Fvs"].copy(), "Fvs": st["Fvs"].copy(), "Ku": st["Kv"].copy(),
                "Kv": st["Kv"].copy(), "w": st["w"].copy(), "byld": st["byld"] | (st["w"] > 0)}

    # -- FEBio's ElasticDeformationGradient at one point ----------------------------------------------
    def _update(self, st, p, F, mp) -> None:
        rtol = self.rtol
        Fs = F
        R = F @ right_stretch_inverse(F)
        for i in range(self.n):
            Ky = self.Ky[i]
            Fus = st["Fus"][p, i]
            Fe, Ue, Kv = self._trial(Fs, Fus, mp, p)
            st["Kv"][p, i] = Kv
            phi = Kv - Ky
            if phi <= rtol * Ky:
                st["Fvs"][p, i] = Fus
                continue
            if Kv > st["Ku"][p, i] and st["Ku"][p, i] < Ky * (1 + rtol):
                st["w"][p, i] = self.fw[i]
            Fv = self._return_map(Fe, Ue, R, Fus, Ky, mp, p, st, i)
            st["Fvs"][p, i] = np.linalg.inv(Fs) @ Fv
        for i in range(self.n):
            if st["w"][p, i] > 0 and not st["byld"][p, i] and st["Kv"][p, i] < self.Ky[i] / (1 + rtol):
                st["w"][p, i] = 0.0

    # -- the steps both return maps share (FEBio's FEReactivePlasticity and FEReactivePlasticDamage) ------
    def _return_start(self, Fe, mp):
        """The return map's state at λ = 0: F_v = F_e, the yield-surface normal N_v there (its direction
        for every λ) and |N_v|, β = 1 and I − λ N̂ = I."""
        Nv = self._normal(Fe, mp)
        return Fe, Nv, math.sqrt(float(np.sum(Nv * Nv))), 1.0, _I.copy()

    def _trial(self, F, Fu, mp, p):
        """A family's elastic trial at F from its last yield state F_u: F_e = F·F_u, U_e and the criterion K."""
        Fe = F @ Fu
        return Fe, right_stretch(Fe), self._criterion(self._sb(Fe, mp, p))

    def _multiplier_step(self, phi, Ue, Nv, Nvmag, ImN, beta):
        """The Newton correction dλ of the return map's multiplier at φ (FEBio's dU and its trace)."""
        dU = -Ue @ Nv * (beta / Nvmag)
        if self.isochoric:
            dU = dU + Ue @ ImN * (np.trace(np.linalg.inv(ImN) @ Nv / Nvmag) * beta / 3.0)
        return -phi / np.trace(Nv @ dU.T)

    def _viscous(self, Nv, lam, Nvmag, Fus, Ue, R, beta):
        """(I − λ N_v/|N_v|, β, F_v = R·sym(U_e·(I − λ N̂))·β) for a multiplier λ; β is recomputed (volume
        preserving) when isochoric, else kept."""
        ImN = _I - Nv * (lam / Nvmag)
        if self.isochoric:
            beta = np.linalg.det(Fus @ ImN) ** (-1.0 / 3.0)
        return ImN, beta, R @ (_sym(Ue @ ImN) * beta)

    def _return_map(self, Fe, Ue, R, Fus, Ky, mp, p, st, i):
        rtol = self.rtol
        conv = done = False
        maxit, it_n = 20, 0
        lam = 0.0
        Fv, Nv, Nvmag, beta, ImN = self._return_start(Fe, mp)
        phi0 = phi1 = phi2 = lam0 = lam1 = lam2 = 0.0
        a = b = c = 0.0
        mroot = False
        lroot = 0.0
        phi = 0.0
        while not done:
            phi = self._criterion(self._sb(Fv, mp, p)) - Ky
            it = it_n % 3
            if it == 0:
                phi0, lam0 = phi, lam
            elif it == 1:
                phi1, lam1 = phi, lam
            else:
                phi2, lam2 = phi, lam
            lam += self._multiplier_step(phi, Ue, Nv, Nvmag, ImN, beta)
            if it == 2:
                d = (lam0 - lam1) * (lam0 - lam2) * (lam1 - lam2)
                if d == 0:
                    if lam0 == lam1:
                        lam = lam1
                    elif lam1 == lam2:
                        lam = lam2
                    else:
                        lam = lam2
                else:
                    a = (lam2 * (phi1 - phi0) + lam1 * (phi0 - phi2) + lam0 * (phi2 - phi1)) / d
                    b = (lam2 ** 2 * (phi0 - phi1) + lam0 ** 2 * (phi1 - phi2) + lam1 ** 2 * (phi2 - phi0)) / d
                    c = (lam0 * lam2 * (lam2 - lam0) * phi1 + lam1 ** 2 * (lam2 * phi0 - lam0 * phi2)
                         + lam1 * (phi2 * lam0 ** 2 - phi0 * lam2 ** 2)) / d
                    d = b * b - 4 * a * c
                    if d >= 0:
                        if a != 0:
                            lam1 = (-b + math.sqrt(d)) / (2 * a)
                            lam2 = (-b - math.sqrt(d)) / (2 * a)
                            if lam1 * lam2 < 0:
                                lam = max(lam1, lam2)
                            else:
                                mroot = True
                                lam = lam1 if abs(lam1) < abs(lam2) else lam2
                                lroot = lam1 if abs(lam1) >= abs(lam2) else lam2
                        elif b != 0:
                            lam = -c / b
                        else:
                            lam = 0.0
                    elif a != 0:
                        sx = lam0 + lam1 + lam2
                        sy = phi0 + phi1 + phi2
                        sx2 = lam0 ** 2 + lam1 ** 2 + lam2 ** 2
                        sxy = lam0 * phi0 + lam1 * phi1 + lam2 * phi2
                        slope = (3 * sxy - sx * sy) / (3 * sx2 - sx ** 2)
                        intercept = (sy - slope * sx) / 3
                        lam = -intercept / slope
                        if lam < 0:
                            lam = -b / (2 * a)
                    else:
                        lam = -c / b if abs(b) > 0 else 0.0
                phi = a * lam ** 2 + b * lam + c
                if abs(phi) < rtol:
                    conv = done = True
            ImN, beta, Fv = self._viscous(Nv, lam, Nvmag, Fus, Ue, R, beta)
            if abs(phi) <= rtol:
                conv = done = True
            it_n += 1
            if it_n > maxit:
                done = True
            if done and not conv and mroot:
                done = mroot = False
                lam = lroot
                ImN, beta, Fv = self._viscous(Nv, lam, Nvmag, Fus, Ue, R, beta)
        st["Kv"][p, i] = phi + Ky
        return Fv

    # -- stress and FEBio's secant tangent --------------------------------------------------------------
    def _stress(self, st, p, F, mp):
        self._update(st, p, F, mp)
        w = st["w"][p]
        s = self._sb(F, mp, p) * (1 - w.sum())
        for i in range(self.n):
            if w[i] > 0:
                s = s + self._sb(F @ st["Fvs"][p, i], mp, p) * w[i]
        return s

    def _pk2(self, st, p, E, mp):
        l2, v = _eig(_I + E * 2)
        lam = np.sqrt(l2)
        U = (v * lam) @ v.T
        J = lam[0] * lam[1] * lam[2]
        s = self._stress(st, p, U, mp)
        Ui = (v / lam) @ v.T
        return _sym(Ui @ s @ Ui) * J

    def _secant(self, st, p, F, mp):
        J = np.linalg.det(F)
        E = 0.5 * (F.T @ F - _I)
        S = self._pk2(st, p, E, mp)
        eps = 1e-9
        C = np.zeros((3, 3, 3, 3))
        for k, l in _FD:
            dE = np.zeros((3, 3))
            dE[k, l] += eps / 2
            dE[l, k] += eps / 2
            dS = (self._pk2(st, p, E + dE, mp) - S) / eps
            C[:, :, k, l] = dS
            C[:, :, l, k] = dS
        return np.einsum("iI,jJ,kK,lL,IJKL->ijkl", F, F, F, F, C) / J

    def stress_tangent(self, mp, want_c=True):
        return self._run(self._work(mp), mp, want_c)

    def _run(self, st, mp, want_c, *, reference=False):
        """σ and the secant tangents of the points, updating the point state st (numba, or this module's
        reference code with ``reference``)."""
        if self._jit is not None and not reference:
            from . import plasticity_jit

            kind, p1, p2 = self._jit
            s, c = plasticity_jit.points(st["Fus"], st["Fvs"], st["Ku"], st["Kv"], st["w"], st["byld"],
                                         np.ascontiguousarray(mp.F, dtype=float), self.Ky, self.fw[:self.n],
                                         self.rtol, self.isochoric, kind, p1, p2,
                                         0 if self.crit.type == "DC von Mises stress" else 1, self.dpf_beta,
                                         want_c)
            return s, (c if want_c else None)
        return self._reference(st, mp, want_c)

    def _point_stress(self, st, p, F, mp):
        """σ at point p by the reference code (updating its state)."""
        return self._stress(st, p, F, mp)

    def _reference(self, st, mp, want_c):
        """σ of every point, then (with want_c) the secant tangents, by this module's reference code."""
        N = mp.n
        s = np.empty((N, 3, 3))
        for p in range(N):
            s[p] = self._point_stress(st, p, mp.F[p], mp)
        if not want_c:
            return s, None
        c = np.empty((N, 3, 3, 3, 3))
        for p in range(N):
            c[p] = self._secant(st, p, mp.F[p], mp)
        return s, c
