"""A proof that no pose on a point's fibre is within the abduction, flexion and rotation
limits: the cheap way to say "unreachable" (issue 28).

In the rotation order RA RF RR the humerus direction u = (−sin A cos F, sin F, −cos A cos F)
fixes A and F (two Euler readings: (A, F) and (A ± 180°, 180° − F)). A wrist point fixes
the circle of elbow positions: the fibre of poses is the whole arm turning about the
shoulder-wrist axis d, u(ψ) = c + a cos ψ + b sin ψ with c = cos α d, a = sin α p,
b = sin α q (`inverse.fibre_geometry`), and R is where the forearm then points about the
humerus. If the joint slack s(ψ) (degrees, the minimum `inverse._angle_slack` takes,
without the elbow, which the point alone fixes and `inverse.reach_margin` checks first,
and without the body, which could only lower it) is below zero for every ψ, no pose is
within the limits: the point is unreachable.

The proof bounds s over arcs of ψ by the exact ranges of the Euler angles there
(`_exact_bound`): u_y = c_y + ρ cos(ψ − θ) gives F's range in closed form, and A and R
are both angles atan2(N, D) of two such first-order sums (A of −u_x and −u_z; R of the
humeral frame's (Q ex)_y = (w_x u_z − w_z u_x) / (dF cos E) and (Q ey)_y, in which u's
products cancel), whose rate has the sign of K + M cos(ψ − θ) (the squares cancel too):
each is monotone between at most two roots, so its range over an arc is unwrapped from the
ends and the roots (`_turns`, `_unwrap`). The limits are linear (flexion, in A: 2004 eq.
8) and bilinear (rotation, in A and F: eq. 9), so over an arc each slack is at most what
the ranges' corners allow; each range is cut into the turns the kernels read A and F in
(within ±180°), where the limits, which depend on them, jump. Arcs whose bound is not below
zero are halved, up to BOUND_DEPTH times; a sample within the limits, an arc that reaches
a pole, or too many samples end the proof unfinished, and the point goes to the full
search (`inverse.fibre_search`), which starts at that sample. With an abduction range that
ends at 180°, the slack just past A = −180° tends to −0 and no bound shows it negative:
there a piece of A from the cut to below the range counts as proved (`_piece_slack`, with
its one exception).

Session 11 bounded the arcs by Lipschitz constants of the Euler angles' speeds; the exact
ranges (session 12) need no speeds, hold up to the pole and prove more with fewer samples
(a proved point of a cohort row 5.2-5.8 µs then, 2.6-2.9 µs now; docs/cohorts.md). Nine in
ten of the unreached points inside the ball of reach of a cohort row are outside the joint
limits on their whole fibre (the rest are kept out by the body). The proof's answer is
the full search's whenever it finds a proof: each of that search's poses has a slack of at
most s(ψ).
"""

from __future__ import annotations

import math

import numpy as np

from awsapp.kernel_cache import njit

from .limits import flexion_limits, rotation_limits
from .params import DEG, P_AM, P_AMAX, P_DF, P_DH, P_DSG, P_EM

BOUND_SAMPLES = 4
"""Samples of the first pass around the circle (every 90°); finer passes only where the
bound needs them. With the exact ranges of A and F, 4 took 3.9 µs a proved point of a
cohort row against 4.6 µs with 8; with the whole proof exact, 2, 3 and 4 took the same time
on six cohort rows' exact tests (docs/cohorts.md)."""

BOUND_DEPTH = 11
"""How often an interval may be halved (to 90°/2048 ≈ 0.04°): the proof then decides all
but one of the 34 328 points of three cohort rows that session 11's proof (8 samples, 10
halvings) decided."""

BOUND_EVALS = 300
"""Most samples one proof may take before the point goes to the full test."""

ROUNDING_DEG = 1e-3
"""A proof needs every bound below minus this: the full test's poses are the circle's up
to rounding (a few 1e-9 of a degree)."""

