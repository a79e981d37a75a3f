"""A study's runs as VTU files for ParaView, one per run, and a ``.pvd`` collection of them.

``tonguepipe export vtu STUDY [--runs ID,...] [--out DIR]`` writes ``DIR/<run_id>.vtu`` (default DIR:
``<study>/export/vtu``) and ``DIR/<study>.pvd``, whose time steps 0, 1, 2 ... are the runs in design
order, so ParaView's time slider steps through the study; each ``<DataSet>`` carries its label (design row,
run id and the run's activations, e.g. ``row 1, run 3fa2…: GG 0.2, TV 0.1 MPa``) in a ``name`` attribute and a
comment line before it. Each VTU (binary, zlib; :mod:`tonguepipe.solver.vtu`) is the shared model's mesh in
FEBio's element order (one cell block per domain) with

* point data ``displacement`` (mm, float32): the run's final displacement from the results store;
* cell data, float32: ``stress`` (Cauchy, xx yy zz xy yz xz, MPa), ``von_mises`` (MPa), ``J`` (volume
  ratio), ``lagrange_strain`` (the Green-Lagrange strain E = ½(FᵀF − I), xx yy zz xy yz xz: VTK's order of a
  6-component symmetric tensor), ``fibre`` (the unit deformed fibre F·a0/|F·a0|, FEBio's ``fiber vector``),
  ``fibre_reference`` (a0) and ``fibre_stretch`` (|F·a0|); a domain without fibres (the mucosa) has zero
  fibres and a NaN stretch; and ``muscle`` (int32, the domain's index in the model's ``domains``);
* field data ``activation_<control>`` (MPa) for every control, ``run`` (the row in the design) and the muscle
  names as a table ``muscle_<name>`` = the index used by ``muscle`` (meshio's reader takes numeric field data
  only, so the names are the array names).

Stress, J, strain and fibres are the bundled solver's material laws and kinematics evaluated at the stored
final displacement with the run's activation levels (:mod:`tonguepipe.activation`, through the deck's own
domain -> control mapping; the first run's deck is checked to apply its stored levels), so every harvested
run has them, whichever solver ran it. The displacement is the store's float32; that rounding moves the
stress by about 1e-4 relative (see docs/export.md).
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import escape, quoteattr

import numpy as np

from tonguepipe import activation
from tonguepipe.atomic import atomic_write_text
from tonguepipe.deformation import von_mises  # one definition, beside the store's diagnostics
from tonguepipe.errors import InputFileError
from tonguepipe.layout.output_dir import claim_output_dir

VTU_DIR = Path("export") / "vtu"
#: Written first into an --out folder of `export vtu`: its files are ours to replace.
VTU_MARKER = ".tonguepipe-export-vtu"


@dataclass
class VtuExport:
    folder: Path
    pvd: Path
    files: list[Path] = field(default_factory=list)
    skipped: dict[str, str] = field(default_factory=dict)   # run id -> why (not ok)


class RunFields:
    """The shared model of a study read once; per run, the element fields at a given displacement."""

    def __init__(self, deck: Path, model_dir: Path | None = None):
        from tonguepipe.deck.reader import read_deck
        from tonguepipe.layout.model import ModelDir
        from tonguepipe.solver.api import build_domains
        from tonguepipe.solver.mechanics import Mechanics

        # the model folder names the run decks' activation curves (a numpy law, muscle material, reads its
        # activation from them, not from the fast path's ascl)
        self.model_dir = None if model_dir is None else ModelDir.read(model_dir)
        self.model = read_deck(deck)
        fixed = np.zeros((self.model.n_nodes, 3), bool)   # element output needs no boundary conditions
        self.mech = Mechanics(self.model.X, build_domains(self.model), fixed)
        self.domain_names = [d.name for d in self.model.domains]

    def ascl(self, levels: dict[str, float]) -> list[float]:
        """Activation scale per domain for control levels (MPa), through the deck's own domain -> control
        mapping (:func:`tonguepipe.activation.domain_scales`)."""
        return activation.domain_scales(self.model, levels)

    def check_levels(self, levels: dict[str, float], run_id: str) -> None:
        """The deck read is the run's own: the levels it applies (read back from it alone) are the store's.
        A change of the deck encoding that export did not follow fails here instead of giving wrong stresses."""
        applied = activation.deck_levels(self.model)
        wrong = {c: (v, levels.get(c, 0.0)) for c, v in applied.items() if abs(v - levels.get(c, 0.0)) > 1e-9}
        missing = sorted(c for c, v in levels.items() if v and c not in applied)
        if wrong or missing:
            what = "; ".join([f"{c} {a:g} MPa in the deck, {s:g} in the store" for c, (a, s) in wrong.items()]
                             + [f"{c}: no domain of the deck" for c in missing])
            raise InputFileError(f"{self.model.path}: run {run_id}'s deck does not apply the store's levels: {what}")

    def fields(self, u: np.ndarray, levels: dict[str, float]) -> list[dict]:
        """Per domain the element output with kinematics (Mechanics.element_output: stress, J, E, fibre...),
        the activation curves at the values a run of these levels ends with."""
        if self.model_dir is None:
            return self.mech.element_output(np.asarray(u, float), self.ascl(levels), kinematics=True)
        from tonguepipe.deck.run import activation_curve_values

        self.model.ramp = (0.0, 1.0, activation_curve_values(self.model_dir, levels))   # curves at t = 0
        self.mech.set_time(0.0, 0.0)
        try:
            return self.mech.element_output(np.asarray(u, float), self.ascl(levels), kinematics=True)
        finally:
            self.model.ramp = None

    def write(self, path: Path, u: np.ndarray, levels: dict[str, float], extra: dict[str, float]) -> Path:
        from tonguepipe.solver.mechanics import reference_fibres
        from tonguepipe.solver.vtu import VTK_CELL, write_vtu

        out = self.fields(u, levels)
        doms = self.model.domains
        a0 = [reference_fibres(d) for d in self.mech.domains]
        f32 = np.float32   # the store's precision; halves the files
        cells = [(VTK_CELL[d.elem_type], d.conn.astype(np.int32)) for d in doms]

        def fibred(key: str, j: int, shape: tuple, fill: float) -> np.ndarray:
            return (out[j][key] if key in out[j] else np.full(shape, fill)).astype(f32)

        cell_data = {
            "stress": [o["stress"].astype(f32) for o in out],
            "von_mises": [von_mises(o["stress"]).astype(f32) for o in out],
            "J": [o["J"].astype(f32) for o in out],
            "lagrange_strain": [o["E"].astype(f32) for o in out],
            "fibre": [fibred("fibre", j, (len(d.conn), 3), 0.0) for j, d in enumerate(doms)],
            "fibre_reference": [(np.zeros((len(d.conn), 3)) if a is None else a).astype(f32)
                                for a, d in zip(a0, doms, strict=True)],
            "fibre_stretch": [fibred("fibre_stretch", j, (len(d.conn),), np.nan) for j, d in enumerate(doms)],
            "muscle": [np.full(len(d.conn), i, dtype=np.int32) for i, d in enumerate(doms)],
        }
        fields = ({f"activation_{k}": v for k, v in levels.items()} | extra
                  | {f"muscle_{name}": float(i) for i, name in enumerate(self.domain_names)})
        return write_vtu(path, self.model.X, cells, point_data={"displacement": np.asarray(u, f32)},
                         cell_data=cell_data, field_data=fields)


def run_label(row: int, run_id: str, levels: dict[str, float]) -> str:
    """A .pvd step's label: ``row 1, run 3fa2c1d0: GG 0.2, TV 0.1 MPa`` (active controls by name)."""
    active = ", ".join(f"{k} {v:.4g}" for k, v in sorted(levels.items()) if v)
    return f"row {row}, run {run_id}: {active + ' MPa' if active else 'no activation'}"


