"""Mesh files: the App. A.2 node/element pair and every meshio format.

App. A.2 names a mesh by a *base path*: ``<base>_node.ascii`` holds one node per line (``id x y z``, mm,
mesh frame) and ``<base>_element.ascii`` one linear tet per line (``id n1 n2 n3 n4``, 1-based node ids,
ordered for a positive Jacobian). Readers accept commas and/or whitespace as separators and skip blank
lines and ``#``/``*`` comment or keyword lines (Abaqus-style headers). Node ids need not be contiguous:
they are mapped, in file order, to the 0-based rows of :class:`~tonguepipe.model.Mesh`; element files
must reference ids present in the node file. Writers use a fixed float format (``%.6f``, i.e. 1 nm) and
renumber 1..n, so the same mesh gives the same bytes; every write is atomic (temp file + ``os.replace``).

Other formats (``.vtu``, ``.msh``, ``.inp``, ``.vtk``, ``.xdmf`` …) go through meshio: only the
``tetra`` cells are kept on reading.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from tonguepipe.atomic import atomic_files, atomic_path
from tonguepipe.errors import InputFileError, MeshError
from tonguepipe.model import Mesh

NODE_SUFFIX = "_node.ascii"
ELEMENT_SUFFIX = "_element.ascii"
#: The base name inside a mesh folder written by ``tonguepipe mesh build``.
FOLDER_BASE = "mesh"
FLOAT_FORMAT = "%.6f"


# --------------------------------------------------------------------------------------------- paths
def node_path(base: str | os.PathLike) -> Path:
    return Path(f"{os.fspath(base)}{NODE_SUFFIX}")


def element_path(base: str | os.PathLike) -> Path:
    return Path(f"{os.fspath(base)}{ELEMENT_SUFFIX}")


def _strip_ascii_suffix(path: Path) -> Path | None:
    """``x_node.ascii`` / ``x_element.ascii`` -> base ``x``; anything else -> None."""
    s = os.fspath(path)
    for suffix in (NODE_SUFFIX, ELEMENT_SUFFIX):
        if s.endswith(suffix):
            return Path(s[: -len(suffix)])
    return None


def resolve_base(base_or_file: str | os.PathLike) -> tuple[str, Path]:
    """Classify a mesh argument: ``("ascii", base)`` or ``("meshio", file)``.

    Accepts a mesh folder (``DIR/mesh_node.ascii``), a base path, either App. A.2 file, or any existing
    file meshio reads. Raises InputFileError if nothing matches.
    """
    p = Path(base_or_file)
    if p.is_dir():
        if node_path(p / FOLDER_BASE).is_file():
            return "ascii", p / FOLDER_BASE
        raise InputFileError(f"{p}: a folder without {FOLDER_BASE}{NODE_SUFFIX} (not a mesh folder)")
    stripped = _strip_ascii_suffix(p)
    if stripped is not None:
        return "ascii", stripped
    if node_path(p).is_file():
        return "ascii", p
    if p.is_file():
        return "meshio", p
    raise InputFileError(f"{p}: no such mesh (neither a file, a mesh folder nor a base with {NODE_SUFFIX})")


def is_meshio_path(path: str | os.PathLike) -> bool:
    """True if the path's extension names a meshio format (and it is not an App. A.2 base)."""
    import meshio

    name = Path(path).name.lower()
    return any(name.endswith(ext) for ext in meshio.extension_to_filetypes)


# --------------------------------------------------------------------------------------------- atomic


def write_text_atomic(path: str | os.PathLike, text: str) -> None:
    """Write ``text`` to ``path`` atomically."""
    with atomic_path(path) as tmp:
        tmp.write_text(text)


