"""Mesh folders and the mesh series (§4.8, Table 4.3).

A mesh folder (docs/INTERFACES.md §2) holds ``mesh_node.ascii``, ``mesh_element.ascii`` (App. A.2),
``mesh.vtu`` (with per-element ``min_dihedral_deg`` and ``radius_ratio`` for ParaView) and ``mesh.json``:
the quality report, the build options and info (sizes tried, times), the source anatomy and the
sha256 of the node + element files. :func:`build_series` builds one folder per target node count
(``<out>/n0046000/``) and a summary table ``summary.csv`` / ``summary.md``.
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import logging
import os
import resource
import sys
import time
from dataclasses import asdict
from pathlib import Path

from tonguepipe.errors import MeshError, TonguepipeError
from tonguepipe.mesh import quality
from tonguepipe.mesh.build import BuildOptions, BuildResult, build
from tonguepipe.mesh.io import (
    FOLDER_BASE,
    element_path,
    node_path,
    write_ascii,
    write_meshio,
    write_text_atomic,
)
from tonguepipe.model import Anatomy

log = logging.getLogger(__name__)

SUMMARY_COLUMNS = (
    "target_nodes",
    "nodes",
    "elements",
    "node_error_pct",
    "edge_length_mm",
    "min_dihedral_deg",
    "p1_min_dihedral_deg",
    "max_dihedral_deg",
    "min_radius_ratio",
    "median_radius_ratio",
    "max_normal_angle_deg",
    "sharp_edge_pct",
    "volume_error_pct",
    "time_s",
    "peak_rss_mb",
    "status",
    "folder",
)


def peak_rss_mb() -> float:
    """This process's peak resident memory so far, MiB (Linux reports kB, macOS bytes)."""
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return peak / (1024.0 * 1024.0) if sys.platform == "darwin" else peak / 1024.0


def files_hash(base: str | os.PathLike) -> str:
    """sha256 over the bytes of ``<base>_node.ascii`` then ``<base>_element.ascii``."""
    h = hashlib.sha256()
    for path in (node_path(base), element_path(base)):
        with open(path, "rb") as f:
            for chunk in iter(lambda: f.read(1 << 20), b""):
                h.update(chunk)
    return h.hexdigest()


def write_folder(result: BuildResult, out: str | os.PathLike, *, source: dict | None = None) -> Path:
    """Write a built mesh as a mesh folder; returns the folder."""
    import numpy as np

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    base = out / FOLDER_BASE
    write_ascii(result.mesh, base)
    mesh = result.mesh
    dih = quality.dihedral_angles(mesh.points, mesh.tets).min(axis=1)
    rr = quality.radius_ratios(mesh.points, mesh.tets)
    write_meshio(
        mesh,
        out / f"{FOLDER_BASE}.vtu",
        cell_data={"min_dihedral_deg": dih.astype(np.float32), "radius_ratio": rr.astype(np.float32)},
    )
    doc = {
        "format": "tonguepipe-mesh/1",
        "nodes": mesh.n_nodes,
        "elements": mesh.n_el,
        "mesh_hash": files_hash(base),
        "files": {
            "nodes": node_path(base).name,
            "elements": element_path(base).name,
            "vtu": f"{FOLDER_BASE}.vtu",
        },
        "source": source or {},
        "options": asdict(result.options),
        "info": result.info,
        "report": result.report,
    }
    write_text_atomic(out / "mesh.json", json.dumps(doc, indent=2, default=str) + "\n")
    return out


def load_anatomy(anatomy_dir: str | os.PathLike) -> tuple[Anatomy, dict]:
    """Read an anatomy folder; returns (anatomy, source description for mesh.json)."""
    from tonguepipe.anatomy.formats import read_anatomy

    anatomy = read_anatomy(anatomy_dir)
    source = {"anatomy": str(Path(anatomy_dir).resolve()), "anatomy_meta": anatomy.meta}
    return anatomy, source


def read_folder_json(mesh_arg: str | os.PathLike) -> dict | None:
    """The ``mesh.json`` next to a mesh folder / base path, or None."""
    p = Path(mesh_arg)
    candidates = [p / "mesh.json"] if p.is_dir() else [p.parent / "mesh.json"]
    for c in candidates:
        if c.is_file():
            try:
                return json.loads(c.read_text())
            except (OSError, json.JSONDecodeError) as exc:
                raise MeshError(f"{c}: unreadable mesh.json ({exc})") from None
    return None


def summary_row(target: int | None, result: BuildResult | None, folder: Path, seconds: float, status: str):
    """One row of the series table."""
    row = dict.fromkeys(SUMMARY_COLUMNS, "")
    row.update(target_nodes=target if target is not None else "", time_s=round(seconds, 2), status=status)
    row["folder"] = folder.name
    row["peak_rss_mb"] = round(peak_rss_mb(), 1)
    if result is not None:
        rep = result.report
        row.update(
            nodes=rep["nodes"],
            elements=rep["elements"],
            node_error_pct=round(100 * (rep["nodes"] / target - 1), 2) if target else "",
            edge_length_mm=round(result.info["edge_length_mm"], 4),
            min_dihedral_deg=round(rep["min_dihedral_deg"], 2),
            p1_min_dihedral_deg=round(rep["p1_min_dihedral_deg"], 2),
            max_dihedral_deg=round(rep["max_dihedral_deg"], 2),
            min_radius_ratio=round(rep["min_radius_ratio"], 3),
            median_radius_ratio=round(rep["median_radius_ratio"], 3),
            max_normal_angle_deg=round(rep["max_normal_angle_deg"], 1),
            sharp_edge_pct=round(100 * rep["sharp_edge_fraction"], 3),
            volume_error_pct=round(100 * rep.get("volume_error", float("nan")), 3),
        )
    return row


def format_csv(rows: list[dict]) -> str:
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=SUMMARY_COLUMNS, lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    return buf.getvalue()


def format_markdown(rows: list[dict]) -> str:
    head = "| " + " | ".join(SUMMARY_COLUMNS) + " |\n|" + "---|" * len(SUMMARY_COLUMNS) + "\n"
    body = "".join("| " + " | ".join(str(r[c]) for c in SUMMARY_COLUMNS) + " |\n" for r in rows)
    return head + body


def build_series(
    anatomy_dir: str | os.PathLike,
    targets: list[int],
    out: str | os.PathLike,
    *,
    seed: int = 1,
    threads: int = 1,
    progress=None,
) -> list[dict]:
    """Build one mesh folder per target node count under ``out`` and write summary.csv / summary.md.

    A failed mesh becomes a row with status ``failed: <reason>`` (the others still run); returns the rows.
    ``progress(row)`` is called after each mesh if given.
    """
    if not targets:
        raise MeshError("mesh series: no node targets given")
    anatomy, source = load_anatomy(anatomy_dir)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    rows: list[dict] = []
    for target in targets:
        folder = out / f"n{target:07d}"
        t0 = time.perf_counter()
        try:
            result = build(anatomy, BuildOptions(target_nodes=target, seed=seed, threads=threads))
            write_folder(result, folder, source=source)
            row = summary_row(target, result, folder, time.perf_counter() - t0, "ok")
        except TonguepipeError as exc:
            log.warning("mesh series: %d nodes failed: %s", target, exc)
            row = summary_row(target, None, folder, time.perf_counter() - t0, f"failed: {exc}")
        rows.append(row)
        # Rewrite the tables after every mesh so a long series can be watched (and survives a kill).
        write_text_atomic(out / "summary.csv", format_csv(rows))
        write_text_atomic(out / "summary.md", format_markdown(rows))
        if progress is not None:
            progress(row)
    return rows
