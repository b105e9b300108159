"""Readers for measured marker positions: C3D, TRC (OpenSim, OpenCap) and CSV.

Every reader returns a `Recording`: the markers asked for, in cm, in the file's own axes,
with NaN where a marker was not seen in a frame, and what the file says of its vertical
axis. Files from motion labs are hostile input as far as this program is concerned: every
failure is a MeasuredFileError of one line naming the file, the parameter and what was
expected, never a traceback.

- Frames and markers are counted as the data holds them, not as a header claims: a C3D
  header that promises more frames than the file's bytes hold, or a TRC NumFrames larger
  than its rows, gives the frames that are there (a claim never becomes phantom points at
  the origin). A marker at exactly (0, 0, 0) is taken as unseen, the way several systems
  write a gap.
- Labels lose the NUL bytes and spaces C3D pads them with; units come from POINT:UNITS
  (or the TRC header) in any of the usual spellings (UNIT_SPELLINGS).
- TRC columns are found by name: each marker's X, Y and Z are the columns its name heads
  (checked against the X1/Y1/Z1 line where there is one), so headers with extra empty cells
  (OpenCap, Mokka, OpenSim's own exports) line up; tab- or comma-separated.
- Memory is bounded before anything is held: a C3D file's frames are known from its size,
  and one holding more than MAX_FRAMES frames, or more than MEMORY_BUDGET_BYTES for the
  markers asked for, is refused before a frame is read; TRC and CSV files are read line by
  line (no line longer than MAX_LINE_CHARS) and refused as soon as they pass the same bounds.

C3D is read with the `c3d` package (pure Python, one wheel for every platform) with this
program's checks around it; its analog transform is never asked for (analog data are not
needed), so a file whose ANALOG:SCALE is a scalar reads like any other.
"""

from __future__ import annotations

import csv
import math
import re
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

MAX_FRAMES = 500_000
"""Most frames read from one file: 83 minutes at 100 Hz (OpenCap records at 60 Hz)."""
MEMORY_BUDGET_BYTES = 256 * 1024 * 1024
"""Most memory the markers read from one file may take (8 bytes a coordinate, plus a
residual): 500 000 frames of ten markers fit; more is refused before it is read."""
MAX_LINE_CHARS = 1 << 20
"""Longest line of a TRC or CSV file: 1 MiB, a frame of some 25 000 markers."""
FAR_CM = 1e7
"""A coordinate beyond 100 km is no marker position: such a value (an overflow, a
corrupt cell) is taken as unseen."""

UNIT_SPELLINGS = {
    "mm": "mm", "millimeter": "mm", "millimeters": "mm", "millimetre": "mm",
    "millimetres": "mm", "cm": "cm", "centimeter": "cm", "centimeters": "cm",
    "centimetre": "cm", "centimetres": "cm", "m": "m", "meter": "m", "meters": "m",
    "metre": "m", "metres": "m"}
UNITS_CM = {"mm": 0.1, "cm": 1.0, "m": 100.0}
PLANE_NAMES = ("frontal", "sagittal", "horizontal")
POINT = ""
"""Marker name of a CSV file's single unnamed point (columns x_cm, y_cm, z_cm)."""
AXIS = re.compile(r"^([+-]?)([XYZ])$")
CONTROL = re.compile(r"[\x00-\x1f\x7f-\x9f]")


class MeasuredFileError(ValueError):
    """A measured-reach file that cannot be read or placed: one line, naming the reason."""


@dataclass
class Recording:
    """Markers of one file (cm, the file's axes) and, for planar traces, each frame's plane.

    `markers` is keyed by the marker's index in `labels` (labels may repeat; placement
    refuses a repeated name unless told which one is meant)."""

    markers: dict[int, np.ndarray]  # label index -> (n, 3) float64, NaN where unseen
    labels: list[str]  # every marker name in the file, in its order
    fmt: str  # "c3d", "trc" or "csv"
    up: str | None  # the file's vertical axis ("+Z", "+Y", ...), None when it names none
    up_from: str  # where `up` comes from, in words
    frames: int = 0  # frames the data holds
    claimed_frames: int | None = None  # what the header says, when it says
    units: str = "mm"
    residuals: dict[int, np.ndarray] = field(default_factory=dict)  # cm, NaN where none
    system: str | None = None  # the recording system, where the file names it
    planes: np.ndarray | None = None  # (n,) plane names of planar traces
    path_name: str = ""  # the file's name, for messages


