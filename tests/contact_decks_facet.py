"""Our own decks for ``sliding-facet-on-facet`` and ``sticky`` (tests/data/contact/ carries FEBio 4.11's
answers for them; ``tests/data/contact/make_reference.py`` rebuilds those): contact_decks.contact_deck's block
and rigid plate with the contact block replaced.

* ``facet_deck(elem, ...)``: the plate pushed into the block's bottom, which slides on it
  (``sliding-facet-on-facet``); with ``plate_primary`` the plate's top is the primary surface (its points
  beyond the block's edges exercise FEBio's special cases of the closest-point projection);
* ``tied_deck(elem)``: the block's bottom tied to the plate (``tied-node-on-facet``), pulled down;
* ``sticky_deck(elem)``: the plate pushed up until the block's bottom nodes stick to it, then pulled back
  down below the block's rest: the nodes hold on until the normal pull exceeds ``max_traction``.
"""

from __future__ import annotations

import re

import contact_decks

_CONTACT = re.compile(r"\t\t<contact name=\"press\".*?</contact>\n", re.S)


def _with_contact(text: str, block: str) -> str:
    out, n = _CONTACT.subn(block, text)
    assert n == 1
    return out


def facet_deck(elem: str = "hex8", *, laugon: str = "PENALTY", penalty: float = 1.0, auto_penalty: bool = True,
               two_pass: bool = False, knmult: float = 1.0, symmetric: bool = True, press: float = 0.2,
               tolerance: float = 0.05, plate_primary: bool = False) -> str:
    text = contact_decks.contact_deck(elem, symmetric=symmetric, press=press)
    block = f"""		<contact name="press" surface_pair="press" type="sliding-facet-on-facet">
			<laugon>{laugon}</laugon>
			<tolerance>{tolerance}</tolerance>
			<penalty>{penalty}</penalty>
			<auto_penalty>{int(auto_penalty)}</auto_penalty>
			<two_pass>{int(two_pass)}</two_pass>
			<search_tol>0.01</search_tol>
			<knmult>{knmult}</knmult>
		</contact>
"""
    text = _with_contact(text, block)
    if plate_primary:
        text = text.replace("<primary>block_bottom</primary>\n\t\t\t<secondary>plate_top</secondary>",
                            "<primary>plate_top</primary>\n\t\t\t<secondary>block_bottom</secondary>")
        text = text.replace('surface="block_bottom"', 'surface="plate_top"')
    return text


def sticky_deck(elem: str = "hex8", *, max_traction: float = 0.02, end: float = 0.2, laugon: str = "PENALTY") -> str:
    text = contact_decks.contact_deck(elem, symmetric=True, steps=20, press=0.1)
    block = f"""		<contact name="press" surface_pair="press" type="sticky">
			<laugon>{laugon}</laugon>
			<tolerance>0.2</tolerance>
			<penalty>5</penalty>
			<search_tolerance>0.0001</search_tolerance>
			<max_traction>{max_traction}</max_traction>
			<snap_tol>0.01</snap_tol>
		</contact>
"""
    text = _with_contact(text, block)
    # up to gap + 0.1 at t = 0.5, then down to ``end`` × that at t = 1 (0.2: 0.02 below the block's rest)
    text = text.replace("\t\t\t\t<pt>0,0</pt>\n\t\t\t\t<pt>1,1</pt>",
                        f"\t\t\t\t<pt>0,0</pt>\n\t\t\t\t<pt>0.5,1</pt>\n\t\t\t\t<pt>1,{end}</pt>")
    return text.replace('<var type="contact gap"/>', '<var type="contact gap"/>\n\t\t\t<var type="contact traction"/>')


def tied_deck(elem: str = "hex8", *, laugon: str = "PENALTY", gap: float = 0.0) -> str:
    """The block's bottom tied to the plate (``tied-node-on-facet``), which then pulls it down by 0.1."""
    text = contact_decks.contact_deck(elem, symmetric=True, gap=gap, press=-0.1 - gap)
    block = f"""		<contact name="press" surface_pair="press" type="tied-node-on-facet">
			<laugon>{laugon}</laugon>
			<tolerance>0.05</tolerance>
			<penalty>20</penalty>
			<search_tolerance>0.0001</search_tolerance>
		</contact>
"""
    text = _with_contact(text, block)
    return text.replace('<var type="contact gap"/>', '<var type="contact gap"/>\n\t\t\t<var type="contact traction"/>')


#: the cases tests/data/contact/ carries FEBio's answers for (name -> deck text)
CASES = {
    "f2f_hex": lambda: facet_deck("hex8"),
    "f2f_hex_nonsym": lambda: facet_deck("hex8", symmetric=False, knmult=0.0),
    "f2f_tet": lambda: facet_deck("tet4", press=0.1),
    "f2f_hex_auglag": lambda: facet_deck("hex8", laugon="AUGLAG", penalty=0.5, tolerance=0.05),
    "f2f_hex_two_pass": lambda: facet_deck("hex8", two_pass=True),
    "f2f_plate_primary": lambda: facet_deck("hex8", plate_primary=True, press=0.1),
    # the nodes stick and pull at the end (below max_traction); with a lower one they let go on the way
    "sticky_hex": lambda: sticky_deck("hex8"),
    "sticky_tet": lambda: sticky_deck("tet4"),
    "sticky_hex_release": lambda: sticky_deck("hex8", max_traction=0.0178),
    "sticky_tet_release": lambda: sticky_deck("tet4", max_traction=0.0178, laugon="AUGLAG"),
    # tied where the block touches the plate, and 0.02 above it (the gap vector is kept)
    "tied_nf_hex": lambda: tied_deck("hex8"),
    "tied_nf_tet_auglag": lambda: tied_deck("tet4", laugon="AUGLAG", gap=0.02),
}
