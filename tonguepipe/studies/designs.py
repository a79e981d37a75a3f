"""Designs: named activation patterns (docs/design/pipeline.md §4) -> a table of runs (levels in MPa per control).

Each design is a function registered by name in :data:`DESIGNS`; it takes the model's control names (in
the scheme's order) and options, and returns a :class:`Design`. Levels are MPa (limits:
:mod:`tonguepipe.activation`, [0, 1]); a control
missing from a run is 0 (rest).
"""

from __future__ import annotations

import csv
import itertools
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tonguepipe.activation import FULL_ACTIVATION_MPA as FULL
from tonguepipe.activation import bad_levels, level_problem
from tonguepipe.errors import ActivationError, StudyError

HALF = FULL / 2
SYMMETRIC = ("GG", "HG", "SG", "TV", "VR", "SL", "IL")


@dataclass(frozen=True)
class Design:
    """A table of runs.

    levels: (n_runs, n_controls) float64 MPa, columns in ``controls`` order. labels: one per run (a short
    human name, '' if none). shift_mm: per run, the hyoid/jaw shift in mm (None = no shift phase).
    """

    name: str
    controls: tuple[str, ...]
    levels: np.ndarray
    labels: tuple[str, ...] = ()
    shift_mm: tuple[float | None, ...] = ()
    notes: dict = field(default_factory=dict)

    def __post_init__(self):
        n = self.levels.shape[0]
        if not self.labels:
            object.__setattr__(self, "labels", ("",) * n)
        if not self.shift_mm:
            object.__setattr__(self, "shift_mm", (None,) * n)

    @property
    def n_runs(self) -> int:
        return int(self.levels.shape[0])

    def row_levels(self, i: int) -> dict[str, float]:
        """Run ``i``'s levels as {control: MPa} (every control, zeros included)."""
        return {c: float(v) for c, v in zip(self.controls, self.levels[i], strict=True)}


def validate(design: Design) -> Design:
    """Raise :class:`StudyError` if the design is empty, :class:`ActivationError` if a value is not a level
    (:mod:`tonguepipe.activation`'s limits)."""
    L = design.levels
    if L.ndim != 2 or L.shape[1] != len(design.controls):
        raise StudyError(f"design {design.name}: levels {L.shape} do not match {len(design.controls)} controls")
    if L.shape[0] == 0:
        raise StudyError(f"design {design.name}: no runs")
    bad = bad_levels(L)
    if bad.any():
        i, j = np.argwhere(bad)[0]
        raise ActivationError(f"design {design.name}: run {i + 1}, control {design.controls[j]}: "
                              f"{level_problem(float(L[i, j]))} ({int(bad.sum())} such values)")
    return design


# ------------------------------------------------------------------------------- control name helpers

_SIDE_PATTERNS = (
    (re.compile(r"^(?P<m>[A-Za-z]+?)[_\-. ]?(?P<s>left|right)$", re.I), None),
    (re.compile(r"^(?P<m>[A-Za-z]+)[_\-. ](?P<s>[LR])$", re.I), None),
    (re.compile(r"^(?P<s>[LR]|left|right)[_\-. ](?P<m>[A-Za-z]+)$", re.I), None),
    (re.compile(r"^(?P<m>GG|HG|SG|TV|VR|SL|IL)(?P<s>[LR])$", re.I), None),
)


def split_side(control: str) -> tuple[str, str | None]:
    """'GG_L' / 'GG_left' / 'L_GG' / 'GGL' -> ('GG', 'L'); 'GG' -> ('GG', None)."""
    for pat, _ in _SIDE_PATTERNS:
        m = pat.match(control)
        if m:
            return m.group("m").upper(), m.group("s")[0].upper()
    return control.upper(), None


