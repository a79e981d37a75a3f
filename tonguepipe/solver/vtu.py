"""VTU (VTK XML unstructured grid) files: written by meshio, binary and zlib-compressed, atomically.

meshio (a base dependency of tonguepipe, the VTK writer of the scientific Python stack) writes the grid;
its VTU writer drops field data, so numeric field data (one tuple per name: a run's time, its activation
levels) is added as VTK's ``<FieldData>`` element, which meshio's reader and ParaView read back. The
solver writes ``-p *.vtu`` with it and the pipeline's export (``tonguepipe export vtu``) uses it too: one
VTU writer for the project. Read VTU files back with ``meshio.read``.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np

#: FEBio element type -> meshio/VTK cell type (FEBio's tet4 and hex8 node orders are VTK's)
VTK_CELL = {"tet4": "tetra", "hex8": "hexahedron"}


def write_vtu(path: str | os.PathLike, points: np.ndarray, cells: list[tuple[str, np.ndarray]], *,
              point_data: dict | None = None, cell_data: dict | None = None,
              field_data: dict[str, float] | None = None) -> Path:
    """Write ``path``: points (n, 3), cells [(meshio type, (m, k) 0-based)], point data {name: (n, ...)},
    cell data {name: [one array per cell block]}, field data {name: number}. Returns the path."""
    import meshio

    path = Path(path)
    mesh = meshio.Mesh(np.asarray(points, float), cells, point_data=point_data or {}, cell_data=cell_data or {})
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".vtu", dir=str(path.parent))
    os.close(fd)
    try:
        meshio.write(tmp, mesh, file_format="vtu", binary=True, compression="zlib")
        if field_data:
            _add_field_data(Path(tmp), field_data)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return path


def _add_field_data(path: Path, fields: dict[str, float]) -> None:
    """Insert ``<FieldData>`` (one Float64 tuple per name) after ``<UnstructuredGrid>``."""
    arrays = "".join(f'<DataArray type="Float64" Name="{_xml_name(k)}" NumberOfTuples="1" format="ascii">'
                     f"{float(v)!r}</DataArray>\n" for k, v in fields.items())
    text = path.read_bytes()
    tag = b"<UnstructuredGrid>"
    at = text.index(tag) + len(tag)
    path.write_bytes(text[:at] + b"\n<FieldData>\n" + arrays.encode() + b"</FieldData>" + text[at:])


def _xml_name(name: str) -> str:
    return "".join(c if c.isalnum() or c in "_-. " else "_" for c in str(name))
