"""The small decks of tests/test_solver_laws_febio.py: one block per law, and FEBio 4.11's logs of them.

Each deck is a 2×2×2 hex8 block (the unit cube; uncoupled laws get FEBio's three-field hex8) clamped at z = 0,
its top face pulled up by 0.3 and across by 0.15 (LOAD_CASES: loaded by a surface load) along a load curve in 10 steps (BFGS, FEBio's default
tolerances), so the field is not homogeneous and FEBio's iteration counts check each law's tangent. The logs
record every node's ux;uy;uz and every element's stress at each step.

    .venv/bin/python tests/data/febio/laws/make_decks.py            # write the decks
    .venv/bin/python tests/data/febio/laws/make_decks.py --febio F  # and run FEBio 4.11 (F) on each: febio.log.gz

FEBio is run (by ../deck_writer.py, the generators' shared command line) as the TestSuite runner runs it
(``OMP_NUM_THREADS=1 febio4 -i deck.feb -o febio.log -silent``,
in the case folder); its plot file is removed and the log kept as ``febio.log.gz``. The logs are FEBio's output for our decks (FEBio is MIT-licensed).
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

HERE = Path(__file__).resolve().parent
_spec = importlib.util.spec_from_file_location("deck_writer", HERE.parent / "deck_writer.py")
deck_writer = importlib.util.module_from_spec(_spec)       # the generators' shared block and command line
_spec.loader.exec_module(deck_writer)


def _cfd_case(kind, fibre, params, distribution, scheme, axis):
    """A block of neo-Hookean (uncoupled: Mooney-Rivlin, k 10) + a continuous fibre distribution."""
    uc = kind == "uc"
    cfd = (f'<solid type="continuous fiber distribution{" uncoupled" if uc else ""}">'
           f'<fibers type="{fibre}">{params}</fibers>{distribution}{scheme}{axis}</solid>')
    if uc:
        return 'type="uncoupled solid mixture"', f'<k>10</k><solid type="Mooney-Rivlin"><c1>0.3</c1><c2>0.05</c2></solid>{cfd}'
    return 'type="solid mixture"', f'<solid type="neo-Hookean"><E>1</E><v>0.3</v></solid>{cfd}'


#: case -> (the <material> body, element type): each law of issue 30a with a fibre out of the axes
CASES = {
    "coupled_mooney_rivlin": ('type="coupled Mooney-Rivlin"', "<c1>0.4</c1><c2>0.15</c2><k>5</k>"),
    "coupled_veronda_westmann": ('type="coupled Veronda-Westmann"', "<c1>0.3</c1><c2>1.2</c2><k>5</k>"),
    "st_venant_kirchhoff": ('type="St.Venant-Kirchhoff"', "<E>1</E><v>0.3</v>"),
    "incomp_neo_hookean": ('type="incomp neo-Hookean"', "<G>0.7</G><k>10</k>"),
    "neo_hookean_ad": ('type="neo-Hookean AD"', "<E>1</E><v>0.3</v>"),
    "holzapfel_gasser_ogden": ('type="Holzapfel-Gasser-Ogden"',
                               "<c>0.5</c><k1>2</k1><k2>1.5</k2><kappa>0.1</kappa><gamma>30</gamma><k>10</k>"
                               '<mat_axis type="vector"><a>0.2,0,1</a><d>0,1,0</d></mat_axis>'),
    "hgo_unconstrained": ('type="HGO unconstrained"',
                          "<c>0.5</c><k1>2</k1><k2>1.5</k2><kappa>0.2</kappa><gamma>25</gamma><k>8</k>"
                          '<mat_axis type="vector"><a>0.2,0,1</a><d>0,1,0</d></mat_axis>'),
    "trace_free_neo_hookean": ('type="trace-free neo-Hookean"', "<mu>0.8</mu>"),
    "gent": ('type="Gent"', "<G>0.7</G><Jm>2.5</Jm><k>10</k>"),
    "compressible_gent": ('type="compressible Gent"', "<G>0.7</G><K>3</K><Jm>2.5</Jm>"),
    "prescribed_fiber_active_contraction": ('type="solid mixture"',
                                            '<solid type="neo-Hookean"><E>1</E><v>0.3</v></solid>'
                                            '<solid type="prescribed fiber active contraction"><T0 lc="1">0.2</T0>'
                                            '<fiber type="vector">0.3,0.2,1</fiber></solid>'),
    "uncoupled_prescribed_fiber_active_contraction": (
        'type="uncoupled solid mixture"',
        '<k>10</k><solid type="Mooney-Rivlin"><c1>0.3</c1><c2>0.05</c2></solid>'
        '<solid type="uncoupled prescribed fiber active contraction"><T0 lc="1">0.2</T0><fiber>0.3,0.2,1</fiber>'
        '</solid>'),
    "uncoupled_active_contraction": (
        'type="uncoupled solid mixture"',
        '<k>10</k><solid type="Mooney-Rivlin"><c1>0.3</c1><c2>0.05</c2></solid>'
        '<solid type="uncoupled active contraction"><Tmax lc="1">0.2</Tmax><ca0>4.35</ca0><camax>4.35</camax>'
        '<beta>4.75</beta><l0>1.58</l0><refl>2.04</refl></solid>'
        '<mat_axis type="vector"><a>0.3,0.2,1</a><d>0,1,0</d></mat_axis>'),
    "fiber_exp_pow": ('type="solid mixture"',
                      '<solid type="neo-Hookean"><E>1</E><v>0.3</v></solid>'
                      '<solid type="fiber-exp-pow"><alpha>0.5</alpha><beta>2.5</beta><ksi>0.8</ksi><mu>0.3</mu>'
                      '<lam0>1</lam0><fiber type="vector">0.3,0.2,1</fiber></solid>'),
    "fiber_exp_pow_uncoupled": ('type="uncoupled solid mixture"',
                                '<k>10</k><solid type="Mooney-Rivlin"><c1>0.3</c1><c2>0.05</c2></solid>'
                                '<solid type="fiber-exp-pow-uncoupled"><alpha>0.4</alpha><beta>2.2</beta>'
                                '<ksi>0.6</ksi><mu>0.2</mu><fiber type="vector">0.3,0.2,1</fiber></solid>'),
    "fiber_exponential_power_law": ('type="solid mixture"',
                                    '<solid type="neo-Hookean"><E>1</E><v>0.3</v></solid>'
                                    '<solid type="fiber-exponential-power-law"><alpha>0.5</alpha><beta>2.5</beta>'
                                    '<ksi>0.8</ksi><mu>0.3</mu><lam0>1</lam0><fiber type="vector">0.3,0.2,1</fiber>'
                                    '</solid>'),
    "fiber_exponential_power_law_uncoupled": ('type="uncoupled solid mixture"',
                                              '<k>10</k><solid type="Mooney-Rivlin"><c1>0.3</c1><c2>0.05</c2></solid>'
                                              '<solid type="fiber-exponential-power-law-uncoupled"><alpha>0.4</alpha>'
                                              '<beta>2.2</beta><ksi>0.6</ksi><mu>0.2</mu>'
                                              '<fiber type="vector">0.3,0.2,1</fiber></solid>'),
    "scaled_elastic": ('type="scaled elastic"', '<scale lc="1">0.6</scale>'
                       '<solid type="coupled Mooney-Rivlin"><c1>0.4</c1><c2>0.15</c2><k>5</k></solid>'),
    "scaled_uncoupled": ('type="scaled uncoupled"', '<k>10</k><scale>0.6</scale>'
                         '<solid type="Mooney-Rivlin"><c1>0.4</c1><c2>0.1</c2><k>1</k></solid>'),
    "fiber_pow": ('type="solid mixture"',
                  '<solid type="neo-Hookean"><E>1</E><v>0.3</v></solid>'
                  '<solid type="fiber-pow"><ksi>0.8</ksi><beta>2.5</beta><fiber type="vector">0.3,0.2,1</fiber></solid>'),
    "fiber_natural_nh": ('type="solid mixture"',
                         '<solid type="neo-Hookean"><E>1</E><v>0.3</v></solid>'
                         '<solid type="fiber-natural-NH"><ksi>0.9</ksi><lam0>1.01</lam0>'
                         '<fiber type="vector">0.3,0.2,1</fiber></solid>'),
    "fiber_nh": ('type="solid mixture"',
                 '<solid type="neo-Hookean"><E>1</E><v>0.3</v></solid>'
                 '<solid type="fiber-NH"><mu>0.7</mu><fiber type="vector">0.3,0.2,1</fiber></solid>'),
    "fiber_nh_uncoupled": ('type="uncoupled solid mixture"',
                           '<k>10</k><solid type="Mooney-Rivlin"><c1>0.3</c1><c2>0.05</c2></solid>'
                           '<solid type="fiber-NH-uncoupled"><mu>0.7</mu><fiber type="vector">0.3,0.2,1</fiber>'
                           '</solid>'),
    # issue 30e: the remaining elastic and uncoupled laws
    "arruda_boyce_unconstrained": ('type="Arruda-Boyce unconstrained"', "<ksi>0.5</ksi><N>8</N><kappa>5</kappa>"),
    "isotropic_lee_sacks": ('type="isotropic Lee-Sacks"', "<c0>0.5</c0><c1>0.3</c1><c2>1.5</c2><k>5</k>"),
    "uncoupled_isotropic_lee_sacks": ('type="uncoupled isotropic Lee-Sacks"',
                                      "<c0>0.5</c0><c1>0.3</c1><c2>1.5</c2><k>10</k>"),
    "coupled_trans_iso_veronda_westmann": ('type="coupled trans-iso Veronda-Westmann"',
                                           "<c1>0.3</c1><c2>1.2</c2><c3>0.2</c3><c4>3</c4><c5>4</c5>"
                                           '<lambda>1.2</lambda><k>5</k><fiber type="vector">0.3,0.2,1</fiber>'),
    "polynomial": ('type="polynomial"', "<c10>0.3</c10><c01>0.1</c01><c11>0.05</c11><c20>0.1</c20><c02>0.05</c02>"
                   "<c21>0.02</c21><c12>0.01</c12><c22>0.01</c22><D1>2</D1><D2>1</D2>"),
    "neo_hookean_transiso": ('type="neo-Hookean transiso"',
                             "<Ep>1</Ep><Ez>2</Ez><vp>0.3</vp><vz>0.25</vz><gz>0.5</gz>"
                             '<mat_axis type="vector"><a>0.3,0.2,1</a><d>0,1,0</d></mat_axis>'),
    # W as a math expression: FEBio's string definitions (mu, lam) and user parameters (add_param)
    "hyperelastic": ('type="hyperelastic"',
                     "<W>mu = 0.4; lam = 0.6; mu*((I1-3)/2 - ln(J)) + lam*ln(J)^2/2 + c2*(I2-3) + c3*(I1-3)*(I2-3)"
                     '</W><add_param name="c2">0.05</add_param><add_param name="c3">0.02</add_param>'),
    "uncoupled_hyperelastic": ('type="uncoupled hyperelastic"',
                               "<W>c1*(1+0.5*Z)*(I1-3) + c2*(I2-3) + c3*(I1-3)^2</W><k>10</k>"
                               '<add_param name="c1">0.3</add_param><add_param name="c2">0.05</add_param>'
                               '<add_param name="c3">0.1</add_param>'),
    "trans_iso_hyperelastic": ('type="trans-iso hyperelastic"',
                               "<W>mu = 0.4; mu*((I1-3)/2 - ln(J)) + 0.3*ln(J)^2 + c4*(I4-1)^2 + c5*(I5-I4^2)"
                               "+ 0.02*(I4-1)*(I5-1)</W>"
                               '<add_param name="c4">0.5</add_param><add_param name="c5">0.1</add_param>'
                               '<fiber type="vector">0.3,0.2,1</fiber>'),
    "uncoupled_trans_iso_hyperelastic": ('type="uncoupled trans-iso hyperelastic"',
                                         "<W>c1*(I1-3) + 0.05*(I2-3) + c4*(I4-1)^2 + 0.1*(I5-I4^2)"
                                         "+ 0.02*(I1-3)*(I4-1)</W><k>10</k>"
                                         '<add_param name="c1">0.3</add_param><add_param name="c4">0.5</add_param>'
                                         '<fiber type="vector">0.3,0.2,1</fiber>'),
    # their own damage: the pull of the block takes Ξ = √(2Ψ) well into the damage function
    "damage_neo_hookean": ('type="damage neo-Hookean"', "<E>1</E><v>0.3</v><a>0.05</a><b>0.4</b>"),
    "damage_mooney_rivlin": ('type="damage Mooney-Rivlin"',
                             "<c1>0.3</c1><c2>0.05</c2><k>10</k><beta>0.2</beta><smin>0.05</smin><smax>2</smax>"),
    # J2 plasticity on e = sym(F) - I: the block yields in the first steps
    "von_mises_plasticity": ('type="von-Mises plasticity"', "<E>1</E><v>0.3</v><Y>0.05</Y><H>0.1</H>"),
    # the fan of fibres in the plane of the local e2, e3: the pull stretches most of them
    "trans_iso_2d_veronda_westmann": ('type="2D trans iso Veronda-Westmann"',
                                      "<c1>0.3</c1><c2>1.2</c2><w>1,2</w><c3>0.2</c3><c4>4</c4><c5>5</c5>"
                                      "<lam_max>1.15</lam_max><k>10</k>"
                                      '<mat_axis type="vector"><a>1,0,0</a><d>0,1,0</d></mat_axis>'),
    # fibres along the principal stretches: past lam_c - lam_t/2 = 1.02 they take load, beyond 1.12 linearly
    "shenoy": ('type="Shenoy"', "<mu>0.5</mu><k>5</k><Ef>3</Ef><lam_c>1.07</lam_c><lam_t>0.1</lam_t><n>3</n>"
               "<m>1.5</m>"),
    "trans_iso_mr_estrada": ('type="trans iso MR-Estrada"',
                             "<c1>0.3</c1><c2>0.05</c2><c3>0.2</c3><c4>5</c4><c5>4</c5><lam_max>1.2</lam_max><k>10</k>"
                             '<fiber type="vector">0.3,0.2,1</fiber>'),
    "tendon_material": ('type="tendon material"', "<g1>0.2</g1><g2>0.3</g2><l1>0.1</l1><l2>5</l2><lam_max>1.15</lam_max>"
                        '<k>10</k><fiber type="vector">0.3,0.2,1</fiber>'),
    "prlig": ('type="PRLig"', "<c1>0.2</c1><c2>5</c2><mu>0.5</mu><v0>0.3</v0><m>1.5</m><k>2</k>"
              '<mat_axis type="vector"><a>0.3,0.2,1</a><d>0,1,0</d></mat_axis>'),
    "tc_nonlinear_orthotropic": ('type="TC nonlinear orthotropic"',
                                 "<c1>0.3</c1><c2>0.05</c2><beta>2.5,3,2.2</beta><ksi>0.5,0.3,0.4</ksi><k>10</k>"
                                 '<mat_axis type="vector"><a>0.3,0.2,1</a><d>0,1,0</d></mat_axis>'),
    # an active stress over FEBio's 320 sphere directions, along its load curve
    "fiber_neo_hookean": ('type="fiber neo-Hookean"', '<E>1</E><v>0.3</v><a>1,0.5,2</a>'
                          '<active_contraction lc="1">0.002</active_contraction>'
                          '<mat_axis type="vector"><a>0.3,0.2,1</a><d>0,1,0</d></mat_axis>'),
    "mr_von_mises_fibers": ('type="Mooney-Rivlin von Mises Fibers"',
                            "<c1>0.3</c1><c2>0.05</c2><c3>0.2</c3><c4>5</c4><c5>4</c5><lam_max>1.2</lam_max><kf>2</kf>"
                            "<tp>0.3</tp><gipt>20</gipt><vmc>2</vmc><var_n>1.5</var_n><k>10</k>"
                            '<mat_axis type="vector"><a>0.3,0.2,1</a><d>0,1,0</d></mat_axis>'),
    "damage_trans_iso_mooney_rivlin": ('type="damage trans iso Mooney-Rivlin"',
                                       "<c1>0.3</c1><c2>0.05</c2><c3>0.5</c3><c4>2</c4><k>10</k>"
                                       "<Mbeta>0.2</Mbeta><Msmin>0.05</Msmin><Msmax>2</Msmax>"
                                       "<Fbeta>0.3</Fbeta><Fsmin>0.02</Fsmin><Fsmax>2</Fsmax>"
                                       '<mat_axis type="vector"><a>0.3,0.2,1</a><d>0,1,0</d></mat_axis>'),
    "lung": ('type="lung"', "<E>1</E><v>0.3</v><c1>0.2</c1><c3>0.5</c3><d1>3</d1><d3>3</d3>"),
    # its W̃ has no stiffness at F = I (k1/k2 (e^w − 1), w quadratic): on a Mooney-Rivlin matrix
    "hgo_coronary": ('type="uncoupled solid mixture"',
                     '<k>10</k><solid type="Mooney-Rivlin"><c1>0.3</c1><c2>0.05</c2></solid>'
                     '<solid type="HGO-coronary"><rho>0.4</rho><k1>0.3</k1><k2>2</k2>'
                     '<fiber type="vector">0.3,0.2,1</fiber></solid>'),
    # a shear-thinning viscous solid beside a neo-Hookean matrix (rate = the step's ΔF/Δt)
    "carreau_yasuda_viscous_solid": ('type="solid mixture"', '<solid type="neo-Hookean"><E>1</E><v>0.3</v></solid>'
                                     '<solid type="Carreau-Yasuda viscous solid"><mu0>0.5</mu0><mui>0.05</mui>'
                                     '<lambda>2</lambda><n>0.4</n><a>2.5</a></solid>'),
    # issue 30g: two generations, the second (a stiffer Holmes-Mow) born at t = 0.5 in the pulled state
    "multigeneration": ('type="multigeneration"',
                        '<generation><start_time>0</start_time><solid type="Holmes-Mow"><E>1</E><v>0.3</v>'
                        '<beta>0.2</beta></solid></generation>'
                        '<generation><start_time>0.45</start_time><solid type="Holmes-Mow"><E>2</E><v>0.2</v>'
                        '<beta>0.5</beta></solid></generation>'),
    # issue 30c: the last fibres of FEBioMech, then continuous fibre distributions
    "fiber_exp_pow_linear": ('type="solid mixture"',
                             '<solid type="neo-Hookean"><E>1</E><v>0.3</v></solid>'
                             '<solid type="fiber-exp-pow-linear"><E>2</E><alpha>0.5</alpha><beta>2.5</beta>'
                             '<lam0>1.06</lam0><fiber type="vector">0.3,0.2,1</fiber></solid>'),
    "fiber_entropy_chain": ('type="solid mixture"',
                            '<solid type="neo-Hookean"><E>1</E><v>0.3</v></solid>'
                            '<solid type="fiber-entropy-chain"><N>8</N><ksi>0.6</ksi><mu>0.1</mu>'
                            '<fiber type="vector">0.3,0.2,1</fiber></solid>'),
    "uncoupled_fiber_entropy_chain": ('type="uncoupled solid mixture"',
                                      '<k>10</k><solid type="Mooney-Rivlin"><c1>0.3</c1><c2>0.05</c2></solid>'
                                      '<solid type="uncoupled fiber-entropy-chain"><N>6</N><ksi>0.6</ksi>'
                                      '<n_term>12</n_term><fiber type="vector">0.3,0.2,1</fiber></solid>'),
    "fiber_neo_hookean_2d": ('type="2D fiber neo-Hookean"',
                             '<E>1</E><v>0.3</v><a>1,0.5</a><active_contraction lc="1">0.2</active_contraction>'
                             '<mat_axis type="vector"><a>0.3,0.2,1</a><d>0,1,0</d></mat_axis>'),
    "active_fiber_stress": ('type="solid mixture"',
                            '<solid type="neo-Hookean"><E>1</E><v>0.3</v></solid>'
                            '<solid type="active fiber stress"><smax>0.6</smax><activation lc="1">0.5</activation>'
                            '<stl type="point"><interpolate>linear</interpolate><extend>extrapolate</extend>'
                            '<points><pt>0.5,0</pt><pt>1,1</pt><pt>1.5,0.5</pt></points></stl>'
                            '<mat_axis type="vector"><a>0.3,0.2,1</a><d>0,1,0</d></mat_axis></solid>'),
    "uncoupled_active_fiber_stress": ('type="uncoupled solid mixture"',
                                      '<k>10</k><solid type="Mooney-Rivlin"><c1>0.3</c1><c2>0.05</c2></solid>'
                                      '<solid type="uncoupled active fiber stress"><smax>0.6</smax>'
                                      '<activation lc="1">0.5</activation>'
                                      '<mat_axis type="vector"><a>0.3,0.2,1</a><d>0,1,0</d></mat_axis></solid>'),
    "damage_fiber_power": ('type="solid mixture"',
                           '<solid type="neo-Hookean"><E>1</E><v>0.3</v></solid>'
                           '<solid type="damage fiber power"><t0>0</t0><Dmax>0.5</Dmax><beta_s>0.3</beta_s>'
                           '<gamma_max>0.5</gamma_max><a1>2</a1><a2>2.5</a2><kappa>0.1</kappa>'
                           '<fiber type="vector">0.3,0.2,1</fiber></solid>'),
    "damage_fiber_exponential": ('type="solid mixture"',
                                 '<solid type="neo-Hookean"><E>1</E><v>0.3</v></solid>'
                                 '<solid type="damage fiber exponential"><t0>0</t0><Dmax>0.5</Dmax>'
                                 '<beta_s>0.3</beta_s><gamma_max>0.5</gamma_max><D2_a>0.01</D2_a><D2_b>1</D2_b>'
                                 '<D3_inf>0.5</D3_inf><D3_g0>0.2</D3_g0><D3_rg>0.1</D3_rg>'
                                 '<k1>2</k1><k2>1</k2><kappa>0.1</kappa><fiber type="vector">0.3,0.2,1</fiber>'
                                 '</solid>'),
    "damage_fiber_exp_linear": ('type="solid mixture"',
                                '<solid type="neo-Hookean"><E>1</E><v>0.3</v></solid>'
                                '<solid type="damage fiber exp-linear"><t0>0</t0><Dmax>0.5</Dmax>'
                                '<beta_s>0.1</beta_s><gamma_max>0.2</gamma_max>'
                                '<c3>0.5</c3><c4>5</c4><c5>6</c5><lambda>1.1</lambda>'
                                '<fiber type="vector">0.3,0.2,1</fiber></solid>'),
    "fiber_kiousis_uncoupled": ('type="uncoupled solid mixture"',
                                '<k>10</k><solid type="Mooney-Rivlin"><c1>0.3</c1><c2>0.05</c2></solid>'
                                '<solid type="fiber-Kiousis-uncoupled"><d1>0.7</d1><d2>1</d2><n>3</n>'
                                '<fiber type="vector">0.3,0.2,1</fiber></solid>'),
    "ellipsoidal_fiber_distribution": ('type="solid mixture"',
                                       '<solid type="neo-Hookean"><E>1</E><v>0.3</v></solid>'
                                       '<solid type="ellipsoidal fiber distribution"><ksi>0.5,1,2</ksi>'
                                       '<beta>2.5,3,2.2</beta><mat_axis type="vector"><a>0.3,0.2,1</a><d>0,1,0</d>'
                                       '</mat_axis></solid>'),
    "spherical_fiber_distribution": ('type="solid mixture"',
                                     '<solid type="neo-Hookean"><E>1</E><v>0.3</v></solid>'
                                     '<solid type="spherical fiber distribution"><alpha>0.5</alpha><beta>2.5</beta>'
                                     '<ksi>0.8</ksi><mat_axis type="vector"><a>0.3,0.2,1</a><d>0,1,0</d>'
                                     '</mat_axis></solid>'),
    "ellipsoidal_fiber_distribution_old": ('type="solid mixture"',
                                           '<solid type="neo-Hookean"><E>1</E><v>0.3</v></solid>'
                                           '<solid type="ellipsoidal fiber distribution (old)"><ksi>0.5,1,2</ksi>'
                                           '<beta>2.5,3,2.2</beta></solid>'
                                           '<mat_axis type="vector"><a>0.3,0.2,1</a><d>0,1,0</d></mat_axis>'),
    # issue 30c: continuous fibre distributions, one of each fibre law, density and integration scheme
    **{f"cfd_{name}": _cfd_case(*spec) for name, spec in (
        ("gkt_von_mises_3d_exp_pow", ("exp-pow", "fiber-exp-pow",
                                      "<alpha>0.5</alpha><beta>2.5</beta><ksi>0.8</ksi><mu>0.1</mu><lam0>1</lam0>",
                                      '<distribution type="von-Mises-3d"><b>3</b></distribution>',
                                      '<scheme type="fibers-3d-gkt"><nph>11</nph><nth>31</nth></scheme>',
                                      '<mat_axis type="vector"><a>0,0,1</a><d>1,0,0</d></mat_axis>')),
        ("gauss_ellipsoidal_nh", ("nh", "fiber-NH", "<mu>0.7</mu>",
                                  '<distribution type="ellipsoidal"><spa>1,2,0.5</spa></distribution>',
                                  '<scheme type="fibers-3d-gauss"><nph>5</nph><nth>10</nth></scheme>',
                                  '<mat_axis type="vector"><a>1,0.3,0.2</a><d>0,1,0</d></mat_axis>')),
        ("geodesic_spherical_pow", ("pow", "fiber-pow", "<ksi>0.8</ksi><beta>2.5</beta>",
                                    '<distribution type="spherical"/>',
                                    '<scheme type="fibers-3d-geodesic"><resolution>low</resolution></scheme>', "")),
        ("fei_two_axisym_exp_linear", ("exp-linear", "fiber-exp-linear",
                                       "<c3>0.3</c3><c4>4</c4><c5>5</c5><lambda>1.1</lambda>",
                                       '<distribution type="von-Mises-3d-two-axisym"><b>2</b><cosg>0.8</cosg>'
                                       '</distribution>',
                                       '<scheme type="fibers-3d-fei"><resolution>60</resolution></scheme>',
                                       '<mat_axis type="vector"><a>0.3,0.2,1</a><d>0,1,0</d></mat_axis>')),
        ("trapezoidal_von_mises_2d_natural_nh", ("natural", "fiber-natural-NH", "<ksi>0.9</ksi><lam0>1.01</lam0>",
                                                 '<distribution type="von-Mises-2d"><b>1.5</b></distribution>',
                                                 '<scheme type="fibers-2d-trapezoidal"><nth>12</nth></scheme>',
                                                 '<mat_axis type="vector"><a>0.3,0,1</a><d>0,1,0</d></mat_axis>')),
        ("trapezoidal_elliptical_pow_linear", ("pow-linear", "fiber-pow-linear",
                                               "<E>2</E><lam0>1.05</lam0><beta>2.5</beta>",
                                               '<distribution type="elliptical"><spa1>1</spa1><spa2>0.5</spa2>'
                                               '</distribution>',
                                               '<scheme type="fibers-2d-trapezoidal"><nth>9</nth></scheme>',
                                               '<mat_axis type="vector"><a>1,0,0.4</a><d>0,0,1</d></mat_axis>')),
        ("uc_gkt_exp_pow", ("uc", "fiber-exp-pow-uncoupled", "<alpha>0.4</alpha><beta>2.2</beta><ksi>0.6</ksi>"
                                                             "<mu>0.1</mu>",
                            '<distribution type="von-Mises-3d"><b>2</b></distribution>',
                            '<scheme type="fibers-3d-gkt"/>',
                            '<mat_axis type="vector"><a>0.3,0.2,1</a><d>0,1,0</d></mat_axis>')),
        ("uc_geodesic_nh", ("uc", "fiber-NH-uncoupled", "<mu>0.7</mu>",
                            '<distribution type="ellipsoidal"><spa>1,0.6,2</spa></distribution>',
                            '<scheme type="fibers-3d-geodesic"><resolution>high</resolution></scheme>', "")),
        ("uc_gauss_exp_linear", ("uc", "uncoupled fiber-exp-linear",
                                 "<c3>0.2</c3><c4>3</c4><c5>4</c5><lambda>1.15</lambda>",
                                 '<distribution type="spherical"/>', '<scheme type="fibers-3d-gauss"/>', "")),
        ("geodesic_entropy_chain", ("entropy", "fiber-entropy-chain", "<N>8</N><ksi>0.6</ksi><mu>0.1</mu>",
                                    '<distribution type="von-Mises-3d"><b>1</b></distribution>',
                                    '<scheme type="fibers-3d-geodesic"/>',
                                    '<mat_axis type="vector"><a>0.3,0.2,1</a><d>0,1,0</d></mat_axis>')),
        ("fei_exp_pow_linear", ("exp-pow-linear", "fiber-exp-pow-linear",
                                "<E>2</E><alpha>0.5</alpha><beta>2.5</beta><lam0>1.06</lam0>",
                                '<distribution type="spherical"/>',
                                '<scheme type="fibers-3d-fei"><resolution>20</resolution></scheme>', "")),
        ("uc_fei_entropy_chain", ("uc", "uncoupled fiber-entropy-chain", "<N>6</N><ksi>0.6</ksi><n_term>12</n_term>",
                                  '<distribution type="ellipsoidal"><spa>1,0.6,2</spa></distribution>',
                                  '<scheme type="fibers-3d-fei"><resolution>34</resolution></scheme>', "")),
        ("geodesic_structure_tensor_nh", ("nh", "fiber-NH", "<mu>0.7</mu>",
                                          '<distribution type="structure-tensor"><spd>1,0.5,2,0.3,0.1,-0.2</spd>'
                                          '</distribution>', '<scheme type="fibers-3d-geodesic"/>', "")),
        ("geodesic_cdf", ("cdf", "fiber-CDF", '<E>15</E><cdf type="CDF Weibull"><Dmax>1</Dmax><alpha>1.5</alpha>'
                                                 '<mu>0.05</mu><ploc>0</ploc></cdf>',
                          '<distribution type="von-Mises-3d"><b>2</b></distribution>',
                          '<scheme type="fibers-3d-geodesic"/>',
                          '<mat_axis type="vector"><a>0.3,0.2,1</a><d>0,1,0</d></mat_axis>')),
        ("uc_trapezoidal_cdf", ("uc", "fiber-CDF-uncoupled", '<E>15</E><cdf type="CDF Weibull"><Dmax>1</Dmax>'
                                                             '<alpha>1.5</alpha><mu>0.05</mu><ploc>0</ploc></cdf>',
                                '<distribution type="spherical"/>',
                                '<scheme type="fibers-2d-trapezoidal"><nth>9</nth></scheme>',
                                '<mat_axis type="vector"><a>0.3,0.2,1</a><d>0,1,0</d></mat_axis>')),
        ("uc_trapezoidal_circular_pow_linear", ("uc", "fiber-pow-linear-uncoupled",
                                                "<E>2</E><lam0>1.05</lam0><beta>2.5</beta>",
                                                '<distribution type="circular"/>',
                                                '<scheme type="fibers-2d-trapezoidal"><nth>7</nth></scheme>',
                                                '<mat_axis type="vector"><a>0,0.3,1</a><d>1,0,0</d></mat_axis>')),
    )},
}



#: case -> (material, body, <Loads> body): the top face loaded by a surface load instead of being pulled
LOAD_CASES = {
    # FEBio's math pressure (FEMathValue: X, Y, Z of the integration point's reference position, t) on a
    # follower pressure with its load curve; negative: the face is pulled out, more at larger X and Y
    "math_pressure": ('type="neo-Hookean"', "<E>1</E><v>0.3</v>",
                      '<surface_load name="p" surface="topface" type="pressure">'
                      '<pressure lc="1" type="math">-0.06*(1+X*Y)+0.02*sin(3*Y)*t</pressure>'
                      '<symmetric_stiffness>1</symmetric_stiffness><linear>0</linear>'
                      '<shell_bottom>0</shell_bottom></surface_load>'),
    # FEBio's generic body force (per unit mass; density 2) on the clamped block, along a load curve
    "body_force": ('type="neo-Hookean"', "<density>2</density><E>1</E><v>0.3</v>",
                   '<body_load name="g" type="body force"><force lc="1">0.05,0,-0.1</force></body_load>'),
}


#: case -> (material, body): laws that read FEBio's global constants R and T (the deck gets a <Globals> section)
CONSTANTS_CASES = {
    # the osmotic laws have no shear stiffness of their own: beside neo-Hookean
    "perfect_osmometer": ('type="solid mixture"', '<solid type="neo-Hookean"><E>1</E><v>0.3</v></solid>'
                          '<solid type="perfect osmometer"><phiw0>0.8</phiw0><iosm>320</iosm><bosm>300</bosm></solid>'),
    "donnan_equilibrium": ('type="solid mixture"', '<solid type="neo-Hookean"><E>1</E><v>0.3</v></solid>'
                           '<solid type="Donnan equilibrium"><phiw0>0.8</phiw0><cF0 lc="1">100</cF0><bosm>300</bosm>'
                           '<Phi>0.9</Phi></solid>'),
    "osmotic_virial_expansion": ('type="solid mixture"', '<solid type="neo-Hookean"><E>1</E><v>0.3</v></solid>'
                                 '<solid type="osmotic virial expansion"><phiw0>0.8</phiw0><cr>100</cr>'
                                 '<c1>1e-4</c1><c2>2e-6</c2><c3>1e-9</c3></solid>'),
    "efd_donnan_equilibrium": ('type="solid mixture"', '<solid type="neo-Hookean"><E>0.5</E><v>0.3</v></solid>'
                               '<solid type="EFD Donnan equilibrium"><phiw0>0.8</phiw0><cF0 lc="1">100</cF0>'
                               '<bosm>300</bosm><Phi>1</Phi><beta>2.5,3,3.5</beta><ksi>0.3,0.2,0.1</ksi>'
                               '<mat_axis type="vector"><a>0.3,0.2,1</a><d>0,1,0</d></mat_axis></solid>'),
}
#: case -> (material, body): the EFD laws (the distributions alone are among the cases above)
EFD_CASES = {
    "efd_neo_hookean_new": ('type="EFD neo-Hookean (new)"', "<E>1</E><v>0.3</v><beta>2.5,3,3.5</beta>"
                            "<ksi>0.3,0.2,0.1</ksi>"),
    "efd_neo_hookean": ('type="EFD neo-Hookean"', "<E>1</E><v>0.3</v><beta>2.5,3,3.5</beta><ksi>0.3,0.2,0.1</ksi>"),
}
GLOBALS = """	<Globals>
		<Constants>
			<R>8.314e-06</R>
			<T>298</T>
			<Fc>0</Fc>
		</Constants>
	</Globals>
