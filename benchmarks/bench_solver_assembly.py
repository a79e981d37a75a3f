"""Benchmark: residual + tangent assembly and one linear solve on a tongue-sized tet4 mesh.

Mesh: runs/mesh_46k/<base>_node.ascii + _element.ascii if present (read with numpy: id x y z / id n1..n4),
else the unit cube (scaled to 40 mm) split into 35³ hexes × 6 Kuhn tets = 46,656 nodes, 257,250 tets.
Material: trans-iso Mooney-Rivlin of the tongue (c1 0.03, c2 0.01, k 30, passive fibre off) with coupled
active contraction at ascl 0.5 on random fibres; base z = 0 clamped; a small smooth displacement field.
Writes benchmarks/results/solver_assembly.txt. Run: .venv/bin/python benchmarks/bench_solver_assembly.py
With --figure it instead draws docs/img/solver-physics-verification.png (uniaxial Mooney-Rivlin against the
closed form; the DEV case c02 against FEBio 4.11's log, node by node). With --parity [case ...] it solves the
FEBio reference decks of the developers' shared folder (tests/_paths.py's REFERENCE) and prints counts and max |u − u_FEBio| against FEBio's
logs (c07c with the UT4 options set on the Mechanics domains); about 6 minutes for all of them.
"""

from __future__ import annotations

import glob
import os
import resource
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))     # the shared reference folder is found by tests/_paths.py
from _paths import REFERENCE  # noqa: E402

from tonguepipe.solver.linsolve import LinearSolver  # noqa: E402
from tonguepipe.solver.mechanics import ActiveSpec, Domain, MaterialSpec, Mechanics  # noqa: E402


def kuhn_cube(n: int, size: float = 40.0):
    """(X (n_nodes, 3), tets (6n³, 4)) positively oriented Kuhn split of an n³ grid."""
    g = np.linspace(0.0, size, n + 1)
    z, y, x = np.meshgrid(g, g, g, indexing="ij")
    X = np.column_stack([x.ravel(), y.ravel(), z.ravel()])
    i, j, k = np.meshgrid(np.arange(n), np.arange(n), np.arange(n), indexing="ij")
    i, j, k = i.ravel(), j.ravel(), k.ravel()

    def idx(di, dj, dk):
        return ((k + dk) * (n + 1) + (j + dj)) * (n + 1) + (i + di)

    v = [idx(0, 0, 0), idx(1, 0, 0), idx(1, 1, 0), idx(0, 1, 0), idx(0, 0, 1), idx(1, 0, 1), idx(1, 1, 1), idx(0, 1, 1)]
    paths = [(1, 2), (1, 5), (3, 2), (3, 7), (4, 5), (4, 7)]  # the six edge paths v0 -> va -> vb -> v6
    tets = [np.column_stack([v[0], v[a], v[b], v[6]]) for a, b in paths]
    T = np.concatenate(tets)
    d = np.einsum("mi,mi->m", X[T[:, 1]] - X[T[:, 0]], np.cross(X[T[:, 2]] - X[T[:, 0]], X[T[:, 3]] - X[T[:, 0]]))
    T[d < 0] = T[d < 0][:, [0, 2, 1, 3]]
    return X, T


def load_mesh():
    """The 46k tongue mesh when runs/mesh_46k exists, else the Kuhn cube; returns (X, tets, label)."""
    nodes = sorted(glob.glob(str(ROOT / "runs" / "mesh_46k" / "*_node.ascii")))
    if nodes:
        base = nodes[0][: -len("_node.ascii")]
        nd = np.loadtxt(nodes[0], ndmin=2)
        el = np.loadtxt(base + "_element.ascii", ndmin=2).astype(np.int64)
        ids = nd[:, 0].astype(np.int64)
        order = np.full(ids.max() + 1, -1)
        order[ids] = np.arange(len(ids))
        return nd[:, 1:4], order[el[:, 1:5]], f"runs/mesh_46k ({Path(base).name})"
    X, T = kuhn_cube(35)
    return X, T, "Kuhn cube 35^3 x 6 (generated)"


