"""FEBio's material classes that the solver reads: type name, category, parameters (defaults and FEBio's
admissible ranges, from the classes' ADD_PARAMETER lines) and properties (nested materials, fibre and axes
valuators, ...), and where the law is implemented (imported only when a model is built).

This is data, like FEBio's class registry: the deck reader (``feb/material.py``) reads any registered class
generically and checks every parameter against its range; ``build.build_law`` instantiates the law.
Categories: ``elastic`` (coupled solid), ``uncoupled`` (FEUncoupledMaterial: deviatoric part; the top level
adds U(J) with its k), ``vec3`` (fibre valuators), ``mat3`` (mat_axis valuators), ``active`` (active
contraction of trans iso Mooney-Rivlin), ``rigid`` (FEBio's rigid body material).

The classes the numba fast path also runs carry a :class:`Kernel`: their kind name there, law code and the
slots of the parameter vector they fill. ``layout.py`` (the vector), ``feb/material.py`` (which materials
take the fast path) and ``response.py`` (its numpy reference) read these, so the fast path's table of a law
is this one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field


@dataclass(frozen=True)
class Param:
    """A parameter: kind, FEBio's default and admissible range (open/closed bounds, or ``ne`` a value)."""

    default: object = 0.0
    kind: str = "float"          # float | int | bool | enum | vec2 | vec3 | mat3 | mat3ds | ints | str | points
    gt: float | None = None
    ge: float | None = None
    lt: float | None = None
    le: float | None = None
    ne: float | None = None
    enums: tuple = ()
    curve: bool = True           # may carry a load curve (FEBio: volatile parameters)
    mapped: bool = False         # may be given as type="map" (named ElementData; FEParamDouble/FEParamMat3d)

    def check(self, v) -> str | None:
        """None if v is admissible, else FEBio's range in words (e.g. ">= -1 and < 0.5")."""
        if self.kind != "float" and self.kind != "int":
            return None
        bounds = [f"{op} {b:g}" for op, b in ((">", self.gt), (">=", self.ge), ("<", self.lt), ("<=", self.le))
                  if b is not None]
        if self.ne is not None:
            bounds.append(f"!= {self.ne:g}")
        ok = (math.isfinite(v) and (self.gt is None or v > self.gt) and (self.ge is None or v >= self.ge)
              and (self.lt is None or v < self.lt) and (self.le is None or v <= self.le)
              and (self.ne is None or v != self.ne))
        if ok:
            return None
        return " and ".join(bounds) if bounds and math.isfinite(v) else "a finite number"


@dataclass(frozen=True)
class Prop:
    """A property: the categories of the classes it takes, whether required, whether it repeats."""

    categories: tuple
    required: bool = True
    many: bool = False
    default_type: str | None = None   # the class when the tag has no type attribute


@dataclass(frozen=True)
class Kernel:
    """A class the numba fast path runs: its kind there (``mechanics.MaterialSpec.kind``), its law code in
    the point dispatcher (``materials/point.py``; None for a property of a law, e.g. active contraction) and
    the slots of the parameter vector it fills (``materials/layout.py``), in order: each a parameter of the
    class or a value derived from them (``layout.DERIVED``)."""

    kind: str
    code: int | None
    slots: tuple[str, ...]


@dataclass(frozen=True)
class ClassInfo:
    name: str
    category: str
    impl: str                          # "module:Class" inside tonguepipe.solver.materials
    params: dict = field(default_factory=dict)
    props: dict = field(default_factory=dict)
    kernel: Kernel | None = None       # the numba fast path's view (None: numpy laws only)


PRESSURE_MODELS = ("default", "NIKE3D", "Abaqus", "Abaqus (GOH)")

DENSITY = {"density": Param(1.0, curve=False)}
UNCOUPLED = {**DENSITY, "k": Param(0.0, ge=0.0), "pressure_model": Param("default", kind="enum",
                                                                         enums=PRESSURE_MODELS, curve=False)}
MAT_AXIS = {"mat_axis": Prop(("mat3",), required=False)}
FIBER = {"fiber": Prop(("vec3",), default_type="vector")}

#: name -> class, the first registration of a name (FEBio registers some names in two categories: the
#: ``fiber-*`` laws as an elastic material and as the fibre of a continuous fibre distribution, ``spherical`` as a
#: vec3 valuator and a fibre density); (category, name) -> class holds them all (``info(name, category)``)
CLASSES: dict[str, ClassInfo] = {}
BY_CATEGORY: dict[tuple[str, str], ClassInfo] = {}


def _register(name, category, impl, params=None, props=None, kernel=None):
    ci = ClassInfo(name, category, impl, dict(params or {}), dict(props or {}), kernel)
    if (category, name) in BY_CATEGORY:
        raise ValueError(f"{category} {name!r} registered twice")
    BY_CATEGORY[(category, name)] = ci
    CLASSES.setdefault(name, ci)


# --- valuators (FECore/FECore.cpp) -----------------------------------------------------------------
_register("vector", "vec3", "valuators:Vec3", {"vector": Param((1.0, 0.0, 0.0), kind="vec3", curve=False)})
_register("local", "vec3", "valuators:Vec3", {"local": Param((0, 0), kind="ints", curve=False)})
_register("angles", "vec3", "valuators:Vec3", {"theta": Param(0.0), "phi": Param(90.0)})
_register("spherical", "vec3", "valuators:Vec3", {"center": Param((0.0, 0.0, 0.0), kind="vec3", curve=False),
                                                   "vector": Param((1.0, 0.0, 0.0), kind="vec3", curve=False)})
_V0, _VX, _VZ = (Param(v, kind="vec3", curve=False) for v in ((0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 0.0, 1.0)))
_register("cylindrical", "vec3", "valuators:Vec3", {"center": _V0, "axis": _VZ, "vector": _VX})
_register("user", "vec3", "valuators:Vec3")
_register("map", "vec3", "valuators:Vec3", {"map": Param("", kind="str", curve=False)})
MAT3 = {
    "vector": {"a": Param((1.0, 0.0, 0.0), kind="vec3", curve=False),
               "d": Param((0.0, 1.0, 0.0), kind="vec3", curve=False)},
    "angles": {"theta": Param(0.0), "phi": Param(90.0)},
    "local": {"local": Param((0, 0, 0), kind="ints", curve=False)},
    # issue 30d: FECore/FEMat3dValuator.cpp's const, map, spherical, cylindrical and polar maps
    "const": {"const": Param((0.0,) * 9, kind="mat3", curve=False)},
    "map": {"map": Param("", kind="str", curve=False)},
    "spherical": {"center": _V0, "vector": _VX},
    "cylindrical": {"center": _V0, "axis": _VZ, "vector": _VX},
    "polar": {"center": _V0, "axis": _VZ, "vector1": _VX, "vector2": _VX, "radius1": Param(0.0, curve=False),
              "radius2": Param(1.0, curve=False)},
}

# --- rigid bodies: the nodes move with the body (solver/rigid.py); the elements carry no stress --------
_register("rigid body", "rigid", "rigid:RigidBody",
          {**DENSITY, "E": Param(1.0, ge=0.0), "v": Param(0.0, ge=-1.0, lt=0.5),
           "center_of_mass": Param((0.0, 0.0, 0.0), kind="vec3", curve=False)})

# --- the tongue model's laws (also the numba fast path: law codes 0, 1, 2 and the active contraction) -----
_MR_SLOTS = ("c1", "c2", "k", "pressure_model")
_register("neo-Hookean", "elastic", "neo_hookean:NeoHookean",
          {**DENSITY, "E": Param(0.0, gt=0.0), "v": Param(0.0, ge=-1.0, lt=0.5)},
          kernel=Kernel("neo-hookean", 2, ("mu", "lambda")))
_register("natural neo-Hookean", "elastic", "natural_neo_hookean:NaturalNeoHookean",
          {**DENSITY, "E": Param(0.0, ge=0.0), "v": Param(0.0, ge=-1.0, lt=0.5)})
