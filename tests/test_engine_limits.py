"""The engine's limits and girdle against the papers' formulas, typed in here from the text.

Each formula has one home (awsapp.engine.limits); these tests check that home, and the
compiled kernels that use it (pose, the inverse test's slack, the sweep), at many random
angles against an independent transcription of 2007 eqs. A.2-A.7.
"""

import math

import numpy as np
import pytest

from awsapp.engine import inverse, limits
from awsapp.engine.forward import arm_vectors, pose, pose_angles
from awsapp.engine.grid import CANDIDATE
from awsapp.engine.params import P_DH
from awsapp.engine.rotations import rot_y, rot_z, shoulder_rotation
from awsapp.engine.settings import Settings
from awsapp.engine.sweep import sweep_points
from awsapp.engine.volume import parameter_vector
from tests.helpers import arm

RNG = np.random.default_rng(2007)


def paper_flexion(lim, a):  # A.2
    return lim.Fm + a / 3, lim.FM - a / 6


def paper_rotation(lim, a, f):  # A.3
    return (lim.Rm + 7 * a / 9 - f / 9 + 2 * a * f / 810,
            lim.RM + 4 * a / 9 - 5 * f / 9 + 5 * a * f / 810)


def paper_girdle(phi):  # A.5, A.6, A.7
    return (-1.6e-5 * phi ** 2 + 3e-4 * phi + 1,
            (0.0021 * phi ** 2 - 0.04 * phi - 14, 0.0013 * phi ** 2 - 0.03 * phi + 30),
            (-0.0012 * phi ** 2 + 0.15 * phi - 26, -0.0022 * phi ** 2 + 0.15 * phi + 30))


@pytest.mark.parametrize("compiled", [True, False])
def test_formulas_match_the_paper_at_random_angles(compiled):
    """The numba functions, and the same source run as plain Python."""
    lim = arm("W_R0").limits
    get = (lambda fn: fn) if compiled else (lambda fn: fn.py_func)
    for a, f, phi in zip(RNG.uniform(-30, 180, 500), RNG.uniform(-90, 180, 500),
                         RNG.uniform(-180, 180, 500), strict=True):
        assert get(limits.flexion_range)(lim.Fm, lim.FM, a) == pytest.approx(
            paper_flexion(lim, a))
        assert get(limits.rotation_range)(lim.Rm, lim.RM, a, f) == pytest.approx(
            paper_rotation(lim, a, f))
        ratio, de, rp = paper_girdle(phi)
        assert get(limits.girdle_length_ratio)(phi) == pytest.approx(ratio)
        assert get(limits.elevation_range)(phi) == pytest.approx(de)
        assert get(limits.protraction_range)(phi) == pytest.approx(rp)


def test_formulas_take_numpy_arrays():
    """numpy callers use the same definitions, element by element."""
    phi = np.linspace(-180, 180, 37)
    lo, hi = limits.elevation_range(phi)
    assert np.allclose(lo, [paper_girdle(p)[1][0] for p in phi])
    assert np.allclose(hi, [paper_girdle(p)[1][1] for p in phi])


@pytest.mark.parametrize("order", ["RR*RA*RF", "RA*RF*RR"])
def test_humeral_elevation_is_eq_a4(order):
    """Eq. A.4: φ = arccos(cos φA cos φF), negative when φF < 0; |φ| is the humerus' angle
    from hanging in both orders (arccos(−u_z)), and in the 2007 order RA RF RR the sign is
    also where the humerus points (u_y < 0)."""
    P = parameter_vector(arm("W_R0"), Settings(model="shoulder-complex", rotation_order=order))
    for a, f, r in RNG.uniform(-170, 170, (300, 3)):
        u = shoulder_rotation(a, f, r, order) @ [0, 0, -1]
        phi = limits.humeral_elevation(a, f)
        assert abs(phi) == pytest.approx(
            math.degrees(math.acos(math.cos(math.radians(a)) * math.cos(math.radians(f)))),
            abs=1e-7)
        assert abs(phi) == pytest.approx(math.degrees(math.acos(-u[2])), abs=1e-6)
        assert (phi < 0) == (f < 0)
        if order == "RA*RF*RR":
            assert (phi < 0) == (u[1] < 0) or abs(u[1]) < 1e-9
        hx, hy, hz, _, _, _ = arm_vectors(P, a, f, r, 0.0)
        assert np.allclose(np.array([hx, hy, hz]) / P[P_DH], u)


