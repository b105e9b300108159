"""The patient a window shows, and whether the database has every edit of it (no Qt).

The window asks its session to save after every completed field. A save either stores the
patient, or says why it could not: the database failed (`FAILED`: the window warns until a
retry succeeds and asks before the form is replaced or closed), or the patient was saved
meanwhile by another window or computer (`CONFLICT`: this form's edits would overwrite that
save, so the therapist chooses to reload it or keep this version as a copy). Nothing here
asks a question: the window does, and tells the session the answer. Kept apart from the
window so the rules are tested without a screen (tests/test_records_session.py).
"""

from __future__ import annotations

import uuid as _uuid
from dataclasses import dataclass
from enum import Enum
from typing import TYPE_CHECKING

from . import aws_file
from .aws_file import PatientDataError
from .database import Database
from .patient import Patient
from .store import DatabaseError, PatientDeletedError, PatientInTrashError, StaleRevisionError

if TYPE_CHECKING:
    from .store import FileMatch


class SaveStatus(Enum):
    SAVED = "saved"  # the database has every edit now
    UNCHANGED = "unchanged"  # nothing to save: no edit, or an untouched new sheet
    FAILED = "failed"  # not stored; `message` says why
    CONFLICT = "conflict"  # not stored: the database holds a newer revision


@dataclass(frozen=True)
class SaveResult:
    status: SaveStatus
    message: str = ""

    @property
    def ok(self) -> bool:
        """Nothing typed is only in the form."""
        return self.status in (SaveStatus.SAVED, SaveStatus.UNCHANGED)


class PatientSession:
    """The current patient, its unsaved edits and the last save's trouble, if any."""

    def __init__(self, db: Database | None, no_database: str = ""):
        self.db = db
        self.no_database = no_database  # why there is no database, when there is none
        self.patient = Patient()
        self.dirty = False  # edits not yet in the database
        self.problem: str | None = None  # why the last save failed, as a sentence
        self.reason: str | None = None  # the same in a few words ("the disk is full")
        self.conflict = False  # the last save met a newer revision

    def load(self, patient: Patient) -> None:
        """Show another patient: its stored state is the starting point."""
        self.patient = patient
        self.discard()

    def edited(self) -> None:
        self.dirty = True

    def is_untouched_new(self) -> bool:
        """A new sheet nobody typed into is not a patient yet: nothing to save or lose."""
        p = self.patient
        return p.id is None and not p.name and not p.visits and p.healthy is None \
            and not p.typed and not (p.notes or p.register_number or p.diagnosis).strip()

    def save(self) -> SaveResult:
        """Store the patient (as the window last wrote the form into it) if it has edits."""
        if not self.dirty or self.is_untouched_new():
            return SaveResult(SaveStatus.UNCHANGED)
        if self.db is None:
            return self._failed(self.no_database)
        try:
            self.db.save_patient(self.patient)
        except (StaleRevisionError, PatientDeletedError) as exc:
            # saved or moved to the trash elsewhere meanwhile: not overwritten, not revived
            self.conflict = True
            self.problem = self.reason = str(exc)
            return SaveResult(SaveStatus.CONFLICT, str(exc))
        except (PatientDataError, DatabaseError, OSError) as exc:
            return self._failed(str(exc), getattr(exc, "reason", None))
        self.discard()
        return SaveResult(SaveStatus.SAVED, self.db.backup_problem or "")

    def _failed(self, message: str, reason: str | None = None) -> SaveResult:
        self.problem, self.reason = message, reason or message
        return SaveResult(SaveStatus.FAILED, message)

    def keep_copy(self) -> SaveResult:
        """After a conflict: store this form's version as a new patient beside the other."""
        p = self.patient
        p.id, p.uuid, p.revision = None, str(_uuid.uuid4()), 0
        self.conflict = False
        self.dirty = True
        return self.save()

    def reload(self) -> Patient:
        """After a conflict: take the stored (newer) revision; this form's edits go."""
        patient = self.db.load_patient(self.patient.id)
        self.load(patient)
        return patient

    def discard(self) -> None:
        """The edits are stored, or the therapist chose to drop them: nothing is pending."""
        self.dirty = False
        self.problem = self.reason = None
        self.conflict = False

    # --- .aws files --------------------------------------------------------------------
    def match_file(self, path) -> tuple[Patient, FileMatch | None]:
        """The file's patient and how it relates to the stored ones (None: no database);
        raises PatientFileError for a bad file."""
        patient = aws_file.load_patient(path)
        return patient, None if self.db is None else self.db.match_file(patient)

    def adopt_file(self, patient: Patient, match: FileMatch | None, update: bool) -> SaveResult:
        """Show a file's patient under the identity rules of `awsapp import`: an unchanged
        file opens the stored patient, a new one is stored, a changed one updates the stored
        patient (`update`) or is kept beside it as a copy.

        An open that fails (the database refuses or fails) raises and leaves the session
        exactly as it was: the patient shown before stays the one the next save writes.
        Only a stored patient changed meanwhile (while "Update?" was asked) is not a
        failure of the open: the file's version is shown, unsaved, to be kept as a copy."""
        if match is None:
            self.load(patient)
            self.dirty = True
            return self._failed(self.no_database)
        if match.kind == "trash":  # one file is one patient: restored, not stored twice
            raise PatientInTrashError(match.patient_id)
        if match.kind == "same":
            self.load(self.db.load_patient(match.patient_id))
            return SaveResult(SaveStatus.UNCHANGED)
        if match.kind == "changed" and update:
            try:  # only over the revision compared: a save made meanwhile is not replaced
                self.db.update_from(patient, match.patient_id, revision=match.revision)
            except StaleRevisionError as exc:
                self.load(patient)
                self.dirty = True
                return self._failed(str(exc), getattr(exc, "reason", None))
            self.load(self.db.load_patient(match.patient_id))
            return SaveResult(SaveStatus.SAVED, self.db.backup_problem or "")
        patient.id, patient.revision = None, 0
        if match.kind == "changed":
            patient.uuid = str(_uuid.uuid4())
        self.db.save_patient(patient)  # raises before the session takes the patient
        self.load(patient)
        return SaveResult(SaveStatus.SAVED, self.db.backup_problem or "")
