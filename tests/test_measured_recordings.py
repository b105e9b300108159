"""Measured reach from recordings as motion labs write them (issue 27): the readers' checks,
known marker sets, the subject's own frame, inside with a tolerance, JSON errors, and the
public recordings of tests/data/README.md (read, or refused in one line)."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

from awsapp.cli import main
from awsapp.engine.settings import Settings
from awsapp.engine.workspace import compute
from awsapp.measured import readers
from awsapp.measured.compare import compare_measured, squared_distance_field
from awsapp.measured.markersets import find_markers, wrist_suggestions
from awsapp.measured.placement import MeasuredReach, load_measured, segments_from_markers
from awsapp.measured.readers import MeasuredFileError, read_recording
from tests.helpers import arm
from tests.measured_files import lab_subject, recordings_dir, write_c3d, write_trc
from tests.test_measured import CLI, fk_points

INPUTS = arm("W_L1")
SEG = INPUTS.segments


@pytest.fixture(scope="module")
def result():
    return compute(INPUTS, Settings())


@pytest.fixture(scope="module")
def wrist():
    return fk_points(INPUTS, Settings(), n=400)


def subject_c3d(path, wrist, heading, up="+Z", **kw):
    """A Z-up (or other) lab's C3D of the left arm's wrist (two styloids), both acromia
    and both ASIS, in Plug-in Gait's names."""
    m = lab_subject(wrist, SEG.shoulder_girdle, heading, up=up)
    names = ["LWRA", "LWRB", "LSHO", "RSHO", "LASI", "RASI"]
    frames = np.stack([m["wrist"] + [0, 0, 1.5], m["wrist"] - [0, 0, 1.5], m["LSHO"],
                       m["RSHO"], m["LASI"], m["RASI"]], axis=1) * 10
    if up != "+Z":  # the styloids either side of the wrist along the lab's own vertical
        from awsapp.measured.frame import axis_vector

        v = axis_vector(up) * 15
        frames[:, 0] = (m["wrist"] * 10 + v)
        frames[:, 1] = (m["wrist"] * 10 - v)
    write_c3d(path, names, frames, up=up, **kw)


def load(path, **kw):
    return load_measured(path, "left", SEG.shoulder_girdle, SEG.reach, **kw)


# --- the subject's own frame -------------------------------------------------------------

@pytest.mark.parametrize("heading", [0.0, 37.0, 87.0, 160.0, -123.0, 271.5])
def test_a_subject_facing_any_way_in_a_z_up_lab_lands_in_their_own_frame(tmp_path, wrist,
                                                                          heading):
    """The heading is found from the shoulder line: the placed points are the engine-frame
    points the subject's markers were made from, whichever way they faced."""
    path = tmp_path / "lab.c3d"
    subject_c3d(path, wrist, heading)
    got = load(path)
    assert np.allclose(got.points, wrist, atol=0.02)
    assert got.frame["up"] == "+Z" and "POINT:Y_SCREEN" in got.frame["up_from"]
    assert got.frame["heading_deg"] == pytest.approx((heading + 180) % 360 - 180, abs=0.05)
    assert "shoulder line LSHO-RSHO" in got.frame["heading_from"]
    assert got.markers["wrist"] == ["LWRA", "LWRB"] and got.markers["shoulder"] == ["LSHO"]


def test_rotation_about_the_vertical_gives_the_same_answer(tmp_path, wrist, result):
    """The same recording turned about the vertical by any angle: every figure the same
    within the tolerance; each point's distance outside within one cell of the field (a
    point on the boundary may fall either side of it after float32 storage)."""
    answers = []
    for heading in (0.0, 87.0, 160.0, 241.0):
        path = tmp_path / f"turned{heading:.0f}.c3d"
        subject_c3d(path, wrist, heading)
        answers.append(compare_measured(load(path), result))
    first = answers[0]
    for other in answers[1:]:
        assert other["inside_share"] == first["inside_share"]
        assert other["coverage"] == pytest.approx(first["coverage"], abs=0.01)
        for name in first["planes"]:
            assert other["planes"][name]["points"] == first["planes"][name]["points"]
        assert other["rsa_measured"]["total"] == pytest.approx(first["rsa_measured"]["total"],
                                                               abs=0.005)
        gap = np.abs(np.subtract(other["distance_outside_cm"], first["distance_outside_cm"]))
        assert gap.max() <= result.occupancy.cell_cm and np.median(gap) == 0


