"""FEBio-format log file: header, iteration history, Data Records and the end-of-run statistics.

Layout as FEBio 4.11 writes it (docs/design/deck-conventions.md §4), so that one harvester reads both solvers' logs:

* a Data Record: blank line, ``Data Record #k``, 75 ``=``, ``Step = n``, ``Time = t`` (``%.9g``),
  ``Data = <data or name>``, then ``<id> v1 v2 ...`` rows, values to 12 significant digits
  (C++ stream default formatting = ``%.12g``); with ``file=`` the main log gets the header plus
  ``File = name`` and the file gets ``*Step  = n`` / ``*Time  = t`` / ``*Data  = ...`` and rows;
* the end-of-run counters with the value at column 55;
* ``N O R M A L   T E R M I N A T I O N`` / ``E R R O R   T E R M I N A T I O N``.

:func:`parse_log` reads either solver's log back (records, counters, termination): the one log
parser of the project.

Files are written to a temporary file in the same folder and renamed into place on ``close()``
(atomic); separate record files (``file=``) go to the log's folder (the deck's folder when there is no
log file).
"""

from __future__ import annotations

import gzip
import os
import re
import sys
import tempfile
import zlib
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np

from .fe_model import FebError, FEModel, OutputRequest

RULE = "=" * 75
BANNER = (
    "===========================================================================\n"
    "  tonguepipe-solve: a FEBio-compatible solver (FEBio 4.11 log format)\n"
    "===========================================================================\n"
)


def fmt(v: float) -> str:
    """A value as FEBio's log writes it: C++ ostream default formatting, precision 12."""
    return f"{v:.12g}"


def counter_line(label: str, value) -> str:
    """``\\t<label> ....... : value`` with the value at column 55 (1-based), FEBio's layout."""
    head = "\t" + label + " "
    return head + "." * max(52 - len(head), 1) + " : " + str(value)


class _AtomicText:
    """A text file written in memory-backed chunks to a temp file, renamed into place on close."""

    def __init__(self, path: Path):
        self.path = path
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=str(path.parent))
        self.tmp = tmp
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)     # mkstemp makes 0600; a log should be as readable as any file
        self.fh = os.fdopen(fd, "w", encoding="utf-8", newline="\n")

    def write(self, text: str) -> None:
        self.fh.write(text)

    def close(self, keep: bool = True) -> None:
        self.fh.close()
        if keep:
            os.replace(self.tmp, self.path)
        else:
            os.unlink(self.tmp)


class LogWriter:
    """The main log (optional) plus echo to stdout unless silent."""

    def __init__(self, path: str | os.PathLike | None, *, echo: bool = False):
        self.path = Path(path) if path is not None else None
        self.file = _AtomicText(self.path) if self.path is not None else None
        self.echo = echo
        self.extra: dict[str, _AtomicText] = {}

    def write(self, text: str, *, screen: bool = True) -> None:
        if self.file is not None:
            self.file.write(text)
        if self.echo and screen:      # data records go to the log only, as in FEBio
            sys.stdout.write(text)

    def extra_file(self, name: str, base: Path) -> _AtomicText:
        if name not in self.extra:
            p = Path(name)
            if not p.is_absolute():
                p = (self.path.parent if self.path is not None else base) / p
            self.extra[name] = _AtomicText(p)
        return self.extra[name]

    def close(self, keep: bool = True) -> None:
        if self.file is not None:
            self.file.close(keep)
            self.file = None
        for f in self.extra.values():
            f.close(keep)
        self.extra = {}


# ------------------------------------------------------------------------------------------------

