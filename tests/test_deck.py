"""Decks: the shared model and run decks validate, parse back to the same arrays, and are deterministic."""

from __future__ import annotations

import hashlib
import json

import numpy as np
import pytest
from _paths import DEV_CASES, dev_deck
from block_model import block_anatomy, box_mesh

from tonguepipe.assign import TISSUES, assign_properties, load_scheme
from tonguepipe.deck.model_dir import write_model_dir
from tonguepipe.deck.reader import read_deck
from tonguepipe.deck.run import DeckOptions, write_run_deck
from tonguepipe.deck.validate import check_deck, validate_deck
from tonguepipe.errors import DeckError, InputFileError
from tonguepipe.layout.model import ModelDir

CONTRACT_KEYS = {"scheme", "controls", "control_elements", "n_nodes", "n_el", "mesh_hash", "tip_node",
                 "surface_nodes_file", "fixed_nodes", "hyoid", "node_ids_1based"}


@pytest.fixture(scope="module")
def inputs():
    return block_anatomy(), box_mesh()


def _model(tmp_path_factory, inputs, scheme="symmetric", hyoid=False):
    anatomy, mesh = inputs
    a = assign_properties(anatomy, mesh, load_scheme(scheme), hyoid=hyoid)
    out = tmp_path_factory.mktemp(f"model_{scheme}_{hyoid}")
    info = write_model_dir(a, mesh, out / "model", base="box", mesh_hash_hex="0" * 64)
    return out, a, info


@pytest.fixture(scope="module")
def sym(tmp_path_factory, inputs):
    return _model(tmp_path_factory, inputs)


@pytest.fixture(scope="module")
def halle(tmp_path_factory, inputs):
    return _model(tmp_path_factory, inputs, "halle")


def test_model_json_has_the_contract_keys(sym, inputs):
    out, a, info = sym
    m = ModelDir.read(out / "model").info
    assert CONTRACT_KEYS <= set(m)
    assert m["controls"] == ["GG", "HG", "SG", "TV", "VR", "SL", "IL"]
    assert m["control_elements"] == a.control_counts()
    mesh = inputs[1]
    assert m["n_nodes"] == mesh.n_nodes and m["n_el"] == mesh.n_el
    assert mesh.points[m["tip_node"], 1] == mesh.points[:, 1].max()
    surf = np.loadtxt(out / "model" / m["surface_nodes_file"], dtype=np.int64)
    assert surf.min() >= 0 and surf.max() < mesh.n_nodes
    feb = (out / "model" / "model.feb").read_text()
    for frag in ("box_geometry.txt", "box_elementdata.txt", "box_boundaries.txt"):
        text = (out / "model" / frag).read_text()
        assert text and text in feb, frag  # the fragments are exactly the shared model's sections
    aux = (out / "model" / "box_aux.txt").read_text()
    assert "26-neighbour" in aux and "attachment gg_mandible" in aux


def test_shared_model_parses_back_to_the_same_arrays(sym, inputs):
    """The solver's reader (the project's one .feb reader) reads the shared model, through a run deck,
    back to the assignment's arrays; mesh.npz holds the same arrays."""
    out, a, info = sym
    mesh = inputs[1]
    d = read_deck(write_run_deck(out / "model", {}, out / "runs" / "readback"))
    order = np.loadtxt(out / "model" / "element_order.txt", dtype=np.int64)
    assert np.array_equal(np.sort(order), np.arange(mesh.n_el))
    assert np.array_equal(d.node_ids, np.arange(1, mesh.n_nodes + 1))
    assert np.allclose(d.X, mesh.points, rtol=1e-11, atol=1e-11)
    assert np.array_equal(np.concatenate([dom.conn for dom in d.domains]), mesh.tets[order])
    assert np.array_equal(d.elem_ids(), np.arange(1, mesh.n_el + 1))
    start = 0
    for dom in d.domains:
        rows = order[start:start + len(dom.conn)]
        start += len(dom.conn)
        if dom.name == "mucosa":
            assert np.all(a.tissue[rows] == TISSUES.index("mucosa"))
            assert dom.fibres is None
        else:
            assert np.all(a.control[rows] == info["controls"].index(dom.name))
            assert np.allclose(dom.fibres, a.fibre[rows], atol=1e-11)
    assert np.array_equal(d.nodesets["fixed"], a.nodes.fixed)
    assert {dom.name: dom.material for dom in d.domains} == {n: n for n in info["domains"]}
    m = ModelDir.read(out / "model").mesh()
    assert np.array_equal(m.tets, mesh.tets[order]) and np.array_equal(m.element_order, order)
    assert np.array_equal(m.points, mesh.points) and np.array_equal(m.fixed_nodes, a.nodes.fixed)
    assert [info["domains"][k] for k in m.domain[[0, -1]]] == [d.domains[0].name, d.domains[-1].name]
    assert np.allclose(m.fibres[: len(d.domains[0].conn)], d.domains[0].fibres)


