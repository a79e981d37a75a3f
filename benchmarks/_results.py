"""The benchmarks' one way to end: their lines printed and written to benchmarks/results/NAME."""

from __future__ import annotations

from pathlib import Path

RESULTS = Path(__file__).resolve().parent / "results"


def write_results(lines: list[str], name: str) -> int:
    """Print ``lines`` and write them, one a line, to benchmarks/results/``name``; 0, the script's exit status."""
    text = "\n".join(lines) + "\n"
    print(text, end="")
    (RESULTS / name).write_text(text)
    return 0