def write_header(log: LogWriter, model: FEModel, *, deck: str, plot: str | None, n_materials: int):
    log.write(BANNER + "\n\n\n\n\n")
    log.write(" FILES USED\n" + RULE + "\n")
    log.write(f"\tInput file : {deck}\n")
    log.write(f"\tPlot file  : {plot or '(none)'}\n")
    log.write(f"\tLog file   : {log.path if log.path is not None else '(none)'}\n\n\n")
    log.write(" MESH INFO\n" + RULE + "\n")
    log.write(counter_line("Number of materials", n_materials) + "\n")
    log.write(counter_line("Number of domains", len(model.domains)) + "\n")
    log.write(counter_line("Number of nodes", model.n_nodes) + "\n")
    log.write(counter_line("Number of solid elements", model.n_elements) + "\n\n\n")
    log.write(" MODULE\n" + RULE + "\n\tModule type ....................................... : solid\n\n\n")
    c = model.steps[0].control
    log.write(" CONTROL DATA\n" + RULE + "\n")
    rows = [("analysis", "STATIC (0)"), ("time_steps", c.time_steps), ("step_size", fmt_g(c.step_size)),
            ("output_level", c.output_level), ("output_stride", c.output_stride)]
    for k, v in rows:
        log.write(_param(k, v))
    ts = c.time_stepper
    log.write(_param("Auto time stepper activated", "yes" if ts else "no"))
    if ts:
        for k in ("max_retries", "opt_iter", "dtmin", "dtmax", "aggressiveness", "cutback"):
            v = getattr(ts, k)
            log.write(_param("  " + k, fmt_g(v) if isinstance(v, float) else v))
    s = c.solver
    log.write(" SOLVER PARAMETERS\n" + RULE + "\n")
    for k in ("dtol", "etol", "rtol", "lstol", "lsmin", "lsiter", "max_refs", "reform_each_time_step",
              "diverge_reform", "min_residual", "max_residual", "qn_method", "max_ups", "cmax"):
        v = getattr(s, k)
        if isinstance(v, bool):
            v = f"{'yes' if v else 'no'} ({int(v)})"
        elif isinstance(v, float):
            v = fmt_g(v)
        log.write(_param(k, v))
    log.write("\n\n\n")


def fmt_g(v: float) -> str:
    return f"{v:g}"


def _param(label: str, value) -> str:
    head = "\t" + label + " "
    return head + "." * max(52 - len(head), 1) + " : " + str(value) + "\n"


@dataclass
class RunOutcome:
    """How a run ended and FEBio's counters of it (the log's nonlinear iteration information)."""

    ok: bool                          # normal termination
    message: str                      # the termination line, or why the run failed
    time_steps: int = 0               # converged time steps
    iterations: int = 0               # equilibrium (Newton/BFGS) iterations, all steps
    rhs_evaluations: int = 0          # residual evaluations, all steps
    reformations: int = 0             # stiffness reformations, all steps


def write_statistics(log: LogWriter, steps: int, iters: int, rhs: int, reforms: int) -> None:
    avg = iters / steps if steps else 0
    log.write("\n\n N O N L I N E A R   I T E R A T I O N   I N F O R M A T I O N\n\n")
    log.write(counter_line("Number of time steps completed", steps) + "\n\n")
    log.write(counter_line("Total number of equilibrium iterations", iters) + "\n\n")
    log.write(counter_line("Average number of equilibrium iterations", f"{avg:g}") + "\n\n")
    log.write(counter_line("Total number of right hand evaluations", rhs) + "\n\n")
    log.write(counter_line("Total number of stiffness reformations", reforms) + "\n\n")
    log.write("\n L I N E A R   S O L V E R   S T A T S\n\n")
    log.write("\tTotal calls to linear solver ........ : 0\n\n")
    log.write("\tAvg iterations per solve ............ : 0\n\n")


# the solver's phases (timing.Timings) in FEBio's timing-block rows
_PHASE_LABELS = (("setup", "initialisation (pattern)"), ("records", "IO-time (plot, dmp, data)"),
                 ("stiffness", "evaluating stiffness"), ("residual", "evaluating residual"),
                 ("analyse", "symbolic factorisation"), ("factor", "numeric factorisation"),
                 ("solve", "back-substitution"))


def write_termination(log: LogWriter, ok: bool, wall: float, *, input_s: float = 0.0,
                      timings=None) -> None:
    """Elapsed time, FEBio's timing block (input, solve, total in ``H:MM:SS (x sec)``) and the end line.

    With ``timings`` (a timing.Timings), the solve's phases follow "Solve time" as FEBio's indented rows.
    """
    solve_s = max(wall - input_s, 0.0)
    sec = {} if timings is None else timings.seconds
    linear = sum(sec.get(k, 0.0) for k in ("analyse", "factor", "solve")) if sec else solve_s
    log.write(f"\tTime in linear solver: {_hms(linear)}\n\n\n Elapsed time : {_hms(wall)}\n\n")
    log.write(" T I M I N G   I N F O R M A T I O N\n\n")
    rows = [("Input time", input_s), ("Solve time", solve_s)]
    rows += [("   " + label, sec[k]) for k, label in _PHASE_LABELS if k in sec]
    rows.append(("Total elapsed time", wall))
    for label, s in rows:
        head = f"\t{label} "
        log.write(head + "." * max(34 - len(head), 1) + f" : {_hms(s)} ({s:g} sec)\n\n")
    log.write("\n N O R M A L   T E R M I N A T I O N\n\n" if ok else
              "\n E R R O R   T E R M I N A T I O N\n\n")


