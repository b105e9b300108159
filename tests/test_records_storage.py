"""One storage suite, two backends: every test here runs against the laptop's SQLite file and
against the clinic's PostgreSQL server (as a therapist's role), through the `storage` fixture
(conftest.py). What only one backend has (backups, PRAGMAs, roles, the audit) is tested in
test_records_database.py, test_records_safety.py and test_records_server.py."""

from __future__ import annotations

import datetime as dt

import pytest

from awsapp.records import aws_file
from awsapp.records.database import Database
from awsapp.records.demo import demo_patient
from awsapp.records.patient import Patient, Visit
from awsapp.records.storage import open_storage
from awsapp.records.store import (
    Change,
    DatabaseError,
    FileMatch,
    PatientDeletedError,
    StaleRevisionError,
    UnknownPatientError,
)
from tests.records_samples import tricky_patient, typed_patient


def _again(db):
    """A second window or program on the same storage."""
    return open_storage(db.path if isinstance(db, Database) else db.url)


def _everything(db) -> list:
    """Every patient as stored, trash included, and the change numbers: to show that a
    refused change changed nothing."""
    ids = sorted(s.id for s in db.list_patients() + db.list_deleted())
    return [db.load_patient(i) for i in ids] + [db.changes_since(0)]


def _age_in_trash(db, patient_id: int, days: float) -> None:
    """Move a patient's deletion that many days back (as if deleted then)."""
    when = dt.datetime.now(dt.UTC) - dt.timedelta(days=days)
    if isinstance(db, Database):
        db._conn.execute("UPDATE patients SET deleted_at = ? WHERE id = ?",
                         (when.strftime("%Y-%m-%dT%H:%M:%S.%fZ"), patient_id))
    else:
        db._conn.execute("UPDATE patients SET deleted_at = %s WHERE id = %s",
                         (when, patient_id))


def _visit_rows(db, patient_id: int) -> int:
    """How many visit rows the patient has in the table (0 once purged: they went too)."""
    mark = "?" if isinstance(db, Database) else "%s"
    return db._conn.execute(f"SELECT COUNT(*) FROM visits WHERE patient_id = {mark}",
                            (patient_id,)).fetchone()[0]


def _file(tmp_path, name, patient):
    path = tmp_path / name
    aws_file.save_patient(patient, path)
    return path


def test_round_trip_of_tricky_and_typed_patients(storage, tmp_path):
    for sample in (tricky_patient, typed_patient):
        form = sample()
        pid = storage.save_patient(form)
        assert form.id == pid and form.revision == 1
        back = storage.load_patient(pid)
        assert back == form and back.revision == 1
        assert back.typed == sample().typed and back.visits[1].typed == sample().visits[1].typed
        storage.export_file(pid, tmp_path / f"{pid}.aws")
        again = aws_file.load_patient(tmp_path / f"{pid}.aws")
        again.id = pid
        assert again == form
    back = storage.load_patient(storage.list_patients("čebašek")[0].id)
    assert back.name == "Čebašek Žiga Šušteršič" and back.birth_date == dt.date(1900, 2, 28)
    assert back.visits[0].date == dt.date(2024, 2, 29) and back.visits[1].date is None
    assert back.notes.endswith("\r\nCRLF line") and back.view_choice == tricky_patient().view_choice
    assert back.segments_cm == tricky_patient().segments_cm and back.model == "shoulder-complex"
    with pytest.raises(UnknownPatientError, match="no patient with id 9999"):
        storage.load_patient(9999)


def test_update_replaces_rows_and_keeps_the_id(storage):
    patient = demo_patient()
    pid = storage.save_patient(patient)
    patient.visits.append(Visit(date=dt.date(2002, 9, 1), flexion=150, notes="4th"))
    patient.visits[0].flexion = None
    patient.healthy = None
    patient.name = "V. D. (corrected)"
    assert storage.save_patient(patient) == pid and patient.revision == 2
    back = storage.load_patient(pid)
    assert back == patient and len(back.visits) == 4 and back.healthy is None
    assert back.revision == 2 and len(storage.list_patients()) == 1


def test_list_search_ignores_case_and_diacritics_and_orders_by_last_visit(storage):
    a = Patient(name="Čebašek Žiga", register_number="R-1", side="left",
                visits=[Visit(date=dt.date(2020, 1, 1))])
    b = Patient(name="Novak Ana", register_number="ŠT-77", side="right",
                visits=[Visit(date=dt.date(2019, 5, 5)), Visit(date=dt.date(2024, 2, 29))])
    c = Patient(name="Brez Obiska", side="left")  # no visit yet: last
    d = Patient(name="Ärger Zoe", side="left")  # no visit either: by folded name
    ids = [storage.save_patient(p) for p in (a, b, c, d)]
    rows = storage.list_patients()
    assert [r.id for r in rows] == [ids[1], ids[0], ids[3], ids[2]]
    assert rows[0].last_visit == dt.date(2024, 2, 29) and rows[2].last_visit is None
    assert rows[0].name == "Novak Ana" and rows[0].register_number == "ŠT-77"
    assert [r.id for r in storage.list_patients("cebasek")] == [ids[0]]  # no accents needed
    assert [r.id for r in storage.list_patients("ŽIGA")] == [ids[0]]
    assert [r.id for r in storage.list_patients("  st-7 ")] == [ids[1]]  # register number
    assert [r.id for r in storage.list_patients("arger")] == [ids[3]]
    assert storage.list_patients("nobody") == []
    assert storage.list_patients("100%") == [] and storage.list_patients("_") == []  # no LIKE


