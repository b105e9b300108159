"""File ▸ Open: the patients kept on this laptop, searchable, or a .aws file from a colleague.

The list comes from `awsapp.records.database.Database.list_patients` (search by name or
register number, diacritics ignored, the most recently seen first). Delete moves the chosen
patient to the trash (File ▸ Deleted patients… restores it); a conflict copy is settled
instead (_refuse_copy).
"""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication, Qt
from PySide6.QtWidgets import (
    QDialog,
    QDialogButtonBox,
    QFileDialog,
    QLineEdit,
    QListWidget,
    QListWidgetItem,
    QMessageBox,
    QPushButton,
    QVBoxLayout,
)

from awsapp.records.database import Database
from awsapp.records.store import DatabaseError

from . import i18n


def aws_filter() -> str:
    """The file dialogs' filter for .aws patient files, in the interface language."""
    return QCoreApplication.translate("PatientListDialog", "AWS patient files (*.aws)")


def conflict_mark() -> str:
    """What follows a conflict copy's line in the patient list and in the trash."""
    return QCoreApplication.translate("PatientListDialog", "(the clinic's version, in conflict)")


class PatientListDialog(QDialog):
    """Pick a stored patient (`chosen_id`) or a .aws file (`chosen_file`)."""

    def __init__(self, db: Database, parent=None, current_id: int | None = None):
        super().__init__(parent)
        self.db = db
        self._current_id = current_id  # the window's patient: it cannot be deleted from here
        self.chosen_id: int | None = None
        self.chosen_file: str | None = None
        self.setWindowTitle(self.tr("Open a patient"))
        self.resize(520, 480)
        lay = QVBoxLayout(self)
        self.search = QLineEdit(objectName="patient_search",
                                placeholderText=self.tr("Search name or register number"))
        self.list = QListWidget(objectName="patient_list")
        lay.addWidget(self.search)
        lay.addWidget(self.list, 1)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Open |
                                   QDialogButtonBox.StandardButton.Cancel)
        self.file_button = QPushButton(self.tr("Open a .aws file…"), objectName="open_file")
        buttons.addButton(self.file_button, QDialogButtonBox.ButtonRole.ActionRole)
        self.delete_button = QPushButton(self.tr("Delete…"), objectName="delete_patient")
        self.delete_button.setToolTip(self.tr("Move the patient to the trash (File ▸ Deleted "
                                              "patients… restores it)"))
        buttons.addButton(self.delete_button, QDialogButtonBox.ButtonRole.ResetRole)
        lay.addWidget(buttons)
        self.search.textChanged.connect(self._fill)
        self.list.itemActivated.connect(lambda *_: self._accept_selected())
        buttons.accepted.connect(self._accept_selected)
        buttons.rejected.connect(self.reject)
        self.file_button.clicked.connect(self._pick_file)
        self.delete_button.clicked.connect(self._delete_selected)
        self.list.currentItemChanged.connect(lambda *_: self._allow_delete())
        self._fill()

    def _fill(self) -> None:
        self.list.clear()
        try:
            patients = self.db.list_patients(self.search.text())
        except DatabaseError as exc:
            QMessageBox.warning(self, self.windowTitle(), i18n.error_text(exc))
            patients = []
        for s in patients:
            name = s.name or self.tr("(no name)")
            if s.last_visit:
                text = self.tr("{name}   {number}   — last visit {last}").format(
                    name=name, number=s.register_number, last=s.last_visit.strftime("%d.%m.%Y"))
            else:
                text = self.tr("{name}   {number}   — no visit yet").format(
                    name=name, number=s.register_number)
            if s.conflict_copy:  # opened read-only (gui.read_only) until settled
                text += "   " + conflict_mark()
            item = QListWidgetItem(text)
            item.setData(Qt.ItemDataRole.UserRole, s.id)
            self.list.addItem(item)
        if self.list.count():
            self.list.setCurrentRow(0)
        self._allow_delete()

    def _selected_id(self) -> int | None:
        item = self.list.currentItem()
        return None if item is None else int(item.data(Qt.ItemDataRole.UserRole))

    def _allow_delete(self) -> None:
        chosen = self._selected_id()
        self.delete_button.setEnabled(chosen is not None and chosen != self._current_id)

    def _delete_selected(self) -> None:
        chosen = self._selected_id()
        if chosen is None or chosen == self._current_id:
            return
        name = self.list.currentItem().text().split("   ")[0]
        if self._refuse_copy(chosen, name):
            return
        if QMessageBox.question(self, self.tr("Delete"), self.tr(
                "Move {0} to the trash? File ▸ Deleted patients… restores it.").format(name)) \
                != QMessageBox.StandardButton.Yes:
            return
        try:
            self.db.delete_patient(chosen)
        except (DatabaseError, LookupError) as exc:
            QMessageBox.warning(self, self.tr("Delete"), i18n.error_text(exc))
        self._fill()

    def _refuse_copy(self, chosen: int, name: str) -> bool:
        """An unsettled conflict copy is not deleted, and no confirmation is offered: the
        trash would settle nothing (the sync still holds the laptop's version back and
        Settle conflicts still lists it), so "delete the clinic's version" would not do
        what it says. Settle… does, with both versions in sight, and puts the version not
        kept in the trash itself. True if refused (or the database could not say)."""
        try:
            copy = self.db.conflict_copy_of(chosen) is not None
        except DatabaseError as exc:
            QMessageBox.warning(self, self.tr("Delete"), i18n.error_text(exc))
            return True
        if copy:
            QMessageBox.warning(self, self.tr("Delete"), self.tr(
                "{0} is the clinic's version of a patient changed here and at the clinic, "
                "kept until the conflict is settled: it is not deleted. Open it and press "
                "Settle… (or File ▸ Synchronise with clinic…, Settle conflicts…); the "
                "version you do not keep then goes to the trash by itself.").format(name))
        return copy

    def _accept_selected(self) -> None:
        item = self.list.currentItem()
        if item is not None:
            self.chosen_id = int(item.data(Qt.ItemDataRole.UserRole))
            self.accept()

    def _pick_file(self) -> None:
        name, _ = QFileDialog.getOpenFileName(self, self.tr("Open a patient file"), "",
                                              aws_filter())
        if name:
            self.chosen_file = name
            self.accept()
