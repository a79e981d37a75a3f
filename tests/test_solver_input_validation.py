"""Input validation of .feb decks (solver/check.py, the reader's checks) and a bounded fuzz test of the reader:
a malformed or inadmissible deck is one FebInputError naming file and line, never a traceback or a run."""

from __future__ import annotations

import random
import re

import pytest
from _fixtures import cube_deck, write

from tonguepipe.solver.api import solve
from tonguepipe.solver.check import check_deck
from tonguepipe.solver.fe_model import FebInputError
from tonguepipe.solver.feb import read_feb


@pytest.mark.parametrize("mutate, needle", [
    (lambda s: s.replace('<node id="1">', '<node id="1e23">', 1), "node id must be an integer, got '1e23'"),
    (lambda s: s.replace('<node id="1">', '<node id="2147483648">', 1), "out of range"),
    (lambda s: s.replace('<node id="1">', '<node id="-3">', 1), "out of range"),
    (lambda s: s.replace('<elem id="1">', '<elem id="99999999999">', 1), "element id"),
    (lambda s: re.sub(r'(<elem id="1">)\d+', r"\g<1>4294967297", s, count=1), "node id"),
    (lambda s: s.replace("<NodeSet name=\"base\">", "<NodeSet name=\"base\">5000000000,", 1), "bad id list"),
    (lambda s: re.sub(r'(<node id="2">)[^,]+', r"\g<1>nan", s, count=1), "finite"),
    (lambda s: re.sub(r'(<node id="2">)[^,]+', r"\g<1>1e999", s, count=1), "finite"),
    (lambda s: s.replace("<c1>1</c1>", "<c1>nan</c1>"), "finite number"),
    (lambda s: s.replace("<c1>1</c1>", "<c1>inf</c1>"), "finite number"),
    (lambda s: s.replace("<c1>1</c1><c2>0.5</c2>", "<c1>-1</c1><c2>0</c2>"), "c1 + c2 must be > 0"),
    (lambda s: s.replace("<k>50</k>", "<k>-5</k>"), "k must be >= 0"),
    (lambda s: s.replace("<k>50</k>", "<k>0</k>"), "bulk modulus k must be > 0"),
    (lambda s: s.replace('type="Mooney-Rivlin"><c1>1</c1><c2>0.5</c2><k>50</k>',
                         'type="neo-Hookean"><E>1</E><v>0.5</v>'), "v must be >= -1 and < 0.5"),
    (lambda s: s.replace('type="Mooney-Rivlin"><c1>1</c1><c2>0.5</c2><k>50</k>',
                         'type="neo-Hookean"><E>-1</E><v>0.3</v>'), "E must be > 0"),
    (lambda s: s.replace('lc="1"', 'lc="1e40"'), "lc must be an integer"),
    (lambda s: s.replace("<pt>1,1</pt>", "<pt>1,nan</pt>", 1), "finite"),
])
def test_inadmissible_decks_are_input_errors(tmp_path, mutate, needle):
    p = write(tmp_path, mutate(cube_deck()))
    with pytest.raises(FebInputError) as exc:
        check_deck(p)
    assert needle in str(exc.value), str(exc.value)
    r = solve(p, log=tmp_path / "x.log")       # and the solver refuses it the same way
    assert r.status == "input error" and needle in r.message


def test_a_valid_deck_checks(tmp_path):
    model = check_deck(write(tmp_path, cube_deck()))
    assert model.n_nodes > 0 and model.materials["m"].kind == "mooney-rivlin"


def test_include_cycles_are_named(tmp_path):
    a = tmp_path / "a.feb"
    b = tmp_path / "b.feb"
    a.write_text('<?xml version="1.0"?><febio_spec version="4.0"><Include>b.feb</Include></febio_spec>')
    b.write_text('<?xml version="1.0"?><febio_spec version="4.0"><Include>a.feb</Include></febio_spec>')
    with pytest.raises(FebInputError, match=r"Include cycle: a\.feb -> b\.feb -> a\.feb"):
        read_feb(a)
    c = tmp_path / "c.feb"
    c.write_text('<?xml version="1.0"?><febio_spec version="4.0"><Mesh from="d.feb"/></febio_spec>')
    (tmp_path / "d.feb").write_text('<?xml version="1.0"?><febio_spec version="4.0"><Mesh from="c.feb"/></febio_spec>')
    with pytest.raises(FebInputError, match=r"from= cycle: c\.feb -> d\.feb -> c\.feb"):
        read_feb(c)


def test_nested_include_is_read(tmp_path):
    """An included deck may include another (FEBio does so); the sections arrive in order."""
    full = cube_deck()
    head, rest = full.split("<Material>", 1)
    mat, after = rest.split("</Material>", 1)
    (tmp_path / "mat.feb").write_text(f'<?xml version="1.0"?><febio_spec version="4.0"><Material>{mat}</Material>'
                                      "</febio_spec>")
    (tmp_path / "mid.feb").write_text('<?xml version="1.0"?><febio_spec version="4.0"><Include>mat.feb</Include>'
                                      "</febio_spec>")
    p = write(tmp_path, head + "<Include>mid.feb</Include>" + after)
    assert read_feb(p).materials["m"].params["c1"] == 1.0


