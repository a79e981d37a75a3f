"""Helpers shared by the test modules (no test module imports another: tests/test_test_layout.py checks it).

* The DEV model and the FEBio test double: ``dev_model`` turns the DEV reference deck c02_sl
  (tests/data/febio/dev; 1,886 nodes, controls SL TV VR GG) into a model folder that the real deck writer
  accepts, so studies can be built without the anatomy/mesh/assign stages. ``fake_febio`` writes a test double
  for the external FEBio program: it replays FEBio's own reference logs (normal termination, error termination
  with negative Jacobians, or a crash) chosen by the deck's levels, so the febio backend, the retry rule and
  the harvester are exercised on real FEBio output.
* Synthetic studies for the analysis tests: a hand-made tet box and displacements of known structure (a sum
  of ``n_modes`` smooth mode fields driven linearly, plus an optional small quadratic term, by the
  activations), so the postures' rank and the regressions' answers are known.
* Small meshes and decks: a structured cube mesh, the unit-cube deck of the solver's driver tests, a material
  node as the deck reader builds it, a Cholesky trap for the linear solvers.
* Processes, CLIs and disks for the reliability tests (studies on the DEV model with the FEBio double).

Pytest fixtures shared between modules are in tests/conftest.py.
"""

from __future__ import annotations

import contextlib
import itertools
import os
import shutil
import stat
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest
from _paths import DEV, dev_deck

from tonguepipe.solver.fe_model import MatNode

# -------------------------------------------------------------------- the DEV model and the FEBio test double

DEV_CONTROLS = ["SL", "TV", "VR", "GG"]


def dev_model(folder: Path) -> Path:
    """A model folder (model.feb, model.json, mesh.npz, ...) from the DEV deck c02_sl."""
    from tonguepipe.deck.reader import model_mesh_of_deck, read_deck
    from tonguepipe.layout.model import ModelDir, ModelFiles

    files = ModelFiles(folder)
    folder.mkdir(parents=True, exist_ok=True)
    shutil.copy(dev_deck("c02_sl"), files.model_feb)
    mesh = model_mesh_of_deck(files.model_feb)
    domains = [d.name for d in read_deck(files.model_feb).domains]
    model = {
        "scheme": "dev",
        "controls": DEV_CONTROLS,
        "control_elements": {"SL": 2000, "TV": 1550, "VR": 1495, "GG": 1970},
        "n_nodes": mesh.n_nodes,
        "n_el": mesh.n_el,
        "mesh_hash": "dev-c02",
        "tip_node": 130,
        "surface_nodes_file": "surface_nodes.txt",
        "fixed_nodes": {"post_patch": 23, "ant_patch": 7},
        "hyoid": False,
        "node_ids_1based": True,
        "domains": domains,
    }
    ModelDir.write(folder, model, mesh)
    return folder


FAKE = r'''#!{python}
"""Test double for FEBio: -i DECK -o LOG; replays a reference log chosen from the deck's levels."""
import gzip, os, re, signal, sys, time
args = sys.argv[1:]
deck, log = args[args.index("-i") + 1], args[args.index("-o") + 1]
text = open(deck).read()
m = re.search(r"levels \(MPa\) ([^,]*(?:, [A-Z]+=[0-9.e-]+)*)", text)
levels = dict(kv.split("=") for kv in m.group(1).split(", ")) if m and "=" in m.group(1) else {{}}
levels = {{k: float(v) for k, v in levels.items()}}
fixed = "stepping fixed" in text
time.sleep(float(os.environ.get("FAKE_FEBIO_SLEEP", "0")))
if os.environ.get("FAKE_FEBIO_RECORD"):
    open(os.environ["FAKE_FEBIO_RECORD"], "a").write(os.getcwd() + "\n")
ref = "{ref}"
if levels.get("TV") == 0.35 and levels.get("VR") == 0.35:
    open(log, "w").write(gzip.open(ref + "/c02_sl/febio.log.gz", "rt").read()[:5000])
    os.kill(os.getpid(), signal.SIGSEGV)
if levels.get("GG") == 0.35 and not fixed:
    open(log, "w").write(gzip.open(ref + "/c08c_sl_ascl100/febio.log.gz", "rt").read())
    sys.exit(1)
open(log, "w").write(gzip.open(ref + "/c02_sl/febio.log.gz", "rt").read())
sys.exit(0)
'''


