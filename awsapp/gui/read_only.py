"""A conflict copy on the sheet is shown, not edited: the clinic server's version of a
patient changed on both sides, which a sync keeps beside this laptop's until the therapist
settles the two (File ▸ Synchronise with clinic…, Settle conflicts). The database refuses to
save it (records.store.ConflictCopyError), so the window takes no edit of it either: what
would be typed there could not be kept. A line beside the toolbar says why and opens the
sync, the cells can still be read, selected and copied, and the view may show any row.
A patient of whom the database could not say whether it is a copy (it failed when asked)
is read-only as well, in a line of its own, until the database answers: no edit is taken
that might not be kept.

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

from . import i18n
from .fields import DateEdit
from .toolbar_line import set_line_text, toolbar_line


class ReadOnlyCopy:
    def _read_only_reason(self, patient: Patient) -> str | None:
        """Why the patient takes no edit (one line, shown when an edit is refused), or
        None; the patient a conflict copy belongs to is kept for when it is settled.
        A database that cannot say whether it is a copy leaves it read-only too (an edit
        of a copy could never be saved), in a line of its own, and is asked again as a
        failed save is retried (`_check_copy_again`)."""
        self._copy_of = self._copy_unknown = None
        if self.db is not None and patient.id is not None:
            try:
                self._copy_of = self.db.conflict_copy_of(patient.id)
            except DatabaseError as exc:
                self._copy_unknown = exc.reason or str(exc)
        if self._copy_unknown is not None:
            self._recheck.start()
            return self.tr("Read-only for now: the program could not check whether this is "
                           "the clinic server's conflict copy of a patient ({0}); it tries "
                           "again by itself, and Check again does so now.").format(
                i18n.reason_text(self._copy_unknown))
        self._recheck.stop()
        if self._copy_of is None:
            return None
        return self.tr("Read-only: this is the clinic server's version of the patient, kept "
                       "until the conflict is settled (File ▸ Synchronise with clinic…, "
                       "Settle conflicts).")

    def _check_copy_again(self, asked: bool = False) -> None:
        """Ask again whether the sheet's patient is a conflict copy, if the last asking
        failed (its timer, Check again: `asked`, a sync): the sheet becomes what it is.
        The document is not touched; a read-only sheet took no edit to lose."""
        if self._copy_unknown is None:
            return
        self.editor.read_only = self._read_only_reason(self.patient)
        self._show_read_only()
        if self._copy_unknown is not None:
            if asked:
                self.statusBar().showMessage(self.tr("Still not checked: {0}").format(
                    i18n.reason_text(self._copy_unknown)), 10000)
        elif self.editor.read_only is None:
            self.statusBar().showMessage(self.tr("Checked: this patient is not a conflict "
                                                 "copy and can be edited"), 10000)

    def _settled_copy_shown(self) -> bool:
        """After a sync, a conflict copy on the sheet may be gone: settled (it is in the
        trash now), the laptop's patient holding what was chosen is shown; replaced by a
        newer server version (a sync makes a new copy, records.sync_conflicts, when the
        server changed again, under a new uuid and perhaps the same id), the new copy is
        shown, read-only.
        True if the sheet changed."""
        if self._copy_of is None:  # no copy (or not known to be one: _check_copy_again)
            return False
        from awsapp.records.sync_conflicts import conflicts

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

    def _build_unchecked_hint(self) -> QFrame:
        """The line beside the toolbar's buttons while the database could not say whether
        the patient on the sheet is a conflict copy (its text: `_show_read_only`)."""
        check = QPushButton(self.tr("Check again"), objectName="unchecked_check")
        check.setToolTip(self.tr("Ask the database again whether this patient is the "
                                 "clinic's conflict copy"))
        check.clicked.connect(lambda: self._check_copy_again(asked=True))
        self.unchecked_hint = toolbar_line("unchecked_hint", "#fde7e9", "#d08080", "", check)
        return self.unchecked_hint

    def _show_read_only(self) -> None:
        """The sheet's cells, choices and edit actions follow the document's read-only
        state (after a load and after a language switch rebuilt the widgets)."""
        read_only = self.editor.read_only is not None
        self.read_only_hint_action.setVisible(self._copy_of is not None)
        self.unchecked_hint_action.setVisible(self._copy_unknown is not None)
        if self._copy_unknown is not None:
            set_line_text(self.unchecked_hint, self.tr(
                "Could not check whether this is the clinic's conflict copy ({0}): "
                "read-only until it can be checked; trying again.").format(
                    i18n.reason_text(self._copy_unknown)))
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
