"""FEBio's surface constraints ``symmetry plane`` and ``fixed normal displacement`` (FEBioMech/FESymmetryPlane.cpp,
FEFixedNormalDisplacement.cpp): one linear constraint per node of the surface, c = n·u = 0, n the node's unit
normal when the constraint is activated (FESurface::UpdateNodeNormals at the current positions), enforced as
FECore's FELinearConstraintSet does by a penalty ε with augmented Lagrangian multipliers λ (``laugon`` 1, the
default; 0 a penalty only; FEBio's Lagrange-multiplier method 2 is not read):

* force on each node, with the internal-force sign: (λ + ε c) n (FEBio's LoadVector subtracts it from R;
  there c without ``rhs``, as FEBio has it);
* stiffness block ε n⊗n;
* augmentation (after a converged iteration): with c' = c − rhs, L0 = |λ|, L1 = |λ + ε c'|, converged when
  |L1 − L0|/L1 ≤ tol (|L1 − L0| when L1 = 0), or at ``maxaug`` augmentations, never before ``minaug``;
  otherwise λ += ε c'.

The multipliers live across time steps; the time stepper saves and restores them with a retried step.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy import sparse

KINDS = ("symmetry plane", "fixed normal displacement")


@dataclass
class LinearConstraintSet:
    name: str
    nodes: np.ndarray                    # (k,) the surface's nodes (0-based)
    facets: list                         # the surface's facets (0-based node rows), for the normals
    eps: float = 1.0                     # penalty ε (force per length)
    tol: float = 0.1                     # augmentation tolerance on |L1 − L0| / L1
    rhs: float = 0.0                     # the constraint's right-hand side (c' = c − rhs in augmentations)
    minaug: int = 0                      # augmentations at least
    maxaug: int = 50                     # augmentations at most
    laugon: int = 1                      # 1: augmented Lagrangian, 0: penalty only
    set_id: int = 1                      # FEBio's running number of the set (its augmentation log line)
    normals: np.ndarray | None = None    # (k, 3), fixed at activation
    lam: np.ndarray = field(default_factory=lambda: np.zeros(0))

    @property
    def augmented(self) -> bool:
        return self.laugon == 1

    def reset(self) -> None:
        """Before a run: not yet activated (a model solved again starts from λ = 0)."""
        self.normals = None
        self.lam = np.zeros(0)

    def activate(self, x: np.ndarray, rigid_nodes: np.ndarray) -> None:
        """FEBio's Activate (once): the node normals at the current positions x, λ = 0; the nodes of rigid
        bodies get no constraint (FEBio skips a node whose m_rid is set)."""
        from .prescribed import node_normals

        if self.normals is None:
            normals = node_normals(x, self.facets, self.nodes)
            keep = ~np.isin(self.nodes, rigid_nodes)
            self.nodes, self.normals = self.nodes[keep], normals[keep]
            self.lam = np.zeros(len(self.nodes))

    def _c(self, u: np.ndarray) -> np.ndarray:
        n, d = self.normals, u[self.nodes]
        return n[:, 0] * d[:, 0] + n[:, 1] * d[:, 1] + n[:, 2] * d[:, 2]

    def forces(self, u: np.ndarray, want_K: bool):
        """(f (n_nodes, 3) with the internal-force sign, K (3n, 3n) COO or None)."""
        f = np.zeros_like(u)
        f[self.nodes] = (self.lam + self.eps * self._c(u))[:, None] * self.normals
        if not want_K:
            return f, None
        dof = 3 * self.nodes[:, None] + np.arange(3)                              # (k, 3)
        blocks = self.eps * np.einsum("ki,kj->kij", self.normals, self.normals)
        rows = np.repeat(dof, 3, axis=1).ravel()
        cols = np.tile(dof, (1, 3)).ravel()
        n3 = 3 * len(u)
        return f, sparse.coo_matrix((blocks.ravel(), (rows, cols)), shape=(n3, n3))

    def augment(self, naug: int, u: np.ndarray) -> tuple[bool, str]:
        if not self.augmented:
            return True, ""
        c = self._c(u) - self.rhs
        lam = self.lam + self.eps * c
        L0, L1 = float(np.sqrt(self.lam @ self.lam)), float(np.sqrt(lam @ lam))
        p = abs((L1 - L0) / L1) if L1 != 0 else abs(L1 - L0)
        text = f"linear constraint set {self.set_id}: {L0:15.7g} {abs(L1 - L0):15.7g} {abs(self.tol * L1):15.7g}\n"
        conv = p <= self.tol
        if self.maxaug >= 0 and naug >= self.maxaug:
            conv = True
        if naug < self.minaug:
            conv = False
        if not conv:
            self.lam = lam
        return conv, text


def evaluate(sets: list, u: np.ndarray, want_K: bool):
    """The sets' forces (internal-force sign) and stiffness at u: (f, K COO or None)."""
    f = np.zeros_like(u)
    Ks = []
    for s in sets:
        fs, Ks_ = s.forces(u, want_K)
        f += fs
        if Ks_ is not None:
            Ks.append(Ks_)
    return f, (sum(Ks[1:], Ks[0]) if Ks else None)
