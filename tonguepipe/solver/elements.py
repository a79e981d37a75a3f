"""Element geometry of the bundled solver: shape-function gradients, Gauss rules, kinematics (numpy).

Element types (FEBio node order):
* ``tet4``: linear tetrahedron, ONE Gauss point at (¼, ¼, ¼), weight 1/6 (FEBio's FE_TET4G1 default).
* ``hex8``: trilinear hexahedron on [−1, 1]³, 2×2×2 Gauss points ±1/√3, weights 1 (FE_HEX8G8).

Formulations (resolved by ``resolve_formulation``, FEBio's defaults, docs/design/febio-reference.md §4):
* ``displacement``: σ = σ(F) at each point, stiffness = material + geometric (FEElasticSolidDomain).
* ``three-field``: FEBio's FE3FieldElasticSolidDomain for uncoupled materials. Per element the dilatation
  J̄ = v/V (current over reference volume, by the same quadrature) and the pressure p̄ = U′(J̄); at each point
  σ = σ̃(F) + p̄ I and 𝕔 = 𝕔̃(F) + p̄ (I⊗I − 2𝕀); plus the geometric part and the dilatational stiffness
  (U″(J̄)/V) ĝ⊗ĝ with ĝ_(a,i) = ∫ ∂N_a/∂x_i dv. (Restated from FEBio's formulation, no augmentation.)
Residual and stiffness are integrated in the current configuration: dv = J w0, ∇ₓN = ∇_X N · F⁻¹.
"""

from __future__ import annotations

import numpy as np

from .materials.tensors import I3, I4, IxI, scal, scal4


class NegativeJacobian(Exception):  # noqa: N818 (FEBio's name)
    """Raised by an evaluation when any integration point has J ≤ 0; ``n_elements`` says how many elements."""

    def __init__(self, n_elements: int, domain: str = ""):
        self.n_elements = int(n_elements)
        self.domain = domain
        where = f" in domain {domain!r}" if domain else ""
        super().__init__(f"negative jacobian in {self.n_elements} element(s){where}")


_HEX_NODES = np.array(
    [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1], [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]],
    dtype=float,
)


def gauss_rule(elem_type: str) -> tuple[np.ndarray, np.ndarray]:
    """Natural coordinates (ngp, 3) and weights (ngp,) of FEBio's default rule for the element type."""
    if elem_type == "tet4":
        return np.array([[0.25, 0.25, 0.25]]), np.array([1.0 / 6.0])
    if elem_type == "hex8":
        g = 1.0 / np.sqrt(3.0)
        return _HEX_NODES * g, np.ones(8)
    raise ValueError(f"unsupported element type {elem_type!r} (tet4, hex8)")


