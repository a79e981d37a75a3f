"""Checks of the DEV model and the FEBio test double that tests/_fixtures.py shares with the study, dispatch
and harvest tests (``dev_model``: the DEV deck c02_sl as a model folder the real deck writer accepts;
``fake_febio``: FEBio's reference logs replayed by the deck's levels)."""

from __future__ import annotations

from _fixtures import dev_model, fake_febio

# ------------------------------------------------------------------------------------------- tests


def test_dev_model_is_accepted_by_the_real_deck_writer(tmp_path):
    from tonguepipe.deck import write_run_deck

    model = dev_model(tmp_path / "model")
    deck = write_run_deck(model, {"SL": 0.35}, tmp_path / "r")
    text = deck.read_text()
    assert 'from="../model/model.feb"' in text and "SL=0.35" in text


def test_fake_febio_replays_reference_logs(tmp_path):
    import subprocess

    from tonguepipe.deck import write_run_deck
    from tonguepipe.harvest import parse_log

    exe = fake_febio(tmp_path / "bin")
    model = dev_model(tmp_path / "model")
    ok = write_run_deck(model, {"SL": 0.35}, tmp_path / "a")
    bad = write_run_deck(model, {"GG": 0.35}, tmp_path / "b")
    assert subprocess.run([exe, "-i", ok, "-o", tmp_path / "a.log"]).returncode == 0
    assert subprocess.run([exe, "-i", bad, "-o", tmp_path / "b.log"]).returncode == 1
    assert parse_log(tmp_path / "a.log").ok
    assert parse_log(tmp_path / "b.log").reason == "negative Jacobian"
