"""Inverse kinematics: is a wrist point reachable? (models without a girdle)

The distance r from the shoulder to the wrist fixes the elbow angle:
|rH + REF rF|^2 = dH^2 + dF^2 - 2 dH dF sin E. The remaining one-parameter family of poses
(the fibre) is walked along the rotation angle R: for each R, the flexion F has two
closed-form solutions and the abduction A one, so no Euler decomposition (and no gimbal
lock) is involved. x is reachable iff some R gives angles within the coupled limits and
segments clear of the body. The margin g(R) (cm, >= 0 inside) is maximised over R by a
scan over the whole rotation range and golden-section search near the best samples.
"""

from __future__ import annotations

import math

import numpy as np

from awsapp.kernel_cache import njit

from .collision import body_clearance
from .direction_bound import direction_bound
from .forward import arm_vectors
from .limits import flexion_limits, rotation_limits, wrap_slack
from .params import (
    DEG,
    ORDER_RA_RF_RR,
    ORDER_RR_RA_RF,
    P_AM,
    P_AMAX,
    P_BODY,
    P_DF,
    P_DH,
    P_DSG,
    P_EM,
    P_EMAX,
    P_ORDER,
    P_RSCAN_HI,
    P_RSCAN_LO,
)

SCAN_STEP_DEG = 5.0
SCAN_PSI = 36
GOLDEN_STEPS = 18
BODY_ROUNDING_CM = 1e-6
ELBOW_ROUNDING_DEG = 1e-3
"""How far the elbow angle of a pose on the fibre can differ from the point's own by
rounding (the psi walk derives it from the pose: at most a few 1e-6 degrees, where asin is
steepest); an elbow slack below minus this is below zero for every pose."""


@njit(nogil=True, cache=True, inline="always")
def _angle_slack(P, a, f, r, e):
    """Smallest distance (degrees) of a pose to its joint limits; negative outside."""
    sa = wrap_slack(a, P[P_AM], P[P_AMAX])
    f_lo, f_hi = flexion_limits(P, a)  # the ranges at the pose's own A and F
    r_lo, r_hi = rotation_limits(P, a, f)
    sf = wrap_slack(f, f_lo, f_hi)
    sr = wrap_slack(r, r_lo, r_hi)
    se = min(e - P[P_EM], P[P_EMAX] - e)
    return min(min(sa, sf), min(sr, se))


@njit(nogil=True, cache=True, inline="always")
def _norm180(a):
    while a > 180.0:
        a -= 360.0
    while a <= -180.0:
        a += 360.0
    return a


@njit(nogil=True, cache=True, inline="always")
def _opposite(t, y, x):
    """atan2(-y, -x) in degrees from t = atan2(y, x) in degrees: t -+ 180, by the sign of y
    (t may have underflowed to 0 for a tiny y)."""
    if y == 0.0:
        return math.atan2(-y, -x) / DEG  # the sign of zero picks +-180
    return t - 180.0 if y > 0.0 else t + 180.0


@njit(nogil=True, cache=True, inline="always")
def _euler_slack(P, q00, q01, q02, q10, q11, q12, q20, q21, q22, e, fsign):
    """Best limit slack (degrees) over the two Euler decompositions of the humeral frame Q.

    fsign = +1 or -1 also requires the decomposition's flexion F to have that sign (F >= 0,
    F < 0): the slack is min'd with fsign·F, so a branch of the wrong sign cannot count as
    reachable (the shoulder complex's girdle hypothesis, `girdle_reach`). 0: any sign.
    """
    best = -1e9
    if P[P_ORDER] == ORDER_RR_RA_RF:  # Q = Rz(R) Ry(A) Rx(F)
        a1 = -math.asin(min(1.0, max(-1.0, q20))) / DEG
        f1 = math.atan2(q21, q22) / DEG
        r1 = math.atan2(q10, q00) / DEG
        for sign in (1.0, -1.0):
            a = a1 if sign > 0 else 180.0 - a1
            if a > 180.0:
                a -= 360.0
            f = f1 if sign > 0 else _opposite(f1, q21, q22)
            r = r1 if sign > 0 else _opposite(r1, q10, q00)
            s = _angle_slack(P, a, f, r, e)
            if fsign != 0.0:
                s = min(s, fsign * f)
            if s > best:
                best = s
    else:  # Q = Ry(A) Rx(F) Rz(R)
        f1 = -math.asin(min(1.0, max(-1.0, q12))) / DEG
        a1 = math.atan2(q02, q22) / DEG
        r1 = math.atan2(q10, q11) / DEG
        for sign in (1.0, -1.0):
            f = f1 if sign > 0 else 180.0 - f1
            if f > 180.0:
                f -= 360.0
            a = a1 if sign > 0 else _opposite(a1, q02, q22)
            r = r1 if sign > 0 else _opposite(r1, q10, q11)
            s = _angle_slack(P, a, f, r, e)
            if fsign != 0.0:
                s = min(s, fsign * f)
            if s > best:
                best = s
    return best