class _Rows:
    """Rows of floats gathered in numpy blocks, so a long file costs 8 bytes a value, not
    a Python float's 32, and refused as soon as it passes MAX_FRAMES or the budget."""

    BLOCK = 10_000

    def __init__(self, path: Path, width: int):
        self.path, self.width = path, width
        self.blocks: list[np.ndarray] = []
        self.pending: list[list[float]] = []
        self.count = 0
        self.limit = min(MAX_FRAMES, MEMORY_BUDGET_BYTES // max(1, 8 * width))

    def add(self, row: list[float]) -> None:
        if self.count >= self.limit:
            raise _too_many(self.path, f"more than {self.count}", self.width // 3)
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


def read_recording(path, wanted=None) -> Recording:
    """Read a .c3d, .trc or .csv file. `wanted` picks the markers to hold: None (all), a
    set of names, or a function of the file's labels returning label indices."""
    path = Path(path)
    suffix = path.suffix.lower()
    readers = {".c3d": _read_c3d, ".trc": _read_trc, ".csv": _read_csv}
    if suffix not in readers:
        raise MeasuredFileError(f"{path.name}: unknown file type '{suffix}' "
                                "(choose a .c3d, .trc or .csv file)")
    try:
        rec = readers[suffix](path, _chooser(path, wanted))
    except OSError as exc:
        raise MeasuredFileError(f"{path.name}: cannot be read ({exc.strerror or exc})") from None
    except UnicodeDecodeError:
        raise MeasuredFileError(f"{path.name}: not a text file (it is not UTF-8)") from None
    except csv.Error as exc:
        raise MeasuredFileError(f"{path.name}: not a CSV file ({exc})") from None
    except MemoryError:
        raise MeasuredFileError(f"{path.name}: too large to read in this computer's "
                                "memory; cut the recording") from None
    rec.path_name = path.name
    return rec


def _chooser(path: Path, wanted):
    if wanted is None:
        return lambda labels: list(range(len(labels)))
    if callable(wanted):
        return wanted

    def by_name(labels):
        absent = sorted(set(wanted) - set(labels))
        if absent:
            raise missing_marker(path, absent, labels)
        return [i for i, name in enumerate(labels) if name in wanted]
    return by_name


def missing_marker(path: Path, names, labels, hint: str = "") -> MeasuredFileError:
    listed = ", ".join(labels[:12]) + (", ..." if len(labels) > 12 else "")
    return MeasuredFileError(f"{path.name}: no marker {', '.join(map(repr, names))} "
                             f"(the file has: {listed or 'none'}){hint}")


def _too_many(path: Path, frames, markers: int) -> MeasuredFileError:
    return MeasuredFileError(
        f"{path.name}: {frames} frames of {markers} markers, more than the {MAX_FRAMES} "
        f"frames or {MEMORY_BUDGET_BYTES >> 20} MB that are read at once; cut the recording")


def clean(text) -> str:
    """A label or unit as the file means it: NUL padding, spaces and other control
    characters gone (a damaged label list runs on into the next parameter's bytes, line
    breaks and all, which would break a one-line refusal that names the labels)."""
    return CONTROL.sub(" ", str(text)).strip()


def unit_of(path: Path, text: str, where: str) -> str:
    unit = UNIT_SPELLINGS.get(clean(text).lower().rstrip("."))
    if unit is None:
        raise MeasuredFileError(f"{path.name}: unknown units '{clean(text)[:20]}' in {where} "
                                "(mm, cm or m)")
    return unit


def axis_of(text: str) -> str | None:
    """'+Z', '-y', 'Z' -> '+Z', '-Y', '+Z'; None for anything else."""
    m = AXIS.match(clean(text).upper())
    return None if m is None else (m[1] or "+") + m[2]


# --- C3D ---------------------------------------------------------------------------------

def _c3d_string(reader, name: str) -> str | None:
    param = reader.get(name)
    if param is None:
        return None
    try:
        return clean(param.bytes.decode("latin-1"))
    except Exception:  # noqa: BLE001 - a damaged parameter is as good as none
        return None


def _c3d_labels(reader, used: int) -> list[str]:
    """POINT:LABELS (then LABELS2, LABELS3, ... for more than 255 markers), cut or padded
    to the markers the data holds; an unlabelled marker is named by its number."""
    labels: list[str] = []
    for name in ["POINT:LABELS"] + [f"POINT:LABELS{k}" for k in range(2, 10)]:
        param = reader.get(name)
        if param is None:
            break
        try:
            dims = list(param.dimensions)
            raw = param.bytes
            width = dims[0] if dims else len(raw)
            count = int(np.prod(dims[1:])) if len(dims) > 1 else 1
            labels += [clean(raw[i * width:(i + 1) * width].decode("latin-1"))
                       for i in range(count) if width > 0]
        except Exception:  # noqa: BLE001 - a damaged label list names no marker
            break
        if len(labels) >= used:
            break
    labels = labels[:used]
    return [name or f"#{i + 1}" for i, name in enumerate(labels)] + \
        [f"#{i + 1}" for i in range(len(labels), used)]


def _c3d_claimed_frames(reader) -> int:
    """Frames the file says it holds: the header's first to last frame (16-bit numbers), or
    more where a longer trial says so in TRIAL:ACTUAL_START/END_FIELD (frame numbers) or
    POINT:FRAMES and POINT:LONG_FRAMES (counts). Counted here rather than as the c3d
    package's last_frame - first_frame + 1: that takes POINT:FRAMES, a count, for the last
    frame's number, so a file numbering its frames from 0 (OptiTrack's) claimed one frame
    more than it holds, and a cut one read the padding after its last frame as a frame."""
    header = reader.header
    first = int(header.first_frame)
    claims = [int(header.last_frame) - first + 1]

    def number(param) -> int:  # two 16-bit words
        words = param.uint16_array
        return int(words[0]) + int(words[1]) * 65536

    for name in ("TRIAL:ACTUAL_END_FIELD", "POINT:FRAMES", "POINT:LONG_FRAMES"):
        param = reader.get(name)
        if param is None:
            continue
        try:
            if name == "TRIAL:ACTUAL_END_FIELD":
                start = reader.get("TRIAL:ACTUAL_START_FIELD")
                claims.append(number(param) - (first if start is None else number(start)) + 1)
            else:
                count = param.float_value if param.bytes_per_element >= 4 else \
                    param.uint16_value
                claims.append(int(count) if math.isfinite(count) else 0)
        except Exception:  # noqa: BLE001 - a damaged parameter claims nothing
            pass
    return max(claims)


def _read_c3d(path: Path, choose) -> Recording:
    import c3d

    size = path.stat().st_size
    with path.open("rb") as handle, warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the library warns of what the checks below refuse
        try:
            reader = c3d.Reader(handle)
            used, analog = int(reader.point_used), int(reader.analog_used)
            per_frame = int(reader.analog_per_frame) if analog else 0
            scale = float(reader.point_scale)
            start = (int(reader._header.data_block) - 1) * 512
            claimed = _c3d_claimed_frames(reader)
        except MeasuredFileError:
            raise
        except Exception as exc:  # noqa: BLE001 - the library raises anything on a damaged header
            raise MeasuredFileError(f"{path.name}: not a readable C3D file "
                                    f"({_why(exc)})") from None
        if used <= 0:
            what = (f"only analog channels ({analog}, ANALOG:USED)" if analog > 0
                    else "no markers")
            raise MeasuredFileError(f"{path.name}: {what} and no marker positions "
                                    "(POINT:USED is 0): measured reach needs markers")
        if not math.isfinite(scale) or scale == 0 or start < 512:
            raise MeasuredFileError(f"{path.name}: POINT:SCALE is {scale} or the data start "
                                    f"block is {start // 512 + 1}: not a readable C3D file")
        word = 4 if scale < 0 else 2
        frame_bytes = used * 4 * word + analog * per_frame * word
        held = max(0, (size - start) // frame_bytes) if frame_bytes > 0 else 0
        frames = min(held, claimed) if claimed > 0 else 0
        if frames == 0:
            raise MeasuredFileError(f"{path.name}: no frames of marker data (the header "
                                    f"claims {claimed}, the file's bytes hold {held})")
        labels = _c3d_labels(reader, used)
        columns = choose(labels)
        if frames > MAX_FRAMES or frames * len(columns) * 32 > MEMORY_BUDGET_BYTES:
            raise _too_many(path, frames, len(columns))
        units_text = _c3d_string(reader, "POINT:UNITS")
        units = "mm" if not units_text else unit_of(path, units_text, "POINT:UNITS")
        up_text = _c3d_string(reader, "POINT:Y_SCREEN")
        up = axis_of(up_text) if up_text else None
        system = " ".join(s for s in (_c3d_string(reader, "MANUFACTURER:COMPANY"),
                                      _c3d_string(reader, "MANUFACTURER:SOFTWARE")) if s)
        scale_cm = UNITS_CM[units]
        out = np.full((frames, len(columns), 3), np.nan)
        residual = np.full((frames, len(columns)), np.nan)
        ones = np.ones((analog, per_frame))
        reader.get_analog_transform = lambda: (ones, ones * 0)  # analog data are not used
        n = 0
        try:
            for n, (_i, points, _analog) in enumerate(reader.read_frames(copy=False)):
                if n >= frames:
                    break
                sel = points[columns].astype(np.float64)
                seen = (sel[:, 3] >= 0) & np.any(sel[:, :3] != 0, axis=1)
                out[n, seen] = sel[seen, :3]
                residual[n, seen] = sel[seen, 3]
        except Exception as exc:  # noqa: BLE001 - the library's own reading of a damaged block
            raise MeasuredFileError(f"{path.name}: frame {n + 1} cannot be read "
                                    f"({_why(exc)})") from None
    out, residual = _scaled(out, scale_cm), _scaled(residual, scale_cm)
    if claimed > held:  # the last block's padding is no frame
        seen = np.flatnonzero(np.isfinite(out).any(axis=(1, 2)))
        frames = int(seen[-1]) + 1 if len(seen) else frames
        out, residual = out[:frames], residual[:frames]
    return Recording({c: out[:, k] for k, c in enumerate(columns)}, labels, "c3d", up,
                     f"POINT:Y_SCREEN is '{up_text}'" if up else
                     "the file names no vertical axis (POINT:Y_SCREEN)",
                     frames=frames, claimed_frames=claimed, units=units,
                     residuals={c: residual[:, k] for k, c in enumerate(columns)},
                     system=system or None)


def _scaled(data: np.ndarray, scale) -> np.ndarray:
    """data x scale (cm), NaN for values that are no position: not finite, or beyond
    FAR_CM (a corrupt 1e308 overflows on the way, and is then dropped)."""
    with np.errstate(over="ignore", invalid="ignore"):
        out = np.asarray(data, dtype=np.float64) * scale
        out[~(np.abs(out) <= FAR_CM)] = np.nan
    return out


def _why(exc: Exception) -> str:
    return f"{type(exc).__name__}: {' '.join(str(exc).split())[:100]}".rstrip(": ")


# --- TRC ---------------------------------------------------------------------------------

def _lines(path: Path, fh):
    """The file's lines without their ends, none longer than MAX_LINE_CHARS."""
    number = 0
    while True:
        line = fh.readline(MAX_LINE_CHARS + 1)
        if not line:
            return
        number += 1
        if len(line) > MAX_LINE_CHARS:
            raise MeasuredFileError(f"{path.name}: line {number} is longer than "
                                    f"{MAX_LINE_CHARS} characters: not a marker file")
        yield number, line.rstrip("\r\n")


def _read_trc(path: Path, choose) -> Recording:
    """OpenSim's TRC: a header of keys and values (NumFrames, NumMarkers, Units), a line of
    marker names (each heading its X, Y, Z columns), a line of axis names (X1 Y1 Z1 ...),
    then frames (Frame#, Time, coordinates; an unseen marker leaves its cells empty)."""
    with path.open(encoding="utf-8-sig", newline="") as fh:
        lines = _lines(path, fh)
        head = [line for _k, (_n, line) in zip(range(5), lines, strict=False)]
        if len(head) < 4 or not head[0].startswith("PathFileType"):
            raise MeasuredFileError(f"{path.name}: not a TRC file (the first line does not "
                                    "start with PathFileType)")
        sep = "\t" if "\t" in head[1] else ","
        info = _trc_info(head[1], head[2], sep)
        if "units" not in info:
            raise MeasuredFileError(f"{path.name}: the TRC header has no Units (line 3)")
        units = unit_of(path, info["units"], "the TRC header's Units")
        claimed = _int(info.get("numframes"))
        names = [c.strip() for c in head[3].split(sep)]
        axes = [c.strip().upper() for c in head[4].split(sep)] if len(head) > 4 else []
        labels, spans = _trc_columns(names, axes)
        if not labels:
            raise MeasuredFileError(f"{path.name}: no marker names on line 4 of the TRC "
                                    "header (after Frame# and Time)")
        columns = choose(labels)
        rows = _Rows(path, 3 * len(columns))
        first_data = [] if len(head) < 5 or _is_axis_line(axes) else [(5, head[4])]
        for number, line in [*first_data, *lines]:
            parts = line.split(sep)
            if not parts[0].strip() and (len(parts) < 2 or not parts[1].strip()):
                continue  # a blank line, or one of empty cells
            if _number(parts, 0) != _number(parts, 0):
                raise MeasuredFileError(f"{path.name}: line {number}: '{parts[0][:20]}' is "
                                        "not a frame number")
            rows.add([_number(parts, spans[c][k]) for c in columns for k in range(3)])
    data = rows.array().reshape(rows.count, len(columns), 3)
    data[np.all(data == 0, axis=2)] = np.nan  # a gap written as zeros
    data = _scaled(data, UNITS_CM[units])
    return Recording({c: data[:, k] for k, c in enumerate(columns)}, labels, "trc", "+Y",
                     "the TRC convention (OpenSim's ground: Y up)", frames=rows.count,
                     claimed_frames=claimed, units=units)


def _trc_info(keys_line: str, values_line: str, sep: str) -> dict[str, str]:
    keys = [k.strip().lower() for k in keys_line.split(sep)]
    values = [v.strip() for v in values_line.split(sep)]
    if len(keys) != len(values):  # values padded with empty cells (OpenSim's Rajagopal data)
        keys, values = [k for k in keys if k], [v for v in values if v]
    return dict(zip(keys, values, strict=False))


def _trc_columns(names: list[str], axes: list[str]) -> tuple[list[str], list[tuple]]:
    """Marker names and their (X, Y, Z) columns: each name heads the cells up to the next
    name; within them X, Y, Z as the axis line says, else the first three."""
    starts = [i for i, n in enumerate(names) if n and i >= 2]
    labels, spans = [], []
    for j, i in enumerate(starts):
        end = starts[j + 1] if j + 1 < len(starts) else max(len(names), len(axes), i + 3)
        found = {}
        for c in range(i, end):
            a = axes[c][:1] if c < len(axes) else ""
            if a in "XYZ" and a and a not in found:
                found[a] = c
        span = tuple(found[a] for a in "XYZ") if len(found) == 3 else (i, i + 1, i + 2)
        labels.append(names[i])
        spans.append(span)
    return labels, spans


def _is_axis_line(axes: list[str]) -> bool:
    return any(a[:1] in ("X", "Y", "Z") and a[:1] for a in axes[2:])


def _int(text) -> int | None:
    try:
        return int(float(text))
    except (TypeError, ValueError, OverflowError):
        return None


def _number(parts: list[str], i: int) -> float:
    """A cell as a coordinate: NaN where empty, not a number, or not finite."""
    try:
        v = float(parts[i])
    except (IndexError, ValueError):
        return math.nan
    return v if math.isfinite(v) else math.nan


# --- CSV ---------------------------------------------------------------------------------

CSV_COLUMN = re.compile(r"^(?:(?P<marker>.+)_)?(?P<axis>[xyz])_(?P<unit>[a-z]+)$", re.I)


def _read_csv(path: Path, choose) -> Recording:
    """Columns x_mm, y_mm, z_mm (or _cm, _m), one point a row; NAME_x_mm etc. for named
    markers; an optional `plane` column marks planar traces (frontal, sagittal, horizontal).
    The axes are the engine's (x to the right, y anterior, z up)."""
    with path.open(encoding="utf-8-sig", newline="") as fh:
        reader = csv.reader(line + "\n" for _n, line in _lines(path, fh))
        header = [h.strip() for h in next(reader, [])]
        found: dict[str, dict[str, tuple[int, float]]] = {}
        for i, name in enumerate(header):
            m = CSV_COLUMN.match(name)
            if m:
                axes = found.setdefault(m["marker"] or POINT, {})
                axes[m["axis"].lower()] = (i, UNITS_CM[unit_of(path, m["unit"],
                                                               f"column '{name}''s unit")])
        labels = [name for name, axes in found.items() if len(axes) == 3]
        if not labels:
            raise MeasuredFileError(f"{path.name}: no columns x_mm, y_mm, z_mm "
                                    "(or x_cm, y_cm, z_cm) in the header")
        columns = choose(labels)
        plane_col = header.index("plane") if "plane" in header else None
        rows, planes = _Rows(path, 3 * len(columns)), []
        for parts in reader:
            if not parts:
                continue
            rows.add([_number(parts, i) for c in columns
                      for i, _s in (found[labels[c]][a] for a in "xyz")])
            if plane_col is not None:
                plane = parts[plane_col].strip().lower() if plane_col < len(parts) else ""
                if plane not in PLANE_NAMES:
                    raise MeasuredFileError(f"{path.name}: row {rows.count + 1}: plane "
                                            f"'{plane[:20]}' is not frontal, sagittal or "
                                            "horizontal")
                planes.append(plane)
    scale = np.array([found[labels[c]][a][1] for c in columns for a in "xyz"])
    data = _scaled(rows.array(), scale).reshape(rows.count, len(columns), 3)
    return Recording({c: data[:, k] for k, c in enumerate(columns)}, labels, "csv", "+Z",
                     "the CSV convention (the engine's axes: z up)", frames=rows.count,
                     units="cm", planes=np.asarray(planes) if plane_col is not None else None)
