"""The small hand-edited XML pieces of the templates folder (control, materials, load curves, boundary conditions).

Each is parsed once with lxml (comments dropped), copied, filled in and serialised with tab indentation,
so the small structure of a deck is data that can be edited without touching code. The folder is the
checkout's top-level templates/, shipped in the wheel as package data (``tonguepipe.config.templates``).
"""

from __future__ import annotations

import copy
from functools import cache

from lxml import etree

from tonguepipe.config import templates
from tonguepipe.errors import DeckError


@cache
def _parsed(name: str) -> etree._Element:
    path = templates() / name
    if not path.is_file():
        raise DeckError(f"{path}: deck template missing (a broken install: reinstall tonguepipe)")
    # explicit: no entity expansion, no network access, whatever lxml's defaults become
    parser = etree.XMLParser(remove_comments=True, remove_blank_text=True, resolve_entities=False, no_network=True)
    return etree.fromstring(path.read_bytes(), parser)


def template(name: str) -> etree._Element:
    """A fresh copy of the root element of the template file ``name``."""
    return copy.deepcopy(_parsed(name))


def set_text(el: etree._Element, path: str, value) -> None:
    """Set the text of the child at ``path`` (must exist in the template)."""
    child = el.find(path)
    if child is None:
        raise DeckError(f"deck template <{el.tag}> has no <{path}>")
    child.text = str(value)


def render(el: etree._Element, depth: int) -> str:
    """Serialise ``el`` with tab indentation, every line indented ``depth`` tabs, ending in a newline."""
    el = copy.deepcopy(el)
    etree.indent(el, space="\t")
    text = etree.tostring(el, encoding="unicode")
    pad = "\t" * depth
    return "".join(pad + line + "\n" for line in text.splitlines())


def fmt(x: float) -> str:
    """A number as the deck writes it (%.12g, −0 as 0)."""
    return "%.12g" % (float(x) + 0.0)
