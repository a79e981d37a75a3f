"""Verification of the numpy material laws (materials/registry.py), as test_solver_physics verifies the tongue
laws: each law's stress derives from its strain energy (finite differences), its tangent is the linearisation
of its stress (the FD Oldroyd rate of τ = Jσ equals J𝕔:d), it is objective (σ(RF) = RσRᵀ, 𝕔 rotates) and
the reference state is stress free. Uncoupled laws are checked with their U(J) added (k of the case).

Every case is a material as the deck reader builds it (type, parameters, properties), so a law enters this
file with one line in CASES.
"""

from __future__ import annotations

import numpy as np
import pytest
from _fixtures import node

from tonguepipe.solver.fe_model import MatNode
from tonguepipe.solver.materials import uncoupled
from tonguepipe.solver.materials.base import Placement, Points, StepContext
from tonguepipe.solver.materials.build import Builder
from tonguepipe.solver.materials.tensors import I3, ddot4

RNG = np.random.default_rng(18)


def vec(x, y, z) -> MatNode:
    return node("vector", vector=(x, y, z))


def angles(theta, phi, tag="mat_axis") -> MatNode:
    n = node("angles", theta=theta, phi=phi)
    n.tag = tag
    return n


def cfd(fibre, params, distribution, scheme, uncoupled=False, axis=False) -> MatNode:
    """A continuous fibre distribution (its fibres, density and scheme as (type, params))."""
    props = {"fibers": [node(fibre, **params)], "distribution": [node(distribution[0], **distribution[1])],
             "scheme": [node(scheme[0], **scheme[1])]}
    if axis:
        props["mat_axis"] = [angles(30.0, 60.0)]
    if uncoupled:
        return node("continuous fiber distribution uncoupled", props, k=5.0)
    return node("continuous fiber distribution", props)


