"""The small decks of tests/test_solver_features_febio.py: one per registry entry of issue 30d (load
controllers, functions, valuators, body and nodal loads, ...), and FEBio 4.11's logs of them.

Each deck is a 2×2×2 hex8 block (the unit cube, neo-Hookean E = 1, v = 0.3, density 2) with its bottom face
clamped, loaded or moved through the entry under test in 10 steps (BFGS, FEBio's default tolerances), so
FEBio's iteration counts check the entry's stiffness too. The logs record every node's ux;uy;uz and every
element's stress at each step.

    .venv/bin/python tests/data/febio/features/make_decks.py            # write the decks
    .venv/bin/python tests/data/febio/features/make_decks.py --febio F  # and run FEBio 4.11 (F) on each

FEBio is run (by ../deck_writer.py, the generators' shared command line) as the TestSuite runner runs it
(``OMP_NUM_THREADS=1 febio4 -i deck.feb -o febio.log -silent``,
in the case folder); its plot file is removed and the log kept as ``febio.log.gz`` (FEBio is MIT-licensed).
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

HERE = Path(__file__).resolve().parent
_spec = importlib.util.spec_from_file_location("deck_writer", HERE.parent / "deck_writer.py")
deck_writer = importlib.util.module_from_spec(_spec)       # the generators' shared block and command line
_spec.loader.exec_module(deck_writer)

CONTROL = ('<analysis>STATIC</analysis><time_steps>10</time_steps><step_size>0.1</step_size><solver type="solid">'
           '<symmetric_stiffness>symmetric</symmetric_stiffness><dtol>0.001</dtol><etol>0.01</etol><rtol>0</rtol>'
           '<lstol>0.9</lstol><max_refs>15</max_refs><qn_method type="BFGS"><max_ups>10</max_ups></qn_method></solver>')
NEO = '<material id="1" name="law" type="neo-Hookean"><density>2</density><E>1</E><v>0.3</v></material>'
CLAMP = ('<bc name="clamp" node_set="bottom" type="zero displacement"><x_dof>1</x_dof><y_dof>1</y_dof>'
         '<z_dof>1</z_dof></bc>')
RAMP = '<load_controller id="1" name="ramp" type="loadcurve"><points><pt>0,0</pt><pt>1,1</pt></points></load_controller>'

RAMP2 = ('<load_controller id="2" name="late" type="loadcurve"><points><pt>0,0</pt><pt>0.5,0</pt><pt>1,1</pt></points>'
         '</load_controller>')

#: mat_axis kind -> (the <mat_axis> element, the MeshData it needs)
MAT_AXES = {
    "const": ('<mat_axis type="const"><const>0.36,0.48,-0.8,-0.8,0.6,0,0.48,0.64,0.6</const></mat_axis>', ""),
    "spherical": ('<mat_axis type="spherical"><center>-0.4,0.3,-0.2</center><vector>0.3,0.9,0.2</vector></mat_axis>', ""),
    "cylindrical": ('<mat_axis type="cylindrical"><center>-0.3,0.4,0</center><axis>0.2,1,0.3</axis>'
                    '<vector>0.5,0.8,0.3</vector></mat_axis>', ""),
    "polar": ('<mat_axis type="polar"><center>-0.3,0.4,0</center><axis>0.2,1,0.3</axis><vector1>1,0.2,0</vector1>'
              '<vector2>0.1,0.3,1</vector2><radius1>0.3</radius1><radius2>1.6</radius2></mat_axis>', ""),
    "local": ('<mat_axis type="local"><local>1,7,4</local></mat_axis>', ""),   # per element from its nodes
    "map": ('<mat_axis type="map"><map>axes</map></mat_axis>',
            '<ElementData name="axes" elem_set="block" data_type="mat3">' + "".join(
                f'<e lid="{i + 1}">{q}</e>' for i, q in enumerate(
                    ["1,0,0,0,1,0,0,0,1", "0,1,0,-1,0,0,0,0,1", "0.6,0,0.8,0,1,0,-0.8,0,0.6",
                     "1,0,0,0,0.8,-0.6,0,0.6,0.8", "0.36,0.48,-0.8,-0.8,0.6,0,0.48,0.64,0.6",
                     "0,0,1,1,0,0,0,1,0", "0.8,0.6,0,-0.6,0.8,0,0,0,1", "1,0,0,0,1,0,0,0,1"])) + "</ElementData>"),
}


def _fep(ksi: float, theta: float) -> str:
    return (f'type="fiber-exp-pow-uncoupled"><alpha>0</alpha><beta>2.5</beta><ksi>{ksi}</ksi><mu>0</mu>'
            f'<fiber type="angles"><theta>{theta}</theta><phi>45</phi></fiber>')


RVE_FIBRES = ('<material id="1" name="law" type="uncoupled solid mixture"><density>2</density><k>20</k>'
              '<solid type="Mooney-Rivlin"><c1>0.4</c1><c2>0</c2></solid>' + "".join(
                  f'<solid type="uncoupled reactive viscoelastic"><wmin>0.001</wmin><kinetics>1</kinetics>'
                  f'<trigger>0</trigger><emin>0.001</emin><elastic {_fep(2, th)}</elastic><bond {_fep(6, th)}</bond>'
                  f'<relaxation type="relaxation-CSexp"><tau>0.3</tau></relaxation></solid>' for th in (0, 180))
              + '</material>')


def ortho(mat_axis: str) -> str:
    return ('<material id="1" name="law" type="orthotropic elastic"><density>2</density><E1>1</E1><E2>0.4</E2>'
            '<E3>2</E3><G12>0.3</G12><G23>0.5</G23><G31>0.6</G31><v12>0.2</v12><v23>0.15</v23><v31>0.3</v31>'
            f'{mat_axis}</material>')


FIBRE_MIX = ('<material id="1" name="law" type="solid mixture"><solid type="neo-Hookean"><E>1</E><v>0.3</v></solid>'
             '<solid type="fiber-NH"><mu>0.7</mu>{}</solid></material>')
RAMP_STEP2 = ('<load_controller id="2" name="step2" type="loadcurve"><points><pt>1,0</pt><pt>2,1</pt></points>'
              '</load_controller>')


def step(sid: str, body: str) -> str:
    """One <step> with the deck's control block (a deck with steps has no global one)."""
    return f'<step id="{sid}" name="Step{sid}"><Control>{CONTROL}</Control>{body}</step>'

