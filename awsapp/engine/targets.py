"""Daily-living targets: can the wrist get where the hand is when eating, combing, washing?

Each target is the wrist position of a published task pose, placed by the model's own
forward kinematics (`forward.pose_angles`, with the girdle where the model puts it for that
pose), so that an arm reaches it by construction when its ranges allow the task's angles.

A pose is four angles: the humerothoracic plane of elevation (0° the frontal plane,
positive forward, 90° the sagittal plane, above 90° across the body, negative behind),
the elevation (the humerus' angle from hanging), the axial rotation and the clinical elbow
flexion. The first three compose as in the ISB's Y-X-Y sequence (Wu et al., J Biomech
2005): Q = Rz(−plane) Ry(elevation) Rz(axial) for the left arm in the engine's frame
(x medial-lateral with the left shoulder at x = −dSG, y anterior, z up), so that Ry(θ)
abducts and Rz(θ) turns the hanging forearm laterally. The axial rotation is external
positive, the sign of the model's φR (the ISB counts internal positive). Q is split into
the model's own angles (φA, φF, φR) in its rotation order, and the model's elbow angle is
φEF = flexion − 90°. The segments are Winter's fractions of H (as in `Segments`), so the
targets scale with H and are mirrored in x for the right arm.

Sources (the tools' addresses in brackets):
- Pearl ML, Harris SL, Lippitt SB, Sidles JA, Harryman DT, Matsen FA. A system for
  describing positions of the humerus relative to the thorax and its use in the
  presentation of several functionally important arm positions. J Shoulder Elbow Surg
  1992;1(2):113-8; its table of the mean plane / angle of elevation of eight subjects as
  reprinted by the University of Washington (orthop.washington.edu, "Humerothoracic
  positions and motion"): eating 87° / 52°, combing hair 54° / 112°, washing axilla
  104° / 52°, reaching perineum −86° / 38°.
- Safaee-Rad R et al. Normal functional range of motion of upper limb joints during
  performance of three feeding activities. Arch Phys Med Rehabil 1990;71(7):505 (abstract,
  opact.sdu.edu.tr): 70°-130° elbow flexion while eating and drinking; the hand at the
  mouth takes the upper end, 130°.
- Morrey BF, Askew LJ, An KN, Chao EY. A biomechanical study of normal functional elbow
  motion. J Bone Joint Surg Am 1981;63(6):872-7 (abstract, mayoclinic.elsevierpure.com):
  "about 140 degrees of flexion needed to reach the occiput".
No source found gives the axial rotation of these tasks, nor the elbow flexion of combing,
washing the axilla and reaching behind, nor the elevation of the hand behind the head, nor
any angle of the shelf and the table: those angles are our own estimates, marked "own" in
TASKS, chosen so that the hand lands on the task's landmark clear of the body (Winter's
anthropometry, the body of `BodySettings`).
"""

from __future__ import annotations

import math

import numpy as np

from .forward import pose_angles
from .inputs import ArmInputs, Rom, Segments
from .inverse import reachable_points
from .settings import Settings
from .translatable import QT_TRANSLATE_NOOP
from .volume import has_girdle, parameter_vector
from .workspace import compute

__all__ = ["TARGETS", "TASKS", "target_points", "reachable_targets"]

TASKS = {
    "mouth": (87.0, 52.0, 30.0, 130.0),
    "top_of_head": (54.0, 112.0, 65.0, 130.0),
    "back_of_head": (0.0, 130.0, 110.0, 140.0),
    "opposite_shoulder": (104.0, 52.0, 30.0, 110.0),
    "small_of_back": (-86.0, 38.0, -145.0, 80.0),
    "shelf": (90.0, 85.0, 90.0, 70.0),
    "table": (70.0, 20.0, 60.0, 70.0),
}
"""Target -> (plane of elevation, elevation, axial rotation, elbow flexion), degrees."""

