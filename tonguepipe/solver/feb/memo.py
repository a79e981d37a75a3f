"""Decks that differ only in their load curves, read once: :class:`DeckMemo`.

A study's run decks share everything but their activation curves: the mesh, domains, fibres and
boundary conditions come from one model file through ``from=`` and the Control, Material and Output
sections are the same text in every deck. Parsing that model is most of a deck's read (2–3 s at 46k
nodes). A worker that solves many such decks keeps a ``DeckMemo``: the first deck is read in full; a
later deck whose text outside ``<LoadData>`` is the same, read from the same working directory, and whose
``from=`` files still hold the same bytes (checked by content digest every time, so a model edited
between two runs is read afresh) gets the first deck's model with its own load curves. The answer is the
one a full read gives (tests/test_solver_memo.py solves both and compares).

A deck with ``<Include>`` is always read in full (its included files are not tracked).
"""

from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass, replace
from pathlib import Path

from lxml import etree

from ..fe_model import FebInputError, FEModel
from . import loaddata
from .reader import Reader
from .xml import Ctx, children, parse_file


@dataclass
class _Entry:
    key: bytes
    files: dict[str, bytes]      # resolved from= file -> content digest
    model: FEModel
    curve_refs: list             # (lc id, where) the model's parameters refer to


def file_digest(path: str) -> bytes:
    h = hashlib.blake2b(digest_size=20)
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 22), b""):
            h.update(chunk)
    return h.digest()


def _from_files(path: Path, root) -> list[str] | None:
    """The files the deck's top-level ``from=`` sections resolve to, as the reader resolves them (the
    working directory first, then the deck's folder); None when one cannot be found (a full read says
    why)."""
    out = []
    for el in children(root):
        ref = el.get("from")
        if ref is None:
            continue
        cands = [Path(ref)] + ([] if Path(ref).is_absolute() else [path.parent / ref])
        hit = next((c for c in cands if c.is_file()), None)
        if hit is None:
            return None
        out.append(str(hit.resolve()))
    return out


def _structure_key(path: Path, root) -> tuple[bytes, list[str]] | None:
    """The deck's identity apart from its load curves, and its from= files (None: not memoizable)."""
    if any(el.tag == "Include" or (el.tag == "LoadData" and el.get("from") is not None)
           for el in children(root)):
        return None
    files = _from_files(path, root)
    if files is None:
        return None
    h = hashlib.blake2b(digest_size=20)
    h.update(repr((sorted(root.attrib.items()), files)).encode())
    for el in children(root):
        if el.tag != "LoadData":
            h.update(etree.tostring(el))
    return h.digest(), files


class DeckMemo:
    """The last deck structure read by this process (one: a worker solves one study's decks at a time)."""

    def __init__(self):
        self._entry: _Entry | None = None
        self.hits = 0
        self.misses = 0

    def read(self, path: str | os.PathLike) -> FEModel:
        from . import read_feb, read_with

        p = Path(path)
        if not p.is_file():
            return read_feb(p)       # its message
        ctx = Ctx(p)
        root = parse_file(ctx, p)
        found = _structure_key(p, root)
        key, first_level = found if found is not None else (None, [])
        e = self._entry
        if key is not None and e is not None and e.key == key and self._files_unchanged(e):
            model = self._with_curves(e, p, ctx, root)
            self.hits += 1
            return model
        self.misses += 1
        reader = Reader(p)
        model = read_with(reader)
        if key is not None and set(reader.ctx.cache) == set(first_level):   # no from= chains
            files = {f: file_digest(f) for f in reader.ctx.cache}
            refs = [(n, f"{c.path}:{getattr(el, 'sourceline', '?')}") for c, el, n in reader.curve_refs]
            self._entry = _Entry(key, files, model, refs)
        return model

    @staticmethod
    def _files_unchanged(e: _Entry) -> bool:
        try:
            return all(file_digest(f) == d for f, d in e.files.items())
        except OSError:
            return False

    @staticmethod
    def _with_curves(e: _Entry, p: Path, ctx: Ctx, root) -> FEModel:
        """The memoized model with this deck's load curves (checked as a full read checks them)."""
        r = Reader(p)
        r.ctx = ctx
        for el in children(root):
            if el.tag == "LoadData":
                loaddata.read_section(r, ctx, el)
        for n, where in e.curve_refs:
            if n not in r.curves:
                raise FebInputError(f"{where}: load curve {n} is not defined")
        return replace(e.model, path=str(p), load_curves=r.curves)
