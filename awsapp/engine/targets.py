"""Daily-living targets: can the wrist get where the hand must be to eat, comb, dress, reach?

Each target is the position the model's wrist point must reach for the hand to do the task,
in the engine's frame (cm; origin between the shoulders at glenohumeral height 0.818 H,
x medial-lateral with the involved left shoulder at x = -dSG, y anterior, z up), scaled by
the body height H like the body model of `BodySettings` that the arm must not pass through.
The hand extends beyond the wrist, so every target is moved from the point the hand touches
to where the wrist then is: one hand length (0.108 H, Winter 1990) from the fingertips, or
half a hand length from the palm's centre, and always at least WRIST_CLEARANCE outside the
body so that the wrist itself is not inside the trunk or head.

Sources: Winter (1990), Biomechanics and Motor Control of Human Movement, Fig. 3.1 segment
fractions of H: top of head 1.0, eye 0.936, chin 0.870, shoulder 0.818, elbow 0.630,
hip joint 0.530, hand length 0.108, shoulder width 0.259 (dSG = 0.129 H). The body sizes
(head radius 0.065 H, trunk 0.174 H x 0.089 H) are the papers', as in BodySettings. Where
a position is not an anthropometric landmark (mouth height, how far in front a shelf or a
table is, where the hand lies on the head or back) it is our own estimate, stated as such
in TARGETS. Targets are defined for the left arm and mirrored in x for the right; measured
segment lengths do not move them (the body around them is scaled by H as well).
"""

from __future__ import annotations

import math

import numpy as np

from .inputs import ArmInputs
from .inverse import reachable_points
from .settings import BodySettings, Settings
from .translatable import QT_TRANSLATE_NOOP
from .volume import has_girdle, parameter_vector
from .workspace import compute

__all__ = ["TARGETS", "target_points", "reachable_targets", "HAND", "WRIST_CLEARANCE"]

SHOULDER = 0.818  # glenohumeral height / H (Winter); the frame's z = 0
HAND = 0.108  # hand length, wrist to fingertip / H (Winter)
HALF_SHOULDER = 0.129  # dSG / H: half the shoulder width 0.259 H (Winter)
WRIST_CLEARANCE = 0.015  # wrist half-thickness / H (about 2.7 cm at 180 cm; own estimate)
_BODY = BodySettings()

TARGETS = {
    "mouth": QT_TRANSLATE_NOOP(
        "Targets", "Hand to mouth (eating, drinking). Mouth at 0.895 H on the front of the head "
        "sphere (own estimate between the chin 0.870 H and the eye 0.936 H, Winter); the fingers "
        "at the mouth put the wrist one hand length (0.108 H, Winter) in front of and below it, "
        "at 45° (own estimate)."),
    "top_of_head": QT_TRANSLATE_NOOP(
        "Targets", "Hand on the top of the head (combing, a hat). Crown at 1.0 H (Winter); the "
        "palm's centre on the crown puts the wrist half a hand length (0.054 H) down the arm's "
        "side of the head, just outside it (own estimate of the hand's placement)."),
    "back_of_head": QT_TRANSLATE_NOOP(
        "Targets", "Hand behind the head (washing and combing the hair). Back of the head at the "
        "head centre's height 0.935 H (top of the head 1.0 H, Winter, less the papers' head "
        "radius 0.065 H); the palm's centre there puts the wrist half a hand length towards the "
        "arm's side, just outside the head (own estimate of the hand's placement)."),
    "opposite_shoulder": QT_TRANSLATE_NOOP(
        "Targets", "Hand on the other shoulder (washing the armpit, dressing). Fingertips at the "
        "opposite glenohumeral point (0.129 H across, 0.818 H, Winter), the wrist one hand length "
        "away in front of the chest, just outside the trunk (own estimate of the hand's path)."),
    "small_of_back": QT_TRANSLATE_NOOP(
        "Targets", "Hand on the small of the back, where a back pocket or a shirt is tucked in. "
        "Lumbar level 0.600 H (own estimate, between the elbow 0.630 H and the hip joint 0.530 H, "
        "Winter); the palm's centre on the spine puts the wrist half a hand length towards the "
        "arm's side, just behind the trunk."),
    "shelf": QT_TRANSLATE_NOOP(
        "Targets", "Object on a shelf at head height in front. Wrist at eye height 0.936 H "
        "(Winter), 0.25 H in front of the involved shoulder (about 45 cm at 180 cm; own estimate "
        "of a shelf within reach)."),
    "table": QT_TRANSLATE_NOOP(
        "Targets", "Object on a table at elbow height in front. Wrist just above the table, at "
        "the elbow height 0.630 H (Winter) plus the clearance, 0.20 H in front of the involved "
        "shoulder (about 36 cm at 180 cm; own estimate)."),
}