_register("Mooney-Rivlin", "uncoupled", "mooney_rivlin:MooneyRivlin",
          {**UNCOUPLED, "c1": Param(0.0), "c2": Param(0.0)}, kernel=Kernel("mooney-rivlin", 0, _MR_SLOTS))
_register("trans iso Mooney-Rivlin", "uncoupled", "trans_iso:TransIsoMooneyRivlin",
          {**UNCOUPLED, "c1": Param(0.0), "c2": Param(0.0), "c3": Param(0.0), "c4": Param(0.0),
           "c5": Param(0.0), "lam_max": Param(1.0)},
          {**FIBER, "active_contraction": Prop(("active",), required=False,
                                                default_type="active_contraction")},
          kernel=Kernel("trans-iso-mooney-rivlin", 1, _MR_SLOTS + ("c3", "c4", "c5", "lam_max")))
_register("trans iso Veronda-Westmann", "uncoupled", "trans_iso:TransIsoVerondaWestmann",
          {**UNCOUPLED, "c1": Param(0.0), "c2": Param(0.0), "c3": Param(0.0), "c4": Param(0.0),
           "c5": Param(0.0), "lam_max": Param(1.0)},
          {**FIBER, "active_contraction": Prop(("active",), required=False,
                                                default_type="active_contraction")})
_register("2D trans iso Mooney-Rivlin", "uncoupled", "trans_iso_2d:TransIso2DMooneyRivlin",
          {**UNCOUPLED, "c1": Param(0.0, gt=0.0), "c2": Param(0.0), "w": Param((1.0, 1.0), kind="vec2", curve=False),
           "c3": Param(0.0), "c4": Param(0.0), "c5": Param(0.0), "lam_max": Param(1.0, ge=1.0),
           "a": Param((1.0, 1.0), kind="vec2", curve=False), "active_contraction": Param(0.0)}, FIBER)
_ACTIVE = {"ascl": Param(0.0), "Tmax": Param(1.0), "ca0": Param(1.0), "camax": Param(0.0), "beta": Param(0.0),
           "l0": Param(0.0), "refl": Param(0.0)}
# the fast path's active contraction: the coupled class, or the uncoupled one ("uncoupled" = 1), in one set of slots
_ACTIVE_SLOTS = ("has_active", "Tmax", "ca0", "camax", "beta", "l0", "refl", "uncoupled", "consistent_tangent")
_register("active_contraction", "active", "active:ActiveContraction", _ACTIVE,
          kernel=Kernel("active_contraction", None, _ACTIVE_SLOTS))
_register("uncoupled active_contraction", "active", "active:ActiveContraction", _ACTIVE,
          kernel=Kernel("active_contraction", None, _ACTIVE_SLOTS))

# --- hyperelastic families ----------------------------------------------------------------------
_OGDEN = {**{f"c{i}": Param(0.0) for i in range(1, 7)}, **{f"m{i}": Param(1.0, ne=0.0) for i in range(1, 7)}}
_register("Ogden", "uncoupled", "ogden:Ogden", {**UNCOUPLED, **_OGDEN})
_register("Ogden unconstrained", "elastic", "ogden:OgdenUnconstrained", {**DENSITY, **_OGDEN, "cp": Param(0.0)})

_register("Veronda-Westmann", "uncoupled", "veronda_westmann:VerondaWestmann",
          {**UNCOUPLED, "c1": Param(0.0, gt=0.0), "c2": Param(0.0, gt=0.0)})
_register("Arruda-Boyce", "uncoupled", "arruda_boyce:ArrudaBoyce",
          {**UNCOUPLED, "mu": Param(0.0, gt=0.0), "N": Param(1.0, gt=0.0)})
_register("Holmes-Mow", "elastic", "holmes_mow:HolmesMow",
          {**DENSITY, "E": Param(0.0, gt=0.0), "v": Param(0.0, ge=-1.0, lt=0.5), "beta": Param(0.0, ge=0.0)})
_register("uncoupled Holmes-Mow", "uncoupled", "holmes_mow:HolmesMowUncoupled",
          {**UNCOUPLED, "mu": Param(0.0, gt=0.0), "beta": Param(0.0, ge=0.0)})
_register("Yeoh", "uncoupled", "yeoh:Yeoh", {**UNCOUPLED, **{f"c{i}": Param(0.0) for i in range(1, 7)}})
_ORTHO = {"E1": Param(0.0, gt=0.0), "E2": Param(0.0, gt=0.0), "E3": Param(0.0, gt=0.0),
          "G12": Param(0.0, ge=0.0), "G23": Param(0.0, ge=0.0), "G31": Param(0.0, ge=0.0),
          "v12": Param(0.0), "v23": Param(0.0), "v31": Param(0.0)}
_register("orthotropic elastic", "elastic", "orthotropic:OrthoElastic", {**DENSITY, **_ORTHO}, MAT_AXIS)
_register("Fung orthotropic", "uncoupled", "orthotropic:FungOrthotropic",
          {**UNCOUPLED, **_ORTHO, "c": Param(0.0, gt=0.0, curve=False)}, MAT_AXIS)
_register("Fung-ortho-compressible", "elastic", "orthotropic:FungOrthoCompressible",
          {**DENSITY, **_ORTHO, "G12": Param(0.0), "G23": Param(0.0), "G31": Param(0.0),
           "c": Param(0.0, gt=0.0, curve=False), "k": Param(0.0, gt=0.0, curve=False)}, MAT_AXIS)


_ISO = {**DENSITY, "E": Param(0.0, gt=0.0), "v": Param(0.0, ge=-1.0, lt=0.5)}
_register("isotropic elastic", "elastic", "isotropic_elastic:IsotropicElastic", _ISO)
_register("isotropic Hencky", "elastic", "isotropic_elastic:IsotropicHencky", _ISO)
_register("coupled trans-iso Mooney-Rivlin", "elastic", "coupled_trans_iso:CoupledTransIsoMooneyRivlin",
          {**DENSITY, "c1": Param(0.0, gt=0.0), "c2": Param(0.0), "c3": Param(0.0), "c4": Param(0.0),
           "c5": Param(0.0), "lam_max": Param(1.0, ge=1.0), "k": Param(0.0, gt=0.0)}, FIBER)


# --- mixtures and their components --------------------------------------------------------------
_register("solid mixture", "elastic", "mixture:SolidMixture", DENSITY,
          {"solid": Prop(("elastic",), many=True), **MAT_AXIS})
_register("uncoupled solid mixture", "uncoupled", "mixture:UncoupledSolidMixture", UNCOUPLED,
          {"solid": Prop(("uncoupled",), many=True), **MAT_AXIS})
# issue 30g: FEElasticMultigeneration and its FEGenerationMaterial (a property class of its own base)
_register("multigeneration", "elastic", "multigeneration:Multigeneration", DENSITY,
          {"generation": Prop(("generation",), many=True, default_type="generation")})
_register("generation", "generation", "multigeneration:Multigeneration", {"start_time": Param(0.0, curve=False)},
          {"solid": Prop(("elastic",))})
for _name, _cat in (("prescribed uniaxial active contraction", "elastic"),
                    ("prescribed trans iso active contraction", "elastic"),
                    ("prescribed isotropic active contraction", "elastic"),
                    ("uncoupled prescribed uniaxial active contraction", "uncoupled"),
                    ("uncoupled prescribed trans iso active contraction", "uncoupled"),
                    ("uncoupled prescribed isotropic active contraction", "uncoupled")):
    _register(_name, _cat, "prescribed_active:PrescribedActiveContraction",
              {**(UNCOUPLED if _cat == "uncoupled" else DENSITY), "T0": Param(0.0)},
              {} if "isotropic" in _name else MAT_AXIS)
_FEL = {"c3": Param(0.0, ge=0.0), "c4": Param(0.0, ge=0.0), "c5": Param(0.0, ge=0.0), "lambda": Param(1.0, ge=1.0)}
_register("fiber-exp-linear", "elastic", "fibres:FiberExpLinear", {**DENSITY, **_FEL}, {**FIBER, **MAT_AXIS})
_register("uncoupled fiber-exp-linear", "uncoupled", "fibres:UncoupledFiberExpLinear", {**UNCOUPLED, **_FEL},
          {**FIBER, **MAT_AXIS})