@njit(nogil=True, cache=True)
def _margin_r(P, x, y, z, geo, r, floor):
    """g(R): margin in cm of the best pose with rotation angle r (degrees).

    geo (reach_margin's): the elbow's sine (11), the two branches' elbow angles (degrees)
    and their cosines (12-15), which the point fixes. A pose whose joint margin is at most
    `floor` (cm) skips the body test, which could only lower it: the scan keeps only
    samples above its second best, and `floor` is that."""
    sin_e = geo[11]
    dh, df = P[P_DH], P[P_DF]
    sx = -P[P_DSG]
    dx, dy, dz = x - sx, y, z
    cr, sr = math.cos(r * DEG), math.sin(r * DEG)
    if P[P_ORDER] == ORDER_RR_RA_RF:  # Ry(A) Rx(F) v0 = Rz(-R) d
        tx, ty, tz = cr * dx + sr * dy, -sr * dx + cr * dy, dz
    else:  # Ry(A) Rx(F) (Rz(R) v0) = d
        tx, ty, tz = dx, dy, dz
    best = -1e9
    for branch in range(2):
        # the elbow angle and its cosine depend on the point alone (reach_margin's geo)
        e = geo[12] if branch == 0 else geo[14]
        if branch == 1 and P[P_EM] >= -90.0:
            break
        ce = geo[13] if branch == 0 else geo[15]
        v0y, v0z = df * ce, -dh + df * sin_e
        if P[P_ORDER] == ORDER_RR_RA_RF:
            vx, vy, vz = 0.0, v0y, v0z
        else:
            vx, vy, vz = -sr * v0y, cr * v0y, v0z
        rho = math.sqrt(vy * vy + vz * vz)
        if rho < 1e-12 or abs(ty) > rho:
            gap = -(abs(ty) - rho) / (DEG * df)  # in degree-like units, < 0
            if gap > best:
                best = gap
            continue
        phi0 = math.atan2(vz, vy)
        base = math.acos(min(1.0, max(-1.0, ty / rho)))
        for sign in (1.0, -1.0):
            f = _norm180((sign * base - phi0) / DEG)
            cf, sf = math.cos(f * DEG), math.sin(f * DEG)
            wx, wz = vx, sf * vy + cf * vz
            a = _norm180((math.atan2(tx, tz) - math.atan2(wx, wz)) / DEG)
            s = _angle_slack(P, a, f, r, e)
            if P[P_BODY] != 0.0 and s * DEG * df > floor:
                hx, hy, hz, _, _, _ = arm_vectors(P, a, f, r, e)
                ex, ey, ez = sx + hx, hy, hz
                clear = min(body_clearance(P, sx, 0.0, 0.0, ex, ey, ez),
                            body_clearance(P, ex, ey, ez, x, y, z))
                s = min(s, clear / (DEG * df))
            if s > best:
                best = s
    return best * DEG * df


