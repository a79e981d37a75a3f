"""The Tongue Viewer's files (dissertation App. C, docs/design/pipeline.md §6): one writer and one reader per format, side by side.

Every binary file is little-endian (the Tongue Viewer was a Windows x86 program) and has no header; its
length is fixed by the settings file, and every reader checks it:

- connectivity (§C.2 ``<sConnectivity>``, ``<dConnectivity>``): uint16 triples, 6 bytes a triangle, 0-based
  indices into that mesh's points. **Winding:** App. C computes a triangle's normal as
  ``(n3 − n1) × (n2 − n1)`` and wants it to point away from the tongue, the opposite of the right-hand rule
  that tonguepipe's outward triangles follow (``mesh.surface``); the writer swaps the 2nd and 3rd node and
  the reader swaps them back, so callers always see right-hand outward triangles.
- static postures (§C.3): float32 ``x1 y1 z1 x2 …``, 12 bytes a point.
- PCA eigenvectors (``<dEigen>``): the full (3n × 3n) float64 matrix in column-major order (eigenvector j
  is column j, so its 3n values are contiguous): 72·n² bytes for n points.
- means, initial parameters (``<dMeans>``, ``<dInitial>``): 3n float64 (24·n bytes); ranges (``<dRange>``):
  all 3n minima, then all 3n maxima (48·n bytes).
- hull (``<dHull>``): ``<dNHull>`` blocks of N_parameter float64, the rows a of ``a·x ≤ 1``; a point is
  inside when every dot product is ≤ 1.0001 (:data:`HULL_TOLERANCE`).
- networks (``<annControlsToParameters>``, ``<annParametersToControls>``, Table C.1): uint32 layer count,
  uint32 input count, uint32 neurons per layer, then float64: each layer's weights (for each neuron of the
  layer, its weight from each input), each layer's biases, the input minima, input maxima, output minima,
  output maxima.
- settings (§C.2): the XML file that names the files above and gives the counts.
- animation scores (§C.4): plain text, the number of key frames, their width, the frames per second, then one
  line per key frame: the time, then the values; frames between key frames are linearly interpolated.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tonguepipe.analysis.nets import Network
from tonguepipe.atomic import atomic_write_bytes, atomic_write_text
from tonguepipe.errors import InputFileError

#: App. C: a point is outside the hull when a facet's dot product exceeds this ("compensates for
#: numerical imprecisions", §C.2 note 5).
HULL_TOLERANCE = 1.0001
#: The connectivity files hold unsigned 2-byte indices.
MAX_POINTS = 65536

_U16, _U32, _F32, _F64 = np.dtype("<u2"), np.dtype("<u4"), np.dtype("<f4"), np.dtype("<f8")


def _read(path: str | os.PathLike, what: str) -> bytes:
    try:
        return Path(path).read_bytes()
    except OSError as exc:
        raise InputFileError(f"{path}: cannot read the {what} file ({exc.strerror or exc})") from exc


def _expect(path, data: bytes, n_bytes: int, what: str) -> None:
    if len(data) != n_bytes:
        raise InputFileError(f"{path}: {what} file has {len(data)} bytes, the settings say {n_bytes}")


# ---------------------------------------------------------------------------------------- connectivity
def write_connectivity(path: str | os.PathLike, faces: np.ndarray) -> Path:
    """(n_tri, 3) right-hand outward triangles, 0-based -> App. C connectivity (uint16, winding swapped)."""
    f = np.asarray(faces)
    if f.ndim != 2 or f.shape[1] != 3:
        raise InputFileError(f"{path}: connectivity needs (n, 3) triangles, got shape {f.shape}")
    if f.size and (f.min() < 0 or f.max() >= MAX_POINTS):
        raise InputFileError(f"{path}: node index {int(f.max())} does not fit the viewer's uint16 connectivity")
    return atomic_write_bytes(path, f[:, [0, 2, 1]].astype(_U16).tobytes())


def read_connectivity(path: str | os.PathLike, n_triangles: int) -> np.ndarray:
    """App. C connectivity -> (n_triangles, 3) int64 right-hand outward triangles."""
    data = _read(path, "connectivity")
    _expect(path, data, 6 * n_triangles, "connectivity")
    return np.frombuffer(data, _U16).reshape(n_triangles, 3)[:, [0, 2, 1]].astype(np.int64)


# ------------------------------------------------------------------------------------- static postures
def write_static(path: str | os.PathLike, points: np.ndarray) -> Path:
    """(n, 3) mm -> float32 xyz."""
    p = np.asarray(points, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] != 3:
        raise InputFileError(f"{path}: a static posture needs (n, 3) points, got shape {p.shape}")
    return atomic_write_bytes(path, p.astype(_F32).tobytes())


def read_static(path: str | os.PathLike, n_points: int) -> np.ndarray:
    """float32 xyz -> (n_points, 3) float64 mm."""
    data = _read(path, "static posture")
    _expect(path, data, 12 * n_points, "static posture")
    return np.frombuffer(data, _F32).reshape(n_points, 3).astype(np.float64)


# ---------------------------------------------------------------------------- float64 vectors and matrices
def write_vector(path: str | os.PathLike, values: np.ndarray) -> Path:
    """Means, initial parameters, ranges (flattened as given: the caller puts minima before maxima)."""
    return atomic_write_bytes(path, np.ascontiguousarray(values, dtype=np.float64).ravel().astype(_F64).tobytes())


def read_vector(path: str | os.PathLike, n_values: int, what: str = "float64") -> np.ndarray:
    data = _read(path, what)
    _expect(path, data, 8 * n_values, what)
    return np.frombuffer(data, _F64).astype(np.float64)


def write_ranges(path: str | os.PathLike, minima: np.ndarray, maxima: np.ndarray) -> Path:
    """All minima, then all maxima."""
    return write_vector(path, np.concatenate([np.ravel(minima), np.ravel(maxima)]))


def read_ranges(path: str | os.PathLike, n_values: int) -> tuple[np.ndarray, np.ndarray]:
    v = read_vector(path, 2 * n_values, "range")
    return v[:n_values], v[n_values:]


def write_eigenvectors(path: str | os.PathLike, vectors: np.ndarray) -> Path:
    """(m, m) matrix whose *columns* are the eigenvectors -> column-major float64."""
    E = np.asarray(vectors, dtype=np.float64)
    if E.ndim != 2 or E.shape[0] != E.shape[1]:
        raise InputFileError(f"{path}: the eigenvector matrix must be square, got shape {E.shape}")
    return atomic_write_bytes(path, E.T.astype(_F64).tobytes())  # rows of Eᵀ = columns of E


def read_eigenvectors(path: str | os.PathLike, size: int) -> np.ndarray:
    """Column-major float64 -> (size, size) matrix with the eigenvectors as columns."""
    data = _read(path, "eigenvector")
    _expect(path, data, 8 * size * size, "eigenvector")
    return np.frombuffer(data, _F64).reshape(size, size).T.astype(np.float64)


# ---------------------------------------------------------------------------------------------- hull
def write_hull(path: str | os.PathLike, rows: np.ndarray) -> Path:
    """(n_facets, n_parameters) rows a with a·x ≤ 1 inside."""
    r = np.asarray(rows, dtype=np.float64)
    if r.ndim != 2:
        raise InputFileError(f"{path}: hull rows must be (n_facets, n_parameters), got shape {r.shape}")
    return atomic_write_bytes(path, r.astype(_F64).tobytes())


def read_hull(path: str | os.PathLike, n_facets: int, n_parameters: int) -> np.ndarray:
    data = _read(path, "hull")
    _expect(path, data, 8 * n_facets * n_parameters, "hull")
    return np.frombuffer(data, _F64).reshape(n_facets, n_parameters).astype(np.float64)


def inside_hull(rows: np.ndarray, x: np.ndarray, tol: float = HULL_TOLERANCE) -> np.ndarray:
    """App. C's test: (m,) bool, every ``rows @ x ≤ tol`` for each query of x (m, k) or (k,)."""
    X = np.atleast_2d(np.asarray(x, dtype=np.float64))
    return np.all(X @ np.asarray(rows, dtype=np.float64).T <= tol, axis=1)


