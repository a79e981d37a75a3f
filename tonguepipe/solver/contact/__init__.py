"""Contact in the bundled solver: FEBio 4.11's contact interfaces between surfaces of the mesh.

``ContactSet`` holds a deck's interfaces (``build(model)``) and is what the mechanics sees: at every
evaluation :meth:`ContactSet.evaluate` projects the surfaces at the current positions (FEBio's Update) and
returns the contact forces, with the internal-force sign (FEBio adds the opposite to its residual), and the
contact stiffness (FEBio's blocks, in the full 3·n_nodes dof space); after a converged iteration
:meth:`ContactSet.augment` does FEBio's augmentations. :meth:`ContactSet.outputs` gives the per-node
contact pressure, gap and traction and the contact area and force of each interface (docs/solver.md).

Interfaces: ``sliding-elastic`` (sliding_elastic.py), ``tied-elastic`` (tied_elastic.py),
``sliding-facet-on-facet`` (facet_on_facet.py), ``sticky`` (sticky.py), ``tied-node-on-facet``
(tied_node_on_facet.py), ``sliding-node-on-facet`` (sliding_node_facet.py).
"""

from __future__ import annotations

import numpy as np
from scipy import sparse

from ..fe_model import FebInputError, FEModel
from .facet_on_facet import FacetOnFacet
from .geometry import shape
from .sliding_elastic import SlidingElastic, Surface
from .sliding_node_facet import SlidingNodeOnFacet
from .sticky import Sticky
from .tied_elastic import TiedElastic
from .tied_node_on_facet import TiedNodeOnFacet

KINDS = {"sliding-elastic": SlidingElastic, "tied-elastic": TiedElastic, "sliding-facet-on-facet": FacetOnFacet,
         "sticky": Sticky, "tied-node-on-facet": TiedNodeOnFacet, "sliding-node-on-facet": SlidingNodeOnFacet}


