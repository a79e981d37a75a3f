"""Small FEBio 4.0 decks of our own for the rigid-body and contact tests (tests/data/contact/ carries FEBio
4.11's answers for them; ``tests/data/contact/make_reference.py`` rebuilds those).

* ``rigid_deck()``: a neo-Hookean hex8 block whose bottom nodes are shared with a rigid plate that moves
  (x and z translation and a rotation about z prescribed, the other dofs fixed); the top is fixed.
* ``contact_deck(elem, ...)``: a neo-Hookean block (hex8 with quad4 facets, or tet4 with tri3) above a
  rigid plate (hex8) with a gap; the plate is pushed up into the block's bottom face, which slides on it
  (``sliding-elastic``, frictionless); the block's top is fixed.
"""

from __future__ import annotations

import numpy as np

# hex8 node order (FEBio): bottom face counter-clockwise seen from above, then the top face
_HEX = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
# a cube as 6 tets around the main diagonal 0-6 (conforming between neighbouring cubes)
_TETS = [(0, 1, 2, 6), (0, 2, 3, 6), (0, 3, 7, 6), (0, 7, 4, 6), (0, 4, 5, 6), (0, 5, 1, 6)]


def _grid(lo, hi, n, first_id):
    """Nodes of a structured grid: (ids (nx+1, ny+1, nz+1), coordinates by id)."""
    xs = [np.linspace(lo[d], hi[d], n[d] + 1) for d in range(3)]
    ids = np.arange(first_id, first_id + np.prod([k + 1 for k in n])).reshape([k + 1 for k in n])
    coords = {int(ids[i, j, k]): (xs[0][i], xs[1][j], xs[2][k])
              for i in range(n[0] + 1) for j in range(n[1] + 1) for k in range(n[2] + 1)}
    return ids, coords


def _cells(ids, n, elem):
    out = []
    for i in range(n[0]):
        for j in range(n[1]):
            for k in range(n[2]):
                v = [int(ids[i + a, j + b, k + c]) for a, b, c in _HEX]
                if elem == "hex8":
                    out.append(v)
                else:
                    out += [[v[t] for t in tet] for tet in _TETS]
    return out


def _bottom_facets(ids, n, elem, outward_down=True):
    """Facets of the k = 0 face, numbered so that the normal points down (out of a body above)."""
    out = []
    for i in range(n[0]):
        for j in range(n[1]):
            a, b, c, d = (int(ids[i, j, 0]), int(ids[i + 1, j, 0]), int(ids[i + 1, j + 1, 0]),
                          int(ids[i, j + 1, 0]))
            q = [a, d, c, b] if outward_down else [a, b, c, d]
            if elem == "hex8":
                out.append(q)
            else:       # the tets' faces on k = 0: triangles (0, 1, 2) and (0, 2, 3) of the cube
                out += [[q[0], q[1], q[2]], [q[0], q[2], q[3]]] if outward_down else \
                    [[a, b, c], [a, c, d]]
    return out


def _top_facets(ids, n):
    k = n[2]
    return [[int(ids[i, j, k]), int(ids[i + 1, j, k]), int(ids[i + 1, j + 1, k]), int(ids[i, j + 1, k])]
            for i in range(n[0]) for j in range(n[1])]


def _nodes_xml(coords):
    return "\n".join(f'\t\t\t<node id="{i}">{x:.12g},{y:.12g},{z:.12g}</node>' for i, (x, y, z) in
                     sorted(coords.items()))


def _elems_xml(cells, first, tag):
    return "\n".join(f'\t\t\t<elem id="{first + e}">{",".join(map(str, c))}</elem>' for e, c in
                     enumerate(cells))


def _facets_xml(facets):
    out = []
    for i, f in enumerate(facets, 1):
        tag = "quad4" if len(f) == 4 else "tri3"
        out.append(f'\t\t\t<{tag} id="{i}">{",".join(map(str, f))}</{tag}>')
    return "\n".join(out)


_CONTROL = """	<Control>
		<analysis>STATIC</analysis>
		<time_steps>{steps}</time_steps>
		<step_size>{dt}</step_size>
		<solver type="solid">
			<symmetric_stiffness>{sym}</symmetric_stiffness>
			<max_refs>25</max_refs>
			<dtol>0.001</dtol>
			<etol>0.01</etol>
			<rtol>0</rtol>
			<qn_method type="BFGS"/>
		</solver>
	</Control>
"""

_MATERIALS = """	<Material>
		<material id="1" name="block" type="neo-Hookean">
			<density>1</density>
			<E>1</E>
			<v>0.3</v>
		</material>
		<material id="2" name="plate" type="rigid body">
			<density>1</density>
		</material>
	</Material>
"""


