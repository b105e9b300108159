"""Synchronising a laptop's database with the clinic's shared register, patient by patient.

The laptop keeps working offline; a sync then pushes what changed here and pulls what
changed on the server, by uuid and revision (schema 7, sync_state: both revisions, the trash
state and the content at the last sync). A patient changed on one side only is copied to the
other; changed on both, it is merged three-way against that content when only visits were
added and no header field was changed on both sides, else both versions are kept here as a
conflict (the server's as a second patient marked conflict_of) for the therapist to resolve.

This module is the exchange itself: reading both sides' changes, deciding each patient,
pushing, pulling and recording what was done. Its other concerns have modules of their
own, each to be read without the exchange: the three-way merge's rule (sync_merge.py,
content only); keeping the server's version as a conflict copy, listing and settling the
conflicts (sync_conflicts.py, on the laptop alone: the window settles without a sync); and
what a sync remembers of a patient, its sync_state row, with the content versions are
compared by (sync_state.py, shared by all three). NoConflictError, conflicts,
resolve_conflict, merge and content_json stay importable from here.

The state is kept per server under the server's own identity (server_identity(): the uuid
server-init made, or a stand-in file's own), so the same server reached by a URL, a keyword
string or a service name is one server. A patient one side cannot take (the laptop's
checks or the server's constraints refuse it) is skipped: one line why in the sync log
(sync_skipped) and the summary, every other patient syncs, the change number moves past it,
and each later sync tries it again until it goes through.

Written against what both storages provide (save_patient with a revision check and
keep_uuid, update_from, load_patient, delete/restore, id_of_uuid, changes_since), so the
server is the SQLite Database in tests and the PostgreSQL one in a clinic. Kill-safe: a
pulled patient and its sync state are one laptop transaction; a push is noted before it is
sent and recorded after it, so one whose answer was lost (a kill, a dropped connection) is
recognised next time as this laptop's own; the server's change number is only advanced once
every change up to it is applied.
"""

from __future__ import annotations

import datetime as dt
import sqlite3
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from urllib.parse import urlsplit, urlunsplit

from .aws_file import PatientDataError
from .database import Database
from .patient import Patient
from .sqlite_driver import sqlite_reason
from .store import (
    Change,
    DatabaseError,
    PatientDeletedError,
    StaleRevisionError,
    UnknownPatientError,
)
from .sync_conflicts import (
    NoConflictError,
    conflicts,
    keep_conflict_copy,
    replace_conflict_copy,
    resolve_conflict,
)
from .sync_merge import merge, merge_base
from .sync_state import (
    SyncRecord,
    content_json,
    content_without_uuid,
    patient_from_content,
    write_record,
)

__all__ = ["EVERY_CHANGE", "SyncSummary", "open_server", "server_key", "skipped", "sync",
           # where they were before sync_conflicts, sync_merge and sync_state: importable
           # from here as well
           "NoConflictError", "conflicts", "content_json", "merge", "resolve_conflict"]

_REFUSED = (StaleRevisionError, PatientDeletedError)
EVERY_CHANGE = -1
"""changes_since(EVERY_CHANGE) lists every patient: rows older than schema 6 have
change_seq 0."""


@dataclass
class SyncSummary:
    """What a sync did. error: one line saying why it stopped early (the server went away,
    a database refused), None if it ran to the end; cancelled: cancel() stopped it. Either
    way the laptop is consistent and the next sync continues."""

    pushed: int = 0
    pulled: int = 0
    conflicts: int = 0
    merged: int = 0
    error: str | None = None
    cancelled: bool = False
    skipped: list[str] = field(default_factory=list)
    """One line per patient this sync could not take: who, and why (sync_skipped)."""

    def line(self) -> str:
        skipped = f", skipped {len(self.skipped)}" if self.skipped else ""
        return (f"pushed {self.pushed}, pulled {self.pulled}, conflicts {self.conflicts}, "
                f"merged {self.merged}{skipped}")

    def counts(self) -> dict:
        return {"pushed": self.pushed, "pulled": self.pulled, "conflicts": self.conflicts,
                "merged": self.merged}


