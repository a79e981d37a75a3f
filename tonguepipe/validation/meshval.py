"""The mesh validation of §4.8 as a resumable job: a mesh series, SL at full and half activation on each mesh,
the three criteria, the selection of the working mesh, and its table, JSON and figures.

Layout of the output folder (``tonguepipe validate mesh --out DIR``)::

    DIR/meshes/n0046000/   a mesh folder (tonguepipe.mesh.series.write_folder) + key.json
    DIR/models/n0046000/   its symmetric model (AssignProperties) + key.json
    DIR/studies/n0046000/  the ``meshval`` study (SL 0.35 and 0.175 MPa, element stresses recorded)
    DIR/meshval.json       rows, tolerances, the selected mesh (what `tonguepipe reproduce` reads)
    DIR/meshval.csv, meshval.md, meshval-*.png

Every step is content-addressed: a mesh is rebuilt only when its key (the anatomy's sha256, the target,
the mesher's seed) changes, a model only when its mesh or anatomy changes, and the studies' runs are the
studies' own content-addressed runs. So a killed job, rerun with the same command, does only what is
missing, and a longer node list extends a finished series.
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import logging
import os
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from tonguepipe.atomic import atomic_folder, atomic_write_text
from tonguepipe.deformation import DIAGNOSTICS
from tonguepipe.errors import TonguepipeError, ValidationError
from tonguepipe.layout.model import ModelFiles, read_model_json
from tonguepipe.layout.study import StudyDir

from . import criteria

if TYPE_CHECKING:
    from tonguepipe.dispatch import RunSettings

log = logging.getLogger(__name__)

#: The default series: the dissertation's densities from 1k to 180k nodes (Table 4.3, in
#: tonguepipe.reproduce.dissertation.MESHES).
DEFAULT_TARGETS = (1000, 2600, 15000, 29000, 46000, 106000, 180000)
LEVELS = {"full": "SL 0.35", "half": "SL 0.175"}  # the meshval design's labels: §4.8's selection runs
#: Single muscles beside SL whose tip results also move with the mesh: measured against the finest mesh at
#: SL's full-activation tolerance and reported with the density each needs; not part of §4.8's selection.
#: A meshval study made before they were added has no such runs (their entries say so).
MUSCLES = {"IL": "IL 0.35", "SG": "SG 0.35"}
RESULT_FILE = "meshval.json"
KEY_FILE = "key.json"


def folder_name(target: int) -> str:
    return f"n{int(target):07d}"


def anatomy_hash(anatomy_dir: str | os.PathLike) -> str:
    """sha256 over every file of an anatomy folder (names and bytes, in sorted order)."""
    root = Path(anatomy_dir)
    if not root.is_dir():
        raise ValidationError(f"{root}: anatomy folder not found")
    h = hashlib.sha256()
    for p in sorted(q for q in root.rglob("*") if q.is_file()):
        h.update(str(p.relative_to(root)).encode() + b"\0")
        with open(p, "rb") as fh:
            while chunk := fh.read(1 << 20):
                h.update(chunk)
    return h.hexdigest()


def _read_key(folder: Path) -> dict | None:
    try:
        return json.loads((folder / KEY_FILE).read_text())
    except (OSError, json.JSONDecodeError):
        return None


def _write_key(folder: Path, key: dict) -> None:
    atomic_write_text(folder / KEY_FILE, json.dumps(key, indent=1, sort_keys=True) + "\n")


# ------------------------------------------------------------------------------------------ the stages


def ensure_mesh(anatomy, anatomy_dir: Path, anatomy_sha: str, target: int, folder: Path, *, seed: int = 1,
                threads: int = 1) -> dict:
    """The mesh of ``target`` nodes in ``folder``: reused when its key matches, else built. Returns mesh.json."""
    from tonguepipe.mesh.build import BuildOptions, build
    from tonguepipe.mesh.series import files_hash, write_folder

    key = {"anatomy_sha256": anatomy_sha, "target_nodes": int(target), "seed": int(seed)}
    meta = _mesh_meta(folder)
    if meta is not None and _read_key(folder) == key and files_hash(folder / "mesh") == meta.get("mesh_hash"):
        return meta
    t0 = time.perf_counter()
    result = build(anatomy, BuildOptions(target_nodes=int(target), seed=seed, threads=threads))
    write_folder(result, folder, source={"anatomy": str(Path(anatomy_dir).resolve())})
    _write_key(folder, key)
    log.info("mesh %d: %d nodes in %.1f s", target, result.mesh.n_nodes, time.perf_counter() - t0)
    return _mesh_meta(folder) or {}


def _mesh_meta(folder: Path) -> dict | None:
    from tonguepipe.errors import MeshError
    from tonguepipe.mesh.series import read_folder_json

    try:
        return read_folder_json(folder)
    except MeshError:
        return None


def mesh_files_hash(mesh: Path) -> str:
    """sha256 of a mesh's App. A.2 node and element files (a folder, a base or either file), or of the
    file itself for a meshio format."""
    from tonguepipe.mesh.io import resolve_base
    from tonguepipe.mesh.series import files_hash

    kind, path = resolve_base(mesh)
    if kind == "ascii":
        return files_hash(path)
    h = hashlib.sha256()
    h.update(Path(path).read_bytes())
    return h.hexdigest()


def ensure_model(mesh: Path, anatomy_dir: Path, anatomy_sha: str, folder: Path, *, scheme: str = "symmetric",
                 hyoid: bool = False, n_laminae: int = 100) -> dict:
    """The model of a mesh (AssignProperties) in ``folder``: reused when its key matches. Returns model.json."""
    from tonguepipe.deck.model_dir import build_model_dir

    key = {"anatomy_sha256": anatomy_sha, "mesh_sha256": mesh_files_hash(mesh), "scheme": scheme,
           "hyoid": bool(hyoid), "n_laminae": int(n_laminae)}
    # is_complete: a model folder from before mesh.npz existed is rebuilt (the same model.feb comes back, so
    # the studies' content-addressed runs are still reused).
    if _read_key(folder) == key and ModelFiles(folder).is_complete():
        return read_model_json(folder)
    with atomic_folder(folder) as tmp:
        info, _ = build_model_dir(mesh, anatomy_dir, scheme, tmp, hyoid=hyoid, n_laminae=n_laminae)
        _write_key(tmp, key)
    return info


def measure(study_dir: Path, model_dir: Path, box: dict | None = None) -> dict:
    """The §4.8 criteria and the diagnostics of one mesh's finished meshval study (a row of the table)."""
    from tonguepipe.store import open_results
    from tonguepipe.studies import load_study

    st = load_study(study_dir)
    model = read_model_json(model_dir)
    row: dict = {"nodes": int(model["n_nodes"]), "elements": int(model["n_el"]),
                 "sl_volume_mm3": float(model["muscle_volumes_mm3"].get("SL", float("nan")))}
    with open_results(st.folder) as r:
        points, tets, fixed = r.points, r.tets, r.fixed_nodes
        tip = criteria.front_node(points)
        row["tip_xyz"] = [float(v) for v in points[tip]]
        box = criteria.tip_box(points, tets, fixed, box or criteria.TIP_BOX)
        row["box_elements"] = int(box.sum())
        row["box_volume_mm3"] = float(criteria.tet_volumes(points, tets)[box].sum())
        row["fixed_nodes"] = int(fixed.size)
        for level, label in {**LEVELS, **MUSCLES}.items():
            try:
                k = st.labels.index(label)
            except ValueError:
                if level in MUSCLES:   # a meshval study from before the single muscles were added
                    row[level] = {"status": "not in this study"}
                    continue
                raise ValidationError(f"{study_dir}: no run labelled {label!r} (not a meshval study)") from None
            if not r.ok[k]:
                row[level] = {"status": f"failed: {r.message[k]}"}
                continue
            u = r.displacements(runs=[k])[0].astype(np.float64)
            s = r.stresses(runs=[k])[0].astype(np.float64) if r.has_stresses else None
            entry = {"status": "ok", "tip_u": [float(v) for v in u[tip]]}
            u_ref, off = criteria.displacement_at(points, tets, u, criteria.TIP_REFERENCE_MM)
            entry["reference_u"] = [float(v) for v in u_ref]
            row["reference_outside_mm"] = off
            if s is not None:
                entry.update({f"box_{k2}": v for k2, v in criteria.region_stress(points, tets, s, box).items()})
            entry["diagnostics"] = {name: r.diagnostics[name][k].item() for name, _, _ in DIAGNOSTICS}
            entry["solver_wall_s"] = float(r.wall_time[k])
            entry["solve_path"] = str(r.solve_path[k]) or None  # exact, fast, ..., fixed-step (None: older store)
            entry["peak_rss_mb"] = _run_peak_rss_mb(st, str(r.run_id[k]))
            row[level] = entry
    row["solver_wall_s"] = sum(e.get("solver_wall_s", 0.0) for e in row.values() if isinstance(e, dict))
    peaks = [e["peak_rss_mb"] for e in row.values() if isinstance(e, dict) and e.get("peak_rss_mb")]
    row["peak_rss_mb"] = max(peaks) if peaks else None
    return row


