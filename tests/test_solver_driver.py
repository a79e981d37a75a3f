"""The bundled solver's driver: reader, load curves, log format, time stepper, CLI, input errors.

Small decks written here (a unit cube of six tets, MR or trans-iso MR); FEBio's TestSuite te01 for the
log layout. Parity with FEBio's numbers is in test_solver_parity.py.
"""

from __future__ import annotations

import gzip
import math
import re
import subprocess
import sys

import numpy as np
import pytest
from _fixtures import _cube_tets, cube_deck, write
from _paths import DEV, TESTSUITE, needs_testsuite

from tonguepipe.solver import cli
from tonguepipe.solver.api import solve
from tonguepipe.solver.feb import FebInputError, parse_id_list, read_feb
from tonguepipe.solver.loadcurve import LoadCurve
from tonguepipe.solver.logfile import counter_line, fmt, read_log

TE01 = TESTSUITE / "te01"


# ------------------------------------------------------------------------------------------------
# a small deck: the unit cube as six positively oriented tets (Kuhn), base fixed, top pulled in z


# ------------------------------------------------------------------------------------------------
# load curves

def test_loadcurve_linear_step_and_extensions():
    pts = np.array([[0, 0], [1, 2], [2, 2]])
    lin = LoadCurve(pts)
    assert lin.value(0.5) == pytest.approx(1.0)
    assert lin.value(-1) == 0.0 and lin.value(5) == 2.0          # constant extension
    # FEBio's STEP takes the value of the next point (PointCurve::value; TestSuite mi35 depends on it)
    assert LoadCurve(np.array([[0, 1], [1, 3], [2, 5]]), "step").value(0.5) == 3.0
    assert LoadCurve(np.array([[0, 1], [1, 3], [2, 5]]), "step").value(1.0) == 5.0
    assert LoadCurve(pts, "smooth step").value(0.5) == pytest.approx(1.0)
    ex = LoadCurve(pts, extend="extrapolate")
    assert ex.value(-1) == pytest.approx(-2.0) and ex.value(3) == pytest.approx(2.0)
    rep = LoadCurve(pts, extend="repeat")
    assert rep.value(2.5) == pytest.approx(lin.value(0.5))
    off = LoadCurve(pts, extend="repeat offset")
    assert off.value(2.5) == pytest.approx(lin.value(0.5) + 2.0)
    sm = LoadCurve(pts, "smooth")
    assert sm.value(1.0) == pytest.approx(2.0) and 0.0 < sm.value(0.5) < 2.0
    with pytest.raises(ValueError):
        LoadCurve(pts, "cubic spline")


def test_id_lists():
    assert parse_id_list("1, 2,3\n 7:10 20:26:3") == [1, 2, 3, 7, 8, 9, 10, 20, 23, 26]


# ------------------------------------------------------------------------------------------------
# reader

def test_reader_spec40_and_25_give_the_same_model(tmp_path):
    a = read_feb(write(tmp_path, cube_deck(material="timr"), "a.feb"))
    b = read_feb(write(tmp_path, cube_deck(material="timr", spec="2.5"), "b.feb"))
    assert a.spec == "4.0" and b.spec == "2.5"
    np.testing.assert_array_equal(a.X, b.X)
    np.testing.assert_array_equal(a.domains[0].conn, b.domains[0].conn)
    assert a.materials["m"].params == b.materials["m"].params
    assert a.materials["m"].active == b.materials["m"].active
    assert [f.dofs for f in a.fixed] == [f.dofs for f in b.fixed] == [(0, 1, 2)]
    assert a.prescribed[0].dof == b.prescribed[0].dof == 2
    assert a.steps[0].control.time_stepper == b.steps[0].control.time_stepper


