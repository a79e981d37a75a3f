"""The analysis loop: steps, FEBio's auto time stepper (docs/design/febio-reference.md §3), retries with state restore, output.

Auto time stepper (present only when the deck has ``<time_stepper>``):
* start with dt = step_size clamped to [dtmin, dtmax]; march to t_end = t_start + time_steps·step_size;
* after a converged step of n iterations, from dt_prev (the last dt before must-point clipping) and
  σ = √(opt_iter/n): grow dt_prev + (dtmax − dt_prev)·min(0.2, σ − 1), capped at 5·dt_prev and dtmax;
  or shrink dt_prev − (dt_prev − dtmin)(1 − σ), then max(·, dtmin), min(·, dtmax); dtforce → dtmax;
* then clip to the next must point (the x values of the ``<dtmax lc>`` curve, whose value gives dtmax(t),
  and the end time);
* a failed attempt restores the start-of-step state; aggressiveness 0 cuts dt by Δ = dt_first/(max_retries+1)
  (fixed at the first retry), 1 multiplies by cutback; dtmin is not enforced on retries; after max_retries
  retries: "Max. nr of retries reached." and error termination. The retry counter resets on convergence.
Without a time stepper: fixed steps; a failed step is an error termination.

Counters: the totals add the counts of converged attempts, plus those of the last attempt when the run
ends in error (FEBio restores its counters with the state on a retry; c08c/c10 confirm).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import contact
from .bodyload import BodyLoad
from .broyden import BroydenSolver
from .discrete import build_springs
from .fe_model import FEModel, StepDef, TargetForce, TimeStepperSettings
from .linear_constraints import Condensed
from .logfile import DataRecorder, LogWriter, RunOutcome
from .mechanics import Domain, Mechanics
from .memory import release_free_heap
from .newton import NewtonSolver, StepProblem
from .prescribed import RigidDeformation
from .rigid import RigidMotion, reactions
from .surface import SurfaceLoad
from .timing import Timings

#: the quasi-Newton strategies by FEBio's qn_method name (full Newton: BFGS's solver with max_ups = 0)
QN_SOLVERS = {"BFGS": NewtonSolver, "full Newton": NewtonSolver, "Broyden": BroydenSolver}


@dataclass
class RunSummary(RunOutcome):
    """The analysis' outcome and its final state (``api.solve`` makes the SolveResult of it)."""

    time: float = 0.0
    u: np.ndarray | None = None
    last_record_written: bool = True
    record_times: list[float] = field(default_factory=list)


class _Masks:
    """Fixed / prescribed dof masks and prescribed values of one analysis step."""

    def __init__(self, model: FEModel, step: StepDef, u_start: np.ndarray, rigid_start: dict | None = None):
        n = model.n_nodes
        self.fixed = np.zeros((n, 3), bool)
        self.prescribed = np.zeros((n, 3), bool)
        for bc in model.fixed + step.fixed:
            for d in bc.dofs:
                self.fixed[bc.nodes, d] = True
        self.bcs = model.prescribed + step.prescribed
        for bc in self.bcs:
            self.prescribed[bc.nodes, bc.dof] = True
        # rigid nodes move with their body: prescribed in all three dofs (solver/rigid.py)
        self.rigid = RigidMotion(model, step, rigid_start or {})
        self.prescribed[self.rigid.nodes] = True
        self.fixed &= ~self.prescribed
        self.free = ~(self.fixed | self.prescribed)
        self.presc_dofs = np.flatnonzero(self.prescribed.ravel())
        # relative BCs add the value at step activation
        self.offset = {id(bc): (u_start[bc.nodes, bc.dof].copy() if bc.relative else 0.0)
                       for bc in self.bcs}
        self._pos = np.full(3 * n, -1, np.int64)
        self._pos[self.presc_dofs] = np.arange(len(self.presc_dofs))

    def key(self):
        return (self.fixed.tobytes(), self.prescribed.tobytes())

    def values(self, model: FEModel, t: float) -> np.ndarray:
        """(n_presc,) prescribed dof values at time t."""
        out = np.zeros(len(self.presc_dofs))
        for bc in self.bcs:
            base = (bc.scale * model.curve_value(bc.lc, t) if bc.motion is None
                    else bc.motion(model.curve_value, t)[:, bc.dof])
            v = base + self.offset[id(bc)]
            out[self._pos[3 * bc.nodes + bc.dof]] = v
        nodes, u = self.rigid.values(t)
        if len(nodes):
            out[self._pos[3 * nodes[:, None] + np.arange(3)]] = u
        return out

    def increment(self, model: FEModel, t_old: float, t: float, u_old: np.ndarray) -> np.ndarray | None:
        """The prescribed increment of a step as FEBio hands it to the free equations: the values' change,
        with the rigid nodes' linearised (solver/rigid.py); None when there are no rigid bodies."""
        if not len(self.rigid.nodes):
            return None
        out = self.values(model, t) - u_old.ravel()[self.presc_dofs]
        nodes, du = self.rigid.increment(t_old, t, u_old)
        out[self._pos[3 * nodes[:, None] + np.arange(3)]] = du
        return out