def _run_peak_rss_mb(study, run_id: str) -> float | None:
    """The solving worker's peak memory (MiB) at the end of a run, from its done.json (bundled backend only;
    None when the run did not record it)."""
    done = study.run(run_id).read_done() or {}
    for attempt in reversed(done.get("attempts") or []):
        peak = (attempt.get("solve") or {}).get("peak_rss_mb") if isinstance(attempt, dict) else None
        if isinstance(peak, int | float):
            return float(peak)
    return None


# ------------------------------------------------------------------------------------------ the series


@dataclass(frozen=True)
class MeshSeries:
    """The meshes of a validation: built at the node counts ``targets`` (with the mesher's ``seed``), or the
    existing ``meshes`` (folders or bases, e.g. a series made elsewhere) instead; at least two, of different
    folder/base names, each there when the series is made."""

    targets: Sequence[int] = DEFAULT_TARGETS
    meshes: Sequence[str | os.PathLike] | None = None
    seed: int = 1

    def __post_init__(self) -> None:
        names = [n for n, _, _ in self.sources(Path("."))]
        if self.meshes and len(set(names)) != len(names):
            raise ValidationError("mesh validation: the given meshes must have different folder/base names")
        missing = [str(p) for p in map(Path, self.meshes or ())
                   if not (p.exists() or Path(f"{p}_node.ascii").exists())]
        if missing:
            raise ValidationError(f"mesh validation: mesh not found: {', '.join(missing)}")
        if len(names) < 2:
            raise ValidationError("mesh validation needs at least two meshes (give two or more node counts or meshes)")

    def sources(self, out: Path) -> list[tuple[str, Path, int | None]]:
        """(name, mesh folder or base, target node count or None) of each mesh, a built one under ``out``."""
        if self.meshes:
            return [(Path(m).with_suffix("").name if not Path(m).is_dir() else Path(m).name, Path(m), None)
                    for m in self.meshes]
        wanted = sorted({int(t) for t in self.targets})
        return [(folder_name(t), out / "meshes" / folder_name(t), t) for t in wanted]


