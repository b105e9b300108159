"""Place measured wrist positions in the engine's frame.

The engine's frame (README, How the model works > Frame): origin between the shoulders at
glenohumeral height, x medial-lateral (+x towards the body's right), y anterior, z up; the
glenohumeral centre of the left arm at (-dSG, 0, 0), of the right at (+dSG, 0, 0).

The wrist is one marker or the mid-point of two (the two styloid processes give the
papers' wrist point W). The shoulder is a marker (per frame, so trunk sway drops out) or a
fixed position in the file's coordinates (cm). The file's axes are turned into the engine's
by its convention (AXES): TRC and C3D files whose up axis is +Y follow OpenSim's ground
frame (X anterior, Y up, Z to the right); other C3D files and CSV files are taken as x to
the right, y anterior, z up. Without a shoulder the points are taken as already in the
engine's frame.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .readers import POINT, MeasuredFileError, Recording, read_recording

AXES = {
    "engine": np.eye(3),
    # engine x = file Z (right), y = file X (anterior), z = file Y (up)
    "opensim": np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]),
}

UNITS_CHECK_REACH = 2.0
"""Points whose median distance from the shoulder exceeds this many arm reaches are refused
as wrongly scaled (a file in m read as mm lies 1000 times too close, one in mm read as cm
ten times too far: both fail one side of this test or the other)."""


@dataclass
class MeasuredReach:
    """Measured wrist points in the engine's frame (cm, on the patient's side)."""

    points: np.ndarray  # (n, 3)
    planes: np.ndarray | None  # (n,) plane names of planar traces, else None
    frames: int  # frames in the file
    source: str  # the file's format


def parse_markers(text: str | None) -> tuple[str, ...] | None:
    """'RSTY,USTY' -> ('RSTY', 'USTY'); one or two names."""
    if text is None:
        return None
    names = tuple(n.strip() for n in text.split(","))
    if not 1 <= len(names) <= 2 or not all(names):
        raise MeasuredFileError(f"wrist: give one marker or two separated by a comma, not "
                                f"'{text}'")
    return names


def parse_offset(text: str | None) -> np.ndarray | None:
    """'X,Y,Z' (cm) -> array."""
    if text is None:
        return None
    try:
        values = np.array([float(v) for v in text.split(",")])
    except ValueError:
        values = np.array([])
    if values.shape != (3,) or not np.all(np.isfinite(values)):
        raise MeasuredFileError(f"shoulder-offset: give X,Y,Z in cm, not '{text}'")
    return values


def load_measured(path, side: str, shoulder_girdle_cm: float, reach_cm: float,
                  wrist: tuple[str, ...] | None = None, shoulder: str | None = None,
                  shoulder_offset: np.ndarray | None = None) -> MeasuredReach:
    """Read a file and place its wrist points (see the module docstring)."""
    if shoulder is not None and shoulder_offset is not None:
        raise MeasuredFileError("give the shoulder as a marker or as an offset, not both")
    wanted = set(wrist) if wrist else None
    if wanted is not None and shoulder is not None:
        wanted.add(shoulder)
    rec = read_recording(path, wanted)
    name = Path(path).name
    if wrist is None:
        candidates = [n for n in rec.labels if n != shoulder]
        if len(candidates) != 1:
            raise MeasuredFileError(f"{name}: {len(candidates)} markers; choose the wrist "
                                    f"({', '.join(candidates[:12])})")
        wrist = (candidates[0],)
    pts = np.mean([rec.markers[w] for w in wrist], axis=0)
    if shoulder is not None:
        pts = pts - rec.markers[shoulder]
    elif shoulder_offset is not None:
        pts = pts - shoulder_offset
    return _placed(name, rec, pts, side, shoulder_girdle_cm, reach_cm,
                   framed=shoulder is None and shoulder_offset is None)


def _placed(name: str, rec: Recording, pts: np.ndarray, side: str, dsg: float,
            reach: float, framed: bool) -> MeasuredReach:
    lateral = -1.0 if side == "left" else 1.0
    glenohumeral = np.array([lateral * dsg, 0.0, 0.0])
    if not framed:
        pts = pts @ AXES[rec.axes].T + glenohumeral
    seen = np.all(np.isfinite(pts), axis=1)
    if not seen.any():
        what = "the wrist and shoulder markers" if rec.fmt != "csv" or rec.labels != [POINT] \
            else "x, y and z"
        raise MeasuredFileError(f"{name}: no frame has {what} (every frame is NaN or empty)")
    pts = pts[seen]
    distance = float(np.median(np.linalg.norm(pts - glenohumeral, axis=1)))
    if distance > UNITS_CHECK_REACH * reach or distance < 0.05 * reach:
        raise MeasuredFileError(f"{name}: the wrist lies {distance:.3g} cm from the shoulder "
                                f"(the arm reaches {reach:.0f} cm): check the units and "
                                "the shoulder")
    planes = rec.planes[seen] if rec.planes is not None else None
    return MeasuredReach(pts, planes, rec.frames, rec.fmt)