"""


def deck(mat_attr: str, body: str, n: int = 2, loads: str | None = None, constants: bool = False) -> str:
    nid, nodes, elems = deck_writer.block(n)
    bottom = [v for (i, j, k), v in nid.items() if k == 0]
    top = [v for (i, j, k), v in nid.items() if k == n]
    faces = [f'\t\t\t<quad4 id="{m + 1}">{nid[i, j, n]},{nid[i + 1, j, n]},{nid[i + 1, j + 1, n]},{nid[i, j + 1, n]}</quad4>'
             for m, (i, j) in enumerate((i, j) for j in range(n) for i in range(n))]
    surface = f'\t\t<Surface name="topface">\n{chr(10).join(faces)}\n\t\t</Surface>\n' if loads else ""
    pull = "" if loads else PULL
    loads_section = f"\t<Loads>\n\t\t{loads}\n\t</Loads>\n" if loads else ""
    return f"""<?xml version="1.0" encoding="ISO-8859-1"?>
<!-- tonguepipe tests/data/febio/laws/make_decks.py: a 2x2x2 hex8 block, clamped at z=0, top pulled and sheared -->
<febio_spec version="4.0">
	<Module type="solid"/>
	<Control>
		<analysis>STATIC</analysis>
		<time_steps>10</time_steps>
		<step_size>0.1</step_size>
		<solver type="solid">
			<symmetric_stiffness>symmetric</symmetric_stiffness>
			<dtol>0.001</dtol>
			<etol>0.01</etol>
			<rtol>0</rtol>
			<lstol>0.9</lstol>
			<max_refs>15</max_refs>
			<qn_method type="BFGS">
				<max_ups>10</max_ups>
			</qn_method>
		</solver>
	</Control>
{GLOBALS if constants else ""}	<Material>
		<material id="1" name="law" {mat_attr}>
			{body}
		</material>
	</Material>
	<Mesh>
		<Nodes name="block">
{chr(10).join(nodes)}
		</Nodes>
		<Elements type="hex8" name="block">
{chr(10).join(elems)}
		</Elements>
		<NodeSet name="bottom">{",".join(map(str, bottom))}</NodeSet>
		<NodeSet name="top">{",".join(map(str, top))}</NodeSet>
{surface}	</Mesh>
	<MeshDomains>
		<SolidDomain name="block" mat="law"/>
	</MeshDomains>
	<Boundary>
		<bc name="clamp" node_set="bottom" type="zero displacement">
			<x_dof>1</x_dof>
			<y_dof>1</y_dof>
			<z_dof>1</z_dof>
		</bc>
{pull}	</Boundary>
{loads_section}	<LoadData>
		<load_controller id="1" name="ramp" type="loadcurve">
			<interpolate>LINEAR</interpolate>
			<points>
				<pt>0,0</pt>
				<pt>1,1</pt>
			</points>
		</load_controller>
	</LoadData>
	<Output>
		<logfile>
			<node_data data="ux;uy;uz"/>
			<element_data data="sx;sy;sz;sxy;syz;sxz"/>
		</logfile>
	</Output>
</febio_spec>
"""


PULL = """		<bc name="pull" node_set="top" type="prescribed displacement">
			<dof>z</dof>
			<value lc="1">0.3</value>
			<relative>0</relative>
		</bc>
		<bc name="shear" node_set="top" type="prescribed displacement">
			<dof>x</dof>
			<value lc="1">0.15</value>
			<relative>0</relative>
		</bc>
"""


def decks() -> dict:
    """case -> the deck's text, every case."""
    out = {case: deck(attr, body) for case, (attr, body) in CASES.items()}
    out.update({case: deck(attr, body, loads=ld) for case, (attr, body, ld) in LOAD_CASES.items()})
    out.update({case: deck(attr, body, constants=True) for case, (attr, body) in CONSTANTS_CASES.items()})
    out.update({case: deck(attr, body) for case, (attr, body) in EFD_CASES.items()})
    return out


if __name__ == "__main__":
    deck_writer.main(decks(), HERE)