def test_run_deck_is_valid_small_and_reads_the_model(sym):
    out, a, info = sym
    p = write_run_deck(out / "model", {"SL": 0.35, "GG": 0.175}, out / "runs" / "r1")
    assert check_deck(p) == []
    assert p.stat().st_size < 20_000
    text = p.read_text()
    assert all(f'<{s} from="../../model/model.feb"/>' in text for s in ("Mesh", "MeshDomains", "MeshData", "Boundary"))
    d = read_deck(p)
    c = d.steps[0].control
    assert c.time_steps == 10 and c.step_size == 0.01 and c.time_stepper is not None
    # One material per domain; each muscle's ascl on its own curve ramping 0 -> level/0.35 over [0, 0.1].
    for name in info["controls"]:
        m = d.materials[name]
        assert m.kind == "trans-iso-mooney-rivlin" and m.fibre_user and m.ascl == 1.0
        assert m.params["c3"] == 1e-12 and m.params["lam_max"] == 1 and m.active["Tmax"] == 0.35
        pts = d.load_curves[m.ascl_lc].points
        level = {"SL": 0.35, "GG": 0.175}.get(name, 0.0)
        assert np.allclose(pts, [[0, 0], [0.1, level / 0.35]])
    assert d.materials["mucosa"].kind == "mooney-rivlin"
    assert any(r.kind == "node" and r.data == "ux;uy;uz" for r in d.outputs)


def test_fixed_stepping_and_every_step_and_stresses(sym):
    out, _, _ = sym
    p = write_run_deck(out / "model", {"TV": 0.35}, out / "runs" / "fixed",
                       DeckOptions(stepping="fixed", record_every_step=True, stresses=True))
    d = read_deck(p)
    c = d.steps[0].control
    assert c.time_steps == 20 and c.step_size == 0.005 and c.time_stepper is None
    assert c.output_stride == 1
    assert any(r.kind == "element" and r.data.startswith("sx;sy;sz") for r in d.outputs)
    validate_deck(p)


def test_same_inputs_give_the_same_bytes(sym, tmp_path, inputs):
    out, a, _ = sym
    h = lambda p: hashlib.sha256(p.read_bytes()).hexdigest()  # noqa: E731
    p1 = write_run_deck(out / "model", {"SL": 0.35}, out / "runs" / "same")
    first = h(p1)
    p2 = write_run_deck(out / "model", {"SL": 0.35}, out / "runs" / "same")
    assert h(p2) == first
    again = write_model_dir(a, inputs[1], tmp_path / "model", base="box", mesh_hash_hex="0" * 64)
    assert h(tmp_path / "model" / "model.feb") == h(out / "model" / "model.feb")
    assert again["control_elements"] == json.loads((out / "model" / "model.json").read_text())["control_elements"]


def test_hyoid_shift_is_a_first_phase_before_activation(halle):
    out, a, info = halle
    p = write_run_deck(out / "model", {"SG": 0.35}, out / "runs" / "gh", DeckOptions(shift_mm=5.0))
    assert check_deck(p) == []
    d = read_deck(p)
    assert d.steps[0].control.time_steps == 20
    direction = np.array(info["shift_per_mm"]["hyoid"])
    for k, dof in enumerate("xyz"):
        bc = next(b for b in d.prescribed if b.name == f"hyoid_{dof}")
        assert bc.dof == k and np.array_equal(bc.nodes, d.nodesets["hyoid"])
        assert np.allclose(d.load_curves[bc.lc].points, [[0, 0], [0.1, 5.0 * direction[k]]], atol=1e-11)
    sg = d.load_curves[d.materials["SG"].ascl_lc].points
    assert np.allclose(sg, [[0, 0], [0.1, 0], [0.2, 1.0]])
    assert np.array_equal(d.nodesets["hyoid"], a.nodes.hyoid)
    # Without a shift the hyoid curves are zero (nodes held) and activation is a single phase.
    d0 = read_deck(write_run_deck(out / "model", {"SG": 0.35}, out / "runs" / "noshift"))
    assert d0.steps[0].control.time_steps == 10
    assert all(np.all(d0.load_curves[lc].points[:, 1] == 0) for lc in range(1, 7))


def test_unknown_control_and_bad_level_are_errors(sym, halle):
    out, _, _ = sym
    with pytest.raises(DeckError, match="unknown control.*XX"):
        write_run_deck(out / "model", {"XX": 0.35}, out / "runs" / "bad")
    with pytest.raises(DeckError, match=">= 0"):
        write_run_deck(out / "model", {"SL": -1}, out / "runs" / "bad")
    with pytest.raises(DeckError, match="--hyoid"):
        write_run_deck(out / "model", {"SL": 0.1}, out / "runs" / "bad", DeckOptions(shift_mm=5))
    with pytest.raises(DeckError, match="stepping"):
        write_run_deck(out / "model", {"SL": 0.1}, out / "runs" / "bad", DeckOptions(stepping="slow"))