@dataclass(frozen=True)
class _Side:
    """A patient on one side now: its id there, revision and trash state."""

    id: int
    revision: int
    deleted: bool



def open_server(target: str):
    """The clinic's storage for a sync: PostgreSQL for a postgresql:// URL or a service
    (awsapp.records.storage), else an existing AWS database file standing in for it.
    DatabaseError with one line if it cannot be opened (the window shows it, the command
    line exits 2 with it)."""
    from .storage import is_server_target, open_storage

    if is_server_target(target):
        return open_storage(target)
    if not Path(target).is_file():
        raise DatabaseError(f"{target}: no such server database file")
    return Database(target)


def server_key(target: str) -> str:
    """The identity of a server for the laptop's sync state: a URL without its password
    (it must never be stored), a service name, or a file's absolute path."""
    if "://" in target:
        parts = urlsplit(target)
        host = parts.hostname or ""
        if parts.port:
            host += f":{parts.port}"
        if parts.username:
            host = f"{parts.username}@{host}"
        return urlunsplit((parts.scheme, host, parts.path, parts.query, ""))
    if target.startswith("service="):
        return target
    return str(Path(target).resolve())


def sync(laptop: Database, server, *, server_key: str | None = None,
         progress: Callable[[float], None] | None = None,
         cancel: Callable[[], bool] | None = None) -> SyncSummary:
    """Push the laptop's changes to `server` and pull everyone else's, patient by patient.

    server_key: the key an earlier AWS kept this server's state under (server_key() of the
    address), adopted by the server's identity; progress(fraction) is called after each
    patient; cancel() is asked between patients, True stops the sync. Errors do not leave:
    a DatabaseError of either side ends the sync with SyncSummary.error set, what was done
    until then stays done, and the next sync continues from there; a patient refused by
    one side is skipped (SyncSummary.skipped).
    """
    summary = SyncSummary()
    try:
        key = server.server_identity()
        if server_key is not None and server_key != key:
            _adopt(laptop, server_key, key)
        _Run(laptop, server, key, summary).run(progress, cancel)
    except DatabaseError as exc:
        summary.error = " ".join(str(exc).split())  # one line, whatever the server said
    except sqlite3.Error as exc:  # the sync's own bookkeeping on the laptop
        summary.error = (f"The sync could not be recorded on this laptop: "
                         f"{sqlite_reason(exc, laptop.busy_timeout_ms)}.")
    return summary


def _adopt(laptop: Database, old: str, key: str) -> None:
    """The sync state an earlier AWS keyed by the address moves to the server's identity
    (what the identity already holds wins)."""
    with laptop.transaction() as conn:
        for table in ("sync_state", "sync_server"):
            conn.execute(f"UPDATE OR IGNORE {table} SET server = ? WHERE server = ?",
                         (key, old))
            conn.execute(f"DELETE FROM {table} WHERE server = ?", (old,))


def _refused(exc: Exception) -> bool:
    """A refusal of this one patient (its data breaks a check of the laptop or a constraint
    of the server), not of the whole sync (a lost connection, a full disk)."""
    if isinstance(exc, PatientDataError):
        return True
    cause = exc.__cause__
    if isinstance(cause, sqlite3.IntegrityError | sqlite3.DataError):
        return True
    state = getattr(cause, "sqlstate", None) or ""  # psycopg: data or integrity classes
    return state[:2] in ("22", "23")


def skipped(laptop: Database) -> list[tuple[str, str, str]]:
    """The sync log: (name, reason, when) of each patient a sync could not take, for the
    sync dialog; every sync tries them again."""
    with laptop._transaction("BEGIN") as conn:
        return conn.execute("SELECT name, reason, at FROM sync_skipped ORDER BY at, name"
                            ).fetchall()