@pytest.mark.parametrize("mutate, needle", [
    (lambda s: s.replace("</Material>", ""), "malformed XML"),
    (lambda s: s.replace('type="Mooney-Rivlin"', 'type="no such law"'), "unknown material type 'no such law'"),
    (lambda s: re.sub(r'(<elem id="1">)\d+', r'\g<1>99', s, count=1), "missing node 99"),
    (lambda s: s.replace("<SolidDomain name=\"cube\" mat=\"m\"/>",
                         "<SolidDomain name=\"cube\" mat=\"m\" type=\"ut4-solid\"><alpha>1.5</alpha>"
                         "</SolidDomain>"), "UT4 alpha must be in [0, 1]"),
    (lambda s: s.replace("<SolidDomain name=\"cube\" mat=\"m\"/>",
                         "<SolidDomain name=\"cube\" mat=\"m\" type=\"ut4-solid\"><beta>1</beta>"
                         "</SolidDomain>"), "<beta>: unsupported SolidDomain setting"),
    (lambda s: s.replace("<rtol>0</rtol>", "<rtol>0</rtol><frobnicate>1</frobnicate>"), "<frobnicate>"),
    (lambda s: s.replace('<Mesh>', '<Mesh><Edge name="e"/>'), "<Edge>"),
    (lambda s: s.replace('lc="1"', 'lc="7"'), "load curve 7 is not defined"),
    (lambda s: s.replace('node_set="top"', 'node_set="nope"'), "unknown node_set 'nope'"),
    (lambda s: s.replace("</Control>", "<use_three_field_hex>0</use_three_field_hex></Control>", 1),
     "use_three_field_hex 0"),
])
def test_reader_input_errors_name_the_problem(tmp_path, mutate, needle):
    p = write(tmp_path, mutate(cube_deck()))
    with pytest.raises(FebInputError) as exc:
        read_feb(p)
    assert needle in str(exc.value)
    assert str(p) in str(exc.value)


def test_reader_error_carries_the_line_number(tmp_path):
    text = cube_deck().replace("<rtol>0</rtol>", "<rtol>0</rtol>\n<bogus>1</bogus>")
    line = next(i for i, ln in enumerate(text.splitlines(), start=1) if ln.startswith("<bogus>"))
    with pytest.raises(FebInputError, match=rf"deck.feb:{line}: <bogus>"):
        read_feb(write(tmp_path, text))


# ------------------------------------------------------------------------------------------------
# UT4 tets (FEBio's ut4-solid): reader and wiring; parity with FEBio on c07c is in test_solver_parity.py

UT4_DOMAIN = '<SolidDomain name="cube" mat="m" type="ut4-solid">{}</SolidDomain>'


def ut4_deck(options="", **kw) -> str:
    """The cube deck (spec 4.0) with a ut4-solid domain holding ``options`` (e.g. '<alpha>1</alpha>')."""
    return cube_deck(**kw).replace('<SolidDomain name="cube" mat="m"/>', UT4_DOMAIN.format(options))


def ut4_deck_25(how: str, options="", **kw) -> str:
    """The spec-2.5 cube deck with UT4 tets: ``how`` 'elements' (<Elements type="ut4">) or 'rule'."""
    text = cube_deck(spec="2.5", **kw)
    rule_text = "UT4" if not options else ""
    rule_type = ' type="UT4"' if options else ""
    rule = f'<integration><rule elem="tet4"{rule_type}>{rule_text}{options}</rule></integration>'
    if how == "elements":
        text = text.replace('<Elements type="tet4"', '<Elements type="ut4"')
        return text.replace("<Control>", f"<Control>{rule}", 1) if options else text
    return text.replace("<Control>", f"<Control>{rule}", 1)


@pytest.mark.parametrize("make, alpha, iso", [
    (lambda: ut4_deck(), 0.05, False),
    (lambda: ut4_deck("<alpha>0.2</alpha><iso_stab>1</iso_stab>"), 0.2, True),
    (lambda: ut4_deck_25("elements"), 0.05, False),
    (lambda: ut4_deck_25("rule"), 0.05, False),
    (lambda: ut4_deck_25("rule", "<alpha>0.3</alpha><iso_stab>1</iso_stab>"), 0.3, True),
    (lambda: ut4_deck_25("elements", "<alpha>0.3</alpha>"), 0.3, False),
])
def test_reader_ut4_domains_and_their_options(tmp_path, make, alpha, iso):
    d = read_feb(write(tmp_path, make())).domains[0]
    assert (d.elem_type, d.formulation, d.ut4_alpha, d.ut4_iso_stab) == ("tet4", "ut4", alpha, iso)