POLE_DEG = 89.999
"""The exact ranges hold however fast A and R turn near a pole; only an arc that may pass
the pole itself (A undefined) is not bounded."""


@njit(nogil=True, cache=True, inline="always")
def _slack(v, lo, hi):
    """How far angle v lies inside [lo, hi] (degrees), v read modulo 360°: at least
    `limits.wrap_slack`, which reads v in three turns only, and equal to it at the kernels'
    own angles."""
    d = v - 0.5 * (lo + hi)
    if abs(d) > 180.0:  # seldom: the kernels' angles lie within a turn or two
        d -= 360.0 * math.floor(d / 360.0 + 0.5)
    return 0.5 * (hi - lo) - abs(d)


@njit(nogil=True, cache=True, inline="always")
def _joint_slack(P, a, f, r, use_r):
    """Joint slack (degrees) of abduction a, flexion f and (use_r) rotation r in their
    coupled ranges."""
    f_lo, f_hi = flexion_limits(P, a)
    s = min(_slack(a, P[P_AM], P[P_AMAX]), _slack(f, f_lo, f_hi))
    if not use_r:
        return s
    r_lo, r_hi = rotation_limits(P, a, f)
    return min(s, _slack(r, r_lo, r_hi))


ROW = 6
"""A sample's numbers: psi, A1, A2, latitude (= F1; F2 = 180° − latitude), R1, R2."""


@njit(nogil=True, cache=True, inline="always")
def _f2(lat):
    f = 180.0 - lat
    return f - 360.0 if f > 180.0 else f


@njit(nogil=True, cache=True, inline="always")
def _turned(angle):
    """The angle half a turn on, within [-180°, 180°]: atan2(-y, -x) of atan2(y, x), up to
    rounding (far below ROUNDING_DEG)."""
    return angle - 180.0 if angle > 0.0 else angle + 180.0


@njit(nogil=True, cache=True)
def _sample(P, geo, wx, wy, wz, psi, use_r, row):
    """The pose at psi into row (ROW); returns its best joint slack over both readings.
    (wx, wy, wz): the wrist relative to the shoulder."""
    cosal, sinal = geo[0], geo[1]
    cp, sp = math.cos(psi), math.sin(psi)
    ux = cosal * geo[2] + sinal * (cp * geo[5] + sp * geo[8])
    uy = cosal * geo[3] + sinal * (cp * geo[6] + sp * geo[9])
    uz = cosal * geo[4] + sinal * (cp * geo[7] + sp * geo[10])
    row[0] = psi
    row[1] = math.atan2(-ux, -uz) / DEG
    row[2] = _turned(row[1])
    row[3] = math.asin(min(1.0, max(-1.0, uy))) / DEG
    if use_r:  # the humeral frame as `inverse.pose_margin` builds it
        dh, df, sin_e, cos_e = P[P_DH], P[P_DF], geo[11], geo[13]
        yx = ((wx - dh * ux) / df + sin_e * ux) / cos_e  # Q ey = (w + sin E u) / cos E
        yy = ((wy - dh * uy) / df + sin_e * uy) / cos_e
        yz = ((wz - dh * uz) / df + sin_e * uz) / cos_e
        xy = yx * uz - yz * ux  # (Q ey × Q ez)_y with Q ez = -u
        row[4] = math.atan2(xy, yy) / DEG
        row[5] = _turned(row[4])
    else:
        row[4] = row[5] = 0.0
    return max(_joint_slack(P, row[1], row[3], row[4], use_r),
               _joint_slack(P, row[2], _f2(row[3]), row[5], use_r))


CIRCLE = 16
"""A fibre's numbers for the exact ranges (`_circle`): the latitude's extremes and where
they are (0-3), then A's and R's turning points (`_turns`, 4-9 and 10-15)."""