def main() -> None:
    X, T, label = load_mesh()
    rng = np.random.default_rng(0)
    fib = rng.standard_normal((len(T), 3))
    fib /= np.linalg.norm(fib, axis=1)[:, None]
    act = ActiveSpec(Tmax=0.35, ca0=4.35, camax=4.35, beta=4.75, l0=1.58, refl=2.04)
    mat = MaterialSpec("trans-iso-mooney-rivlin", c1=0.03, c2=0.01, k=30, c3=1e-12, lam_max=1.0, active=act)
    free = np.ones(X.shape, bool)
    free[X[:, 2] <= X[:, 2].min() + 1e-9] = False
    u = 0.02 * np.sin(X / 7.0) * (X[:, 2:3] - X[:, 2].min())
    lines = [f"mesh: {label}: {len(X)} nodes, {len(T)} tet4, {int(free.sum())} free dofs",
             f"threads: TONGUEPIPE_SOLVER_THREADS={os.environ.get('TONGUEPIPE_SOLVER_THREADS', '1')}, "
             f"load average {os.getloadavg()[0]:.2f}"]
    t0 = time.perf_counter()
    mech = Mechanics(X, [Domain("tongue", "tet4", T, mat, fibres=fib)], free)
    t_setup = time.perf_counter() - t0
    mech.force_and_stiffness(u, [0.5])  # compile / load the numba cache
    lines.append(f"setup (reference gradients + CSR pattern, once): {t_setup:.2f} s; "
                 f"K_ff {mech.pattern.nnz_ff:,} nnz")

    def best(fn, reps=3):
        """Best wall time of reps calls and the CPU time of that call (CPU is robust to a busy machine)."""
        ts = []
        for _ in range(reps):
            t, c = time.perf_counter(), time.process_time()
            out = fn()
            ts.append((time.perf_counter() - t, time.process_time() - c))
        return min(ts), out

    (t_f, c_f), f = best(lambda: mech.internal_force(u, [0.5]))
    (t_fk, c_fk), (f2, K, _) = best(lambda: mech.force_and_stiffness(u, [0.5]))
    lines.append(f"numba internal force: {t_f:.3f} s wall, {c_f:.3f} s cpu ({len(T) / c_f / 1e6:.2f} M elem/s cpu)")
    lines.append(f"numba force + tangent + CSR fill: {t_fk:.3f} s wall, {c_fk:.3f} s cpu "
                 f"({len(T) / c_fk / 1e6:.2f} M elem/s cpu)")
    (t_out, c_out), _ = best(lambda: mech.element_output(u, [0.5]), reps=1)
    lines.append(f"element output (stress, J): {t_out:.3f} s wall, {c_out:.3f} s cpu")
    sub = T[: len(T) // 10]
    mnp = Mechanics(X, [Domain("tongue", "tet4", sub, mat, fibres=fib[: len(sub)])], free, backend="numpy")
    (t_np, c_np), _ = best(lambda: mnp.force_and_stiffness(u, [0.5]), reps=1)
    lines.append(f"numpy reference force + tangent on {len(sub)} tets: {t_np:.2f} s wall, {c_np:.2f} s cpu "
                 f"({len(sub) / c_np / 1e3:.0f} k elem/s cpu)")
    rhs = -f.ravel()[mech.free_dofs]
    for kind in ("pardiso",):
        ls = LinearSolver(kind)
        t, c = time.perf_counter(), time.process_time()
        ls.factor(K)
        t_fac, c_fac = time.perf_counter() - t, time.process_time() - c
        t = time.perf_counter()
        x = ls.solve(rhs)
        t_sol = time.perf_counter() - t
        res = np.linalg.norm(K @ x - rhs) / np.linalg.norm(rhs)
        lines.append(f"linear solve {kind} (mtype -2, triu): factor {t_fac:.2f} s wall ({c_fac:.2f} s cpu, "
                     f"MKL threads), solve {t_sol:.2f} s, rel. residual {res:.1e}")
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024**2
    lines.append(f"peak RSS of the whole benchmark: {rss:.2f} GiB; load average at the end {os.getloadavg()[0]:.2f}")
    text = "\n".join(lines) + "\n"
    print(text, end="")
    out = ROOT / "benchmarks" / "results" / "solver_assembly.txt"
    tmp = out.with_suffix(".tmp")
    tmp.write_text(f"# {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}: "
                   f".venv/bin/python benchmarks/bench_solver_assembly.py\n" + text)
    os.replace(tmp, out)


def uniaxial_curve(stretches, c1=0.03, c2=0.01, k=300.0):
    """σ_xx of a tet4 unit cube pulled along x (symmetry BCs), by incremental full Newton: (λ, σ_xx) arrays."""
    from scipy import sparse
    from scipy.sparse.linalg import spsolve

    n = 2
    g = np.linspace(0.0, 1.0, n + 1)
    z, y, x = np.meshgrid(g, g, g, indexing="ij")
    X = np.column_stack([x.ravel(), y.ravel(), z.ravel()])
    _, T = kuhn_cube(n, 1.0)
    free = np.ones(X.shape, bool)
    for ax in range(3):
        free[X[:, ax] < 1e-9, ax] = False
    tip = X[:, 0] > 1 - 1e-9
    free[tip, 0] = False
    presc = np.zeros(X.shape, bool)
    presc[tip, 0] = True
    mech = Mechanics(X, [Domain("bar", "tet4", T, MaterialSpec("mooney-rivlin", c1=c1, c2=c2, k=k))], free, presc)
    u = np.zeros(X.shape)
    out = []
    lam_prev = 1.0
    for lam in stretches:
        for sub in np.linspace(lam_prev, lam, 5)[1:]:
            _, K, Kp = mech.force_and_stiffness(u)
            dup = np.full(mech.n_prescribed, sub - 1.0) - u.ravel()[mech.prescribed_dofs]
            u.ravel()[mech.free_dofs] += spsolve(sparse.csc_matrix(K), -(Kp @ dup))
            u.ravel()[mech.prescribed_dofs] += dup
            for _ in range(30):
                f, K, _ = mech.force_and_stiffness(u)
                r = -f.ravel()[mech.free_dofs]
                if np.linalg.norm(r) < 1e-12:
                    break
                u.ravel()[mech.free_dofs] += spsolve(sparse.csc_matrix(K), r)
        lam_prev = lam
        out.append(mech.element_output(u)[0]["stress"][:, 0].mean())
    return np.asarray(stretches), np.asarray(out)


def figure() -> None:
    """docs/img/solver-physics-verification.png."""
    import gzip
    import tempfile

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from tonguepipe.solver.api import solve

    c1, c2 = 0.03, 0.01
    lam, sxx = uniaxial_curve(np.linspace(0.7, 1.6, 10), c1, c2)
    lf = np.linspace(0.65, 1.65, 200)
    fig, ax = plt.subplots(1, 2, figsize=(10, 4.2))
    ax[0].plot(lf, 2 * (lf**2 - 1 / lf) * (c1 + c2 / lf), "k-", lw=1, label="incompressible closed form")
    ax[0].plot(lam, sxx, "o", color="tab:red", label="bundled solver, tet4, k/c1 = 10^4")
    ax[0].set(xlabel="stretch λ", ylabel="Cauchy σ_xx (MPa)", title="uniaxial Mooney-Rivlin (c1 0.03, c2 0.01)")
    ax[0].legend(fontsize=8)
    ref = REFERENCE / "dev" / "c02_sl"
    if ref.is_dir():
        with tempfile.TemporaryDirectory() as tmp:
            log = Path(tmp) / "c02.log"
            res = solve(ref / "deck.feb", log=log)
            ours = _last_u(log.read_text())
        theirs = _last_u(gzip.open(ref / "febio.log.gz", "rt").read())
        d = np.abs(ours - theirs).max()
        for i, c in enumerate("xyz"):
            ax[1].plot(theirs[:, i], ours[:, i], ".", ms=2, label=f"u_{c}")
        ax[1].plot([-12, 12], [-12, 12], "k-", lw=0.5)
        ax[1].set(xlabel="FEBio 4.11 u (mm)", ylabel="bundled solver u (mm)",
                  title=f"DEV c02 (SL 0.35 MPa), 1,886 nodes: max |Δu| = {d:.0e} mm\n"
                        f"steps/iters/RHS/reforms {res.time_steps}/{res.iterations}/{res.rhs_evaluations}/"
                        f"{res.reformations} (FEBio 11/82/98/13)")
        ax[1].title.set_fontsize(9)
        ax[1].legend(fontsize=8, markerscale=4)
    fig.tight_layout()
    out = ROOT / "docs" / "img" / "solver-physics-verification.png"
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_suffix(".tmp.png")
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, out)
    print(f"wrote {out}")


