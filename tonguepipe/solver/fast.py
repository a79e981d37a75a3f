"""The fast strategy (``strategy="fast"``): the deck's answer at the final time with few factorisations.

FEBio's path (``newton.py``) refactors K at every time step and whenever BFGS runs out of updates: on the
46k-node deck that is 17 numeric factorisations of 12–16 s each, 80 % of the run. The fast strategy runs
the same BFGS iteration (FEBio's Matthies–Strang updates, line search and convergence tests, newton.py)
with other settings:

* **fewer, larger load steps**: each analysis step in ``steps`` equal load steps (plus its must points);
  a load step that fails is halved and retried from the last converged state (``max_cuts`` times);
* **one factorisation for many steps**: K is not reformed at the start of a step (FEBio's
  ``reform_each_time_step`` off) and BFGS may take ``max_ups`` updates before a reform;
* **single-precision factors** (iparm[27], ``single``): half the flops and half the memory; BFGS applies
  the factor as it is (no refinement): a slightly different first Hessian only, the residuals stay double;
* **a predictor**: a load step starts from the linear extrapolation of the last two converged states
  (``SolveOptions.u0`` can give the first one, e.g. a neighbouring run's answer);
* **the deck's own convergence test** (docs/design/febio-reference.md §3: energy, displacement, residual norms as FEBio defines
  them, relative to the load step) ends every load step, so the last one is that test passed at the final
  time; the last step also has to reach ``final_dtol`` (‖sΔu‖ ≤ final_dtol·‖u‖, u the total displacement),
  because a test relative to a large load step alone leaves a larger error than FEBio's small last step.

A :class:`Continuation` (``SolveOptions.start``) starts the step from another equilibrium of the same model
and ramps the activations from its levels instead of from zero: a study's family strategy solves each run
from a neighbouring solved run that way (tonguepipe.family).

When the strategy fails (too many cuts or factorisations), :func:`tonguepipe.solver.api.solve` reruns the
deck on FEBio's path. Counters in the log are the fast run's own: time steps = converged load steps,
iterations, RHS evaluations, reformations (= numeric factorisations), failed attempts included.

Tried and dropped (numbers in docs/performance.md): Newton–Krylov (FGMRES on the current tangent,
preconditioned by an earlier factor, Eisenstat–Walker forcing): FEBio's active-contraction tangent is not
the consistent one and turns indefinite, so the Krylov solves needed 30–40 iterations each and the Newton
steps tiny line-search steps (c02: 29 factorisations, 923 Krylov iterations against BFGS's 2–3
factorisations).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from .fe_model import SolverSettings
from .newton import Departures, NewtonSolver, StepProblem
from .timestepper import Analysis, _must_points, activation, nodal_loads


@dataclass
class Continuation:
    """Start the deck's (single) analysis step from another equilibrium of the same model (issue 11's
    family strategy): ``u`` (n_nodes, 3), solved with the load controllers at the values ``curves``
    ({load-controller id: value}; a controller not named keeps the deck's value at the step's start).
    The step then ramps every controller linearly from there to its value at the step's end instead of
    from the deck's start: the answer is the same equilibrium (a quasi-static hyperelastic solid has no
    load-path memory), reached over a far shorter path. Only activation (``ascl``) curves are ramped this
    way: a deck with prescribed displacements or loads is refused. ``guess(λ)`` (optional) predicts the
    state at the fraction λ of the path: the load steps' start guesses."""

    u: np.ndarray
    curves: dict
    guess: object | None = None


def continuation_problem(model) -> str:
    """Why a :class:`Continuation` cannot start this deck ("" when it can): it ramps activations only, so
    the deck must have one analysis step and no prescribed displacements or loads."""
    if len(model.steps) != 1:
        return f"the deck has {len(model.steps)} analysis steps (a continuation needs one)"
    step = model.steps[0]
    if model.prescribed or step.prescribed or model.loads or step.loads:
        return "the deck prescribes displacements or loads (a continuation ramps activations only)"
    if model.constraints or step.constraints:
        return "the deck has surface constraints (a continuation ramps activations only)"
    return ""


class FastStrategyFailed(Exception):
    """The fast strategy gave up; the FEBio path should be run instead."""


@dataclass
class FastOptions:
    """Knobs of the fast strategy (defaults measured on the DEV, 15k and 46k tongue decks: docs/solver.md)."""

    single: bool = True           # single-precision factorisation (BFGS applies it unrefined)
    steps: int = 4                # load steps per analysis step (must points add to them)
    max_ups: int = 30             # BFGS updates before a reform (FEBio's default: 10)
    max_refs: int = 30            # reformations per load step before it counts as failed
    final_dtol: float = 1e-6      # the last load step also needs ‖sΔu‖ ≤ final_dtol·‖u‖
    predictor: bool = True        # linear extrapolation of the last two converged load steps
    max_cuts: int = 4             # halvings of one load step before the strategy gives up
    max_factorisations: int = 60  # in the whole run, before the strategy gives up
    reform_below_s: float = 0.0   # > 0: reform when the line search cuts the step below this ...
    reform_after_short: int = 1   # ... in this many iterations in a row (once per load step)
    reform_each_step: bool = True   # reform at every load step's start
    backtrack: int = 8            # line-search halvings on inverted elements (FEBio: none, the attempt fails)