PLATE = ('<material id="2" name="plate" type="rigid body"><density>1</density><center_of_mass>0.5,0.5,0.75'
         '</center_of_mass></material>')
RIGID_FIX = ('<rigid_bc name="fix" type="rigid_fixed"><rb>plate</rb><Rx_dof>1</Rx_dof><Ry_dof>1</Ry_dof></rigid_bc>'
             '<rigid_bc name="lift" type="rigid_displacement"><rb>plate</rb><dof>z</dof><value lc="1">0.1</value>'
             '</rigid_bc>')
ROTATIONS = {
    "rotation_vector": '<rigid_bc name="turn" type="rigid_rotation_vector"><rb>plate</rb><vx lc="1">0.15</vx>'
                       '<vy lc="1">-0.1</vy><vz lc="1">0.3</vz></rigid_bc>',
    "euler_angles": '<rigid_bc name="turn" type="rigid_euler_angles"><rb>plate</rb><convention>ZXY</convention>'
                    '<Ex lc="1">8</Ex><Ey lc="1">-6</Ey><Ez lc="1">17</Ez></rigid_bc>',
    "rotations": "".join(f'<rigid_bc name="turn_{d}" type="rigid_rotation"><rb>plate</rb><dof>{d}</dof>'
                         f'<value lc="1">{v}</value></rigid_bc>' for d, v in (("Ru", 0.15), ("Rv", -0.1), ("Rw", 0.3))),
}


def face_surface(name: str, side: int, n: int = 2) -> str:
    """A <Surface> of the block's x = 0 face (side 0) or y = 1 face (side 1), outward quads."""
    nid = lambda i, j, k: 1 + i + (n + 1) * j + (n + 1) ** 2 * k      # noqa: E731 (the deck's numbering)
    quads = []
    for a in range(n):
        for k in range(n):
            if side == 0:      # x = 0, outward −x
                q = (nid(0, a, k), nid(0, a, k + 1), nid(0, a + 1, k + 1), nid(0, a + 1, k))
            else:              # y = 1, outward +y
                q = (nid(a, n, k), nid(a, n, k + 1), nid(a + 1, n, k + 1), nid(a + 1, n, k))
            quads.append(q)
    body = "".join(f'<quad4 id="{m + 1}">{",".join(map(str, q))}</quad4>' for m, q in enumerate(quads))
    return f'<Surface name="{name}">{body}</Surface>'


