"""Inverse reachability for the shoulder complex with the girdle fixed by the humerus.

In the 2007 model read as "one girdle position per humeral orientation", the girdle takes
fixed shares (u_de, u_rp) of its ranges (eqs. A.6-A.7) at the humeral elevation φ, and its
length follows eq. A.5. φ = arccos(cos φA cos φF) (eq. A.4), negative when φF < 0; its size
is arccos(-u_z) of the humerus direction u = Q (0, 0, -1) in either rotation order, its sign
that of the flexion angle. So for a sign hypothesis s = ±1 the glenohumeral centre S
depends on |φ| alone, and the elbow E(u) = S(s|φ|) + dH u does not depend on the rotation
about the humerus; the hypothesis holds for a pose when the Euler decomposition of its
humeral frame (in the model's rotation order) gives a flexion F of sign s (F >= 0 for
s = +1, F < 0 for s = -1), which `inverse._euler_slack` checks per branch: its slack is
min'd with s·F, so a branch of the wrong sign cannot make the point reachable.

A wrist point W is reachable when some u puts E at distance dF from W and the humeral frame
the forearm direction then needs lies within the coupled limits, with a flexion of the
hypothesised sign, clear of the body. The construction is exact in φ: for a given sign and
|φ| the shoulder is fixed, so u must lie both on the horizontal circle u_z = -cos φ and on
the cone about W - S(φ) whose half-angle the triangle (dH, dF, |W - S|) fixes. Two circles
on the unit sphere meet in at most two points, in closed form. Where they meet,
D(φ) = m sin φ - |k| >= 0 (below); D is scanned over φ in [0°, 180°] for each sign
hypothesis and its roots are found by regula falsi, giving bands
[φa, φb]. Each band's solutions form a closed curve, walked by τ in [0, 2π) with
φ = φa + (φb - φa)(1 - cos τ)/2 and the two intersection points on either half, so the
folds at the band's ends are passed at finite speed. The walk takes smaller steps where
the humeral frame nears gimbal lock (the Euler angles turn fast there), and the best
samples are refined by golden-section search, as `inverse.reach_margin` does for a fixed
shoulder, until the bracket cannot hold a zero (`_cannot_reach`). With the shoulder held at
rest the same walk decides random points exactly as `inverse.reach_margin` does, which is
how it was checked beyond the brute-force fixture.

The margin is in cm (>= 0: reachable), so continuum.py's corner classification and
stratified Monte Carlo use it unchanged. `girdle_table` packs the share pairs: one pair for
the middle of the ranges, four for the "extremes" reading (reachable under any of them).
"""

from __future__ import annotations

import math

import numpy as np

from awsapp.kernel_cache import njit

from .inverse import inside_body, pose_margin
from .limits import girdle_shoulder
from .params import DEG, P_DF, P_DH, P_DSG

PHI_STEPS = 36  # D(φ) is sampled every 5° of humeral elevation
TAU_STEP = 2.0 * math.pi / 36  # the walk's step along a band, far from gimbal lock
LOCK_FLOOR = 0.02  # the step shrinks with cos(middle Euler angle), down to this share
GOLDEN_STEPS = 18  # golden-section steps per refined local maximum
PROBES = 4  # spread samples tried on each band before the walk
MAX_BANDS = 8  # bands of φ per sign hypothesis (one or two in practice)
MAX_SAMPLES = 2048  # the walk's samples along one band (36 far from gimbal lock)
HOPELESS_CM = 12.0  # a best sample this far outside cannot be lifted to >= 0 by refining
STOP_SLOPES = 4.0  # a bracket cannot hold a zero where this many secant slopes fall short

G_COUNT, G_SHIFT, G_PAIRS = 0, 1, 2  # layout of the girdle table


def girdle_table(shares, shift_cm: float) -> np.ndarray:
    """The kernel's girdle table: count, the shoulder's largest shift from rest, the pairs."""
    pairs = np.asarray(shares, dtype=np.float64).reshape(-1, 2)
    return np.concatenate([[len(pairs), shift_cm], pairs.ravel()])


