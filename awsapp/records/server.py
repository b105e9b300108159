"""The clinic's shared patient register on a PostgreSQL server: the same interface as the
laptop's Database (database.py), so the window, the command line and sync use either.

Why it is built this way:
- psycopg 3, directly: the queries are few and the two dialects differ where it matters
  (roles, grants, triggers, PRAGMAs), so a layer over both would not remove any of it;
- the connection follows PostgreSQL's conventions (libpq): a URL or `service=NAME`, the
  password only from ~/.pgpass or PGPASSFILE (a target holding one is refused, so it never
  lands in settings, shell history or process lists), TLS required unless the target, its
  service or PGSSLMODE says otherwise, a connect timeout of 5 s, TCP keepalives, a TCP
  user timeout and a statement timeout, so a dead network or a stuck query ends in an
  error instead of a window that waits forever;
- every save is one transaction that locks the patient's row (SELECT ... FOR UPDATE) and
  checks its revision, as on the laptop: StaleRevisionError, PatientDeletedError;
- a load reads in one REPEATABLE READ snapshot, so a patient and its visits always agree;
- every psycopg error leaves as a DatabaseError with a sentence ("The patient could not be
  saved: the server does not allow your role this (...)."), never as a traceback;
- a connection that broke (server restarted, network gone) is opened again by the next
  call, so a window that lost the server works again once it is back;
- the server makes its own backups: backup_problem is always None.
"""

from __future__ import annotations

import configparser
import datetime as dt
import os
import re
import threading
import uuid as _uuid
from contextlib import contextmanager
from pathlib import Path

import psycopg
from psycopg import errors, sql
from psycopg.conninfo import conninfo_to_dict, make_conninfo

from awsapp.engine.translatable import QT_TRANSLATE_NOOP

from . import server_schema
from .patient import Patient
from .store import (
    Change,
    DatabaseError,
    PatientDeletedError,
    PatientStore,
    PatientSummary,
    Reason,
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
)

CONNECT_TIMEOUT_S = 5
STATEMENT_TIMEOUT_MS = 60_000
DEFAULTS = {"sslmode": ("PGSSLMODE", "require"),
            "connect_timeout": ("PGCONNECT_TIMEOUT", str(CONNECT_TIMEOUT_S)),
            # a dead network is noticed (about 25 s of keepalives, 30 s for unacknowledged
            # data) instead of a call waiting on it forever
            "keepalives": (None, "1"), "keepalives_idle": (None, "10"),
            "keepalives_interval": (None, "5"), "keepalives_count": (None, "3"),
            "tcp_user_timeout": (None, "30000"),
            # nor on a query the server never finishes (a lock held by a stuck session)
            "options": ("PGOPTIONS", f"-c statement_timeout={STATEMENT_TIMEOUT_MS}")}
"""Connection parameter -> (the libpq environment variable that also sets it, or None,
our default)."""
_SECRETS = ("password", "sslpassword")


def conninfo(target: str) -> str:
    """The libpq connection string for a server target (a postgresql:// URL or
    `service=NAME`, any libpq keywords), with our defaults for what neither the target,
    its service file entry nor the environment sets. DatabaseError for a target that is
    not one, or that holds a password (also the TLS key's, sslpassword)."""
    try:
        params = conninfo_to_dict(target)
    except psycopg.ProgrammingError as exc:
        raise DatabaseError(f"The server address is not one PostgreSQL reads: "
                            f"{_redacted(str(exc))}.") from None
    if any(key in params for key in _SECRETS):
        raise DatabaseError("The server address holds a password: put it in ~/.pgpass (or "
                            "the file PGPASSFILE names) instead, and leave it out of the "
                            "address.")
    service = _service_entry(params.get("service") or os.environ.get("PGSERVICE"))
    for key, (env, value) in DEFAULTS.items():
        if key not in params and key not in service and not (env and os.environ.get(env)):
            params[key] = value
    return make_conninfo(**params)


