"""The solver's model objects, as read from a deck by :mod:`tonguepipe.solver.feb` (the reader package).

Plain dataclasses with arrays inside; no I/O and no numerics. Ids inside are 0-based indices into
``FEModel.X`` (nodes) and into each domain's ``conn`` (elements); FEBio's 1-based ids are kept in
``node_ids`` / ``elem_ids`` for the logfile.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .loadcurve import LoadCurve


class FebError(Exception):
    """Base class of the solver's own errors (the solver imports nothing else from tonguepipe)."""


class FebInputError(FebError):
    """The deck is malformed or uses something outside the supported subset (FEBio: input error)."""


@dataclass
class TimeStepperSettings:
    """``<time_stepper>``: FEBio's auto time stepper (defaults = FEBio's when the tag is present)."""

    max_retries: int = 5             # retries of a failed step before the run ends in error
    opt_iter: int = 11               # Newton iterations per step aimed at: fewer grow dt, more shrink it
    dtmin: float = 0.0               # smallest time step (model time; not enforced on retries)
    dtmax: float = 0.1               # largest time step (model time)
    dtmax_lc: int | None = None      # must-point curve id (``<dtmax lc="n">``)
    aggressiveness: int = 0          # retry cut-back: 0 linear (dt − dt_fail/(max_retries + 1)), 1 cutback·dt
    cutback: float = 0.5             # factor of dt per retry when aggressiveness is 1
    dtforce: bool = False            # True: every step takes dtmax


@dataclass
class SolverSettings:
    """``<solver type="solid">``: Newton/BFGS and convergence settings (FEBio 4.11 defaults)."""

    dtol: float = 0.001               # displacement tolerance (relative, on the squared norm's root)
    etol: float = 0.01                # energy tolerance (relative to the step's first iteration)
    rtol: float = 0.0                 # residual tolerance on the squared norm (0: test off)
    lstol: float = 0.9                # line search tolerance |r1/r0| (0: no line search)
    lsmin: float = 0.01               # smallest line search step; below it K is reformed
    lsiter: int = 5                   # line search passes at most
    max_refs: int = 15                # stiffness reformations per time step at most
    reform_each_time_step: bool = True  # reform K at the start of every time step
    diverge_reform: bool = True       # reform K when the energy norm grows (divergence)
    min_residual: float = 1e-20       # ‖R‖² below this: converged ("No force acting"), N²
    max_residual: float = 0.0         # ‖R‖² at or above this: the step fails (0: test off), N²
    qn_method: str = "BFGS"           # "BFGS" | "full Newton" | "Broyden"
    max_ups: int = 10                 # 0 = full Newton
    cmax: float = 1e5                 # largest BFGS condition factor c; above it K is reformed instead
    max_buffer_size: int = 0          # quasi-Newton update buffer (0: max_ups)
    cycle_buffer: bool = True
    symmetric_stiffness: bool = True  # False: FEBio's "non-symmetric" matrix (unsymmetric factorisation)
    linear_solver: str = "auto"
    log_solve: bool = False           # FEBio's logSolve: Aggarwal's log transform of the residual
    beta: float = 0.25                # Newmark β, γ: FEBio's Newtonian viscous solid tangent uses γ/(β Δt)
    gamma: float = 0.5


@dataclass
class ControlSettings:
    """``<Control>`` of one analysis step."""

    time_steps: int = 10
    step_size: float = 0.1
    time_stepper: TimeStepperSettings | None = None
    solver: SolverSettings = field(default_factory=SolverSettings)
    output_level: str = "OUTPUT_MAJOR_ITRS"
    output_stride: int = 1
    plot_level: str = "PLOT_MAJOR_ITRS"
    plot_stride: int = 1
    plot_range: tuple[int, int] = (0, -1)   # FEBio's first/last time step to plot (fixed stepping only)
    plot_zero_state: bool = False


@dataclass
class FixedBC:
    """Zero displacement of ``dofs`` (subset of 0, 1, 2) on ``nodes`` (0-based)."""

    name: str
    nodes: np.ndarray
    dofs: tuple[int, ...]


@dataclass
class PrescribedBC:
    """u[nodes, dof] = scale × lc(t) (+ the value at step activation when ``relative``); with ``motion``
    (solver/prescribed.py: a vector per node, FEBio's prescribed deformation, normal and rigid deformation)
    u[nodes, dof] = motion(curve, t)[:, dof] instead."""

    name: str
    nodes: np.ndarray
    dof: int
    scale: float
    lc: int | None
    relative: bool = False
    motion: object = None


@dataclass
class NodalLoad:
    """A nodal force ``value × lc(t)`` (value (3,)) on every node of ``nodes``."""

    name: str
    nodes: np.ndarray
    value: np.ndarray
    lc: int | None