@njit(nogil=True, cache=True, inline="always")
def _turns(n0, n1, n2, d0, d1, d2, out, at):
    """Where the angle atan2(N, D) of N = n0 + n1 cos ψ + n2 sin ψ, D = d0 + d1 cos ψ +
    d2 sin ψ turns, into out[at:at + 6]. Its rate has the sign of N'D - ND' =
    K + Mc cos ψ + Ms sin ψ (the squares cancel: K = n2 d1 - n1 d2, Mc = n2 d0 - n0 d2,
    Ms = n0 d1 - n1 d0), so it rises between the roots θ ∓ acos(-K/M) (at, at + 1, in
    [0, 2π)), where it reads out[at + 4], out[at + 5]; out[at + 2] = 1 where there are
    roots, else it turns one way all round, rising where out[at + 3] = 1."""
    k = n2 * d1 - n1 * d2
    mc, ms = n2 * d0 - n0 * d2, n0 * d1 - n1 * d0
    m = math.sqrt(mc * mc + ms * ms)
    out[at + 2] = 0.0
    out[at + 3] = 1.0 if k > 0.0 else 0.0
    if m > abs(k):
        half = math.acos(-k / m)
        theta = math.atan2(ms, mc)
        for j in range(2):
            psi = theta - half if j == 0 else theta + half
            out[at + j] = _turn(psi)
            cp, sp = math.cos(psi), math.sin(psi)
            out[at + 4 + j] = math.atan2(n0 + n1 * cp + n2 * sp, d0 + d1 * cp + d2 * sp) / DEG
        out[at + 2] = 1.0


@njit(nogil=True, cache=True, inline="always")
def _circle(P, geo, wx, wy, wz, use_r, out):
    """The humerus direction u(ψ) = c + a cos ψ + b sin ψ (c = cos α d, a = sin α p,
    b = sin α q) into out: u_y = c_y + ρ cos(ψ − θ) has its largest and smallest latitude
    at θ and θ + π (0-3); A = atan2(−u_x, −u_z) and R = atan2((Q ex)_y, (Q ey)_y) are both
    angles of two such sums (`_turns`): (Q ex)_y = (w_x u_z − w_z u_x) / (dF cos E) and
    (Q ey)_y = (w_y + (dF sin E − dH) u_y) / (dF cos E), whose terms in u × u cancel."""
    cosal, sinal = geo[0], geo[1]
    cx, cy, cz = cosal * geo[2], cosal * geo[3], cosal * geo[4]
    ax, ay, az = sinal * geo[5], sinal * geo[6], sinal * geo[7]
    bx, by, bz = sinal * geo[8], sinal * geo[9], sinal * geo[10]
    rho = math.sqrt(ay * ay + by * by)
    theta = math.atan2(by, ay)
    out[0] = math.asin(min(1.0, cy + rho)) / DEG
    out[1] = _turn(theta)
    out[2] = math.asin(max(-1.0, cy - rho)) / DEG
    out[3] = _turn(theta + math.pi)
    _turns(-cx, -ax, -bx, -cz, -az, -bz, out, 4)
    if use_r:  # the common factor 1 / (dF cos E) > 0 leaves the angle as it is
        kappa = P[P_DF] * geo[11] - P[P_DH]
        _turns(wx * cz - wz * cx, wx * az - wz * ax, wx * bz - wz * bx,
               wy + kappa * cy, kappa * ay, kappa * by, out, 10)


@njit(nogil=True, cache=True, inline="always")
def _turn(psi):
    """psi (radians, within two turns of zero) in [0, 2π)."""
    two_pi = 2.0 * math.pi
    psi = psi + two_pi if psi < 0.0 else psi
    return psi - two_pi if psi >= two_pi else psi


@njit(nogil=True, cache=True, inline="always")
def _after(psi, lo):
    """How far psi in [0, 2π) lies after lo in [0, 2π], in [0, 2π)."""
    t = psi - lo
    return t + 2.0 * math.pi if t < 0.0 else t


