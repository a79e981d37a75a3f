"""FEBio's ``rigid body`` material as a law: its elements carry no stress.

FEBio takes a rigid body's elements out of the equations: their nodes move with the body
(``solver/rigid.py``), so the elements only ever see rigid motions (F = R, σ = 0 for every isotropic
law) and add nothing to the residual or the stiffness of the free equations. Keeping them in the mesh as
a zero-stress law keeps the element numbering, the log and the plot file as FEBio has them (FEBio
writes zero stress for them).
"""

from __future__ import annotations

import numpy as np

from .base import Law


class RigidBody(Law):
    """σ = 0, 𝕔 = 0 (the body's motion is prescribed through its nodes)."""

    def stress_tangent(self, mp, want_c=True):
        n = mp.F.shape[:-2]
        s = np.zeros(n + (3, 3))
        return s, (np.zeros(n + (3, 3, 3, 3)) if want_c else None)

    def energy(self, mp):
        return np.zeros(mp.F.shape[:-2])