@njit(nogil=True, cache=True)
def pose_margin(P, x, y, z, sx, sy, sz, ux, uy, uz, fsign, hopeless):
    """Margin (cm) of the pose with shoulder S and humerus direction u whose wrist is at W:
    the forearm direction fixes the elbow angle (two branches) and the humeral frame, whose
    Euler angles are held to the coupled limits (with a flexion of sign fsign, 0: any), and
    both segments to the body.

    Also returns the cosine of the middle Euler angle (small near gimbal lock). A pose whose
    joint margin is already below -hopeless skips the body test, which could only lower it.
    Shared by the fixed shoulder (`_margin_psi`) and the girdle's shoulder (girdle_reach).
    """
    dh, df = P[P_DH], P[P_DF]
    ex, ey, ez = sx + dh * ux, sy + dh * uy, sz + dh * uz
    wx, wy, wz = (x - ex) / df, (y - ey) / df, (z - ez) / df
    sin_e = min(1.0, max(-1.0, -(ux * wx + uy * wy + uz * wz)))
    e1 = math.asin(sin_e) / DEG
    best = -1e9
    lock = 0.0
    cos_e = math.sqrt(max(0.0, 1.0 - sin_e * sin_e))  # cos e1; cos(-180° - e1) = -cos e1
    for branch in range(2):
        e = e1 if branch == 0 else -180.0 - e1
        if branch == 1 and P[P_EM] >= -90.0:
            break
        ce = cos_e if branch == 0 else -cos_e
        if abs(ce) < 1e-9:
            ce = 1e-9
        # humeral frame columns: Q ez = -u, Q ey = (w + sinE u) / cosE, Q ex = ey x ez
        yx, yy, yz = (wx + sin_e * ux) / ce, (wy + sin_e * uy) / ce, (wz + sin_e * uz) / ce
        zx, zy, zz = -ux, -uy, -uz
        xx, xy, xz = yy * zz - yz * zy, yz * zx - yx * zz, yx * zy - yy * zx
        s = _euler_slack(P, xx, yx, zx, xy, yy, zy, xz, yz, zz, e, fsign)
        if s > best:
            best = s
        # the sine of the middle Euler angle: A in RR RA RF, F in RA RF RR
        lock = max(lock, abs(xz) if P[P_ORDER] == ORDER_RR_RA_RF else abs(zy))
    g = best * DEG * df
    if P[P_BODY] != 0.0 and g > -hopeless:
        g = min(g, body_clearance(P, sx, sy, sz, ex, ey, ez))
        g = min(g, body_clearance(P, ex, ey, ez, x, y, z))
    return g, math.sqrt(max(0.0, 1.0 - lock * lock))


@njit(nogil=True, cache=True)
def _margin_psi(P, x, y, z, geo, psi, floor):
    """g(psi): margin in cm of the pose with the elbow at angle psi on its circle (the body
    test skipped at a joint margin of at most `floor`, cm, as in `_margin_r`)."""
    cosal, sinal, dx, dy, dz = geo[0], geo[1], geo[2], geo[3], geo[4]
    px, py, pz, qx, qy, qz = geo[5], geo[6], geo[7], geo[8], geo[9], geo[10]
    cp, sp = math.cos(psi), math.sin(psi)
    ux = cosal * dx + sinal * (cp * px + sp * qx)
    uy = cosal * dy + sinal * (cp * py + sp * qy)
    uz = cosal * dz + sinal * (cp * pz + sp * qz)
    return pose_margin(P, x, y, z, -P[P_DSG], 0.0, 0.0, ux, uy, uz, 0.0, -floor)[0]


@njit(nogil=True, cache=True)
def _g(P, x, y, z, geo, kind, t, floor=-1e18):
    if kind == 0:
        return _margin_psi(P, x, y, z, geo, t, floor)
    return _margin_r(P, x, y, z, geo, t, floor)


@njit(nogil=True, cache=True, inline="always")
def fibre_geometry(P, x, y, z, geo):
    """The fibre of poses that put the wrist at (x, y, z), in `geo` (16 numbers: the
    elbow circle's cosine and sine of its half-angle, the unit direction d to the wrist,
    an orthonormal basis p, q of the plane normal to d, the elbow's sine, and both elbow
    branches' angle and cosine). Returns (True, margin) for a point the arm cannot span
    (beyond its length or within its inner sphere: the distance to that sphere, cm, and
    geo untouched), else (False, 0.0)."""
    dh, df = P[P_DH], P[P_DF]
    dx, dy, dz = x + P[P_DSG], y, z
    r = math.sqrt(dx * dx + dy * dy + dz * dz)
    if r >= dh + df:
        return True, dh + df - r
    if r <= abs(dh - df):
        return True, r - abs(dh - df)
    dx, dy, dz = dx / r, dy / r, dz / r
    cosal = (dh * dh + r * r - df * df) / (2.0 * dh * r)
    ax, ay, az = 0.0, 1.0, 0.0
    if abs(dy) > 0.9:
        ax, ay, az = 1.0, 0.0, 0.0
    px, py, pz = ay * dz - az * dy, az * dx - ax * dz, ax * dy - ay * dx
    pn = math.sqrt(px * px + py * py + pz * pz)
    px, py, pz = px / pn, py / pn, pz / pn
    geo[0], geo[1] = cosal, math.sqrt(max(0.0, 1.0 - cosal * cosal))
    geo[2], geo[3], geo[4] = dx, dy, dz
    geo[5], geo[6], geo[7] = px, py, pz
    geo[8], geo[9], geo[10] = dy * pz - dz * py, dz * px - dx * pz, dx * py - dy * px
    geo[11] = sin_e = (dh * dh + df * df - r * r) / (2.0 * dh * df)
    e1 = math.asin(sin_e) / DEG
    e2 = -180.0 - e1
    geo[12], geo[13] = e1, math.cos(e1 * DEG)
    geo[14], geo[15] = e2, math.cos(e2 * DEG)
    return False, 0.0