@njit(nogil=True, cache=True, inline="always")
def _range_slack(lo, hi, s_lo, s_hi, m_lo, m_hi):
    """Largest `_slack` of a value in [lo, hi] against ranges whose middle lies in
    [m_lo, m_hi] and whose half-width is at most (s_hi - s_lo) / 2 (read modulo 360°)."""
    d_lo, d_hi = lo - m_hi, hi - m_lo
    k = math.floor(d_hi / 360.0)
    gap = 0.0 if 360.0 * k >= d_lo else min(d_lo - 360.0 * k, 360.0 * (k + 1) - d_hi)
    return 0.5 * (s_hi - s_lo) - gap


@njit(nogil=True, cache=True, inline="always")
def _piece_slack(P, a_lo, a_hi, f_lo, f_hi, open_cut):
    """Upper bound of the abduction/flexion slack over A in [a_lo, a_hi] (as the kernels
    read A, within [-180°, 180°]) and any F in [f_lo, f_hi]: the flexion limits are linear in
    A (eq. 8), so their middle and width are extreme at the ends.

    With an abduction range that ends at 180°, the slack of an A just past -180° (which
    wraps to just past 180°) tends to zero at the cut, so no bound of the closed piece
    proves it negative, and a point whose fibre crosses the cut keeps its best slack at -0
    (2 000 tests of a cohort row with abduction 180°). It is below zero all the same for
    the kernels' readings of A, which are open at -180°, except where the walk meets the
    cut exactly: on the shoulder's sagittal plane (where lattice corners lie) it reads A as
    -180° with the coupled limits of -180°, and some such corners count as reached (margin
    0.0). So off that plane (open_cut) a piece from the cut to below the range counts as
    -2 ROUNDING_DEG; off it the walk never met the cut exactly in the 357 000 points of
    eight rows with abduction 180° (docs/cohorts.md)."""
    if open_cut and a_lo <= -180.0 and P[P_AMAX] >= 180.0 and a_hi < P[P_AM] - ROUNDING_DEG:
        return -2.0 * ROUNDING_DEG
    sa = _range_slack(a_lo, a_hi, P[P_AM], P[P_AMAX], 0.5 * (P[P_AM] + P[P_AMAX]),
                      0.5 * (P[P_AM] + P[P_AMAX]))
    lo1, hi1 = flexion_limits(P, a_lo)
    lo2, hi2 = flexion_limits(P, a_hi)
    m1, m2 = 0.5 * (lo1 + hi1), 0.5 * (lo2 + hi2)
    wide = max(hi1 - lo1, hi2 - lo2)
    sf = _range_slack(f_lo, f_hi, 0.0, wide, min(m1, m2), max(m1, m2))
    return min(sa, sf)


@njit(nogil=True, cache=True, inline="always")
def _unwrap(circ, at, psi0, width, v0, v1):
    """The range (degrees, lifted from v0) of an angle over [psi0, psi0 + width] with its
    turning points at circ[at:at + 6] (`_turns`) and readings v0, v1 at the ends: it is
    monotone between the turning points, so each stretch's wrapped change takes the sign
    its side of the roots says (a change of the wrong sign went round)."""
    t1 = t2 = width
    roots = circ[at + 2] != 0.0
    if roots:
        t1 = min(_after(circ[at], psi0), width)
        t2 = min(_after(circ[at + 1], psi0), width)
    w1, w2 = circ[at + 4], circ[at + 5]
    if t2 < t1:
        t1, t2, w1, w2 = t2, t1, w2, w1
    v = lo = hi = v0
    start = 0.0
    for j in range(3):
        end, read = (t1, w1) if j == 0 else ((t2, w2) if j == 1 else (width, v1))
        if end == width and j < 2:
            continue
        delta = read - v
        delta -= 360.0 * math.floor(delta / 360.0 + 0.5)
        if roots:  # rising between the roots
            rising = _after(_turn(psi0 + 0.5 * (start + end)), circ[at]) \
                < _after(circ[at + 1], circ[at])
        else:
            rising = circ[at + 3] != 0.0
        if rising and delta < 0.0:
            delta += 360.0
        elif not rising and delta > 0.0:
            delta -= 360.0
        v += delta
        lo, hi = min(lo, v), max(hi, v)
        start = end
    return lo, hi


