"""The pipeline's reads of ``.feb`` decks, all through the solver's reader (:func:`tonguepipe.solver.feb.read_feb`).

There is one ``.feb`` reader in the project, the solver's; this module only adapts it: the solver's input
errors become :class:`DeckError`, and :func:`model_mesh_of_deck` turns a whole deck (one with materials,
e.g. one of FEBio's reference decks) into the arrays of a model folder's ``mesh.npz``.

``<Section from="…"/>`` paths are opened as FEBio opens them (relative to the working directory) and,
failing that, relative to the deck's folder, so a run deck reads back with its shared model.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from tonguepipe.errors import DeckError
from tonguepipe.layout.model import ModelMesh


def read_deck(path: str | Path):
    """The deck at ``path`` (with its includes) as the solver reads it: a :class:`tonguepipe.solver.fe_model.FEModel`.

    :class:`DeckError` with the solver's message (file:line: <tag>: problem) when the deck is not one
    the solver (and FEBio) accepts.
    """
    from tonguepipe.solver.fe_model import FebInputError
    from tonguepipe.solver.feb import read_feb

    path = Path(path)
    if path.is_dir():
        raise DeckError(f"{path}: is a folder, not a .feb deck")
    try:
        return read_feb(path)
    except FebInputError as exc:
        raise DeckError(str(exc)) from None
    except (ValueError, OverflowError, KeyError, IndexError, TypeError) as exc:
        # the solver's reader names what it checks; anything else it trips on is still an input error
        raise DeckError(f"{path}: unreadable deck ({type(exc).__name__}: {exc})") from None


def model_mesh_of_deck(path: str | Path) -> ModelMesh:
    """A whole deck's mesh as the arrays of a model folder's mesh.npz (tet4 elements in element-id order).

    Node ids must be unique and element ids 1..n_el (each element's row is its id - 1), as FEBio writes them.
    """
    from tonguepipe.mesh.surface import boundary_nodes

    fm = read_deck(path)
    if any(d.elem_type != "tet4" for d in fm.domains):
        raise DeckError(f"{path}: only tet4 meshes can be a model's mesh")
    ids = fm.elem_ids()
    order = np.argsort(ids, kind="stable")
    if not np.array_equal(ids[order], np.arange(1, len(ids) + 1)):
        raise DeckError(f"{path}: element ids are not 1..{len(ids)}")
    tets = np.concatenate([d.conn for d in fm.domains]).astype(np.int64)[order]
    domain = np.concatenate([np.full(len(d.conn), k, np.int16) for k, d in enumerate(fm.domains)])[order]
    fibres = np.concatenate([np.zeros((len(d.conn), 3)) if d.fibres is None else np.asarray(d.fibres, float)
                             for d in fm.domains])[order]
    fixed = np.unique(np.concatenate([np.asarray(bc.nodes, np.int64) for bc in fm.fixed] or [np.zeros(0, np.int64)]))
    return ModelMesh(
        points=np.asarray(fm.X, np.float64),
        node_ids=np.asarray(fm.node_ids, np.int64),
        tets=tets,
        element_order=np.arange(len(tets), dtype=np.int64),
        domain=domain,
        fibres=fibres,
        surface_nodes=np.asarray(boundary_nodes(tets), np.int64),
        fixed_nodes=fixed,
    ).check(path)
