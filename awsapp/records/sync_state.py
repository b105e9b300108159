"""What a sync remembers of each patient, and the content two versions are compared by.

Shared by the exchange (sync.py) and the conflict copies and their settling
(sync_conflicts.py): both read and write a patient's row of sync_state (schema 7), and both
compare and rebuild a patient by its .aws content. Kept apart from either so that neither
imports the other's insides: the exchange decides, the conflict module keeps and settles,
and both record what they did in the same words.
"""

from __future__ import annotations

import json
from dataclasses import dataclass

from . import aws_file
from .patient import Patient


@dataclass(frozen=True)
class SyncRecord:
    """A patient's row of sync_state: both sides as they were at its last sync."""

    local_revision: int | None
    server_revision: int | None
    deleted: bool
    base: str | None  # the content (content_json) at the last sync
    conflict_revision: int | None = None  # the server version held as a conflict copy
    conflict_deleted: bool | None = None
    pushing: str | None = None  # the content of a push not yet recorded (merge_base)
    pushing_from: str | None = None  # the laptop's content a pushed merge was made from


def write_record(conn, uuid: str, key: str, rec: SyncRecord) -> None:
    """Store `rec` as the patient's sync state with the server `key`, inside the caller's
    laptop transaction (so it is kept together with the change it records)."""
    conn.execute("INSERT OR REPLACE INTO sync_state (uuid, server, local_revision, "
                 "server_revision, deleted, base, conflict_revision, conflict_deleted, "
                 "pushing, pushing_from) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                 (uuid, key, rec.local_revision, rec.server_revision, int(rec.deleted),
                  rec.base, rec.conflict_revision,
                  None if rec.conflict_deleted is None else int(rec.conflict_deleted),
                  rec.pushing, rec.pushing_from))


def content_json(patient: Patient) -> str:
    """A patient's content as text (the .aws patient object), equal for equal content."""
    return json.dumps(aws_file.patient_dict(patient), ensure_ascii=False, sort_keys=True)


def content_without_uuid(patient: Patient) -> dict:
    """What two versions of a patient compare by: its .aws content without the uuid."""
    data = aws_file.patient_dict(patient)
    del data["uuid"]
    return data


def patient_from_content(data: dict, uuid: str) -> Patient:
    """A fresh Patient (no id) from a content dict, under `uuid`."""
    return aws_file.from_document({"format": aws_file.FORMAT, "version": aws_file.VERSION,
                                   "patient": {**data, "uuid": uuid}})
