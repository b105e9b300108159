"""Issue 14, the records layer: nothing a therapist types is lost. Database errors as
sentences, a failed COMMIT and the daily backups of the SQLite file. Revisions (lost
updates), the trash while a form holds a patient and file identity (match_file, import
on_change) are in test_records_storage.py, which runs them against the server too."""

from __future__ import annotations

import datetime as dt
import errno
import os
import re
import sqlite3
import time

import pytest

from awsapp.records import aws_file, database
from awsapp.records.database import BACKUPS_KEPT, Database
from awsapp.records.demo import demo_patient
from awsapp.records.store import DatabaseError, UnknownPatientError
from tests.records_samples import tricky_patient


@pytest.fixture
def db(tmp_path):
    database_ = Database(tmp_path / "aws.sqlite3")
    yield database_
    database_.close()


def _dump(path) -> list:
    """Every row of every table, read through a connection of its own."""
    conn = sqlite3.connect(path)
    try:
        return [conn.execute(f"SELECT * FROM {t} ORDER BY 1").fetchall()
                for t in ("patients", "visits", "healthy")]
    finally:
        conn.close()


class _Failing:
    """A connection whose statements for which `when(sql)` holds raise `error`, the first
    `times` times; everything else goes to the real connection."""

    def __init__(self, conn, when, error: sqlite3.Error, times: int = 10**9):
        self.conn, self.when, self.error, self.times = conn, when, error, times

    def _check(self, sql: str) -> None:
        if self.times > 0 and self.when(sql):
            self.times -= 1
            raise self.error

    def execute(self, sql, *args):
        self._check(sql)
        return self.conn.execute(sql, *args)

    def executemany(self, sql, *args):
        self._check(sql)
        return self.conn.executemany(sql, *args)

    def __getattr__(self, name):
        return getattr(self.conn, name)


# ---------------------------------------------------------------- errors as sentences


def test_disk_full_is_a_sentence_and_the_old_patient_stays(db):
    patient = tricky_patient()
    pid = db.save_patient(patient)
    before = _dump(db.path)
    pages = db._conn.execute("PRAGMA page_count").fetchone()[0]
    db._conn.execute(f"PRAGMA max_page_count = {pages}")  # sqlite's own SQLITE_FULL
    patient.notes = "a long note " * 5000
    with pytest.raises(DatabaseError,
                       match=r"^The patient could not be saved: the disk is full\.$") as caught:
        db.save_patient(patient)
    assert isinstance(caught.value.__cause__, sqlite3.OperationalError)
    assert caught.value.reason == "the disk is full"
    assert _dump(db.path) == before and patient.revision == 1
    assert db.load_patient(pid).notes == tricky_patient().notes


def test_read_only_database_is_a_sentence_and_reading_still_works(db):
    pid = db.save_patient(demo_patient())
    before = _dump(db.path)
    db._conn.execute("PRAGMA query_only = ON")  # as a read-only file or folder answers
    read_only = r": the database file is read-only\.$"
    patient = db.load_patient(pid)
    patient.notes = "typed on a read-only stick"
    with pytest.raises(DatabaseError, match="^The patient could not be saved" + read_only):
        db.save_patient(patient)
    with pytest.raises(DatabaseError, match="^The patient could not be moved to the trash"
                                            + read_only):
        db.delete_patient(pid)
    with pytest.raises(DatabaseError, match="^The trash could not be emptied" + read_only):
        db.purge_deleted(older_than_days=0)
    assert [s.id for s in db.list_patients()] == [pid]
    assert db.load_patient(pid).notes == demo_patient().notes
    assert _dump(db.path) == before


def test_a_database_held_by_another_program_is_a_sentence(tmp_path):
    path = tmp_path / "aws.sqlite3"
    with Database(path, busy_timeout_ms=200) as db:
        pid = db.save_patient(demo_patient())
        other = sqlite3.connect(path, isolation_level=None)
        other.execute("BEGIN IMMEDIATE")  # another program in the middle of a save
        try:
            patient = db.load_patient(pid)  # reading is not held up (WAL)
            patient.notes = "typed meanwhile"
            start = time.monotonic()  # clock: lower bound (it waited its 0.2 s at least)
            with pytest.raises(DatabaseError, match=r"^The patient could not be saved: another "
                                                    r"program holds the database \(tried for "
                                                    r"0\.2 s\)\.$"):
                db.save_patient(patient)
            assert time.monotonic() - start >= 0.19  # clock: lower bound (it did wait)
            with pytest.raises(DatabaseError, match="^The patient could not be restored "
                                                    "from the trash: another program holds"):
                db.restore_patient(pid)
        finally:
            other.execute("ROLLBACK")
            other.close()
        db.save_patient(patient)  # the other program is done: the same form saves
        assert db.load_patient(pid).notes == "typed meanwhile"
    with Database(path) as default:
        assert default.busy_timeout_ms == database.BUSY_TIMEOUT_MS == 10_000
        assert default._conn.execute("PRAGMA busy_timeout").fetchone()[0] == 10_000


