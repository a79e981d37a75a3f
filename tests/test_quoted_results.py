"""Numbers the README and docs quote from the benchmark results files in benchmarks/results/: a test fails
when a quote drifts from the file behind it (the brief: every number we publish has a file behind it)."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results"


def _flat(path: Path) -> str:
    return " ".join(path.read_text().split())        # prose wraps anywhere


def test_the_testsuite_count_is_the_results_files():
    text = (RESULTS / "testsuite.txt").read_text()
    passed, total = map(int, re.search(r"^# passed (\d+) of (\d+)$", text, re.M).groups())
    rows = re.findall(r"^[a-z]{2}\d{2}\s+(yes|no)\s", text, re.M)
    assert len(rows) == total and rows.count("yes") == passed       # the whole 108, not a partial run
    assert f"passes {passed} of FEBio's {total} TestSuite verification decks" in _flat(ROOT / "README.md")
    assert f"it passes {passed} of FEBio's {total} in-scope verification decks" in _flat(ROOT / "README.md")
    for doc in ("solver.md", "validation.md"):
        assert f"**{passed} of {total} pass**" in _flat(ROOT / "docs" / doc), doc


def test_the_palate_numbers_at_46k_are_the_results_files():
    text = (RESULTS / "palate_46k.txt").read_text()
    febio = re.search(r"FEBio 4\.11 ([\d.]+) s, counters \(([\d, ]+)\)", text)
    ours = re.search(r"tonguepipe-solve ([\d.]+) s, counters \(([\d, ]+)\); max\|u\| ([\d.]+) mm, .* = (\S+) of max\|u\|",
                     text)
    assert febio and ours and febio.group(2) == ours.group(2)          # FEBio's counters
    doc = _flat(ROOT / "docs" / "palate.md")
    assert f"FEBio 4.11 {float(febio.group(1)):.0f} s, tonguepipe-solve {float(ours.group(1)):.0f} s" in doc
    assert f"the same counters ({ours.group(2)})" in doc
    assert f"displacements {float(ours.group(4)):.1e} of max|u| ({float(ours.group(3)):.2f} mm)" in doc
    assert float(ours.group(4)) <= 1e-6                                   # issue 31: ≤ 1e-6 of max|u|


def test_no_results_file_names_a_path_of_the_machine_it_was_made_on():
    machine = re.compile(r"(?<![\w.])/(?:tmp|work|root|home)/")
    found = [f"{p.name}: {m.group(0)}" for p in sorted(RESULTS.glob("*.txt"))
             for m in [machine.search(p.read_text(errors="replace"))] if m]
    assert found == []


def test_the_kernel_numbers_at_46k_are_the_results_files():
    """docs/performance.md's specialised tet4 kernel (issue 24): the timings, and that it changes no bit."""
    text = (RESULTS / "kernels.txt").read_text()
    doc = _flat(ROOT / "docs" / "performance.md")
    for what, label in (("residual", "residual (`Mechanics.internal_force`)"),
                        ("tangent", "tangent (`Mechanics.force_and_stiffness`: forces, K_ff, K_fp)")):
        a, b = map(float, re.search(rf"^{what}\s+[\d.]+ /\s+([\d.]+)\s+[\d.]+ /\s+([\d.]+)", text, re.M).groups())
        generic = f"{a:.3f}"
        special = f"{b:.4f}" if b < 0.1 else f"{b:.3f}"
        assert f"| {label} | {generic} | {special} | {b / a:.2f} |" in doc, what
    assert text.count(": bit-identical") == 4                    # residual, forces, K_ff, K_fp
    for name in ("kernels_solve_46k.txt", "kernels_solve_c02.txt"):
        solve = (RESULTS / name).read_text()
        counts = re.findall(r"termination: (\d+/\d+/\d+/\d+) steps", solve)
        assert len(counts) == 2 and counts[0] == counts[1] and "answers bit-identical" in solve, name