def _index(controls: Sequence[str], muscle: str, side: str | None, design: str) -> int:
    for j, c in enumerate(controls):
        if split_side(c) == (muscle.upper(), side):
            return j
    where = f" ({'left' if side == 'L' else 'right'} side)" if side else ""
    raise StudyError(f"design {design}: the model has no control for {muscle}{where}; its controls are "
                     f"{', '.join(controls)}")


def _is_sided(controls: Sequence[str]) -> bool:
    return any(split_side(c)[1] for c in controls)


def _muscle_columns(controls: Sequence[str], design: str) -> list[int]:
    """Column of each symmetric muscle (GG HG SG TV VR SL IL order) in an unsided scheme."""
    if _is_sided(controls):
        raise StudyError(f"design {design} needs the symmetric scheme (7 unsided controls), the model has "
                         f"{', '.join(controls)}")
    return [_index(controls, m, None, design) for m in SYMMETRIC]


def _pattern(controls: Sequence[str], values: dict[tuple[str, str | None], float], design: str) -> np.ndarray:
    row = np.zeros(len(controls))
    for (muscle, side), v in values.items():
        row[_index(controls, muscle, side, design)] = v
    return row


# --------------------------------------------------------------------------------------------- designs


def factorial(controls: Sequence[str], levels: Sequence[float], *, name: str = "levels",
              columns: Sequence[int] | None = None) -> Design:
    """Every combination of ``levels`` over the given columns (default all), the all-zero rest excluded.

    D1 = {0, 0.35}^7 (127 runs), D2 = {0, 0.175, 0.35}^7 (2,186 runs); rows in itertools.product order.
    """
    cols = list(range(len(controls))) if columns is None else list(columns)
    combos = np.array(list(itertools.product(sorted(set(levels)), repeat=len(cols))), dtype=np.float64)
    combos = combos[np.any(combos != 0, axis=1)]
    L = np.zeros((len(combos), len(controls)))
    L[:, cols] = combos
    return Design(name, tuple(controls), L)


def _d1(controls, **_):
    return factorial(controls, (0.0, FULL), name="D1", columns=_muscle_columns(controls, "D1"))


def _d2(controls, **_):
    return factorial(controls, (0.0, HALF, FULL), name="D2", columns=_muscle_columns(controls, "D2"))


def _random_test(controls, *, samples: int | None = None, seed: int = 0, **_):
    """``test``: uniform random levels in [0, 0.35] for every control, seeded (100 runs by default)."""
    n = samples or 100
    rng = np.random.default_rng(seed)
    return Design("test", tuple(controls), rng.uniform(0.0, FULL, size=(n, len(controls))),
                  notes={"seed": seed})


def _sobol(controls, *, samples: int | None = None, seed: int = 0, high: float = FULL, **_):
    from scipy.stats import qmc

    n = samples or 128
    eng = qmc.Sobol(d=len(controls), scramble=True, seed=seed)
    m = int(np.log2(n))
    pts = eng.random_base2(m) if 2**m == n else eng.random(n)
    return Design("sobol", tuple(controls), pts * high, notes={"seed": seed, "high": high})


def _lhs(controls, *, samples: int | None = None, seed: int = 0, high: float = FULL, **_):
    from scipy.stats import qmc

    n = samples or 100
    pts = qmc.LatinHypercube(d=len(controls), seed=seed).random(n)
    return Design("lhs", tuple(controls), pts * high, notes={"seed": seed, "high": high})


def _levels_design(controls, *, levels: Sequence[float] | None = None, **_):
    if not levels:
        raise StudyError("design levels: give the levels per control, e.g. --levels 0,0.175,0.35")
    return factorial(controls, levels, name="levels")


