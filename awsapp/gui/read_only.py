"""A conflict copy on the sheet is shown, not edited: the clinic server's version of a
patient changed on both sides, which a sync keeps beside this laptop's until the therapist
settles the two (File ▸ Synchronise with clinic…, Settle conflicts). The database refuses to
save it (records.store.ConflictCopyError), so the window takes no edit of it either: what
would be typed there could not be kept. A line beside the toolbar says why and opens the
sync, the cells can still be read, selected and copied, and the view may show any row.

A part of `MainWindow` (gui.main_window), which inherits it; it uses the window's
widgets, built there."""

from __future__ import annotations

from PySide6.QtWidgets import QComboBox, QFrame, QHBoxLayout, QLabel, QLineEdit, QPushButton

from awsapp.records.patient import Patient
from awsapp.records.store import DatabaseError


class ReadOnlyCopy:
    def _read_only_reason(self, patient: Patient) -> str | None:
        """Why the patient takes no edit (one line, shown when an edit is refused), or
        None. A database that cannot say leaves the sheet editable: its save then reports
        the failure as any other."""
        if self.db is None or patient.id is None:
            return None
        try:
            copy = self.db.is_conflict_copy(patient.id)
        except DatabaseError:
            return None
        return self.tr("Read-only: this is the clinic server's version of the patient, kept "
                       "until the conflict is settled (File ▸ Synchronise with clinic…, "
                       "Settle conflicts).") if copy else None

    def _build_read_only_hint(self) -> QFrame:
        """The line beside the toolbar's buttons while a conflict copy is on the sheet."""
        self.read_only_hint = QFrame(objectName="read_only_hint")
        self.read_only_hint.setStyleSheet("#read_only_hint { background: #fde7e9; border: "
                                          "1px solid #d08080; border-radius: 3px; }")
        row = QHBoxLayout(self.read_only_hint)
        row.setContentsMargins(8, 2, 2, 2)
        row.addWidget(QLabel(self.tr("The clinic server's version of this patient, kept by a "
                                     "sync beside this laptop's: read-only until settled.")), 1)
        settle = QPushButton(self.tr("Settle…"), objectName="read_only_settle")
        settle.setToolTip(self.tr("Synchronise with the clinic and settle the conflict"))
        settle.clicked.connect(self.show_sync)
        row.addWidget(settle)
        return self.read_only_hint

    def _show_read_only(self) -> None:
        """The sheet's cells, choices and edit actions follow the document's read-only
        state (after a load and after a language switch rebuilt the widgets)."""
        read_only = self.editor.read_only is not None
        self.read_only_hint_action.setVisible(read_only)
        for part in (self.header, self.arm, self.table):
            for edit in part.findChildren(QLineEdit):
                edit.setReadOnly(read_only)
            for combo in part.findChildren(QComboBox):
                combo.setEnabled(not read_only)
        self.add_row_button.setEnabled(not read_only)
        self.act_import_measured.setEnabled(not read_only)
