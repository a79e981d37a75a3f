"""The shared model of a (mesh, scheme): Mesh, MeshDomains, MeshData and Boundary, streamed to text.

One file per model, ``model.feb`` (FEBio spec 4.0), that every run deck pulls in with FEBio's section
include (``<Mesh from="REL/model.feb"/>`` …), plus the dissertation's fragments (App. A.2) which are
exactly the sections of that file: ``<base>_geometry.txt`` (Mesh and MeshDomains), ``_elementdata.txt``
(MeshData: fibres), ``_boundaries.txt`` (Boundary) and ``_aux.txt`` (diagnostics as XML comments).
:func:`model_sections` reads those four sections back out of a model.feb, for a standalone run deck that
carries them inline instead of pointing at the file.

Element ids are 1..n_el in domain order (each Elements part holds a contiguous id range, as in FEBio's
reference decks); ``element_order`` maps them back to the mesh's element indices. Node ids are the
mesh's order, 1..n_nodes. Materials are not here: a run deck defines one per domain name.

With a palate (``assign --palate``, :class:`~tonguepipe.layout.model.PalateMesh`), the Mesh also holds the
palate's fixed layer, nodes ``n_nodes+1..`` (Nodes ``palate_layer``, NodeSet ``palate``) and tet4 elements
``n_el+1..`` in a part and SolidDomain ``palate`` (material ``palate``, defined by the run deck), the contact surfaces ``dorsum`` (the tongue's
boundary faces facing the palate) and ``palate_surface`` (its tongue-facing side), and the SurfacePair
``tongue_palate`` (primary dorsum, secondary palate); the run deck holds the contact interface itself.

Boundary (load-curve ids are fixed so that the shared file does not depend on a run):
* ``fixed``: zero displacement of all three dofs; with a palate, ``palate`` (all its nodes) too.
* with the hyoid option, node sets ``hyoid`` and ``mandible`` each get three prescribed displacements
  (dof x, y, z, value 1, absolute) on load curves 1–3 (hyoid) and 4–6 (mandible); a run deck defines
  those curves (all zero unless it shifts the bones) and numbers its activation curves from 7.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tonguepipe.atomic import atomic_write_text
from tonguepipe.errors import DeckError
from tonguepipe.layout.model import FRAGMENT_ROLES, ModelFiles, PalateMesh

from .stream import element_block, face_block, fibre_block, id_list, node_block
from .templates import render, template

#: The sections a run deck takes from the shared model, in deck order.
MODEL_SECTIONS = ("Mesh", "MeshDomains", "MeshData", "Boundary")
XML_HEAD = '<?xml version="1.0" encoding="ISO-8859-1"?>\n'
#: Load-curve ids of the bone shifts, by (set, dof).
SHIFT_CURVES = {("hyoid", d): k + 1 for k, d in enumerate("xyz")} | {("mandible", d): k + 4 for k, d in enumerate("xyz")}
N_SHIFT_CURVES = 6
#: The names the palate's parts carry in model.feb (and a run deck's contact interface refers to).
PALATE_DOMAIN, DORSUM_SURFACE, PALATE_SURFACE, CONTACT_PAIR = "palate", "dorsum", "palate_surface", "tongue_palate"


@dataclass(frozen=True)
class Domain:
    """One Elements part / SolidDomain: a name (= material name), mesh element indices (m,), and unit
    fibres (m, 3) or None for a passive (mucosa) domain."""

    name: str
    elements: np.ndarray
    fibres: np.ndarray | None = None


@dataclass(frozen=True)
class SharedModel:
    """Everything model.feb holds. points (n_nodes, 3) mm; tets (n_el, 4) 0-based mesh order."""

    points: np.ndarray
    tets: np.ndarray
    domains: list[Domain]
    fixed: np.ndarray
    hyoid: np.ndarray | None = None
    mandible: np.ndarray | None = None
    comment: str = ""
    aux: list[str] = field(default_factory=list)
    palate: PalateMesh | None = None

    @property
    def element_order(self) -> np.ndarray:
        """(n_el,) mesh element index of FEBio element id k+1."""
        return np.concatenate([d.elements for d in self.domains]).astype(np.int64)


def _check(model: SharedModel) -> None:
    order = model.element_order
    n_el = len(model.tets)
    if len(order) != n_el or not np.array_equal(np.sort(order), np.arange(n_el)):
        raise DeckError("shared model: the domains must hold every element exactly once")
    for d in model.domains:
        if len(d.elements) == 0:
            raise DeckError(f"shared model: domain {d.name!r} is empty")
        if d.fibres is not None and d.fibres.shape != (len(d.elements), 3):
            raise DeckError(f"shared model: domain {d.name!r} needs one fibre per element")


def geometry_text(model: SharedModel) -> str:
    """The Mesh and MeshDomains sections (the _geometry fragment)."""
    out = ["\t<Mesh>\n", '\t\t<Nodes name="all">\n', node_block(model.points), "\t\t</Nodes>\n"]
    first = 1
    for d in model.domains:
        out += [f'\t\t<Elements type="tet4" name="{d.name}">\n', element_block(model.tets[d.elements], first), "\t\t</Elements>\n"]
        first += len(d.elements)
    pal = model.palate
    if pal is not None:
        n = len(model.points)
        out += [f'\t\t<Nodes name="{PALATE_DOMAIN}_layer">\n', node_block(pal.points, first_id=n + 1), "\t\t</Nodes>\n",
                f'\t\t<Elements type="tet4" name="{PALATE_DOMAIN}">\n', element_block(pal.tets + n, first), "\t\t</Elements>\n"]
    for name, ids in (("fixed", model.fixed), ("hyoid", model.hyoid), ("mandible", model.mandible)):
        if ids is not None and len(ids):
            out.append(f'\t\t<NodeSet name="{name}">{id_list(ids)}</NodeSet>\n')
    if pal is not None:
        n = len(model.points)
        out += [f'\t\t<NodeSet name="{PALATE_DOMAIN}">{id_list(np.arange(n, n + len(pal.points)))}</NodeSet>\n',
                f'\t\t<Surface name="{DORSUM_SURFACE}">\n', face_block(pal.dorsum), "\t\t</Surface>\n",
                f'\t\t<Surface name="{PALATE_SURFACE}">\n', face_block(pal.faces + n), "\t\t</Surface>\n",
                f'\t\t<SurfacePair name="{CONTACT_PAIR}">\n\t\t\t<primary>{DORSUM_SURFACE}</primary>\n'
                f'\t\t\t<secondary>{PALATE_SURFACE}</secondary>\n\t\t</SurfacePair>\n']
    out.append("\t</Mesh>\n\t<MeshDomains>\n")
    out += [f'\t\t<SolidDomain name="{d.name}" mat="{d.name}"/>\n' for d in model.domains]
    if pal is not None:
        out.append(f'\t\t<SolidDomain name="{PALATE_DOMAIN}" mat="{PALATE_DOMAIN}"/>\n')
    out.append("\t</MeshDomains>\n")
    return "".join(out)


def elementdata_text(model: SharedModel) -> str:
    """The MeshData section: one ``ElementData type="fiber"`` per fibred domain (the _elementdata fragment)."""
    out = ["\t<MeshData>\n"]
    for d in model.domains:
        if d.fibres is None:
            continue
        f = np.asarray(d.fibres, float)
        f = f / np.maximum(np.linalg.norm(f, axis=1, keepdims=True), 1e-300)
        out += [f'\t\t<ElementData type="fiber" elem_set="{d.name}">\n', fibre_block(f), "\t\t</ElementData>\n"]
    out.append("\t</MeshData>\n")
    return "".join(out)


def boundary_text(model: SharedModel) -> str:
    """The Boundary section (the _boundaries fragment)."""
    out = ["\t<Boundary>\n"]
    fixed = [("fix", "fixed")] if len(model.fixed) else []
    for name, node_set in fixed + ([("fix_palate", PALATE_DOMAIN)] if model.palate is not None else []):
        bc = template("bc_fixed.xml")
        bc.set("name", name)
        bc.set("node_set", node_set)
        out.append(render(bc, 2))
    for name, ids in (("hyoid", model.hyoid), ("mandible", model.mandible)):
        if ids is None or not len(ids):
            continue
        for dof in "xyz":
            bc = template("bc_prescribed.xml")
            bc.set("name", f"{name}_{dof}")
            bc.set("node_set", name)
            bc.find("dof").text = dof
            bc.find("value").set("lc", str(SHIFT_CURVES[(name, dof)]))
            out.append(render(bc, 2))
    out.append("\t</Boundary>\n")
    return "".join(out)


def aux_text(model: SharedModel) -> str:
    """Diagnostics as XML comments (the _aux fragment)."""
    lines = [line.replace("--", "- -") for line in model.aux]
    return "".join(f"<!-- {line} -->\n" for line in lines)


def write_shared_model(model: SharedModel, files: ModelFiles, base: str) -> dict[str, Path]:
    """Write the model folder's model.feb and its four ``<base>_*.txt`` fragments; returns their paths by role."""
    _check(model)
    geo, data, bnd, aux = geometry_text(model), elementdata_text(model), boundary_text(model), aux_text(model)
    comment = model.comment.replace("--", "- -")
    feb = "".join([XML_HEAD, '<febio_spec version="4.0">\n', f"\t<!-- {comment} -->\n", geo, data, bnd, "</febio_spec>\n"])
    paths = {"model": atomic_write_text(files.model_feb, feb)}
    for role, text in zip(FRAGMENT_ROLES, (geo, data, bnd, aux), strict=True):
        paths[role] = atomic_write_text(files.fragment(base, role), text)
    return paths


def model_sections(path: Path) -> dict[str, str]:
    """{section: its XML text, one tab in and ending in a newline} of MODEL_SECTIONS in the model file
    ``path``, as the file holds them (the numbers' text is kept, so a deck carrying them inline solves
    to the same numbers as one pointing at the file). DeckError, naming the file, when it cannot be read
    or lacks one of them."""
    from lxml import etree

    parser = etree.XMLParser(resolve_entities=False, no_network=True, huge_tree=True, remove_comments=True)
    try:
        root = etree.parse(str(path), parser).getroot()
    except OSError as exc:
        raise DeckError(f"{path}: cannot read the shared model ({exc})") from None
    except etree.XMLSyntaxError as exc:
        raise DeckError(f"{path}: the shared model is not valid XML ({exc})") from None
    out = {}
    for name in MODEL_SECTIONS:
        found = root.findall(name)
        if len(found) != 1:
            raise DeckError(f"{path}: the shared model has {len(found)} <{name}> sections, expected 1")
        el = found[0]
        if el.get("from") is not None:
            raise DeckError(f"{path}: <{name}> points on with from={el.get('from')!r}; a shared model holds its sections itself")
        out[name] = "\t" + etree.tostring(el, encoding="unicode", with_tail=False) + "\n"
    return out