def _service_entry(name: str | None) -> dict[str, str]:
    """The parameters the service file gives service `name` (the user's file first, as
    libpq reads them); empty without a service or an entry."""
    if not name:
        return {}
    sysconf = os.environ.get("PGSYSCONFDIR", "/etc/postgresql-common")
    files = [os.environ.get("PGSERVICEFILE") or Path.home() / ".pg_service.conf",
             Path(sysconf) / "pg_service.conf"]
    for path in files:
        parser = configparser.ConfigParser(interpolation=None, delimiters=("=",),
                                           strict=False)
        try:
            parser.read(path, encoding="utf-8")
        except (configparser.Error, UnicodeDecodeError):
            continue  # libpq says what is wrong with it when it connects
        if parser.has_section(name):
            return dict(parser.items(name))
    return {}


def connect(target: str) -> psycopg.Connection:
    """An autocommit connection to the server, or DatabaseError with one line: a bad
    address, no server answering, a refused password, no such database."""
    info = conninfo(target)
    try:
        return psycopg.connect(info, autocommit=True)
    except psycopg.Error as exc:
        raise DatabaseError(f"Cannot connect to the clinic server ({_shown(target)}): "
                            f"{_connect_reason(exc)}.") from None


def _shown(target: str) -> str:
    """The server as a message may name it: who, where, which database, or the service,
    built from the parsed address and never the text typed, so no password, key or query
    parameter a user pasted by mistake is ever echoed (in a message, a log, the audit)."""
    try:
        params = conninfo_to_dict(target)
    except psycopg.ProgrammingError:
        return "an address that cannot be read"
    if params.get("service"):
        return f"service {params['service']}"
    host = params.get("host") or "localhost"
    where = f"{host}:{params['port']}" if params.get("port") else host
    who = f"{params['user']}@" if params.get("user") else ""
    return f"{who}{where}/{params.get('dbname', '')}"[:160]


def _redacted(text: str) -> str:
    """libpq's complaint about an address without the pieces of it that it quotes (which
    may be a password typed in the wrong place); the option names it knows and "=" stay."""
    known = {o.keyword.decode() for o in psycopg.pq.Conninfo.get_defaults()} | {"="}
    return re.sub(r'"([^"]*)"', lambda m: m.group(0) if m.group(1) in known else '"…"',
                  _one_line(text))


def _one_line(text: str) -> str:
    return " ".join(text.split())


def _connect_reason(exc: psycopg.Error) -> str:
    text = _one_line(str(exc)) or type(exc).__name__
    low = text.lower()
    if "password authentication failed" in low:
        return "the password was refused (see ~/.pgpass or PGPASSFILE)"
    if "no password supplied" in low:
        return "the server asks for a password and ~/.pgpass (or PGPASSFILE) has none"
    if "connection refused" in low or "no such file or directory" in low:
        return "no server is answering there (is it running, is the address right?)"
    if "timeout expired" in low:
        return "no answer from the server (is the network there?)"
    # the server's own words, without libpq's "connection to server ... failed: FATAL:"
    return text.rsplit("failed: ", 1)[-1].removeprefix("FATAL: ")


def _reason(exc: psycopg.Error) -> Reason:
    """What went wrong, in words a therapist can act on; the server's text when there are
    none."""
    diag = getattr(exc, "diag", None)
    text = _one_line((diag and diag.message_primary) or str(exc) or type(exc).__name__)
    if isinstance(exc, errors.InsufficientPrivilege):
        template = QT_TRANSLATE_NOOP("DatabaseReason",
                                     "the server does not allow your role this ({text})")
    elif isinstance(exc, errors.DiskFull):
        template = QT_TRANSLATE_NOOP("DatabaseReason", "the server's disk is full")
    elif isinstance(exc, errors.ReadOnlySqlTransaction):
        template = QT_TRANSLATE_NOOP("DatabaseReason", "the server is read-only ({text})")
    elif isinstance(exc, errors.QueryCanceled | errors.LockNotAvailable):
        template = QT_TRANSLATE_NOOP("DatabaseReason",
                                     "the server did not answer in time ({text})")
    elif isinstance(exc, psycopg.OperationalError | psycopg.InterfaceError):
        template = QT_TRANSLATE_NOOP("DatabaseReason",
                                     "the connection to the server was lost ({text})")
    else:
        template = QT_TRANSLATE_NOOP("DatabaseReason", "the server reported an error ({text})")
    return Reason.of(template, text=text)


