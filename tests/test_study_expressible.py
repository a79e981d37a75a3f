"""A design the model cannot express fails before any run is written and leaves no partial study (issue 12)."""

from __future__ import annotations

import pytest
from _fixtures import dev_model

from tonguepipe.cli import main
from tonguepipe.errors import StudyError
from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study


def test_a_bone_shift_on_a_model_without_hyoid_sets_fails_first_and_leaves_nothing(tmp_path):
    model = dev_model(tmp_path / "model")  # assigned without --hyoid
    csv = tmp_path / "shift.csv"
    csv.write_text("label,shift_mm,SL\nrest then SL,,0.35\nshift then SL,5,0.35\n")
    with pytest.raises(StudyError, match=r"1 of its 2 runs shift the hyoid/jaw .* assign it with --hyoid"):
        create_study(str(tmp_path / "s"), CreateSettings(DesignChoice("csv", csv_path=csv),
                                                         ModelSource(model_dir=model)))
    assert not (tmp_path / "s").exists()


def test_the_cli_says_why_in_one_line(tmp_path, capsys):
    model = dev_model(tmp_path / "model")
    csv = tmp_path / "shift.csv"
    csv.write_text("shift_mm,SL\n10,0.35\n")
    code = main(["study", "create", str(tmp_path / "s"), "--design", "csv", "--csv", str(csv),
                 "--model", str(model)])
    err = capsys.readouterr().err
    assert code != 0 and err.startswith("error: design csv: 1 of its 1 runs shift") and err.count("\n") == 1
    assert not (tmp_path / "s").exists()


def test_a_failing_deck_writer_removes_the_new_study_it_started(tmp_path):
    model = dev_model(tmp_path / "model")
    calls = []

    def failing_writer(model_dir, levels, out, **kw):
        calls.append(out)
        raise StudyError("deck writer failed")

    with pytest.raises(StudyError, match="deck writer failed"):
        create_study(str(tmp_path / "s"), CreateSettings(DesignChoice("levels", levels=[0.0, 0.35]),
                                                         ModelSource(model_dir=model)),
                     deck_writer=failing_writer)
    assert calls and not (tmp_path / "s").exists()
