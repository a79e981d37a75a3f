"""Rigid bodies as FEBio has them (``FERigidBody``, ``FERigidSolver``, ``RigidBC``): a ``rigid body``
material's nodes, and the nodes a ``<bc type="rigid">`` attaches to it, move with the body,

    u(X, t) = r(t) + (R(θ(t)) − I)(X − c),

r the translation of the centre of mass c and θ the rotation vector (R its Rodrigues rotation). The six
dofs (Rx, Ry, Rz, Ru, Rv, Rw) are fixed (``rigid_fixed``) or prescribed (``rigid_displacement``,
``rigid_rotation``). FEBio hands a prescribed rigid increment to the free equations as it does a
prescribed nodal one (FERigidSolver::PrepStep puts it in ``ui``; the rigid stiffness gives F_d = −K·ui), so
a body whose six dofs are all fixed or prescribed is, for the free equations, exactly a set of prescribed
nodal displacements: that is how this module drives it, and why the counters are FEBio's.

A body with a free dof (its motion an unknown of the solve) is refused with a one-line error naming the
deck, the body and the dofs. A rotation prescribed about several axes (``rigid_rotation`` per axis,
``rigid_rotation_vector``, ``rigid_euler_angles``) is the total rotation vector θ: FEBio's FERigidSolverNew
sets a body whose three rotations are all prescribed or fixed to quatd(θ) at every update (its m_bpofr), so
R(θ) above is FEBio's rotation (tests/data/febio/features/rigid_rotation_vector).

Reaction force and moment of a body (FEBio's ``m_Fr``, ``m_Mr``): the sum of the internal forces at its
nodes and their moment about the body's current centre of mass (:func:`reactions`).
"""

from __future__ import annotations

import numpy as np

from . import elements
from .fe_model import FebInputError, FEModel, RigidBCDef, StepDef

DOF_NAMES = ("Rx", "Ry", "Rz", "Ru", "Rv", "Rw")


def center_of_mass(X: np.ndarray, parts: list, rho: float, nodes: np.ndarray) -> np.ndarray:
    """Mass centre of a body's elements (Gauss quadrature of ρ·X, as FEBio's FERigidBody::UpdateCOM);
    the mean of its nodes when it has no elements (a body of attached node sets only)."""
    m_tot, mx = 0.0, np.zeros(3)
    for conn, etype in parts:
        if not len(conn):
            continue
        Xe = X[conn]
        _, w0 = elements.reference_gradients(Xe, etype)          # (m, ngp) det·w
        Xq = np.einsum("qa,mai->mqi", elements.shape_values(etype), Xe)
        m_tot += rho * float(w0.sum())
        mx += rho * np.einsum("mq,mqi->i", w0, Xq)
    if m_tot > 0:
        return mx / m_tot
    return X[nodes].mean(axis=0)


def rotation_matrix(theta: np.ndarray) -> np.ndarray:
    """Rodrigues: the rotation by |θ| about θ/|θ|."""
    a = float(np.linalg.norm(theta))
    if a == 0.0:
        return np.eye(3)
    k = theta / a
    K = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + np.sin(a) * K + (1.0 - np.cos(a)) * (K @ K)


