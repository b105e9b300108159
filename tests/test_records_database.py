"""The patient database: round trips, the list, the trash, import/export, migrations,
backups, permissions, and saves that fail half-way."""

from __future__ import annotations

import datetime as dt
import json
import os
import sqlite3
import stat

import pytest

from awsapp.records import aws_file, schema
from awsapp.records.aws_file import PatientDataError, PatientFileError
from awsapp.records.database import Database
from awsapp.records.demo import demo_patient
from awsapp.records.patient import Patient, Visit
from awsapp.records.store import Change, DatabaseError
from tests.records_samples import tricky_patient


@pytest.fixture
def db(tmp_path):
    database = Database(tmp_path / "db" / "aws.sqlite3")
    yield database
    database.close()


def _dump(database: Database) -> list:
    """Every row of every table, to show that something changed nothing."""
    conn = sqlite3.connect(database.path)
    try:
        return [conn.execute(f"SELECT * FROM {t} ORDER BY 1").fetchall()
                for t in ("patients", "visits", "healthy")]
    finally:
        conn.close()


def _without_id(patient: Patient) -> Patient:
    patient.id = None
    return patient


def test_default_path_is_in_the_data_folder(tmp_path):
    with Database() as database:
        assert database.path == tmp_path / "data" / "aws.sqlite3"  # AWS_DATA_DIR (conftest)
        assert database._conn.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
        assert database._conn.execute("PRAGMA foreign_keys").fetchone()[0] == 1
        assert database._conn.execute("PRAGMA busy_timeout").fetchone()[0] >= 5000
        assert database._conn.execute("PRAGMA user_version").fetchone()[0] == schema.LATEST


def test_form_database_file_database_form_loses_nothing(db, tmp_path):
    form = tricky_patient()
    first_id = db.save_patient(form)
    assert form.id == first_id
    stored = db.load_patient(first_id)
    assert stored == form
    db.export_file(first_id, tmp_path / "p.aws")
    with Database(tmp_path / "other.sqlite3") as other:  # a colleague's laptop
        other_id = other.import_file(tmp_path / "p.aws")
        back = other.load_patient(other_id)
    assert _without_id(back) == _without_id(tricky_patient())
    assert back.name == "Čebašek Žiga Šušteršič"
    assert back.birth_date == dt.date(1900, 2, 28) and back.visits[0].date == dt.date(2024, 2, 29)
    assert back.visits[1].flexion is None and back.visits[1].date is None
    assert back.notes.endswith("\r\nCRLF line")