CASES = {
    "Ogden": node("Ogden", k=20.0, c1=0.6, m1=2.5, c2=-0.2, m2=-1.5, c3=0.1, m3=4.0),
    "Ogden unconstrained": node("Ogden unconstrained", cp=5.0, c1=0.6, m1=2.5, c2=0.3, m2=-2.0),
    "Mooney-Rivlin (law)": node("Mooney-Rivlin", k=10.0, c1=0.4, c2=0.1),
    "neo-Hookean (law)": node("neo-Hookean", E=1.0, v=0.3),
    "trans iso Mooney-Rivlin (law, angles fibre)": node(
        "trans iso Mooney-Rivlin", {"fiber": [angles(30.0, 60.0, "fiber")]}, k=10.0, c1=0.4, c2=0.1, c3=0.2,
        c4=3.0, c5=4.0, lam_max=1.1),
    "Veronda-Westmann": node("Veronda-Westmann", k=10.0, c1=0.3, c2=1.5),
    "Arruda-Boyce": node("Arruda-Boyce", k=10.0, mu=0.5, N=4.0),
    "Holmes-Mow": node("Holmes-Mow", E=1.0, v=0.3, beta=1.5),
    "uncoupled Holmes-Mow": node("uncoupled Holmes-Mow", k=10.0, mu=0.4, beta=1.2),
    # FEYeoh's stress misses the factor i+1 of ∂W̃/∂Ĩ1 beyond c1 (we reproduce FEBio): c1, c2 only here
    "Yeoh (c1 only: FEBio's stress)": node("Yeoh", k=10.0, c1=0.5),
    "orthotropic elastic": node("orthotropic elastic", {"mat_axis": [angles(30.0, 70.0)]}, E1=1.0, E2=2.0,
                                E3=3.0, G12=0.6, G23=0.5, G31=0.4, v12=0.3, v23=0.2, v31=0.1),
    "Fung orthotropic": node("Fung orthotropic", {"mat_axis": [angles(10.0, 80.0)]}, k=20.0, E1=1.0, E2=1.5,
                             E3=1.2, G12=0.6, G23=0.5, G31=0.4, v12=0.2, v23=0.2, v31=0.2, c=1.0),
    "Fung-ortho-compressible": node("Fung-ortho-compressible", E1=1.0, E2=1.5, E3=1.2, G12=0.6, G23=0.5,
                                    G31=0.4, v12=0.2, v23=0.2, v31=0.2, c=1.0, k=5.0),
    "isotropic elastic": node("isotropic elastic", E=1.0, v=0.3),
    "isotropic Hencky (stress)": node("isotropic Hencky", E=1.0, v=0.3),
    "coupled trans-iso Mooney-Rivlin": node("coupled trans-iso Mooney-Rivlin", {"fiber": [vec(1.0, 0.5, 0.2)]},
                                            c1=0.4, c2=0.1, c3=0.2, c4=3.0, c5=4.0, lam_max=1.2, k=5.0),
    "trans iso Veronda-Westmann": node(
        "trans iso Veronda-Westmann", {"fiber": [angles(20.0, 50.0, "fiber")]}, k=10.0, c1=0.4, c2=1.1, c3=0.2,
        c4=3.0, c5=4.0, lam_max=1.1),
    "fiber-exp-linear": node("fiber-exp-linear", {"fiber": [vec(1.0, 0.3, 0.0)]}, c3=0.3, c4=4.0, c5=5.0,
                             **{"lambda": 1.15}),
    "uncoupled fiber-exp-linear": node("uncoupled fiber-exp-linear", {"fiber": [angles(40.0, 80.0, "fiber")]},
                                       k=5.0, c3=0.0, c4=4.0, c5=5.0, **{"lambda": 1.1}),
    "solid mixture (neo-Hookean + fiber-exp-linear, mat_axis)": node(
        "solid mixture", {"solid": [node("neo-Hookean", E=1.0, v=0.3),
                                    node("fiber-exp-linear", {"fiber": [vec(1.0, 0.0, 0.0)]}, c3=0.3, c4=4.0,
                                         c5=5.0, **{"lambda": 1.15})],
                          "mat_axis": [angles(30.0, 60.0)]}),
    "uncoupled solid mixture (MR + uncoupled fiber-exp-linear)": node(
        "uncoupled solid mixture", {"solid": [node("Mooney-Rivlin", c1=0.3, c2=0.1),
                                              node("uncoupled fiber-exp-linear", {"fiber": [vec(0.0, 1.0, 1.0)]},
                                                   c3=0.2, c4=3.0, c5=4.0, **{"lambda": 1.2})]}, k=8.0),
    "prescribed uniaxial active contraction": node("prescribed uniaxial active contraction",
                                                   {"mat_axis": [angles(0.0, 90.0)]}, T0=0.5),
    "prescribed trans iso active contraction": node("prescribed trans iso active contraction", T0=0.5),
    "uncoupled prescribed isotropic active contraction": node("uncoupled prescribed isotropic active contraction",
                                                              k=5.0, T0=0.5),
    "kinematic growth (area)": node("kinematic growth", {"elastic": [node("neo-Hookean", **{"E": 1.0, "v": 0.3})],
                                                         "growth": [node("area growth", {"fiber": [vec(0, 0, 1)]},
                                                                         multiplier=1.3)]}),
    "orthotropic CLE": node("orthotropic CLE", {"mat_axis": [angles(20.0, 70.0)]}, lp11=2.0, lm11=0.2, lp22=1.0,
                            lm22=0.1, lp33=1.0, lm33=0.1, l12=0.1, l23=0.1, l31=0.1, mu1=0.2, mu2=0.1, mu3=0.1),
    "cubic CLE": node("cubic CLE", lp1=1.0, lm1=0.2, l2=0.1, mu=0.2),
    "EFD Mooney-Rivlin": node("EFD Mooney-Rivlin", k=10.0, c1=0.5, c2=0.1, beta=(3.0, 3.0, 3.0), ksi=(3.0, 20.0, 20.0)),
    "EFD Veronda-Westmann": node("EFD Veronda-Westmann", k=10.0, c1=0.5, c2=0.5, beta=(3.0, 4.0, 5.0),
                                 ksi=(3.0, 2.0, 1.0)),
    "natural neo-Hookean": node("natural neo-Hookean", E=2.0, v=0.3),
    "2D trans iso Mooney-Rivlin": node("2D trans iso Mooney-Rivlin", {"fiber": [vec(0.3, 0.2, 1.0)]}, k=10.0,
                                       c1=0.5, c2=0.1, w=(1.0, 2.0), c3=0.8, c4=5.0, c5=10.0, lam_max=1.2),
    "prestrain elastic (in-situ stretch)": node("prestrain elastic", {
        "elastic": [node("coupled trans-iso Mooney-Rivlin", {"fiber": [vec(1.0, 1.0, 0.0)]}, c1=1.0, c2=0.2, c3=0.5,
                         c4=5.0, c5=20.0, lam_max=1.1, k=10.0)],
        "prestrain": [node("in-situ stretch", stretch=1.05, isochoric=True)]}),
    "prestrain elastic (gradient)": node("prestrain elastic", {
        "elastic": [node("neo-Hookean", E=1.0, v=0.3)],
        "prestrain": [node("prestrain gradient", ramp=0.7, F0=(1.04, -0.01, 0.0, 0.05, 0.98, 0.003, 0.02, 0.0, 0.99))]}),
    "uncoupled prestrain elastic": node("uncoupled prestrain elastic", {
        "elastic": [node("Mooney-Rivlin", c1=1.0, c2=0.2, k=10.0)],
        "prestrain": [node("prestrain gradient", F0=(1.04, -0.01, 0.0, 0.05, 0.98, 0.003, 0.02, 0.0, 0.99))]},
        k=10.0),
    # Blemker's active muscle: p1 = 0 has a closed-form energy; p1 > 0 (the passive fibre's toe and linear parts)
    "muscle material": node("muscle material", {"fiber": [vec(1.0, 0.4, 0.2)]}, k=10.0, g1=0.3, g2=0.5, g3=0.2,
                            p1=0.0, p2=3.0, Lofl=1.05, smax=0.4, lam_max=1.3, activation=0.6),
    "muscle material (passive fibre)": node("muscle material", {"fiber": [angles(30.0, 60.0, "fiber")]}, k=10.0,
                                            g1=0.3, g2=0.5, g3=0.2, p1=0.05, p2=3.0, Lofl=0.95, smax=0.4,
                                            lam_max=1.1, activation=0.6),
    # issue 30a: further elastic and uncoupled laws and fibres
    "coupled Mooney-Rivlin": node("coupled Mooney-Rivlin", c1=0.4, c2=0.15, k=5.0),
    "coupled Veronda-Westmann": node("coupled Veronda-Westmann", c1=0.3, c2=1.2, k=5.0),
    "St.Venant-Kirchhoff": node("St.Venant-Kirchhoff", E=1.0, v=0.3),
    "incomp neo-Hookean": node("incomp neo-Hookean", G=0.7, k=10.0),
    "neo-Hookean AD": node("neo-Hookean AD", E=1.0, v=0.3),
    # fibres on I_n: a fibre in tension at these random states (the scale keeps I_n − 1 away from 0)
    "fiber-exp-pow": node("fiber-exp-pow", {"fiber": [vec(1.0, 0.3, 0.0)]}, alpha=0.5, beta=2.5, ksi=0.8,
                          mu=0.3, lam0=1.0),
    "fiber-exp-pow (alpha 0, lam0 > 1)": node("fiber-exp-pow", {"fiber": [vec(0.0, 1.0, 0.2)]}, alpha=0.0,
                                              beta=3.0, ksi=0.8, mu=0.0, lam0=1.02),
    "fiber-exp-pow-uncoupled": node("fiber-exp-pow-uncoupled", {"fiber": [angles(30.0, 70.0, "fiber")]}, k=5.0,
                                    alpha=0.4, beta=2.2, ksi=0.6, mu=0.2),
    "Holzapfel-Gasser-Ogden": node("Holzapfel-Gasser-Ogden", {"mat_axis": [angles(20.0, 70.0)]}, k=10.0, c=0.5,
                                   k1=2.0, k2=1.5, kappa=0.1, gamma=30.0),
    "HGO unconstrained": node("HGO unconstrained", {"mat_axis": [angles(40.0, 60.0)]}, c=0.5, k1=2.0, k2=1.5,
                              kappa=0.2, gamma=25.0, k=8.0),
    "fiber-exponential-power-law": node("fiber-exponential-power-law", {"fiber": [vec(1.0, 0.3, 0.0)]}, alpha=0.5,
                                        beta=2.5, ksi=0.8, mu=0.3, lam0=1.0),
    "fiber-exponential-power-law-uncoupled": node("fiber-exponential-power-law-uncoupled",
                                                  {"fiber": [vec(0.3, 1.0, 0.0)]}, k=5.0, alpha=0.4, beta=2.2,
                                                  ksi=0.6, mu=0.2),
    "scaled elastic": node("scaled elastic", {"solid": [node("coupled Mooney-Rivlin", c1=0.4, c2=0.15, k=5.0)]},
                           scale=0.6),
    "scaled uncoupled": node("scaled uncoupled", {"solid": [node("Mooney-Rivlin", c1=0.4, c2=0.1, k=1.0)]}, k=10.0,
                             scale=0.3),
    "trace-free neo-Hookean": node("trace-free neo-Hookean", mu=0.8),
    "Gent": node("Gent", k=10.0, G=0.7, Jm=2.5),
    "compressible Gent": node("compressible Gent", G=0.7, K=3.0, Jm=2.5),
    "prescribed fiber active contraction": node("prescribed fiber active contraction",
                                                {"fiber": [vec(1.0, 0.4, 0.1)]}, T0=0.3),
    "uncoupled prescribed fiber active contraction": node("uncoupled prescribed fiber active contraction",
                                                          k=5.0, T0=0.3, fiber=(0.2, 1.0, 0.0)),
    "uncoupled active contraction": node("uncoupled active contraction", {"mat_axis": [angles(30.0, 70.0)]},
                                         k=5.0, Tmax=0.5, ca0=4.35, camax=4.35, beta=4.75, l0=1.58, refl=2.04),
    "fiber-pow": node("fiber-pow", {"fiber": [vec(1.0, 0.5, 0.5)]}, ksi=0.8, beta=2.5),
    "fiber-natural-NH": node("fiber-natural-NH", {"fiber": [vec(0.5, 1.0, 0.2)]}, ksi=0.9, lam0=1.01),
    "fiber-NH": node("fiber-NH", {"fiber": [vec(1.0, 0.0, 1.0)]}, mu=0.7),
    "fiber-NH-uncoupled": node("fiber-NH-uncoupled", {"fiber": [vec(0.2, 1.0, 0.0)]}, k=5.0, mu=0.7),
    # issue 30e: the remaining elastic and uncoupled laws
    "Arruda-Boyce unconstrained": node("Arruda-Boyce unconstrained", ksi=0.5, N=8.0, kappa=5.0),
    "Arruda-Boyce unconstrained (5 terms)": node("Arruda-Boyce unconstrained", ksi=0.5, N=3.0, n_term=5,
                                                 kappa=2.0),
    "isotropic Lee-Sacks": node("isotropic Lee-Sacks", c0=0.5, c1=0.3, c2=1.5, k=5.0),
    "isotropic Lee-Sacks (tangent_scale 0.5)": node("isotropic Lee-Sacks", c0=0.5, c1=0.3, c2=1.5, k=5.0,
                                                    tangent_scale=0.5),
    "uncoupled isotropic Lee-Sacks": node("uncoupled isotropic Lee-Sacks", k=10.0, c0=0.5, c1=0.3, c2=1.5),
    "coupled trans-iso Veronda-Westmann": node("coupled trans-iso Veronda-Westmann", {"fiber": [vec(1.0, 0.5, 0.2)]},
                                               c1=0.3, c2=1.2, c3=0.2, c4=3.0, c5=4.0, k=5.0, **{"lambda": 1.2}),
    "polynomial": node("polynomial", c10=0.3, c01=0.1, c11=0.05, c20=0.1, c02=0.05, c21=0.02, c12=0.01, c22=0.01,
                       D1=2.0, D2=1.0),
    "neo-Hookean transiso": node("neo-Hookean transiso", {"mat_axis": [angles(30.0, 60.0)]}, Ep=1.0, Ez=2.0,
                                 vp=0.3, vz=0.25, gz=0.5),
    # W as a math expression (symbolic derivatives); c2, c3 stand for a deck's add_param
    "hyperelastic": node("hyperelastic", W="mu = 0.4; lam = 0.6; mu*((I1-3)/2 - ln(J)) + lam*ln(J)^2/2"
                                           " + c2*(I2-3) - 4*c2*ln(J) + c3*(I1-3)*(I2-3) + 0.01*(exp(0.5*(I1-3)) - 0.5*(I1-3))",
                         c2=0.05, c3=0.02),
    # FEBio's coupled tangent leaves out W_1J, W_2J: with a term in I1 and J together it is not the linearisation
    "hyperelastic (W_1J: FEBio's tangent)": node("hyperelastic", W="0.3*(I1-3)*J - 0.6*ln(J) + 2*(J-1)^2"),
    "uncoupled hyperelastic": node("uncoupled hyperelastic", W="c1*(I1-3) + c2*(I2-3) + c3*(I1-3)^2 + "
                                                               "0.02*sqrt(I2)*I1", k=10.0, c1=0.3, c2=0.05, c3=0.1),
    "trans-iso hyperelastic": node("trans-iso hyperelastic", {"fiber": [vec(1.0, 0.5, 0.2)]},
                                   W="mu = 0.4; mu*((I1-3)/2 - ln(J)) + 0.3*ln(J)^2 + c4*(I4-1)^2 + c5*(I5-I4^2)",
                                   c4=0.5, c5=0.1),
    "uncoupled trans-iso hyperelastic": node("uncoupled trans-iso hyperelastic", {"fiber": [vec(0.2, 1.0, 0.5)]},
                                             W="c1*(I1-3) + 0.05*(I2-3) + c4*(I4-1)^2 + 0.1*(I5-I4^2)", k=10.0,
                                             c1=0.3, c4=0.5),
    "2D trans iso Veronda-Westmann": node("2D trans iso Veronda-Westmann", {"mat_axis": [angles(30.0, 60.0)]},
                                          k=10.0, c1=0.3, c2=1.2, w=(1.0, 2.0), c3=0.2, c4=4.0, c5=5.0,
                                          lam_max=1.15),
    "Shenoy": node("Shenoy", mu=0.5, k=5.0, Ef=3.0, lam_c=1.07, lam_t=0.1, n=3.0, m=1.5),
    "trans iso MR-Estrada": node("trans iso MR-Estrada", {"fiber": [vec(1.0, 0.5, 0.2)]}, k=10.0, c1=0.4, c2=0.1,
                                 c3=0.2, c4=3.0, c5=4.0, lam_max=1.1),
    "tendon material": node("tendon material", {"fiber": [vec(1.0, 0.5, 0.2)]}, k=10.0, g1=0.2, g2=0.3, l1=0.1,
                            l2=5.0, lam_max=1.15),
    "PRLig": node("PRLig", {"mat_axis": [angles(30.0, 60.0)]}, c1=0.2, c2=5.0, mu=0.5, v0=0.3, m=1.5, k=2.0),
    "TC nonlinear orthotropic": node("TC nonlinear orthotropic", {"mat_axis": [angles(30.0, 60.0)]}, k=10.0, c1=0.3,
                                     c2=0.05, beta=(2.5, 3.0, 2.2), ksi=(0.5, 0.3, 0.4)),
    "fiber neo-Hookean (passive)": node("fiber neo-Hookean", E=1.0, v=0.3),
    "fiber neo-Hookean (active)": node("fiber neo-Hookean", {"mat_axis": [angles(30.0, 60.0)]}, E=1.0, v=0.3,
                                       a=(1.0, 0.5, 2.0), active_contraction=0.002),
    "Mooney-Rivlin von Mises Fibers": node("Mooney-Rivlin von Mises Fibers", {"mat_axis": [angles(30.0, 60.0)]},
                                           k=10.0, c1=0.3, c2=0.05, c3=0.2, c4=5.0, c5=4.0, lam_max=1.2, kf=2.0,
                                           tp=0.3, gipt=20, vmc=2, var_n=1.5),
    "lung": node("lung", E=1.0, v=0.3, c1=0.2, c3=0.5, d1=3.0, d3=3.0),
    "HGO-coronary": node("HGO-coronary", {"fiber": [vec(1.0, 0.5, 0.2)]}, k=10.0, rho=0.4, k1=0.3, k2=2.0),
    # R and T as the deck reader puts the global constants into the law's parameters
    "perfect osmometer": node("perfect osmometer", phiw0=0.8, iosm=320.0, bosm=300.0, R=8.314e-6, T=298.0),
    "Donnan equilibrium": node("Donnan equilibrium", phiw0=0.8, cF0=100.0, bosm=300.0, Phi=0.9, R=8.314e-6, T=298.0),
    "Donnan equilibrium (phis0)": node("Donnan equilibrium", phiw0=0.8, phis0=0.3, cF0=100.0, bosm=300.0,
                                       R=8.314e-6, T=298.0),
    "osmotic virial expansion": node("osmotic virial expansion", phiw0=0.8, cr=100.0, c1=1e-4, c2=2e-6, c3=1e-9),
    "EFD neo-Hookean (new)": node("EFD neo-Hookean (new)", E=1.0, v=0.3, beta=(2.5, 3.0, 3.5), ksi=(0.3, 0.2, 0.1)),
    "EFD neo-Hookean": node("EFD neo-Hookean", E=1.0, v=0.3, beta=(2.5, 3.0, 3.5), ksi=(0.3, 0.2, 0.1)),
    "EFD Donnan equilibrium": node("EFD Donnan equilibrium", phiw0=0.8, cF0=100.0, bosm=300.0, Phi=1.0,
                                   beta=(2.5, 3.0, 3.5), ksi=(0.3, 0.2, 0.1), R=8.314e-6, T=298.0),
    # issue 30c: continuous fibre distributions (each fibre law, density and scheme at least once)
    "CFD fiber-exp-pow, von-Mises-3d, geodesic": cfd("fiber-exp-pow", dict(alpha=0.5, beta=2.5, ksi=0.8, mu=0.1),
                                                     ("von-Mises-3d", dict(b=3.0)),
                                                     ("fibers-3d-geodesic", dict(resolution="low")), axis=True),
    "CFD fiber-NH, ellipsoidal, fei 60": cfd("fiber-NH", dict(mu=0.7), ("ellipsoidal", dict(spa=(1.0, 2.0, 0.5))),
                                             ("fibers-3d-fei", dict(resolution="60"))),
    "CFD fiber-pow, spherical, fei 74": cfd("fiber-pow", dict(ksi=0.8, beta=2.5), ("spherical", {}),
                                            ("fibers-3d-fei", dict(resolution="74"))),
    "CFD fiber-exp-linear, two-axisym, geodesic high": cfd(
        "fiber-exp-linear", {"c3": 0.3, "c4": 4.0, "c5": 5.0, "lambda": 1.1},
        ("von-Mises-3d-two-axisym", dict(b=2.0, cosg=0.8)), ("fibers-3d-geodesic", dict(resolution="high"))),
    "CFD fiber-natural-NH, von-Mises-2d, trapezoidal": cfd("fiber-natural-NH", dict(ksi=0.9, lam0=1.01),
                                                           ("von-Mises-2d", dict(b=1.5)),
                                                           ("fibers-2d-trapezoidal", dict(nth=12)), axis=True),
    "CFD fiber-pow-linear, elliptical, trapezoidal": cfd("fiber-pow-linear", dict(E=2.0, lam0=1.05, beta=3.0),
                                                         ("elliptical", dict(spa1=1.0, spa2=0.5)),
                                                         ("fibers-2d-trapezoidal", dict(nth=9))),
    "CFD uncoupled fiber-exp-pow-uncoupled, circular, trapezoidal": cfd(
        "fiber-exp-pow-uncoupled", dict(alpha=0.4, beta=2.2, ksi=0.6, mu=0.1), ("circular", {}),
        ("fibers-2d-trapezoidal", dict(nth=7)), uncoupled=True, axis=True),
    "CFD uncoupled fiber-NH-uncoupled, von-Mises-3d, geodesic": cfd(
        "fiber-NH-uncoupled", dict(mu=0.7), ("von-Mises-3d", dict(b=1.0)), ("fibers-3d-geodesic", {}),
        uncoupled=True),
    "CFD uncoupled fiber-exp-linear, spherical, fei 34": cfd(
        "uncoupled fiber-exp-linear", {"c3": 0.2, "c4": 3.0, "c5": 4.0, "lambda": 1.15}, ("spherical", {}),
        ("fibers-3d-fei", dict(resolution="34")), uncoupled=True),
    "CFD uncoupled fiber-pow-linear-uncoupled, ellipsoidal, geodesic": cfd(
        "fiber-pow-linear-uncoupled", dict(E=2.0, lam0=1.05, beta=2.5), ("ellipsoidal", dict(spa=(1.0, 0.6, 2.0))),
        ("fibers-3d-geodesic", {}), uncoupled=True),
    "fiber-exp-pow-linear": node("fiber-exp-pow-linear", {"fiber": [vec(1.0, 0.4, 0.2)]}, E=2.0, alpha=0.5,
                                 beta=2.5, lam0=1.06),
    "fiber-exp-pow-linear (alpha 0)": node("fiber-exp-pow-linear", {"fiber": [vec(0.2, 1.0, 0.4)]}, E=2.0,
                                           beta=3.0, lam0=1.04),
    "fiber-entropy-chain": node("fiber-entropy-chain", {"fiber": [vec(1.0, 0.4, 0.2)]}, N=8.0, ksi=0.6, mu=0.2),
    "uncoupled fiber-entropy-chain": node("uncoupled fiber-entropy-chain", {"fiber": [vec(0.3, 0.2, 1.0)]}, k=5.0,
                                          N=6.0, ksi=0.6, n_term=12),
    "CFD fiber-entropy-chain, von-Mises-3d, geodesic": cfd("fiber-entropy-chain", dict(N=8.0, ksi=0.6),
                                                           ("von-Mises-3d", dict(b=1.0)), ("fibers-3d-geodesic", {})),
    "CFD fiber-exp-pow-linear, spherical, fei 74": cfd("fiber-exp-pow-linear", dict(E=2.0, alpha=0.5, beta=2.5,
                                                                                    lam0=1.06),
                                                       ("spherical", {}), ("fibers-3d-fei", dict(resolution="74"))),
    "CFD uncoupled fiber-entropy-chain, spherical, geodesic": cfd("uncoupled fiber-entropy-chain",
                                                                  dict(N=6.0, ksi=0.6), ("spherical", {}),
                                                                  ("fibers-3d-geodesic", {}), uncoupled=True),
    "CFD fiber-NH, structure-tensor, geodesic": cfd("fiber-NH", dict(mu=0.7),
                                                    ("structure-tensor", dict(spd=(1.0, 0.5, 2.0, 0.3, 0.1, -0.2))),
                                                    ("fibers-3d-geodesic", {}), axis=True),
    "ellipsoidal fiber distribution": node("ellipsoidal fiber distribution", {"mat_axis": [angles(30.0, 60.0)]},
                                           ksi=(0.5, 1.0, 2.0), beta=(2.5, 3.0, 2.2)),
    "ellipsoidal fiber distribution (old)": node("ellipsoidal fiber distribution (old)",
                                                 ksi=(0.5, 1.0, 2.0), beta=(2.5, 3.0, 2.2)),
    "spherical fiber distribution": node("spherical fiber distribution", {"mat_axis": [angles(30.0, 60.0)]},
                                         alpha=0.5, beta=2.5, ksi=0.8),
    "fiber-Kiousis-uncoupled": node("fiber-Kiousis-uncoupled", {"fiber": [vec(0.3, 1.0, 0.2)]}, k=5.0, d1=0.7,
                                    d2=1.0, n=3.0),
    "2D fiber neo-Hookean (passive)": node("2D fiber neo-Hookean", E=1.0, v=0.3),
    "2D fiber neo-Hookean": node("2D fiber neo-Hookean", {"mat_axis": [angles(30.0, 60.0)]}, E=1.0, v=0.3,
                                 a=(1.0, 0.5), active_contraction=0.2),
    "active fiber stress": node("active fiber stress", {"mat_axis": [angles(30.0, 60.0)],
                                                       "stl": [node("point", points=((0.5, 0.0), (1.0, 1.0), (1.5, 0.5)))]},
                                smax=0.6, activation=0.5),
    "uncoupled active fiber stress": node("uncoupled active fiber stress", {"mat_axis": [angles(30.0, 60.0)]},
                                          k=5.0, smax=0.6, activation=0.5),
    # the Gauss rules follow C's eigenvectors: FEBio's tangent (and the energy) leave the moving rule out
    "CFD fiber-exp-pow, von-Mises-3d, gkt": cfd("fiber-exp-pow", dict(alpha=0.5, beta=2.5, ksi=0.8),
                                                ("von-Mises-3d", dict(b=3.0)), ("fibers-3d-gkt", dict(nph=11)),
                                                axis=True),
    "CFD uncoupled fiber-NH-uncoupled, spherical, gauss": cfd("fiber-NH-uncoupled", dict(mu=0.7), ("spherical", {}),
                                                              ("fibers-3d-gauss", {}), uncoupled=True),
}
# FEBio's tangent of these is not the linearisation of their stress (reproduced on purpose; see the laws)
MOVING_RULE = {"CFD fiber-exp-pow, von-Mises-3d, gkt", "CFD uncoupled fiber-NH-uncoupled, spherical, gauss"}
INCONSISTENT_TANGENT = {"isotropic Hencky (stress)", "orthotropic CLE", "cubic CLE", "2D trans iso Mooney-Rivlin",
                        "2D trans iso Veronda-Westmann",
                        "trace-free neo-Hookean", "Gent", "uncoupled active contraction",
                        "isotropic Lee-Sacks (tangent_scale 0.5)", "hyperelastic (W_1J: FEBio's tangent)",
                        "fiber neo-Hookean (active)", "Mooney-Rivlin von Mises Fibers", "2D fiber neo-Hookean",
                        *MOVING_RULE}
