"""Nothing typed is lost in the window: a failed save warns and retries, Close, New and Open
ask while edits are unsaved, two windows on one patient meet as a conflict, a .aws file
opened twice is one patient, the trash gives patients back, and print jobs leave nothing."""

from __future__ import annotations

import os
import sqlite3
import subprocess
import sys
from contextlib import contextmanager

import pytest
from PySide6.QtCore import QPoint, Qt
from PySide6.QtWidgets import QMessageBox

from awsapp.gui import i18n, questions, report_job
from awsapp.records import aws_file
from awsapp.records.database import Database
from awsapp.records.demo import demo_patient
from awsapp.records.patient import Patient, Visit
from awsapp.records.store import DatabaseError
from tests.gui_support import close_window, focus, make_window


def _full_disk(patient):
    raise DatabaseError("The patient could not be saved: the disk is full.")


def _answers(monkeypatch, name: str, *words: str) -> list:
    """Answer the window's question `name` with these words in turn; returns the asked."""
    asked, replies = [], list(words)

    def answer(_parent, *args):
        asked.append(args)
        return replies.pop(0)

    monkeypatch.setattr(questions, name, answer)
    return asked


def _type_name(qtbot, window, name: str) -> None:
    focus(qtbot, window.header.name)
    qtbot.keyClicks(window.header.name, name)
    qtbot.keyClick(window.header.name, Qt.Key.Key_Tab)


def test_a_failing_save_keeps_the_edits_warns_and_retries(qtbot, db_window, db, monkeypatch):
    w = db_window
    monkeypatch.setattr(db, "save_patient", _full_disk)
    _type_name(qtbot, w, "Ana Novak")
    assert w.windowTitle().startswith("NOT SAVED")
    assert w.save_warning.isVisible() and "the disk is full" in w.save_warning.text()
    assert w.header.name.text() == "Ana Novak"
    assert db.list_patients() == []
    monkeypatch.undo()  # the disk has room again: the next retry stores the edits
    w._retry.setInterval(20)
    qtbot.waitUntil(lambda: not w.save_warning.isVisible(), timeout=5000)
    assert not w.windowTitle().startswith("NOT SAVED")
    assert [s.name for s in db.list_patients()] == ["Ana Novak"]


def test_a_failed_save_says_why_in_the_windows_language(qtbot, db, monkeypatch):
    """sqlite's "disk is full", through the database's own wrapper (reported_as), shown in
    Slovenian in the status bar and in the question on closing; English elsewhere."""
    def full_disk():
        raise sqlite3.OperationalError("database or disk is full")

    i18n.install("sl")
    try:
        w = make_window(qtbot, Patient(height_cm=180.0, side="left"), db=db)
        monkeypatch.setattr(db, "_transaction", full_disk)
        with pytest.raises(DatabaseError) as raised:
            db.save_patient(Patient(name="X", height_cm=180.0, side="left"))
        assert str(raised.value) == "The patient could not be saved: the disk is full."
        _type_name(qtbot, w, "Ana Novak")
        assert w.save_warning.text() == "Ni shranjeno: disk je poln (poskušam znova)"
        asked = _answers(monkeypatch, "unsaved_edits", "discard")
        w.close()
        assert asked == [("disk je poln", False)] and not w.isVisible()
    finally:
        i18n.install("en")


def test_close_asks_while_a_save_fails_and_cancel_keeps_the_window(qtbot, db, monkeypatch):
    w = make_window(qtbot, Patient(height_cm=180.0, side="left"), db=db)
    monkeypatch.setattr(db, "save_patient", _full_disk)
    _type_name(qtbot, w, "Ana Novak")
    asked = _answers(monkeypatch, "unsaved_edits", "cancel", "retry", "discard")
    w.close()
    assert w.isVisible() and w.header.name.text() == "Ana Novak"
    assert "the disk is full" in asked[0][0]
    w.close()  # Save again fails again, then the therapist lets the edits go
    assert len(asked) == 3 and not w.isVisible()
    assert db.list_patients() == []


def test_new_and_open_ask_before_replacing_unsaved_edits(qtbot, db_window, db, monkeypatch,
                                                        tmp_path):
    w = db_window
    monkeypatch.setattr(db, "save_patient", _full_disk)
    _type_name(qtbot, w, "Ana Novak")
    asked = _answers(monkeypatch, "unsaved_edits", "cancel", "cancel")
    w.new_patient()
    assert w.header.name.text() == "Ana Novak"
    path = tmp_path / "demo.aws"
    aws_file.save_patient(demo_patient(), path)
    assert not w.open_file(path)
    assert w.header.name.text() == "Ana Novak" and len(asked) == 2

    written = tmp_path / "ana.aws"
    monkeypatch.setattr(w, "save_patient_file",
                        lambda: aws_file.save_patient(w.current_patient(), written) or True)
    _answers(monkeypatch, "unsaved_edits", "file")
    w.new_patient()  # saved to a file: the form may go
    assert w.header.name.text() == ""
    assert aws_file.load_patient(written).name == "Ana Novak"


