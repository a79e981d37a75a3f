"""The numba kernels see a Mechanics only through its public kernel interface (issue 28, item 6).

`Mechanics.kernel_domain` makes a `KernelDomain` of the arrays the kernels need; `domain_ascl`,
`add_domain_numpy` and `add_surface_loads` are the other calls they make. No module of the solver reads a
private attribute or method of `Mechanics` or a domain's private setup dict: a coupling the import graph
cannot show, so it is checked here on the source."""

from __future__ import annotations

import ast
from pathlib import Path

import numpy as np
import pytest

from tonguepipe.solver.mechanics import ActiveSpec, Domain, KernelDomain, MaterialSpec, Mechanics

SOLVER = Path(__file__).resolve().parents[1] / "tonguepipe" / "solver"


def _private_names_of_mechanics() -> set[str]:
    """Private methods and attributes (``self._x = ...``) of class Mechanics, and Domain's ``_prep``."""
    tree = ast.parse((SOLVER / "mechanics.py").read_text())
    names = {"_prep"}
    for node in ast.walk(tree):
        if isinstance(node, ast.ClassDef) and node.name == "Mechanics":
            for item in ast.walk(node):
                if isinstance(item, ast.FunctionDef) and item.name.startswith("_") and not item.name.startswith("__"):
                    names.add(item.name)
                if (isinstance(item, ast.Attribute) and isinstance(item.value, ast.Name) and item.value.id == "self"
                        and item.attr.startswith("_") and not item.attr.startswith("__")):
                    names.add(item.attr)
    return names


def test_no_solver_module_reads_private_parts_of_a_mechanics():
    private = _private_names_of_mechanics()
    assert {"_prep", "_prepare", "_kernel_domains"} <= private     # the scan sees the class
    offenders = []
    for path in sorted(SOLVER.rglob("*.py")):
        if path.name == "mechanics.py":
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if (isinstance(node, ast.Attribute) and node.attr in private
                    and not (isinstance(node.value, ast.Name) and node.value.id == "self")):
                offenders.append(f"{path.relative_to(SOLVER)}:{node.lineno} .{node.attr}")
    assert not offenders, offenders


def _cube_mechanics(backend: str) -> Mechanics:
    """Two tets of an active trans-iso Mooney-Rivlin material, one node row fixed."""
    X = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]], float)
    conn = np.array([[0, 1, 2, 3], [1, 2, 3, 4]])
    mat = MaterialSpec(kind="trans-iso-mooney-rivlin", c1=0.03, c2=0.01, k=30.0, c3=1e-12, c4=0.0, c5=0.0,
                       lam_max=1.0, active=ActiveSpec(Tmax=0.35, ca0=4.35, camax=4.35, beta=4.75, l0=2.04,
                                                      refl=2.7))
    dom = Domain(name="m", conn=conn, elem_type="tet4", material=mat,
                 fibres=np.tile([1.0, 0.0, 0.0], (2, 1)))
    free = np.ones((5, 3), bool)
    free[:3] = False
    return Mechanics(X, [dom], free, ~free, backend=backend)


def test_kernel_domain_holds_the_arrays_and_the_kernels_agree_with_the_numpy_path():
    mech = _cube_mechanics("numba")
    kd = mech.kernel_domain(0)
    assert isinstance(kd, KernelDomain) and kd is mech.kernel_domain(0)    # made once, then kept
    assert not kd.numpy_path and kd.a0.shape == (2, 3) and kd.G.shape[0] == 2
    assert not kd.three_field          # tet4: FEBio's default is the displacement formulation
    with pytest.raises(AttributeError):
        kd.kind = 0                                                          # frozen
    u = np.zeros((5, 3))
    u[3:] = [[0.02, -0.01, 0.03], [-0.015, 0.02, 0.01]]
    ref = _cube_mechanics("numpy")
    for ascl in ([0.0], [0.7]):
        f, K, _ = mech.force_and_stiffness(u, ascl)
        f0, K0, _ = ref.force_and_stiffness(u, ascl)
        assert np.allclose(f, f0, rtol=1e-10, atol=1e-14)
        assert np.allclose(K.toarray(), K0.toarray(), rtol=1e-10, atol=1e-12)


def test_the_fast_path_material_is_the_registry_description():
    """MaterialSpec and ActiveSpec take every registry parameter of the fast-path classes, with the registry's
    default (the deck reader passes them by name), and every slot of the kernels' vector is a parameter or a
    derived value."""
    from dataclasses import fields

    from tonguepipe.solver.materials import layout, registry

    spec_defaults = {f.name: f.default for f in fields(MaterialSpec)}
    for kind, info in registry.kernel_laws().items():
        assert info.kernel.kind == kind and layout.KIND_CODES[kind] == info.kernel.code
        for name, param in info.params.items():
            if name != "density":
                assert spec_defaults.get(name, "missing") == param.default, (info.name, name)
        for name in info.kernel.slots:
            assert name in info.params or name in layout.DERIVED
    active_defaults = {f.name: f.default for f in fields(ActiveSpec)}
    for name in ("active_contraction", "uncoupled active_contraction"):
        for pname, param in registry.CLASSES[name].params.items():
            if pname != "ascl":
                assert active_defaults.get(pname, "missing") == param.default, (name, pname)
    assert sorted(layout.SLOTS.values()) == list(range(layout.SIZE))