def test_the_lab_axes_taken_as_the_bodys_would_change_the_answer(tmp_path, wrist, result):
    """What the issue saw: the same points read with the lab's axes as the body's (heading
    90°, the old behaviour) lie elsewhere, and the share inside changes."""
    path = tmp_path / "lab.c3d"
    subject_c3d(path, wrist, 160.0)
    own = compare_measured(load(path), result)
    lab = compare_measured(load(path, heading=90.0), result)
    assert own["inside_share"] - lab["inside_share"] > 0.2
    assert lab["frame"]["heading_from"] == "given (--heading)"


def test_y_up_and_the_pelvis_when_the_shoulders_are_missing(tmp_path, wrist):
    """A Y-up C3D without the acromia of both sides: the heading from the ASIS."""
    path = tmp_path / "yup.c3d"
    m = lab_subject(wrist, SEG.shoulder_girdle, 50.0, up="+Y")
    frames = np.stack([m["wrist"], m["LSHO"], m["LASI"], m["RASI"]], axis=1) * 10
    write_c3d(path, ["LWRA", "LSHO", "LASI", "RASI"], frames, up="+Y")
    got = load(path)
    assert np.allclose(got.points, wrist, atol=0.05)  # the sway turns the pelvis line not
    assert got.frame["up"] == "+Y" and "pelvis (ASIS) LASI-RASI" in got.frame["heading_from"]
    assert got.frame["heading_deg"] == pytest.approx(50.0, abs=0.05)


def test_up_and_heading_override_the_file(tmp_path, wrist):
    """--up and --heading: a Z-up recording whose file wrongly says Y-up."""
    path = tmp_path / "wrong.c3d"
    m = lab_subject(wrist, SEG.shoulder_girdle, 30.0)
    frames = np.stack([m["wrist"], m["LSHO"]], axis=1) * 10
    write_c3d(path, ["LWRA", "LSHO"], frames, up="+Y")
    with pytest.raises(MeasuredFileError, match="wrong.c3d: cannot find which way"):
        load(path)
    got = load(path, up="Z", heading=30.0)
    assert np.allclose(got.points, wrist, atol=0.05)
    assert got.frame["up_from"] == "given (--up)"


def test_per_frame_follows_a_subject_who_turns(tmp_path, wrist):
    """A subject turning 90° through the recording: the median frame says they turn; the
    per-frame frame places every point."""
    n = len(wrist)
    turn = np.linspace(0.0, 90.0, n)
    parts = [lab_subject(wrist[i:i + 1], SEG.shoulder_girdle, turn[i], sway_cm=0.0)
             for i in range(n)]
    frames = np.stack([np.concatenate([p[k] for p in parts]) for k in
                       ("wrist", "LSHO", "RSHO")], axis=1) * 10
    path = tmp_path / "turning.c3d"
    write_c3d(path, ["LWRA", "LSHO", "RSHO"], frames)
    median = load(path)
    assert "the subject turns" in median.frame["text"]
    assert not np.allclose(median.points, wrist, atol=1.0)
    each = load(path, per_frame=True)
    assert np.allclose(each.points, wrist, atol=0.02)


def test_the_wrong_side_is_refused_with_the_reason(tmp_path, wrist):
    path = tmp_path / "lab.c3d"
    subject_c3d(path, wrist, 10.0)
    m = lab_subject(wrist, SEG.shoulder_girdle, 10.0)
    frames = np.stack([m["wrist"], m["LSHO"], m["RSHO"]], axis=1) * 10
    write_c3d(path, ["RWRA", "RSHO", "LSHO"], frames[:, [0, 1, 2]][:, [0, 2, 1]])
    with pytest.raises(MeasuredFileError, match=r"lies \d+ cm to the subject's left of the "
                                                r"midline: this is the left arm"):
        load_measured(path, "right", SEG.shoulder_girdle, SEG.reach, wrist=("RWRA",),
                      shoulder="LSHO")