def rigid_deck() -> str:
    """The block on a moving rigid plate (shared nodes)."""
    n = (2, 2, 2)
    ids, coords = _grid((0, 0, 0), (1, 1, 1), n, 1)
    pn = (2, 2, 1)
    pids, pcoords = _grid((0, 0, -0.25), (1, 1, 0), pn, len(coords) + 1)
    for i in range(3):       # the plate's top layer is the block's bottom: the same nodes
        for j in range(3):
            del pcoords[int(pids[i, j, 1])]
            pids[i, j, 1] = ids[i, j, 0]
    new = {old: len(coords) + 1 + k for k, old in enumerate(sorted(pcoords))}   # consecutive ids (FEBio
    pcoords = {new[o]: x for o, x in pcoords.items()}                           # numbers nodes in order)
    pids[:, :, 0] = np.vectorize(new.get)(pids[:, :, 0])
    cells = _cells(ids, n, "hex8")
    pcells = _cells(pids, pn, "hex8")
    top = sorted({int(v) for v in ids[:, :, n[2]].ravel()})
    return f"""<?xml version="1.0" encoding="ISO-8859-1"?>
<febio_spec version="4.0">
	<Module type="solid"/>
{_CONTROL.format(steps=10, dt=0.1, sym=1)}{_MATERIALS}	<Mesh>
		<Nodes name="all">
{_nodes_xml({**coords, **pcoords})}
		</Nodes>
		<Elements type="hex8" name="Block">
{_elems_xml(cells, 1, "hex8")}
		</Elements>
		<Elements type="hex8" name="Plate">
{_elems_xml(pcells, len(cells) + 1, "hex8")}
		</Elements>
		<NodeSet name="top">{",".join(map(str, top))}</NodeSet>
	</Mesh>
	<MeshDomains>
		<SolidDomain name="Block" mat="block"/>
		<SolidDomain name="Plate" mat="plate"/>
	</MeshDomains>
	<Boundary>
		<bc name="fix_top" node_set="top" type="zero displacement">
			<x_dof>1</x_dof>
			<y_dof>1</y_dof>
			<z_dof>1</z_dof>
		</bc>
	</Boundary>
	<Rigid>
		<rigid_bc name="fix_plate" type="rigid_fixed">
			<rb>plate</rb>
			<Ry_dof>1</Ry_dof>
			<Ru_dof>1</Ru_dof>
			<Rv_dof>1</Rv_dof>
		</rigid_bc>
		<rigid_bc name="move_x" type="rigid_displacement">
			<rb>plate</rb>
			<dof>x</dof>
			<value lc="1">0.15</value>
		</rigid_bc>
		<rigid_bc name="move_z" type="rigid_displacement">
			<rb>plate</rb>
			<dof>z</dof>
			<value lc="1">-0.1</value>
		</rigid_bc>
		<rigid_bc name="turn_z" type="rigid_rotation">
			<rb>plate</rb>
			<dof>Rw</dof>
			<value lc="1">0.2</value>
		</rigid_bc>
	</Rigid>
	<LoadData>
		<load_controller id="1" type="loadcurve">
			<interpolate>LINEAR</interpolate>
			<points>
				<pt>0,0</pt>
				<pt>1,1</pt>
			</points>
		</load_controller>
	</LoadData>
	<Output>
		<logfile>
			<node_data data="ux;uy;uz" delim=","/>
			<rigid_body_data data="Fx;Fy;Fz;Mx;My;Mz" delim=","/>
		</logfile>
	</Output>
</febio_spec>
"""


