"""The strategy names a study can choose (``study create/run --strategy``), the one list of them.

The solver's own strategies (FEBio's path ``exact``, issue 10's per-run ``fast``: one deck at a time,
:data:`tonguepipe.solver.STRATEGIES`) and the study-level ``family`` strategy of this package (issue
11), which solves a study's runs together. ``cli/choices.py`` mirrors this list as an Enum, checked equal
by tests/test_cli_conventions.py.
"""

from __future__ import annotations

from tonguepipe.solver import STRATEGIES as SOLVER_STRATEGIES

FAMILY = "family"
STRATEGIES = (*SOLVER_STRATEGIES, FAMILY)
#: What a study runs with when nobody says (issue 24): the fastest strategy whose answers are converged
#: solutions of each run's own deck, checked by a verification sample (tonguepipe.dispatch.verify).
DEFAULT_STRATEGY = FAMILY


def default_strategy(backend: str = "bundled") -> str:
    """The strategy of a study whose user named none: the family strategy on the bundled solver; FEBio
    itself has only its own path."""
    return DEFAULT_STRATEGY if backend == "bundled" else "exact"
