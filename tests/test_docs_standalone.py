"""The documentation stands alone: nothing points outside the repository, and what points inside it exists.

A user has the repository, not the developers' workplace: no tracked file may cite the workplace folder or the
documents that lived there (the design notes the code relies on are docs/design/). Excepted: dev-notes/ (the
historical notes), benchmarks/results/ (records of commands as they were run) and tests/_paths.py, the one
module that knows where the developers' shared reference folder is looked for.
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest
from _paths import REPO

OUTSIDE = re.compile(r"\.\./shared|SPEC §|SPEC\.md|FEBIO\.md|NUMERICS\.md|ARCHITECTURE\.md")
EXCEPT = ("dev-notes/", "benchmarks/results/", "tests/_paths.py", "tests/test_docs_standalone.py")
#: a citation of a design document, optionally with its section numbers: docs/design/pipeline.md §2 step 6
CITATION = re.compile(r"docs/design/([a-z-]+\.md)((?: §\d+(?:[–,] ?§\d+)*)?)")
LINK = re.compile(r"\]\(([^)\s]+)\)")


def _tracked() -> list[str]:
    out = subprocess.run(["git", "-C", str(REPO), "ls-files", "-co", "--exclude-standard", "-z"],
                         check=True, capture_output=True, text=True).stdout.split("\0")
    return sorted(f for f in out if f and (REPO / f).is_file())


def _text(f: str) -> str | None:
    try:
        return (REPO / f).read_text(encoding="utf-8")
    except (UnicodeDecodeError, OSError):
        return None


def _slug(heading: str) -> str:
    """GitHub's anchor of a markdown heading: lower case, punctuation dropped, spaces to hyphens."""
    s = heading.strip().lower()
    s = re.sub(r"[^\w\- ]", "", s)
    return s.replace(" ", "-")


def _headings(md: Path) -> list[str]:
    return [line.lstrip("#").strip() for line in md.read_text(encoding="utf-8").splitlines() if line.startswith("#")]


def test_no_file_points_outside_the_repository():
    hits = []
    for f in _tracked():
        if f.startswith(EXCEPT) or (text := _text(f)) is None:
            continue
        hits += [f"{f}:{n}: {line.strip()[:100]}" for n, line in enumerate(text.splitlines(), 1) if OUTSIDE.search(line)]
    assert hits == [], "references to documents the repository does not hold:\n" + "\n".join(hits)


def test_every_design_citation_names_an_existing_section():
    design = REPO / "docs" / "design"
    numbered = {md.name: {int(m.group(1)) for h in _headings(md) if (m := re.match(r"(\d+)\. ", h))}
                for md in design.glob("*.md")}
    bad, cited = [], set()
    for f in _tracked():
        if f.startswith(EXCEPT) or (text := _text(f)) is None:
            continue
        for m in CITATION.finditer(text):
            name, sections = m.group(1), [int(s) for s in re.findall(r"§(\d+)", m.group(2))]
            cited.add(name)
            if name not in numbered:
                bad.append(f"{f}: {m.group(0)}: no such design document")
            bad += [f"{f}: {m.group(0)}: no section {s}" for s in sections if s not in numbered[name] and name in numbered]
    assert bad == []
    # each design document is cited by the code or the docs it was written for
    assert cited >= {"frame-and-units.md", "pipeline.md", "deck-conventions.md", "febio-reference.md", "numerics.md"}


@pytest.mark.parametrize("doc", ["README.md", *sorted(str(p.relative_to(REPO)) for p in (REPO / "docs").rglob("*.md")),
                                 "tests/data/README.md"])
def test_links_between_documents_resolve(doc):
    path = REPO / doc
    bad = []
    for target in LINK.findall(path.read_text(encoding="utf-8")):
        if re.match(r"[a-z]+:", target):  # http:, https:, mailto:
            continue
        file, _, anchor = target.partition("#")
        dest = (path.parent / file).resolve() if file else path
        if not dest.exists():
            bad.append(f"{target}: no such file")
        elif anchor and dest.suffix == ".md" and anchor not in {_slug(h) for h in _headings(dest)}:
            bad.append(f"{target}: no heading with that anchor in {dest.relative_to(REPO)}")
    assert bad == []