@contextmanager
def _two_windows(qtbot, tmp_path):
    """Two program instances' windows on one patient of one database file: (the first
    database, the patient's id, its window, the second instance's window)."""
    path = tmp_path / "clinic.sqlite3"
    with Database(path) as first_db, Database(path) as second_db:
        patient_id = first_db.save_patient(Patient(
            name="Ana Novak", height_cm=170.0, side="left",
            visits=[Visit(flexion=100.0, retroflexion=40.0, abduction=90.0, adduction=10.0,
                          external_rotation=45.0, internal_rotation=50.0)]))
        one = make_window(qtbot, first_db.load_patient(patient_id), db=first_db)
        two = make_window(qtbot, second_db.load_patient(patient_id), db=second_db)
        yield first_db, patient_id, one, two


def test_two_windows_on_one_patient_meet_as_a_conflict(qtbot, tmp_path, monkeypatch):
    with _two_windows(qtbot, tmp_path) as (first_db, patient_id, one, two):
        try:
            _type_cell(qtbot, one.table.visits[0].edits["flexion"], "120")
            assert first_db.load_patient(patient_id).visits[0].flexion == 120.0
            asked = _answers(monkeypatch, "changed_meanwhile", "copy")
            _type_cell(qtbot, two.table.visits[0].edits["abduction"], "95")
            qtbot.waitUntil(lambda: bool(asked), timeout=5000)
            qtbot.waitUntil(lambda: two.patient.id != patient_id, timeout=5000)
            stored = first_db.load_patient(patient_id)
            assert (stored.visits[0].flexion, stored.visits[0].abduction) == (120.0, 90.0)
            copy = first_db.load_patient(two.patient.id)
            assert (copy.visits[0].flexion, copy.visits[0].abduction) == (100.0, 95.0)
            assert not two.save_warning.isVisible()

            asked = _answers(monkeypatch, "changed_meanwhile", "reload")
            _type_cell(qtbot, one.table.visits[0].edits["adduction"], "15")
            two_again = make_window(qtbot, two.db.load_patient(patient_id), db=two.db)
            _type_cell(qtbot, one.table.visits[0].edits["adduction"], "20")
            _type_cell(qtbot, two_again.table.visits[0].edits["internal_rotation"], "55")
            qtbot.waitUntil(lambda: bool(asked), timeout=5000)
            qtbot.waitUntil(lambda: two_again.table.visits[0].edits["adduction"].text()
                            == "20", timeout=5000)
            assert two_again.table.visits[0].edits["internal_rotation"].text() == "50"
            assert not two_again.session.dirty
            close_window(two_again)
        finally:
            close_window(one)
            close_window(two)


def _type_cell(qtbot, edit, text: str) -> None:
    """Type into a cell of one of several windows: that window comes to the front first."""
    window = edit.window()
    window.activateWindow()
    qtbot.waitUntil(window.isActiveWindow)
    focus(qtbot, edit)
    edit.selectAll()
    qtbot.keyClicks(edit, text)
    qtbot.keyClick(edit, Qt.Key.Key_Tab)


def test_opening_a_file_twice_gives_one_patient_and_a_changed_one_asks(
        qtbot, db_window, db, tmp_path, monkeypatch):
    w = db_window
    path = tmp_path / "demo.aws"
    aws_file.save_patient(demo_patient(), path)
    assert w.open_file(path) and w.open_file(path)
    [summary] = db.list_patients()
    assert w.patient.id == summary.id

    changed = demo_patient()
    changed.visits[0].flexion = 70.0
    aws_file.save_patient(changed, path)
    asked = _answers(monkeypatch, "file_changed", "update", "both")
    assert w.open_file(path)
    assert len(db.list_patients()) == 1 and w.patient.id == summary.id
    assert db.load_patient(summary.id).visits[0].flexion == 70.0
    assert w.table.visits[0].edits["flexion"].text() == "70"
    changed.visits[0].flexion = 75.0
    aws_file.save_patient(changed, path)
    assert w.open_file(path)
    assert len(db.list_patients()) == 2 and w.patient.id != summary.id
    assert asked[0][1] == "demo.aws"


