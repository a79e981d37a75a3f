"""Writes the two small decks whose FEBio-written .xplt files the plot-file tests compare with.

    python tests/data/xplt/make_decks.py            # block_tet.feb, block_hex.feb here
    OMP_NUM_THREADS=1 febio4 -i block_tet.feb -p block_tet.xplt -silent   # (and block_hex)

block_tet: 96 tet4 in two domains (an active trans-iso "muscle" with per-element fibres, a Mooney-Rivlin
"mucosa"), a node set, an element set, a surface, the auto time stepper and plot_stride 2 (so FEBio adds the
final state with status 2); plot variables displacement, stress, relative volume.
block_hex: 16 hex8 (three-field) in one domain, two steps (a prescribed pull, then PLOT_FINAL), the
default plot variables (an empty <plotfile>) and zlib compression of the states.
block_tet_strain, block_hex_strain: the same with the strain and fibre variables (issue 27 item 5).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

HERE = Path(__file__).parent
NX, NY, NZ = 4, 2, 2
H = 5.0
# Kuhn split of the unit cube (corner indices 0..7 as bits x, y, z) into 6 positive tets
KUHN = [(0, 1, 3, 7), (0, 3, 2, 7), (0, 2, 6, 7), (0, 6, 4, 7), (0, 4, 5, 7), (0, 5, 1, 7)]
HEX = (0, 1, 3, 2, 4, 5, 7, 6)   # FEBio's hex8 order from the corner bits


def grid():
    ids = np.arange((NX + 1) * (NY + 1) * (NZ + 1)).reshape(NZ + 1, NY + 1, NX + 1) + 1
    xyz = {int(ids[k, j, i]): (i * H, j * H, k * H)
           for k in range(NZ + 1) for j in range(NY + 1) for i in range(NX + 1)}
    cells = []
    for k in range(NZ):
        for j in range(NY):
            for i in range(NX):
                corner = [int(ids[k + (b >> 2 & 1), j + (b >> 1 & 1), i + (b & 1)]) for b in range(8)]
                cells.append((i, corner))
    return ids, xyz, cells


def nodes_xml(xyz):
    rows = "\n".join(f'\t\t\t<node id="{n}">{x:g},{y:g},{z:g}</node>' for n, (x, y, z) in xyz.items())
    return f'\t\t<Nodes name="all">\n{rows}\n\t\t</Nodes>\n'


def elements_xml(name, etype, elems, first_id):
    rows = "\n".join(f'\t\t\t<elem id="{first_id + i}">{",".join(map(str, e))}</elem>'
                     for i, e in enumerate(elems))
    return f'\t\t<Elements type="{etype}" name="{name}">\n{rows}\n\t\t</Elements>\n'


CONTROL = """\t\t<analysis>STATIC</analysis>
\t\t<time_steps>{steps}</time_steps>
\t\t<step_size>{dt}</step_size>
\t\t<plot_level>{plot}</plot_level>
\t\t<plot_stride>{stride}</plot_stride>
\t\t<output_level>OUTPUT_MAJOR_ITRS</output_level>
{stepper}\t\t<solver type="solid">
\t\t\t<dtol>0.001</dtol>
\t\t\t<etol>0.01</etol>
\t\t\t<rtol>0</rtol>
\t\t\t<lstol>0.9</lstol>
\t\t\t<max_refs>15</max_refs>
\t\t\t<qn_method type="BFGS">
\t\t\t\t<max_ups>10</max_ups>
\t\t\t</qn_method>
\t\t</solver>
"""
STEPPER = """\t\t<time_stepper type="default">
\t\t\t<max_retries>5</max_retries>
\t\t\t<opt_iter>10</opt_iter>
\t\t\t<dtmin>0.01</dtmin>
\t\t\t<dtmax>0.2</dtmax>
\t\t</time_stepper>
"""


def block_tet() -> str:
    ids, xyz, cells = grid()
    muscle, mucosa = [], []
    for i, c in cells:
        (muscle if i < NX // 2 else mucosa).extend([c[a] for a in t] for t in KUHN)
    fixed = sorted(int(n) for n in ids[:, :, 0].ravel())
    top = []
    for j in range(NY):
        for i in range(NX):
            a, b, c, d = (int(ids[NZ, j, i]), int(ids[NZ, j, i + 1]), int(ids[NZ, j + 1, i + 1]),
                          int(ids[NZ, j + 1, i]))
            top += [(a, b, c), (a, c, d)]
    n_mus = len(muscle)
    fibres = "\n".join(f'\t\t\t<e lid="{i + 1}">{np.cos(0.1 * i):.6f},{np.sin(0.1 * i):.6f},0.1</e>'
                       for i in range(n_mus))
    facets = "\n".join(f'\t\t\t<tri3 id="{i + 1}">{a},{b},{c}</tri3>' for i, (a, b, c) in enumerate(top))
    return f"""<?xml version="1.0" encoding="ISO-8859-1"?>