def test_opening_a_database_held_by_another_program_is_a_sentence(tmp_path):
    path = tmp_path / "aws.sqlite3"
    other = sqlite3.connect(path, isolation_level=None)  # a database still to be set up
    other.execute("CREATE TABLE t (x)")
    other.execute("BEGIN IMMEDIATE")
    try:
        with pytest.raises(DatabaseError, match=f"^The database {re.escape(str(path))} "
                                                r"could not be opened: another program "
                                                r"holds the database \(tried for 0\.1 s\)\.$"):
            Database(path, busy_timeout_ms=100)
    finally:
        other.execute("ROLLBACK")
        other.execute("DROP TABLE t")
        other.close()
    with Database(path) as db:  # once the other program is done
        assert db.integrity_check() == "ok"


@pytest.mark.parametrize(("message", "reason"), [
    ("database or disk is full", "the disk is full"),
    ("attempt to write a readonly database", "the database file is read-only"),
    ("database is locked", r"another program holds the database \(tried for 10 s\)"),
    ("disk I/O error", r"the disk could not be read or written \(disk I/O error\)"),
    ("database disk image is malformed",
     r"the database file is damaged \(database disk image is malformed\)"),
    ("unable to open database file", "the database file cannot be reached; is its disk still "
                                     r"there\? \(unable to open database file\)"),
    ("no such table: visits", r"the database reported an error \(no such table: visits\)"),
])
def test_sqlite_messages_become_plain_sentences(db, monkeypatch, message, reason):
    pid = db.save_patient(demo_patient())
    before = _dump(db.path)
    monkeypatch.setattr(db, "_conn", _Failing(db._conn, lambda sql: "INTO visits" in sql,
                                              sqlite3.OperationalError(message)))
    patient = db.load_patient(pid)
    patient.notes = "edited"
    with pytest.raises(DatabaseError, match=f"^The patient could not be saved: {reason}\\.$"):
        db.save_patient(patient)
    assert _dump(db.path) == before


CALLS = {
    "load_patient": (lambda d, pid, f: d.load_patient(pid), "The patient could not be opened"),
    "list_patients": (lambda d, pid, f: d.list_patients("v"), "The patient list could not be read"),
    "list_deleted": (lambda d, pid, f: d.list_deleted(), "The trash could not be read"),
    "delete_patient": (lambda d, pid, f: d.delete_patient(pid),
                       "The patient could not be moved to the trash"),
    "restore_patient": (lambda d, pid, f: d.restore_patient(pid),
                        "The patient could not be restored from the trash"),
    "purge_deleted": (lambda d, pid, f: d.purge_deleted(), "The trash could not be emptied"),
    "match_file": (lambda d, pid, f: d.match_file(demo_patient()),
                   "The file could not be compared with the database"),
    "import_file": (lambda d, pid, f: d.import_file(f), "The file could not be imported"),
    "update_from": (lambda d, pid, f: d.update_from(demo_patient(), pid),
                    "The patient could not be updated from the file"),
    "backup_daily": (lambda d, pid, f: d.backup_daily(), "Today's backup could not be made"),
    "integrity_check": (lambda d, pid, f: d.integrity_check(),
                        "The database could not be checked"),
}


@pytest.mark.parametrize("name", list(CALLS))
def test_no_sqlite3_error_escapes_any_method(db, tmp_path, monkeypatch, name):
    pid = db.save_patient(demo_patient())
    (db.backup_dir / f"aws-{dt.date.today().isoformat()}.sqlite3").unlink()
    aws_file.save_patient(tricky_patient(), tmp_path / "p.aws")
    before = _dump(db.path)
    monkeypatch.setattr(db, "_conn", _Failing(db._conn, lambda sql: True,
                                              sqlite3.OperationalError("disk I/O error")))
    call, action = CALLS[name]
    with pytest.raises(DatabaseError, match=f"^{action}: the disk could not be read or "
                                            r"written \(disk I/O error\)\.$"):
        call(db, pid, tmp_path / "p.aws")
    assert _dump(db.path) == before


def test_unknown_patient_and_bad_data_keep_their_own_errors(db):
    with pytest.raises(UnknownPatientError):
        db.load_patient(99)
    with pytest.raises(UnknownPatientError):
        db.update_from(demo_patient(), 99)
    assert not issubclass(UnknownPatientError, DatabaseError)