#: the loads Mechanics evaluates with the internal force (their ``forces(X, x, curve, t, want_K)``)
FOLLOWER_LOADS = (SurfaceLoad, BodyLoad)


def nodal_loads(model: FEModel, step: StepDef, t: float) -> np.ndarray:
    """(n_nodes, 3) external nodal forces at time t."""
    f = np.zeros((model.n_nodes, 3))
    for ld in model.loads + step.loads:
        if isinstance(ld, FOLLOWER_LOADS):
            continue      # evaluated with the internal force (Mechanics)
        if isinstance(ld, TargetForce):
            np.add.at(f, ld.nodes, ld.value_at(ld.scale * model.curve_value(ld.lc, t)))
            continue
        np.add.at(f, ld.nodes, ld.value * model.curve_value(ld.lc, t))
    return f


def surface_loads(model: FEModel, step: StepDef) -> list:
    """The surface and body loads active in a step (Mechanics evaluates them with the internal force)."""
    return [ld for ld in model.loads + step.loads if isinstance(ld, FOLLOWER_LOADS)]


def activation(model: FEModel, t: float) -> list[float]:
    """ascl per domain at time t: nominal ascl × lc(t) (0 for domains without active contraction)."""
    out = []
    for d in model.domains:
        md = model.materials[d.material]
        out.append(md.ascl * model.curve_value(md.ascl_lc, t) if md.active is not None else 0.0)
    return out


