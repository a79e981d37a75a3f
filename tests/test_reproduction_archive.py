"""The reproduction archive kept in the repository (reproduction/) and the numbers the docs quote from it.

The archive is the file behind the §4.8 numbers of README.md and docs/validation.md: these tests fail when a
table or a quoted number drifts from it, or when the archive is not what its own writer would make of its
meshval.json."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from tonguepipe.validation import meshval as mv

ROOT = Path(__file__).resolve().parents[1]
ARCHIVE = ROOT / "reproduction"

pytestmark = pytest.mark.skipif(not (ARCHIVE / mv.RESULT_FILE).is_file(), reason="no reproduction archive")


def _result() -> dict:
    return mv.read_result(ARCHIVE)


def test_the_archived_tables_are_what_the_archived_result_gives():
    # meshval.md is format_markdown of meshval.json: the table was not edited by hand
    assert (ARCHIVE / "meshval.md").read_text() == mv.format_markdown(_result())
    assert (ARCHIVE / "meshval.csv").read_text() == mv.format_csv(_result())


def test_docs_validation_holds_the_archived_table_verbatim():
    doc = (ROOT / "docs" / "validation.md").read_text()
    start = doc.index("<!-- the archive's meshval.md")
    end = doc.index("<!-- end of the archive's meshval.md -->")
    block = doc[doc.index("\n", start) + 1:end]
    assert block == (ARCHIVE / "meshval.md").read_text()


def _row(result: dict, nodes: int) -> dict:
    return next(r for r in result["rows"] if r.get("nodes") == nodes)


def test_the_numbers_quoted_in_readme_and_docs_are_the_archives():
    result = _result()
    finest = result["finest"]["nodes"]
    r46, rfine = _row(result, 45902), _row(result, finest)
    quoted = {
        "finest nodes": f"{finest:,}",
        "46k uy full": f"{-r46['full']['tip_u'][1]:.3f} mm back",
        "finest uy full": f"{-rfine['full']['tip_u'][1]:.3f} mm",
    }
    readme = " ".join((ROOT / "README.md").read_text().split())          # prose wraps anywhere
    doc = " ".join((ROOT / "docs" / "validation.md").read_text().split())
    for what, text in quoted.items():
        assert text in readme, what
        assert text in doc, what
    # what the prose concludes: the 46k mesh is outside the tolerance of the finest, by the quoted margin
    gap = abs(r46["full"]["tip_u"][1] - rfine["full"]["tip_u"][1])
    assert not r46["full"]["within_tolerance"] and f"({gap:.3f} mm, tolerance 0.029 mm)" in doc
    assert result["selected"]["nodes"] == finest       # no coarser mesh qualifies (yet)
    # at the fixed material point: the gap quoted, and the one-way trend over the series the prose states
    ref_gap = abs(r46["full"]["reference_u"][1] - rfine["full"]["reference_u"][1])
    assert f"{ref_gap:.3f} mm" in readme and f"({ref_gap:.3f} mm, 14× the tolerance)" in doc
    assert round(ref_gap / 0.029) == 14
    rows = sorted(result["rows"], key=lambda r: r["nodes"])
    uy = [-r["full"]["reference_u"][1] for r in rows]
    assert all(a > b for a, b in zip(uy, uy[1:], strict=False))
    assert ", ".join(f"{v:.3f}" for v in uy) + " mm from 1k to 180k" in doc
    assert f"{uy[0]:.3f} mm at 1k to {uy[-1]:.3f} mm at 180k" in readme
    # the last two refinement steps, quoted in both: shrinking, but each still beyond the tolerance
    steps = [uy[-3] - uy[-2], uy[-2] - uy[-1]]
    assert steps[0] > steps[1] > 0.029
    quoted = f"by {steps[0]:.3f} mm from 46k to 101k and {steps[1]:.3f} mm from 101k to 180k"
    assert quoted in readme
    assert f"({steps[0]:.3f} mm\nfrom 46k to 101k, {steps[1]:.3f} mm from 101k to 180k".replace("\n", " ") in doc


def test_provenance_records_each_archived_mesh_with_time_and_memory():
    prov = json.loads((ARCHIVE / "provenance.json").read_text())
    meshes = {m["folder"]: m for m in prov["meshval"]["meshes"]}
    assert set(meshes) == {r["folder"] for r in _result()["rows"]}
    for m in meshes.values():
        if m["status"] == "ok":
            assert m["solver_wall_s"] > 0 and m["peak_rss_mb"] > 0
    assert prov["machine"]["cores"] and prov["git_commit"] and prov["date"]
    for png in ("meshval-tip-displacement.png", "meshval-sl-volume.png", "meshval-tip-stress.png",
                "meshval-box-volume.png"):
        assert (ARCHIVE / "figures" / png).stat().st_size > 1000


def _readme_part_rows() -> dict[str, list[str]]:
    text = (ROOT / "README.md").read_text()
    head = text.index("| part | runs ok / failed | solve paths (runs) |")
    rows = {}
    for line in text[head:].splitlines()[2:]:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in line.strip("|").split("|")]
        rows[cells[0]] = cells
    return rows


def test_the_readme_reproduction_rows_are_the_archived_parts():
    labels = {"single": "single muscles (§6.1)", "hydrostat": "hydrostat (§6.2.2)",
              "abd-el-malek": "Abd-El-Malek (§6.2.1)", "halle": "Halle's vowels (§6.2.3)", "d1": "D1 (§5.1-5.3)"}
    rows = _readme_part_rows()
    assert set(rows) == set(labels.values())
    for part, label in labels.items():
        rec = json.loads((ARCHIVE / "parts" / part / "part.json").read_text())
        cells = rows[label]
        assert cells[1] == f"{rec['state']['ok']} / {rec['state']['failed']}", part
        assert cells[2] == ", ".join(f"{k} {v}" for k, v in rec["solve_paths"].items()), part
        assert cells[3] == ", ".join(f"{k} {v:.0f}" for k, v in rec["median_solver_s"].items()), part
        ver = re.search(r"max \|Δu\| = (\S+) of max \|u\| \(tolerance \S+\); from the tight equilibrium: "
                        r"runs (\S+), FEBio's path (\S+): (\w+)", rec["verification"]["text"]).groups()
        assert rec["verification"]["passed"] and cells[4] == (
            f"max ‖Δu‖ {ver[0]} of max ‖u‖; from the tight equilibrium: ours {ver[1]}, FEBio's path {ver[2]}: "
            f"{ver[3]}"), part
    halle = next(v for v in json.loads((ARCHIVE / "verdicts.json").read_text()) if v["id"] == "Halle's vowels")
    readme = " ".join((ROOT / "README.md").read_text().split())
    assert not halle["agrees"] and "Halle's vowels, **not reproduced**" in readme
    verdicts = json.loads((ARCHIVE / "verdicts.json").read_text())
    checked = [v for v in verdicts if v["status"] == "checked"]
    validation = [v for v in verdicts if not v["calibrated"]]
    assert f"the archive now judges {len(checked)}" in readme
    assert f"of the {len(validation)} it was not tuned on, {sum(v['agrees'] is True for v in validation)} reproduce" in readme
    assert f"{sum(v['agrees'] is False for v in validation)} do not, and " \
           f"{sum(v['status'] == 'waiting for runs' for v in validation)} wait for runs" in readme
    for cond in halle["conditions"]:
        if "(margin -" in cond:       # the failing conditions, quoted with their margins
            margin = cond.split("(margin -")[1].rstrip(")")
            assert f"by {margin} mm" in readme or f"{margin} mm above" in readme, cond


def test_the_d1_components_quoted_in_readme_are_the_archived_analysis():
    pca = json.loads((ARCHIVE / "analyses.json").read_text())["pca d1"]["ok"]
    readme = " ".join((ROOT / "README.md").read_text().split())
    p1, first7 = 100 * pca["explained"][0], 100 * pca["cumulative"][6]
    assert f"p1 explains {p1:.2f} %" in readme and f"the first 7 {first7:.2f} %" in readme
    assert f"and {pca['n_for_99']} components reach 99 %" in readme


def test_the_test_sets_failed_verification_quoted_in_readme_is_its_record():
    rec = ROOT / "dev-notes" / "2026-12-22" / "test-part-46k" / "verify.json"
    ver = json.loads(rec.read_text())
    worst = max(ver["runs"], key=lambda r: r["rel_du_equilibrium"])
    readme = " ".join((ROOT / "README.md").read_text().split())
    assert not ver["passed"] and worst["rel_du_equilibrium"] > ver["tolerance"]
    assert (f"{worst['rel_du_equilibrium']:.2e} of max ‖u‖ from the tight equilibrium (tolerance "
            f"{ver['tolerance']:.0e}; FEBio's path {worst['plain_rel_du_equilibrium']:.2e})") in readme
    assert not (ARCHIVE / "parts" / "test").exists()   # refused, not mixed into the archive
