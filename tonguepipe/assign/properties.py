"""Material of each element: the consolidated-grid voxel at its centre, with neighbour fallbacks (docs/design/pipeline.md §2).

Grid codes (docs/design/frame-and-units.md §4): 0 empty, 1 mucosa, 2 GG, 3 HG, 4 SG, 5 TV, 6 SL, 7 IL, 8 GG∩TV. Everything is
vectorised over the elements; only the (rare) elements whose centre voxel is empty are looked at again.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tonguepipe.errors import AssignError
from tonguepipe.frame import nearest_voxel

#: Final tissue of an element: index into TISSUES. Mucosa is passive (no fibre).
TISSUES = ("GG", "HG", "SG", "TV", "VR", "SL", "IL", "mucosa")
MUCOSA = TISSUES.index("mucosa")
#: Fibre-control file prefix of each muscle (TV uses the transversus vectors "tr", VR the verticalis "ve").
FIBRE_FILE = {"GG": "gg", "HG": "hg", "SG": "sg", "TV": "tr", "VR": "ve", "SL": "sl", "IL": "il"}
#: Consolidated grid code -> tissue index before the laminae split TV (5) and GG∩TV (8).
CODE_TO_TISSUE = np.array([-1, MUCOSA, 0, 1, 2, 3, 5, 6, 3], dtype=np.int64)
#: How far (voxels) the second fallback looks for labelled tissue around an empty centre voxel.
MAX_SEARCH_VOXELS = 6


@dataclass(frozen=True)
class CentreCodes:
    """Grid code per element and how it was found.

    codes: (n_el,) uint8 in 1..8. how: (n_el,) int8, 0 = centre voxel, 1 = mode of the 26 neighbours,
    2 = mode of a larger cube (up to MAX_SEARCH_VOXELS, i.e. 2 mm at 0.33 mm voxels).
    voxels: (n_el, 3) int64 centre voxel indices.
    """

    codes: np.ndarray
    how: np.ndarray
    voxels: np.ndarray


def _mode_in_cube(grid: np.ndarray, voxels: np.ndarray, radius: int) -> np.ndarray:
    """(n, 3) voxels -> (n,) most frequent non-zero code in the (2r+1)³ cube around each (0 if none).

    Ties go to the lower code, so the result is deterministic. Cube cells outside the grid count as empty.
    """
    r = np.arange(-radius, radius + 1)
    offs = np.stack(np.meshgrid(r, r, r, indexing="ij"), axis=-1).reshape(-1, 3)
    offs = offs[np.any(offs != 0, axis=1)]
    shape = np.array(grid.shape)
    out = np.zeros(len(voxels), dtype=np.uint8)
    for start in range(0, len(voxels), 4096):  # bounded memory for big cubes
        v = voxels[start : start + 4096, None, :] + offs[None, :, :]
        inside = np.all((v >= 0) & (v < shape), axis=2)
        vc = np.clip(v, 0, shape - 1)
        vals = np.where(inside, grid[vc[..., 0], vc[..., 1], vc[..., 2]], 0)
        counts = np.stack([(vals == c).sum(axis=1) for c in range(1, 9)], axis=1)
        best = counts.argmax(axis=1) + 1
        out[start : start + 4096] = np.where(counts.max(axis=1) > 0, best, 0)
    return out


def centre_codes(grid: np.ndarray, centres_mm: np.ndarray, spacing: float) -> CentreCodes:
    """Grid code at each element centre (docs/design/pipeline.md §2 steps 1–2).

    grid: (I, J, K) consolidated uint8. centres_mm: (n_el, 3) mesh-frame mm. Raises AssignError when a
    centre lies outside the volume or no tissue is found within MAX_SEARCH_VOXELS of it.
    """
    shape = grid.shape
    vox = nearest_voxel(centres_mm, shape=shape, spacing=spacing)
    outside = np.any((vox < 0) | (vox >= np.array(shape)), axis=1)
    if outside.any():
        e = int(np.flatnonzero(outside)[0])
        raise AssignError(
            f"mesh outside the volume: {int(outside.sum())} element centres fall outside the {shape} voxel grid "
            f"(first: element {e} at {np.round(centres_mm[e], 2).tolist()} mm)"
        )
    codes = grid[vox[:, 0], vox[:, 1], vox[:, 2]].astype(np.uint8)
    how = np.zeros(len(codes), dtype=np.int8)
    empty = np.flatnonzero(codes == 0)
    if empty.size:
        codes[empty] = _mode_in_cube(grid, vox[empty], 1)
        how[empty] = 1
        still = empty[codes[empty] == 0]
        for radius in range(2, MAX_SEARCH_VOXELS + 1):
            if not still.size:
                break
            codes[still] = _mode_in_cube(grid, vox[still], radius)
            how[still] = 2
            still = still[codes[still] == 0]
        if still.size:
            e = int(still[0])
            raise AssignError(
                f"mesh outside the volume: {still.size} elements have no labelled tissue within "
                f"{MAX_SEARCH_VOXELS * spacing:.2f} mm of their centre (first: element {e} at "
                f"{np.round(centres_mm[e], 2).tolist()} mm)"
            )
    return CentreCodes(codes=codes, how=how, voxels=vox)
