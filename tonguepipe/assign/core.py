"""AssignProperties (docs/design/pipeline.md §2, dissertation §4.4, §4.6, App. A.2): tissue, control, fibre per element and
the attachment node sets, for a mesh in an anatomy. Pure computation on arrays; no files written here
(``tonguepipe.deck.model_dir`` writes the model folder).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field

import numpy as np

from tonguepipe.errors import AssignError
from tonguepipe.frame import voxel_to_mm
from tonguepipe.model import Anatomy, Mesh

from . import upstream
from .attachments import NodeSets, attachment_sets
from .laminae import CentreLine, GGBounds, centre_slice, fit_centre_line, fit_gg_bounds
from .properties import CODE_TO_TISSUE, FIBRE_FILE, MUCOSA, TISSUES, centre_codes
from .schemes import Geometry, Scheme, control_index

log = logging.getLogger(__name__)

TV_CODES = (5, 8)
OVERLAP_CODE = 8
#: how each element's fibre was chosen (Assignment.fibre_source, model.json ``fibre_sources``). A fibre
#: image serves the elements of one-muscle regions; the TV/VR and GG/VR laminae (codes 5, 8) alternate
#: every ~0.7 mm, finer than any diffusion image resolves, so they keep the control vectors.
FIBRE_SOURCES = ("control vectors", "fibre image", "control vectors: FA below the threshold",
                 "control vectors: outside the fibre image", "control vectors: laminated region",
                 "the scheme's fixed fibre", "none (mucosa)")


@dataclass(frozen=True)
class Assignment:
    """The result of AssignProperties on one mesh; per-element arrays are (n_el,) in mesh order.

    tissue: index into TISSUES (GG HG SG TV VR SL IL mucosa). code: consolidated grid code 1..8 used.
    how: 0 centre voxel, 1 26-neighbour mode, 2 wider search. tv_lamina / gg_lamina: lamina index or −1.
    control: index into scheme.controls, −1 for mucosa. fibre: (n_el, 3) unit vectors, 0 for mucosa.
    fibre_source: (n_el,) index into FIBRE_SOURCES (where each fibre came from).
    nodes: fixed / hyoid / mandible sets. shift_per_mm: set name -> (3,) displacement per mm of shift.
    """

    scheme: Scheme
    tissue: np.ndarray
    code: np.ndarray
    how: np.ndarray
    tv_lamina: np.ndarray
    gg_lamina: np.ndarray
    control: np.ndarray
    fibre: np.ndarray
    volume: np.ndarray
    nodes: NodeSets
    geometry: Geometry
    centre_line: CentreLine
    gg_bounds: GGBounds
    hyoid: bool
    shift_per_mm: dict[str, list[float]] = field(default_factory=dict)
    n_laminae: int = 100
    m_laminae: int = 20
    fibre_source: np.ndarray | None = None

    def fibre_source_counts(self) -> dict[str, int]:
        src = np.zeros(len(self.tissue), np.int64) if self.fibre_source is None else self.fibre_source
        counts = np.bincount(src, minlength=len(FIBRE_SOURCES))
        return {n: int(c) for n, c in zip(FIBRE_SOURCES, counts, strict=True) if c}

    @property
    def control_names(self) -> list[str]:
        return self.scheme.control_names

    def control_counts(self) -> dict[str, int]:
        counts = np.bincount(self.control[self.control >= 0], minlength=len(self.control_names))
        return {n: int(c) for n, c in zip(self.control_names, counts, strict=True)}

    def tissue_counts(self) -> dict[str, int]:
        counts = np.bincount(self.tissue, minlength=len(TISSUES))
        return {n: int(c) for n, c in zip(TISSUES, counts, strict=True)}

    def tissue_volumes(self) -> dict[str, float]:
        vol = np.bincount(self.tissue, weights=self.volume, minlength=len(TISSUES))
        return {n: float(v) for n, v in zip(TISSUES, vol, strict=True)}


def _centroid_mm(anatomy: Anatomy, site: str) -> np.ndarray | None:
    vox = anatomy.attachments.get(site)
    if vox is None or len(vox) == 0:
        return None
    return voxel_to_mm(np.asarray(vox, float), shape=anatomy.shape, spacing=anatomy.spacing).mean(axis=0)


def anatomy_geometry(anatomy: Anatomy, grid: np.ndarray) -> Geometry:
    """Midsagittal plane (centre slice of the TV label), which side is left, and the GG fan's landmarks."""
    i_c = centre_slice(np.isin(grid, TV_CODES))
    x_mid = anatomy.spacing * i_c
    lefts = [c for c in (_centroid_mm(anatomy, s) for s in ("sg_styloid_left", "hg_hyoid_left")) if c is not None]
    rights = [c for c in (_centroid_mm(anatomy, s) for s in ("sg_styloid_right", "hg_hyoid_right")) if c is not None]
    left_low = True
    if lefts and rights:
        left_low = bool(np.mean([c[0] for c in lefts]) <= np.mean([c[0] for c in rights]))
    return Geometry(
        x_mid=float(x_mid),
        left_is_low_x=left_low,
        gg_origin=_centroid_mm(anatomy, "gg_mandible"),
        gg_hyoid=_centroid_mm(anatomy, "gg_hyoid"),
    )


