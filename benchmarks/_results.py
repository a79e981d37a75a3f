"""The benchmarks' one way to end: their lines printed and written to benchmarks/results/NAME."""

from __future__ import annotations

import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results"


def command_line(script: str, argv: list[str] | None = None) -> str:
    """``# command: .venv/bin/python benchmarks/SCRIPT ARGS`` with every absolute path argument written
    relative to the checkout (or, beside it, as ``../NAME/...``, the shared folder's place); a path elsewhere
    keeps its last part only (``<elsewhere>/work``), so that a results file names no path of the machine it
    was made on."""
    def rel(arg: str) -> str:
        key, eq, value = arg.partition("=") if arg.startswith("--") else ("", "", arg)
        if os.path.isabs(value):
            value = os.path.relpath(value, ROOT)
            if value.startswith(os.pardir + os.sep + os.pardir):
                value = f"<elsewhere>/{Path(value).name}"
        return f"{key}{eq}{value}"

    args = " ".join(rel(a) for a in (sys.argv[1:] if argv is None else argv))
    return f"# command: .venv/bin/python benchmarks/{script} {args}".rstrip()


def write_results(lines: list[str], name: str) -> int:
    """Print ``lines`` and write them, one a line, to benchmarks/results/``name``; 0, the script's exit status."""
    text = "\n".join(lines) + "\n"
    print(text, end="")
    (RESULTS / name).write_text(text)
    return 0