def read_csv_design(path: str | Path, controls: Sequence[str]) -> Design:
    """An explicit design: a CSV whose header names controls (any subset, any order) and optionally
    ``label`` and ``shift_mm``; one row per run, levels in MPa. Unknown columns are an error."""
    path = Path(path)
    if not path.is_file():
        raise StudyError(f"{path}: design CSV not found")
    try:
        with path.open(newline="", encoding="utf-8-sig") as fh:  # -sig: a spreadsheet's byte-order mark is fine
            rows = list(csv.reader(fh))
    except UnicodeDecodeError as exc:
        raise StudyError(f"{path}: not a UTF-8 text file (byte {exc.start}: {exc.reason}); save the design as "
                         "CSV text") from None
    except (csv.Error, OSError) as exc:
        raise StudyError(f"{path}: not a readable CSV file ({exc})") from None
    rows = [r for r in rows if r and any(x.strip() for x in r) and not r[0].lstrip().startswith("#")]
    if len(rows) < 2:
        raise StudyError(f"{path}: a design CSV needs a header and at least one row")
    header = [h.strip() for h in rows[0]]
    seen: set[str] = set()
    dup = [h for h in header if h.lower() in seen or seen.add(h.lower())]
    if dup:
        raise StudyError(f"{path}: column {dup[0]!r} appears more than once in the header")
    lookup = {c.lower(): j for j, c in enumerate(controls)}
    extra = {"label", "shift_mm", "run_id"}
    unknown = [h for h in header if h.lower() not in lookup and h.lower() not in extra]
    if unknown:
        raise StudyError(f"{path}: unknown control(s) {', '.join(unknown)}; the model's controls are "
                         f"{', '.join(controls)}")
    L = np.zeros((len(rows) - 1, len(controls)))
    labels, shifts = [], []
    for i, r in enumerate(rows[1:]):
        if len(r) != len(header):
            raise StudyError(f"{path}: line {i + 2} has {len(r)} fields, the header has {len(header)}")
        label, shift = "", None
        for h, v in zip(header, r, strict=True):
            key = h.lower()
            try:
                if key == "label":
                    label = v.strip()
                elif key == "shift_mm":
                    shift = float(v) if v.strip() else None
                elif key == "run_id":
                    continue
                else:
                    L[i, lookup[key]] = float(v)
            except ValueError:
                raise StudyError(f"{path}: line {i + 2}, column {h}: {v!r} is not a number") from None
        labels.append(label)
        shifts.append(shift)
    return Design("csv", tuple(controls), L, tuple(labels), tuple(shifts), notes={"csv": str(path)})


def _single(controls, **_):
    """Each muscle alone at 0.35: both sides (symmetric scheme: 7 runs); sided schemes: both, right, left (21)."""
    rows, labels = [], []
    if not _is_sided(controls):
        for m in SYMMETRIC:
            rows.append(_pattern(controls, {(m, None): FULL}, "single"))
            labels.append(m)
    else:
        for m in SYMMETRIC:
            for tag, sides in (("both", ("L", "R")), ("right", ("R",)), ("left", ("L",))):
                rows.append(_pattern(controls, {(m, s): FULL for s in sides}, "single"))
                labels.append(f"{m} {tag}")
    return Design("single", tuple(controls), np.array(rows), tuple(labels))


def _combos(name: str, controls, combos: list[tuple[str, dict]]) -> Design:
    rows = [_pattern(controls, vals, name) for _, vals in combos]
    return Design(name, tuple(controls), np.array(rows), tuple(label for label, _ in combos))


def _both(controls, muscles: Sequence[str], level: float = FULL) -> dict:
    if _is_sided(controls):
        return {(m, s): level for m in muscles for s in ("L", "R")}
    return {(m, None): level for m in muscles}


def _hydrostat(controls, **_):
    """§6.2.2: TV+VR, SL+IL, SL+TV, IL+TV at 0.35 MPa."""
    pairs = [("TV", "VR"), ("SL", "IL"), ("SL", "TV"), ("IL", "TV")]
    return _combos("hydrostat", controls, [("+".join(p), _both(controls, p)) for p in pairs])