"""Target name -> what the hand does there and where the position comes from."""


def _on_head(direction) -> np.ndarray:
    """A wrist just outside the head sphere of BodySettings, seen from its centre."""
    d = np.asarray(direction, dtype=float)
    centre = np.array([0.0, _BODY.head_center_y, _BODY.head_center_z])
    return centre + (_BODY.head_radius + WRIST_CLEARANCE) * d / np.linalg.norm(d)


def _left_points_per_h() -> dict[str, np.ndarray]:
    """Targets for the left arm, in units of H."""
    half_hand = HAND / 2
    # the palm's centre half a hand from the crown / back of the head: an arc on the sphere
    tilt = half_hand / _BODY.head_radius
    mouth_z = 0.895 - SHOULDER
    dz = mouth_z - _BODY.head_center_z
    mouth = np.array([0.0, _BODY.head_center_y + math.sqrt(_BODY.head_radius ** 2 - dz ** 2),
                      mouth_z])
    down_front = np.array([0.0, 1.0, -1.0]) / math.sqrt(2.0)
    trunk_front = _BODY.trunk_center_y + _BODY.trunk_depth / 2 + WRIST_CLEARANCE
    # fingertips at the opposite shoulder, wrist in front of the chest one hand length away
    across = math.sqrt(HAND ** 2 - trunk_front ** 2)
    return {
        "mouth": mouth + HAND * down_front,
        "top_of_head": _on_head([-math.sin(tilt), 0.0, math.cos(tilt)]),
        "back_of_head": _on_head([-math.sin(tilt), -math.cos(tilt), 0.0]),
        "opposite_shoulder": np.array([HALF_SHOULDER - across, trunk_front, 0.0]),
        "small_of_back": np.array([-half_hand, _BODY.trunk_center_y - _BODY.trunk_depth / 2
                                   - WRIST_CLEARANCE, 0.600 - SHOULDER]),
        "shelf": np.array([-HALF_SHOULDER, 0.25, 0.936 - SHOULDER]),
        "table": np.array([-HALF_SHOULDER, 0.20, 0.630 - SHOULDER + WRIST_CLEARANCE]),
    }


def target_points(height_cm: float, side: str) -> dict[str, np.ndarray]:
    """Every target's wrist position (cm, engine frame) for a body of height H on `side`."""
    if side not in ("left", "right"):
        raise ValueError("side must be left or right")
    flip = np.array([-1.0 if side == "right" else 1.0, 1.0, 1.0])
    return {name: p * height_cm * flip for name, p in _left_points_per_h().items()}


def reachable_targets(inputs: ArmInputs, settings: Settings | None = None,
                      points: dict[str, np.ndarray] | None = None,
                      compute_fn=compute) -> dict[str, bool]:
    """Which targets this arm's wrist can reach, within its coupled limits and clear of the body.

    `points` (cm, on the arm's own side) defaults to `target_points` for the arm. Models
    without a girdle use the engine's exact inverse-kinematics test (the same one that
    measures the volume) on the left arm, mirroring a right arm's points. The girdle models
    add two angles that the exact test does not handle: for them the workspace is computed
    (`compute_fn`, the engine's cached `compute` by default) and a point counts as reached
    when its cell holds at least half workspace.
    """
    settings = settings or Settings()
    if points is None:
        points = target_points(inputs.height_cm, inputs.side)
    names = list(points)
    pts = np.array([points[n] for n in names], dtype=np.float64).reshape(-1, 3)
    if has_girdle(settings):
        occ = compute_fn(inputs, settings).occupancy
        idx = np.floor((pts - occ.origin) / occ.cell_cm).astype(int)
        inside = np.all((idx >= 0) & (idx < np.array(occ.fraction.shape)), axis=1)
        frac = np.zeros(len(pts))
        frac[inside] = occ.fraction[tuple(idx[inside].T)]
        return {n: bool(f >= 0.5) for n, f in zip(names, frac, strict=True)}
    if inputs.side == "right":
        pts = pts * np.array([-1.0, 1.0, 1.0])
    hits = np.zeros(len(pts), dtype=np.int64)
    reachable_points(parameter_vector(inputs, settings), np.ascontiguousarray(pts), hits)
    return {n: bool(h) for n, h in zip(names, hits, strict=True)}
