"""The .aws file: round trips, the schema, permissions, atomic writes and every bad file."""

from __future__ import annotations

import json
import os
import pickle
import stat

import pytest

from awsapp.engine.inputs import InputError
from awsapp.paths import resource
from awsapp.records import aws_file
from awsapp.records.aws_file import PatientFileError, load_patient, save_patient
from awsapp.records.demo import demo_patient
from tests.records_samples import tricky_patient, typed_patient


def _doc() -> dict:
    return aws_file.to_document(tricky_patient())


def _write(tmp_path, doc, name="p.aws"):
    path = tmp_path / name
    path.write_text(json.dumps(doc, ensure_ascii=False), encoding="utf-8")
    return path


def test_round_trip_loses_nothing(tmp_path):
    patient = tricky_patient()
    save_patient(patient, tmp_path / "p.aws")
    back = load_patient(tmp_path / "p.aws")
    assert back == patient
    assert back.visits[0].notes == patient.visits[0].notes
    assert back.visits[1].flexion is None and back.healthy.date is None


def test_demo_round_trip_and_readable_json(tmp_path):
    save_patient(demo_patient(), tmp_path / "demo.aws")
    text = (tmp_path / "demo.aws").read_text(encoding="utf-8")
    doc = json.loads(text)
    assert doc["format"] == "aws-patient" and doc["version"] == aws_file.VERSION == 5
    assert doc["patient"]["visits"][0]["flexion"] == 65  # written as typed, not 65.0
    assert "Lenarčič" in text  # UTF-8, not \u escapes
    assert load_patient(tmp_path / "demo.aws") == demo_patient()


def test_file_is_private_and_write_is_atomic(tmp_path, monkeypatch):
    path = tmp_path / "p.aws"
    save_patient(demo_patient(), path)
    assert stat.S_IMODE(os.stat(path).st_mode) == 0o600
    before = path.read_bytes()

    def crash(*args):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(aws_file.os, "replace", crash)
    with pytest.raises(OSError):
        save_patient(tricky_patient(), path)
    assert path.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == ["p.aws"]  # no temporary file left


def test_schema_matches_the_loader():
    schema = json.loads(resource("schema", "aws-patient-5.schema.json").read_text())
    defs = schema["$defs"]
    assert set(schema["properties"]) == aws_file._TOP_KEYS
    assert set(defs["patient"]["properties"]) == aws_file._PATIENT_KEYS
    assert set(defs["row"]["properties"]) == aws_file._VISIT_KEYS
    assert defs["patient"]["properties"]["visits"]["maxItems"] == aws_file.MAX_VISITS
    assert (defs["angle"]["minimum"], defs["angle"]["maximum"]) == \
        aws_file.ANGLE_RANGE["flexion"]
    ext = defs["row"]["properties"]["elbow_extension"]
    assert (ext["minimum"], ext["maximum"]) == aws_file.ANGLE_RANGE["elbow_extension"]
    height = defs["patient"]["properties"]["height_cm"]
    assert (height["minimum"], height["maximum"]) == aws_file.HEIGHT_RANGE_CM
    assert (defs["segment"]["minimum"], defs["segment"]["maximum"]) == \
        aws_file.SEGMENT_RANGE_CM
    assert defs["text"]["maxLength"] == aws_file.MAX_TEXT
    assert defs["notes"]["maxLength"] == aws_file.MAX_NOTES


def _set(doc, dotted, value):
    target = doc
    keys = dotted.split(".")
    for key in keys[:-1]:
        target = target[int(key)] if isinstance(target, list) else target[key]
    last = keys[-1]
    target[int(last) if isinstance(target, list) else last] = value
    return doc


