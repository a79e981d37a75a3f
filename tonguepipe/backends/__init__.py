"""Solver backends: one interface (:mod:`.base`), one module per solver, and the registry below.

The registry lives here, not in :mod:`.base`, so that the solver modules import the interface and the
interface imports no solver (no import circle).
"""

from __future__ import annotations

from .base import Backend

#: The names ``--backend`` accepts.
BACKENDS = ("bundled", "febio")


def get_backend(name: str, **options) -> Backend:
    """The backend registered under ``name`` (bundled, febio); :class:`DispatchError` if unknown."""
    from tonguepipe.errors import DispatchError

    if name == "bundled":
        from .bundled import BundledBackend

        return BundledBackend(**options)
    if name == "febio":
        from .febio import FebioBackend

        return FebioBackend(**options)
    raise DispatchError(f"unknown backend {name!r}; known: {', '.join(BACKENDS)}")


__all__ = ["BACKENDS", "Backend", "get_backend"]