BAD_FILES = {
    "truncated": lambda text: text[: len(text) // 2],
    "not JSON": lambda text: "<html>patient</html>",
    "newer version": lambda text: text.replace('"version": 5', '"version": 7'),
    "wrong format": lambda text: text.replace('"aws-patient"', '"aws-other"'),
    "wrong type": lambda text: text.replace('"flexion": 65', '"flexion": "65"'),
    "out of range": lambda text: text.replace('"height_cm": 180', '"height_cm": -180'),
}


@pytest.mark.parametrize("kind", list(BAD_FILES))
def test_bad_file_changes_nothing(db, tmp_path, kind):
    db.save_patient(tricky_patient())
    before = _dump(db)
    path = tmp_path / "bad.aws"
    path.write_text(BAD_FILES[kind](aws_file.dumps(demo_patient())), encoding="utf-8")
    with pytest.raises(PatientFileError, match="^bad.aws: "):
        db.import_file(path)
    assert _dump(db) == before


def test_bad_files_too_big_or_too_many_visits_change_nothing(db, tmp_path):
    db.save_patient(demo_patient())
    before = _dump(db)
    doc = aws_file.to_document(demo_patient())
    doc["patient"]["visits"] *= 400  # 1200 visits
    (tmp_path / "many.aws").write_text(json.dumps(doc))
    with pytest.raises(PatientFileError, match="more than the 1000"):
        db.import_file(tmp_path / "many.aws")
    (tmp_path / "big.aws").write_bytes(b" " * (aws_file.MAX_FILE_BYTES + 1))
    with pytest.raises(PatientFileError, match="larger than the 5 MB"):
        db.import_file(tmp_path / "big.aws")
    assert _dump(db) == before


def test_invalid_patient_is_refused_and_nothing_stored(db):
    pid = db.save_patient(demo_patient())
    before = _dump(db)
    bad = db.load_patient(pid)
    bad.visits[1].flexion = "a lot"
    with pytest.raises(PatientDataError, match=r"visits\[1\].flexion: must be a number"):
        db.save_patient(bad)
    assert _dump(db) == before


def test_failure_mid_transaction_leaves_the_old_patient(db):
    patient = tricky_patient()
    pid = db.save_patient(patient)
    before = _dump(db)
    db._conn.execute("CREATE TEMP TRIGGER fail BEFORE INSERT ON visits WHEN NEW.position = 2 "
                     "BEGIN SELECT RAISE(ABORT, 'disk on fire'); END")
    patient.name = "half-written"
    patient.visits[0].notes = "half-written"
    with pytest.raises(DatabaseError, match=r"^The patient could not be saved: the database "
                                            r"reported an error \(disk on fire\)\.$"):
        db.save_patient(patient)  # fails after the patient row and two visits were written
    assert _dump(db) == before
    assert db.load_patient(pid) == _with_id(tricky_patient(), pid)
    assert patient.revision == 1  # the form still holds the stored revision: it can retry
    db._conn.execute("DROP TRIGGER fail")
    db.save_patient(patient)
    assert db.load_patient(pid).name == "half-written" and patient.revision == 2


def _v1_database(path) -> None:
    """A database exactly as schema version 1 left it, with one patient."""
    conn = sqlite3.connect(path)
    conn.executescript(schema.V1_SCHEMA)
    conn.execute("INSERT INTO patients (id, uuid, name, birth_date, side, height_cm, "
                 "upper_arm_cm, notes, created_at, updated_at) VALUES (1, "
                 "'1b4e28ba-2fa1-41d2-883f-0016d3cca427', 'Šušteršič Žiga', '1900-02-28', "
                 "'right', 175.0, 31.5, 'v1 note', '2020-01-01T00:00:00Z', "
                 "'2020-01-01T00:00:00Z')")
    conn.execute("INSERT INTO visits (patient_id, position, date, mode, flexion, abduction, "
                 "notes) VALUES (1, 0, '2024-02-29', 'passive', 90.0, NULL, 'line\nnext')")
    conn.execute("INSERT INTO healthy (patient_id, mode, flexion) VALUES (1, 'active', 170.0)")
    conn.execute("PRAGMA user_version = 1")
    conn.commit()
    conn.close()


def test_migration_from_schema_1(tmp_path):
    path = tmp_path / "aws.sqlite3"
    _v1_database(path)
    with Database(path) as database:
        assert database._conn.execute("PRAGMA user_version").fetchone()[0] == schema.LATEST
        assert database.integrity_check() == "ok"
        # version 6: the patients stored before are changes a first sync (from 0) sees
        assert database.changes_since(0) == (
            [Change("1b4e28ba-2fa1-41d2-883f-0016d3cca427", 1, False)], 1)
        p = database.load_patient(1)
        assert p.name == "Šušteršič Žiga" and p.birth_date == dt.date(1900, 2, 28)
        assert p.segments_cm == {"upper_arm_cm": 31.5}
        assert p.visits == [Visit(date=dt.date(2024, 2, 29), mode="passive", flexion=90.0,
                                  notes="line\nnext")]
        assert p.healthy.flexion == 170.0
        assert p.reference == "healthy"  # the column of version 3 takes its default
        # version 4: rows stored before were computed with the simplified model, and the
        # sheet leads the view
        assert p.model == "simplified" and p.view_choice is None
        p.reference = "normal"
        database.save_patient(p)
        assert database.load_patient(1).reference == "normal"
        with pytest.raises(sqlite3.IntegrityError):
            database._conn.execute("UPDATE patients SET reference = 'both' WHERE id = 1")
        assert [s.id for s in database.list_patients()] == [1]
        database.delete_patient(1)  # the trash exists only from version 2
        assert database.list_deleted()[0].id == 1
        rows = database._conn.execute("SELECT kind, side FROM visit_rows").fetchall()
        assert rows == []  # the view hides the trash
        database.restore_patient(1)
        rows = database._conn.execute("SELECT kind, side FROM visit_rows ORDER BY kind")
        assert rows.fetchall() == [("healthy", "left"), ("visit", "right")]
    before = sqlite3.connect(tmp_path / f"aws-before-v{schema.LATEST}.sqlite3")
    assert before.execute("PRAGMA user_version").fetchone()[0] == 1  # copy kept before
    before.close()


def test_newer_schema_and_not_a_database_are_refused(tmp_path):
    newer = tmp_path / "newer.sqlite3"
    conn = sqlite3.connect(newer)
    conn.execute(f"PRAGMA user_version = {schema.LATEST + 1}")
    conn.close()
    with pytest.raises(DatabaseError, match="made by a newer AWS"):
        Database(newer)
    junk = tmp_path / "junk.sqlite3"
    junk.write_bytes(b"this is a text file, not SQLite" * 100)
    with pytest.raises(DatabaseError, match="not a usable AWS database"):
        Database(junk)
    assert junk.read_bytes().startswith(b"this is a text file")  # left alone
    with pytest.raises(DatabaseError, match="is a folder"):
        Database(tmp_path)
    with pytest.raises(DatabaseError, match=r"cannot create the database \(Not a directory"):
        Database(junk / "aws.sqlite3")
    with pytest.raises(DatabaseError, match=r"cannot create the folder \(Not a directory"):
        Database(junk / "sub" / "aws.sqlite3")


def test_files_are_private(tmp_path):
    path = tmp_path / "new" / "aws.sqlite3"
    with Database(path) as database:
        database.save_patient(demo_patient())
        assert stat.S_IMODE(os.stat(path.parent).st_mode) == 0o700
        for name in ("aws.sqlite3", "aws.sqlite3-wal", "aws.sqlite3-shm"):
            assert stat.S_IMODE(os.stat(path.parent / name).st_mode) == 0o600, name
        backup = database.backup_daily()
        assert stat.S_IMODE(os.stat(backup).st_mode) == 0o600
        assert stat.S_IMODE(os.stat(backup.parent).st_mode) == 0o700
        database.export_file(1, tmp_path / "out.aws")
        assert stat.S_IMODE(os.stat(tmp_path / "out.aws").st_mode) == 0o600


def test_daily_backup_once_a_day_and_keeps_the_last(db):
    pid = db.save_patient(tricky_patient())
    folder = db.backup_dir
    today_name = f"aws-{dt.date.today().isoformat()}.sqlite3"
    assert [p.name for p in folder.iterdir()] == [today_name]  # made by the first save
    for day in range(1, 6):  # five older copies
        (folder / f"aws-2020-01-0{day}.sqlite3").write_bytes(b"old")
    today = db.backup_daily(keep=3)
    assert today.name == today_name
    assert sorted(p.name for p in folder.iterdir()) == [
        "aws-2020-01-04.sqlite3", "aws-2020-01-05.sqlite3", today.name]
    stamp = today.stat().st_mtime_ns
    db.save_patient(demo_patient())
    assert db.backup_daily(keep=3) == today and today.stat().st_mtime_ns == stamp  # once
    with Database(today) as copy:
        assert copy.integrity_check() == "ok"
        assert copy.load_patient(pid) == _with_id(tricky_patient(), pid)
        assert len(copy.list_patients()) == 1


def _with_id(patient: Patient, pid: int) -> Patient:
    patient.id = pid
    return patient
