"""The shoulder complex's band sample and Euler split as made cheaper in session 13 (issue 28).

`girdle_reach._band_pose` places the humerus by the angle sum instead of atan2, acos, cos
and sin of β, and reads the sign of sin τ from τ; `inverse._opposite` takes the second Euler
decomposition's angles from the first's. Each is held here to the formula it replaced,
computed independently; the search's stop rule is held by the frozen answers
(tests/test_engine_reach_bits.py), which this file shows include points that only the
golden-section refinement reaches.
"""

import math

import numpy as np
import pytest

from awsapp.engine import girdle_reach as GR
from awsapp.engine import inverse
from awsapp.engine.params import DEG
from tests.fixtures.make_reach_bits import case_points

TAUS = (0.0, 1e-12, 0.3, math.pi - 1e-9, math.pi, math.nextafter(math.pi, 4.0), 4.0,
        2.0 * math.pi - 1e-9, -1e-9, -0.1)


def _banded(P, G, pts, want):
    """(point, sign, band) triples of points with a band, in the fixture's order."""
    found, bands, table = [], np.empty((GR.MAX_BANDS, 2)), GR.shoulder_table(P, G)
    for x, y, z in pts:
        for h, sign in enumerate((1.0, -1.0)):
            n = GR._bands(P, x, y, z, 0.5, 0.5, sign, bands, table[0, h])
            found += [((x, y, z), sign, tuple(bands[b])) for b in range(n)]
        if len(found) >= want:
            return found
    return found


def _old_pose(P, point, sign, band, tau):
    """The band's pose as it was: β = β0 ± acos(c) by atan2 and acos, the side by sin τ."""
    (x, y, z), (pa, pb) = point, band
    phi = pa + (pb - pa) * 0.5 * (1.0 - math.cos(tau))
    _, sx, sy, sz, b0, cosb = GR._circles(P, x, y, z, 0.5, 0.5, sign, phi)
    beta = b0 + math.acos(cosb) if math.sin(tau) >= 0.0 else b0 - math.acos(cosb)
    sp = math.sin(phi * DEG)
    return sx, sy, sz, sp * math.cos(beta), sp * math.sin(beta), -math.cos(phi * DEG)


@pytest.mark.parametrize("name", ["SC_W_R0", "SC_stiff_RA"])
def test_a_band_pose_is_the_one_atan2_and_acos_gave(name):
    """The pose, not the margin: the coupled limits jump where an Euler angle passes ±180°,
    so a margin may differ by many cm between two poses 1e-16 apart."""
    P, G, pts = case_points(name)
    rng = np.random.default_rng(13)
    for point, sign, band in _banded(P, G, pts, 150):
        for tau in (*TAUS, *rng.uniform(0.0, 2.0 * math.pi, 4)):
            new = GR._band_pose(P, *point, 0.5, 0.5, sign, *band, tau)
            assert new == pytest.approx(_old_pose(P, point, sign, band, tau), abs=1e-12)


def test_the_second_euler_reading_is_the_first_turned_half_a_turn():
    rng = np.random.default_rng(14)
    pairs = [(0.0, 1.0), (-0.0, 1.0), (0.0, -1.0), (-0.0, -1.0), (1.0, 0.0), (-1.0, 0.0),
             (1e-300, -1.0), (-1e-300, -1.0), (0.5, -0.0), (5e-324, 1e10), (-5e-324, 1e10)]
    pairs += [tuple(v) for v in rng.normal(size=(2000, 2))]
    for y, x in pairs:
        got = inverse._opposite(math.atan2(y, x) / DEG, y, x)
        want = math.atan2(-y, -x) / DEG
        if y == 0.0:
            assert got == want  # the sign of zero picks +180 or -180 as atan2 does
        else:
            assert got == pytest.approx(want, abs=1e-12)  # atan2(5e-324, 1e10) is 0
            assert -180.0 <= got <= 180.0


def _reached_without_refining(P, table, point):
    """girdle_margin's probes and walks, without its golden-section searches (table:
    `shoulder_table`; the fixture's one girdle pair is the middle, 0.5 and 0.5)."""
    x, y, z = point
    bands = np.empty((GR.MAX_BANDS, 2))
    for h, sign in enumerate((1.0, -1.0)):
        for b in range(GR._bands(P, x, y, z, 0.5, 0.5, sign, bands, table[0, h])):
            band = tuple(bands[b])
            taus = [(k + 0.5) * (2.0 * math.pi / GR.PROBES) for k in range(GR.PROBES)]
            if any(GR._on_band(P, x, y, z, 0.5, 0.5, sign, *band, t)[0] >= 0.0 for t in taus):
                return True
            tau = 0.0
            while tau < 2.0 * math.pi:
                g, lock = GR._on_band(P, x, y, z, 0.5, 0.5, sign, *band, tau)
                if g >= 0.0:
                    return True
                tau += GR.TAU_STEP * max(lock, GR.LOCK_FLOOR)
    return False


def test_the_frozen_answers_hold_points_only_the_refinement_reaches():
    """So the stop rule of the golden-section searches (`_cannot_reach`) is under test there:
    each of these points is reached only because a search ran on to a zero."""
    P, G, pts = case_points("SC_W_R0")
    reached = np.zeros(len(pts), dtype=np.uint8)
    GR.reachable_points(P, G, pts, reached)
    table = GR.shoulder_table(P, G)
    refined = [p for p in pts[reached == 1][:1500] if not _reached_without_refining(P, table, p)]
    assert len(refined) >= 20  # 28 of the first 1 500 reached points
    for p in refined:
        assert GR.girdle_margin(P, G, *p) >= 0.0