@dataclass
class TargetForce:
    """FEBio's ``nodal_target_force`` (FEBioMech/FENodalTargetForce.cpp): on each node of ``nodes`` the force
    r (1 − w) + w f with w = ``scale`` × lc(t) and r the node's load when its step starts (``start``, set by the
    time stepper: FEBio's −node.get_load(), the internal force of the converged state), so the load moves from
    what held the node to the target ``force``."""

    name: str
    nodes: np.ndarray
    force: np.ndarray                  # (3,) the target f
    scale: float = 1.0
    lc: int | None = None
    start: np.ndarray | None = None    # (len(nodes), 3) r, the loads at the step's activation

    def value_at(self, w: float) -> np.ndarray:
        r = np.zeros((len(self.nodes), 3)) if self.start is None else self.start
        return r * (1.0 - w) + w * self.force


@dataclass(frozen=True)
class MappedValue:
    """A material parameter given as ``<p type="map">NAME</p>``: the values of the named ElementData."""

    name: str


@dataclass
class MatNode:
    """A ``<material>`` (or one of its properties: a sub-material, fibre, axes, ...) as read.

    ``params`` maps a parameter to (value, load-curve id or None), the value being a float, an int, a
    tuple (vectors, id lists) or a string (enums); ``props`` maps a property to its nodes in deck order.
    ``where`` is ``file:line`` for messages; ``category`` is the registry category the type was read in
    (materials/registry.py; "" for the first class of that name), as FEBio registers some names twice.
    """

    type: str
    tag: str
    params: dict = field(default_factory=dict)
    props: dict = field(default_factory=dict)
    where: str = ""
    category: str = ""


@dataclass
class MaterialDef:
    """A material as read: FEBio's type, its parameters, fibre and active-contraction properties."""

    mat_id: int
    name: str
    kind: str                          # "mooney-rivlin" | "trans-iso-mooney-rivlin" | "neo-hookean" | "law"
    params: dict[str, float]           # the tongue laws' parameters as given (kind != "law")
    fibre: np.ndarray | None = None    # (3,) constant fibre (type="vector"), local coordinates
    fibre_user: bool = False           # type="user"/"map": per-element ElementData expected
    active: dict[str, float] | None = None
    active_uncoupled: bool = False
    ascl: float = 0.0
    ascl_lc: int | None = None
    sourceline: int | None = None
    tree: MatNode | None = None        # the whole material as read (every kind; "law" is built from it)


@dataclass
class DomainDef:
    """One SolidDomain: its elements (connectivity 0-based, FEBio node order) and material."""

    name: str
    elem_type: str                     # "tet4" | "hex8"
    conn: np.ndarray                   # (m, nen) int64
    elem_ids: np.ndarray               # (m,) FEBio element ids
    material: str | None = None        # material name
    formulation: str = "auto"          # "auto" | "displacement" | "three-field" | "ut4"
    fibres: np.ndarray | None = None   # (m, 3) per-element fibre, local coordinates (not normalised)
    mat_axis: np.ndarray | None = None  # (m, 3, 3) per-element Q (columns e1, e2, e3), or None
    uniform_axis: np.ndarray | None = None  # (3, 3) Q from <mat_axis> inside <SolidDomain>
    ut4_alpha: float = 0.05            # ut4-solid <alpha>: weight of the element (stabilising) part
    ut4_iso_stab: bool = False         # ut4-solid <iso_stab>: stabilise the deviatoric stress only
    pressure_lagrange: dict | None = None  # three-field-solid <laugon>1: its atol, minaug, maxaug (if given)
    maps: dict = field(default_factory=dict)  # named ElementData: name -> (m,), (m, 3) or (m, 3, 3) values


@dataclass
class OutputRequest:
    """One ``<node_data>`` / ``<element_data>`` line of the logfile."""

    kind: str                          # "node" | "element"
    variables: list[str]
    data: str                          # the data string as written (for ``Data = ...``)
    items: np.ndarray | None = None    # 0-based node indices / global element indices; None = all
    file: str | None = None
    delim: str = " "
    name: str | None = None
    comments: bool = True
    fmt: str | None = None


@dataclass
class PlotRequest:
    """``<plotfile>``: the variables FEBio's plot file stores (none = FEBio's defaults) and its zlib flag."""

    variables: list[tuple[str, int | None]] = field(default_factory=list)  # (type, deck line)
    compression: int = 0
    file: str | None = None
    type: str = "febio"      # "vtk": FEBio's legacy VTK output, which the default plot file does not write


@dataclass
class StepDef:
    """One analysis step: its control block and the BCs/loads defined inside it."""

    name: str
    control: ControlSettings
    fixed: list[FixedBC] = field(default_factory=list)
    prescribed: list[PrescribedBC] = field(default_factory=list)
    loads: list = field(default_factory=list)        # NodalLoad and surface.SurfaceLoad
    rigid_bcs: list[RigidBCDef] = field(default_factory=list)   # the step's <Rigid> constraints
    constraints: list = field(default_factory=list)   # the step's <Constraints> (constraints.LinearConstraintSet)
    linear_constraints: list = field(default_factory=list)   # the step's linear_constraints.LinearConstraint