# --- readers ------------------------------------------------------------------------------

def test_nul_padded_labels_and_units_and_a_scalar_analog_scale_read(tmp_path, wrist):
    path = tmp_path / "nul.c3d"
    subject_c3d(path, wrist, 20.0, nul_labels=True, analog=3, scalar_scale=True)
    import c3d

    with open(path, "rb") as fh:
        raw = c3d.Reader(fh)
        assert b"\x00" in raw.get("POINT:LABELS").bytes
        assert b"\x00" in raw.get("POINT:UNITS").bytes
        assert raw.get("ANALOG:SCALE").dimensions == []
    rec = read_recording(path)
    assert rec.labels == ["LWRA", "LWRB", "LSHO", "RSHO", "LASI", "RASI"]
    assert rec.units == "mm" and rec.frames == len(wrist)
    assert np.allclose(load(path).points, wrist, atol=0.02)


def test_control_characters_in_c3d_labels_leave_the_refusal_one_line(tmp_path):
    """What the fuzz harness found from the Motive file: POINT:LABELS whose bytes run on
    into the next parameters (line breaks among them) is read with the breaks as spaces."""
    path = tmp_path / "broken.c3d"
    write_c3d(path, ["Hand\nL", "Marker\r\x0b\t2"], np.full((3, 2, 3), 100.0))
    assert read_recording(path).labels == ["Hand L", "Marker   2"]
    with pytest.raises(MeasuredFileError, match=r"choose it with --wrist \(Hand L, Marker   2\)$"):
        load(path)


@pytest.mark.parametrize("unit, scale", [("millimetres", 10.0), ("Meters", 0.01),
                                         ("CM", 1.0), ("mm.", 10.0)])
def test_units_in_their_usual_spellings(tmp_path, unit, scale):
    path = tmp_path / "units.c3d"
    write_c3d(path, ["A"], np.array([[[10.0, 20.0, 30.0]]]) * scale, units=unit)
    rec = read_recording(path)
    assert np.allclose(rec.markers[0][0], [10.0, 20.0, 30.0], rtol=1e-5)


def test_analog_only_and_empty_files_are_refused_plainly(tmp_path):
    path = tmp_path / "emg.c3d"
    write_c3d(path, [], np.zeros((5, 0, 3)), analog=4)
    with pytest.raises(MeasuredFileError, match=r"emg.c3d: only analog channels \(4, "
                                                r"ANALOG:USED\) and no marker positions"):
        read_recording(path)
    (tmp_path / "empty.c3d").write_bytes(b"")
    with pytest.raises(MeasuredFileError, match="empty.c3d: not a readable C3D file"):
        read_recording(tmp_path / "empty.c3d")


def test_frames_are_what_the_data_holds_not_what_the_header_claims(tmp_path):
    """A C3D header claiming 10^7 frames over 2, a TRC NumFrames of 10^7 over 3 rows: the
    frames that are there, no phantom points at the origin."""
    path = tmp_path / "claims.c3d"
    write_c3d(path, ["W"], np.full((2, 1, 3), 100.0), claim_frames=10_000_000)
    rec = read_recording(path)
    assert rec.frames == 2 and rec.claimed_frames == 10_000_000
    assert np.all(np.isfinite(rec.markers[0]))
    trc = tmp_path / "claims.trc"
    write_trc(trc, ["W"], np.full((3, 1, 3), 0.5), claim=10_000_000)
    rec = read_recording(trc)
    assert rec.frames == 3 and rec.claimed_frames == 10_000_000
    zeros = tmp_path / "zeros.trc"  # a gap written as zeros is a gap
    write_trc(zeros, ["W"], np.array([[[0.5, 0.5, 0.5]], [[0.0, 0.0, 0.0]]]))
    assert np.isnan(read_recording(zeros).markers[0][1]).all()