def run_mesh_validation(anatomy_dir: str | os.PathLike, out: str | os.PathLike, *,
                        series: MeshSeries | None = None, tip_box: dict | None = None,
                        settings: RunSettings | None = None, run: bool = True,
                        say: Callable[[str], None] | None = None,
                        after_mesh: Callable[[Path], None] | None = None) -> dict:
    """Build (or reuse) the series, run (or resume) SL at full and half activation on each mesh, measure,
    select, and write the results. Returns the result dict (also in ``out/meshval.json``).

    ``series``: the meshes (default :class:`MeshSeries`: the dissertation's densities, built here).
    ``tip_box``: the stress region {x_min, x_max, y_min, z_min} mm (default §4.8's, for anatomies in the
    dissertation's frame). ``settings``: how the runs still to do are solved (default
    :class:`~tonguepipe.dispatch.settings.RunSettings`: the bundled solver along FEBio's path; at most two
    workers, one per run of a mesh; its threads also the mesher's); each run's solution path is in the row's
    ``solve_path``. ``run=False`` only measures what has finished. ``after_mesh(out)``: called after each
    mesh's results are written (e.g. to archive them as they finish).
    """
    from tonguepipe.anatomy.formats import read_anatomy
    from tonguepipe.dispatch import RunSettings, run_study
    from tonguepipe.harvest import harvest_study
    from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study, load_study

    settings = settings or RunSettings()
    settings = replace(settings, jobs=min(settings.jobs, 2))
    series = series or MeshSeries()
    threads, seed = settings.solve.threads, series.seed
    say = say or (lambda _m: None)
    anatomy_dir, out = Path(anatomy_dir), Path(out)
    sources = series.sources(out)
    sha = anatomy_hash(anatomy_dir)
    box = dict(criteria.TIP_BOX if tip_box is None else tip_box)
    anatomy = None
    rows: list[dict] = []
    for name, mesh_dir, target in sources:
        model_dir, study_dir = out / "models" / name, out / "studies" / name
        row: dict = {"target_nodes": target, "folder": name, "mesh": str(mesh_dir)}
        try:
            if run:
                t0 = time.perf_counter()
                if target is not None:
                    if anatomy is None:
                        anatomy = read_anatomy(anatomy_dir)
                    ensure_mesh(anatomy, anatomy_dir, sha, target, mesh_dir, seed=seed, threads=threads)
                ensure_model(mesh_dir, anatomy_dir, sha, model_dir)
                create = CreateSettings(DesignChoice("meshval"), ModelSource(model_dir=model_dir), stresses=True)
                create_study(str(study_dir), create)
                summary = run_study(load_study(study_dir), settings)
                harvest_study(study_dir)
                say(f"mesh {name}: {summary.ok} ok, {summary.failed} failed, {summary.skipped} reused "
                    f"({time.perf_counter() - t0:.0f} s)")
            if StudyDir(study_dir).store.is_file() and ModelFiles(model_dir).model_json.is_file():
                row.update(measure(study_dir, model_dir, box))
                row["status"] = "ok" if all(row.get(lv, {}).get("status") == "ok" for lv in LEVELS) else "failed"
            else:
                row["status"] = "pending"
        except TonguepipeError as exc:
            log.warning("mesh validation: %s: %s", name, exc)
            row["status"] = f"failed: {exc}"
        rows.append(row)
        write_results(summarise(rows, box), out)  # after every mesh: watchable, and it survives a kill
        if after_mesh is not None:
            after_mesh(out)
    result = summarise(rows, box)
    write_results(result, out, plots=True)
    if after_mesh is not None:
        after_mesh(out)
    return result


