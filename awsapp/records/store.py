"""What the two patient stores (the laptop's SQLite database.py, the clinic's PostgreSQL
server.py) share: their errors in a therapist's words, the patient list's lines, the rules
by which a .aws file is matched to a stored patient, and the one decorator that turns a
driver's error into a sentence (reported_as)."""

from __future__ import annotations

import datetime as dt
import functools
import unicodedata
from dataclasses import dataclass

from awsapp.engine.translatable import QT_TRANSLATE_NOOP, english_number

from . import aws_file
from .patient import Patient

DISK_FULL = QT_TRANSLATE_NOOP("DatabaseReason", "the disk is full")


class Reason(str):
    """A reason in English that also keeps its template and values, so the window can show
    it in the interface's language (`gui.i18n.reason_text`) while the command line, the
    logs and every `str` use stay as they are. The templates are marked for translation in
    context "DatabaseReason"."""

    template = ""  # "": a plain text, shown as it is
    params: dict = {}

    @classmethod
    def of(cls, template: str, **params) -> Reason:
        """The template filled in, numbers as the English messages write them (65, 2.5; the
        window writes them in its language); values it does not name are kept, unused."""
        reason = cls(template.format(**{k: english_number(v) if isinstance(v, float) else v
                                        for k, v in params.items()}))
        reason.template, reason.params = template, params
        return reason


class DatabaseError(Exception):
    """The database cannot be used or refused a change (not a database, newer schema, disk
    full, read-only, held by another program); the message is one sentence for the user.
    reason: for an error sqlite or the disk gave, what went wrong in a few words ("the disk
    is full"); None when the message says it all. action: what failed, when `reported_as`
    made the message "<action>: <reason>." (one of ACTIONS), else None."""

    reason: str | None = None
    action: str | None = None


class StaleRevisionError(DatabaseError):
    """The patient was saved meanwhile by another window or program (a newer revision):
    saving this one would overwrite that save, so it is refused and nothing is changed."""

    def __init__(self, patient_id: int, expected: int, stored: int):
        super().__init__(patient_id, expected, stored)
        self.patient_id, self.expected, self.stored = patient_id, expected, stored

    def __str__(self) -> str:
        return Reason.of(QT_TRANSLATE_NOOP(
            "DatabaseReason", "this patient was changed meanwhile in another window or on "
            "another computer (revision {stored}, this form has {expected})"),
            stored=self.stored, expected=self.expected)


class PatientDeletedError(DatabaseError):
    """The patient was moved to the trash meanwhile (by another window or program): the save
    is refused and nothing is changed, so a deleted patient neither comes back by itself nor
    is stored twice. The form keeps what was typed; restore_patient and a new save keep it."""

    def __init__(self, patient_id: int):
        super().__init__(patient_id)
        self.patient_id = patient_id

    def __str__(self) -> str:
        return Reason.of(QT_TRANSLATE_NOOP(
            "DatabaseReason", "The patient could not be saved: it was moved to the trash "
            "meanwhile, in another window or program. Restore it from the trash, then save "
            "again."))


class ConflictCopyError(DatabaseError):
    """A conflict copy (the server's version of a patient in conflict, kept beside the
    laptop's by a sync) is read-only until the conflict is settled: an edit of it would be
    lost with the settle, or decided blind."""

    def __init__(self, patient_id: int):
        super().__init__(patient_id)
        self.patient_id = patient_id

    def __str__(self) -> str:
        return Reason.of(QT_TRANSLATE_NOOP(
            "DatabaseReason", "The patient could not be saved: this is the server's version "
            "of a patient in conflict, read-only until the conflict is settled (Sync, Settle "
            "conflicts); settling keeps what you choose of either version."))


class PatientInTrashError(DatabaseError):
    """A file of a patient who is in the trash here: importing it as new would store the
    patient twice (one file = one patient), so it is refused with how to bring it back."""

    def __init__(self, patient_id: int):
        super().__init__(patient_id)
        self.patient_id = patient_id

    def __str__(self) -> str:
        return (f"This file's patient is in the trash here (id {self.patient_id}): restore "
                f"it from the trash (`awsapp restore {self.patient_id}`, or the window's "
                "Trash), or import the file with `awsapp import FILE --restore` to bring it "
                "back with the file's content.")


