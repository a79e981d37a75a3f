"""``-p``: the plot output of a solve, chosen by the file name's suffix.

* ``.xplt``: FEBio's binary plot file (:mod:`.xplt`), with the states FEBio 4.11 writes for the deck's
  ``plot_level``, ``plot_stride``, ``plot_range`` and ``plot_zero_state`` (``FEBioModel::WritePlot``):
  the reference state when the run starts, then per converged time step (``PLOT_MAJOR_ITRS``: every
  ``plot_stride``-th step of a step and the must points of a ``<dtmax lc>`` curve; ``PLOT_MUST_POINTS``;
  ``PLOT_FINAL``: the final state; ``PLOT_STEP_FINAL``: each step's last), plus the final state with
  status 2 when the stride skipped it. ``PLOT_NEVER`` writes no file, as FEBio.
* ``.vtu``: the final state as a VTK XML unstructured grid (:mod:`.vtu`: meshio, binary, zlib; tet4 ->
  VTK 10, hex8 -> VTK 12): point data ``displacement`` (mm), cell data ``stress`` (Cauchy xx yy zz xy yz
  xz, MPa), ``J``, ``lagrange_strain`` (xx yy zz xy yz xz), ``fibre`` (unit deformed fibre; 0 in a domain
  without fibres), ``fibre_stretch`` (NaN there) and ``domain`` (0-based index into the deck's domains),
  field data ``time`` and ``domain_<name>`` (the domain names' table). Written whatever the plot level.

Any other suffix is an input error: :func:`check_plot_name` says so before the solve starts.

Without ``-p`` (``solve(plot="auto")``) the plot file is FEBio 4.11's default: the deck's ``<plotfile
file="...">`` (relative to the deck's folder), else the deck's name with ``.xplt`` beside the deck (checked
with ``febio4 -i ../deck.feb -silent`` from another folder: the plot lands beside the deck). That default is
never an input error: a ``<var>`` or ``plot_level`` the writer does not support is left out and named in
:func:`default_plot`'s note, where an explicit ``-p`` stops before the solve.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from .fe_model import FebInputError, FEModel
from .vtu import VTK_CELL, write_vtu

FORMATS = {".xplt": "FEBio plot file", ".vtu": "VTK unstructured grid"}
_LEVELS = {"PLOT_NEVER", "PLOT_MAJOR_ITRS", "PLOT_MUST_POINTS", "PLOT_FINAL", "PLOT_AUGMENTATIONS",
           "PLOT_STEP_FINAL"}


def check_plot_name(path: str | os.PathLike) -> str:
    """The suffix of a plot file we can write (``.xplt`` or ``.vtu``), else FebInputError."""
    suffix = Path(path).suffix.lower()
    if suffix not in FORMATS:
        raise FebInputError(f"plot file {path}: cannot write {suffix or 'a file without a suffix'!s} "
                            f"(use .xplt for FEBio Studio or .vtu for ParaView)")
    return suffix


AUTO = "auto"   #: solve(plot=AUTO): FEBio's default plot file (tonguepipe-solve without -p)


def default_plot_path(model: FEModel) -> Path:
    """FEBio's plot file without ``-p``: the deck's ``<plotfile file=...>`` relative to the deck's folder,
    else the deck's name with ``.xplt``."""
    deck = Path(model.path)
    return deck.parent / model.plot.file if model.plot.file else deck.with_suffix(".xplt")


def open_plot(path: str | os.PathLike, model: FEModel, *, software: str = "tonguepipe-solve",
              strict: bool = True):
    """The plot output for ``path``: an :class:`XpltStates` or a :class:`FinalVtu` (FebInputError if
    unsupported). ``strict=False`` (the default plot file): unsupported variables are left out instead."""
    if check_plot_name(path) == ".xplt":
        for step in model.steps:
            if step.control.plot_level not in _LEVELS:
                raise FebInputError(f"{model.path}: plot_level {step.control.plot_level!r} is not supported "
                                    f"with -p .xplt (supported: {', '.join(sorted(_LEVELS))})")
        from .xplt import plot_variables

        plot_variables(model, strict=strict)   # an unsupported <var> fails now, before the solve
        return XpltStates(path, model, software, strict=strict)
    return FinalVtu(path, model)