def export_study_vtu(study, *, runs=None, out=None) -> VtuExport:
    """Write one VTU per ok run of ``study`` (a name or folder; ``runs``: run ids, default all) and the .pvd."""
    from tonguepipe.store import open_results
    from tonguepipe.studies import load_study

    st = load_study(study)
    folder = Path(out) if out is not None else st.folder / VTU_DIR
    with open_results(st.folder) as res:
        rows = res.run_index(None if runs is None else [str(r) for r in runs])
        status = np.asarray(res.status).astype(str)
        run_ids = [str(r) for r in res.run_id]
        seen: set[str] = set()   # a design may repeat a pattern: its rows share a run (and a file)
        ok_rows = [int(i) for i in rows if status[i] == "ok" and not (run_ids[i] in seen or seen.add(run_ids[i]))]
        result = VtuExport(folder=folder, pvd=folder / f"{st.name}.pvd")
        result.skipped = {run_ids[i]: status[i] for i in rows if status[i] != "ok"}
        if not ok_rows:
            raise InputFileError(f"{st.name}: no finished (ok) run among the {len(rows)} asked for; "
                                 "run and harvest the study first")
        deck = st.run(run_ids[ok_rows[0]]).deck
        rf = RunFields(deck, st.files.model.folder)
        controls = list(res.controls)
        A = np.asarray(res.activations, float)
        rf.check_levels(dict(zip(controls, A[ok_rows[0]].tolist(), strict=True)), run_ids[ok_rows[0]])
        node_ids = np.asarray(res.node_ids, dtype=np.int64)
        order = _node_order(node_ids, rf.model.node_ids, deck)
        if out is None:   # the study's own folder
            folder.mkdir(parents=True, exist_ok=True)
        else:             # a folder of the user's: ours if new, empty or written by us before
            claim_output_dir(folder, VTU_MARKER, "export vtu")
        labels = []
        for i in ok_rows:
            u = np.asarray(res.displacements(runs=[i])[0], float)[order]
            levels = dict(zip(controls, A[i].tolist(), strict=True))
            result.files.append(rf.write(folder / f"{run_ids[i]}.vtu", u, levels, {"run": float(i)}))
            labels.append(run_label(i, run_ids[i], levels))
    write_pvd(result.pvd, [(k, p.name, label) for k, (p, label) in enumerate(zip(result.files, labels, strict=True))],
              comment=f"tonguepipe study {st.name}: time step k = the k-th exported run, labelled by its design "
                      f"row, run id and activations; cell data 'muscle' = index into "
                      f"[{', '.join(rf.domain_names)}] (also field data muscle_<name> in each VTU)")
    return result


