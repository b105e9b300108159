"""Another patient on the sheet: File ▸ New, Open (a stored patient or a .aws file,
under the identity rules of `awsapp import`), the demo, the trash, the clinic's sync and
the cohort; each first makes sure nothing unsaved goes (UnsavedGuard._may_replace).

A part of `MainWindow` (gui.main_window), which inherits it; it uses the window's
widgets and workers, built there."""

from __future__ import annotations

from pathlib import Path

from PySide6.QtWidgets import QMessageBox

from awsapp.records.aws_file import PatientDataError
from awsapp.records.demo import demo_patient
from awsapp.records.patient import NEW_PATIENT_MODEL, Patient
from awsapp.records.store import DatabaseError

from . import i18n, questions
from .patients import PatientListDialog
from .trash import DeletedPatientsDialog


class PatientOpening:
    def new_patient(self) -> None:
        if not self._may_replace():
            return
        self.load_patient(Patient(model=NEW_PATIENT_MODEL))
        self.header.name.setFocus()

    def open_demo(self) -> None:
        if self._may_replace():
            self.load_patient(demo_patient())

    def open_patient(self) -> None:
        """Pick a stored patient or a .aws file; the current one is saved first."""
        if not self._may_replace():
            return
        dialog = PatientListDialog(self.db, self, current_id=self.patient.id)
        if dialog.exec() != PatientListDialog.DialogCode.Accepted:
            return
        if dialog.chosen_file:
            self.open_file(dialog.chosen_file)
        elif dialog.chosen_id is not None:
            try:
                patient = self.db.load_patient(dialog.chosen_id)
            except (DatabaseError, LookupError) as exc:
                QMessageBox.warning(self, self.tr("Open"), i18n.error_text(exc))
                return
            self.load_patient(patient)
            self.statusBar().showMessage(self.tr("Opened {0}").format(self.patient.name), 5000)

    def open_file(self, path) -> bool:
        """Open a .aws patient file under the identity rules of `awsapp import`: the same
        file twice gives the same patient, a changed one asks whether to update the stored
        patient or keep both. A bad file gets its message and changes nothing."""
        if not self._may_replace():
            return False
        try:
            patient, match = self.session.match_file(path)
        except (PatientDataError, DatabaseError) as exc:
            QMessageBox.warning(self, self.tr("Open"), self.tr(
                "This file cannot be opened; nothing was changed.\n\nDetails: {0}").format(exc))
            return False
        update = False
        if match is not None and match.kind == "changed":
            answer = questions.file_changed(self, patient.name, Path(path).name)
            if answer == "cancel":
                return False
            update = answer == "update"
        try:
            result = self.session.adopt_file(patient, match, update)
        except (DatabaseError, LookupError) as exc:
            QMessageBox.warning(self, self.tr("Open"), i18n.error_text(exc))
            return False
        self._show_patient_of_session()
        self._show_save_result(result)
        self.statusBar().showMessage(self.tr("Opened {0}").format(Path(path).name), 5000)
        return True

    def _show_patient_of_session(self) -> None:
        """The session took another patient (from a file or a reload): show it."""
        session = self.session
        patient, pending = session.patient, (session.dirty, session.problem, session.reason)
        self.load_patient(patient)
        session.dirty, session.problem, session.reason = pending
        self._show_save_state()

    def show_sync(self) -> None:
        """File ▸ Synchronise with clinic…: the edits so far are saved first."""
        from .sync_dialog import SyncDialog

        self.autosave()
        dialog = SyncDialog(self.db, self.tasks.lane("sync"), self)
        dialog.synced.connect(lambda _summary: self._after_sync())
        dialog.exec()
        dialog.deleteLater()
        self._after_sync()  # conflicts settled in the dialog changed the patient too

    def _after_sync(self) -> None:
        """A sync (or a settled conflict) may have brought a newer version of the patient
        on the sheet: shown at once unless the form holds edits (their save will ask). It
        reached the database: a question about a conflict copy it could not answer before
        is asked again."""
        self._check_copy_again()
        if self.patient.id is None or self.session.dirty or self._settled_copy_shown():
            return
        try:
            stored = self.db.load_patient(self.patient.id)
        except (DatabaseError, LookupError):
            return
        if stored.revision != self.patient.revision:
            self.load_patient(stored)
            self.statusBar().showMessage(self.tr("This patient was updated from the clinic"),
                                         5000)

    def show_cohort(self) -> None:
        """File ▸ Cohort…: every patient in the database (the edits so far saved first), or
        a batch output opened in the window when there is no database."""
        from .cohort import CohortWindow

        if self.db is not None:
            self.autosave()
        dialog = CohortWindow(self.db, self)
        dialog.exec()
        dialog.deleteLater()

    def show_deleted(self) -> None:
        """File ▸ Deleted patients…: restore patients from the trash."""
        DeletedPatientsDialog(self.db, self).exec()
