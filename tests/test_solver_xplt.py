"""`tonguepipe-solve -p`: FEBio's .xplt against FEBio's own, the VTU through meshio, unwritable plot names.

The block decks of tests/data/xplt (two, and the same two with the strain and fibre variables) carry the
.xplt FEBio 4.11 wrote for them, so the chunk-by-chunk
comparison runs without FEBio; where FEBio is found (``_paths.find_febio``: $TONGUEPIPE_FEBIO, PATH or the shared folder) it also
writes them afresh, and the tongue deck c02 is compared under ``-m slow``.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from _paths import dev_deck, find_febio

from tonguepipe.solver import cli
from tonguepipe.solver import xplt as X
from tonguepipe.solver.api import solve

DATA = Path(__file__).parent / "data" / "xplt"
DECKS = ("block_tet", "block_hex", "block_tet_strain", "block_hex_strain")


_febio = find_febio


def _walk(a: X.Chunk, b: X.Chunk, path: str, rtol: float) -> None:
    """Same chunk ids and nesting; same leaf sizes; ints and strings equal, floats to round-off."""
    here = f"{path}/{a.id:#010x}"
    assert a.id == b.id, f"{here}: chunk {a.id:#010x} where FEBio has {b.id:#010x}"
    if b.children is not None:
        assert a.children is not None, f"{here}: a leaf where FEBio has a branch"
        assert [c.id for c in a.children] == [c.id for c in b.children], f"{here}: children differ"
        for ca, cb in zip(a.children, b.children, strict=True):
            _walk(ca, cb, here, rtol)
        return
    if a.id == X.HDR_SOFTWARE:
        assert a.data.startswith("tonguepipe-solve") and b.data.startswith("FEBio")
        return
    assert a.size == b.size, f"{here}: {a.size} bytes where FEBio has {b.size}"
    if a.id in (X.FACET, X.FACE):   # i+1, node count, the nodes; FEBio leaves the unused slots unset
        n = 2 + int(b.data[1])
        np.testing.assert_array_equal(a.data[:n], b.data[:n], err_msg=here)
    elif a.id == X.NODE_COORDS:
        ra, rb = np.asarray(a.data).reshape(-1, 4), np.asarray(b.data).reshape(-1, 4)
        np.testing.assert_array_equal(ra[:, 0].view("<i4"), rb[:, 0].view("<i4"), err_msg=here)
        np.testing.assert_allclose(ra[:, 1:], rb[:, 1:], rtol=1e-7, err_msg=here)
    elif isinstance(b.data, bytes):   # state data blocks: float32 values
        fa, fb = np.frombuffer(a.data, "<f4"), np.frombuffer(b.data, "<f4")
        scale = max(float(np.abs(fb).max(initial=0.0)), 1e-30)
        assert np.abs(fa - fb).max(initial=0.0) <= rtol * scale, f"{here}: values differ beyond {rtol:g}·max"
    elif isinstance(b.data, np.ndarray) and b.data.dtype.kind == "f":
        np.testing.assert_allclose(a.data, b.data, rtol=1e-6, err_msg=here)
    elif isinstance(b.data, np.ndarray):
        np.testing.assert_array_equal(a.data, b.data, err_msg=here)
    else:
        assert a.data == b.data, here


def assert_same_plot(ours: Path, febio: Path, rtol: float = 1e-6) -> None:
    a, b = X.read_xplt(ours), X.read_xplt(febio)
    assert a.compression == b.compression
    assert [c.id for c in a.chunks] == [c.id for c in b.chunks], "different states"
    for ca, cb in zip(a.chunks, b.chunks, strict=True):
        _walk(ca, cb, "", rtol)


def _solve_plot(deck: Path, out: Path, *, ok: bool = True) -> Path:
    plot = out / f"{deck.stem}.xplt"
    res = solve(deck, log=out / f"{deck.stem}.log", plot=plot)
    assert res.ok == ok, res.message
    return plot


@pytest.mark.parametrize("name", DECKS)
def test_xplt_matches_febio_checked_in(name, tmp_path):
    ours = _solve_plot(DATA / f"{name}.feb", tmp_path)
    assert_same_plot(ours, DATA / f"{name}.febio.xplt")


def test_xplt_states_follow_the_plot_settings(tmp_path):
    """plot_stride 2 over 5 auto steps: t = 0, 0.4, 0.8, then the final state with status 2; two steps, the
    second PLOT_FINAL: every step of the first, only the end of the second; compression flag set."""
    tet = X.read_xplt(_solve_plot(DATA / "block_tet.feb", tmp_path))
    np.testing.assert_allclose(tet.times(), [0, 0.4, 0.8, 1.0], rtol=1e-6)
    status = [int(s.first(X.STATE_HEADER).first(X.STATE_STATUS).data[0]) for s in tet.states]
    assert status == [0, 0, 0, 2]
    assert [v[1] for v in tet.variables] == ["displacement", "stress", "relative volume"]
    assert [d["name"] for d in tet.domains()] == ["muscle", "mucosa"]
    u = tet.state_data(3, "displacement")[0]
    assert u.shape == (45, 3) and np.abs(u).max() > 0.5
    hexa = X.read_xplt(_solve_plot(DATA / "block_hex.feb", tmp_path))
    assert hexa.compression == 1
    np.testing.assert_allclose(hexa.times(), [0, 0.25, 0.5, 0.75, 1.0, 1.75], rtol=1e-6)
    assert [v[1] for v in hexa.variables] == ["displacement", "stress"]


def test_plot_never_writes_no_plot(tmp_path):
    text = (DATA / "block_tet.feb").read_text().replace("PLOT_MAJOR_ITRS", "PLOT_NEVER")
    deck = tmp_path / "never.feb"
    deck.write_text(text)
    res = solve(deck, plot=tmp_path / "never.xplt")
    assert res.ok and not (tmp_path / "never.xplt").exists()


def test_unsupported_plot_variable_is_an_input_error(tmp_path):
    text = (DATA / "block_tet.feb").read_text().replace('<var type="relative volume"/>',
                                                        '<var type="strain energy density"/>')
    deck = tmp_path / "sed.feb"
    deck.write_text(text)
    res = solve(deck, plot=tmp_path / "sed.xplt")
    assert res.status == "input error" and "strain energy density" in res.message and "sed.feb:" in res.message
    assert not list(tmp_path.glob("*.xplt")) and not list(tmp_path.glob(".sed.xplt*"))
    assert solve(deck).ok   # without -p the variable does not matter


@pytest.mark.parametrize("name", ["run.vtk", "run.plt", "run"])
def test_unwritable_plot_name_is_a_one_line_error(name, tmp_path, capsys):
    rc = cli.main(["-i", str(DATA / "block_tet.feb"), "-o", str(tmp_path / "x.log"), "-p", str(tmp_path / name),
                   "-silent"])
    err = capsys.readouterr().err.strip()
    assert rc == 1 and len(err.splitlines()) == 1 and ".xplt" in err and ".vtu" in err
    assert not (tmp_path / name).exists() and not (tmp_path / "x.log").exists()


def test_vtu_through_meshio_is_the_final_state(tmp_path):
    """-p run.vtu: binary compressed VTU whose fields equal the .xplt's final state (round trip by meshio)."""
    import meshio

    deck = DATA / "block_tet.feb"
    assert solve(deck, plot=tmp_path / "run.vtu").ok
    head = (tmp_path / "run.vtu").read_bytes()[:2000]
    assert b'compressor="vtkZLibDataCompressor"' in head and b'format="binary"' in head
    m = meshio.read(tmp_path / "run.vtu")
    plot = X.read_xplt(_solve_plot(deck, tmp_path))
    ids, coords = plot.node_coordinates()
    np.testing.assert_allclose(m.points, coords, rtol=1e-6)
    np.testing.assert_allclose(m.point_data["displacement"], plot.state_data(3, "displacement")[0], rtol=1e-5,
                               atol=1e-6)
    stress = np.concatenate(m.cell_data["stress"])
    np.testing.assert_allclose(stress, np.concatenate(plot.state_data(3, "stress")), rtol=1e-5, atol=1e-7)
    J = np.concatenate(m.cell_data["J"])
    np.testing.assert_allclose(J, np.concatenate(plot.state_data(3, "relative volume")).ravel(), rtol=1e-6)
    assert {c.type for c in m.cells} == {"tetra"}
    np.testing.assert_array_equal(np.concatenate(m.cell_data["domain"]), np.repeat([0, 1], 48))
    assert float(m.field_data["time"][0]) == pytest.approx(1.0)
    assert {k: int(v[0]) for k, v in m.field_data.items() if k.startswith("domain_")} == {"domain_muscle": 0,
                                                                                         "domain_mucosa": 1}


