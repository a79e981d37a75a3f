"""The fast strategy (``strategy="fast"``): the deck's answer at the final time with few factorisations.

FEBio's path (``newton.py``) refactors K at every time step and whenever BFGS runs out of updates: on the
46k-node deck that is 17 numeric factorisations of 12–16 s each, 80 % of the run. Here, instead:

* **large load steps**: each analysis step is first tried in one load step (up to its must points); a
  step that fails is cut in half and retried from the last converged state (``max_cuts`` times), a step that
  converges lets the next one double;
* **a predictor**: the next step starts from the linear extrapolation of the last two converged states;
* **Newton–Krylov**: every iteration assembles the current tangent K and solves K Δu = R inexactly with
  flexible GMRES (``fgmres``), preconditioned by the factorisation of an *earlier* K. The factor is
  renewed only when the Krylov iterations get expensive (``refactor_after``) or fail (``krylov_max``), so
  one factorisation serves several iterations and load steps. The forcing term (the Krylov tolerance)
  follows Eisenstat–Walker: loose far from the solution, tight near it;
* **single-precision factors** (``single``, iparm[27]): half the flops and half the memory of a
  double-precision factor; the Krylov iteration works in double, so the precision of the factor only
  changes the number of Krylov iterations, not the answer;
* FEBio's line search (Bonet–Wood quadratic, ``lstol``/``lsmin``/``lsiter``), plus a halving of the step
  on a negative Jacobian (a large load step can overshoot into inverted elements).

Every load step ends with the deck's own convergence test as FEBio defines it (FEBIO.md §3e: residual
‖R1‖² ≤ rtol‖R0‖², energy |sΔu·R1| ≤ etol|Δu0·R0|, displacement ‖sΔu‖² ≤ dtol²‖U‖² with U the step's
increment, line search s ≥ lsmin, no divergence), so the last one is that test passed at the final time.
When the strategy fails (too many cuts, too many factorisations, a linear-solver failure), the caller
(:func:`tonguepipe.solver.api.solve`) reruns the deck on FEBio's path.

Counters in the log: time steps = load steps that converged; equilibrium iterations = Newton iterations;
RHS evaluations = residual evaluations; stiffness reformations = numeric factorisations (all attempts,
failed ones included: they are the cost).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .linsolve import LinearSolverError
from .mechanics import NegativeJacobian
from .newton import StepFailed, StepOutcome, StepProblem, _box
from .timestepper import Analysis, _must_points, activation, nodal_loads
from .timing import Timings

STRATEGIES = ("exact", "fast")


class FastStrategyFailed(Exception):
    """The fast strategy gave up; the FEBio path should be run instead."""


@dataclass
class FastOptions:
    """Knobs of the fast strategy (defaults measured on the 15k and 46k tongue decks, docs/solver.md)."""

    single: bool = True            # single-precision factorisation, double-precision Krylov iterations
    first_fraction: float = 1.0    # first load step as a fraction of the analysis step (up to a must point)
    grow: float = 2.0              # next load step = grow × the last converged one
    max_cuts: int = 5              # halvings of one load step before giving up
    max_iterations: int = 25       # Newton iterations per load step
    krylov_max: int = 40           # FGMRES iterations per solve before refactoring the current K
    refactor_after: int = 15       # a solve that needed more refactors K at the next iteration
    eta_max: float = 1e-2          # Krylov tolerance (relative residual), Eisenstat–Walker bounds
    eta_min: float = 1e-8
    predictor: bool = True         # linear extrapolation of the last two converged load steps
    max_factorisations: int = 40   # in the whole run, before giving up
    max_backtracks: int = 8        # step halvings on a negative Jacobian inside the line search


def fgmres(matvec, b: np.ndarray, precond, *, x0: np.ndarray | None = None, tol: float = 1e-6,
           maxiter: int = 40) -> tuple[np.ndarray, int, float]:
    """Flexible GMRES (right preconditioning, no restart): x with ‖b − A x‖ ≤ tol‖b‖.

    Returns (x, iterations, relative residual). The residual is the true (unpreconditioned) one, as the
    Arnoldi relation gives it; classical Gram–Schmidt with one reorthogonalisation (BLAS-2 friendly).
    """
    n = b.shape[0]
    x = np.zeros(n) if x0 is None else np.array(x0, dtype=float)
    nb = float(np.linalg.norm(b))
    if nb == 0.0:
        return np.zeros(n), 0, 0.0
    r = b - matvec(x) if x0 is not None else b.copy()
    beta = float(np.linalg.norm(r))
    if beta <= tol * nb:
        return x, 0, beta / nb
    V = np.empty((maxiter + 1, n))
    Z = np.empty((maxiter, n))
    H = np.zeros((maxiter + 1, maxiter))
    cs = np.zeros(maxiter)
    sn = np.zeros(maxiter)
    g = np.zeros(maxiter + 1)
    V[0] = r / beta
    g[0] = beta
    k = 0
    res = beta
    for j in range(maxiter):
        Z[j] = precond(V[j])
        w = matvec(Z[j])
        h = V[: j + 1] @ w
        w -= V[: j + 1].T @ h
        h2 = V[: j + 1] @ w            # reorthogonalise once (CGS2)
        w -= V[: j + 1].T @ h2
        h += h2
        hn = float(np.linalg.norm(w))
        H[: j + 1, j] = h
        H[j + 1, j] = hn
        for i in range(j):             # the previous Givens rotations
            a, c = H[i, j], H[i + 1, j]
            H[i, j] = cs[i] * a + sn[i] * c
            H[i + 1, j] = -sn[i] * a + cs[i] * c
        a, c = H[j, j], H[j + 1, j]
        d = math.hypot(a, c)
        cs[j], sn[j] = (1.0, 0.0) if d == 0 else (a / d, c / d)
        H[j, j] = d
        H[j + 1, j] = 0.0
        g[j + 1] = -sn[j] * g[j]
        g[j] = cs[j] * g[j]
        res = abs(g[j + 1])
        k = j + 1
        if res <= tol * nb or hn == 0.0:
            break
        V[j + 1] = w / hn
    y = np.linalg.solve(np.triu(H[:k, :k]), g[:k]) if k else np.zeros(0)
    x = x + Z[:k].T @ y
    return x, k, res / nb


class FastNewton:
    """One load step by Newton–Krylov with a reused (single-precision) factorisation.

    The interface matches :class:`tonguepipe.solver.newton.NewtonSolver` (``solve_step`` returns a
    StepOutcome and never raises for a failed attempt), plus the start guess ``u_guess``.
    """

    def __init__(self, mech, settings, linear_solver, log, *, node_ids: np.ndarray,
                 options: FastOptions, timings: Timings, budget: dict):
        self.mech = mech
        self.s = settings
        self.lin = linear_solver
        self.log = log
        self.node_ids = node_ids
        self.o = options
        self.timings = timings
        self.budget = budget                 # {"factorisations": n} shared by the whole run
        self.free_dofs = np.flatnonzero(mech.free.ravel())
        self.presc_dofs = np.flatnonzero(mech.prescribed.ravel())
        self.n_equations = len(self.free_dofs) + len(self.presc_dofs)
        self.first_reform_done = False
        self._refactor_next = True
        self.krylov_iterations = 0

    # ------------------------------------------------------------------ evaluations
    def _u_with(self, x_free: np.ndarray) -> np.ndarray:
        u = self._u_template.copy()
        u.ravel()[self.free_dofs] = x_free
        return u

    def _residual(self, u: np.ndarray) -> np.ndarray:
        with self.timings("residual"):
            f = self.mech.internal_force(u, self._ascl)
        self.n_rhs += 1
        return (self._fext - f).ravel()[self.free_dofs]

    def _assemble(self, u: np.ndarray):
        with self.timings("stiffness"):
            f, K, K_fp = self.mech.force_and_stiffness(u, self._ascl)
        if not np.all(np.isfinite(K.data)):
            raise StepFailed("NAN detected in the stiffness matrix.")
        if not self.first_reform_done:
            self.log.write("===== reforming stiffness matrix:\n"
                           f"\tNr of equations ........................... : {self.n_equations}\n"
                           f"\tNr of nonzeroes in stiffness matrix ....... : {K.nnz}\n")
            self.first_reform_done = True
        return f, K, K_fp

    def _factor(self, K) -> None:
        if self.budget["factorisations"] >= self.o.max_factorisations:
            raise FastStrategyFailed(f"more than {self.o.max_factorisations} factorisations")
        self.log.write(f"Reforming stiffness matrix: reformation #{self.n_ref + 1}\n\n")
        try:
            with self.timings("factor"):
                self.lin.factor(K)
        except LinearSolverError as exc:
            raise StepFailed(f"Linear solver failed: {exc}") from None
        self.n_ref += 1
        self.budget["factorisations"] += 1
        self._refactor_next = False

    def _linear_solve(self, K, R: np.ndarray, eta: float) -> np.ndarray:
        """Δu with ‖K Δu − R‖ ≤ eta‖R‖, preconditioned by the current factor; refactors when needed."""
        if self._refactor_next or not self.lin._factored:
            self._factor(K)
        with self.timings("krylov"):
            du, its, rel = fgmres(K.dot, R, self.lin.precondition, tol=eta, maxiter=self.o.krylov_max)
        self.krylov_iterations += its
        if rel > eta:
            self._factor(K)                 # the old factor is too far from K: factor this one
            with self.timings("krylov"):
                du, its2, rel = fgmres(K.dot, R, self.lin.precondition, x0=du, tol=eta,
                                       maxiter=self.o.krylov_max)
            self.krylov_iterations += its2
            its = its2
            if rel > max(eta, 1e-3):
                raise StepFailed(f"Krylov solve did not converge (relative residual {rel:.1e})")
        if its > self.o.refactor_after:
            self._refactor_next = True
        return du

    # ------------------------------------------------------------------ line search
    def _try(self, x0, du, s):
        """R at x0 + s·du, halving s on a negative Jacobian (max_backtracks times)."""
        for _ in range(self.o.max_backtracks + 1):
            x = x0 + s * du
            try:
                return s, self._residual(self._u_with(x)), x
            except NegativeJacobian:
                s *= 0.5
        raise StepFailed("Negative jacobian detected.")

    def _line_search(self, x0, du, R0):
        """FEBio's line search (newton.NewtonSolver._line_search) with negative-Jacobian backtracking."""
        lstol, lsmin, nmax = self.s.lstol, self.s.lsmin, self.s.lsiter
        s, R1, x = self._try(x0, du, 1.0)
        if lstol <= 0:
            return s, R1, x
        r0 = du @ R0
        rmin, smin, n = math.inf, s, 0
        while True:
            r1 = du @ R1
            if abs(r1) < rmin:
                smin, rmin = s, abs(r1)
            r = 0.0 if abs(r1) < 1e-20 else abs(r1 / r0)
            if not (r > lstol and n < nmax):
                break
            a = r0 / r1
            A = 1.0 + a * (s - 1.0)
            B = a * s * s
            D = B * B - 4.0 * A * B
            if D >= 0:
                s_new = (B + math.sqrt(D)) / (2.0 * A)
                if s_new < 0:
                    s_new = (B - math.sqrt(D)) / (2.0 * A)
                s_new = max(s_new, 0.0)
            else:
                s_new = 0.5 * B / A
            n += 1
            if s_new < lsmin:
                s_new = 0.5
                s, R1, x = self._try(x0, du, s_new)
                return s, R1, x
            s, R1, x = self._try(x0, du, min(s_new, s) if s < 1.0 else s_new)
        if n >= nmax and s != smin:
            s, R1, x = self._try(x0, du, smin)
        return s, R1, x

    # ------------------------------------------------------------------ the step
    def solve_step(self, p: StepProblem, u_guess: np.ndarray | None = None) -> StepOutcome:
        self.n_rhs = self.n_ref = self.n_iter = 0
        self._ascl = p.ascl
        self._fext = p.f_ext
        try:
            return self._newton(p, u_guess)
        except NegativeJacobian as exc:
            n = getattr(exc, "n_elements", None)
            msg = "Negative jacobian detected." if not n or n == 1 else f"{n} negative jacobians detected."
            self.log.write(_box("ERROR", [msg]))
        except (StepFailed, FloatingPointError) as exc:
            msg = str(exc)
            self.log.write(_box("ERROR", msg.split("\n")))
        self._refactor_next = True          # the next attempt starts from another state
        return StepOutcome(False, p.u_old, self.n_iter, self.n_rhs, self.n_ref, msg)

    def _newton(self, p: StepProblem, u_guess) -> StepOutcome:
        s_ = self.s
        o = self.o
        presc = self.presc_dofs
        u0 = p.u_old if u_guess is None else u_guess
        self._u_template = u0.copy()
        self._u_template.ravel()[presc] = p.presc_new
        du_p = p.presc_new - u0.ravel()[presc]
        x_old = p.u_old.ravel()[self.free_dofs].copy()
        x = u0.ravel()[self.free_dofs].copy()
        # FEBio's QNInit: K and R at the start state, F_d = −K_fp·Δu_p for the prescribed increment
        try:
            f, K, K_fp = self._assemble(u0)
        except NegativeJacobian:
            if u_guess is None:
                raise
            self.log.write("FAST STRATEGY: the predicted state inverts elements; starting from the last one\n")
            return self._newton(p, None)
        self.n_rhs += 1
        R0 = (p.f_ext - f).ravel()[self.free_dofs]
        if len(presc):
            R0 = R0 - K_fp @ du_p
        normRi = normEi = normEm = 0.0
        eta = o.eta_max
        normR_prev = None
        while True:
            self.log.write(f" {self.n_iter + 1}\n")
            if not np.all(np.isfinite(R0)):
                raise StepFailed("NAN detected in residual vector.")
            normR0 = float(np.linalg.norm(R0))
            if normR_prev is not None and normR_prev > 0:     # Eisenstat–Walker, choice 2
                eta_new = 0.9 * (normR0 / normR_prev) ** 2
                if 0.9 * eta * eta > 0.1:
                    eta_new = max(eta_new, 0.9 * eta * eta)
                eta = min(max(eta_new, o.eta_min), o.eta_max)
            du = self._linear_solve(K, R0, eta)
            if not np.all(np.isfinite(du)):
                raise StepFailed("NAN detected in solution vector.")
            s, R1, x = self._line_search(x, du, R0)
            U = x - x_old
            normR1 = float(R1 @ R1)
            normu = float(du @ du) * s * s
            normU = float(U @ U)
            normE1 = s * abs(float(du @ R1))
            if math.isnan(normR1):
                raise StepFailed("NAN detected in residual vector.")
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
            self._print_status(p.t, s, normRi, normR1, normEi, normE1, normUi, normU, normu, eta)
            if s_.max_residual > 0 and normR1 >= s_.max_residual:
                raise StepFailed("Max residual exceeded.")
            if not conv and normR1 < s_.min_residual:
                self.log.write(_box("WARNING", ["No force acting on the system."]))
                conv = True
            self.n_iter += 1
            if conv:
                break
            if self.n_iter >= o.max_iterations:
                raise StepFailed(f"No convergence in {o.max_iterations} Newton iterations.")
            if s_.diverge_reform and normE1 > normEm:
                normEm = normE1
                self._refactor_next = True
            normR_prev = normR0
            f, K, K_fp = self._assemble(self._u_with(x))
            R0 = R1
        self.log.write("\nconvergence summary\n")
        return StepOutcome(True, self._u_with(x), self.n_iter, self.n_rhs, self.n_ref)

    def _print_status(self, t, s, normRi, normR1, normEi, normE1, normUi, normU, normu, eta) -> None:
        s_ = self.s
        self.log.write(
            f" Nonlinear solution status: time= {t:g}\n"
            f"\tKrylov iterations (total)     = {self.krylov_iterations} (tolerance {eta:.1e})\n"
            f"\tright hand side evaluations   = {self.n_rhs}\n"
            f"\tstiffness matrix reformations = {self.n_ref}\n"
            f"\tstep from line search         = {s:f}\n"
            "\tconvergence norms :     INITIAL         CURRENT         REQUIRED\n"
            f"\t   residual         {normRi:15.6e} {normR1:15.6e} {s_.rtol * normRi:15.6e} \n"
            f"\t   energy           {normEi:15.6e} {normE1:15.6e} {s_.etol * normEi:15.6e} \n"
            f"\t   displacement     {normUi:15.6e} {normu:15.6e} "
            f"{s_.dtol * s_.dtol * normU:15.6e} \n")