class ServerDatabase(PatientStore):
    """The patients, their visits and healthy rows on the clinic's PostgreSQL server, whose
    schema `server-init` made (server_schema.py). Same methods as database.Database."""

    backup_problem: str | None = None  # the server has its own backups

    def __init__(self, url: str):
        self.url = url
        self._lock = threading.RLock()
        self._conn = connect(url)
        try:
            self._check_schema()
        except psycopg.Error as exc:
            self._conn.close()
            raise DatabaseError(f"The clinic server ({_shown(url)}) could not be opened: "
                                f"{_reason(exc)}.") from None
        except DatabaseError:
            self._conn.close()
            raise

    def _check_schema(self) -> None:
        found = server_schema.version(self._conn)
        if found == server_schema.LATEST:
            return
        if found is not None and found > server_schema.LATEST:
            raise DatabaseError(f"The clinic server ({_shown(self.url)}) was set up by a newer "
                                f"AWS (schema {found}); this AWS reads schemas up to "
                                f"{server_schema.LATEST}.")
        state = "has no AWS schema" if found is None else f"has the older schema {found}"
        raise DatabaseError(f"The clinic server ({_shown(self.url)}) {state}: run `python -m "
                            "awsapp server-init --server URL` as its administrator.")

    def _connection(self) -> psycopg.Connection:
        """The connection, opened again if it broke (DatabaseError if that fails)."""
        if self._conn.broken or self._conn.closed:
            self._conn = connect(self.url)
        return self._conn

    @contextmanager
    def _transaction(self, isolation: str | None = None):
        """The lock and one server transaction, committed or rolled back on any error;
        isolation: e.g. "REPEATABLE READ" for one snapshot of several queries."""
        with self._lock:
            conn = self._connection()
            with conn.transaction():
                if isolation:
                    conn.execute(f"SET TRANSACTION ISOLATION LEVEL {isolation}")
                yield conn

    # -------------------------------------------------------------- patients

    @reported_as("The patient could not be saved")
    def save_patient(self, patient: Patient, keep_uuid: bool = False) -> int:
        """As Database.save_patient: insert or update from the revision held, a copy under a
        new uuid for a uuid already here (StaleRevisionError instead with keep_uuid=True),
        PatientDeletedError for a patient moved to the trash meanwhile."""
        checked = checked_as_file(patient)
        values = _values(checked)
        with self._transaction() as c:
            row_id = patient.id
            stored = None if row_id is None else self._stored(c, row_id)
            if stored is None or stored[0] != checked.uuid:
                row_id = None  # purged meanwhile, or another database's id
            elif stored[2] is not None:
                raise PatientDeletedError(row_id)
            elif stored[1] != patient.revision:
                raise StaleRevisionError(row_id, patient.revision, stored[1])
            revision = 1 if row_id is None else stored[1] + 1
            if row_id is None:
                row_id = self._insert(c, values)
                if row_id is None:  # the uuid is taken
                    taken = c.execute("SELECT id, revision FROM patients WHERE uuid = %s",
                                      (values["uuid"],)).fetchone()
                    if keep_uuid:
                        raise StaleRevisionError(taken[0], patient.revision, taken[1])
                    values["uuid"] = str(_uuid.uuid4())
                    row_id = self._insert(c, values)
            else:
                self._update(c, row_id, values, revision)
            self._write_rows(c, row_id, checked)
        patient.id, patient.uuid, patient.revision = row_id, values["uuid"], revision
        return row_id

    @reported_as("The patient could not be updated from the file")
    def update_from(self, patient: Patient, patient_id: int,
                    revision: int | None = None) -> int:
        """As Database.update_from: overwrite patient_id with the file's content, keeping
        its id and uuid, from `revision` if given (else StaleRevisionError)."""
        checked = checked_as_file(patient)
        values = _values(checked)
        with self._transaction() as c:
            stored = self._stored(c, patient_id)
            if stored is None:
                raise UnknownPatientError(patient_id)
            if stored[2] is not None:
                raise PatientDeletedError(patient_id)
            if revision is not None and stored[1] != revision:
                raise StaleRevisionError(patient_id, revision, stored[1])
            values["uuid"] = stored[0]
            new_revision = stored[1] + 1
            self._update(c, patient_id, values, new_revision)
            self._write_rows(c, patient_id, checked)
        patient.id, patient.uuid, patient.revision = patient_id, values["uuid"], new_revision
        return patient_id

    @staticmethod
    def _stored(c, patient_id: int) -> tuple | None:
        """(uuid, revision, deleted_at) of a stored patient, its row locked to the end of
        the transaction; None if there is none."""
        return c.execute("SELECT uuid, revision, deleted_at FROM patients WHERE id = %s "
                         "FOR UPDATE", (patient_id,)).fetchone()

    @staticmethod
    def _insert(c, values: dict) -> int | None:
        """A new patient row at revision 1; None (nothing inserted) if its uuid is taken."""
        query = sql.SQL("INSERT INTO patients ({}) VALUES ({}) ON CONFLICT (uuid) DO NOTHING "
                        "RETURNING id").format(sql.SQL(", ").join(map(sql.Identifier, values)),
                                               sql.SQL(", ").join(sql.Placeholder() * len(values)))
        row = c.execute(query, tuple(values.values())).fetchone()
        return None if row is None else row[0]

    @staticmethod
    def _update(c, row_id: int, values: dict, revision: int) -> None:
        sets = sql.SQL(", ").join(sql.SQL("{} = %s").format(sql.Identifier(k)) for k in values)
        c.execute(sql.SQL("UPDATE patients SET {}, revision = %s, updated_at = now() "
                          "WHERE id = %s").format(sets),
                  (*values.values(), revision, row_id))
        c.execute("DELETE FROM visits WHERE patient_id = %s", (row_id,))
        c.execute("DELETE FROM healthy WHERE patient_id = %s", (row_id,))

    @staticmethod
    def _write_rows(c, row_id: int, checked: Patient) -> None:
        cols = ", ".join(ROW_COLUMNS)
        marks = ", ".join(["%s"] * len(ROW_COLUMNS))
        with c.cursor() as cur:
            cur.executemany(
                f"INSERT INTO visits (patient_id, position, {cols}) VALUES (%s, %s, {marks})",
                [(row_id, i, *row_values(v)) for i, v in enumerate(checked.visits)])
        if checked.healthy is not None:
            c.execute(f"INSERT INTO healthy (patient_id, {cols}) VALUES (%s, {marks})",
                      (row_id, *row_values(checked.healthy)))

    @reported_as("The patient could not be opened")
    def load_patient(self, patient_id: int) -> Patient:
        """The patient with that id (also from the trash); raises UnknownPatientError."""
        cols = ", ".join(ROW_COLUMNS)
        with self._transaction("REPEATABLE READ") as c:
            row = c.execute(f"SELECT {', '.join(PATIENT_COLUMNS)}, revision FROM patients "
                            "WHERE id = %s", (patient_id,)).fetchone()
            if row is None:
                raise UnknownPatientError(patient_id)
            visits = c.execute(f"SELECT {cols} FROM visits WHERE patient_id = %s "
                               "ORDER BY position", (patient_id,)).fetchall()
            healthy = c.execute(f"SELECT {cols} FROM healthy WHERE patient_id = %s",
                                (patient_id,)).fetchone()
        return patient_from_rows(patient_id, row, visits, healthy)

    def _summaries(self, where: str, search: str) -> list[PatientSummary]:
        params: list = []
        if search.strip():
            where += (" AND (strpos(p.name_folded, %s) > 0"
                      " OR strpos(p.register_folded, %s) > 0)")
            params += [fold(search.strip())] * 2
        # COLLATE "C": code point order, as SQLite sorts aws_fold(name) on the laptop
        query = f"""SELECT p.id, p.name, p.register_number, MAX(v.date) AS last, p.deleted_at
                    FROM patients p LEFT JOIN visits v ON v.patient_id = p.id
                    WHERE {where} GROUP BY p.id
                    ORDER BY last DESC NULLS LAST, p.name_folded COLLATE "C", p.id"""
        with self._lock:
            rows = self._connection().execute(query, params).fetchall()
        return [PatientSummary(i, n, r, last, None if gone is None else gone.astimezone(dt.UTC))
                for i, n, r, last, gone in rows]

    @reported_as("The patient could not be moved to the trash")
    def delete_patient(self, patient_id: int) -> None:
        """Move the patient to the trash (restore_patient brings it back); its revision
        stays."""
        self._set_deleted(patient_id, "now()")

    @reported_as("The patient could not be restored from the trash")
    def restore_patient(self, patient_id: int) -> None:
        self._set_deleted(patient_id, "NULL")

    def _set_deleted(self, patient_id: int, when: str) -> None:
        with self._transaction() as c:
            cur = c.execute(f"UPDATE patients SET deleted_at = {when} WHERE id = %s",
                            (patient_id,))
            if cur.rowcount == 0:
                raise UnknownPatientError(patient_id)

    @reported_as("The trash could not be emptied")
    def purge_deleted(self, older_than_days: float = 30) -> int:
        """Remove for good the patients in the trash for longer than that; returns how many."""
        limit = dt.datetime.now(dt.UTC) - dt.timedelta(days=older_than_days)
        with self._transaction() as c:
            return c.execute("DELETE FROM patients WHERE deleted_at IS NOT NULL AND "
                             "deleted_at <= %s", (limit,)).rowcount

    # -------------------------------------------------------------- sync

    @reported_as("The changes could not be read")
    def changes_since(self, seq: int) -> tuple[list[Change], int]:
        """As Database.changes_since: the patients changed after change number `seq`,
        oldest first, and the highest number seen (`seq` if none)."""
        with self._lock:
            rows = self._connection().execute(
                "SELECT uuid, revision, deleted_at IS NOT NULL, change_seq FROM patients "
                "WHERE change_seq > %s ORDER BY change_seq", (seq,)).fetchall()
        return [Change(u, r, d) for u, r, d, _ in rows], rows[-1][3] if rows else seq

    @reported_as("The server's identity could not be read")
    def server_identity(self) -> str:
        """The uuid server-init made for this server (schema 5): the laptops key their sync
        state by it, so a URL, a keyword string and a service name reaching the same server
        are one server, and a server restored elsewhere is still the same."""
        with self._lock:
            row = self._connection().execute("SELECT identity FROM aws_server").fetchone()
        return f"postgresql-{row[0]}"

    def _id_of_uuid(self, uuid: str, trash: bool = False) -> int | None:
        where = "" if trash else " AND deleted_at IS NULL"
        with self._lock:
            row = self._connection().execute(f"SELECT id FROM patients WHERE uuid = %s{where}",
                                             (uuid,)).fetchone()
        return None if row is None else row[0]

    # -------------------------------------------------------------- closing

    def close(self) -> None:
        with self._lock:
            self._conn.close()

    @staticmethod
    def _driver_reason(exc: Exception) -> str | None:
        """A psycopg error in words; None for anything else (see database.reported_as)."""
        return _reason(exc) if isinstance(exc, psycopg.Error) else None


def _values(p: Patient) -> dict:
    """The patient row's values for the server: the laptop's, with a real date and the
    folded name and register number for the search."""
    values = patient_values(p)
    values.update(birth_date=p.birth_date, name_folded=fold(p.name),
                  register_folded=fold(p.register_number))
    return values


