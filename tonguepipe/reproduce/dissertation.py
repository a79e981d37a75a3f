"""The numbers and statements the dissertation reports (T. A. Baker 2008), transcribed once, for the report.

Sections: §4.8 (Tables 4.3-4.4 live in :mod:`tonguepipe.validation.meshval`), §5.2 PCA percentages,
Tables 5.1-5.7, §5.5, Chapter 6 (the single-muscle statements of §6.1, Tables 6.1-6.2 of §6.2.2, the
hemiplegia Tables 6.4-6.5 and the §6.3 PCA statements).
"""

from __future__ import annotations

MUSCLES = ("GG", "HG", "SG", "TV", "VR", "SL", "IL")
PARAMS = tuple(f"p{i}" for i in range(1, 8))

# §5.2.3-5.2.5: percentages of variance (p1, first 3, first 7), components for 99 % and for 100 %.
PCA = {
    "D1 on P1": {"p1": 63.65, "first3": 91.89, "first7": 99.21, "n99": 7, "n100": 64},
    "D2 on P2": {"p1": 63.60, "first3": 92.13, "first7": 99.31, "n99": 7, "n100": 109},
    "D2 on P1": {"p1": 63.58, "first3": 92.10, "first7": 99.28, "n99": 7, "ratio_min": 0.999999},
}
D3_N99 = 12  # §5.5: components of P3 for > 99 %
D4_N99 = 7  # §6.3.1
D5_ON_P4_N99 = 7
SINGLE_PCA_N100 = 6  # §6.1.3: all the variance of the single-muscle postures in six parameters

# Tables 5.1-5.6: adjusted r². Forward (activations -> parameters) by parameter, backward by muscle.
TABLE_5_1 = {"D1": (0.9651, 0.9717, 0.9715, 0.9248, 0.9489, 0.9584, 0.9748),
             "D2 - D1": (0.9204, 0.8977, 0.9610, 0.9237, 0.9298, 0.9337, 0.8603),
             "test": (0.8514, 0.5969, 0.9565, 0.9480, 0.9067, 0.9166, 0.2088)}
TABLE_5_2 = {"D2": (0.9315, 0.9320, 0.9637, 0.9270, 0.9366, 0.9400, 0.9450),
             "test": (0.9126, 0.8362, 0.9689, 0.9614, 0.9397, 0.9382, 0.7789)}
TABLE_5_3 = {"D2": (0.9939, 0.9919, 0.9981, 0.9892, 0.9969, 0.9994, 0.9991),
             "test": (0.9945, 0.9972, 0.9949, 0.9995, 0.9595, 0.9994, 0.9949)}
TABLE_5_4 = {"D1": (0.9690, 0.9577, 0.9789, 0.9746, 0.9829, 0.9527, 0.9000),
             "D2 - D1": (0.8556, 0.9167, 0.8992, 0.9468, 0.9536, 0.9110, 0.8992),
             "test": (0.5834, 0.8530, 0.6914, 0.8574, 0.9032, 0.8089, 0.9077)}
TABLE_5_5 = {"D2": (0.9131, 0.9372, 0.9425, 0.9645, 0.9689, 0.9362, 0.9111),
             "test": (0.8258, 0.9245, 0.8922, 0.9454, 0.9598, 0.9162, 0.9393)}
TABLE_5_6 = {"D2": (0.9964, 0.9984, 0.9967, 0.9989, 0.9996, 0.9997, 0.9997),
             "test": (0.7298, 0.7377, 0.6384, 0.7203, 0.5926, 0.7621, -0.1711)}

