"""Streaming text blocks for the big arrays of a deck, and atomic file writes.

Nodes, elements and fibres are formatted with one ``%`` operation over a whole block (a repeated row
format applied to a flat tuple), never one XML object per row: 245k elements take well under a second.
Numbers are written as ``%.12g`` (12 significant digits, as FEBio's own reference decks), with −0 written
as 0, so the same arrays always give the same bytes.
"""

from __future__ import annotations

import os

import numpy as np

INDENT = "\t"
#: Permissions of written files (mkstemp's 0600 would hide them from other users): rw-r--r-- minus umask.
_UMASK = os.umask(0)
os.umask(_UMASK)
_MODE = 0o644 & ~_UMASK
#: Rows formatted per chunk, to bound the size of the temporary tuple.
CHUNK = 65536


def _block(fmt: str, columns: list[np.ndarray]) -> str:
    """Apply the row format ``fmt`` to rows built from ``columns`` (each (n,)); returns the joined text."""
    n = len(columns[0]) if columns else 0
    parts = []
    for start in range(0, n, CHUNK):
        cols = [c[start : start + CHUNK].tolist() for c in columns]
        flat = [v for row in zip(*cols, strict=True) for v in row]
        parts.append((fmt * len(cols[0])) % tuple(flat))
    return "".join(parts)


def _clean(a: np.ndarray) -> np.ndarray:
    """Floats with −0.0 turned into 0.0 (so they print as 0)."""
    return np.asarray(a, dtype=np.float64) + 0.0


def node_block(points: np.ndarray, depth: int = 3, first_id: int = 1) -> str:
    """``<node id="k">x,y,z</node>`` lines, ids first_id.. (1..n_nodes by default), for points (n, 3) mm."""
    p = _clean(points)
    ids = np.arange(first_id, first_id + len(p))
    fmt = INDENT * depth + '<node id="%d">%.12g,%.12g,%.12g</node>\n'
    return _block(fmt, [ids, p[:, 0], p[:, 1], p[:, 2]])


def element_block(tets: np.ndarray, first_id: int, depth: int = 3) -> str:
    """``<elem id="k">n1,n2,n3,n4</elem>`` lines for 0-based tets (m, 4); ids first_id.. and 1-based nodes."""
    t = np.asarray(tets, dtype=np.int64) + 1
    ids = np.arange(first_id, first_id + len(t))
    fmt = INDENT * depth + '<elem id="%d">%d,%d,%d,%d</elem>\n'
    return _block(fmt, [ids, t[:, 0], t[:, 1], t[:, 2], t[:, 3]])


def fibre_block(fibres: np.ndarray, depth: int = 3) -> str:
    """``<e lid="k">fx,fy,fz</e>`` lines (lid = 1-based position in the domain) for fibres (m, 3)."""
    f = _clean(fibres)
    ids = np.arange(1, len(f) + 1)
    fmt = INDENT * depth + '<e lid="%d">%.12g,%.12g,%.12g</e>\n'
    return _block(fmt, [ids, f[:, 0], f[:, 1], f[:, 2]])


def face_block(faces: np.ndarray, depth: int = 3) -> str:
    """``<tri3 id="k">n1,n2,n3</tri3>`` lines (a Surface body; ids 1..m) for 0-based triangles (m, 3)."""
    t = np.asarray(faces, dtype=np.int64) + 1
    ids = np.arange(1, len(t) + 1)
    fmt = INDENT * depth + '<tri3 id="%d">%d,%d,%d</tri3>\n'
    return _block(fmt, [ids, t[:, 0], t[:, 1], t[:, 2]])


def id_list(ids_0based: np.ndarray) -> str:
    """Comma-separated 1-based ids (a NodeSet body)."""
    return ",".join(map(str, (np.asarray(ids_0based, dtype=np.int64) + 1).tolist()))