# ------------------------------------------------------------------------------------------ networks
def write_network(path: str | os.PathLike, net) -> Path:
    """Any object with ``weights``, ``biases``, ``in_min``, ``in_max``, ``out_min``, ``out_max`` (an
    ``analysis.nets.Network`` or ``Net``) -> Table C.1 bytes; :func:`read_network` gives the ``Network`` back."""
    W = [np.asarray(w, dtype=np.float64) for w in net.weights]
    b = [np.asarray(v, dtype=np.float64).ravel() for v in net.biases]
    if not W or len(W) != len(b):
        raise InputFileError(f"{path}: a network needs as many bias vectors as weight matrices")
    for i, (w, v) in enumerate(zip(W, b, strict=True)):
        if w.ndim != 2 or v.shape[0] != w.shape[1] or (i and w.shape[0] != W[i - 1].shape[1]):
            raise InputFileError(f"{path}: layer {i + 1} of the network has inconsistent shapes")
    header = np.array([len(W), W[0].shape[0], *[w.shape[1] for w in W]], dtype=_U32)
    body = [w.T.ravel() for w in W] + b  # per neuron, the weight from each input
    body += [np.ravel(net.in_min), np.ravel(net.in_max), np.ravel(net.out_min), np.ravel(net.out_max)]
    return atomic_write_bytes(path, header.tobytes() + np.concatenate(body).astype(_F64).tobytes())