def test_entities_are_not_expanded(tmp_path):
    """A deck is data: an external entity is never resolved (no file read, no network)."""
    secret = tmp_path / "secret.txt"
    secret.write_text("0.123456789")
    deck = cube_deck().replace('<?xml version="1.0"?>',
                               f'<?xml version="1.0"?><!DOCTYPE febio_spec [<!ENTITY x SYSTEM "file://{secret}">]>')
    deck = deck.replace("<c1>1</c1>", "<c1>&x;</c1>")
    with pytest.raises(FebInputError) as exc:
        read_feb(write(tmp_path, deck))
    assert "0.123456789" not in str(exc.value)


# --------------------------------------------------------------------------- bounded fuzz test of the reader
NUMBERS = ["nan", "-inf", "1e400", "-1", "0", "1e23", "2147483648", "abc", "", "1,2", "0x10", " 7 "]


def _mutations(text: str, rng: random.Random):
    """Truncation, tag swaps, number corruption, attribute and element deletion."""
    kind = rng.choice(["truncate", "swap", "number", "attr", "delete"])
    tags = sorted(set(re.findall(r"<([A-Za-z_]+)[ >/]", text)))
    nums = list(re.finditer(r"-?\d+(\.\d+)?(e-?\d+)?", text))
    attrs = list(re.finditer(r' [a-z_]+="[^"]*"', text))
    elems = list(re.finditer(r"<([a-z_]+)[^>]*>[^<]*</\1>", text))
    if kind == "swap" and len(tags) >= 2:
        a, b = rng.sample(tags, 2)
        return re.sub(rf"\b{a}\b", "\0", text).replace(f"<{b}", f"<{a}").replace("\0", b)
    if kind == "number" and nums:
        m = rng.choice(nums)
        return text[: m.start()] + rng.choice(NUMBERS) + text[m.end():]
    if kind == "attr" and attrs:
        m = rng.choice(attrs)
        return text[: m.start()] + text[m.end():]
    if kind == "delete" and elems:
        m = rng.choice(elems)
        return text[: m.start()] + text[m.end():]
    return text[: rng.randrange(max(len(text), 1))]


def test_fuzzed_decks_raise_only_input_errors(tmp_path):
    """400 random mutations of four reference decks (MR/TIMR, spec 4.0/2.5): reading and checking either
    succeed or raise FebInputError, never anything else."""
    rng = random.Random(20261214)
    bases = [cube_deck(), cube_deck(material="timr"), cube_deck(spec="2.5"), cube_deck(spec="2.5", material="timr")]
    p = tmp_path / "fuzz.feb"
    outcomes = {"ok": 0, "input error": 0}
    for i in range(400):
        text = bases[i % len(bases)]
        for _ in range(rng.choice([1, 1, 2, 3])):
            text = _mutations(text, rng)
        p.write_text(text)
        try:
            check_deck(p)
            outcomes["ok"] += 1
        except FebInputError as exc:
            assert str(exc).strip() and "\n" not in str(exc).strip(), f"not one line: {exc!r}"
            outcomes["input error"] += 1
    assert outcomes["input error"] > 100 and outcomes["ok"] > 10, outcomes


def _prestrain_deck(map_name="lam", n_rows=None):
    """The cube with a prestrain elastic material whose in-situ stretch is mapped from ElementData."""
    s = cube_deck()
    n_el = s.count("<elem id=")
    rows = "".join(f'<e lid="{i + 1}">1.02</e>' for i in range(n_el if n_rows is None else n_rows))
    mat = ('type="prestrain elastic"><elastic type="coupled trans-iso Mooney-Rivlin"><c1>1</c1><c2>0.5</c2>'
           '<c3>0.5</c3><c4>5</c4><c5>20</c5><lam_max>1.1</lam_max><k>50</k><fiber type="vector">'
           '<vector>0,0,1</vector></fiber></elastic><prestrain type="in-situ stretch">'
           f'<stretch type="map">{map_name}</stretch></prestrain>')
    s = s.replace('type="Mooney-Rivlin"><c1>1</c1><c2>0.5</c2><k>50</k>', mat)
    return s.replace("<Boundary>", f'<MeshData><ElementData name="lam" elem_set="cube">{rows}</ElementData>'
                                   f"</MeshData><Boundary>")


def test_mapped_parameters_need_their_element_data(tmp_path):
    model = check_deck(write(tmp_path, _prestrain_deck()))
    assert model.domains[0].maps["lam"].shape == (len(model.domains[0].conn),)
    with pytest.raises(FebInputError, match="no ElementData 'lamb' on domain 'cube'"):
        check_deck(write(tmp_path, _prestrain_deck(map_name="lamb")))
    with pytest.raises(FebInputError, match="ElementData 'lam' does not cover every element"):
        check_deck(write(tmp_path, _prestrain_deck(n_rows=3)))
    r = solve(write(tmp_path, _prestrain_deck()), log=tmp_path / "x.log")
    assert r.ok, r.message