def test_validator_catches_broken_decks(sym, tmp_path):
    out, _, _ = sym
    good = write_run_deck(out / "model", {"SL": 0.35}, out / "runs" / "tobreak").read_text()
    cases = {
        "missing curve": good.replace('<ascl lc="7">', '<ascl lc="99">'),
        "unknown material": good.replace('name="SL" type="trans', 'name="SLX" type="trans'),
        "missing section": good.replace('\t<LoadData>', '\t<LoadDataX>').replace('</LoadData>', '</LoadDataX>'),
    }
    for what, text in cases.items():
        p = out / "runs" / "tobreak" / f"{what.replace(' ', '_')}.feb"
        p.write_text(text)
        assert check_deck(p), what
        with pytest.raises(DeckError):
            validate_deck(p)
    model = (out / "model" / "model.feb").read_text()
    broken = tmp_path / "m.feb"
    broken.write_text(model.replace('elem_set="SL"', 'elem_set="NOPE"', 1))
    deck = tmp_path / "run.feb"
    deck.write_text(good.replace("../../model/model.feb", "m.feb"))
    assert any("NOPE" in p for p in check_deck(deck))


def test_model_dir_rejects_a_bad_model_json(sym, tmp_path):
    out, _, _ = sym
    with pytest.raises(InputFileError, match="no model.json"):
        ModelDir.read(tmp_path)
    (tmp_path / "model.json").write_text(json.dumps({"scheme": "x"}))
    with pytest.raises(InputFileError, match="missing key"):
        ModelDir.read(tmp_path)


def test_validator_accepts_febios_own_reference_decks_and_flags_c3_zero():
    # spec 2.5 (c09) is not a deck of ours; the 45k-node deck has its own (slow) test
    cases = [c for c in DEV_CASES if c not in ("c09_sl_spec25", "c02_sl_large")]
    assert len(cases) == 15
    for case in cases:
        problems = check_deck(dev_deck(case))
        if case == "c10_sl_c3zero":
            assert any("c3 = 0" in q for q in problems)
        else:
            assert problems == [], (case, problems)


@pytest.mark.slow
def test_validator_accepts_the_large_reference_deck():
    assert check_deck(dev_deck("c02_sl_large")) == []


def test_muscle_law_muscle_writes_febios_muscle_material_with_the_activation_on_the_controls_curve(sym, tmp_path,
                                                                                                  inputs):
    """A scheme's muscle_law = "muscle": every control's material is FEBio's muscle material, its activation on
    the control's curve (0 -> level/0.35) and smax the full activation; the mucosa and the rest are unchanged."""
    from dataclasses import replace

    from tonguepipe.solver.feb import read_feb

    anatomy, mesh = inputs
    a = assign_properties(anatomy, mesh, replace(load_scheme("symmetric"), muscle_law="muscle"))
    info = write_model_dir(a, mesh, tmp_path / "model", base="box", mesh_hash_hex="0" * 64)
    assert info["muscle_law"] == "muscle" and ModelDir.read(tmp_path / "model").muscle_law == "muscle"
    assert ModelDir.read(sym[0] / "model").muscle_law == "trans-iso-mr"
    p = write_run_deck(tmp_path / "model", {"SL": 0.35, "GG": 0.175}, tmp_path / "run")
    assert check_deck(p) == []
    text = p.read_text()
    old = write_run_deck(sym[0] / "model", {"SL": 0.35, "GG": 0.175}, tmp_path / "run_tmr").read_text()
    assert text.count('type="muscle material"') == len(info["controls"]) and "active_contraction" not in text
    assert text.split("<LoadData>")[1] == old.split("<LoadData>")[1]      # the same curves
    model = read_feb(p)
    for name in info["controls"]:
        node = model.materials[name].tree
        assert node.type == "muscle material" and node.props["fiber"][0].type == "user"
        assert node.params["smax"][0] == 0.35 and node.params["activation"][0] == 1.0
        lc = node.params["activation"][1]
        level = {"SL": 0.35, "GG": 0.175}.get(name, 0.0)
        assert np.allclose(model.load_curves[lc].points, [[0, 0], [0.1, level / 0.35]])
    assert model.materials["mucosa"].kind == "mooney-rivlin"


def test_an_unknown_muscle_law_is_an_error(tmp_path):
    from tonguepipe.assign.schemes import parse_scheme
    from tonguepipe.deck.run import muscle_material
    from tonguepipe.errors import AssignError

    with pytest.raises(AssignError, match="muscle_law must be one of trans-iso-mr, muscle, not 'blemker'"):
        parse_scheme({"name": "s", "muscle_law": "blemker", "control": [{"name": "A", "muscles": ["GG"]}]})
    assert parse_scheme({"name": "s", "muscle_law": "muscle",
                         "control": [{"name": "A", "muscles": ["GG"]}]}).muscle_law == "muscle"
    with pytest.raises(DeckError, match="unknown muscle law"):
        muscle_material("blemker", "SL", 1)