def summarise(rows: list[dict], box: dict | None = None) -> dict:
    """Add the tolerance checks against the finest finished mesh and the selection (§4.8)."""
    done = [r for r in rows if r.get("status") == "ok"]
    result = {"format": "tonguepipe-meshval/1", "tolerances_mm": criteria.TOLERANCES,
              "tip_box_mm": box or criteria.TIP_BOX,
              "rows": rows, "selected": None, "finest": None}
    if len(done) < 2:
        return result
    nodes = np.array([r["nodes"] for r in done])
    finest = done[int(np.argmax(nodes))]
    ok_by_level = {}
    for level in LEVELS:
        ok_by_level[level] = _against_finest(done, range(len(done)), level, finest, "tip_u", "",
                                             criteria.TOLERANCES[level])
    result["muscles"] = _muscle_densities(done, nodes, finest)
    result["reference_point"] = _reference_point(done, nodes, finest)
    chosen = done[criteria.select_mesh(nodes, ok_by_level)]
    for r in rows:
        r["selected"] = r is chosen
    result["selected"] = {"folder": chosen["folder"], "mesh": chosen["mesh"], "nodes": chosen["nodes"],
                          "elements": chosen["elements"]}
    result["finest"] = {"folder": finest["folder"], "nodes": finest["nodes"]}
    return result