def shift_directions(scheme: Scheme, anatomy: Anatomy) -> dict[str, list[float]]:
    """Displacement per mm of ``shift_mm`` for the hyoid and mandible node sets (docs/design/pipeline.md §2 step 6, dissertation §6.1.1, §6.2.3)."""
    if scheme.shift == "geniohyoid":
        # The geniohyoid inserts on the body of the hyoid, where GG's inferior fibres insert too: the
        # gg_hyoid site, not the whole hyoid bone set (whose greater horns pull its centroid back and up).
        hy = _centroid_mm(anatomy, "gg_hyoid")
        hy = _centroid_mm(anatomy, "hyoid") if hy is None else hy
        md = _centroid_mm(anatomy, "gg_mandible")
        if hy is None or md is None:
            raise AssignError(f"scheme {scheme.name!r}: the geniohyoid line needs the hyoid and gg_mandible sites")
        d = md - hy
        d[0] = 0.0  # no side-to-side movement (§6.2.3)
        if np.linalg.norm(d) == 0:
            raise AssignError("anatomy: hyoid and mandibular symphysis coincide in the sagittal plane")
        d = d / np.linalg.norm(d)
        return {"hyoid": [float(v) for v in d], "mandible": [0.0, 0.0, 0.0]}
    return {"hyoid": [0.0, 1.0, -1.0], "mandible": [0.0, 1.0, -1.0]}


def check_mesh(mesh: Mesh) -> None:
    """AssignError unless the mesh can become a model: finite coordinates, tets over its nodes, every tet
    positively oriented (FEBio's node order; an inverted tet would only fail later, in the solver)."""
    pts, tets = np.asarray(mesh.points), np.asarray(mesh.tets)
    if not np.isfinite(pts).all():
        raise AssignError("mesh: a node coordinate is NaN or infinite")
    if tets.size and (tets.min() < 0 or tets.max() >= len(pts)):
        raise AssignError("mesh: an element refers to a node that does not exist")
    vol = mesh.signed_volumes
    bad = np.flatnonzero(vol <= 0)
    if bad.size:
        raise AssignError(f"mesh: {bad.size} inverted or flat element(s) (signed volume <= 0), the first is element "
                          f"{int(bad[0]) + 1} (1-based, volume {float(vol[bad[0]]):.3g} mm³); fix the mesh "
                          "(or swap two of its nodes) before assigning")