TARGETS = {
    "mouth": QT_TRANSLATE_NOOP(
        "Targets", "Hand to mouth (eating, drinking): the humerus in the plane 87° forward, "
        "elevated 52° (Pearl et al. 1992, eating), the elbow flexed 130° (Safaee-Rad et al. "
        "1990); axial rotation 30° external (own estimate)."),
    "top_of_head": QT_TRANSLATE_NOOP(
        "Targets", "Hand on the top of the head (combing the hair): the humerus in the plane "
        "54° forward, elevated 112° (Pearl et al. 1992, combing hair); the elbow flexed 130° "
        "and axial rotation 65° external (own estimates)."),
    "back_of_head": QT_TRANSLATE_NOOP(
        "Targets", "Hand behind the head (washing the hair): the elbow flexed 140° (Morrey et "
        "al. 1981, reaching the occiput); the humerus out to the side, elevated 130°, axial "
        "rotation 110° external (own estimates)."),
    "opposite_shoulder": QT_TRANSLATE_NOOP(
        "Targets", "Hand to the opposite armpit (washing, dressing): the humerus in the plane "
        "104° forward, across the body, elevated 52° (Pearl et al. 1992, washing axilla); the "
        "elbow flexed 110° and axial rotation 30° external (own estimates)."),
    "small_of_back": QT_TRANSLATE_NOOP(
        "Targets", "Hand behind the back, at a back pocket (perineal care, dressing): the "
        "humerus in the plane 86° behind, elevated 38° (Pearl et al. 1992, reaching "
        "perineum); the elbow flexed 80° and axial rotation 145° internal (own estimates)."),
    "shelf": QT_TRANSLATE_NOOP(
        "Targets", "Object on a shelf at head height in front: the humerus forward, elevated "
        "85°, the forearm turned up, the elbow flexed 70° (own estimates; no source found)."),
    "table": QT_TRANSLATE_NOOP(
        "Targets", "Object on a table in front: the humerus in the plane 70° forward, "
        "elevated 20°, axial rotation 60° external, the elbow flexed 70° (own estimates; no "
        "source found)."),
}
"""Target name -> what the hand does there and where its angles come from."""


def _rot(axis: int, deg: float) -> np.ndarray:
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    m = np.eye(3)
    m[i, i], m[i, j], m[j, i], m[j, j] = c, -s, s, c
    return m


def humeral_frame(plane: float, elevation: float, axial: float) -> np.ndarray:
    """The humerus' orientation Q (left arm, engine frame) of the humerothoracic angles."""
    return _rot(2, -plane) @ _rot(1, elevation) @ _rot(2, axial)


def model_angles(q: np.ndarray, rotation_order: str) -> tuple[float, float, float]:
    """(φA, φF, φR) of Q in the model's order, the branch with the middle angle in ±90°."""
    if rotation_order == "RA*RF*RR":  # Q = Ry(A) Rx(F) Rz(R)
        f = -math.asin(max(-1.0, min(1.0, q[1, 2])))
        return (math.degrees(math.atan2(q[0, 2], q[2, 2])), math.degrees(f),
                math.degrees(math.atan2(q[1, 0], q[1, 1])))
    a = -math.asin(max(-1.0, min(1.0, q[2, 0])))  # Q = Rz(R) Ry(A) Rx(F)
    return (math.degrees(a), math.degrees(math.atan2(q[2, 1], q[2, 2])),
            math.degrees(math.atan2(q[1, 0], q[0, 0])))


def target_points(height_cm: float, side: str,
                  settings: Settings | None = None) -> dict[str, np.ndarray]:
    """Every target's wrist position (cm, engine frame) for a body of height H on `side`,
    under the model of `settings` (the girdle models move the shoulder with the pose)."""
    if side not in ("left", "right"):
        raise ValueError("side must be left or right")
    settings = settings or Settings()
    body = ArmInputs(height_cm=height_cm, side="left", rom=Rom(0, 0, 0, 0, 0, 0),
                     segments_cm=Segments.from_height(height_cm))
    P = parameter_vector(body, settings)
    flip = np.array([-1.0 if side == "right" else 1.0, 1.0, 1.0])
    out = np.zeros(9)
    points = {}
    for name, (plane, elevation, axial, elbow) in TASKS.items():
        a, f, r = model_angles(humeral_frame(plane, elevation, axial), settings.rotation_order)
        pose_angles(P, a, f, r, elbow - 90.0, 0.5, 0.5, out)
        points[name] = out[6:9] * flip
    return points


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
        points = target_points(inputs.height_cm, inputs.side, settings)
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
    hits = np.zeros(len(pts), dtype=np.uint8)  # the type the volume calls it with: one compile
    reachable_points(parameter_vector(inputs, settings), np.require(pts, np.float64, ['C', 'W']),
                     hits)
    return {n: bool(h) for n, h in zip(names, hits, strict=True)}
