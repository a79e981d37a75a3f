"""The laminae-count check of §4.6: how many transversus/verticalis laminae a mesh can carry.

The dissertation tried N = 20, 100 and 200 laminae (Takemoto counts about 200) and found that "at
practical mesh densities … it was possible to specify only 100". For each mesh and N, AssignProperties
cuts the TV region into N laminae along its centre line (§4.6, docs/design/pipeline.md §2 step 3); this check reports the lamina
thickness against the mesh's element size, how many laminae actually receive elements, how many
elements the thinnest-populated ones get, and whether transversus and verticalis still split the region
about evenly. A lamina is *populated* when it holds at least ``MIN_ELEMENTS`` elements. A mesh *carries* N
laminae when every lamina is populated and a lamina is at least ``MIN_THICKNESS_OVER_EDGE`` of the mean
element edge thick: thinner laminae still receive elements (each element takes the lamina of its centre),
but the TV/VR pattern is then set by where the centres happen to fall, not by the laminae. The ratio 0.5
is our choice where the dissertation judged by eye; it reproduces its finding on the phantom's 46k-node
mesh (mean edge 1.51 mm): N = 100 (0.80 mm laminae, ratio 0.53) is carried, N = 200 (0.40 mm, 0.27) is
not. No solve is needed.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from tonguepipe.atomic import atomic_write_text

DEFAULT_COUNTS = (20, 100, 200)
MIN_ELEMENTS = 2  # elements a lamina needs to count as populated
MIN_THICKNESS_OVER_EDGE = 0.5  # lamina thickness / mean element edge below which the laminae alias


def lamina_stats(assignment, mesh, n_laminae: int) -> dict:
    """The numbers of one (mesh, N) pair from an Assignment made with ``n_laminae``."""
    from tonguepipe.assign import TISSUES

    tv, vr = TISSUES.index("TV"), TISSUES.index("VR")
    lam = assignment.tv_lamina
    in_tv = lam >= 0
    counts = np.bincount(lam[in_tv], minlength=n_laminae)[:n_laminae]
    line = assignment.centre_line
    thickness = (line.s1 - line.s0) / n_laminae
    p = mesh.points[mesh.tets]
    edges = np.concatenate([np.linalg.norm(p[:, a] - p[:, b], axis=1) for a, b in
                            ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3))])
    h = float(edges.mean())
    vol = assignment.volume
    v_tv, v_vr = float(vol[assignment.tissue == tv].sum()), float(vol[assignment.tissue == vr].sum())
    populated = int((counts >= MIN_ELEMENTS).sum())
    return {
        "nodes": int(mesh.n_nodes),
        "laminae": int(n_laminae),
        "lamina_thickness_mm": float(thickness),
        "mean_edge_mm": h,
        "thickness_over_edge": float(thickness / h),
        "laminae_with_elements": int((counts > 0).sum()),
        "laminae_populated": populated,
        "min_elements": int(counts.min()),
        "median_elements": float(np.median(counts)),
        "tv_vr_volume_ratio": v_tv / v_vr if v_vr else float("nan"),
        "carries": populated == n_laminae and thickness / h >= MIN_THICKNESS_OVER_EDGE,
    }


def check_laminae(meshes: Sequence[str | os.PathLike], anatomy_dir: str | os.PathLike,
                  counts: Sequence[int] = DEFAULT_COUNTS, say=None) -> list[dict]:
    """Rows of :func:`lamina_stats` for every mesh × N (assigned with the symmetric scheme)."""
    from tonguepipe.assign import assign_properties, load_scheme, upstream

    say = say or (lambda _m: None)
    anatomy = upstream.read_anatomy(anatomy_dir)
    scheme = load_scheme("symmetric")
    rows = []
    for m in meshes:
        mesh = upstream.read_mesh(m)
        for n in counts:
            a = assign_properties(anatomy, mesh, scheme, n_laminae=int(n))
            row = {"mesh": str(m), **lamina_stats(a, mesh, int(n))}
            rows.append(row)
            say(format_row(row))
    return rows


HEADER = ("| mesh nodes | N | lamina mm | mean edge mm | thickness/edge | with elements | populated (≥ "
          f"{MIN_ELEMENTS}) | min / median elements | TV:VR volume | carries N (thickness/edge ≥ "
          f"{MIN_THICKNESS_OVER_EDGE}) |")


def format_row(r: dict) -> str:
    return (f"| {r['nodes']} | {r['laminae']} | {r['lamina_thickness_mm']:.2f} | {r['mean_edge_mm']:.2f} | "
            f"{r['thickness_over_edge']:.2f} | {r['laminae_with_elements']} | {r['laminae_populated']} | "
            f"{r['min_elements']} / {r['median_elements']:.0f} | {r['tv_vr_volume_ratio']:.2f} | "
            f"{'yes' if r['carries'] else 'no'} |")


def format_markdown(rows: list[dict]) -> str:
    lines = [HEADER, "|" + "---|" * 10] + [format_row(r) for r in rows]
    return "\n".join(lines) + "\n"


def write_laminae(rows: list[dict], out: str | os.PathLike) -> Path:
    import json

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out / "laminae.json", json.dumps(rows, indent=1) + "\n")
    atomic_write_text(out / "laminae.md", format_markdown(rows))
    return out / "laminae.md"
