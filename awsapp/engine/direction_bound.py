"""A proof that no pose on a point's fibre is within the abduction, flexion and rotation
limits: the cheap way to say "unreachable" (issue 28).

In the rotation order RA RF RR the humerus direction u = (−sin A cos F, sin F, −cos A cos F)
fixes A and F (two Euler readings: (A, F) and (A ± 180°, 180° − F)). A wrist point fixes
the circle of elbow positions: the fibre of poses is the whole arm turning about the
shoulder-wrist axis d, u(ψ) = cos α d + sin α (cos ψ p + sin ψ q) (`inverse.fibre_geometry`),
and R is where the forearm then points about the humerus. If the joint slack s(ψ)
(degrees, the minimum `inverse._angle_slack` takes, without the elbow, which the point
alone fixes and `inverse.reach_margin` checks first, and without the body, which could only
lower it) is below zero for every ψ, no pose is within the limits: the point is
unreachable.

The proof is a Lipschitz bound. The arm turns at one radian per radian of ψ about d, so
the latitude F of u moves at most sin α, the longitude A at most sin α / cos F, and R, from
the Euler rates (ω = Ȧ ey + Ḟ Ry(A) ex + Ṙ Q ez with ω = d), at most cos α + |Ȧ sin F|; the
limits' slopes (2004 eqs. 8-9: 1/3 and 1/6 in A for flexion, 7/9 + 2F/810, 4/9 + 5F/810 in A
and −1/9 + 2A/810, −5/9 + 5A/810 in F for rotation) add theirs. Over an interval of width Δ
with end values s₀, s₁, s ≤ (s₀ + s₁ + L Δ) / 2, with cos F at the interval's highest
possible latitude. Where a reading of A or F jumps by 360° (atan2's cut, 180° − F past
180°) the limits, which depend on them, jump too: each interval is bounded for every
reading it can reach. Intervals whose bound is not below zero are halved, up to BOUND_DEPTH
times; a sample within the limits, an interval that reaches a pole, or too many samples
end the proof unfinished, and the point goes to the full search (`inverse.fibre_search`),
which starts at that sample. With an abduction range that ends at 180°, the slack just
past A = −180° tends to −0 and no bound shows it negative: there a reading whose every A
lies beyond the range counts as proved (`_beyond_abduction`, with its one exception).

Abduction and flexion are bounded exactly before that (`_exact_bound`, session 12): on an
arc of the circle u_y = c_y + ρ cos(ψ − θ) gives F's range in closed form, and A's rate
is zero where K + M cos(ψ − θA) is (the ψ² terms of the projected circle cancel), so A is
monotone between at most two roots and its range is unwrapped from the ends and the roots.
The flexion limits are linear in A, so over an arc the slack of A and of F is at most
what the ranges' ends allow. Where that proves an interval, R is never read (`_read_r`);
where it does not, the Lipschitz bound above, with F's exact largest |F|, bounds the
rotation. So four first samples suffice where eight did.

Nine in ten of the unreached points inside the ball of reach of a cohort row are outside
the joint limits on their whole fibre (the rest are kept out by the body); this proof finds
most of them for a few µs instead of the full search's 45-55 µs (docs/cohorts.md). Its
answer is the full search's whenever it finds a proof: each of that search's poses has a
slack of at most s(ψ).
"""

from __future__ import annotations

import math

import numpy as np

from awsapp.kernel_cache import njit

from .limits import flexion_limits, rotation_limits
from .params import DEG, MODEL_NO_GIRDLE, P_AM, P_AMAX, P_DF, P_DH, P_DSG, P_EM, P_MODEL

BOUND_SAMPLES = 4
"""Samples of the first pass around the circle (every 90°); finer passes only where the
bound needs them. With the exact ranges 4 took the least time of 2, 3, 4, 6 and 8 on a
cohort row's proved points (3.3 µs against 4.6 µs with 8; docs/cohorts.md)."""

BOUND_DEPTH = 11
"""How often an interval may be halved (to 90°/2048 ≈ 0.04°): 11 proves every point that
8 samples and 10 halvings did."""

BOUND_EVALS = 300
"""Most samples one proof may take before the point goes to the full test."""

ROUNDING_DEG = 1e-3
"""A proof needs every bound below minus this: the full test's poses are the circle's up
to rounding (a few 1e-9 of a degree)."""

POLE_DEG = 89.5
"""An interval that may come this close to a pole (cos F → 0, A turning without bound) is
not bounded."""


