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