# ... and of these FEBio's tangent is not even objective (its stress is): FENeoHookeanTransIso's computer-algebra
# Voigt matrix agrees with its stress's linearisation at F = I only; FETCNonlinearOrthotropic keeps one fibre's
# term in three shear components
NON_OBJECTIVE_TANGENT = {"neo-Hookean transiso", "TC nonlinear orthotropic"}
INCONSISTENT_TANGENT |= NON_OBJECTIVE_TANGENT
# (the prescribed active contractions and kinematic growth were listed here too, but at these random states
# their tangents do linearise the stress to 1e-10: the test now checks them like the others)
# ... and these have no reference-state-free stress or energy by design (an active stress, a prestrain)
ACTIVE = {"prescribed uniaxial active contraction", "prescribed trans iso active contraction",
          "uncoupled prescribed isotropic active contraction", "kinematic growth (area)",
          "prestrain elastic (in-situ stretch)", "prestrain elastic (gradient)", "uncoupled prestrain elastic",
          "muscle material", "muscle material (passive fibre)",
          "compressible Gent",     # FECompressibleGentMaterial: σ(I) = G I
          # FEBio's 45-point octant rule has 7-digit directions: some |n0|² exceed 1 by ~1e-7, so σ(I) ~ 1e-9
          "ellipsoidal fiber distribution", "spherical fiber distribution", "2D fiber neo-Hookean",
          "active fiber stress", "uncoupled active fiber stress",
          "prescribed fiber active contraction", "uncoupled prescribed fiber active contraction",
          "uncoupled active contraction", "fiber neo-Hookean (active)",
          "perfect osmometer", "Donnan equilibrium", "Donnan equilibrium (phis0)", "osmotic virial expansion",
          "EFD Donnan equilibrium",
          # FEBio's 7-digit 45-point table has directions with |n0|² = 1 + 3e-8: at F = I those fibres carry ~1e-12
          "EFD neo-Hookean (new)"}


