"""A file's place in a folder record: ``deck = Inside(RUN_DECK)`` on a class with a ``folder`` makes
``record.deck`` the path ``record.folder / RUN_DECK``, computed on each access (whether or not it exists).

The folder records of :mod:`.model` and :mod:`.study` (ModelFiles, RunDir, StudyDir) name their files this
way, one line a file, instead of a property each.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any


class Inside:
    """A read-only attribute: the path ``parts`` (joined) inside the record's ``folder``."""

    def __init__(self, *parts: str) -> None:
        self.parts = parts

    def __get__(self, record: Any, owner: type | None = None) -> Path:
        if record is None:   # looked up on the class (help(), introspection): the descriptor itself
            return self  # type: ignore[return-value]
        return record.folder.joinpath(*self.parts)