def test_reader_plain_decks_stay_plain_tet4(tmp_path):
    for spec in ("4.0", "2.5"):
        d = read_feb(write(tmp_path, cube_deck(spec=spec))).domains[0]
        assert (d.elem_type, d.formulation) == ("tet4", "auto")


def _final_u(tmp_path, text, name):
    res = solve(write(tmp_path, text, name), log=tmp_path / f"{name}.log")
    assert res.ok, res.message
    return res


def test_ut4_deck_solves_and_alpha_one_is_the_plain_tet4(tmp_path):
    """alpha = 1 leaves only the element part (plain tet4); the default 0.05 is nodal, less stiff in the
    incompressible pull (less locking), so the top needs a smaller force: here, other displacements."""
    plain = _final_u(tmp_path, cube_deck(material="timr"), "plain.feb")
    one = _final_u(tmp_path, ut4_deck("<alpha>1</alpha>", material="timr"), "one.feb")
    ut4 = _final_u(tmp_path, ut4_deck(material="timr"), "ut4.feb")
    np.testing.assert_allclose(one.displacements, plain.displacements, rtol=0, atol=1e-12)
    assert np.abs(ut4.displacements - plain.displacements).max() > 1e-4
    for how in ("elements", "rule"):   # spec 2.5 gives the same run, record for record
        b = _final_u(tmp_path, ut4_deck_25(how, material="timr"), f"{how}.feb")
        assert (b.time_steps, b.iterations, b.rhs_evaluations, b.reformations) == (
            ut4.time_steps, ut4.iterations, ut4.rhs_evaluations, ut4.reformations)
        np.testing.assert_array_equal(b.displacements, ut4.displacements)


def test_ut4_node_fibre_is_the_unrotated_local_fibre_as_in_febio(tmp_path):
    """FEBio 4.11 ignores mat_axis at the UT4 nodes: the nodal fibre is the material's local fibre."""
    from tonguepipe.solver.api import build_domains

    axis = '<mat_axis type="vector"><a>0,1,0</a><d>0,0,1</d></mat_axis>'   # Q = [y z x]
    m = read_feb(write(tmp_path, ut4_deck(axis, material="timr")))
    (d,) = build_domains(m)
    np.testing.assert_allclose(d.ut4_node_fibre, [0, 0, 1])         # the material's <vector>0,0,1
    np.testing.assert_allclose(d.fibres, np.tile([1, 0, 0], (6, 1)), atol=1e-15)  # Q·f at the element
    assert (d.ut4_alpha, d.ut4_iso_stab) == (0.05, False)


@pytest.mark.parametrize("make, needle", [
    (lambda: ut4_deck(extra_mesh="", material="timr").replace(
        "</Mesh>", '</Mesh><MeshData><ElementData type="fiber" elem_set="cube">'
        + "".join(f'<e lid="{i}">0,0,1</e>' for i in range(1, 7)) + "</ElementData></MeshData>"),
     "fiber ElementData on a ut4-solid domain"),
    (lambda: ut4_deck_25("rule").replace('elem="tet4"', 'elem="hex8"'), "elem='hex8'"),
    (lambda: ut4_deck_25("rule").replace(">UT4<", ">GAUSS4<"), "'GAUSS4'"),
])
def test_ut4_input_errors(tmp_path, make, needle):
    r = solve(write(tmp_path, make()), log=tmp_path / "x.log")
    assert not r.ok and r.status == "input error" and needle in r.message, r.message


def test_inverted_element_is_an_input_error(tmp_path):
    _, T = _cube_tets()
    T = T.copy()
    T[0, [2, 3]] = T[0, [3, 2]]
    r = solve(write(tmp_path, cube_deck(tets=T)), log=tmp_path / "x.log")
    assert not r.ok and r.status == "input error" and "inverted" in r.message
    assert not (tmp_path / "x.log").exists()       # no partial result