# --- viscoelasticity ---------------------------------------------------------------------------
_register("viscoelastic", "elastic", "viscoelastic:ViscoElastic",
          {**DENSITY, "g0": Param(1.0), **{f"g{i}": Param(0.0) for i in range(1, 7)},
           **{f"t{i}": Param(1.0) for i in range(1, 7)}},
          {"elastic": Prop(("elastic",))})
_register("viscoelastic damage", "elastic", "viscoelastic:ViscoElasticDamage",
          {**DENSITY, "g0": Param(1.0), **{f"g{i}": Param(0.0) for i in range(1, 7)},
           **{f"t{i}": Param(1.0) for i in range(1, 7)}},
          {"elastic": Prop(("elastic",))})


# --- reactive viscoelasticity (bond relaxation functions: relaxation.py) -------------------------
_RVE = {"wmin": Param(0.0, ge=0.0, le=1.0), "kinetics": Param(1, kind="int", ge=1, le=2),
        "trigger": Param(0, kind="int", ge=0, le=2), "emin": Param(0.0, ge=0.0)}
_register("reactive viscoelastic", "elastic", "rve:ReactiveViscoelastic", {**DENSITY, **_RVE},
          {"elastic": Prop(("elastic",)), "bond": Prop(("elastic",)), "relaxation": Prop(("relaxation",)),
           "recruitment": Prop(("cdf",), required=False)})
_register("uncoupled reactive viscoelastic", "uncoupled", "rve:UncoupledReactiveViscoelastic",
          {**UNCOUPLED, **_RVE},
          {"elastic": Prop(("uncoupled",)), "bond": Prop(("uncoupled",)), "relaxation": Prop(("relaxation",)),
           "recruitment": Prop(("cdf",), required=False)})
_DIST = {"tau0": Param(0.0, gt=0.0), "tau1": Param(0.0, ge=0.0), "beta0": Param(0.0, gt=0.0),
         "beta1": Param(0.0, ge=0.0), "alpha": Param(1.0, ge=0.0)}
_FN = {"tau": Prop(("function",)), "tau1": Prop(("function",)), "tau2": Prop(("function",)),
       "beta": Prop(("function",))}
for _name, _params, _props in (
        ("relaxation-exponential", {"tau": Param(0.0, gt=0.0)}, {}),
        ("relaxation-exp-distortion", {"tau0": Param(0.0, gt=0.0), "tau1": Param(0.0, ge=0.0),
                                       "alpha": Param(1.0, ge=0.0)}, {}),
        ("relaxation-Fung", {"tau1": Param(0.0, gt=0.0), "tau2": Param(0.0, gt=0.0)}, {}),
        ("relaxation-power", {"tau": Param(0.0, gt=0.0), "beta": Param(0.0, gt=0.0)}, {}),
        ("relaxation-CSexp", {"tau": Param(0.0, gt=0.0)}, {}),
        ("relaxation-CSexp-dist-user", {}, {"tau": _FN["tau"]}),
        ("relaxation-Malkin-dist-user", {}, {k: _FN[k] for k in ("tau1", "tau2", "beta")}),
        # issue 30b: the rest of FEBioMech/FEBondRelaxation.cpp but Carreau (its τ depends on the rate)
        ("relaxation-exp-dist-user", {}, {"tau": _FN["tau"]}),
        ("relaxation-Park", {"tau": Param(0.0, gt=0.0), "beta": Param(0.0, gt=0.0)}, {}),
        ("relaxation-Park-distortion", _DIST, {}),
        ("relaxation-Park-dist-user", {}, {"tau": _FN["tau"], "beta": _FN["beta"]}),
        ("relaxation-power-distortion", _DIST, {}),
        ("relaxation-power-dist-user", {}, {"tau": _FN["tau"], "beta": _FN["beta"]}),
        ("relaxation-Prony", {**{f"t{i}": Param(1.0, ge=0.0) for i in range(1, 7)},
                              **{f"g{i}": Param(0.0, ge=0.0, le=1.0) for i in range(1, 7)}}, {}),
        ("relaxation-Malkin", {"tau1": Param(0.0, gt=0.0), "tau2": Param(0.0, gt=0.0), "beta": Param(0.0, ge=1.0)}, {}),
        ("relaxation-Malkin-distortion", {"t1c0": Param(0.0, gt=0.0), "t1c1": Param(0.0), "t1s0": Param(1.0, gt=0.0),
                                          "t2c0": Param(0.0, gt=0.0), "t2c1": Param(0.0), "t2s0": Param(1.0, gt=0.0),
                                          "beta": Param(1.0, gt=0.0)}, {})):
    _register(_name, "relaxation", "relaxation:Relaxation", _params, _props)
_register("math", "function", "functions:function", {"math": Param("", kind="str", curve=False)})
# issue 30d: FECore/FEFunction1D.cpp's const, linear ramp and step (functions.py)
_register("const", "function", "functions:function", {"value": Param(0.0, curve=False)})
_register("linear ramp", "function", "functions:function",
          {"slope": Param(0.0, curve=False), "intercept": Param(0.0, curve=False)})
_register("step", "function", "functions:function",
          {"x0": Param(0.0, curve=False), "left_val": Param(0.0, curve=False), "right_val": Param(1.0, curve=False)})
# FECore/FEPointFunction.cpp: a point curve as a function of the deformation (the interpolations of
# loadcurve.LoadCurve; FEBio's cubic spline, control points, approximation and C2-smooth are not built)
_register("point", "function", "functions:function", {
    "interpolate": Param("linear", kind="enum", enums=("linear", "step", "smooth", "smooth-step"), curve=False),
    "extend": Param("constant", kind="enum", enums=("constant", "extrapolate", "repeat", "repeat offset"),
                    curve=False),
    "points": Param((), kind="points", curve=False)})


# --- discrete springs (FEBioMech/FESpringMaterial.cpp, FENonlinearSpring.cpp; solver/discrete.py) -----------
_register("linear spring", "discrete", "discrete:LinearSpring", {"E": Param(1.0, gt=0.0)})
_register("tension-only linear spring", "discrete", "discrete:TensionOnlyLinearSpring", {"E": Param(0.0, gt=0.0)})
_register("nonlinear spring", "discrete", "discrete:NonlinearSpring", {
    "scale": Param(1.0), "measure": Param("elongation", kind="enum", enums=("elongation", "strain", "stretch"),
                                          curve=False)},
    {"force": Prop(("function",))})


# --- damage (damage.py) and the fibre laws of the damage decks -----------------------------------
_register("fiber-pow-linear", "elastic", "fibres:FiberPowLinear",
          {**DENSITY, "E": Param(0.0, gt=0.0), "lam0": Param(1.0, gt=1.0), "beta": Param(2.0, ge=2.0),
           "tension_only": Param(True, kind="bool", curve=False)}, {**FIBER, **MAT_AXIS})
_register("fiber-pow-linear-uncoupled", "uncoupled", "fibres:FiberPowLinear",
          {**UNCOUPLED, "E": Param(0.0, gt=0.0), "lam0": Param(1.0, gt=1.0), "beta": Param(2.0, ge=2.0)},
          {**FIBER, **MAT_AXIS})
_DAMAGE_PROPS = {"damage": Prop(("cdf",)), "criterion": Prop(("criterion",))}
_register("elastic damage", "elastic", "damage:ElasticDamage", DENSITY,
          {"elastic": Prop(("elastic",)), **_DAMAGE_PROPS})
_register("uncoupled elastic damage", "uncoupled", "damage:UncoupledElasticDamage", UNCOUPLED,
          {"elastic": Prop(("uncoupled",)), **_DAMAGE_PROPS})