def test_the_memory_budget_refuses_before_reading(tmp_path, monkeypatch):
    """A C3D file is refused from its size before a frame is read; a TRC or CSV file as
    soon as its rows pass the budget (small budgets here stand for the real ones)."""
    path = tmp_path / "long.c3d"
    write_c3d(path, ["W"], np.full((300, 1, 3), 100.0))
    monkeypatch.setattr(readers, "MEMORY_BUDGET_BYTES", 32 * 200)
    with pytest.raises(MeasuredFileError, match="300 frames of 1 markers, more than"):
        read_recording(path)
    trc = tmp_path / "long.trc"
    write_trc(trc, ["W"], np.full((300, 1, 3), 0.5))
    with pytest.raises(MeasuredFileError, match="long.trc: more than 266 frames"):
        read_recording(trc)
    monkeypatch.setattr(readers, "MAX_FRAMES", 50)
    rows = tmp_path / "long.csv"
    rows.write_text("x_cm,y_cm,z_cm\n" + "-10,30,-20\n" * 51)
    with pytest.raises(MeasuredFileError, match="more than 50 frames"):
        read_recording(rows)
    monkeypatch.setattr(readers, "MAX_LINE_CHARS", 100)
    (tmp_path / "line.trc").write_text("PathFileType\t4\n" + "1\t" * 200 + "\n")
    with pytest.raises(MeasuredFileError, match="line 2 is longer than 100 characters"):
        read_recording(tmp_path / "line.trc")


@pytest.mark.parametrize("variant", ["opensim", "extra empty cells", "opencap", "comma",
                                     "no axis line"])
def test_trc_columns_are_found_by_name(tmp_path, variant):
    """Every header variant gives each marker its own columns: B's values are B's."""
    frames = np.array([[[0.1, 0.2, 0.3], [1.1, 1.2, 1.3], [2.1, 2.2, 2.3]]] * 4)
    kw = {"opensim": {}, "extra empty cells": {"gaps": 4},
          "opencap": {"first_line": "PathFileType  4\t(X/Y/Z) C:\\\\data\\\\x.trc",
                      "blank_after_axes": True},
          "comma": {"sep": ",", "first_line": "PathFileType,4,(X/Y/Z),x.trc"},
          "no axis line": {"axis_line": False}}[variant]
    path = tmp_path / "names.trc"
    write_trc(path, ["A", "B", "C"], frames, **kw)
    rec = read_recording(path)
    assert rec.labels == ["A", "B", "C"] and rec.frames == 4
    for k in range(3):
        assert np.allclose(rec.markers[k], frames[:, k] * 100)


def test_a_trc_header_with_empty_cells_between_its_values(tmp_path):
    """OpenSim's Rajagopal recordings: '100.0<tab><tab>100.0<tab><tab>238...'."""
    path = tmp_path / "gaps.trc"
    write_trc(path, ["A"], np.full((2, 1, 3), 100.0), units="mm")
    text = path.read_text().splitlines()
    text[2] = "  60.0\t\t  60.0\t\t    2\t\t     1\t\t mm\t  60.0\t      1\t    2"
    path.write_text("\n".join(text) + "\n")
    rec = read_recording(path)
    assert rec.units == "mm" and rec.claimed_frames == 2 and rec.markers[0][0, 0] == 10.0


def test_duplicate_labels_are_refused_unless_told_which(tmp_path, wrist):
    m = lab_subject(wrist, SEG.shoulder_girdle, 0.0)
    frames = np.stack([m["wrist"], m["wrist"] + 50, m["LSHO"], m["RSHO"]], axis=1) * 10
    path = tmp_path / "twice.c3d"
    write_c3d(path, ["Pat:LWRA", "Other:LWRA", "LSHO", "RSHO"], frames)
    with pytest.raises(MeasuredFileError, match=r"marker 'LWRA' appears 2 times \(markers "
                                                r"#1, #2\); give --wrist #1 or the full name "
                                                r"\(Other:LWRA, Pat:LWRA\)"):
        load(path, wrist=("LWRA",))
    by_index = load(path, wrist=("#1",))
    by_name = load(path, wrist=("Pat:LWRA",))
    assert np.allclose(by_index.points, wrist, atol=0.02)
    assert np.allclose(by_name.points, by_index.points)
    write_c3d(path, ["LWRA", "LWRA", "LSHO", "RSHO"], frames)
    with pytest.raises(MeasuredFileError, match=r"give --wrist #1\b"):
        load(path, wrist=("LWRA",))