class Analysis:
    """Runs all steps of a model; writes the iteration history and records to the log."""

    def __init__(self, model: FEModel, domains: list[Domain], log: LogWriter, recorder: DataRecorder,
                 make_linear_solver, *, backend: str = "auto", timings: Timings | None = None, threads: int = 1):
        self.model = model
        self.threads = threads      # of the element loop (Mechanics)
        self.timings = timings if timings is not None else Timings()
        self.domains = domains
        self.log = log
        self.rec = recorder
        self.make_linear_solver = make_linear_solver
        self.backend = backend
        self.steps_done = 0
        self.totals = [0, 0, 0]     # iterations, rhs, reforms
        self.record_times: list[float] = []
        self._mech_key = None
        self.solver: NewtonSolver | None = None
        self.mech: Mechanics | None = None
        self.plot = None          # the -p output (solver.plot): told of each step start and converged state
        self.step_index = 0
        self.cache = None         # a reuse.SolverCache kept across solves (the fast strategy's studies)
        self.rigid_state: dict = {}   # rigid body -> its six dofs at the end of the last analysis step
        self.contacts = contact.build(model)   # the contact interfaces and their state across the run

    # ------------------------------------------------------------------ output
    def _write_record(self, t: float, u: np.ndarray, ascl) -> None:
        if not self.model.outputs:
            return
        with self.timings("records"):
            self._write_record_now(t, u, ascl)

    def _write_record_now(self, t: float, u: np.ndarray, ascl) -> None:
        elem_out = self.mech.element_output(u, ascl) if self.rec.needs_elements() else None
        if elem_out is not None and self.steps_done == 0:
            # FEBio's record of the zero state shows its material points' initial stress, zero, even where
            # the law's σ(I) is not (compressible Gent, a prestrain): no stress is evaluated before step 1
            elem_out = [{**d, "stress": np.zeros_like(d["stress"])} if "stress" in d else d for d in elem_out]
        reaction = None
        if any(r.kind == "node" and any(v.startswith("R") for v in r.variables)
               for r in self.model.outputs):
            # reaction forces live on the constrained dofs only (fixed and prescribed), as FEBio's Rx/Ry/Rz
            reaction = np.where(self.mech.free, 0.0, self.mech.internal_force(u, ascl))
        rigid = None
        if self.rec.needs_rigid():
            motion = self._masks.rigid
            f = self.mech.internal_force(u, ascl)
            forces = reactions(self.model, f, u, motion, t)
            rigid = {n: (b.center + motion.dofs(n, t)[:3], forces[n]) for n, b in self.model.rigid_bodies.items()}
        surfaces = self.contacts.surface_values(self.model.X + u) if self.rec.needs_surfaces() else None
        self.rec.record(self.steps_done, t, u, elem_out, reaction, rigid, surfaces)
        self.record_times.append(t)

    def _solver_for(self, masks: _Masks, step: StepDef) -> NewtonSolver:
        settings = step.control.solver
        links = self.model.linear_constraints + step.linear_constraints
        key = masks.key() + (settings.qn_method, settings.symmetric_stiffness, tuple(map(id, links)))
        if key != self._mech_key:
            self._new_mechanics(masks)
            self.mech.set_contacts(self.contacts, symmetric=getattr(self.mech, "symmetric", True)
                                   and settings.symmetric_stiffness)
            self.contacts.attach(self.mech)
            # the solver's equations: the parents of linear constraints condensed out (linear_constraints.py)
            solved = Condensed(self.mech, links, self.model.curve_value) if links else self.mech
            lin = self.make_linear_solver(settings.linear_solver,
                                          getattr(self.mech, "symmetric", True) and settings.symmetric_stiffness,
                                          np.flatnonzero(solved.free.ravel()) // 3)
            self.solver = QN_SOLVERS[settings.qn_method](solved, settings, lin, self.log,
                                                        node_ids=self.model.node_ids, timings=self.timings)
            self._mech_key = key
        else:
            self.solver.s = settings
        self._step_loads(step)
        return self.solver

    def _step_loads(self, step: StepDef) -> None:
        """The step's surface loads and Newmark factors (viscous laws) on the mechanics."""
        self.mech.set_surface_loads(surface_loads(self.model, step))
        self.mech.constraint_sets = self.model.constraints + step.constraints
        self.mech.newmark = (step.control.solver.beta, step.control.solver.gamma)

    def _new_mechanics(self, masks: _Masks) -> None:
        kw = {"backend": self.backend} if self.backend != "auto" else {}
        kw["threads"] = self.threads
        history = None if self.mech is None else self.mech.history()
        facets = [ld.conn for st in self.model.steps for ld in surface_loads(self.model, st)]
        if self.solver is not None:       # the old factorisation's memory goes before the new one's
            self.solver.lin.release()     # (a caller's shared solver keeps nothing of a pattern it lost)
        with self.timings("setup"):
            springs = build_springs(self.model, self.model.curve_value)

            def build():
                mech = Mechanics(self.model.X, self.domains, masks.free, masks.prescribed,
                                 surface_facets=facets, curve=self.model.curve_value, springs=springs, **kw)
                release_free_heap()      # the pattern build's temporaries
                return mech

            # a study worker's cache (the fast strategy) holds plain solid models only: surface loads and
            # springs refer to this deck's load curves, history materials to this run's state
            if self.cache is None or facets or springs or history is not None or len(self.contacts):
                self.mech = build()
            else:
                self.mech = self.cache.mechanics(self.model.X, self.domains, masks.free, masks.prescribed, build)
                if any(state is not None for state, _ in self.mech.history()):   # a history material: never
                    # share its state between runs
                    self.cache.forget()
                    self.mech = build()
            if history is not None:
                self.mech.restore_history(history)   # history materials carry over into the next step

    def _node_of_eq(self) -> np.ndarray:
        """The node of each free equation (Pardiso's 3×3 node blocks)."""
        return np.flatnonzero(self.mech.free.ravel()) // 3

    # ------------------------------------------------------------------ the run
    def run(self) -> RunSummary:
        model = self.model
        u = np.zeros((model.n_nodes, 3))
        t = 0.0
        first = True
        last_written_step = -1
        if self.plot is not None:
            self.plot.begin(self)
        for c in model.constraints + [c for st in model.steps for c in st.constraints]:
            c.reset()
        for i, step in enumerate(model.steps):
            self.step_index = i
            if self.plot is not None:
                self.plot.step_active(i, t, u)
            self._activate(step, u, t)
            masks = self._masks = _Masks(model, step, u, self.rigid_state)
            solver = self._solver_for(masks, step)
            if len(self.contacts):
                self.contacts.set_step(i, model.X + u)
            c = step.control
            if first:
                if c.output_level.upper() == "OUTPUT_MAJOR_ITRS":
                    self._write_record(t, u, activation(model, t))
                    last_written_step = 0
                first = False
            t_end = t + c.time_steps * c.step_size
            ok, u, t, last_written_step, msg = self._run_step(step, masks, solver, u, t, t_end,
                                                              last_written_step)
            if not ok:
                return self._summary(False, msg, t, u, last_written_step)
            self.rigid_state = masks.rigid.end_state(t)
            if self.plot is not None:
                self.plot.step_solved(i, t, u, activation(model, t))
        if self.plot is not None:
            self.plot.solved(len(model.steps) - 1, t, u, activation(model, t))
        return self._summary(True, "", t, u, last_written_step)

    def _activate(self, step: StepDef, u: np.ndarray, t: float) -> None:
        """What FEBio's Activate of a step's components fixes at the step's start: each target force starts
        from the nodes' loads of the converged state, −node.get_load() (FEBio's m_Fr: the internal force
        there; zero before the first step); each rigid deformation turns about its position at that time."""
        for ld in step.loads:
            if isinstance(ld, TargetForce):
                f = np.zeros_like(u) if self.mech is None else self.mech.internal_force(u, activation(self.model, t))
                ld.start = f[ld.nodes].copy()
        for bc in step.prescribed:
            if isinstance(bc.motion, RigidDeformation):
                bc.motion.r0 = bc.motion.position(self.model.curve_value, t)
        rigid_nodes = np.concatenate([b.nodes for b in self.model.rigid_bodies.values()] + [np.zeros(0, np.int64)])
        for c in self.model.constraints + step.constraints:     # normals at the current positions, once
            c.activate(self.model.X + u, rigid_nodes)

    def _summary(self, ok, msg, t, u, last_written_step) -> RunSummary:
        return RunSummary(ok, msg, self.steps_done, *self.totals, time=t, u=u,
                          last_record_written=(last_written_step == self.steps_done),
                          record_times=self.record_times)

    def write_final_record(self, t: float, u: np.ndarray) -> None:
        """FEBio writes the final record after the statistics when it was not on the stride."""
        if self.model.steps[-1].control.output_level.upper() == "OUTPUT_MAJOR_ITRS":
            self._write_record(t, u, activation(self.model, t))

    def _run_step(self, step: StepDef, masks: _Masks, solver: NewtonSolver, u, t, t_end,
                  last_written):
        model, c = self.model, step.control
        ts = c.time_stepper
        eps = abs(t_end) * 1e-7 if t_end != 0 else 1e-12
        dt = c.step_size
        must = _must_points(model, ts, t, t_end)
        dt_prev = dt
        if ts is not None:   # FEBio's AutoTimeStep(0) at the start of a step: dtmin/dtmax clamps
            dt, dt_prev = self._next_dt(ts, 0, dt, dt, t, announce=False)
        if ts is not None:
            dt = self._clip_must(must, t, dt, eps, announce=False)
        retries = 0
        ddt = 0.0
        prev_failed = False
        steps_here = 0
        while t_end - t > eps:
            t_new = t + dt
            self.log.write(f"\n===== beginning time step {self.steps_done + 1} : {t_new:g} =====\n\n\n")
            ascl = activation(model, t_new)
            problem = StepProblem(t=t_new, u_old=u, presc_new=masks.values(model, t_new),
                                  f_ext=nodal_loads(model, step, t_new), ascl=ascl,
                                  reform_now=c.solver.reform_each_time_step or prev_failed,
                                  steps_in_analysis_step=steps_here,
                                  presc_step=masks.increment(model, t, t_new, u))
            self.mech.set_time(t_new, t_new - t)
            snap = self.contacts.snapshot() if len(self.contacts) else None
            lams = [(c, c.lam.copy()) for c in self.mech.constraint_sets]
            lams += [(d.pressure_lagrange, d.pressure_lagrange.lam) for d in self.domains
                     if d.pressure_lagrange is not None]     # augment() replaces lam, never edits it
            out = solver.solve_step(problem)
            if not out.converged and snap is not None:
                self.contacts.restore(snap)      # a retry starts from the step's contact state, as FEBio's
            if not out.converged:
                for c, lam in lams:             # and from the constraints' and domains' multipliers
                    c.lam = lam
            if out.converged:
                self.mech.commit(out.u)
                self.log.write(f"\n------- converged at time : {t_new:g}\n\n")
                u = out.u
                t = t_new
                self.steps_done += 1
                steps_here += 1
                self._add(out)
                prev_failed = False
                retries = 0
                final = not (t_end - t > eps)
                at_must = any(abs(t - tm) <= eps for tm in must)
                if self._record_now(c, final, at_must):
                    self._write_record(t, u, ascl)
                    last_written = self.steps_done
                if self.plot is not None:
                    self.plot.converged(self.step_index, t, u, ascl)
                if ts is not None and not final:
                    dt, dt_prev = self._next_dt(ts, out.iterations, dt, dt_prev, t)
                    dt = self._clip_must(must, t, dt, eps, announce=True)
                elif ts is None and not final and t + dt > t_end + eps:
                    dt = t_end - t
                continue
            # failed attempt
            self.log.write(f"\n\n------- failed to converge at time : {t_new:g}\n\n")
            prev_failed = True
            if ts is None:
                self._add(out)
                return False, u, t, last_written, (f"failed to converge at time {t_new:g}: {out.message}"
                                                   + self.contacts.failure_note())
            if retries >= ts.max_retries:
                self.log.write("Max. nr of retries reached.\n\n")
                self._add(out)
                return False, u, t, last_written, (f"Max. nr of retries reached at time {t_new:g} "
                                                   f"({out.message})" + self.contacts.failure_note())
            if retries == 0:
                ddt = dt / (ts.max_retries + 1)
            dt = dt - ddt if ts.aggressiveness == 0 else dt * ts.cutback
            dt_prev = dt
            retries += 1
            self.log.write(f"Retrying time step. Retry attempt {retries} of max {ts.max_retries}\n\n")
            self.log.write(f"\nAUTO STEPPER: retry step, dt = {dt:g}\n\n")
        return True, u, t, last_written, ""

    def _add(self, out) -> None:
        self.totals[0] += out.iterations
        self.totals[1] += out.rhs
        self.totals[2] += out.reforms

    def _record_now(self, c, final: bool, at_must: bool = False) -> bool:
        level = c.output_level.upper()
        if level == "OUTPUT_NEVER":
            return False
        if level == "OUTPUT_FINAL":
            return final
        if level == "OUTPUT_MUST_POINTS":
            return at_must or final
        # FEBio writes the final record separately (after the statistics) when it is off the stride
        return self.steps_done % max(1, c.output_stride) == 0

    def _dtmax(self, ts: TimeStepperSettings, t: float) -> float:
        if ts.dtmax_lc is not None:
            return self.model.load_curves[ts.dtmax_lc].value(t)
        return ts.dtmax

    def _next_dt(self, ts: TimeStepperSettings, niter: int, dt: float, dt_prev: float, t: float, *,
                 announce: bool = True):
        """FEBio's FETimeStepController::AutoTimeStep: a dtmin or dtmax that is not > 0 sets no bound
        (a must-point curve can give dtmax(t) = 0)."""
        dtmax = self._dtmax(ts, t)
        dtn = max(dt_prev, ts.dtmin)
        if ts.dtforce:
            dtn = dtmax
        elif niter > 0:
            scale = math.sqrt(ts.opt_iter / niter)
            if scale >= 1:
                dtn = dtn + (dtmax - dtn) * min(0.2, scale - 1)
                dtn = min(dtn, 5.0 * dt_prev)
            else:
                dtn = dtn - (dtn - ts.dtmin) * (1.0 - scale)
                if ts.dtmin > 0:
                    dtn = max(dtn, ts.dtmin)
            if dtmax > 0:
                dtn = min(dtn, dtmax)
        else:
            if ts.dtmin > 0:
                dtn = max(dtn, ts.dtmin)
            if dtmax > 0:
                dtn = min(dtn, dtmax)
        if announce and dtn > dt:
            self.log.write(f"\nAUTO STEPPER: increasing time step, dt = {dtn:g}\n\n")
        elif announce and dtn < dt:
            self.log.write(f"\nAUTO STEPPER: decreasing time step, dt = {dtn:g}\n\n")
        return dtn, dtn

    def _clip_must(self, must: list[float], t: float, dt: float, eps: float, *, announce: bool) -> float:
        """FEBio's CheckMustPoints: the step ends at the next must point tm when t + dt reaches it within
        FEBio's t_end·1e-12 (so 0.9 + 0.1 = 0.9999999999999999 steps to 1.0 exactly, as FEBio's time does:
        a multigeneration's birth at t = 1 sees it)."""
        t_end = must[-1]
        for tm in must:
            if tm > t + eps:
                if tm < t + dt + t_end * 1e-12:
                    dt = tm - t
                    if announce:
                        self.log.write(f"MUST POINT CONTROLLER: adjusting time step. dt = {dt:g}\n\n")
                break
        return dt


def _must_points(model: FEModel, ts: TimeStepperSettings | None, t0: float, t_end: float) -> list[float]:
    pts = [t_end]
    if ts is not None and ts.dtmax_lc is not None:
        pts += [float(x) for x in model.load_curves[ts.dtmax_lc].times if t0 < x < t_end]
    return sorted(set(pts))
