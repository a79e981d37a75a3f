"""AssignProperties on the phantom's 46k-node mesh (slow; skipped unless runs/mesh_46k and runs/phantom exist)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
MESH, ANATOMY = ROOT / "runs" / "mesh_46k", ROOT / "runs" / "phantom"


@pytest.mark.slow
@pytest.mark.skipif(not (MESH / "mesh_node.ascii").is_file() or not ANATOMY.is_dir(), reason="phantom 46k mesh not built")
def test_phantom_46k_symmetric_model(tmp_path):
    from tonguepipe.assign import TISSUES
    from tonguepipe.deck.model_dir import build_model_dir
    from tonguepipe.deck.run import write_run_deck
    from tonguepipe.deck.validate import check_deck

    info, a = build_model_dir(MESH, ANATOMY, "symmetric", tmp_path / "model")
    muscle = a.tissue != TISSUES.index("mucosa")
    assert np.all(a.control[muscle] >= 0)
    assert all(n > 0 for n in info["control_elements"].values())  # every muscle is in the mesh
    assert all(n > 0 for n in info["fixed_nodes"].values())  # every site fixes some nodes
    deck = write_run_deck(tmp_path / "model", {"SL": 0.35}, tmp_path / "run")
    assert deck.stat().st_size < 20_000
    assert check_deck(deck) == []