def test_from_attribute_uses_cwd_then_deck_folder(tmp_path, monkeypatch):
    sub = tmp_path / "model"
    sub.mkdir()
    write(sub, cube_deck(), "mesh.feb")
    deck = write(sub, cube_deck(include_from="mesh.feb"), "run.feb")
    monkeypatch.chdir(tmp_path)                     # mesh.feb is not in the cwd: deck-folder fallback
    m = read_feb(deck)
    assert m.n_nodes == 8 and m.n_elements == 6
    bad = write(sub, cube_deck(include_from="nothere.feb"), "bad.feb")
    with pytest.raises(FebInputError, match="nothere.feb"):
        read_feb(bad)


def test_include_splices_sections(tmp_path):
    full = cube_deck()
    head, rest = full.split("<Material>", 1)
    mat, tail = rest.split("</Material>", 1)
    write(tmp_path, f'<?xml version="1.0"?><febio_spec version="4.0"><Material>{mat}</Material></febio_spec>',
          "mat.feb")
    deck = write(tmp_path, head + "<Include>mat.feb</Include>" + tail)
    assert "m" in read_feb(deck).materials
    deck2 = write(tmp_path, head + "<Include>gone.feb</Include>" + tail, "d2.feb")
    with pytest.raises(FebInputError, match="gone.feb"):
        read_feb(deck2)


# ------------------------------------------------------------------------------------------------
# log format

def test_value_formatting_is_cpp_precision_12():
    assert fmt(-0.812641597078) == "-0.812641597078"
    assert fmt(8.62455320005e-06) == "8.62455320005e-06"
    assert fmt(0.0) == "0" and fmt(1.0) == "1" and fmt(1e-20) == "1e-20"


def test_counter_lines_match_febio_byte_for_byte():
    ref = [ln.rstrip("\n") for ln in gzip.open(DEV / "c02_sl/febio.log.gz", "rt")
           if "Total number of" in ln or "Number of time steps completed" in ln]
    ours = [counter_line("Number of time steps completed", 11),
            counter_line("Total number of equilibrium iterations", 82),
            counter_line("Total number of right hand evaluations", 98),
            counter_line("Total number of stiffness reformations", 13)]
    assert ref == ours
    assert all(ln[55:].strip().isdigit() and ln[52:55] == " : " for ln in ours)


@needs_testsuite
def test_te01_log_layout_matches_febio(tmp_path):
    log = tmp_path / "te01.log"
    r = solve(TE01 / "deck.feb", log=log)
    assert r.ok and (r.time_steps, r.iterations, r.rhs_evaluations, r.reformations) == (4, 29, 37, 4)
    ours = log.read_text()
    ref = gzip.open(TE01 / "febio.log.gz", "rt").read()

    def record_blocks(text):
        lines = text.splitlines()
        out = []
        for i, ln in enumerate(lines):
            if ln.startswith("Data Record #"):
                out.append(lines[i - 1: i + 10])
        return out
    assert record_blocks(ours) == record_blocks(ref)
    assert ours.rstrip().endswith("N O R M A L   T E R M I N A T I O N")
    assert read_log(ours)["counters"] == read_log(ref)["counters"]


# ------------------------------------------------------------------------------------------------
# solving small decks

def test_spec25_and_40_decks_give_identical_logs(tmp_path):
    r4 = solve(write(tmp_path, cube_deck(material="timr"), "a.feb"), log=tmp_path / "a.log")
    r2 = solve(write(tmp_path, cube_deck(material="timr", spec="2.5"), "b.feb"), log=tmp_path / "b.log")
    assert r4.ok and r2.ok
    a = read_log((tmp_path / "a.log").read_text())
    b = read_log((tmp_path / "b.log").read_text())
    assert a["counters"] == b["counters"]
    for x, y in zip(a["records"], b["records"], strict=False):
        np.testing.assert_array_equal(x["values"], y["values"])