@njit(nogil=True, cache=True, inline="always")
def _slack(v, lo, hi):
    """How far angle v lies inside [lo, hi] (degrees), v read modulo 360°: at least
    `limits.wrap_slack`, which reads v in three turns only, and equal to it at the kernels'
    own angles; Lipschitz in v, lo and hi wherever they are (lifted readings of A)."""
    d = v - 0.5 * (lo + hi)
    if abs(d) > 180.0:  # seldom: the kernels' angles and their lifts lie within a turn or two
        d -= 360.0 * math.floor(d / 360.0 + 0.5)
    return 0.5 * (hi - lo) - abs(d)


@njit(nogil=True, cache=True, inline="always")
def _slacks(P, a, f, r, use_r):
    """(abduction/flexion slack, joint slack) in degrees of abduction a, flexion f and
    (use_r) rotation r in their coupled ranges; a and f may be lifted readings (continued
    across their cuts)."""
    f_lo, f_hi = flexion_limits(P, a)
    s = min(_slack(a, P[P_AM], P[P_AMAX]), _slack(f, f_lo, f_hi))
    if not use_r:
        return s, s
    r_lo, r_hi = rotation_limits(P, a, f)
    return s, min(s, _slack(r, r_lo, r_hi))


ROW = 14
"""A sample's numbers: psi, A1, A2, latitude (= F1; F2 = 180° − latitude), R1, R2, the two
readings' abduction/flexion and joint slacks, whether R is read yet (1) and u."""


@njit(nogil=True, cache=True, inline="always")
def _f2(lat):
    f = 180.0 - lat
    return f - 360.0 if f > 180.0 else f


@njit(nogil=True, cache=True, inline="always")
def _turned(angle):
    """The angle half a turn on, within [-180°, 180°]: atan2(-y, -x) of atan2(y, x), up to
    rounding (far below ROUNDING_DEG)."""
    return angle - 180.0 if angle > 0.0 else angle + 180.0


@njit(nogil=True, cache=True, inline="always")
def _sample(P, geo, wx, wy, wz, psi, use_r, row):
    """The pose at psi into row (ROW); returns an upper bound of its joint slack over both
    readings, exact where it is not below -ROUNDING_DEG. R is read only then (`_read_r`),
    or when an interval's bound needs it: the joint slacks wait as the abduction/flexion
    ones, which are at least as large. (wx, wy, wz): the wrist relative to the shoulder."""
    cosal, sinal = geo[0], geo[1]
    cp, sp = math.cos(psi), math.sin(psi)
    ux = cosal * geo[2] + sinal * (cp * geo[5] + sp * geo[8])
    uy = cosal * geo[3] + sinal * (cp * geo[6] + sp * geo[9])
    uz = cosal * geo[4] + sinal * (cp * geo[7] + sp * geo[10])
    row[0] = psi
    row[1] = math.atan2(-ux, -uz) / DEG
    row[2] = _turned(row[1])
    row[3] = math.asin(min(1.0, max(-1.0, uy))) / DEG
    row[11], row[12], row[13] = ux, uy, uz
    row[4] = row[5] = 0.0
    row[6], row[7] = _slacks(P, row[1], row[3], 0.0, False)
    row[8], row[9] = _slacks(P, row[2], _f2(row[3]), 0.0, False)
    row[10] = 0.0 if use_r else 1.0
    if use_r and max(row[7], row[9]) >= -ROUNDING_DEG:
        _read_r(P, geo, wx, wy, wz, row)
    return max(row[7], row[9])


@njit(nogil=True, cache=True, inline="always")
def _read_r(P, geo, wx, wy, wz, row):
    """R of the sample in row and both readings' joint slacks (the humeral frame as
    `inverse.pose_margin` builds it)."""
    ux, uy, uz = row[11], row[12], row[13]
    dh, df, sin_e, cos_e = P[P_DH], P[P_DF], geo[11], geo[13]
    yx = ((wx - dh * ux) / df + sin_e * ux) / cos_e  # Q ey = (w + sin E u) / cos E
    yy = ((wy - dh * uy) / df + sin_e * uy) / cos_e
    yz = ((wz - dh * uz) / df + sin_e * uz) / cos_e
    xy = yx * uz - yz * ux  # (Q ey × Q ez)_y with Q ez = -u
    row[4] = math.atan2(xy, yy) / DEG
    row[5] = _turned(row[4])
    row[6], row[7] = _slacks(P, row[1], row[3], row[4], True)
    row[8], row[9] = _slacks(P, row[2], _f2(row[3]), row[5], True)
    row[10] = 1.0