def test_vtu_strain_and_fibres_equal_the_xplt_ones(tmp_path):
    """-p run.vtu's lagrange_strain, fibre and fibre_stretch are the .xplt's final Lagrange strain, fiber
    vector and fiber stretch (the .xplt's compared with FEBio's above); the mucosa has no fibre."""
    import meshio

    deck = DATA / "block_tet_strain.feb"
    assert solve(deck, plot=tmp_path / "run.vtu").ok
    m = meshio.read(tmp_path / "run.vtu")
    cd = {k: np.concatenate(v) for k, v in m.cell_data.items()}
    x = X.read_xplt(_solve_plot(deck, tmp_path))
    np.testing.assert_allclose(cd["lagrange_strain"], np.concatenate(x.state_data(-1, "Lagrange strain")),
                               rtol=1e-5, atol=1e-7)
    (f,) = x.state_data(-1, "fiber vector")
    (lam,) = x.state_data(-1, "fiber stretch")
    np.testing.assert_allclose(cd["fibre"][:48], f, atol=1e-6)
    np.testing.assert_allclose(cd["fibre_stretch"][:48], lam.ravel(), rtol=1e-6)
    assert not cd["fibre"][48:].any() and np.isnan(cd["fibre_stretch"][48:]).all()


def test_reader_rejects_what_is_not_a_plot(tmp_path):
    bad = tmp_path / "bad.xplt"
    bad.write_bytes(b"not a plot file")
    with pytest.raises(ValueError, match="not an FEBio plot file"):
        X.read_xplt(bad)
    cut = tmp_path / "cut.xplt"
    cut.write_bytes((DATA / "block_tet.febio.xplt").read_bytes()[:5000])
    with pytest.raises(ValueError):
        X.read_xplt(cut)