_DMAX = {"Dmax": Param(1.0, ge=0.0, le=1.0)}
for _name, _params in (("CDF Simo", {"a": Param(0.0, gt=0.0), "b": Param(0.0, ge=0.0, le=1.0)}),
                       ("CDF log-normal", {"mu": Param(1.0, gt=0.0), "sigma": Param(1.0, gt=0.0)}),
                       ("CDF Weibull", {"alpha": Param(1.0, ge=0.0), "mu": Param(1.0, ge=0.0), "ploc": Param(0.0)}),
                       ("CDF step", {"mu": Param(1.0, ge=0.0)}),
                       ("CDF quintic", {"mumin": Param(0.0, ge=0.0), "mumax": Param(1.0)})):
    _register(_name, "cdf", "damage:cdf", {**_DMAX, **_params})
for _name in ("DC Simo", "DC strain energy density", "DC specific strain energy", "DC von Mises stress",
              "DC max shear stress", "DC max normal stress", "DC max normal Lagrange strain",
              "DC octahedral shear strain"):
    _register(_name, "criterion", "damage:ElasticDamage")


_VISC = {"kappa": Param(0.0, ge=0.0), "mu": Param(0.0, ge=0.0), "secant_tangent": Param(False, kind="bool", curve=False)}
_register("Newtonian viscous solid", "elastic", "viscous:NewtonianViscousSolid", {**DENSITY, **_VISC})
_register("Newtonian viscous solid uncoupled", "uncoupled", "viscous:NewtonianViscousSolid", {**UNCOUPLED, **_VISC})


# --- reactive plasticity (plasticity.py) and reactive plastic damage (plastic_damage.py) ---------------
_register("reactive plasticity", "elastic", "plasticity:ReactivePlasticity",
          {**DENSITY, "isochoric": Param(True, kind="bool", curve=False), "rtol": Param(1e-4, ge=0.0),
           "secant_tangent": Param(True, kind="bool", curve=False)},
          {"elastic": Prop(("elastic",)), "yield_criterion": Prop(("criterion",)),
           "flow_curve": Prop(("flow",))})
_register("reactive plastic damage", "elastic", "plastic_damage:ReactivePlasticDamage",
          {**DENSITY, "isochoric": Param(True, kind="bool", curve=False), "rtol": Param(1e-4, ge=0.0),
           "secant_tangent": Param(True, kind="bool", curve=False)},
          {"elastic": Prop(("elastic",)), "yield_criterion": Prop(("criterion",)),
           "flow_curve": Prop(("flow",)),
           "plastic_damage": Prop(("cdf",), required=False),
           "plastic_damage_criterion": Prop(("criterion",), required=False),
           "elastic_damage": Prop(("cdf",), required=False),
           "elastic_damage_criterion": Prop(("criterion",), required=False)})
_register("DC Deshpande-Fleck", "criterion", "plasticity:ReactivePlasticity", {"beta": Param(0.0)})
_register("PFC paper", "flow", "plasticity:flow_curve",
          {"Y0": Param(0.0, ge=0.0), "Ymax": Param(0.0, ge=0.0), "w0": Param(1.0, ge=0.0, le=1.0),
           "we": Param(0.0, ge=0.0, le=1.0), "nf": Param(1, kind="int", gt=0), "r": Param(0.9, gt=0.0, le=1.0)})
_register("PFC user", "flow", "plasticity:flow_curve", {}, {"plastic_response": Prop(("function",))})


# --- prestrain (prestrain.py) -----------------------------------------------------------------------
_register("prestrain elastic", "elastic", "prestrain:PrestrainElastic", DENSITY,
          {"elastic": Prop(("elastic",)), "prestrain": Prop(("prestrain",), required=False), **MAT_AXIS})
_register("uncoupled prestrain elastic", "uncoupled", "prestrain:PrestrainElastic", UNCOUPLED,
          {"elastic": Prop(("uncoupled",)), "prestrain": Prop(("prestrain",), required=False), **MAT_AXIS})
_register("prestrain gradient", "prestrain", "prestrain:PrestrainElastic",
          {"ramp": Param(1.0), "F0": Param((1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0), kind="mat3", curve=False, mapped=True)})
_register("in-situ stretch", "prestrain", "prestrain:PrestrainElastic",
          {"stretch": Param(1.0, mapped=True), "isochoric": Param(True, kind="bool", curve=False)})


# --- kinematic growth (growth.py) ------------------------------------------------------------------
_register("kinematic growth", "elastic", "growth:KinematicGrowth", DENSITY,
          {"elastic": Prop(("elastic",)), "growth": Prop(("growth",)), **MAT_AXIS})
_GFIB = {"fiber": Prop(("vec3",), required=False, default_type="vector")}
_register("volume growth", "growth", "growth:KinematicGrowth", {"multiplier": Param(1.0)}, _GFIB)
_register("area growth", "growth", "growth:KinematicGrowth", {"multiplier": Param(1.0)}, _GFIB)
_register("fiber growth", "growth", "growth:KinematicGrowth", {"multiplier": Param(1.0)}, _GFIB)
_register("general growth", "growth", "growth:KinematicGrowth", {"iso": Param(1.0), "ani": Param(1.0)}, _GFIB)


# --- conewise linear elasticity (cle.py) ---------------------------------------------------------
_register("orthotropic CLE", "elastic", "cle:OrthotropicCLE",
          {**DENSITY, **{k: Param(0.0) for k in ("lp11", "lm11", "lp22", "lm22", "lp33", "lm33", "l12", "l23", "l31")},
           **{k: Param(0.0, ge=0.0) for k in ("mu1", "mu2", "mu3")}}, MAT_AXIS)
_register("cubic CLE", "elastic", "cle:CubicCLE",
          {**DENSITY, "lp1": Param(0.0), "lm1": Param(0.0), "l2": Param(0.0), "mu": Param(0.0, ge=0.0)}, MAT_AXIS)


# --- ellipsoidal fibre distributions (efd.py) ---------------------------------------------------------
_EFDP = {"beta": Param((2.0, 2.0, 2.0), kind="vec3", curve=False), "ksi": Param((0.0, 0.0, 0.0), kind="vec3",
                                                                                 curve=False)}
_register("EFD Mooney-Rivlin", "uncoupled", "efd:EFDMooneyRivlin", {**UNCOUPLED, "c1": Param(0.0), "c2": Param(0.0),
                                                                   **_EFDP})
_register("EFD Veronda-Westmann", "uncoupled", "efd:EFDVerondaWestmann",
          {**UNCOUPLED, "c1": Param(0.0), "c2": Param(0.0), **_EFDP})


# --- issue 30b: muscle material, uncoupled viscoelastic (keep these grouped) -------------------------
# FEBioMech/FEMuscleMaterial.cpp: Blemker's active muscle (muscle.py). FEBio leaves p1..lam_max
# uninitialised in the constructor (a deck gives them); 0 here, as FEParamDouble's own default.
_register("muscle material", "uncoupled", "muscle:MuscleMaterial",
          {**UNCOUPLED, **{k: Param(0.0) for k in ("g1", "g2", "g3", "p1", "p2", "Lofl", "smax", "lam_max",
                                                    "activation")}}, FIBER)

_VISCO = {"g0": Param(1.0), **{f"g{i}": Param(0.0) for i in range(1, 7)}, **{f"t{i}": Param(1.0) for i in range(1, 7)}}
# FEBioMech/FEUncoupledViscoElasticMaterial.cpp: the Prony series on the base's deviatoric stress; its Init
# adds the base's k to its own (K_FROM_BASE), the volumetric part stays elastic
_register("uncoupled viscoelastic", "uncoupled", "viscoelastic:ViscoElastic", {**UNCOUPLED, **_VISCO},
          {"elastic": Prop(("uncoupled",))})
#: Uncoupled classes whose bulk modulus is their own k plus that of the named property's material.
K_FROM_BASE = {"uncoupled viscoelastic": "elastic"}


def bulk_modulus(node) -> float:
    """The k a top-level uncoupled material (a MatNode as read) puts in U(J): its own, plus its base's for
    the classes of K_FROM_BASE (FEBio adds them in Init)."""
    k = float(node.params.get("k", (0.0, None))[0])
    prop = K_FROM_BASE.get(node.type)
    if prop and node.props.get(prop):
        k += bulk_modulus(node.props[prop][0])
    return k