def test_prescribed_top_reaches_its_value_and_equilibrium(tmp_path):
    r = solve(write(tmp_path, cube_deck(pull=0.3)), log=tmp_path / "c.log")
    assert r.ok
    X, _ = _cube_tets()
    top = X[:, 2] == 1
    np.testing.assert_allclose(r.displacements[top, 2], 0.3)
    np.testing.assert_array_equal(r.displacements[X[:, 2] == 0], 0.0)
    # a nearly incompressible cube pulled in z narrows: free top corners move towards the axis
    inward = (r.displacements[top, :2] * (X[top, :2] - 0.5)).sum(axis=1)
    assert (inward < 0).all()


def test_failed_run_is_an_error_termination_with_exit_1(tmp_path):
    # an absurd pull inverts the elements; without a time stepper a failed step ends the run
    p = write(tmp_path, cube_deck(pull=-1.5, steps=1, auto=False))
    log = tmp_path / "f.log"
    r = solve(p, log=log)
    assert not r.ok and r.status == "error termination" and r.exit_code == 1
    assert "E R R O R   T E R M I N A T I O N" in log.read_text()


def test_auto_stepper_retries_with_linear_cutback(tmp_path):
    # one step of dt = 1 to a 200 % stretch fails; FEBio's linear cut-back dt - 1/(max_retries+1)
    p = write(tmp_path, cube_deck(pull=2.0, steps=1, auto=True, dtmax=1))
    log = tmp_path / "r.log"
    r = solve(p, log=log)
    assert r.ok and r.time == pytest.approx(1.0)
    retries = [ln for ln in log.read_text().splitlines() if "retry step" in ln]
    assert retries == ["AUTO STEPPER: retry step, dt = 0.833333",
                       "AUTO STEPPER: retry step, dt = 0.666667", "AUTO STEPPER: retry step, dt = 0.5"]


def test_auto_stepper_formula_reproduces_febio_c02_sequence():
    from tonguepipe.solver.fe_model import TimeStepperSettings
    from tonguepipe.solver.timestepper import Analysis

    ts = TimeStepperSettings(max_retries=5, opt_iter=10, dtmin=0.001, dtmax=0.01)

    class _Log:
        def write(self, s):
            pass
    a = Analysis.__new__(Analysis)
    a.log = _Log()
    dt, prev = a._next_dt(ts, 12, 0.01, 0.01, 0.01)
    assert f"{dt:g}" == "0.00921584"
    dt, prev = a._next_dt(ts, 12, dt, prev, 0.02)
    assert f"{dt:g}" == "0.0085"
    grow = a._next_dt(ts, 8, 0.0085, 0.0085, 0.03)[0]
    assert grow == pytest.approx(0.0085 + 0.0015 * min(0.2, math.sqrt(10 / 8) - 1))


# ------------------------------------------------------------------------------------------------
# CLI

def test_cli_exit_codes_and_plot(tmp_path, capsys):
    ok = write(tmp_path, cube_deck(), "ok.feb")
    vtu = tmp_path / "ok.vtu"
    assert cli.main(["-i", str(ok), "-p", str(vtu), "-silent"]) == 0
    assert (tmp_path / "ok.log").exists()           # FEBio's default log name
    import meshio

    m = meshio.read(vtu)
    assert m.points.shape == (8, 3) and m.point_data["displacement"].shape == (8, 3)
    bad = write(tmp_path, cube_deck().replace("</Material>", ""), "bad.feb")
    assert cli.main(["-i", str(bad), "-silent"]) == 1
    assert "malformed XML" in capsys.readouterr().err
    assert not (tmp_path / "bad.log").exists()
    assert cli.main(["-i", str(tmp_path / "missing.feb"), "-silent"]) == 1
    assert cli.main(["--help"]) == 0
    assert ".xplt" in (out := capsys.readouterr().out) and ".vtu" in out