def default_plot(model: FEModel, *, software: str = "tonguepipe-solve"):
    """FEBio's default plot file for ``model``: (plot output or None, its path or None, a note: "" or one
    line saying what is left out and why). Never raises for what the writer does not support."""
    from .xplt import unsupported_variables

    if model.plot.type != "febio":
        return None, None, (f"no plot file: <plotfile type={model.plot.type!r}> (FEBio's legacy VTK files) is not "
                            f"written by tonguepipe-solve; -p run.vtu writes the final state for ParaView")
    path = default_plot_path(model)
    try:
        out = open_plot(path, model, software=software, strict=False)
    except FebInputError as exc:   # a plot_level or a file name the writer cannot do: no plot, as a note
        return None, None, f"no plot file: {exc}"
    skipped = unsupported_variables(model)
    note = (f"{path.name}: left out plot variable(s) the .xplt writer does not support: {', '.join(skipped)}"
            if skipped else "")
    return out, path, note


def _element_output(analysis, u, ascl, kinematics: bool = False):
    """Per-domain stress and J (and, with ``kinematics``, strains and fibres) at u, or None where the state
    cannot be evaluated (inverted elements)."""
    try:
        return analysis.mech.element_output(u, ascl, kinematics=kinematics)
    except Exception:   # an inverted final state of a failed run: keep the geometry
        return None


def _surface_output(analysis, u):
    """The contact surfaces' facet values at u (contact.ContactSet.facet_values), None without contact."""
    contacts = getattr(analysis, "contacts", None)
    if contacts is None or not len(contacts):
        return None
    return contacts.facet_values(analysis.model.X + u)


class XpltStates:
    """FEBio's choice of plotted states (``FEBioModel::WritePlot``), fed by the analysis loop's events."""

    def __init__(self, path, model: FEModel, software: str, strict: bool = True):
        self.path, self.model, self.software, self.strict = Path(path), model, software, strict
        self.writer = None
        self.analysis = None
        self.kinematics = False   # strains or fibres asked for: element output with Mechanics' kinematics
        self.counter = 0          # converged time steps so far (FEBio's update counter)
        self.last_written = -1    # counter of the last state written after a time step
        self.n_in_step = 0

    # -- events, in the order the analysis loop calls them
    def begin(self, analysis) -> None:
        """CB_INIT: open the file and, for a one-step deck, write the reference state."""
        self.analysis = analysis
        c = self.model.steps[0].control
        if c.plot_level == "PLOT_NEVER":
            return
        self._open()
        if len(self.model.steps) == 1 and self._zero_wanted(c):
            self.writer.write_state(0.0, None, None, 0)

    def step_active(self, i: int, t: float, u: np.ndarray) -> None:
        """CB_STEP_ACTIVE of step i (0-based)."""
        self.n_in_step = 0
        c = self.model.steps[i].control
        if c.plot_level == "PLOT_NEVER":
            return
        if self.writer is None:     # no earlier step plotted: start the file with the current state
            self._open()
            if self._zero_wanted(c):
                self.writer.write_state(t, u, self._out(u, t), 0)
        elif len(self.model.steps) > 1 and i == 0:
            self.writer.write_state(t, None, None, 0)

    def converged(self, i: int, t: float, u: np.ndarray, ascl) -> None:
        """CB_MAJOR_ITERS after each converged time step of step i."""
        self.counter += 1
        self.n_in_step += 1
        c = self.model.steps[i].control
        level = c.plot_level
        if level == "PLOT_NEVER" or self.writer is None:
            return
        in_range, stride = self._range_stride(c)
        must = self._must_point(c, t)
        out = ((level in ("PLOT_MAJOR_ITRS", "PLOT_AUGMENTATIONS") and in_range and (stride or must))
               or (level == "PLOT_MUST_POINTS" and must) or level == "PLOT_AUGMENTATIONS")
        if out:
            self._write(t, u, ascl, 0)

    def step_solved(self, i: int, t: float, u: np.ndarray, ascl) -> None:
        """CB_STEP_SOLVED at the end of step i."""
        if self.writer is not None and self.model.steps[i].control.plot_level == "PLOT_STEP_FINAL":
            self._write(t, u, ascl, 2)

    def solved(self, i: int, t: float, u: np.ndarray, ascl) -> None:
        """CB_SOLVED after the last step (normal termination only); i is the last step."""
        c = self.model.steps[i].control
        if self.writer is None or c.plot_level == "PLOT_NEVER":
            return
        in_range, stride = self._range_stride(c)
        if c.plot_level == "PLOT_FINAL" or (c.plot_level == "PLOT_MAJOR_ITRS" and not (in_range and stride)):
            self._write(t, u, ascl, 2)

    def close(self) -> Path | None:
        if self.writer is None:
            return None
        return self.writer.close()

    # -- helpers
    def _open(self) -> None:
        from .mechanics import reference_fibres
        from .xplt import KINEMATIC_VARIABLES, XpltWriter

        domains = getattr(self.analysis, "domains", None)
        self.writer = XpltWriter(self.path, self.model, software=self.software, strict=self.strict,
                                 fibres=None if domains is None else [reference_fibres(d) for d in domains])
        self.kinematics = bool(KINEMATIC_VARIABLES & set(self.writer.variables))

    @staticmethod
    def _zero_wanted(c) -> bool:
        """With FEBio's fixed stepping, the reference state is plotted only from plot_range[0] = 0 or with
        plot_zero_state; with the auto stepper always."""
        return c.time_stepper is not None or c.plot_range[0] == 0 or c.plot_zero_state

    def _range_stride(self, c) -> tuple[bool, bool]:
        n, last = self.n_in_step, c.time_steps
        nmin, nmax = c.plot_range
        if nmin < 0:
            nmin = last + nmin + 1
        if nmax < -1:
            nmax = last + nmax + 1
        in_range = True if c.time_stepper is not None else (n >= nmin and (n <= nmax or nmax == -1))
        return in_range, (n - nmin) % c.plot_stride == 0

    def _must_point(self, c, t: float) -> bool:
        """Did this time step end on a must point (a point of the ``<dtmax lc>`` curve)?"""
        ts = c.time_stepper
        if ts is None or ts.dtmax_lc is None:
            return False
        eps = 1e-7 * max(abs(t), 1e-12)
        return any(abs(t - float(x)) <= eps for x in self.model.load_curves[ts.dtmax_lc].times)

    def _out(self, u, t):
        from .timestepper import activation

        return (_element_output(self.analysis, u, activation(self.model, t), self.kinematics)
                if self.analysis.mech else None)

    def _write(self, t, u, ascl, status: int) -> None:
        if self.counter == self.last_written:
            return
        self.last_written = self.counter
        self.writer.write_state(t, u, _element_output(self.analysis, u, ascl, self.kinematics), status,
                                surface_out=_surface_output(self.analysis, u))