class _Run:
    """One sync: the state read at its start, and the decision for each patient."""

    def __init__(self, laptop: Database, server, key: str, summary: SyncSummary):
        self.laptop, self.server, self.key, self.summary = laptop, server, key, summary
        self.complete = True  # every server change up to self.top applied (or in conflict)
        with laptop.transaction() as conn:
            self.records = {row[0]: SyncRecord(row[1], row[2], bool(row[3]), row[4], row[5],
                                               None if row[6] is None else bool(row[6]),
                                               row[7], row[8])
                            for row in conn.execute(
                                "SELECT uuid, local_revision, server_revision, deleted, base,"
                                " conflict_revision, conflict_deleted, pushing, pushing_from "
                                "FROM sync_state WHERE server = ?", (key,))}
            copies = conn.execute("SELECT uuid, conflict_of FROM patients WHERE conflict_of IS "
                                  "NOT NULL OR settled_of IS NOT NULL").fetchall()
            seen = conn.execute("SELECT pulled_seq FROM sync_server WHERE server = ?",
                                (key,)).fetchone()
            self.skipped = {row[0] for row in conn.execute(
                "SELECT uuid FROM sync_skipped WHERE server = ?", (key,))}
        self.in_conflict = {of for _, of in copies if of is not None}
        changes, self.top = server.changes_since(EVERY_CHANGE if seen is None else seen[0])
        self.remote = {c.uuid: c for c in changes}
        for uuid in self.skipped - set(self.remote):  # as it is now: the number moved past
            now = self._server_now(uuid)
            if now is not None:
                self.remote[uuid] = Change(uuid, now.revision, now.deleted)
        copies = {uuid for uuid, _ in copies}  # never synced, also once settled
        self.local = {c.uuid: c for c in laptop.changes_since(EVERY_CHANGE)[0]
                      if c.uuid not in copies}

    def run(self, progress, cancel) -> None:
        todo = list(self.remote)  # the skipped ones among them (__init__)
        todo += [u for u, c in self.local.items() if u not in self.remote
                 and self._changed(c, self.records.get(u), local=True)]
        for done, uuid in enumerate(todo):
            if cancel is not None and cancel():
                self.summary.cancelled = True
                return
            try:
                self._one(uuid)
            except UnknownPatientError:  # emptied from a trash meanwhile: the next sync
                self.complete = False
            except (PatientDataError, DatabaseError) as exc:
                if not _refused(exc):
                    raise
                self._skip(uuid, exc)
            else:
                if uuid in self.skipped:
                    self._unskip(uuid)
            if progress is not None:
                progress((done + 1) / len(todo))
        if self.complete:
            with self.laptop.transaction() as conn:
                conn.execute("INSERT OR REPLACE INTO sync_server (server, pulled_seq) "
                             "VALUES (?, ?)", (self.key, self.top))
        if progress is not None and not todo:
            progress(1.0)

    def _skip(self, uuid: str, exc: Exception) -> None:
        """Note the patient in the sync log with one line why; the sync goes on."""
        reason = " ".join(str(exc).split())
        name = self._name(uuid)
        with self.laptop.transaction() as conn:
            conn.execute("INSERT OR REPLACE INTO sync_skipped (server, uuid, name, reason, at) "
                         "VALUES (?, ?, ?, ?, ?)",
                         (self.key, uuid, name, reason,
                          dt.datetime.now(dt.UTC).strftime("%Y-%m-%d %H:%M:%S UTC")))
        self.summary.skipped.append(f"{name}: {reason}")

    def _unskip(self, uuid: str) -> None:
        with self.laptop.transaction() as conn:
            conn.execute("DELETE FROM sync_skipped WHERE server = ? AND uuid = ?",
                         (self.key, uuid))

    def _name(self, uuid: str) -> str:
        """The patient's name as either side has it, else its uuid (for the sync log)."""
        for db in (self.laptop, self.server):
            try:
                pid = db.id_of_uuid(uuid)
                name = None if pid is None else db.load_patient(pid).name.strip()
            except (DatabaseError, PatientDataError, ValueError):
                continue
            if name:
                return f"{name[:60]} ({uuid[:8]})"
        return uuid

    @staticmethod
    def _changed(change, rec: SyncRecord | None, local: bool) -> bool:
        if rec is None:
            return True
        revision = rec.local_revision if local else rec.server_revision
        return change.revision != revision or change.deleted != rec.deleted

    # ------------------------------------------------------------------ deciding

    def _one(self, uuid: str) -> None:
        rec = self.records.get(uuid)
        if rec is not None and rec.conflict_revision is not None:
            if uuid in self.in_conflict:  # waits for resolve_conflict, against the newest
                rc = self.remote.get(uuid)
                if rc is not None and (rc.revision, rc.deleted) != (rec.conflict_revision,
                                                                    rec.conflict_deleted):
                    self._refresh_conflict(uuid, rec, rc)
                return
            # the server's copy was removed for good: the laptop's version was chosen
            rec = replace(rec, local_revision=None, server_revision=rec.conflict_revision,
                          deleted=rec.conflict_deleted, base=None, conflict_revision=None,
                          conflict_deleted=None)
        lc, rc = self.local.get(uuid), self.remote.get(uuid)
        local = None if lc is None else _Side(self.laptop.id_of_uuid(uuid), lc.revision,
                                              lc.deleted)
        if rc is not None or rec is not None:
            # not among the server's changes: as it was at the last sync
            revision, deleted = (rc.revision, rc.deleted) if rc else (rec.server_revision,
                                                                      rec.deleted)
            sid = self.server.id_of_uuid(uuid)
            remote = None if sid is None else _Side(sid, revision, deleted)  # None: purged
            remote_changed = remote is not None and self._changed(remote, rec, local=False)
        else:  # never synced here, and not among the server's changes: is it there?
            remote = self._server_now(uuid)
            remote_changed = remote is not None
        local_changed = lc is not None and self._changed(lc, rec, local=True)
        if local_changed and remote_changed:
            self._both(uuid, rec, local, remote)
        elif local_changed:
            self._push(uuid, rec, local, remote)
        elif remote_changed:
            self._pull(uuid, rec, local, remote)

    def _server_now(self, uuid: str) -> _Side | None:
        """The server's patient as it is now (after a refused push, or one the changes
        did not name), None if it has none."""
        sid = self.server.id_of_uuid(uuid)
        if sid is None:
            return None
        revision = self.server.load_patient(sid).revision
        deleted = sid in {s.id for s in self.server.list_deleted()}
        return _Side(sid, revision, deleted)

    def _push(self, uuid: str, rec: SyncRecord | None, local: _Side, remote: _Side | None) -> None:
        patient = self.laptop.load_patient(local.id)
        content = content_json(patient)
        write = rec is None or rec.base != content
        try:
            if write or remote is None:
                self._pushing(uuid, rec, content, None)
            else:  # _apply checks no revision when only the trash state is sent
                _unmoved(self.server, remote)
            sid, revision = _apply(self.server, remote, patient, local.deleted, write,
                                   on_laptop=False)
        except _REFUSED:  # changed on the server after its changes were read
            now = self._server_now(uuid)
            if now is None or rec is None or not self._changed(now, rec, local=False):
                self.complete = False
            else:
                self._both(uuid, rec, local, now)
            return
        with self.laptop.transaction() as conn:
            self._record(conn, uuid, SyncRecord(patient.revision, revision, local.deleted, content))
        self.summary.pushed += 1

    def _pull(self, uuid: str, rec: SyncRecord | None, local: _Side | None, remote: _Side) -> None:
        patient = self.server.load_patient(remote.id)
        content = content_json(patient)
        try:
            with self.laptop.transaction() as conn:
                _, revision = _apply(self.laptop, local, patient, remote.deleted,
                                     rec is None or rec.base != content, on_laptop=True)
                self._record(conn, uuid, SyncRecord(revision, patient.revision,
                                                    remote.deleted, content))
        except _REFUSED:  # saved here meanwhile in a window: the next sync sees both
            self.complete = False
            return
        self.summary.pulled += 1

    def _both(self, uuid: str, rec: SyncRecord | None, local: _Side, remote: _Side) -> None:
        mine = self.laptop.load_patient(local.id)
        theirs = self.server.load_patient(remote.id)
        local = _Side(local.id, mine.revision, local.deleted)  # as loaded: the merge's
        remote = _Side(remote.id, theirs.revision, remote.deleted)  # revision checks
        if (content_without_uuid(mine) == content_without_uuid(theirs)
                and local.deleted == remote.deleted):
            with self.laptop.transaction() as conn:  # the same change, or a push not recorded
                self._record(conn, uuid, SyncRecord(mine.revision, theirs.revision,
                                                    local.deleted, content_json(mine)))
            return
        base = merge_base(rec, theirs)
        merged = None
        if base is not None and not (local.deleted or remote.deleted):
            merged = merge(base, content_without_uuid(mine), content_without_uuid(theirs))
        if merged is None:
            self._conflict(uuid, rec, theirs, remote.deleted)
            return
        patient = patient_from_content(merged, uuid)
        content = content_json(patient)
        try:
            server_revision = theirs.revision
            if merged != content_without_uuid(theirs):
                self._pushing(uuid, rec, content, content_json(mine))
                _, server_revision = _apply(self.server, remote, patient, False, True,
                                            on_laptop=False)
            with self.laptop.transaction() as conn:
                _, revision = _apply(self.laptop, local, patient, False,
                                     merged != content_without_uuid(mine), on_laptop=True)
                self._record(conn, uuid, SyncRecord(revision, server_revision, False, content))
        except _REFUSED:  # one side changed again meanwhile: the next sync decides anew
            self.complete = False
            return
        if merged == content_without_uuid(mine):  # the server held only this laptop's push
            self.summary.pushed += 1
        else:
            self.summary.merged += 1

    def _pushing(self, uuid: str, rec: SyncRecord | None, content: str, made_from: str | None):
        """Note what is about to be pushed (and the laptop's content it was merged from),
        so that a push whose record a kill or a lost connection prevented is recognised
        next time as this laptop's own (merge_base), not as someone else's change."""
        rec = rec or SyncRecord(None, None, False, None)
        with self.laptop.transaction() as conn:
            self._record(conn, uuid, replace(rec, pushing=content, pushing_from=made_from))

    def _conflict(self, uuid: str, rec: SyncRecord | None, theirs: Patient,
                  deleted: bool) -> None:
        """Keep the server's version as a conflict copy (sync_conflicts)."""
        self.records[uuid] = keep_conflict_copy(self.laptop, self.key, uuid, rec, theirs,
                                                deleted)
        self.summary.conflicts += 1

    def _refresh_conflict(self, uuid: str, rec: SyncRecord, rc) -> None:
        """The server changed again while the patient is in conflict: its copy is replaced
        by the newest server version (sync_conflicts), so the change is not skipped when
        the change number moves past it."""
        sid = self.server.id_of_uuid(uuid)
        if sid is None:  # purged on the server meanwhile: the next sync sees it
            self.complete = False
            return
        theirs = self.server.load_patient(sid)
        self.records[uuid] = replace_conflict_copy(self.laptop, self.key, uuid, rec, theirs,
                                                   rc.deleted)
        self.summary.conflicts += 1

    def _record(self, conn, uuid: str, rec: SyncRecord) -> None:
        write_record(conn, uuid, self.key, rec)
        self.records[uuid] = rec


