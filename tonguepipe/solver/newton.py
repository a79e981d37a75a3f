"""One time step of FEBio's nonlinear solution strategy (docs/design/febio-reference.md §3): BFGS (Matthies-Strang) or full
Newton, FEBio's line search, its convergence tests and its counters.

Vectors live on the free equations only (np.flatnonzero(free.ravel()) order). FEBio also numbers the
prescribed dofs, but their rows are identity rows with zero right-hand side, so they never change a norm
or an update: leaving them out changes nothing.

Per step (FEBio's PrepStep / QNInit / Quasin):
* the prescribed increment Δu_p = value(t_new) − u_p(old) is held back; the stiffness reform at the
  start of the step (state = the old one) also gives F_d = −K_fp·Δu_p;
* R0 = f_ext(t_new) − f_int(u_old) + F_d; every later evaluation has the prescribed dofs at their new
  values (FEBio's Update enforces the BCs in full, whatever the line-search step);
* iteration k: Δu = K̂⁻¹R0, line search s, U += sΔu, R1; tests; otherwise BFGS update or reform;
  R0 = R1.
Counters follow FEBio: every residual evaluation is one RHS evaluation (an evaluation that hits a
negative Jacobian is not counted: FEBio throws before it assembles); every factorisation is one
reformation; ``iterations`` counts completed iterations.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from .fe_model import SolverSettings
from .mechanics import Mechanics, NegativeJacobian
from .memory import InsufficientMemory
from .timing import Timings


class StepFailed(Exception):
    """The current attempt failed (FEBio: negative Jacobian, NaN, max reformations...)."""


@dataclass
class StepProblem:
    """What one time step needs: the start state, the new prescribed values, loads and activation.

    u_old (n_nodes, 3) total displacement at the start of the step; presc_new (n_presc,) the prescribed
    dof values at t_new (in np.flatnonzero(prescribed.ravel()) order); f_ext (n_nodes, 3) nodal loads at
    t_new; ascl per domain at t_new.
    """

    t: float
    u_old: np.ndarray
    presc_new: np.ndarray
    f_ext: np.ndarray
    ascl: list
    reform_now: bool = True
    steps_in_analysis_step: int = 0     # time steps already completed in this analysis step (logSolve)
    u_guess: np.ndarray | None = None      # fast strategy: start state (a predictor); FEBio starts at u_old
    final: bool = False                    # fast strategy: the last load step (extra accuracy test)
    presc_step: np.ndarray | None = None   # the prescribed increment F_d is taken along (None: presc_new −
    # u_p,old); rigid bodies give FEBio's linearised one, Δr + Δθ × (x − c) (solver/rigid.py)


@dataclass
class StepOutcome:
    converged: bool
    u: np.ndarray
    iterations: int
    rhs: int
    reforms: int
    message: str = ""


def _box(kind: str, lines: list[str]) -> str:
    """FEBio's framed WARNING/ERROR message box."""
    width = 73
    left = (width - 2 - len(kind)) // 2 - 1
    out = ["", " " + "*" * width, " *" + (" " * left + kind).ljust(width - 2) + "*"]
    for ln in lines:
        out.append(" * " + ln.ljust(width - 3) + "*")
    out.append(" " + "*" * width)
    return "\n".join(out) + "\n"


@dataclass(frozen=True)
class Departures:
    """The fast strategy's departures from FEBio's iteration (the defaults are FEBio's: none).

    Linear solve: ``raw_factor`` applies the factor as it is (a single-precision one unrefined: BFGS
    corrects it). Convergence: ``final_dtol``: in a step marked ``final``, also require
    ‖sΔu‖ ≤ final_dtol·‖u‖ (u the total displacement); ``reset_norms_on_divergence`` False keeps the step's
    first norms as the reference after a divergence (FEBio resets them to the diverged values, which can
    let a blown-up iterate pass the relative tests). Reformation: reform when the line search cuts the step
    below ``reform_below_s`` (> 0) in ``reform_after_short`` iterations in a row. Line search: halve the
    step up to ``backtrack`` times on inverted elements (FEBio: none, the attempt fails). Start:
    ``zero_force_start``: a step that starts with ‖R0‖² below min_residual is converged as it stands
    (FEBio applies its "no force acting" test only after an update; on a deck with no load, such as the rest
    posture, the update solves round-off: at 46k nodes ‖R0‖² = 5.5e-21 became 1.8e-20 after it, above
    min_residual, and ``final_dtol`` against a total displacement of round-off never passed).
    """

    raw_factor: bool = False
    final_dtol: float = 0.0
    reset_norms_on_divergence: bool = True
    reform_below_s: float = 0.0
    reform_after_short: int = 2
    backtrack: int = 0
    zero_force_start: bool = False