febio = pytest.mark.skipif(_febio() is None, reason="FEBio not found ($TONGUEPIPE_FEBIO, PATH, the shared folder of tests/_paths.py)")


def _febio_plot(deck: Path, out: Path, *, ok: bool = True) -> Path:
    local = out / deck.name
    shutil.copy(deck, local)
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    done = subprocess.run([_febio(), "-i", local.name, "-o", "febio.log", "-p", "febio.xplt", "-silent"],
                          cwd=out, env=env, capture_output=True, timeout=600)
    assert (done.returncode == 0) == ok, done.stdout[-2000:]
    return out / "febio.xplt"


@febio
@pytest.mark.parametrize("name", DECKS)
def test_xplt_matches_febio_run_now(name, tmp_path):
    assert_same_plot(_solve_plot(DATA / f"{name}.feb", tmp_path), _febio_plot(DATA / f"{name}.feb", tmp_path))


@febio
@pytest.mark.slow
@pytest.mark.parametrize("case", ["c02_sl", "c09_sl_spec25", "c08c_sl_ascl100"])
def test_xplt_matches_febio_reference_decks(case, tmp_path):
    """c08c overdrives SL: FEBio ends it in error termination (and so do we: the parity test): the plot
    files of the two failed runs must still agree (the states up to the last converged step)."""
    deck = dev_deck(case)
    ok = case != "c08c_sl_ascl100"
    assert_same_plot(_solve_plot(deck, tmp_path, ok=ok), _febio_plot(deck, tmp_path, ok=ok))


# ------------------------------------------------------------------ the default plot file (issue 27 item 5)
def _deck_in(folder: Path, text: str | None = None, name: str = "block_tet.feb") -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    deck = folder / name
    deck.write_text((DATA / "block_tet.feb").read_text() if text is None else text)
    return deck