@njit(nogil=True, cache=True)
def _circles(P, x, y, z, ude, urp, sign, phi):
    """Where the elevation circle meets the elbow cone at |φ| = phi (degrees).

    Returns (D, S, β0, cos(β - β0)): D >= 0 when they meet, at azimuths β0 ± acos(.).
    """
    sx, sy, sz = girdle_shoulder(P, sign * phi, ude, urp)
    return _circles_from(P, x, y, z, sx, sy, sz, math.sin(phi * DEG), math.cos(phi * DEG))


@njit(nogil=True, cache=True, inline="always")
def _meeting(P, x, y, z, sx, sy, sz, sp, cp):
    """The two circles' meeting for the shoulder S at sin φ, cos φ: (D, n_x, n_y, m, c) with
    n = (W − S) / |W − S|, m = |n_xy| and c = cos(β − β0) (β0 = atan2(n_y, n_x)); a wrist
    at the shoulder gives D = −2 and β0 = 0, c = 0."""
    dh, df = P[P_DH], P[P_DF]
    cx, cy, cz = x - sx, y - sy, z - sz
    rho = math.sqrt(cx * cx + cy * cy + cz * cz)
    if rho < 1e-9:
        return -2.0, 1.0, 0.0, 1.0, 0.0
    cos_al = (dh * dh + rho * rho - df * df) / (2.0 * dh * rho)
    nx, ny, nz = cx / rho, cy / rho, cz / rho
    m = math.sqrt(nx * nx + ny * ny)
    k = cos_al + cp * nz  # u.n = cos α with u_z = -cos φ: m sin φ cos(β - β0) = k
    ms = m * sp
    cosb = k / ms if ms > 1e-12 else (1.0 if k >= 0.0 else -1.0)
    return ms - abs(k), nx, ny, m, min(1.0, max(-1.0, cosb))


@njit(nogil=True, cache=True, inline="always")
def _circles_from(P, x, y, z, sx, sy, sz, sp, cp):
    """`_circles` with the shoulder S and sin φ, cos φ given (`shoulder_table`)."""
    d, nx, ny, _, cosb = _meeting(P, x, y, z, sx, sy, sz, sp, cp)
    return d, sx, sy, sz, math.atan2(ny, nx), cosb


@njit(nogil=True, cache=True, inline="always")
def _band_pose(P, x, y, z, ude, urp, sign, pa, pb, tau):
    """The shoulder S and humerus direction u at parameter τ on the band [pa, pb] of one sign
    hypothesis: (sx, sy, sz, ux, uy, uz).

    u = (sin φ cos β, sin φ sin β, −cos φ) at β = β0 ± acos(c) comes from the angle sum's
    cosine and sine, cos β0 = n_x / m and sin β0 = n_y / m (`_circles`' notation): no atan2
    and acos, no cos and sin of β, sin φ and cos φ once, and the sign of sin τ read from τ,
    eight of the fourteen trigonometric calls a sample made (the same pose but for
    rounding, tests/test_engine_band_sample.py; session 13 in docs/cohorts.md).
    """
    phi = pa + (pb - pa) * 0.5 * (1.0 - math.cos(tau))
    sp, cp = math.sin(phi * DEG), math.cos(phi * DEG)
    sx, sy, sz = girdle_shoulder(P, sign * phi, ude, urp)
    _, nx, ny, m, cosb = _meeting(P, x, y, z, sx, sy, sz, sp, cp)
    # sin τ >= 0 on [0, π] of the τ in use (the walk's [0, 2π), the golden brackets'
    # (-π, 2π]): fl(π) lies below π, so sin(fl(π)) > 0 and the next float's sin < 0
    sinb = math.sqrt(1.0 - cosb * cosb)
    if not 0.0 <= tau <= math.pi:
        sinb = -sinb
    if m > 0.0:
        c0, s0 = nx / m, ny / m
    else:  # atan2(±0, +0) = ±0, atan2(±0, -0) = ±π
        c0, s0 = math.copysign(1.0, nx), 0.0
    return sx, sy, sz, sp * (c0 * cosb - s0 * sinb), sp * (s0 * cosb + c0 * sinb), -cp


