"""Mechanics of the bundled solver: domains, kinematics, assembly (the interface between the physics and the solution driver).

FEBio 4.11's definitions (docs/design/febio-reference.md §1, §2, §4): spatial Cauchy stress and FEBio's spatial tangent 𝕔 (the
pressure terms p(I⊗I − 2𝕀) + J U″ I⊗I included), plus the geometric (initial-stress) stiffness; residual and
stiffness integrated in the current configuration; tet4 with one Gauss point (it locks, as FEBio's does); hex8
with 2×2×2 points, three-field for uncoupled materials (FEBio's default). FEBio's (inconsistent) coupled
active-contraction tangent is the default, so the assembled K is symmetric, as with FEBio's
``symmetric_stiffness``; ``ActiveSpec.consistent_tangent=True`` gives the exact, non-symmetric one
(``Mechanics.symmetric`` then is False).

Interface (docs/solver.md):
    mech = Mechanics(X, domains, free, prescribed=None)
    f = mech.internal_force(u, ascl)                 # (n_nodes, 3); FEBio's residual is R = f_ext − f
    K_ff, K_fp = mech.stiffness(u, ascl)             # CSR, free dofs node-major (np.flatnonzero(free.ravel()))
    out = mech.element_output(u, ascl)               # per domain {"stress": (m, 6) [xx,yy,zz,xy,yz,xz], "J": (m,)}
Backward-compatible extras: ``force_and_stiffness(u, ascl) -> (f, K_ff, K_fp)`` (one pass, cheaper than two
calls), ``backend="auto"|"numba"|"numpy"`` (auto = numba when importable; numpy is the reference path the
tests compare against), the attributes ``free_dofs``, ``prescribed_dofs``, ``n_free``, ``n_prescribed``,
``symmetric``.
UT4 (backward-compatible extension): ``Domain(..., formulation="ut4", ut4_alpha=0.05, ut4_iso_stab=False,
ut4_node_fibre=None)`` on tet4 is FEBio's ``ut4-solid`` (nodally integrated tet with α-stabilisation, see
``elements.UT4Patch``; numpy path for both backends). The nodal material points take their fibre from the
first element at the node unless ``ut4_node_fibre`` (3,) is given: FEBio 4.11 ignores ``mat_axis`` at the
UT4 nodes (docs/design/deck-conventions.md §5), so to reproduce it pass the unrotated local fibre (e.g. (1, 0, 0)).
``ascl[d]`` is domain d's activation scale (float or (m,) array); domains without active contraction ignore it.
Threads: numba kernels run single-threaded unless ``threads`` > 1 (``SolveOptions.threads`` passes it; the
dispatcher runs one solve per core).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import numpy as np
from scipy import sparse

from . import elements
from .elements import NegativeJacobian
from .materials import layout as material_layout
from .materials import registry, response, trans_iso, uncoupled
from .materials.base import Law, Placement, Points, StepContext
from .materials.registry import bulk_modulus
from .materials.tensors import dev, to_voigt6
from .pressure_lagrange import PressureLagrange

_ATTEMPTS = itertools.count(1)   # step attempts, unique over every Mechanics (laws key trial state on them)

__all__ = ["ActiveSpec", "MaterialSpec", "Domain", "KernelDomain", "Mechanics", "NegativeJacobian"]


@dataclass
class ActiveSpec:
    """FEBio's active_contraction block (Guccione); ``uncoupled`` selects 'uncoupled active_contraction'."""

    Tmax: float = 1.0                 # peak isometric tension at full activation, MPa
    ca0: float = 1.0                  # peak intracellular calcium concentration, µM
    camax: float = 0.0                # maximum calcium concentration, µM (≤ 0: ca0, FEBio's rule)
    beta: float = 0.0                 # shape of the length-tension curve (1/µm)
    l0: float = 0.0                   # sarcomere length below which there is no tension, µm
    refl: float = 0.0                 # unloaded sarcomere length, µm (λ̃·refl is the current one)
    uncoupled: bool = False           # True: 'uncoupled active_contraction' (deviatoric stress)
    consistent_tangent: bool = False  # True: the coupled law's consistent tangent, not FEBio's default


@dataclass
class MaterialSpec:
    """One material of the numba fast path: kind 'mooney-rivlin' | 'trans-iso-mooney-rivlin' | 'neo-hookean'
    (``registry.Kernel.kind`` of FEBio's Mooney-Rivlin, trans iso Mooney-Rivlin, neo-Hookean) and the
    registry's parameters of that class, by name (MPa); ``materials/layout.pack`` makes the kernels' vector."""

    kind: str
    c1: float = 0.0                   # Mooney-Rivlin: the Ĩ1 coefficient, MPa
    c2: float = 0.0                   # Mooney-Rivlin: the Ĩ2 coefficient, MPa
    k: float = 0.0                    # bulk modulus of the uncoupled laws, MPa
    pressure_model: str = "default"   # FEBio's volumetric energy U(J) (``uncoupled.PRESSURE_MODELS``)
    c3: float = 0.0                   # fibre: exponential stress scale, MPa (0: FEBio's toe rule)
    c4: float = 0.0                   # fibre: exponential rate (dimensionless)
    c5: float = 0.0                   # fibre: modulus of the linear part, MPa
    lam_max: float = 1.0              # fibre: stretch where the linear part starts
    E: float = 0.0                    # neo-Hookean: Young's modulus, MPa
    v: float = 0.0                    # neo-Hookean: Poisson's ratio
    active: ActiveSpec | None = None  # trans iso: the active contraction, or None