_register("fiber-CDF", "elastic", "fibres:FiberCDF", {**DENSITY, "E": Param(0.0, ge=0.0)},
          {**FIBER, **MAT_AXIS, "cdf": Prop(("cdf",))})
_register("fiber-CDF-uncoupled", "uncoupled", "fibres:FiberCDF", {**UNCOUPLED, "E": Param(0.0, ge=0.0)},
          {**FIBER, **MAT_AXIS, "cdf": Prop(("cdf",))})


# --- issue 30a: further elastic and uncoupled laws and fibres of FEBioMech (kept together) ---------------
_register("coupled Mooney-Rivlin", "elastic", "hyperelastic:CoupledMooneyRivlin",
          {**DENSITY, "c1": Param(0.0, gt=0.0), "c2": Param(0.0), "k": Param(0.0, gt=0.0)})
_register("coupled Veronda-Westmann", "elastic", "hyperelastic:CoupledVerondaWestmann",
          {**DENSITY, "c1": Param(0.0, gt=0.0), "c2": Param(0.0), "k": Param(0.0, gt=0.0)})
_register("St.Venant-Kirchhoff", "elastic", "hyperelastic:StVenantKirchhoff",
          {**DENSITY, "E": Param(0.0, gt=0.0), "v": Param(0.0, ge=-1.0, lt=0.5)})
_register("incomp neo-Hookean", "uncoupled", "hyperelastic:IncompNeoHookean", {**UNCOUPLED, "G": Param(0.0, gt=0.0)})
# FEBio's automatic-differentiation twin of neo-Hookean: the same law, its tangent differentiated by FEBio's
# ad2:: types (equal to the closed form to round-off). ("Mooney-Rivlin AD" is not registered: FEBio 4.11
# crashes on it, exit -11, on the block deck of tests/data/febio/laws/make_decks.py, so nothing checks it.)
_register("neo-Hookean AD", "elastic", "neo_hookean:NeoHookean",
          {**DENSITY, "E": Param(0.0, gt=0.0), "v": Param(0.0, ge=-1.0, lt=0.5)})
_register("trace-free neo-Hookean", "elastic", "hyperelastic:TraceFreeNeoHookean", {**DENSITY, "mu": Param(0.0, gt=0.0)})
_register("Gent", "uncoupled", "hyperelastic:Gent", {**UNCOUPLED, "G": Param(0.0, gt=0.0), "Jm": Param(0.0, gt=0.0)})
_register("compressible Gent", "elastic", "hyperelastic:Gent",
          {**DENSITY, "G": Param(0.0, gt=0.0), "K": Param(0.0, gt=0.0), "Jm": Param(0.0, gt=0.0)})
_HGO = {"c": Param(0.0, ge=0.0), "k1": Param(0.0, ge=0.0), "k2": Param(0.0, ge=0.0),
        "kappa": Param(0.0, ge=0.0, le=1.0 / 3.0), "gamma": Param(0.0)}
# FEHolzapfelGasserOgden's constructor sets m_npmodel = 3: its U(J) is Abaqus (GOH) unless the deck says
_register("Holzapfel-Gasser-Ogden", "uncoupled", "hyperelastic:HolzapfelGasserOgden",
          {**UNCOUPLED, "pressure_model": Param("Abaqus (GOH)", kind="enum", enums=PRESSURE_MODELS, curve=False),
           **_HGO}, MAT_AXIS)
_register("HGO unconstrained", "elastic", "hyperelastic:HolzapfelGasserOgden",
          {**DENSITY, **_HGO, "k": Param(0.0, ge=0.0)}, MAT_AXIS)
_EXPPOW = {"alpha": Param(0.0, ge=0.0), "beta": Param(2.0, ge=2.0), "ksi": Param(0.0, ge=0.0), "mu": Param(0.0, ge=0.0)}
_register("fiber-exp-pow", "elastic", "fibres:FiberInLaw", {**DENSITY, **_EXPPOW, "lam0": Param(1.0, ge=1.0)},
          {**FIBER, **MAT_AXIS})
_register("fiber-exp-pow-uncoupled", "uncoupled", "fibres:FiberInLaw", {**UNCOUPLED, **_EXPPOW}, {**FIBER, **MAT_AXIS})
# the obsolete names of FEBio 2.x for the same laws (FEFiberExponentialPower: epsf 1; the uncoupled: epsf 0)
_register("fiber-exponential-power-law", "elastic", "fibres:FiberInLaw",
          {**DENSITY, **_EXPPOW, "lam0": Param(1.0, ge=1.0)}, {**FIBER, **MAT_AXIS})
_register("fiber-exponential-power-law-uncoupled", "uncoupled", "fibres:FiberInLaw",
          {**UNCOUPLED, **_EXPPOW, "ksi": Param(0.0)}, {**FIBER, **MAT_AXIS})
_register("scaled elastic", "elastic", "hyperelastic:Scaled", {**DENSITY, "scale": Param(0.0, ge=0.0, le=1.0)},
          {"solid": Prop(("elastic",))})
_register("scaled uncoupled", "uncoupled", "hyperelastic:Scaled", {**UNCOUPLED, "scale": Param(0.0, ge=0.0, le=1.0)},
          {"solid": Prop(("uncoupled",))})
_register("fiber-pow", "elastic", "fibres:FiberInLaw",
          {**DENSITY, "ksi": Param(0.0, gt=0.0), "beta": Param(2.0, ge=2.0),
           "tension_only": Param(True, kind="bool", curve=False)}, {**FIBER, **MAT_AXIS})
_register("fiber-natural-NH", "elastic", "fibres:FiberInLaw",
          {**DENSITY, "ksi": Param(0.0, ge=0.0), "lam0": Param(1.0, ge=1.0)}, {**FIBER, **MAT_AXIS})
_register("prescribed fiber active contraction", "elastic", "prescribed_active:PrescribedFiberActiveContraction",
          {**DENSITY, "T0": Param(0.0)}, {**FIBER, **MAT_AXIS})
_register("uncoupled prescribed fiber active contraction", "uncoupled",
          "prescribed_active:PrescribedFiberActiveContraction",
          {**UNCOUPLED, "T0": Param(0.0), "fiber": Param((1.0, 0.0, 0.0), kind="vec3", curve=False)}, MAT_AXIS)
_register("uncoupled active contraction", "uncoupled", "prescribed_active:UncoupledActiveContraction",
          {**UNCOUPLED, **{k: Param(0.0) for k in ("Tmax", "ca0", "camax", "beta", "l0", "refl")}}, MAT_AXIS)
_register("fiber-NH", "elastic", "fibres:FiberInLaw", {**DENSITY, "mu": Param(0.0, ge=0.0)}, {**FIBER, **MAT_AXIS})
_register("fiber-NH-uncoupled", "uncoupled", "fibres:FiberInLaw", {**UNCOUPLED, "mu": Param(0.0, ge=0.0)},
          {**FIBER, **MAT_AXIS})



# --- issue 30e: the remaining elastic and uncoupled laws of FEBioMech (kept together) ---------------------
_register("Arruda-Boyce unconstrained", "elastic", "arruda_boyce:ArrudaBoyceUnconstrained",
          {**DENSITY, "ksi": Param(0.00001, gt=0.0), "N": Param(100.0, gt=0.0),
           "n_term": Param(30, kind="int", ge=3, le=30, curve=False), "kappa": Param(0.0, gt=0.0)})
_LEE_SACKS = {"c0": Param(0.0), "c1": Param(0.0), "c2": Param(0.0), "tangent_scale": Param(1.0)}
_register("isotropic Lee-Sacks", "elastic", "lee_sacks:IsotropicLeeSacks", {**DENSITY, **_LEE_SACKS, "k": Param(0.0)})
_register("uncoupled isotropic Lee-Sacks", "uncoupled", "lee_sacks:IsotropicLeeSacks", {**UNCOUPLED, **_LEE_SACKS})
_register("coupled trans-iso Veronda-Westmann", "elastic", "coupled_trans_iso:CoupledTransIsoVerondaWestmann",
          {**DENSITY, "c1": Param(0.0, gt=0.0), "c2": Param(0.0), "c3": Param(0.0), "c4": Param(0.0),
           "c5": Param(0.0), "lambda": Param(1.0, ge=1.0), "k": Param(0.0, gt=0.0)}, FIBER)
