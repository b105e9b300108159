"""A conflict copy on the sheet is shown, not edited: the clinic server's version of a
patient changed on both sides, which a sync keeps beside this laptop's until the therapist
settles the two (File ▸ Synchronise with clinic…, Settle conflicts). The database refuses to
save it (records.store.ConflictCopyError), so the window takes no edit of it either: what
would be typed there could not be kept. A line beside the toolbar says why and opens the
sync, the cells can still be read, selected and copied, and the view may show any row.

A part of `MainWindow` (gui.main_window), which inherits it; it uses the window's
widgets, built there."""

from __future__ import annotations

from PySide6.QtGui import QPalette
from PySide6.QtWidgets import (
    QApplication,
    QComboBox,
    QFrame,
    QLineEdit,
    QPushButton,
)

from awsapp.records.patient import Patient
from awsapp.records.store import DatabaseError

from .fields import DateEdit
from .toolbar_line import toolbar_line


def conflict_copy_of(db, patient: Patient) -> str | None:
    """The uuid of the laptop's patient whose unsettled conflict copy `patient` is, or None.
    A database that cannot say leaves the sheet editable: a save then reports the failure
    as any other."""
    if db is None or patient.id is None:
        return None
    try:
        return db.conflict_copy_of(patient.id)
    except DatabaseError:
        return None


class ReadOnlyCopy:
    def _read_only_reason(self, patient: Patient) -> str | None:
        """Why the patient takes no edit (one line, shown when an edit is refused), or
        None; the patient a conflict copy belongs to is kept for when it is settled."""
        self._copy_of = conflict_copy_of(self.db, patient)
        if self._copy_of is None:
            return None
        return self.tr("Read-only: this is the clinic server's version of the patient, kept "
                       "until the conflict is settled (File ▸ Synchronise with clinic…, "
                       "Settle conflicts).")

    def _settled_copy_shown(self) -> bool:
        """After a sync, a conflict copy on the sheet may be gone: settled (it is in the
        trash now), the laptop's patient holding what was chosen is shown; replaced by a
        newer server version (records.sync makes a new copy when the server changed
        again, under a new uuid and perhaps the same id), the new copy is shown, read-only.
        True if the sheet changed."""
        if self.editor.read_only is None:
            return False
        from awsapp.records.sync import conflicts

        try:
            if self.db.id_of_uuid(self.patient.uuid) == self.patient.id and \
                    self.db.conflict_copy_of(self.patient.id) is not None:
                return False  # the same copy, still to settle
            own_id = self.db.id_of_uuid(self._copy_of)
            if own_id is None:  # the laptop's patient is gone too (purged): nothing to show
                return False
            copy_id = next((c for o, c in conflicts(self.db) if o == own_id), None)
            shown = self.db.load_patient(copy_id if copy_id is not None else own_id)
        except (DatabaseError, LookupError):
            return False
        self.load_patient(shown)
        self.statusBar().showMessage(
            self.tr("The clinic changed this patient again: its newest version is shown")
            if copy_id is not None else
            self.tr("The conflict is settled: this is the patient as kept"), 10000)
        return True

    def _build_read_only_hint(self) -> QFrame:
        """The line beside the toolbar's buttons while a conflict copy is on the sheet."""
        settle = QPushButton(self.tr("Settle…"), objectName="read_only_settle")
        settle.setToolTip(self.tr("Synchronise with the clinic and settle the conflict"))
        settle.clicked.connect(self.show_sync)
        self.read_only_hint = toolbar_line("read_only_hint", "#fde7e9", "#d08080", self.tr(
            "The clinic server's version of this patient, kept by a sync beside this "
            "laptop's: read-only until settled."), settle)
        return self.read_only_hint

    def _show_read_only(self) -> None:
        """The sheet's cells, choices and edit actions follow the document's read-only
        state (after a load and after a language switch rebuilt the widgets)."""
        read_only = self.editor.read_only is not None
        self.read_only_hint_action.setVisible(read_only)
        for part in (self.header, self.arm, self.table):
            for edit in part.findChildren(QLineEdit):
                _read_only_cell(edit, read_only)
            for combo in part.findChildren(QComboBox):
                combo.setEnabled(not read_only)
        self.add_row_button.setEnabled(not read_only)
        for action in (self.act_import_measured, self.act_clear_row):
            action.setEnabled(not read_only)
        for row in self.table.rows():
            for action in row.number.actions():
                action.setEnabled(not read_only)


def _read_only_cell(edit: QLineEdit, read_only: bool) -> None:
    """A cell that takes no keystroke looks it: the window's grey behind its text (a wrong
    value's red, a style sheet, stays above), and a date's calendar is off."""
    edit.setReadOnly(read_only)
    palette = QPalette(QApplication.palette(edit))
    if read_only:
        palette.setColor(QPalette.ColorRole.Base, palette.color(QPalette.ColorRole.Window))
    edit.setPalette(palette)
    if isinstance(edit, DateEdit):
        edit.calendar_action.setEnabled(not read_only)