def _hms(sec: float) -> str:
    s = int(round(sec))
    return f"{s // 3600}:{(s // 60) % 60:02d}:{s % 60:02d}"


# ------------------------------------------------------------------------------------------------

class DataRecorder:
    """Writes the logfile's Data Records from a converged state.

    ``record(step, time, u, elem_out, reaction)``: u (n_nodes, 3) displacement; elem_out the list of
    per-domain dicts of Mechanics.element_output; reaction (n_nodes, 3) nodal reaction forces.
    """

    def __init__(self, model: FEModel, log: LogWriter):
        self.model = model
        self.log = log
        self.elem_ids = model.elem_ids()
        self.base = Path(model.path).parent
        self.records: list[dict] = []   # in-memory copy of the last record of each request

    def needs_elements(self) -> bool:
        return any(r.kind == "element" for r in self.model.outputs)

    def needs_rigid(self) -> bool:
        return any(r.kind == "rigid" for r in self.model.outputs)

    def needs_surfaces(self) -> bool:
        return any(r.kind in ("face", "surface") for r in self.model.outputs)

    def record(self, step: int, time: float, u: np.ndarray, elem_out: list[dict] | None,
               reaction: np.ndarray | None, rigid: dict | None = None, surfaces: dict | None = None) -> None:
        """``rigid``: rigid body name -> (centre of mass (3,), reaction force and moment (6,));
        ``surfaces``: contact surface name -> its values (contact.ContactSet.surface_values)."""
        self.records = []
        for k, req in enumerate(self.model.outputs, start=1):
            if req.kind == "rigid":
                ids, table = self._rigid_table(req, rigid)
            elif req.kind in ("face", "surface"):
                ids, table = self._surface_table(req, surfaces or {})
            else:
                ids, table = self._table(req, u, elem_out, reaction)
            self.records.append({"step": step, "time": time, "ids": ids, "values": table})
            self._write(k, req, step, time, ids, table)

    def _table(self, req: OutputRequest, u, elem_out, reaction):
        m = self.model
        if req.kind == "node":
            idx = np.arange(m.n_nodes) if req.items is None else req.items
            x = m.X + u
            cols = []
            for v in req.variables:
                c = "xyz".index(v[-1])
                if v in ("x", "y", "z"):
                    cols.append(x[idx, c])
                elif v[0] == "u":
                    cols.append(u[idx, c])
                elif v[0] in "va":
                    cols.append(np.zeros(len(idx)))
                else:  # Rx Ry Rz
                    cols.append(np.zeros(len(idx)) if reaction is None else reaction[idx, c])
            return m.node_ids[idx], np.column_stack(cols)
        stress = np.concatenate([o["stress"] for o in elem_out])
        J = np.concatenate([o["J"] for o in elem_out])
        idx = np.arange(len(stress)) if req.items is None else req.items
        cols = []
        comp = {"sx": 0, "sy": 1, "sz": 2, "sxy": 3, "syz": 4, "sxz": 5}
        for v in req.variables:
            if v in comp:
                cols.append(stress[idx, comp[v]])
            elif v == "J":
                cols.append(J[idx])
            elif v in ("s1", "s2", "s3"):
                cols.append(_principal(stress[idx])[:, int(v[1]) - 1])
            elif v == "effective stress":
                cols.append(_von_mises(stress[idx]))
            else:  # x y z: current element centroid
                cols.append(self._centroids(u)[idx, "xyz".index(v)])
        return self.elem_ids[idx], np.column_stack(cols)

    def _surface_table(self, req: OutputRequest, surfaces: dict):
        """face_data: one row per facet (1-based position); surface_data: one row (the surface's 1-based
        position among the deck's surfaces). A surface that is in no contact gives zeros, as FEBio's."""
        name, ids = req.items
        nf = len(self.model.surfaces[name])
        vals = surfaces.get(name, {})
        if req.kind == "surface":
            pos = list(self.model.surfaces).index(name) + 1
            return np.array([pos]), np.array([[float(vals.get(v, 0.0)) for v in req.variables]])
        rows = np.arange(nf) if ids is None else np.array([i - 1 for i in ids if 1 <= i <= nf], dtype=np.int64)
        cols = [np.asarray(vals.get(v, np.zeros(nf)))[rows] for v in req.variables]
        return rows + 1, np.column_stack(cols)

    def _rigid_table(self, req: OutputRequest, rigid: dict):
        names = [n for n in req.items if n in self.model.rigid_bodies]
        cols = {"x": 0, "y": 1, "z": 2}
        rows = []
        for n in names:
            c, fm = rigid[n]
            rows.append([c[cols[v]] if v in cols else fm["FxFyFzMxMyMz".index(v) // 2] for v in req.variables])
        ids = np.array([self.model.rigid_bodies[n].mat_id for n in names], dtype=np.int64)
        return ids, np.array(rows, dtype=float).reshape(len(names), len(req.variables))

    def _centroids(self, u) -> np.ndarray:
        x = self.model.X + u
        return np.concatenate([x[d.conn].mean(axis=1) for d in self.model.domains])

    def _write(self, k, req, step, time, ids, table):
        data = req.name or req.data
        head = f"\nData Record #{k}\n{RULE}\nStep = {step}\nTime = {time:.9g}\nData = {data}\n"
        rows = _rows(ids, table, req.delim, req.fmt)
        if req.file is None:
            self.log.write(head + rows, screen=False)   # no closing blank line (FEBio's layout)
            return
        self.log.write(head + f"File = {req.file}\n", screen=False)
        f = self.log.extra_file(req.file, self.base)
        if req.comments:
            f.write(f"*Step  = {step}\n*Time  = {time:.9g}\n*Data  = {data}\n")
        f.write(rows)


def _rows(ids: np.ndarray, table: np.ndarray, delim: str, fmt_spec: str | None) -> str:
    if fmt_spec:
        out = []
        for row_no, (i, vals) in enumerate(zip(ids.tolist(), table.tolist(), strict=False), start=1):
            out.append(_custom(fmt_spec, int(i), row_no, vals))
        return "".join(out)
    n, k = table.shape if table.ndim == 2 else (len(ids), 0)
    if n == 0:
        return ""
    # one %-format per block of rows: the same text as fmt() per value ("%.12g" is what f"{v:.12g}"
    # gives), about 3x faster on the 258k-element records of the 46k-node deck
    line = "%d" + (delim.replace("%", "%%") + "%.12g") * k + "\n"
    flat = np.column_stack([np.asarray(ids, dtype=np.int64).astype(object), table.astype(object)])
    out = []
    step = 4096
    for a in range(0, n, step):
        block = flat[a:a + step]
        out.append((line * len(block)) % tuple(block.ravel().tolist()))
    return "".join(out)


def _custom(spec: str, ident: int, row: int, vals: list[float]) -> str:
    """FEBio's ``format``: %i id, %l 1-based row, %g next value, %t tab, %n newline."""
    out, it, i = [], iter(vals), 0
    while i < len(spec):
        if spec[i] == "%" and i + 1 < len(spec):
            c = spec[i + 1]
            out.append({"i": str(ident), "l": str(row), "t": "\t", "n": "\n"}.get(c, "")
                       if c != "g" else fmt(next(it, 0.0)))
            i += 2
        else:
            out.append(spec[i])
            i += 1
    text = "".join(out)
    return text if text.endswith("\n") else text + "\n"


def _full(s6: np.ndarray) -> np.ndarray:
    xx, yy, zz, xy, yz, xz = (s6[:, i] for i in range(6))
    return np.stack([np.stack([xx, xy, xz], -1), np.stack([xy, yy, yz], -1),
                     np.stack([xz, yz, zz], -1)], -2)


def _principal(s6: np.ndarray) -> np.ndarray:
    return np.linalg.eigvalsh(_full(s6))[:, ::-1]


def _von_mises(s6: np.ndarray) -> np.ndarray:
    xx, yy, zz, xy, yz, xz = (s6[:, i] for i in range(6))
    return np.sqrt(0.5 * ((xx - yy) ** 2 + (yy - zz) ** 2 + (zz - xx) ** 2)
                   + 3.0 * (xy**2 + yz**2 + xz**2))


# ------------------------------------------------------------------------------------------------
# the reader: one parser for both solvers' logs (the pipeline's harvest reads through it)

NORMAL = "normal"
ERROR = "error"
UNFINISHED = "none"  # no termination banner: the solver crashed or was killed
COUNTER_LABELS = (
    "Number of time steps completed",
    "Total number of equilibrium iterations",
    "Total number of right hand evaluations",
    "Total number of stiffness reformations",
)
_RECORD_RE = re.compile(r"^Data Record #(\d+)\s*$")
_ROW_RE = re.compile(r"^\s*[+-]?\d+[ ,;\t]")


class LogReadError(FebError):
    """A log file is missing, unreadable or malformed."""


def is_data_row(line: str) -> bool:
    """Whether a log line is a data row (``<id> v1 v2 ...``)."""
    return _ROW_RE.match(line) is not None


@dataclass
class Record:
    """One data record: ``Data Record #k`` at ``step``/``time``; ``ids`` (n,) FEBio ids, ``values`` (n, m)."""

    number: int
    step: int
    time: float
    data: str
    rows: list[str] = field(repr=False, default_factory=list)
    file: str | None = None

    @cached_property
    def _table(self) -> np.ndarray:
        if not self.rows:
            return np.zeros((0, 1 + len(self.columns)))
        text = " ".join(self.rows).replace(",", " ").replace(";", " ").replace("\t", " ")
        try:
            flat = np.array(text.split(), dtype=np.float64)
        except ValueError:
            raise LogReadError(f"data record #{self.number} ({self.data}) has a non-numeric value") from None
        n = len(self.rows)
        if flat.size % n:
            raise LogReadError(f"data record #{self.number} ({self.data}) has ragged rows")
        return flat.reshape(n, flat.size // n)

    @property
    def columns(self) -> list[str]:
        return [c.strip() for c in self.data.split(";") if c.strip()]

    @property
    def ids(self) -> np.ndarray:
        return self._table[:, 0].astype(np.int64)

    @property
    def values(self) -> np.ndarray:
        return self._table[:, 1:]


@dataclass
class LogResult:
    """What a log says: records in file order, counters (steps, iterations, RHS evaluations,
    reformations; None where the summary is missing), termination (normal/error/none), the count of
    negative-Jacobian messages, FEBio's total elapsed time (s, or None) and the error lines seen."""

    path: Path | None
    records: list[Record]
    counters: tuple[int, int, int, int] | None
    termination: str
    negative_jacobians: int = 0
    elapsed: float | None = None
    errors: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return self.termination == NORMAL

    def final(self, data: str = "ux;uy;uz") -> Record | None:
        """The last record whose data string is ``data`` (None if there is none)."""
        want = data.replace(" ", "")
        for rec in reversed(self.records):
            if rec.data.replace(" ", "") == want:
                return rec
        return None

    @property
    def reason(self) -> str:
        """A short failure reason ('' when the run terminated normally)."""
        if self.ok:
            return ""
        if self.negative_jacobians:
            return "negative Jacobian"
        if self.termination == ERROR:
            return "error termination"
        return "crash (no termination line in the log)"


def read_text(path: Path) -> str:
    """A log's text; ``.gz`` logs are decompressed. :class:`LogReadError` if missing or unreadable."""
    try:
        if path.suffix == ".gz":
            with gzip.open(path, "rt", errors="replace") as fh:
                return fh.read()
        return path.read_text(errors="replace")
    except (OSError, EOFError, zlib.error) as exc:
        raise LogReadError(f"{path}: cannot read the log ({exc})") from exc


def parse_log(path: str | os.PathLike) -> LogResult:
    """Parse a FEBio-format logfile (``.log`` or ``.log.gz``; FEBio's own or ours), with the separate
    files of its ``file=`` records (looked for beside the log)."""
    path = Path(path)
    return parse_log_text(read_text(path), path)


def parse_log_text(text: str, path: Path | None = None) -> LogResult:
    """Parse a log's text (``path``: where it came from, for messages and ``file=`` records).

    A record is its 5 header lines then rows ``id v1 … vN``; it ends at the first line that is not a row
    (FEBio writes the last record after the end-of-run statistics with no closing blank line when the last
    step is off the output stride, docs/design/deck-conventions.md §5), so the whole text is scanned.
    """
    lines = text.splitlines()
    records: list[Record] = []
    counters: list[int | None] = [None] * 4
    termination = UNFINISHED
    negative = 0
    elapsed = None
    errors: list[str] = []
    i, n = 0, len(lines)
    while i < n:
        line = lines[i]
        m = _RECORD_RE.match(line)
        if m:
            rec, i = _read_record(lines, i, int(m.group(1)), path)
            records.append(rec)
            continue
        s = line.strip()
        if s:
            _scan_line(s, counters, errors)
            if "negative jacobian" in s.lower():
                negative += 1
            elif s.startswith("N O R M A L   T E R M I N A T I O N"):
                termination = NORMAL
            elif s.startswith("E R R O R   T E R M I N A T I O N"):
                termination = ERROR
            elif s.startswith("Total elapsed time"):
                mm = re.search(r"\(([\d.eE+-]+) sec\)", s)
                elapsed = float(mm.group(1)) if mm else None
        i += 1
    if path is not None:
        for rec in records:
            if rec.file is not None:
                _load_separate_file(rec, path.parent)
    have = all(c is not None for c in counters)
    return LogResult(
        path=path,
        records=records,
        counters=tuple(counters) if have else None,  # type: ignore[arg-type]
        termination=termination,
        negative_jacobians=negative,
        elapsed=elapsed,
        errors=errors,
    )


def _scan_line(s: str, counters: list[int | None], errors: list[str]) -> None:
    for k, label in enumerate(COUNTER_LABELS):
        if s.startswith(label):
            # FEBio puts the value at column 55; splitting on ':' reads the same and tolerates tabs.
            try:
                counters[k] = int(s.rsplit(":", 1)[1].strip())
            except (IndexError, ValueError):
                pass
            return
    if s.startswith("*") and len(s) > 4 and "ERROR" not in s and "*****" not in s:
        text = s.strip("* ").strip()
        if text and len(errors) < 20:
            errors.append(text)


def _read_record(lines: list[str], i: int, number: int, path: Path | None) -> tuple[Record, int]:
    """Read the record whose ``Data Record #`` line is ``lines[i]``; returns it and the next index."""
    header: dict[str, str] = {}
    j = i + 1
    while j < len(lines) and j <= i + 6:
        s = lines[j].strip()
        if s.startswith("=") or not s:
            j += 1
            continue
        key, sep, val = s.partition("=")
        if not sep or key.strip() not in ("Step", "Time", "Data", "File"):
            break
        header[key.strip()] = val.strip()
        j += 1
    try:
        step, time = int(header["Step"]), float(header["Time"])
    except (KeyError, ValueError) as exc:
        raise LogReadError(f"{path or 'log'}: line {i + 1}: data record #{number} has a bad header") from exc
    rows = []
    while j < len(lines) and _ROW_RE.match(lines[j]):
        rows.append(lines[j])
        j += 1
    rec = Record(number=number, step=step, time=time, data=header.get("Data", ""), rows=rows,
                 file=header.get("File"))
    return rec, j


def _load_separate_file(rec: Record, folder: Path) -> None:
    """Fill a ``file=`` record's rows from its separate file: the block of the same step (``*Step  = n``)."""
    p = folder / rec.file
    if not p.is_file():
        return
    blocks = read_text(p).split("*Step")
    for block in blocks[1:]:
        head, _, body = block.partition("\n")
        try:
            step = int(head.split("=")[1])
        except (IndexError, ValueError):
            continue
        if step == rec.step:
            rec.rows = [ln for ln in body.splitlines() if _ROW_RE.match(ln)]


_COUNTER_KEYS = ("time_steps", "iterations", "rhs", "reforms")


def read_log(text: str) -> dict:
    """A log's text as plain data (a view of :func:`parse_log_text`, for tests and scripts).

    Returns {"records": [{"k", "step", "time", "data", "ids" (n,), "values" (n, v)}...],
    "counters": {"time_steps", "iterations", "rhs", "reforms"} (those present), "normal": bool, "error": bool}.
    """
    lg = parse_log_text(text)
    records = [{"k": r.number, "step": r.step, "time": r.time, "data": r.data, "ids": r.ids, "values": r.values}
               for r in lg.records]
    counters = dict(zip(_COUNTER_KEYS, lg.counters, strict=True)) if lg.counters else {}
    return {"records": records, "counters": counters, "normal": lg.termination == NORMAL,
            "error": lg.termination == ERROR}