# FEPolynomialHyperElastic: c00 is not a parameter (always 0); D1, D2 are plain doubles (no load curve)
_register("polynomial", "elastic", "polynomial:Polynomial",
          {**DENSITY, **{n: Param(0.0) for n in ("c01", "c02", "c10", "c11", "c12", "c20", "c21", "c22")},
           "D1": Param(0.0, curve=False), "D2": Param(0.0, curve=False)})
# FENeoHookeanTransIso leaves its five doubles uninitialised (a deck gives them): 0 here, no ranges in FEBio
_register("neo-Hookean transiso", "elastic", "neo_hookean_transiso:NeoHookeanTransIso",
          {**DENSITY, **{k: Param(0.0, curve=False) for k in ("Ep", "Ez", "vz", "vp", "gz")}}, MAT_AXIS)
# FEGenericHyperelastic(UC): W is a math expression (generic.py); a deck adds the parameters it names with
# <add_param name="...">value</add_param> (FEBio's user parameters; only these classes read them)
_register("hyperelastic", "elastic", "generic:GenericHyperelastic", {**DENSITY, "W": Param("", kind="str", curve=False)})
_register("uncoupled hyperelastic", "uncoupled", "generic:GenericHyperelastic",
          {**UNCOUPLED, "W": Param("", kind="str", curve=False),
           "print_derivs": Param(False, kind="bool", curve=False)})
_register("trans-iso hyperelastic", "elastic", "generic:GenericTransIsoHyperelastic",
          {**DENSITY, "W": Param("", kind="str", curve=False)}, FIBER)
_register("uncoupled trans-iso hyperelastic", "uncoupled", "generic:GenericTransIsoHyperelastic",
          {**UNCOUPLED, "W": Param("", kind="str", curve=False),
           "print_derivs": Param(False, kind="bool", curve=False)}, FIBER)
# FEDamageNeoHookean, FEDamageMooneyRivlin: the law with its own damage (damage_hyperelastic.py); plain doubles
_register("damage neo-Hookean", "elastic", "damage_hyperelastic:DamageNeoHookean",
          {**DENSITY, "E": Param(0.0, gt=0.0, curve=False), "v": Param(0.0, ge=-1.0, lt=0.5, curve=False),
           "a": Param(0.014, ge=0.0, curve=False), "b": Param(0.34, ge=0.0, le=1.0, curve=False)})
_register("damage Mooney-Rivlin", "uncoupled", "damage_hyperelastic:DamageMooneyRivlin",
          {**UNCOUPLED, "c1": Param(0.0, gt=0.0, curve=False), "c2": Param(0.0, curve=False),
           "beta": Param(0.1, curve=False), "smin": Param(0.0, curve=False), "smax": Param(0.5, curve=False)})
# FEVonMisesPlasticity (von_mises.py): plain doubles
_register("von-Mises plasticity", "elastic", "von_mises:VonMisesPlasticity",
          {**DENSITY, "E": Param(0.0, gt=0.0, curve=False), "v": Param(0.0, ge=-1.0, lt=0.5, curve=False),
           "Y": Param(0.0, gt=0.0, curve=False), "H": Param(0.0, ge=0.0, curve=False)})
# FE2DTransIsoVerondaWestmann (trans_iso_2d.py): c3..lam_max are left uninitialised by FEBio (a deck gives them)
_register("2D trans iso Veronda-Westmann", "uncoupled", "trans_iso_2d:TransIso2DVerondaWestmann",
          {**UNCOUPLED, "c1": Param(0.0, gt=0.0, curve=False), "c2": Param(0.0, gt=0.0, curve=False),
           "w": Param((1.0, 1.0), kind="vec2", curve=False),
           **{k: Param(0.0, curve=False) for k in ("c3", "c4", "c5", "lam_max")}}, MAT_AXIS)
# FEShenoyMaterial (shenoy.py): plain doubles
_register("Shenoy", "elastic", "shenoy:Shenoy",
          {**DENSITY, "mu": Param(0.0, ge=0.0, curve=False), "k": Param(0.0, ge=0.0, curve=False),
           "Ef": Param(0.0, ge=0.0, curve=False), "lam_c": Param(1.0, ge=1.0, curve=False),
           "lam_t": Param(0.0, ne=0.0, curve=False), "n": Param(5.0, ge=1.0, curve=False),
           "m": Param(1.0, ge=1.0, curve=False)})
# FETransIsoMREstrada is FETransIsoMooneyRivlin line for line (the same FEFiberExpLinearUC fibre, a0 = Q fiber,
# the same optional active contraction) but for the fibre's default type (none: a deck names it)
_register("trans iso MR-Estrada", "uncoupled", "trans_iso:TransIsoMooneyRivlin",
          {**UNCOUPLED, "c1": Param(0.0), "c2": Param(0.0), "c3": Param(0.0), "c4": Param(0.0), "c5": Param(0.0),
           "lam_max": Param(1.0)},
          {"fiber": Prop(("vec3",)), "active_contraction": Prop(("active",), required=False,
                                                                default_type="active_contraction")})
# FETendonMaterial (tendon.py): FEBio leaves its parameters uninitialised (a deck gives them)
_register("tendon material", "uncoupled", "tendon:TendonMaterial",
          {**UNCOUPLED, **{k: Param(0.0) for k in ("g1", "g2", "l1", "l2", "lam_max")}},
          {"fiber": Prop(("vec3",)), **MAT_AXIS})
# FEPRLig (prlig.py): FEBio leaves its parameters uninitialised (a deck gives them)
_register("PRLig", "elastic", "prlig:PRLig",
          {**DENSITY, **{k: Param(0.0) for k in ("c1", "c2", "mu", "v0", "m", "k")}}, MAT_AXIS)
# FETCNonlinearOrthotropic (tc_orthotropic.py): beta >= 2 and ksi >= 0 for each axis
_register("TC nonlinear orthotropic", "uncoupled", "tc_orthotropic:TCNonlinearOrthotropic",
          {**UNCOUPLED, "c1": Param(0.0, curve=False), "c2": Param(0.0, curve=False),
           "beta": Param((0.0, 0.0, 0.0), kind="vec3", curve=False), "ksi": Param((0.0, 0.0, 0.0), kind="vec3", curve=False)},
          MAT_AXIS)
# FEFiberEFDNeoHookean (fiber_neo_hookean.py)
_register("fiber neo-Hookean", "elastic", "fiber_neo_hookean:FiberNeoHookean",
          {**DENSITY, "E": Param(0.0, gt=0.0, curve=False), "v": Param(0.0, ge=-1.0, lt=0.5, curve=False),
           "a": Param((0.0, 0.0, 0.0), kind="vec3", curve=False), "active_contraction": Param(0.0)}, MAT_AXIS)
# FEMRVonMisesFibers (mr_von_mises.py): FEBio leaves c1, c2, kf, tp, gipt, vmc, var_n uninitialised (a deck
# gives them); the fibre's c3..lam_max are FEFiberExpLinearUC's
_register("Mooney-Rivlin von Mises Fibers", "uncoupled", "mr_von_mises:MRVonMisesFibers",
          {**UNCOUPLED, "c1": Param(0.0, curve=False), "c2": Param(0.0, curve=False), "c3": Param(0.0),
           "c4": Param(0.0), "c5": Param(0.0), "lam_max": Param(1.0), "kf": Param(0.0, curve=False),
           "tp": Param(0.0, curve=False), "gipt": Param(0, kind="int", curve=False),
           "vmc": Param(0, kind="int", curve=False), "var_n": Param(0.0, curve=False)}, MAT_AXIS)