def contact_deck(elem: str = "hex8", *, laugon: str = "PENALTY", penalty: float = 1.0,
                 auto_penalty: bool = True, two_pass: bool = False, symmetric: bool = True,
                 press: float = 0.2, gap: float = 0.05, steps: int = 10, extra: str = "",
                 flip_primary: bool = False, tolerance: float = 0.05, ctype: str = "sliding-elastic",
                 slide: float = 0.0) -> str:
    """The block pressed onto the rigid plate (see the module docstring); ``ctype``: the contact type
    (``sliding-elastic`` or ``sliding-node-on-facet``, which has no ``symmetric_stiffness``); ``slide``: the
    plate also moves this far in x (its x dof prescribed instead of fixed), for friction."""
    n = (3, 3, 2)
    ids, coords = _grid((0.1, 0.1, gap), (1.1, 1.1, 1.0 + gap), n, 1)
    pn = (4, 4, 1)
    pids, pcoords = _grid((-0.05, -0.05, -0.25), (1.25, 1.25, 0.0), pn, len(coords) + 1)
    cells = _cells(ids, n, elem)
    pcells = _cells(pids, pn, "hex8")
    primary = _bottom_facets(ids, n, elem, outward_down=not flip_primary)
    secondary = _top_facets(pids, pn)
    top = sorted({int(v) for v in ids[:, :, n[2]].ravel()})
    sym_line = (f"\t\t\t<symmetric_stiffness>{int(symmetric)}</symmetric_stiffness>\n"
                if ctype == "sliding-elastic" else "")
    return f"""<?xml version="1.0" encoding="ISO-8859-1"?>
<febio_spec version="4.0">
	<Module type="solid"/>
{_CONTROL.format(steps=steps, dt=1.0 / steps, sym=1 if symmetric else 0)}{_MATERIALS}	<Mesh>
		<Nodes name="all">
{_nodes_xml({**coords, **pcoords})}
		</Nodes>
		<Elements type="{elem}" name="Block">
{_elems_xml(cells, 1, elem)}
		</Elements>
		<Elements type="hex8" name="Plate">
{_elems_xml(pcells, len(cells) + 1, "hex8")}
		</Elements>
		<NodeSet name="top">{",".join(map(str, top))}</NodeSet>
		<Surface name="block_bottom">
{_facets_xml(primary)}
		</Surface>
		<Surface name="plate_top">
{_facets_xml(secondary)}
		</Surface>
		<SurfacePair name="press">
			<primary>block_bottom</primary>
			<secondary>plate_top</secondary>
		</SurfacePair>
	</Mesh>
	<MeshDomains>
		<SolidDomain name="Block" mat="block"/>
		<SolidDomain name="Plate" mat="plate"/>
	</MeshDomains>
	<Boundary>
		<bc name="fix_top" node_set="top" type="zero displacement">
			<x_dof>1</x_dof>
			<y_dof>1</y_dof>
			<z_dof>1</z_dof>
		</bc>
	</Boundary>
	<Rigid>
		<rigid_bc name="fix_plate" type="rigid_fixed">
			<rb>plate</rb>
{"" if slide else chr(9) * 3 + "<Rx_dof>1</Rx_dof>" + chr(10)}			<Ry_dof>1</Ry_dof>
			<Ru_dof>1</Ru_dof>
			<Rv_dof>1</Rv_dof>
			<Rw_dof>1</Rw_dof>
		</rigid_bc>
		<rigid_bc name="push" type="rigid_displacement">
			<rb>plate</rb>
			<dof>z</dof>
			<value lc="1">{gap + press}</value>
		</rigid_bc>
{_slide_bc(slide)}	</Rigid>
	<Contact>
		<contact name="press" surface_pair="press" type="{ctype}">
			<laugon>{laugon}</laugon>
			<tolerance>{tolerance}</tolerance>
			<penalty>{penalty}</penalty>
			<auto_penalty>{int(auto_penalty)}</auto_penalty>
			<two_pass>{int(two_pass)}</two_pass>
			<search_tol>0.01</search_tol>
{sym_line}{extra}		</contact>
	</Contact>
	<LoadData>
		<load_controller id="1" type="loadcurve">
			<interpolate>LINEAR</interpolate>
			<points>
				<pt>0,0</pt>
				<pt>1,1</pt>
			</points>
		</load_controller>
	</LoadData>
	<Output>
		<logfile>
			<node_data data="ux;uy;uz" delim=","/>
			<face_data data="contact pressure;contact gap" surface="block_bottom" delim=","/>
			<surface_data data="contact area" surface="block_bottom"/>
		</logfile>
		<plotfile type="febio">
			<var type="displacement"/>
			<var type="contact pressure"/>
			<var type="contact gap"/>
		</plotfile>
	</Output>
</febio_spec>
"""


def _slide_bc(slide: float) -> str:
    if not slide:
        return ""
    return f"""		<rigid_bc name="slide" type="rigid_displacement">
			<rb>plate</rb>
			<dof>x</dof>
			<value lc="1">{slide}</value>
		</rigid_bc>
"""


_NOF = "sliding-node-on-facet"
_FRICTION = "\t\t\t<fric_coeff>0.3</fric_coeff>\n\t\t\t<fric_penalty>1</fric_penalty>\n"

#: the cases tests/data/contact/ carries FEBio's answers for (name -> deck text)
CASES = {
    "rigid_plate": rigid_deck,
    # hex8 block, quad4 facets: symmetric and non-symmetric solver matrix, two-pass, augmented Lagrangian
    "press_hex_sym": lambda: contact_deck("hex8"),
    "press_hex": lambda: contact_deck("hex8", symmetric=False),
    "press_hex_two_pass": lambda: contact_deck("hex8", two_pass=True),
    "press_hex_auglag": lambda: contact_deck("hex8", symmetric=False, laugon="AUGLAG", tolerance=0.05, penalty=0.5),
    # tet4 block, tri3 facets: auto penalty, and a fixed penalty
    "press_tet": lambda: contact_deck("tet4", symmetric=False, press=0.1),
    "press_tet_penalty": lambda: contact_deck("tet4", symmetric=False, press=0.15, auto_penalty=False, penalty=2.0),
    # sliding-node-on-facet: hex8 penalty (symmetric solver), tet4 augmented Lagrangian, hex8 two-pass, and
    # hex8 with friction while the plate slides 0.1 in x
    "press_nof_hex": lambda: contact_deck("hex8", ctype=_NOF),
    "press_nof_tet_auglag": lambda: contact_deck("tet4", symmetric=False, ctype=_NOF, laugon="AUGLAG", press=0.1),
    "press_nof_hex_two_pass": lambda: contact_deck("hex8", symmetric=False, ctype=_NOF, two_pass=True),
    "press_nof_hex_friction": lambda: contact_deck("hex8", symmetric=False, ctype=_NOF, laugon="AUGLAG",
                                                   slide=0.1, extra=_FRICTION),
}
