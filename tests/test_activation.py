"""What an activation level means (tonguepipe/activation.py): the one set of limits, and the deck encoding read
back from a solved deck alone, as the design asked, as the solver applied it and as export evaluates it."""

from __future__ import annotations

import math

import numpy as np
import pytest
from _fixtures import DEV_CONTROLS, dev_model

from tonguepipe import activation
from tonguepipe.deck.reader import read_deck
from tonguepipe.deck.run import DeckOptions, write_run_deck
from tonguepipe.errors import ActivationError, DeckError, InputFileError, StudyError


@pytest.mark.parametrize("value", [0, 0.0, 0.175, activation.FULL_ACTIVATION_MPA, 2 * activation.FULL_ACTIVATION_MPA,
                                   activation.MAX_LEVEL_MPA, np.float32(0.1), np.int64(1)])
def test_levels_in_range_are_levels(value):
    assert activation.check_level(value) == float(value)
    assert not activation.bad_levels(np.array([float(value)])).any()


@pytest.mark.parametrize("value", [-0.01, activation.MAX_LEVEL_MPA + 1e-9, math.nan, math.inf, True, "0.35", None])
def test_everything_else_is_refused_by_the_one_check(value):
    with pytest.raises(ActivationError, match=r"not a (level|number)") as exc:
        activation.check_level(value, "control GG")
    assert str(exc.value).startswith("control GG: ") and "\n" not in str(exc.value)
    # the one error serves the deck writer's callers and the study's alike
    assert isinstance(exc.value, DeckError) and isinstance(exc.value, StudyError)
    if not isinstance(value, (bool, str, type(None))):
        assert activation.bad_levels(np.array([value], float)).all()


def test_check_levels_fills_missing_controls_and_names_unknown_ones():
    assert activation.check_levels(["GG", "SL"], {"SL": 0.2}) == {"GG": 0.0, "SL": 0.2}
    with pytest.raises(ActivationError, match="unknown control.*XX"):
        activation.check_levels(["GG", "SL"], {"XX": 0.1}, "activations")
    with pytest.raises(ActivationError, match="expected {control: MPa}"):
        activation.check_levels(["GG"], [0.1])


def test_the_encoding_round_trips():
    for level in (0.0, 0.1, 0.175, 0.35, 0.7, 1.0):
        assert activation.curve_end(level) * activation.FULL_ACTIVATION_MPA * activation.DECK_ASCL == pytest.approx(level)
        assert activation.curve_control(activation.curve_name("SG_L")) == "SG_L"
    assert activation.curve_end(activation.FULL_ACTIVATION_MPA) == 1.0
    assert activation.curve_control("shift_hyoid_x") is None


@pytest.fixture(scope="module")
def solved(tmp_path_factory):
    """A D2-style row of the DEV model (three different levels, one control at rest) written and solved."""
    from tonguepipe.solver.api import solve
    from tonguepipe.studies import make_design

    tmp = tmp_path_factory.mktemp("activation")
    model = dev_model(tmp / "model")
    design = make_design("levels", DEV_CONTROLS, levels=[0.0, 0.1, 0.175, 0.35])
    row = next(i for i in range(design.n_runs)
               if len({float(v) for v in design.levels[i]}) == 4)   # every level once: no control mistaken for another
    levels = design.row_levels(row)
    deck = write_run_deck(model, levels, tmp / "run", DeckOptions(stresses=True))
    res = solve(deck, tmp / "run" / "run.log")
    assert res.ok, res.message
    return deck, levels, res


def test_a_solved_deck_applies_the_designs_levels_read_back_from_the_deck_alone(solved):
    from tonguepipe.solver.timestepper import activation as solver_ascl

    deck, levels, res = solved
    fm = read_deck(deck)
    applied = activation.deck_levels(fm)
    assert set(applied) == set(DEV_CONTROLS)
    for c in DEV_CONTROLS:
        assert applied[c] == pytest.approx(levels[c], rel=1e-11, abs=1e-15)   # the deck writes 12 digits
    # the solver's own activation scale at the end of the run is the one export evaluates stresses at
    t_end = activation.final_time(fm)
    assert res.time == pytest.approx(t_end)
    np.testing.assert_allclose(solver_ascl(fm, t_end), activation.domain_scales(fm, levels), rtol=1e-11, atol=0)


def test_export_evaluates_the_stresses_the_solver_logged(solved):
    """export vtu's re-evaluation (the deck's own domain -> control mapping) gives the solver's logged stresses."""
    from tonguepipe.export.vtu import RunFields
    from tonguepipe.solver.logfile import parse_log

    deck, levels, res = solved
    rf = RunFields(deck)
    rf.check_levels(levels, "r")
    ours = np.concatenate([o["stress"] for o in rf.fields(res.displacements, levels)])
    rec = next(r for r in reversed(parse_log(deck.with_name("run.log")).records) if r.columns[:1] == ["sx"])
    row_of = {int(e): i for i, e in enumerate(rec.ids)}
    logged = rec.values[[row_of[int(e)] for e in rf.model.elem_ids()], :6]
    assert np.abs(ours - logged).max() <= 1e-5 * np.abs(logged).max()
    # the same stresses at another activation are not these: the test sees a wrong decoding
    other = {c: (0.35 if v == 0 else v / 2) for c, v in levels.items()}
    wrong = np.concatenate([o["stress"] for o in rf.fields(res.displacements, other)])
    assert np.abs(wrong - logged).max() > 1e-2 * np.abs(logged).max()


def test_export_refuses_a_store_whose_levels_the_deck_does_not_apply(solved):
    from tonguepipe.export.vtu import RunFields

    deck, levels, _ = solved
    rf = RunFields(deck)
    moved = dict(levels, SL=levels["SL"] + 0.05)
    with pytest.raises(InputFileError, match="does not apply the store's levels: SL"):
        rf.check_levels(moved, "r1")


def test_the_domain_to_control_mapping_is_the_decks_own_not_the_domain_names(tmp_path):
    """A deck whose SL domain and material are named otherwise still drives that domain by SL's curve."""
    from tonguepipe.export.vtu import RunFields

    levels = {"SL": 0.2, "GG": 0.1}
    deck = write_run_deck(dev_model(tmp_path / "model"), levels, tmp_path / "a", DeckOptions(standalone=True))
    renamed = tmp_path / "b" / "run.feb"
    renamed.parent.mkdir()
    renamed.write_text(deck.read_text().replace('"SL"', '"lingualis"'))   # the curve stays act_SL
    fa, fb = read_deck(deck), read_deck(renamed)
    names = [d.name for d in fb.domains]
    assert "lingualis" in names and "SL" not in names
    assert activation.deck_levels(fb) == pytest.approx(activation.deck_levels(fa))
    scales = RunFields(renamed).ascl(levels)
    assert scales == pytest.approx(activation.domain_scales(fa, levels))
    assert scales[names.index("lingualis")] == pytest.approx(levels["SL"] / activation.FULL_ACTIVATION_MPA)