@dataclass
class Domain:
    """A set of elements of one type and one material (FEBio SolidDomain).

    conn (m, nen) int 0-based in FEBio node order; fibres (m, 3) unit reference fibres a0 (Q applied) or None;
    formulation "auto" (FEBio's default), "displacement", "three-field" or "ut4" (tet4; ut4_* options).
    """

    name: str
    elem_type: str
    conn: np.ndarray
    material: MaterialSpec
    fibres: np.ndarray | None = None
    formulation: str = "auto"
    ut4_alpha: float = 0.05
    ut4_iso_stab: bool = False
    ut4_node_fibre: np.ndarray | None = None
    axes: np.ndarray | None = None          # law domains: (m, 3, 3) element local axes (mat_axis), or None
    elem_fibres: np.ndarray | None = None   # law domains: (m, 3) fiber ElementData (type="user"/"map")
    elem_maps: dict = field(default_factory=dict)  # law domains: named ElementData, name -> (m, ...) values
    pressure_lagrange: PressureLagrange | None = None   # three-field with FEBio's augmented Lagrangian
    _prep: dict = field(default_factory=dict, repr=False, compare=False)


def _check_domain(d: Domain, n_nodes: int) -> None:
    """Clear one-line errors for bad domain input."""
    if d.elem_type not in ("tet4", "hex8"):
        raise ValueError(f"domain {d.name!r}: unsupported element type {d.elem_type!r} (tet4, hex8)")
    nen = elements.nodes_per_element(d.elem_type)
    if d.conn.ndim != 2 or d.conn.shape[1] != nen:
        raise ValueError(f"domain {d.name!r}: conn must be (m, {nen}), got {d.conn.shape}")
    if d.conn.size and (d.conn.min() < 0 or d.conn.max() >= n_nodes):
        raise ValueError(f"domain {d.name!r}: node index out of range 0..{n_nodes - 1}")
    if is_law(d.material):
        if d.material.uncoupled and not bulk_modulus(d.material.node) > 0:
            raise ValueError(f"domain {d.name!r}: uncoupled material needs k > 0")
        return
    if d.material.kind not in response.KINDS:
        raise ValueError(f"domain {d.name!r}: unknown material kind {d.material.kind!r}")
    if response.is_uncoupled(d.material) and not d.material.k > 0:
        raise ValueError(f"domain {d.name!r}: uncoupled material needs k > 0")
    if d.material.kind in material_layout.FIBRE_KINDS:
        if d.fibres is None or np.shape(d.fibres) != (len(d.conn), 3):
            raise ValueError(f"domain {d.name!r}: trans-iso material needs fibres (m, 3)")


