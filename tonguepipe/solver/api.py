"""In-process entry point of the bundled solver: ``solve(deck, log=None, plot=None, *, silent=True)``.

Returns a :class:`SolveResult`; it never raises for a bad deck or a failed run (FEBio's exit code 1
cases): ``ok`` is False, ``status`` says ``"input error"`` or ``"error termination"`` and ``message``
says why. ``log=None`` writes no log file (the records are still in ``result.records``);
``log="auto"`` (the CLI without ``-o``) is FEBio's default: the deck's ``<logfile file="...">`` (relative to
the deck's folder) or else the deck name with ``.log``. ``plot=None`` writes no plot file (what the
pipeline's backends pass unless ``study run --plot``); ``plot="auto"`` (the CLI without ``-p``) is FEBio's
default: the deck's ``<plotfile file="...">`` or else the deck name with ``.xplt`` (:func:`.plot.default_plot`).
An input error writes no log and no plot.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from . import STRATEGIES, memory
from .fe_model import FebError, FebInputError, FEModel
from .feb import read_feb
from .interrupt import SolveAborted, acknowledge
from .logfile import DataRecorder, LogWriter, RunOutcome, write_header, write_statistics, write_termination
from .memory import InsufficientMemory
from .timing import Timings


@dataclass
class SolveResult(RunOutcome):
    """Outcome of one run (docs/INTERFACES.md §4), plus the final state for in-process callers."""

    wall_time: float = 0.0
    status: str = "normal termination"      # | "error termination" | "input error"
    time: float = 0.0                       # last converged time
    displacements: np.ndarray | None = None  # (n_nodes, 3) at the last converged time
    node_ids: np.ndarray | None = None      # (n_nodes,) FEBio node ids
    log: str | None = None
    plot: str | None = None                 # the plot file written (None: none)
    plot_note: str = ""                     # what the default plot file left out, one line ("" = nothing)
    records: list = field(default_factory=list)   # last record of each logfile request
    strategy: str = "exact"                 # the strategy that produced the answer
    fallback_reason: str = ""               # why the fast strategy handed over to the exact path
    threads: int = 1
    timings: dict = field(default_factory=dict)   # phase -> {"s": seconds, "calls": n} (timing.Timings)
    linear_stats: dict | None = None        # linsolve.LinearStats of the last linear solver
    contact: list = field(default_factory=list)   # per <contact>, at the last converged time: contact.outputs

    @property
    def exit_code(self) -> int:
        return 0 if self.ok else 1


def build_domains(model: FEModel):
    """The Mechanics domains of a model: MaterialSpec per domain, unit reference fibres a0 = Q·f̂."""
    from .materials import layout as material_layout
    from .mechanics import ActiveSpec, Domain, MaterialSpec
    from .pressure_lagrange import PressureLagrange

    out = []
    for d in model.domains:
        md = model.materials[d.material]
        if md.kind in ("law", "rigid"):     # a rigid body's elements: the zero-stress law (materials/rigid.py)
            out.append(_law_domain(model, d, md))
            continue
        p = dict(md.params)
        p.pop("density", None)
        active = None
        if md.active is not None:
            active = ActiveSpec(uncoupled=md.active_uncoupled, **md.active)
        spec = MaterialSpec(kind=md.kind, active=active, **p)
        fibres = node_fibre = None
        if md.kind in material_layout.FIBRE_KINDS:
            fibres = _reference_fibres(d, md)
            if d.formulation == "ut4":
                node_fibre = _ut4_node_fibre(d, md)
        out.append(Domain(name=d.name, elem_type=d.elem_type, conn=d.conn, material=spec,
                          fibres=fibres, formulation=d.formulation, ut4_alpha=d.ut4_alpha,
                          ut4_iso_stab=d.ut4_iso_stab, ut4_node_fibre=node_fibre))
    for dom, d in zip(out, model.domains, strict=True):   # three-field-solid <laugon>1: fresh multipliers
        if d.pressure_lagrange is not None:
            dom.pressure_lagrange = PressureLagrange(mat_id=model.materials[d.material].mat_id,
                                                     **d.pressure_lagrange)
    return out


def _law_domain(model: FEModel, d, md):
    """A domain of a numpy-framework law, with the element axes and fibre data its valuators read."""
    from .materials.build import build_law
    from .mechanics import Domain

    try:
        law = build_law(md.tree, model.curve_value)
    except ValueError as exc:
        raise FebInputError(f"material {md.name!r}: {exc}") from None
    axes = d.mat_axis
    if axes is None and d.uniform_axis is not None:
        axes = np.broadcast_to(d.uniform_axis, (len(d.conn), 3, 3))
    return Domain(name=d.name, elem_type=d.elem_type, conn=d.conn, material=law, formulation=d.formulation,
                  ut4_alpha=d.ut4_alpha, ut4_iso_stab=d.ut4_iso_stab, axes=axes, elem_fibres=d.fibres,
                  elem_maps=d.maps)


def _ut4_node_fibre(d, md) -> np.ndarray:
    """(3,) fibre of a UT4 domain's nodal material points, as FEBio 4.11 has it.

    FEBio 4.11 evaluates the UT4 nodal stress (weight 1 − α) at a fresh material point whose local axes
    are the identity, so ``mat_axis`` (ElementData or the domain's) is ignored there and the fibre is the
    material's unrotated local fibre (e1 when only mat_axis is given); the element part (α) keeps Q·f̂.
    Per-element ``fiber`` ElementData on UT4 crashes FEBio 4.11, so there is no answer to reproduce.
    """
    if d.fibres is not None:
        raise FebInputError(f"{d.name}: per-element fiber ElementData on a ut4-solid domain is not "
                            "supported (FEBio 4.11 crashes on it); give the fibres as mat_axis")
    f = np.asarray(md.fibre if md.fibre is not None else (1.0, 0.0, 0.0), dtype=float)
    return f / np.linalg.norm(f)


def _reference_fibres(d, md) -> np.ndarray:
    m = len(d.conn)
    if d.fibres is not None:
        f = d.fibres
    elif md.fibre is not None:
        f = np.tile(md.fibre, (m, 1))
    else:           # mat_axis only: the local fibre is e1
        f = np.tile([1.0, 0.0, 0.0], (m, 1))
    norm = np.linalg.norm(f, axis=1, keepdims=True)
    if np.any(norm == 0):
        raise FebInputError(f"{d.name}: zero fibre vector")
    f = f / norm      # FEBio normalises the fibre given in local coordinates
    if d.mat_axis is not None:
        f = np.einsum("mij,mj->mi", d.mat_axis, f)
    elif d.uniform_axis is not None:
        f = f @ d.uniform_axis.T
    return np.ascontiguousarray(f)


def _linear_solver_factory(options: SolveOptions):
    """make(kind, symmetric, node_of_eq, single=False) -> LinearSolver, with this solve's Pardiso options."""
    from .linsolve import LinearSolver, PardisoOptions

    base = options.linear or PardisoOptions()
    shared = options.linear_solver

    def make(kind: str, symmetric: bool, node_of_eq=None, *, single: bool = False):
        if shared is not None and shared.symmetric == symmetric:
            if shared.node_of_eq is None and node_of_eq is not None:
                shared.node_of_eq = np.asarray(node_of_eq, dtype=np.int64)
            return shared       # the caller's: its pattern analysis is reused when the pattern matches
        k = kind if kind in ("pardiso", "superlu", "amg") else "auto"
        return LinearSolver(k, symmetric=symmetric, node_of_eq=node_of_eq,
                            options=replace(base, single=single or base.single,
                                            memory_limit=options.memory_limit))

    return make


@dataclass
class SolveOptions:
    """How :func:`solve` runs a deck (everything but the deck and the output files).

    * ``strategy``: ``"exact"`` (default) follows FEBio 4.11's path: the same time steps, iterations, RHS
      evaluations and reformations as FEBio, displacements equal to round-off. ``"fast"`` reaches the
      deck's convergence tolerances at the final time with far fewer factorisations (large load steps, a
      predictor, Newton–Krylov on a reused single-precision factor: :mod:`tonguepipe.solver.fast`), and
      reruns the deck on the exact path when it fails (``fallback``).
    * ``threads``: threads of MKL (Pardiso) and of the numba element loop; None = $TONGUEPIPE_SOLVER_THREADS
      or 1 (the default in studies: one worker per core).
    * ``linear``: :class:`tonguepipe.solver.linsolve.PardisoOptions` of the exact path (and the base of the
      fast one).
    * ``fast``: :class:`tonguepipe.solver.fast.FastOptions`.
    * ``u0``: (n_nodes, 3) start guess of the fast strategy's first load step (e.g. a neighbouring run's
      answer); the exact path ignores it, as FEBio starts from zero.
    * ``memory_limit``: bytes this solve may use (None: $TONGUEPIPE_SOLVER_MEMORY, e.g. ``2G``, else what
      the machine has); a model that needs more is refused before the solve starts.
    * ``linear_solver``: a :class:`tonguepipe.solver.linsolve.LinearSolver` the caller owns and keeps across
      solves of one mesh (e.g. one per study worker): Pardiso's ordering and symbolic analysis are done
      once for all of them, and the object is not released at the end (``.release()`` frees it). Its
      ``options`` (precision, blocks) are the caller's.
    * ``cache``: a :class:`tonguepipe.solver.reuse.SolverCache` kept across solves of one mesh (a study
      worker's): the fast strategy takes its Mechanics (pattern) and linear solver (Pardiso analysis) from
      it. FEBio's path ignores it.
    * ``start``: a :class:`tonguepipe.solver.fast.Continuation` (the fast strategy only): solve from another
      equilibrium of the same model, ramping the activations from its levels to the deck's.
    """

    strategy: str = "exact"
    threads: int | None = None
    linear: object | None = None
    fast: object | None = None
    fallback: bool = True
    u0: np.ndarray | None = None
    memory_limit: float | None = None
    linear_solver: object | None = None
    cache: object | None = None
    start: object | None = None


def solve(deck: str | os.PathLike, log: str | os.PathLike | None = None,
          plot: str | os.PathLike | None = None, *, silent: bool = True,
          backend: str = "auto", strategy: str | None = None, threads: int | None = None,
          options: SolveOptions | None = None) -> SolveResult:
    """Solve a deck; write the FEBio-format log (``log``) and the plot file ``plot`` (``.xplt``: FEBio's
    plot file with the deck's plot states; ``.vtu``: the final state; any other suffix is an input error).

    ``strategy`` (``"exact"`` | ``"fast"``) and ``threads`` override the fields of ``options``.
    """
    from .outputs import check_outputs, record_files
    from .plot import AUTO, check_plot_name, default_plot, open_plot

    opts = options or SolveOptions()
    if strategy is not None:
        opts = replace(opts, strategy=strategy)
    if threads is not None:
        opts = replace(opts, threads=threads)
    t0 = time.perf_counter()
    if opts.strategy not in STRATEGIES:
        return SolveResult(False, f"unknown strategy {opts.strategy!r} ({', '.join(STRATEGIES)})",
                           status="input error")
    timings = Timings()
    auto_plot, plot_note = plot == AUTO, ""
    try:
        if plot is not None and not auto_plot:
            check_plot_name(plot)
        with timings("read"):
            model = opts.cache.decks.read(deck) if opts.cache is not None else read_feb(deck)
            domains = build_domains(model)
            _check_initial_state(model, domains)
            memory.release_free_heap()     # the parsed XML's freed pages
            _check_memory(model, opts)
            if auto_plot:
                plot_out, plot, plot_note = default_plot(model, software=_software())
            else:
                plot_out = None if plot is None else open_plot(plot, model, software=_software())
            if log == "auto":   # the CLI without -o: <logfile file="..."> if the deck names one, else deck.log
                log = (Path(model.path).parent / model.log_file if model.log_file
                       else Path(model.path).with_suffix(".log"))
            check_outputs(model.path, {"log file": log, "plot file": plot, **record_files(model, log)})
        input_s = time.perf_counter() - t0
    except (FebError, ValueError) as exc:
        return SolveResult(False, str(exc), status="input error", wall_time=time.perf_counter() - t0)
    n_threads = _apply_threads(opts.threads)
    opts = replace(opts, threads=n_threads)    # passed to the element loop (Analysis -> Mechanics)
    strategy_used = opts.strategy
    fallback_reason = ""
    bad_guess = check_guess(model, opts.u0) if opts.strategy == "fast" and opts.u0 is not None else ""
    if not bad_guess and opts.strategy == "fast" and opts.start is not None:
        from .fast import continuation_problem

        bad_guess = continuation_problem(model) or check_guess(model, opts.start.u)
    run = _Attempt(model, domains, deck, log, plot, plot_out, silent, backend, timings)
    if bad_guess:     # a predictor that is not finite or inverts elements never starts a run
        run.summary = _failed(None, f"predictor rejected: {bad_guess}")
    else:
        run.go(opts)
    if (opts.strategy == "fast" and opts.fallback and not run.summary.ok and not run.aborted
            and not isinstance(run.summary, InsufficientMemory)):
        # the fast strategy gave up (or its run failed): FEBio's path decides, from scratch
        fallback_reason = run.summary.message
        run.discard()
        strategy_used = "exact (fast strategy fell back)"
        plot_out = None if plot is None else open_plot(plot, model, software=_software(), strict=not auto_plot)
        run = _Attempt(model, domains, deck, log, plot, plot_out, silent, backend, timings)
        run.go(replace(opts, strategy="exact", linear_solver=None, cache=None),
               note=f"the fast strategy failed: {fallback_reason}")
    if isinstance(run.summary, InsufficientMemory):
        run.discard()
        return SolveResult(False, f"{model.path}: {run.summary}", status="input error",
                           wall_time=time.perf_counter() - t0)
    summary, ana, rec, logw = run.summary, run.ana, run.rec, run.logw
    with timings("log"):
        write_statistics(logw, summary.time_steps, summary.iterations, summary.rhs_evaluations,
                         summary.reformations)
        if summary.ok and not summary.last_record_written:
            ana.write_final_record(summary.time, summary.u)
        wall = time.perf_counter() - t0
        write_termination(logw, summary.ok, wall, input_s=input_s, timings=timings)
        logw.close(keep=True)
    written = plot_out.close() if plot_out is not None else None
    lin = getattr(getattr(ana, "solver", None), "lin", None)
    contact_out = _contact_outputs(ana, model, summary)
    return SolveResult(
        ok=summary.ok,
        message="normal termination" if summary.ok else summary.message,
        time_steps=summary.time_steps, iterations=summary.iterations,
        rhs_evaluations=summary.rhs_evaluations, reformations=summary.reformations,
        wall_time=time.perf_counter() - t0,
        status="normal termination" if summary.ok else "error termination",
        time=summary.time, displacements=summary.u, node_ids=model.node_ids,
        log=None if log is None else str(log), plot=None if written is None else str(written),
        plot_note=plot_note, records=[] if rec is None else rec.records,
        strategy=strategy_used, fallback_reason=fallback_reason, threads=n_threads,
        timings=timings.as_dict(), linear_stats=None if lin is None else lin.stats.as_dict(),
        contact=contact_out)


def _contact_outputs(ana, model: FEModel, summary) -> list:
    """The contact outputs (contact.ContactSet.outputs) at the last converged state, [] without contact."""
    contacts = getattr(ana, "contacts", None)
    if contacts is None or not len(contacts) or summary.u is None:
        return []
    return contacts.outputs(model.X + summary.u)     # the last update was at the converged state


class _Attempt:
    """One run of the whole analysis with one strategy, its log and plot open until finished or discarded."""

    def __init__(self, model, domains, deck, log, plot, plot_out, silent, backend, timings: Timings):
        self.model, self.domains, self.deck, self.log_path = model, domains, deck, log
        self.plot, self.plot_out, self.backend, self.timings = plot, plot_out, backend, timings
        self.logw = LogWriter(log, echo=not silent)
        self.ana = self.rec = None
        self.summary = None
        self.aborted = False

    def go(self, opts: SolveOptions, note: str = "") -> None:
        from .fast import FastAnalysis, FastStrategyFailed
        from .timestepper import Analysis

        model, logw = self.model, self.logw
        try:   # from here on the log is open: whatever happens, it gets its statistics and termination line
            write_header(logw, model, deck=str(Path(self.deck).resolve()),
                         plot=None if self.plot is None else str(self.plot), n_materials=len(model.materials))
            logw.write(f" STRATEGY: {opts.strategy}" + (f" ({note})" if note else "") + "\n\n")
            self.rec = DataRecorder(model, logw)
            make = _linear_solver_factory(opts)
            if opts.strategy == "fast":
                self.ana = FastAnalysis(model, self.domains, logw, self.rec, make, backend=self.backend,
                                        timings=self.timings, threads=opts.threads, options=opts.fast,
                                        u0=opts.u0, start=opts.start)
            else:
                self.ana = Analysis(model, self.domains, logw, self.rec, make, backend=self.backend,
                                    timings=self.timings, threads=opts.threads)
            self.ana.plot = self.plot_out
            if opts.strategy == "fast":
                self.ana.cache = opts.cache
            self.summary = self.ana.run()
        except InsufficientMemory as exc:
            self.summary = exc
        except SolveAborted as exc:   # stopped from outside (tonguepipe-solve's wall-time limit)
            acknowledge()
            self.aborted = True
            logw.write(f"\n\nStopped: {exc}\n")
            self.summary = _failed(self.ana, f"stopped: {exc}")
        except FastStrategyFailed as exc:
            logw.write(f"\n\nFAST STRATEGY FAILED: {exc}\n")
            self.summary = _failed(self.ana, f"fast strategy failed: {exc}")
        except Exception as exc:   # a bug or an unexpected backend failure: still a status, never a crash
            logw.write(f"\n\nInternal error: {type(exc).__name__}: {exc}\n")
            self.summary = _failed(self.ana, f"internal error: {type(exc).__name__}: {exc}")
        finally:
            lin = getattr(getattr(self.ana, "solver", None), "lin", None)
            if lin is not None and lin is not opts.linear_solver and not (opts.cache and opts.cache.owns(lin)):
                lin.release()     # the factor's memory goes now, not whenever the analysis is collected

    def discard(self) -> None:
        """Drop this attempt's log and plot file (a fallback writes them anew)."""
        self.logw.close(keep=False)
        writer = getattr(self.plot_out, "writer", None)
        if writer is not None:
            writer.discard()


def _failed(ana, message: str):
    """The summary of a run that ended by an exception: the counters reached so far (none before the analysis)."""
    from .timestepper import RunSummary

    done = (ana.steps_done, *ana.totals) if ana is not None else ()
    return RunSummary(False, message, *done, u=None)


def _software() -> str:
    """The plot file's software string (the installed distribution's version; the solver imports no pipeline)."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return f"tonguepipe-solve {version('tonguepipe')} (FEBio 4.11 definitions)"
    except PackageNotFoundError:
        return "tonguepipe-solve (FEBio 4.11 definitions)"


def _apply_threads(threads: int | None) -> int:
    """Set MKL's thread count for this solve; returns the count, which the solve passes on to the element
    loop (Mechanics(threads=...))."""
    n = threads
    if n is None:
        try:
            n = int(os.environ.get("TONGUEPIPE_SOLVER_THREADS", "1"))
        except ValueError:
            n = 1
    n = max(1, int(n))
    try:
        from . import pardiso

        pardiso.set_threads(n)
    except OSError:       # no MKL: SuperLU/AMG
        pass
    return n


def check_guess(model: FEModel, u0) -> str:
    """Why a start guess (n_nodes, 3) cannot start a solve ("" when it can): wrong shape, not finite, or
    it inverts elements (J <= 0 at an integration point)."""
    u = np.asarray(u0, dtype=float)
    if u.size != 3 * model.n_nodes:
        return f"it has {u.size} values for {model.n_nodes} nodes"
    u = u.reshape(model.n_nodes, 3)
    if not np.all(np.isfinite(u)):
        return "it is not finite (NaN or inf)"
    x = model.X + u
    for d in model.domains:
        J = reference_jacobians(x[d.conn], d.elem_type)
        n_bad = int(np.count_nonzero((J <= 0).any(axis=1)))
        if n_bad:
            return f"it inverts {n_bad} element(s) of domain {d.name!r}"
    return ""


def _check_memory(model: FEModel, opts: SolveOptions) -> None:
    """Refuse a model that cannot fit (InsufficientMemory) before anything big is allocated."""
    single = opts.strategy == "fast" and getattr(opts.fast, "single", True)
    n_eq = 3 * model.n_nodes      # an upper bound: fixed dofs are not known before the masks
    est = memory.estimate_model(model.n_nodes, model.n_elements, n_eq, single=single)
    memory.apply_limit(est, opts.memory_limit)
    memory.check_model(est, str(model.path))


def _check_initial_state(model: FEModel, domains) -> None:
    """An inverted element in the input (J <= 0 in the reference state) is an input error."""
    for d in model.domains:
        J = reference_jacobians(model.X[d.conn], d.elem_type)
        bad = np.flatnonzero((J <= 0).any(axis=1))
        if len(bad):
            raise FebInputError(f"{model.path}: domain {d.name!r}: {len(bad)} inverted element(s) in "
                                f"the input (negative Jacobian), first element id {d.elem_ids[bad[0]]}")


def reference_jacobians(xe: np.ndarray, elem_type: str) -> np.ndarray:
    """det(dX/dξ) at the integration points: xe (m, nen, 3) -> (m, ngp)."""
    if elem_type == "tet4":
        e = xe[:, 1:, :] - xe[:, :1, :]
        return np.linalg.det(np.transpose(e, (0, 2, 1)))[:, None]
    g = 1.0 / np.sqrt(3.0)
    signs = np.array([[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1],
                      [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]], dtype=float)
    out = []
    for q in signs * g:
        # dN_a/dξ_i for trilinear N_a = (1 + s_a1 ξ1)(1 + s_a2 ξ2)(1 + s_a3 ξ3)/8
        f = 1.0 + signs * q            # (8, 3)
        dN = np.empty((8, 3))
        dN[:, 0] = signs[:, 0] * f[:, 1] * f[:, 2] / 8
        dN[:, 1] = signs[:, 1] * f[:, 0] * f[:, 2] / 8
        dN[:, 2] = signs[:, 2] * f[:, 0] * f[:, 1] / 8
        out.append(np.linalg.det(np.einsum("mai,aj->mij", xe, dN)))
    return np.stack(out, axis=1)