def test_a_save_from_an_older_revision_is_refused(storage):
    with _again(storage) as two:
        pid = storage.save_patient(tricky_patient())
        first, second = storage.load_patient(pid), two.load_patient(pid)
        first.notes = "typed in the first window"
        first.visits.append(Visit(date=dt.date(2025, 1, 2), flexion=100))
        second.notes = "typed in the second window"
        storage.save_patient(first)
        before = _everything(storage)
        with pytest.raises(StaleRevisionError, match="changed meanwhile") as caught:
            two.save_patient(second)
        assert (caught.value.patient_id, caught.value.expected, caught.value.stored) == \
            (pid, 1, 2)
        assert isinstance(caught.value, DatabaseError)
        assert _everything(storage) == before
        assert two.load_patient(pid) == first and second.revision == 1  # the form kept


def test_a_patient_deleted_meanwhile_is_neither_revived_nor_duplicated(storage):
    with _again(storage) as other:
        pid = storage.save_patient(demo_patient())
        form = storage.load_patient(pid)
        other.delete_patient(pid)
        form.notes = "typed after the other window deleted it"
        before = _everything(storage)
        with pytest.raises(PatientDeletedError, match="moved to the trash meanwhile") as caught:
            storage.save_patient(form)
        assert caught.value.patient_id == pid
        with pytest.raises(PatientDeletedError):
            storage.update_from(form, pid)
        assert _everything(storage) == before
        assert storage.list_patients() == [] and [s.id for s in storage.list_deleted()] == [pid]
        storage.restore_patient(pid)
        assert storage.save_patient(form) == pid and form.revision == 2
        assert storage.load_patient(pid).notes == form.notes


def test_trash_delete_restore_and_purge(storage):
    keep = storage.save_patient(demo_patient())
    gone = storage.save_patient(tricky_patient())
    storage.delete_patient(gone)
    assert [r.id for r in storage.list_patients()] == [keep]
    assert [r.id for r in storage.list_deleted()] == [gone]
    deleted_at = storage.list_deleted()[0].deleted_at
    assert dt.timedelta(0) <= dt.datetime.now(dt.UTC) - deleted_at < dt.timedelta(minutes=1)
    assert storage.load_patient(gone).revision == 1  # the trash keeps the revision
    assert storage.purge_deleted(older_than_days=30) == 0  # deleted just now: kept
    storage.restore_patient(gone)
    assert {r.id for r in storage.list_patients()} == {keep, gone}
    storage.delete_patient(gone)
    storage.delete_patient(keep)
    _age_in_trash(storage, gone, days=31)
    assert _visit_rows(storage, gone) == 3
    assert storage.purge_deleted(older_than_days=30) == 1  # a month in the trash: gone
    assert _visit_rows(storage, gone) == 0  # its rows went with it
    assert [r.id for r in storage.list_deleted()] == [keep]
    with pytest.raises(UnknownPatientError, match=f"no patient with id {gone}"):
        storage.load_patient(gone)
    assert storage.id_of_uuid(tricky_patient().uuid) is None
    with pytest.raises(UnknownPatientError):
        storage.delete_patient(9999)
    with pytest.raises(UnknownPatientError):
        storage.restore_patient(9999)
    patient = storage.load_patient(keep)
    storage.purge_deleted(older_than_days=0)
    patient.notes = "typed while another window purged it"
    new_id = storage.save_patient(patient)  # stored again, not lost
    assert storage.load_patient(new_id).notes == patient.notes


def test_match_file_new_same_changed(storage):
    patient = demo_patient()
    assert storage.match_file(patient) == FileMatch("new", None)
    pid = storage.save_patient(patient)
    assert storage.match_file(demo_patient()) == FileMatch("same", pid, 1)
    edited = demo_patient()
    edited.visits[0].flexion = 91.0
    assert storage.match_file(edited) == FileMatch("changed", pid, 1)
    storage.delete_patient(pid)
    # one file is one patient, also in the trash (issue 26)
    assert storage.match_file(demo_patient()) == FileMatch("trash", pid, 1)


def test_import_same_changed_copy_and_update(storage, tmp_path):
    first = storage.import_file(_file(tmp_path, "demo.aws", demo_patient()))
    assert storage.import_file(_file(tmp_path, "demo.aws", demo_patient())) == first
    assert storage.load_patient(first).revision == 1  # "same": not even saved again
    edited = demo_patient()
    edited.notes = "edited on the colleague's laptop"
    changed = _file(tmp_path, "changed.aws", edited)
    copy = storage.import_file(changed)  # the default, on_change="copy"
    assert copy != first
    assert storage.load_patient(copy).uuid != storage.load_patient(first).uuid
    assert storage.load_patient(first).notes == demo_patient().notes
    assert storage.import_file(changed, on_change="update") == first
    stored = storage.load_patient(first)
    assert stored.notes == "edited on the colleague's laptop" and stored.revision == 2
    assert stored.uuid == demo_patient().uuid and len(storage.list_patients()) == 2
    assert storage.import_file(changed, on_change="update") == first  # now "same"
    assert storage.load_patient(first).revision == 2
    with pytest.raises(ValueError, match="on_change must be"):
        storage.import_file(changed, on_change="merge")


