"""FEBio 4.11's registry (tonguepipe/solver/febiomech.json) against the solver's code, the table in
docs/solver.md, and the per-deck verdict ``tonguepipe-solve --check``."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from _paths import REPO, dev_deck

from tonguepipe.solver import features
from tonguepipe.solver.feb import boundary, loaddata, loads, material, meshdata
from tonguepipe.solver.materials.registry import BY_CATEGORY, MAT3


def test_rows_are_well_formed():
    rows = features.registry()
    assert len(rows) > 300                          # FEBio 4.11 registers 350 of these names
    keys = [(r.kind, r.name) for r in rows]
    assert len(keys) == len(set(keys)), "a (kind, name) twice"
    for r in rows:
        assert r.state in features.STATES, r
        assert r.febio_class.startswith(("FE", "BFGS")) or r.febio_class, r
        if r.state in ("close", "unsupported", "out of scope"):
            assert r.why, f"{r.name}: a {r.state} row says why"


def test_state_follows_the_code():
    """exact/close exactly where the code reads the name (materials/registry.py, the readers in feb/)."""
    wrong = [f"{r.kind} {r.name!r} is {r.state} but the code "
             f"{'reads' if features.code_supports(r.kind, r.name) else 'does not read'} it"
             for r in features.registry()
             if features.code_supports(r.kind, r.name) != (r.state in features.SUPPORTED)]
    assert not wrong, "febiomech.json: " + "; ".join(wrong)


def test_everything_the_code_reads_has_a_row():
    have = {(r.kind, r.name) for r in features.registry()}
    cat_kind = {c: k for k, c in features.MATERIAL_KINDS.items()}
    missing = [(c, n) for c, n in BY_CATEGORY if (cat_kind.get(c), n) not in have]
    # elastic-category fibre laws etc. are rows of kind "elastic" too; "active" laws are rows of kind "active"
    assert not missing, f"registered in materials/registry.py but not in febiomech.json: {missing}"
    for kind, names in (("mat3 valuator", MAT3), ("scalar valuator", material.SCALAR_VALUATORS),
                        ("boundary condition", boundary.BC_TYPES), ("nodal load", loads.NODAL_LOAD_TYPES),
                        ("surface load", loads.SURFACE_LOAD_SETTINGS), ("body load", loads.BODY_LOAD_TYPES),
                        ("constraint", boundary.CONSTRAINT_TYPES), ("initial condition", boundary.INITIAL_TYPES),
                        ("load controller", loaddata.CONTROLLER_TYPES), ("data generator", meshdata.GENERATORS)):
        for n in names:
            assert (kind, n) in have, f"the reader reads {kind} {n!r}, which febiomech.json lacks"


def test_docs_table_is_generated_from_the_file():
    text = (REPO / "docs" / "solver.md").read_text()
    assert features.table() in text, ("docs/solver.md's registry table is stale: run "
                                      "`python -m tonguepipe.solver.features --docs docs/solver.md`")


def test_rewrite_docs_replaces_the_block(tmp_path):
    p = tmp_path / "x.md"
    p.write_text(f"# x\n\n{features.BEGIN}\nSTALE-ROWS\n{features.END}\n\nafter\n")
    assert features.rewrite_docs(p)
    assert features.table() in p.read_text() and "STALE-ROWS" not in p.read_text() and p.read_text().endswith("after\n")
    assert not features.rewrite_docs(p)
    (tmp_path / "y.md").write_text("no block\n")
    with pytest.raises(ValueError, match="no febiomech table block"):
        features.rewrite_docs(tmp_path / "y.md")


def _solve_cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "tonguepipe.solver", *args], capture_output=True, text=True,
                          cwd=cwd, timeout=300)


def test_check_lists_the_features_of_a_supported_deck():
    deck = dev_deck("c11_passive_pull_plain_mr")
    uses = features.deck_features(deck)
    kinds = {(u.kind, u.name) for u in uses}
    assert ("uncoupled", "Mooney-Rivlin") in kinds
    assert ("boundary condition", "zero displacement") in kinds
    assert ("load controller", "loadcurve") in kinds
    assert all(u.state in features.SUPPORTED for u in uses)
    assert all(u.where.startswith(str(deck)) and u.where.rsplit(":", 1)[1].isdigit() for u in uses)
    r = _solve_cli("--check", str(deck))
    assert r.returncode == 0, r.stdout + r.stderr
    assert "uncoupled 'Mooney-Rivlin': exact" in r.stdout
    assert r.stdout.strip().splitlines()[-1].endswith("reader check: ok (the deck reads, every law builds, "
                                                      "no inverted element)")
    assert not (deck.parent / (deck.stem + ".log")).exists()     # nothing solved, no log


def test_check_names_the_unsupported_features(tmp_path):
    text = dev_deck("c11_passive_pull_plain_mr").read_text()
    assert 'type="Mooney-Rivlin"' in text
    bad = tmp_path / "bad.feb"
    bad.write_text(text.replace('type="Mooney-Rivlin"', 'type="uncoupled reactive fatigue"', 1))
    r = _solve_cli("-check", str(bad))
    assert r.returncode == 1
    line = next(ln for ln in r.stdout.splitlines() if "'uncoupled reactive fatigue'" in ln)
    assert line.startswith(f"{bad}:") and line.endswith("uncoupled 'uncoupled reactive fatigue': unsupported: not built")
    last = r.stdout.strip().splitlines()[-1]
    assert "1 not; reader check: error:" in last and "unknown material type 'uncoupled reactive fatigue'" in last
    assert "nearest supported:" in last
    junk = tmp_path / "junk.feb"
    junk.write_text(text.replace('type="Mooney-Rivlin"', 'type="no such law"', 1))
    r = _solve_cli("--check", str(junk))
    assert r.returncode == 1 and "'no such law': unsupported: not a name FEBio 4.11 registers" in r.stdout
    r = _solve_cli("--check", str(tmp_path / "missing.feb"))
    assert r.returncode == 1 and r.stderr.startswith("error: ") and len(r.stderr.strip().splitlines()) == 1


def test_unsupported_names_are_one_line_with_the_nearest_supported(tmp_path):
    from tonguepipe.solver.check import check_deck
    from tonguepipe.solver.fe_model import FebInputError

    text = dev_deck("c11_passive_pull_plain_mr").read_text()
    for old, new, want in (('type="Mooney-Rivlin"', 'type="Mooney-Rivlinn"', "(nearest supported: Mooney-Rivlin"),
                           ('type="zero displacement"', 'type="zero displacements"',
                            "(nearest supported: zero displacement")):
        assert old in text
        p = tmp_path / "d.feb"
        p.write_text(text.replace(old, new, 1))
        with pytest.raises(FebInputError) as e:
            check_deck(p)
        msg = str(e.value)
        assert "\n" not in msg and want in msg and msg.startswith(f"{p}:")


def test_the_registry_file_ships_with_the_package():
    assert (Path(features.__file__).parent / "febiomech.json").is_file()
    assert features.source()["tag"] == "v4.11"


def test_check_lists_contact_and_rigid_bodies_as_read(tmp_path):
    from contact_decks import contact_deck, rigid_deck

    for name, text in (("press.feb", contact_deck("hex8")), ("rigid.feb", rigid_deck())):
        deck = tmp_path / name
        deck.write_text(text)
        uses = features.deck_features(deck)
        assert all(u.state in features.SUPPORTED for u in uses), [u for u in uses if u.state not in features.SUPPORTED]
    kinds = {(u.kind, u.name) for u in features.deck_features(tmp_path / "press.feb")}
    assert ("contact", "sliding-elastic") in kinds
    other = tmp_path / "potential.feb"  # a contact type of FEBio's that the bundled solver does not read
    other.write_text(contact_deck("hex8").replace('type="sliding-elastic"', 'type="contact potential"', 1))
    [use] = [u for u in features.deck_features(other) if u.kind == "contact"]
    assert use.state == "unsupported" and "sliding-elastic" in use.why
