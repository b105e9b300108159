"""The proof that no pose of a point's fibre is within the joint limits
(engine/direction_bound.py) says "unreachable" only where that is so, and says it often.

Checked against an independent brute force: 7 200 poses around each point's fibre (the
arm turned about the shoulder-wrist axis), their Euler angles read with numpy from the
pose's humeral frame (not through the module's functions) and held to the papers' coupled
limits as printed (2004 eqs. 7-9), and against the full search (`inverse.fibre_search`).
"""

import numpy as np
import pytest

from awsapp.engine import direction_bound as DB
from awsapp.engine import girdle_reach as GR
from awsapp.engine import inverse
from awsapp.engine.params import MODEL_NO_GIRDLE, P_AM, P_AMAX, P_FM, P_FMAX, P_MODEL, P_RM, P_RMAX
from awsapp.engine.settings import Settings
from awsapp.engine.volume import parameter_vector
from tests.helpers import arm

CASES = {
    # sheet angles Fl, R.Fl, Abd, Add, Ext.r, Int.r; height; model
    "healthy": ((170, 60, 170, 10, 90, 60), 180, "simplified"),
    "stiff": ((105, 30, 50, 0, 5, 35), 158, "simplified"),
    "frozen": ((60, 15, 45, 5, 10, 20), 171, "simplified"),
    "savic": ((125, 40, 110, 25, 50, 45), 165, "no-girdle"),
    "full_abduction": ((170, 45, 180, 20, 85, 50), 175, "simplified"),
}


def _points(P, n, seed):
    rng = np.random.default_rng(seed)
    reach = P[12] + P[13]
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1)[:, None]
    r = reach * rng.random(n) ** (1 / 3)
    return d * r[:, None] + [-P[11], 0.0, 0.0]


def _wrap(v, lo, hi):
    return np.max([np.minimum(v + k - lo, hi - v - k) for k in (-360, 0, 360)], axis=0)


def _brute_joint_slack(P, geo, point, samples=7200):
    """Best joint slack (degrees) over `samples` poses of the fibre, rotation order
    RA RF RR: Q = Ry(A) Rx(F) Rz(R), humerus -Q ez, forearm in Q's y-z plane."""
    psi = np.linspace(0.0, 2 * np.pi, samples, endpoint=False)
    cosal, sinal, d, p, q = geo[0], geo[1], geo[2:5], geo[5:8], geo[8:11]
    u = cosal * d + sinal * (np.cos(psi)[:, None] * p + np.sin(psi)[:, None] * q)
    wrist = np.asarray(point) + [P[11], 0.0, 0.0]  # from the shoulder
    forearm = (wrist[None, :] - P[12] * u) / P[13]
    ez = -u
    ey = forearm - (forearm * ez).sum(axis=1)[:, None] * ez  # the forearm's part across
    ey /= np.linalg.norm(ey, axis=1)[:, None]
    if geo[11] < -1.0 + 1e-9 or np.cos(np.arcsin(geo[11])) <= 0:
        raise AssertionError("a straight or folded elbow has no rotation reading")
    ex = np.cross(ey, ez)
    lat = np.degrees(np.arcsin(np.clip(-ez[:, 1], -1, 1)))
    best = np.full(samples, -np.inf)
    for sign in (1.0, -1.0):
        f = lat if sign > 0 else np.where(lat < 0, -180 - lat, 180 - lat)
        a = np.degrees(np.arctan2(sign * ez[:, 0], sign * ez[:, 2]))
        r = np.degrees(np.arctan2(sign * ex[:, 1], sign * ey[:, 1]))
        if P[P_MODEL] == MODEL_NO_GIRDLE:  # Savić: constant ranges
            f_lo, f_hi, r_lo, r_hi = P[P_FM], P[P_FMAX], P[P_RM], P[P_RMAX]
        else:  # 2004 eqs. 8 and 9
            f_lo, f_hi = P[P_FM] + a / 3, P[P_FMAX] - a / 6
            r_lo = P[P_RM] + 7 * a / 9 - f / 9 + 2 * a * f / 810
            r_hi = P[P_RMAX] + 4 * a / 9 - 5 * f / 9 + 5 * a * f / 810
        s = np.minimum(np.minimum(_wrap(a, P[P_AM], P[P_AMAX]), _wrap(f, f_lo, f_hi)),
                       _wrap(r, r_lo, r_hi))
        best = np.maximum(best, s)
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
        ok, bound = DB.direction_bound(P, geo, x, y, z)
        if not ok:
            unproved += 1
            continue
        proved += 1
        brute = _brute_joint_slack(P, geo, (x, y, z))
        assert brute < 0.0, (x, y, z, brute)
        if P[P_AMAX] < 180.0:  # at 180° the slack past the cut tends to -0, below any bound
            assert brute <= bound + 1e-9  # the bound is an upper bound of every sample
        assert inverse.fibre_search(P, x, y, z, geo)[0] < 0.0  # the full search agrees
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
    ok, bound = DB.direction_bound(P, geo, *above)
    assert ok and bound < -10.0
    assert inverse.reach_margin(P, *above) < 0.0
    hanging = [-P[11], 0.1, -0.95 * (dh + df)]
    inverse.fibre_geometry(P, *hanging, geo)
    assert DB.direction_bound(P, geo, *hanging)[0] is False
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
        if inverse.fibre_geometry(P, x, y, z, geo)[0] or not P[9] <= geo[12] <= P[10] \
                or inverse.inside_body(P, x, y, z) < 0.0:
            continue
        searched += 1
        assert inverse.reach_margin(P, x, y, z) == inverse.fibre_search(P, x, y, z, geo)[0]
    assert searched > 100