def _unmoved(db, side: _Side) -> None:
    """StaleRevisionError if `db`'s patient is no longer at the revision `side` holds."""
    now = db.load_patient(side.id).revision
    if now != side.revision:
        raise StaleRevisionError(side.id, side.revision, now)


def _apply(db, side: _Side | None, patient: Patient, deleted: bool, write: bool,
           on_laptop: bool) -> tuple[int, int]:
    """Make `db`'s patient (side: as it is there; None: it has none) hold `patient`'s
    content (if `write`) and trash state; returns its (id, revision) there. The content is
    written only from the revision `side` holds, so a change made there meanwhile is refused
    (StaleRevisionError) rather than overwritten, and a new patient keeps its uuid."""
    fresh = patient_from_content(content_without_uuid(patient), patient.uuid)
    if side is None:
        db.save_patient(fresh, keep_uuid=True)
        side = _Side(fresh.id, fresh.revision, False)
        write = False
    revision, in_trash = side.revision, side.deleted
    if in_trash and (write or not deleted):
        db.restore_patient(side.id)
        in_trash = False
    if write:
        if on_laptop:
            db.update_from(fresh, side.id, revision=side.revision)
        else:
            fresh.id, fresh.revision = side.id, side.revision
            db.save_patient(fresh)
        revision = fresh.revision
    if deleted and not in_trash:
        db.delete_patient(side.id)
    return side.id, revision