def _abd_el_malek(controls, **_):
    """§6.2.1: GG+HG+SG (preparatory), GG+HG+SG+SL, right SG + left IL (throwing): needs a sided scheme."""
    if not _is_sided(controls):
        raise StudyError("design abd-el-malek: its third run (right SG + left IL) needs the antisymmetric "
                         f"scheme; the model's controls are {', '.join(controls)}")
    combos = [
        ("GG+HG+SG", _both(controls, ("GG", "HG", "SG"))),
        ("GG+HG+SG+SL", _both(controls, ("GG", "HG", "SG", "SL"))),
        ("right SG + left IL", {("SG", "R"): FULL, ("IL", "L"): FULL}),
    ]
    return _combos("abd-el-malek", controls, combos)


# Table 6.3 (Halle 1983): vowel -> (AGG, PGG, GH, HG, SG) as +/-; GH is the 5 mm hyoid shift.
HALLE_VOWELS = {
    "u": (0, 1, 0, 0, 1),
    "i": (1, 1, 1, 0, 0),
    "o": (0, 0, 0, 0, 0),
    "e": (1, 0, 1, 0, 0),
    "a": (0, 0, 0, 1, 0),
    "ae": (1, 0, 1, 1, 0),
}
HALLE_SHIFT_MM = 5.0


def _halle_column(controls, names: Sequence[str]) -> int:
    for j, c in enumerate(controls):
        if c.upper().replace("_", "").replace("-", "") in names:
            return j
    raise StudyError(f"design halle: the model has no control named {' or '.join(names)} (needs the halle "
                     f"scheme); its controls are {', '.join(controls)}")


def _halle(controls, **_):
    """§6.2.3, Table 6.3: the six vowels, binary 0 / 0.35 MPa; geniohyoid activity = 5 mm hyoid shift."""
    cols = [
        _halle_column(controls, ("AGG", "GGA", "GGANT", "GGANTERIOR", "GGH", "GGHORIZONTAL")),
        _halle_column(controls, ("PGG", "GGP", "GGPOST", "GGPOSTERIOR", "GGO", "GGOBLIQUE")),
        _halle_column(controls, ("HG",)),
        _halle_column(controls, ("SG",)),
    ]
    rows, shifts = [], []
    for agg, pgg, gh, hg, sg in HALLE_VOWELS.values():
        row = np.zeros(len(controls))
        row[cols] = np.array([agg, pgg, hg, sg]) * FULL
        rows.append(row)
        shifts.append(HALLE_SHIFT_MM if gh else None)
    return Design("halle", tuple(controls), np.array(rows), tuple(HALLE_VOWELS), tuple(shifts))


def _styloglossus(controls, **_):
    """§6.1.1: hyoid/jaw shift {0, 5, 10 mm} x SG {0.35, 0.7 MPa}."""
    rows, labels, shifts = [], [], []
    for shift in (0.0, 5.0, 10.0):
        for level in (FULL, 2 * FULL):
            rows.append(_pattern(controls, _both(controls, ("SG",), level), "styloglossus"))
            labels.append(f"SG {level:g} MPa, shift {shift:g} mm")
            shifts.append(shift if shift else None)
    return Design("styloglossus", tuple(controls), np.array(rows), tuple(labels), tuple(shifts))


def _meshval(controls, **_):
    """Mesh validation: SL at 0.35 and at 0.175 MPa (§4.8's two runs), and IL and SG alone at 0.35 MPa, whose
    tip results also move with the mesh (one study per mesh of the series)."""
    combos = [("SL 0.35", _both(controls, ("SL",), FULL)), ("SL 0.175", _both(controls, ("SL",), HALF)),
              ("IL 0.35", _both(controls, ("IL",), FULL)), ("SG 0.35", _both(controls, ("SG",), FULL))]
    return _combos("meshval", controls, combos)


