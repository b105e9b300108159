"""The papers' sweep as nested loops, dropping every wrist point into the occupancy grid.

Every joint goes from its lower to its upper coupled limit in equal steps of at most the
resolution, endpoints included (2004 section 3; 2007 section 2.2: "four nested loops",
three for the humerus, the last for the elbow). Trigonometry is hoisted to the loop that owns
each angle, so the inner (elbow) loop is a 3x3 product and a collision test of the forearm.
For each humeral orientation the girdle takes the positions in `girdle_u` (one for the
shoulder complex as the 2007 paper reads, where φ of eq. A.4, a function of A and F alone,
determines it); no point array is ever materialised. Hits are recorded on a fine grid once;
coarser levels pool them (grid.py).
"""

from __future__ import annotations

import math

import numpy as np

from awsapp.kernel_cache import njit

from .collision import boxes_apart, segment_hits_body
from .grid import CANDIDATE, HIT
from .limits import flexion_limits, girdle_shoulder, humeral_elevation, rotation_limits
from .params import (
    DEG,
    MODEL_CONSTANT_GIRDLE,
    MODEL_SHOULDER_COMPLEX,
    ORDER_RR_RA_RF,
    P_AM,
    P_AMAX,
    P_BODY,
    P_DF,
    P_DH,
    P_EM,
    P_EMAX,
    P_HCY,
    P_HCZ,
    P_HR,
    P_MODEL,
    P_NR,
    P_NTOP,
    P_ORDER,
    P_TA,
    P_TB,
    P_TBOT,
    P_TCY,
)

SNAP = 1e-9
"""Cells (a billionth) added to a wrist point's grid coordinate before it is binned: the
same cell for a point on a cell face at every height (see the sweep's binning)."""