def test_without_p_the_plot_is_the_decks_name_beside_the_deck_as_febio(tmp_path, monkeypatch, capsys):
    """febio4 -i ../d/block_tet.feb -silent (started in another folder) writes ../d/block_tet.xplt; so do we,
    the same file as FEBio's; -p names it (relative to the working folder); -noplot writes none."""
    deck = _deck_in(tmp_path / "d")
    (tmp_path / "work").mkdir()
    monkeypatch.chdir(tmp_path / "work")
    assert cli.main(["-i", "../d/block_tet.feb", "-silent"]) == 0
    assert sorted(p.name for p in deck.parent.iterdir()) == ["block_tet.feb", "block_tet.log", "block_tet.xplt"]
    assert not list((tmp_path / "work").iterdir())
    assert_same_plot(deck.with_suffix(".xplt"), DATA / "block_tet.febio.xplt")
    assert cli.main(["-i", "../d/block_tet.feb", "-p", "named.xplt", "-silent"]) == 0
    assert_same_plot(tmp_path / "work" / "named.xplt", DATA / "block_tet.febio.xplt")
    deck.with_suffix(".xplt").unlink()
    assert cli.main(["-i", "../d/block_tet.feb", "-noplot", "-silent"]) == 0
    assert not deck.with_suffix(".xplt").exists() and deck.with_suffix(".log").exists()
    capsys.readouterr()
    assert cli.main(["-i", "../d/block_tet.feb", "-noplot", "-p", "x.xplt"]) == 2
    assert "-noplot" in capsys.readouterr().err and not (tmp_path / "work" / "x.xplt").exists()


def test_the_decks_plotfile_name_and_plot_level_govern_the_default(tmp_path):
    text = (DATA / "block_tet.feb").read_text()
    named = _deck_in(tmp_path / "a", text.replace('<plotfile type="febio">',
                                                  '<plotfile type="febio" file="tongue.xplt">'))
    assert cli.main(["-i", str(named), "-silent"]) == 0
    assert (tmp_path / "a" / "tongue.xplt").exists() and not named.with_suffix(".xplt").exists()
    never = _deck_in(tmp_path / "b", text.replace("PLOT_MAJOR_ITRS", "PLOT_NEVER"))
    assert cli.main(["-i", str(never), "-silent"]) == 0
    assert sorted(p.name for p in never.parent.iterdir()) == ["block_tet.feb", "block_tet.log"]