@njit(nogil=True, cache=True)
def reach_margin(P, x, y, z):
    """Largest margin (cm) over all poses putting the wrist at (x, y, z); >= 0: reachable
    (`reach_margin_from`, its scans started at their beginnings)."""
    return reach_margin_from(P, x, y, z, 0, 0)[0]


@njit(nogil=True, cache=True, inline="always")
def inside_body(P, x, y, z):
    """How deep (cm, < 0) the wrist point lies inside the trunk, neck or head, or 0.0
    outside them or without the body test. Inside, every pose's forearm ends in the body:
    each clearance is a minimum over its segment, so it is at most the point's own, and
    every pose's margin is below zero (two thirds of the unreached points that the proof
    left to the walk on three cohort rows, docs/cohorts.md). BODY_ROUNDING_CM keeps the
    surface to the full test."""
    if P[P_BODY] == 0.0:
        return 0.0
    c = body_clearance(P, x, y, z, x, y, z)
    return c if c < -BODY_ROUNDING_CM else 0.0


@njit(nogil=True, cache=True, inline="always")
def _r_scan(P):
    """The rotation scan's first sample, step and count (its samples: lo + i step, i in
    0..count)."""
    lo = P[P_RSCAN_LO]
    count = max(2, int(math.ceil((P[P_RSCAN_HI] - lo) / SCAN_STEP_DEG)))
    return lo, (P[P_RSCAN_HI] - lo) / count, count


@njit(nogil=True, cache=True)
def reach_margin_from(P, x, y, z, start_psi, start_r, r_first=False):
    """(margin, psi sample, R sample): the largest margin (cm) over all poses putting the
    wrist at (x, y, z), >= 0 reachable, and which samples of the two scans found a
    reachable pose (-1: none).

    The fibre is searched along two parameters: the elbow's angle psi on its circle (even
    steps along the fibre, but the Euler split of A and R turns fast near gimbal lock) and
    the rotation angle R (no lock, but poor where the fibre keeps R nearly constant). Each
    is good where the other is weak: both are scanned, then the best samples of each are
    refined by golden-section search. Before that, two proofs of "unreachable" that the
    point alone allows: an elbow angle beyond its limits, and (order RA RF RR) no humerus
    direction on the elbow circle within the abduction and flexion limits
    (`direction_bound`), and a wrist inside the body (`inside_body`). With r_first (the
    last point was reached in the scan of R) the R sample start_r is tried before the body
    and the proof. Where the proof meets a pose within the joint limits, that pose is
    tried next: clear of the body, it reaches (a reaching pose is an answer wherever it
    lies on the fibre; the scans' samples might have missed a narrow window, so this can
    only add reached points: none of the 778 000 recorded points of the session-12 check,
    cohort rows and rows with abduction 180°, changed, but two of 30 cohort rows' volumes
    moved, +0.5 % and +0.02 %, hence ENGINE_VERSION 8).

    The scans visit their samples outwards from start_psi and start_r, both ways: the same
    samples in another order, so the answer is the same (but for a tie of two samples'
    margins, which chooses where golden-section search starts), and a
    caller that starts where the last point of a neighbourhood was reached finds a
    reachable pose at once (`reachable_points`).
    """
    geo = np.empty(16)
    no_fibre, margin = fibre_geometry(P, x, y, z, geo)
    if no_fibre:
        return margin, -1, -1
    df, e1, e2 = P[P_DF], geo[12], geo[14]
    # The elbow angle is the point's alone (both branches, within rounding in the psi
    # walk's poses): beyond the elbow's limits every pose's slack is below zero.
    se = min(e1 - P[P_EM], P[P_EMAX] - e1)
    if P[P_EM] < -90.0:
        se = max(se, min(e2 - P[P_EM], P[P_EMAX] - e2))
    if se < -ELBOW_ROUNDING_DEG:
        return se * DEG * df, -1, -1
    if r_first:  # one of the R scan's own samples
        lo, step_r, _ = _r_scan(P)
        g = _g(P, x, y, z, geo, 1, lo + start_r * step_r)
        if g >= 0.0:
            return g, -1, start_r
    inside = inside_body(P, x, y, z)
    if inside < 0.0:
        return inside, -1, -1
    if P[P_ORDER] == ORDER_RA_RF_RR:  # A and F follow the humerus direction alone
        # a neighbour's reachable pose first: it is one of the scan's own samples
        step = 2.0 * math.pi / SCAN_PSI  # as fibre_search computes its samples
        g = _g(P, x, y, z, geo, 0, 0.0 + start_psi * step)
        if g >= 0.0:
            return g, start_psi, -1
        proved, bound = direction_bound(P, geo, x, y, z)
        if proved:
            return bound * DEG * df, -1, -1
        if bound >= 0.0:  # a pose within the joint limits: the walk starts at its sample
            start_psi = int(round(bound / step)) % SCAN_PSI
            g = _g(P, x, y, z, geo, 0, bound)
            if g >= 0.0:
                return g, start_psi, -1
    return fibre_search(P, x, y, z, geo, start_psi, start_r)


