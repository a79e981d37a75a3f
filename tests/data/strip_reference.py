"""Rebuild tests/data/febio/dev from the shared FEBio reference folder (reference/febio/dev).

The tongue reference cases are our own decks (made by our deck generator) with FEBio 4.11's logs of them, so
the project carries them; this script keeps only what the tests read, gzip-compressed and byte-reproducible:

- ``deck.feb.gz``: the deck, unchanged (gzip -9, no name or time stamp);
- ``summary.json``: unchanged (FEBio's counters, record times, tip node, for both builds);
- ``febio.log.gz``: FEBio's log with every line of its text (banner, control data, the iteration history
  with its warnings, the end-of-run counters and termination) and every node record (``ux;uy;uz``), but of
  the element records (``sx;sy;sz;sxy;syz;sxz;J``) only the last one, and of that one only the rows of
  every ``ELEMENT_STRIDE``-th element (ids 1, 11, 21, …: all five domains) except in ``FULL_ELEMENTS`` cases,
  which keep all rows. The large case keeps no element record: no test compares its stresses.

    .venv/bin/python tests/data/strip_reference.py [--shared DIR]   # default: the shared folder of tests/_paths.py
"""

from __future__ import annotations

import argparse
import gzip
import re
import shutil
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
OUT = HERE / "febio" / "dev"
ELEMENT_STRIDE = 10
FULL_ELEMENTS = {"c02_sl"}          # the fast parity case compares every element
NO_DECK = {"c02_sl_large"}          # 7.6 MB: only a slow test reads it, from the shared folder
NO_ELEMENTS = {"c02_sl_large"}      # only the benchmark and the harvester read it: node records suffice
_ROW = re.compile(r"^\d+(\s|$)")


def _records(lines: list[str]) -> list[tuple[int, int, str]]:
    """(first line, end line, data string) of each data record: its header, its rows, one closing blank."""
    out, i, n = [], 0, len(lines)
    while i < n:
        if not lines[i].startswith("Data Record #"):
            i += 1
            continue
        j, data = i + 1, ""
        while j < n and j <= i + 6 and not _ROW.match(lines[j]):
            if lines[j].startswith("Data ="):
                data = lines[j].split("=", 1)[1].strip()
            j += 1
        while j < n and _ROW.match(lines[j]):
            j += 1
        if j < n and not lines[j].strip():
            j += 1
        out.append((i, j, data))
        i = j
    return out


def strip_log(text: str, *, elements: str) -> str:
    """The log with the element records cut as the module docstring says (elements: all | stride | none)."""
    lines = text.splitlines(keepends=True)
    element_records = [r for r in _records(lines) if r[2] != "ux;uy;uz"]
    drop: set[int] = set()
    keep_last = element_records[-1:] if elements != "none" else []
    for rec in element_records:
        if rec not in keep_last:
            drop.update(range(rec[0], rec[1]))
    if elements == "stride":
        for a, b, _ in keep_last:
            drop.update(k for k in range(a, b)
                        if _ROW.match(lines[k]) and (int(lines[k].split()[0]) - 1) % ELEMENT_STRIDE)
    return "".join(ln for k, ln in enumerate(lines) if k not in drop)


def write_gzip(path: Path, data: bytes) -> None:
    with open(path, "wb") as raw, gzip.GzipFile(fileobj=raw, mode="wb", compresslevel=9, mtime=0,
                                                filename="") as gz:
        gz.write(data)


def read_maybe_gzip(path: Path) -> bytes:
    gz = path.with_name(path.name + ".gz")
    return gzip.decompress(gz.read_bytes()) if gz.exists() else path.read_bytes()


def main() -> None:
    sys.path.insert(0, str(HERE.parent))     # the shared folder's location belongs to tests/_paths.py
    from _paths import SHARED

    default = str(SHARED)
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--shared", default=default, help="the shared folder (holds reference/febio/dev)")
    src = Path(ap.parse_args().shared) / "reference" / "febio" / "dev"
    if not src.is_dir():
        raise SystemExit(f"{src}: no such folder")
    for case in sorted(p for p in src.iterdir() if p.is_dir()):
        dst = OUT / case.name
        dst.mkdir(parents=True, exist_ok=True)
        if case.name not in NO_DECK:
            write_gzip(dst / "deck.feb.gz", read_maybe_gzip(case / "deck.feb"))
        shutil.copyfile(case / "summary.json", dst / "summary.json")
        mode = ("all" if case.name in FULL_ELEMENTS else "none" if case.name in NO_ELEMENTS else "stride")
        log = gzip.decompress((case / "febio.log.gz").read_bytes()).decode()
        write_gzip(dst / "febio.log.gz", strip_log(log, elements=mode).encode())
        size = sum(f.stat().st_size for f in dst.iterdir())
        print(f"{case.name:28s} {size / 1024:8.0f} KiB  (element rows: {mode})")


if __name__ == "__main__":
    main()