def build(n: MatNode):
    return Builder(lambda lc, t: 1.0).law(n)


def random_F(scale=0.2):
    while True:
        F = I3 + scale * RNG.standard_normal((3, 3))
        if np.linalg.det(F) > 0.3:
            return F


def total(law, n, F, want_c=True):
    """σ and 𝕔 of the displacement formulation (the pressure of an uncoupled law with the case's k)."""
    F = np.asarray(F)[None] if np.ndim(F) == 2 else F
    mp = Points(F, place=Placement(X0=np.zeros((len(F), 3)), Xe=np.zeros((len(F), 8, 3))))
    s, c = law.stress_tangent(mp, want_c)
    if law.uncoupled:
        k = n.params["k"][0]
        J = np.linalg.det(F)
        if want_c:
            s, c = uncoupled.add_pressure(s, c, J, k, 0)
        else:
            s = s + uncoupled.dU(J, k, 0)[:, None, None] * I3
    return s, c


def energy(law, n, F):
    mp = Points(F[None], place=Placement(X0=np.zeros((1, 3)), Xe=np.zeros((1, 8, 3))))
    w = law.energy(mp)[0]
    if law.uncoupled:
        w = w + uncoupled.U(np.linalg.det(F), n.params["k"][0], 0)
    return float(w)