class FastAnalysis(Analysis):
    """Analysis (timestepper.py) with the fast strategy's load stepping and Newton–Krylov steps."""

    def __init__(self, *args, options: FastOptions | None = None, u0: np.ndarray | None = None, **kw):
        super().__init__(*args, **kw)
        self.options = options or FastOptions()
        self.u0 = None if u0 is None else np.asarray(u0, dtype=float).reshape(self.model.n_nodes, 3)
        self.budget = {"factorisations": 0}
        self.krylov_iterations = 0

    def _solver_for(self, masks, step):
        key = masks.key()
        if key != self._mech_key:
            self._new_mechanics(masks)
            lin = self.make_linear_solver(step.control.solver.linear_solver,
                                          getattr(self.mech, "symmetric", True), self._node_of_eq(),
                                          single=self.options.single)
            self.solver = FastNewton(self.mech, step.control.solver, lin, self.log,
                                     node_ids=self.model.node_ids, options=self.options,
                                     timings=self.timings, budget=self.budget)
            self._mech_key = key
        else:
            self.solver.s = step.control.solver
        return self.solver

    def _run_step(self, step, masks, solver, u, t, t_end, last_written):
        model, c, o = self.model, step.control, self.options
        eps = abs(t_end) * 1e-7 if t_end != 0 else 1e-12
        stations = _must_points(model, c.time_stepper, t, t_end)
        dt = o.first_fraction * (t_end - t)
        u_prev = None
        dt_prev = 0.0
        cuts = 0
        while t_end - t > eps:
            station = next(tm for tm in stations if tm > t + eps)
            t_new = min(t + dt, station)
            if station - t_new <= eps:
                t_new = station
            self.log.write(f"\n===== beginning time step {self.steps_done + 1} : {t_new:g} =====\n\n\n")
            ascl = activation(model, t_new)
            problem = StepProblem(t=t_new, u_old=u, presc_new=masks.values(model, t_new),
                                  f_ext=nodal_loads(model, step, t_new), ascl=ascl)
            guess = None
            if o.predictor and u_prev is not None and dt_prev > 0:
                guess = u + (u - u_prev) * ((t_new - t) / dt_prev)
            elif self.u0 is not None and self.steps_done == 0:
                guess = self.u0
            out = solver.solve_step(problem, guess)
            self.krylov_iterations = solver.krylov_iterations
            self._add(out)
            if out.converged:
                self.log.write(f"\n------- converged at time : {t_new:g}\n\n")
                u_prev, u = u, out.u
                dt_prev = t_new - t
                t = t_new
                self.steps_done += 1
                cuts = 0
                final = not (t_end - t > eps)
                at_must = any(abs(t - tm) <= eps for tm in stations)
                if self._record_now(c, final, at_must):
                    self._write_record(t, u, ascl)
                    last_written = self.steps_done
                dt = dt_prev * o.grow
                continue
            self.log.write(f"\n\n------- failed to converge at time : {t_new:g}\n\n")
            cuts += 1
            if cuts > o.max_cuts:
                raise FastStrategyFailed(f"load step at t = {t_new:g} failed {cuts} times ({out.message})")
            dt = 0.5 * (t_new - t)
            self.log.write(f"\nFAST STRATEGY: cutting the load step, dt = {dt:g}\n\n")
        return True, u, t, last_written, ""
