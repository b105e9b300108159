"""Nothing typed is lost: the document is saved after every completed field, a failed
save warns and retries, a save met by another one elsewhere asks, and the form is never
replaced or closed while the database lacks an edit unless the therapist chooses so.

A part of `MainWindow` (gui.main_window), which inherits it; it uses the window's
widgets and workers, built there."""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import QTimer
from PySide6.QtWidgets import QFileDialog, QMessageBox

from awsapp.records import aws_file
from awsapp.records.aws_file import PatientDataError
from awsapp.records.session import SaveResult, SaveStatus
from awsapp.records.store import DatabaseError

from . import i18n, questions
from .patients import aws_filter

SAVE_RETRY_MS = 10_000
"""After a failed save the window tries again this often, and warns until it succeeds."""


class UnsavedGuard:
    def _may_replace(self) -> bool:
        """Before the form is replaced or closed: True once the database has every edit,
        or the therapist saved them to a file or chose to drop them; False: stay."""
        while True:
            result = self.autosave(ask=False)
            if result.ok:
                return True
            self._asking = True  # no retry and no other question meanwhile
            try:
                answer = questions.unsaved_edits(
                    self, i18n.reason_text(self.session.reason) or result.message,
                    self.session.conflict)
            finally:
                self._asking = False
            if answer == "retry":
                continue
            if answer == "copy":
                self._show_save_result(self.session.keep_copy())
                continue
            if answer == "file" and not self.save_patient_file():
                continue
            if answer in ("file", "discard"):
                self.session.discard()
                self._show_save_state()
                return True
            return False

    def autosave(self, *_args, ask: bool = True) -> SaveResult:
        """Store the patient after every completed field. A failure is shown until a retry
        succeeds; a conflict with a save made elsewhere is put to the therapist (`ask`)."""
        if self.session.conflict and self.session.dirty:
            return SaveResult(SaveStatus.CONFLICT, self.session.problem or "")
        result = self.session.save()
        self._show_save_result(result)
        if result.status is SaveStatus.CONFLICT and ask:
            QTimer.singleShot(0, self._resolve_conflict)  # after the field's own events
        return result

    def _retry_save(self) -> None:
        if not self._asking and not self.session.conflict:
            self.autosave()

    def _resolve_conflict(self) -> None:
        if self._asking or not self.session.conflict:
            return
        self._asking = True
        try:
            answer = questions.changed_meanwhile(self, i18n.reason_text(self.session.problem))
        finally:
            self._asking = False
        if answer == "copy":
            self._show_save_result(self.session.keep_copy())
        elif answer == "reload":
            try:
                self.session.reload()
            except (DatabaseError, LookupError) as exc:
                QMessageBox.warning(self, self.tr("Reload"), i18n.error_text(exc))
                return
            self._show_patient_of_session()
            self.statusBar().showMessage(self.tr("Reloaded the saved version"), 5000)

    def _show_save_result(self, result: SaveResult) -> None:
        if result.status is SaveStatus.SAVED and result.message:
            self.statusBar().showMessage(self.tr("Saved, but no daily backup: {0}").format(
                result.message), 10000)
        self._show_save_state()

    def _show_save_state(self) -> None:
        """The warning in the status bar and the title while the database lacks edits."""
        problem = self.session.problem if self.session.dirty else None
        if problem is None:
            self._retry.stop()
            self.save_warning.setVisible(False)
        elif self.session.conflict:
            self._retry.stop()
            self.save_warning.setText(self.tr("Not saved: changed meanwhile elsewhere"))
        elif self.db is None:  # nothing to retry: Save as file… keeps the edits
            self.save_warning.setText(self.tr("Not saved: {0}").format(
                i18n.reason_text(self.session.reason)))
        else:
            if not self._retry.isActive():
                self._retry.start()
            self.save_warning.setText(self.tr("Not saved: {0} (trying again)").format(
                i18n.reason_text(self.session.reason)))
        self.save_warning.setToolTip(i18n.reason_text(problem))
        self.save_warning.setVisible(problem is not None)
        self._show_title()

    def save_patient(self) -> None:
        """File ▸ Save: store now, and say how it went (a read-only copy: why not)."""
        if self.editor.read_only is not None:
            self.statusBar().showMessage(self.editor.read_only, 10000)
            return
        self.session.edited()
        result = self.autosave(ask=False)
        if result.status is SaveStatus.CONFLICT:
            self._resolve_conflict()
        elif result.status is SaveStatus.SAVED:
            self.statusBar().showMessage(self.tr("Saved {0}").format(
                self.patient.name or self.tr("the patient")), 5000)
        elif result.status is SaveStatus.UNCHANGED:
            self.statusBar().showMessage(self.tr("Nothing to save yet: the sheet is empty"),
                                         5000)
        elif result.status is SaveStatus.FAILED:
            self.statusBar().showMessage(self.tr("Not saved: {0}").format(result.message),
                                         10000)

    def save_patient_file(self) -> bool:
        """Save as file…: the patient as a .aws file; True if it was written."""
        suggested = (self.patient.name or self.tr("patient")).replace(" ", "_").strip(".") \
            + ".aws"
        name, _ = QFileDialog.getSaveFileName(self, self.tr("Save the patient as a file"),
                                              suggested, aws_filter())
        if not name:
            return False
        path = Path(name) if name.lower().endswith(".aws") else Path(name + ".aws")
        try:
            aws_file.save_patient(self.current_patient(), path)
        except (PatientDataError, OSError) as exc:
            QMessageBox.warning(self, self.tr("Save as file"),
                                self.tr("The file was not written: {0}").format(exc))
            return False
        self.statusBar().showMessage(self.tr("Saved {0}").format(path), 5000)
        return True
