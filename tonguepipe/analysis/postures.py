"""Postures: a study's usable runs read from its results store, on the surface subset of its mesh.

Every analysis reads ``<study>/results.h5`` (``tonguepipe.store.open_results``) through
:func:`load_postures`, which keeps the runs whose status is ``ok`` (failed and pending runs are excluded
*and counted*: the count is in :class:`Postures`, in the tables' notes and in a log warning). Postures are
the deformed positions of the surface subset (``subset.py``), computed once per mesh and cached in
``analysis/surface_subset.npz``; a second study (``against``, ``test``, ``basis``) must share the mesh
(same ``mesh_hash``) and is read on the first study's subset. :func:`study_and_basis` adds the PCA basis
a study's parameters come from (its own, or another study's).

Runs solved elsewhere and kept only on the surface subset (the reproduction's progress archive, after
``runs/`` was lost) are read from ``analysis/kept_postures.npz`` (:func:`write_kept`): a run that the store
has not finished takes its status and posture from there, so every analysis sees store and kept runs as one
study.
"""

from __future__ import annotations

import hashlib
import logging
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tonguepipe.atomic import atomic_path
from tonguepipe.errors import AnalysisError
from tonguepipe.layout.study import StudyDir

from .pca import PCABasis, fit_pca, stack_postures
from .subset import TARGET_FACES, SurfaceSubset, surface_subset

log = logging.getLogger(__name__)

SUBSET_FILE = "surface_subset.npz"
#: Runs of the study kept elsewhere on the surface subset (:func:`write_kept`), merged by :func:`load_postures`.
KEPT_FILE = "kept_postures.npz"

@dataclass(frozen=True)
class Postures:
    """The usable runs of one study on a surface subset.

    X: (n_ok, 3·n_sub) deformed coordinates (mm); activations: (n_ok, n_controls) MPa; run_ids: (n_ok,);
    rest: (3·n_sub,) the reference (undeformed) posture; excluded: status -> count of runs left out.
    """

    study: str
    folder: Path | None
    controls: list[str]
    run_ids: np.ndarray
    activations: np.ndarray
    X: np.ndarray
    rest: np.ndarray
    subset: SurfaceSubset
    mesh_hash: str
    n_runs: int
    excluded: dict[str, int] = field(default_factory=dict)

    @property
    def n_ok(self) -> int:
        return int(self.X.shape[0])

    @property
    def n_excluded(self) -> int:
        return int(sum(self.excluded.values()))

    def exclusion_note(self) -> str:
        if not self.n_excluded:
            return f"{self.study}: all {self.n_runs} runs used."
        parts = ", ".join(f"{v} {k}" for k, v in sorted(self.excluded.items()))
        return f"{self.study}: {self.n_ok} of {self.n_runs} runs used; excluded {self.n_excluded} ({parts})."


def _mesh_key(res) -> str:
    """The mesh identity of a store: its ``mesh_hash`` attribute, else a hash of points and tets."""
    h = getattr(res, "mesh_hash", None)
    if h:
        return str(h)
    d = hashlib.sha256(np.ascontiguousarray(res.points, dtype=np.float64).tobytes())
    d.update(np.ascontiguousarray(res.tets, dtype=np.int64).tobytes())
    return "arrays:" + d.hexdigest()


def cached_subset(points: np.ndarray, tets: np.ndarray, key: str, folder: Path | None,
                  target_faces: int = TARGET_FACES) -> SurfaceSubset:
    """The surface subset of the mesh ``key`` (points, tets), read from / written to ``<folder>/analysis``."""
    cache = folder / "analysis" / SUBSET_FILE if folder is not None else None
    if cache is not None and cache.is_file():
        try:
            with np.load(cache) as z:
                if str(z["mesh_hash"]) == key and int(z["target_faces"]) == target_faces:
                    return SurfaceSubset(node_ids=z["node_ids"].astype(np.int64), faces=z["faces"].astype(np.int64))
        except (OSError, KeyError, ValueError):
            log.warning("ignoring unreadable surface-subset cache %s", cache)
    log.info("surface subset of the mesh (decimation, once per mesh)")
    sub = surface_subset(np.asarray(points), np.asarray(tets), target_faces)
    if cache is not None:
        with atomic_path(cache) as tmp:
            np.savez(tmp, node_ids=sub.node_ids, faces=sub.faces, mesh_hash=key, target_faces=target_faces)
    return sub


