"""The numbers and statements the dissertation reports (T. A. Baker 2008), for the report and the checks.

They are transcribed once, in the package data file ``dissertation.json`` beside this module (shipped in the
wheel: pyproject.toml's package-data); this module is its one reader and gives each entry its name, with
lists as tuples, as the tables are records. Sections: §4.8 (Tables 4.3-4.4), §5.2 PCA percentages,
Tables 5.1-5.7, §5.5, Chapter 6 (the single-muscle statements of §6.1, Tables 6.1-6.2 of §6.2.2, the
hemiplegia Tables 6.4-6.5 and the §6.3 PCA statements).
"""

from __future__ import annotations

import json
from importlib.resources import files
from typing import Any

DATA_FILE = "dissertation.json"


def _records(value: Any) -> Any:
    """JSON's lists as tuples (the tables were written as tuples: rows compare and hash as records)."""
    if isinstance(value, list):
        return tuple(_records(v) for v in value)
    if isinstance(value, dict):
        return {k: _records(v) for k, v in value.items()}
    return value


def load() -> dict[str, Any]:
    """Every entry of ``dissertation.json``, lists as tuples."""
    return _records(json.loads(files(__package__).joinpath(DATA_FILE).read_text(encoding="utf-8")))


_DATA = load()
_R2 = _DATA["r2_tables"]

MUSCLES = _DATA["muscles"]
PARAMS = tuple(f"p{i}" for i in range(1, 8))

#: §4.8, Table 4.3 (nodes, elements; None where the table has none) and Table 4.4 (front-most node, mm), one
#: row per mesh; the mesh the dissertation selected (its node count).
MESHES = _DATA["table_4_3_4_4"]
SELECTED_NODES = _DATA["selected_nodes"]

# §5.2.3-5.2.5: percentages of variance (p1, first 3, first 7), components for 99 % and for 100 %.
PCA = _DATA["pca"]
D3_N99 = _DATA["d3_n99"]  # §5.5: components of P3 for > 99 %
D4_N99 = _DATA["d4_n99"]  # §6.3.1
D5_ON_P4_N99 = _DATA["d5_on_p4_n99"]
SINGLE_PCA_N100 = _DATA["single_pca_n100"]  # §6.1.3: all the variance of the single-muscle postures in six

# Tables 5.1-5.6: adjusted r². Forward (activations -> parameters) by parameter, backward by muscle.
# Tables 6.4-6.5 (§6.3.2): hemiplegia, adjusted r² of the linear regressions fitted on D4.
TABLE_5_1, TABLE_5_2, TABLE_5_3 = _R2["5.1"], _R2["5.2"], _R2["5.3"]
TABLE_5_4, TABLE_5_5, TABLE_5_6 = _R2["5.4"], _R2["5.5"], _R2["5.6"]
TABLE_6_4, TABLE_6_5 = _R2["6.4"], _R2["6.5"]

#: Table 5.7: activations (MPa, GG HG SG TV VR SL IL) at the minimum and maximum of p1..p7 of D2 in P1,
#: keyed (parameter, "min" | "max").
TABLE_5_7 = {(p, side): row for side, rows in _DATA["table_5_7"].items() for p, row in rows.items()}

# §6.2.2, Tables 6.1-6.2: the four extreme postures (a-d), their parameters and the activations the network
# predicted.
INVERSE_POSTURES = _DATA["inverse_postures"]
TABLE_6_1 = _DATA["table_6_1"]
TABLE_6_2 = _DATA["table_6_2"]

# §6.1: what each muscle does alone (both sides, 0.35 MPa).
SINGLE_MUSCLE = _DATA["single_muscle"]
# §6.1.3 / Fig. 6.35: single-muscle ranges as a fraction of the full design's ("34 %-62 %"; our docs).
SINGLE_RANGE_FRACTION = _DATA["single_range_fraction"]

# ------------------------------------------------------------------------------------------ Chapter 6 verdicts
# Each statement Chapter 6 tests, in this project's words: who predicted what, what the dissertation itself
# found on its model (its own failures included), and whether the phantom was calibrated on it. ``held``: did
# the dissertation find the prediction held on its model. ``finding``: the dissertation's result, which our
# check (tonguepipe.reproduce.verdicts) tries to reproduce. ``calibrated``: the phantom (generator v2,
# docs/anatomy.md "Calibration against the dissertation") was changed until this held, so on the phantom it
# is calibration, not validation. Keys: id, section, by, prediction, held, finding, calibrated.
CHAPTER_6 = _DATA["chapter_6"]