FEBIO = Departures()


class NewtonSolver:
    """FEBio's Quasin loop for one Mechanics (one set of free/prescribed dofs)."""

    def __init__(self, mech: Mechanics, settings: SolverSettings, linear_solver, log, *,
                 node_ids: np.ndarray, timings: Timings | None = None, departures: Departures = FEBIO):
        """``departures``: the fast strategy's knobs (FEBio's path uses none)."""
        self.reset_norms_on_divergence = departures.reset_norms_on_divergence
        self.reform_below_s = departures.reform_below_s
        self.reform_after_short = departures.reform_after_short
        self.backtrack = departures.backtrack
        self._short = 0
        self.mech = mech
        self.timings = timings if timings is not None else Timings()
        self.raw_factor = departures.raw_factor
        self.final_dtol = departures.final_dtol
        self.zero_force_start = departures.zero_force_start
        self.s = settings
        self.lin = linear_solver
        self.log = log
        self.node_ids = node_ids
        self.free_dofs = np.flatnonzero(mech.free.ravel())
        self.presc_dofs = np.flatnonzero(mech.prescribed.ravel())
        self.first_reform_done = False
        self.K_fp = None
        self._k_bad = False
        self.n_equations = len(self.free_dofs) + len(self.presc_dofs)
        # dofs that follow others (linear_constraints.Condensed): set after every update, as FEBio's Update
        self._complete = getattr(mech, "complete", None)

    # ------------------------------------------------------------------ evaluations
    def _u_with(self, x_free: np.ndarray) -> np.ndarray:
        u = self._u_template.copy()
        u.ravel()[self.free_dofs] = x_free
        if self._complete is not None:
            self._complete(u)
        return u

    def _residual(self, u: np.ndarray) -> np.ndarray:
        with self.timings("residual"):
            f = self.mech.internal_force(u, self._ascl)     # raises NegativeJacobian before counting
        self.n_rhs += 1
        return self._rhs(f)

    def _rhs(self, f: np.ndarray) -> np.ndarray:
        """R = f_ext − f on the free dofs; with ``logSolve`` from the second time step of an analysis step
        on, FEBio's (Aggarwal's) log transform R_i ← f_i ln(e_i/f_i) where the external force e_i and the
        internal force f_i (surface loads counted as external) have the same sign and both exceed 1e-8
        (FESolidSolver2::Residual)."""
        R = (self._fext - f).ravel()[self.free_dofs]
        if not self._log_residual:
            return R
        fs = getattr(self.mech, "surface_force", None)
        fint = (f if fs is None else f + fs).ravel()[self.free_dofs]
        Fi = -fint                      # FEBio's m_Fint: the residual after the internal forces only
        tol = 1e-8
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = (Fi - R) / Fi
            use = (np.abs(R - Fi) > tol) & (np.abs(Fi) > tol) & (ratio > 0)
            return np.where(use, -Fi * np.log(np.where(use, ratio, 1.0)), R)

    def _reform(self, u: np.ndarray, *, want_force: bool = False):
        if self.n_ref >= self.s.max_refs:
            raise StepFailed("Max nr of reformations reached.")
        self.log.write(f"Reforming stiffness matrix: reformation #{self.n_ref + 1}\n\n")
        with self.timings("stiffness"):
            if hasattr(self.mech, "force_and_stiffness"):
                f, K_ff, K_fp = self.mech.force_and_stiffness(u, self._ascl)
            else:
                K_ff, K_fp = self.mech.stiffness(u, self._ascl)
                f = None
        if not self.first_reform_done:
            self.log.write("===== reforming stiffness matrix:\n"
                           f"\tNr of equations ........................... : {self.n_equations}\n"
                           f"\tNr of nonzeroes in stiffness matrix ....... : {K_ff.nnz}\n")
            self.first_reform_done = True
        # a NaN/inf matrix must not reach Pardiso (it crashes); FEBio's skyline factors it into NaN and
        # the NaN then shows in the residual or solution check: keep that behaviour
        self._k_bad = not np.all(np.isfinite(K_ff.data))
        if not self._k_bad:
            try:
                self._timed_factor(K_ff)
            except InsufficientMemory:
                raise
            except Exception as exc:   # singular matrix or backend failure: a failed attempt
                raise StepFailed(f"Linear solver failed: {exc}") from None
        self.K_fp = K_fp
        self._short = 0
        self.n_ref += 1
        self.n_ref_total_attempt += 1
        self.V: list[np.ndarray] = []
        self.W: list[np.ndarray] = []
        return f

    def _timed_factor(self, K_ff) -> None:
        """lin.factor(K), its seconds split into the symbolic analysis and the numeric factorisation."""
        stats = getattr(self.lin, "stats", None)
        a0 = stats.analyse_s if stats is not None else 0.0
        t0 = time.perf_counter()
        try:
            self.lin.factor(K_ff)
        finally:
            da = (stats.analyse_s - a0) if stats is not None else 0.0
            if da:
                self.timings.add("analyse", da)
            self.timings.add("factor", time.perf_counter() - t0 - da)

    # ------------------------------------------------------------------ BFGS
    def _solve(self, R: np.ndarray) -> np.ndarray:
        if self._k_bad:
            return np.full_like(R, np.nan)
        tmp = R.copy()
        for v, w in zip(reversed(self.V), reversed(self.W), strict=False):
            tmp += (w @ tmp) * v
        try:
            with self.timings("solve"):
                apply = self.lin.precondition if self.raw_factor else self.lin.solve
                x = np.asarray(apply(tmp), dtype=float).ravel()
        except Exception:   # the linear solver refuses non-finite output: FEBio's NaN-in-solution case
            return np.full_like(R, np.nan)
        for v, w in zip(self.V, self.W, strict=False):
            x += (v @ x) * w
        return x

    def _bfgs_update(self, s: float, du: np.ndarray, R0: np.ndarray, R1: np.ndarray) -> bool:
        d = s * du
        g = R0 - R1
        h = s * R0
        dg = d @ g
        dh = d @ h
        if dg == 0.0 or dh == 0.0:
            return False
        c = math.sqrt(abs(dg / dh))
        if c > self.s.cmax:
            return False
        self.V.append(-c * h - g)
        self.W.append(d / dg)
        return True

    # ------------------------------------------------------------------ line search
    def _line_search(self, x0: np.ndarray, du: np.ndarray, R0: np.ndarray):
        """FEBio's line search from the free state x0 along du. Returns (s, R1, x_new)."""
        s = 1.0
        lstol, lsmin, nmax = self.s.lstol, self.s.lsmin, self.s.lsiter
        if lstol <= 0:
            return self._eval(x0, du, 1.0)
        r0 = du @ R0
        rmin = abs(r0)
        smin = s
        n = 0
        while True:
            s, R1, x = self._eval(x0, du, s)
            if s < lsmin:
                # NIKE3D's rule, as FEBio: take half a step and hope for the best
                return self._eval(x0, du, 0.5)
            r1 = du @ R1
            if n == 0 or abs(r1) < rmin:
                smin = s
                rmin = abs(r1)
            r = 0.0 if abs(r1) < 1e-17 else abs(r1 / r0)   # FELineSearch::DoLineSearch (FEBio 4.11)
            if r > lstol:
                a = r0 / r1
                A = 1.0 + a * (s - 1.0)
                B = a * s * s
                D = B * B - 4.0 * A * B
                if D >= 0:
                    s = (B + math.sqrt(D)) / (2.0 * A)
                    if s < 0:
                        s = (B - math.sqrt(D)) / (2.0 * A)
                    if s < 0:
                        s = 0.0
                else:
                    s = 0.5 * B / A
                n += 1
            if not (r > lstol and n < nmax):
                break
        if n >= nmax:
            s, R1, x = self._eval(x0, du, smin)
        return s, R1, x

    def _eval(self, x0: np.ndarray, du: np.ndarray, s: float):
        """(s, R(x0 + s·du), x0 + s·du); with ``backtrack`` (fast strategy) s is halved while the
        state inverts elements (FEBio fails the attempt at once)."""
        for _ in range(self.backtrack):
            x = x0 + s * du
            try:
                return s, self._residual(self._u_with(x)), x
            except NegativeJacobian:
                s *= 0.5
        x = x0 + s * du
        return s, self._residual(self._u_with(x)), x

    # ------------------------------------------------------------------ the step
    def solve_step(self, p: StepProblem) -> StepOutcome:
        """Solve one time step; never raises for a failed attempt (returns converged=False)."""
        self.n_rhs = 0
        self.n_ref = 0
        self.n_ref_total_attempt = 0
        self.n_iter = 0
        self._naug = 0
        # FEBio zeroes the BFGS update count at every step (FENewtonSolver::Quasin), reformed or not
        self.V = []
        self.W = []
        self._short = 0
        self._short_rule = self.reform_below_s > 0     # fast strategy: reform on short line searches
        self._ascl = p.ascl
        self._fext = p.f_ext
        self._log_residual = bool(self.s.log_solve and p.steps_in_analysis_step > 0)
        u_old = p.u_old
        try:
            return self._quasin(p, u_old)
        except NegativeJacobian as exc:
            n = getattr(exc, "n_elements", None)
            msg = "Negative jacobian detected." if not n or n == 1 else f"{n} negative jacobians detected."
            self.log.write(_box("ERROR", [msg]))
            return self._failed(u_old, msg)
        except StepFailed as exc:
            self.log.write(_box("ERROR", str(exc).split("\n")))
            return self._failed(u_old, str(exc))
        except FloatingPointError as exc:
            self.log.write(_box("ERROR", [str(exc)]))
            return self._failed(u_old, str(exc))

    def _failed(self, u_old, msg) -> StepOutcome:
        return StepOutcome(False, u_old, self.n_iter, self.n_rhs, self.n_ref_total_attempt, msg)

    def _nan_message(self, R: np.ndarray, what: str) -> str:
        i = int(np.flatnonzero(~np.isfinite(R))[0])
        dof = int(self.free_dofs[i])
        node, comp = divmod(dof, 3)
        return (f"NAN detected in {what} vector at index {i}.\n"
                f"Node id = {int(self.node_ids[node])}, dof = {comp} ('{'xyz'[comp]}')")

    def _start_residual(self, p: StepProblem, u_start: np.ndarray, f: np.ndarray) -> np.ndarray:
        """R0 = f_ext − f_int(u_start) − K_fp·(u_p,new − u_p,start) on the free equations (FEBio's F_d)."""
        R0 = self._rhs(f)
        if len(self.presc_dofs):
            step = p.presc_new - u_start.ravel()[self.presc_dofs]
            if p.presc_step is not None and u_start is p.u_old:
                step = p.presc_step
            R0 = R0 - self.K_fp @ step
        return R0

    def _guess_residual(self, p: StepProblem) -> np.ndarray | None:
        try:
            with self.timings("residual"):
                f = self.mech.internal_force(p.u_guess, self._ascl)
        except NegativeJacobian:
            return None
        self.n_rhs += 1
        return self._start_residual(p, p.u_guess, f)

    def _febio_start(self, p: StepProblem, u_old, x_old):
        """FEBio's QNInit: reform at the start state (gives F_d), then the initial residual."""
        if p.reform_now or self.s.max_ups == 0 or self.K_fp is None:
            f = self._reform(u_old)
            if f is None:
                with self.timings("residual"):
                    f = self.mech.internal_force(u_old, self._ascl)
        else:
            with self.timings("residual"):
                f = self.mech.internal_force(u_old, self._ascl)
        self.n_rhs += 1
        return x_old.copy(), self._start_residual(p, u_old, f), None

    def _guess_start(self, p: StepProblem, u_old, x_old):
        """The fast strategy's start: the guess or u_old, whichever is closer to equilibrium in K's energy
        norm (R·K̂⁻¹R estimates (u − u*)ᵀK(u − u*); a residual norm alone misjudges a guess whose error sits
        in stiff, near-incompressible modes). A reform happens at u_old, a converged state: tangents of
        states away from equilibrium (an extrapolated guess) made BFGS diverge on fi02 and the bar deck.
        Only a guess given from outside with no factor yet (``SolveOptions.u0``, e.g. a neighbouring run's
        answer) is reformed at."""
        x_guess = p.u_guess.ravel()[self.free_dofs].copy()
        if self.K_fp is None:
            try:
                f = self._reform(p.u_guess)
            except NegativeJacobian:
                self.log.write("FAST STRATEGY: start guess rejected (it inverts elements)\n")
                return self._febio_start(p, u_old, x_old)
            self.n_rhs += 1
            return x_guess, self._start_residual(p, p.u_guess, f), None
        x0, R_old, _ = self._febio_start(p, u_old, x_old)
        R_guess = self._guess_residual(p)
        du_old = self._solve(R_old)
        if R_guess is None:
            self.log.write("FAST STRATEGY: predictor rejected (it inverts elements)\n")
            return x0, R_old, du_old
        du_guess = self._solve(R_guess)
        if abs(float(du_guess @ R_guess)) < abs(float(du_old @ R_old)):
            return x_guess, R_guess, du_guess
        self.log.write("FAST STRATEGY: predictor rejected (farther from equilibrium)\n")
        return x0, R_old, du_old

    def _quasin(self, p: StepProblem, u_old: np.ndarray) -> StepOutcome:
        s_ = self.s
        presc = self.presc_dofs
        # the state used by every evaluation after the first update: prescribed dofs at their new value
        self._u_template = u_old.copy()
        self._u_template.ravel()[presc] = p.presc_new
        x_old = u_old.ravel()[self.free_dofs]

        if p.u_guess is None:
            x0, R0, du_first = self._febio_start(p, u_old, x_old)
        else:                           # fast strategy: a predicted start, taken when it is closer
            x0, R0, du_first = self._guess_start(p, u_old, x_old)
        U = x0 - x_old        # the step's increment so far (zero on FEBio's path)
        x = x0
        if self.zero_force_start and float(R0 @ R0) < s_.min_residual:
            self.log.write(_box("WARNING", ["No force acting on the system."]))
            self.log.write("\nconvergence summary\n")
            return StepOutcome(True, self._u_with(x), self.n_iter, self.n_rhs, self.n_ref_total_attempt)
        final_dtol2 = self.final_dtol ** 2 if p.final else 0.0
        normRi = normEi = normEm = normUi = 0.0
        while True:
            self.log.write(f" {self.n_iter + 1}\n")
            if not np.all(np.isfinite(R0)):
                raise StepFailed(self._nan_message(R0, "residual"))
            du = self._solve(R0) if du_first is None else du_first
            du_first = None
            if not np.all(np.isfinite(du)):
                raise StepFailed(self._nan_message(du, "solution"))
            s, R1, x = self._line_search(x, du, R0)
            U += s * du
            normR1 = float(R1 @ R1)
            normu = float(du @ du) * s * s
            normU = float(U @ U)
            normE1 = s * abs(float(du @ R1))
            if math.isnan(normR1):
                raise StepFailed(self._nan_message(R1, "residual"))
            if self.n_iter == 0:
                normRi = abs(float(R0 @ R0))
                normEi = abs(float(du @ R0))
                normEm = normEi
                normUi = float(du @ du)
            conv = True
            if s_.rtol > 0 and normR1 > s_.rtol * normRi:
                conv = False
            if s_.dtol > 0 and normu > (s_.dtol * s_.dtol) * normU:
                conv = False
            if s_.etol > 0 and normE1 > s_.etol * normEi:
                conv = False
            if s_.lstol > 0 and s < s_.lsmin:
                conv = False
            if s_.diverge_reform and normE1 > normEm:
                conv = False
            if final_dtol2 > 0 and normu > final_dtol2 * float(x @ x):
                conv = False
            self._print_status(p.t, s, normRi, normR1, normEi, normE1, normUi, normU, normu)
            if s_.max_residual > 0 and normR1 >= s_.max_residual:
                raise StepFailed("Max residual exceeded.")
            if not conv and normR1 < s_.min_residual:
                self.log.write(_box("WARNING", ["No force acting on the system."]))
                conv = True
            if not conv:
                force = False
                if s_.lstol > 0 and s < s_.lsmin:
                    self.log.write(_box("WARNING", ["Zero linestep size. Stiffness matrix will now be "
                                                    "reformed"]))
                    force = True
                elif s_.diverge_reform and normE1 > normEm:
                    self.log.write(_box("WARNING", ["Problem is diverging. Stiffness matrix will now "
                                                    "be reformed"]))
                    normEm = normE1
                    if self.reset_norms_on_divergence:     # FEBio; the fast strategy keeps the step's
                        normEi = normE1
                        normRi = normR1
                    force = True
                self._short = self._short + 1 if 0 < s < self.reform_below_s else 0
                if not force and self._short >= self.reform_after_short and self._short_rule:
                    self.log.write("FAST STRATEGY: short line-search steps: reforming\n")
                    force = True
                    self._short_rule = False    # once per load step: reforms far from equilibrium
                    # can be worse than the start's factor (overdriven decks thrash otherwise)
                self._qn_update(force, s, du, R0, R1, x)
                R0 = R1
            elif self._augments():
                conv, R0 = self._augment(x, R0)
            self.n_iter += 1
            if conv:
                break
        self.log.write("\nconvergence summary\n")
        return StepOutcome(True, self._u_with(x), self.n_iter, self.n_rhs, self.n_ref_total_attempt)

    def _augments(self) -> bool:
        contacts = getattr(self.mech, "contacts", None)
        return ((contacts is not None and contacts.augmented)
                or any(c.augmented for c in getattr(self.mech, "constraint_sets", ()))
                or (hasattr(self.mech, "augmented") and self.mech.augmented()))

    def _augment(self, x: np.ndarray, R0: np.ndarray):
        """FEBio's DoAugmentations after a converged iteration: (converged, the residual to go on with).
        Not converged: the residual is evaluated again with the new multipliers (an RHS evaluation), the
        reformation counter of max_refs restarts, the quasi-Newton updates are kept; full Newton reforms."""
        self.log.write(f"\n........................ augmentation # {self._naug + 1}\n")
        conv, text = True, ""
        contacts = getattr(self.mech, "contacts", None)
        if contacts is not None:          # FESolver::Augment: the contact interfaces, then the constraints
            conv, text = contacts.augment(self._naug, self.mech.X + self._u_with(x))
        for c in getattr(self.mech, "constraint_sets", ()):
            ok, lines = c.augment(self._naug, self._u_with(x))
            conv, text = ok and conv, text + lines
        if hasattr(self.mech, "augment_domains"):    # then the domains (the three-field pressure)
            ok, lines = self.mech.augment_domains(self._naug, self._u_with(x))
            conv, text = ok and conv, text + lines
        self.log.write(text)
        self._naug += 1
        self.n_ref = 0
        if conv:
            return True, R0
        R = self._residual(self._u_with(x))
        self._pre_solve_update()
        if self.s.max_ups == 0:
            self._reform(self._u_with(x))
        return False, R

    def _pre_solve_update(self) -> None:
        """FEBio's FENewtonStrategy::PreSolveUpdate after an augmentation (BFGS: nothing)."""

    def _qn_update(self, force: bool, s, du, R0, R1, x) -> None:
        reform = force or self.s.max_ups == 0
        if not reform and len(self.V) >= self.s.max_ups - 1:
            self.log.write(_box("WARNING", ["Max nr of iterations reached.",
                                            "Stiffness matrix will now be reformed."]))
            reform = True
        if not reform and not self._bfgs_update(s, du, R0, R1):
            self.log.write(_box("WARNING", ["The BFGS update has failed.",
                                            "Stiffness matrix will now be reformed."]))
            reform = True
        if reform:
            self._reform(self._u_with(x))

    def _print_status(self, t, s, normRi, normR1, normEi, normE1, normUi, normU, normu) -> None:
        s_ = self.s
        self.log.write(
            f" Nonlinear solution status: time= {t:g}\n"
            f"\tstiffness updates             = {len(self.V)}\n"
            f"\tright hand side evaluations   = {self.n_rhs}\n"
            f"\tstiffness matrix reformations = {self.n_ref}\n"
            f"\tstep from line search         = {s:f}\n"
            "\tconvergence norms :     INITIAL         CURRENT         REQUIRED\n"
            f"\t   residual         {normRi:15.6e} {normR1:15.6e} {s_.rtol * normRi:15.6e} \n"
            f"\t   energy           {normEi:15.6e} {normE1:15.6e} {s_.etol * normEi:15.6e} \n"
            f"\t   displacement     {normUi:15.6e} {normu:15.6e} "
            f"{s_.dtol * s_.dtol * normU:15.6e} \n")