@njit(nogil=True, cache=True)
def _on_band(P, x, y, z, ude, urp, sign, pa, pb, tau):
    """Margin (cm) and lock cosine at parameter τ on the band [pa, pb] of one sign
    hypothesis (the pose of `_band_pose`)."""
    sx, sy, sz, ux, uy, uz = _band_pose(P, x, y, z, ude, urp, sign, pa, pb, tau)
    return pose_margin(P, x, y, z, sx, sy, sz, ux, uy, uz, sign, HOPELESS_CM)


@njit(nogil=True, cache=True)
def _root(P, x, y, z, ude, urp, sign, lo, dlo, hi, dhi):
    """A root of D between lo and hi (opposite signs), by the Illinois regula falsi."""
    side = 0
    for _ in range(60):
        mid = (lo * dhi - hi * dlo) / (dhi - dlo)
        if not lo < mid < hi:
            mid = 0.5 * (lo + hi)
        dm = _circles(P, x, y, z, ude, urp, sign, mid)[0]
        if (dm >= 0.0) == (dlo >= 0.0):
            lo, dlo = mid, dm
            if side == -1:
                dhi *= 0.5
            side = -1
        else:
            hi, dhi = mid, dm
            if side == 1:
                dlo *= 0.5
            side = 1
        if hi - lo < 1e-9:
            break
    return lo if dlo >= 0.0 else hi


@njit(nogil=True, cache=True, inline="always")
def _steeper(slope, lo, g_lo, c, gc, d, gd, hi, g_hi):
    """The steepest of slope and the secants between a golden bracket's four known points."""
    return max(max(slope, abs(gc - g_lo) / (c - lo)),
               max(abs(gd - gc) / (d - c), abs(g_hi - gd) / (hi - d)))


@njit(nogil=True, cache=True, inline="always")
def _cannot_reach(best, slope, width):
    """True when a bracket whose best known value is best cannot hold a zero: a function
    that rises no faster than STOP_SLOPES times the steepest secant met in it (slope)
    stays below zero over its width. Both golden-section searches stop there; a narrower
    peak than the secants show is what they give up."""
    return best + STOP_SLOPES * slope * width < 0.0


@njit(nogil=True, cache=True)
def _golden_max_d(P, x, y, z, ude, urp, sign, lo, d_lo, mid, d_mid, hi, d_hi):
    """Largest D on [lo, hi] by golden-section search from the sampled local maximum d_mid
    at mid between its neighbours: (where, value). Stops at D >= 0, or once the bracket
    cannot hold a zero (`_cannot_reach`; D is smooth): most sampled maxima within 0.1 of
    zero lie well below it, and a shoulder-complex point in reach paid 32 evaluations of D
    for each of them.
    """
    slope = max((d_mid - d_lo) / (mid - lo), (d_mid - d_hi) / (hi - mid))
    if _cannot_reach(d_mid, slope, hi - lo):
        return mid, d_mid
    invphi = 0.6180339887498949
    c = hi - invphi * (hi - lo)
    d = lo + invphi * (hi - lo)
    fc = _circles(P, x, y, z, ude, urp, sign, c)[0]
    fd = _circles(P, x, y, z, ude, urp, sign, d)[0]
    for _ in range(30):
        if max(fc, fd) >= 0.0:
            break
        slope = _steeper(slope, lo, d_lo, c, fc, d, fd, hi, d_hi)
        if _cannot_reach(max(max(fc, fd), max(d_lo, d_hi)), slope, hi - lo):
            break
        if fc > fd:
            hi, d_hi, d, fd = d, fd, c, fc
            c = hi - invphi * (hi - lo)
            fc = _circles(P, x, y, z, ude, urp, sign, c)[0]
        else:
            lo, d_lo, c, fc = c, fc, d, fd
            d = lo + invphi * (hi - lo)
            fd = _circles(P, x, y, z, ude, urp, sign, d)[0]
    return (c, fc) if fc > fd else (d, fd)


