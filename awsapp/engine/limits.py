"""The papers' joint limits and girdle formulas (angles in degrees): their one definition.

Every caller uses these functions: the compiled kernels (numba inlines them), plain Python
(a numba function is callable from Python) and numpy code (the range formulas are plain
arithmetic, so numba compiles them for arrays as well as for floats).

The first group is the formulas as printed (2004 eqs. 7-9 = 2007 eqs. A.1-A.3, 2007 eqs.
A.4-A.7). The second group says which of them applies under which model, reading the
kernels' parameter vector (`params.py`).
"""

from __future__ import annotations

import math

from awsapp.kernel_cache import njit

from .params import (
    MODEL_CONSTANT_GIRDLE,
    MODEL_NO_GIRDLE,
    MODEL_SHOULDER_COMPLEX,
    P_DSG,
    P_FM,
    P_FMAX,
    P_MODEL,
    P_RM,
    P_RMAX,
)


@njit(nogil=True, cache=True, inline="always")
def flexion_range(f_min, f_max, a):
    """2004 eq. 8 / 2007 eq. A.2: φF ∈ [φFm + φA/3, φFM − φA/6] at abduction a."""
    return f_min + a / 3.0, f_max - a / 6.0


@njit(nogil=True, cache=True, inline="always")
def rotation_range(r_min, r_max, a, f):
    """2004 eq. 9 / 2007 eq. A.3: the internal/external rotation range at abduction a and
    flexion f: [φRm + 7φA/9 − φF/9 + 2φAφF/810, φRM + 4φA/9 − 5φF/9 + 5φAφF/810]."""
    lo = r_min + 7.0 * a / 9.0 - f / 9.0 + 2.0 * a * f / 810.0
    hi = r_max + 4.0 * a / 9.0 - 5.0 * f / 9.0 + 5.0 * a * f / 810.0
    return lo, hi


@njit(nogil=True, cache=True, inline="always")
def humeral_elevation(a, f):
    """Eq. A.4: the humeral elevation φ = arccos(cos φA cos φF) (degrees) at abduction a and
    flexion f, with "φ >= 0 anteriorly and φ < 0 posteriorly": φ >= 0 when φF >= 0
    (elevation through flexion), φ < 0 through retroflexion.

    |φ| is the humerus' angle from hanging, arccos(−u_z) of its direction u in either
    rotation order; the sign follows the flexion angle, not where the humerus points, so
    the girdle is a function of the outer angles φA, φF alone (never of φR). In the printed
    order RA RF RR the two coincide (u_y = sin φF); in RR RA RF they differ.
    """
    c = math.cos(a * (math.pi / 180.0)) * math.cos(f * (math.pi / 180.0))
    phi = math.acos(min(1.0, max(-1.0, c))) * (180.0 / math.pi)
    return phi if f >= 0.0 else -phi


@njit(nogil=True, cache=True, inline="always")
def girdle_length_ratio(phi):
    """Eq. A.5: dSG/d0 = −1.6·10⁻⁵ φ² + 3·10⁻⁴ φ + 1, the girdle's contraction."""
    return -1.6e-5 * phi * phi + 3e-4 * phi + 1.0


@njit(nogil=True, cache=True, inline="always")
def elevation_range(phi):
    """Eq. A.6: the girdle's depression (−) / elevation (+) range at humeral elevation φ."""
    return 0.0021 * phi * phi - 0.04 * phi - 14.0, 0.0013 * phi * phi - 0.03 * phi + 30.0


@njit(nogil=True, cache=True, inline="always")
def protraction_range(phi):
    """Eq. A.7: the girdle's retraction (−) / protraction (+) range at humeral elevation φ."""
    return -0.0012 * phi * phi + 0.15 * phi - 26.0, -0.0022 * phi * phi + 0.15 * phi + 30.0


@njit(nogil=True, cache=True, inline="always")
def wrap_slack(v, lo, hi):
    """How far angle v lies inside [lo, hi] (degrees, < 0 outside), v read modulo 360°."""
    best = -1e9
    for k in (-360.0, 0.0, 360.0):
        s = min(v + k - lo, hi - v - k)
        if s > best:
            best = s
    return best


# ------------------------------------------------------------------------------------------
# Which limits each model uses (P: the kernels' parameter vector, see params.py).
# ------------------------------------------------------------------------------------------