class FastAnalysis(Analysis):
    """Analysis (timestepper.py) with the fast strategy's settings and load stepping."""

    def __init__(self, *args, options: FastOptions | None = None, u0: np.ndarray | None = None,
                 start: Continuation | None = None, **kw):
        super().__init__(*args, **kw)
        if len(self.contacts):   # contact states change along a run: FEBio's path decides (the fallback)
            raise FastStrategyFailed("the deck has contact, which the fast strategy does not solve")
        if self.model.linear_constraints or any(st.linear_constraints for st in self.model.steps):
            raise FastStrategyFailed("the deck has linear constraints, which the fast strategy does not solve")
        self.options = options or FastOptions()
        self.u0 = None if u0 is None else np.asarray(u0, dtype=float).reshape(self.model.n_nodes, 3)
        self.start = start

    def _guess(self, t_new, t, t0, t_end, u, u_prev, dt_prev):
        """A load step's start guess: the continuation's predictor, else the linear extrapolation of the
        last two converged states, else (first step) ``u0``."""
        o = self.options
        if self.start is not None and self.start.guess is not None:
            return self.start.guess((t_new - t0) / (t_end - t0))
        if o.predictor and u_prev is not None and dt_prev > 0:
            return u + (u - u_prev) * ((t_new - t) / dt_prev)
        if self.u0 is not None and self.steps_done == 0:
            return self.u0
        return None

    def fast_settings(self, deck: SolverSettings) -> SolverSettings:
        """The deck's tolerances and line search; the fast strategy's BFGS and reformation policy."""
        o = self.options
        max_refs = max(deck.max_refs, o.max_refs)
        return replace(deck, reform_each_time_step=False, qn_method="BFGS",
                       max_ups=max(deck.max_ups, o.max_ups), max_refs=max_refs)

    def _solver_for(self, masks, step):
        key = masks.key()
        if key != self._mech_key:
            self._new_mechanics(masks)
            symmetric = getattr(self.mech, "symmetric", True)
            if self.cache is not None:
                lin = self.cache.linear_solver(symmetric, self._node_of_eq())
            else:
                lin = self.make_linear_solver(step.control.solver.linear_solver, symmetric, self._node_of_eq(),
                                              single=self.options.single)
            o = self.options
            departures = Departures(raw_factor=True, final_dtol=o.final_dtol, reset_norms_on_divergence=False,
                                    reform_below_s=o.reform_below_s, reform_after_short=o.reform_after_short,
                                    backtrack=o.backtrack, zero_force_start=True)
            self.solver = NewtonSolver(self.mech, self.fast_settings(step.control.solver), lin, self.log,
                                       node_ids=self.model.node_ids, timings=self.timings, departures=departures)
            self._mech_key = key
        else:
            self.solver.s = self.fast_settings(step.control.solver)
        self._step_loads(step)
        return self.solver

    def _run_step(self, step, masks, solver, u, t, t_end, last_written):
        model, c = self.model, step.control
        eps = abs(t_end) * 1e-7 if t_end != 0 else 1e-12
        stations = _must_points(model, c.time_stepper, t, t_end)
        last_step = step is model.steps[-1]
        if self.start is not None:
            u = np.asarray(self.start.u, dtype=float).reshape(model.n_nodes, 3).copy()
            model.ramp = (t, t_end, dict(self.start.curves))
        try:
            return self._load_steps(step, masks, solver, u, t, t_end, last_written, stations, last_step, eps)
        finally:
            model.ramp = None

    def _load_steps(self, step, masks, solver, u, t, t_end, last_written, stations, last_step, eps):
        """_run_step's loop of load steps from (u, t) to t_end."""
        model, c, o = self.model, step.control, self.options
        dt_plan = (t_end - t) / max(1, o.steps)
        dt = dt_plan
        u_prev = None
        dt_prev = 0.0
        t0 = t
        cuts = 0
        failed_before = False
        while t_end - t > eps:
            station = next(tm for tm in stations if tm > t + eps)
            t_new = min(t + dt, station)
            if station - t_new <= eps:
                t_new = station
            final = last_step and t_end - t_new <= eps
            self.log.write(f"\n===== beginning time step {self.steps_done + 1} : {t_new:g} =====\n\n\n")
            ascl = activation(model, t_new)   # on a continuation the model's ramp (set by _run_step)
            guess = self._guess(t_new, t, t0, t_end, u, u_prev, dt_prev)
            problem = StepProblem(t=t_new, u_old=u, presc_new=masks.values(model, t_new),
                                  f_ext=nodal_loads(model, step, t_new), ascl=ascl,
                                  reform_now=failed_before or o.reform_each_step,  # a failed attempt's
                                  # factor is suspect
                                  u_guess=guess, final=final)
            self.mech.set_time(t_new, t_new - t)   # the numpy laws' time (load-curved parameters, rates)
            out = solver.solve_step(problem)
            self._add(out)
            if self.totals[2] > o.max_factorisations:
                raise FastStrategyFailed(f"more than {o.max_factorisations} factorisations")
            failed_before = not out.converged
            if out.converged:
                self.mech.commit(out.u)              # history laws keep the converged load step's state
                self.log.write(f"\n------- converged at time : {t_new:g}\n\n")
                u_prev, u = u, out.u
                dt_prev = t_new - t
                t = t_new
                self.steps_done += 1
                cuts = 0
                at_must = any(abs(t - tm) <= eps for tm in stations)
                if self._record_now(c, not (t_end - t > eps), at_must):
                    self._write_record(t, u, ascl)
                    last_written = self.steps_done
                if self.plot is not None:
                    self.plot.converged(self.step_index, t, u, ascl)
                dt = min(2.0 * dt_prev, dt_plan)
                continue
            self.log.write(f"\n\n------- failed to converge at time : {t_new:g}\n\n")
            cuts += 1
            if cuts > o.max_cuts:
                raise FastStrategyFailed(f"the load step to t = {t_new:g} failed {cuts} times "
                                         f"({out.message})")
            dt = 0.5 * (t_new - t)
            u_prev = None                       # no extrapolation across a failure
            self.log.write(f"\nFAST STRATEGY: halving the load step, dt = {dt:g}\n\n")
        return True, u, t, last_written, ""