def fake_febio(folder: Path) -> Path:
    """An executable ``febio4`` test double in ``folder`` (see the module docstring)."""
    folder.mkdir(parents=True, exist_ok=True)
    exe = folder / "febio4"
    exe.write_text(FAKE.format(python=sys.executable, ref=DEV))
    exe.chmod(exe.stat().st_mode | stat.S_IXUSR | stat.S_IXGRP | stat.S_IXOTH)
    return exe


#: The two runs of conftest's ``plotted_study`` (test_export_vtu.ROWS).
PLOTTED_ROWS = [{"SL": 0.35}, {"GG": 0.2, "TV": 0.1}]


def levels_csv(path: Path, rows: list[dict]) -> Path:
    lines = [",".join(DEV_CONTROLS)] + [",".join(str(r.get(c, 0)) for c in DEV_CONTROLS) for r in rows]
    path.write_text("\n".join(lines) + "\n")
    return path


def cli_env(tmp_path: Path, **extra) -> dict:
    env = {**os.environ, "TONGUEPIPE_RUNS": str(tmp_path / "runs"), **extra}
    return env


# ------------------------------------------------------------------------------- synthetic studies (analysis)

CONTROLS4 = ["GG", "HG", "TV", "SL"]


def box_mesh(nx: int = 6, ny: int = 8, nz: int = 5, size=(20.0, 30.0, 15.0)) -> tuple[np.ndarray, np.ndarray]:
    """A box of nx·ny·nz cubes, each split into 6 positively oriented tets (Kuhn). -> points (mm), tets."""
    xs, ys, zs = (np.linspace(0, s, n + 1) for s, n in zip(size, (nx, ny, nz), strict=True))
    X, Y, Z = np.meshgrid(xs, ys, zs, indexing="ij")
    points = np.column_stack([X.ravel(), Y.ravel(), Z.ravel()])

    def nid(i, j, k):
        return (i * (ny + 1) + j) * (nz + 1) + k

    corners = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0), (0, 0, 1), (1, 0, 1), (0, 1, 1), (1, 1, 1)]
    paths = [(1, 3, 7), (1, 5, 7), (2, 3, 7), (2, 6, 7), (4, 5, 7), (4, 6, 7)]
    tets = []
    for i, j, k in itertools.product(range(nx), range(ny), range(nz)):
        c = [nid(i + a, j + b, k + d) for a, b, d in corners]
        for p in paths:
            tets.append([c[0], c[p[0]], c[p[1]], c[p[2]]])
    tets = np.array(tets, dtype=np.int64)
    p = points[tets]
    vol = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0])
    tets[vol < 0] = tets[vol < 0][:, [0, 2, 1, 3]]
    return points, tets


def gmsh_mesh(name: str, add_geometry, size: float, dim: int) -> tuple[np.ndarray, np.ndarray]:
    """What gmsh makes of the OCC geometry ``add_geometry(gmsh.model.occ)`` adds, at mesh size ``size``: (points
    (n, 3), 0-based triangles (dim 2) or positively oriented tets (dim 3)); for the analysis tests and
    benchmarks/bench_analysis*.py (which put tests/ on their path)."""
    import gmsh  # a base dependency: a broken install must fail here, not skip

    gmsh.initialize()
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add(name)
        add_geometry(gmsh.model.occ)
        gmsh.model.occ.synchronize()
        gmsh.option.setNumber("Mesh.MeshSizeMax", size)
        gmsh.model.mesh.generate(dim)
        tags, coords, _ = gmsh.model.mesh.getNodes()
        _, conn = gmsh.model.mesh.getElementsByType(2 if dim == 2 else 4)
    finally:
        gmsh.finalize()
    lookup = np.empty(int(tags.max()) + 1, dtype=np.int64)
    lookup[tags.astype(np.int64)] = np.arange(tags.size)
    points, cells = coords.reshape(-1, 3), lookup[conn.astype(np.int64).reshape(-1, dim + 1)]
    if dim == 3:
        p = points[cells]
        neg = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0]) < 0
        cells[neg] = cells[neg][:, [0, 2, 1, 3]]
    return points, cells