@dataclass
class SpringDef:
    """One ``<discrete>`` of the ``<Discrete>`` section: the node pairs of a ``<DiscreteSet>`` (0-based,
    first node first) and their discrete material (a ``MatNode`` of the registry's "discrete" classes)."""

    name: str
    pairs: np.ndarray                  # (k, 2) node indices
    material: MatNode
    where: str = ""


@dataclass
class RigidBodyDef:
    """A ``rigid body`` material and what moves with it: the nodes of its elements and of the ``<bc
    type="rigid">`` node sets that name it (0-based, unique), its centre of mass (given or from the elements'
    mass, as FEBio's FERigidBody::UpdateCOM) and its six dofs' constraints (``RigidBCDef``, in deck order)."""

    name: str
    mat_id: int
    nodes: np.ndarray
    center: np.ndarray                   # (3,) centre of mass in the reference configuration
    where: str = ""


@dataclass
class RigidBCDef:
    """One rigid constraint of the ``<Rigid>`` section (or a step's): ``rigid_fixed`` (``dofs``: the fixed
    ones of 0..5 = Rx, Ry, Rz, Ru, Rv, Rw) or a prescribed dof (``rigid_displacement`` 0..2,
    ``rigid_rotation`` 3..5) with value ``scale × lc(t)`` (+ the value at step activation when relative), or
    ``value(curve, t)`` when given (a component of ``rigid_euler_angles``' rotation vector: rigid.EulerAngles)."""

    name: str
    body: str                            # the rigid material's name
    kind: str                            # "fixed" | "prescribed"
    dofs: tuple[int, ...]
    scale: float = 0.0
    lc: int | None = None
    relative: bool = False
    where: str = ""
    value: object = None


@dataclass
class ContactDef:
    """One ``<contact>`` of the ``<Contact>`` section: its type, the surface pair's primary and secondary
    surfaces (names of ``FEModel.surfaces``) and its settings as read (``params``: name -> value)."""

    name: str
    type: str
    primary: str
    secondary: str
    params: dict = field(default_factory=dict)
    where: str = ""
    step: int | None = None            # the analysis step (0-based) it is defined in; None: every step


@dataclass
class FEModel:
    """Everything the solver needs from a deck."""

    path: str
    spec: str
    X: np.ndarray                      # (n_nodes, 3) reference coordinates
    node_ids: np.ndarray               # (n_nodes,) FEBio node ids
    materials: dict[str, MaterialDef]
    domains: list[DomainDef]
    nodesets: dict[str, np.ndarray]
    elemsets: dict[str, np.ndarray]    # name -> global element indices (0-based, domain order)
    load_curves: dict[int, LoadCurve]
    steps: list[StepDef]
    fixed: list[FixedBC] = field(default_factory=list)        # global (Boundary section)
    prescribed: list[PrescribedBC] = field(default_factory=list)
    loads: list = field(default_factory=list)         # NodalLoad and surface.SurfaceLoad
    outputs: list[OutputRequest] = field(default_factory=list)
    log_file: str | None = None        # <logfile file="..."> (main log override)
    plot: PlotRequest = field(default_factory=PlotRequest)
    surfaces: dict[str, list[np.ndarray]] = field(default_factory=dict)  # name -> facets (0-based nodes)
    springs: list[SpringDef] = field(default_factory=list)    # discrete springs (Discrete section)
    rigid_bodies: dict[str, RigidBodyDef] = field(default_factory=dict)   # by material name
    rigid_bcs: list[RigidBCDef] = field(default_factory=list)  # global <Rigid> constraints
    contacts: list[ContactDef] = field(default_factory=list)  # the <Contact> section
    constraints: list = field(default_factory=list)   # the <Constraints> section (constraints.LinearConstraintSet)
    linear_constraints: list = field(default_factory=list)   # <bc type="linear constraint"> (linear_constraints.py)
    #: While a continuation solves (solver/fast.py): (t0, t_end, {lc: value at the start}); every load
    #: controller then ramps linearly from its start value to its deck value at t_end (see curve_value).
    ramp: tuple | None = None

    @property
    def n_nodes(self) -> int:
        return len(self.X)

    @property
    def n_elements(self) -> int:
        return sum(len(d.conn) for d in self.domains)

    def elem_ids(self) -> np.ndarray:
        """(n_el,) FEBio ids of all elements in domain order (the global element order)."""
        if not self.domains:
            return np.zeros(0, dtype=np.int64)
        return np.concatenate([d.elem_ids for d in self.domains])

    def curve_value(self, lc: int | None, t: float) -> float:
        """lc(t), or 1 when no curve is attached (a constant parameter). During a continuation (``ramp``)
        the line from the controller's start value (the start's, else the deck's at t0) at t0 to the deck's
        value at t_end: what every reader of a curve sees, the numpy laws' parameters included."""
        if lc is None:
            return 1.0
        curve = self.load_curves[lc]
        if self.ramp is None:
            return curve.value(t)
        t0, t1, begin = self.ramp
        lam = (t - t0) / (t1 - t0) if t1 != t0 else 1.0
        b = begin.get(lc, curve.value(t0))
        return b + (curve.value(t1) - b) * lam