@njit(nogil=True, cache=True, inline="always")
def _lifts(v0, v1, half):
    """v1 moved by whole turns next to v0, and the turns m (v - 360 m within (-180, 180])
    the continuous reading can take between them (it stays within half of their mean)."""
    while v1 - v0 > 180.0:
        v1 -= 360.0
    while v1 - v0 < -180.0:
        v1 += 360.0
    mid = 0.5 * (v0 + v1)
    return v1, int(math.ceil((mid - half - 180.0) / 360.0)), \
        int(math.ceil((mid + half - 180.0) / 360.0))


@njit(nogil=True, cache=True, inline="always")
def _reading_bound(P, use_r, a0, f0, r0, a1, f1, r1, raw, lf, la, lr, width, open_cut):
    """Bound of one Euler reading's joint slack over an interval of psi, for every reading
    of A and F the interval can reach. raw: the ends' own slacks (AF, joint, AF, joint),
    which serve where the readings do not turn. lf, la, lr: the speeds (degrees per radian
    of psi) of F, A and R."""
    a1_near, ma_lo, ma_hi = _lifts(a0, a1, 0.5 * la * width)
    f1_near, mf_lo, mf_hi = _lifts(f0, f1, 0.5 * lf * width)
    coupled = P[P_MODEL] != MODEL_NO_GIRDLE
    plain = a1_near == a1 and f1_near == f1 and ma_lo == ma_hi == 0 and mf_lo == mf_hi == 0
    best = -1e300
    for ma in range(ma_lo, ma_hi + 1):
        for mf in range(mf_lo, mf_hi + 1):
            a0m, a1m = a0 - 360.0 * ma, a1_near - 360.0 * ma
            f0m, f1m = f0 - 360.0 * mf, f1_near - 360.0 * mf
            if plain:
                af0, j0, af1, j1 = raw[0], raw[1], raw[2], raw[3]
            else:
                af0, j0 = _slacks(P, a0m, f0m, r0, use_r)
                af1, j1 = _slacks(P, a1m, f1m, r1, use_r)
            bound = 0.5 * (af0 + af1 + max(la, lf + la / 3.0) * width)
            if use_r:
                # the rotation range's slopes in A and F (2004 eq. 9) at the largest |F|, |A|
                a_top = max(abs(a0m), abs(a1m)) + 0.5 * la * width
                f_top = max(abs(f0m), abs(f1m)) + 0.5 * lf * width
                slope_a = 7.0 / 9.0 + 5.0 * f_top / 810.0 if coupled else 0.0
                slope_f = 5.0 / 9.0 + 5.0 * a_top / 810.0 if coupled else 0.0
                speed = lr + slope_a * la + slope_f * lf
                bound = min(bound, 0.5 * (j0 + j1 + speed * width))
            if bound >= -ROUNDING_DEG and _beyond_abduction(P, 0.5 * (a0m + a1m),
                                                           0.5 * la * width, open_cut):
                bound = -2.0 * ROUNDING_DEG  # every A this reading takes is out of range
            best = max(best, bound)
    return best


@njit(nogil=True, cache=True, inline="always")
def _beyond_abduction(P, mid, half, open_cut):
    """Whether every A a reading can take within half of mid, as the kernels read it (in
    (-180°, 180°]), lies beyond the abduction range, where the slack is below zero.

    With an abduction range that ends at 180°, the slack of an A just past -180° (which
    wraps to just past 180°) tends to zero at the cut, so no Lipschitz bound proves it
    negative there, and a point whose fibre crosses the cut keeps its best slack at -0
    (2 000 tests of a cohort row with abduction 180°). It is below zero all the same for
    the kernels' readings of A, which are open at -180°, except where the walk meets the
    cut exactly: on the shoulder's sagittal plane (where lattice corners lie) it reads A as
    -180° with the coupled limits of -180°, and some such corners count as reached (margin
    0.0). So open_cut (the point is off that plane) is required; off it the walk never met
    the cut exactly in the 357 000 points of eight rows with abduction 180° (docs/cohorts.md)."""
    lo, hi = max(mid - half, -180.0), min(mid + half, 180.0)
    a_lo, a_hi = P[P_AM], P[P_AMAX]
    if lo > hi:
        return False
    past_cut = open_cut and a_hi >= 180.0 and mid - half <= -180.0
    below = hi < a_lo - ROUNDING_DEG and (lo > a_hi - 360.0 + ROUNDING_DEG or past_cut)
    above = lo > a_hi + ROUNDING_DEG and hi < a_lo + 360.0 - ROUNDING_DEG
    return below or above