def test_the_trash_gives_a_deleted_patient_back(qtbot, db_window, db):
    from awsapp.gui.trash import DeletedPatientsDialog

    kept = db.save_patient(Patient(name="Berta Kos", side="right", height_cm=165.0))
    db.delete_patient(kept)
    assert db.list_patients() == []
    assert db_window.act_trash.isEnabled()
    dialog = DeletedPatientsDialog(db, db_window)
    qtbot.addWidget(dialog)
    dialog.show()
    assert dialog.list.count() == 1 and "Berta Kos" in dialog.list.item(0).text()
    qtbot.mouseClick(dialog.restore_button, Qt.MouseButton.LeftButton)
    assert [s.name for s in db.list_patients()] == ["Berta Kos"]
    assert dialog.list.count() == 0 and dialog.restored == [kept]


def test_delete_in_the_open_list_moves_to_the_trash(qtbot, db, monkeypatch):
    from awsapp.gui import patients

    current = db.save_patient(Patient(name="Ana Novak", side="left", height_cm=170.0))
    other = db.save_patient(Patient(name="Berta Kos", side="right", height_cm=165.0))
    dialog = patients.PatientListDialog(db, current_id=current)
    qtbot.addWidget(dialog)
    dialog.show()
    names = [dialog.list.item(i).text() for i in range(dialog.list.count())]
    dialog.list.setCurrentRow(next(i for i, n in enumerate(names) if "Ana Novak" in n))
    assert not dialog.delete_button.isEnabled()  # the window's own patient stays
    dialog.list.setCurrentRow(next(i for i, n in enumerate(names) if "Berta Kos" in n))
    monkeypatch.setattr(patients.QMessageBox, "question",
                        lambda *args: patients.QMessageBox.StandardButton.Yes)
    qtbot.mouseClick(dialog.delete_button, Qt.MouseButton.LeftButton, pos=QPoint(8, 8))
    assert [s.id for s in db.list_deleted()] == [other]
    assert [s.id for s in db.list_patients()] == [current]


def test_a_report_process_that_cannot_start_says_so_and_print_works_again(
        qtbot, window, monkeypatch, tmp_path):
    monkeypatch.setattr(report_job.tempfile, "tempdir", str(tmp_path))
    monkeypatch.setattr(report_job.sys, "executable", str(tmp_path / "no-such-python"))
    warnings = []
    monkeypatch.setattr(QMessageBox, "warning",
                        lambda _parent, _title, text: warnings.append(text))
    window.print_report()
    qtbot.waitUntil(lambda: bool(warnings), timeout=10_000)
    assert warnings[0].startswith("The report could not be made: ")
    assert window.act_print.isEnabled() and not window.report.is_running()
    assert list(tmp_path.glob("aws-print-*")) == []  # the patient's data went with it


def test_print_folders_of_a_program_that_died_are_removed_at_start(tmp_path):
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True, check=True)
    left = tmp_path / "aws-print-left"
    left.mkdir()
    (left / "owner.pid").write_text(dead.stdout.strip())
    (left / "patient.aws").write_text("{}")
    ours = tmp_path / "aws-print-ours"
    ours.mkdir()
    (ours / "owner.pid").write_text(str(os.getpid()))
    old = tmp_path / "aws-print-old"
    old.mkdir()
    os.utime(old, (0, 0))
    other = tmp_path / "not-ours"
    other.mkdir()
    assert report_job.remove_stale_folders(tmp_path) == 2
    assert sorted(p.name for p in tmp_path.iterdir()) == ["aws-print-ours", "not-ours"]


def test_what_is_typed_after_a_conflict_goes_into_the_copy(qtbot, tmp_path, monkeypatch):
    with _two_windows(qtbot, tmp_path) as (first_db, patient_id, one, two):
        try:
            _type_cell(qtbot, one.table.visits[0].edits["flexion"], "120")
            asked = _answers(monkeypatch, "changed_meanwhile", "later")
            _type_cell(qtbot, two.table.visits[0].edits["abduction"], "95")
            qtbot.waitUntil(lambda: bool(asked), timeout=5000)
            assert two.save_warning.text() == "Not saved: changed meanwhile elsewhere"
            _type_cell(qtbot, two.table.visits[0].edits["adduction"], "15")  # decided later
            _answers(monkeypatch, "unsaved_edits", "copy")
            two.close()
            assert not two.isVisible()
            [copy] = [s for s in first_db.list_patients() if s.id != patient_id]
            stored = first_db.load_patient(copy.id).visits[0]
            assert (stored.flexion, stored.abduction, stored.adduction) == (100.0, 95.0, 15.0)
            assert first_db.load_patient(patient_id).visits[0].flexion == 120.0
        finally:
            close_window(one)
