"""Everything a Tongue Viewer shows for one study, gathered from its results store and analyses.

A :class:`ViewerModel` holds the study's surface subset (docs/design/pipeline.md §5), the PCA basis its parameters come from
(the study's own, or ``basis``'s as in the dissertation's D2 on P1), the study's parameters and activations,
the two networks, the two linear regressions and the convex hull of the parameters. Both the App. C files
(``viewer.py``) and the browser viewer's data (``tonguepipe.viewer.site``) are written from it, and its
``forward``/``inverse`` methods are the Python evaluation the browser must reproduce (float64).

Networks: ``<study>/analysis/nets.npz`` (from ``tonguepipe analyse nets``) is used when it was trained on
these activations and parameters (its stored input/output minima and maxima are those of this study on
this basis); otherwise the networks are trained here with the same code and defaults.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np

from tonguepipe.errors import AnalysisError, InputFileError

log = logging.getLogger(__name__)

#: The browser viewer ships the hull facets while they take at most this many bytes of base64 float64
#: (≈ 48,000 facets of 7 parameters: the demo's D1 hull fits, D2's million facets do not); beyond, the page
#: computes the hull's gauge from the sample itself (runs and rest, the same budget: ≈ 48,000 points), and
#: beyond that too it asks the server (`viewer serve`) and shows the min/max box alone from a plain folder.
SITE_HULL_BYTES = 3_600_000
NETS_FILE = "nets.npz"
#: The viewer's footprint of a posture on the palate (a study whose model has one): a palate face is touched
#: when a surface node of the posture lies within FOOTPRINT_REACH_MM of its centre across its normal and at
#: most FOOTPRINT_TOUCH_MM in front of it (or behind it: a prediction is not held back by the palate, as a
#: solve is). The subset's nodes are ~3 mm apart: the reach covers the gaps between them.
FOOTPRINT_REACH_MM = 2.0
FOOTPRINT_TOUCH_MM = 0.5


@dataclass(frozen=True)
class Hull:
    """The range of the study's parameters: facet rows a with a·x ≤ 1 inside (App. C), or none when qhull
    could not make them (a flat sample); ``sample`` (n_runs + 1, k) always, for the LP test: the study's
    runs and the rest posture (zero activation gives the rest exactly, and it is where the viewer starts).

    ``tolerance``: the t of ``a·x ≤ t`` (the hull scaled by t about the runs' mean, the origin) for each way
    the point is made: "parameters" (set by hand: App. C's 1.0001) and, for a model's prediction from
    activations, "network" / "linear": 1.0001 or the model's largest ``a·x`` over the study's own runs
    and the rest, whichever is larger. Nearly every run of a design like D1 is a hull vertex (127 points
    in 7-D), so without it any fitting error puts the run's own prediction outside.
    """

    rows: np.ndarray | None
    sample: np.ndarray
    note: str = ""
    tolerance: dict = field(default_factory=dict)

    def tol(self, model: str | None = None) -> float:
        from .viewer_files import HULL_TOLERANCE

        return float(self.tolerance.get(model or "parameters", HULL_TOLERANCE))

    @property
    def n_facets(self) -> int:
        return 0 if self.rows is None else int(self.rows.shape[0])

    @cached_property
    def full(self) -> bool:
        """Does the sample span all k parameters? Then the origin (the runs' mean) is inside its hull and
        ``analysis.hull.gauge`` (the page's ``HullGauge``) applies; a flat sample needs the LP."""
        S = self.sample - self.sample.mean(axis=0)
        return bool(np.linalg.matrix_rank(S) == S.shape[1])

    def gauge(self, X: np.ndarray) -> np.ndarray:
        """(m,) the hull's gauge of each point: the simplex (``analysis.hull.gauge``) on a full sample, else
        HiGHS's LP (``gauge_lp``: inf off the flat sample's span)."""
        from tonguepipe.analysis.hull import gauge, gauge_lp

        return (gauge if self.full else gauge_lp)(self.sample, X)


@dataclass(frozen=True)
class ViewerModel:
    """One study seen through one basis (shapes: n subset nodes, k parameters, c controls, r runs).

    node_ids (n,) 0-based mesh ids; faces (f, 3) right-hand outward, local; rest (n, 3) mm; mean (3n,);
    components (k_all, 3n) every non-null component of the basis, the first k the parameters;
    run_ids (r,) the study's ok runs, whose parameters are scores (r, k), activations (r, c) MPa; rest_params (k_all,) the rest posture's
    parameters; forward/backward: ``analysis.nets.Net``; linear_forward/backward: ``LinearModel``.
    """

    study: str
    basis_study: str
    study_dir: Path | None
    controls: list[str]
    n_components: int
    node_ids: np.ndarray
    faces: np.ndarray
    rest: np.ndarray
    mean: np.ndarray
    components: np.ndarray
    variances: np.ndarray
    total_variance: float
    run_ids: np.ndarray
    scores: np.ndarray
    activations: np.ndarray
    postures: np.ndarray
    rest_params: np.ndarray
    forward_net: object
    backward_net: object
    linear_forward: object
    linear_backward: object
    hull: Hull
    mesh_hash: str = ""
    notes: list[str] = field(default_factory=list)
    #: the palate of the study's model, (vertices (m, 3) mm, faces (f, 3), normals towards the tongue), or None
    palate: tuple[np.ndarray, np.ndarray] | None = None

    @property
    def parameters(self) -> list[str]:
        return [f"p{j + 1}" for j in range(self.n_components)]

    @property
    def n_points(self) -> int:
        return int(self.node_ids.shape[0])

    @property
    def param_range(self) -> np.ndarray:
        """(2, k): minima, maxima of the study's parameters."""
        return np.vstack([self.scores.min(axis=0), self.scores.max(axis=0)])

    @property
    def u_max(self) -> float:
        """Largest displacement (mm) of a subset node over the study's runs: the colour scale's top."""
        d = (self.postures - self.rest.reshape(-1)).reshape(self.postures.shape[0], -1, 3)
        return float(np.linalg.norm(d, axis=2).max())

    # -- the evaluation the browser reproduces ------------------------------------------------------
    def footprint(self, positions: np.ndarray) -> np.ndarray:
        """(f,) bool: the palate faces a posture (n, 3) mm touches (see FOOTPRINT_*); none without a palate."""
        if self.palate is None:
            return np.zeros(0, bool)
        v, f = self.palate
        tri = v[f]
        c = tri.mean(axis=1)
        n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        n /= np.linalg.norm(n, axis=1, keepdims=True)
        d = np.asarray(positions, float).reshape(1, -1, 3) - c[:, None, :]
        along = np.einsum("fnk,fk->fn", d, n)
        across = np.einsum("fnk,fnk->fn", d, d) - along**2
        near = across <= FOOTPRINT_REACH_MM**2
        return (near & (along <= FOOTPRINT_TOUCH_MM)).any(axis=1)

    def posture(self, params: np.ndarray) -> np.ndarray:
        """(k,) parameters -> (n, 3) mm: mean + Σ p_j · component_j."""
        p = np.asarray(params, dtype=np.float64).ravel()
        return (self.mean + p @ self.components[: p.shape[0]]).reshape(-1, 3)

    def forward(self, activations, model: str = "network") -> np.ndarray:
        """(c,) activations (MPa) -> (k,) parameters by the forward network or linear regression."""
        a = np.asarray(activations, dtype=np.float64).reshape(1, -1)
        m = self.forward_net if model == "network" else self.linear_forward
        return m.predict(a)[0]

    def inverse(self, params, model: str = "network") -> np.ndarray:
        """(k,) parameters -> (c,) activations by the inverse network or linear regression."""
        p = np.asarray(params, dtype=np.float64).reshape(1, -1)
        m = self.backward_net if model == "network" else self.linear_backward
        return m.predict(p)[0]

    @property
    def box_tolerance(self) -> float:
        """mm by which a parameter may pass the sample's min/max and still count as in the box."""
        return 1e-9 * max(1.0, float(np.abs(self.hull.sample).max()))

    def inside(self, params, model: str | None = None) -> bool:
        """Is the parameter point inside the study's hull (App. C facets, else its gauge)? model: None for
        parameters set by hand, "network" / "linear" for that model's prediction (its tolerance)."""
        from .viewer_files import inside_hull

        x = np.asarray(params, dtype=np.float64).reshape(1, -1)
        t = self.hull.tol(model)
        lo, hi = self.hull_box
        if np.any(x < t * lo - self.box_tolerance) or np.any(x > t * hi + self.box_tolerance):
            return False
        if self.hull.rows is not None:
            return bool(inside_hull(self.hull.rows, x, tol=t)[0])
        return bool(self.hull.gauge(x)[0] <= t)

    @property
    def hull_box(self) -> tuple[np.ndarray, np.ndarray]:
        """(lo (k,), hi (k,)): the min/max box of the hull's sample (runs and rest); scaled by t with it."""
        return self.hull.sample.min(axis=0), self.hull.sample.max(axis=0)


def _max_rows(rows: np.ndarray, Q: np.ndarray) -> float:
    """max over queries and facets of a·x, in chunks: D2's million facets times its runs would not fit."""
    step = max(1, 2_000_000 // max(1, rows.shape[0]))
    return max(float((Q[i : i + step] @ rows.T).max()) for i in range(0, Q.shape[0], step))


def _nets_from_file(path: Path, A: np.ndarray, P: np.ndarray):
    """The (forward, backward) networks of an ``analyse nets`` nets.npz, or None if they were trained on
    other data (their scalings are the min/max of what they were trained on)."""
    from tonguepipe.analysis.nets import Net

    try:
        with np.load(path) as z:
            arrays = {k: z[k] for k in z.files}
    except (OSError, ValueError) as exc:
        log.warning("ignoring unreadable %s (%s)", path, exc)
        return None
    nets = []
    for tag, X, Y in (("forward", A, P), ("backward", P, A)):
        n_layers = sum(1 for k in arrays if k.startswith(f"{tag}_W"))
        try:
            net = Net(weights=[arrays[f"{tag}_W{i}"] for i in range(n_layers)],
                      biases=[arrays[f"{tag}_b{i}"] for i in range(n_layers)],
                      in_min=arrays[f"{tag}_in_min"], in_max=arrays[f"{tag}_in_max"],
                      out_min=arrays[f"{tag}_out_min"], out_max=arrays[f"{tag}_out_max"], n_iter=0)
        except KeyError:
            return None
        span = np.concatenate([np.ptp(X, axis=0), np.ptp(Y, axis=0)]) + 1e-300
        ours = np.concatenate([X.min(axis=0), Y.min(axis=0)]), np.concatenate([X.max(axis=0), Y.max(axis=0)])
        theirs = np.concatenate([net.in_min, net.out_min]), np.concatenate([net.in_max, net.out_max])
        if n_layers == 0 or theirs[0].shape != ours[0].shape or any(
                np.max(np.abs(a - b) / span) > 1e-6 for a, b in zip(ours, theirs, strict=True)):
            return None
        nets.append(net)
    return tuple(nets)


def load_viewer_model(study, *, basis=None, n_components: int | None = None, nets: str = "auto",
                      seed: int = 0, restarts: int = 5, hull: bool = True, say=lambda _m: None) -> ViewerModel:
    """Gather a study's viewer model.

    basis: the study whose PCA gives the parameters (default: the study itself). n_components: parameters
    (default 7, the dissertation's). nets: "auto" (the study's analysis/nets.npz when it fits, else train),
    "train" (always train), or a path to a nets.npz. hull: compute the qhull facets (False: LP only).
    """
    from tonguepipe.analysis.commands import load_postures
    from tonguepipe.analysis.hull import hull_facets
    from tonguepipe.analysis.nets import BACKWARD_HIDDEN, FORWARD_HIDDEN, train_net
    from tonguepipe.analysis.pca import DEFAULT_COMPONENTS, fit_pca
    from tonguepipe.analysis.regression import fit_linear

    k = DEFAULT_COMPONENTS if n_components is None else int(n_components)
    data = load_postures(study)
    notes = [data.exclusion_note()]
    bdata = data if basis is None else load_postures(basis, subset=data.subset, mesh_hash=data.mesh_hash)
    if basis is not None:
        notes.append(f"Parameters on the basis of {bdata.study}. " + bdata.exclusion_note())
    if bdata.n_ok < k + 1:
        raise AnalysisError(f"{bdata.study}: {bdata.n_ok} usable runs are too few for {k} components")
    pca = fit_pca(bdata.X, min_runs=k + 1)
    if pca.components.shape[0] < k:
        raise AnalysisError(f"{bdata.study}: the postures span only {pca.components.shape[0]} dimensions; "
                            f"cannot keep {k} components")
    P = pca.scores(data.X, k)
    A = data.activations
    rest_params = pca.scores(data.rest[None])[0]

    pair = None
    if nets == "auto" and data.folder is not None and (data.folder / "analysis" / NETS_FILE).is_file():
        pair = _nets_from_file(data.folder / "analysis" / NETS_FILE, A, P)
        if pair is None:
            say(f"{data.study}: analysis/{NETS_FILE} was trained on other parameters (basis or components); "
                "training the networks again")
        else:
            notes.append(f"Networks from analysis/{NETS_FILE} (tonguepipe analyse nets).")
    elif nets not in ("auto", "train"):
        if not Path(nets).is_file():
            raise InputFileError(f"{nets}: no such networks file (give auto, train or a nets.npz of `analyse nets`)")
        pair = _nets_from_file(Path(nets), A, P)
        if pair is None:
            raise AnalysisError(f"{nets}: these networks were not trained on {data.study}'s activations and "
                                "parameters (basis and components must match)")
        notes.append(f"Networks from {Path(nets).name}.")
    if pair is None:
        say(f"{data.study}: training the networks 7-7-7 and 20-7 ({restarts} seeds from {seed}) ...")
        pair = (train_net(A, P, FORWARD_HIDDEN, seed=seed, restarts=restarts),
                train_net(P, A, BACKWARD_HIDDEN, seed=seed, restarts=restarts))
        notes.append(f"Networks trained for this export (seeds {pair[0].seed} / {pair[1].seed}).")

    from .viewer_files import HULL_TOLERANCE

    lin_f, lin_b = fit_linear(A, P), fit_linear(P, A)
    sample = np.vstack([P, rest_params[None, :k]])
    rows, hull_note, tolerance = None, "", {"parameters": HULL_TOLERANCE}
    if hull:
        try:
            rows = hull_facets(sample).viewer_rows()
        except AnalysisError as exc:
            hull_note = f"no hull facets ({exc}); the range check uses the LP"
            notes.append(hull_note)
    A0 = np.vstack([A, np.zeros((1, A.shape[1]))])
    the_hull = Hull(rows=rows, sample=sample, note=hull_note, tolerance=tolerance)
    for name, m in (("network", pair[0]), ("linear", lin_f)):
        Q = m.predict(A0)
        worst = float(_max_rows(rows, Q) if rows is not None else the_hull.gauge(Q).max())
        tolerance[name] = max(HULL_TOLERANCE, worst * (1 + 1e-9))  # the_hull holds this dict
    palate = None
    if data.folder is not None:
        from tonguepipe.layout.model import ModelDir
        from tonguepipe.layout.study import StudyDir

        model = StudyDir(data.folder).model
        if model.model_json.is_file() and ModelDir.read(model.folder).palate is not None:
            pal = ModelDir.read(model.folder).palate_mesh()
            palate = (pal.points[: int(pal.faces.max()) + 1], pal.faces)
    return ViewerModel(
        study=data.study, basis_study=bdata.study, study_dir=data.folder, controls=list(data.controls),
        n_components=k, node_ids=data.subset.node_ids, faces=data.subset.faces,
        rest=data.rest.reshape(-1, 3), mean=pca.mean, components=pca.components, variances=pca.variances,
        total_variance=pca.total_variance, run_ids=data.run_ids, scores=P, activations=A, postures=data.X, rest_params=rest_params,
        forward_net=pair[0], backward_net=pair[1], linear_forward=lin_f, linear_backward=lin_b,
        hull=the_hull, mesh_hash=data.mesh_hash, notes=notes, palate=palate,
    )