CIRCLE = 10
"""A fibre's numbers for the exact ranges (`_circle`): the latitude's extremes and where
they are, the roots of A's rate and the sine of the pole guard."""


@njit(nogil=True, cache=True, inline="always")
def _circle(geo, out):
    """The humerus direction u(ψ) = c + a cos ψ + b sin ψ (c = cos α d, a = sin α p,
    b = sin α q) into out: u_y = c_y + ρ cos(ψ − θ) has its largest and smallest latitude
    at θ and θ + π (0-3), and A = atan2(−u_x, −u_z) turns where
    u_x u_z' − u_z u_x' = K + M cos(ψ − θA) is zero (a circle's projection: the ψ² terms
    cancel), at θA ∓ acos(−K/M) (4, 5; out[6] = 1 where there are such roots, and A falls
    between them), with the readings of A there (7, 8); without roots A turns one way all
    round, falling where out[9] = 1."""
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
    k = ax * bz - az * bx
    mc, ms = cx * bz - cz * bx, cz * ax - cx * az
    m = math.sqrt(mc * mc + ms * ms)
    out[6] = 0.0
    out[9] = 1.0 if k > 0.0 else 0.0  # without roots A falls all round where K > 0
    if m > abs(k):
        half = math.acos(-k / m)
        theta_a = math.atan2(ms, mc)
        for j in range(2):
            psi = theta_a - half if j == 0 else theta_a + half
            out[4 + j] = _turn(psi)
            cp, sp = math.cos(psi), math.sin(psi)
            out[7 + j] = math.atan2(-(cx + ax * cp + bx * sp), -(cz + az * cp + bz * sp)) / DEG
        out[6] = 1.0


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
def _piece_slack(P, a_lo, a_hi, f_lo, f_hi):
    """Upper bound of the abduction/flexion slack over A in [a_lo, a_hi] (as the kernels
    read A, within [-180°, 180°]) and any F in [f_lo, f_hi]: the flexion limits are linear in
    A (eq. 8), so their middle and width are extreme at the ends."""
    sa = _range_slack(a_lo, a_hi, P[P_AM], P[P_AMAX], 0.5 * (P[P_AM] + P[P_AMAX]),
                      0.5 * (P[P_AM] + P[P_AMAX]))
    lo1, hi1 = flexion_limits(P, a_lo)
    lo2, hi2 = flexion_limits(P, a_hi)
    m1, m2 = 0.5 * (lo1 + hi1), 0.5 * (lo2 + hi2)
    wide = max(hi1 - lo1, hi2 - lo2)
    sf = _range_slack(f_lo, f_hi, 0.0, wide, min(m1, m2), max(m1, m2))
    return min(sa, sf)


@njit(nogil=True, cache=True, inline="always")
def _lifted_slack(P, a_lo, a_hi, f_lo, f_hi):
    """`_piece_slack` over a lifted range of A, cut into the turns the kernels read."""
    if a_hi - a_lo >= 360.0:  # every reading
        return _piece_slack(P, -180.0, 180.0, f_lo, f_hi)
    m = math.floor((a_lo + 180.0) / 360.0)
    best = -1e300
    while -180.0 + 360.0 * m <= a_hi:
        lo = max(a_lo - 360.0 * m, -180.0)
        hi = min(a_hi - 360.0 * m, 180.0)
        if lo <= hi:
            best = max(best, _piece_slack(P, lo, hi, f_lo, f_hi))
        m += 1
    return best


