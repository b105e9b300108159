"""The patient database on the therapist's laptop: SQLite, one file, nothing lost.

Why it is built this way:
- every save is one IMMEDIATE transaction (synchronous=FULL), so a crash or power loss
  leaves the old or the new patient, never half; the GUI can call save_patient after every
  completed field (a save of a patient with a few visits takes a few milliseconds);
- WAL mode and a busy timeout let two windows or two program instances read and write the
  same file without "database is locked" errors;
- a deleted patient goes to the trash (deleted_at) and stays recoverable until purged;
- the schema is versioned with PRAGMA user_version and migrated step by step (schema.py);
  before a migration the old file is copied beside it;
- the file and its folder are created readable by the user only (0600 / 0700);
- every sqlite3 error leaves as a DatabaseError whose message is a sentence a therapist can
  act on ("The patient could not be saved: the disk is full."), never as a traceback;
- the first save of a day copies the database to backups/ (the last BACKUPS_KEPT days kept);
  a failed copy never fails the save but is reported in Database.backup_problem.
"""

from __future__ import annotations

import datetime as dt
import os
import sqlite3
import tempfile
import threading
import uuid as _uuid
from pathlib import Path

from . import schema
from .patient import Patient
from .sqlite_driver import Transaction, os_reason, sqlite_reason
from .store import (
    Change,
    ConflictCopyError,
    DatabaseError,
    PatientDeletedError,
    PatientStore,
    PatientSummary,
    StaleRevisionError,
    UnknownPatientError,
    fold,
    reported_as,
)
from .stored_rows import (
    PATIENT_COLUMNS,
    ROW_COLUMNS,
    checked_as_file,
    patient_from_rows,
    patient_values,
    row_values,
    stored_date,
    stored_timestamp,
)

DB_NAME = "aws.sqlite3"
BUSY_TIMEOUT_MS = 10_000
BACKUPS_KEPT = 14


def default_path() -> Path:
    """data_dir()/aws.sqlite3; AWS_DATA_DIR moves the data folder (see awsapp.paths)."""
    from awsapp.paths import data_dir

    return data_dir() / DB_NAME


def _now() -> str:
    return dt.datetime.now(dt.UTC).strftime("%Y-%m-%dT%H:%M:%S.%fZ")


def _today() -> dt.date:
    """The day of the daily backup (one place, so a test can move the calendar)."""
    return dt.date.today()