@njit(nogil=True, cache=True)
def shoulder_table(P, G):
    """The shoulder and sin φ, cos φ at `_bands`' samples of φ, per girdle pair and sign
    hypothesis ((pairs, 2, PHI_STEPS + 1, 5)): they do not depend on the point, so
    `reachable_points` computes them once for all its points (the same numbers)."""
    step = 180.0 / PHI_STEPS
    table = np.empty((int(G[G_COUNT]), 2, PHI_STEPS + 1, 5))
    for j in range(table.shape[0]):
        for h in range(2):
            sign = 1.0 if h == 0 else -1.0
            for i in range(PHI_STEPS + 1):
                phi = i * step
                sx, sy, sz = girdle_shoulder(P, sign * phi, G[G_PAIRS + 2 * j],
                                             G[G_PAIRS + 2 * j + 1])
                table[j, h, i, 0], table[j, h, i, 1], table[j, h, i, 2] = sx, sy, sz
                table[j, h, i, 3], table[j, h, i, 4] = math.sin(phi * DEG), math.cos(phi * DEG)
    return table


@njit(nogil=True, cache=True)
def _bands(P, x, y, z, ude, urp, sign, out, samples):
    """The φ intervals (degrees) where solutions exist, written to out; returns their count.
    samples: this pair's and sign's rows of `shoulder_table`.

    D(0°) and D(180°) are <= 0, so every band is bracketed by sign changes of the 5° samples;
    a band thinner than a sample step shows as a sampled local maximum of D just below zero
    (D is smooth, its second derivative a few units), found by golden-section search.
    """
    step = 180.0 / PHI_STEPS
    ds = np.empty(PHI_STEPS + 1)
    for i in range(PHI_STEPS + 1):
        ds[i] = _circles_from(P, x, y, z, samples[i, 0], samples[i, 1], samples[i, 2],
                              samples[i, 3], samples[i, 4])[0]
    count = 0
    start = -1.0
    for i in range(PHI_STEPS):
        lo, hi = i * step, (i + 1) * step
        dlo, dhi = ds[i], ds[i + 1]
        if dlo < 0.0 and dhi < 0.0 and i > 0 and dlo > -0.1 and dlo >= ds[i - 1] \
                and dlo >= dhi:
            peak, dpeak = _golden_max_d(P, x, y, z, ude, urp, sign, lo - step, ds[i - 1],
                                        lo, dlo, hi, dhi)
            if dpeak >= 0.0 and count < MAX_BANDS:
                a = _root(P, x, y, z, ude, urp, sign, lo - step, ds[i - 1], peak, dpeak)
                b = _root(P, x, y, z, ude, urp, sign, peak, dpeak, hi, dhi)
                out[count, 0], out[count, 1] = a, b
                count += 1
            continue
        if (dlo >= 0.0) == (dhi >= 0.0):
            continue
        r = _root(P, x, y, z, ude, urp, sign, lo, dlo, hi, dhi)
        if dhi >= 0.0:
            start = r
        elif start >= 0.0 and count < MAX_BANDS:
            out[count, 0], out[count, 1] = start, r
            count += 1
            start = -1.0
    return count


@njit(nogil=True, cache=True)
def _golden_band(P, x, y, z, ude, urp, sign, pa, pb, lo, g_lo, mid, g_mid, hi, g_hi):
    """Largest margin on [lo, hi] of a band by golden-section search, from the walk's local
    maximum g_mid at mid between its neighbours. Stops at >= 0, or once the bracket cannot
    hold a zero (`_cannot_reach`): on the precise volume's 90 000 points half of the
    refinements' samples, the same answers (session 13 in docs/cohorts.md).
    """
    slope = max((g_mid - g_lo) / (mid - lo), (g_mid - g_hi) / (hi - mid))
    if _cannot_reach(g_mid, slope, hi - lo):
        return g_mid
    invphi = 0.6180339887498949
    c = hi - invphi * (hi - lo)
    d = lo + invphi * (hi - lo)
    gc = _on_band(P, x, y, z, ude, urp, sign, pa, pb, c)[0]
    gd = _on_band(P, x, y, z, ude, urp, sign, pa, pb, d)[0]
    for _ in range(GOLDEN_STEPS):
        if max(gc, gd) >= 0.0:
            break
        slope = _steeper(slope, lo, g_lo, c, gc, d, gd, hi, g_hi)
        if _cannot_reach(max(max(gc, gd), max(g_lo, g_hi)), slope, hi - lo):
            break
        if gc > gd:
            hi, g_hi, d, gd = d, gd, c, gc
            c = hi - invphi * (hi - lo)
            gc = _on_band(P, x, y, z, ude, urp, sign, pa, pb, c)[0]
        else:
            lo, g_lo, c, gc = c, gc, d, gd
            d = lo + invphi * (hi - lo)
            gd = _on_band(P, x, y, z, ude, urp, sign, pa, pb, d)[0]
    return max(gc, gd)