class UnknownPatientError(LookupError):
    """No patient with that id."""

    def __str__(self) -> str:
        return f"no patient with id {self.args[0]}"


@dataclass(frozen=True)
class PatientSummary:
    """One line of the patient list."""

    id: int
    name: str
    register_number: str
    last_visit: dt.date | None
    deleted_at: dt.datetime | None = None
    conflict_copy: bool = False  # the server's version kept by a sync (conflict_copy_of)
    settled_copy: bool = False  # such a version after its conflict was settled (trash)


@dataclass(frozen=True)
class FileMatch:
    """What a patient from a .aws file is to this database, by its uuid (match_file).

    kind: "new" (no patient has that uuid), "same" (one outside the trash has, with the
    same content), "changed" (one has, with other content) or "trash" (the patient is in
    the trash); patient_id and revision are that patient's, None for "new"."""

    kind: str
    patient_id: int | None
    revision: int | None = None


@dataclass(frozen=True)
class Change:
    """A patient changed after a given point (changes_since), for sync: its uuid, its
    revision now, and whether it is in the trash. A purged patient gives no Change: it is
    gone from this database, and the other side keeps its own copy in its trash."""

    uuid: str
    revision: int
    deleted: bool


def fold(text: str | None) -> str:
    """Text for searching: case and diacritics ignored, so 'cebasek' finds 'Čebašek'."""
    decomposed = unicodedata.normalize("NFKD", text or "")
    return "".join(c for c in decomposed if not unicodedata.combining(c)).casefold()


ACTIONS = (
    QT_TRANSLATE_NOOP("DatabaseAction", "The patient could not be saved"),
    QT_TRANSLATE_NOOP("DatabaseAction", "The patient could not be updated from the file"),
    QT_TRANSLATE_NOOP("DatabaseAction", "The patient could not be looked up"),
    QT_TRANSLATE_NOOP("DatabaseAction", "The changes could not be read"),
    QT_TRANSLATE_NOOP("DatabaseAction", "The patient could not be opened"),
    QT_TRANSLATE_NOOP("DatabaseAction", "The patient could not be moved to the trash"),
    QT_TRANSLATE_NOOP("DatabaseAction", "The patient could not be restored from the trash"),
    QT_TRANSLATE_NOOP("DatabaseAction", "The trash could not be emptied"),
    QT_TRANSLATE_NOOP("DatabaseAction", "The database's identity could not be read"),
    QT_TRANSLATE_NOOP("DatabaseAction", "Today's backup could not be made"),
    QT_TRANSLATE_NOOP("DatabaseAction", "The database could not be checked"),
    QT_TRANSLATE_NOOP("DatabaseAction", "The server's identity could not be read"),
    QT_TRANSLATE_NOOP("DatabaseAction", "The patient list could not be read"),
    QT_TRANSLATE_NOOP("DatabaseAction", "The trash could not be read"),
    QT_TRANSLATE_NOOP("DatabaseAction", "The file could not be compared with the database"),
    QT_TRANSLATE_NOOP("DatabaseAction", "The file could not be imported"),
    QT_TRANSLATE_NOOP("DatabaseAction", "The conflicts could not be read"),
    QT_TRANSLATE_NOOP("DatabaseAction", "The conflict could not be resolved"),
)
"""What `reported_as` says failed, marked for translation (pyside6-lupdate finds them
here; the window shows a DatabaseError's sentence in its language, `gui.i18n.error_text`).
tests/test_gui_i18n.py checks that every action in the code is listed."""


def reported_as(action: str):
    """Turn the driver's errors of a method (of `self`, a Database or a ServerDatabase) into
    one DatabaseError: "<action>: <reason>." The one place that does it for both backends,
    so no sqlite3 or psycopg error reaches the window or the command line; what counts as
    the driver's error, and its words, is the backend's `_driver_reason`. The outermost
    method names the action: an import that fails in its save says "The file could not be
    imported: ..."."""

    def wrap(method):
        @functools.wraps(method)
        def run(self, *args, **kwargs):
            try:
                return method(self, *args, **kwargs)
            except DatabaseError as exc:
                if exc.reason is None:
                    raise
                raise _failure(action, exc.reason) from exc.__cause__
            except Exception as exc:
                reason = self._driver_reason(exc)
                if reason is None:
                    raise
                raise _failure(action, reason) from exc

        return run

    return wrap