#: Laws FEBio defines by their stress, with no strain energy (their stress and tangent are checked below).
NO_ENERGY = {"2D trans iso Mooney-Rivlin", "coupled trans-iso Mooney-Rivlin", "cubic CLE", "kinematic growth (area)",
             "orthotropic CLE", "prescribed trans iso active contraction", "prescribed uniaxial active contraction",
             "prestrain elastic (gradient)", "prestrain elastic (in-situ stretch)",
             "uncoupled prescribed isotropic active contraction", "uncoupled prestrain elastic", "Gent",
             "muscle material (passive fibre)", "compressible Gent", "prescribed fiber active contraction",
             "uncoupled prescribed fiber active contraction", "uncoupled active contraction",
             "Arruda-Boyce unconstrained", "Arruda-Boyce unconstrained (5 terms)", "neo-Hookean transiso",
             "2D trans iso Veronda-Westmann", "Shenoy", "tendon material", "PRLig", "fiber neo-Hookean (active)",
             "Mooney-Rivlin von Mises Fibers", "perfect osmometer",
             "Donnan equilibrium", "Donnan equilibrium (phis0)", "osmotic virial expansion",
             "EFD neo-Hookean (new)", "EFD neo-Hookean", "EFD Donnan equilibrium",
             "2D fiber neo-Hookean (passive)", "2D fiber neo-Hookean", "active fiber stress",
             "uncoupled active fiber stress"}


@pytest.mark.parametrize("name", sorted(NO_ENERGY))
def test_laws_without_an_energy_say_so(name):
    with pytest.raises(NotImplementedError):
        energy(build(CASES[name]), CASES[name], I3)