@njit(nogil=True, cache=True, inline="always")
def flexion_limits(P, a):
    """The flexion range at abduction a: constant for Savić's model, else eq. A.2."""
    if P[P_MODEL] == MODEL_NO_GIRDLE:
        return P[P_FM], P[P_FMAX]
    return flexion_range(P[P_FM], P[P_FMAX], a)


@njit(nogil=True, cache=True, inline="always")
def rotation_limits(P, a, f):
    """The rotation range at (a, f): constant for Savić's model, else eq. A.3."""
    if P[P_MODEL] == MODEL_NO_GIRDLE:
        return P[P_RM], P[P_RMAX]
    return rotation_range(P[P_RM], P[P_RMAX], a, f)


@njit(nogil=True, cache=True, inline="always")
def girdle_ranges(P, phi):
    """(de_lo, de_hi, rp_lo, rp_hi, dSG/d0) of the girdle at humeral elevation φ.

    Shoulder complex: eqs. A.5-A.7. Constant girdle (Lenarčič & Umek): the ranges of the
    reference pose (φ = 0) everywhere, no length change. Models without a girdle: none.
    """
    model = P[P_MODEL]
    if model == MODEL_SHOULDER_COMPLEX:
        de_lo, de_hi = elevation_range(phi)
        rp_lo, rp_hi = protraction_range(phi)
        return de_lo, de_hi, rp_lo, rp_hi, girdle_length_ratio(phi)
    if model == MODEL_CONSTANT_GIRDLE:
        de_lo, de_hi = elevation_range(0.0)
        rp_lo, rp_hi = protraction_range(0.0)
        return de_lo, de_hi, rp_lo, rp_hi, 1.0
    return 0.0, 0.0, 0.0, 0.0, 1.0


@njit(nogil=True, cache=True, inline="always")
def girdle_shoulder(P, phi, ude, urp):
    """Glenohumeral centre of the left arm (cm): Rde Rrp T rSG of eq. 2.1.

    The girdle angles are the shares ude, urp (0..1) of their ranges at φ (0.5: the middle).
    Rrp turns about z with protraction (+) forward, then Rde about y with elevation (+) up,
    applied to rSG = (−dSG, 0, 0) of length d0 · (eq. A.5).
    """
    de_lo, de_hi, rp_lo, rp_hi, ratio = girdle_ranges(P, phi)
    d = P[P_DSG] * ratio
    de = (de_lo + ude * (de_hi - de_lo)) * (math.pi / 180.0)
    rp = (rp_lo + urp * (rp_hi - rp_lo)) * (math.pi / 180.0)
    x = -d * math.cos(rp)
    return x * math.cos(de), d * math.sin(rp), -x * math.sin(de)


@njit(nogil=True, cache=True)
def limit_extent(P, a_lo, a_hi, samples):
    """Over a samples x samples grid of (A, share of the F range), the widest flexion and
    rotation ranges and the lowest and highest rotation limits (degrees).

    Returns (f width, r width, r lowest, r highest); r lowest > r highest when the coupled
    rotation range is empty everywhere. Used to size the sweep and the inverse scan.
    """
    f_w_max, r_w_max = -1e300, -1e300
    r_min, r_max = 1e300, -1e300
    for i in range(samples):
        a = a_lo + (a_hi - a_lo) * i / (samples - 1)
        f_lo, f_hi = flexion_limits(P, a)
        f_w_max = max(f_w_max, f_hi - f_lo)
        for j in range(samples):
            f = f_lo + (f_hi - f_lo) * j / (samples - 1)
            r_lo, r_hi = rotation_limits(P, a, f)
            r_w_max = max(r_w_max, r_hi - r_lo)
            if r_hi >= r_lo:
                r_min = min(r_min, r_lo)
                r_max = max(r_max, r_hi)
    return f_w_max, r_w_max, r_min, r_max


@njit(nogil=True, cache=True)
def girdle_reach(P, rows):
    """Farthest (cm) the girdle moves the shoulder from rest, over φ in −180..180 in steps
    of 0.5° and the girdle shares in `rows` ((k, 2) array): sizes the cube around the
    workspace."""
    far = 0.0
    for i in range(721):
        phi = -180.0 + 0.5 * i
        for g in range(rows.shape[0]):
            x, y, z = girdle_shoulder(P, phi, rows[g, 0], rows[g, 1])
            far = max(far, math.sqrt((x + P[P_DSG]) ** 2 + y * y + z * z))
    return far
