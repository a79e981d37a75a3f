"""The solver's fast strategy, threads and memory refusal (issue 10), on small decks written here.

The deck: a 6×2×2 mm bar of tet4 (6 tets per hex cell) clamped at x = 0, trans-iso Mooney-Rivlin with
fibres along x and an active contraction in its upper half, so the bar curls up as the activation ramps
(the SL case of the tongue in miniature), solved in 10 auto-stepped time steps. The exact path is run with
tight tolerances so that its answer is the converged equilibrium the fast strategy must reproduce.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from tonguepipe.solver import cli
from tonguepipe.solver.api import SolveOptions, solve
from tonguepipe.solver.fast import FastOptions
from tonguepipe.solver.linsolve import pardiso_available
from tonguepipe.solver.logfile import read_log
from tonguepipe.solver.memory import InsufficientMemory, check_factor, estimate_model, parse_size

KUHN = [p for p in itertools.permutations(range(3))]


def bar_mesh(nx=12, ny=4, nz=4, size=(6.0, 2.0, 2.0)):
    """Nodes (n, 3) and positively oriented tets (m, 4) of a box split into Kuhn tets."""
    xs, ys, zs = (np.linspace(0, s, k + 1) for s, k in zip(size, (nx, ny, nz), strict=True))
    X = np.array([(x, y, z) for x in xs for y in ys for z in zs])
    nid = lambda i, j, k: (i * (ny + 1) + j) * (nz + 1) + k  # noqa: E731
    tets = []
    for i, j, k in itertools.product(range(nx), range(ny), range(nz)):
        for perm in KUHN:
            p = np.array([i, j, k])
            path = [nid(*p)]
            for ax in perm:
                p = p.copy()
                p[ax] += 1
                path.append(nid(*p))
            x = X[path]
            if np.linalg.det((x[1:] - x[0]).T) < 0:
                path[2], path[3] = path[3], path[2]
            tets.append(path)
    return X, np.array(tets)


def bar_deck(*, tmax=0.5, dtol=1e-3, etol=1e-2, c3="1e-12") -> str:
    X, T = bar_mesh()
    zc = X[T].mean(axis=1)[:, 2]
    upper = np.flatnonzero(zc > 1.0)
    lower = np.flatnonzero(zc <= 1.0)
    nodes = "".join(f'<node id="{i + 1}">{x:.6g},{y:.6g},{z:.6g}</node>' for i, (x, y, z) in enumerate(X))
    blocks = ""
    for name, idx, first in (("act", upper, 1), ("pas", lower, len(upper) + 1)):
        blocks += f'<Elements type="tet4" name="{name}">' + "".join(
            f'<elem id="{first + n}">{",".join(str(v + 1) for v in T[e])}</elem>' for n, e in enumerate(idx)
        ) + "</Elements>"
    clamp = ",".join(str(i + 1) for i in np.flatnonzero(X[:, 0] == 0))
    tip = int(np.flatnonzero((X[:, 0] == 6.0) & (X[:, 1] == 0) & (X[:, 2] == 2.0))[0]) + 1
    mat = (f"<c1>0.03</c1><c2>0.01</c2><c3>{c3}</c3><c4>0</c4><c5>0</c5><lam_max>1</lam_max><k>10</k>"
           '<fiber type="vector"><vector>1,0,0</vector></fiber>')
    act = (f'<active_contraction><ascl lc="1">1</ascl><Tmax>{tmax}</Tmax><ca0>4.35</ca0><camax>4.35</camax>'
           "<beta>4.75</beta><l0>1.58</l0><refl>2.04</refl></active_contraction>")
    return f"""<?xml version="1.0"?>