def _full_search(P, x, y, z):
    """The answer of the walk alone, as `inverse.reach_margin` gave it before the proof."""
    geo = np.empty(16)
    no_fibre, margin = inverse.fibre_geometry(P, x, y, z, geo)
    if no_fibre:
        return margin >= 0.0
    if not P[9] - 1e-3 <= geo[12] <= P[10] + 1e-3:
        return False
    return inverse.fibre_search(P, x, y, z, geo)[0] >= 0.0


def test_the_cut_of_a_full_abduction_keeps_the_answers_of_the_sagittal_plane(tmp_path):
    """With abduction 180°, the walk reads A = -180° on the shoulder's sagittal plane (the
    humerus' x exactly 0.0), where the coupled limits are those of -180°: some corners of
    the plane count as reached (margin 0.0). The proof past the cut leaves that plane to
    the walk, so these answers stay; elsewhere it decides the cut's points. Every corner of
    the plane at the level-1 spacing of a cohort row with abduction 180° answers as the
    walk alone does (bench.cohort_csv's patient 7, as docs/cohorts.md measured)."""
    import csv

    from awsapp.bench import cohort_csv
    from awsapp.engine.inputs import parse_sheet
    from awsapp.engine.volume import _Problem

    cohort_csv(tmp_path / "in.csv", 71)
    row = list(csv.DictReader(open(tmp_path / "in.csv")))[70]
    keys = ("flexion", "retroflexion", "abduction", "adduction", "external_rotation",
            "internal_rotation")
    inputs = parse_sheet({**{k: float(row[k]) for k in keys},
                          "height_cm": float(row["height_cm"]), "side": row["side"]})
    assert inputs.limits.AM == 180.0
    prob = _Problem(inputs, Settings(), 1)
    P, h = prob.P, prob.h0 / 2
    steps = np.arange(2 * prob.n0 + 1)
    plane = prob.origin[0] + steps * h
    i = int(np.argmin(np.abs(plane + P[11])))
    assert plane[i] == -P[11]  # the lattice holds the shoulder's own plane
    yz = prob.origin[1:] + np.stack(np.meshgrid(steps, steps, indexing="ij"), -1) * h
    pts = np.concatenate([np.full((yz[..., 0].size, 1), plane[i]), yz.reshape(-1, 2)], 1)
    old = np.array([_full_search(P, *p) for p in pts])
    new = np.array([inverse.reach_margin(P, *p) >= 0.0 for p in pts])
    assert np.flatnonzero(old != new).tolist() == []
    assert 0 < old.sum() < len(old)


def _inside_points(P, n, seed):
    """Points of the arm's ball inside the trunk, neck or head, by an independent numpy
    test of the body's shapes (params.py's layout: trunk semi-axes 15, 16, centre y 17,
    top 18, bottom 19; neck radius 20, top 21; head radius 22, centre z 23, centre y 24)."""
    pts = _points(P, 40 * n, seed)
    x, y, z = pts.T
    trunk = ((x / P[15]) ** 2 + ((y - P[17]) / P[16]) ** 2 < 1) & (P[19] < z) & (z < P[18])
    neck = (x ** 2 + (y - P[24]) ** 2 < P[20] ** 2) & (P[18] < z) & (z < P[21])
    head = x ** 2 + (y - P[24]) ** 2 + (z - P[23]) ** 2 < P[22] ** 2
    assert trunk.any() and neck.any() and head.any()
    return pts[trunk | neck | head][:n]


@pytest.mark.parametrize("order", ["RA*RF*RR", "RR*RA*RF"])
def test_a_wrist_inside_the_body_is_unreachable_for_the_full_search_too(order):
    """`inverse.inside_body` answers before the proof and the walk: each of its points is
    one the full search (walk and golden sections) leaves unreached."""
    rom, height, model = CASES["healthy"]
    P = parameter_vector(arm(rom, height=height), Settings(model=model, rotation_order=order))
    geo = np.empty(16)
    inside = _inside_points(P, 400, seed=11)
    assert len(inside) == 400
    for x, y, z in inside:
        assert inverse.inside_body(P, x, y, z) < 0.0
        if not inverse.fibre_geometry(P, x, y, z, geo)[0]:
            assert inverse.fibre_search(P, x, y, z, geo)[0] < 0.0
    outside = _points(P, 2000, seed=12)
    outside = outside[[inverse.inside_body(P, *p) == 0.0 for p in outside]]
    assert len(outside) > 1500  # most of the ball is outside the body


def test_a_wrist_inside_the_body_is_unreachable_for_the_girdles_walk_too():
    """The shoulder complex answers the same way before its bands are walked: every band's
    walk of each inside point stays below zero (girdle_reach's own search, without it)."""
    rom, height, _ = CASES["healthy"]
    settings = Settings(model="shoulder-complex")
    P = parameter_vector(arm(rom, height=height), settings)
    G = GR.girdle_table([(0.5, 0.5)], 30.0)
    bands = np.empty((GR.MAX_BANDS, 2))
    table = GR.shoulder_table(P, G)
    walked = 0
    for x, y, z in _inside_points(P, 150, seed=13):
        assert GR.girdle_margin(P, G, x, y, z) < 0.0
        for h, sign in enumerate((1.0, -1.0)):
            for b in range(GR._bands(P, x, y, z, 0.5, 0.5, sign, bands, table[0, h])):
                walked += 1
                assert GR._band_margin(P, x, y, z, 0.5, 0.5, sign, *bands[b]) < 0.0
    assert walked > 50
