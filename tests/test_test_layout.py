"""The tests' own layout: shared helpers live in tests/_fixtures.py and shared pytest fixtures in
tests/conftest.py, so no test module imports another (a test module is a set of checks, not a library)."""

from __future__ import annotations

import re
from pathlib import Path

TESTS = Path(__file__).resolve().parent
#: An import of a test module, as code or inside a script a test runs (``from test_x import``, ``import test_x``,
#: ``from tests.test_x import``).
IMPORT_OF_A_TEST_MODULE = re.compile(r"^\s*(?:from\s+(?:tests\.)?test_\w+\s+import|import\s+(?:tests\.)?test_\w+)", re.M)


def test_no_test_module_imports_another():
    offenders = [f"{p.name}:{text[:m.start()].count(chr(10)) + 1}: {m.group(0).strip()}"
                 for p in sorted(TESTS.glob("*.py")) for text in [p.read_text()]
                 for m in IMPORT_OF_A_TEST_MODULE.finditer(text)]
    assert not offenders, "import shared helpers from _fixtures (fixtures: conftest.py) instead: " + "; ".join(offenders)