def _node_order(store_ids: np.ndarray, model_ids: np.ndarray, deck: Path) -> np.ndarray:
    """Indices into the store's node axis, in the model deck's node order."""
    pos = {int(n): i for i, n in enumerate(store_ids.tolist())}
    try:
        return np.array([pos[int(n)] for n in model_ids.tolist()], dtype=np.int64)
    except KeyError as exc:
        raise InputFileError(f"{deck}: node {exc.args[0]} is not in the results store (another mesh?)") from None


def _comment(text: str) -> str:
    return f"<!-- {escape(text.replace('--', '- -'))} -->"


def write_pvd(path: str | os.PathLike, datasets: list[tuple], *, comment: str = "") -> Path:
    """A ParaView collection (.pvd): one ``<DataSet timestep=... file=...>`` per (time step, relative file) or
    (time step, relative file, label); a label goes in the data set's ``name`` attribute and a comment."""
    lines = ['<?xml version="1.0"?>', '<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">']
    if comment:
        lines.append(_comment(comment))
    lines.append("<Collection>")
    for t, f, *label in datasets:
        name = f" name={quoteattr(label[0])}" if label else ""
        if label:
            lines.append(_comment(f"time step {t!r}: {label[0]}"))
        lines.append(f'<DataSet timestep="{t!r}" group="" part="0" file={quoteattr(f)}{name}/>')
    lines += ["</Collection>", "</VTKFile>", ""]
    return atomic_write_text(Path(path), "\n".join(lines))


def read_pvd(path: str | os.PathLike) -> list[tuple[float, Path]]:
    """(time step, file path resolved beside the .pvd) of each data set of a .pvd."""
    from lxml import etree

    path = Path(path)
    root = etree.parse(str(path)).getroot()
    return [(float(d.get("timestep", "0")), path.parent / d.get("file")) for d in root.iter("DataSet")]


def read_pvd_labels(path: str | os.PathLike) -> list[str]:
    """The ``name`` label of each data set of a .pvd ("" where none)."""
    from lxml import etree

    return [d.get("name", "") for d in etree.parse(str(path)).getroot().iter("DataSet")]
