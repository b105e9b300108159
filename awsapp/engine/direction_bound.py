"""A proof that no humerus direction on a point's elbow circle is within the abduction and
flexion limits: the cheap way to say "unreachable" (issue 28).

In the rotation order RA RF RR the humerus direction u = (−sin A cos F, sin F, −cos A cos F)
fixes A and F (two Euler readings: (A, F) and (A ± 180°, 180° − F)), whatever the axial
rotation R is. A wrist point fixes the circle of elbow positions, so u runs over a circle
of angular radius α about the point's direction: u(ψ) = cos α d + sin α (cos ψ p + sin ψ q)
(`inverse.fibre_geometry`). Every pose of the point's fibre has its A and F from some u(ψ),
so if the abduction/flexion slack s(ψ) (degrees, the same slack `inverse._angle_slack`
takes the minimum of) is below zero for every ψ, no pose is within the limits and the point
is unreachable, whatever the rotation limits and the body say.

The proof is a Lipschitz bound: the latitude F of u moves at most sin α per radian of ψ
and the longitude A at most sin α / cos F, so s moves at most L = sin α (1 + 1/cos F)
(the flexion range's slopes in A are 1/3 and 1/6, below 1). Over an interval of width Δ
with end values s₀, s₁, s ≤ (s₀ + s₁ + L Δ) / 2, with cos F taken at the interval's highest
possible latitude. Where A's reading jumps by 360° (atan2's cut) the flexion range, which
depends on A, jumps too: each interval is bounded for every reading of A it can reach.
Intervals whose bound is not below zero are halved, up to BOUND_DEPTH times; a sample
within the limits, an interval that reaches a pole, or too many samples end the proof
unfinished, and the point goes to the full test (`inverse.reach_margin`).

About half of the unreached points inside the ball of reach of a cohort row have no
humerus direction within the limits (docs/cohorts.md); for them this costs a few µs
instead of the full test's 45-55 µs. The answer is the full test's whenever a proof is
found: its every pose has a slack of at most s(ψ).
"""

from __future__ import annotations

import math

import numpy as np

from awsapp.kernel_cache import njit

from .limits import flexion_limits, wrap_slack
from .params import DEG, P_AM, P_AMAX

BOUND_SAMPLES = 24
"""Samples of the first pass around the circle (every 15°)."""

BOUND_DEPTH = 4
"""How often an interval may be halved (to 15°/16 ≈ 0.9°)."""

BOUND_EVALS = 160
"""Most samples one proof may take before the point goes to the full test."""

ROUNDING_DEG = 1e-3
"""A proof needs every bound below minus this: the full test's poses are the circle's up
to rounding (a few 1e-9 of a degree)."""

POLE_DEG = 89.5
"""An interval that may come this close to a pole (cos F → 0, A turning without bound) is
not bounded."""


@njit(nogil=True, cache=True, inline="always")
def _af_slack(P, a, f):
    """Slack (degrees) of abduction a and flexion f in their (coupled) ranges; a may be a
    reading beyond ±180° (the continuation of A across atan2's cut)."""
    f_lo, f_hi = flexion_limits(P, a)
    return min(wrap_slack(a, P[P_AM], P[P_AMAX]), wrap_slack(f, f_lo, f_hi))


@njit(nogil=True, cache=True, inline="always")
def _sample(geo, psi, row):
    """The two Euler readings of u(psi) into row: psi, A1, A2, F2, latitude (= F1)."""
    cosal, sinal = geo[0], geo[1]
    cp, sp = math.cos(psi), math.sin(psi)
    ux = cosal * geo[2] + sinal * (cp * geo[5] + sp * geo[8])
    uy = cosal * geo[3] + sinal * (cp * geo[6] + sp * geo[9])
    uz = cosal * geo[4] + sinal * (cp * geo[7] + sp * geo[10])
    lat = math.asin(min(1.0, max(-1.0, uy))) / DEG
    f2 = 180.0 - lat
    if f2 > 180.0:
        f2 -= 360.0
    row[0] = psi
    row[1] = math.atan2(-ux, -uz) / DEG
    row[2] = math.atan2(ux, uz) / DEG
    row[3] = f2
    row[4] = lat


