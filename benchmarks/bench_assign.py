"""Benchmark: AssignProperties + shared-model writing, and run-deck size.

1. The phantom's 46k-node mesh (runs/mesh_46k, anatomy runs/phantom) when it is there: wall time of reading,
   assign, writing the model folder, one run deck, and the deck's size.
2. A synthetic 245k-element structured mesh in the hand-built block volume: wall time of writing the
   shared model (model.feb + fragments), the < 10 s target of issue 4.

Prints the results and writes them to benchmarks/results/assign.txt.
Run: .venv/bin/python benchmarks/bench_assign.py
"""

from __future__ import annotations

import platform
import shutil
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results" / "assign.txt"


def timed(label, fn, lines):
    t0 = time.perf_counter()
    out = fn()
    dt = time.perf_counter() - t0
    lines.append(f"{label:58s} {dt:8.2f} s")
    print(lines[-1], flush=True)
    return out


def bench_phantom(lines, tmp: Path) -> None:
    from tonguepipe.assign import assign_properties, load_scheme, upstream
    from tonguepipe.deck.model_dir import mesh_hash, write_model_dir
    from tonguepipe.deck.run import write_run_deck
    from tonguepipe.deck.validate import check_deck

    mesh_dir, anat_dir = ROOT / "runs" / "mesh_46k", ROOT / "runs" / "phantom"
    if not (mesh_dir / "mesh_node.ascii").is_file() or not anat_dir.is_dir():
        lines.append(f"phantom 46k mesh: skipped ({mesh_dir} or {anat_dir} missing)")
        print(lines[-1])
        return
    anatomy = timed("read anatomy (runs/phantom)", lambda: upstream.read_anatomy(anat_dir), lines)
    mesh = timed("read mesh (runs/mesh_46k)", lambda: upstream.read_mesh(mesh_dir), lines)
    lines.append(f"mesh: {mesh.n_nodes} nodes, {mesh.n_el} elements")
    for scheme in ("symmetric", "antisymmetric"):
        a = timed(f"assign_properties, scheme {scheme}", lambda s=scheme: assign_properties(anatomy, mesh, load_scheme(s)), lines)
        nf, ef = upstream.mesh_files(mesh_dir)
        h = mesh_hash(nf, ef, mesh)
        timed(f"write model folder (model.feb + fragments), {scheme}",
              lambda a=a, s=scheme, h=h: write_model_dir(a, mesh, tmp / s, base="mesh", mesh_hash_hex=h), lines)
        deck = timed(f"write one run deck, {scheme}",
                     lambda s=scheme: write_run_deck(tmp / s, {"SL_L" if "anti" in s else "SL": 0.35}, tmp / s / "run1"), lines)
        size_mb = (tmp / scheme / "model.feb").stat().st_size / 1e6
        lines.append(f"run deck size, {scheme}: {deck.stat().st_size} bytes; model.feb {size_mb:.1f} MB")
        print(lines[-1])
        timed(f"check_deck (parse back + structure), {scheme}", lambda d=deck: check_deck(d), lines)
    counts = a.tissue_counts()
    lines.append("tissue elements (antisymmetric run): " + ", ".join(f"{k} {v}" for k, v in counts.items()))
    lines.append(f"neighbour fallback: {int((a.how == 1).sum())} (26-neighbour), {int((a.how == 2).sum())} (wider)")
    lines.append("fixed nodes per site: " + ", ".join(f"{k} {v.size}" for k, v in a.nodes.per_site.items()))


def bench_synthetic(lines, tmp: Path) -> None:
    sys.path.insert(0, str(ROOT / "tests"))     # the hand-built block volume is a test fixture
    from block_model import block_anatomy, box_mesh

    from tonguepipe.assign import assign_properties, load_scheme
    from tonguepipe.deck.model_dir import write_model_dir
    from tonguepipe.deck.run import write_run_deck

    anatomy = block_anatomy()
    mesh = box_mesh(n=(40, 60, 17))
    lines.append(f"synthetic block mesh: {mesh.n_nodes} nodes, {mesh.n_el} elements")
    a = timed("assign_properties (synthetic 245k, symmetric)", lambda: assign_properties(anatomy, mesh, load_scheme("symmetric")), lines)
    timed("write model folder (synthetic 245k): model.feb + fragments + json", lambda: write_model_dir(a, mesh, tmp / "syn", base="syn", mesh_hash_hex="0" * 64), lines)
    lines.append(f"model.feb size (synthetic 245k): {(tmp / 'syn' / 'model.feb').stat().st_size / 1e6:.1f} MB")
    deck = timed("write one run deck (synthetic)", lambda: write_run_deck(tmp / "syn", {"SL": 0.35}, tmp / "syn" / "run1"), lines)
    lines.append(f"run deck size (synthetic, symmetric): {deck.stat().st_size} bytes")
    print(lines[-1])
    from tonguepipe.deck.validate import check_deck

    problems = timed("check_deck on the 245k deck (lxml parse back + structure)", lambda: check_deck(deck), lines)
    lines.append(f"check_deck problems: {len(problems)}")


def main() -> None:
    lines = [f"bench_assign on {platform.node()} ({platform.processor() or platform.machine()}), python {platform.python_version()}",
             f"date: {time.strftime('%Y-%m-%d %H:%M:%S', time.gmtime())} UTC"]
    tmp = Path(tempfile.mkdtemp(prefix="bench_assign_"))
    try:
        bench_phantom(lines, tmp)
        bench_synthetic(lines, tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text("\n".join(lines) + "\n")
    print(f"wrote {RESULTS}")


if __name__ == "__main__":
    main()
