"""``deck check``: is a deck one FEBio 4 runs as we mean it? (docs/design/deck-conventions.md §3)

The deck is read by the solver's reader (:func:`tonguepipe.deck.reader.read_deck`), which rejects what
FEBio rejects: malformed XML, unknown sections, tags and attributes, undefined materials, load curves,
node sets and nodes, missing fibre data, include problems. On what it returns, the checks of our own
decks: spec 4.0; tet4 elements, positively oriented; node and element ids 1..n in order; material ids
1..n; per-element fibres non-zero; ``c3 = 0`` flagged
(NaN in FEBio >= 4.6); the logfile records ``ux;uy;uz``.

``check_deck(path)`` returns the problems (empty = valid); ``validate_deck(path)`` raises DeckError with
the first.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from tonguepipe.errors import DeckError

from .reader import read_deck


def _contiguous(ids: np.ndarray) -> bool:
    return bool(len(ids) == 0 or np.array_equal(ids, np.arange(1, len(ids) + 1)))


def check_deck(path: str | Path) -> list[str]:
    """Problems found in the deck at ``path`` (after following its includes); [] when it is valid."""
    path = Path(path)
    if not path.exists():
        return [f"{path}: no such file"]
    try:
        fm = read_deck(path)
    except DeckError as exc:
        return [str(exc)]
    problems: list[str] = []
    if fm.spec != "4.0":
        problems.append(f"febio_spec version is {fm.spec!r}, not '4.0'")
    if not fm.materials:
        problems.append("no materials")
    if not _contiguous(fm.node_ids):
        problems.append("node ids are not 1..n_nodes in order")
    if not _contiguous(fm.elem_ids()):
        problems.append("element ids are not 1..n_el in order")
    if any(d.elem_type != "tet4" for d in fm.domains):
        problems.append("an Elements part is not tet4")
    else:
        for d in fm.domains:
            p = fm.X[d.conn]
            vol = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0])
            if (vol <= 0).any():
                problems.append(f"domain {d.name!r}: {int((vol <= 0).sum())} elements are not positively oriented")
    mat_ids = sorted(m.mat_id for m in fm.materials.values())
    if mat_ids != list(range(1, len(mat_ids) + 1)):
        problems.append(f"material ids {mat_ids} are not 1..n")
    for d in fm.domains:
        m = fm.materials.get(d.material or "")
        if m is None or m.kind != "trans-iso-mooney-rivlin":
            continue
        if d.fibres is not None and not np.all(np.linalg.norm(d.fibres, axis=1) > 0):
            problems.append(f"domain {d.name!r}: zero fibre vectors")
    for m in fm.materials.values():
        if m.kind == "trans-iso-mooney-rivlin" and m.params.get("c3", 1.0) == 0:
            problems.append(f"material {m.name!r}: c3 = 0 is NaN in FEBio >= 4.6 (write 1e-12)")
    if not any(r.kind == "node" and r.variables[:3] == ["ux", "uy", "uz"] for r in fm.outputs):
        problems.append("logfile does not record ux;uy;uz")
    return problems


def validate_deck(path: str | Path) -> None:
    """Raise DeckError naming the deck and its first problem, if any."""
    problems = check_deck(path)
    if problems:
        more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
        first = problems[0] if problems[0].startswith(str(path)) else f"{path}: {problems[0]}"
        raise DeckError(f"{first}{more}")