def write_kept(folder: Path, run_ids, status, node_ids: np.ndarray, mesh_hash: str, U: np.ndarray) -> None:
    """Keep runs of the study at ``folder`` that its store lacks: ``U`` (n, n_sub, 3) displacements (mm) on
    the subset nodes ``node_ids`` of the mesh ``mesh_hash`` (rows of a run that is not ok are ignored)."""
    with atomic_path(Path(folder) / "analysis" / KEPT_FILE) as tmp:
        np.savez(tmp, run_id=np.asarray(run_ids, str), status=np.asarray(status, str),
                 node_ids=np.asarray(node_ids, np.int64), mesh_hash=mesh_hash, U=np.asarray(U, np.float64))


def kept_run_ids(folder: Path) -> set[str]:
    """The run ids of a study folder's kept runs (empty without any)."""
    path = Path(folder) / "analysis" / KEPT_FILE
    if not path.is_file():
        return set()
    with np.load(path) as z:
        return {str(r) for r in z["run_id"]}


def _kept(folder: Path | None, key: str, name: str) -> dict | None:
    """The kept runs of a study folder ({run_id, status, node_ids, U}), or None; AnalysisError when they are
    from another mesh."""
    path = folder / "analysis" / KEPT_FILE if folder is not None else None
    if path is None or not path.is_file():
        return None
    with np.load(path) as z:
        kept = {k: z[k] for k in ("run_id", "status", "node_ids", "U")}
        if str(z["mesh_hash"]) != key:
            raise AnalysisError(f"{name}: its kept runs ({path.name}) are from another mesh "
                                f"({str(z['mesh_hash'])[:12]}… against {key[:12]}…)")
    return kept


def _merge_kept(kept: dict, run_ids: np.ndarray, status: np.ndarray, nodes: np.ndarray, name: str):
    """(status, {store row: kept row of an ok run}, the subset's columns in the kept nodes) with the store's
    pending runs taken from ``kept``."""
    have = kept["node_ids"]
    col = np.searchsorted(have, nodes)
    if (col >= have.size).any() or (have[col] != nodes).any():
        raise AnalysisError(f"{name}: its kept runs lack some of the surface subset's nodes")
    where = {str(r): i for i, r in enumerate(kept["run_id"])}
    status = status.copy()
    rows = {}
    for k, rid in enumerate(run_ids):
        j = where.get(str(rid))
        if status[k] == "pending" and j is not None:
            status[k] = str(kept["status"][j])
            if status[k] == "ok":
                rows[k] = j
    return status, rows, col


def _open(study_or_results):
    """(results, folder or None, owned) for a Results object, a study name/folder or a results.h5 path."""
    if hasattr(study_or_results, "displacements"):
        return study_or_results, None, False
    from tonguepipe.config import study_path
    from tonguepipe.store import open_results

    p = Path(study_or_results)
    if p.suffix == ".h5" and p.is_file():
        folder, h5 = p.parent, p
    else:
        folder = study_path(study_or_results)
        h5 = StudyDir(folder).store
    if not h5.is_file():
        raise AnalysisError(f"{study_or_results}: no results store at {h5}")
    return open_results(h5), folder, True


