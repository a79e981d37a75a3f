"""Write the small law decks of this folder (``<case>/deck.feb``): a 2×2×2 hex8 block, bottom face fixed,
one material under test, FEBio's log of each carried beside it (see README.md). Deterministic: same bytes
every run. ``python tests/data/febio/muscle-visco/make_decks.py`` rewrites the decks; with ``--febio PATH/febio4``
it also runs FEBio on each, and on the pipeline's decks kept here (``deck.feb.gz``, see README.md) (``OMP_NUM_THREADS=1 febio4 -i deck.feb -o febio.log -silent``) and keeps its log
(gzip -9, no name or time in the header) and its counters (``summary.json``)."""

from __future__ import annotations

import argparse
import gzip
import json
import os
import re
import subprocess
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent

MUSCLE = """\t\t<material id="1" name="muscle" type="muscle material">
\t\t\t<g1>0.04</g1>
\t\t\t<g2>0.05</g2>
\t\t\t<g3>0.06</g3>
\t\t\t<p1>{p1}</p1>
\t\t\t<p2>6</p2>
\t\t\t<Lofl>1.05</Lofl>
\t\t\t<smax>0.3</smax>
\t\t\t<lam_max>1.2</lam_max>
\t\t\t<activation lc="2">1</activation>
\t\t\t<k>5</k>
\t\t\t<fiber type="vector">{fiber}</fiber>
\t\t</material>
"""

UNCOUPLED_VISCO = """\t\t<material id="1" name="visco" type="uncoupled viscoelastic">
\t\t\t<k>4</k>
\t\t\t<g1>0.6</g1>
\t\t\t<t1>0.2</t1>
\t\t\t<g2>0.3</g2>
\t\t\t<t2>2</t2>
\t\t\t<elastic type="Mooney-Rivlin">
\t\t\t\t<c1>0.4</c1>
\t\t\t\t<c2>0.1</c2>
\t\t\t\t<k>6</k>
\t\t\t</elastic>
\t\t</material>
"""

RVE = """\t\t<material id="1" name="rve" type="reactive viscoelastic">
\t\t\t<kinetics>1</kinetics>
\t\t\t<trigger>0</trigger>
\t\t\t<elastic type="neo-Hookean">
\t\t\t\t<E>1</E>
\t\t\t\t<v>0.3</v>
\t\t\t</elastic>
\t\t\t<bond type="neo-Hookean">
\t\t\t\t<E>2</E>
\t\t\t\t<v>0.3</v>
\t\t\t</bond>
\t\t\t<relaxation type="{kind}">
{params}\t\t\t</relaxation>
\t\t</material>
"""


def rve(kind: str, **params) -> str:
    """A reactive viscoelastic material with relaxation ``kind``; a str value is a math function of K2."""
    rows = []
    for k, v in params.items():
        if isinstance(v, str):
            rows.append(f'\t\t\t\t<{k} type="math">\n\t\t\t\t\t<math>{v}</math>\n\t\t\t\t</{k}>\n')
        else:
            rows.append(f"\t\t\t\t<{k}>{v:g}</{k}>\n")
    return RVE.format(kind=kind, params="".join(rows))


RAMP = ((0, 0), (1, 1))
RAMP_HOLD = ((0, 0), (0.4, 1), (1, 1))