class RigidMotion:
    """The prescribed motion of the rigid bodies in one analysis step.

    ``nodes``: every rigid node (sorted); ``values(t)`` (len(nodes), 3) their displacements at t.
    ``start`` maps a body to its six dof values at the start of the step (relative constraints add them).
    """

    def __init__(self, model: FEModel, step: StepDef, start: dict[str, np.ndarray]):
        self.model = model
        self.bodies = list(model.rigid_bodies.values())
        bcs = model.rigid_bcs + step.rigid_bcs
        self.presc: dict[str, list[RigidBCDef | None]] = {}
        self.start = {b.name: start.get(b.name, np.zeros(6)) for b in self.bodies}
        for b in self.bodies:
            self.presc[b.name] = _dof_constraints(model, b.name, [c for c in bcs if c.body == b.name])
        for c in bcs:
            if c.body not in model.rigid_bodies:
                raise FebInputError(f"{model.path}: rigid constraint {c.name!r}: rigid body {c.body!r} "
                                    "has no elements and no attached nodes")
        self.nodes = (np.unique(np.concatenate([b.nodes for b in self.bodies])) if self.bodies
                      else np.zeros(0, np.int64))

    def dofs(self, name: str, t: float) -> np.ndarray:
        """The six dof values (translation, rotation vector) of body ``name`` at t."""
        q = np.zeros(6)
        for j, c in enumerate(self.presc[name]):
            if c is not None:
                v = c.scale * self.model.curve_value(c.lc, t) if c.value is None else c.value(self.model.curve_value, t)
                q[j] = v + (self.start[name][j] if c.relative else 0.0)
        return q

    def values(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """(nodes (k,), u (k, 3)) of every body at t; a node shared by two bodies takes the later one."""
        if not self.bodies:
            return np.zeros(0, np.int64), np.zeros((0, 3))
        ns, us = [], []
        for b in self.bodies:
            q = self.dofs(b.name, t)
            R = rotation_matrix(q[3:])
            d = self.model.X[b.nodes] - b.center
            ns.append(b.nodes)
            us.append(q[:3] + d @ (R - np.eye(3)).T)
        return np.concatenate(ns), np.concatenate(us)

    def increment(self, t_old: float, t: float, u_old: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(nodes, Δu (k, 3)): FEBio's linearised rigid increment Δr + Δθ × (x − c) at the start state
        (FERigidSolver::RigidStiffness relates a rigid node to its body by a = x − c), which is what
        the prescribed-displacement force F_d = −K·Δu of the first iteration sees; the updates after it
        place the nodes exactly."""
        if not self.bodies:
            return np.zeros(0, np.int64), np.zeros((0, 3))
        ns, us = [], []
        for b in self.bodies:
            q0, q1 = self.dofs(b.name, t_old), self.dofs(b.name, t)
            dq = q1 - q0
            a = self.model.X[b.nodes] + u_old[b.nodes] - (b.center + q0[:3])
            ns.append(b.nodes)
            us.append(dq[:3] + np.cross(dq[3:], a))
        return np.concatenate(ns), np.concatenate(us)

    def end_state(self, t: float) -> dict[str, np.ndarray]:
        return {b.name: self.dofs(b.name, t) for b in self.bodies}


def _dof_constraints(model: FEModel, name: str, bcs: list[RigidBCDef]) -> list[RigidBCDef | None]:
    """Per dof, the constraint that prescribes it (None: fixed); a free dof is an input error."""
    fixed = [False] * 6
    presc: list[RigidBCDef | None] = [None] * 6
    for c in bcs:
        for j in c.dofs:
            if c.kind == "fixed":
                fixed[j] = True
            else:
                presc[j] = c
    free = [DOF_NAMES[j] for j in range(6) if not fixed[j] and presc[j] is None]
    if free:
        raise FebInputError(f"{model.path}: rigid body {name!r}: dof(s) {', '.join(free)} are free; the "
                            "bundled solver moves rigid bodies whose six dofs are all fixed or prescribed")
    return [None if presc[j] is None else presc[j] for j in range(6)]


class EulerAngles:
    """FEBio's ``rigid_euler_angles`` (FERigidEulerAngles, convention ZXY): the rotation vector of
    quatd::SetEuler(Ex, Ey, Ez) (degrees, each × its lc), component ``i`` of it (FEBio prescribes the three)."""

    def __init__(self, angles, lcs, i: int):
        self.angles, self.lcs, self.i = angles, lcs, i

    def __call__(self, curve, t: float) -> float:
        X, Y, Z = (a * (1.0 if lc is None else curve(lc, t)) * (np.pi / 180.0)
                   for a, lc in zip(self.angles, self.lcs, strict=True))
        return float(euler_rotation_vector(X, Y, Z)[self.i])


def euler_rotation_vector(X: float, Y: float, Z: float) -> np.ndarray:
    """quatd::SetEuler(X, Y, Z) (radians), then GetRotationVector: unit(x, y, z) × 2 atan2(|(x, y, z)|, w)."""
    cz, sz = np.cos(Z * 0.5), np.sin(Z * 0.5)
    cx, sx = np.cos(X * 0.5), np.sin(X * 0.5)
    cy, sy = np.cos(Y * 0.5), np.sin(Y * 0.5)
    w = cz * cx * cy + sz * sx * sy
    v = np.array([cz * sx * cy - sz * cx * sy, cz * cx * sy + sz * sx * cy, sz * cx * cy - cz * sx * sy])
    n = np.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    return (v / n if n != 0 else v) * (np.arctan2(n, w) * 2.0)


def reactions(model: FEModel, f_int: np.ndarray, u: np.ndarray, motion: RigidMotion, t: float) -> dict:
    """Per body (Fx, Fy, Fz, Mx, My, Mz): the internal forces at its nodes and their moment about the
    current centre of mass."""
    out = {}
    for b in model.rigid_bodies.values():
        F = f_int[b.nodes].sum(axis=0)
        c = b.center + motion.dofs(b.name, t)[:3]
        M = np.cross(model.X[b.nodes] + u[b.nodes] - c, f_int[b.nodes]).sum(axis=0)
        out[b.name] = np.concatenate([F, M])
    return out