def _against_finest(done: list[dict], idx, level: str, finest: dict, field: str, prefix: str, tolerance):
    """Flags (len(idx),): is ``done[i][level][field]`` within ``tolerance`` of the finest mesh's? Each entry
    gets ``<prefix>within_tolerance`` and ``<field>_minus_finest``."""
    idx = list(idx)
    u = np.array([done[i][level][field] for i in idx])
    ref = np.array(finest[level][field])
    flags = criteria.within_tolerance(u, ref, tolerance)
    for i, f, d in zip(idx, flags, u - ref, strict=True):
        done[i][level][f"{prefix}within_tolerance"] = bool(f)
        done[i][level][f"{field}_minus_finest"] = [float(v) for v in d]
    return flags


def _reference_point(done: list[dict], nodes: np.ndarray, finest: dict) -> dict:
    """§4.8's tolerances applied to the displacement at the fixed material point
    (:data:`criteria.TIP_REFERENCE_MM`) instead of at each mesh's own front-most node: which meshes are within
    them of the finest and the coarsest from which on all are (a diagnostic beside the selection, which
    stays §4.8's rule). Meshes measured before the point was added are left out."""
    have = [i for i, r in enumerate(done) if all("reference_u" in r.get(lv, {}) for lv in LEVELS)]
    if len(have) < 2 or not all("reference_u" in finest.get(lv, {}) for lv in LEVELS):
        return {"point_mm": list(criteria.TIP_REFERENCE_MM), "coarsest_within": None, "meshes": len(have)}
    ok_by_level = {}
    for level in LEVELS:
        ok_by_level[level] = _against_finest(done, have, level, finest, "reference_u", "reference_",
                                             criteria.TOLERANCES[level])
    pick = criteria.select_mesh(nodes[have], ok_by_level)
    return {"point_mm": list(criteria.TIP_REFERENCE_MM), "coarsest_within": int(nodes[have][pick]),
            "meshes": len(have)}


def _muscle_densities(done: list[dict], nodes: np.ndarray, finest: dict) -> dict:
    """For each of :data:`MUSCLES`: every mesh's tip displacement against the finest mesh's, at SL's
    full-activation tolerance, and the coarsest mesh from which on every finer one is within it (the
    density that muscle needs; §4.8's rule, applied to it alone). Meshes without that run are left out."""
    out = {}
    for m in MUSCLES:
        have = [i for i, r in enumerate(done) if r.get(m, {}).get("status") == "ok"]
        if len(have) < 2 or finest.get(m, {}).get("status") != "ok":
            out[m] = {"needs_nodes": None, "meshes": len(have)}
            continue
        flags = _against_finest(done, have, m, finest, "tip_u", "", criteria.TOLERANCES["full"])
        pick = criteria.select_mesh(nodes[have], {m: flags})
        out[m] = {"needs_nodes": int(nodes[have][pick]), "meshes": len(have),
                  "finest_nodes": int(finest["nodes"])}
    return out


# ------------------------------------------------------------------------------------------ output


TABLE_COLUMNS = (
    "nodes", "elements", "SL volume mm3", "tip x", "tip y", "tip z",
    "full ux", "full uy", "full uz", "half ux", "half uy", "half uz",
    "full vm MPa", "half vm MPa", "box elements", "box mm3",
    "full J min*", "full J max*", "full dV %", "full vm peak* MPa", "within tol", "selected",
)


