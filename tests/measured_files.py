"""Recordings written for the measured-reach tests and the fuzz harness: C3D through the
`c3d` package (with the quirks of real systems put back by hand: NUL-padded labels, a
scalar ANALOG:SCALE), TRC as OpenSim and OpenCap write it, and a subject whose arm,
shoulders and pelvis stand in a lab at any heading; and the folder of the public recordings
committed beside them."""

from __future__ import annotations

import warnings
from pathlib import Path

import c3d
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
RECORDINGS = ROOT / "tests" / "data" / "recordings"


def recordings_dir() -> Path:
    """The public recordings committed beside the tests (tests/data/README.md: where each
    comes from, its licence, what was cut). They are part of the checkout, so a folder
    without them is a broken one: this says so, naming the folder, rather than letting
    the tests that read them skip."""
    if not any(RECORDINGS.glob("*.c3d")):
        raise FileNotFoundError(f"{RECORDINGS} holds no recordings: the checkout is "
                                "incomplete (tests/data/README.md lists what belongs there)")
    return RECORDINGS


def write_c3d(path, labels, frames_mm, claim_frames=None, up="+Z", analog=0,
              scalar_scale=False, nul_labels=False, units="mm"):
    """frames_mm: (n, markers, 3), NaN where unseen. `nul_labels` pads labels and units
    with NUL bytes, as several systems do; `scalar_scale` stores ANALOG:SCALE as one
    number (as ezc3d does)."""
    if nul_labels:  # padded with spaces here, NUL bytes after writing
        width = max(len(label) for label in labels) + 2
        labels = [label.ljust(width) for label in labels]
        units = units.ljust(4)
    w = c3d.Writer(point_rate=100.0, analog_rate=200.0, point_units=units)
    for frame in frames_mm:
        points = np.zeros((len(labels), 5), np.float32)
        points[:, :3] = np.nan_to_num(frame)
        points[~np.all(np.isfinite(frame), axis=1), 3] = -1  # an unseen marker
        w.add_frames([(points, np.ones((analog, 2), np.float32))])
    if labels:
        w.set_point_labels(labels)
    if analog:
        w.set_analog_labels([f"EMG{i}" for i in range(analog)])
    w.set_screen_axis("+X", up)
    if scalar_scale:
        w.get("ANALOG").set("SCALE", "", 4, "<f", 1.0)
    ones = np.ones((analog, 2))
    w.get_analog_transform = lambda: (ones, ones * 0)
    if claim_frames is not None:
        w._set_last_frame = lambda _f: c3d.Writer._set_last_frame(w, claim_frames)
    with open(path, "wb") as fh, warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # "no analog data" where none is written
        w.write(fh)
    if nul_labels:
        data = Path(path).read_bytes()
        for block in ("".join(labels), units):
            assert data.count(block.encode()) == 1
            data = data.replace(block.encode(), block.encode().replace(b" ", b"\x00"))
        Path(path).write_bytes(data)


def write_trc(path, labels, frames, units="m", claim=None, gaps=3, sep="\t",
              first_line="PathFileType\t4\t(X/Y/Z)\treach.trc", axis_line=True,
              blank_after_axes=False):
    """`gaps`: cells from one marker name to the next (3 in OpenSim's files; more where a
    writer leaves extra empty cells)."""
    lines = [first_line,
             sep.join(["DataRate", "CameraRate", "NumFrames", "NumMarkers", "Units",
                       "OrigDataRate", "OrigDataStartFrame", "OrigNumFrames"]),
             sep.join(["60.00", "60.00", str(claim or len(frames)), str(len(labels)), units,
                       "60.00", "1", str(len(frames))])]
    names = ["Frame#", "Time"]
    axes = ["", ""]
    for i, label in enumerate(labels):
        names += [label] + [""] * (gaps - 1)
        axes += [f"X{i + 1}", f"Y{i + 1}", f"Z{i + 1}"] + [""] * (gaps - 3)
    lines.append(sep.join(names))
    if axis_line:
        lines.append(sep.join(axes))
    if blank_after_axes:
        lines.append("")
    for i, frame in enumerate(frames):
        cells = []
        for point in frame:
            cells += ["" if not np.isfinite(v) else f"{v:.6f}" for v in point]
            cells += [""] * (gaps - 3)
        lines.append(sep.join([str(i + 1), f"{i / 60:.4f}", *cells]))
    Path(path).write_text("\n".join(lines) + "\n")


def lab_subject(wrist_engine, dsg, heading_deg, up="+Z", lab_origin=(150.0, 220.0, 140.0),
                sway_cm=3.0):
    """Markers of a subject in a lab (cm): the wrist points given in the engine's frame,
    both acromia on the glenohumeral centres (±dsg, 0, 0), both ASIS, the whole body
    turned by `heading_deg` about the lab's vertical and swaying a little (the trunk moves,
    the arm with it). Returns {name: (n, 3)} in the lab's axes."""
    from awsapp.measured.frame import axis_vector, rotations

    n = len(wrist_engine)
    sway = np.linspace(0, sway_cm, n)[:, None] * np.array([1.0, 0.5, 0.0])
    body = {"wrist": wrist_engine,
            "RSHO": np.tile([dsg, 0.0, 0.0], (n, 1)), "LSHO": np.tile([-dsg, 0.0, 0.0], (n, 1)),
            "RASI": np.tile([12.0, 3.0, -50.0], (n, 1)),
            "LASI": np.tile([-12.0, 3.0, -50.0], (n, 1))}
    turn = rotations(axis_vector(up), np.full(n, heading_deg))  # lab -> engine
    out = {}
    for name, pts in body.items():
        lab = np.einsum("nji,nj->ni", turn, pts + sway)  # engine -> lab: the transpose
        out[name] = lab + np.asarray(lab_origin)
    return out
