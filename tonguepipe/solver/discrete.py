"""Discrete springs between node pairs (FEBio's FEDiscreteElasticDomain with FESpringMaterial and
FENonlinearSpringMaterial, FEBioMech 4.11).

A spring from node 1 to node 2 has its current vector d = x₂ − x₁, length ℓ = |d|, direction e = d/ℓ
(e = 0 when ℓ = 0, as FEBio's ``vec3d::unit``) and reference length L = |X₂ − X₁|. Its force is
F = f(ℓ − L) e; FEBio adds +F to node 1's and −F to node 2's residual, so here the internal force is −F
on node 1 and +F on node 2. The tangent of the pair is [[A, −A], [−A, A]] with
A = (E − f/ℓ) e⊗e + (f/ℓ) I, E = df/dΔℓ; at ℓ = 0 FEBio takes f = 0, ℓ = 1 and e = (1, 1, 1), so A = E 𝟙 (all
ones), which these springs do too.

* ``linear spring``: f = E Δℓ; ``tension-only linear spring``: f = E Δℓ for Δℓ ≥ 0, else 0.
* ``nonlinear spring``: f = scale · g(s) with s the ``measure`` (elongation Δℓ, strain Δℓ/L, stretch ℓ/L) and g a
  ``<force type="point">`` curve; E = scale · g′(s) ds/dΔℓ with g′ by FEBio's finite difference
  (``LoadCurve.derive``).
"""

from __future__ import annotations

import numpy as np

from .loadcurve import point_function


class LinearSpring:
    def __init__(self, node, curve):
        self.E = node.params.get("E", (1.0, None))
        self.curve = curve

    def _E(self, t):
        E, lc = self.E
        return E * (1.0 if lc is None else self.curve(lc, t))

    def force_stiffness(self, dl, L0, Lt, t):
        E = self._E(t)
        return E * dl, np.full_like(dl, E)


class TensionOnlyLinearSpring(LinearSpring):
    def force_stiffness(self, dl, L0, Lt, t):
        E = self._E(t)
        on = dl >= 0
        return np.where(on, E * dl, 0.0), np.where(on, E, 0.0)


class NonlinearSpring:
    def __init__(self, node, curve):
        self.scale = node.params.get("scale", (1.0, None))
        self.measure = node.params.get("measure", ("elongation", None))[0]
        (fn,) = node.props["force"]
        if fn.type != "point":
            raise ValueError(f"{fn.where}: unsupported force function type {fn.type!r} (point)")
        self.g = point_function(fn.params)
        self.curve = curve

    def force_stiffness(self, dl, L0, Lt, t):
        sc, lc = self.scale
        sc = sc * (1.0 if lc is None else self.curve(lc, t))
        if self.measure == "elongation":
            s, ds = dl, np.ones_like(dl)
        elif self.measure == "strain":
            s, ds = dl / L0, 1.0 / L0
        else:
            s, ds = Lt / L0, 1.0 / L0
        f = np.array([sc * self.g.value(float(v)) for v in s])
        E = np.array([sc * self.g.derive(float(v)) for v in s]) * ds
        return f, E


LAWS = {"linear spring": LinearSpring, "tension-only linear spring": TensionOnlyLinearSpring,
        "nonlinear spring": NonlinearSpring}


class SpringSet:
    """The springs of one ``<discrete>``: ``conn`` (k, 2) node pairs and their law."""

    def __init__(self, pairs: np.ndarray, law):
        self.conn = np.ascontiguousarray(pairs, dtype=np.int64).reshape(-1, 2)
        self.law = law

    def forces(self, X: np.ndarray, x: np.ndarray, t: float, want_K: bool):
        """Internal forces (k, 2, 3) and, with want_K, the pair tangents (k, 2, 2, 3, 3) at positions x."""
        d = x[self.conn[:, 1]] - x[self.conn[:, 0]]
        L0 = np.linalg.norm(X[self.conn[:, 1]] - X[self.conn[:, 0]], axis=1)
        Lt = np.sqrt(d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1] + d[:, 2] * d[:, 2])   # FEBio's vec3d::unit
        e = np.where(Lt[:, None] != 0, d / np.where(Lt == 0, 1.0, Lt)[:, None], 0.0)
        f, E = self.law.force_stiffness(Lt - L0, L0, Lt, t)
        F = e * f[:, None]
        fe = np.stack([-F, F], axis=1)
        if not want_K:
            return fe, None
        zero = Lt == 0
        fl = np.where(zero, 0.0, f) / np.where(zero, 1.0, Lt)
        ee = np.where(zero[:, None], 1.0, e)
        A = (E - fl)[:, None, None] * ee[:, :, None] * ee[:, None, :] + fl[:, None, None] * np.eye(3)
        Ke = np.empty((len(A), 2, 2, 3, 3))
        Ke[:, 0, 0] = A
        Ke[:, 1, 1] = A
        Ke[:, 0, 1] = -A
        Ke[:, 1, 0] = -A
        return fe, Ke


def build_springs(model, curve) -> list[SpringSet]:
    """The spring sets of a model (``FEModel.springs``)."""
    out = []
    for sp in model.springs:
        law = LAWS[sp.material.type](sp.material, curve)
        out.append(SpringSet(sp.pairs, law))
    return out