@njit(nogil=True, cache=True)
def sweep_points(P, a_lo, a_hi, n_a, step, girdle_u, origin, h, grid, out, stride):
    """Sweep A indices a_lo..a_hi-1 of 0..n_a, marking grid cells that hold wrist points.

    girdle_u: (k, 2) girdle coordinates (shares of the ranges of eqs. A.6-A.7) visited for
    each humeral orientation (one row of 0.5 for models without a girdle). Every stride-th
    valid wrist point (left arm) is also written to out while it has room. Returns (points
    written, poses visited).
    """
    am, aM = P[P_AM], P[P_AMAX]
    em, eM = P[P_EM], P[P_EMAX]
    dh, df = P[P_DH], P[P_DF]
    n_e = max(1, int(math.ceil((eM - em) / step - 1e-9)))
    ey_t = np.empty(n_e + 1)
    ez_t = np.empty(n_e + 1)
    for k in range(n_e + 1):  # forearm-tip vector v = rH + REF rF for each elbow angle
        e = em + (eM - em) * k / n_e
        ey_t[k] = df * math.cos(e * DEG)
        ez_t[k] = -dh + df * math.sin(e * DEG)
    order0 = P[P_ORDER] == ORDER_RR_RA_RF
    girdle = P[P_MODEL] == MODEL_SHOULDER_COMPLEX or P[P_MODEL] == MODEL_CONSTANT_GIRDLE
    body = P[P_BODY] != 0.0
    n = grid.shape[0]
    inv_h = 1.0 / h
    ox, oy, oz = origin[0], origin[1], origin[2]
    # bounding box of trunk, neck and head
    half_x = max(P[P_TA], max(P[P_NR], P[P_HR]))
    by_lo = min(P[P_TCY] - P[P_TB], P[P_HCY] - max(P[P_NR], P[P_HR]))
    by_hi = max(P[P_TCY] + P[P_TB], P[P_HCY] + max(P[P_NR], P[P_HR]))
    bx_lo, bx_hi = -half_x, half_x
    bz_lo, bz_hi = P[P_TBOT], max(P[P_NTOP], P[P_HCZ] + P[P_HR])
    sx, sy, sz = girdle_shoulder(P, 0.0, 0.5, 0.5)  # the fixed shoulder of girdle-less models
    count = 0
    visited = 0
    countdown = 0
    for ia in range(a_lo, a_hi):
        a = am + (aM - am) * ia / n_a if n_a > 0 else am
        f_lo, f_hi = flexion_limits(P, a)
        f_w = f_hi - f_lo
        if f_w < 0.0:
            continue
        n_f = max(1, int(math.ceil(f_w / step - 1e-9)))
        sa, ca = math.sin(a * DEG), math.cos(a * DEG)
        for jf in range(n_f + 1):
            f = f_lo + f_w * jf / n_f
            r_lo, r_hi = rotation_limits(P, a, f)
            r_w = r_hi - r_lo
            if r_w < 0.0:
                continue
            n_r = max(1, int(math.ceil(r_w / step - 1e-9)))
            sf, cf = math.sin(f * DEG), math.cos(f * DEG)
            phi = humeral_elevation(a, f)  # eq. A.4: the girdle follows A and F only
            for kr in range(n_r + 1):
                r = r_lo + r_w * kr / n_r
                sr, cr = math.sin(r * DEG), math.cos(r * DEG)
                # columns of the shoulder rotation Q applied to (0, 1, 0) and (0, 0, 1)
                if order0:  # Q = Rz(R) Ry(A) Rx(F)
                    q1x = cr * sa * sf - sr * cf
                    q1y = sr * sa * sf + cr * cf
                    q1z = ca * sf
                    q2x = cr * sa * cf + sr * sf
                    q2y = sr * sa * cf - cr * sf
                    q2z = ca * cf
                else:  # Q = Ry(A) Rx(F) Rz(R)
                    q1x = -ca * sr + sa * sf * cr
                    q1y = cf * cr
                    q1z = sa * sr + ca * sf * cr
                    q2x = sa * cf
                    q2y = -sf
                    q2z = ca * cf
                for g in range(girdle_u.shape[0]):
                    if girdle:
                        sx, sy, sz = girdle_shoulder(P, phi, girdle_u[g, 0], girdle_u[g, 1])
                    ex, ey, ez = sx - dh * q2x, sy - dh * q2y, sz - dh * q2z
                    humerus_hits = body and segment_hits_body(P, sx, sy, sz, ex, ey, ez)
                    # the forearm can only touch the body if the elbow is within a forearm's
                    # length of the body's bounding box
                    forearm_free = not body or boxes_apart(
                        ex - df, ey - df, ez - df, ex + df, ey + df, ez + df, bx_lo, bx_hi,
                        by_lo, by_hi, bz_lo, bz_hi)
                    for ke in range(n_e + 1):
                        visited += 1
                        if humerus_hits:
                            continue
                        vy, vz = ey_t[ke], ez_t[ke]
                        wx = sx + q1x * vy + q2x * vz
                        wy = sy + q1y * vy + q2y * vz
                        wz = sz + q1z * vy + q2z * vz
                        if not forearm_free and segment_hits_body(P, ex, ey, ez, wx, wy, wz):
                            continue
                        # a point on a cell face (the wrist at the shoulder's height, on
                        # the lattice plane through it) goes to the upper cell whatever
                        # the sign of its rounding, so the grid is the same at every H
                        fx = (wx - ox) * inv_h + SNAP
                        fy = (wy - oy) * inv_h + SNAP
                        fz = (wz - oz) * inv_h + SNAP
                        if 0.0 <= fx < n and 0.0 <= fy < n and 0.0 <= fz < n:
                            ix, iy, iz = int(fx), int(fy), int(fz)
                            if grid[ix, iy, iz] == CANDIDATE:
                                grid[ix, iy, iz] = HIT
                        if countdown == 0:
                            countdown = stride
                            if count < out.shape[0]:
                                out[count, 0] = wx
                                out[count, 1] = wy
                                out[count, 2] = wz
                                count += 1
                        countdown -= 1
    return count, visited
