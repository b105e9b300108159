"""The proof that no humerus direction is within the abduction and flexion limits
(engine/direction_bound.py) says "unreachable" only where that is so, and says it often.

Checked against an independent brute force: 7 200 humerus directions around each point's
elbow circle, their Euler angles read with numpy from the direction itself (not through
the module's functions), and against the full search of the fibre (`inverse.fibre_search`).
"""

import numpy as np
import pytest

from awsapp.engine import direction_bound as DB
from awsapp.engine import inverse
from awsapp.engine.params import MODEL_NO_GIRDLE, P_AM, P_AMAX, P_FM, P_FMAX, P_MODEL
from awsapp.engine.settings import Settings
from awsapp.engine.volume import parameter_vector
from tests.helpers import arm

CASES = {
    # sheet angles Fl, R.Fl, Abd, Add, Ext.r, Int.r; height; model
    "healthy": ((170, 60, 170, 10, 90, 60), 180, "simplified"),
    "stiff": ((105, 30, 50, 0, 5, 35), 158, "simplified"),
    "frozen": ((60, 15, 45, 5, 10, 20), 171, "simplified"),
    "savic": ((125, 40, 110, 25, 50, 45), 165, "no-girdle"),
}


def _points(P, n, seed):
    rng = np.random.default_rng(seed)
    reach = P[12] + P[13]
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1)[:, None]
    r = reach * rng.random(n) ** (1 / 3)
    return d * r[:, None] + [-P[11], 0.0, 0.0]


def _brute_af_slack(P, geo, samples=7200):
    """Best abduction/flexion slack (degrees) over `samples` directions of the circle."""
    psi = np.linspace(0.0, 2 * np.pi, samples, endpoint=False)
    cosal, sinal, d, p, q = geo[0], geo[1], geo[2:5], geo[5:8], geo[8:11]
    u = cosal * d + sinal * (np.cos(psi)[:, None] * p + np.sin(psi)[:, None] * q)
    lat = np.degrees(np.arcsin(np.clip(u[:, 1], -1, 1)))
    readings = [(np.degrees(np.arctan2(-u[:, 0], -u[:, 2])), lat),
                (np.degrees(np.arctan2(u[:, 0], u[:, 2])), np.where(lat < 0, -180 - lat,
                                                                   180 - lat))]

    def wrap(v, lo, hi):
        return np.max([np.minimum(v + k - lo, hi - v - k) for k in (-360, 0, 360)], axis=0)

    best = np.full(samples, -np.inf)
    for a, f in readings:
        if P[P_MODEL] == MODEL_NO_GIRDLE:
            f_lo, f_hi = P[P_FM], P[P_FMAX]
        else:  # 2004 eq. 8: [Fm + A/3, FM − A/6]
            f_lo, f_hi = P[P_FM] + a / 3, P[P_FMAX] - a / 6
        best = np.maximum(best, np.minimum(wrap(a, P[P_AM], P[P_AMAX]), wrap(f, f_lo, f_hi)))
    return best.max()


@pytest.mark.parametrize("name", sorted(CASES))
def test_a_proof_holds_against_brute_force_and_the_full_search(name):
    rom, height, model = CASES[name]
    P = parameter_vector(arm(rom, height=height), Settings(model=model))
    proved = unproved = 0
    geo = np.empty(16)
    for x, y, z in _points(P, 1500, seed=len(name)):
        if inverse.fibre_geometry(P, x, y, z, geo)[0]:
            continue
        ok, bound = DB.direction_bound(P, geo)
        if not ok:
            unproved += 1
            continue
        proved += 1
        brute = _brute_af_slack(P, geo)
        assert brute < 0.0, (x, y, z, brute)
        assert brute <= bound + 1e-9  # the bound is an upper bound of every sample
        assert inverse.fibre_search(P, x, y, z, geo) < 0.0  # the full search agrees
        assert inverse.reach_margin(P, x, y, z) < 0.0
    assert proved > 100 and unproved > 100  # both answers occur on every case


def test_it_proves_most_points_a_stiff_abduction_cannot_reach():
    """Abduction 0-30°: the points above the shoulder need a humerus raised sideways far
    beyond it, and the proof says so without the full search; a point the arm reaches
    hanging down is never proved unreachable."""
    P = parameter_vector(arm((90, 20, 30, 0, 40, 40), height=175), Settings())
    geo = np.empty(16)
    dh, df = P[12], P[13]
    above = [-P[11], 0.0, 0.8 * (dh + df)]
    assert not inverse.fibre_geometry(P, *above, geo)[0]
    ok, bound = DB.direction_bound(P, geo)
    assert ok and bound < -10.0
    assert inverse.reach_margin(P, *above) < 0.0
    hanging = [-P[11], 0.1, -0.95 * (dh + df)]
    inverse.fibre_geometry(P, *hanging, geo)
    assert DB.direction_bound(P, geo) == (False, 0.0)
    assert inverse.reach_margin(P, *hanging) >= 0.0


def test_the_proof_is_used_only_in_the_order_that_allows_it():
    """In RR RA RF the humerus direction depends on R too: there the full search decides
    every point within the elbow's limits (and both orders answer as they did before the
    proof, tests/test_engine_reach_bits.py)."""
    rom = (90, 20, 30, 0, 40, 40)
    P = parameter_vector(arm(rom, height=175), Settings(rotation_order="RR*RA*RF"))
    geo = np.empty(16)
    searched = 0
    for x, y, z in _points(P, 300, seed=5):
        if inverse.fibre_geometry(P, x, y, z, geo)[0] or not P[9] <= geo[12] <= P[10]:
            continue
        searched += 1
        assert inverse.reach_margin(P, x, y, z) == inverse.fibre_search(P, x, y, z, geo)
    assert searched > 100