@njit(nogil=True, cache=True, inline="always")
def _sample_slack(P, row):
    return max(_af_slack(P, row[1], row[4]), _af_slack(P, row[2], row[3]))


@njit(nogil=True, cache=True, inline="always")
def _reading_bound(P, a0, f0, a1, f1, half_la, half_l):
    """Bound of one Euler reading's slack over an interval, for every reading of A the
    interval can reach (A's continuous lift stays within half_la of its ends' mean)."""
    while a1 - a0 > 180.0:
        a1 -= 360.0
    while a1 - a0 < -180.0:
        a1 += 360.0
    mid = 0.5 * (a0 + a1)
    m_lo = math.ceil((mid - half_la - 180.0) / 360.0)
    m_hi = math.ceil((mid + half_la - 180.0) / 360.0)
    best = -1e300
    for m in range(int(m_lo), int(m_hi) + 1):
        shift = 360.0 * m
        s = 0.5 * (_af_slack(P, a0 - shift, f0) + _af_slack(P, a1 - shift, f1)) + half_l
        best = max(best, s)
    return best


@njit(nogil=True, cache=True, inline="always")
def _interval_bound(P, lf, r0, r1):
    """Upper bound (degrees) of the slack over the interval between samples r0 and r1."""
    width = r1[0] - r0[0]
    top = max(abs(r0[4]), abs(r1[4])) + 0.5 * lf * width
    if top >= POLE_DEG:
        return 1e300
    la = lf / math.cos(top * DEG)
    if la * width >= 180.0:
        return 1e300
    half_la, half_l = 0.5 * la * width, 0.5 * (lf + la) * width
    return max(_reading_bound(P, r0[1], r0[4], r1[1], r1[4], half_la, half_l),
               _reading_bound(P, r0[2], r0[3], r1[2], r1[3], half_la, half_l))


@njit(nogil=True, cache=True)
def direction_bound(P, geo):
    """(True, bound) when no humerus direction on the elbow circle of `geo`
    (`inverse.fibre_geometry`) is within the abduction and flexion limits: bound (< 0,
    degrees) is an upper bound of their slack on the whole circle. (False, 0.0) when no
    proof was found (a direction within them, a pole, or BOUND_EVALS samples)."""
    lf = geo[1] / DEG  # the latitude's speed, degrees per radian of psi
    n = BOUND_SAMPLES
    first = np.empty((n + 1, 5))
    for k in range(n):
        _sample(geo, 2.0 * math.pi * k / n, first[k])
        if _sample_slack(P, first[k]) >= -ROUNDING_DEG:
            return False, 0.0
    first[n, :] = first[0]
    first[n, 0] = 2.0 * math.pi
    # depth-first over intervals: rows 2i and 2i+1 of `stack` are an interval's two ends
    stack = np.empty((2 * (n + BOUND_DEPTH + 2), 5))
    depth = np.empty(n + BOUND_DEPTH + 2, dtype=np.int64)
    top = 0
    for k in range(n):
        stack[2 * top] = first[k]
        stack[2 * top + 1] = first[k + 1]
        depth[top] = 0
        top += 1
    evals = n
    best = -1e300
    mid = np.empty(5)
    while top > 0:
        top -= 1
        r0, r1 = stack[2 * top], stack[2 * top + 1]
        bound = _interval_bound(P, lf, r0, r1)
        if bound < -ROUNDING_DEG:
            best = max(best, bound)
            continue
        if depth[top] >= BOUND_DEPTH or evals >= BOUND_EVALS:
            return False, 0.0
        _sample(geo, 0.5 * (r0[0] + r1[0]), mid)
        evals += 1
        if _sample_slack(P, mid) >= -ROUNDING_DEG:
            return False, 0.0
        d = depth[top] + 1
        # the right half goes on top of the left one, which keeps r0 in place
        stack[2 * top + 2] = mid
        stack[2 * top + 3] = r1
        stack[2 * top + 1] = mid
        depth[top] = d
        depth[top + 1] = d
        top += 2
    return True, best
