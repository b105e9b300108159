"""Body and shoulder-complex meshes agree with the engine's model."""

import math

import numpy as np
import pytest

from awsapp.engine.forward import pose
from awsapp.engine.settings import Settings
from awsapp.engine.volume import parameter_vector
from awsapp.envelope.body import (
    body_meshes,
    joint_positions,
    pose_u,
    segment_lengths,
    shoulder_complex_mesh,
)
from awsapp.envelope.mesh import defects
from awsapp.records.demo import demo_patient

H = 180.0


def rot(axis, deg):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return {"x": np.array([[1, 0, 0], [0, c, -s], [0, s, c]]),
            "y": np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
            "z": np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])}[axis]


@pytest.fixture
def left():
    p = demo_patient()
    return p.visit_inputs(p.visits[2])


def test_body_parts_have_the_engine_sizes():
    body = Settings().body
    parts = body_meshes(H, body)
    trunk = np.array(parts["trunk"].bounds).reshape(3, 2)
    assert trunk[0] == pytest.approx([-body.trunk_width * H / 2, body.trunk_width * H / 2])
    assert trunk[1] == pytest.approx([-body.trunk_depth * H / 2, body.trunk_depth * H / 2],
                                     abs=1e-4)
    assert trunk[2] == pytest.approx([body.trunk_bottom * H, body.trunk_top * H], abs=1e-4)
    head = np.array(parts["head"].bounds).reshape(3, 2)
    assert head[2].mean() == pytest.approx(body.head_center_z * H, abs=0.05)
    assert head[2, 1] - head[2, 0] == pytest.approx(2 * body.head_radius * H, rel=1e-3)
    neck = np.array(parts["neck"].bounds).reshape(3, 2)
    assert neck[2, 1] == pytest.approx(body.neck_top * H, abs=1e-4)
    for mesh in parts.values():
        assert defects(mesh) == {"boundary_edges": 0, "non_manifold_edges": 0}
    # the trunk sits between the shoulders (dSG = 0.129 H from the midline)
    assert trunk[0, 1] < 0.129 * H


def test_reference_pose_is_arm_down_forearm_forward(left):
    joints, status = joint_positions(left, Settings(), pose_u(left, Settings()))
    seg = left.segments
    assert status == 0
    assert joints[1] == pytest.approx([-seg.shoulder_girdle, 0, 0])
    assert joints[2] == pytest.approx([-seg.shoulder_girdle, 0, -seg.upper_arm])
    assert joints[3] == pytest.approx([-seg.shoulder_girdle, seg.forearm, -seg.upper_arm])


@pytest.mark.parametrize("order", ["RA*RF*RR", "RR*RA*RF"])
@pytest.mark.parametrize("angles", [{"A": 60, "F": 30, "R": 10, "EF": 20},
                                    {"A": -5, "F": -30, "R": -20, "EF": -40}])
def test_engine_pose_matches_the_papers_rotation_matrices(left, order, angles):
    """rW = rSG + R (rH + REF rF), R = RA RF RR (2007) or RR RA RF (2004), left arm."""
    settings = Settings(rotation_order=order)
    u = pose_u(left, settings, angles)
    lim = left.limits
    a = lim.Am + u[0] * (lim.AM - lim.Am)
    f_lo, f_hi = lim.Fm + a / 3, lim.FM - a / 6
    f = f_lo + u[1] * (f_hi - f_lo)
    r_lo = lim.Rm + 7 * a / 9 - f / 9 + 2 * a * f / 810
    r_hi = lim.RM + 4 * a / 9 - 5 * f / 9 + 5 * a * f / 810
    r = r_lo + u[2] * (r_hi - r_lo)
    e = lim.EFm + u[3] * (lim.EFM - lim.EFm)
    seg = left.segments
    R = (rot("y", a) @ rot("x", f) @ rot("z", r) if order == "RA*RF*RR"
         else rot("z", r) @ rot("y", a) @ rot("x", f))
    r_sg = np.array([-seg.shoulder_girdle, 0, 0])
    r_h = np.array([0, 0, -seg.upper_arm])
    r_f = rot("x", e) @ np.array([0, seg.forearm, 0])
    joints, _ = joint_positions(left, settings, u)
    assert joints[2] == pytest.approx(r_sg + R @ r_h, abs=1e-9)
    assert joints[3] == pytest.approx(r_sg + R @ (r_h + r_f), abs=1e-9)
    out = np.zeros(9)
    pose(parameter_vector(left, settings), np.append(u, [0.5, 0.5]), out)
    assert joints[1:].ravel() == pytest.approx(out)


def test_angles_are_clamped_into_the_range(left):
    u = pose_u(left, Settings(), {"A": 500, "F": -500, "EF": 1000})
    assert u[0] == 1.0 and u[1] == 0.0 and u[3] == 1.0


def test_right_arm_is_mirrored():
    p = demo_patient()
    right = p.healthy_inputs()
    joints, _ = joint_positions(right, Settings(), pose_u(right, Settings(), {"A": 45}))
    assert joints[1][0] == pytest.approx(right.segments.shoulder_girdle)
    assert joints[2][0] > joints[1][0]  # abduction moves the elbow outwards, to +x


def test_shoulder_complex_mesh_follows_the_girdle(left):
    settings = Settings(model="shoulder-complex")
    mesh = shoulder_complex_mesh(left, settings, {"A": 90, "de": 30})
    joints = mesh.field_data["joints_cm"]
    assert int(mesh.field_data["status"][0]) == 0
    assert joints[1][2] > 5  # the girdle is elevated: the shoulder moves up
    lengths = segment_lengths(joints)
    assert lengths[1:] == pytest.approx([left.segments.upper_arm, left.segments.forearm])
    b = np.array(mesh.bounds).reshape(3, 2)
    assert b[0, 0] < joints[:, 0].min() and b[0, 1] > joints[:, 0].max()
