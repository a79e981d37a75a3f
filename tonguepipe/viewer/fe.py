""""Solve this": the FE posture of the study's model for given activations, on the bundled solver.

A pattern that is already an ok run of the study is read from its results store. Any other pattern gets a
run folder under ``<study>/viewer/solves/<id>/`` written and run exactly as a study run is (the run deck with
automatic stepping and the fixed-step fallback, ``dispatch.runner.execute_run``); the id hashes the model
and both decks, so asking again for the same activations reuses the finished solve.
"""

from __future__ import annotations

import shutil
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tonguepipe.activation import check_levels
from tonguepipe.errors import DispatchError, StudyError

from . import VIEWER_DIR

SOLVES_DIR = "solves"


@dataclass(frozen=True)
class FESolution:
    positions: np.ndarray  # (n, 3) mm, the surface subset's deformed positions
    source: str  # "study" (a run of the study's store) or "solver"
    run_id: str
    seconds: float
    reused: bool = False


def check_activations(controls: list[str], activations: dict) -> dict[str, float]:
    """Every control with a level (:func:`tonguepipe.activation.check_levels`); missing controls are 0."""
    return check_levels(controls, activations, "activations")


def solve_posture(vm, activations: dict, *, timeout: float | None = 900.0) -> FESolution:
    """The FE posture of the surface subset for ``activations`` ({control: MPa}) on ``vm``'s study."""
    from tonguepipe.studies import load_study

    if vm.study_dir is None:
        raise StudyError(f"{vm.study}: no study folder known; cannot solve")
    levels = check_activations(vm.controls, activations)
    a = np.array([levels[c] for c in vm.controls])
    hit = np.flatnonzero(np.all(np.abs(vm.activations - a) <= 1e-12, axis=1))
    if hit.size:
        row = int(hit[0])
        return FESolution(positions=vm.postures[row].reshape(-1, 3), source="study", run_id=str(vm.run_ids[row]),
                          seconds=0.0)
    return _solve(load_study(vm.study_dir), vm, levels, timeout)


def _solve(st, vm, levels: dict[str, float], timeout: float | None) -> FESolution:
    from tonguepipe.backends.settings import SolveSettings
    from tonguepipe.dispatch.runner import RunTask, execute_run
    from tonguepipe.harvest import run_arrays
    from tonguepipe.layout.study import RunDir, read_done
    from tonguepipe.store import open_results
    from tonguepipe.studies.create import write_run_decks

    root = Path(st.folder) / VIEWER_DIR / SOLVES_DIR
    root.mkdir(parents=True, exist_ok=True)
    staging = root / f".staging-{time.monotonic_ns()}"
    try:
        # a study run's own decks and run id: the same pattern is the same run
        run_id = write_run_decks(Path(st.model_dir), levels, RunDir(staging), st.model_hash)
        run_dir = root / run_id
        if not run_dir.exists():
            staging.rename(run_dir)
    finally:
        if staging.exists():
            shutil.rmtree(staging, ignore_errors=True)
    done = read_done(run_dir)
    reused = done is not None and done.get("status") == "ok"
    t0 = time.perf_counter()
    if not reused:
        done = execute_run(RunTask(run_dir=str(run_dir), run_id=run_id, solve=SolveSettings(timeout=timeout),
                                   archive=False))
    if done.get("status") != "ok":
        raise DispatchError(f"FE solve {run_id} failed: {done.get('reason') or 'unknown reason'} (see {run_dir})")
    with open_results(st.folder) as res:
        febio_ids = np.asarray(res.node_ids)[vm.node_ids]
    u, _s, _c = run_arrays(run_dir, done, febio_ids, 0, False)
    return FESolution(positions=vm.rest + u.astype(np.float64), source="solver", run_id=run_id,
                      seconds=float(done.get("wall_time", time.perf_counter() - t0)), reused=reused)