def natural_gradients(elem_type: str, xi: np.ndarray) -> np.ndarray:
    """dN/dξ at the points xi (ngp, 3) -> (ngp, nen, 3)."""
    if elem_type == "tet4":
        d = np.array([[-1.0, -1.0, -1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
        return np.broadcast_to(d, (len(xi), 4, 3)).copy()
    if elem_type == "hex8":
        s = _HEX_NODES[None, :, :]  # (1, 8, 3) node signs
        x = xi[:, None, :]  # (ngp, 1, 3)
        f = 1.0 + s * x  # (ngp, 8, 3) the three 1D factors
        out = np.empty((len(xi), 8, 3))
        out[..., 0] = 0.125 * s[..., 0] * f[..., 1] * f[..., 2]
        out[..., 1] = 0.125 * s[..., 1] * f[..., 0] * f[..., 2]
        out[..., 2] = 0.125 * s[..., 2] * f[..., 0] * f[..., 1]
        return out
    raise ValueError(f"unsupported element type {elem_type!r} (tet4, hex8)")


def shape_values(elem_type: str) -> np.ndarray:
    """N_a at the Gauss points of the element's rule: (ngp, nen)."""
    xi, _ = gauss_rule(elem_type)
    if elem_type == "tet4":
        r, s_, t = xi[:, 0], xi[:, 1], xi[:, 2]
        return np.stack([1.0 - r - s_ - t, r, s_, t], axis=1)
    return 0.125 * np.prod(1.0 + _HEX_NODES[None, :, :] * xi[:, None, :], axis=2)


def nodes_per_element(elem_type: str) -> int:
    """4 for tet4, 8 for hex8."""
    return {"tet4": 4, "hex8": 8}[elem_type]


def reference_gradients(Xe: np.ndarray, elem_type: str) -> tuple[np.ndarray, np.ndarray]:
    """Reference gradients G = ∂N/∂X (m, ngp, nen, 3) and weights w0 = det(∂X/∂ξ)·w (m, ngp), mm³.

    Computed in FEBio's floating-point order (FESolidDomain::invjac0: sequential sums over the nodes, the
    cofactor inverse times 1/det, G = J0⁻ᵀ·∂N/∂ξ left to right), so F = Σ x_a ⊗ G_a is bit-identical to FEBio's
    defgrad. That matters where a law switches on a threshold: at F ≈ I the fibre stretch λ̃ is 1 ± 1 ulp and
    FEBio's fibre (λ̃ ≥ 1) and active (l ≥ l0) branches are decided by the rounding (TestSuite fi01).
    Raises NegativeJacobian when an element is inverted in the reference configuration.
    """
    xi, w = gauss_rule(elem_type)
    dN = natural_gradients(elem_type, xi)  # (ngp, nen, 3)
    m, nen, _ = Xe.shape
    ngp = len(xi)
    G = np.empty((m, ngp, nen, 3))
    w0 = np.empty((m, ngp))
    bad = np.zeros(m, dtype=bool)
    for q in range(ngp):
        J = np.zeros((m, 3, 3))
        for a in range(nen):  # J[i][j] += dN_a/dξ_j · X_a,i, node by node (FEBio's order)
            for i in range(3):
                for j in range(3):
                    J[:, i, j] += dN[q, a, j] * Xe[:, a, i]
        det = (
            J[:, 0, 0] * (J[:, 1, 1] * J[:, 2, 2] - J[:, 1, 2] * J[:, 2, 1])
            + J[:, 0, 1] * (J[:, 1, 2] * J[:, 2, 0] - J[:, 2, 2] * J[:, 1, 0])
            + J[:, 0, 2] * (J[:, 1, 0] * J[:, 2, 1] - J[:, 1, 1] * J[:, 2, 0])
        )
        bad |= ~(det > 0.0)
        with np.errstate(divide="ignore", invalid="ignore"):
            d = 1.0 / det
        Ji = np.empty((m, 3, 3))
        Ji[:, 0, 0] = d * (J[:, 1, 1] * J[:, 2, 2] - J[:, 1, 2] * J[:, 2, 1])
        Ji[:, 1, 0] = d * (J[:, 1, 2] * J[:, 2, 0] - J[:, 1, 0] * J[:, 2, 2])
        Ji[:, 2, 0] = d * (J[:, 1, 0] * J[:, 2, 1] - J[:, 1, 1] * J[:, 2, 0])
        Ji[:, 0, 1] = d * (J[:, 0, 2] * J[:, 2, 1] - J[:, 0, 1] * J[:, 2, 2])
        Ji[:, 1, 1] = d * (J[:, 0, 0] * J[:, 2, 2] - J[:, 0, 2] * J[:, 2, 0])
        Ji[:, 2, 1] = d * (J[:, 0, 1] * J[:, 2, 0] - J[:, 0, 0] * J[:, 2, 1])
        Ji[:, 0, 2] = d * (J[:, 0, 1] * J[:, 1, 2] - J[:, 1, 1] * J[:, 0, 2])
        Ji[:, 1, 2] = d * (J[:, 0, 2] * J[:, 1, 0] - J[:, 0, 0] * J[:, 1, 2])
        Ji[:, 2, 2] = d * (J[:, 0, 0] * J[:, 1, 1] - J[:, 0, 1] * J[:, 1, 0])
        for a in range(nen):  # G_X = Ji[0][X]·Gr + Ji[1][X]·Gs + Ji[2][X]·Gt
            gr, gs, gt = dN[q, a]
            for X in range(3):
                G[:, q, a, X] = Ji[:, 0, X] * gr + Ji[:, 1, X] * gs + Ji[:, 2, X] * gt
        w0[:, q] = det * w[q]
    if bad.any():
        raise NegativeJacobian(int(bad.sum()), "reference configuration")
    return G, w0


def resolve_formulation(formulation: str, elem_type: str, uncoupled: bool) -> str:
    """FEBio's defaults: hex8 + uncoupled material -> three-field; everything else displacement."""
    if formulation in ("auto", "", None):
        return "three-field" if (elem_type == "hex8" and uncoupled) else "displacement"
    if formulation in ("displacement", "elastic-solid"):
        return "displacement"
    if formulation in ("ut4", "ut4-solid"):
        if elem_type != "tet4":
            raise ValueError("the UT4 formulation is for tet4 elements only")
        return "ut4"
    if formulation in ("three-field", "three-field-solid"):
        if not uncoupled:
            raise ValueError("three-field formulation needs an uncoupled material")
        return "three-field"
    raise ValueError(f"unknown formulation {formulation!r} (auto, displacement, three-field, ut4)")


def deformation_gradient(xe: np.ndarray, G: np.ndarray) -> np.ndarray:
    """F_iJ = Σ_a x_ai G_aJ: xe (m, nen, 3) current nodal positions, G (m, ngp, nen, 3) -> (m, ngp, 3, 3)."""
    return np.einsum("mai,mqaj->mqij", xe, G)


def element_arrays_numpy(sigma, c, g, dv, *, K_dil=None, want_K=True):
    """Element forces (m, nen, 3) and stiffness (m, nen, 3, nen, 3) from point stresses and tangents.

    sigma (m, ngp, 3, 3), c (m, ngp, 3,3,3,3) or None, g spatial gradients (m, ngp, nen, 3), dv (m, ngp).
    K_dil: optional (Kfac (m,), ĝ (m, nen, 3)) dilatational term of the three-field element.
    """
    fe = np.einsum("mqij,mqaj,mq->mai", sigma, g, dv)
    if not want_K:
        return fe, None
    gw = g * dv[..., None, None]  # fold the volume weight in once
    Km = np.einsum("mqaj,mqijkl,mqbl->maibk", gw, c, g, optimize=True)
    kg = np.einsum("mqaj,mqjl,mqbl->mab", gw, sigma, g, optimize=True)
    Km += kg[:, :, None, :, None] * I3[None, None, :, None, :]
    if K_dil is not None:
        kfac, gh = K_dil
        Km += kfac[:, None, None, None, None] * gh[:, :, :, None, None] * gh[:, None, None, :, :]
    return fe, Km


def pressure_tangent_three_field(p_bar: np.ndarray) -> np.ndarray:
    """p̄ (I⊗I − 2𝕀) for p̄ (m,) -> (m, 1, 3,3,3,3) (broadcast over points)."""
    return scal4(p_bar)[:, None] * (IxI - 2.0 * I4)


def pressure_stress(p_bar: np.ndarray) -> np.ndarray:
    """p̄ I for p̄ (m,) -> (m, 1, 3, 3)."""
    return scal(p_bar)[:, None] * I3


# ----------------------------------------------------------------------------- UT4 (nodally integrated tet)
def cvol(c: np.ndarray, sigma: np.ndarray) -> np.ndarray:
    """FEBio's UT4 volumetric tangent part: 2p 𝕀 + (I⊗σ + σ⊗I)/3 + (I⊗(𝕔:I) + (𝕔:I)⊗I)/6, p = −tr σ/3."""
    from .materials.tensors import dyad

    p = -np.einsum("...ii->...", sigma) / 3.0
    cI = np.einsum("...ijkk->...ij", c)
    Ib = np.broadcast_to(I3, sigma.shape)
    return (scal4(2.0 * p) * I4 + (dyad(Ib, sigma) + dyad(sigma, Ib)) / 3.0
            + (dyad(Ib, cI) + dyad(cI, Ib)) / 6.0)


class UT4Patch:
    """Node stars of a UT4 domain (Gee, Dohrmann, Key & Wall 2009, as FEBio's FEUT4Domain).

    Per domain node i: V_i = Σ_{e∋i} V_e/4 and F_i = Σ_{e∋i} (V_e/(4 V_i)) F_e = Σ_s x_{n(s)} ⊗ H_s / V_i over
    the star entries s = (i, n) with H_s = Σ V_e/4 ∂N_n^e/∂X. The nodal part of the internal force is
    Σ_i P_i H_s (P the first Piola-Kirchhoff stress of F_i) and of the stiffness Σ_i H_s·A_i·H_s'/V_i
    (A = ∂P/∂F) over all star pairs (s, s'), so the stiffness couples every node pair of a star.
    """

    def __init__(self, conn: np.ndarray, G0: np.ndarray, Ve0: np.ndarray, n_nodes: int):
        m = len(conn)
        self.Ve0 = Ve0
        # star entries: node i = conn[e, k] sees node n = conn[e, a] with weight V_e/4 · G0[e, a]
        i = np.repeat(conn, 4, axis=1).reshape(m, 4, 4)  # [e, k, a] -> conn[e, k]
        n = np.broadcast_to(conn[:, None, :], (m, 4, 4))
        h = np.broadcast_to((0.25 * Ve0)[:, None, None, None] * G0[:, None, :, :], (m, 4, 4, 3))
        keys = i.ravel().astype(np.int64) * n_nodes + n.ravel()
        ukeys, inv = np.unique(keys, return_inverse=True)
        self.star_i = ukeys // n_nodes
        self.star_n = ukeys % n_nodes
        self.H = np.stack([np.bincount(inv, h[..., c].ravel(), minlength=len(ukeys)) for c in range(3)], axis=1)
        self.nodes, self.star_node_index = np.unique(self.star_i, return_inverse=True)  # domain nodes
        self.V = np.bincount(conn.ravel(), np.repeat(0.25 * Ve0, 4), minlength=n_nodes)[self.nodes]
        # the node's fibre/activation come from its first (lowest-index) element, as FEBio copies them
        first = np.full(n_nodes, m, dtype=np.int64)
        np.minimum.at(first, conn.ravel(), np.repeat(np.arange(m), 4))
        self.first_element = first[self.nodes]
        # all star pairs (s, s') with the same centre node
        counts = np.bincount(self.star_node_index, minlength=len(self.nodes))
        starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
        npair = counts * counts
        pstart = np.concatenate([[0], np.cumsum(npair)[:-1]])
        g = np.repeat(np.arange(len(self.nodes)), npair)
        local = np.arange(int(npair.sum())) - pstart[g]
        self.pair_a = starts[g] + local // counts[g]
        self.pair_b = starts[g] + local % counts[g]
        self.pair_node = g
        self.pair_rows = self.star_n[self.pair_a]
        self.pair_cols = self.star_n[self.pair_b]

    def nodal_F(self, x: np.ndarray) -> np.ndarray:
        """F_i (N_d, 3, 3) of the domain nodes from current positions x (n_nodes, 3)."""
        contrib = x[self.star_n][:, :, None] * self.H[:, None, :]  # x ⊗ H
        F = np.zeros((len(self.nodes), 3, 3))
        np.add.at(F, self.star_node_index, contrib)
        return F / self.V[:, None, None]

    def nodal_forces_and_blocks(self, F, sigma, c, want_K: bool):
        """(f_star (S, 3) to add at star_n, blocks (n_pairs, 3, 3) or None) from nodal σ', 𝕔' (already scaled)."""
        J = np.linalg.det(F)
        Finv = np.linalg.inv(F)
        P = J[:, None, None] * sigma @ np.swapaxes(Finv, -1, -2)  # J σ F⁻ᵀ
        f_star = np.einsum("spJ,sJ->sp", P[self.star_node_index], self.H)
        if not want_K:
            return f_star, None
        # A_pJqL = J F⁻¹_Jj F⁻¹_Ll (𝕔_pjql + δ_pq σ_jl)
        spatial = c + np.einsum("pq,...jl->...pjql", I3, sigma)
        A = J[:, None, None, None, None] * np.einsum("nJj,nLl,npjql->npJqL", Finv, Finv, spatial, optimize=True)
        M = np.einsum("spJqL,sL->spJq", A[self.star_node_index], self.H)  # per star entry s'
        blocks = np.einsum("tJ,tpJq->tpq", self.H[self.pair_a], M[self.pair_b]) / self.V[self.pair_node][:, None, None]
        return f_star, blocks
