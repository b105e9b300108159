"""The body and the shoulder complex as meshes, exactly as the engine models them.

The body (trunk elliptic cylinder, neck cylinder, head sphere) comes from BodySettings in
fractions of the height, like the engine's collision test (awsapp.engine.collision). The
shoulder complex is drawn with the engine's own kinematics (forward.pose), so a drawn pose is
one the engine evaluates: sternum -> shoulder (girdle), shoulder -> elbow (humerus),
elbow -> wrist (forearm).
"""

from __future__ import annotations

import math

import numpy as np
import pyvista as pv

from awsapp.engine.forward import pose
from awsapp.engine.inputs import ArmInputs
from awsapp.engine.limits import flexion_limits, girdle_ranges, humeral_elevation, rotation_limits
from awsapp.engine.settings import BodySettings, Settings
from awsapp.engine.volume import parameter_vector

REFERENCE_POSE = {"A": 0.0, "F": 0.0, "R": 0.0, "EF": 0.0, "de": None, "rp": None}
"""The papers' reference pose: arm down, forearm forward; girdle in the middle of its range."""


def body_meshes(height_cm: float, body: BodySettings) -> dict[str, pv.PolyData]:
    """Trunk, neck and head (cm, sternum frame) as closed surfaces."""
    H = float(height_cm)
    trunk_h = (body.trunk_top - body.trunk_bottom) * H
    trunk = pv.Cylinder(center=(0, 0, 0), direction=(0, 0, 1), radius=1.0, height=trunk_h,
                        resolution=72, capping=True)
    trunk = trunk.scale((body.trunk_width * H / 2, body.trunk_depth * H / 2, 1.0))
    trunk = trunk.translate((0, body.trunk_center_y * H,
                             (body.trunk_top + body.trunk_bottom) * H / 2))
    neck_h = (body.neck_top - body.trunk_top) * H
    neck = pv.Cylinder(center=(0, body.head_center_y * H, body.trunk_top * H + neck_h / 2),
                       direction=(0, 0, 1), radius=body.neck_radius * H, height=neck_h,
                       resolution=48, capping=True)
    head = pv.Sphere(radius=body.head_radius * H,
                     center=(0, body.head_center_y * H, body.head_center_z * H),
                     theta_resolution=48, phi_resolution=32)
    parts = {"trunk": trunk, "neck": neck, "head": head}
    for mesh in parts.values():
        mesh.clear_data()  # the cylinders' normals were not scaled with them
    return {k: m.triangulate().clean() for k, m in parts.items()}


def pose_u(inputs: ArmInputs, settings: Settings, angles: dict | None = None) -> np.ndarray:
    """The engine's u-vector (A, F, R, E, de, rp in [0, 1]) for model angles in degrees.

    Keys: A (abduction), F (flexion), R (rotation), EF (elbow, 0 at 90° flexion), de, rp
    (girdle elevation and protraction; None = middle of the range). Missing keys take the
    reference pose. Each angle is clamped into the patient's coupled range at that pose,
    so the drawn pose is always one the arm can take.
    """
    ang = {**REFERENCE_POSE, **(angles or {})}
    lim = inputs.limits
    P = parameter_vector(inputs, settings)
    a = _clamp(ang["A"], lim.Am, lim.AM)
    f_lo, f_hi = flexion_limits(P, a)
    f = _clamp(ang["F"], f_lo, f_hi)
    r_lo, r_hi = rotation_limits(P, a, f)
    r = _clamp(ang["R"], r_lo, r_hi)
    de_lo, de_hi, rp_lo, rp_hi, _ = girdle_ranges(P, humeral_elevation(a, f))
    u = [_unit(a, lim.Am, lim.AM), _unit(f, f_lo, f_hi), _unit(r, r_lo, r_hi),
         _unit(ang["EF"], lim.EFm, lim.EFM),
         0.5 if ang["de"] is None else _unit(ang["de"], de_lo, de_hi),
         0.5 if ang["rp"] is None else _unit(ang["rp"], rp_lo, rp_hi)]
    return np.array(u, dtype=np.float64)


def _clamp(v: float, lo: float, hi: float) -> float:
    return min(max(float(v), lo), hi) if hi >= lo else (lo + hi) / 2


def _unit(v: float, lo: float, hi: float) -> float:
    return min(max((float(v) - lo) / (hi - lo), 0.0), 1.0) if hi > lo else 0.5


def joint_positions(inputs: ArmInputs, settings: Settings, u) -> tuple[np.ndarray, int]:
    """Sternum, shoulder, elbow and wrist (4 x 3, cm) on the arm's side, and the engine's
    pose status (0 valid, 1 empty coupled range, 2 through the body)."""
    out = np.zeros(9)
    uu = np.zeros(6)
    uu[:len(u)] = u
    if len(u) < 6:
        uu[len(u):] = 0.5
    status = int(pose(parameter_vector(inputs, settings), uu, out))
    joints = np.vstack([np.zeros(3), out.reshape(3, 3)])
    if inputs.side == "right":
        joints[:, 0] *= -1
    return joints, status


def shoulder_complex_mesh(inputs: ArmInputs, settings: Settings,
                          angles: dict | None = None) -> pv.PolyData:
    """Girdle, humerus and forearm as tubes with spheres at the joints, in one pose.

    `angles` as for pose_u (degrees). Field data: joints_cm (4 x 3), status (engine pose
    status: 0 valid, 2 the pose passes through the body).
    """
    joints, status = joint_positions(inputs, settings, pose_u(inputs, settings, angles))
    radius = 0.012 * inputs.height_cm
    parts = []
    for p0, p1 in zip(joints[:-1], joints[1:], strict=True):
        if np.linalg.norm(p1 - p0) > 1e-9:
            parts.append(pv.Tube(pointa=p0, pointb=p1, radius=radius, n_sides=24,
                                 capping=True).triangulate())
    for i, p in enumerate(joints):
        parts.append(pv.Sphere(radius=radius * (1.6 if i else 1.3), center=p,
                               theta_resolution=24, phi_resolution=16))
    mesh = pv.merge(parts)
    mesh.field_data["joints_cm"] = joints
    mesh.field_data["status"] = [status]
    return mesh


def segment_lengths(joints: np.ndarray) -> np.ndarray:
    """Lengths of girdle, humerus and forearm drawn between the joints (cm)."""
    return np.array([math.dist(joints[i], joints[i + 1]) for i in range(3)])
