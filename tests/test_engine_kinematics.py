"""Rotation matrices, the reference pose, the coupled limits, and the compiled kernels."""

import numpy as np
import pytest

from awsapp.engine.forward import pose, pose_angles
from awsapp.engine.inverse import reachable_points
from awsapp.engine.limits import (
    elevation_range,
    flexion_range,
    girdle_length_ratio,
    humeral_elevation,
    protraction_range,
    rotation_range,
)
from awsapp.engine.rotations import rot_x, rot_y, rot_z, wrist_position
from awsapp.engine.settings import BodySettings, Settings
from awsapp.engine.volume import parameter_vector
from tests.helpers import arm


def test_rotation_matrices_match_the_paper():
    c, s = np.cos(np.radians(30)), np.sin(np.radians(30))
    assert np.allclose(rot_x(30), [[1, 0, 0], [0, c, -s], [0, s, c]])
    assert np.allclose(rot_y(30), [[c, 0, s], [0, 1, 0], [-s, 0, c]])
    assert np.allclose(rot_z(30), [[c, -s, 0], [s, c, 0], [0, 0, 1]])
    for m in (rot_x(37), rot_y(-81), rot_z(123)):
        assert np.allclose(m @ m.T, np.eye(3)) and np.isclose(np.linalg.det(m), 1)


def test_positive_angles_move_the_left_arm_anatomically():
    # flexion lifts the humerus forward, abduction sideways (-x for the left arm),
    # external rotation turns the forearm outwards, elbow flexion lifts the forearm
    base = wrist_position(0, 0, 0, 0, 20, 30, 25, "RA*RF*RR")
    assert np.allclose(base, [-20, 25, -30])  # rSG + rH + rF
    assert wrist_position(90, 0, 0, -90, 20, 30, 25, "RA*RF*RR")[0] < -20 - 50
    assert wrist_position(0, 90, 0, -90, 20, 30, 25, "RA*RF*RR")[1] == pytest.approx(55)
    assert wrist_position(0, 0, 45, 0, 20, 30, 25, "RA*RF*RR")[0] < -20
    assert wrist_position(0, 0, 0, 60, 20, 30, 25, "RA*RF*RR")[2] > -30


@pytest.mark.parametrize("order", ["RR*RA*RF", "RA*RF*RR"])
def test_kernel_matches_numpy_reference(order):
    inputs = arm("W_R0")
    P = parameter_vector(inputs, Settings(rotation_order=order))
    seg = inputs.segments
    rng = np.random.default_rng(7)
    out = np.zeros(9)
    for a, f, r, e in rng.uniform(-150, 150, (50, 4)):
        pose_angles(P, a, f, r, e, 0.0, 0.0, out)
        ref = wrist_position(a, f, r, e, seg.shoulder_girdle, seg.upper_arm, seg.forearm, order)
        assert np.allclose(out[6:], ref)
        assert np.isclose(np.linalg.norm(out[3:6] - out[:3]), seg.upper_arm)


def test_reference_pose_in_the_kernel():
    inputs = arm("W_R0")
    out = np.zeros(9)
    pose_angles(parameter_vector(inputs, Settings()), 0, 0, 0, 0, 0, 0, out)
    seg = inputs.segments
    assert np.allclose(out[6:], [-seg.shoulder_girdle, seg.forearm, -seg.upper_arm])


def test_coupled_limits_at_chosen_angles():
    lim = arm("W_R0").limits  # F -60..170, A -10..170, R -60..90
    assert flexion_range(lim.Fm, lim.FM, 30) == pytest.approx((-50, 165))
    lo, hi = rotation_range(lim.Rm, lim.RM, 90, 45)
    assert lo == pytest.approx(-60 + 70 - 5 + 10)
    assert hi == pytest.approx(90 + 40 - 25 + 25)
    assert humeral_elevation(0.0, 0.0) == 0  # hanging
    assert humeral_elevation(90.0, 0.0) == pytest.approx(90)  # horizontal, sideways
    assert humeral_elevation(0.0, 120.0) == pytest.approx(120)  # flexed over the head
    assert humeral_elevation(0.0, -30.0) == pytest.approx(-30)  # 30° of retroflexion
    assert humeral_elevation(60.0, -60.0) == pytest.approx(-75.5225, abs=1e-4)
    assert girdle_length_ratio(0) == 1
    assert elevation_range(0) == (-14, 30) and protraction_range(0) == (-26, 30)
    assert girdle_length_ratio(100) == pytest.approx(-0.16 + 0.03 + 1)


def test_shoulder_complex_moves_the_shoulder_within_its_range():
    inputs = arm("W_R0")
    P = parameter_vector(inputs, Settings(model="shoulder-complex"))
    out = np.zeros(9)
    pose_angles(P, 90, 0, 0, 0, 1.0, 0.5, out)  # full girdle elevation at 90° abduction
    phi = 90
    de = elevation_range(phi)[1]
    rp = sum(protraction_range(phi)) / 2
    d = inputs.segments.shoulder_girdle * girdle_length_ratio(phi)
    expected = rot_y(de) @ rot_z(-rp) @ np.array([-d, 0, 0])  # protraction forward
    assert np.allclose(out[:3], expected)
    assert out[2] > 0  # elevated


def test_body_collision_blocks_arm_through_trunk():
    inputs = arm("W_R0")
    P = parameter_vector(inputs, Settings())
    out = np.zeros(9)
    # adduct the straight arm across the chest at shoulder height: through the trunk
    assert pose_angles(P, -90, 0, 0, -90, 0, 0, out) == 2
    # hanging by the side is clear of the body
    assert pose_angles(P, 0, 0, 0, -90, 0, 0, out) == 0
    P_off = parameter_vector(inputs, Settings(body=BodySettings(enabled=False)))
    assert pose_angles(P_off, -90, 0, 0, -90, 0, 0, out) == 0


@pytest.mark.parametrize("order", ["RR*RA*RF", "RA*RF*RR"])
def test_inverse_test_accepts_every_forward_pose(order):
    inputs = arm("W_L1")
    P = parameter_vector(inputs, Settings(rotation_order=order))
    rng = np.random.default_rng(3)
    out, u, pts = np.zeros(9), np.zeros(6), []
    while len(pts) < 3000:
        u[:4] = rng.random(4)
        if pose(P, u, out) == 0:
            pts.append(out[6:].copy())
    res = np.zeros(len(pts), dtype=np.uint8)
    reachable_points(P, np.array(pts), res)
    assert res.all()


def test_inverse_test_rejects_points_out_of_reach_and_inside_body():
    inputs = arm("W_R0")
    P = parameter_vector(inputs, Settings())
    seg = inputs.segments
    far = np.array([[-seg.shoulder_girdle, 0, -(seg.reach + 1)], [0.0, 0.0, -20.0]])
    res = np.ones(2, dtype=np.uint8)
    reachable_points(P, far, res)  # beyond reach; in the middle of the trunk
    assert not res.any()