#: FEBio's energy of the entropy chain uses another approximation of the inverse Langevin function than its
#: stress (and the uncoupled one evaluates it on C): the stress is not its derivative, and must not become it
APPROXIMATE_ENERGY = {"fiber-entropy-chain", "uncoupled fiber-entropy-chain",
                      "CFD fiber-entropy-chain, von-Mises-3d, geodesic",
                      "CFD uncoupled fiber-entropy-chain, spherical, geodesic"}


def _energy_gap(name):
    """The largest relative gap, over three random F, between σ and the FD derivative of the energy."""
    n = CASES[name]
    law = build(n)
    h = 1e-6
    gaps = []
    for _ in range(3):
        F = random_F()
        dW = np.empty((3, 3))
        for i in range(3):
            for j in range(3):
                E = np.zeros((3, 3))
                E[i, j] = h
                dW[i, j] = (energy(law, n, F + E) - energy(law, n, F - E)) / (2 * h)
        sigma_fd = dW @ F.T / np.linalg.det(F)
        sigma = total(law, n, F, want_c=False)[0][0]
        gaps.append(np.abs(sigma - sigma_fd).max() / max(1.0, np.abs(sigma).max()))
    return max(gaps)


@pytest.mark.parametrize("name", sorted(APPROXIMATE_ENERGY))
def test_febios_approximate_energies_stay_approximate(name):
    assert _energy_gap(name) > 1e-6


@pytest.mark.parametrize("name", sorted(set(CASES) - NO_ENERGY - MOVING_RULE - APPROXIMATE_ENERGY))
def test_stress_derives_from_energy(name):
    n = CASES[name]
    law = build(n)
    h = 1e-6
    for _ in range(3):
        F = random_F()
        dW = np.empty((3, 3))
        for i in range(3):
            for j in range(3):
                E = np.zeros((3, 3))
                E[i, j] = h
                dW[i, j] = (energy(law, n, F + E) - energy(law, n, F - E)) / (2 * h)
        sigma_fd = dW @ F.T / np.linalg.det(F)
        sigma = total(law, n, F, want_c=False)[0][0]
        np.testing.assert_allclose(sigma, sigma_fd, atol=1e-7 * max(1.0, np.abs(sigma).max()))


@pytest.mark.parametrize("name", sorted(CASES))
def test_tangent_is_the_linearisation_of_the_stress(name):
    """Consistent laws: c linearises τ. The INCONSISTENT_TANGENT laws reproduce FEBio's tangent, which is not
    the linearisation: for them the gap must be there (a law made consistent by mistake would fail)."""
    n = CASES[name]
    law = build(n)
    h = 1e-6
    gaps = []
    for _ in range(3):
        F = random_F()
        s, c = total(law, n, F)
        s, c = s[0], c[0]
        J = np.linalg.det(F)
        tau = J * s
        l = RNG.standard_normal((3, 3))
        Fp, Fm = (I3 + h * l) @ F, (I3 - h * l) @ F
        dtau = (np.linalg.det(Fp) * total(law, n, Fp, False)[0][0]
                - np.linalg.det(Fm) * total(law, n, Fm, False)[0][0]) / (2 * h)
        lhs = dtau - l @ tau - tau @ l.T
        rhs = J * ddot4(c, 0.5 * (l + l.T))
        gaps.append(np.abs(lhs - rhs).max() / max(1.0, np.abs(lhs).max()))
    if name in INCONSISTENT_TANGENT:
        assert max(gaps) > 1e-6, f"{name}: FEBio's inconsistent tangent is no longer reproduced"
    else:
        assert max(gaps) <= 1e-6, name


@pytest.mark.parametrize("name", sorted(CASES))
def test_objectivity_and_stress_free_reference(name):
    n = CASES[name]
    law = build(n)
    F = random_F()
    R, _ = np.linalg.qr(RNG.standard_normal((3, 3)))
    R *= np.sign(np.linalg.det(R))
    s, c = total(law, n, F)
    sr, cr = total(law, n, R @ F)
    np.testing.assert_allclose(sr[0], R @ s[0] @ R.T, atol=1e-10 * np.abs(s).max())
    c_rotated = np.einsum("ia,jb,kc,ld,abcd->ijkl", R, R, R, R, c[0])
    if name in NON_OBJECTIVE_TANGENT:
        assert np.abs(cr[0] - c_rotated).max() > 1e-6 * np.abs(c).max(), f"{name}: FEBio's tangent is no longer reproduced"
    else:
        np.testing.assert_allclose(cr[0], c_rotated, atol=1e-10 * np.abs(c).max())
    if name not in ACTIVE:
        s0 = total(law, n, I3, want_c=False)[0]
        assert np.abs(s0).max() < 1e-12


def test_2d_trans_iso_is_mooney_rivlin_plus_a_weighted_fan_of_fibres():
    """FE2DTransIsoMooneyRivlin's 12 in-plane fibres each act as trans iso Mooney-Rivlin's exp-linear fibre
    (σ̃ = MR + Σ w_n σ̃_f(a0_n)/Σ w_n, a0_n ⊥ r, unit); its tangent is that sum's linearisation without the
    fibres' −(2/3)(σ̃_f⊗I + I⊗σ̃_f) term (FEBio's, reproduced)."""
    from tonguepipe.solver.materials import mooney_rivlin, trans_iso, trans_iso_2d
    from tonguepipe.solver.materials.tensors import dyad

    law = build(CASES["2D trans iso Mooney-Rivlin"])
    r = np.array([[0.3, 0.2, 1.0]]) / np.linalg.norm([0.3, 0.2, 1.0])
    a0s = trans_iso_2d.reference_fibres(r)
    for a0 in a0s:
        assert abs(np.linalg.norm(a0) - 1) < 1e-15 and abs(float(a0[0] @ r[0])) < 1e-15
    w = law._weights()
    for _ in range(3):
        F = random_F(0.15)[None]
        s, c = law.stress_tangent(Points(F), True)
        parts = [trans_iso.fibre_dev(F, a0, 0.8, 5.0, 10.0, 1.2) for a0 in a0s]
        sf = sum(wn * p[0] for wn, p in zip(w, parts, strict=True)) / sum(w)
        cf = sum(wn * p[1] for wn, p in zip(w, parts, strict=True)) / sum(w)
        np.testing.assert_allclose(s, mooney_rivlin.dev_stress(F, 0.5, 0.1) + sf, atol=1e-14 * np.abs(s).max())
        Ib = np.broadcast_to(I3, sf.shape)
        c_ref = mooney_rivlin.dev_tangent(F, 0.5, 0.1) + cf + 2.0 / 3.0 * (dyad(sf, Ib) + dyad(Ib, sf))
        np.testing.assert_allclose(c, c_ref, atol=1e-13 * np.abs(c).max())


