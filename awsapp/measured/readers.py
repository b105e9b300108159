"""Readers for measured marker positions: C3D, TRC (OpenSim, OpenCap) and CSV.

Every reader returns a `Recording`: the markers asked for, in cm, in the file's own axes,
with NaN where a marker was not seen in a frame. Files are read frame by frame and refused
before more than MAX_FRAMES frames are held, so a huge or corrupt file cannot exhaust a
clinic laptop's memory. Anything that cannot be read raises MeasuredFileError with one
line naming the reason.

C3D is read with the `c3d` package (pure Python, so one wheel for every platform; ezc3d has
no Linux wheel for Python 3.11 on the package index).
"""

from __future__ import annotations

import csv
import itertools
import re
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

MAX_FRAMES = 500_000
"""Most frames read from one file: 83 minutes at 100 Hz (OpenCap records at 60 Hz), at most
36 MB for a wrist marker pair and a shoulder marker."""

UNITS_CM = {"mm": 0.1, "cm": 1.0, "m": 100.0}
PLANE_NAMES = ("frontal", "sagittal", "horizontal")
POINT = ""
"""Marker name of a CSV file's single unnamed point (columns x_cm, y_cm, z_cm)."""


class MeasuredFileError(ValueError):
    """A measured-reach file that cannot be read or placed: one line, naming the reason."""


@dataclass
class Recording:
    """Markers of one file (cm, the file's axes) and, for planar traces, each frame's plane."""

    markers: dict[str, np.ndarray]  # name -> (n, 3) float64, NaN where unseen
    labels: list[str]  # every marker name in the file
    fmt: str  # "c3d", "trc" or "csv"
    axes: str  # the file's axis convention (placement.AXES), used with a shoulder
    planes: np.ndarray | None = None  # (n,) plane names of planar traces

    @property
    def frames(self) -> int:
        return len(next(iter(self.markers.values()))) if self.markers else 0


class _Rows:
    """Rows of floats gathered in numpy blocks, so a long file costs 8 bytes a value, not
    a Python float's 32, and refused as soon as it passes MAX_FRAMES."""

    BLOCK = 10_000

    def __init__(self, path: Path, width: int):
        self.path, self.width = path, width
        self.blocks: list[np.ndarray] = []
        self.pending: list[list[float]] = []
        self.count = 0

    def add(self, row: list[float]) -> None:
        if self.count >= MAX_FRAMES:
            raise _too_many(self.path, self.count + 1)
        self.pending.append(row)
        self.count += 1
        if len(self.pending) == self.BLOCK:
            self._flush()

    def _flush(self) -> None:
        if self.pending:
            self.blocks.append(np.asarray(self.pending, dtype=np.float64))
            self.pending = []

    def array(self) -> np.ndarray:
        self._flush()
        if not self.blocks:
            return np.zeros((0, self.width))
        return np.concatenate(self.blocks).reshape(self.count, self.width)


def read_recording(path, wanted: set[str] | None = None) -> Recording:
    """Read the markers `wanted` (all when None) of a .c3d, .trc or .csv file."""
    path = Path(path)
    suffix = path.suffix.lower()
    readers = {".c3d": _read_c3d, ".trc": _read_trc, ".csv": _read_csv}
    if suffix not in readers:
        raise MeasuredFileError(f"{path.name}: unknown file type '{suffix}' "
                                "(choose a .c3d, .trc or .csv file)")
    try:
        return readers[suffix](path, wanted)
    except OSError as exc:
        raise MeasuredFileError(f"{path.name}: cannot be read ({exc.strerror or exc})") from None
    except UnicodeDecodeError:
        raise MeasuredFileError(f"{path.name}: not a text file") from None


def _too_many(path: Path, frames: int) -> MeasuredFileError:
    return MeasuredFileError(f"{path.name}: {frames} frames, more than the {MAX_FRAMES} "
                             "that can be compared at once; cut the recording")


def _unit_scale(path: Path, unit: str) -> float:
    unit = unit.strip().lower()
    if unit not in UNITS_CM:
        raise MeasuredFileError(f"{path.name}: unknown units '{unit}' (mm, cm or m)")
    return UNITS_CM[unit]


def _missing(path: Path, names, labels) -> MeasuredFileError:
    listed = ", ".join(labels[:12]) + (", ..." if len(labels) > 12 else "")
    return MeasuredFileError(f"{path.name}: no marker {', '.join(map(repr, names))} "
                             f"(the file has: {listed})")


def _select(path: Path, labels: list[str], wanted: set[str] | None) -> list[str]:
    if wanted is None:
        return labels
    absent = sorted(wanted - set(labels))
    if absent:
        raise _missing(path, absent, labels)
    return [name for name in labels if name in wanted]