def mode_fields(points: np.ndarray, n_modes: int, seed: int = 0) -> np.ndarray:
    """(n_modes, n_nodes, 3) smooth displacement fields (mm per MPa), random but deterministic."""
    rng = np.random.default_rng(seed)
    c = (points - points.mean(axis=0)) / np.ptp(points, axis=0)
    out = np.empty((n_modes, points.shape[0], 3))
    for m in range(n_modes):
        w = rng.normal(size=(3, 3)) * 2.0
        ph = rng.uniform(0, np.pi, size=3)
        out[m] = 10.0 * np.sin(c @ w + ph) * rng.uniform(0.3, 1.0)
    return out


def factorial(levels, n_controls: int) -> np.ndarray:
    """Every combination of ``levels`` except the rest posture (all zero): D1/D2 style designs."""
    grid = np.array(list(itertools.product(levels, repeat=n_controls)), dtype=float)
    return grid[np.abs(grid).sum(axis=1) > 0]


def displacements(A: np.ndarray, modes: np.ndarray, quad: float = 0.0) -> np.ndarray:
    """(n_runs, n_nodes, 3) = A @ modes[:n_controls] (+ quad · (A²) @ modes[n_controls:2n_controls])."""
    n_c = A.shape[1]
    u = np.tensordot(A, modes[:n_c], axes=(1, 0))
    if quad:
        u += quad * np.tensordot(A**2, modes[n_c : 2 * n_c], axes=(1, 0))
    return u


def make_study(folder, A: np.ndarray, points, tets, modes, *, controls=CONTROLS4, quad: float = 0.0,
               status=None, name=None, mesh_hash="meshA", noise: float = 1e-3, seed: int = 0) -> str:
    """Write ``folder/results.h5`` for activations A (plus ``noise`` mm of Gaussian noise); returns the folder."""
    from tonguepipe.store import StoreMesh, StoreResults, StoreRuns, write_results

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    u = displacements(A, modes, quad)
    # The noise is a function of the activation pattern, so a run shared by two studies (D1 ⊂ D2) has
    # the same posture in both, as a deterministic solver gives.
    import zlib

    for i, a in enumerate(A):
        key = zlib.crc32(np.round(a, 9).tobytes()) + seed
        u[i] += noise * np.random.default_rng(key).normal(size=u.shape[1:])
    if status is not None:
        u = u.copy()
        u[np.asarray(status) != "ok"] = np.nan
    runs = StoreRuns(name or folder.name, controls, [f"r{i:04d}" for i in range(A.shape[0])], A, design="synthetic",
                     scheme="symmetric")
    write_results(folder / "results.h5", runs, StoreMesh(points, tets, mesh_hash=mesh_hash),
                  StoreResults(displacements=u, status=status))
    return str(folder)


# ----------------------------------------------------------------------------------- a structured cube mesh

def cube_mesh(n=3, size=1.0):
    """A structured cube of n³ cells, 6 positively oriented tets per cell (Kuhn split): (points, tets)."""
    g = np.arange(n + 1) * size / n
    points = np.stack(np.meshgrid(g, g, g, indexing="ij"), axis=-1).reshape(-1, 3)
    idx = np.arange((n + 1) ** 3).reshape(n + 1, n + 1, n + 1)
    paths = [(0, 1, 2), (0, 2, 1), (1, 0, 2), (1, 2, 0), (2, 0, 1), (2, 1, 0)]
    tets = []
    for i in range(n):
        for j in range(n):
            for k in range(n):
                for path in paths:
                    v = np.zeros(3, dtype=int)
                    chain = [idx[i, j, k]]
                    for axis in path:
                        v[axis] = 1
                        chain.append(idx[i + v[0], j + v[1], k + v[2]])
                    tets.append(chain)
    tets = np.array(tets, dtype=np.int64)
    # Make every tet positive in FEBio's order.
    p = points[tets]
    vol = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0])
    tets[vol < 0] = tets[vol < 0][:, [0, 1, 3, 2]]
    return points, tets


# ----------------------------------------------------------------- a material as the deck reader builds it

def node(type_, props=None, **params) -> MatNode:
    """A MatNode as read from a deck: params name=value, props name=[MatNode, ...]."""
    return MatNode(type=type_, tag="material", params={k: (v, None) for k, v in params.items()},
                   props=dict(props or {}), where="test")


# ----------------------------------------------------------- the unit-cube deck of the solver's driver tests