@njit(nogil=True, cache=True, inline="always")
def _rotation_slack(P, a_lo, a_hi, f_lo, f_hi, r_lo, r_hi):
    """Upper bound of the rotation slack over R in [r_lo, r_hi] at any A in [a_lo, a_hi]
    and F in [f_lo, f_hi] as the kernels read them: the limits are bilinear in A and F
    (eq. 9), so their middle and width are extreme at the box's corners."""
    m_lo, m_hi, wide = 1e300, -1e300, -1e300
    for a in (a_lo, a_hi):
        for f in (f_lo, f_hi):
            lo, hi = rotation_limits(P, a, f)
            m_lo, m_hi = min(m_lo, 0.5 * (lo + hi)), max(m_hi, 0.5 * (lo + hi))
            wide = max(wide, hi - lo)
    return _range_slack(r_lo, r_hi, 0.0, wide, m_lo, m_hi)


@njit(nogil=True, cache=True, inline="always")
def _reading_slack(P, use_r, a_lo, a_hi, f_lo, f_hi, r_lo, r_hi, open_cut):
    """Upper bound of one Euler reading's joint slack over lifted ranges of A, F and R,
    cut into the turns the kernels read A and F in (the flexion limits follow A, the
    rotation limits A and F)."""
    best = -1e300
    ma = math.floor((a_lo + 180.0) / 360.0)
    while -180.0 + 360.0 * ma <= a_hi:
        pa_lo = max(a_lo - 360.0 * ma, -180.0) if a_hi - a_lo < 360.0 else -180.0
        pa_hi = min(a_hi - 360.0 * ma, 180.0) if a_hi - a_lo < 360.0 else 180.0
        ma += 1
        if pa_lo > pa_hi:
            continue
        s = _piece_slack(P, pa_lo, pa_hi, f_lo, f_hi, open_cut)
        if use_r and s >= best:
            sr = -1e300
            mf = math.floor((f_lo + 180.0) / 360.0)
            while -180.0 + 360.0 * mf <= f_hi:
                pf_lo = max(f_lo - 360.0 * mf, -180.0)
                pf_hi = min(f_hi - 360.0 * mf, 180.0)
                mf += 1
                if pf_lo <= pf_hi:
                    sr = max(sr, _rotation_slack(P, pa_lo, pa_hi, pf_lo, pf_hi, r_lo, r_hi))
            s = min(s, sr)
        best = max(best, s)
        if a_hi - a_lo >= 360.0:  # every reading at once
            break
    return best