# --- marker sets --------------------------------------------------------------------------

@pytest.mark.parametrize("labels, side, wrist, shoulder, name", [
    (["RWRA", "RWRB", "RSHO", "LSHO", "RASI", "LASI"], "right", ["RWRA", "RWRB"], "RSHO",
     "Plug-in Gait"),
    (["R.Wrist", "R.Shoulder", "L.Shoulder", "R.ASIS", "L.ASIS"], "right", ["R.Wrist"],
     "R.Shoulder", "OpenSim gait models"),
    (["r_lwrist_study", "r_mwrist_study", "L_lwrist_study", "L_mwrist_study",
      "r_shoulder_study", "L_shoulder_study"], "left", ["L_lwrist_study", "L_mwrist_study"],
     "L_shoulder_study", "OpenCap"),
    (["RadialStyloidR", "UlnarStyloidR", "AcromionR"], "right",
     ["RadialStyloidR", "UlnarStyloidR"], "AcromionR", "ISB (spelled out)"),
    (["Sub:STYLr", "Sub:STYLu", "Sub:ACRO_tip", "Sub:ASISr", "Sub:ASISl"], "right",
     ["Sub:STYLr", "Sub:STYLu"], "Sub:ACRO_tip", "ISB (styloids, STYLr, STYLu)"),
    (["LWristOut", "LWristIn", "LShoulderTop", "RShoulderTop"], "left",
     ["LWristOut", "LWristIn"], "LShoulderTop", "Qualisys sports"),
    (["r_acromion", "r_humerus_epicondyle", "r_radius_styloid"], "right",
     ["r_radius_styloid"], "r_acromion", "OpenSim arm26"),
])
def test_known_marker_sets_find_the_wrist_and_shoulder(labels, side, wrist, shoulder, name):
    found = find_markers(labels, side)
    assert found.name == name
    assert [labels[i] for i in found.wrist] == wrist
    assert labels[found.shoulder] == shoulder


def test_did_you_mean_names_the_wrist_markers_of_the_file(tmp_path, wrist):
    assert wrist_suggestions(["LASI", "RWRA", "RWRB", "RELB"], ["RWRIST"])[:2] == \
        ["RWRA", "RWRB"]
    path = tmp_path / "pig.c3d"
    subject_c3d(path, wrist, 0.0)
    with pytest.raises(MeasuredFileError, match=r"no marker 'LWRIST' .*did you mean LWRA, "
                                                r"LWRB"):
        load(path, wrist=("LWRIST",))


def test_segments_from_markers_are_the_median_distances(tmp_path):
    """Shoulder 30 cm above the elbow, elbow 25 cm from the wrist midpoint, acromia 38 cm
    apart: upper arm 30, forearm 25, shoulder girdle 19 (the median, over a glitch)."""
    n = 50
    sho = np.tile([0.0, 0.0, 140.0], (n, 1))
    elbow = sho - [0, 0, 30.0]
    wri = elbow + [0, 25.0, 0]
    frames = np.stack([wri + [1, 0, 0], wri - [1, 0, 0], elbow, sho, sho + [38.0, 0, 0]],
                      axis=1) * 10
    frames[3, 2] += 400  # one frame's elbow marker a ghost 40 cm away
    path = tmp_path / "arm.c3d"
    write_c3d(path, ["LWRA", "LWRB", "LELB", "LSHO", "RSHO"], frames)
    seg = segments_from_markers(path, "left")
    assert seg["upper_arm_cm"] == pytest.approx(30.0, abs=1e-3)
    assert seg["forearm_cm"] == pytest.approx(25.0, abs=1e-3)
    assert seg["shoulder_girdle_cm"] == pytest.approx(19.0, abs=1e-3)


# --- inside with a tolerance --------------------------------------------------------------

def test_the_distance_field_is_exact_against_brute_force():
    rng = np.random.default_rng(3)
    mask = rng.random((9, 7, 8)) > 0.93
    got = squared_distance_field(mask)
    on = np.argwhere(mask)
    cells = np.argwhere(np.ones_like(mask))
    brute = ((cells[:, None, :] - on[None, :, :]) ** 2).sum(axis=2).min(axis=1)
    assert np.array_equal(got.reshape(-1), brute.astype(float))