_register("damage trans iso Mooney-Rivlin", "uncoupled", "damage_hyperelastic:DamageTransIsoMooneyRivlin",
          {**UNCOUPLED, "c1": Param(0.0, gt=0.0, curve=False), "c2": Param(0.0, curve=False),
           "c3": Param(0.0, curve=False), "c4": Param(0.0, gt=0.0, curve=False),
           **{k: Param(0.0, curve=False) for k in ("Mbeta", "Msmin", "Msmax", "Fbeta", "Fsmin", "Fsmax")}}, MAT_AXIS)
# FELungMaterial (lung.py): plain doubles, each > 0
_register("lung", "elastic", "lung:Lung",
          {**DENSITY, **{k: Param(0.0, gt=0.0, curve=False) for k in ("E", "v", "c1", "c3", "d1", "d3")}})
# FEHGOCoronary (hgo_coronary.py): plain doubles
_register("HGO-coronary", "uncoupled", "hgo_coronary:HGOCoronary",
          {**UNCOUPLED, "rho": Param(0.0, curve=False), "k1": Param(0.0, curve=False), "k2": Param(1.0, curve=False)},
          {"fiber": Prop(("vec3",)), **MAT_AXIS})
_register("Carreau-Yasuda viscous solid", "elastic", "carreau_yasuda:CarreauYasudaViscousSolid",
          {**DENSITY, "mu0": Param(0.0, ge=0.0), "mui": Param(0.0, ge=0.0), "lambda": Param(0.0, ge=0.0),
           "n": Param(0.0, ge=0.0), "a": Param(2.0, ge=2.0)})
# FEBio's osmotic swelling laws of a solid (osmotic.py); R and T are the deck's global constants (GLOBAL_CONSTANTS)
_register("perfect osmometer", "elastic", "osmotic:PerfectOsmometer",
          {**DENSITY, "phiw0": Param(0.0, ge=0.0, le=1.0, curve=False), "iosm": Param(0.0, ge=0.0, curve=False),
           "bosm": Param(0.0, ge=0.0, curve=False)})
_register("Donnan equilibrium", "elastic", "osmotic:DonnanEquilibrium",
          {**DENSITY, "phiw0": Param(-1.0, gt=0.0, le=1.0, curve=False), "phis0": Param(-1.0, curve=False),
           "cF0": Param(0.0), "bosm": Param(0.0, ge=0.0, curve=False), "Phi": Param(1.0, ge=0.0, curve=False)})
_register("osmotic virial expansion", "elastic", "osmotic:OsmoticVirialExpansion",
          {**DENSITY, "phiw0": Param(0.0, ge=0.0, le=1.0, curve=False), "cr": Param(0.0, ge=0.0, curve=False),
           **{k: Param(0.0, curve=False) for k in ("c1", "c2", "c3")}})
# the EFD laws (efd_coupled.py: neo-Hookean or Donnan plus efd.py's ellipsoidal fibre sums, FEBio's new 45-point
# or old 320-point rule); beta >= 2, ksi >= 0 per axis (FEBio's ranges); the distributions alone are efd.py's (below)
_EFD3 = {"beta": Param((2.0, 2.0, 2.0), kind="vec3", curve=False), "ksi": Param((0.0, 0.0, 0.0), kind="vec3", curve=False)}
for _name in ("EFD neo-Hookean (new)", "EFD neo-Hookean"):
    _register(_name, "elastic", "efd_coupled:EFDNeoHookean", {**DENSITY, "E": Param(0.0), "v": Param(0.0), **_EFD3})
_register("EFD Donnan equilibrium", "elastic", "efd_coupled:EFDDonnanEquilibrium",
          {**DENSITY, "phiw0": Param(0.0, curve=False), "cF0": Param(0.0), "bosm": Param(0.0, curve=False),
           "Phi": Param(1.0, curve=False), **_EFD3}, MAT_AXIS)
#: Classes whose law reads FEBio's global constants (<Globals><Constants>), by name.
GLOBAL_CONSTANTS = {"perfect osmometer": ("R", "T"), "Donnan equilibrium": ("R", "T"),
                    "EFD Donnan equilibrium": ("R", "T")}
#: Classes that read a deck's user parameters (<add_param>).
USER_PARAMS = {"hyperelastic", "uncoupled hyperelastic", "trans-iso hyperelastic", "uncoupled trans-iso hyperelastic"}

# --- issue 30c: continuous fibre distributions (cfd.py) and their fibres, densities and schemes (kept together) ----
# FEBio's FEFiberMaterial twins of the elastic fibres (FEBioMech/FEFiber*.cpp): the same laws (fibres.py) with
# no density and no fiber property; the distribution gives each its direction
_CFD_FIBRES = {
    "fiber": (("fiber-NH", "fibres:FiberInLaw", {"mu": Param(0.0, ge=0.0)}),
              ("fiber-exp-pow", "fibres:FiberInLaw", {**_EXPPOW, "lam0": Param(1.0, ge=1.0)}),
              ("fiber-exp-linear", "fibres:FiberExpLinear", _FEL),
              ("fiber-pow", "fibres:FiberInLaw", {"ksi": Param(0.0, gt=0.0), "beta": Param(2.0, ge=2.0),
                                                  "tension_only": Param(True, kind="bool", curve=False)}),
              ("fiber-pow-linear", "fibres:FiberPowLinear",
               {"E": Param(0.0, gt=0.0), "lam0": Param(1.0, gt=1.0), "beta": Param(2.0, ge=2.0),
                "tension_only": Param(True, kind="bool", curve=False)}),
              ("fiber-natural-NH", "fibres:FiberInLaw", {"ksi": Param(0.0, ge=0.0), "lam0": Param(1.0, ge=1.0)})),
    "uncoupled fiber": (("fiber-NH-uncoupled", "fibres:FiberInLaw", {"mu": Param(0.0, ge=0.0)}),
                        ("fiber-exp-pow-uncoupled", "fibres:FiberInLaw", _EXPPOW),
                        ("uncoupled fiber-exp-linear", "fibres:UncoupledFiberExpLinear", _FEL),
                        ("fiber-pow-linear-uncoupled", "fibres:FiberPowLinear",
                         {"E": Param(0.0, gt=0.0), "lam0": Param(1.0, gt=1.0), "beta": Param(2.0, ge=2.0)})),
}
# FEBioMech/FEFiberPowLinear.cpp (FEFiberExpPowLinear: lam0's default 1 is outside its range, a deck gives it)
# and FEFiberEntropyChain(UC).cpp (m_N and m_ksi are not initialised by FEBio: 0 here)
_EXPPOWLIN = {"E": Param(0.0, ge=0.0), "alpha": Param(0.0, ge=0.0), "beta": Param(3.0, ge=2.0),
              "lam0": Param(1.0, gt=1.0)}
_ENTROPY = {"N": Param(0.0, ge=0.0, curve=False), "ksi": Param(0.0, ge=0.0)}
_CFD_FIBRES["fiber"] += (("fiber-exp-pow-linear", "fibres:FiberExpPowLinear", _EXPPOWLIN),
                         ("fiber-entropy-chain", "fibres:FiberEntropyChain",
                          {**_ENTROPY, "mu": Param(0.0, ge=0.0),
                           "n_term": Param(30, kind="int", ge=3, le=30, curve=False)}))
_CFD_FIBRES["uncoupled fiber"] += (("uncoupled fiber-entropy-chain", "fibres:FiberEntropyChain",
                                    {**_ENTROPY, "n_term": Param(30, kind="int", gt=3, curve=False)}),)
_register("fiber-exp-pow-linear", "elastic", "fibres:FiberExpPowLinear", {**DENSITY, **_EXPPOWLIN},
          {**FIBER, **MAT_AXIS})
_register("fiber-entropy-chain", "elastic", "fibres:FiberEntropyChain",
          {**DENSITY, **_ENTROPY, "mu": Param(0.0, ge=0.0), "n_term": Param(30, kind="int", ge=3, curve=False)},
          {**FIBER, **MAT_AXIS})