def _cube_tets():
    corners = np.array(list(itertools.product([0, 1], repeat=3)), float)[:, ::-1]  # (x,y,z) order
    idx = {tuple(c): i for i, c in enumerate(corners.astype(int).tolist())}
    tets = []
    for perm in itertools.permutations(range(3)):
        path = [np.zeros(3, int)]
        for ax in perm:
            p = path[-1].copy()
            p[ax] = 1
            path.append(p)
        t = [idx[tuple(p.tolist())] for p in path]
        x = corners[t]
        if np.linalg.det((x[1:] - x[0]).T) < 0:
            t[2], t[3] = t[3], t[2]
        tets.append(t)
    return corners, np.array(tets)


def cube_deck(*, spec="4.0", pull=0.2, steps=4, auto=True, material="mr", extra_mesh="",
              domain_type=None, tets=None, mat_type=None, include_from=None, dtmax=0.25):
    X, T = _cube_tets()
    if tets is not None:
        T = tets
    nodes = "\n".join(f'<node id="{i + 1}">{x[0]},{x[1]},{x[2]}</node>' for i, x in enumerate(X))
    elems = "\n".join(f'<elem id="{i + 1}">{",".join(str(v + 1) for v in t)}</elem>' for i, t in enumerate(T))
    base = [i + 1 for i, x in enumerate(X) if x[2] == 0]
    top = [i + 1 for i, x in enumerate(X) if x[2] == 1]
    if material == "mr":
        mat = '<c1>1</c1><c2>0.5</c2><k>50</k>'
        mtype = mat_type or "Mooney-Rivlin"
    else:
        mat = ('<c1>1</c1><c2>0</c2><c3>1e-12</c3><c4>0</c4><c5>0</c5><lam_max>1</lam_max><k>50</k>'
               + ('<fiber type="vector"><vector>0,0,1</vector></fiber>' if spec == "4.0"
                  else '<fiber type="vector">0,0,1</fiber>')
               + '<active_contraction><ascl lc="2">1</ascl><Tmax>0.5</Tmax><ca0>4.35</ca0>'
                 '<camax>4.35</camax><beta>4.75</beta><l0>1.58</l0><refl>2.04</refl></active_contraction>')
        mtype = mat_type or "trans iso Mooney-Rivlin"
    stepper = ('<time_stepper type="default"><max_retries>5</max_retries><opt_iter>10</opt_iter>'
               f'<dtmin>0.01</dtmin><dtmax>{dtmax}</dtmax></time_stepper>') if auto else ""
    if spec == "4.0":
        dt = f' type="{domain_type}"' if domain_type else ""
        mesh = f"""<Mesh><Nodes name="all">{nodes}</Nodes><Elements type="tet4" name="cube">{elems}</Elements>
<NodeSet name="base">{",".join(map(str, base))}</NodeSet><NodeSet name="top">{",".join(map(str, top))}</NodeSet>{extra_mesh}</Mesh>"""
        if include_from is not None:
            mesh = f'<Mesh from="{include_from}"/>'
        return f"""<?xml version="1.0"?>
<febio_spec version="4.0"><Module type="solid"/>
<Control><analysis>STATIC</analysis><time_steps>{steps}</time_steps><step_size>{1.0 / steps}</step_size>
<output_stride>1</output_stride>{stepper}
<solver type="solid"><dtol>0.001</dtol><etol>0.01</etol><rtol>0</rtol><lstol>0.9</lstol><max_refs>15</max_refs>
<qn_method type="BFGS"><max_ups>10</max_ups></qn_method></solver></Control>
<Material><material id="1" name="m" type="{mtype}">{mat}</material></Material>
{mesh}
<MeshDomains><SolidDomain name="cube" mat="m"{dt}/></MeshDomains>
<Boundary><bc name="fix" node_set="base" type="zero displacement"><x_dof>1</x_dof><y_dof>1</y_dof><z_dof>1</z_dof></bc>
<bc name="pull" node_set="top" type="prescribed displacement"><dof>z</dof><value lc="1">{pull}</value><relative>0</relative></bc></Boundary>
<LoadData><load_controller id="1" name="ramp" type="loadcurve"><interpolate>LINEAR</interpolate><extend>CONSTANT</extend>
<points><pt>0,0</pt><pt>1,1</pt></points></load_controller>
<load_controller id="2" name="act" type="loadcurve"><points><pt>0,0</pt><pt>1,1</pt></points></load_controller></LoadData>
<Output><plotfile type="febio"><var type="displacement"/></plotfile><logfile><node_data data="ux;uy;uz"/>
<element_data data="sx;sy;sz;sxy;syz;sxz;J"/></logfile></Output></febio_spec>
"""
    nset = lambda ids: "".join(f'<node id="{i}"/>' for i in ids)  # noqa: E731
    stepper25 = stepper.replace(' type="default"', "")
    return f"""<?xml version="1.0"?>
<febio_spec version="2.5"><Module type="solid"/>
<Control><time_steps>{steps}</time_steps><step_size>{1.0 / steps}</step_size><max_refs>15</max_refs><max_ups>10</max_ups>
<dtol>0.001</dtol><etol>0.01</etol><rtol>0</rtol><lstol>0.9</lstol>{stepper25}<analysis type="static"/></Control>
<Material><material id="1" name="m" type="{mtype}">{mat}</material></Material>
<Geometry><Nodes name="all">{nodes}</Nodes><Elements type="tet4" mat="1" name="cube">{elems}</Elements>
<NodeSet name="base">{nset(base)}</NodeSet><NodeSet name="top">{nset(top)}</NodeSet></Geometry>
<Boundary><fix bc="x,y,z" node_set="base"/><prescribe bc="z" node_set="top"><scale lc="1">{pull}</scale><relative>0</relative></prescribe></Boundary>
<LoadData><loadcurve id="1" type="linear" extend="constant"><point>0,0</point><point>1,1</point></loadcurve>
<loadcurve id="2" type="linear"><point>0,0</point><point>1,1</point></loadcurve></LoadData>
<Output><logfile><node_data data="ux;uy;uz"/><element_data data="sx;sy;sz;sxy;syz;sxz;J"/></logfile></Output></febio_spec>
"""


