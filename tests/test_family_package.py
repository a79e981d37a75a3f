"""The family strategy's package (issue 28): one list of strategy names, the study found through the layout."""

from __future__ import annotations

import subprocess
import sys

from tonguepipe.layout.study import RUN_DECK, StudyDir, run_of_deck


def test_strategy_names_are_the_solvers_plus_family():
    from tonguepipe import family, solver

    assert family.STRATEGIES == (*solver.STRATEGIES, "family")
    assert family.default_strategy("bundled") == "family" and family.default_strategy("febio") == "exact"


def test_the_names_load_no_solver_numerics():
    """The CLI reads the names (choices.chosen_strategy): that must not compile the solver's kernels."""
    code = ("import sys, tonguepipe.family as f; f.STRATEGIES; "
            "print(sorted(m for m in ('numba', 'numpy', 'tonguepipe.solver.fast') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_a_run_deck_finds_its_study_through_the_layout(tmp_path):
    study = StudyDir(tmp_path / "s")
    run = study.run("0123456789abcdef")
    run.fallback_deck.parent.mkdir(parents=True)
    run.deck.write_text("<febio_spec/>")
    assert run_of_deck(run.deck) is None            # no study.json yet: not a study
    study.study_json.write_text("{}")
    found = run_of_deck(run.deck)
    assert found is not None
    assert found[0].folder == study.folder.resolve() and found[1].run_id == run.run_id
    assert run_of_deck(run.fallback_deck) is None   # the retry deck is FEBio's path, no family state
    other = tmp_path / "other"                       # a deck in a study's folder other than runs/
    loose = other / "decks" / "0123456789abcdef" / RUN_DECK
    loose.parent.mkdir(parents=True)
    (other / "study.json").write_text("{}")
    assert run_of_deck(loose) is None
