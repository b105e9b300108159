"""The laptop database's (database.py) dealings with SQLite itself: its errors in words a
therapist can act on, and the write transaction (the writer lock taken up front, every
failure rolled back, nested use a savepoint)."""

from __future__ import annotations

import errno
import sqlite3
import threading

from awsapp.engine.translatable import QT_TRANSLATE_NOOP

from .store import DISK_FULL, Reason


def sqlite_reason(exc: sqlite3.Error, busy_timeout_ms: int) -> Reason:
    """What went wrong, in words a therapist can act on; sqlite's own text when there are
    none (the error name when sqlite gives one, else its message)."""
    name = getattr(exc, "sqlite_errorname", None) or ""
    text = str(exc)
    low = text.lower()
    if name.startswith("SQLITE_FULL") or "disk is full" in low:
        template = DISK_FULL
    elif name.startswith("SQLITE_READONLY") or "readonly database" in low:
        template = QT_TRANSLATE_NOOP("DatabaseReason", "the database file is read-only")
    elif name.startswith("SQLITE_BUSY") or low.startswith("database is locked"):
        template = QT_TRANSLATE_NOOP(
            "DatabaseReason", "another program holds the database (tried for {seconds} s)")
    elif name.startswith("SQLITE_IOERR") or "disk i/o error" in low:
        template = QT_TRANSLATE_NOOP(
            "DatabaseReason", "the disk could not be read or written (disk I/O error)")
    elif name in ("SQLITE_CORRUPT", "SQLITE_NOTADB") or "malformed" in low:
        template = QT_TRANSLATE_NOOP("DatabaseReason", "the database file is damaged ({text})")
    elif name.startswith("SQLITE_CANTOPEN") or "unable to open" in low:
        template = QT_TRANSLATE_NOOP(
            "DatabaseReason",
            "the database file cannot be reached; is its disk still there? ({text})")
    else:
        template = QT_TRANSLATE_NOOP("DatabaseReason", "the database reported an error ({text})")
    return Reason.of(template, text=text, seconds=busy_timeout_ms / 1000)


def os_reason(exc: OSError) -> str | Reason:
    """A file error of the backups in words: the disk is full, or what the system said
    about which file (in the system's words, untranslated)."""
    if exc.errno == errno.ENOSPC:
        return Reason.of(DISK_FULL)
    where = f" ({exc.filename})" if exc.filename else ""
    return f"{(exc.strerror or str(exc)).lower()}{where}"


class Transaction:
    """BEGIN IMMEDIATE ... COMMIT, or ROLLBACK on any error (the writer lock up front, so
    two writers queue on the busy timeout instead of failing mid-transaction). A COMMIT
    that fails (disk full, I/O error) is rolled back too: the connection never stays inside
    a transaction that holds the write lock and hides the next saves.

    Inside a transaction of the same thread (Database.transaction) it is a SAVEPOINT, so
    the outer transaction commits or rolls back everything together."""

    def __init__(self, conn: sqlite3.Connection, lock: threading.RLock, begin: str):
        self.conn, self.lock, self.begin = conn, lock, begin
        self.nested = False

    def __enter__(self):
        self.lock.acquire()
        try:
            self.nested = self.conn.in_transaction  # ours: the lock is held meanwhile
            self.conn.execute("SAVEPOINT aws_nested" if self.nested else self.begin)
        except BaseException:
            self.lock.release()
            raise
        return self.conn

    def __exit__(self, exc_type, exc, tb):
        try:
            if self.nested:
                self._leave_savepoint(exc_type is not None)
            elif exc_type is not None:
                self._rollback(exc)
            else:
                try:
                    self.conn.execute("COMMIT")
                except BaseException as failed:
                    self._rollback(failed)
                    raise
        finally:
            self.lock.release()
        return False

    def _leave_savepoint(self, failed: bool) -> None:
        """Keep the nested changes for the outer COMMIT, or undo only them on an error (if
        sqlite has not rolled back the whole transaction by itself already)."""
        if not self.conn.in_transaction:
            return
        if failed:
            self.conn.execute("ROLLBACK TO aws_nested")
        self.conn.execute("RELEASE aws_nested")

    def _rollback(self, cause: BaseException) -> None:
        """ROLLBACK if sqlite has not already rolled back by itself; a ROLLBACK that fails
        too is noted on the error being raised, which stays the one reported."""
        if not self.conn.in_transaction:
            return
        try:
            self.conn.execute("ROLLBACK")
        except sqlite3.Error as exc:
            cause.add_note(f"ROLLBACK failed too: {exc}")