BAD_VALUES = [
    ("version", 6, "newer AWS (file version 6)"),
    ("patient.reference", "both", "patient.reference: must be 'healthy' or 'normal'"),
    ("version", "1", "version must be a whole number"),
    ("format", "aws-report", "not an AWS patient file (format is 'aws-report'"),
    ("patient.side", "both", "patient.side: must be 'left' or 'right'"),
    ("patient.height_cm", "180", "patient.height_cm: must be a number or null, not text"),
    ("patient.height_cm", 0, "patient.height_cm: 0 is outside 1 to 300"),
    ("patient.name", 42, "patient.name: must be text, not a number"),
    ("patient.birth_date", "14.12.2026", "patient.birth_date: must be an ISO 8601 date"),
    ("patient.birth_date", "2023-02-29", "2023-02-29 is not a date in the calendar"),
    ("patient.birth_date", "1492-10-12", "year 1492 is outside 1800-2200"),
    ("patient.visits.0.flexion", True, "patient.visits[0].flexion: must be a number or null"),
    ("patient.visits.0.flexion", -5, "patient.visits[0].flexion: -5 is outside 0 to 360"),
    ("patient.visits.2.abduction", 1e300, "patient.visits[2].abduction: 1e+300 is outside"),
    ("patient.visits.0.mode", "lazy", "patient.visits[0].mode: must be 'active' or 'passive'"),
    ("patient.visits.0.shoe_size", 44, "patient.visits[0]: unknown field 'shoe_size'"),
    ("patient.visits.1", [1, 2], "patient.visits[1]: must be an object, not a list"),
    ("patient.visits", {"0": {}}, "patient.visits: must be a list, not an object"),
    ("patient.uuid", "not-a-uuid", "patient.uuid: must be a UUID"),
    ("patient.model", "savic", "patient.model: must be one of simplified, shoulder-complex"),
    ("patient.view_choice", {"rows": ["V1; DROP"], "compare": ["V1", "Vh"]},
     "patient.view_choice: 'rows' must be a list of row keys"),
    ("patient.view_choice", {"rows": [], "compare": ["V1"]},
     "patient.view_choice: 'compare' must be two row keys"),
    ("patient.view_choice", "V1", "patient.view_choice: must be null or an object"),
    ("patient.segments_cm.upper_arm_cm", 500, "segments_cm.upper_arm_cm: 500 is outside"),
    ("patient.notes", "x" * 100_001, "patient.notes: 100001 characters, more than 100000"),
    ("patient.healthy", "healthy", "patient.healthy: must be an object, not text"),
    ("patient", None, "patient: must be an object, not null"),
]


@pytest.mark.parametrize(("field", "value", "message"), BAD_VALUES,
                         ids=[f"{f}={str(v)[:12]}" for f, v, _ in BAD_VALUES])
def test_bad_values_are_refused_with_one_line(tmp_path, field, value, message):
    doc = _set(_doc(), field, value)
    path = tmp_path / "p.aws"
    path.write_text(json.dumps(doc), encoding="utf-8")
    with pytest.raises(PatientFileError) as info:
        load_patient(path)
    text = str(info.value)
    assert text.startswith("p.aws: ")
    assert message in text
    assert "\n" not in text and len(text) < 200


def test_too_many_visits(tmp_path):
    doc = _doc()
    doc["patient"]["visits"] = [{}] * (aws_file.MAX_VISITS + 1)
    with pytest.raises(PatientFileError, match="1001 visits, more than the 1000"):
        load_patient(_write(tmp_path, doc))


def test_missing_uuid(tmp_path):
    doc = _doc()
    del doc["patient"]["uuid"]
    with pytest.raises(PatientFileError, match="the field 'uuid' is missing"):
        load_patient(_write(tmp_path, doc))


BAD_TEXTS = [
    (b"", "the file is empty"),
    (b"not json at all", "not JSON (line 1, column 1"),
    (b"\xff\xfe{\x00", "not UTF-8 text"),
    (b"[1, 2, 3]", "the top level is not an object"),
    (pickle.dumps({"format": "aws-patient"}, protocol=0), "not JSON"),  # never unpickled
    (b'{"format": "aws-patient", "version": 1, "patient": {"uuid"', "cut off (truncated"),
    (b'{"format": "aws-patient", "format": "aws-patient"}', "'format' appears twice"),
    (b'{"format": "aws-patient", "version": NaN}', "NaN is not a number"),
    (b'{"format": "aws-patient", "version": 1, "x": -Infinity}', "-Infinity is not a number"),
    (b"[" * 100_000 + b"]" * 100_000, "nested too deeply"),
    (b'{"format": "aws-patient", "version": ' + b"9" * 5000 + b"}", "a number is too long"),
]


@pytest.mark.parametrize(("data", "message"), BAD_TEXTS, ids=[m for _, m in BAD_TEXTS])
def test_broken_files_are_refused(tmp_path, data, message):
    path = tmp_path / "p.aws"
    path.write_bytes(data)
    with pytest.raises(PatientFileError, match=message.replace("(", r"\(")):
        load_patient(path)


def test_every_truncation_is_refused(tmp_path):
    data = aws_file.dumps(tricky_patient()).encode("utf-8")
    path = tmp_path / "p.aws"
    for cut in range(1, len(data) - 2, 7):
        path.write_bytes(data[:cut])
        with pytest.raises(PatientFileError, match="cut off|not UTF-8"):
            load_patient(path)