def write(tmp_path: Path, text: str, name="deck.feb") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


# ------------------------------------------------------------------------------ a Cholesky trap for the linear solvers

def cholesky_trap(seed=6, n=30):
    """A symmetric, not positive definite K in 3×3 node blocks, nodes 0 and 1 padded (1 and 2 free dofs).

    MKL 2026.2's Cholesky (mtype 2) of its block input fails with −4 on some Pardiso handles and −13 on
    others (5 of 16 fresh handles in one process; which one is decided by memory MKL does not initialise).
    """
    from scipy import sparse

    rng = np.random.default_rng(seed)
    A = rng.standard_normal((n, n)) * (rng.random((n, n)) < 0.3)
    A = A + A.T + np.diag(np.full(n, 3.0))
    A[n // 2, n // 2] = -50.0
    keep = np.ones(n, bool)
    keep[[0, 1, 5]] = False
    return sparse.csr_matrix(A[keep][:, keep]), np.flatnonzero(keep) // 3


# ----------------------------------------------------------------- processes, CLIs and disks (reliability)

#: The reliability tests' three-run study (test_reliability.ROWS).
STUDY_ROWS = [{"SL": 0.35}, {"SL": 0.175}, {"SL": 0.1}]
TONGUEPIPE = str(Path(sys.executable).with_name("tonguepipe"))


REF_U = None


def _ref_u() -> np.ndarray:
    global REF_U
    from tonguepipe.harvest import parse_log

    if REF_U is None:
        rec = parse_log(DEV / "c02_sl" / "febio.log.gz").final()
        REF_U = rec.values[np.argsort(rec.ids)].astype(np.float32)
    return REF_U


def _study(tmp_path: Path, rows=STUDY_ROWS, name="s"):
    from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study, load_study

    exe = fake_febio(tmp_path / "bin")
    model = dev_model(tmp_path / "model")
    create_study(name,
                 CreateSettings(DesignChoice("csv", csv_path=levels_csv(tmp_path / f"{name}.csv", rows)),
                                      ModelSource(model_dir=model)), root=tmp_path / "runs")
    return load_study(tmp_path / "runs" / name), exe


def _cli(args, env, **kw) -> subprocess.CompletedProcess:
    return subprocess.run([TONGUEPIPE, *map(str, args)], env=env, capture_output=True, text=True, **kw)


def _one_line_error(proc: subprocess.CompletedProcess) -> str:
    err = proc.stderr.strip()
    assert proc.returncode != 0, proc
    assert err.startswith("error: ") and "\n" not in err and "Traceback" not in err, err
    return err


def _hold_in_subprocess(code: str, ready: Path) -> subprocess.Popen:
    proc = subprocess.Popen([sys.executable, "-c", textwrap.dedent(code)])
    deadline = time.time() + 30
    while not ready.exists() and time.time() < deadline:
        time.sleep(0.02)
    assert ready.exists()
    return proc


def _pids() -> list[int]:
    return [int(p.name) for p in Path("/proc").iterdir() if p.name.isdigit()]


def _cmdline(pid: int) -> str:
    with contextlib.suppress(OSError):
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
    return ""


def _ppid(pid: int) -> int:
    return int(Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[1])


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


@contextlib.contextmanager
def _small_disk(folder: Path, size: str):
    """A tmpfs of ``size`` mounted at ``folder`` (root only; skips otherwise)."""
    folder.mkdir(parents=True, exist_ok=True)
    if os.geteuid() != 0 or subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(folder)],
                                           capture_output=True).returncode != 0:
        pytest.skip("needs to mount a small tmpfs (root)")
    try:
        yield folder
    finally:
        subprocess.run(["umount", "-l", str(folder)], capture_output=True)