def hemiplegic(controls, base: Design, name: str) -> Design:
    """D4/D5: a symmetric design's patterns on the left half only; the right half is silent (§6.3)."""
    cols = [_index(controls, m, "L", name) for m in SYMMETRIC]
    L = np.zeros((base.n_runs, len(controls)))
    L[:, cols] = base.levels
    return Design(name, tuple(controls), L, base.labels)


def _d4(controls, **_):
    return hemiplegic(controls, factorial(SYMMETRIC, (0.0, FULL)), "D4")


def _d5(controls, **_):
    return hemiplegic(controls, factorial(SYMMETRIC, (0.0, HALF, FULL)), "D5")


def d3_from_patterns(controls, patterns: np.ndarray, tags: Sequence[str] | None = None,
                     notes: dict | None = None) -> Design:
    """D3 (§5.5): 14 symmetric patterns (14, 7) -> every left x right pair (196) + one side only (28).
    ``notes`` (kept in study.json): where the patterns come from and the basis of their extremes."""
    P = np.asarray(patterns, dtype=np.float64)
    if P.ndim != 2 or P.shape[1] != len(SYMMETRIC):
        raise StudyError(f"design D3: patterns must be (k, 7) over {', '.join(SYMMETRIC)}, got {P.shape}")
    tags = list(tags) if tags is not None else [f"P{i + 1}" for i in range(len(P))]
    left = [_index(controls, m, "L", "D3") for m in SYMMETRIC]
    right = [_index(controls, m, "R", "D3") for m in SYMMETRIC]
    rows, labels = [], []
    for i, j in itertools.product(range(len(P)), repeat=2):
        row = np.zeros(len(controls))
        row[left], row[right] = P[i], P[j]
        rows.append(row)
        labels.append(f"L {tags[i]} / R {tags[j]}")
    for side, cols in (("L", left), ("R", right)):
        for i in range(len(P)):
            row = np.zeros(len(controls))
            row[cols] = P[i]
            rows.append(row)
            labels.append(f"{side} {tags[i]} only")
    return Design("D3", tuple(controls), np.array(rows), tuple(labels), notes=dict(notes or {}))


def _d3(controls, *, patterns: tuple[np.ndarray, Sequence[str]] | None = None, from_study: str | None = None, **_):
    """D3: ``patterns`` = (the 14 extreme patterns (14, 7) MPa, their tags[, notes]), which an analysis of a
    D2 store gives (``tonguepipe.analysis.extremes.d3_patterns``, in P1; `study create --from-study` runs it)."""
    if patterns is None:
        where = f" of {from_study}" if from_study else ""
        raise StudyError(f"design D3 takes its 14 extreme patterns from the PCA of a D2 results store{where}: give "
                         "--from-study D2NAME (library: patterns=, from tonguepipe.analysis.extremes)")
    P, tags, *notes = patterns
    return d3_from_patterns(controls, P, tags, notes[0] if notes else None)


DESIGNS: dict[str, Callable[..., Design]] = {
    "D1": _d1,
    "D2": _d2,
    "test": _random_test,
    "D3": _d3,
    "D4": _d4,
    "D5": _d5,
    "single": _single,
    "hydrostat": _hydrostat,
    "abd-el-malek": _abd_el_malek,
    "halle": _halle,
    "styloglossus": _styloglossus,
    "meshval": _meshval,
    "levels": _levels_design,
    "sobol": _sobol,
    "lhs": _lhs,
}


def make_design(name: str, controls: Sequence[str], *, csv_path: str | Path | None = None, **options) -> Design:
    """Build and validate the named design (or ``csv`` with ``csv_path``) over the model's controls."""
    if name == "csv" or csv_path is not None:
        if csv_path is None:
            raise StudyError("design csv: give the file with --csv PATH")
        return validate(read_csv_design(csv_path, controls))
    key = {k.lower(): k for k in DESIGNS}.get(name.lower())
    if key is None:
        raise StudyError(f"unknown design {name!r}; known: {', '.join(DESIGNS)}, csv")
    return validate(DESIGNS[key](tuple(controls), **options))