# --------------------------------------------------------------------------------------------- parsing
def _parse_table(path: Path, n_cols: int, what: str) -> tuple[np.ndarray, np.ndarray]:
    """Read a numeric table: rows of exactly ``n_cols`` fields; returns (values (n, n_cols) float, lines).

    ``lines`` (n,) are the 1-based line numbers of the rows, for error messages.
    """
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise InputFileError(f"{path}: {what} file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputFileError(f"{path}: cannot read {what} file ({exc})") from None
    rows: list[str] = []
    lines: list[int] = []
    for number, line in enumerate(text.splitlines(), start=1):
        stripped = line.strip()
        if not stripped or stripped[0] in "#*":
            continue
        fields = stripped.replace(",", " ").split()
        if len(fields) != n_cols:
            raise InputFileError(
                f"{path}, line {number}: expected {n_cols} columns ({what}), found {len(fields)}"
            )
        rows.append(" ".join(fields))
        lines.append(number)
    if not rows:
        raise InputFileError(f"{path}: no {what} rows")
    try:
        values = np.array(" ".join(rows).split(), dtype=float).reshape(-1, n_cols)
    except ValueError:
        # Find the offending line for the message (slow path, only on error).
        for row, number in zip(rows, lines, strict=True):
            try:
                [float(f) for f in row.split()]
            except ValueError:
                raise InputFileError(f"{path}, line {number}: not a number in {row!r}") from None
        raise
    if not np.all(np.isfinite(values)):
        bad = int(np.flatnonzero(~np.all(np.isfinite(values), axis=1))[0])
        raise InputFileError(f"{path}, line {lines[bad]}: non-finite value")
    return values, np.asarray(lines)


def _integer_column(path: Path, values: np.ndarray, lines: np.ndarray, what: str) -> np.ndarray:
    """Check a float array holds integers and return it as int64."""
    as_int = np.rint(values).astype(np.int64)
    bad = np.flatnonzero(np.any(as_int != values, axis=tuple(range(1, values.ndim))))
    if bad.size:
        raise InputFileError(f"{path}, line {lines[bad[0]]}: {what} must be an integer")
    return as_int


def _check_unique(path: Path, ids: np.ndarray, lines: np.ndarray, what: str) -> None:
    order = np.argsort(ids, kind="stable")
    dup = np.flatnonzero(ids[order][1:] == ids[order][:-1])
    if dup.size:
        first, second = order[dup[0]], order[dup[0] + 1]
        raise MeshError(
            f"{path}, line {lines[second]}: repeated {what} id {ids[second]} (first on line {lines[first]})"
        )


def read_nodes(path: str | os.PathLike) -> tuple[np.ndarray, np.ndarray]:
    """Read ``<base>_node.ascii``: returns (ids (n,) int64 as in the file, points (n, 3) float64 mm)."""
    path = Path(path)
    values, lines = _parse_table(path, 4, "node: id x y z")
    ids = _integer_column(path, values[:, 0], lines, "node id")
    if ids.min() < 1:
        row = int(np.flatnonzero(ids < 1)[0])
        raise MeshError(f"{path}, line {lines[row]}: node id {ids[row]} out of range (ids are 1-based)")
    _check_unique(path, ids, lines, "node")
    return ids, values[:, 1:].copy()


def read_elements(path: str | os.PathLike, node_ids: np.ndarray) -> np.ndarray:
    """Read ``<base>_element.ascii`` against the node ids of the node file: (n_el, 4) 0-based rows."""
    path = Path(path)
    values, lines = _parse_table(path, 5, "element: id n1 n2 n3 n4")
    table = _integer_column(path, values, lines, "element and node ids")
    _check_unique(path, table[:, 0], lines, "element")
    refs = table[:, 1:]
    # Map file node ids -> 0-based rows by a sorted lookup (ids need not be contiguous).
    order = np.argsort(node_ids)
    sorted_ids = node_ids[order]
    pos = np.clip(np.searchsorted(sorted_ids, refs), 0, sorted_ids.size - 1)
    found = sorted_ids[pos] == refs
    if not found.all():
        row = int(np.flatnonzero(~found.all(axis=1))[0])
        bad = refs[row][~found[row]][0]
        raise MeshError(f"{path}, line {lines[row]}: node id {bad} out of range (not in the node file)")
    tets = order[pos]
    repeated = (np.sort(tets, axis=1)[:, 1:] == np.sort(tets, axis=1)[:, :-1]).any(axis=1)
    if repeated.any():
        row = int(np.flatnonzero(repeated)[0])
        raise MeshError(f"{path}, line {lines[row]}: element repeats a node ({refs[row].tolist()})")
    return tets.astype(np.int64)


def read_ascii(base: str | os.PathLike) -> Mesh:
    """Read the App. A.2 pair ``<base>_node.ascii`` / ``<base>_element.ascii``."""
    ids, points = read_nodes(node_path(base))
    tets = read_elements(element_path(base), ids)
    return Mesh(points=points, tets=tets)


def read_meshio(path: str | os.PathLike) -> Mesh:
    """Read any meshio format; keeps the ``tetra`` cells (others are dropped)."""
    import meshio

    path = Path(path)
    try:
        m = meshio.read(path)
    except (meshio.ReadError, OSError, ValueError, KeyError) as exc:
        raise InputFileError(f"{path}: cannot read mesh ({exc})") from None
    blocks = [c.data for c in m.cells if c.type == "tetra"]
    if not blocks:
        kinds = sorted({c.type for c in m.cells}) or ["none"]
        raise MeshError(f"{path}: no linear tetrahedra (cells: {', '.join(kinds)})")
    tets = np.concatenate(blocks).astype(np.int64)
    points = np.asarray(m.points, dtype=float)
    if points.shape[1] != 3:
        raise MeshError(f"{path}: points are {points.shape[1]}-D, need 3-D")
    if tets.min() < 0 or tets.max() >= points.shape[0]:
        raise MeshError(f"{path}: element references a node outside 0..{points.shape[0] - 1}")
    # Drop points no tet uses (e.g. geometry vertices) so the mesh is compact.
    used, inverse = np.unique(tets, return_inverse=True)
    return Mesh(points=points[used], tets=inverse.reshape(tets.shape).astype(np.int64))


def read_mesh(base_or_file: str | os.PathLike) -> Mesh:
    """Read a mesh folder, an App. A.2 base path (or either of its files), or any meshio file."""
    kind, path = resolve_base(base_or_file)
    return read_ascii(path) if kind == "ascii" else read_meshio(path)


# --------------------------------------------------------------------------------------------- writing
def write_ascii(mesh: Mesh, base: str | os.PathLike) -> tuple[Path, Path]:
    """Write ``<base>_node.ascii`` (id x y z, ``%.6f`` mm) and ``<base>_element.ascii`` (1-based ids)."""
    n_nodes, n_el = mesh.n_nodes, mesh.n_el
    node_ids = np.arange(1, n_nodes + 1, dtype=np.int64)
    el_ids = np.arange(1, n_el + 1, dtype=np.int64)
    npath, epath = node_path(base), element_path(base)
    with atomic_path(npath) as tmp:
        np.savetxt(
            tmp,
            np.column_stack([node_ids, mesh.points]),
            fmt=["%d", FLOAT_FORMAT, FLOAT_FORMAT, FLOAT_FORMAT],
        )
    with atomic_path(epath) as tmp:
        np.savetxt(tmp, np.column_stack([el_ids, np.asarray(mesh.tets, dtype=np.int64) + 1]), fmt="%d")
    return npath, epath


def to_meshio(mesh: Mesh, *, cell_data: dict[str, np.ndarray] | None = None):
    """A meshio.Mesh with one ``tetra`` block (and optional per-element arrays)."""
    import meshio

    data = {name: [np.asarray(v)] for name, v in (cell_data or {}).items()}
    return meshio.Mesh(mesh.points, [("tetra", np.asarray(mesh.tets, dtype=np.int64))], cell_data=data)


def write_meshio(mesh: Mesh, path: str | os.PathLike, *, cell_data=None) -> Path:
    """Write any meshio format, chosen by the extension, atomically.

    XDMF keeps its arrays in an HDF5 file beside it that the XML names (``m.xdmf`` -> ``m.h5``): both are
    written under their final names in a temporary folder beside the target and moved into place, the
    HDF5 file first, so the XDMF never names a file that is not there.
    """
    import meshio

    path = Path(path)
    try:
        fmt = meshio._helpers._filetypes_from_path(path)[0]  # the target's format, not the temp's
    except (AttributeError, KeyError, IndexError, ValueError):
        fmt = None
    if fmt == "xdmf":
        return _write_with_sidecars(mesh, path, cell_data)[-1]
    with atomic_path(path) as tmp:
        try:
            meshio.write(tmp, to_meshio(mesh, cell_data=cell_data), file_format=fmt)
        except (meshio.WriteError, KeyError, ValueError) as exc:
            raise InputFileError(f"{path}: cannot write mesh ({exc})") from None
    return path


def _write_with_sidecars(mesh: Mesh, path: Path, cell_data) -> list[Path]:
    """Write ``path`` and the files it refers to (XDMF's HDF5) through :func:`tonguepipe.atomic.atomic_files`;
    returns the files written, ``path`` last."""
    import meshio

    def write(tmp: Path) -> None:
        try:
            meshio.write(tmp, to_meshio(mesh, cell_data=cell_data), file_format="xdmf")
        except (meshio.WriteError, KeyError, ValueError) as exc:
            raise InputFileError(f"{path}: cannot write mesh ({exc})") from None

    return atomic_files(path, write)


def write_mesh(mesh: Mesh, base: str | os.PathLike) -> list[Path]:
    """Write a mesh: a meshio file if ``base`` ends in a meshio extension, else the App. A.2 pair."""
    if is_meshio_path(base):
        if Path(base).suffix.lower() in (".xdmf", ".xmf"):
            return _write_with_sidecars(mesh, Path(base), None)
        return [write_meshio(mesh, base)]
    return list(write_ascii(mesh, base))