def table_rows(result: dict) -> list[list[str]]:
    """The rows of meshval.csv / meshval.md (finished meshes; others say their status)."""
    out = []
    for r in result["rows"]:
        if "nodes" not in r:
            out.append([f"{r['folder']}", r["status"]] + [""] * (len(TABLE_COLUMNS) - 2))
            continue
        full, half = r.get("full", {}), r.get("half", {})

        def u(entry, k):
            return f"{entry['tip_u'][k]:+.3f}" if "tip_u" in entry else entry.get("status", "")

        def g(entry, key, fmt):
            v = entry.get(key)
            return "" if v is None or (isinstance(v, float) and np.isnan(v)) else fmt.format(v)

        diag = full.get("diagnostics", {})
        tol = [entry.get("within_tolerance") for entry in (full, half)]
        out.append([
            f"{r['nodes']}", f"{r['elements']}", f"{r['sl_volume_mm3']:.1f}",
            *(f"{v:.3f}" for v in r["tip_xyz"]),
            u(full, 0), u(full, 1), u(full, 2), u(half, 0), u(half, 1), u(half, 2),
            g(full, "box_vm_mean", "{:.5f}"), g(half, "box_vm_mean", "{:.5f}"),
            f"{r['box_elements']}", f"{r['box_volume_mm3']:.2f}",
            g(diag, "j_min_free", "{:.4f}"), g(diag, "j_max_free", "{:.4f}"),
            "" if "volume_change" not in diag else f"{100 * diag['volume_change']:+.4f}",
            g(diag, "vm_peak", "{:.4f}"),
            "/".join("" if t is None else ("yes" if t else "no") for t in tol),
            "**yes**" if r.get("selected") else "",
        ])
    return out


def format_markdown(result: dict) -> str:
    lines = ["| " + " | ".join(TABLE_COLUMNS) + " |", "|" + "---|" * len(TABLE_COLUMNS)]
    lines += ["| " + " | ".join(row) + " |" for row in table_rows(result)]
    tol = criteria.TOLERANCES
    sel = result.get("selected")
    lines += [
        "",
        f"Tolerances (§4.8, of the finest mesh's front-most-node displacement): full {tol['full']} mm, "
        f"half {tol['half']} mm (x, y, z); 'within tol' is full/half. * over the elements that touch no "
        "fixed node (the clamps' own values are in meshval.json); dV: the whole mesh's volume change.",
        "Selected (the coarsest mesh from which on every finer mesh is within both): "
        + (f"{sel['nodes']} nodes ({sel['folder']})" if sel else "none yet (fewer than two meshes finished)"),
    ]
    lines += ["", *format_muscles_markdown(result), "", *format_reference_markdown(result)]
    return "\n".join(lines) + "\n"


