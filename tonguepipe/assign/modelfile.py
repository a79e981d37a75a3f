"""``model.json`` of a model folder: the keys of docs/INTERFACES.md §3, read back and validated.

Contract keys: scheme, controls, control_elements, n_nodes, n_el, mesh_hash, tip_node,
surface_nodes_file, fixed_nodes, hyoid, node_ids_1based. Extra keys (backward compatible additions):
``model_file`` ("model.feb"), ``element_order_file`` (FEBio element id k+1 -> 0-based mesh element,
one per line: the shared model groups elements by domain), ``domains`` (the domain/material names in
deck order, empty controls left out), ``empty_controls``, ``shift_per_mm`` (hyoid/mandible displacement
per mm of a run's shift), ``hyoid_nodes``/``mandible_nodes`` (counts), ``midsagittal_x_mm``,
``muscle_elements``, ``muscle_volumes_mm3``, ``fallback_elements``, ``n_laminae``, ``m_laminae``,
``assignment_file`` (per-element arrays, .npz), ``fragments``, ``mesh``, ``anatomy``.
"""

from __future__ import annotations

import json
from pathlib import Path

from tonguepipe.errors import InputFileError

REQUIRED = {
    "scheme": str,
    "controls": list,
    "control_elements": dict,
    "n_nodes": int,
    "n_el": int,
    "mesh_hash": str,
    "tip_node": int,
    "surface_nodes_file": str,
    "fixed_nodes": dict,
    "hyoid": bool,
    "node_ids_1based": bool,
}


def load_model(model_dir: str | Path) -> dict:
    """model.json of ``model_dir`` as a dict, validated (InputFileError naming the file and the problem).

    ``model_dir`` may also be the model.json file itself. The dict gains ``"model_dir"`` (its folder).
    """
    p = Path(model_dir)
    path = p if p.suffix == ".json" else p / "model.json"
    if not path.is_file():
        raise InputFileError(f"{path}: no model.json (make one with `tonguepipe assign --out {p}`)")
    try:
        data = json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise InputFileError(f"{path}: not valid JSON ({exc})") from exc
    if not isinstance(data, dict):
        raise InputFileError(f"{path}: not a JSON object")
    for key, typ in REQUIRED.items():
        if key not in data:
            raise InputFileError(f"{path}: missing key {key!r}")
        if not isinstance(data[key], typ) or (typ is int and isinstance(data[key], bool)):
            raise InputFileError(f"{path}: key {key!r} must be {typ.__name__}")
    if set(data["control_elements"]) != set(data["controls"]):
        raise InputFileError(f"{path}: control_elements does not name the same controls as controls")
    if not 0 <= data["tip_node"] < data["n_nodes"]:
        raise InputFileError(f"{path}: tip_node {data['tip_node']} is not a node of the mesh")
    model_file = path.parent / data.get("model_file", "model.feb")
    if not model_file.is_file():
        raise InputFileError(f"{model_file}: the shared model named by {path} is missing")
    data["model_dir"] = str(path.parent)
    return data
