"""Helpers shared by the study/dispatch/harvest tests, and checks of them.

``dev_model`` turns the DEV reference deck c02_sl (tests/data/febio/dev; 1,886 nodes, controls SL TV VR GG)
into a model folder that the real deck writer accepts, so studies can be built without the anatomy/mesh/assign stages.
``fake_febio`` writes a test double for the external FEBio program: it replays FEBio's own reference
logs (normal termination, error termination with negative Jacobians, or a crash) chosen by the deck's
levels, so the febio backend, the retry rule and the harvester are exercised on real FEBio output.
"""

from __future__ import annotations

import os
import shutil
import stat
import sys
from pathlib import Path

from _paths import DEV, dev_deck

DEV_CONTROLS = ["SL", "TV", "VR", "GG"]


def dev_model(folder: Path) -> Path:
    """A model folder (model.feb, model.json, mesh.npz, ...) from the DEV deck c02_sl."""
    from tonguepipe.deck.reader import model_mesh_of_deck, read_deck
    from tonguepipe.layout.model import ModelDir, ModelFiles

    files = ModelFiles(folder)
    folder.mkdir(parents=True, exist_ok=True)
    shutil.copy(dev_deck("c02_sl"), files.model_feb)
    mesh = model_mesh_of_deck(files.model_feb)
    domains = [d.name for d in read_deck(files.model_feb).domains]
    model = {
        "scheme": "dev",
        "controls": DEV_CONTROLS,
        "control_elements": {"SL": 2000, "TV": 1550, "VR": 1495, "GG": 1970},
        "n_nodes": mesh.n_nodes,
        "n_el": mesh.n_el,
        "mesh_hash": "dev-c02",
        "tip_node": 130,
        "surface_nodes_file": "surface_nodes.txt",
        "fixed_nodes": {"post_patch": 23, "ant_patch": 7},
        "hyoid": False,
        "node_ids_1based": True,
        "domains": domains,
    }
    ModelDir.write(folder, model, mesh)
    return folder


FAKE = r'''#!{python}
"""Test double for FEBio: -i DECK -o LOG; replays a reference log chosen from the deck's levels."""
import gzip, os, re, signal, sys, time
args = sys.argv[1:]
deck, log = args[args.index("-i") + 1], args[args.index("-o") + 1]
text = open(deck).read()
m = re.search(r"levels \(MPa\) ([^,]*(?:, [A-Z]+=[0-9.e-]+)*)", text)
levels = dict(kv.split("=") for kv in m.group(1).split(", ")) if m and "=" in m.group(1) else {{}}
levels = {{k: float(v) for k, v in levels.items()}}
fixed = "stepping fixed" in text
time.sleep(float(os.environ.get("FAKE_FEBIO_SLEEP", "0")))
if os.environ.get("FAKE_FEBIO_RECORD"):
    open(os.environ["FAKE_FEBIO_RECORD"], "a").write(os.getcwd() + "\n")
ref = "{ref}"
if levels.get("TV") == 0.35 and levels.get("VR") == 0.35:
    open(log, "w").write(gzip.open(ref + "/c02_sl/febio.log.gz", "rt").read()[:5000])
    os.kill(os.getpid(), signal.SIGSEGV)
if levels.get("GG") == 0.35 and not fixed:
    open(log, "w").write(gzip.open(ref + "/c08c_sl_ascl100/febio.log.gz", "rt").read())
    sys.exit(1)
open(log, "w").write(gzip.open(ref + "/c02_sl/febio.log.gz", "rt").read())
sys.exit(0)
'''


def fake_febio(folder: Path) -> Path:
    """An executable ``febio4`` test double in ``folder`` (see the module docstring)."""
    folder.mkdir(parents=True, exist_ok=True)
    exe = folder / "febio4"
    exe.write_text(FAKE.format(python=sys.executable, ref=DEV))
    exe.chmod(exe.stat().st_mode | stat.S_IXUSR | stat.S_IXGRP | stat.S_IXOTH)
    return exe


def levels_csv(path: Path, rows: list[dict]) -> Path:
    lines = [",".join(DEV_CONTROLS)] + [",".join(str(r.get(c, 0)) for c in DEV_CONTROLS) for r in rows]
    path.write_text("\n".join(lines) + "\n")
    return path


def cli_env(tmp_path: Path, **extra) -> dict:
    env = {**os.environ, "TONGUEPIPE_RUNS": str(tmp_path / "runs"), **extra}
    return env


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