def pull(lc_z: int = 1, lc_x: int = 1) -> str:
    return (f'<bc name="pull" node_set="top" type="prescribed displacement"><dof>z</dof><value lc="{lc_z}">0.3</value>'
            f'<relative>0</relative></bc><bc name="shear" node_set="top" type="prescribed displacement"><dof>x</dof>'
            f'<value lc="{lc_x}">0.15</value><relative>0</relative></bc>')


def spring(name: str, force: str, pairs: str) -> tuple[str, str]:
    """(the <Discrete> entries, the <DiscreteSet>) of a nonlinear spring set with a force function."""
    mid = {"ramp": 1, "const": 2, "step": 3}[name]
    return (f'<discrete_material id="{mid}" name="{name}" type="nonlinear spring"><scale>1</scale>'
            f'<measure>elongation</measure><force {force}</force></discrete_material>'
            f'<discrete dmat="{mid}" discrete_set="{name}"/>',
            f'<DiscreteSet name="{name}">{pairs}</DiscreteSet>')


_SPRINGS = [spring("ramp", 'type="linear ramp"><slope>0.5</slope><intercept>0.01</intercept>',
                   "<delem>10,28</delem><delem>18,29</delem>"),
            spring("const", 'type="const"><value>-0.02</value>', "<delem>16,28</delem>"),
            spring("step", 'type="step"><x0>10</x0><left_val>0.03</left_val><right_val>1</right_val>',
                   "<delem>12,29</delem>")]

