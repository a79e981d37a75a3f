"""`study run --verify N`: re-solve N randomly chosen runs along FEBio's path and compare (issue 11).

A run solved by the fast or family strategy is a converged solution of the full model, but not the one
FEBio's own path (its time steps, its convergence history) would have produced. Verification picks N of
the study's ok runs that another path produced, solves each again with the bundled solver's exact
strategy (FEBio's path, nothing reused), and records max |u_run − u_exact| / max |u_exact| for each in
``<study>/verify.json``; runs verified before stay in it, so N can be spent in installments.

FEBio's path is itself an approximation: each of its time steps stops at the deck's tolerances (dtol 1e-3 of
the step's increment), which leaves its answer 3e-6 … 3e-5 of max |u| from the equilibrium on the tongue
decks, while the fast and family strategies also require ‖sΔu‖ ≤ 1e-6 ‖u‖ at the end. So each verified run
also gets a referee: the equilibrium both approximate, solved tightly (Newton/BFGS from FEBio's answer, at
the final load, until ‖sΔu‖ ≤ 1e-9 ‖u‖), and the record keeps both distances to it
(``rel_du_equilibrium``: the run's, ``plain_rel_du_equilibrium``: FEBio's path's). A run passes when it is
within :data:`TOLERANCE` of FEBio's path, or when it is within :data:`TOLERANCE` of the equilibrium and
nearer to it than FEBio's path is (then the difference is FEBio's path's error, not the run's). The study
passes when every verified run does; `study status` and the report show the result, and `study run
--verify` exits 3 with a one-line error when it does not pass.
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

import numpy as np

from tonguepipe.atomic import atomic_write_text
from tonguepipe.studies import Study
from tonguepipe.studies.verification import TOLERANCE, read_verify, verify_text

__all__ = ["TOLERANCE", "candidates", "default_sample", "read_verify", "verify_run", "verify_study", "verify_text"]

#: The default verification sample of `study run` (issue 24): one accelerated run in this many, ...
SAMPLE_EVERY = 200
#: ... and at least this many.
SAMPLE_MIN = 2

#: Paths that are FEBio's own (a fallback included): nothing to verify.
PLAIN_PATHS = ("exact", "exact-fallback", "fixed-step")


def candidates(st: Study) -> list[str]:
    """The study's ok runs solved by another path than FEBio's (family, fast), less those taken as they
    started (no iteration: the start already passed FEBio's "no force acting" test, as the rest posture does;
    FEBio's path iterates in round-off there, so re-solving it checks nothing)."""
    out = []
    for rid in dict.fromkeys(st.run_ids):
        done = st.run(rid).read_done()
        if done and done.get("status") == "ok" and done.get("path", "exact") not in PLAIN_PATHS \
                and st.run(rid).final.is_file() and _iterated(done):
            out.append(rid)
    return out


def _iterated(done: dict) -> bool:
    counters = done.get("counters") or []
    return len(counters) < 2 or counters[1] > 0


def default_sample(st: Study) -> int:
    """How many more runs `study run` verifies when not told: a study's verified runs are kept at one in
    :data:`SAMPLE_EVERY` of its accelerated ok runs and at least :data:`SAMPLE_MIN` (0 when it has none:
    every run was solved along FEBio's path)."""
    import math

    n = len(candidates(st))
    if n == 0:
        return 0
    verified = len((read_verify(st) or {}).get("runs", []))
    return max(0, min(n, max(SAMPLE_MIN, math.ceil(n / SAMPLE_EVERY))) - verified)


def verify_study(st: Study, n: int, *, jobs: int = 1, threads: int = 1, timeout: float | None = None,
                 seed: int | None = None) -> dict:
    """Verify ``n`` random accelerated runs not verified yet; returns (and writes) the verify.json record."""
    old = read_verify(st) or {}
    done_before = {r["run_id"]: r for r in old.get("runs", [])}
    pool = [r for r in candidates(st) if r not in done_before]
    rng = np.random.default_rng(seed)
    pick = sorted(rng.choice(len(pool), size=min(n, len(pool)), replace=False).tolist()) if pool else []
    chosen = [pool[i] for i in pick]
    results = _solve_all(st, chosen, jobs=jobs, threads=threads, timeout=timeout)
    runs = [*done_before.values(), *results]
    rel = [r["max_rel_du"] for r in runs if r.get("max_rel_du") is not None]
    failed = [r for r in runs if r.get("max_rel_du") is None]
    eq = [r["rel_du_equilibrium"] for r in runs if r.get("rel_du_equilibrium") is not None]
    plain_eq = [r["plain_rel_du_equilibrium"] for r in runs if r.get("plain_rel_du_equilibrium") is not None]
    rec = {
        "tolerance": TOLERANCE,
        "n_verified": len(rel),
        "n_failed": len(failed),
        "max_rel_du": max(rel) if rel else None,
        "max_rel_du_equilibrium": max(eq) if eq else None,
        "max_plain_rel_du_equilibrium": max(plain_eq) if plain_eq else None,
        "passed": bool(rel) and not failed and all(run_passes(r) for r in runs),
        "candidates_left": len(pool) - len(chosen),
        "finished": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "runs": runs,
    }
    atomic_write_text(st.files.verify, json.dumps(rec, indent=1))
    return rec


def run_passes(r: dict) -> bool:
    """A verified run is within TOLERANCE of FEBio's path, or within TOLERANCE of the tight equilibrium and
    nearer to it than FEBio's path (the difference is then FEBio's path's own error)."""
    if r.get("max_rel_du") is None:
        return False
    if r["max_rel_du"] <= TOLERANCE:
        return True
    eq, plain = r.get("rel_du_equilibrium"), r.get("plain_rel_du_equilibrium")
    return eq is not None and plain is not None and eq <= TOLERANCE and eq < plain


def _solve_all(st: Study, run_ids: list[str], *, jobs: int, threads: int, timeout: float | None) -> list[dict]:
    # absolute paths for the workers, but never through a link: a run folder that became a symbolic link
    # since it was solved is a failed verification, not a folder outside the study solved and compared
    folders = {r: st.run(r).folder for r in run_ids}
    linked = {r: {"run_id": r, "max_rel_du": None, "reason": "the run folder is a symbolic link (refused: nothing "
                  "is followed out of a study)"} for r, f in folders.items() if f.is_symlink()}
    dirs = [str(Path(os.path.abspath(f))) for r, f in folders.items() if r not in linked]
    if not dirs:
        solved = []
    elif jobs <= 1 or len(dirs) == 1:
        solved = [verify_run(d, threads) for d in dirs]
    else:
        from joblib import Parallel, delayed

        solved = list(Parallel(n_jobs=min(jobs, len(dirs)), backend="loky")(delayed(verify_run)(d, threads)
                                                                             for d in dirs))
    by_id = {rec["run_id"]: rec for rec in solved} | linked
    return [by_id[r] for r in run_ids]


def verify_run(run_dir: str, threads: int = 1) -> dict:
    """Solve one run folder's deck along FEBio's path (no log file) and compare with its final.npz."""
    import contextlib
    from pathlib import Path

    from tonguepipe.backends.base import pin_threads
    from tonguepipe.layout.study import RunDir
    from tonguepipe.solver.api import solve
    from tonguepipe.studies.archive import load_final

    pin_threads(threads)
    run = RunDir(Path(run_dir))
    done = run.read_done() or {}
    rec = {"run_id": run.folder.name, "path": done.get("path", "exact")}
    t0 = time.perf_counter()
    with contextlib.chdir(run.folder):
        res = solve(run.deck.name, log=None, strategy="exact", threads=threads)
    rec["wall_time"] = round(time.perf_counter() - t0, 3)
    rec["counters"] = [res.time_steps, res.iterations, res.rhs_evaluations, res.reformations]
    if not res.ok or res.displacements is None:
        return {**rec, "max_rel_du": None, "reason": res.message}
    raw = load_final(run.final)
    u_run = np.asarray(raw["displacements"], dtype=float)
    ids = np.asarray(raw.get("node_ids", res.node_ids))
    pos = {int(i): k for k, i in enumerate(res.node_ids)}
    u_exact = res.displacements[[pos[int(i)] for i in ids]]
    scale = float(np.abs(u_exact).max()) or 1.0
    rec["max_rel_du"] = float(np.abs(u_run - u_exact).max() / scale)
    rec["max_u"] = scale
    u_eq, eq_info = _equilibrium(run, res.displacements, threads)
    rec["equilibrium"] = eq_info
    if u_eq is not None:
        u_eq = u_eq[[pos[int(i)] for i in ids]]
        rec["rel_du_equilibrium"] = float(np.abs(u_run - u_eq).max() / scale)
        rec["plain_rel_du_equilibrium"] = float(np.abs(u_exact - u_eq).max() / scale)
    return rec


#: The referee's convergence: ‖sΔu‖ ≤ EQUILIBRIUM_DTOL · ‖u‖ at the final load.
EQUILIBRIUM_DTOL = 1e-9


def _equilibrium(run, u_plain, threads: int):
    """(u, info) of the equilibrium at the deck's final load, solved tightly from FEBio's answer u_plain:
    one load step of the fast strategy's BFGS in double precision, its first tangent at u_plain, until
    ‖sΔu‖ ≤ EQUILIBRIUM_DTOL·‖u‖ (besides the deck's own tests); (None, why) if that fails."""
    import contextlib

    from tonguepipe.solver.api import SolveOptions, solve
    from tonguepipe.solver.fast import FastOptions

    fast = FastOptions(steps=1, max_cuts=0, single=False, final_dtol=EQUILIBRIUM_DTOL)
    t0 = time.perf_counter()
    with contextlib.chdir(run.folder):
        res = solve(run.deck.name, log=None, threads=threads,
                    options=SolveOptions(strategy="fast", u0=u_plain, fast=fast, fallback=False))
    info = {"wall_time": round(time.perf_counter() - t0, 3), "dtol": EQUILIBRIUM_DTOL,
            "counters": [res.time_steps, res.iterations, res.rhs_evaluations, res.reformations]}
    if not res.ok or res.displacements is None:
        return None, {**info, "reason": res.message}
    return res.displacements, info