def _fill(disk: Path, leave: int) -> None:
    st = os.statvfs(disk)
    free = st.f_bavail * st.f_frsize
    with open(disk / "filler", "wb") as fh:
        fh.write(b"\0" * max(free - leave, 0))


def contact_fd_columns(cs, x0: np.ndarray, dofs, h: float) -> np.ndarray:
    """Central differences of a contact set's forces at the positions ``x0``, one column per dof of ``dofs``
    (step ``h``); the contact state is restored before each evaluation and after the last."""
    snap = cs.snapshot()
    fd = np.zeros((x0.size, len(dofs)))
    for j, d in enumerate(dofs):
        cols = []
        for sgn in (1, -1):
            cs.restore(snap)
            x = x0.copy()
            x.ravel()[d] += sgn * h
            cols.append(cs.evaluate(x, False)[0].ravel())
        fd[:, j] = (cols[0] - cols[1]) / (2 * h)
    cs.restore(snap)
    return fd


def reference_displacements(res, ref: dict) -> tuple[np.ndarray, np.ndarray]:
    """(ours, FEBio's) final displacements of the nodes a carried FEBio reference (``ref["displacement"]``:
    node id -> u) lists, in node-id order."""
    index = {int(i): k for k, i in enumerate(res.node_ids)}
    ids = sorted(int(i) for i in ref["displacement"])
    want = np.array([ref["displacement"][str(i)] for i in ids])
    return res.displacements[[index[i] for i in ids]], want


#: The block decks of tests/data/febio/ (laws/, features/) and their generators, make_decks.py.
FEBIO_DECKS = Path(__file__).parent / "data" / "febio"


def deck_generator(kind: str):
    """tests/data/febio/<kind>/make_decks.py as a module (its ``decks()``, ``deck(...)``)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location(f"make_decks_{kind}", FEBIO_DECKS / kind / "make_decks.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def solve_beside_febio(folder: Path, case: str, tmp_path: Path):
    """(our result, FEBio's log, our log) of the carried block deck ``folder/case/deck.feb`` solved by the
    bundled solver; the logs as ``tonguepipe.solver.logfile.read_log`` reads them."""
    import gzip

    import tonguepipe.solver.api as api
    from tonguepipe.solver.logfile import read_log

    theirs = read_log(gzip.open(folder / case / "febio.log.gz", "rt").read())
    log = tmp_path / "run.log"
    res = api.solve(folder / case / "deck.feb", log=log)
    return res, theirs, (read_log(log.read_text()) if log.is_file() else None)


def paired_records(ours: dict, theirs: dict, data: str):
    """(our records, FEBio's records, the largest |value| of FEBio's whole run) of the log data ``data``."""
    mine = [r for r in ours["records"] if r["data"] == data]
    ref = [r for r in theirs["records"] if r["data"] == data]
    return mine, ref, max(np.abs(r["values"]).max() for r in ref)