#: case -> the deck's parts (keys of deck()); every case is one registry entry or a few of one kind
CASES = {
    # FEBio's math controllers: the pull along t² (math), the shear along a sine on [0, 0.6] then held
    "math_controllers": dict(
        boundary=CLAMP + pull(1, 2),
        loaddata='<load_controller id="1" type="math"><math>t^2</math></load_controller>'
                 '<load_controller id="2" type="math-interval"><interval>0,0.6</interval>'
                 '<left_extend>zero</left_extend><right_extend>constant</right_extend>'
                 '<math>sin(pi*t/1.2)</math></load_controller>'),
    # nonlinear springs with FECore's const, linear ramp and step functions, from mid-height corners to fixed anchors
    "spring_functions": dict(
        boundary=CLAMP + pull() + '<bc name="anchors" node_set="anchors" type="zero displacement"><x_dof>1</x_dof>'
                 '<y_dof>1</y_dof><z_dof>1</z_dof></bc>',
        extra_nodes='<node id="28">-0.5,-0.5,1.5</node><node id="29">1.5,1.5,1.5</node>',
        mesh='<NodeSet name="anchors">28,29</NodeSet>' + "".join(s for _, s in _SPRINGS),
        discrete="".join(d for d, _ in _SPRINGS)),
    # the radial (p = 1; equal scales: FEBio's symmetric solve keeps one triangle of its stiffness, which is
    # not symmetric for unequal ones) and axial (p = 0.5, about a tilted axis) body forces
    "radial_force": dict(
        boundary=CLAMP,
        loads='<body_load name="r" type="radial force"><p>1</p><c>-0.3,0.2,-0.5</c><sx lc="1">0.04</sx>'
              '<sy lc="1">0.04</sy><sz lc="1">0.04</sz></body_load>'),
    "axial_force": dict(
        boundary=CLAMP,
        loads='<body_load name="a" type="axial force"><scale lc="1">0.08</scale><p>0.5</p><c>-0.2,0.3,0</c>'
              '<axis>0.2,0.3,1</axis></body_load>'),
    # the surface constraints: a symmetry plane on x = 0 (augmented Lagrangian) and a fixed normal
    # displacement on y = 1 (a penalty), the block pulled and sheared as the others
    "symmetry_plane": dict(
        mesh=face_surface("xzero", 0),
        constraints='<constraint name="sym" type="symmetry plane" surface="xzero"><laugon>1</laugon><tol>0.01</tol>'
                    '<penalty>5</penalty><minaug>0</minaug><maxaug>10</maxaug></constraint>'),
    "fixed_normal_displacement": dict(
        mesh=face_surface("yone", 1),
        constraints='<constraint name="fnd" type="fixed normal displacement" surface="yone"><laugon>0</laugon>'
                    '<penalty>20</penalty></constraint>'),
    # the three-field element's augmented Lagrangian pressure (FE3FieldElasticSolidDomain laugon): a Mooney-Rivlin
    # block of low bulk modulus pulled and sheared, so each step takes a few augmentations (at least one)
    "three_field_laugon": dict(
        material='<material id="1" name="law" type="Mooney-Rivlin"><density>2</density><c1>0.3</c1><c2>0.1</c2>'
                 '<k>2</k></material>',
        domains='<SolidDomain name="block" mat="law" type="three-field-solid"><laugon>1</laugon><atol>0.01</atol>'
                '<minaug>1</minaug><maxaug>6</maxaug></SolidDomain>'),
    # uncoupled reactive viscoelastic with elastic fibres as both bonds, one fibre family stretched and one
    # shortened by the pull and shear: FEBio makes no generation where the base fibre is in compression
    "rve_fibre_bonds": dict(material=RVE_FIBRES),
    # the obsolete const body force: each component with its own load curve
    "body_const": dict(
        boundary=CLAMP,
        loads='<body_load name="g" type="const"><x lc="1">0.05</x><y lc="2">0.03</y><z lc="1">-0.12</z></body_load>',
        loaddata=RAMP + RAMP2),
    # the obsolete non-const body force: math components of X, Y, Z, t (one with a load curve) and a number
    "body_non_const": dict(
        boundary=CLAMP,
        loads='<body_load name="g" type="non-const"><x type="math">0.06*Z</x><y>0.01</y>'
              '<z type="math" lc="1">-0.1*(1+X*Y)-0.05*t</z></body_load>'),
    # the centrifugal body force about a tilted axis off the block (its stiffness is FEBio's)
    "centrifugal": dict(
        boundary=CLAMP,
        loads='<body_load name="spin" type="centrifugal"><angular_speed lc="1">0.3</angular_speed>'
              '<rotation_axis>0,0.6,0.8</rotation_axis><rotation_center>-0.5,0.2,0</rotation_center></body_load>'),
    # FECore's mat3 valuators as an orthotropic law's mat_axis (each makes the axes vary over the block)
    **{f"mat_axis_{k}": dict(material=ortho(v), meshdata=md) for k, (v, md) in MAT_AXES.items()},
    # the cylindrical vec3 valuator as a fibre (fibres of a neo-Hookean solid mixture)
    "fiber_cylindrical": dict(material=FIBRE_MIX.format(
        '<fiber type="cylindrical"><center>-0.3,0.4,0</center><axis>0.2,1,0.3</axis><vector>0.5,0.8,0.3</vector></fiber>')),
    # step 1 pulls the top (prescribed); step 2 releases it to a target force that starts from the reaction
    "nodal_target_force": dict(
        boundary=CLAMP, loaddata=RAMP + RAMP_STEP2,
        steps=step("1", f"<Boundary>{pull()}</Boundary>")
        + step("2", '<Loads><nodal_load name="target" node_set="top" type="nodal_target_force"><scale lc="2">1</scale>'
                    '<force>0.02,0,-0.03</force><shell_bottom>0</shell_bottom></nodal_load></Loads>')),
    # the BCs that prescribe a vector per node: a homogeneous deformation, a normal displacement of a bent
    # surface (top and the upper half of a side), a rigid rotation about a point
    "prescribed_deformation": dict(
        boundary=CLAMP + '<bc name="F" node_set="top" type="prescribed deformation"><scale lc="1">1</scale>'
                         '<F>1.1,0.1,0,0,0.95,0.05,0.02,0,1.2</F><relative>0</relative></bc>'),
    "normal_displacement": dict(
        boundary=CLAMP + '<bc name="n" surface="topside" type="normal displacement"><scale lc="1">0.12</scale>'
                         '<surface_hint>0</surface_hint><relative>0</relative></bc>',
        mesh='<Surface name="topside"><quad4 id="1">19,20,23,22</quad4><quad4 id="2">20,21,24,23</quad4>'
             '<quad4 id="3">22,23,26,25</quad4><quad4 id="4">23,24,27,26</quad4><quad4 id="5">12,15,24,21</quad4>'
             '<quad4 id="6">15,18,27,24</quad4></Surface>'),
    "rigid_deformation": dict(
        boundary=CLAMP + '<bc name="turn" node_set="top" type="rigid deformation"><pos>0.5,0.5,1</pos>'
                         '<rot lc="1">0,0.3,0.2</rot><relative>0</relative></bc>'),
    # FEBio's vec3 math valuator: a body force of the position and time
    "body_force_math": dict(
        boundary=CLAMP,
        loads='<body_load name="g" type="body force"><force lc="1" type="math">0.04*Z,0.02*(X-Y),-0.1*(1+t*X)</force>'
              '</body_load>'),
    # a rigid top layer turned about three axes at once: rotation vector, Euler angles, three rigid_rotation
    **{f"rigid_{k}": dict(material=NEO + PLATE, rigid_top=True, boundary=CLAMP, rigid=RIGID_FIX + v)
       for k, v in ROTATIONS.items()},
    # issue 30g: FEBio's linear constraint BC, u_parent = sum of a_k u_child + offset: a mid-height corner's ux
    # follows half of another's plus an offset along a curve, the centre's uy follows the top centre's
    # (prescribed) ux by a coefficient along a curve, a corner's uz the mean of two free nodes' uz
    "linear_constraint": dict(
        boundary=CLAMP + pull()
        + '<bc name="lc1" type="linear constraint"><dof>x</dof><node>12</node><offset lc="2">0.02</offset>'
          '<child_dof><dof>x</dof><node>16</node><value>0.5</value></child_dof></bc>'
          '<bc name="lc2" type="linear constraint"><dof>y</dof><node>14</node>'
          '<child_dof><dof>x</dof><node>23</node><value lc="2">1</value></child_dof></bc>'
          '<bc name="lc3" type="linear constraint"><dof>z</dof><node>10</node>'
          '<child_dof><dof>z</dof><node>17</node><value>0.5</value></child_dof>'
          '<child_dof><dof>z</dof><node>15</node><value>0.5</value></child_dof></bc>',
        loaddata=RAMP + RAMP2),
    # issue 30g: FEBioMix's normal traction (effective 0), which FEBio reads in a solid deck, on the top face
    "normal_traction": dict(
        boundary=CLAMP,
        loads='<surface_load name="nt" surface="topface" type="normal_traction"><traction lc="1">0.25</traction>'
              '<linear>0</linear><shell_bottom>0</shell_bottom><effective>0</effective></surface_load>'),
    # FEBio's math data generator: a NodeData of the top nodes' X, Y as a prescribed displacement's mapped value
    "node_data_math": dict(
        meshdata='<NodeData name="lift" node_set="top" type="math"><math>0.2+0.1*X-0.05*Y*X</math></NodeData>',
        boundary=CLAMP + '<bc name="lift" node_set="top" type="prescribed displacement"><dof>z</dof>'
                         '<value lc="1" type="map">lift</value><relative>0</relative></bc>'),
}


