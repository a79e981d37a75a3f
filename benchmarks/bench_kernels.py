"""Benchmark: one residual (internal force) and one tangent assembly of a deck, generic kernel beside the
specialised one, one thread, in the same process.

    .venv/bin/python benchmarks/bench_kernels.py [--deck runs/sl46k/run.feb] [--repeat 7] [--profile]
        [--out kernels.txt]
    .venv/bin/python benchmarks/bench_kernels.py --solve [--strategy fast] --deck DECK --out NAME

The deck's Mechanics is built as the solver builds it (its first step's fixed and prescribed dofs); it is
evaluated at a smooth displacement field of about 1 mm (``u = 0.02 sin(X/7) (z − z_min)``, the field of
bench_solver_assembly.py) and at the deck's activation at the end of its first step. Timings on this
machine vary by ±40 % with the load, so the two kernels alternate A, B per repeat; the best wall and CPU of
each are reported with the load. The two kernels' forces and matrix entries are compared bit for bit.
``--profile`` adds where the generic kernel's time goes (gather and scatter alone, the point law alone with
and without its tangent, the scatter of the matrix alone, the Python between domains). ``--solve`` instead
solves the whole deck once with each kernel (generic first, one process, no log) and reports the counts, the
wall, the residual and stiffness phases and max |Δu| / max |u| between the two answers. Writes
benchmarks/results/NAME (default kernels.txt).
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
from _results import command_line, write_results  # noqa: E402

from tonguepipe.solver import kernels  # noqa: E402
from tonguepipe.solver.api import build_domains  # noqa: E402
from tonguepipe.solver.feb import read_feb  # noqa: E402
from tonguepipe.solver.materials.point import tet4_constants, tet4_law, tet4_scratch  # noqa: E402
from tonguepipe.solver.mechanics import Mechanics  # noqa: E402
from tonguepipe.solver.timestepper import _Masks, activation  # noqa: E402


def deck_mechanics(deck: Path):
    """(Mechanics, u, ascl) of the deck's first step at the benchmark's displacement field."""
    model = read_feb(deck)
    step = model.steps[0]
    masks = _Masks(model, step, np.zeros((model.n_nodes, 3)))
    mech = Mechanics(model.X, build_domains(model), masks.free, masks.prescribed, curve=model.curve_value)
    X = model.X
    u = 0.02 * np.sin(X / 7.0) * (X[:, 2:3] - X[:, 2].min())
    ascl = activation(model, step.control.time_steps * step.control.step_size)
    return mech, u, ascl


def timed(fn):
    """(wall s, CPU s, result) of one call."""
    t, c = time.perf_counter(), time.process_time()
    out = fn()
    return time.perf_counter() - t, time.process_time() - c, out


def side_by_side(mech, u, ascl, repeat: int):
    """Best (wall, CPU) of residual and tangent per kernel, alternating; and the last results of each."""
    best = {}
    last = {}
    for _ in range(repeat):
        for name, spec in (("generic", False), ("specialised", True)):
            kernels.set_specialised(spec)
            for what, fn in (("residual", lambda: mech.internal_force(u, ascl)),
                             ("tangent", lambda: mech.force_and_stiffness(u, ascl))):
                w, c, out = timed(fn)
                b = best.setdefault((name, what), [np.inf, np.inf])
                b[0], b[1] = min(b[0], w), min(b[1], c)
                last[(name, what)] = out
    kernels.set_specialised(True)
    return best, last


def compare(last) -> list[str]:
    """Bit-identity of the two kernels' forces and matrices, or their largest differences."""
    fa, fb = last[("generic", "residual")], last[("specialised", "residual")]
    (_, Ka, Pa), (fkb, Kb, Pb) = last[("generic", "tangent")], last[("specialised", "tangent")]
    lines = []
    for label, a, b in (("residual f", fa, fb), ("tangent-pass f", last[("generic", "tangent")][0], fkb),
                        ("K_ff data", Ka.data, Kb.data), ("K_fp data", Pa.data, Pb.data)):
        same = np.array_equal(a, b)
        scale = np.abs(a).max() if a.size else 0.0
        d = np.abs(a - b).max() if a.size else 0.0
        lines.append(f"{label}: {'bit-identical' if same else f'max |diff| {d:.3e} ({d / scale:.2e} of max)'}")
    return lines


