"""FEBio's ``tied-node-on-facet`` contact (FEBioMech/FETiedInterface.cpp, FEBio 4.11): the primary surface's
nodes are tied to the secondary surface where they are at activation.

At activation (ProjectSurface) every primary node is projected onto the secondary surface (closest_point.py,
tolerance ``search_tolerance``, FEBio's special cases unless ``special`` is 0) and, within ``max_distance``
(0: any), keeps the facet and its (r, s); its gap vector is g = x − q(r, s), kept from then on (no
re-projection). The traction λ + εg, its assembly, stiffness and augmentation are sticky's (sticky.py, with
no ``max_traction``). Outputs as FEBio's plot: ``contact gap`` the facet's mean |g|, ``contact traction`` its
mean λ + εg (as of the last update), ``contact pressure`` 0.
Refused by the reader: ``laugon`` LAGMULT, ``offset_shells``, ``node_reloc``.
"""

from __future__ import annotations

import numpy as np

from .geometry import shape
from .sliding_elastic import Surface
from .sticky import Sticky


class TiedNodeOnFacet(Sticky):
    kind = "tied-node-on-facet"

    def __init__(self, name: str, primary: Surface, secondary: Surface, params: dict):
        super().__init__(name, primary, secondary, params, special=bool(params.get("special", True)))
        self.dmax = float(params.get("max_distance", 0.0))

    def update(self, x: np.ndarray) -> None:
        """The first call is FEBio's Activate (ProjectSurface), every later one its Update."""
        st = self.state[0]
        if not self._active:
            self._active = True
            f, rs, q = self._cpp.project(x, x[self.nodes])
            ok = f >= 0
            if self.dmax != 0:
                ok &= np.linalg.norm(x[self.nodes] - q, axis=1) <= self.dmax
            st.pme = np.where(ok, f, -1)
            st.rs[ok] = rs[ok]
            st.gap[ok] = (x[self.nodes] - q)[ok]
        else:
            on = np.flatnonzero(st.pme >= 0)
            H, _, _ = shape(self.secondary.ftype, st.rs[on, 0], st.rs[on, 1])
            st.gap[on] = x[self.nodes[on]] - np.einsum("ka,kai->ki", H, x[self.secondary.conn[st.pme[on]]])
        st.tn = np.where((st.pme >= 0)[:, None], st.Lm + st.gap * self.epsn, 0.0)   # FEBio's m_Tc (output)

    def point_gap(self, which: int = 0) -> np.ndarray:
        return np.linalg.norm(self.state[0].gap, axis=-1)[self.lconn]