def _read_c3d(path: Path, wanted) -> Recording:
    import c3d

    with path.open("rb") as handle, warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # "no analog data": none is needed
        try:
            reader = c3d.Reader(handle)
        except Exception as exc:  # the library raises bare errors on a damaged header
            raise MeasuredFileError(f"{path.name}: not a readable C3D file ({exc})") from None
        frames = reader.last_frame - reader.first_frame + 1
        if frames > MAX_FRAMES:
            raise _too_many(path, frames)
        labels = [str(s).strip() for s in reader.point_labels]
        names = _select(path, labels, wanted)
        columns = [labels.index(n) for n in names]
        point = reader.get("POINT")
        if point is None:
            raise MeasuredFileError(f"{path.name}: a C3D file without a POINT group")
        units = point.get("UNITS")
        scale = _unit_scale(path, units.string_value if units is not None else "mm")
        up = point.get("Y_SCREEN")
        axes = "opensim" if up is not None and up.string_value.strip() == "+Y" else "engine"
        out = np.full((frames, len(names), 3), np.nan)
        n = 0
        for n, (_i, points, _analog) in enumerate(reader.read_frames(copy=False)):
            if n >= frames:
                raise _too_many(path, n + 1)
            sel = points[columns]
            valid = sel[:, 3] >= 0
            out[n, valid] = sel[valid, :3] * scale
    return Recording({name: out[:, k] for k, name in enumerate(names)}, labels, "c3d", axes)


def _read_trc(path: Path, wanted) -> Recording:
    """OpenSim's TRC: a header of keys and values (NumFrames, NumMarkers, Units), a line of
    marker names (each over three columns X, Y, Z), a line of axis names, then tab-separated
    frames (Frame#, Time, coordinates; an unseen marker leaves its cells empty)."""
    with path.open(encoding="utf-8", newline="") as fh:
        head = [fh.readline() for _ in range(5)]
        if not head[0].startswith("PathFileType") or not head[4]:
            raise MeasuredFileError(f"{path.name}: not a TRC file (no PathFileType header)")
        keys, values = (line.rstrip("\r\n").split("\t") for line in head[1:3])
        info = dict(zip(keys, values, strict=False))
        try:
            frames = int(float(info["NumFrames"]))
            unit = info["Units"]
        except (KeyError, ValueError):
            raise MeasuredFileError(f"{path.name}: TRC header lacks NumFrames or Units") from None
        if frames > MAX_FRAMES:
            raise _too_many(path, frames)
        scale = _unit_scale(path, unit)
        cells = head[3].rstrip("\r\n").split("\t")
        labels = [c.strip() for c in cells[2::3] if c.strip()]
        names = _select(path, labels, wanted)
        columns = [2 + 3 * labels.index(n) for n in names]
        rows = _Rows(path, 3 * len(names))
        for line in itertools.chain([head[4]], fh):
            parts = line.rstrip("\r\n").split("\t")
            if len(parts) < 3 or not parts[0].strip():
                continue  # the axis-name line, a blank line
            rows.add([_number(parts, c + k) for c in columns for k in range(3)])
    data = rows.array().reshape(rows.count, len(names), 3) * scale
    return Recording({name: data[:, k] for k, name in enumerate(names)}, labels, "trc",
                     "opensim")


def _number(parts: list[str], i: int) -> float:
    try:
        return float(parts[i])
    except (IndexError, ValueError):
        return float("nan")


CSV_COLUMN = re.compile(r"^(?:(?P<marker>.+)_)?(?P<axis>[xyz])_(?P<unit>[a-z]+)$", re.I)


def _read_csv(path: Path, wanted) -> Recording:
    """Columns x_mm, y_mm, z_mm (or _cm, _m), one point a row; NAME_x_mm etc. for named
    markers; an optional `plane` column marks planar traces (frontal, sagittal, horizontal)."""
    with path.open(encoding="utf-8-sig", newline="") as fh:
        reader = csv.reader(fh)
        header = [h.strip() for h in next(reader, [])]
        found: dict[str, dict[str, tuple[int, float]]] = {}
        for i, name in enumerate(header):
            m = CSV_COLUMN.match(name)
            if m:
                axes = found.setdefault(m["marker"] or POINT, {})
                axes[m["axis"].lower()] = (i, _unit_scale(path, m["unit"]))
        labels = [name for name, axes in found.items() if len(axes) == 3]
        if not labels:
            raise MeasuredFileError(f"{path.name}: no columns x_mm, y_mm, z_mm "
                                    "(or x_cm, y_cm, z_cm) in the header")
        names = _select(path, labels, wanted)
        plane_col = header.index("plane") if "plane" in header else None
        rows, planes = _Rows(path, 3 * len(names)), []
        for parts in reader:
            if not parts:
                continue
            rows.add([_number(parts, i) * s for n in names
                      for i, s in (found[n][a] for a in "xyz")])
            if plane_col is not None:
                plane = parts[plane_col].strip().lower() if plane_col < len(parts) else ""
                if plane not in PLANE_NAMES:
                    raise MeasuredFileError(f"{path.name}: row {rows.count + 1}: plane "
                                            f"'{plane}' is not frontal, sagittal or horizontal")
                planes.append(plane)
    data = rows.array().reshape(rows.count, len(names), 3)
    return Recording({name: data[:, k] for k, name in enumerate(names)}, labels, "csv",
                     "engine", np.asarray(planes) if plane_col is not None else None)