def _failure(action: str, reason: str) -> DatabaseError:
    error = DatabaseError(f"{action}: {reason}.")
    error.action, error.reason = action, reason
    return error


class PatientStore:
    """What both backends do the same way on top of their own queries: the lists, the
    identity rules for files, closing. A backend provides _summaries, _id_of_uuid,
    load_patient, save_patient, update_from, close and _driver_reason."""

    @reported_as("The patient list could not be read")
    def list_patients(self, search: str = "") -> list[PatientSummary]:
        """Patients not in the trash whose name or register number contains `search`
        (case and diacritics ignored), the most recently seen first."""
        return self._summaries("p.deleted_at IS NULL", search)

    @reported_as("The trash could not be read")
    def list_deleted(self) -> list[PatientSummary]:
        """The trash: deleted patients that can still be restored."""
        return self._summaries("p.deleted_at IS NOT NULL", "")

    def conflict_copy_of(self, patient_id: int) -> str | None:
        """The uuid of the laptop's patient whose conflict copy this is, None if it is none
        (or is settled): the server's version of a patient changed on both sides, which a
        sync keeps beside the laptop's and which is read-only until the therapist settles
        it (ConflictCopyError). Only a laptop's database holds them; a server never does."""
        return None

    @reported_as("The patient could not be looked up")
    def id_of_uuid(self, uuid: str) -> int | None:
        """The id of the patient with that uuid, also in the trash; None if there is none."""
        return self._id_of_uuid(uuid, trash=True)

    @reported_as("The file could not be compared with the database")
    def match_file(self, patient: Patient) -> FileMatch:
        """What a patient read from a file is here, by its uuid (see FileMatch): the one
        rule the command line's import and the window's Open share. A file of a deleted
        patient is "trash": one file is one patient, also in the trash."""
        existing = self._id_of_uuid(patient.uuid)
        if existing is None:
            deleted = self._id_of_uuid(patient.uuid, trash=True)
            if deleted is not None:
                return FileMatch("trash", deleted, self.load_patient(deleted).revision)
            return FileMatch("new", None)
        stored = self.load_patient(existing)
        same = aws_file.patient_dict(stored) == aws_file.patient_dict(patient)
        return FileMatch("same" if same else "changed", existing, stored.revision)

    @reported_as("The file could not be imported")
    def import_file(self, path, on_change: str = "copy", restore: bool = False) -> int:
        """Store the patient of a .aws file and return its id; raises PatientFileError
        (and changes nothing) for a bad file.

        An unchanged file already here returns that patient (match_file "same"). A file of a
        patient here with other content ("changed", edited on another laptop) is, with
        on_change="copy", stored as a copy under a new uuid, so nothing here is overwritten;
        with on_change="update" it overwrites that patient (update_from: same id, revision
        raised; StaleRevisionError if it is saved meanwhile). A file of a patient in the
        trash raises PatientInTrashError, or, with restore=True, brings the patient back
        from the trash holding the file's content (same id and uuid).
        """
        if on_change not in ("copy", "update"):
            raise ValueError(f"on_change must be 'copy' or 'update', not {on_change!r}")
        patient = aws_file.load_patient(path)
        match = self.match_file(patient)
        if match.kind == "trash":
            if not restore:
                raise PatientInTrashError(match.patient_id)
            self.restore_patient(match.patient_id)
            match = self.match_file(patient)
            on_change = "update"
        if match.kind == "same":
            return match.patient_id
        if match.kind == "changed" and on_change == "update":
            return self.update_from(patient, match.patient_id, revision=match.revision)
        patient.id = None
        return self.save_patient(patient)

    def export_file(self, patient_id: int, path) -> None:
        aws_file.save_patient(self.load_patient(patient_id), path)

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.close()
