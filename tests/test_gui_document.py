"""Issue 25: the patient document leads, the window only shows and edits it.

Each test is one of the defects the issue lists, met where a therapist meets it: a stored
patient opened in the window, one field typed, the autosave that follows, and what the
database then holds, field by field.
"""

from __future__ import annotations

import dataclasses
import datetime as dt
import json

from PySide6.QtCore import Qt
from PySide6.QtWidgets import QFileDialog, QMessageBox

from awsapp.gui import questions
from awsapp.records import aws_file
from awsapp.records.patient import Patient, Visit
from awsapp.records.store import DatabaseError
from tests.gui_support import close_window, focus, make_window

ROW = dict(flexion=100.0, retroflexion=40.0, abduction=90.0, adduction=10.0,
           external_rotation=45.0, internal_rotation=50.0)


def noted_patient() -> Patient:
    """Everything the sheet had no cell for: visit notes, the healthy row's date and notes,
    a visit with only a date and a note."""
    return Patient(
        name="Ana Novak", height_cm=180.0, side="left",
        visits=[Visit(date=dt.date(2024, 3, 1), notes="after the operation; pain at 60°",
                      **ROW),
                Visit(date=dt.date(2024, 4, 2), notes="did not come: flu")],
        healthy=Visit(date=dt.date(2024, 3, 1), notes="measured standing",
                      **dict(ROW, flexion=170.0)))


def _open_stored(qtbot, db, patient: Patient):
    """The stored patient (a copy of its own: the window may change what it shows) and a
    window on it."""
    db.save_patient(patient)
    return db.load_patient(patient.id), make_window(qtbot, db.load_patient(patient.id), db=db)


def _type_at_end(qtbot, edit, text: str) -> None:
    focus(qtbot, edit)
    edit.end(False)
    qtbot.keyClicks(edit, text)
    qtbot.keyClick(edit, Qt.Key.Key_Tab)  # the field is done: autosave


def _same_but_name(stored: Patient, before: Patient, name: str) -> None:
    assert stored.name == name
    for field in dataclasses.fields(Patient):
        if field.name not in ("name", "revision"):
            assert getattr(stored, field.name) == getattr(before, field.name), field.name


def test_notes_and_the_healthy_rows_date_survive_an_autosave(qtbot, db):
    before, w = _open_stored(qtbot, db, noted_patient())
    try:
        _type_at_end(qtbot, w.header.name, "x")
        _same_but_name(db.load_patient(before.id), before, "Ana Novakx")
    finally:
        close_window(w)


def test_the_sheet_shows_notes_the_healthy_date_and_a_date_only_visit(qtbot, db):
    before, w = _open_stored(qtbot, db, noted_patient())
    try:
        first, only_dated, healthy = w.table.visits[0], w.table.visits[1], w.table.healthy
        assert first.notes.text() == "after the operation; pain at 60°"
        assert first.notes.toolTip().endswith("after the operation; pain at 60°")
        assert only_dated.date.value() == dt.date(2024, 4, 2)
        assert only_dated.notes.text() == "did not come: flu"
        assert healthy.date.value() == dt.date(2024, 3, 1)
        assert healthy.notes.text() == "measured standing"
    finally:
        close_window(w)


def test_a_date_typed_into_an_empty_row_is_stored(qtbot, db_window, db):
    w = db_window
    _type_at_end(qtbot, w.header.name, "Eva Kranjc")
    _type_at_end(qtbot, w.table.visits[0].date, "3.4.2024")
    [summary] = db.list_patients()
    assert db.load_patient(summary.id).visits == [Visit(date=dt.date(2024, 4, 3))]


def test_a_note_typed_into_a_visit_row_is_stored(qtbot, db_window, db):
    w = db_window
    _type_at_end(qtbot, w.header.name, "Eva Kranjc")
    _type_at_end(qtbot, w.table.visits[0].notes, "phoned: comes next week")
    [summary] = db.list_patients()
    [visit] = db.load_patient(summary.id).visits
    assert visit.notes == "phoned: comes next week" and visit.is_empty()


def test_a_value_is_stored_as_it_is_not_as_it_is_shown(qtbot, db):
    patient = noted_patient()
    patient.visits[0].flexion = 65.1234567
    patient.height_cm = 172.33333333333334
    before, w = _open_stored(qtbot, db, patient)
    try:
        assert w.table.visits[0].edits["flexion"].text() == "65.1234567"
        _type_at_end(qtbot, w.header.name, "x")
        stored = db.load_patient(before.id)
        assert stored.visits[0].flexion == 65.1234567
        assert stored.height_cm == 172.33333333333334
    finally:
        close_window(w)


def test_a_decimal_comma_is_the_number_it_names(qtbot, db_window, db):
    w = db_window
    _type_at_end(qtbot, w.header.name, "Eva Kranjc")
    focus(qtbot, w.arm.height)
    w.arm.height.selectAll()
    qtbot.keyClicks(w.arm.height, "172,5")
    qtbot.keyClick(w.arm.height, Qt.Key.Key_Tab)
    [summary] = db.list_patients()
    stored = db.load_patient(summary.id)
    assert stored.height_cm == 172.5 and stored.typed == {}
    assert w.arm.height.text() == "172,5"  # the cell keeps what was typed