def test_the_default_plot_leaves_out_what_it_cannot_write_with_a_note(tmp_path, capsys):
    """-p with an unsupported <var> is an input error (above); the default plot never stops a solve."""
    deck = _deck_in(tmp_path, (DATA / "block_tet.feb").read_text().replace(
        '<var type="relative volume"/>', '<var type="relative volume"/><var type="strain energy density"/>'))
    assert cli.main(["-i", str(deck), "-nosplash"]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert [e for e in err if "strain energy density" in e] == [
        "tonguepipe-solve: block_tet.xplt: left out plot variable(s) the .xplt writer does not support: "
        "strain energy density"]
    assert [v[1] for v in X.read_xplt(deck.with_suffix(".xplt")).variables] == [
        "displacement", "stress", "relative volume"]
    assert cli.main(["-i", str(deck), "-p", str(tmp_path / "x.xplt"), "-silent"]) == 1


def test_solve_in_process_writes_no_plot_unless_asked(tmp_path):
    """The pipeline's backends call solve() in-process: plot=None (the default) writes none; "auto" is the CLI's."""
    deck = _deck_in(tmp_path)
    res = solve(deck, log=tmp_path / "a.log")
    assert res.ok and res.plot is None and not list(tmp_path.glob("*.xplt"))
    res = solve(deck, log=tmp_path / "a.log", plot="auto")
    assert res.ok and res.plot == str(deck.with_suffix(".xplt")) and deck.with_suffix(".xplt").exists()


@pytest.mark.parametrize("plot", [False, True])
def test_bundled_subprocess_runs_write_a_plot_only_with_plot(tmp_path, plot):
    from tonguepipe.backends import get_backend

    deck = _deck_in(tmp_path, name="run.feb")
    sr = get_backend("bundled", mode="subprocess", plot=plot).run(deck, log=tmp_path / "run.log", timeout=300)
    assert sr.returncode == 0, sr.message
    assert (tmp_path / "run.xplt").exists() == plot


def test_strain_and_fibre_variables_carry_febios_names_and_meaning(tmp_path):
    """block_tet_strain: the fibre variables only for the fibred domain (as FEBio, compared above), unit
    fibres that start as the deck's, E = ½(C − I), and J² = det C; an isotropic hex domain has an empty block."""
    x = X.read_xplt(_solve_plot(DATA / "block_tet_strain.feb", tmp_path))
    assert [v[1] for v in x.variables] == ["displacement", "stress", "relative volume", "fiber vector",
                                           "Lagrange strain", "right Cauchy-Green", "fiber stretch",
                                           "infinitesimal strain"]
    (f0,) = x.state_data(0, "fiber vector")
    (f,) = x.state_data(-1, "fiber vector")
    assert f.shape == (48, 3) and len(x.state_data(-1, "Lagrange strain")) == 2
    i = np.arange(48)
    a0 = np.column_stack([np.cos(0.1 * i).round(6), np.sin(0.1 * i).round(6), np.full(48, 0.1)])  # as written
    np.testing.assert_allclose(f0, a0 / np.linalg.norm(a0, axis=1, keepdims=True), rtol=1e-6)
    np.testing.assert_allclose(np.linalg.norm(f, axis=1), 1.0, rtol=1e-6)
    assert np.abs(f - f0).max() > 1e-3          # the fibres turn with the deformation
    for E, C, J in zip(x.state_data(-1, "Lagrange strain"), x.state_data(-1, "right Cauchy-Green"),
                       x.state_data(-1, "relative volume"), strict=True):
        np.testing.assert_allclose(E, 0.5 * (C - [1, 1, 1, 0, 0, 0]), atol=1e-6)
        full = C[:, [0, 3, 5, 3, 1, 4, 5, 4, 2]].reshape(-1, 3, 3)
        np.testing.assert_allclose(np.linalg.det(full), J.ravel() ** 2, rtol=1e-5)
        assert np.abs(E).max() > 1e-3
    hexa = X.read_xplt(_solve_plot(DATA / "block_hex_strain.feb", tmp_path))
    assert hexa.state_data(-1, "fiber vector") == []


def test_green_strain_is_not_a_febio_variable(tmp_path):
    """FEBio 4.11 calls the Green-Lagrange strain "Lagrange strain"; "Green strain" is refused by both."""
    deck = _deck_in(tmp_path, (DATA / "block_tet.feb").read_text().replace(
        '<var type="relative volume"/>', '<var type="Green strain"/>'))
    res = solve(deck, plot=tmp_path / "g.xplt")
    assert res.status == "input error" and "'Green strain'" in res.message and "Lagrange strain" in res.message


@febio
@pytest.mark.slow
def test_tongue_deck_strain_and_fibre_variables_match_febio(tmp_path):
    """c02 (4 muscles with fibres, isotropic mucosa) asking for the tongue study's variables: FEBio's file
    and ours (written by default, without -p) agree chunk by chunk."""
    text = dev_deck("c02_sl").read_text().replace('<var type="relative volume"/>', '<var type="relative volume"/>' + "".join(
        f'<var type="{v}"/>' for v in ("fiber vector", "Lagrange strain", "right Cauchy-Green", "fiber stretch")))
    deck = _deck_in(tmp_path / "ours", text, "deck.feb")
    assert cli.main(["-i", str(deck), "-silent"]) == 0
    (tmp_path / "febio").mkdir()
    assert_same_plot(deck.with_suffix(".xplt"), _febio_plot(deck, tmp_path / "febio"))


def test_a_vtk_plotfile_deck_gets_no_default_plot_but_a_note(tmp_path, capsys):
    """<plotfile type="vtk">: febio4 writes legacy .vtk files; tonguepipe-solve writes none and says so."""
    deck = _deck_in(tmp_path, (DATA / "block_tet.feb").read_text().replace('<plotfile type="febio">',
                                                                          '<plotfile type="vtk">'))
    assert cli.main(["-i", str(deck), "-nosplash"]) == 0
    assert any("no plot file" in e and "-p run.vtu" in e for e in capsys.readouterr().err.splitlines())
    assert not list(tmp_path.glob("*.xplt")) and not list(tmp_path.glob("*.vtk"))
    assert cli.main(["-i", str(deck), "-p", str(tmp_path / "asked.xplt"), "-silent"]) == 0   # asked for: written
    assert (tmp_path / "asked.xplt").exists()
