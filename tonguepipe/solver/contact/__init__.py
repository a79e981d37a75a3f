"""Contact in the bundled solver: FEBio 4.11's contact interfaces between surfaces of the mesh.

``ContactSet`` holds a deck's interfaces (``build(model)``) and is what the mechanics sees: at every
evaluation :meth:`ContactSet.evaluate` projects the surfaces at the current positions (FEBio's Update) and
returns the contact forces, with the internal-force sign (FEBio adds the opposite to its residual), and the
contact stiffness (FEBio's blocks, in the full 3·n_nodes dof space); after a converged iteration
:meth:`ContactSet.augment` does FEBio's augmentations. :meth:`ContactSet.outputs` gives the per-node
contact pressure, gap and traction and the contact area and force of each interface (docs/solver.md).

Interfaces: ``sliding-elastic`` (sliding_elastic.py).
"""

from __future__ import annotations

import numpy as np
from scipy import sparse

from ..fe_model import FebInputError, FEModel
from .geometry import shape
from .sliding_elastic import SlidingElastic, Surface

KINDS = {"sliding-elastic": SlidingElastic}


class ContactSet:
    """The contact interfaces of one model and their state (projections, multipliers) across the run."""

    def __init__(self, model: FEModel, interfaces: list):
        self.model = model
        self.interfaces = interfaces
        self._attached = False
        self.augmented = any(getattr(c, "augmented", False) for c in interfaces)

    def __len__(self) -> int:
        return len(self.interfaces)

    # ------------------------------------------------------------------ set-up
    def attach(self, mech) -> None:
        """FEBio's Activate, once: the auto penalties (the materials' tangents at F = I) and the first
        projection at the reference state."""
        if self._attached:
            return
        self._attached = True
        for c in self.interfaces:
            if c.params.get("auto_penalty", False):
                for s in (c.primary, c.secondary):
                    s.auto_eps = auto_penalty(self.model, mech, s)
            c.update(self.model.X)

    # ------------------------------------------------------------------ evaluation
    def evaluate(self, x: np.ndarray, want_K: bool):
        """(f (n_nodes, 3) contact forces with the internal-force sign, C (3n, 3n) COO stiffness or None)."""
        n = len(x)
        f = np.zeros((n, 3))
        rows, cols, vals = [], [], []
        for c in self.interfaces:
            c.update(x)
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
        for c in self.interfaces:
            ok, lines = c.augment(naug, x)
            conv = ok and conv
            text += lines
        return conv, text

    # ------------------------------------------------------------------ state for retries
    def snapshot(self):
        return [[{k: v.copy() for k, v in vars(st).items()} for st in c.state] for c in self.interfaces]

    def restore(self, snap) -> None:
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
        return [interface_outputs(c, x, len(x)) for c in self.interfaces]


def interface_outputs(c, x: np.ndarray, n_nodes: int) -> dict:
    ss = c.primary
    p = c.point_pressure(0)
    g = c.point_gap(0)
    st = c.state[0]
    tr = -p[..., None] * st.nu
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