def _last_u(text: str) -> np.ndarray:
    """(n, 3) displacements of the last 'ux;uy;uz' record of a FEBio-format log."""
    rows = None
    for block in text.split("Data Record #")[1:]:
        lines = block.splitlines()
        if len(lines) > 4 and lines[4].startswith("Data = ux;uy;uz"):
            cur = []
            for ln in lines[5:]:
                p = ln.split()
                if len(p) != 4:
                    break
                cur.append([float(v) for v in p[1:]])
            rows = np.array(cur)
    return rows


PARITY_CASES = ["testsuite/te01", "testsuite/fi01", "testsuite/fi02", "testsuite/fi10"] + [
    f"dev/{c}" for c in ("c01_passive_pull", "c02_sl", "c03_tv_vr", "c04_gg", "c05_all_half", "c06_hyoid_then_sl",
                         "c07a_sl_full_newton", "c07b_sl_fixed_steps", "c07c_sl_ut4", "c08_sl_overdriven",
                         "c08b_sl_ascl30", "c08c_sl_ascl100", "c09_sl_spec25", "c10_sl_c3zero",
                         "c11_passive_pull_plain_mr", "c12_sl_tight")]


def parity(cases: list[str]) -> None:
    """Solve reference decks; print ours vs FEBio's counts and the final-displacement gap."""
    import gzip
    import re
    import tempfile

    import tonguepipe.solver.api as api

    ref = REFERENCE
    keys = ["Number of time steps completed", "Total number of equilibrium iterations",
            "Total number of right hand evaluations", "Total number of stiffness reformations"]
    for case in cases or PARITY_CASES:
        folder = ref / case
        deck = folder / "deck.feb"
        febio_log = gzip.open(folder / "febio.log.gz", "rt").read()
        theirs_counts = tuple(int(re.search(k + r".*:\s*(\d+)", febio_log).group(1)) for k in keys)
        with tempfile.TemporaryDirectory() as tmp:   # c07c: its ut4-solid domains as the reader reads them
            log = Path(tmp) / "run.log"
            res = api.solve(deck, log=log)
            ours = _last_u(log.read_text()) if res.ok else None
        theirs = _last_u(febio_log)
        counts = (res.time_steps, res.iterations, res.rhs_evaluations, res.reformations)
        gap = "" if ours is None else f"max|du| {np.abs(ours - theirs).max():.1e} mm"
        same = "same" if counts == theirs_counts else f"DIFFERENT (FEBio {theirs_counts})"
        print(f"{case:32s} {res.status:20s} {'/'.join(map(str, counts)):16s} {same:10s} {gap} "
              f"{res.wall_time:.1f} s", flush=True)


if __name__ == "__main__":
    if "--figure" in sys.argv[1:]:
        figure()
    elif "--parity" in sys.argv[1:]:
        parity([a for a in sys.argv[1:] if not a.startswith("--")])
    else:
        main()