@njit(nogil=True, cache=True)
def _band_margin(P, x, y, z, ude, urp, sign, pa, pb):
    """Largest margin (cm) along one band: an adaptive walk, then golden-section search.

    The margin is a minimum of several constraints, so its peaks can be narrow where two of
    them cross: every local maximum of the walk's samples that could reach zero is refined.
    """
    for k in range(PROBES):  # a few spread samples find wide feasible windows at once
        g = _on_band(P, x, y, z, ude, urp, sign, pa, pb, (k + 0.5) * (2.0 * math.pi / PROBES))[0]
        if g >= 0.0:
            return g
    taus = np.empty(MAX_SAMPLES + 1)
    gs = np.empty(MAX_SAMPLES + 1)
    tau = 0.0
    two_pi = 2.0 * math.pi
    n = 0
    while tau < two_pi and n < MAX_SAMPLES:
        g, c = _on_band(P, x, y, z, ude, urp, sign, pa, pb, tau)
        if g >= 0.0:
            return g
        taus[n], gs[n] = tau, g
        n += 1
        tau += TAU_STEP * max(c, LOCK_FLOOR)
    taus[n], gs[n] = two_pi, gs[0]  # the band is a closed curve
    best = gs[:n].max()
    for i in range(n):
        g = gs[i]
        before = gs[i - 1] if i > 0 else gs[n - 1]
        if g < -HOPELESS_CM or g < before or g < gs[i + 1]:
            continue
        lo = taus[i - 1] if i > 0 else taus[n - 1] - two_pi
        best = max(best, _golden_band(P, x, y, z, ude, urp, sign, pa, pb, lo, before,
                                      taus[i], g, taus[i + 1], gs[i + 1]))
        if best >= 0.0:
            return best
    return best


@njit(nogil=True, cache=True)
def girdle_margin(P, G, x, y, z):
    """Largest margin (cm) over all poses putting the wrist at (x, y, z); >= 0: reachable."""
    return girdle_margin_with(P, G, shoulder_table(P, G), x, y, z)


@njit(nogil=True, cache=True)
def girdle_margin_with(P, G, table, x, y, z):
    """`girdle_margin` with the shoulder table made once (`shoulder_table`)."""
    dh, df = P[P_DH], P[P_DF]
    dx, dy, dz = x + P[P_DSG], y, z
    r = math.sqrt(dx * dx + dy * dy + dz * dz)
    shift = G[G_SHIFT]
    if r - shift >= dh + df:  # beyond reach from any shoulder position
        return dh + df - (r - shift)
    if r + shift <= dh - df:
        return r + shift - (dh - df)
    inside = inside_body(P, x, y, z)  # every forearm would end in the body
    if inside < 0.0:
        return inside
    bands = np.empty((MAX_BANDS, 2))
    best = -1e18
    for j in range(int(G[G_COUNT])):
        ude, urp = G[G_PAIRS + 2 * j], G[G_PAIRS + 2 * j + 1]
        first = 1.0 if y >= 0.0 else -1.0  # a point in front: most likely through flexion
        for sign in (first, -first):
            n = _bands(P, x, y, z, ude, urp, sign, bands, table[j, 0 if sign > 0.0 else 1])
            if n == 0:  # no pose puts the elbow a forearm from W: count it a forearm short
                best = max(best, -df)
            for b in range(n):
                g = _band_margin(P, x, y, z, ude, urp, sign, bands[b, 0], bands[b, 1])
                if g >= 0.0:
                    return g
                best = max(best, g)
    return best


@njit(nogil=True, cache=True)
def reachable_points(P, G, pts, out):
    """out[i] = 1 where pts[i] (cm, left arm) is reachable, else 0."""
    table = shoulder_table(P, G)
    for i in range(pts.shape[0]):
        out[i] = 1 if girdle_margin_with(P, G, table, pts[i, 0], pts[i, 1], pts[i, 2]) >= 0.0 \
            else 0