@njit(nogil=True, cache=True)
def fibre_search(P, x, y, z, geo, start_psi=0, start_r=0):
    """(margin, psi sample, R sample): the largest margin (cm) the scans of psi and R and
    their golden-section searches find on the fibre of `geo`, and the sample of either
    scan that found a reachable pose (`reach_margin_from`'s search, without its proofs)."""
    starts = np.empty(4)
    steps = np.empty(4)
    kinds = np.empty(4, dtype=np.int64)
    values = np.full(4, -1e18)
    for kind in range(2):
        if kind == 0:
            lo, count = 0.0, SCAN_PSI
            step = 2.0 * math.pi / count
        else:
            lo, step, count = _r_scan(P)
        start = start_psi if kind == 0 else start_r
        for k in range(count + 1):
            # outwards from the start, both ways: a neighbour's window may lie either side
            off = (k + 1) // 2 if k % 2 else -(k // 2)
            i = (start + off) % (count + 1)
            t = lo + i * step
            j = 2 * kind  # keep the best two samples of each parameter
            g = _g(P, x, y, z, geo, kind, t, values[j + 1])
            if g >= 0.0:
                return (g, i, -1) if kind == 0 else (g, -1, i)
            if g > values[j]:
                values[j + 1], starts[j + 1] = values[j], starts[j]
                values[j], starts[j] = g, t
            elif g > values[j + 1]:
                values[j + 1], starts[j + 1] = g, t
            kinds[j], kinds[j + 1] = kind, kind
            steps[j], steps[j + 1] = step, step
    best = values.max()
    invphi = 0.6180339887498949
    # the best candidate first: a narrow window is most often found there (the same four
    # searches run in any order unless one reaches)
    for k in np.argsort(-values):
        if values[k] < -1e17:
            continue
        kind = kinds[k]
        lo, hi = starts[k] - steps[k], starts[k] + steps[k]
        c = hi - invphi * (hi - lo)
        d = lo + invphi * (hi - lo)
        gc = _g(P, x, y, z, geo, kind, c)
        gd = _g(P, x, y, z, geo, kind, d)
        for _ in range(GOLDEN_STEPS):
            if max(gc, gd) >= 0.0:
                return max(gc, gd), -1, -1
            if gc > gd:
                hi, d, gd = d, c, gc
                c = hi - invphi * (hi - lo)
                gc = _g(P, x, y, z, geo, kind, c)
            else:
                lo, c, gc = c, d, gd
                d = lo + invphi * (hi - lo)
                gd = _g(P, x, y, z, geo, kind, d)
        best = max(best, max(gc, gd))
    return best, -1, -1


@njit(nogil=True, cache=True)
def reachable_points(P, pts, out):
    """out[i] = 1 where pts[i] (cm, left arm) is reachable, else 0.

    Each point's scans start at the samples that reached the last reachable point: the
    callers hand over neighbours together (lattice rows, cubes' corners), whose reachable
    poses lie near each other on their fibres."""
    start_psi = start_r = 0
    r_first = False
    for i in range(pts.shape[0]):
        g, hit_psi, hit_r = reach_margin_from(P, pts[i, 0], pts[i, 1], pts[i, 2], start_psi,
                                              start_r, r_first)
        out[i] = 1 if g >= 0.0 else 0
        if hit_psi >= 0:
            start_psi = hit_psi
        if hit_r >= 0:
            start_r = hit_r
        if g >= 0.0:  # where the next point looks first (a golden-section hit: no change)
            r_first = hit_r >= 0 or (r_first and hit_psi < 0)