# FEBioMech/FE2DFiberNeoHookean.cpp
_register("2D fiber neo-Hookean", "elastic", "fibres:FiberNeoHookean2D",
          {**DENSITY, "E": Param(0.0), "v": Param(0.0, ge=-1.0, lt=0.5), "a": Param((0.0, 0.0), kind="vec2", curve=False),
           "active_contraction": Param(0.0)}, MAT_AXIS)
# FEBioMech/FEActiveFiberStress(UC).cpp: stl, stv are point functions here (FEBio: any FEFunction1D)
_AFS = {"smax": Param(0.0), "activation": Param(0.0)}
_AFS_PROPS = {"stl": Prop(("function",), required=False), "stv": Prop(("function",), required=False), **MAT_AXIS}
_register("active fiber stress", "elastic", "fibres:ActiveFiberStress", {**DENSITY, **_AFS}, _AFS_PROPS)
_register("uncoupled active fiber stress", "uncoupled", "fibres:ActiveFiberStress", {**UNCOUPLED, **_AFS},
          _AFS_PROPS)
# FEBioMech/FEContinuousElasticDamage.cpp (fibre_damage.py); FEBio's defaults of beta_s, a2, k2 and lambda are
# outside their ranges, so a deck gives them
_DMG_FIBRE = {**DENSITY, "t0": Param(1e9, ge=0.0), "Dmax": Param(1.0, ge=0.0, le=1.0), "beta_s": Param(0.0, gt=0.0),
              "gamma_max": Param(0.0, ge=0.0), **{k: Param(0.0) for k in ("D2_a", "D2_b", "D2_c", "D2_d", "D3_inf",
                                                                          "D3_g0")},
              "D3_rg": Param(1.0)}
_register("damage fiber power", "elastic", "fibre_damage:DamageFiber",
          {**_DMG_FIBRE, "a1": Param(0.0, ge=0.0), "a2": Param(0.0, gt=1.0),
           "kappa": Param(0.0, ge=0.0, le=2.0 / 3.0)}, {**FIBER, **MAT_AXIS})
_register("damage fiber exponential", "elastic", "fibre_damage:DamageFiber",
          {**_DMG_FIBRE, "k1": Param(0.0, ge=0.0), "k2": Param(0.0, gt=0.0),
           "kappa": Param(0.0, ge=0.0, le=1.0 / 3.0)}, {**FIBER, **MAT_AXIS})
_register("damage fiber exp-linear", "elastic", "fibre_damage:DamageFiber",
          {**_DMG_FIBRE, "c3": Param(0.0, ge=0.0), "c4": Param(0.0, ge=0.0), "c5": Param(0.0, ge=0.0),
           "lambda": Param(0.0, gt=0.0)}, {**FIBER, **MAT_AXIS})
# FEBioMech/FEFiberKiousisUncoupled.cpp (no ranges in FEBio)
_register("fiber-Kiousis-uncoupled", "uncoupled", "fibres:FiberKiousisUncoupled",
          {**UNCOUPLED, "d1": Param(0.0), "d2": Param(1.0), "n": Param(2.0)}, {**FIBER, **MAT_AXIS})
_register("uncoupled fiber-entropy-chain", "uncoupled", "fibres:FiberEntropyChain",
          {**UNCOUPLED, **_ENTROPY, "n_term": Param(30, kind="int", gt=3, curve=False)}, {**FIBER, **MAT_AXIS})
_CFD_FIBRES["fiber"] += (("fiber-CDF", "fibres:FiberCDF", {"E": Param(0.0, ge=0.0)}),)
_CFD_FIBRES["uncoupled fiber"] += (("fiber-CDF-uncoupled", "fibres:FiberCDF", {"E": Param(0.0, ge=0.0)}),)
_CFD_CDF = {"cdf": Prop(("cdf",))}
for _cat, _fibres in _CFD_FIBRES.items():
    for _name, _impl, _params in _fibres:
        _register(_name, _cat, _impl, _params, _CFD_CDF if _name.startswith("fiber-CDF") else None)
_CFD_PROPS = {"distribution": Prop(("distribution",)), "scheme": Prop(("fiber integration",)), **MAT_AXIS}
_register("continuous fiber distribution", "elastic", "cfd:ContinuousFibreDistribution", DENSITY,
          {"fibers": Prop(("fiber",)), **_CFD_PROPS})
_register("continuous fiber distribution uncoupled", "uncoupled", "cfd:ContinuousFibreDistribution", UNCOUPLED,
          {"fibers": Prop(("uncoupled fiber",)), **_CFD_PROPS})
# FEBioMech/FEFiberDensityDistribution.cpp (evaluated by cfd.density)
for _name, _params in (("spherical", {}), ("circular", {}),
                       ("ellipsoidal", {"spa": Param((1.0, 1.0, 1.0), kind="vec3", curve=False)}),
                       ("elliptical", {"spa1": Param(1.0, ge=0.0), "spa2": Param(1.0, ge=0.0)}),
                       ("von-Mises-3d", {"b": Param(0.0, ge=0.0)}), ("von-Mises-2d", {"b": Param(0.0, ge=0.0)}),
                       ("von-Mises-3d-two-axisym", {"b": Param(0.0, ge=0.0), "cosg": Param(1.0, ge=0.0, le=1.0)})):
    _register(_name, "distribution", "cfd:density", _params)
_register("structure-tensor", "distribution", "cfd:density",
          {"spd": Param((1.0, 1.0, 1.0, 0.0, 0.0, 0.0), kind="mat3ds", curve=False)})
# FEBioMech/FEFiberIntegration*.cpp (cfd.SCHEMES; the rules' tables: fibre_rules.json.gz)
# FEBioMech/FEEllipsoidalFiberDistribution.cpp: the older, self-contained distributions (efd.py)
_register("ellipsoidal fiber distribution", "elastic", "efd:EllipsoidalFiberDistribution", {**DENSITY, **_EFDP},
          MAT_AXIS)
_register("spherical fiber distribution", "elastic", "efd:SphericalFiberDistribution",
          {**DENSITY, "alpha": Param(0.0, ge=0.0), "beta": Param(2.0, ge=2.0), "ksi": Param(0.0, ge=0.0)}, MAT_AXIS)
_register("ellipsoidal fiber distribution (old)", "elastic", "efd:EllipsoidalFiberDistributionOld",
          {**DENSITY, **_EFDP})
_register("fibers-3d-gauss", "fiber integration", "cfd:GaussRule",
          {"nph": Param(5, kind="int", gt=0, curve=False), "nth": Param(10, kind="int", gt=0, curve=False)})
_register("fibers-3d-gkt", "fiber integration", "cfd:GaussRule",
          {"nph": Param(7, kind="int", curve=False), "nth": Param(31, kind="int", curve=False)})
_register("fibers-3d-geodesic", "fiber integration", "cfd:SphereTable",
          {"resolution": Param("low", kind="str", curve=False)})
_register("fibers-3d-fei", "fiber integration", "cfd:SphereTable", {"resolution": Param("", kind="str", curve=False)})
_register("fibers-2d-trapezoidal", "fiber integration", "cfd:Trapezoidal",
          {"nth": Param(12, kind="int", gt=0, curve=False)})


def info(type_name: str, category: str | tuple[str, ...] | None = None) -> ClassInfo | None:
    """The class of a name (its first registration), or of a name in one of the categories given."""
    if category is None:
        return CLASSES.get(type_name)
    for c in (category,) if isinstance(category, str) else category:
        ci = BY_CATEGORY.get((c, type_name))
        if ci is not None:
            return ci
    return None


def kernel_laws() -> dict[str, ClassInfo]:
    """The laws of the numba fast path, kind -> class, in law-code order."""
    laws = sorted((c for c in CLASSES.values() if c.kernel is not None and c.kernel.code is not None),
                  key=lambda c: c.kernel.code)
    return {c.kernel.kind: c for c in laws}


def known(category: str) -> list[str]:
    return sorted(n for c, n in BY_CATEGORY if c == category)