@njit(nogil=True, cache=True, inline="always")
def _exact_bound(P, circ, use_r, r0, r1, open_cut):
    """Upper bound (degrees) of the joint slack over the interval between samples r0, r1,
    the larger of the two Euler readings' (the second is not bounded once the first cannot
    prove the interval), from the exact ranges of F, A and (use_r) R there: F from u_y's
    extremes, A and R unwrapped through their turning points (`_unwrap`); 1e300 near a
    pole. Each of the helpers appears once in the compiled code (a loop over the readings
    and the angles, not two calls): inlined twice, they doubled the first start's compile
    time (docs/cohorts.md)."""
    psi0, width = r0[0], r1[0] - r0[0]
    f_lo, f_hi = min(r0[3], r1[3]), max(r0[3], r1[3])
    if _after(circ[1], psi0) <= width:
        f_hi = circ[0]
    if _after(circ[3], psi0) <= width:
        f_lo = circ[2]
    if max(abs(f_lo), abs(f_hi)) >= POLE_DEG:
        return 1e300
    a_lo = a_hi = r_lo = r_hi = 0.0
    for k in range(2 if use_r else 1):  # A, then R
        lo, hi = _unwrap(circ, 4 + 6 * k, psi0, width, r0[1 + 3 * k], r1[1 + 3 * k])
        if k == 0:
            a_lo, a_hi = lo, hi
        else:
            r_lo, r_hi = lo, hi
    best = -1e300
    for k in range(2):  # the second reading: A and R half a turn on, F = 180° - F
        turn = 180.0 * k
        best = max(best, _reading_slack(P, use_r, a_lo + turn, a_hi + turn,
                                        f_lo if k == 0 else 180.0 - f_hi,
                                        f_hi if k == 0 else 180.0 - f_lo,
                                        r_lo + turn, r_hi + turn, open_cut))
        if best >= -ROUNDING_DEG:
            break
    return best


@njit(nogil=True, cache=True)
def direction_bound(P, geo, x, y, z):
    """(True, bound) when no pose on the fibre of (x, y, z) (`inverse.fibre_geometry`'s
    `geo`) is within the abduction, flexion and rotation limits: bound (< 0, degrees) is an
    upper bound of their slack on the whole fibre, but where readings of A past the 180° end
    of the abduction range decided (`_piece_slack`: their slack tends to -0, and they
    count as -2 ROUNDING_DEG). (False, psi) when no proof was found:
    psi (radians) is where a pose within the limits was sampled, for the walk to start
    near it, or -1.0 (a pole, or BOUND_EVALS samples)."""
    # the rotation's reading needs one elbow branch and a bent elbow
    use_r = P[P_EM] >= -90.0 and abs(geo[13]) > 1e-6
    wx, wy, wz = x + P[P_DSG], y, z
    open_cut = abs(wx) > 1e-9 * (abs(wy) + abs(wz))  # off the shoulder's sagittal plane
    n = BOUND_SAMPLES
    first = np.empty((n + 1, ROW))
    for k in range(n):
        if _sample(P, geo, wx, wy, wz, 2.0 * math.pi * k / n, use_r, first[k]) \
                >= -ROUNDING_DEG:
            return False, first[k, 0]
    first[n, :] = first[0]
    first[n, 0] = 2.0 * math.pi
    # depth-first over intervals: rows 2i and 2i+1 of `stack` are an interval's two ends
    stack = np.empty((2 * (n + BOUND_DEPTH + 2), ROW))
    depth = np.empty(n + BOUND_DEPTH + 2, dtype=np.int64)
    top = 0
    for k in range(n):
        stack[2 * top] = first[k]
        stack[2 * top + 1] = first[k + 1]
        depth[top] = 0
        top += 1
    evals = n
    best = -1e300
    mid = np.empty(ROW)
    circ = np.empty(CIRCLE)
    _circle(P, geo, wx, wy, wz, use_r, circ)
    while top > 0:
        top -= 1
        r0, r1 = stack[2 * top], stack[2 * top + 1]
        bound = _exact_bound(P, circ, use_r, r0, r1, open_cut)
        if bound < -ROUNDING_DEG:
            best = max(best, bound)
            continue
        if depth[top] >= BOUND_DEPTH or evals >= BOUND_EVALS:
            return False, -1.0
        evals += 1
        if _sample(P, geo, wx, wy, wz, 0.5 * (r0[0] + r1[0]), use_r, mid) >= -ROUNDING_DEG:
            return False, mid[0]
        d = depth[top] + 1
        # the right half goes on top of the left one, which keeps r0 in place
        stack[2 * top + 2] = mid
        stack[2 * top + 3] = r1
        stack[2 * top + 1] = mid
        depth[top] = d
        depth[top + 1] = d
        top += 2
    return True, best