<febio_spec version="4.0">
\t<!-- tests/data/xplt/make_decks.py: block_tet -->
\t<Module type="solid"/>
\t<Control>
{CONTROL.format(steps=5, dt=0.2, plot="PLOT_MAJOR_ITRS", stride=2, stepper=STEPPER)}\t</Control>
\t<Material>
\t\t<material id="1" name="muscle" type="trans iso Mooney-Rivlin">
\t\t\t<c1>0.03</c1>
\t\t\t<c2>0.01</c2>
\t\t\t<c3>1e-12</c3>
\t\t\t<c4>0</c4>
\t\t\t<c5>0</c5>
\t\t\t<lam_max>1</lam_max>
\t\t\t<k>30</k>
\t\t\t<fiber type="user"/>
\t\t\t<active_contraction>
\t\t\t\t<ascl lc="1">1</ascl>
\t\t\t\t<Tmax>0.35</Tmax>
\t\t\t\t<ca0>4.35</ca0>
\t\t\t\t<camax>4.35</camax>
\t\t\t\t<beta>4.75</beta>
\t\t\t\t<l0>1.58</l0>
\t\t\t\t<refl>2.04</refl>
\t\t\t</active_contraction>
\t\t</material>
\t\t<material id="2" name="mucosa" type="Mooney-Rivlin">
\t\t\t<c1>0.03</c1>
\t\t\t<c2>0.01</c2>
\t\t\t<k>30</k>
\t\t</material>
\t</Material>
\t<Mesh>
{nodes_xml(xyz)}{elements_xml("muscle", "tet4", muscle, 1)}{elements_xml("mucosa", "tet4", mucosa, n_mus + 1)}\t\t<NodeSet name="fixed">{",".join(map(str, fixed))}</NodeSet>
\t\t<ElementSet name="corner">{",".join(str(i) for i in (1, 2, 3, n_mus + 7))}</ElementSet>
\t\t<Surface name="top">
{facets}
\t\t</Surface>
\t</Mesh>
\t<MeshDomains>
\t\t<SolidDomain name="muscle" mat="muscle"/>
\t\t<SolidDomain name="mucosa" mat="mucosa"/>
\t</MeshDomains>
\t<MeshData>
\t\t<ElementData type="fiber" elem_set="muscle">
{fibres}
\t\t</ElementData>
\t</MeshData>
\t<Boundary>
\t\t<bc name="fix" node_set="fixed" type="zero displacement">
\t\t\t<x_dof>1</x_dof>
\t\t\t<y_dof>1</y_dof>
\t\t\t<z_dof>1</z_dof>
\t\t</bc>
\t</Boundary>
\t<LoadData>
\t\t<load_controller id="1" name="act" type="loadcurve">
\t\t\t<interpolate>LINEAR</interpolate>
\t\t\t<extend>CONSTANT</extend>
\t\t\t<points>
\t\t\t\t<pt>0,0</pt>
\t\t\t\t<pt>1,1</pt>
\t\t\t</points>
\t\t</load_controller>
\t</LoadData>
\t<Output>
\t\t<plotfile type="febio">
\t\t\t<var type="displacement"/>
\t\t\t<var type="stress"/>
\t\t\t<var type="relative volume"/>
\t\t</plotfile>
\t\t<logfile>
\t\t\t<node_data data="ux;uy;uz"/>
\t\t</logfile>
\t</Output>
</febio_spec>
"""


def block_hex() -> str:
    ids, xyz, cells = grid()
    hexes = [[c[a] for a in HEX] for _, c in cells]
    fixed = sorted(int(n) for n in ids[:, :, 0].ravel())
    pulled = sorted(int(n) for n in ids[:, :, NX].ravel())
    step = """\t\t<step id="{sid}" name="{name}">