def assign_properties(
    anatomy: Anatomy,
    mesh: Mesh,
    scheme: Scheme,
    *,
    hyoid: bool = False,
    n_laminae: int = 100,
    m_laminae: int = 20,
    radius_mm: float = 2.0,
) -> Assignment:
    """Run AssignProperties (docs/design/pipeline.md §2) on ``mesh`` in ``anatomy`` with the control ``scheme``.

    Raises AssignError on bad input (mesh outside the volume, empty attachment site, a scheme that does
    not partition the muscle elements, missing fibre field).
    """
    if n_laminae < 1 or m_laminae < 1:
        raise AssignError("the numbers of laminae N and M must be at least 1")
    check_mesh(mesh)
    hyoid = hyoid or scheme.hyoid
    grid = upstream.consolidate(anatomy.labels)
    centres = mesh.centroids
    cc = centre_codes(grid, centres, anatomy.spacing)
    code = cc.codes
    tissue = CODE_TO_TISSUE[code]  # TV (5) and GG∩TV (8) are refined by the laminae below

    # TV laminae (step 3) on the centre sagittal slice of the TV label (codes 5 and 8).
    line = fit_centre_line(np.isin(grid, TV_CODES), anatomy.spacing)
    tv_lamina = np.full(len(code), -1, dtype=np.int64)
    in_tv = np.isin(code, TV_CODES)
    tv_lamina[in_tv] = line.lamina(centres[in_tv][:, 1:], n_laminae)
    tissue[(code == 5) & (tv_lamina % 2 == 1)] = TISSUES.index("VR")

    # GG/VR interdigitation (step 4) of the overlap.
    bounds = fit_gg_bounds(np.isin(grid, (2, OVERLAP_CODE)), anatomy.spacing)
    gg_lamina = np.full(len(code), -1, dtype=np.int64)
    over = code == OVERLAP_CODE
    gg_lamina[over] = bounds.lamina(centres[over][:, :2], m_laminae)
    tissue[over] = np.where(gg_lamina[over] % 2 == 1, TISSUES.index("VR"), TISSUES.index("GG"))

    geo = anatomy_geometry(anatomy, grid)
    control = control_index(scheme, tissue, centres, geo)

    # Fibres (step 5): that muscle's control vectors, or the control's fixed fibre.
    fibre = np.zeros((len(code), 3))
    for t, muscle in enumerate(TISSUES[:MUCOSA]):
        sel = np.flatnonzero(tissue == t)
        if not sel.size:
            continue
        field_ = anatomy.fibres.get(FIBRE_FILE[muscle])
        if field_ is None or len(field_.loc) == 0:
            raise AssignError(f"anatomy: no fibre control vectors fibres/{FIBRE_FILE[muscle]}_loc.txt for {muscle}")
        fibre[sel] = upstream.interpolate(field_, centres[sel])
    source = np.zeros(len(code), np.int64)
    if anatomy.fibre_image is not None:
        fibre, source = fibres_from_image(anatomy, grid, code, tissue, centres, fibre)
    for k, c in enumerate(scheme.controls):
        if c.fibre is not None:
            fibre[control == k] = c.fibre
            source[control == k] = FIBRE_SOURCES.index("the scheme's fixed fibre")
    source[tissue == MUCOSA] = FIBRE_SOURCES.index("none (mucosa)")
    norms = np.linalg.norm(fibre, axis=1)
    bad = (tissue != MUCOSA) & ~(norms > 0)
    if bad.any():
        raise AssignError(f"fibre interpolation gave {int(bad.sum())} zero or NaN fibre vectors")
    fibre[tissue != MUCOSA] /= norms[tissue != MUCOSA, None]

    nodes = attachment_sets(mesh.points, anatomy.attachments, anatomy.shape, anatomy.spacing, hyoid=hyoid, radius_mm=radius_mm)
    return Assignment(
        scheme=scheme,
        tissue=tissue,
        code=code,
        how=cc.how,
        tv_lamina=tv_lamina,
        gg_lamina=gg_lamina,
        control=control,
        fibre=fibre,
        volume=np.abs(mesh.signed_volumes),
        nodes=nodes,
        geometry=geo,
        centre_line=line,
        gg_bounds=bounds,
        hyoid=hyoid,
        shift_per_mm=shift_directions(scheme, anatomy) if hyoid else {},
        n_laminae=n_laminae,
        m_laminae=m_laminae,
        fibre_source=source,
    )


def fibres_from_image(anatomy: Anatomy, grid, code, tissue, centres, fibre):
    """Step 5 with a fibre image: the image's direction (tensor-interpolated within the element's own
    region) where its FA reaches the threshold; the control-vector fibre elsewhere. Returns (fibre, source)."""
    image = anatomy.fibre_image
    fibre = fibre.copy()
    source = np.zeros(len(code), np.int64)
    muscle = tissue != MUCOSA
    laminated = np.isin(code, TV_CODES)
    cand = np.flatnonzero(muscle & ~laminated)
    d, fa = upstream.interpolate_image(image, grid, code[cand], centres[cand], anatomy.spacing)
    use = fa >= image.fa_threshold
    fibre[cand[use]] = d[use]
    source[cand[use]] = FIBRE_SOURCES.index("fibre image")
    source[cand[(fa >= 0) & ~use]] = FIBRE_SOURCES.index("control vectors: FA below the threshold")
    source[cand[fa < 0]] = FIBRE_SOURCES.index("control vectors: outside the fibre image")
    source[muscle & laminated] = FIBRE_SOURCES.index("control vectors: laminated region")
    return fibre, source