def test_update_from_refuses_a_patient_saved_meanwhile_and_keeps_the_uuid(storage):
    pid = storage.save_patient(demo_patient())
    edited = tricky_patient()  # another uuid: update_from keeps the stored one
    match = FileMatch("changed", pid, 1)
    window = storage.load_patient(pid)
    window.notes = "typed in the window while the question was asked"
    storage.save_patient(window)
    before = _everything(storage)
    with pytest.raises(StaleRevisionError):
        storage.update_from(edited, match.patient_id, revision=match.revision)
    assert _everything(storage) == before
    assert storage.update_from(edited, pid) == pid  # without a revision: overwrite as asked
    assert edited.id == pid and edited.revision == 3 and edited.uuid == demo_patient().uuid
    stored = storage.load_patient(pid)
    assert stored.name == tricky_patient().name and stored.uuid == demo_patient().uuid
    with pytest.raises(UnknownPatientError):
        storage.update_from(edited, 9999)


def test_an_id_from_another_database_does_not_overwrite(storage, tmp_path):
    mine = storage.save_patient(tricky_patient())
    with Database(tmp_path / "other.sqlite3") as other:
        stranger = demo_patient()
        assert other.save_patient(stranger) == mine  # the same id number, another patient
    new_id = storage.save_patient(stranger)
    assert new_id != mine and stranger.id == new_id
    assert storage.load_patient(mine).name == "Čebašek Žiga Šušteršič"


def test_changes_since_lists_each_save_delete_and_restore_once(storage):
    assert storage.changes_since(0) == ([], 0)
    a, b = tricky_patient(), demo_patient()
    storage.save_patient(a)
    storage.save_patient(b)
    changes, seq = storage.changes_since(0)
    assert changes == [Change(a.uuid, 1, False), Change(b.uuid, 1, False)]
    assert storage.changes_since(seq) == ([], seq)  # nothing since: the same number back
    a.notes = "second save"
    storage.save_patient(a)
    storage.delete_patient(b.id)
    changes, after = storage.changes_since(seq)
    assert changes == [Change(a.uuid, 2, False), Change(b.uuid, 1, True)] and after > seq
    storage.restore_patient(b.id)
    storage.update_from(tricky_patient(), a.id)
    changes, last = storage.changes_since(after)
    assert changes == [Change(b.uuid, 1, False), Change(a.uuid, 3, False)] and last > after
    # a purge removes the patient holding the highest number: the next change still gets a
    # higher one (MAX + 1 would give a number a sync has already seen)
    storage.delete_patient(a.id)  # the number after `last`, then purged
    storage.purge_deleted(older_than_days=0)
    assert storage.changes_since(last) == ([], last)
    c = Patient(name="After the purge")
    storage.save_patient(c)
    changes, top = storage.changes_since(last)
    assert changes == [Change(c.uuid, 1, False)] and top > last + 1
    with pytest.raises(UnknownPatientError):
        storage.delete_patient(9999)
    assert storage.changes_since(last) == (changes, top)  # a refused change: no number


def test_id_of_uuid_includes_the_trash(storage):
    patient = demo_patient()
    pid = storage.save_patient(patient)
    assert storage.id_of_uuid(patient.uuid) == pid
    storage.delete_patient(pid)
    assert storage.id_of_uuid(patient.uuid) == pid
    assert storage.id_of_uuid("00000000-0000-4000-8000-000000000000") is None


def test_keep_uuid_refuses_to_store_a_copy(storage):
    pid = storage.save_patient(demo_patient())
    storage.save_patient(storage.load_patient(pid))  # revision 2
    pulled = demo_patient()  # the same uuid, no id: what a sync brings from elsewhere
    before = _everything(storage)
    with pytest.raises(StaleRevisionError) as caught:
        storage.save_patient(pulled, keep_uuid=True)
    assert (caught.value.patient_id, caught.value.expected, caught.value.stored) == (pid, 0, 2)
    assert _everything(storage) == before and pulled.id is None
    storage.delete_patient(pid)
    with pytest.raises(StaleRevisionError):  # in the trash: still not copied
        storage.save_patient(demo_patient(), keep_uuid=True)
    new = tricky_patient()
    new_id = storage.save_patient(new, keep_uuid=True)  # a new uuid is stored as it is
    assert storage.load_patient(new_id).uuid == tricky_patient().uuid and new.revision == 1
    copy = demo_patient()
    copy_id = storage.save_patient(copy)  # without keep_uuid: a copy, as before
    assert copy_id not in (pid, new_id) and copy.uuid != demo_patient().uuid