def test_points_just_outside_count_inside_within_the_tolerance(result, wrist):
    """The model's own farthest wrists pushed 3 cm outwards from the shoulder: strictly
    most lie outside, by about 3 cm; with the default tolerance (reach x tan 5° = 4.9 cm
    here) they count inside, the planes agree; with a 1 cm tolerance they do not."""
    rel = wrist - result.shoulder_cm
    unit = rel / np.linalg.norm(rel, axis=1)[:, None]
    r = np.linalg.norm(rel, axis=1)
    far = wrist[r > 0.9 * r.max()]
    pushed = far + 3.0 * unit[r > 0.9 * r.max()]
    data = compare_measured(MeasuredReach(pushed, None, len(pushed), "test"), result)
    assert data["inside_share_strict"] < 0.5 < 0.95 <= data["inside_share"]
    assert data["tolerance_mm"] == pytest.approx(10 * SEG.reach * np.tan(np.radians(5)))
    assert "marker error not recorded" in data["tolerance_from"]
    outside = np.array(data["distance_outside_cm"])
    cell = result.occupancy.cell_cm  # no farther out than pushed, good to a cell
    assert 0 < np.median(outside[outside > 0]) and outside.max() <= 3.0 + cell
    for plane in data["planes"].values():
        assert plane["points"] == 0 or plane["inside_share"] >= 0.9
    tight = compare_measured(MeasuredReach(pushed, None, len(pushed), "test"), result,
                             tolerance_cm=1.0)
    assert tight["inside_share"] < 0.5 and tight["tolerance_from"] == "given (--tolerance)"
    assert tight["rsa_measured"]["radius_cm"] > data["rsa_measured"]["radius_cm"]


def test_distance_outside_a_cube_by_hand():
    """A 20 cm cube of cells 0.5 cm: a point 3 cm above its top face, one 3 cm beyond a
    corner along each axis (sqrt(27) = 5.2 cm), one inside (0)."""
    from types import SimpleNamespace

    from awsapp.engine.volume import Occupancy
    from awsapp.measured.compare import distance_outside

    occ = Occupancy(np.ones((40, 40, 40), np.float32), np.zeros(3), 0.5)
    pts = np.array([[10.0, 10.0, 23.0], [23.0, 23.0, 23.0], [5.0, 5.0, 5.0], [10, 10, 17.0]])
    inside = np.array([False, False, True, False])
    got = distance_outside(SimpleNamespace(occupancy=occ), pts, inside)
    assert got == pytest.approx([3.0, np.sqrt(27.0), 0.0, 0.0], abs=0.26)


def test_the_marker_error_adds_to_the_tolerance(result, wrist):
    pts = MeasuredReach(wrist, None, len(wrist), "c3d", marker_error_cm=0.3)
    data = compare_measured(pts, result)
    bound = 10 * SEG.reach * np.tan(np.radians(5))
    assert data["tolerance_mm"] == pytest.approx(3.0 + bound)
    assert data["tolerance_from"].startswith("marker error 3.0 mm (median residual)")


# --- command line -------------------------------------------------------------------------

def test_json_errors_are_json_on_stdout_with_the_same_exit_code(tmp_path, capsys):
    path = tmp_path / "inch.csv"
    path.write_text("x_in,y_in,z_in\n1,2,3\n")
    assert main(["compare-measured", str(path), *CLI]) == 2
    plain = capsys.readouterr()
    assert plain.out == "" and "unknown units 'in'" in plain.err
    assert main(["compare-measured", str(path), *CLI, "--json"]) == 2
    cap = capsys.readouterr()
    assert cap.err == ""
    data = json.loads(cap.out)
    assert data["file"] == str(path) and "inch.csv: unknown units 'in'" in data["error"]
    assert main(["compare-measured", str(path), *CLI, "--json", "--tolerance", "-1"]) == 2
    assert "tolerance" in json.loads(capsys.readouterr().out)["error"]