def read_network(path: str | os.PathLike) -> Network:
    data = _read(path, "network")
    if len(data) < 8:
        raise InputFileError(f"{path}: network file too short ({len(data)} bytes)")
    n_layers, n_in = (int(v) for v in np.frombuffer(data[:8], _U32))
    if not 1 <= n_layers <= 100 or n_in < 1 or len(data) < 8 + 4 * n_layers:
        raise InputFileError(f"{path}: not a network file ({n_layers} layers, {n_in} inputs)")
    sizes = [int(v) for v in np.frombuffer(data[8 : 8 + 4 * n_layers], _U32)]
    dims = [n_in, *sizes]
    n_w = sum(dims[i] * dims[i + 1] for i in range(n_layers))
    n_values = n_w + sum(sizes) + 2 * n_in + 2 * sizes[-1]
    _expect(path, data, 8 + 4 * n_layers + 8 * n_values, "network")
    v = np.frombuffer(data[8 + 4 * n_layers :], _F64).astype(np.float64)
    at = 0

    def take(n: int) -> np.ndarray:
        nonlocal at
        at += n
        return v[at - n : at]

    weights = [take(dims[i] * dims[i + 1]).reshape(dims[i + 1], dims[i]).T.copy() for i in range(n_layers)]
    biases = [take(s).copy() for s in sizes]
    lo_in, hi_in, lo_out, hi_out = take(n_in), take(n_in), take(sizes[-1]), take(sizes[-1])
    return Network(weights, biases, lo_in.copy(), hi_in.copy(), lo_out.copy(), hi_out.copy())


# ------------------------------------------------------------------------------------------ settings
@dataclass
class Settings:
    """The §C.2 settings file: labels, counts and the file names (relative to the settings file's folder)."""

    controls: list[str]
    parameters: list[str]
    s_n_points: int
    s_n_triangles: int
    s_connectivity: str
    d_n_points: int
    d_n_triangles: int
    d_connectivity: str
    d_eigen: str
    d_means: str
    d_range: str
    d_initial: str
    d_n_hull: int
    d_hull: str
    ann_controls_to_parameters: str
    ann_parameters_to_controls: str
    folder: Path = field(default_factory=Path)

    def path(self, name: str) -> Path:
        """A file named in the settings, resolved against the settings file's folder."""
        p = Path(name)
        return p if p.is_absolute() else self.folder / p


_STATIC = [("sNPoints", "s_n_points"), ("sNTriangles", "s_n_triangles"), ("sConnectivity", "s_connectivity")]
_DYNAMIC = [
    ("dNPoints", "d_n_points"), ("dNTriangles", "d_n_triangles"), ("dConnectivity", "d_connectivity"),
    ("dEigen", "d_eigen"), ("dMeans", "d_means"), ("dRange", "d_range"), ("dInitial", "d_initial"),
    ("dNHull", "d_n_hull"), ("dHull", "d_hull"), ("annControlsToParameters", "ann_controls_to_parameters"),
    ("annParametersToControls", "ann_parameters_to_controls"),
]


def write_settings(path: str | os.PathLike, s: Settings) -> Path:
    """The §C.2 XML (utf-8, with its declaration, tags and order as the dissertation's example)."""
    from lxml import etree

    root = etree.Element("settings")
    for tag, child, labels in (("controls", "control", s.controls), ("parameters", "parameter", s.parameters)):
        group = etree.SubElement(root, tag)
        for label in labels:
            etree.SubElement(group, child).text = str(label)
    names = etree.SubElement(root, "filenames")
    for tag, fields in (("static", _STATIC), ("dynamic", _DYNAMIC)):
        group = etree.SubElement(names, tag)
        for xml_tag, attr in fields:
            etree.SubElement(group, xml_tag).text = str(getattr(s, attr))
    text = etree.tostring(root, pretty_print=True, xml_declaration=True, encoding="utf-8").decode()
    # lxml writes the declaration with single quotes; App. C's example has double quotes.
    text = text.replace("<?xml version='1.0' encoding='utf-8'?>", '<?xml version="1.0" encoding="utf-8"?>', 1)
    return atomic_write_text(path, text)