@njit(nogil=True, cache=True, inline="always")
def _exact_bound(P, circ, r0, r1):
    """Upper bounds (degrees) of the abduction/flexion slack of both Euler readings over
    the interval between samples r0, r1, from the exact ranges of F and A there: F from
    u_y's extremes, A unwrapped from r0 through the roots of its rate to r1 (monotone
    between them, in the direction the roots' side says), 1e300 near a pole; and the
    largest |F| there."""
    psi0, width = r0[0], r1[0] - r0[0]
    f_lo, f_hi = min(r0[3], r1[3]), max(r0[3], r1[3])
    if _after(circ[1], psi0) <= width:
        f_hi = circ[0]
    if _after(circ[3], psi0) <= width:
        f_lo = circ[2]
    top = max(abs(f_lo), abs(f_hi))
    if top >= POLE_DEG:
        return 1e300, 1e300, top
    # the roots of A's rate within the interval, in order: A is monotone between them
    t1 = t2 = width
    if circ[6] != 0.0:
        t1 = _after(circ[4], psi0)
        t2 = _after(circ[5], psi0)
        t1 = t1 if t1 < width else width
        t2 = t2 if t2 < width else width
    a1, a2 = circ[7], circ[8]
    if t2 < t1:
        t1, t2, a1, a2 = t2, t1, a2, a1
    a = a_lo = a_hi = r0[1]
    at = 0.0
    for j in range(3):
        end, read = (t1, a1) if j == 0 else ((t2, a2) if j == 1 else (width, r1[1]))
        if end == width and j < 2:
            continue
        delta = read - a
        delta -= 360.0 * math.floor(delta / 360.0 + 0.5)
        if circ[6] != 0.0:
            # A falls between the roots (where its rate's K + M cos(.) is positive)
            falling = _after(_turn(psi0 + 0.5 * (at + end)), circ[4]) \
                < _after(circ[5], circ[4])
        else:
            falling = circ[9] != 0.0
        # the reading is monotone here: a wrapped change of the wrong sign went round
        if falling and delta > 0.0:
            delta -= 360.0
        elif not falling and delta < 0.0:
            delta += 360.0
        a += delta
        a_lo, a_hi = min(a_lo, a), max(a_hi, a)
        at = end
    first = _lifted_slack(P, a_lo, a_hi, f_lo, f_hi)
    second = _lifted_slack(P, a_lo + 180.0, a_hi + 180.0, 180.0 - f_hi, 180.0 - f_lo)
    return first, second, top


@njit(nogil=True, cache=True, inline="always")
def _interval_bound(P, geo, circ, wx, wy, wz, use_r, r0, r1, raw, open_cut):
    """Upper bound (degrees) of the joint slack over the interval between samples r0, r1:
    the exact ranges' bound of abduction and flexion where it proves the interval, else
    with the Lipschitz bound of each reading (which covers the rotation)."""
    exact1, exact2, top = _exact_bound(P, circ, r0, r1)
    if max(exact1, exact2) < -ROUNDING_DEG:
        return max(exact1, exact2)
    if r0[10] == 0.0:
        _read_r(P, geo, wx, wy, wz, r0)
    if r1[10] == 0.0:
        _read_r(P, geo, wx, wy, wz, r1)
    width = r1[0] - r0[0]
    lf = geo[1] / DEG  # F's speed: the humerus direction moves sin(alpha) per radian
    if top >= POLE_DEG:
        return 1e300
    la = lf / math.cos(top * DEG)
    if la * width >= 180.0:
        return 1e300
    # R's speed: -cos(alpha) + A' sin F (the arm turns about the shoulder-wrist axis)
    lr = abs(geo[0]) / DEG + la * math.sin(top * DEG)
    raw[0], raw[1], raw[2], raw[3] = r0[6], r0[7], r1[6], r1[7]
    first = min(exact1, _reading_bound(P, use_r, r0[1], r0[3], r0[4], r1[1], r1[3], r1[4],
                                       raw, lf, la, lr, width, open_cut))
    raw[0], raw[1], raw[2], raw[3] = r0[8], r0[9], r1[8], r1[9]
    return max(first, min(exact2, _reading_bound(P, use_r, r0[2], _f2(r0[3]), r0[5], r1[2],
                                                 _f2(r1[3]), r1[5], raw, lf, la, lr, width,
                                                 open_cut)))


@njit(nogil=True, cache=True)
def direction_bound(P, geo, x, y, z):
    """(True, bound) when no pose on the fibre of (x, y, z) (`inverse.fibre_geometry`'s
    `geo`) is within the abduction, flexion and rotation limits: bound (< 0, degrees) is an
    upper bound of their slack on the whole fibre, but where readings of A past the 180° end
    of the abduction range decided (`_beyond_abduction`: their slack tends to -0, and they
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
    raw = np.empty(4)
    circ = np.empty(CIRCLE)
    _circle(geo, circ)
    while top > 0:
        top -= 1
        r0, r1 = stack[2 * top], stack[2 * top + 1]
        bound = _interval_bound(P, geo, circ, wx, wy, wz, use_r, r0, r1, raw, open_cut)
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
