"""Forward kinematics: where a pose puts shoulder, elbow and wrist, and whether it passes
through the body.

rW = Rde Rrp T rSG + R (rH + REF rF) (2007 eq. 2.1; the simplified model has no girdle,
2004 eq. 12 with the forearm inside the shoulder rotation). The girdle takes its position
from the humeral elevation φ of the angles A, F (eq. A.4, `limits.humeral_elevation`).

`pose` addresses a configuration by normalised coordinates u in [0, 1]^6 (A, F, R, E and the
two girdle angles as shares of their ranges), which map onto the coupled joint-limit
domain; `pose_angles` takes the angles themselves.
"""

from __future__ import annotations

import math

from awsapp.kernel_cache import njit

from .collision import segment_hits_body
from .limits import flexion_limits, girdle_shoulder, humeral_elevation, rotation_limits
from .params import DEG, ORDER_RR_RA_RF, P_AM, P_AMAX, P_BODY, P_DF, P_DH, P_EM, P_EMAX, P_ORDER


@njit(nogil=True, cache=True, inline="always")
def pose_ranges(P, ua, uf):
    """Angles A, F (degrees) for the shares (ua, uf), and the rotation range there.

    Returns (a, f, flexion width, r_lo, rotation width); a negative width means the
    coupled range is empty there.
    """
    a = P[P_AM] + ua * (P[P_AMAX] - P[P_AM])
    f_lo, f_hi = flexion_limits(P, a)
    f = f_lo + uf * (f_hi - f_lo)
    r_lo, r_hi = rotation_limits(P, a, f)
    return a, f, f_hi - f_lo, r_lo, r_hi - r_lo


@njit(nogil=True, cache=True, inline="always")
def arm_vectors(P, a, f, r, e):
    """Elbow and wrist relative to the glenohumeral centre, left arm.

    rW - rS = R (rH + REF rF) with R = RR RA RF or RA RF RR; the forearm turns with the
    humerus.
    """
    dh = P[P_DH]
    df = P[P_DF]
    sa, ca = math.sin(a * DEG), math.cos(a * DEG)
    sf, cf = math.sin(f * DEG), math.cos(f * DEG)
    sr, cr = math.sin(r * DEG), math.cos(r * DEG)
    se, ce = math.sin(e * DEG), math.cos(e * DEG)
    # humerus (0, 0, -dh) and forearm-tip vector v = (0, df ce, -dh + df se)
    vx, vy, vz = 0.0, df * ce, -dh + df * se
    hx, hy, hz = 0.0, 0.0, -dh
    if P[P_ORDER] == ORDER_RR_RA_RF:
        # RF about x
        vy, vz = cf * vy - sf * vz, sf * vy + cf * vz
        hy, hz = cf * hy - sf * hz, sf * hy + cf * hz
        # RA about y
        vx, vz = ca * vx + sa * vz, -sa * vx + ca * vz
        hx, hz = ca * hx + sa * hz, -sa * hx + ca * hz
        # RR about z
        vx, vy = cr * vx - sr * vy, sr * vx + cr * vy
        hx, hy = cr * hx - sr * hy, sr * hx + cr * hy
    else:
        vx, vy = cr * vx - sr * vy, sr * vx + cr * vy
        vy, vz = cf * vy - sf * vz, sf * vy + cf * vz
        hy, hz = cf * hy - sf * hz, sf * hy + cf * hz
        vx, vz = ca * vx + sa * vz, -sa * vx + ca * vz
        hx, hz = ca * hx + sa * hz, -sa * hx + ca * hz
    return hx, hy, hz, vx, vy, vz


@njit(nogil=True, cache=True, inline="always")
def _place(P, a, f, r, e, ude, urp, out):
    """Shoulder, elbow and wrist (9 floats, cm, left arm) of the pose with these angles."""
    hx, hy, hz, vx, vy, vz = arm_vectors(P, a, f, r, e)
    sx, sy, sz = girdle_shoulder(P, humeral_elevation(a, f), ude, urp)
    out[0], out[1], out[2] = sx, sy, sz
    out[3], out[4], out[5] = sx + hx, sy + hy, sz + hz
    out[6], out[7], out[8] = sx + vx, sy + vy, sz + vz


@njit(nogil=True, cache=True, inline="always")
def _collides(P, out):
    if P[P_BODY] == 0.0:
        return False
    return segment_hits_body(P, out[0], out[1], out[2], out[3], out[4], out[5]) or \
        segment_hits_body(P, out[3], out[4], out[5], out[6], out[7], out[8])


@njit(nogil=True, cache=True)
def pose_angles(P, a, f, r, e, ude, urp, out):
    """Geometry of the pose with explicit angles (degrees; girdle as shares of its range).

    Returns 2 when a segment passes through the body, else 0. Limits are not checked.
    """
    _place(P, a, f, r, e, ude, urp, out)
    return 2 if _collides(P, out) else 0


@njit(nogil=True, cache=True)
def pose(P, u, out):
    """Evaluate one configuration u (len 6: A, F, R, E, de, rp in [0, 1]).

    Writes shoulder, elbow, wrist (9 floats, cm, left arm) into out. Returns 0 for a valid
    pose, 1 when the coupled range is empty there, 2 when an arm segment passes through the
    body. With a non-zero return the geometry is still written (for an empty range, at its
    middle), so a drawing of the pose always has something to show.
    """
    a, f, f_w, r_lo, r_w = pose_ranges(P, u[0], u[1])
    status = 0
    if f_w < 0.0 or r_w < 0.0:
        status = 1
        r = r_lo + 0.5 * r_w
    else:
        r = r_lo + u[2] * r_w
    e = P[P_EM] + u[3] * (P[P_EMAX] - P[P_EM])
    _place(P, a, f, r, e, u[4], u[5], out)
    if status == 0 and _collides(P, out):
        status = 2
    return status