#: case -> (material block, top-face z displacement (None: top free), steps, points of load curve 1)
CASES = {
    "muscle_pull": (MUSCLE.format(p1="0.02", fiber="0.3,0.2,1"), 0.3, 10, RAMP),
    "muscle_contract": (MUSCLE.format(p1="0", fiber="1,0.2,0.6"), None, 10, RAMP),
    # the top pulled to 0.25 by t = 0.4, then held: the stress relaxes; k = 4 + the base's 6 (FEBio's Init)
    "uncoupled_viscoelastic": (UNCOUPLED_VISCO, 0.25, 20, RAMP_HOLD),
    # the relaxation functions of reactive viscoelasticity, each pulled 0.25 by t = 0.4 and held
    **{f"relaxation_{name}": (rve(f"relaxation-{name}", **prm), 0.25, 20, RAMP_HOLD) for name, prm in (
        ("exp-dist-user", {"tau": "0.1+2*K2"}),
        ("Park", {"tau": 0.2, "beta": 0.7}),
        ("Park-distortion", {"tau0": 0.1, "tau1": 0.5, "beta0": 0.6, "beta1": 0.4, "alpha": 1.5}),
        ("Park-dist-user", {"tau": "0.1+0.5*K2", "beta": "0.6+K2"}),
        ("power-distortion", {"tau0": 0.1, "tau1": 0.5, "beta0": 0.6, "beta1": 0.4, "alpha": 1.5}),
        ("power-dist-user", {"tau": "0.1+0.5*K2", "beta": "0.6+K2"}),
        ("Prony", {"g1": 0.5, "t1": 0.05, "g2": 0.3, "t2": 0.5, "g3": 0.2, "t3": 5}),
        ("Malkin", {"tau1": 0.05, "tau2": 2, "beta": 1.5}),
        ("Malkin-distortion", {"t1c0": 0.05, "t1c1": 0.1, "t1s0": 0.2, "t2c0": 1, "t2c1": 2, "t2s0": 0.3,
                               "beta": 1.4}))},
}


def block(n: int = 2):
    """Nodes (id, x, y, z) and hex8 elements (id, 8 node ids) of an n×n×n block of the unit cube, the
    nodes nudged off the grid (a fixed pattern) so no element is a perfect cube."""
    nodes, idx = [], {}
    for k in range(n + 1):
        for j in range(n + 1):
            for i in range(n + 1):
                x, y, z = i / n, j / n, k / n
                if 0 < i < n or 0 < j < n:
                    x += 0.03 * ((i * 7 + j * 3 + k * 5) % 3 - 1)
                    y += 0.02 * ((i * 5 + j * 11 + k * 2) % 3 - 1)
                idx[i, j, k] = len(nodes) + 1
                nodes.append((len(nodes) + 1, x, y, z))
    elems = []
    for k in range(n):
        for j in range(n):
            for i in range(n):
                c = [idx[i, j, k], idx[i + 1, j, k], idx[i + 1, j + 1, k], idx[i, j + 1, k]]
                t = [idx[i, j, k + 1], idx[i + 1, j, k + 1], idx[i + 1, j + 1, k + 1], idx[i, j + 1, k + 1]]
                elems.append((len(elems) + 1, c + t))
    bottom = [idx[i, j, 0] for j in range(n + 1) for i in range(n + 1)]
    top = [idx[i, j, n] for j in range(n + 1) for i in range(n + 1)]
    return nodes, elems, bottom, top


