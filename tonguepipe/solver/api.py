"""In-process entry point of the bundled solver: ``solve(deck, log=None, plot=None, *, silent=True)``.

Returns a :class:`SolveResult`; it never raises for a bad deck or a failed run (FEBio's exit code 1
cases): ``ok`` is False, ``status`` says ``"input error"`` or ``"error termination"`` and ``message``
says why. ``log=None`` writes no log file (the records are still in ``result.records``);
``log="auto"`` (the CLI without ``-o``) is FEBio's default: the deck's ``<logfile file="...">`` (relative to
the deck's folder) or else the deck name with ``.log``. An input error writes no log and no plot.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .fe_model import FebError, FebInputError, FEModel
from .feb import read_feb
from .interrupt import SolveAborted, acknowledge
from .logfile import DataRecorder, LogWriter, write_header, write_statistics, write_termination


@dataclass
class SolveResult:
    """Outcome of one run (docs/INTERFACES.md §4), plus the final state for in-process callers."""

    ok: bool
    message: str
    time_steps: int = 0
    iterations: int = 0
    rhs_evaluations: int = 0
    reformations: int = 0
    wall_time: float = 0.0
    status: str = "normal termination"      # | "error termination" | "input error"
    time: float = 0.0                       # last converged time
    displacements: np.ndarray | None = None  # (n_nodes, 3) at the last converged time
    node_ids: np.ndarray | None = None      # (n_nodes,) FEBio node ids
    log: str | None = None
    records: list = field(default_factory=list)   # last record of each logfile request

    @property
    def exit_code(self) -> int:
        return 0 if self.ok else 1


def build_domains(model: FEModel):
    """The Mechanics domains of a model: MaterialSpec per domain, unit reference fibres a0 = Q·f̂."""
    from .mechanics import ActiveSpec, Domain, MaterialSpec

    out = []
    for d in model.domains:
        md = model.materials[d.material]
        p = dict(md.params)
        p.pop("density", None)
        active = None
        if md.active is not None:
            active = ActiveSpec(uncoupled=md.active_uncoupled, **md.active)
        spec = MaterialSpec(kind=md.kind, active=active, **p)
        fibres = node_fibre = None
        if md.kind == "trans-iso-mooney-rivlin":
            fibres = _reference_fibres(d, md)
            if d.formulation == "ut4":
                node_fibre = _ut4_node_fibre(d, md)
        out.append(Domain(name=d.name, elem_type=d.elem_type, conn=d.conn, material=spec,
                          fibres=fibres, formulation=d.formulation, ut4_alpha=d.ut4_alpha,
                          ut4_iso_stab=d.ut4_iso_stab, ut4_node_fibre=node_fibre))
    return out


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


def _prime_pardiso() -> None:
    """Point pypardiso at MKL once (PYPARDISO_MKL_RT).

    Without it every PyPardisoSolver() searches sys.prefix recursively for mkl_rt: about 1 s per
    stiffness reformation on this machine, more than the factorisation itself.
    """
    # MKL loads here (lazily): one thread per solve unless asked otherwise (see cli._single_threaded_by_default)
    os.environ.setdefault("MKL_NUM_THREADS", os.environ.get("TONGUEPIPE_SOLVER_THREADS", "1"))
    if os.environ.get("PYPARDISO_MKL_RT"):
        return
    import glob
    import sys

    for pattern in (f"{sys.prefix}/lib/libmkl_rt.so*", f"{sys.prefix}/lib/libmkl_rt*.dylib",
                    f"{sys.prefix}/Library/bin/mkl_rt*.dll"):
        hits = sorted(glob.glob(pattern), key=len)
        if hits:
            os.environ["PYPARDISO_MKL_RT"] = hits[0]
            return
    try:
        import pypardiso

        os.environ["PYPARDISO_MKL_RT"] = pypardiso.PyPardisoSolver().libmkl._name
    except Exception:   # no MKL: linsolve falls back to SuperLU/AMG
        pass


def _linear_solver_factory(kind: str, symmetric: bool):
    from .linsolve import LinearSolver

    _prime_pardiso()

    k = kind if kind in ("pardiso", "superlu", "amg") else "auto"
    return LinearSolver(k, symmetric=symmetric)


def solve(deck: str | os.PathLike, log: str | os.PathLike | None = None,
          plot: str | os.PathLike | None = None, *, silent: bool = True,
          backend: str = "auto") -> SolveResult:
    """Solve a deck; write the FEBio-format log (``log``) and the plot file ``plot`` (``.xplt``: FEBio's
    plot file with the deck's plot states; ``.vtu``: the final state; any other suffix is an input error)."""
    from .plot import check_plot_name, open_plot
    from .timestepper import Analysis

    t0 = time.perf_counter()
    try:
        if plot is not None:
            check_plot_name(plot)
        model = read_feb(deck)
        domains = build_domains(model)
        _check_initial_state(model, domains)
        plot_out = None if plot is None else open_plot(plot, model, software=_software())
        input_s = time.perf_counter() - t0
    except (FebError, ValueError) as exc:
        return SolveResult(False, str(exc), status="input error", wall_time=time.perf_counter() - t0)
    if log == "auto":   # the CLI without -o: <logfile file="..."> if the deck names one, else deck.log
        log = (Path(model.path).parent / model.log_file) if model.log_file else Path(model.path).with_suffix(".log")
    logw = LogWriter(log, echo=not silent)
    rec = ana = None
    try:   # from here on the log is open: whatever happens, it gets its statistics and termination line
        write_header(logw, model, deck=str(Path(deck).resolve()), plot=None if plot is None else str(plot),
                     n_materials=len(model.materials))
        rec = DataRecorder(model, logw)
        ana = Analysis(model, domains, logw, rec, _linear_solver_factory, backend=backend)
        ana.plot = plot_out
        summary = ana.run()
    except SolveAborted as exc:   # stopped from outside (tonguepipe-solve's wall-time limit)
        acknowledge()
        logw.write(f"\n\nStopped: {exc}\n")
        summary = _failed(ana, f"stopped: {exc}")
    except Exception as exc:   # a bug or an unexpected backend failure: still a status, never a crash
        logw.write(f"\n\nInternal error: {type(exc).__name__}: {exc}\n")
        summary = _failed(ana, f"internal error: {type(exc).__name__}: {exc}")
    write_statistics(logw, summary.time_steps, summary.iterations, summary.rhs_evaluations,
                     summary.reformations)
    if summary.ok and not summary.last_record_written:
        ana.write_final_record(summary.time, summary.u)
    wall = time.perf_counter() - t0
    write_termination(logw, summary.ok, wall, input_s=input_s)
    logw.close(keep=True)
    if plot_out is not None:
        plot_out.close()
    return SolveResult(
        ok=summary.ok,
        message="normal termination" if summary.ok else summary.message,
        time_steps=summary.time_steps, iterations=summary.iterations,
        rhs_evaluations=summary.rhs_evaluations, reformations=summary.reformations,
        wall_time=time.perf_counter() - t0,
        status="normal termination" if summary.ok else "error termination",
        time=summary.time, displacements=summary.u, node_ids=model.node_ids,
        log=None if log is None else str(log), records=[] if rec is None else rec.records)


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