# Table 5.7: activations (MPa, GG HG SG TV VR SL IL) at the minimum and maximum of p1..p7 of D2 in P1.
TABLE_5_7 = {
    ("p1", "min"): (0, 0.35, 0.35, 0.35, 0, 0.35, 0.35), ("p2", "min"): (0.35, 0, 0, 0.175, 0, 0.35, 0),
    ("p3", "min"): (0.35, 0.35, 0.35, 0, 0.35, 0, 0.35), ("p4", "min"): (0, 0, 0.35, 0.35, 0.35, 0.175, 0),
    ("p5", "min"): (0, 0, 0, 0.35, 0.35, 0.35, 0.35), ("p6", "min"): (0.35, 0.35, 0, 0.35, 0.35, 0, 0.35),
    ("p7", "min"): (0.35, 0.35, 0.35, 0.35, 0.35, 0.35, 0.35),
    ("p1", "max"): (0.35, 0, 0, 0.35, 0.35, 0, 0), ("p2", "max"): (0, 0.35, 0.35, 0.35, 0.35, 0, 0.35),
    ("p3", "max"): (0, 0, 0, 0.35, 0, 0.35, 0), ("p4", "max"): (0.35, 0.35, 0, 0.35, 0, 0, 0.35),
    ("p5", "max"): (0.175, 0.35, 0.35, 0, 0, 0, 0), ("p6", "max"): (0.35, 0, 0.35, 0, 0, 0, 0),
    ("p7", "max"): (0, 0, 0, 0, 0.175, 0, 0),
}

# §6.2.2, Tables 6.1-6.2: the four extreme postures (a-d) and the activations the network predicted.
INVERSE_POSTURES = {
    "a": "maximum elongation (also maximum downward bending)",
    "b": "maximum elongation without tongue-tip lowering",
    "c": "maximum shortening",
    "d": "maximum upward bending",
}
TABLE_6_1 = {"a": (145.72, 26.59, 16.24, 23.21, -2.14, 4.92, -1.59),
             "b": (-31.73, -36.65, 1.97, -31.37, 3.63, 0.37, 1.26),
             "c": (-110.58, -30.81, 54.02, -0.54, 5.07, 3.41, -3.25),
             "d": (47.12, -7.46, 48.98, 37.79, 0.00, -0.01, 6.48)}
TABLE_6_2 = {"a": (0.1491, 0.0014, 0.1346, 0.2532, 0.3259, 0.0007, 0.0012),
             "b": (0.1707, 0.0801, 0.0173, 0.1196, 0.0005, 0.3401, 0.3471),
             "c": (0.0017, 0.0109, 0.0119, 0.2515, 0.0004, 0.3423, 0.0033),
             "d": (0.0138, 0.0160, 0.2547, 0.3460, 0.3451, 0.0969, 0.0007)}

# §6.3.2, Tables 6.4-6.5: hemiplegia, adjusted r² of the linear regressions fitted on D4.
TABLE_6_4 = {"D4": (0.9778, 0.9729, 0.9855, 0.9789, 0.9359, 0.9524, 0.9650),
             "D5 - D4": (0.9495, 0.9554, 0.9161, 0.9484, 0.9315, 0.8756, 0.8113)}
TABLE_6_5 = {"D4": (0.9885, 0.9585, 0.9592, 0.9821, 0.9830, 0.9590, 0.9386),
             "D5 - D4": (0.8973, 0.9071, 0.8260, 0.9445, 0.9335, 0.9156, 0.9445)}

# §6.1: what each muscle does alone (both sides, 0.35 MPa).
SINGLE_MUSCLE = {
    "GG": "pulls the tongue forward and downward",
    "HG": "depresses the posterior of the tongue; raises the tip slightly and pulls the tongue back slightly",
    "SG": "pulls the body up slightly, only near its insertion; practically no effect on the tip",
    "TV": "narrows the body, expands it vertically, slight protrusion of the tip",
    "VR": "flattens the body; depresses the tip quite a bit",
    "SL": "raises the tongue tip",
    "IL": "shortens the body, expands it somewhat vertically, pulls the tip backward and slightly downward",
}
# §6.1.3 / Fig. 6.35: single-muscle ranges as a fraction of the full design's ("34 %-62 %"; our docs).
SINGLE_RANGE_FRACTION = (0.34, 0.62)

