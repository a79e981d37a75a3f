"""What one process keeps between solves of many decks on one mesh (a study's runs): :class:`SolverCache`.

The runs of a study share the mesh, the materials' structure and the boundary conditions; only the
activation levels differ. A worker that solves many of them with one ``SolverCache``
(``SolveOptions.cache``) builds once:

* the :class:`~tonguepipe.solver.mechanics.Mechanics` (reference gradients, CSR pattern of K_ff/K_fp,
  scatter maps: 2.9 s at 46k nodes), keyed by a hash of everything it is built from (coordinates,
  connectivity, fibres, material constants, free/prescribed masks), so a deck that differs in any of
  them gets its own;
* one :class:`~tonguepipe.solver.linsolve.LinearSolver` (Pardiso's ordering and symbolic analysis once);
* a :class:`~tonguepipe.solver.feb.memo.DeckMemo`: a run deck that differs from the last one only in its
  load curves is not parsed again (its ``from=`` model is checked by content digest).

Every run still factors its own tangents: a factor inherited from the worker's last run (another run's
equilibrium) was tried as the start of the next run's BFGS and measured slower than a fresh tangent at
the run's own start state (its first steps overshoot into inverted elements; docs/performance.md).

Memory stays bounded: one Mechanics and one linear solver, of the last mesh seen (a new key replaces them).
Only the fast strategy uses a cache; FEBio's path (``strategy="exact"``) always starts afresh.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass

import numpy as np

from .feb.memo import DeckMemo


@dataclass
class CacheStats:
    """How often the cache saved work (over its life)."""

    mechanics_built: int = 0
    mechanics_reused: int = 0

    def as_dict(self) -> dict:
        return dict(self.__dict__)


class SolverCache:
    """A worker's Mechanics and linear solver, for one mesh at a time (see module docstring)."""

    def __init__(self, *, single: bool = True):
        self.single = single
        self.stats = CacheStats()
        self._built: tuple[str, object] | None = None   # (mechanics_key, the Mechanics built from it)
        self._lin = None
        self.decks = DeckMemo()     # run decks that differ only in their load curves: read once

    # ------------------------------------------------------------------ Mechanics
    def mechanics(self, X, domains, free, prescribed, build):
        """The Mechanics of these inputs: the cached one when its key matches, else ``build()`` (kept)."""
        key = mechanics_key(X, domains, free, prescribed)
        if self._built is not None and self._built[0] == key:
            self.stats.mechanics_reused += 1
            # the domains were prepared on the cached objects; the new run's Domain objects are equal
            return self._built[1]
        self.forget()
        mech = build()
        self._built = (key, mech)
        self.stats.mechanics_built += 1
        return mech

    @property
    def key(self) -> str | None:
        """The key of the cached Mechanics (None when there is none)."""
        return None if self._built is None else self._built[0]

    # ------------------------------------------------------------------ linear solver
    def linear_solver(self, symmetric: bool, node_of_eq):
        """The cache's LinearSolver (made on first use; Pardiso, single precision if ``single``)."""
        from .linsolve import LinearSolver, PardisoOptions

        if self._lin is None or self._lin.symmetric != symmetric:
            if self._lin is not None:
                self._lin.release()
            self._lin = LinearSolver("auto", symmetric=symmetric, node_of_eq=node_of_eq,
                                     options=PardisoOptions(single=self.single))
        return self._lin

    def owns(self, lin) -> bool:
        return lin is not None and lin is self._lin

    def forget(self) -> None:
        """Drop everything (the memory goes now)."""
        if self._lin is not None:
            self._lin.release()
        self._lin = None
        self._built = None


def mechanics_key(X, domains, free, prescribed) -> str:
    """A hash of everything a Mechanics is built from (arrays by content, material constants by value)."""
    h = hashlib.blake2b(digest_size=16)

    def arr(a) -> None:
        if a is None:
            h.update(b"-")
            return
        a = np.ascontiguousarray(a)
        h.update(str((a.dtype.str, a.shape)).encode())
        h.update(a.data)

    arr(X)
    arr(np.asarray(free, bool))
    arr(np.asarray(prescribed, bool))
    for d in domains:
        h.update(repr((d.name, d.elem_type, d.formulation, d.ut4_alpha, d.ut4_iso_stab, d.material)).encode())
        arr(d.conn)
        arr(d.fibres)
        arr(d.ut4_node_fibre)
    return h.hexdigest()
