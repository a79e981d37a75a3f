"""Small tables written as CSV and Markdown side by side, atomically."""

from __future__ import annotations

import csv
import io
import os
from pathlib import Path

import numpy as np

from tonguepipe.atomic import atomic_write_text


def _fmt(v, digits: int) -> str:
    if isinstance(v, (float, np.floating)):
        return "nan" if not np.isfinite(v) else f"{float(v):.{digits}f}"
    return str(v)


def markdown_table(header: list[str], rows: list[list], digits: int = 4) -> str:
    """A GitHub-style Markdown table; floats with ``digits`` decimals."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(_fmt(v, digits) for v in r) + " |" for r in rows]
    return "\n".join(lines) + "\n"


def write_table(base: str | os.PathLike, header: list[str], rows: list[list], *, title: str = "",
                note: str = "", digits: int = 4) -> tuple[Path, Path]:
    """Write ``base.csv`` (full precision) and ``base.md`` (title, table, note). Returns both paths."""
    base = Path(base)
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    for r in rows:
        w.writerow([repr(float(v)) if isinstance(v, (float, np.floating)) else v for v in r])
    csv_path = atomic_write_text(base.with_suffix(".csv"), buf.getvalue())
    md = (f"### {title}\n\n" if title else "") + markdown_table(header, rows, digits) + (f"\n{note}\n" if note else "")
    md_path = atomic_write_text(base.with_suffix(".md"), md)
    return csv_path, md_path