<febio_spec version="4.0"><Module type="solid"/>
<Control><analysis>STATIC</analysis><time_steps>10</time_steps><step_size>0.1</step_size>
<time_stepper type="default"><max_retries>5</max_retries><opt_iter>10</opt_iter><dtmin>0.01</dtmin>
<dtmax>0.1</dtmax></time_stepper>
<solver type="solid"><dtol>{dtol}</dtol><etol>{etol}</etol><rtol>0</rtol><lstol>0.9</lstol>
<max_refs>15</max_refs><qn_method type="BFGS"><max_ups>10</max_ups></qn_method></solver></Control>
<Material><material id="1" name="active" type="trans iso Mooney-Rivlin">{mat}{act}</material>
<material id="2" name="passive" type="trans iso Mooney-Rivlin">{mat}</material></Material>
<Mesh><Nodes name="all">{nodes}</Nodes>{blocks}<NodeSet name="clamp">{clamp}</NodeSet>
<NodeSet name="tip">{tip}</NodeSet></Mesh>
<MeshDomains><SolidDomain name="act" mat="active"/><SolidDomain name="pas" mat="passive"/></MeshDomains>
<Boundary><bc name="fix" node_set="clamp" type="zero displacement"><x_dof>1</x_dof><y_dof>1</y_dof>
<z_dof>1</z_dof></bc></Boundary>
<LoadData><load_controller id="1" name="act" type="loadcurve"><interpolate>LINEAR</interpolate>
<extend>CONSTANT</extend><points><pt>0,0</pt><pt>1,1</pt></points></load_controller></LoadData>
<Output><logfile><node_data data="ux;uy;uz" node_set="tip"/></logfile></Output></febio_spec>
"""


@pytest.fixture(scope="module")
def bar(tmp_path_factory):
    d = tmp_path_factory.mktemp("bar")
    loose = d / "bar.feb"
    loose.write_text(bar_deck())
    tight = d / "bar_tight.feb"
    tight.write_text(bar_deck(dtol=1e-7, etol=1e-8))
    reference = solve(tight)                  # FEBio's path, converged far below the deck's tolerances
    assert reference.ok
    return {"deck": loose, "tight": tight, "ref": reference, "dir": d}


def rel_diff(a, b) -> float:
    return float(np.abs(a - b).max() / np.abs(b).max())


def test_fast_strategy_reaches_the_converged_answer_with_fewer_factorisations(bar):
    exact = solve(bar["deck"])
    fast = solve(bar["deck"], log=bar["dir"] / "fast.log", strategy="fast")
    assert exact.ok and fast.ok and fast.strategy == "fast"
    ref = bar["ref"].displacements
    assert np.abs(ref).max() > 0.5            # the bar really curls (mm)
    assert rel_diff(fast.displacements, ref) <= 2e-6
    assert rel_diff(exact.displacements, ref) <= 1e-4      # FEBio's own answer is less converged
    assert fast.reformations < exact.reformations and fast.time_steps < exact.time_steps
    log = read_log((bar["dir"] / "fast.log").read_text())
    assert log["normal"]
    assert (log["counters"]["time_steps"], log["counters"]["reforms"]) == (fast.time_steps,
                                                                           fast.reformations)
    assert "STRATEGY: fast" in (bar["dir"] / "fast.log").read_text()


def test_fast_strategy_ends_with_the_decks_convergence_test_at_the_final_time(bar):
    """Its last step passes FEBio's energy and displacement tests (the log's last status block)."""
    fast = solve(bar["deck"], log=bar["dir"] / "fast2.log", strategy="fast")
    text = (bar["dir"] / "fast2.log").read_text()
    last = text[text.rindex("Nonlinear solution status"):]
    assert "time= 1\n" in last
    rows = {ln.split()[0]: [float(v) for v in ln.split()[1:]] for ln in last.splitlines()
            if ln.strip().startswith(("energy", "displacement"))}
    for name in ("energy", "displacement"):
        _, current, required = rows[name]
        assert current <= required
    assert fast.time == pytest.approx(1.0)


def test_fast_strategy_start_guess_and_options(bar):
    """A good start guess (u0) from a neighbouring run is used; one load step suffices from it."""
    ref = bar["ref"].displacements
    opts = SolveOptions(strategy="fast", u0=ref * 0.98, fast=FastOptions(steps=1))
    r = solve(bar["deck"], options=opts)
    assert r.ok and r.time_steps == 1 and r.reformations == 1
    assert rel_diff(r.displacements, ref) <= 2e-6


def test_fast_strategy_falls_back_to_febios_path(bar):
    exact = solve(bar["deck"])
    opts = SolveOptions(strategy="fast", fast=FastOptions(max_factorisations=0))
    r = solve(bar["deck"], log=bar["dir"] / "fb.log", options=opts)
    assert r.ok and r.strategy.startswith("exact") and "factorisations" in r.fallback_reason
    assert (r.time_steps, r.iterations, r.rhs_evaluations, r.reformations) == (
        exact.time_steps, exact.iterations, exact.rhs_evaluations, exact.reformations)
    assert np.array_equal(r.displacements, exact.displacements)
    assert "the fast strategy failed" in (bar["dir"] / "fb.log").read_text()


def test_fast_strategy_on_a_deck_febio_cannot_solve_ends_like_febio(tmp_path):
    """c3 = c4 = c5 = 0 is NaN in FEBio ≥ 4.6: the fast strategy fails, its fallback terminates as FEBio."""
    deck = tmp_path / "nan.feb"
    deck.write_text(bar_deck(c3="0"))
    exact = solve(deck)
    fast = solve(deck, strategy="fast")
    assert not exact.ok and not fast.ok and fast.strategy.startswith("exact")
    assert (fast.time_steps, fast.iterations, fast.rhs_evaluations, fast.reformations) == (
        exact.time_steps, exact.iterations, exact.rhs_evaluations, exact.reformations)


@pytest.mark.skipif(not pardiso_available(), reason="threads are MKL's")
def test_two_threads_give_the_same_counters(bar):
    one = solve(bar["deck"], threads=1)
    two = solve(bar["deck"], threads=2)
    assert two.threads == 2 and one.threads == 1
    assert (one.time_steps, one.iterations, one.reformations) == (two.time_steps, two.iterations,
                                                                  two.reformations)
    assert rel_diff(two.displacements, one.displacements) <= 1e-9


def test_a_model_too_large_for_the_memory_is_refused_up_front(bar, tmp_path, capsys):
    r = solve(bar["deck"], log=tmp_path / "no.log", options=SolveOptions(memory_limit=1e6))
    assert not r.ok and r.status == "input error" and "not enough memory" in r.message
    assert "GiB" in r.message and not (tmp_path / "no.log").exists()
    rc = cli.main(["-i", str(bar["deck"]), "-o", str(tmp_path / "no.log"), "-silent", "-memory", "1M"])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 1 and len(err) == 1 and "not enough memory" in err[0]
    # Pardiso's own report after the symbolic analysis is checked as well
    with pytest.raises(InsufficientMemory, match="factorisation needs"):
        check_factor({"permanent": 10 * 2**20, "factor_solve": 40 * 2**20}, "x", limit=2**30)
    big = estimate_model(1_000_000, 6_000_000, 3_000_000)
    assert big.factor > 50 * 2**30                   # a 1M-node tet mesh: far beyond a laptop
    assert parse_size("2G") == 2 * 2**30 and parse_size("1500M") == 1500 * 2**20


def test_cli_strategy_and_threads_options(bar, tmp_path):
    log = tmp_path / "c.log"
    assert cli.main(["-i", str(bar["deck"]), "-o", str(log), "-silent", "-strategy", "fast",
                     "-threads", "1"]) == 0
    assert "STRATEGY: fast" in log.read_text()
    with pytest.raises(cli.UsageError, match="exact or fast"):
        cli.parse_args(["-i", "x.feb", "-strategy", "quick"])
    with pytest.raises(cli.UsageError, match="positive integer"):
        cli.parse_args(["-i", "x.feb", "--threads=0"])
    assert cli.parse_args(["-i", "x.feb", "--strategy=fast", "-memory", "2G"]).memory == 2 * 2**30


@pytest.mark.skipif(not pardiso_available(), reason="the analysis reuse is Pardiso's")
def test_a_shared_linear_solver_keeps_its_analysis_across_solves(bar):
    """SolveOptions.linear_solver: one LinearSolver for several runs of one mesh (issue 11's workers)."""
    from tonguepipe.solver.linsolve import LinearSolver, PardisoOptions

    lin = LinearSolver("pardiso", options=PardisoOptions(single=True))
    runs = [solve(bar["deck"], options=SolveOptions(strategy="fast", linear_solver=lin)) for _ in range(2)]
    assert all(r.ok for r in runs)
    assert lin.stats.analyses == 1 and lin.stats.factorisations == sum(r.reformations for r in runs)
    assert rel_diff(runs[0].displacements, runs[1].displacements) <= 1e-10
    lin.release()


def test_fast_strategy_takes_an_unloaded_step_as_it_stands(tmp_path):
    """The rest posture (no activation): the start already passes FEBio's "no force acting" test, so the fast
    strategy takes it without an update (solving round-off made a 46k rest deck iterate for ever: its
    final_dtol is relative to a displacement of round-off). FEBio's path is unchanged: it updates first."""
    deck = tmp_path / "rest.feb"
    deck.write_text(bar_deck(tmax=0.0))
    fast = solve(deck, log=tmp_path / "fast.log", strategy="fast")
    assert fast.ok and fast.strategy == "fast" and fast.iterations == 0
    assert np.abs(fast.displacements).max() == 0.0
    assert "No force acting on the system." in (tmp_path / "fast.log").read_text()
    exact = solve(deck, log=tmp_path / "exact.log")
    assert exact.ok and exact.iterations >= exact.time_steps
    assert np.abs(exact.displacements).max() < 1e-12