def profile(mech, u, ascl, repeat: int) -> list[str]:
    """Where the generic kernel's time goes: for the residual, the kernel per domain, the kernel without the
    point law (gather, F, its inverse, forces, scatter), the point law alone, and the Python around the kernel
    calls; for the tangent, the point law with D alone and the scatter of the matrix entries alone."""
    from numba import njit

    @njit(cache=False, error_model="numpy")
    def no_law(x, conn, G, w0, f):
        """The generic kernel's gather / F / F⁻¹ / g / force / scatter with σ = I (no material law)."""
        F = np.empty((3, 3))
        Fi = np.empty((3, 3))
        g = np.empty((4, 3))
        for e in range(conn.shape[0]):
            kernels._defgrad(x, conn, G, e, 0, F)
            J = kernels._det(F)
            kernels._inv(F, J, Fi)
            kernels._gradients(G, e, 0, Fi, g)
            dv = J * w0[e, 0]
            for a in range(4):
                n = conn[e, a]
                for i in range(3):
                    f[n, i] += g[a, i] * dv

    @njit(cache=False, error_model="numpy")
    def law_only(Fs, a0, ascl, kind, prm, want_D, out):
        """The point law alone (with its tangent D if want_D) on a stack of deformation gradients (no
        gather, no scatter)."""
        w, D, _, _, _, av = kernels._scratch(4)
        s = np.empty((3, 3))
        for e in range(Fs.shape[0]):
            F = Fs[e]
            J = kernels._det(F)
            kernels._material(F, J, a0[e], ascl[e], kind, prm, False, 0.0, want_D, s, D, w, av)
            out[e] = D[0, 0] if want_D else s[0, 0]

    x = mech.X + u
    kernels.set_specialised(False)
    n_el = sum(len(mech.kernel_domain(di).conn) for di in range(len(mech.domains)))
    rows = {"whole residual (Mechanics.internal_force)": lambda: mech.internal_force(u, ascl)}
    fs = np.zeros((mech.n_nodes, 3))
    rows["kernel calls only (_elements_serial per domain)"] = lambda: [_serial(mech, di, x, ascl, fs)
                                                                     for di in range(len(mech.domains))]
    rows["gather, F, F^-1, forces, scatter (no law)"] = lambda: [
        no_law(x, mech.kernel_domain(di).conn, mech.kernel_domain(di).G, mech.kernel_domain(di).w0, fs)
        for di in range(len(mech.domains))]
    Fs = {}
    for di in range(len(mech.domains)):
        k = mech.kernel_domain(di)
        xe = x[k.conn]
        Fs[di] = np.ascontiguousarray(np.einsum("mai,maJ->miJ", xe, k.G[:, 0]))
    def laws(fn, want_D):
        for di in range(len(mech.domains)):
            k = mech.kernel_domain(di)
            fn(Fs[di], k.a0, mech.domain_ascl(ascl, di, len(Fs[di])), k.kind, k.prm, want_D, np.empty(len(Fs[di])))

    rows["point law only (materials.point.material, no D)"] = lambda: laws(law_only, False)

    @njit(cache=False, error_model="numpy")
    def scatter_only(cmap, data):
        """The tangent's scatter alone: every element's 144 entries added through the position map."""
        for e in range(cmap.shape[0]):
            for r in range(cmap.shape[1]):
                q = cmap[e, r]
                if q >= 0:
                    data[q] += 1.0

    @njit(cache=False, error_model="numpy")
    def tet4_law_only(Fs, a0, ascl, kind, prm, want_D, out):
        """The specialised point law (materials.point.tet4_law) alone on the same stack, with or without D."""
        c6, r2 = tet4_constants(prm)
        s, D, Bm, Mm, Sd, av = tet4_scratch()
        for e in range(Fs.shape[0]):
            F = Fs[e]
            J = kernels._det(F)
            tet4_law(F, J, a0, e, ascl[e], kind, prm, c6, r2, want_D, s, D, Bm, Mm, Sd, av)
            out[e] = s[0, 0] + D[0, 0]

    rows["specialised: point law only (tet4_law, no D)"] = lambda: laws(tet4_law_only, False)
    rows["specialised: point law with D (tet4_law)"] = lambda: laws(tet4_law_only, True)
    pat = mech.pattern
    data = np.zeros(pat.nnz_ff + pat.nnz_fp)
    rows["tangent: point law with D only"] = lambda: laws(law_only, True)
    rows["tangent: scatter through the position map only"] = lambda: [
        scatter_only(pat.combined_map(di), data) for di in range(len(mech.domains))]
    rows["tangent: whole (Mechanics.force_and_stiffness)"] = lambda: mech.force_and_stiffness(u, ascl)

    def tet4_calls(want_K):
        out = np.zeros((mech.n_nodes, 3))
        for di in range(len(mech.domains)):
            k = mech.kernel_domain(di)
            m = len(k.conn)
            kernels._tet4_serial(x, k.conn, k.G, k.w0, k.a0, mech.domain_ascl(ascl, di, m), k.kind, k.prm, want_K,
                                 np.zeros(m, np.int8), pat.combined_map(di) if want_K else np.zeros((1, 1), np.int32),
                                 out, data)

    def specialised(fn):
        kernels.set_specialised(True)
        try:
            return fn()
        finally:
            kernels.set_specialised(False)

    rows["specialised: whole residual"] = lambda: specialised(lambda: mech.internal_force(u, ascl))
    rows["specialised: kernel calls only (_tet4_serial per domain)"] = lambda: tet4_calls(False)
    rows["specialised: whole tangent"] = lambda: specialised(lambda: mech.force_and_stiffness(u, ascl))
    rows["specialised: tangent kernel calls only"] = lambda: tet4_calls(True)
    for fn in rows.values():
        fn()                       # compile
    lines = [f"profile of the generic kernel ({len(mech.domains)} domains, {n_el:,} elements), best of "
             f"{repeat}, wall / CPU:"]
    for label, fn in rows.items():
        w = c = np.inf
        for _ in range(repeat):
            tw, tc, _ = timed(fn)
            w, c = min(w, tw), min(c, tc)
        lines.append(f"  {label:52s} {w:.4f} s / {c:.4f} s  ({c / n_el * 1e9:.0f} ns per element CPU)")
    kernels.set_specialised(True)
    return lines


