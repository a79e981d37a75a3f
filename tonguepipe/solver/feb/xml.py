"""XML plumbing of the deck reader: parsing, ``<Include>``/``from=`` expansion, typed values, messages.

Every error is a :class:`FebInputError` naming the file, the line (lxml's ``sourceline``) and the tag.
The parser neither resolves entities nor reaches the network (a deck is data, not a program).
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
from lxml import etree

from ..fe_model import FebInputError


class Ctx:
    """Reading context: the deck path (for messages and relative paths) and the parsed from= files."""

    def __init__(self, path: Path, cache: dict | None = None, chain: tuple = ()):
        self.path = path
        self.folder = path.parent
        self.cache = {} if cache is None else cache   # parsed from= files: model.feb is read once
        self.chain = chain                            # resolved paths of the including decks (cycles)


def where(ctx: Ctx, el) -> str:
    line = getattr(el, "sourceline", None)
    src = ctx.path
    base = getattr(el.getroottree(), "docinfo", None)
    if base is not None and base.URL:
        src = base.URL
    return f"{src}:{line}" if line else f"{src}"


def fail(ctx: Ctx, el, msg: str) -> FebInputError:
    return FebInputError(f"{where(ctx, el)}: <{el.tag}>: {msg}")


def children(el):
    """Element children only (comments and processing instructions skipped)."""
    return [c for c in el if isinstance(c.tag, str)]


def text(el) -> str:
    return (el.text or "").strip()


def to_float(ctx, el, s: str | None = None) -> float:
    s = text(el) if s is None else s.strip()
    try:
        return float(s)
    except ValueError:
        raise fail(ctx, el, f"expected a number, got {s!r}") from None


def to_int(ctx, el) -> int:
    v = to_float(ctx, el)
    if v != int(v):
        raise fail(ctx, el, f"expected an integer, got {text(el)!r}")
    return int(v)


def to_bool(ctx, el) -> bool:
    s = text(el).lower()
    if s in ("1", "true", "yes", "on"):
        return True
    if s in ("0", "false", "no", "off"):
        return False
    raise fail(ctx, el, f"expected 0/1, got {text(el)!r}")


def to_vector(ctx, el, n: int = 3, s: str | None = None) -> np.ndarray:
    s = text(el) if s is None else s
    try:
        v = np.array([float(p) for p in s.replace(";", ",").split(",")], dtype=float)
    except ValueError:
        raise fail(ctx, el, f"expected {n} comma-separated numbers, got {s!r}") from None
    if len(v) != n:
        raise fail(ctx, el, f"expected {n} comma-separated numbers, got {s!r}")
    return v


def check_attrs(ctx, el, allowed: set[str]) -> None:
    for a in el.attrib:
        if a not in allowed:
            raise fail(ctx, el, f"unknown attribute {a!r}")


def parse_id_list(s: str) -> list[int]:
    """FEBio id list text: ``"1, 2, 3"``, ``"1:10"`` (inclusive) or ``"1:20:2"``; commas or blanks."""
    out: list[int] = []
    for tok in re.split(r"[,\s]+", s.strip()):
        if not tok:
            continue
        if ":" in tok:
            parts = [int(p) for p in tok.split(":")]
            step = parts[2] if len(parts) == 3 else 1
            out.extend(range(parts[0], parts[1] + 1, step))
        else:
            out.append(int(tok))
    return out


def parse_file(ctx: Ctx, path: Path, referrer=None):
    """The root ``<febio_spec>`` of a deck file."""
    try:
        parser = etree.XMLParser(remove_comments=True, huge_tree=True)
        tree = etree.parse(str(path), parser)
    except OSError as exc:
        prefix = f"{where(ctx, referrer)}: " if referrer is not None else ""
        raise FebInputError(f"{prefix}cannot open {path}: {exc}") from None
    except etree.XMLSyntaxError as exc:
        raise FebInputError(f"{path}: malformed XML: {exc}") from None
    root = tree.getroot()
    if root.tag != "febio_spec":
        raise FebInputError(f"{path}:{root.sourceline}: root tag is <{root.tag}>, expected <febio_spec>")
    return root


def resolve_from(ctx: Ctx, el):
    """A section with ``from="file"``: the same section read from that file."""
    ref = el.get("from")
    if ref is None:
        return el
    candidates = [Path(ref)]
    if not Path(ref).is_absolute():
        candidates.append(ctx.folder / ref)   # convenience fallback: the deck's folder
    for cand in candidates:
        if cand.is_file():
            key = str(cand.resolve())
            if key not in ctx.cache:
                ctx.cache[key] = parse_file(ctx, cand, el)
            other = ctx.cache[key]
            found = [c for c in children(other) if c.tag == el.tag]
            if not found:
                raise fail(ctx, el, f"section <{el.tag}> not found in {cand}")
            return found[0]
    raise fail(ctx, el, f"cannot open from= file {ref!r} (tried the working directory and {ctx.folder})")


def expand_sections(ctx: Ctx, root) -> list:
    """Top-level sections with ``<Include>`` spliced in and ``from=`` resolved: [(ctx, element)]."""
    out = []
    for el in children(root):
        if el.tag == "Include":
            name = text(el)
            p = Path(name)
            if not p.is_absolute():
                p = ctx.folder / p
            if not p.is_file():
                raise fail(ctx, el, f"include file {name!r} not found ({p})")
            inc = parse_file(ctx, p, el)
            sub = Ctx(p, ctx.cache)
            for s in children(inc):
                out.append((sub, resolve_from(sub, s)))
        else:
            out.append((ctx, resolve_from(ctx, el)))
    return out