def test_oversized_file_is_refused_before_reading(tmp_path, monkeypatch):
    path = tmp_path / "big.aws"
    with open(path, "wb") as fh:  # sparse: 6 MB on paper, nothing on disk
        fh.truncate(6 * 1024 * 1024)
    opened = []
    monkeypatch.setattr("builtins.open", lambda *a, **k: opened.append(a) or 1 / 0)
    with pytest.raises(PatientFileError, match="larger than the 5 MB"):
        load_patient(path)
    assert opened == []


def test_not_a_file(tmp_path):
    with pytest.raises(PatientFileError, match="not a regular file"):
        load_patient(tmp_path)
    with pytest.raises(PatientFileError, match="cannot read it"):
        load_patient(tmp_path / "missing.aws")
    fifo = tmp_path / "pipe.aws"
    os.mkfifo(fifo)
    with pytest.raises(PatientFileError, match="not a regular file"):
        load_patient(fifo)


def test_saving_an_invalid_patient_refuses_and_keeps_the_old_file(tmp_path):
    path = tmp_path / "p.aws"
    save_patient(demo_patient(), path)
    bad = demo_patient()
    bad.visits[0].date = "2002-07-04"  # a string where a date belongs
    with pytest.raises(aws_file.PatientDataError, match=r"visits\[0\].date: must be a date"):
        save_patient(bad, path)
    assert load_patient(path) == demo_patient()


def test_version_1_files_load_with_the_healthy_reference(tmp_path):
    """Files written before `reference` existed keep meaning what they meant."""
    doc = aws_file.to_document(tricky_patient())
    doc["version"] = 1
    del doc["patient"]["reference"]
    path = tmp_path / "old.aws"
    path.write_text(json.dumps(doc), encoding="utf-8")
    loaded = load_patient(path)
    assert loaded.reference == "healthy"
    assert loaded.visits == tricky_patient().visits


def test_version_2_files_load_as_the_simplified_model_with_the_sheet_leading(tmp_path):
    """Files written before `model` existed were computed with the simplified model (the
    only one the window had), and their view followed the sheet."""
    doc = aws_file.to_document(tricky_patient())
    doc["version"] = 2
    del doc["patient"]["model"], doc["patient"]["view_choice"]
    path = tmp_path / "v2.aws"
    path.write_text(json.dumps(doc), encoding="utf-8")
    loaded = load_patient(path)
    assert loaded.model == "simplified" and loaded.view_choice is None
    assert loaded.reference == "normal" and loaded.visits == tricky_patient().visits


def test_typed_cells_round_trip_and_count_as_missing_for_the_engine(tmp_path):
    save_patient(typed_patient(), tmp_path / "typed.aws")
    patient = load_patient(tmp_path / "typed.aws")
    assert patient == typed_patient()
    patient.height_cm = 180.0
    patient.typed.pop("height_cm")
    with pytest.raises(InputError) as info:  # a kept "190" is no value, never a crash
        patient.visit_inputs(patient.visits[1])
    assert info.value.errors["flexion"] == "Fl. is empty"
    with pytest.raises(InputError):  # a healthy row of typed texts only is not valid
        patient.healthy_inputs()
    patient.healthy.typed.clear()
    assert patient.healthy_inputs() is None  # nothing typed: no healthy row
    assert patient.visit_inputs(patient.visits[0]).rom.flexion == 100


def test_measured_points_are_compact_and_a_too_large_file_is_not_written(tmp_path, monkeypatch):
    """A visit's 5000 measured points take under 200 kB (one line each), so twelve such
    visits still read back; a patient the reader would refuse as too large is never
    written, and says why."""
    import dataclasses

    import numpy as np

    from tests.records_samples import MEASURED

    rng = np.random.default_rng(4)
    points = np.round(rng.uniform(-70, 70, (5000, 3)), 2).tolist()
    measured = dict(MEASURED, points_cm=points, planes=None, frames=5000)
    patient = demo_patient()
    first = patient.visits[0]
    patient.visits = [dataclasses.replace(first, measured=measured) for _ in range(12)]
    one_visit = len(aws_file.dumps(dataclasses.replace(patient, visits=patient.visits[:1])))
    assert one_visit < 200_000
    path = tmp_path / "measured.aws"
    save_patient(patient, path)
    back = load_patient(path)
    assert back.visits[11].measured["points_cm"] == points
    monkeypatch.setattr(aws_file, "MAX_FILE_BYTES", 1_000_000)
    with pytest.raises(aws_file.PatientDataError, match="more than the 0 MB|nothing was written"):
        save_patient(patient, tmp_path / "big.aws")
    assert not (tmp_path / "big.aws").exists()
