"""`tonguepipe export viewer`: a study's Tongue Viewer files (App. C, docs/design/pipeline.md §6) in one folder.

For study S (seen on basis B when given, named ``S`` or ``S_on_B``) the folder gets::

    S.xml                               the §C.2 settings file naming everything below
    S_static_connectivity.bin           the whole mesh surface (uint16 triangles over its surface nodes)
    S_static/rest.bin, S_static/<run_id>.bin   static postures: rest and every ok run (float32 xyz)
    S_connectivity.bin                  the surface subset's triangles (dynamic mode)
    S_eigen.bin                         the full 3n × 3n eigenvector matrix, column-major float64
    S_means.bin, S_initial.bin          3n float64: the basis's mean posture; the rest posture's parameters
    S_range.bin                         3n minima then 3n maxima of the study's parameters
    S_hull.bin                          the hull facets of the first k parameters (a·x ≤ 1 inside)
    S_ann_controls_to_parameters.bin    the forward network (Table C.1)
    S_ann_parameters_to_controls.bin    the inverse network
    S_p1_illustration.txt … S_pk_…      parameter scores (§C.4): p_j from its minimum to its maximum and back
    S_controls_illustration.txt         a control score: each control in turn from 0 to its maximum and back

The PCA keeps only the components with variance (at most runs − 1 of them); App. C wants the whole square
eigenvector matrix and a mean, range and initial value for *every* parameter (§C.2 notes 3-4), so the basis
is completed with an orthonormal basis of the null space (QR), whose parameters are 0 for the sample's
postures (ranges ≈ 0) and carry the part of the rest posture outside the sample's span (``initial``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tonguepipe.errors import InputFileError
from tonguepipe.layout.output_dir import claim_output_dir

from . import viewer_files as vf
from .viewer_model import ViewerModel, load_viewer_model

SCORE_SECONDS = 2.0  # each sweep of an illustration score: there and back in 2 s
#: Written first into the export's folder: its files are ours to replace (a folder holding others is refused).
EXPORT_MARKER = ".tonguepipe-export-viewer"


@dataclass
class ViewerExport:
    settings: Path                                   # the viewer's settings XML
    files: list[Path] = field(default_factory=list)  # every file written, the settings first
    n_points: int = 0                                # points of the dynamic (PCA) surface
    n_triangles: int = 0                             # its triangles
    n_static_points: int = 0                         # points of the static mode's mesh surface
    n_static_postures: int = 0                       # static postures: the rest posture and every ok run
    n_facets: int = 0                                # facets of the parameter space's hull
    n_bytes: int = 0                                 # the files' total size, bytes
    notes: list[str] = field(default_factory=list)   # the viewer model's notes


def full_basis(components: np.ndarray) -> np.ndarray:
    """(k_all, m) orthonormal rows -> (m, m) orthogonal matrix whose first k_all columns are those rows and
    the rest an orthonormal basis of their null space (from a full QR)."""
    from scipy.linalg import qr

    C = np.asarray(components, dtype=np.float64)
    k_all, m = C.shape
    Q, _ = qr(C.T, mode="full")
    E = np.empty((m, m))
    E[:, :k_all] = C.T
    E[:, k_all:] = Q[:, k_all:]
    return E


def _local_faces(tets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    from tonguepipe.mesh.surface import boundary_faces

    faces = boundary_faces(np.asarray(tets, dtype=np.int64))
    ids = np.unique(faces)
    return ids, np.searchsorted(ids, faces)


def export_viewer(study, out, *, model: ViewerModel | None = None, static: bool = True, fps: int = 30,
                  say=lambda _m: None) -> ViewerExport:
    """Write the App. C files of ``study`` into ``out``; returns what was written.

    ``model``: the study's viewer model (:func:`load_viewer_model`, which owns its options: the basis, the
    components, the networks); default: the study's own, loaded with the defaults. ``static``: a static
    posture per ok run (False: the rest shape only); ``fps``: frames per second of the animation scores.
    """
    from tonguepipe.store import open_results

    vm = model or load_viewer_model(study, say=say)
    out = claim_output_dir(out, EXPORT_MARKER, "export viewer")
    name = vm.study if vm.basis_study == vm.study else f"{vm.study}_on_{vm.basis_study}"
    k, n = vm.n_components, vm.n_points
    if n > vf.MAX_POINTS:
        raise InputFileError(f"{vm.study}: the surface subset has {n} nodes, more than App. C's uint16 "
                             f"connectivity can index ({vf.MAX_POINTS})")
    files: list[Path] = []
    notes = list(vm.notes)

    def put(path: Path) -> str:
        files.append(path)
        return path.relative_to(out).as_posix()

    # Static mode: the whole surface of the mesh, rest and every ok run.
    with open_results(vm.study_dir if vm.study_dir is not None else study) as res:
        s_ids, s_faces = _local_faces(res.tets)
        if s_ids.size > vf.MAX_POINTS:
            raise InputFileError(f"{vm.study}: the mesh surface has {s_ids.size} nodes, more than App. C's "
                                 f"uint16 connectivity can index ({vf.MAX_POINTS})")
        s_conn = put(vf.write_connectivity(out / f"{name}_static_connectivity.bin", s_faces))
        points = np.asarray(res.points, dtype=np.float64)[s_ids]
        put(vf.write_static(out / f"{name}_static" / "rest.bin", points))
        n_static = 1
        if static:
            ok = np.flatnonzero(res.ok)
            for start in range(0, ok.size, 256):
                part = ok[start : start + 256]
                u = res.displacements(runs=part, nodes=s_ids)
                for i, ui in zip(part, u, strict=True):
                    put(vf.write_static(out / f"{name}_static" / f"{res.run_id[i]}.bin", points + ui))
            n_static += ok.size

    # Dynamic mode: PCA of the subset, networks, hull.
    conn = put(vf.write_connectivity(out / f"{name}_connectivity.bin", vm.faces))
    say(f"{name}: completing the {vm.components.shape[0]}-component basis to {3 * n} × {3 * n} ...")
    E = full_basis(vm.components)
    S_all = (vm.postures - vm.mean) @ E
    initial = (vm.rest.reshape(-1) - vm.mean) @ E
    eigen = put(vf.write_eigenvectors(out / f"{name}_eigen.bin", E))
    means = put(vf.write_vector(out / f"{name}_means.bin", vm.mean))
    rng = put(vf.write_ranges(out / f"{name}_range.bin", S_all.min(axis=0), S_all.max(axis=0)))
    init = put(vf.write_vector(out / f"{name}_initial.bin", initial))
    rows = vm.hull.rows if vm.hull.rows is not None else np.zeros((0, k))
    if vm.hull.rows is None:
        notes.append("hull file empty: " + (vm.hull.note or "no facets"))
    hull = put(vf.write_hull(out / f"{name}_hull.bin", rows))
    c2p = put(vf.write_network(out / f"{name}_ann_controls_to_parameters.bin", vm.forward_net))
    p2c = put(vf.write_network(out / f"{name}_ann_parameters_to_controls.bin", vm.backward_net))

    # Animation scores: each parameter swept over its range, the others at the rest posture's values.
    lo, hi = vm.param_range
    for j in range(k):
        vals = np.tile(vm.rest_params[:k], (3, 1))
        vals[:, j] = [lo[j], hi[j], lo[j]]
        put(vf.write_score(out / f"{name}_p{j + 1}_illustration.txt", [0.0, SCORE_SECONDS / 2, SCORE_SECONDS],
                           vals, fps))
    a_max = vm.activations.max(axis=0)
    c = len(vm.controls)
    times, vals = [], []
    for i in range(c):
        for step, level in enumerate((0.0, 1.0)):
            row = np.zeros(c)
            row[i] = level * a_max[i]
            times.append(SCORE_SECONDS * (i + 0.5 * step))
            vals.append(row)
    times.append(SCORE_SECONDS * c)
    vals.append(np.zeros(c))
    put(vf.write_score(out / f"{name}_controls_illustration.txt", times, vals, fps))

    settings = vf.Settings(
        controls=list(vm.controls), parameters=[f"P{j + 1}" for j in range(k)],
        s_n_points=int(s_ids.size), s_n_triangles=int(s_faces.shape[0]), s_connectivity=s_conn,
        d_n_points=n, d_n_triangles=int(vm.faces.shape[0]), d_connectivity=conn, d_eigen=eigen, d_means=means,
        d_range=rng, d_initial=init, d_n_hull=int(rows.shape[0]), d_hull=hull,
        ann_controls_to_parameters=c2p, ann_parameters_to_controls=p2c,
    )
    xml = out / f"{name}.xml"
    vf.write_settings(xml, settings)
    files.insert(0, xml)
    return ViewerExport(settings=xml, files=files, n_points=n, n_triangles=int(vm.faces.shape[0]),
                        n_static_points=int(s_ids.size), n_static_postures=n_static, n_facets=int(rows.shape[0]),
                        n_bytes=int(sum(f.stat().st_size for f in files)), notes=notes)