def load_postures(study_or_results, *, subset: SurfaceSubset | None = None, mesh_hash: str | None = None,
                  target_faces: int = TARGET_FACES) -> Postures:
    """Read a study's ok runs as postures on ``subset`` (computed from its own mesh when None).

    ``mesh_hash``: the mesh the subset belongs to; a study on another mesh raises AnalysisError.
    """
    res, folder, owned = _open(study_or_results)
    try:
        name = str(getattr(res, "study", None) or (folder.name if folder else "study"))
        key = _mesh_key(res)
        if mesh_hash is not None and key != mesh_hash:
            raise AnalysisError(
                f"{name}: its mesh ({key[:12]}…) differs from the first study's ({mesh_hash[:12]}…); "
                "postures on different meshes cannot be compared"
            )
        if subset is None:
            subset = cached_subset(res.points, res.tets, key, folder, target_faces)
        points = np.asarray(res.points, dtype=np.float64)
        if subset.node_ids.size and subset.node_ids.max() >= points.shape[0]:
            raise AnalysisError(f"{name}: surface subset refers to node {subset.node_ids.max()}, mesh has {points.shape[0]}")
        status = np.asarray(res.status).astype(str)
        run_ids = _run_ids(res, status.size)
        kept = _kept(folder, key, name)
        rows, col = {}, None
        if kept is not None:
            status, rows, col = _merge_kept(kept, run_ids, status, subset.node_ids, name)
        ok = status == "ok"
        excluded: dict[str, int] = {}
        for s in np.unique(status[~ok]):
            excluded[str(s)] = int((status == s).sum())
        if excluded:
            log.warning("%s: excluding %d of %d runs (%s)", name, int((~ok).sum()), status.size,
                        ", ".join(f"{v} {k}" for k, v in excluded.items()))
        idx = np.flatnonzero(ok)
        if idx.size == 0:
            raise AnalysisError(f"{name}: no completed runs (of {status.size}) to analyse")
        log.info("%s: reading %d postures", name, idx.size)
        in_store = ~np.isin(idx, list(rows))
        disp = np.empty((idx.size, subset.n_nodes, 3))
        if in_store.any():
            disp[in_store] = res.displacements(runs=idx[in_store], nodes=subset.node_ids)
        for pos in np.flatnonzero(~in_store):
            disp[pos] = kept["U"][rows[idx[pos]]][col]
        ref = points[subset.node_ids]
        X = stack_postures(ref, disp)
        if not np.all(np.isfinite(X)):
            bad = int((~np.isfinite(X).all(axis=1)).sum())
            raise AnalysisError(f"{name}: {bad} runs marked ok have non-finite displacements")
        return Postures(
            study=name, folder=folder, controls=list(res.controls), run_ids=run_ids[idx],
            activations=np.asarray(res.activations, dtype=np.float64)[idx], X=X, rest=ref.reshape(-1),
            subset=subset, mesh_hash=key, n_runs=int(status.size), excluded=excluded,
        )
    finally:
        if owned:
            res.close()


def _run_ids(res, n: int) -> np.ndarray:
    """(n,) run ids: the Results attribute (the store's reader, ``tonguepipe.store``) if it has one, else
    numbers."""
    for attr in ("run_id", "run_ids"):
        v = getattr(res, attr, None)
        if v is not None and len(v) == n:
            return np.asarray(v).astype(str)
    return np.array([f"run{i:05d}" for i in range(n)])


def basis_of(data: Postures, n_components: int) -> PCABasis:
    if data.n_ok < n_components + 1:
        raise AnalysisError(
            f"{data.study}: {data.n_ok} usable runs are too few for {n_components} components (need ≥ {n_components + 1})"
        )
    basis = fit_pca(data.X, min_runs=n_components + 1)
    if basis.components.shape[0] < n_components:
        raise AnalysisError(
            f"{data.study}: the postures span only {basis.components.shape[0]} dimensions; cannot keep {n_components} components"
        )
    return basis


def study_and_basis(study_dir, basis_study, n_components: int) -> tuple[Postures, PCABasis, str]:
    """A study's postures and the PCA basis its parameters come from (its own, or ``basis_study``'s)."""
    data = load_postures(study_dir)
    if basis_study is None:
        return data, basis_of(data, n_components), ""
    b = load_postures(basis_study, subset=data.subset, mesh_hash=data.mesh_hash)
    return data, basis_of(b, n_components), f" Parameters on the basis of {b.study}. " + b.exclusion_note()