# ---------------------------------------------------------------- a failed COMMIT


def test_a_failed_commit_is_rolled_back_and_the_next_save_works(db, monkeypatch):
    patient = tricky_patient()
    pid = db.save_patient(patient)
    before = _dump(db.path)
    real = db._conn
    monkeypatch.setattr(db, "_conn", _Failing(real, lambda sql: sql == "COMMIT",
                                              sqlite3.OperationalError("disk I/O error"), 1))
    patient.notes = "first try"
    with pytest.raises(DatabaseError, match=r"^The patient could not be saved: the disk could "
                                            r"not be read or written \(disk I/O error\)\.$"):
        db.save_patient(patient)
    assert not real.in_transaction  # rolled back, the write lock released
    assert _dump(db.path) == before and patient.revision == 1
    with Database(db.path, busy_timeout_ms=100) as other:  # another program can write
        assert other.load_patient(pid) == db.load_patient(pid)
        other.save_patient(demo_patient())
    patient.notes = "second try"
    assert db.save_patient(patient) == pid  # the same form, the same revision
    assert db.load_patient(pid).notes == "second try" and patient.revision == 2


# ---------------------------------------------------------------- daily backups


def _backups(db) -> list[str]:
    return sorted(p.name for p in db.backup_dir.iterdir())


def test_first_save_of_a_day_makes_one_backup(db, monkeypatch):
    monkeypatch.setattr(database, "_today", lambda: dt.date(2026, 3, 1))
    assert not db.backup_dir.exists()
    pid = db.save_patient(demo_patient())
    assert _backups(db) == ["aws-2026-03-01.sqlite3"] and db.backup_problem is None
    copy = db.backup_dir / "aws-2026-03-01.sqlite3"
    stamp = copy.stat().st_mtime_ns
    patient = db.load_patient(pid)
    patient.notes = "second save of the day"
    db.save_patient(patient)
    with Database(db.path) as again:  # another window, the same day
        again.save_patient(tricky_patient())
    assert _backups(db) == ["aws-2026-03-01.sqlite3"] and copy.stat().st_mtime_ns == stamp
    with Database(copy) as backup:
        assert backup.integrity_check() == "ok"
        assert [s.id for s in backup.list_patients()] == [pid]
        stored = backup.load_patient(pid)
        assert stored.notes == demo_patient().notes and stored.revision == 1  # the first save


def test_sixteen_days_keep_the_last_fourteen(db, monkeypatch):
    days = [dt.date(2026, 2, 20) + dt.timedelta(days=k) for k in range(16)]
    patient = demo_patient()
    for day in days:
        monkeypatch.setattr(database, "_today", lambda day=day: day)
        db.save_patient(patient)
    assert BACKUPS_KEPT == 14
    assert _backups(db) == [f"aws-{d.isoformat()}.sqlite3" for d in days[2:]]


def test_a_failing_backup_leaves_the_save_done_and_says_why(db):
    db.backup_dir.write_text("a file where the backup folder should be")
    patient = demo_patient()
    pid = db.save_patient(patient)
    assert db.load_patient(pid) == patient and patient.revision == 1
    assert db.backup_problem == f"Today's backup could not be made: file exists ({db.backup_dir})."
    db.backup_dir.unlink()
    db.save_patient(patient)  # tried again at the next save, and the problem cleared
    assert db.backup_problem is None
    assert _backups(db) == [f"aws-{dt.date.today().isoformat()}.sqlite3"]


def test_a_full_disk_fails_the_backup_not_the_save(db, monkeypatch):
    def full(*args, **kwargs):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(database.os, "replace", full)  # the copy is written, not moved
    pid = db.save_patient(demo_patient())
    assert db.load_patient(pid).notes == demo_patient().notes
    assert db.backup_problem == "Today's backup could not be made: the disk is full."
    assert list(db.backup_dir.iterdir()) == []  # no half copy left behind


def test_a_backup_cleans_up_after_one_killed_mid_copy(db):
    db.backup_dir.mkdir()
    today = dt.date.today().isoformat()
    left = [db.backup_dir / f".aws-{today}.sqlite3.k3j4x9.tmp",
            db.backup_dir / f".aws-{today}.sqlite3.k3j4x9.tmp-journal",
            db.backup_dir / ".aws-2020-01-01.sqlite3.a1b2c3.tmp"]
    for path in left:
        path.write_bytes(b"half a copy")
    foreign = db.backup_dir / f".clinic-{today}.sqlite3.zzz.tmp"  # another database's
    foreign.write_bytes(b"being written")
    db.save_patient(demo_patient())
    assert _backups(db) == [foreign.name, f"aws-{today}.sqlite3"]