class _Pattern:
    """CSR sparsity of K_ff and K_fp, built once, plus per-node-pair scatter positions.

    Unique node pairs p = (r, c) over all elements; dof entry (3r+i, 3c+j) of pair p has position
    pos_ff[9p + 3i + j] in K_ff.data (−1 if not both free) and pos_fp[...] in K_fp.data.
    """

    def __init__(self, n_nodes: int, conns: list[np.ndarray], free: np.ndarray, presc: np.ndarray,
                 extra_pairs: list[tuple[np.ndarray, np.ndarray]] = ()):
        keys = [(c[:, :, None].astype(np.int64) * n_nodes + c[:, None, :]).ravel() for c in conns]
        keys += [r.astype(np.int64) * n_nodes + c for r, c in extra_pairs]  # e.g. UT4 node stars
        allkeys = np.concatenate(keys) if keys else np.zeros(0, np.int64)
        upairs, inv = np.unique(allkeys, return_inverse=True)
        self.n_nodes = n_nodes
        self.upairs = upairs
        self.pair_index = []
        start = 0
        for c in conns:
            m, nen = c.shape
            self.pair_index.append(inv[start : start + m * nen * nen].reshape(m, nen, nen).astype(np.int64))
            start += m * nen * nen
        r = upairs // n_nodes
        cc = upairs % n_nodes
        rdof = (3 * r[:, None, None] + np.arange(3)[None, :, None]) + 0 * np.arange(3)[None, None, :]
        cdof = (3 * cc[:, None, None] + np.arange(3)[None, None, :]) + 0 * np.arange(3)[None, :, None]
        rdof = rdof.ravel()
        cdof = cdof.ravel()
        freef = free.ravel()
        prescf = presc.ravel()
        feq = np.full(3 * n_nodes, -1, np.int64)
        feq[freef] = np.arange(int(freef.sum()))
        peq = np.full(3 * n_nodes, -1, np.int64)
        peq[prescf] = np.arange(int(prescf.sum()))
        self.n_free = int(freef.sum())
        self.n_presc = int(prescf.sum())
        self.pos_ff, self.K_ff_shape = self._csr(feq[rdof], feq[cdof], self.n_free, self.n_free, "ff")
        self.pos_fp, self.K_fp_shape = self._csr(feq[rdof], peq[cdof], self.n_free, self.n_presc, "fp")

    def _csr(self, rows, cols, nr, nc, tag):
        ok = (rows >= 0) & (cols >= 0)
        idx = np.flatnonzero(ok)
        key = rows[idx] * max(nc, 1) + cols[idx]
        order = np.argsort(key, kind="stable")
        pos = np.full(len(rows), -1, np.int64)
        pos[idx[order]] = np.arange(len(idx))
        srows = rows[idx[order]]
        indptr = np.zeros(nr + 1, np.int64)
        np.cumsum(np.bincount(srows, minlength=nr), out=indptr[1:])
        setattr(self, f"indices_{tag}", cols[idx[order]].astype(np.int32))
        setattr(self, f"indptr_{tag}", indptr.astype(np.int32 if len(idx) < 2**31 else np.int64))
        setattr(self, f"nnz_{tag}", len(idx))
        return pos, (nr, nc)

    def pair_positions(self, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        """Positions (k, 3, 3) in [K_ff.data | K_fp.data] of the 3×3 blocks of node pairs (rows, cols); −1 none."""
        p = np.searchsorted(self.upairs, rows.astype(np.int64) * self.n_nodes + cols)
        ij = 3 * np.arange(3)[:, None] + np.arange(3)[None, :]
        return self._comb()[9 * p[:, None, None] + ij[None]]

    def _comb(self) -> np.ndarray:
        if not hasattr(self, "_comb_arr"):
            self._comb_arr = np.where(
                self.pos_ff >= 0, self.pos_ff, np.where(self.pos_fp >= 0, self.nnz_ff + self.pos_fp, -1)
            )
        return self._comb_arr

    def combined_map(self, d: int) -> np.ndarray:
        """int32/int64 (m, (3nen)²) positions of domain d's element entries in [K_ff.data | K_fp.data] (−1 none).

        Built lazily once; the numba scatter reads it sequentially (faster than going through node pairs).
        """
        if not hasattr(self, "_cmaps"):
            self._cmaps = {}
        if d not in self._cmaps:
            comb = self._comb()
            big = self.nnz_ff + self.nnz_fp >= 2**31 - 1
            comb = comb.astype(np.int64 if big else np.int32)
            pi = self.pair_index[d]
            m, nen, _ = pi.shape
            ij = 3 * np.arange(3)[:, None] + np.arange(3)[None, :]
            cm = np.empty((m, 3 * nen, 3 * nen), dtype=comb.dtype)
            for a in range(nen):  # per node row block: keeps the int64 temporaries small
                idx = 9 * pi[:, a, None, :, None] + ij[None, :, None, :]  # (m, i, b, j)
                cm[:, 3 * a : 3 * a + 3, :] = comb[idx].reshape(m, 3, 3 * nen)
            self._cmaps[d] = cm.reshape(m, -1)
        return self._cmaps[d]

    def matrices(self, data_ff: np.ndarray, data_fp: np.ndarray):
        """Wrap filled data arrays as CSR matrices (no copies of the pattern arrays)."""
        K_ff = sparse.csr_matrix((data_ff, self.indices_ff, self.indptr_ff), shape=self.K_ff_shape)
        K_fp = sparse.csr_matrix((data_fp, self.indices_fp, self.indptr_fp), shape=self.K_fp_shape)
        return K_ff, K_fp


@dataclass(frozen=True)
class KernelDomain:
    """The arrays the numba element kernels (kernels.py) need of one domain, made once by
    :meth:`Mechanics.kernel_domain`: the kernels read nothing else of a Mechanics, so what a domain is
    made of (its setup dict, its material description) can change without the kernels knowing.

    ``numpy_path``: the kernels do not handle this domain (UT4 node stars, numpy-framework laws) and
    hand it back to :meth:`Mechanics.add_domain_numpy`; the other fields are then unused.
    """

    conn: np.ndarray          # (m, nen) int64 node indices
    G: np.ndarray             # (m, ngp, nen, 3) reference shape-function gradients
    w0: np.ndarray            # (m, ngp) reference integration weights (detJ0 · w)
    a0: np.ndarray            # (m, 3) unit reference fibres (zeros without a fibre)
    kind: int                 # the law code of materials.layout.pack
    prm: np.ndarray           # the law's parameter vector (materials.layout slots)
    three_field: bool         # FEBio's three-field (uncoupled) formulation
    numpy_path: bool


class Mechanics:
    """Internal force, tangent stiffness and element output of a set of domains (see module docstring)."""

    def __init__(
        self,
        X: np.ndarray,
        domains: list[Domain],
        free: np.ndarray,
        prescribed: np.ndarray | None = None,
        *,
        backend: str = "auto",
        surface_facets: list[np.ndarray] = (),
        curve=None,
        springs: list = (),
        threads: int = 1,
    ):
        self.X = np.ascontiguousarray(X, dtype=float)
        n = len(self.X)
        self.n_nodes = n
        self.free = np.asarray(free, dtype=bool).reshape(n, 3)
        self.prescribed = (
            np.zeros((n, 3), bool) if prescribed is None else np.asarray(prescribed, bool).reshape(n, 3)
        )
        if (self.free & self.prescribed).any():
            raise ValueError("a dof cannot be both free and prescribed")
        if backend not in ("auto", "numba", "numpy"):
            raise ValueError(f"unknown backend {backend!r} (auto, numba, numpy)")
        if backend == "auto":
            backend = "numba" if _kernels_available() else "numpy"
        self.backend = backend
        self.domains = list(domains)
        self.time = (0.0, 0.0)      # (t, dt) of the evaluations: set_time()
        self.attempt = next(_ATTEMPTS)  # the step attempt of the evaluations (set_time starts a new one)
        self.newmark = (0.25, 0.5)  # the solver's Newmark β, γ (FEBio's viscous-solid tangents)
        for d in self.domains:
            _check_domain(d, n)
            self._prepare(d)
        self._kernel_domains: dict[int, KernelDomain] = {}
        self.free_dofs = np.flatnonzero(self.free.ravel())
        self.prescribed_dofs = np.flatnonzero(self.prescribed.ravel())
        self.n_free = len(self.free_dofs)
        self.n_prescribed = len(self.prescribed_dofs)
        self.symmetric = not any(
            not is_law(d.material) and d.material.active is not None and d.material.active.consistent_tangent
            and not d.material.active.uncoupled for d in self.domains
        )
        extra = [(d._prep["ut4"].pair_rows, d._prep["ut4"].pair_cols) for d in self.domains if "ut4" in d._prep]
        for c in surface_facets:   # node pairs of the facets of follower surface loads
            extra.append((np.repeat(c, c.shape[1], axis=1).ravel(), np.tile(c, (1, c.shape[1])).ravel()))
        self.springs = list(springs)   # discrete.SpringSet: node-pair springs (the Discrete section)
        for sp in self.springs:
            c = sp.conn
            extra.append((np.repeat(c, 2, axis=1).ravel(), np.tile(c, (1, 2)).ravel()))
        self.curve = curve         # lc id, t -> value (load curves of surface loads)
        self.contacts = None       # contact.ContactSet (set_contacts): contact forces and stiffness
        self.surface_loads: list = []
        self.constraint_sets: list = []   # the step's surface constraints (constraints.LinearConstraintSet)
        self.surface_force = None  # (n_nodes, 3) the surface loads of the last evaluation (logSolve)
        self.pattern = _Pattern(n, [d._prep["conn"] for d in self.domains], self.free, self.prescribed, extra)
        if backend == "numba":
            from . import kernels

            kernels.set_threads(threads)
            self._kernels = kernels

    # ------------------------------------------------------------------ setup
    def _prepare(self, d: Domain) -> None:
        conn = np.ascontiguousarray(d.conn, dtype=np.int64)
        G, w0 = elements.reference_gradients(self.X[conn], d.elem_type)
        mat = d.material
        if is_law(mat):
            self._prepare_law(d, conn, G, w0)
            return
        unc = response.is_uncoupled(mat)
        a0 = reference_fibres(d)
        d._prep = {
            "conn": conn,
            "G": np.ascontiguousarray(G),
            "w0": np.ascontiguousarray(w0),
            "a0": a0,
            "formulation": elements.resolve_formulation(d.formulation, d.elem_type, unc),
            "pm": uncoupled.pressure_model_code(mat.pressure_model) if unc else 0,
            "c3eff": trans_iso.effective_c3(mat.c3, mat.c4, mat.c5, mat.lam_max),
        }
        if d._prep["formulation"] == "ut4":
            d._prep["ut4"] = elements.UT4Patch(conn, G[:, 0], w0[:, 0], len(self.X))

    def _prepare_law(self, d: Domain, conn, G, w0) -> None:
        """A domain of a numpy law: the point data its valuators read, its history state."""
        law = d.material
        m, ngp = w0.shape
        Xe = self.X[conn]
        N = elements.shape_values(d.elem_type)
        rep = np.repeat(np.arange(m), ngp)
        P = {
            "conn": conn, "G": np.ascontiguousarray(G), "w0": np.ascontiguousarray(w0), "a0": None,
            "formulation": elements.resolve_formulation(d.formulation, d.elem_type, law.uncoupled),
            "law": law, "Xe": Xe[rep], "X0": np.einsum("qa,mai->mqi", N, Xe).reshape(-1, 3),
            "Q": None if d.axes is None else np.ascontiguousarray(d.axes[rep]),
            "fib": None if d.elem_fibres is None else np.ascontiguousarray(d.elem_fibres[rep]),
            "state": {}, "F_prev": np.broadcast_to(np.eye(3), (m * ngp, 3, 3)).copy(),
            "maps": {k: np.ascontiguousarray(np.asarray(v)[rep]) for k, v in d.elem_maps.items()},
        }
        P["upper_ke"] = any(getattr(x, "febio_upper_ke", False) for x in law.walk())
        if law.uncoupled:
            P["k"] = bulk_modulus(law.node)
            # FEBio's default pressure model is the class's (Holzapfel-Gasser-Ogden: Abaqus (GOH))
            pm_default = getattr(registry.info(law.node.type), "params", {}).get("pressure_model")
            P["pm"] = uncoupled.pressure_model_code(law.node.params.get(
                "pressure_model", (pm_default.default if pm_default else "default",))[0])
        d._prep = P
        if P["formulation"] == "ut4":
            P["ut4"] = elements.UT4Patch(conn, G[:, 0], w0[:, 0], len(self.X))
        law.init_state_tree(self._points(d, P["F_prev"]))

    def _points(self, d: Domain, F: np.ndarray, *, nodal: bool = False) -> Points:
        """The material points of a law domain at F (m·ngp, 3, 3); ``nodal``: UT4 node points (no geometry)."""
        P = d._prep
        t, dt = self.time
        if nodal:
            return Points(F, t=t, dt=dt, state={})
        return Points(F, t=t, dt=dt, state=P["state"],
                      place=Placement(Q=P["Q"], X0=P["X0"], Xe=P["Xe"], fibre=P["fib"], maps=P["maps"]),
                      step=StepContext(F_prev=P["F_prev"], newmark=self.newmark, attempt=self.attempt))

    def _law_response(self, d: Domain, F: np.ndarray, want_K: bool, *, deviatoric: bool, nodal: bool = False):
        """σ and 𝕔 of a law domain's points: total (pointwise pressure for uncoupled laws) or deviatoric."""
        law = d.material
        s, c = law.stress_tangent(self._points(d, F, nodal=nodal), want_K)
        if deviatoric or not law.uncoupled:
            return s, c
        P = d._prep
        J = np.linalg.det(F)
        if not want_K:
            return s + uncoupled.dU(J, P["k"], P["pm"])[..., None, None] * np.eye(3), None
        return uncoupled.add_pressure(s, c, J, P["k"], P["pm"])

    def set_surface_loads(self, loads: list) -> None:
        """The surface loads of the current step (their facets must have been given at construction)."""
        self.surface_loads = list(loads)

    def add_surface_loads(self, x: np.ndarray, want_K: bool, f: np.ndarray, data: np.ndarray) -> None:
        """Discrete springs add to f_int and K as they are. Surface loads enter as −f_ext in the internal
        force and with FEBio's K (−∂f_ext/∂x) in the stiffness, so the Newton driver sees FEBio's residual
        R = f_nodal + f_surface − f_int."""
        t = self.time[0]
        for sp in self.springs:    # springs are internal forces: f_int and K as they are
            self._add_pairs(sp.conn, *sp.forces(self.X, x, t, want_K), f, data)
        self.surface_force = np.zeros_like(f) if self.surface_loads else None
        for ld in self.surface_loads:
            fe, Ke = ld.forces(self.X, x, self.curve, t, want_K)
            np.add.at(f, ld.conn, -fe)
            np.add.at(self.surface_force, ld.conn, fe)
            if Ke is not None:   # (nf, a, i, b, j) -> (nf, a, b, i, j)
                self._add_pairs(ld.conn, None, np.transpose(Ke, (0, 1, 3, 2, 4)), None, data)

    def _add_pairs(self, conn, fe, Ke, f, data) -> None:
        """Add the nodal forces fe (n, nen, 3) into f and the 3×3 blocks Ke (n, nen, nen, 3, 3) of node
        groups conn (n, nen) into data."""
        if fe is not None:
            np.add.at(f, conn, fe)
        if Ke is None:
            return
        nf, nen = conn.shape
        rows = np.repeat(conn, nen, axis=1).ravel()
        cols = np.tile(conn, (1, nen)).ravel()
        pos = self.pattern.pair_positions(rows, cols).reshape(nf, nen, nen, 3, 3)
        ok = pos >= 0
        np.add.at(data, pos[ok], Ke[ok])

    def set_contacts(self, contacts, *, symmetric: bool) -> None:
        """The contact interfaces (contact.ContactSet) whose forces and stiffness join every evaluation;
        ``symmetric``: the solve keeps only one triangle (FEBio's symmetric matrix, equations in node order)."""
        self.contacts = contacts if contacts is not None and len(contacts) else None
        self._contact_symmetric = symmetric

    def _with_contact(self, u, f, K_ff=None, K_fp=None):
        """Add the contacts' forces (internal-force sign) and stiffness at u (their projection is updated)."""
        if self.contacts is None:
            return f, K_ff, K_fp
        fc, C = self.contacts.evaluate(self.X + u, K_ff is not None)
        f = f + fc
        if C is None:
            return f, K_ff, K_fp
        C = C.tocsr()
        C_ff = C[self.free_dofs][:, self.free_dofs]
        if self._contact_symmetric:     # FEBio's symmetric matrix (CompactSymmMatrix) adds the lower
            C_ff = sparse.tril(C_ff) + sparse.tril(C_ff, -1).T    # triangle of every block, I >= J

        return f, (K_ff + C_ff).tocsr(), (K_fp + C[self.free_dofs][:, self.prescribed_dofs]).tocsr()

    def _with_constraints(self, u, f, K_ff=None, K_fp=None):
        """Add the step's surface constraints' forces (internal-force sign) and stiffness (constraints.py)."""
        if not self.constraint_sets:
            return f, K_ff, K_fp
        from .constraints import evaluate

        fc, C = evaluate(self.constraint_sets, u, K_ff is not None)
        if C is None:
            return f + fc, K_ff, K_fp
        C = C.tocsr()
        return (f + fc, (K_ff + C[self.free_dofs][:, self.free_dofs]).tocsr(),
                (K_fp + C[self.free_dofs][:, self.prescribed_dofs]).tocsr())

    def augmented(self) -> bool:
        """Whether a domain has augmentations to make (the three-field pressure's augmented Lagrangian)."""
        return any(d.pressure_lagrange is not None for d in self.domains)

    def augment_domains(self, naug: int, u: np.ndarray) -> tuple[bool, str]:
        """FEBio's domain augmentations at u (FESolver::Augment does them after contacts and constraints):
        (all converged, their log lines)."""
        x = self.X + self._check_u(u)
        conv, text = True, ""
        for d in self.domains:
            if d.pressure_lagrange is None:
                continue
            P = d._prep
            J = np.linalg.det(elements.deformation_gradient(x[P["conn"]], P["G"]))
            Jbar = (J * P["w0"]).sum(axis=1) / P["w0"].sum(axis=1)
            ok, t = d.pressure_lagrange.augment(naug, Jbar, _bulk_modulus(d))
            conv, text = ok and conv, text + t
        return conv, text

    def reference_tangent(self, di: int, e: int) -> np.ndarray:
        """𝕔 (3, 3, 3, 3) of domain di's material at F = I at the first point of element e (FEBio's
        AutoPenalty evaluates the material's tangent there). The domain's points are evaluated once."""
        d = self.domains[di]
        P = d._prep
        m, ngp = P["w0"].shape
        if "c_ref" not in P:
            F = np.broadcast_to(np.eye(3), (m * ngp, 3, 3)).copy()
            if "law" in P:
                _, c = self._law_response(d, F, True, deviatoric=False)
            else:
                a0 = None if P["a0"] is None else np.repeat(P["a0"], ngp, axis=0)
                _, c = response.total(_EffectiveSpec(d.material, P["c3eff"]), F, a0, 0.0)
            P["c_ref"] = np.asarray(c)
        return P["c_ref"][e * ngp]

    def set_time(self, t: float, dt: float) -> None:
        """The time and step of the next evaluations (laws with time, rate or history); each call starts a
        step attempt (laws that keep trial state from one evaluation to the next start it afresh)."""
        self.time = (float(t), float(dt))
        self.attempt = next(_ATTEMPTS)

    def commit(self, u) -> None:
        """A step converged at u: history laws store their state, rate laws the deformation (F_prev)."""
        x = self.X + self._check_u(u)
        for d in self.domains:
            P = d._prep
            if "law" not in P:
                continue
            F = elements.deformation_gradient(x[P["conn"]], P["G"]).reshape(-1, 3, 3)
            d.material.commit_tree(self._points(d, F))
            P["F_prev"] = F

    def history(self) -> list:
        """The committed history of the law domains (to carry into a Mechanics of the next analysis step)."""
        return [(d._prep.get("state"), d._prep.get("F_prev")) for d in self.domains]

    def restore_history(self, history: list) -> None:
        for d, (state, F_prev) in zip(self.domains, history, strict=True):
            if "law" in d._prep and state is not None:
                d._prep["state"], d._prep["F_prev"] = state, F_prev

    # ------------------------------------------------------------------ the kernels' interface
    def kernel_domain(self, di: int) -> KernelDomain:
        """Domain di as the numba kernels see it (made on first use, then kept)."""
        kd = self._kernel_domains.get(di)
        if kd is None:
            d = self.domains[di]
            P = d._prep
            if _numpy_only(d):
                kd = KernelDomain(P["conn"], P["G"], P["w0"], np.zeros((len(P["conn"]), 3)), 0,
                                  np.zeros(0), False, True)
            else:
                kind, prm = material_layout.pack(d.material, P["c3eff"])
                a0 = P["a0"] if P["a0"] is not None else np.zeros((len(P["conn"]), 3))
                kd = KernelDomain(P["conn"], P["G"], P["w0"], a0, kind, prm,
                                  P["formulation"] == "three-field", False)
            self._kernel_domains[di] = kd
        return kd

    def domain_ascl(self, ascl, di: int, m: int) -> np.ndarray:
        """The activation scale of domain di's m elements (ascl: one value per domain, or None: zero)."""
        a = 0.0 if ascl is None else ascl[di]
        return np.ascontiguousarray(np.broadcast_to(np.asarray(a, dtype=float), (m,)))

    # ------------------------------------------------------------------ numpy reference path
    def _domain_numpy(self, di: int, x: np.ndarray, ascl, want_K: bool):
        """Point quantities and element arrays of domain di: returns dict with fe, Ke, sigma, J."""
        d = self.domains[di]
        P = d._prep
        conn, G, w0 = P["conn"], P["G"], P["w0"]
        m, ngp = w0.shape
        F = elements.deformation_gradient(x[conn], G)
        J = np.linalg.det(F)
        bad = (J <= 0.0).any(axis=1)
        if bad.any():
            raise NegativeJacobian(int(bad.sum()), d.name)
        Finv = np.linalg.inv(F)
        g = np.einsum("mqaJ,mqJj->mqaj", G, Finv)
        dv = J * w0
        a0 = None if P["a0"] is None else np.broadcast_to(P["a0"][:, None, :], (m, ngp, 3))
        asc = np.broadcast_to(self.domain_ascl(ascl, di, m)[:, None], (m, ngp))
        mat = d.material
        flat = F.reshape(-1, 3, 3)
        a0f = None if a0 is None else a0.reshape(-1, 3)
        ascf = asc.reshape(-1)
        law = "law" in P
        spec = None if law else _EffectiveSpec(mat, P["c3eff"])
        K_dil = None
        if P["formulation"] == "three-field":
            if law:
                sd, cd = self._law_response(d, flat, want_K, deviatoric=True)
            else:
                sd, cd = response.deviatoric(spec, flat, a0f, ascf, tangent=want_K)
            k = _bulk_modulus(d)
            V = w0.sum(axis=1)
            Jbar = dv.sum(axis=1) / V
            pbar = uncoupled.dU(Jbar, k, P["pm"])
            kbar = uncoupled.ddU(Jbar, k, P["pm"])
            if d.pressure_lagrange is not None:     # FEBio: ep = Lk h'(J̄) + U'(J̄), k = U''(J̄) + Lk h''(J̄)
                dp, dk = d.pressure_lagrange.pressure_terms(Jbar)
                pbar, kbar = dp + pbar, kbar + dk
            sigma = sd.reshape(m, ngp, 3, 3) + elements.pressure_stress(pbar)
            c = None
            if want_K:
                c = cd.reshape(m, ngp, 3, 3, 3, 3) + elements.pressure_tangent_three_field(pbar)
                gh = np.einsum("mqai,mq->mai", g, dv)
                K_dil = (kbar / V, gh)
        else:
            if law:
                sigma, c = self._law_response(d, flat, want_K, deviatoric=False)
            else:
                sigma, c = response.total(spec, flat, a0f, ascf, tangent=want_K)
            sigma = sigma.reshape(m, ngp, 3, 3)
            c = None if c is None else c.reshape(m, ngp, 3, 3, 3, 3)
        s_int, c_int = sigma, c
        if P["formulation"] == "ut4":  # the element part carries α of the stress (α dev σ with iso_stab)
            alpha = float(d.ut4_alpha)
            if d.ut4_iso_stab:
                s_int = alpha * dev(sigma)
                c_int = None if c is None else alpha * (c - elements.cvol(c, sigma))
            else:
                s_int = alpha * sigma
                c_int = None if c is None else alpha * c
        fe, Ke = elements.element_arrays_numpy(s_int, c_int, g, dv, K_dil=K_dil, want_K=want_K)
        if Ke is not None and law and P.get("upper_ke"):   # FEBio keeps the upper triangle (ElementStiffness)
            nd = Ke.shape[1] * 3
            K2 = Ke.reshape(m, nd, nd)
            iu = np.triu_indices(nd, 1)
            K2[:, iu[1], iu[0]] = K2[:, iu[0], iu[1]]
            Ke = K2.reshape(Ke.shape)
        return {"fe": fe, "Ke": Ke, "sigma": sigma, "J": J}

    def _evaluate_numpy(self, u, ascl, want_K: bool):
        x = self.X + u
        f = np.zeros((self.n_nodes, 3))
        pat = self.pattern
        data = np.zeros(pat.nnz_ff + pat.nnz_fp)
        for di in range(len(self.domains)):
            self.add_domain_numpy(di, x, ascl, want_K, f, data)
        self.add_surface_loads(x, want_K, f, data)
        if not want_K:
            return f, None, None
        return (f,) + pat.matrices(data[: pat.nnz_ff], data[pat.nnz_ff :])

    def add_domain_numpy(self, di: int, x, ascl, want_K: bool, f: np.ndarray, data: np.ndarray) -> None:
        """Add domain di's internal forces into f and its stiffness into data = [K_ff.data | K_fp.data]."""
        d = self.domains[di]
        r = self._domain_numpy(di, x, ascl, want_K)
        np.add.at(f, d._prep["conn"], r["fe"])
        if want_K:
            cmap = self.pattern.combined_map(di).ravel()
            ok = cmap >= 0
            np.add.at(data, cmap[ok], r["Ke"].reshape(-1)[ok])
        if "ut4" in d._prep:
            self._add_ut4_nodal(di, x, ascl, want_K, f, data)

    def _add_ut4_nodal(self, di: int, x, ascl, want_K: bool, f: np.ndarray, data: np.ndarray) -> None:
        """The nodal part of a UT4 domain: (1 − α) of the nodal stress (or σ − α dev σ with iso_stab)."""
        d = self.domains[di]
        P = d._prep
        patch: elements.UT4Patch = P["ut4"]
        F = patch.nodal_F(x)
        J = np.linalg.det(F)
        if (J <= 0.0).any():
            raise NegativeJacobian(int((J <= 0.0).sum()), f"{d.name} (UT4 nodes)")
        first = patch.first_element
        a0 = None
        if P["a0"] is not None:
            a0 = P["a0"][first] if d.ut4_node_fibre is None else np.broadcast_to(
                np.asarray(d.ut4_node_fibre, float) / np.linalg.norm(d.ut4_node_fibre), (len(first), 3))
        asc = self.domain_ascl(ascl, di, len(d.conn))[first]
        if "law" in P:
            sigma, c = self._law_response(d, F, want_K, deviatoric=False, nodal=True)
        else:
            sigma, c = response.total(_EffectiveSpec(d.material, P["c3eff"]), F, a0, asc, tangent=want_K)
        alpha = float(d.ut4_alpha)
        if d.ut4_iso_stab:
            s_n = sigma - alpha * dev(sigma)
            c_n = None if c is None else (1.0 - alpha) * c + alpha * elements.cvol(c, sigma)
        else:
            s_n = (1.0 - alpha) * sigma
            c_n = None if c is None else (1.0 - alpha) * c
        f_star, blocks = patch.nodal_forces_and_blocks(F, s_n, c_n, want_K)
        np.add.at(f, patch.star_n, f_star)
        if want_K:
            if "ut4_pos" not in P:
                P["ut4_pos"] = self.pattern.pair_positions(patch.pair_rows, patch.pair_cols).ravel()
            pos = P["ut4_pos"]
            ok = pos >= 0
            np.add.at(data, pos[ok], blocks.reshape(-1)[ok])

    # ------------------------------------------------------------------ public interface
    def _check_u(self, u) -> np.ndarray:
        u = np.ascontiguousarray(u, dtype=float)
        if u.shape != (self.n_nodes, 3):
            u = u.reshape(self.n_nodes, 3)
        return u

    def force_and_stiffness(self, u, ascl=None):
        """(f_int (n_nodes, 3), K_ff, K_fp) in one pass."""
        u = self._check_u(u)
        if self.backend == "numpy":
            f, K_ff, K_fp = self._evaluate_numpy(u, ascl, True)
        else:
            f, K_ff, K_fp = self._kernels.evaluate(self, u, ascl, True)
        return self._with_constraints(u, *self._with_contact(u, f, K_ff, K_fp))

    def internal_force(self, u, ascl=None) -> np.ndarray:
        """Internal nodal forces f_int (n_nodes, 3), N, less the current step's surface loads; raises
        NegativeJacobian."""
        u = self._check_u(u)
        if self.backend == "numpy":
            f = self._evaluate_numpy(u, ascl, False)[0]
        else:
            f = self._kernels.evaluate(self, u, ascl, False)[0]
        return self._with_constraints(u, self._with_contact(u, f)[0])[0]

    def stiffness(self, u, ascl=None):
        """(K_ff (n_free, n_free), K_fp (n_free, n_prescribed)) CSR tangent stiffness, N/mm."""
        _, K_ff, K_fp = self.force_and_stiffness(u, ascl)
        return K_ff, K_fp

    def element_output(self, u, ascl=None, *, kinematics: bool = False) -> list[dict]:
        """Per domain {"stress": (m, 6) Cauchy [xx,yy,zz,xy,yz,xz] point average, "J": (m,) point average};
        ``kinematics=True`` adds :meth:`element_kinematics`'s entries."""
        u = self._check_u(u)
        x = self.X + u
        out = []
        for di in range(len(self.domains)):
            if self.backend == "numba" and not _numpy_only(self.domains[di]):
                _, _, J, sigma = self._kernels.domain_arrays(self, di, x, ascl, False)
            else:
                r = self._domain_numpy(di, x, ascl, want_K=False)
                J, sigma = r["J"], r["sigma"]
            o = {"stress": to_voigt6(sigma.mean(axis=1)), "J": J.mean(axis=1)}
            if kinematics:
                o.update(self._kinematics(di, x))
            out.append(o)
        return out

    def element_kinematics(self, u) -> list[dict]:
        """Per domain, point averages as FEBio's plot variables average them (equal weights over the
        element's integration points, ``writeAverageElementValue``): "C" right Cauchy-Green C = FᵀF,
        "E" Lagrange (Green-Lagrange) strain ½(C − I), "eps" infinitesimal strain ½(F + Fᵀ) − I, all (m, 6)
        [xx,yy,zz,xy,yz,xz]; for a fibred domain (trans-iso Mooney-Rivlin) also "fibre" (m, 3), the
        average of the unit deformed fibre F·a0/|F·a0|, and "fibre_stretch" (m,), the average of |F·a0|."""
        x = self.X + self._check_u(u)
        return [self._kinematics(di, x) for di in range(len(self.domains))]

    def _kinematics(self, di: int, x: np.ndarray) -> dict:
        P = self.domains[di]._prep
        F = elements.deformation_gradient(x[P["conn"]], P["G"])          # (m, ngp, 3, 3)
        C = np.einsum("mqki,mqkj->mqij", F, F).mean(axis=1)
        Fm = F.mean(axis=1)
        eye = np.eye(3)
        out = {"C": to_voigt6(C), "E": to_voigt6(0.5 * (C - eye)),
               "eps": to_voigt6(0.5 * (Fm + np.swapaxes(Fm, 1, 2)) - eye)}
        if P["a0"] is not None:
            a = np.einsum("mqij,mj->mqi", F, P["a0"])
            lam = np.linalg.norm(a, axis=-1)
            out["fibre"] = (a / lam[..., None]).mean(axis=1)
            out["fibre_stretch"] = lam.mean(axis=1)
        return out



class _EffectiveSpec:
    """A MaterialSpec view with FEBio's effective c3 (the c3 = 0 rule applied once)."""

    def __init__(self, spec: MaterialSpec, c3eff: float):
        self._spec = spec
        self.c3 = c3eff

    def __getattr__(self, name):
        return getattr(self._spec, name)


def reference_fibres(d: Domain) -> np.ndarray | None:
    """The unit reference fibre a0 of each element of a domain (m, 3), None for a domain without one (the
    fibre of a trans-iso Mooney-Rivlin material; numpy laws keep theirs per point)."""
    if is_law(d.material) or d.material.kind not in material_layout.FIBRE_KINDS:
        return None
    return np.ascontiguousarray(d.fibres, dtype=float)


def is_law(material) -> bool:
    """A numpy-framework law (materials.base.Law) rather than a MaterialSpec of the numba fast path."""
    return isinstance(material, Law)


def _numpy_only(d: Domain) -> bool:
    """Domains the numba kernels do not handle: UT4 (node stars), numpy laws and the augmented three-field
    pressure (pressure_lagrange.py)."""
    return "ut4" in d._prep or "law" in d._prep or d.pressure_lagrange is not None


def _bulk_modulus(d: Domain) -> float:
    """The bulk modulus k of an uncoupled domain's U(J)."""
    return d._prep["k"] if "law" in d._prep else d.material.k


def _kernels_available() -> bool:
    """True when the numba kernels import (numba installed and the module present)."""
    try:
        from . import kernels  # noqa: F401
    except ImportError:
        return False
    return True