def format_reference_markdown(result: dict) -> list[str]:
    """The third table: SL's displacement at the fixed material point of the tip on every mesh, against the
    finest mesh's at §4.8's tolerances (a diagnostic: the selection above uses each mesh's front-most node)."""
    ref = result.get("reference_point") or {}
    point = ref.get("point_mm", list(criteria.TIP_REFERENCE_MM))
    head = ["nodes", "outside mm", "full ux", "full uy", "full uz", "half ux", "half uy", "half uz", "within tol"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in result["rows"]:
        if "nodes" not in r or "reference_u" not in r.get("full", {}):
            continue
        cells = [f"{r['nodes']}", f"{r.get('reference_outside_mm', 0.0):.3f}"]
        for lv in LEVELS:
            cells += [f"{v:+.3f}" for v in r[lv]["reference_u"]] if "reference_u" in r.get(lv, {}) else ["", "", ""]
        flags = [r.get(lv, {}).get("reference_within_tolerance") for lv in LEVELS]
        cells.append("/".join("" if t is None else ("yes" if t else "no") for t in flags))
        lines.append("| " + " | ".join(cells) + " |")
    coarsest = ref.get("coarsest_within")
    lines += ["", f"SL's displacement at the fixed material point ({point[0]:g}, {point[1]:g}, {point[2]:g}) mm (the "
              "front-most node of the dissertation's selected mesh, Table 4.4), interpolated in the element holding "
              "it ('outside': how far it lies outside a mesh whose surface misses it); 'within tol' is full/half "
              "against the finest mesh. A diagnostic beside §4.8's rule, not the selection.",
              "Coarsest mesh from which on every finer one is within both at this point: "
              + (f"{coarsest} nodes" if coarsest else "not known yet")]
    return lines


def format_muscles_markdown(result: dict) -> list[str]:
    """The second table: IL and SG alone (tip displacement, within SL's full tolerance of the finest mesh),
    and each mesh's solver time and memory; then the density each muscle needs."""
    names = list(MUSCLES)
    head = ["nodes", *(f"{m} u{c}" for m in names for c in "xyz"), *(f"{m} within tol" for m in names),
            "solver s (all runs)", "peak RSS MB", "paths"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in result["rows"]:
        if "nodes" not in r:
            continue
        cells = [f"{r['nodes']}"]
        for m in names:
            e = r.get(m, {})
            cells += [f"{e['tip_u'][k]:+.3f}" for k in range(3)] if "tip_u" in e else [e.get("status", ""), "", ""]
        for m in names:
            t = r.get(m, {}).get("within_tolerance")
            cells.append("" if t is None else ("yes" if t else "no"))
        paths = sorted({e.get("solve_path") or "" for e in r.values() if isinstance(e, dict) and "tip_u" in e} - {""})
        cells += [f"{r.get('solver_wall_s', 0.0):.0f}",
                  "" if not r.get("peak_rss_mb") else f"{r['peak_rss_mb']:.0f}", "/".join(paths)]
        lines.append("| " + " | ".join(cells) + " |")
    lines.append("")
    lines.append("IL and SG alone at 0.35 MPa, against the finest mesh at SL's full-activation tolerance (not part of "
                 "the selection). Peak RSS: the solving worker's, at the end of its runs on that mesh (it only "
                 "grows over a worker's runs).")
    for m, d in (result.get("muscles") or {}).items():
        need = d.get("needs_nodes")
        lines.append(f"{m} needs: " + (f"{need} nodes (from there on every finer mesh is within tolerance)"
                                       if need else f"not known yet ({d.get('meshes', 0)} meshes with its run)"))
    return lines


def format_csv(result: dict) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(TABLE_COLUMNS)
    w.writerows([[c.replace("*", "") for c in row] for row in table_rows(result)])
    return buf.getvalue()


def write_results(result: dict, out: Path, *, plots: bool = False) -> None:
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out / RESULT_FILE, json.dumps(result, indent=1) + "\n")
    atomic_write_text(out / "meshval.csv", format_csv(result))
    atomic_write_text(out / "meshval.md", format_markdown(result))
    if plots and sum(r.get("status") == "ok" for r in result["rows"]) >= 1:
        from .plots import plot_mesh_validation

        plot_mesh_validation(result, out)


def read_result(folder: str | os.PathLike) -> dict:
    """meshval.json of a validation folder; ValidationError if there is none."""
    p = Path(folder) / RESULT_FILE
    try:
        return json.loads(p.read_text())
    except FileNotFoundError:
        raise ValidationError(f"{p}: no mesh validation here (run `tonguepipe validate mesh` first)") from None
    except (OSError, json.JSONDecodeError) as exc:
        raise ValidationError(f"{p}: unreadable mesh validation result ({exc})") from None


def selected_mesh(folder: str | os.PathLike) -> Path:
    """The mesh folder the validation selected (§4.8). ValidationError if it has not selected one yet."""
    result = read_result(folder)
    sel = result.get("selected")
    if not sel:
        raise ValidationError(f"{folder}: the mesh validation has not selected a mesh yet (fewer than two "
                              "meshes finished)")
    return Path(sel["mesh"])
