"""The body as the arm's obstacle: does a segment pass through it, and how far clear is it.

Trunk (elliptic cylinder), neck (cylinder) and head (sphere), placed by the parameter vector
(`params.py`, from `BodySettings`). The yes/no tests serve the forward sweep, the signed
clearances (cm) the inverse reachability test's margin.
"""

from __future__ import annotations

import math

from awsapp.kernel_cache import njit

from .params import P_HCY, P_HCZ, P_HR, P_NR, P_NTOP, P_TA, P_TB, P_TBOT, P_TCY, P_TTOP


@njit(nogil=True, cache=True, inline="always")
def segment_hits_cylinder(x0, y0, z0, x1, y1, z1, cy, ra, rb, zlo, zhi):
    """Does the segment pass through the elliptic cylinder (axis z, semi-axes ra, rb)?"""
    X0, Y0 = x0 / ra, (y0 - cy) / rb
    dX, dY = (x1 - x0) / ra, (y1 - y0) / rb
    t_lo, t_hi = 0.0, 1.0
    qa = dX * dX + dY * dY
    qb = 2.0 * (X0 * dX + Y0 * dY)
    qc = X0 * X0 + Y0 * Y0 - 1.0
    if qa < 1e-12:
        if qc >= 0.0:
            return False
    else:
        disc = qb * qb - 4.0 * qa * qc
        if disc <= 0.0:
            return False
        sq = math.sqrt(disc)
        t_lo = max(t_lo, (-qb - sq) / (2.0 * qa))
        t_hi = min(t_hi, (-qb + sq) / (2.0 * qa))
    dz = z1 - z0
    if abs(dz) < 1e-12:
        if z0 <= zlo or z0 >= zhi:
            return False
    else:
        ta, tb = (zlo - z0) / dz, (zhi - z0) / dz
        if ta > tb:
            ta, tb = tb, ta
        t_lo = max(t_lo, ta)
        t_hi = min(t_hi, tb)
    return t_hi - t_lo > 1e-9


@njit(nogil=True, cache=True, inline="always")
def segment_hits_sphere(x0, y0, z0, x1, y1, z1, cy, cz, r):
    dx, dy, dz = x1 - x0, y1 - y0, z1 - z0
    px, py, pz = -x0, cy - y0, cz - z0
    dd = dx * dx + dy * dy + dz * dz
    t = 0.0 if dd < 1e-12 else min(1.0, max(0.0, (px * dx + py * dy + pz * dz) / dd))
    qx, qy, qz = px - t * dx, py - t * dy, pz - t * dz
    return qx * qx + qy * qy + qz * qz < r * r


@njit(nogil=True, cache=True, inline="always")
def boxes_apart(x0, y0, z0, x1, y1, z1, xlo, xhi, ylo, yhi, zlo, zhi):
    """True when the segment's bounding box misses the box: a cheap early rejection."""
    return (max(x0, x1) < xlo or min(x0, x1) > xhi or max(y0, y1) < ylo or
            min(y0, y1) > yhi or max(z0, z1) < zlo or min(z0, z1) > zhi)


@njit(nogil=True, cache=True, inline="always")
def segment_hits_body(P, x0, y0, z0, x1, y1, z1):
    ta, tb, cy, top = P[P_TA], P[P_TB], P[P_TCY], P[P_TTOP]
    if not boxes_apart(x0, y0, z0, x1, y1, z1, -ta, ta, cy - tb, cy + tb, P[P_TBOT], top) and \
            segment_hits_cylinder(x0, y0, z0, x1, y1, z1, cy, ta, tb, P[P_TBOT], top):
        return True
    nr, hcy, hr, hcz = P[P_NR], P[P_HCY], P[P_HR], P[P_HCZ]
    if not boxes_apart(x0, y0, z0, x1, y1, z1, -nr, nr, hcy - nr, hcy + nr, top, P[P_NTOP]) and \
            segment_hits_cylinder(x0, y0, z0, x1, y1, z1, hcy, nr, nr, top - 1e-6,
                                   P[P_NTOP]):
        return True
    return not boxes_apart(x0, y0, z0, x1, y1, z1, -hr, hr, hcy - hr, hcy + hr, hcz - hr,
                      hcz + hr) and segment_hits_sphere(x0, y0, z0, x1, y1, z1, hcy, hcz, hr)



@njit(nogil=True, cache=True, inline="always")
def cylinder_clearance(x0, y0, z0, x1, y1, z1, cy, ra, rb, zlo, zhi):
    """Signed clearance (cm) of a segment from an elliptic cylinder; < 0 when it enters."""
    dz = z1 - z0
    t_lo, t_hi = 0.0, 1.0
    if abs(dz) < 1e-12:
        if z0 <= zlo:
            return zlo - z0
        if z0 >= zhi:
            return z0 - zhi
    else:
        ta, tb = (zlo - z0) / dz, (zhi - z0) / dz
        if ta > tb:
            ta, tb = tb, ta
        t_lo, t_hi = max(0.0, ta), min(1.0, tb)
        if t_hi <= t_lo:
            return min(min(abs(z0 - zlo), abs(z0 - zhi)), min(abs(z1 - zlo), abs(z1 - zhi)))
    X0, Y0 = x0 / ra, (y0 - cy) / rb
    dX, dY = (x1 - x0) / ra, (y1 - y0) / rb
    qa = dX * dX + dY * dY
    t = t_lo
    if qa > 1e-12:
        t = min(t_hi, max(t_lo, -(X0 * dX + Y0 * dY) / qa))
    X, Y = X0 + t * dX, Y0 + t * dY
    return (math.sqrt(X * X + Y * Y) - 1.0) * min(ra, rb)


@njit(nogil=True, cache=True, inline="always")
def sphere_clearance(x0, y0, z0, x1, y1, z1, cy, cz, r):
    dx, dy, dz = x1 - x0, y1 - y0, z1 - z0
    px, py, pz = -x0, cy - y0, cz - z0
    dd = dx * dx + dy * dy + dz * dz
    t = 0.0 if dd < 1e-12 else min(1.0, max(0.0, (px * dx + py * dy + pz * dz) / dd))
    qx, qy, qz = px - t * dx, py - t * dy, pz - t * dz
    return math.sqrt(qx * qx + qy * qy + qz * qz) - r


@njit(nogil=True, cache=True, inline="always")
def body_clearance(P, x0, y0, z0, x1, y1, z1):
    c = cylinder_clearance(x0, y0, z0, x1, y1, z1, P[P_TCY], P[P_TA], P[P_TB],
                       P[P_TBOT], P[P_TTOP])
    c = min(c, cylinder_clearance(x0, y0, z0, x1, y1, z1, P[P_HCY], P[P_NR], P[P_NR],
                              P[P_TTOP] - 1e-6, P[P_NTOP]))
    return min(c, sphere_clearance(x0, y0, z0, x1, y1, z1, P[P_HCY], P[P_HCZ], P[P_HR]))