def _serial(mech, di, x, ascl, f):
    """The generic serial kernel of one domain, its arrays allocated as ``kernels.evaluate`` does."""
    k = mech.kernel_domain(di)
    m, ngp, nen, _ = k.G.shape
    kernels._elements_serial(x, k.conn, k.G, k.w0, k.a0, mech.domain_ascl(ascl, di, m), k.kind, k.prm,
                             k.three_field, False, np.empty((m, nen, 3)), np.empty((m, ngp)),
                             np.empty((m, ngp, 3, 3)), np.zeros(m, np.int8), np.zeros((1, 1), np.int32), f,
                             np.zeros(0))


def solve_both(deck: Path, strategy: str) -> list[str]:
    """The deck solved with the generic kernel, then with the specialised one: counts, phases, the gap."""
    from tonguepipe.solver.api import solve

    lines = [f"whole solve, strategy {strategy}, generic kernel first; wall s, residual / stiffness phase s "
             "(calls)"]
    out = {}
    for name, spec in (("generic", False), ("specialised", True)):
        kernels.set_specialised(spec)
        t = time.perf_counter()
        r = solve(deck, log=None, strategy=strategy, threads=1)
        wall = time.perf_counter() - t
        ph = {k: r.timings.get(k, {"s": 0.0, "calls": 0}) for k in ("residual", "stiffness")}
        lines.append(f"  {name:12s} {r.status}: {r.time_steps}/{r.iterations}/{r.rhs_evaluations}/{r.reformations} "
                     f"steps/iterations/RHS/reforms, wall {wall:.1f} s, residual {ph['residual']['s']:.2f} s "
                     f"({ph['residual']['calls']}), stiffness {ph['stiffness']['s']:.2f} s "
                     f"({ph['stiffness']['calls']}), load {os.getloadavg()[0]:.2f}")
        out[name] = r.displacements
    kernels.set_specialised(True)
    a, b = out["generic"], out["specialised"]
    if a is None or b is None:
        lines.append("  (a solve failed: no comparison)")
    else:
        same = "bit-identical" if np.array_equal(a, b) else "differ"
        lines.append(f"  answers {same}: max |du| / max |u| = {np.abs(a - b).max() / np.abs(a).max():.2e} "
                     f"(max |u| {np.abs(a).max():.3f} mm)")
    return lines


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--deck", type=Path, default=ROOT / "runs" / "sl46k" / "run.feb")
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--profile", action="store_true")
    ap.add_argument("--solve", action="store_true", help="solve the deck with each kernel instead")
    ap.add_argument("--strategy", default="exact", help="the solves' strategy (exact, fast)")
    ap.add_argument("--out", default="kernels.txt")
    args = ap.parse_args(argv)
    if not args.deck.is_file():
        raise SystemExit(f"error: no deck {args.deck} (make one with `tonguepipe deck write`, see the docstring "
                         "of benchmarks/bench_kernels.py)")
    os.environ.setdefault("TONGUEPIPE_SOLVER_THREADS", "1")
    head = [f"# bench_kernels.py  {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}  "
            f"load {os.getloadavg()[0]:.2f} at start", command_line("bench_kernels.py", argv)]
    if args.solve:
        lines = head + [f"# deck {args.deck.name}; one thread"] + solve_both(args.deck, args.strategy)
        return write_results(lines + [f"# load {os.getloadavg()[0]:.2f} at end"], args.out)
    t0 = time.perf_counter()
    mech, u, ascl = deck_mechanics(args.deck)
    n_el = sum(len(mech.kernel_domain(di).conn) for di in range(len(mech.domains)))
    lines = head + [
             f"# deck {args.deck.name}: {mech.n_nodes:,} nodes, {n_el:,} elements in {len(mech.domains)} domains, "
             f"{mech.n_free:,} free dofs; read + setup {time.perf_counter() - t0:.1f} s; one thread",
             f"# max |u| {np.abs(u).max():.3f} mm; ascl per domain {[round(a, 3) for a in ascl]}"]
    for spec in (False, True):      # compile / load numba's cache of both before timing
        kernels.set_specialised(spec)
        mech.force_and_stiffness(u, ascl)
        mech.internal_force(u, ascl)
    best, last = side_by_side(mech, u, ascl, args.repeat)
    lines.append(f"best of {args.repeat}, alternating generic / specialised; wall s / CPU s")
    lines.append(f"{'':12s} {'generic':>20s} {'specialised':>20s} {'ratio (CPU)':>12s}")
    for what in ("residual", "tangent"):
        a, b = best[("generic", what)], best[("specialised", what)]
        lines.append(f"{what:12s} {a[0]:9.4f} / {a[1]:8.4f} {b[0]:9.4f} / {b[1]:8.4f} {b[1] / a[1]:12.3f}")
    lines += compare(last)
    if args.profile:
        lines += profile(mech, u, ascl, args.repeat)
    lines.append(f"# load {os.getloadavg()[0]:.2f} at end")
    return write_results(lines, args.out)


if __name__ == "__main__":
    raise SystemExit(main())