def deck(material: str, pull: float | None, steps: int, curve1=RAMP) -> str:
    nodes, elems, bottom, top = block()
    out = ['<?xml version="1.0" encoding="ISO-8859-1"?>\n', '<febio_spec version="4.0">\n',
           "\t<!-- tonguepipe law deck (tests/data/febio/muscle-visco/make_decks.py) -->\n", '\t<Module type="solid"/>\n',
           "\t<Control>\n\t\t<analysis>STATIC</analysis>\n", f"\t\t<time_steps>{steps}</time_steps>\n",
           f"\t\t<step_size>{1.0 / steps:g}</step_size>\n",
           "\t\t<solver type=\"solid\">\n\t\t\t<max_refs>15</max_refs>\n\t\t\t<dtol>0.001</dtol>\n"
           "\t\t\t<etol>0.01</etol>\n\t\t\t<rtol>0</rtol>\n\t\t\t<qn_method type=\"BFGS\">\n"
           "\t\t\t\t<max_ups>10</max_ups>\n\t\t\t</qn_method>\n\t\t</solver>\n\t</Control>\n",
           "\t<Material>\n", material, "\t</Material>\n", "\t<Mesh>\n\t\t<Nodes name=\"block\">\n"]
    out += [f'\t\t\t<node id="{i}">{x:.6g},{y:.6g},{z:.6g}</node>\n' for i, x, y, z in nodes]
    out.append('\t\t</Nodes>\n\t\t<Elements type="hex8" name="Part1">\n')
    out += [f'\t\t\t<elem id="{i}">{",".join(map(str, c))}</elem>\n' for i, c in elems]
    out.append("\t\t</Elements>\n")
    out.append(f'\t\t<NodeSet name="bottom">{",".join(map(str, bottom))}</NodeSet>\n')
    out.append(f'\t\t<NodeSet name="top">{",".join(map(str, top))}</NodeSet>\n')
    mat = material.split('name="', 1)[1].split('"', 1)[0]
    out.append(f'\t</Mesh>\n\t<MeshDomains>\n\t\t<SolidDomain name="Part1" mat="{mat}"/>\n\t</MeshDomains>\n')
    out.append('\t<Boundary>\n\t\t<bc name="fixed" type="zero displacement" node_set="bottom">\n'
               "\t\t\t<x_dof>1</x_dof>\n\t\t\t<y_dof>1</y_dof>\n\t\t\t<z_dof>1</z_dof>\n\t\t</bc>\n")
    if pull is not None:
        out.append('\t\t<bc name="pull" type="prescribed displacement" node_set="top">\n\t\t\t<dof>z</dof>\n'
                   f'\t\t\t<value lc="1">{pull:g}</value>\n\t\t\t<relative>0</relative>\n\t\t</bc>\n')
    out.append("\t</Boundary>\n\t<LoadData>\n")
    for lc, pts in ((1, curve1), (2, RAMP)):
        out.append(f'\t\t<load_controller id="{lc}" type="loadcurve">\n\t\t\t<interpolate>LINEAR</interpolate>\n'
                   "\t\t\t<points>\n" + "".join(f"\t\t\t\t<pt>{t:g},{v:g}</pt>\n" for t, v in pts)
                   + "\t\t\t</points>\n\t\t</load_controller>\n")
    out.append("\t</LoadData>\n\t<Output>\n\t\t<logfile>\n\t\t\t<node_data data=\"ux;uy;uz\"/>\n"
               "\t\t\t<element_data data=\"sx;sy;sz;sxy;syz;sxz\"/>\n\t\t</logfile>\n\t</Output>\n</febio_spec>\n")
    return "".join(out)


COUNTERS = {"time_steps": "Number of time steps completed", "equilibrium_iterations": "Total number of equilibrium iterations",
            "rhs_evaluations": "Total number of right hand evaluations",
            "stiffness_reformations": "Total number of stiffness reformations"}


def run_febio(febio: str, folder: Path) -> None:
    """FEBio's log (febio.log.gz) and counters (summary.json) of ``folder/deck.feb``."""
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        plain = folder / "deck.feb"
        (work / "deck.feb").write_bytes(plain.read_bytes() if plain.is_file()
                                        else gzip.decompress((folder / "deck.feb.gz").read_bytes()))
        proc = subprocess.run([febio, "-i", "deck.feb", "-o", "febio.log", "-p", "febio.xplt", "-silent"], cwd=work,
                              env={**os.environ, "OMP_NUM_THREADS": "1"}, capture_output=True, text=True)
        text = (work / "febio.log").read_text()
    version = re.search(r"version (\S+)", text).group(1)
    summary = {"febio": version, "exit_code": proc.returncode,
               "normal_termination": "N O R M A L   T E R M I N A T I O N" in text}
    for key, label in COUNTERS.items():
        summary[key] = int(re.search(re.escape(label) + r" \.+ : (\d+)", text).group(1))
    with open(folder / "febio.log.gz", "wb") as raw, gzip.GzipFile(fileobj=raw, mode="wb", compresslevel=9,
                                                                   filename="", mtime=0) as gz:
        gz.write(text.encode())
    (folder / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--febio", help="FEBio 4.11's febio4: also run it and keep its log and counters")
    args = ap.parse_args()
    for case, (material, pull, steps, curve1) in CASES.items():
        (HERE / case).mkdir(exist_ok=True)
        (HERE / case / "deck.feb").write_text(deck(material, pull, steps, curve1))
        if args.febio:
            run_febio(args.febio, HERE / case)
    if args.febio:
        for folder in sorted(p.parent for p in HERE.glob("*/deck.feb.gz")):
            run_febio(args.febio, folder)


if __name__ == "__main__":
    main()
