"""The window's saving rules without a window (awsapp.records.session): a failed save keeps
the edits, a save made elsewhere is never overwritten, and a .aws file follows the same
identity rules as `awsapp import`."""

from __future__ import annotations

import datetime as dt

from awsapp.records import aws_file
from awsapp.records.database import Database
from awsapp.records.patient import Patient, Visit
from awsapp.records.session import PatientSession, SaveStatus
from awsapp.records.store import DatabaseError


def _patient(name="Ana Novak", flexion=100.0) -> Patient:
    return Patient(name=name, height_cm=170.0, side="left",
                   visits=[Visit(date=dt.date(2026, 3, 2), flexion=flexion, abduction=90.0)])


def test_an_untouched_new_sheet_is_not_saved(db):
    session = PatientSession(db)
    session.load(Patient())
    session.edited()
    assert session.save().status is SaveStatus.UNCHANGED
    assert db.list_patients() == []


def test_without_a_database_a_save_fails_with_the_reason(tmp_path):
    session = PatientSession(None, "the disk is not mounted")
    session.load(_patient())
    session.edited()
    result = session.save()
    assert result.status is SaveStatus.FAILED and not result.ok
    assert result.message == "the disk is not mounted"
    assert session.dirty and session.problem == "the disk is not mounted"


def test_a_failed_save_keeps_the_edits_and_a_retry_stores_them(db, monkeypatch):
    session = PatientSession(db)
    session.load(_patient())
    session.edited()

    def full_disk(patient):
        raise DatabaseError("The patient could not be saved: the disk is full.")

    monkeypatch.setattr(db, "save_patient", full_disk)
    result = session.save()
    assert result.status is SaveStatus.FAILED
    assert "disk is full" in result.message and session.dirty
    monkeypatch.undo()
    assert session.save().status is SaveStatus.SAVED
    assert not session.dirty and session.problem is None
    assert db.load_patient(session.patient.id).visits[0].flexion == 100.0


def test_two_sessions_on_one_patient_give_a_conflict_not_a_lost_update(tmp_path):
    path = tmp_path / "clinic.sqlite3"
    with Database(path) as one, Database(path) as two:
        first = PatientSession(one)
        first.load(_patient())
        first.edited()
        assert first.save().status is SaveStatus.SAVED
        second = PatientSession(two)
        second.load(two.load_patient(first.patient.id))
        first.patient.visits[0].flexion = 120.0  # the colleague's edit, saved first
        first.edited()
        assert first.save().status is SaveStatus.SAVED
        second.patient.visits[0].abduction = 95.0  # this form's edit, from the old revision
        second.edited()
        result = second.save()
        assert result.status is SaveStatus.CONFLICT and "changed meanwhile" in result.message
        stored = one.load_patient(first.patient.id)
        assert (stored.visits[0].flexion, stored.visits[0].abduction) == (120.0, 90.0)
        assert second.dirty and second.conflict

        kept = second.keep_copy()
        assert kept.status is SaveStatus.SAVED
        assert second.patient.id != first.patient.id
        assert len(one.list_patients()) == 2
        copy = one.load_patient(second.patient.id)
        assert (copy.visits[0].flexion, copy.visits[0].abduction) == (100.0, 95.0)


def test_reload_after_a_conflict_takes_the_stored_revision(tmp_path):
    path = tmp_path / "clinic.sqlite3"
    with Database(path) as one, Database(path) as two:
        one_id = one.save_patient(_patient())
        a, b = PatientSession(one), PatientSession(two)
        a.load(one.load_patient(one_id))
        b.load(two.load_patient(one_id))
        a.patient.notes = "seen by Dr. K."
        a.edited()
        a.save()
        b.patient.notes = "mine"
        b.edited()
        assert b.save().status is SaveStatus.CONFLICT
        assert b.reload().notes == "seen by Dr. K."
        assert not b.dirty and not b.conflict and b.patient.revision == a.patient.revision


def test_the_same_file_twice_gives_the_same_patient(db, tmp_path):
    path = tmp_path / "ana.aws"
    aws_file.save_patient(_patient(), path)
    session = PatientSession(db)
    for _ in range(2):
        patient, match = session.match_file(path)
        assert session.adopt_file(patient, match, update=False).ok
    assert [s.name for s in db.list_patients()] == ["Ana Novak"]
    assert match.kind == "same"


def test_a_changed_file_updates_the_patient_or_is_kept_beside_it(db, tmp_path):
    path = tmp_path / "ana.aws"
    original = _patient()
    aws_file.save_patient(original, path)
    session = PatientSession(db)
    session.adopt_file(*session.match_file(path), update=False)
    stored_id = session.patient.id
    aws_file.save_patient(_patient(flexion=130.0), path.with_name("b.aws"))
    changed = aws_file.load_patient(path.with_name("b.aws"))
    changed.uuid = original.uuid  # the colleague's newer copy of the same patient
    aws_file.save_patient(changed, path)

    patient, match = session.match_file(path)
    assert (match.kind, match.patient_id) == ("changed", stored_id)
    assert session.adopt_file(patient, match, update=True).ok
    assert session.patient.id == stored_id and len(db.list_patients()) == 1
    assert db.load_patient(stored_id).visits[0].flexion == 130.0

    changed.visits[0].flexion = 140.0
    aws_file.save_patient(changed, path)
    assert session.adopt_file(*session.match_file(path), update=False).ok
    assert session.patient.id != stored_id and len(db.list_patients()) == 2
    assert db.load_patient(stored_id).visits[0].flexion == 130.0
    assert db.load_patient(session.patient.id).visits[0].flexion == 140.0


def test_update_from_a_file_never_replaces_a_save_made_while_asking(tmp_path):
    path = tmp_path / "clinic.sqlite3"
    with Database(path) as here, Database(path) as elsewhere:
        stored_id = here.save_patient(_patient())
        sent = here.load_patient(stored_id)
        sent.notes = "the colleague's file"
        aws_file.save_patient(sent, tmp_path / "ana.aws")
        session = PatientSession(here)
        patient, match = session.match_file(tmp_path / "ana.aws")
        assert match.kind == "changed"
        meanwhile = elsewhere.load_patient(stored_id)  # saved while "Update?" is asked
        meanwhile.notes = "saved in the other window"
        elsewhere.save_patient(meanwhile)
        result = session.adopt_file(patient, match, update=True)
        assert result.status is SaveStatus.FAILED and "changed meanwhile" in result.message
        assert here.load_patient(stored_id).notes == "saved in the other window"
        assert session.dirty  # the file's version stays in the form, to be kept or dropped