def _warnings(monkeypatch) -> list[str]:
    shown: list[str] = []
    monkeypatch.setattr(QMessageBox, "warning",
                        lambda _parent, _title, text: shown.append(text))
    return shown


def test_a_file_with_a_lone_surrogate_is_refused_and_nothing_changes(qtbot, db, tmp_path,
                                                                     monkeypatch):
    before, w = _open_stored(qtbot, db, noted_patient())
    try:
        text = aws_file.dumps(Patient(name="Eve", side="right"))
        path = tmp_path / "surrogate.aws"
        path.write_text(text.replace('"Eve"', '"Eve \\ud800"'), encoding="utf-8")
        shown = _warnings(monkeypatch)
        assert not w.open_file(path)
        assert len(shown) == 1 and "surrogate.aws" in shown[0]
        assert "\n" not in shown[0].split("Details: ")[1]  # the reason in one line
        assert w.patient.uuid == before.uuid and w.header.name.text() == "Ana Novak"
        assert [p.id for p in db.list_patients()] == [before.id]
        _type_at_end(qtbot, w.header.name, "x")  # the next save is this patient's, whole
        _same_but_name(db.load_patient(before.id), before, "Ana Novakx")
    finally:
        close_window(w)


def test_a_failed_update_from_a_file_leaves_session_and_window_as_they_were(
        qtbot, db, tmp_path, monkeypatch):
    other = Patient(name="Bor Zupan", height_cm=170.0, side="right",
                    visits=[Visit(date=dt.date(2024, 1, 5), **ROW)])
    db.save_patient(other)
    path = tmp_path / "bor.aws"
    changed = db.load_patient(other.id)
    changed.visits[0].flexion = 120.0
    aws_file.save_patient(changed, path)
    before, w = _open_stored(qtbot, db, noted_patient())
    try:
        monkeypatch.setattr(questions, "file_changed", lambda *_args: "update")

        def refuse(*_args, **_kw):
            raise DatabaseError("The patient could not be saved: the disk is full.")

        monkeypatch.setattr(db, "update_from", refuse)
        shown = _warnings(monkeypatch)
        assert not w.open_file(path)
        assert shown and "the disk is full" in shown[0]
        assert w.patient.uuid == before.uuid and w.header.name.text() == "Ana Novak"
        assert not w.session.dirty and w.session.problem is None
        _type_at_end(qtbot, w.header.name, "x")
        _same_but_name(db.load_patient(before.id), before, "Ana Novakx")
        assert db.load_patient(other.id).visits[0].flexion == 100.0
    finally:
        close_window(w)


def test_a_file_with_a_number_too_large_for_a_float_is_refused(qtbot, db_window, tmp_path,
                                                               monkeypatch):
    doc = json.loads(aws_file.dumps(Patient(name="Eve", side="right")))
    doc["patient"]["height_cm"] = 10 ** 400
    path = tmp_path / "huge.aws"
    path.write_text(json.dumps(doc), encoding="utf-8")
    shown = _warnings(monkeypatch)
    assert not db_window.open_file(path)
    assert shown and "height_cm" in shown[0]


def test_a_height_of_1e400_stays_typed_with_its_reason(qtbot, db_window, db):
    w = db_window
    _type_at_end(qtbot, w.header.name, "Eva Kranjc")
    focus(qtbot, w.arm.height)
    w.arm.height.selectAll()
    qtbot.keyClicks(w.arm.height, "1e400")
    qtbot.keyClick(w.arm.height, Qt.Key.Key_Tab)
    assert w.arm.height.error == "Height is not a finite number"
    [summary] = db.list_patients()
    stored = db.load_patient(summary.id)
    assert stored.height_cm is None and stored.typed == {"height_cm": "1e400"}


def test_brackets_in_a_name_or_a_note_are_written_as_typed(qtbot, db, tmp_path,
                                                           monkeypatch):
    """A name with "[1,  2]" was rewritten on writing, and the file then imported as a
    second patient."""
    before, w = _open_stored(qtbot, db, noted_patient())
    try:
        _type_at_end(qtbot, w.header.name, " [1,  2]")
        _type_at_end(qtbot, w.table.visits[0].notes, " [3,   4.5]")
        path = tmp_path / "brackets.aws"
        monkeypatch.setattr(QFileDialog, "getSaveFileName",
                            lambda *_args, **_kw: (str(path), ""))
        assert w.save_patient_file()
        back = aws_file.load_patient(path)
        assert back.name == "Ana Novak [1,  2]"
        assert back.visits[0].notes == "after the operation; pain at 60° [3,   4.5]"
        asked = []
        monkeypatch.setattr(questions, "file_changed", lambda *a: asked.append(a) or "both")
        assert w.open_file(path)
        assert asked == [] and [p.id for p in db.list_patients()] == [before.id]
    finally:
        close_window(w)
