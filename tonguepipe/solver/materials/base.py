"""The numpy material framework: a law evaluates Cauchy stress and FEBio's spatial tangent on a stack of
material points; composite laws (mixtures, viscoelastic, damage, prestrain) call the laws inside them.

A law is built from a :class:`~tonguepipe.solver.fe_model.MatNode` (the deck's ``<material>`` element as
read) by :func:`tonguepipe.solver.materials.build.build_law`. The points carry everything FEBio's material
point offers a law: F and J, the local axes Q of the parent (FEBio's ``GetLocalCS``: the element's
``mat_axis`` times every enclosing material's own ``mat_axis``), the reference position of each point and the
reference nodes of its element (for generated fibres), the time and step of the evaluation, and the
committed history of each law that keeps one.

Uncoupled laws (``uncoupled = True``, FEBio's FEUncoupledMaterial) return the deviatoric stress σ̃ and
tangent 𝕔̃; the element adds the pressure U′(J) (or the three-field p̄) with the top-level k and
pressure_model. Shapes: F (N, 3, 3), σ (N, 3, 3), 𝕔 (N, 3, 3, 3, 3), Voigt order is FEBio's.

History (``has_state``): the law reads its committed state from ``mp.state[self]`` (the values at the end of
the last converged step) and ``commit(mp)`` writes the new state after a step converged, as FEBio's
material points update at the start of the next step (a failed attempt commits nothing, so a retry starts
from the same state, as FEBio's restore from its dump).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..fe_model import MappedValue
from .tensors import I3


@dataclass(frozen=True, eq=False)
class Placement:
    """Where a domain's points are and the element data there (each (N, ...) or None)."""

    Q: np.ndarray | None = None       # (N, 3, 3) local axes of the parent (None: the identity)
    X0: np.ndarray | None = None      # (N, 3) reference position of each point (FEBio m_r0)
    Xe: np.ndarray | None = None      # (N, nen, 3) reference coordinates of each point's element nodes
    fibre: np.ndarray | None = None   # (N, 3) the domain's fiber ElementData at each point (type="user"/"map")
    maps: dict | None = None          # named ElementData at each point: name -> (N, ...)


@dataclass(frozen=True, eq=False)
class StepContext:
    """What the solver's step tells the laws beside the time: the last converged F, the integrator, the attempt."""

    F_prev: np.ndarray | None = None  # (N, 3, 3) F at the end of the last converged step (rate laws)
    newmark: tuple = (0.25, 0.5)      # the solver's β, γ (FEBio's viscous tangents)
    attempt: int | None = None        # the step attempt (Mechanics.set_time): laws may keep trial state within one


_NOWHERE = Placement()
_NO_STEP = StepContext()


class Points:
    """A stack of N material points of one domain (see the module docstring)."""

    def __init__(self, F: np.ndarray, *, J: np.ndarray | None = None, t: float = 0.0, dt: float = 0.0,
                 state: dict | None = None, place: Placement = _NOWHERE, step: StepContext = _NO_STEP):
        self.F = F
        self.J = np.linalg.det(F) if J is None else J
        self.n = len(F)
        self.Q = np.broadcast_to(I3, F.shape) if place.Q is None else place.Q
        self.X0 = place.X0
        self.Xe = place.Xe
        self.fibre = place.fibre
        self.t = t
        self.dt = dt
        self.state = {} if state is None else state
        self.F_prev = step.F_prev
        self.newmark_beta, self.newmark_gamma = step.newmark
        self.maps = {} if place.maps is None else place.maps
        self.attempt = step.attempt
        self.n0 = None      # (N, 3) global fibre of each point, set by a continuous fibre distribution

    def take(self, rows: np.ndarray, **changes) -> Points:
        """The points ``rows`` (indices, repeats allowed) with some fields replaced (e.g. F of each row)."""
        new = object.__new__(Points)
        new.__dict__.update(self.__dict__)
        for k in ("F", "J", "Q", "X0", "Xe", "fibre", "F_prev", "n0"):
            v = getattr(self, k)
            if v is not None and k not in changes:
                setattr(new, k, np.asarray(v)[rows])
        new.maps = {k: np.asarray(v)[rows] for k, v in self.maps.items()}
        new.n = len(rows)
        new.state = {}
        new.__dict__.update(changes)
        if "F" in changes and "J" not in changes:
            new.J = np.linalg.det(changes["F"])
        return new

    def derive(self, **changes) -> Points:
        """The same points with some fields replaced (e.g. a sub-law's F or axes)."""
        new = object.__new__(Points)
        new.__dict__.update(self.__dict__)
        if "F" in changes and "J" not in changes:
            changes["J"] = np.linalg.det(changes["F"])
        new.__dict__.update(changes)
        return new