def test_muscle_fibre_force_curves_and_their_derivatives():
    """muscle material's fibre force smax (Fp + α Fa)/Lofl over every branch (below 0.4 Lofl, the ascending,
    plateau and descending limbs of Fa, above 1.6 Lofl; Fp's toe and linear parts): continuous, its derivative
    the finite difference of it, 1 at the optimal length, and zero outside (0.4, 1.6) Lofl without passive fibre."""
    from tonguepipe.solver.materials.muscle import fibre_force

    L, smax = 1.05, 0.3
    lat = np.linspace(0.3, 1.9, 1601) * L
    lat = lat[np.min(np.abs(lat[:, None] / L - np.array([0.4, 0.6, 1.0, 1.4, 1.6, 1.2 / L])), axis=1) > 1e-4]
    f, df = fibre_force(lat, 0.02, 6.0, L, 1.2, 0.7, smax)
    h = 1e-7
    fd = (fibre_force(lat + h, 0.02, 6.0, L, 1.2, 0.7, smax)[0] - fibre_force(lat - h, 0.02, 6.0, L, 1.2, 0.7, smax)[0]) / (2 * h)
    np.testing.assert_allclose(df, fd, atol=1e-6)
    assert np.abs(np.diff(f)).max() < 0.02                      # no jump between the branches
    fa = fibre_force(lat, 0.0, 6.0, L, 1.2, 1.0, smax)[0] * L / smax
    assert np.all(fa[(lat < 0.4 * L) | (lat > 1.6 * L)] == 0.0)
    assert fibre_force(np.array([L]), 0.0, 6.0, L, 1.2, 1.0, smax)[0][0] * L / smax == pytest.approx(1.0)


@pytest.mark.parametrize("n", [node("damage neo-Hookean", E=1.0, v=0.3, a=0.05, b=0.4),
                               node("damage Mooney-Rivlin", k=10.0, c1=0.3, c2=0.05, beta=0.2, smin=0.0, smax=0.3)],
                         ids=lambda n: n.type)
def test_laws_with_their_own_damage(n):
    """FEDamageNeoHookean / FEDamageMooneyRivlin: g × the undamaged law, g of Ξ = max(√(2Ψ), Ξ_max) where Ξ_max
    is the largest Ξ of the committed steps; with Ξ_max above the trial value the law is g × a hyperelastic law
    (its tangent linearises the stress, it is objective); commit keeps the largest Ξ."""
    from tonguepipe.solver.materials import mooney_rivlin, neo_hookean

    law = build(n)
    F = I3 + np.array([[0.12, -0.05, 0.08], [0.03, -0.1, 0.06], [-0.04, 0.09, 0.15]])   # in the damage function
    mp = Points(F[None])
    law.init_state_tree(mp)
    psi = law.psi(mp)[0]
    Es = np.sqrt(2 * abs(psi))
    if n.type == "damage neo-Hookean":
        g_want = 0.4 + 0.6 * (1 - np.exp(-Es / 0.05)) / (Es / 0.05)
        s0 = neo_hookean.stress_tangent(F[None], 1.0, 0.3)[0]
    else:
        f = (Es - 0.0) / (0.0 - 0.3)
        g_want = 1 - (1 - 0.2 + 0.2 * f * f) * f * f
        s0 = mooney_rivlin.dev_stress(F[None], 0.3, 0.05)
    s, _ = law.stress_tangent(mp, False)
    np.testing.assert_allclose(s[0], g_want * s0[0], rtol=1e-13, atol=1e-15)
    assert 0.2 < g_want < 0.95                        # the state is in the damage function, not at its ends
    law.commit_tree(mp)
    assert mp.state[law]["Emax"][0] == Es
    mp.state[law]["Emax"][:] = 2 * Es                 # a larger past: the damage is frozen at g(2Ξ)
    h = 1e-6
    s, c = law.stress_tangent(mp)
    l = RNG.standard_normal((3, 3))
    taus = []
    for sign in (1, -1):
        Fp = (I3 + sign * h * l) @ F
        sp = law.stress_tangent(Points(Fp[None], state=mp.state), False)[0][0]
        if law.uncoupled:
            sp = sp + uncoupled.dU(np.linalg.det(Fp), 10.0, 0) * I3
        taus.append(np.linalg.det(Fp) * sp)
    if law.uncoupled:
        s, c = uncoupled.add_pressure(s, c, np.linalg.det(F[None]), 10.0, 0)
    J = np.linalg.det(F)
    tau = J * s[0]
    lhs = (taus[0] - taus[1]) / (2 * h) - l @ tau - tau @ l.T
    np.testing.assert_allclose(lhs, J * ddot4(c[0], 0.5 * (l + l.T)), atol=1e-7 * np.abs(lhs).max())
    mp2 = Points(F[None], state=mp.state)
    mp2.state[law]["Emax"][:] = 0.0
    law.commit_tree(mp2)
    assert mp2.state[law]["Emax"][0] == Es            # commit keeps the largest Ξ


def test_von_mises_plasticity_returns_to_the_hardened_yield_surface():
    """FEVonMisesPlasticity on e = sym(F) − I: elastic (isotropic linear) below the yield stress; beyond it the
    stress is on the yield surface |dev σ| = √(2/3) Y of the hardened Y (linear in the plastic multiplier, H);
    the history carries the step's strain, stress and Y (committed ones only)."""
    E, v, Y, H = 1.0, 0.3, 0.05, 0.1
    law = build(node("von-Mises plasticity", E=E, v=v, Y=Y, H=H))
    K, G = E / (3 * (1 - 2 * v)), E / (2 * (1 + v))
    F = I3 + np.diag([0.01, -0.003, -0.003])[None]
    mp = Points(F, step=StepContext(attempt=1))
    law.init_state_tree(mp)
    s, c = law.stress_tangent(mp)
    e = F[0] - I3
    np.testing.assert_allclose(s[0], 2 * G * (e - np.trace(e) / 3 * I3) + K * np.trace(e) * I3, atol=1e-15)
    np.testing.assert_allclose(ddot4(c[0], e), s[0], atol=1e-15)        # the elastic tangent
    law.commit_tree(mp)
    F2 = I3 + np.diag([0.2, -0.06, -0.06])[None]
    mp2 = Points(F2, state=mp.state, step=StepContext(attempt=2))
    s2, _ = law.stress_tangent(mp2, False)
    d = s2[0] - np.trace(s2[0]) / 3 * I3
    Y1 = mp2.state[(law, "trial")][1]["Y1"][0]
    assert Y1 > Y
    np.testing.assert_allclose(np.sqrt(np.sum(d * d)), np.sqrt(2 / 3) * Y1, rtol=1e-13)
    law.commit_tree(mp2)
    assert mp2.state[law]["Y0"][0] == Y1
    # unloading from there is elastic again: the yield stress does not change
    mp3 = Points(I3 + np.diag([0.19, -0.057, -0.057])[None], state=mp2.state, step=StepContext(attempt=3))
    law.stress_tangent(mp3, False)
    assert mp3.state[(law, "trial")][1]["Y1"][0] == Y1


@pytest.mark.parametrize("params, want", [({"gipt": 15, "vmc": 1}, "gipt must be a positive multiple of 10"),
                                          ({"gipt": 20, "vmc": 3}, "vmc must be 1")])
def test_mooney_rivlin_von_mises_fibers_needs_febios_rule_and_density(params, want):
    """FEBio leaves gipt and vmc uninitialised and has no density for other vmc: a one-line input error here."""
    with pytest.raises(ValueError, match=want):
        build(node("Mooney-Rivlin von Mises Fibers", k=10.0, c1=0.3, kf=2.0, **params))


