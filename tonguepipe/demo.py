"""The main job: phantom -> coarse mesh -> symmetric model -> D1 -> local runs (bundled solver) -> store.

Each step writes into ``out`` and is skipped when its output is already there (resume): a second
`tonguepipe demo` only does what is missing. Progress goes through ``say``; the CLI prints.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

COARSE_NODES = 3000


@dataclass
class DemoResult:
    out: Path
    study: Path
    n_runs: int
    ok: int
    failed: int
    wall_time: float  # s, the whole demo this time
    run_wall_time: float  # s, the dispatch step this time
    solver_seconds: float  # s, summed over every run's attempts
    tip: list[tuple[str, float, np.ndarray]] = field(default_factory=list)  # (muscle, |u| mm, u (3,) mm)
    failures: dict[str, str] = field(default_factory=dict)
    steps: dict[str, float] = field(default_factory=dict)  # step -> seconds (0 when reused)
    single_runs: list[str] = field(default_factory=list)  # run ids of the single-muscle runs (ok)


def run_demo(out: str | Path = "runs/demo", *, jobs: int = 2, nodes: int = COARSE_NODES, design: str = "D1",
             backend: str = "bundled", timeout: float | None = 600.0,
             say: Callable[[str], None] = lambda _m: None, on_start: Callable[[int], None] | None = None,
             on_result: Callable[[dict], None] | None = None) -> DemoResult:
    """Run the whole chain into ``out`` (anatomy/, mesh/, model/, d1/ with results.h5)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    steps: dict[str, float] = {}
    anatomy, mesh, model = out / "anatomy", out / "mesh", out / "model"

    def step(name: str, done: bool, fn: Callable[[], None]) -> None:
        if done:
            say(f"{name}: reusing {out}")
            steps[name] = 0.0
            return
        t = time.perf_counter()
        say(f"{name} ...")
        fn()
        steps[name] = time.perf_counter() - t
        say(f"{name}: {steps[name]:.1f} s")

    from tonguepipe.layout.model import ModelDir, ModelFiles
    from tonguepipe.layout.study import StudyDir

    step("phantom", (anatomy / "anatomy.toml").is_file(), lambda: _phantom(anatomy))
    step("mesh", (mesh / "mesh.json").is_file(), lambda: _mesh(anatomy, mesh, nodes))
    step("assign", ModelFiles(model).is_complete(), lambda: _assign(mesh, anatomy, model))

    from tonguepipe.dispatch import run_study
    from tonguepipe.harvest import harvest_study
    from tonguepipe.store import open_results
    from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study, load_study

    name = design.lower()
    step("study", StudyDir(out / name).is_study(),
         lambda: create_study(name, CreateSettings(DesignChoice(design), ModelSource(model_dir=model)), root=out))
    st = load_study(out / name)
    from tonguepipe.dispatch import RunSettings, solve_settings

    solve = solve_settings(backend=backend, timeout=timeout, plot=True)
    if on_start is not None:
        from tonguepipe.dispatch import select_tasks

        on_start(len(select_tasks(st, solve)))
    t = time.perf_counter()
    # plot=True: every run keeps run.xplt (reference and final state) for FEBio Studio
    summary = run_study(st, RunSettings(solve=solve, jobs=jobs), on_result=on_result)
    steps["runs"] = time.perf_counter() - t
    t = time.perf_counter()
    harvest_study(st.folder)
    steps["harvest"] = time.perf_counter() - t
    tips, single_runs = single_muscle_tips(st.folder, ModelDir.read(model).tip_node)
    with open_results(st.folder) as r:
        ok, failed = int(r.ok.sum()), int((r.status == "failed").sum())
        failures = {rid: msg for rid, msg, s in zip(r.run_id, r.message, r.status, strict=True) if s == "failed"}
        solver = float(np.nansum(r.wall_time))
        n_runs = r.n_runs
    return DemoResult(out=out, study=st.folder, n_runs=n_runs, ok=ok, failed=failed,
                      wall_time=time.perf_counter() - t0, run_wall_time=summary.wall_time, solver_seconds=solver,
                      tip=tips, failures=failures, steps=steps, single_runs=single_runs)


def single_muscle_tips(study: Path, tip_node: int) -> tuple[list[tuple[str, float, np.ndarray]], list[str]]:
    """The tongue-tip displacement of each single-muscle run of a harvested study, in the scheme's control
    order (GG HG SG TV VR SL IL), not the design's row order: ([(muscle, |u| mm, u (3,) mm)], the run ids
    of those that are ok). What the demo prints (and the docs quote)."""
    from tonguepipe.store import open_results

    with open_results(study) as r:
        single = np.flatnonzero(np.count_nonzero(r.activations, axis=1) == 1)
        single = single[np.argsort([int(np.flatnonzero(r.activations[i])[0]) for i in single], kind="stable")]
        tips = []
        u_tip = r.displacements(runs=single, nodes=[tip_node])[:, 0, :]
        for k, i in enumerate(single):
            muscle = r.controls[int(np.flatnonzero(r.activations[i])[0])]
            tips.append((muscle, float(np.linalg.norm(u_tip[k])), u_tip[k]))
        return tips, [r.run_id[i] for i in single if r.ok[i]]


def _phantom(folder: Path) -> None:
    from tonguepipe.anatomy.formats import write_anatomy
    from tonguepipe.anatomy.phantom import make_phantom

    write_anatomy(make_phantom(), folder)


def _mesh(anatomy: Path, folder: Path, nodes: int) -> None:
    from tonguepipe.mesh.build import BuildOptions, build
    from tonguepipe.mesh.series import load_anatomy, write_folder

    anat, source = load_anatomy(anatomy)
    write_folder(build(anat, BuildOptions(target_nodes=nodes)), folder, source=source)


def _assign(mesh: Path, anatomy: Path, model: Path) -> None:
    from tonguepipe.deck.model_dir import build_model_dir

    build_model_dir(mesh, anatomy, "symmetric", model)