def deck(material: str = NEO, boundary: str = CLAMP + pull(), loads: str = "", loaddata: str = RAMP,
         extra_nodes: str = "", mesh: str = "", meshdata: str = "", discrete: str = "", rigid: str = "",
         constraints: str = "", steps: str = "", n: int = 2, rigid_top: bool = False,
         domains: str = '<SolidDomain name="block" mat="law"/>') -> str:
    nid, nodes, elems = deck_writer.block(n)
    if rigid_top:       # the top layer of elements is the rigid body "plate" (material 2)
        domains += '<SolidDomain name="top" mat="plate"/>'
    split = n * n * (n - 1) if rigid_top else len(elems)
    top_part = "" if split == len(elems) else (
        '\t\t<Elements type="hex8" name="top">\n' + "\n".join(elems[split:]) + "\n\t\t</Elements>\n")
    bottom = [v for (i, j, k), v in nid.items() if k == 0]
    top = [v for (i, j, k), v in nid.items() if k == n]
    faces = [f'<quad4 id="{m + 1}">{nid[i, j, n]},{nid[i + 1, j, n]},{nid[i + 1, j + 1, n]},{nid[i, j + 1, n]}</quad4>'
             for m, (i, j) in enumerate((i, j) for j in range(n) for i in range(n))]

    def section(tag, body):
        return f"\t<{tag}>\n\t\t{body}\n\t</{tag}>\n" if body else ""

    return f"""<?xml version="1.0" encoding="ISO-8859-1"?>
<!-- tonguepipe tests/data/febio/features/make_decks.py: a 2x2x2 hex8 block, clamped at z=0 -->
<febio_spec version="4.0">
	<Module type="solid"/>
{"" if steps else chr(9) + "<Control>" + CONTROL + "</Control>" + chr(10)}	<Material>
		{material}
	</Material>
	<Mesh>
		<Nodes name="block">
{chr(10).join(nodes)}
			{extra_nodes}
		</Nodes>
		<Elements type="hex8" name="block">
{chr(10).join(elems[:split])}
		</Elements>
{top_part}
		<NodeSet name="bottom">{",".join(map(str, bottom))}</NodeSet>
		<NodeSet name="top">{",".join(map(str, top))}</NodeSet>
		<Surface name="topface">{"".join(faces)}</Surface>
		{mesh}
	</Mesh>
	<MeshDomains>
		{domains}
	</MeshDomains>
{section("MeshData", meshdata)}	<Boundary>
		{boundary}
	</Boundary>
{section("Rigid", rigid)}{section("Loads", loads)}{section("Constraints", constraints)}{section("Discrete", discrete)}{section("Step", steps)}	<LoadData>
		{loaddata}
	</LoadData>
	<Output>
		<logfile>
			<node_data data="ux;uy;uz"/>
			<element_data data="sx;sy;sz;sxy;syz;sxz" elem_set="block"/>
		</logfile>
	</Output>
</febio_spec>
"""