\t\t\t<Control>
{control}\t\t\t</Control>
{bc}\t\t</step>
"""
    control1 = "".join("\t" + ln + "\n" for ln in CONTROL.format(
        steps=4, dt=0.25, plot="PLOT_MAJOR_ITRS", stride=1, stepper="").splitlines())
    control2 = "".join("\t" + ln + "\n" for ln in CONTROL.format(
        steps=3, dt=0.25, plot="PLOT_FINAL", stride=1, stepper="").splitlines())
    bc1 = """\t\t\t<Boundary>
\t\t\t\t<bc name="pull" node_set="pulled" type="prescribed displacement">
\t\t\t\t\t<dof>x</dof>
\t\t\t\t\t<value lc="1">2</value>
\t\t\t\t\t<relative>0</relative>
\t\t\t\t</bc>
\t\t\t</Boundary>
"""
    bc2 = """\t\t\t<Loads>
\t\t\t\t<nodal_load name="push" node_set="pulled" type="nodal_force">
\t\t\t\t\t<value lc="2">0,0,-0.01</value>
\t\t\t\t</nodal_load>
\t\t\t</Loads>
"""
    return f"""<?xml version="1.0" encoding="ISO-8859-1"?>
<febio_spec version="4.0">
\t<!-- tests/data/xplt/make_decks.py: block_hex -->
\t<Module type="solid"/>
\t<Material>
\t\t<material id="1" name="block" type="Mooney-Rivlin">
\t\t\t<c1>0.03</c1>
\t\t\t<c2>0.01</c2>
\t\t\t<k>30</k>
\t\t</material>
\t</Material>
\t<Mesh>
{nodes_xml(xyz)}{elements_xml("block", "hex8", hexes, 1)}\t\t<NodeSet name="fixed">{",".join(map(str, fixed))}</NodeSet>
\t\t<NodeSet name="pulled">{",".join(map(str, pulled))}</NodeSet>
\t</Mesh>
\t<MeshDomains>
\t\t<SolidDomain name="block" mat="block"/>
\t</MeshDomains>
\t<Boundary>
\t\t<bc name="fix" node_set="fixed" type="zero displacement">
\t\t\t<x_dof>1</x_dof>
\t\t\t<y_dof>1</y_dof>
\t\t\t<z_dof>1</z_dof>
\t\t</bc>
\t</Boundary>
\t<Step>
{step.format(sid=1, name="pull", control=control1, bc=bc1)}{step.format(sid=2, name="push", control=control2, bc=bc2)}\t</Step>
\t<LoadData>
\t\t<load_controller id="1" name="pull" type="loadcurve">
\t\t\t<interpolate>LINEAR</interpolate>
\t\t\t<extend>CONSTANT</extend>
\t\t\t<points>
\t\t\t\t<pt>0,0</pt>
\t\t\t\t<pt>1,1</pt>
\t\t\t</points>
\t\t</load_controller>
\t\t<load_controller id="2" name="push" type="loadcurve">
\t\t\t<interpolate>LINEAR</interpolate>
\t\t\t<extend>CONSTANT</extend>
\t\t\t<points>
\t\t\t\t<pt>1,0</pt>
\t\t\t\t<pt>1.75,1</pt>
\t\t\t</points>
\t\t</load_controller>
\t</LoadData>
\t<Output>
\t\t<plotfile type="febio">
\t\t\t<compression>1</compression>
\t\t</plotfile>
\t</Output>
</febio_spec>
"""


#: the variables a tongue study reads (issue 27 item 5), FEBio 4.11's names
STRAIN_VARIABLES = ("fiber vector", "Lagrange strain", "right Cauchy-Green", "fiber stretch", "infinitesimal strain")


def _with_variables(text: str, anchor: str, names) -> str:
    assert anchor in text
    return text.replace(anchor, anchor + "".join(f'\n\t\t\t<var type="{v}"/>' for v in names), 1)


def block_tet_strain() -> str:
    """block_tet with the strain and fibre variables after its three."""
    return _with_variables(block_tet(), '<var type="relative volume"/>', STRAIN_VARIABLES)


def block_hex_strain() -> str:
    """block_hex (8 integration points, one isotropic domain: an empty fiber-vector variable) with strains."""
    return _with_variables(block_hex(), '<plotfile type="febio">',
                           ("displacement", "Lagrange strain", "right Cauchy-Green", "relative volume",
                            "fiber vector"))


if __name__ == "__main__":
    (HERE / "block_tet.feb").write_text(block_tet())
    (HERE / "block_hex.feb").write_text(block_hex())
    (HERE / "block_tet_strain.feb").write_text(block_tet_strain())
    (HERE / "block_hex_strain.feb").write_text(block_hex_strain())
