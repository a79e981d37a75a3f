"""A study's runs as VTU files for ParaView, one per run, and a ``.pvd`` collection of them.

``tonguepipe export vtu STUDY [--runs ID,...] [--out DIR]`` writes ``DIR/<run_id>.vtu`` (default DIR:
``<study>/export/vtu``) and ``DIR/<study>.pvd``, whose time steps 0, 1, 2 ... are the runs in design
order, so ParaView's time slider steps through the study. Each VTU (binary, zlib; :mod:`tonguepipe.solver.vtu`)
is the shared model's mesh in FEBio's element order (one cell block per domain) with

* point data ``displacement`` (mm, float32): the run's final displacement from the results store;
* cell data ``stress`` (Cauchy, xx yy zz xy yz xz, MPa), ``von_mises`` (MPa), ``J`` (volume ratio), all
  float32, and ``muscle`` (the domain's index in the model's ``domains``, listed in the .pvd's comment);
* field data ``activation_<control>`` (MPa) for every control, and ``run`` (the row in the design).

Stress and J are the bundled solver's material laws evaluated at the stored final displacement with
the run's activation levels (level / 0.35 MPa of full activation, as the deck writer ramps them), so
every harvested run has them, whichever solver ran it. The displacement is the store's float32; that
rounding moves the stress by about 1e-4 relative (see docs/export.md).
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import escape, quoteattr

import numpy as np

from tonguepipe.atomic import atomic_write_text
from tonguepipe.deformation import von_mises  # one definition, beside the store's diagnostics
from tonguepipe.errors import InputFileError

VTU_DIR = Path("export") / "vtu"


@dataclass
class VtuExport:
    folder: Path
    pvd: Path
    files: list[Path] = field(default_factory=list)
    skipped: dict[str, str] = field(default_factory=dict)   # run id -> why (not ok)


class RunFields:
    """The shared model of a study read once; per run, the element fields at a given displacement."""

    def __init__(self, deck: Path):
        from tonguepipe.solver.api import build_domains
        from tonguepipe.solver.feb import read_feb
        from tonguepipe.solver.mechanics import Mechanics

        self.model = read_feb(deck)
        fixed = np.zeros((self.model.n_nodes, 3), bool)   # element output needs no boundary conditions
        self.mech = Mechanics(self.model.X, build_domains(self.model), fixed)
        self.domain_names = [d.name for d in self.model.domains]

    def ascl(self, levels: dict[str, float]) -> list[float]:
        """Activation scale per domain for control levels (MPa), as the run deck's curves end."""
        from tonguepipe.deck.run import FULL_ACTIVATION_MPA

        out = []
        for d in self.model.domains:
            md = self.model.materials[d.material]
            out.append(md.ascl * levels.get(d.name, 0.0) / FULL_ACTIVATION_MPA if md.active is not None else 0.0)
        return out

    def fields(self, u: np.ndarray, levels: dict[str, float]) -> list[dict]:
        return self.mech.element_output(np.asarray(u, float), self.ascl(levels))

    def write(self, path: Path, u: np.ndarray, levels: dict[str, float], extra: dict[str, float]) -> Path:
        from tonguepipe.solver.vtu import VTK_CELL, write_vtu

        out = self.fields(u, levels)
        doms = self.model.domains
        f32 = np.float32   # the store's precision; halves the files
        cells = [(VTK_CELL[d.elem_type], d.conn.astype(np.int32)) for d in doms]
        cell_data = {
            "stress": [o["stress"].astype(f32) for o in out],
            "von_mises": [von_mises(o["stress"]).astype(f32) for o in out],
            "J": [o["J"].astype(f32) for o in out],
            "muscle": [np.full(len(d.conn), i, dtype=np.int32) for i, d in enumerate(doms)],
        }
        fields = {f"activation_{k}": v for k, v in levels.items()} | extra
        return write_vtu(path, self.model.X, cells, point_data={"displacement": np.asarray(u, f32)},
                         cell_data=cell_data, field_data=fields)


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
        rf = RunFields(deck)
        node_ids = np.asarray(res.node_ids, dtype=np.int64)
        order = _node_order(node_ids, rf.model.node_ids, deck)
        controls = list(res.controls)
        A = np.asarray(res.activations, float)
        folder.mkdir(parents=True, exist_ok=True)
        for i in ok_rows:
            u = np.asarray(res.displacements(runs=[i])[0], float)[order]
            levels = dict(zip(controls, A[i].tolist(), strict=True))
            result.files.append(rf.write(folder / f"{run_ids[i]}.vtu", u, levels, {"run": float(i)}))
    write_pvd(result.pvd, [(k, p.name) for k, p in enumerate(result.files)],
              comment=f"tonguepipe study {st.name}: time step k = the k-th exported run "
                      f"({', '.join(p.stem for p in result.files[:50])}{' ...' if len(result.files) > 50 else ''}); "
                      f"cell data 'muscle' = index into [{', '.join(rf.domain_names)}]")
    return result


def _node_order(store_ids: np.ndarray, model_ids: np.ndarray, deck: Path) -> np.ndarray:
    """Indices into the store's node axis, in the model deck's node order."""
    pos = {int(n): i for i, n in enumerate(store_ids.tolist())}
    try:
        return np.array([pos[int(n)] for n in model_ids.tolist()], dtype=np.int64)
    except KeyError as exc:
        raise InputFileError(f"{deck}: node {exc.args[0]} is not in the results store (another mesh?)") from None


def write_pvd(path: str | os.PathLike, datasets: list[tuple[float, str]], *, comment: str = "") -> Path:
    """A ParaView collection (.pvd): one ``<DataSet timestep=... file=...>`` per (time step, relative file)."""
    lines = ['<?xml version="1.0"?>', '<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">']
    if comment:
        lines.append(f"<!-- {escape(comment.replace('--', '- -'))} -->")
    lines.append("<Collection>")
    lines += [f'<DataSet timestep="{t!r}" group="" part="0" file={quoteattr(f)}/>' for t, f in datasets]
    lines += ["</Collection>", "</VTKFile>", ""]
    return atomic_write_text(Path(path), "\n".join(lines))


def read_pvd(path: str | os.PathLike) -> list[tuple[float, Path]]:
    """(time step, file path resolved beside the .pvd) of each data set of a .pvd."""
    from lxml import etree

    path = Path(path)
    root = etree.parse(str(path)).getroot()
    return [(float(d.get("timestep", "0")), path.parent / d.get("file")) for d in root.iter("DataSet")]