class ContactSet:
    """The contact interfaces of one model and their state (projections, multipliers) across the run."""

    def __init__(self, model: FEModel, interfaces: list):
        self.model = model
        self.interfaces = interfaces
        self.active: list = []               # the interfaces of the current analysis step (set_step)
        self._activated: set[int] = set()
        self._mech = None
        self.touched: set[str] = set()      # interfaces that have had a point in contact (failure_note)
        self._last = None                   # (x, f, C) of the last evaluation

    @property
    def augmented(self) -> bool:
        return any(getattr(c, "augmented", False) for c in self.active)

    def __len__(self) -> int:
        return len(self.interfaces)

    # ------------------------------------------------------------------ set-up
    def attach(self, mech) -> None:
        """The mechanics whose materials give the auto penalties."""
        self._mech = mech

    def set_step(self, i: int, x: np.ndarray) -> None:
        """The interfaces of analysis step i; one that becomes active is activated at x (FEBio's
        Activate: its auto penalties, from the materials' tangents at F = I, and its first projection)."""
        self.active = [c for c in self.interfaces if c.step is None or c.step == i]
        self._last = None
        for c in self.active:
            if id(c) in self._activated:
                continue
            self._activated.add(id(c))
            if c.params.get("auto_penalty", False):
                for s in (c.primary, c.secondary):
                    s.auto_eps = auto_penalty(self.model, self._mech, s)
            c.update(x)

    # ------------------------------------------------------------------ evaluation
    def evaluate(self, x: np.ndarray, want_K: bool):
        """(f (n_nodes, 3) contact forces with the internal-force sign, C (3n, 3n) COO stiffness or None)."""
        if self._last is not None and np.array_equal(x, self._last[0]) and (self._last[2] is not None or not want_K):
            return self._last[1], self._last[2]      # the same state again (a reform after the line search,
            # a record): FEBio does not update the contact there, and the projection would not change
        f, C = self._evaluate(x, want_K)
        self._last = (x.copy(), f, C)
        return f, C

    def _evaluate(self, x: np.ndarray, want_K: bool):
        n = len(x)
        f = np.zeros((n, 3))
        rows, cols, vals = [], [], []
        for c in self.active:
            c.update(x)
            if any((st.pme >= 0).any() for st in c.state):
                self.touched.add(c.name)
            for nodes, fe, ke in c.assemble(x, want_K):
                np.add.at(f, nodes, -fe)
                if ke is not None:
                    k, m = nodes.shape
                    dof = (3 * nodes[:, :, None] + np.arange(3)).reshape(k, 3 * m)
                    rows.append(np.repeat(dof, 3 * m, axis=1).ravel())
                    cols.append(np.tile(dof, (1, 3 * m)).ravel())
                    vals.append(ke.reshape(k, 3 * m, 3 * m).ravel())
        if not want_K:
            return f, None
        if not rows:
            return f, sparse.coo_matrix((3 * n, 3 * n))
        C = sparse.coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                              shape=(3 * n, 3 * n))
        return f, C

    def augment(self, naug: int, x: np.ndarray) -> tuple[bool, str]:
        """FEBio's FESolver::Augment over the interfaces: (all converged, the log text)."""
        conv, text = True, ""
        for c in self.active:
            ok, lines = c.augment(naug, x)
            conv = ok and conv
            text += lines
        if not conv:
            self._last = None      # the multipliers changed: the next evaluation is FEBio's UpdateModel
        return conv, text

    def failure_note(self) -> str:
        """For the message of a run that failed while surfaces were in contact: which interface, surfaces
        and penalty (a penalty far too stiff is the usual cause); "" when nothing touched."""
        notes = []
        for c in self.interfaces:
            if c.name in self.touched:
                eps = c.epsn * max(float(np.max(s.auto_eps)) for s in (c.primary, c.secondary))
                notes.append(f"contact {c.name!r} (surface {c.primary.name!r} on {c.secondary.name!r}, "
                             f"penalty up to {eps:g}) was in contact")
        return f"; {self.model.path}: " + "; ".join(notes) if notes else ""

    # ------------------------------------------------------------------ state for retries
    def snapshot(self):
        return [[{k: v.copy() for k, v in vars(st).items()} for st in c.state] for c in self.interfaces]

    def restore(self, snap) -> None:
        self._last = None
        for c, states in zip(self.interfaces, snap, strict=True):
            for st, saved in zip(c.state, states, strict=True):
                for k, v in saved.items():
                    setattr(st, k, v.copy())

    # ------------------------------------------------------------------ output
    def outputs(self, x: np.ndarray) -> list[dict]:
        """Per interface, at the state of the last evaluation: ``pressure``, ``gap`` (n_nodes,) and
        ``traction`` (n_nodes, 3) on the primary surface's nodes (FEBio's nodal projection of the point
        values, averaged over the facets that share a node; NaN off the surface), ``area`` (the area of
        the primary facets' points that press, FEBio's GetContactArea) and ``force`` (3,) (the resultant
        of the tractions on the primary surface, FEBio's m_Ft)."""
        return [interface_outputs(c, x, len(x)) for c in self.interfaces]   # inactive ones: their last state


    def facet_values(self, x: np.ndarray) -> dict:
        """FEBio's plot variables of the contact surfaces: surface name -> {"contact pressure" (nf,),
        "contact gap" (nf,), "contact traction" (nf, 3)}, each the average over the facet's points (the
        secondary surface's are its own points' in two-pass mode, zeros otherwise)."""
        out = {}
        for c in self.interfaces:
            for which, (ss, _ms) in enumerate(c.passes):
                p = c.point_pressure(which)
                out.setdefault(ss.name, {
                    "contact pressure": p.mean(axis=1), "contact gap": c.point_gap(which).mean(axis=1),
                    "contact traction": c.point_traction(which).mean(axis=1)})
        return out


    def surface_values(self, x: np.ndarray) -> dict:
        """:meth:`facet_values` plus, per surface, ``contact area`` (FEBio's GetContactArea: the area of
        its points whose pressure m_Ln > 0) and ``max contact gap`` (the largest |gap| of its points)."""
        out = self.facet_values(x)
        for c in self.interfaces:
            if getattr(c, "nodal_data", False):    # FEBio's log reads the facets' material points, which a
                nf = len(c.primary.conn)            # node-based interface (sticky, tied-node-on-facet) leaves 0
                out[c.primary.name] = {"contact pressure": np.zeros(nf), "contact gap": np.zeros(nf),
                                       "contact area": 0.0, "max contact gap": 0.0}
                continue
            for which, (ss, _ms) in enumerate(c.passes):
                _, gr, gs = ss.points(x)
                dA = np.linalg.norm(np.cross(gr, gs), axis=-1) * ss.w
                out[ss.name].setdefault("contact area", float((dA * (c.point_pressure(which) > 0)).sum()))
                out[ss.name].setdefault("max contact gap", float(np.abs(c.point_gap(which)).max(initial=0.0)))
        return out


