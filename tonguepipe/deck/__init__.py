"""FEBio decks (spec 4.0): the shared model of a (mesh, scheme) and one small run deck per pattern.

Library: :func:`write_run_deck` (docs/INTERFACES.md §3), :func:`write_model_dir` (a model folder from an
Assignment), :func:`build_model_dir` (mesh + anatomy + scheme -> model folder, what `tonguepipe assign` runs), :func:`read_deck` (our decks back to arrays), :func:`check_deck` / :func:`validate_deck`.
Imported lazily so that ``import tonguepipe.deck`` stays cheap.
"""

from __future__ import annotations


def __getattr__(name: str):
    if name == "write_run_deck":
        from .run import write_run_deck

        return write_run_deck
    if name in ("write_model_dir", "build_model_dir"):
        from . import model_dir

        return getattr(model_dir, name)
    if name == "read_deck":
        from .reader import read_deck

        return read_deck
    if name in ("check_deck", "validate_deck"):
        from . import validate

        return getattr(validate, name)
    raise AttributeError(name)


__all__ = ["build_model_dir", "check_deck", "read_deck", "validate_deck", "write_model_dir", "write_run_deck"]
