"""Conflict copies: a patient changed on both sides that the sync could not merge, kept as
two versions on the laptop until the therapist settles them.

A sync (sync.py) never overwrites either side's change with the other's. When it cannot
merge them, it keeps the server's version beside the laptop's as a patient of its own
marked conflict_of (the laptop's uuid), and notes in sync_state which server revision that
copy holds; the copy is read-only (Database refuses its save, ConflictCopyError) and never
synced. Settling (resolve_conflict) is the therapist's: the chosen or merged version
replaces the laptop's, the copy goes to the trash marked settled_of, and the next sync
pushes the choice over exactly the server revision that was seen.

Apart from the exchange because it is a different job with its own readers: the exchange
only decides that a patient is in conflict; keeping and replacing the copy, listing the
conflicts and settling them work on the laptop alone (never on the server), and the window
(gui/sync_dialog.py, gui/read_only.py) uses them without running a sync.
"""

from __future__ import annotations

import uuid as _uuid

from .database import Database
from .patient import Patient
from .store import reported_as
from .sync_state import (
    SyncRecord,
    content_json,
    content_without_uuid,
    patient_from_content,
    write_record,
)


class NoConflictError(LookupError):
    """resolve_conflict for a patient that is not in conflict."""

    def __str__(self) -> str:
        return f"patient {self.args[0]} is not in conflict"


def keep_conflict_copy(laptop: Database, key: str, uuid: str, rec: SyncRecord | None,
                       theirs: Patient, deleted: bool) -> SyncRecord:
    """Keep the server's version beside the laptop's, as a patient of its own marked
    conflict_of; the laptop's version and its sync state stay as they are, and the state
    notes the server revision (and trash state) the copy holds. Returns that state, as
    written in the same laptop transaction as the copy."""
    copy = patient_from_content(content_without_uuid(theirs), str(_uuid.uuid4()))
    rec = rec or SyncRecord(None, None, False, None)
    kept = SyncRecord(rec.local_revision, rec.server_revision, rec.deleted, rec.base,
                      theirs.revision, deleted)
    with laptop.transaction() as conn:
        laptop.save_patient(copy)
        conn.execute("UPDATE patients SET conflict_of = ? WHERE id = ?", (uuid, copy.id))
        write_record(conn, uuid, key, kept)
    return kept


def replace_conflict_copy(laptop: Database, key: str, uuid: str, rec: SyncRecord,
                          theirs: Patient, deleted: bool) -> SyncRecord:
    """The server changed again while the patient is in conflict: its copy is replaced by
    the newest server version `theirs`, so the therapist settles against that one. One
    laptop transaction; returns the sync state as keep_conflict_copy."""
    with laptop.transaction() as conn:
        conn.execute("DELETE FROM patients WHERE conflict_of = ?", (uuid,))
        return keep_conflict_copy(laptop, key, uuid, rec, theirs, deleted)


@reported_as("The conflicts could not be read")
def conflicts(laptop: Database) -> list[tuple[int, int]]:
    """The patients in conflict: (id of the laptop's version, id of the server's version
    kept beside it), for the window to show side by side."""
    with laptop._transaction("BEGIN") as conn:  # a reader: never queues behind a writer
        return conn.execute("SELECT o.id, c.id FROM patients c JOIN patients o ON "
                            "o.uuid = c.conflict_of ORDER BY o.id").fetchall()


@reported_as("The conflict could not be resolved")
def resolve_conflict(laptop: Database, uuid: str, chosen: Patient) -> int:
    """Settle the conflict of the patient `uuid` with the version the therapist chose or
    merged: it replaces the laptop's version (same id and uuid, back from the trash if it
    was there), the server's copy goes to the trash (still there to look at, never synced),
    and the sync state now says the server's version was seen, so the next sync pushes
    `chosen` over exactly that server revision.
    chosen.revision is the laptop version's revision the dialog was opened on: a save
    made meanwhile (another window or program) is not overwritten, StaleRevisionError.
    Returns the patient's id; NoConflictError if it is not in conflict, DatabaseError if the
    database refuses (nothing is changed then). One transaction."""
    with laptop.transaction() as conn:
        row = conn.execute("SELECT server, conflict_revision, conflict_deleted FROM "
                           "sync_state WHERE uuid = ? AND conflict_revision IS NOT NULL",
                           (uuid,)).fetchone()
        copy = conn.execute("SELECT id FROM patients WHERE conflict_of = ?",
                            (uuid,)).fetchone()
        original = laptop.id_of_uuid(uuid)
        if row is None or copy is None or original is None:
            raise NoConflictError(uuid)
        theirs = laptop.load_patient(copy[0])
        base = content_json(patient_from_content(content_without_uuid(theirs), uuid))
        if original in {s.id for s in laptop.list_deleted()}:
            laptop.restore_patient(original)
        patient = patient_from_content(content_without_uuid(chosen), uuid)
        laptop.update_from(patient, original, revision=chosen.revision)
        # settled: kept in the trash with its visits, to look at again, never synced
        conn.execute("UPDATE patients SET conflict_of = NULL, settled_of = ? WHERE id = ?",
                     (uuid, copy[0]))
        if copy[0] not in {s.id for s in laptop.list_deleted()}:
            laptop.delete_patient(copy[0])
        write_record(conn, uuid, row[0], SyncRecord(None, row[1], bool(row[2]), base))
    chosen.id, chosen.uuid, chosen.revision = original, uuid, patient.revision
    return original