def test_cli_says_which_frame_markers_and_segments(tmp_path, capsys, wrist):
    path = tmp_path / "lab.c3d"
    m = lab_subject(wrist, SEG.shoulder_girdle, 123.0)
    elbow = (m["LSHO"] + m["wrist"]) / 2
    frames = np.stack([m["wrist"], elbow, m["LSHO"], m["RSHO"]], axis=1) * 10
    write_c3d(path, ["LWRA", "LELB", "LSHO", "RSHO"], frames)
    args = ["compare-measured", str(path), *CLI]
    assert main(args) == 0
    out = capsys.readouterr().out
    assert "markers: wrist LWRA; shoulder LSHO; marker_set Plug-in Gait" in out
    assert "frame: up +Z (POINT:Y_SCREEN is '+Z'); facing 123° (shoulder line LSHO-RSHO" in out
    assert "inside" in out and "mm (marker error" in out
    assert main([*args, "--segments-from-markers", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    seg = data["segments"]
    assert seg["shoulder_girdle_cm"] == pytest.approx(SEG.shoulder_girdle, abs=0.01)
    assert seg["shoulder_girdle_from"] == "half the distance between the acromia"
    assert len(data["distance_outside_cm"]) == data["points"]


# --- public recordings --------------------------------------------------------------------

@pytest.fixture(scope="module")
def data():
    """The committed recordings: a checkout without them fails here, naming the folder."""
    return recordings_dir()


# file, side, options, what comes out: ("read", frames, markers used) or ("refused", words)
RECORDINGS = [
    ("vicon_nexus_upper_limb.c3d", "right", {},
     ("read", 120, ["Daphnee:STYLr", "Daphnee:STYLu"], "pelvis (ASIS)")),
    ("vicon_nexus_upper_limb.c3d", "left", {},
     ("refused", "this is the right arm (--side right)")),
    ("vicon_nexus_gait.c3d", "right", {}, ("refused", "none a known set calls the right wrist")),
    ("optitrack_walking.c3d", "right", {}, ("refused", "choose it with --wrist")),
    ("optitrack_motive_wheelchair.c3d", "left", {"wrist": ("HandL",), "shoulder": "AcromionL",
                                                 "heading": 0.0},
     ("read", 200, ["BodyL:HandL"], "given (--heading)")),
    ("optotrak_ezc3d_racing.c3d", "right", {}, ("refused", "cannot find which way the subject "
                                                "faces: no shoulder (acromion) or ASIS")),
    ("optotrak_ezc3d_racing.c3d", "right", {"up": "+Y", "heading": 0.0},
     ("read", 200, ["RadialStyloidR", "UlnarStyloidR"], "given (--heading)")),
    ("optotrak_ezc3d_probing.c3d", "right", {}, ("refused", "choose it with --wrist")),
    ("opensim_rajagopal_walk.trc", "right", {}, ("read", 100, ["R.Wrist"], "shoulder line")),
    ("opensim_rajagopal_walk.trc", "left", {}, ("read", 100, ["L.Wrist"], "shoulder line")),
    ("opensim_eformat_arm.trc", "right", {"wrist": ("RFAradius", "RFAulna"),
                                          "shoulder": "RACR", "heading": 0.0},
     ("read", 5, ["RFAradius", "RFAulna"], "given (--heading)")),
    ("opensim_blanks.trc", "right", {"wrist": ("RASI",), "shoulder": "C7"},
     ("refused", "too few frames show both markers of the pelvis (ASIS) LASI-RASI")),
    ("opencap_squats.trc", "left", {}, ("read", 200, ["LWrist"], "shoulder line")),
    ("pyomeca_comma.trc", "right", {}, ("refused", "stands along the vertical (+Y)")),
    ("pyomeca_comma.trc", "right", {"up": "+Z"}, ("read", 93, ["STYLr", "STYLu"], "pelvis")),
]


def test_the_recordings_folder_holds_what_the_readme_lists(data):
    """Every recording tests/data/README.md lists is committed, the licence and the NOTICE
    beside them name each one, and no recording is there unlisted."""
    readme = (data.parent / "README.md").read_text(encoding="utf-8")
    listed = {row.split("|")[1].strip() for row in readme.splitlines()
              if re.match(r"\| [\w.]+\.(c3d|trc) \|", row)}
    files = {p.name for p in data.iterdir()} - {"LICENSE", "NOTICE"}
    assert listed == files and len(files) == 11
    assert "Apache License" in (data / "LICENSE").read_text(encoding="utf-8")
    notice = (data / "NOTICE").read_text(encoding="utf-8")
    assert all(f"{name} (" in notice for name in files)


@pytest.mark.parametrize("name, side, options, expected", RECORDINGS,
                         ids=[f"{r[0]}-{r[1]}-{len(r[2])}" for r in RECORDINGS])
def test_public_recordings_are_read_or_refused_in_one_line(data, name, side, options,
                                                           expected):
    path = data / name
    try:
        got = load_measured(path, side, SEG.shoulder_girdle, SEG.reach, **options)
    except MeasuredFileError as exc:
        message = str(exc)
        assert expected[0] == "refused", message
        assert "\n" not in message and message.startswith(f"{name}: ")
        assert expected[1] in message
        return
    assert expected[0] == "read"
    _kind, frames, wrist_markers, how = expected
    assert got.frames == frames and got.markers["wrist"] == wrist_markers
    assert how in got.frame["heading_from"]
    assert len(got.points) > 0.5 * frames and np.all(np.isfinite(got.points))


def test_what_the_public_recordings_say_of_themselves(data):
    """Systems, units, vertical axes and claims as the files hold them. OptiTrack numbers
    its frames from 0 (header frames 0-299, POINT:FRAMES 300): 300 frames, not the 301
    that POINT:FRAMES read as a last frame's number gave, the last one the block padding."""
    vicon = read_recording(data / "vicon_nexus_upper_limb.c3d", {"Daphnee:STYLr"})
    assert vicon.system == "Vicon Vicon Nexus" and vicon.up == "+Z" and vicon.units == "mm"
    assert vicon.claimed_frames == 580 and vicon.frames == 120  # cut: the bytes say 120
    racing = read_recording(data / "optotrak_ezc3d_racing.c3d", {"AcromionR"})
    assert racing.up is None and racing.units == "m"
    comma = read_recording(data / "pyomeca_comma.trc", {"STYLr"})
    assert comma.claimed_frames == 652 and comma.frames == 93
    opencap = read_recording(data / "opencap_squats.trc", {"RWrist"})
    assert opencap.units == "m" and opencap.up == "+Y"
    blanks = read_recording(data / "opensim_blanks.trc", {"C7"})
    assert np.isnan(blanks.markers[blanks.labels.index("C7")]).all()
    optitrack = read_recording(data / "optitrack_walking.c3d", {"Knee_Marker1"})
    assert optitrack.frames == optitrack.claimed_frames == 300
    assert np.isfinite(optitrack.markers[optitrack.labels.index("Knee_Marker1")][-1]).all()


def test_a_visit_keeps_the_frame_and_marker_error_of_its_recording(tmp_path, wrist):
    """record_of keeps how the points were placed; reach_of gives the marker error back to
    the tolerance; older records without the fields still read; bad ones are refused."""
    from awsapp.measured.record import reach_of, record_of
    from awsapp.records.measured_data import MeasuredDataError, check_measured

    path = tmp_path / "lab.c3d"
    subject_c3d(path, wrist, 70.0)
    placed = load(path)
    placed.marker_error_cm = 0.25
    record = record_of(path, placed, placed.markers["wrist"], "LSHO")
    assert record["frame"].startswith("up +Z (POINT:Y_SCREEN is '+Z'); facing 70°")
    assert record["marker_error_mm"] == 2.5
    back = reach_of(check_measured(json.loads(json.dumps(record)), "measured"))
    assert back.marker_error_cm == 0.25 and back.frame["text"] == record["frame"]
    old = {k: v for k, v in record.items() if k not in ("frame", "marker_error_mm")}
    assert "frame" not in check_measured(old, "measured")
    for key, bad in (("frame", "x" * 401), ("frame", 3), ("marker_error_mm", -1.0),
                     ("marker_error_mm", float("nan")), ("marker_error_mm", True)):
        with pytest.raises(MeasuredDataError, match=f"measured.{key}: must be null"):
            check_measured({**record, key: bad}, "measured")
