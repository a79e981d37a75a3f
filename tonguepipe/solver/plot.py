"""``-p``: the final state as a VTU file (VTK XML UnstructuredGrid, ASCII), in place of FEBio's binary
``.xplt``. Written with numpy only (no meshio): reference points, cells (tet4 -> VTK 10, hex8 -> VTK 12,
FEBio's node order is VTK's for both), point data ``displacement`` (mm) and cell data ``stress`` (Cauchy,
xx yy zz xy yz xz, MPa), ``J`` and ``domain``. Written atomically.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np

VTK_TYPE = {"tet4": 10, "hex8": 12}


def _arr(name: str, a: np.ndarray, ncomp: int, dtype: str = "Float64") -> str:
    body = " ".join(repr(float(v)) if dtype.startswith("Float") else str(int(v)) for v in a.ravel())
    return (f'<DataArray type="{dtype}" Name="{name}" NumberOfComponents="{ncomp}" format="ascii">'
            f"{body}</DataArray>\n")


def write_vtu(path, model, u, mech=None, time: float = 0.0) -> Path:
    """Write the model with displacement u (n_nodes, 3) (and element output when mech is given)."""
    path = Path(path)
    u = np.zeros((model.n_nodes, 3)) if u is None else u
    conn = [d.conn for d in model.domains]
    types = np.concatenate([np.full(len(d.conn), VTK_TYPE[d.elem_type]) for d in model.domains])
    dom = np.concatenate([np.full(len(d.conn), i) for i, d in enumerate(model.domains)])
    flat = np.concatenate([c.ravel() for c in conn])
    offsets = np.cumsum(np.concatenate([np.full(len(c), c.shape[1]) for c in conn]))
    cell = [_arr("domain", dom, 1, "Int32")]
    if mech is not None:
        try:
            from .timestepper import activation

            out = mech.element_output(u, activation(model, time))
            cell.append(_arr("stress", np.concatenate([o["stress"] for o in out]), 6))
            cell.append(_arr("J", np.concatenate([o["J"] for o in out]), 1))
        except Exception:   # a failed final state (e.g. inverted elements): geometry only
            pass
    xml = (
        '<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian">\n'
        f'<UnstructuredGrid>\n<FieldData>{_arr("TimeValue", np.array([time]), 1)}</FieldData>\n'
        f'<Piece NumberOfPoints="{model.n_nodes}" NumberOfCells="{len(types)}">\n'
        f'<Points>{_arr("Points", model.X, 3)}</Points>\n'
        f'<Cells>{_arr("connectivity", flat, 1, "Int64")}{_arr("offsets", offsets, 1, "Int64")}'
        f'{_arr("types", types, 1, "UInt8")}</Cells>\n'
        f'<PointData Vectors="displacement">{_arr("displacement", u, 3)}</PointData>\n'
        f'<CellData>{"".join(cell)}</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n')
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=str(path.parent))
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)
    with os.fdopen(fd, "w") as fh:
        fh.write(xml)
    os.replace(tmp, path)
    return path