def interface_outputs(c, x: np.ndarray, n_nodes: int) -> dict:
    ss = c.primary
    p = c.point_pressure(0)
    g = c.point_gap(0)
    tr = c.point_traction(0)
    out = {"name": c.name, "type": c.kind, "surface": ss.name}
    for key, v in (("pressure", p), ("gap", g), ("traction", tr)):
        nodal = _to_nodes(ss, v)                     # (nf, nen, ...) FEBio's project_to_nodes per facet
        acc = np.zeros((n_nodes,) + v.shape[2:])
        cnt = np.zeros(n_nodes)
        np.add.at(acc, ss.conn, nodal)
        np.add.at(cnt, ss.conn, 1.0)
        with np.errstate(invalid="ignore", divide="ignore"):
            val = acc / cnt.reshape((-1,) + (1,) * (acc.ndim - 1))
        out[key] = val
        out[key + "_facets"] = nodal
    r, gr, gs = ss.points(x)
    dA = np.linalg.norm(np.cross(gr, gs), axis=-1) * ss.w
    out["area"] = float((dA * (p > 0)).sum())
    out["force"] = np.einsum("fq,fqi->i", dA, tr)
    out["pressure_faces"] = p.mean(axis=1)          # FEBio's plot/log "contact pressure" per facet
    out["gap_faces"] = g.mean(axis=1)
    return out


def _to_nodes(ss: Surface, v: np.ndarray) -> np.ndarray:
    """FEBio's project_to_nodes of point values (nf, ngp, ...) on facets with as many points as nodes:
    the inverse of the rule's shape-function matrix H (ngp × nen)."""
    Hi = np.linalg.inv(ss.H)
    return np.einsum("aq,fq...->fa...", Hi, v)


def build(model: FEModel) -> ContactSet:
    """The ContactSet of a model's <Contact> section; FebInputError names the deck and the surface for a
    surface that is missing, empty, of mixed or unsupported facet types."""
    out = []
    for cd in model.contacts:
        prim = _surface(model, cd, cd.primary, flip=cd.params.get("flip_primary", False))
        sec = _surface(model, cd, cd.secondary, flip=cd.params.get("flip_secondary", False))
        c = KINDS[cd.type](cd.name, prim, sec, cd.params)
        c.params = cd.params
        c.step = cd.step
        if hasattr(c, "bind"):       # an interface that needs the reference configuration
            c.bind(model)
        out.append(c)
    return ContactSet(model, out)


def _surface(model: FEModel, cd, name: str, *, flip: bool) -> Surface:
    facets = model.surfaces.get(name)
    where = f"{model.path}: contact {cd.name!r}"
    if facets is None:
        raise FebInputError(f"{where}: surface {name!r} is not defined")
    if not len(facets):
        raise FebInputError(f"{where}: surface {name!r} has no facets")
    sizes = {len(f) for f in facets}
    if len(sizes) > 1 or sizes - {3, 4}:
        raise FebInputError(f"{where}: surface {name!r}: the bundled solver's contact takes tri3 or quad4 "
                            f"facets of one type (facets of {sorted(sizes)} nodes)")
    conn = np.array(facets, dtype=np.int64)
    if flip:                   # FESurface::Invert: tri3 swaps nodes 1, 2; quad4 swaps 1, 3
        conn = conn[:, [0, 2, 1]] if conn.shape[1] == 3 else conn[:, [0, 3, 2, 1]]
    return Surface(name, "tri3" if conn.shape[1] == 3 else "quad4", conn)


