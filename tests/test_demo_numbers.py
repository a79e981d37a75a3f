"""The demo's numbers in README.md and docs/ (tests/_demo_numbers.py): each quote is found in its document
and the comparison rule holds; tests/test_demo.py compares every quote with a fresh demo (slow)."""

from __future__ import annotations

import shutil

import pytest
from _demo_numbers import QUOTES, REPO, Quote, agrees, parse


@pytest.mark.parametrize("quote", QUOTES, ids=lambda q: f"{q.doc}:{q.what}")
def test_every_quote_is_found_once_in_its_document(quote):
    quoted = quote.find()
    assert quoted
    for q in quoted:
        parse(q)   # a ValueError if the document wrote something else there


def test_numbers_parse_as_the_documents_write_them():
    assert parse("3,094") == (3094.0, 0)
    assert parse("−0.005") == (-0.005, 3)
    assert parse("48.70") == (48.70, 2)
    assert parse(".35") == (0.35, 2)
    assert parse("45,528") == (45528.0, 0)


def test_a_quote_agrees_when_it_is_the_fresh_value_rounded_as_quoted():
    assert agrees("48.70", 48.704) and agrees("48.70", 48.695)
    assert not agrees("48.70", 48.706) and not agrees("48.70", 42.53)
    assert agrees("3,094", 3094) and not agrees("3,094", 3055) and not agrees("3,094", 3095)
    assert agrees("−0.005", -0.0048) and not agrees("−0.005", 0.824)
    assert agrees("0.9424", 0.9440, tol=0.002) and not agrees("0.9424", 0.9460, tol=0.002)
    assert agrees("3,000", 3094, rel=0.1) and not agrees("3,000", 3500, rel=0.1)


def test_a_changed_number_in_a_document_is_reported(tmp_path):
    """The whole path of a check: a copy of docs/viewer.md whose hull-facet count is off by one."""
    (q,) = [q for q in QUOTES if q.doc == "docs/viewer.md"]
    (n,) = q.find()
    fresh = parse(n)[0]
    probe = Quote(q.doc, q.what, q.pattern, lambda _d: [fresh])
    assert probe.compare(None) == []
    (tmp_path / "docs").mkdir()
    text = (REPO / q.doc).read_text()
    shutil.copy(REPO / q.doc, tmp_path / q.doc)
    changed = f"{int(fresh) + 1:,}"
    (tmp_path / q.doc).write_text(text.replace(f"has {n})", f"has {changed})"))
    assert probe.compare(None, root=tmp_path) == [f"{q.doc}: {q.what}: quoted {changed}, fresh {fresh:.6g}"]
    (tmp_path / q.doc).write_text(text.replace(f"has {n})", ""))
    with pytest.raises(AssertionError, match="0 matches"):
        probe.find(root=tmp_path)
