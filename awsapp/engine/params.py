"""The parameter vector P (float64) that every compiled kernel reads, and the model codes.

`problem.parameter_vector` packs inputs and settings into it (left arm, cm, degrees).
The codes are module constants so that numba compiles the comparisons as constants.
"""

from __future__ import annotations

import math

MODEL_SIMPLIFIED = 0  # 2004: one spherical shoulder joint, coupled limits
MODEL_SHOULDER_COMPLEX = 1  # 2007: girdle driven by the humeral elevation (eqs. A.4-A.7)
MODEL_NO_GIRDLE = 2  # Savić 1990: constant independent limits, no girdle
MODEL_CONSTANT_GIRDLE = 3  # Lenarčič & Umek 1994: girdle over constant ranges
MODEL_CODES = {"simplified": MODEL_SIMPLIFIED, "shoulder-complex": MODEL_SHOULDER_COMPLEX,
               "no-girdle": MODEL_NO_GIRDLE, "constant-girdle": MODEL_CONSTANT_GIRDLE}

ORDER_RR_RA_RF = 0  # the 2004 paper's R = RR RA RF
ORDER_RA_RF_RR = 1  # the 2007 paper's R = RA RF RR
ORDER_CODES = {"RR*RA*RF": ORDER_RR_RA_RF, "RA*RF*RR": ORDER_RA_RF_RR}

# Indices into P.
P_MODEL, P_ORDER = 0, 1  # index 2 is free
P_AM, P_AMAX, P_FM, P_FMAX, P_RM, P_RMAX, P_EM, P_EMAX = 3, 4, 5, 6, 7, 8, 9, 10
P_DSG, P_DH, P_DF = 11, 12, 13
P_BODY, P_TA, P_TB, P_TCY, P_TTOP, P_TBOT = 14, 15, 16, 17, 18, 19
P_NR, P_NTOP, P_HR, P_HCZ, P_HCY = 20, 21, 22, 23, 24
P_RSCAN_LO, P_RSCAN_HI = 25, 26  # the whole span the coupled rotation limits can reach
P_SIZE = 27

DEG = math.pi / 180.0