def auto_penalty(model: FEModel, mech, s: Surface) -> np.ndarray:
    """FEBio's FEContactInterface::AutoPenalty per facet: E_n·A/V (0 where the facet bounds no element)."""
    from .. import elements

    X = model.X
    owner = _parent_elements(model, s.conn)
    out = np.zeros(len(s.conn))
    Hr, Hs, w = s.Hr, s.Hs, s.w
    xe = X[s.conn]
    area = np.einsum("q,fq->f", w, np.linalg.norm(np.cross(np.einsum("qa,fai->fqi", Hr, xe),
                                                            np.einsum("qa,fai->fqi", Hs, xe)), axis=-1))
    _, hr0, hs0 = shape(s.ftype, np.array([0.0]), np.array([0.0]))   # CoBaseVectors0 at (0, 0)
    n0 = np.cross(np.einsum("a,fai->fi", hr0[0], xe), np.einsum("a,fai->fi", hs0[0], xe))
    n0 /= np.linalg.norm(n0, axis=1, keepdims=True)
    cache = {}
    for f, (di, e) in enumerate(owner):
        if di < 0:
            continue
        dom = model.domains[di]
        md = model.materials[dom.material]
        if md.kind == "rigid":
            E = float(md.tree.params.get("E", (1.0, None))[0])
            v = float(md.tree.params.get("v", (0.0, None))[0])
            En = E / (1.0 - v * v)
        else:
            key = (di, e)
            if key not in cache:
                cache[key] = mech.reference_tangent(di, e)
            En = normal_modulus(cache[key], n0[f])
        _, w0 = elements.reference_gradients(X[dom.conn[e:e + 1]], dom.elem_type)
        V = float(w0.sum())
        out[f] = 0.0 if V == 0 or En == 0 else En * area[f] / V
    return out


_VOIGT = [(0, 0), (1, 1), (2, 2), (0, 1), (1, 2), (0, 2)]


def normal_modulus(c: np.ndarray, n: np.ndarray) -> float:
    """FEBio's 1/(n·(S ⋅ n ⋅ n)·n) with S the inverse of the 6×6 Voigt matrix of 𝕔 (tens4ds::inverse,
    no shear factors) read back as a symmetric 4th-order tensor."""
    C6 = np.array([[c[i, j, k, l] for k, l in _VOIGT] for i, j in _VOIGT])
    S6 = np.linalg.inv(C6)
    V = np.zeros((3, 3), dtype=np.int64)
    for a, (i, j) in enumerate(_VOIGT):
        V[i, j] = V[j, i] = a
    S = S6[V[:, :, None, None], V[None, None, :, :]]
    return 1.0 / float(np.einsum("i,j,k,l,ijkl->", n, n, n, n, S))


def _parent_elements(model: FEModel, conn: np.ndarray) -> list[tuple[int, int]]:
    """(domain, element) of the first element (global order) that has every node of each facet."""
    facet_sets = [frozenset(f.tolist()) for f in conn]
    need = set().union(*facet_sets) if facet_sets else set()
    by_node: dict[int, list[tuple[int, int]]] = {}
    for di, d in enumerate(model.domains):
        for e, row in enumerate(d.conn.tolist()):
            for nd in row:
                if nd in need:
                    by_node.setdefault(nd, []).append((di, e))
    out = []
    for fs in facet_sets:
        first = min(fs, key=lambda nd: len(by_node.get(nd, [])))
        hit = (-1, -1)
        for di, e in by_node.get(first, []):
            if fs <= set(model.domains[di].conn[e].tolist()):
                hit = (di, e)
                break
        out.append(hit)
    return out