class Law:
    """Base of the numpy laws. Subclasses set ``uncoupled`` and implement ``stress_tangent``."""

    uncoupled = False
    has_state = False

    def __init__(self, node, build):
        self.node = node
        self.name = node.type
        self._curve = build.curve   # lc id, t -> value
        self.axis = None        # the law's own mat_axis valuator (None: the parent's axes)
        if "mat_axis" in node.props:
            self.axis = build.valuator(node.props["mat_axis"][0], "mat_axis")

    # -- parameters ---------------------------------------------------------------------------
    def param(self, name: str, default: float | None = None) -> float:
        """A constant parameter (its load curve, if any, is read with ``value``)."""
        p = self.node.params.get(name)
        if p is None:
            if default is None:
                default = _registry_default(self.node, name)
            return float(default)
        return float(p[0])

    def value(self, name: str, mp: Points, default: float | None = None) -> float:
        """A parameter at the time of the evaluation: nominal × lc(t) when it carries a load curve."""
        p = self.node.params.get(name)
        if p is None:
            return float(default if default is not None else _registry_default(self.node, name))
        v, lc = p
        return float(v) if lc is None else float(v) * self._curve(lc, mp.t)

    def field(self, name: str, mp: Points, default=None, node=None) -> np.ndarray:
        """A parameter that may be mapped (``type="map"``): its value at each point, (N, ...) for a map
        (named ElementData), else the constant (× lc(t)) broadcast over the points. ``node``: a property's
        node (default this law's)."""
        node = self.node if node is None else node
        p = node.params.get(name)
        if p is not None and isinstance(p[0], MappedValue):
            if p[0].name not in mp.maps:
                raise ValueError(f"{node.where}: no ElementData {p[0].name!r} for parameter {name!r}")
            return mp.maps[p[0].name]
        if p is None:
            v = np.asarray(default if default is not None else _registry_default(node, name), float)
        else:
            v = np.asarray(p[0], dtype=float)
            if p[1] is not None:
                v = v * self._curve(p[1], mp.t)
        return np.broadcast_to(v, (mp.n,) + v.shape)

    # -- geometry -----------------------------------------------------------------------------
    def local_axes(self, mp: Points) -> np.ndarray:
        """FEBio's GetLocalCS: the parent's axes times this law's own mat_axis."""
        if self.axis is None:
            return mp.Q
        return mp.Q @ self.axis(mp)

    # -- the law ------------------------------------------------------------------------------
    def stress_tangent(self, mp: Points, want_c: bool = True):
        raise NotImplementedError

    def stress(self, mp: Points) -> np.ndarray:
        return self.stress_tangent(mp, False)[0]

    def energy(self, mp: Points) -> np.ndarray:
        """Strain energy density per reference volume (the tests derive the stress from it)."""
        raise NotImplementedError(f"{self.name}: no strain energy")

    def init_state(self, mp: Points) -> None:
        """Put the state at the reference configuration into ``mp.state`` (history laws)."""

    def commit(self, mp: Points) -> None:
        """Store the state of the converged step (history laws)."""

    def children(self) -> list[Law]:
        return []

    def child_points(self, mp: Points) -> Points:
        """The points the laws inside this one see (a mixture passes its local axes on)."""
        return mp

    def init_state_tree(self, mp: Points) -> None:
        """init_state of this law and every law inside it."""
        if self.has_state:
            self.init_state(mp)
        for c in self.children():
            c.init_state_tree(self.child_points(mp))

    def commit_tree(self, mp: Points) -> None:
        """commit of this law and every law inside it (outer laws first: they read the inner laws'
        committed state of the step that converged, as FEBio's material points update in that order)."""
        if self.has_state:
            self.commit(mp)
        for c in self.children():
            c.commit_tree(self.child_points(mp))

    def walk(self):
        """This law and every law inside it."""
        yield self
        for c in self.children():
            yield from c.walk()



class HistoryLaw(Law):
    """A law with history around its ``elastic`` law (``self.base``): viscoelastic, damage, reactive
    viscoelastic, reactive plasticity; its tangent is FEBio's, not the consistent one."""

    has_state = True
    consistent_tangent = False

    def __init__(self, node, build):
        super().__init__(node, build)
        self.base = build.law(node.props["elastic"][0])


class FibreLaw(Law):
    """A law with a ``fiber`` property (a vec3 valuator): its unit reference fibre a0 = Q · unit(fiber). As the
    fibre of a continuous fibre distribution (categories ``fiber``, ``uncoupled fiber``: FEBio's FEFiberMaterial,
    no fiber property) its fibre is the distribution's direction of each point, ``mp.n0``."""

    def __init__(self, node, build):
        super().__init__(node, build)
        self.fiber = build.valuator(node.props["fiber"][0], "fiber") if "fiber" in node.props else None

    def fibre_direction(self, mp: Points) -> np.ndarray:
        """a0 = Q · unit(fiber) per point (FEBio's FEElasticFiberMaterial::FiberVector, with GetLocalCS)."""
        if self.fiber is None:
            if mp.n0 is None:
                raise ValueError(f"{self.node.where}: {self.name} has no fiber (it is a fibre of a distribution)")
            return mp.n0
        f = self.fiber(mp)
        f = f / np.linalg.norm(f, axis=1, keepdims=True)
        return np.einsum("nij,nj->ni", self.local_axes(mp), f)

def trial_state(law: Law, mp: Points, fresh):
    """The state a law with history works on in this step attempt: built by ``fresh()`` at the attempt's first
    evaluation and kept (under ``(law, "trial")``) for its later ones; points without an attempt (tests) get a
    fresh one every time."""
    key = (law, "trial")
    got = mp.state.get(key)
    if mp.attempt is not None and got is not None and got[0] == mp.attempt:
        return got[1]
    work = fresh()
    if mp.attempt is not None:
        mp.state[key] = (mp.attempt, work)
    return work


def _registry_default(node, param: str) -> float:
    """FEBio's default of a parameter the deck leaves out (materials/registry.py)."""
    from .registry import info

    ci = info(node.type, node.category or None)
    if ci is None or param not in ci.params:
        raise KeyError(f"{node.type}: no parameter {param!r}")
    return float(ci.params[param].default)