def read_settings(path: str | os.PathLike) -> Settings:
    from lxml import etree

    p = Path(path)
    try:
        root = etree.parse(str(p)).getroot()
    except (OSError, etree.XMLSyntaxError) as exc:
        raise InputFileError(f"{p}: not a readable viewer settings file ({exc})") from exc
    if root.tag != "settings":
        raise InputFileError(f"{p}: the root element is <{root.tag}>, not <settings>")
    values: dict = {
        "controls": [(e.text or "").strip() for e in root.findall("controls/control")],
        "parameters": [(e.text or "").strip() for e in root.findall("parameters/parameter")],
    }
    for group, fields in (("static", _STATIC), ("dynamic", _DYNAMIC)):
        for xml_tag, attr in fields:
            el = root.find(f"filenames/{group}/{xml_tag}")
            if el is None or not (el.text or "").strip():
                raise InputFileError(f"{p}: <{xml_tag}> is missing from <{group}>")
            text = el.text.strip()
            if attr.startswith(("s_n_", "d_n_")):
                try:
                    values[attr] = int(text)
                except ValueError:
                    raise InputFileError(f"{p}: <{xml_tag}> is not a whole number ({text!r})") from None
            else:
                values[attr] = text
    return Settings(**values, folder=p.parent)


# ------------------------------------------------------------------------------------ animation scores
@dataclass(frozen=True)
class Score:
    """A §C.4 animation score: key-frame times (m,) s, values (m, width), frames per second."""

    times: np.ndarray
    values: np.ndarray
    fps: float

    def at(self, t: float) -> np.ndarray:
        """(width,) values at time t, linearly interpolated between key frames (held beyond the ends)."""
        return np.array([np.interp(t, self.times, col) for col in self.values.T])


def write_score(path: str | os.PathLike, times, values, fps: float = 30) -> Path:
    t = np.asarray(times, dtype=np.float64).ravel()
    v = np.atleast_2d(np.asarray(values, dtype=np.float64))
    if v.shape[0] != t.shape[0] or t.size == 0:
        raise InputFileError(f"{path}: a score needs one row of values per key frame ({t.size} times, {v.shape[0]} rows)")
    if np.any(np.diff(t) < 0):
        raise InputFileError(f"{path}: key-frame times must not decrease")
    fps_text = str(int(fps)) if float(fps).is_integer() else repr(float(fps))
    lines = [str(t.size), str(v.shape[1]), fps_text]
    lines += [" ".join(repr(float(x)) for x in (ti, *row)) for ti, row in zip(t, v, strict=True)]
    return atomic_write_text(path, "\n".join(lines) + "\n")


def read_score(path: str | os.PathLike, width: int | None = None) -> Score:
    """A score file; ``width``: the control or parameter count it must have (the settings' count)."""
    p = Path(path)
    try:
        tokens = p.read_text().split()
    except (OSError, UnicodeDecodeError) as exc:
        raise InputFileError(f"{p}: cannot read the animation score ({exc})") from exc
    try:
        n, w, fps = int(tokens[0]), int(tokens[1]), float(tokens[2])
        rows = np.array([float(x) for x in tokens[3:]], dtype=np.float64)
    except (IndexError, ValueError):
        raise InputFileError(f"{p}: not an animation score (count, width, fps, then rows of numbers)") from None
    if width is not None and w != width:
        raise InputFileError(f"{p}: the score has {w} values per frame, the settings {width}")
    if n < 1 or w < 1 or fps <= 0 or rows.size != n * (w + 1):
        raise InputFileError(f"{p}: the score promises {n} rows of {w + 1} numbers at {fps:g} fps, has {rows.size} numbers")
    rows = rows.reshape(n, w + 1)
    if np.any(np.diff(rows[:, 0]) < 0):
        raise InputFileError(f"{p}: key-frame times must not decrease")
    return Score(times=rows[:, 0], values=rows[:, 1:], fps=fps)