class Database(PatientStore):
    """The patients, their visits and healthy rows in one SQLite file.

    busy_timeout_ms: how long a change waits for another window or program that holds the
    database before it gives up with DatabaseError. backup_problem: None, or one line saying
    why the last automatic daily backup failed (for the window to show).
    """

    def __init__(self, path=None, busy_timeout_ms: int = BUSY_TIMEOUT_MS):
        self.path = Path(path) if path is not None else default_path()
        self.busy_timeout_ms = busy_timeout_ms
        self.backup_problem: str | None = None
        self._backed_up_on: dt.date | None = None
        _create_private(self.path)
        self._lock = threading.RLock()
        try:
            self._conn = sqlite3.connect(self.path, timeout=busy_timeout_ms / 1000,
                                         isolation_level=None, check_same_thread=False)
        except sqlite3.Error as exc:
            raise DatabaseError(f"{self.path}: cannot open the database ({exc})") from None
        try:
            self._refuse_newer()  # before WAL mode, which would rewrite the file's header
            self._configure()
            self._migrate()
        except sqlite3.Error as exc:
            self._conn.close()
            if getattr(exc, "sqlite_errorname", "") in ("SQLITE_NOTADB", "SQLITE_CORRUPT"):
                raise DatabaseError(f"{self.path}: not a usable AWS database ({exc})") from None
            raise DatabaseError(f"The database {self.path} could not be opened: "
                                f"{sqlite_reason(exc, busy_timeout_ms)}.") from exc
        except OSError as exc:  # the copy before a migration
            self._conn.close()
            raise DatabaseError(f"{self.path}: cannot copy the database before upgrading it "
                                f"({exc.strerror or exc})") from None
        except DatabaseError:
            self._conn.close()
            raise

    # -------------------------------------------------------------- set-up

    def _configure(self) -> None:
        c = self._conn
        c.execute(f"PRAGMA busy_timeout = {int(self.busy_timeout_ms)}")
        c.execute("PRAGMA foreign_keys = ON")
        mode = c.execute("PRAGMA journal_mode = WAL").fetchone()[0]
        if mode.lower() != "wal":
            raise DatabaseError(f"{self.path}: cannot switch to WAL mode (got {mode})")
        c.execute("PRAGMA synchronous = FULL")
        c.create_function("aws_fold", 1, fold, deterministic=True)

    def _refuse_newer(self) -> None:
        """A database from a newer AWS (the clinic installed an older version over it) is
        refused before anything is written to it, so the newer AWS still finds it intact."""
        version = self._version()
        if version > schema.LATEST:
            from awsapp import __version__

            raise DatabaseError(f"{self.path}: made by a newer AWS (schema {version}); AWS "
                                f"{__version__} reads schemas up to {schema.LATEST}. Install "
                                f"the newer AWS again; the file was not changed")

    def _migrate(self) -> None:
        version = self._version()
        if version == schema.LATEST:
            return
        if version >= 1:
            self._copy_to(self.path.with_name(f"{self.path.stem}-before-v{schema.LATEST}"
                                              f"{self.path.suffix}"))
        with self._transaction():
            self._refuse_newer()  # a newer AWS may have upgraded it meanwhile
            version = self._version()  # another instance may have migrated meanwhile
            if version == 0:
                for statement in schema.statements(schema.V1_SCHEMA):
                    self._conn.execute(statement)
                version = 1
            for target in range(version + 1, schema.LATEST + 1):
                for statement in schema.MIGRATIONS[target]:
                    self._conn.execute(statement)
            self._conn.execute(f"PRAGMA user_version = {schema.LATEST}")

    def _version(self) -> int:
        return self._conn.execute("PRAGMA user_version").fetchone()[0]

    def _transaction(self, begin: str = "BEGIN IMMEDIATE"):
        return Transaction(self._conn, self._lock, begin)

    def transaction(self):
        """One transaction around several changes (`with db.transaction() as conn:`): the
        methods called inside join it, so all of them are stored or none (a sync records
        a pulled patient and its sync state together). Yields the connection."""
        return self._transaction()

    # -------------------------------------------------------------- patients

    @reported_as("The patient could not be saved")
    def save_patient(self, patient: Patient, keep_uuid: bool = False) -> int:
        """Insert or update the patient with all its rows in one transaction; sets patient.id,
        patient.uuid and patient.revision once it is stored.

        A patient without id (or whose id holds another patient) is inserted; if its uuid
        is already taken (the same file opened twice) it is stored as a copy under a new
        uuid, so nothing is overwritten. A stored patient is updated only from the revision
        it holds (patient.revision), else StaleRevisionError; each save raises it by one.
        A patient moved to the trash meanwhile is not saved (PatientDeletedError): saving
        would either bring it back behind the back of whoever deleted it or store it twice;
        restore_patient, then a save, keeps the form's text (the trash leaves the revision).
        keep_uuid=True (sync, which matches patients by uuid) never stores a copy: a patient
        to insert whose uuid is already here (also in the trash) raises StaleRevisionError
        with that patient's id and revision, and nothing is changed.
        Raises PatientDataError for values the .aws format cannot hold, DatabaseError when
        the database refuses the change (nothing is changed then either).
        """
        checked = checked_as_file(patient)
        values = patient_values(checked)
        with self._transaction():
            row_id = patient.id
            stored = None if row_id is None else self._stored(row_id)
            if stored is None or stored[0] != checked.uuid:
                # purged meanwhile, or another patient's id (a patient opened from another
                # database): store it as new rather than lose it or overwrite someone else
                row_id = None
            elif stored[2] is not None:
                raise PatientDeletedError(row_id)
            elif stored[1] != patient.revision:
                raise StaleRevisionError(row_id, patient.revision, stored[1])
            if row_id is not None:
                self._refuse_conflict_copy(row_id)
            taken = None if row_id is not None else self._conn.execute(
                "SELECT id, revision FROM patients WHERE uuid = ?", (values["uuid"],)).fetchone()
            if taken is not None:
                if keep_uuid:
                    raise StaleRevisionError(taken[0], patient.revision, taken[1])
                values["uuid"] = str(_uuid.uuid4())
            revision = 1 if row_id is None else stored[1] + 1
            row_id = self._write(row_id, values, revision, checked)
        # only once it is stored
        patient.id, patient.uuid, patient.revision = row_id, values["uuid"], revision
        self._backup_after_save()
        return row_id

    @reported_as("The patient could not be updated from the file")
    def update_from(self, patient: Patient, patient_id: int,
                    revision: int | None = None) -> int:
        """Overwrite the stored patient `patient_id` with the content of `patient` (a .aws
        file's: "Update" rather than "Keep both"), keeping its id and uuid and raising its
        revision; sets patient.id, patient.uuid and patient.revision and returns the id.

        revision: the stored revision the choice was made on (FileMatch.revision); if the
        patient was saved since, StaleRevisionError and nothing is changed, so a save made
        meanwhile in a window is not overwritten. UnknownPatientError for no such patient,
        PatientDeletedError for one in the trash.
        """
        checked = checked_as_file(patient)
        values = patient_values(checked)
        with self._transaction():
            stored = self._stored(patient_id)
            if stored is None:
                raise UnknownPatientError(patient_id)
            if stored[2] is not None:
                raise PatientDeletedError(patient_id)
            if revision is not None and stored[1] != revision:
                raise StaleRevisionError(patient_id, revision, stored[1])
            self._refuse_conflict_copy(patient_id)
            values["uuid"] = stored[0]
            new_revision = stored[1] + 1
            self._write(patient_id, values, new_revision, checked)
        patient.id, patient.uuid, patient.revision = patient_id, values["uuid"], new_revision
        self._backup_after_save()
        return patient_id

    def _stored(self, patient_id: int) -> tuple | None:
        """(uuid, revision, deleted_at) of a stored patient, None if there is none."""
        return self._conn.execute("SELECT uuid, revision, deleted_at FROM patients "
                                  "WHERE id = ?", (patient_id,)).fetchone()

    def _conflict_of(self, patient_id: int) -> str | None:
        """The patient's conflict_of (the caller holds the lock or its transaction)."""
        row = self._conn.execute("SELECT conflict_of FROM patients WHERE id = ?",
                                 (patient_id,)).fetchone()
        return row[0] if row else None

    def _refuse_conflict_copy(self, patient_id: int) -> None:
        """ConflictCopyError for a conflict copy not yet settled (records.sync_conflicts)."""
        if self._conflict_of(patient_id) is not None:
            raise ConflictCopyError(patient_id)

    @reported_as("The patient could not be looked up")
    def conflict_copy_of(self, patient_id: int) -> str | None:
        with self._lock:
            return self._conflict_of(patient_id)

    def _write(self, row_id: int | None, values: dict, revision: int, checked: Patient) -> int:
        """Insert (row_id None) or replace the patient row and all its rows, inside the
        caller's transaction; returns the row id."""
        c, now, seq = self._conn, _now(), self._next_change()
        if row_id is None:
            cols = ", ".join(values)
            marks = ", ".join("?" * len(values))
            row_id = c.execute(
                f"INSERT INTO patients ({cols}, revision, change_seq, created_at, updated_at) "
                f"VALUES ({marks}, ?, ?, ?, ?)",
                (*values.values(), revision, seq, now, now)).lastrowid
        else:
            sets = ", ".join(f"{k} = ?" for k in values)
            c.execute(f"UPDATE patients SET {sets}, revision = ?, change_seq = ?, "
                      "updated_at = ? WHERE id = ?",
                      (*values.values(), revision, seq, now, row_id))
            c.execute("DELETE FROM visits WHERE patient_id = ?", (row_id,))
            c.execute("DELETE FROM healthy WHERE patient_id = ?", (row_id,))
        cols = ", ".join(ROW_COLUMNS)
        marks = ", ".join("?" * len(ROW_COLUMNS))
        c.executemany(
            f"INSERT INTO visits (patient_id, position, {cols}) VALUES (?, ?, {marks})",
            [(row_id, i, *row_values(v)) for i, v in enumerate(checked.visits)])
        if checked.healthy is not None:
            c.execute(f"INSERT INTO healthy (patient_id, {cols}) VALUES (?, {marks})",
                      (row_id, *row_values(checked.healthy)))
        return row_id

    def _next_change(self) -> int:
        """The next change number, inside the caller's write transaction (so two writers
        never take the same one)."""
        return self._conn.execute("UPDATE change_counter SET last_seq = last_seq + 1 "
                                  "RETURNING last_seq").fetchone()[0]

    @reported_as("The changes could not be read")
    def changes_since(self, seq: int) -> tuple[list[Change], int]:
        """The patients saved, updated, deleted or restored after change number `seq`
        (also those in the trash), oldest change first, and the highest change number seen
        (`seq` if none): the next sync asks from there."""
        with self._lock:
            rows = self._conn.execute(
                "SELECT uuid, revision, deleted_at IS NOT NULL, change_seq FROM patients "
                "WHERE change_seq > ? ORDER BY change_seq", (seq,)).fetchall()
        changes = [Change(u, r, bool(d)) for u, r, d, _ in rows]
        return changes, rows[-1][3] if rows else seq

    @reported_as("The patient could not be opened")
    def load_patient(self, patient_id: int) -> Patient:
        """The patient with that id (also from the trash); raises UnknownPatientError."""
        with self._transaction("BEGIN"):  # one consistent snapshot of the patient and its rows
            c = self._conn
            row = c.execute(f"SELECT {', '.join(PATIENT_COLUMNS)}, revision FROM "
                            "patients WHERE id = ?", (patient_id,)).fetchone()
            if row is None:
                raise UnknownPatientError(patient_id)
            cols = ", ".join(ROW_COLUMNS)
            visits = c.execute(f"SELECT {cols} FROM visits WHERE patient_id = ? "
                               "ORDER BY position", (patient_id,)).fetchall()
            healthy = c.execute(f"SELECT {cols} FROM healthy WHERE patient_id = ?",
                                (patient_id,)).fetchone()
        return patient_from_rows(patient_id, row, visits, healthy)

    def _summaries(self, where: str, search: str) -> list[PatientSummary]:
        params: list = []
        if search.strip():
            where += (" AND (instr(aws_fold(p.name), ?) > 0"
                      " OR instr(aws_fold(p.register_number), ?) > 0)")
            params += [fold(search.strip())] * 2
        sql = f"""SELECT p.id, p.name, p.register_number, MAX(v.date) AS last, p.deleted_at,
                         p.conflict_of IS NOT NULL, p.settled_of IS NOT NULL
                  FROM patients p LEFT JOIN visits v ON v.patient_id = p.id
                  WHERE {where} GROUP BY p.id
                  ORDER BY last DESC NULLS LAST, aws_fold(p.name), p.id"""
        with self._lock:
            rows = self._conn.execute(sql, params).fetchall()
        return [PatientSummary(i, n, r, stored_date(last), stored_timestamp(deleted), bool(copy),
                               bool(settled))
                for i, n, r, last, deleted, copy, settled in rows]

    @reported_as("The patient could not be moved to the trash")
    def delete_patient(self, patient_id: int) -> None:
        """Move the patient to the trash (restore_patient brings it back). Its revision
        stays, so a form still holding it can save again once it is restored."""
        self._set_deleted(patient_id, _now())

    @reported_as("The patient could not be restored from the trash")
    def restore_patient(self, patient_id: int) -> None:
        """Bring the patient back from the trash. A settled conflict copy (sync) comes back
        as a patient of its own (its uuid is its own), which syncs like any other."""
        with self._transaction():
            self._conn.execute("UPDATE patients SET settled_of = NULL WHERE id = ?",
                               (patient_id,))
            self._set_deleted(patient_id, None)

    def _set_deleted(self, patient_id: int, when: str | None) -> None:
        with self._transaction():
            cur = self._conn.execute("UPDATE patients SET deleted_at = ?, change_seq = ? "
                                     "WHERE id = ?", (when, self._next_change(), patient_id))
            if cur.rowcount == 0:
                raise UnknownPatientError(patient_id)

    @reported_as("The trash could not be emptied")
    def purge_deleted(self, older_than_days: float = 30) -> int:
        """Remove for good the patients in the trash for longer than that; returns how many."""
        limit = dt.datetime.now(dt.UTC) - dt.timedelta(days=older_than_days)
        with self._transaction():
            cur = self._conn.execute(
                "DELETE FROM patients WHERE deleted_at IS NOT NULL AND deleted_at <= ?",
                (limit.strftime("%Y-%m-%dT%H:%M:%S.%fZ"),))
            return cur.rowcount

    @reported_as("The database's identity could not be read")
    def server_identity(self) -> str:
        """This file's own identity (schema 9), for a laptop that syncs with it as its
        server: the same file under any path it is reached by."""
        with self._lock:
            return self._conn.execute("SELECT identity FROM identity").fetchone()[0]

    # -------------------------------------------------------------- files

    def _id_of_uuid(self, uuid: str, trash: bool = False) -> int | None:
        where = "" if trash else " AND deleted_at IS NULL"
        with self._lock:
            row = self._conn.execute(f"SELECT id FROM patients WHERE uuid = ?{where}",
                                     (uuid,)).fetchone()
        return None if row is None else row[0]

    # -------------------------------------------------------------- backups

    @property
    def backup_dir(self) -> Path:
        """backups/ beside the database (data_dir()/backups for the default database)."""
        return self.path.parent / "backups"

    def _backup_after_save(self) -> None:
        """Today's backup at the first save of the day. Its failure never fails the save
        (that is already stored) but is kept in backup_problem, and tried again next save."""
        today = _today()
        if self._backed_up_on == today:
            return
        try:
            self.backup_daily()
        except DatabaseError as exc:
            self.backup_problem = str(exc)
        else:
            self.backup_problem, self._backed_up_on = None, today

    @reported_as("Today's backup could not be made")
    def backup_daily(self, keep: int = BACKUPS_KEPT) -> Path:
        """Today's copy in backup_dir (made once a day), keeping the newest `keep` copies.

        The copy is made holding the database's write lock, so two windows or programs
        never write it at once; that also makes the temporary files left by one killed
        mid-copy safe to remove first."""
        folder = self.backup_dir
        folder.mkdir(mode=0o700, exist_ok=True)
        stem, suffix = self.path.stem, self.path.suffix
        target = folder / f"{stem}-{_today().isoformat()}{suffix}"
        if not target.exists():
            with self._transaction():
                if not target.exists():  # another program may have made it meanwhile
                    for stale in folder.glob(f".{stem}-????-??-??{suffix}.*.tmp*"):
                        stale.unlink(missing_ok=True)
                    self._copy_to(target)
        copies = sorted(folder.glob(f"{stem}-????-??-??{suffix}"))
        for old in copies[:-keep] if keep > 0 else copies:
            if old != target:
                old.unlink(missing_ok=True)
        return target

    def _copy_to(self, target: Path) -> None:
        """A consistent copy through the sqlite3 backup API, written atomically, 0600, via
        a temporary file of its own (.NAME.XXXX.tmp) beside the target. It reads through a
        connection of its own: sqlite refuses to copy from a connection inside a write
        transaction, which backup_daily holds (WAL lets the copy read meanwhile)."""
        fd, name = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp",
                                    dir=target.parent)
        os.close(fd)
        tmp = Path(name)
        try:
            source = sqlite3.connect(self.path, timeout=self.busy_timeout_ms / 1000)
            dest = sqlite3.connect(tmp)
            try:
                source.backup(dest)
            finally:
                dest.close()
                source.close()
            os.replace(tmp, target)
        except BaseException:
            tmp.unlink(missing_ok=True)
            raise

    # -------------------------------------------------------------- closing

    @reported_as("The database could not be checked")
    def integrity_check(self) -> str:
        with self._lock:
            return self._conn.execute("PRAGMA integrity_check").fetchone()[0]

    def close(self) -> None:
        with self._lock:
            self._conn.close()

    def _driver_reason(self, exc: Exception) -> str | None:
        """A sqlite3 error (or an OSError, from the file work of backups) in words; None
        for anything else (see reported_as)."""
        if isinstance(exc, sqlite3.Error):
            return sqlite_reason(exc, self.busy_timeout_ms)
        if isinstance(exc, OSError):
            return os_reason(exc)
        return None

def _create_private(path: Path, fresh: bool = False) -> None:
    """Create the file (and a missing folder) readable by the user only, before SQLite
    opens it; SQLite gives its -wal and -shm files the same permissions."""
    try:
        if not path.parent.exists():
            path.parent.mkdir(parents=True, mode=0o700)
    except OSError as exc:
        raise DatabaseError(f"{path.parent}: cannot create the folder ({exc.strerror})") from None
    flags = os.O_CREAT | os.O_WRONLY | (os.O_TRUNC if fresh else 0)
    try:
        os.close(os.open(path, flags, 0o600))
    except IsADirectoryError:
        raise DatabaseError(f"{path}: is a folder, not a database file") from None
    except OSError as exc:
        raise DatabaseError(f"{path}: cannot create the database ({exc.strerror})") from None