@pytest.mark.parametrize("c3", [0.0, 0.5])
def test_damage_trans_iso_mooney_rivlin_with_frozen_damage_is_damaged_hyperelasticity(c3):
    """FEDamageTransIsoMooneyRivlin: with Ξ_max above both trial values the damage is frozen, and the law is
    g_m × Mooney-Rivlin + g_f × the exponential fibre: objective, its matrix tangent linearises the stress (FEBio's
    fibre tangent lacks the fibre's −⅔(σ̃_f⊗I + I⊗σ̃_f), so with a fibre it does not: reproduced); commit keeps
    the largest Ξ of each part."""
    n = node("damage trans iso Mooney-Rivlin", {"mat_axis": [angles(30.0, 60.0)]}, k=10.0, c1=0.3, c2=0.05, c3=c3,
             c4=2.0, Mbeta=0.2, Msmin=0.0, Msmax=1.0, Fbeta=0.3, Fsmin=0.0, Fsmax=1.0)
    law = build(n)
    F = random_F(0.15)
    mp = Points(F[None])
    law.init_state_tree(mp)
    Mt, Ft, _ = law._trials(mp)
    law.commit_tree(mp)
    assert mp.state[law]["Mmax"][0] == Mt[0] and mp.state[law]["Fmax"][0] == Ft[0]
    mp.state[law] = {"Mmax": 2 * Mt + 0.1, "Fmax": 2 * Ft + 0.1}
    state = mp.state
    s1, _ = law.stress_tangent(Points(F[None], state=state), False)
    s_und = law.stress_tangent(Points(F[None], state={law: {"Mmax": np.zeros(1), "Fmax": np.zeros(1)}}), False)[0]
    assert np.abs(s1 - s_und).max() > 1e-6          # the damage changes the stress
    h = 1e-6
    l = RNG.standard_normal((3, 3))
    taus = []
    for sign in (1, -1):
        Fp = (I3 + sign * h * l) @ F
        sp = law.stress_tangent(Points(Fp[None], state=state), False)[0][0] + uncoupled.dU(np.linalg.det(Fp), 10.0, 0) * I3
        taus.append(np.linalg.det(Fp) * sp)
    s, c = law.stress_tangent(Points(F[None], state=state))
    s, c = uncoupled.add_pressure(s, c, np.linalg.det(F[None]), 10.0, 0)
    J = np.linalg.det(F)
    lhs = (taus[0] - taus[1]) / (2 * h) - l @ (J * s[0]) - (J * s[0]) @ l.T
    gap = np.abs(lhs - J * ddot4(c[0], 0.5 * (l + l.T))).max() / np.abs(lhs).max()
    assert (gap < 1e-7) if c3 == 0.0 else (gap > 1e-4), gap
    R, _ = np.linalg.qr(RNG.standard_normal((3, 3)))
    R *= np.sign(np.linalg.det(R))
    sr = law.stress_tangent(Points((R @ F)[None], state=state), False)[0]
    np.testing.assert_allclose(sr[0], R @ s1[0] @ R.T, atol=1e-12)


def test_carreau_yasuda_viscous_solid_is_shear_thinning_in_the_rate_of_deformation():
    """FECarreauYasudaViscousSolid: σ = 2 μ(γ̇) D with D from the step's ΔF/Δt, μ from μ0 (slow) to μ∞ (fast);
    no stress and no tangent at Δt = 0."""
    law = build(node("Carreau-Yasuda viscous solid", mu0=0.5, mui=0.05, **{"lambda": 2.0}, n=0.4, a=2.5))
    F_prev = I3 + np.array([[0.02, 0.01, 0.0], [0.0, -0.01, 0.0], [0.0, 0.0, 0.01]])
    F = F_prev + np.array([[0.01, 0.003, 0.0], [0.002, -0.004, 0.001], [0.0, 0.0, 0.002]])
    mus = []
    for dt in (10.0, 1.0, 0.01):
        mp = Points(F[None], dt=dt, step=StepContext(F_prev=F_prev[None]))
        s, c = law.stress_tangent(mp)
        L = (F - F_prev) @ np.linalg.inv(F) / dt
        D = 0.5 * (L + L.T)
        gdot = np.sqrt(2 * np.trace(D @ D))
        mu = 0.05 + 0.45 * (1 + (2 * gdot) ** 2.5) ** ((0.4 - 1) / 2.5)
        np.testing.assert_allclose(s[0], 2 * mu * D, rtol=1e-12)
        assert np.all(np.isfinite(c))
        mus.append(mu)
    assert mus[0] > mus[1] > mus[2] > 0.05 and mus[0] > 0.49
    s0, c0 = law.stress_tangent(Points(F[None], dt=0.0, step=StepContext(F_prev=F_prev[None])))
    assert not s0.any() and not c0.any()
@pytest.mark.parametrize("kind, params", [
    ("power", dict(a1=2.0, a2=2.5, kappa=0.1)), ("exponential", dict(k1=2.0, k2=1.0, kappa=0.1)),
    ("exp-linear", {"c3": 0.5, "c4": 5.0, "c5": 6.0, "lambda": 1.1})])
def test_damage_fibres_are_objective_and_damage_only_from_t0(kind, params):
    """FEBio's continuous-damage fibres (fibre_damage.py; their FEBio decks check the values): objective, and
    the damage D is 0 before t0, 0 at the state of the first evaluation from t0 on (its reference), and grows
    when the fibre is stretched further."""
    n = node(f"damage fiber {kind}", {"fiber": [vec(0.3, 0.2, 1.0)]}, t0=0.5, Dmax=0.5, beta_s=0.3,
             gamma_max=0.5, **params)
    law = build(n)
    F = np.diag([1.04, 0.98, 1.02]) @ (I3 + 0.02 * RNG.standard_normal((3, 3)))
    R, _ = np.linalg.qr(RNG.standard_normal((3, 3)))
    R *= np.sign(np.linalg.det(R))
    states = [{}, {}]
    for k, G in enumerate((F, R @ F)):
        law.init_state(Points(G[None], state=states[k]))
    damage = []
    for t, stretch in ((0.2, 1.0), (0.8, 1.0), (0.9, 1.1)):
        G = np.diag([1.0, 1.0, stretch]) @ F
        mps = [Points(H[None], t=t, state=states[k]) for k, H in enumerate((G, R @ G))]
        (s, c), (sr, cr) = (law.stress_tangent(mp) for mp in mps)
        np.testing.assert_allclose(sr[0], R @ s[0] @ R.T, atol=1e-12 * max(1.0, np.abs(s).max()))
        np.testing.assert_allclose(cr[0], np.einsum("ia,jb,kc,ld,abcd->ijkl", R, R, R, R, c[0]),
                                   atol=1e-11 * max(1.0, np.abs(c).max()))
        for mp in mps:
            law.commit(mp)
        damage.append(float(states[0][law]["D"][0]))
    assert damage[0] == damage[1] == 0.0 and damage[2] > 0.0, damage