def deck25_rigid() -> str:
    """Spec 2.5's rigid constraints (<Boundary><rigid_body mat>: FEBio's rigid_fixed_old and
    rigid_prescribed_old) on the block with a rigid top layer, in 2.5's syntax."""
    text = deck(material=NEO + PLATE, rigid_top=True, boundary="", rigid="x")
    nodes = text[text.index("<Nodes"):text.index("</Nodes>") + len("</Nodes>")]
    elems = text[text.index('<Elements type="hex8" name="block">'):text.rindex("</Elements>") + len("</Elements>")]
    elems = elems.replace('name="block">', 'name="block" mat="1">').replace('name="top">', 'name="top" mat="2">')
    return f"""<?xml version="1.0" encoding="ISO-8859-1"?>
<!-- tonguepipe tests/data/febio/features/make_decks.py: spec 2.5 rigid constraints on a rigid top layer -->
<febio_spec version="2.5">
	<Module type="solid"/>
	<Control><time_steps>10</time_steps><step_size>0.1</step_size><max_refs>15</max_refs><max_ups>10</max_ups>
		<dtol>0.001</dtol><etol>0.01</etol><rtol>0</rtol><lstol>0.9</lstol><analysis type="static"/></Control>
	<Material>
		{NEO}
		{PLATE}
	</Material>
	<Geometry>
		{nodes}
		{elems}
		<NodeSet name="bottom">{",".join(str(i) for i in range(1, 10))}</NodeSet>
	</Geometry>
	<Boundary>
		<fix bc="x,y,z" node_set="bottom"/>
		<rigid_body mat="2"><fixed bc="x"/><fixed bc="y"/><fixed bc="Rx"/><fixed bc="Ry"/>
			<prescribed bc="z" lc="1">0.1</prescribed><prescribed bc="Rz" lc="1">0.3</prescribed></rigid_body>
	</Boundary>
	<LoadData><loadcurve id="1" type="linear"><point>0,0</point><point>1,1</point></loadcurve></LoadData>
	<Output><logfile><node_data data="ux;uy;uz"/><element_data data="sx;sy;sz;sxy;syz;sxz" elem_set="block"/></logfile>
	</Output>
</febio_spec>
"""


def decks() -> dict:
    """case -> the deck's text, every case."""
    out = {case: deck(**parts) for case, parts in CASES.items()}
    out["rigid_old_spec25"] = deck25_rigid()
    return out


if __name__ == "__main__":
    deck_writer.main(decks(), HERE)