@pytest.mark.parametrize("model", ["shoulder-complex", "constant-girdle"])
def test_girdle_places_the_shoulder_as_eq_2_1(model):
    """Rde Rrp T rSG with the ranges of A.5-A.7 (constant girdle: those at φ = 0)."""
    inputs = arm("W_R0")
    P = parameter_vector(inputs, Settings(model=model))
    d0 = inputs.segments.shoulder_girdle
    out = np.zeros(9)
    for a, f, r, ude, urp in np.column_stack([RNG.uniform(-10, 170, (200, 3)),
                                              RNG.random((200, 2))]):
        phi = limits.humeral_elevation(a, f)
        ratio, de, rp = paper_girdle(phi if model == "shoulder-complex" else 0.0)
        ratio = ratio if model == "shoulder-complex" else 1.0
        de_angle = de[0] + ude * (de[1] - de[0])
        rp_angle = rp[0] + urp * (rp[1] - rp[0])
        expected = rot_y(de_angle) @ rot_z(-rp_angle) @ [-d0 * ratio, 0, 0]
        pose_angles(P, a, f, r, 0.0, ude, urp, out)
        assert np.allclose(out[:3], expected)


@pytest.mark.parametrize("model", ["simplified", "no-girdle"])
def test_pose_maps_its_unit_cube_onto_the_paper_limits(model):
    """u = 0 and 1 put the flexion and the rotation at the ends of their ranges."""
    inputs = arm("W_L2")
    lim = inputs.limits
    P = parameter_vector(inputs, Settings(model=model))
    coupled = model == "simplified"
    out, ref = np.zeros(9), np.zeros(9)
    for ua, uf, ur, ue in RNG.random((300, 4)):
        a = lim.Am + ua * (lim.AM - lim.Am)
        f_lo, f_hi = paper_flexion(lim, a) if coupled else (lim.Fm, lim.FM)
        f = f_lo + uf * (f_hi - f_lo)
        r_lo, r_hi = paper_rotation(lim, a, f) if coupled else (lim.Rm, lim.RM)
        if r_hi < r_lo:
            assert pose(P, np.array([ua, uf, ur, ue, 0.5, 0.5]), out) == 1
            continue
        e = lim.EFm + ue * (lim.EFM - lim.EFm)
        for u_r, r in ((0.0, r_lo), (1.0, r_hi), (ur, r_lo + ur * (r_hi - r_lo))):
            pose(P, np.array([ua, uf, u_r, ue, 0.5, 0.5]), out)
            pose_angles(P, a, f, r, e, 0.5, 0.5, ref)
            assert np.allclose(out, ref)


@pytest.mark.parametrize("model", ["simplified", "no-girdle"])
def test_inverse_slack_is_the_distance_to_the_paper_limits(model):
    inputs = arm("W_L3")
    lim = inputs.limits
    P = parameter_vector(inputs, Settings(model=model))
    coupled = model == "simplified"
    for a, f, r, e in np.column_stack([RNG.uniform(-20, 100, (400, 3)),
                                       RNG.uniform(-90, 60, 400)]):
        f_lo, f_hi = paper_flexion(lim, a) if coupled else (lim.Fm, lim.FM)
        r_lo, r_hi = paper_rotation(lim, a, f) if coupled else (lim.Rm, lim.RM)
        expected = min(a - lim.Am, lim.AM - a, f - f_lo, f_hi - f, r - r_lo, r_hi - r,
                       e - lim.EFm, lim.EFM - e)
        assert inverse._angle_slack(P, a, f, r, e) == pytest.approx(expected)


def test_sweep_visits_the_paper_grid_of_angles():
    """The sweep's pose count is what the coupled limits give at 5°, endpoints included."""
    inputs = arm("W_L1")
    lim = inputs.limits
    P = parameter_vector(inputs, Settings())
    step = 5.0
    n_a = math.ceil((lim.AM - lim.Am) / step - 1e-9)
    n_e = math.ceil((lim.EFM - lim.EFm) / step - 1e-9)
    expected = 0
    for i in range(n_a + 1):
        a = lim.Am + (lim.AM - lim.Am) * i / n_a
        f_lo, f_hi = paper_flexion(lim, a)
        if f_hi < f_lo:
            continue
        n_f = max(1, math.ceil((f_hi - f_lo) / step - 1e-9))
        for j in range(n_f + 1):
            r_lo, r_hi = paper_rotation(lim, a, f_lo + (f_hi - f_lo) * j / n_f)
            if r_hi >= r_lo:
                expected += (max(1, math.ceil((r_hi - r_lo) / step - 1e-9)) + 1) * (n_e + 1)
    grid = np.full((4, 4, 4), CANDIDATE, dtype=np.uint8)
    _, visited = sweep_points(P, 0, n_a + 1, n_a, step, np.full((1, 2), 0.5),
                              np.zeros(3), 1.0, grid, np.empty((0, 3)), 1)
    assert visited == expected
