"""FEBio's ``linear constraint`` boundary condition (FECore/FELinearConstraint.cpp, FELinearConstraintManager.cpp):
one displacement dof, the parent, follows others, its children,

    u_p = Σ_k a_k u_k + offset,

the a_k (``<child_dof><value>``) and the offset possibly along load curves. FEBio gives the parent no equation
(Activate fixes it) and condenses it out of the system: an element's force on the parent goes to each child times
a_k (AssembleResidual), its stiffness rows and columns likewise (AssembleStiffness: K_cc' += a a' K_pp,
K_ic += a K_ip), a prescribed child hands its increment on through them, and after every update the parent is set
from its children (Update). With T the map from the free equations to the parent-and-free dofs, that is
R_q = Tᵀ R and K_qq = Tᵀ K T: what :class:`Condensed` gives the Newton solver. Nodal loads on a parent are lost,
as in FEBio (FEResidualVector::Assemble(node, dof, f) finds no equation there).

FEBio's step start: the parent is not moved to its constraint before the first update (its F_d has the jump
u_p,new − u_p only for a constraint with a non-zero offset, FELinearConstraintManager::AssembleStiffness; with a
zero offset and a coefficient along a load curve the jump first shows in the first update). So are they here.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import sparse

from .fe_model import FebInputError


@dataclass
class LinearConstraint:
    """One ``<bc type="linear constraint">``: dofs as 3·node + component (0-based)."""

    name: str
    parent: int
    children: np.ndarray           # (k,) child dofs
    values: np.ndarray             # (k,) a_k nominal
    value_lcs: tuple               # (k,) load curve of each a_k (None: constant)
    offset: float = 0.0
    offset_lc: int | None = None
    where: str = ""


def check(model) -> None:
    """What FEBio's Activate refuses, as a deck error at reading: in each step, a parent that another
    boundary condition fixes or prescribes (or a rigid body moves), two constraints on one parent, a child
    that is a parent."""
    rigid = [3 * b.nodes[:, None] + np.arange(3) for b in model.rigid_bodies.values()]
    for step in model.steps:
        links = model.linear_constraints + step.linear_constraints
        if not links:
            continue
        held = set(np.concatenate(rigid + [np.zeros((0, 3), np.int64)]).ravel().tolist())
        for bc in model.fixed + step.fixed:
            held.update((3 * bc.nodes[:, None] + np.array(bc.dofs, np.int64)).ravel().tolist())
        for bc in model.prescribed + step.prescribed:
            held.update((3 * bc.nodes + bc.dof).tolist())
        parents = [lc.parent for lc in links]
        for lc in links:
            if lc.parent in held:
                raise FebInputError(f"{lc.where}: linear constraint {lc.name!r}: its parent dof is fixed or "
                                    "prescribed by another boundary condition")
            if parents.count(lc.parent) > 1:
                raise FebInputError(f"{lc.where}: linear constraint {lc.name!r}: another linear constraint has "
                                    "the same parent dof")
            if np.isin(lc.children, parents).any():
                raise FebInputError(f"{lc.where}: linear constraint {lc.name!r}: a child dof is the parent of a "
                                    "linear constraint")


def _of_mechanics(name: str) -> property:
    return property(lambda self: getattr(self.mech, name), doc=f"the Mechanics' {name}")


class Condensed:
    """The Newton solver's view of a Mechanics whose parent dofs follow their children (module docstring):
    its free equations are the Mechanics' free dofs less the parents; forces and stiffness are condensed."""

    def __init__(self, mech, links: list[LinearConstraint], curve):
        self.mech = mech
        self.links = links
        self.curve = curve
        n3 = 3 * mech.n_nodes
        self.parents = np.array([lc.parent for lc in links], np.int64)
        free = mech.free.ravel()
        q = free.copy()
        q[self.parents] = False
        self.free = q.reshape(mech.free.shape)
        self.prescribed = mech.prescribed
        e_pos = np.full(n3, -1, np.int64)
        e_pos[mech.free_dofs] = np.arange(len(mech.free_dofs))
        q_pos = np.full(n3, -1, np.int64)
        q_dofs = np.flatnonzero(q)
        q_pos[q_dofs] = np.arange(len(q_dofs))
        p_pos = np.full(n3, -1, np.int64)
        p_pos[mech.prescribed_dofs] = np.arange(len(mech.prescribed_dofs))
        self._e_pos, self._q_pos, self._p_pos, self._q_dofs = e_pos, q_pos, p_pos, q_dofs
        self._shape = (len(mech.free_dofs), len(q_dofs), len(mech.prescribed_dofs))
        self._rows = np.concatenate([np.full(len(lc.children), i) for i, lc in enumerate(links)])
        self._cols = np.concatenate([lc.children for lc in links])
        self._time = None
        self._A = None

    # the Mechanics' state the Newton solver reads as it is
    X = _of_mechanics("X")
    surface_force = _of_mechanics("surface_force")
    contacts = _of_mechanics("contacts")
    constraint_sets = _of_mechanics("constraint_sets")

    # ------------------------------------------------------------------ the constraints at the time
    def _coefficients(self):
        """(a of every (link, child) pair, offsets) at the Mechanics' time, computed once per time."""
        t = self.mech.time[0]
        if self._time != t:
            a = np.concatenate([lc.values * np.array([self.curve(c, t) for c in lc.value_lcs])
                                for lc in self.links])
            off = np.array([lc.offset * self.curve(lc.offset_lc, t) for lc in self.links])
            n3 = 3 * self.mech.n_nodes
            self._A = sparse.csr_matrix((a, (self._rows, self._cols)), shape=(len(self.links), n3))
            self._a, self._off, self._time = a, off, t
            self._maps = None
        return self._a, self._off

    def _transforms(self):
        """T (E × q) and S (E × p): the parent-and-free dofs E from the free equations q and the
        prescribed dofs p (u_E = T u_q + S u_p + offsets)."""
        self._coefficients()
        if self._maps is None:
            nE, nq, npr = self._shape
            plain = self._q_dofs
            rows = [self._e_pos[plain]]
            cols = [np.arange(nq)]
            vals = [np.ones(nq)]
            pr = self._e_pos[self.parents[self._rows]]
            free_child = self._q_pos[self._cols] >= 0
            rows.append(pr[free_child])
            cols.append(self._q_pos[self._cols][free_child])
            vals.append(self._a[free_child])
            T = sparse.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                                  shape=(nE, nq))
            pc = self._p_pos[self._cols] >= 0
            S = sparse.csr_matrix((self._a[pc], (pr[pc], self._p_pos[self._cols][pc])), shape=(nE, npr))
            self._maps = (T, S)
        return self._maps

    def complete(self, u: np.ndarray) -> None:
        """FEBio's Update: set each parent from its children (in place)."""
        _, off = self._coefficients()
        flat = u.reshape(-1)
        flat[self.parents] = self._A @ flat + off

    def _fold(self, f: np.ndarray) -> np.ndarray:
        """The parents' forces handed to their children times a_k (FEBio's AssembleResidual)."""
        a, _ = self._coefficients()
        g = f.reshape(-1).copy()
        np.add.at(g, self._cols, a * g[self.parents[self._rows]])
        g[self.parents] = 0.0
        return g.reshape(f.shape)

    # ------------------------------------------------------------------ the Newton solver's interface
    def internal_force(self, u, ascl=None) -> np.ndarray:
        return self._fold(self.mech.internal_force(u, ascl))

    def force_and_stiffness(self, u, ascl=None):
        f, K_ff, K_fp = self.mech.force_and_stiffness(u, ascl)
        T, S = self._transforms()
        g = self._fold(f)
        _, off = self._coefficients()
        if np.any(off != 0.0):       # FEBio's F_d of an inhomogeneous constraint: the parents' jump
            flat = u.reshape(-1)
            jump = np.zeros(self._shape[0])
            jump[self._e_pos[self.parents]] = np.where(off != 0.0, self._A @ flat + off - flat[self.parents], 0.0)
            g.reshape(-1)[self._q_dofs] += T.T @ (K_ff @ jump)
        return g, (T.T @ K_ff @ T).tocsr(), (T.T @ (K_fp + K_ff @ S)).tocsr()

    def stiffness(self, u, ascl=None):
        return self.force_and_stiffness(u, ascl)[1:]
