"""tonguepipe.solver: a FEBio-compatible nonlinear static solver (imports nothing else from tonguepipe).

Entry points: ``tonguepipe-solve`` / ``python -m tonguepipe.solver`` (FEBio's flags) and
``tonguepipe.solver.api.solve(deck, log=None, plot=None, *, silent=True) -> SolveResult``.
Modules: feb (deck reader), fe_model (model objects), loadcurve, newton (BFGS/Newton, line search),
timestepper (auto time stepper, retries), logfile (FEBio's log format), plot (VTU), and the physics:
mechanics / elements / materials / linsolve / kernels.
"""

#: The solver's strategies for one deck (``-strategy``, ``SolveOptions.strategy``): FEBio's path and issue
#: 10's fast strategy (fast.py). Here, not in fast.py, so that the study-level list that extends it
#: (tonguepipe.family.strategies) is read without loading the solver's numerics.
STRATEGIES = ("exact", "fast")
