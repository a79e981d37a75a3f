"""XML plumbing of the deck reader: parsing, ``<Include>``/``from=`` expansion, typed values, messages.

Every error is a :class:`FebInputError` naming the file, the line (lxml's ``sourceline``) and the tag.
The parser neither resolves entities nor reaches the network (a deck is data, not a program).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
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


def nearest(name: str | None, names) -> str:
    """``" (nearest supported: a, b)"`` for an unsupported name, from the supported ones (difflib)."""
    import difflib

    names = sorted(names)
    close = difflib.get_close_matches(name or "", names, n=3, cutoff=0.3)
    return f" (nearest supported: {', '.join(close)})" if close else ""


def children(el):
    """Element children only (comments and processing instructions skipped)."""
    return [c for c in el if isinstance(c.tag, str)]


def text(el) -> str:
    return (el.text or "").strip()


def to_float(ctx, el, s: str | None = None) -> float:
    s = text(el) if s is None else s.strip()
    try:
        v = float(s)
    except ValueError:
        raise fail(ctx, el, f"expected a number, got {s[:40]!r}") from None
    if not np.isfinite(v):
        raise fail(ctx, el, f"expected a finite number, got {s[:40]!r}")
    return v


def to_int(ctx, el) -> int:
    v = to_float(ctx, el)
    if not np.isfinite(v) or v != int(v):
        raise fail(ctx, el, f"expected an integer, got {text(el)!r}")
    return int(v)


MAX_ID = 2**31 - 1     # FEBio keeps ids in C ints


def to_id(ctx, el, s: str | None, what: str = "id") -> int:
    """A positive integer id below 2^31 (node, element, set, material and load-curve ids)."""
    s = "" if s is None else s.strip()
    try:
        v = int(s)
    except ValueError:
        raise fail(ctx, el, f"{what} must be an integer, got {s[:40]!r}") from None
    if not 0 < v <= MAX_ID:
        raise fail(ctx, el, f"{what} {s[:40]} is out of range (1 to {MAX_ID})")
    return v


def to_ids(ctx, el, s: str, what: str = "id") -> list[int]:
    """Comma-separated ids (element connectivity, facets)."""
    return [to_id(ctx, el, tok, what) for tok in (s or "").split(",")]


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
        raise fail(ctx, el, f"expected {n} comma-separated numbers, got {s[:60]!r}") from None
    if len(v) != n:
        raise fail(ctx, el, f"expected {n} comma-separated numbers, got {s[:60]!r}")
    if not np.isfinite(v).all():
        raise fail(ctx, el, f"expected {n} finite numbers, got {s[:60]!r}")
    return v


@dataclass
class Prescription:
    """The settings every prescribed dof has (prescribed displacement, rigid displacement and rotation)."""

    dof: int | None = None
    scale: float = 0.0
    lc: int | None = None
    relative: bool = False

    def read(self, r, ctx, ch, dofs: dict, of: str = "") -> bool:
        """Read <dof> (a key of ``dofs``), <value lc=...> or <relative>; False if ch is none of them."""
        if ch.tag == "dof":
            if text(ch) not in dofs:
                raise fail(ctx, ch, f"unsupported dof {text(ch)!r}{of} ({', '.join(dofs)})")
            self.dof = dofs[text(ch)]
        elif ch.tag == "value" and ch.get("type") == "map":
            # FEBio's mapped nodal value: the NodeData's values by local index (FENodeDataMap by m_index)
            if text(ch) not in r.nodedata:
                raise fail(ctx, ch, f"no NodeData {text(ch)!r} above (type=\"map\" names a <NodeData>)")
            self.scale = r.nodedata[text(ch)]
            self.lc = r.lc_attr(ctx, ch)
        elif ch.tag == "value":
            self.scale = to_float(ctx, ch)
            self.lc = r.lc_attr(ctx, ch)
        elif ch.tag == "relative":
            self.relative = to_bool(ctx, ch)
        else:
            return False
        return True


def check_attrs(ctx, el, allowed: set[str]) -> None:
    for a in el.attrib:
        if a not in allowed:
            raise fail(ctx, el, f"unknown attribute {a!r}")


def parse_id_list(s: str) -> list[int]:
    """FEBio id list text: ``"1, 2, 3"``, ``"1:10"`` (inclusive) or ``"1:20:2"``; commas or blanks.
    ValueError for anything else, ids outside 1..2^31−1 and ranges of more than 10^8 ids."""
    out: list[int] = []
    for tok in re.split(r"[,\s]+", s.strip()):
        if not tok:
            continue
        if ":" in tok:
            parts = [int(p) for p in tok.split(":")]
            if len(parts) not in (2, 3):
                raise ValueError(f"bad id range {tok!r}")
            step = parts[2] if len(parts) == 3 else 1
            if step <= 0 or parts[0] < 1 or parts[1] > MAX_ID or (parts[1] - parts[0]) // step > 10**8:
                raise ValueError(f"bad id range {tok!r}")
            out.extend(range(parts[0], parts[1] + 1, step))
        else:
            v = int(tok)
            if not 0 < v <= MAX_ID:
                raise ValueError(f"id {tok} is out of range (1 to {MAX_ID})")
            out.append(v)
    return out


def parse_file(ctx: Ctx, path: Path, referrer=None):
    """The root ``<febio_spec>`` of a deck file."""
    try:
        # a deck is data: no entity expansion (billion laughs, external files), no network access
        parser = etree.XMLParser(remove_comments=True, huge_tree=True, resolve_entities=False, no_network=True,
                                 load_dtd=False)
        tree = etree.parse(str(path), parser)
    except OSError as exc:
        prefix = f"{where(ctx, referrer)}: " if referrer is not None else ""
        raise FebInputError(f"{prefix}cannot open {path}: {exc}") from None
    except etree.XMLSyntaxError as exc:
        raise FebInputError(f"{path}: malformed XML: {exc}") from None
    except (ValueError, etree.LxmlError) as exc:   # e.g. a NUL byte in the text
        raise FebInputError(f"{path}: unreadable XML: {exc}") from None
    root = tree.getroot()
    if root.tag != "febio_spec":
        raise FebInputError(f"{path}:{root.sourceline}: root tag is <{root.tag}>, expected <febio_spec>")
    return root


def resolve_from(ctx: Ctx, el, seen: tuple = ()):
    """A section with ``from="file"``: the same section read from that file (which may itself point on with
    ``from=``; a chain that comes back to a file it passed through is an input error naming the cycle)."""
    ref = el.get("from")
    if ref is None:
        return el
    candidates = [Path(ref)]
    if not Path(ref).is_absolute():
        candidates.append(ctx.folder / ref)   # convenience fallback: the deck's folder
    for cand in candidates:
        if cand.is_file():
            key = str(cand.resolve())
            chain = seen or (str(ctx.path.resolve()),)
            if key in chain:
                raise fail(ctx, el, "from= cycle: " + " -> ".join(Path(c).name for c in chain + (key,)))
            if key not in ctx.cache:
                ctx.cache[key] = parse_file(ctx, cand, el)
            other = ctx.cache[key]
            found = [c for c in children(other) if c.tag == el.tag]
            if not found:
                raise fail(ctx, el, f"section <{el.tag}> not found in {cand}")
            return resolve_from(Ctx(cand, ctx.cache), found[0], chain + (key,))
    raise fail(ctx, el, f"cannot open from= file {ref!r} (tried the working directory and {ctx.folder})")


def expand_sections(ctx: Ctx, root) -> list:
    """Top-level sections with ``<Include>`` spliced in (recursively; a deck that includes itself, directly
    or through others, is an input error naming the cycle) and ``from=`` resolved: [(ctx, element)]."""
    out = []
    chain = ctx.chain or (str(ctx.path.resolve()),)
    for el in children(root):
        if el.tag == "Include":
            name = text(el)
            p = Path(name)
            if not p.is_absolute():
                p = ctx.folder / p
            if not p.is_file():
                raise fail(ctx, el, f"include file {name!r} not found ({p})")
            key = str(p.resolve())
            if key in chain:
                raise fail(ctx, el, "Include cycle: " + " -> ".join(Path(c).name for c in chain + (key,)))
            inc = parse_file(ctx, p, el)
            out.extend(expand_sections(Ctx(p, ctx.cache, chain + (key,)), inc))
        else:
            out.append((ctx, resolve_from(ctx, el)))
    return out


def set_name(ctx, el) -> str:
    """The required ``name`` attribute of a set, domain or section."""
    name = el.get("name")
    if not name:
        raise fail(ctx, el, "missing name attribute")
    return name