class FinalVtu:
    """The final state as a VTU, written at :meth:`close` (the last converged state, or the reference state)."""

    def __init__(self, path, model: FEModel):
        self.path, self.model = Path(path), model
        self.analysis = None
        self.state = (0.0, None, None)

    def begin(self, analysis) -> None:
        self.analysis = analysis

    def step_active(self, i, t, u) -> None:
        pass

    def converged(self, i, t, u, ascl) -> None:
        self.state = (t, u, ascl)

    def step_solved(self, i, t, u, ascl) -> None:
        pass

    def solved(self, i, t, u, ascl) -> None:
        self.state = (t, u, ascl)

    def close(self) -> Path:
        t, u, ascl = self.state
        out = None if u is None or self.analysis is None else _element_output(self.analysis, u, ascl, True)
        return write_final_vtu(self.path, self.model, u, out, t)


def write_final_vtu(path, model: FEModel, u: np.ndarray | None, elem_out: list[dict] | None,
                    time: float = 0.0) -> Path:
    """The model with displacement u (n_nodes, 3) and, when given, the per-domain element output."""
    u = np.zeros((model.n_nodes, 3)) if u is None else np.asarray(u, float)
    cells = [(VTK_CELL[d.elem_type], np.asarray(d.conn, dtype=np.int64)) for d in model.domains]
    cell_data = {"domain": [np.full(len(d.conn), i, dtype=np.int32) for i, d in enumerate(model.domains)]}
    if elem_out is not None:
        cell_data["stress"] = [np.asarray(o["stress"], float) for o in elem_out]
        cell_data["J"] = [np.asarray(o["J"], float) for o in elem_out]
        if all("E" in o for o in elem_out):
            n = [len(d.conn) for d in model.domains]
            cell_data["lagrange_strain"] = [np.asarray(o["E"], float) for o in elem_out]
            cell_data["fibre"] = [o.get("fibre", np.zeros((k, 3))) for o, k in zip(elem_out, n, strict=True)]
            cell_data["fibre_stretch"] = [o.get("fibre_stretch", np.full(k, np.nan))
                                          for o, k in zip(elem_out, n, strict=True)]
    names = {f"domain_{d.name}": float(i) for i, d in enumerate(model.domains)}
    return write_vtu(path, model.X, cells, point_data={"displacement": u}, cell_data=cell_data,
                     field_data={"time": time} | names)