def test_python_m_entry_point(tmp_path):
    ok = write(tmp_path, cube_deck(steps=2), "m.feb")
    proc = subprocess.run([sys.executable, "-m", "tonguepipe.solver", "-i", str(ok), "-o",
                           str(tmp_path / "m.log"), "-silent"], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert "N O R M A L   T E R M I N A T I O N" in (tmp_path / "m.log").read_text()


# ------------------------------------------------------------------------------------------------
# logfile variants, must points, multi-step decks

def test_logfile_file_delim_name_and_comments(tmp_path):
    deck = cube_deck(steps=2).replace(
        '<element_data data="sx;sy;sz;sxy;syz;sxz;J"/>',
        '<element_data data="sz;J" file="el.txt" delim="," name="stress and J"/>'
        '<node_data data="x;y;z" file="xyz.txt" comments="off" node_set="top"/>')
    log = tmp_path / "v.log"
    assert solve(write(tmp_path, deck), log=log).ok
    text = log.read_text()
    assert "Data = stress and J\nFile = el.txt" in text
    el = (tmp_path / "el.txt").read_text().splitlines()
    assert el[:3] == ["*Step  = 0", "*Time  = 0", "*Data  = stress and J"]
    assert el[3] == "1,0,1"                              # element 1: sz = 0, J = 1 at t = 0
    xyz = (tmp_path / "xyz.txt").read_text().splitlines()
    n_records = text.count("File = xyz.txt")
    assert n_records >= 3 and not any(ln.startswith("*") for ln in xyz)
    assert len(xyz) == 4 * n_records                     # 4 top nodes per record, no comment lines


def test_must_points_are_hit(tmp_path):
    deck = cube_deck(steps=4).replace("<dtmax>0.25</dtmax>", '<dtmax lc="3">0.25</dtmax>').replace(
        "</LoadData>", '<load_controller id="3" type="loadcurve"><interpolate>STEP</interpolate>'
                       '<points><pt>0.3,0.3</pt><pt>0.65,0.3</pt><pt>1,0.3</pt></points>'
                       "</load_controller></LoadData>")
    log = tmp_path / "mp.log"
    assert solve(write(tmp_path, deck), log=log).ok
    times = {round(r["time"], 12) for r in read_log(log.read_text())["records"]}
    assert {0.3, 0.65, 1.0} <= times


def test_multi_step_deck_runs_each_step_with_its_bcs(tmp_path):
    deck = cube_deck(steps=2)
    bc = deck[deck.index('<bc name="pull"'): deck.index("</Boundary>")]
    deck = deck.replace(bc, "").replace("</Output>", "</Output><Step>"
        '<step id="1" name="pull"><Control><time_steps>2</time_steps><step_size>0.5</step_size></Control>'
        f"<Boundary>{bc}</Boundary></step>"
        '<step id="2" name="hold"><Control><time_steps>2</time_steps><step_size>0.5</step_size></Control>'
        "</step></Step>")
    m = read_feb(write(tmp_path, deck))
    assert [s.name for s in m.steps] == ["pull", "hold"] and len(m.steps[0].prescribed) == 1
    r = solve(write(tmp_path, deck, "ms.feb"), log=tmp_path / "ms.log")
    assert r.ok and r.time == pytest.approx(2.0) and r.time_steps >= 4


def test_cli_default_log_is_the_decks_logfile_name(tmp_path):
    deck = write(tmp_path, cube_deck(steps=2).replace("<logfile>", '<logfile file="custom.log">'), "n.feb")
    assert cli.main(["-i", str(deck), "-silent"]) == 0
    assert (tmp_path / "custom.log").exists() and not (tmp_path / "n.log").exists()


TE01_25 = """<?xml version="1.0"?>
<febio_spec version="2.5"><Module type="solid"/>
<Control><time_steps>4</time_steps><step_size>0.25</step_size><max_refs>15</max_refs><max_ups>10</max_ups>
<dtol>0.001</dtol><etol>0.01</etol><rtol>0</rtol><lstol>0.9</lstol><analysis type="static"/></Control>
<Material><material id="1" name="Material 1" type="Mooney-Rivlin"><density>1</density><k>1000</k>
<c1>1</c1><c2>0</c2></material></Material>
<Geometry><Nodes name="Object01"><node id="1">0,0,0</node><node id="2">1,0,0</node><node id="3">0,1,0</node>
<node id="4">0,0,1</node></Nodes><Elements type="tet4" mat="1" name="Part3"><elem id="1">1,2,3,4</elem></Elements>
<NodeSet name="F1"><node id="1"/><node id="2"/><node id="3"/></NodeSet>
<NodeSet name="F2"><node id="1"/><node id="2"/><node id="4"/></NodeSet>
<NodeSet name="F3"><node id="1"/><node id="3"/><node id="4"/></NodeSet>
<NodeSet name="L"><node id="4"/></NodeSet></Geometry>
<Boundary><fix bc="z" node_set="F1"/><fix bc="y" node_set="F2"/><fix bc="x" node_set="F3"/></Boundary>
<Loads><nodal_load bc="z" node_set="L"><scale lc="1">1</scale></nodal_load></Loads>
<LoadData><loadcurve id="1" type="linear"><point>0,0</point><point>1,-0.5</point></loadcurve></LoadData>
<Output><logfile><node_data data="ux;uy;uz"/></logfile></Output></febio_spec>
"""


@needs_testsuite
def test_te01_in_spec25_with_a_nodal_load_equals_the_40_deck(tmp_path):
    a = solve(TE01 / "deck.feb", log=tmp_path / "a.log")
    b = solve(write(tmp_path, TE01_25, "te01_25.feb"), log=tmp_path / "b.log")
    assert b.ok and (b.time_steps, b.iterations, b.rhs_evaluations, b.reformations) == (4, 29, 37, 4)
    np.testing.assert_array_equal(a.displacements, b.displacements)


def test_stepper_options_reform_dtforce_and_must_point_output(tmp_path):
    # reform_each_time_step 0: BFGS carries on with the old factorisation across steps
    d = cube_deck(steps=4).replace("<max_refs>15</max_refs>",
                                   "<max_refs>15</max_refs><reform_each_time_step>0</reform_each_time_step>")
    r = solve(write(tmp_path, d, "a.feb"))
    assert r.ok and r.time_steps == 4 and r.reformations < r.time_steps
    # dtforce: every step takes dtmax
    d = cube_deck(steps=4, dtmax=0.1).replace("<dtmin>", "<dtforce>1</dtforce><dtmin>")
    r = solve(write(tmp_path, d, "b.feb"))
    assert r.ok and r.time_steps == 10
    # OUTPUT_MUST_POINTS: records only at the must points of the dtmax curve
    d = cube_deck(steps=10).replace("<dtmax>0.25</dtmax>", '<dtmax lc="3">0.1</dtmax>').replace(
        "<output_stride>1</output_stride>", "<output_level>OUTPUT_MUST_POINTS</output_level>").replace(
        "</LoadData>", '<load_controller id="3" type="loadcurve"><interpolate>STEP</interpolate>'
                       "<points><pt>0.5,0.1</pt><pt>1,0.1</pt></points></load_controller></LoadData>")
    log = tmp_path / "c.log"
    assert solve(write(tmp_path, d, "c.feb"), log=log).ok
    times = sorted({x["time"] for x in read_log(log.read_text())["records"]})
    assert times == pytest.approx([0.5, 1.0])


def test_reaction_forces_balance_on_the_constrained_dofs(tmp_path):
    d = cube_deck(steps=2).replace('<node_data data="ux;uy;uz"/>', '<node_data data="Rx;Ry;Rz"/>')
    log = tmp_path / "rx.log"
    assert solve(write(tmp_path, d), log=log).ok
    R = [x for x in read_log(log.read_text())["records"] if x["data"] == "Rx;Ry;Rz"][-1]["values"]
    X, _ = _cube_tets()
    top = X[:, 2] == 1
    np.testing.assert_array_equal(R[top, :2], 0.0)          # free dofs carry no reaction
    np.testing.assert_allclose(R.sum(axis=0), 0.0, atol=1e-8)   # no external load: reactions balance
    assert R[top, 2].sum() > 0                               # the pulled face resists
