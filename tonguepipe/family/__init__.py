"""The family strategy (issue 11): a study's runs solved as one family, not one by one.

The runs of a study are quasi-static hyperelastic equilibria of one model that differ only in their
activation levels, and such an equilibrium has no load-path memory: run B can be reached from run A's
solved state by ramping the activations from A's levels to B's, a far shorter path than FEBio's ramp from
zero. The family strategy solves each run that way from the nearest solved run in control space, to the
deck's own convergence tests plus ‖sΔu‖ ≤ 1e-6‖u‖: the answer is a converged FE solution of the run's own
deck, not a surrogate (docs/performance.md has the measurements). What is solver numerics (the
continuation itself, :class:`tonguepipe.solver.fast.Continuation`) stays in the solver; what is study-level
is here, one module per concern:

* :mod:`.strategies`: the strategy names a study can choose (the one list) and the default;
* :mod:`.schedule`: the order in which a study's runs are solved (every target dispatches in it);
* :mod:`.basis`: the solved-run basis (:class:`~.basis.SolvedRuns`: the fields of a study's ok runs, read
  from disk and grown as runs finish), the start choice (:meth:`~.basis.SolvedRuns.nearest`) and the
  predictors;
* :mod:`.costs`: the switch costs that break ties between equally near starts;
* :mod:`.worker`: a worker process's state per study (basis, solver cache, model), found through the
  layout (:func:`tonguepipe.layout.study.run_of_deck`);
* :mod:`.plan`: one run's start and solve options (:class:`~.plan.FamilyOptions`);
* :mod:`.solve`: one run solved in this process: plan, solve, fall back, grow the basis, name the path
  (what the bundled backend calls).

Layer: above :mod:`tonguepipe.studies` and :mod:`tonguepipe.deck` (it reads studies and their decks' curve
numbering), below :mod:`tonguepipe.backends` and :mod:`tonguepipe.dispatch` (which run it); pyproject.toml's
import-linter contract. Importing this package loads nothing but the names below (cheap for the CLI).
"""

from .strategies import DEFAULT_STRATEGY, FAMILY, STRATEGIES, default_strategy

__all__ = ["DEFAULT_STRATEGY", "FAMILY", "STRATEGIES", "default_strategy"]
