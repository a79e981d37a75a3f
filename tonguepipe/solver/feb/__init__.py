"""Reader of FEBio ``.feb`` decks: spec 4.0 (and 3.0) and spec 2.5 (docs/design/deck-conventions.md §3), one module per deck
section as FEBio's importer has one class per section.

``read_feb(path) -> FEModel``. Anything outside the supported subset raises :class:`FebInputError` naming the
file, the line (lxml's ``sourceline``) and the tag; nothing is silently ignored, except the settings that
change output or performance only (``control.IGNORED_*``).

Paths: ``<Section from="file.feb"/>`` opens the file as given, i.e. relative to the working directory,
as FEBio does; as a convenience, when that fails it falls back to the including deck's folder.
``<Include>file.feb</Include>`` resolves a relative name against the including deck's folder (FEBio
prepends that folder) and splices the included deck's sections in place.

Modules: ``xml`` (parsing, includes, typed values, messages), ``reader`` (the model being built, the
section dispatch, the final checks), and one per section: ``control``, ``material``, ``mesh``,
``meshdomains``, ``meshdata``, ``boundary``, ``loads``, ``loaddata``, ``output``, ``step``.
"""

from __future__ import annotations

import os
from pathlib import Path

from ..fe_model import FebInputError, FEModel
from .meshdomains import axes_from_a_d
from .reader import Reader
from .xml import parse_id_list

__all__ = ["FebInputError", "axes_from_a_d", "parse_id_list", "read_feb"]


def read_feb(path: str | os.PathLike) -> FEModel:
    """Read a spec-4.0 or 2.5 deck. Raises FebInputError with file:line: <tag>: problem."""
    p = Path(path)
    if not p.exists() and p.suffix != ".feb" and Path(str(p) + ".feb").exists():
        p = Path(str(p) + ".feb")   # FEBio adds .feb when it is missing
    if not p.is_file():
        raise FebInputError(f"{path}: input file not found")
    return read_with(Reader(p))


def read_with(reader: Reader) -> FEModel:
    """``reader.read()``, with a malformed deck that slipped past the checks still an input error (never a
    traceback)."""
    try:
        return reader.read()
    except FebInputError:
        raise
    except (ValueError, TypeError, KeyError, IndexError, OverflowError, RecursionError, MemoryError) as exc:
        raise FebInputError(f"{reader.path}: unreadable deck ({type(exc).__name__}: {exc})") from None