# ------------------------------------------------------------------------------------------ Chapter 6 verdicts
# Each statement Chapter 6 tests, in this project's words: who predicted what, what the dissertation itself
# found on its model (its own failures included), and whether the phantom was calibrated on it. ``held``: did
# the dissertation find the prediction held on its model. ``finding``: the dissertation's result, which our
# check (tonguepipe.reproduce.verdicts) tries to reproduce. ``calibrated``: the phantom (generator v2,
# docs/anatomy.md "Calibration against the dissertation") was changed until this held, so on the phantom it
# is calibration, not validation.
CHAPTER_6 = (
    {"id": "GG alone", "section": "§6.1, Fig. 6.1", "by": "anatomy (fibre directions)",
     "prediction": "genioglossus pulls the tongue forward and down", "held": True,
     "finding": "forward and down, as expected", "calibrated": True},
    {"id": "HG alone", "section": "§6.1, Fig. 6.2", "by": "anatomy",
     "prediction": "hyoglossus lowers the back of the tongue", "held": True,
     "finding": "the posterior is lowered; the tip rises a little and moves back a little", "calibrated": True},
    {"id": "SG alone", "section": "§6.1, §6.1.1, Fig. 6.3", "by": "anatomy and the speech literature (Ch. 2)",
     "prediction": "styloglossus pulls the tongue up and back", "held": False,
     "finding": "it lifts the body only near its insertion and hardly moves the tip (far less than expected)",
     "calibrated": True},
    {"id": "TV alone", "section": "§6.1, Fig. 6.4", "by": "anatomy",
     "prediction": "transversus narrows the tongue", "held": True,
     "finding": "narrower, taller, and the tip protrudes slightly", "calibrated": True},
    {"id": "VR alone", "section": "§6.1, Fig. 6.5", "by": "anatomy",
     "prediction": "verticalis flattens the tongue", "held": True,
     "finding": "flatter, and the tip drops markedly (not reported before)", "calibrated": True},
    {"id": "SL alone", "section": "§6.1, Fig. 6.6", "by": "anatomy",
     "prediction": "superior longitudinalis raises the tip", "held": True, "finding": "the tip rises",
     "calibrated": True},
    {"id": "IL alone", "section": "§6.1, Fig. 6.7", "by": "anatomy",
     "prediction": "inferior longitudinalis shortens the tongue and lowers the tip", "held": True,
     "finding": "shorter, somewhat taller, the tip back and slightly down", "calibrated": True},
    {"id": "one side", "section": "§6.1, Figs. 6.8-6.21", "by": "symmetry",
     "prediction": "one side's contraction is the one-sided version of both sides'", "held": True,
     "finding": "right and left runs mirror each other", "calibrated": False},
    {"id": "SG after a shift", "section": "§6.1.1, Fig. 6.22", "by": "the dissertation (why SG does so little)",
     "prediction": "SG acts more when the tongue sits lower and further forward, and when it pulls harder",
     "held": True, "finding": "SG's effect grew after the 5 mm shift, more after 10 mm, and at 0.7 MPa",
     "calibrated": False},
    {"id": "synergies", "section": "§6.1.3, Fig. 6.35", "by": "the dissertation",
     "prediction": "single muscles reach only part of the range that combinations reach", "held": True,
     "finding": "single-muscle postures span 34-62 % of each P1 parameter's range in D2", "calibrated": False},
    {"id": "preparatory stage", "section": "§6.2.1, Figs. 6.36, 2.1", "by": "Abd-El-Malek (1955)",
     "prediction": "GG + HG + both SG give a lowered middle and raised sides of the dorsum", "held": False,
     "finding": "a substantial disparity: his pattern did not give the shape", "calibrated": False},
    {"id": "trough", "section": "§6.2.1, Figs. 6.37, 2.2", "by": "Abd-El-Malek (1955)",
     "prediction": "adding SL to the preparatory pattern forms a trough", "held": False,
     "finding": "not produced", "calibrated": False},
    {"id": "throwing", "section": "§6.2.1, Figs. 6.38, 2.3-2.5", "by": "Abd-El-Malek (1955)",
     "prediction": "right SG with left IL throws the tip to the side and down", "held": False,
     "finding": "not produced", "calibrated": False},
    {"id": "preparatory, by the network", "section": "§6.2.1, Figs. 6.39-6.40", "by": "the dissertation",
     "prediction": "the preparatory shape can be reached with other muscles", "held": True,
     "finding": "the one shape matched, with activations from the network: mostly VR, SL and TV",
     "calibrated": False},
    {"id": "elongation", "section": "§6.2.2, Fig. 6.41", "by": "Kier and Smith (1985)",
     "prediction": "muscles that shrink the cross-section (TV + VR) elongate the tongue", "held": True,
     "finding": "TV + VR protrude the tongue", "calibrated": False},
    {"id": "shortening", "section": "§6.2.2, Fig. 6.42", "by": "Kier and Smith (1985)",
     "prediction": "the longitudinal muscles (SL + IL) shorten it", "held": True,
     "finding": "SL + IL shorten it", "calibrated": False},
    {"id": "bending", "section": "§6.2.2, Figs. 6.6-6.7", "by": "Kier and Smith (1985)",
     "prediction": "bending needs SL or IL *with* a transverse muscle resisting the shortening", "held": False,
     "finding": "not consistent: SL alone and IL alone already bend the tongue", "calibrated": False},
    {"id": "TV with SL, IL", "section": "§6.2.2, Figs. 6.43-6.44", "by": "Kier and Smith (1985)",
     "prediction": "the transverse muscle supports the longitudinal ones' bending", "held": True,
     "finding": "TV raises the body beside SL and IL; it adds to IL's curvature but not to SL's",
     "calibrated": False},
    {"id": "extreme postures", "section": "§6.2.2, Tables 6.1-6.2", "by": "Kier and Smith; Bailey and Fregosi",
     "prediction": "extreme postures come from several muscles acting together", "held": True,
     "finding": "each network-derived extreme posture (a-d) involves several muscles", "calibrated": False},
    {"id": "Halle's vowels", "section": "§6.2.3, Table 6.3, Figs. 6.55-6.60", "by": "Halle (1983)",
     "prediction": "his muscle patterns give the six vowels' postures", "held": False,
     "finding": "no posture closely resembles its vowel ([u] and [i] lower the tip, [e] like [i] with the body "
                "higher, [a] slightly back, [æ] the most lowered tip)", "calibrated": False},
    {"id": "geniohyoid line", "section": "§6.2.3, Fig. 6.53", "by": "the dissertation (its GH proxy)",
     "prediction": "geniohyoid moves the hyoid forward and up", "held": True,
     "finding": "the hyoid was moved 5 mm anterior-superior", "calibrated": True},
    {"id": "intrinsic/extrinsic split", "section": "§6.2.4, Fig. 6.61", "by": "Perkell (1969)",
     "prediction": "intrinsic muscles shape the tongue, extrinsic ones position it (distinct ranges)",
     "held": False, "finding": "both sets cover the same range in 6 of the 7 P1 parameters (not p5)",
     "calibrated": False},
    {"id": "intrinsic range", "section": "§6.2.4, Fig. 6.61", "by": "the dissertation",
     "prediction": "(an observation, not a prediction)", "held": True,
     "finding": "the intrinsic-only postures have the greater range in all 7 parameters", "calibrated": False},
    {"id": "hemiplegic PCA", "section": "§6.3.1, §6.3.4", "by": "the dissertation",
     "prediction": "the hemiplegic tongue is described with as many parameters as the normal one", "held": True,
     "finding": "P4 needs 7 components for 99 %, as P1 does", "calibrated": False},
    {"id": "hemiplegic regression", "section": "§6.3.2, Tables 6.4-6.5", "by": "the dissertation",
     "prediction": "D4's linear models generalise to D5", "held": True,
     "finding": "adjusted r² 0.81-0.96 on D5 − D4", "calibrated": False},
    {"id": "hemiplegic strategies", "section": "§6.3.3, Figs. 6.149-6.151", "by": "the dissertation",
     "prediction": "a hemiplegic tongue needs other activation patterns for the same postures", "held": True,
     "finding": "muscles' contributions to p1-p3 differ; GG and TV change sign on p2", "calibrated": False},
)
